/* Adaptive anti-aliasing (4.12.6-4.12.8): ray counts of the subdivision,
 * the caps, jitter positions and determinism of rows. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom/world.h"
#include "raylab/parser.h"
#include "raylab/render.h"
#include "render/render_internal.h"
#include "support.h"

typedef struct rig {
    scene *scene;
    render_ctx *ctx;
    render_settings settings;
} rig;

static rig rig_open(const char *text, int width, int height, int level, double threshold, double jitter)
{
    rig r;
    rl_error err;
    ck_assert_msg(scene_parse_text("t.rl", text, strlen(text), &r.scene, NULL, &err) == 0, "%s", err.message);
    ck_assert(scene_prepare(r.scene, NULL, &err) == 0);
    render_settings_from_globals(&r.settings, &r.scene->globals);
    r.settings.width = width;
    r.settings.height = height;
    r.settings.aa_level = level;
    r.settings.aa_threshold = threshold;
    r.settings.aa_jitter = jitter;
    r.ctx = render_ctx_new(r.scene, &r.settings, &err);
    ck_assert_ptr_nonnull(r.ctx);
    return r;
}

static void rig_close(rig *r)
{
    render_ctx_free(r->ctx);
    scene_free(r->scene);
}

static unsigned char *render_all(rig *r)
{
    size_t row = (size_t)r->settings.width * 3;
    unsigned char *pixels = malloc(row * (size_t)r->settings.height);
    rl_error err;
    int y;
    for (y = 0; y < r->settings.height; y++)
        ck_assert_int_eq(render_row(r->ctx, y, pixels + row * (size_t)y, &err), 0);
    return pixels;
}

/* Nothing but the background: every square is flat. */
#define EMPTY_SCENE "Sphere: centre 0 100 -1000 radius 1 :end Light: :end Camera: location 0 0 0 viewpoint 0 1 0 :end"

/* A flat white wall covering the picture left of x = 2.4 pixels (of 8),
 * black elsewhere: camera at the origin looking along +y, aspect 4 3 5. */
#define EDGE_SCENE                                                                                        \
    "Box: corners -100 10 -100 -1.6 10.0001 100 texture: color 1 1 1 ambient 1 diffuse 0 phong 0 :end :end " \
    "Light: location 0 0 0 :end Camera: location 0 0 0 viewpoint 0 1 0 :end"

START_TEST(level_0_one_ray_per_pixel)
{
    rig r = rig_open(EDGE_SCENE, 8, 4, 0, 0.3, 0.05);
    free(render_all(&r));
    ck_assert_uint_eq(r.ctx->stats.camera_rays, 32);
    rig_close(&r);
}
END_TEST

START_TEST(flat_image_one_ray_per_corner)
{
    int level;
    for (level = 1; level <= 4; level++) {
        rig r = rig_open(EMPTY_SCENE, 8, 4, level, 0.3, 0.05);
        free(render_all(&r));
        /* corners shared between pixels and rows: (8 + 1) x (4 + 1) */
        ck_assert_msg(r.ctx->stats.camera_rays == 45, "level %d: %llu rays", level, r.ctx->stats.camera_rays);
        rig_close(&r);
    }
}
END_TEST

START_TEST(an_edge_subdivides_only_its_squares)
{
    rig r = rig_open(EDGE_SCENE, 8, 4, 2, 0.3, 0.0);
    unsigned char *pixels = render_all(&r);
    /* 45 corners, then the 4 pixels of column 2 split once: 4 centres,
     * 8 left and right edge midpoints, 5 top and bottom midpoints shared
     * down the column. */
    ck_assert_msg(r.ctx->stats.camera_rays == 45 + 17, "%llu rays", r.ctx->stats.camera_rays);
    /* columns 0, 1 white, 2 half, 3.. black */
    ck_assert_int_eq(pixels[0], 255);
    ck_assert_int_eq(pixels[3], 255);
    ck_assert_int_eq(pixels[6], 64); /* (0.5 + 0.5 + 0 + 0) / 4 */
    ck_assert_int_eq(pixels[9], 0);
    free(pixels);
    rig_close(&r);
}
END_TEST

START_TEST(caps_at_threshold_zero)
{
    static const unsigned long long caps[5] = {1, 4, 9, 25, 81};
    int level;
    for (level = 0; level <= 4; level++) {
        rig r = rig_open(EMPTY_SCENE, 1, 1, level, 0.0, 0.05);
        free(render_all(&r));
        ck_assert_msg(r.ctx->stats.camera_rays == caps[level], "level %d: %llu rays, cap %llu", level,
                      r.ctx->stats.camera_rays, caps[level]);
        rig_close(&r);
        /* a larger picture shares corners, so it stays under the cap a pixel */
        r = rig_open(EDGE_SCENE, 8, 4, level, 0.0, 0.05);
        free(render_all(&r));
        ck_assert(r.ctx->stats.camera_rays <= caps[level] * 32);
        rig_close(&r);
    }
}
END_TEST

START_TEST(threshold_three_never_splits)
{
    rig r = rig_open(EDGE_SCENE, 8, 4, 4, 3.0, 0.0);
    free(render_all(&r));
    ck_assert_uint_eq(r.ctx->stats.camera_rays, 45);
    rig_close(&r);
}
END_TEST

START_TEST(jitter_zero_is_exact)
{
    rig r = rig_open(EMPTY_SCENE, 8, 4, 4, 0.3, 0.0);
    double px, py;
    long gx, gy;
    for (gy = 0; gy <= 32; gy++) {
        for (gx = 0; gx <= 64; gx++) {
            aa_grid_position(r.ctx, gx, gy, &px, &py);
            ck_assert(px == gx / 8.0 && py == gy / 8.0);
        }
    }
    rig_close(&r);
}
END_TEST

START_TEST(jitter_stays_within_its_square)
{
    rig r = rig_open(EMPTY_SCENE, 8, 4, 3, 0.3, 1.0);
    rig again = rig_open(EMPTY_SCENE, 8, 4, 3, 0.3, 1.0);
    double px, py, qx, qy, largest = 0.0;
    long gx, gy;
    for (gy = 0; gy <= 16; gy++) {
        for (gx = 0; gx <= 32; gx++) {
            /* a pixel corner's square is the pixel, a midpoint's half a pixel ... */
            double square = (gx % 4 == 0 && gy % 4 == 0) ? 1.0 : (gx % 2 == 0 && gy % 2 == 0) ? 0.5 : 0.25;
            aa_grid_position(r.ctx, gx, gy, &px, &py);
            aa_grid_position(again.ctx, gx, gy, &qx, &qy);
            ck_assert(px == qx && py == qy); /* the same seed, the same place */
            ck_assert(fabs(px - gx / 4.0) <= 0.5 * square && fabs(py - gy / 4.0) <= 0.5 * square);
            largest = fmax(largest, fabs(px - gx / 4.0));
        }
    }
    ck_assert(largest > 0.25); /* it does move */
    rig_close(&r);
    rig_close(&again);
}
END_TEST

START_TEST(rows_do_not_depend_on_earlier_rows)
{
    /* The same picture row by row, and row 2 alone from a fresh context
     * (what a resumed or a strip render does), give the same bytes. */
    rig whole = rig_open(EDGE_SCENE, 8, 4, 3, 0.1, 0.5);
    rig alone = rig_open(EDGE_SCENE, 8, 4, 3, 0.1, 0.5);
    rig twice = rig_open(EDGE_SCENE, 8, 4, 3, 0.1, 0.5);
    unsigned char *all = render_all(&whole), *again = render_all(&twice), row[24];
    rl_error err;
    ck_assert_int_eq(render_row(alone.ctx, 2, row, &err), 0);
    ck_assert_int_eq(memcmp(row, all + 2 * 24, 24), 0);
    ck_assert_int_eq(memcmp(all, again, 96), 0);
    free(all);
    free(again);
    rig_close(&whole);
    rig_close(&alone);
    rig_close(&twice);
}
END_TEST

/* The grid cache tells the samples of the current row by a stamp, not by
 * clearing: a picture whose stamps run out and start again mid-way (preset
 * near the last one) is the same bytes from the same number of rays; so is
 * one rendered in a different order of rows (no sample of another row is
 * taken for this one's). */
START_TEST(cache_stamps_start_again)
{
    static const int order[] = {5, 6, 7, 2, 3, 4, 0, 1};
    /* the wall in the lower half only: the rows of the upper half are flat
     * (their finer grid points are never traced), those below subdivide */
    static const char corner_scene[] =
        "Box: corners -100 10 -100 -1.6 10.0001 0 texture: color 1 1 1 ambient 1 diffuse 0 phong 0 :end :end "
        "Light: location 0 0 0 :end Camera: location 0 0 0 viewpoint 0 1 0 :end";
    rig plain = rig_open(corner_scene, 8, 8, 3, 0.1, 0.5);
    rig wrapping = rig_open(corner_scene, 8, 8, 3, 0.1, 0.5);
    rig shuffled = rig_open(corner_scene, 8, 8, 3, 0.1, 0.5);
    unsigned char *want, *got, other[8 * 8 * 3];
    render_stats a, b;
    rl_error err;
    int i;
    /* stale samples stamped as row 4 will be after the new start (rows 0
     * to 2 take the last three stamps, row 3 the first): they must not be
     * taken for its */
    for (i = 0; i < (int)(wrapping.ctx->cache_columns * (wrapping.ctx->cells + 1)); i++) {
        wrapping.ctx->cache[i].stamp = 2;
        wrapping.ctx->cache[i].color = rgb_make(1e9, -1e9, 1e9);
    }
    wrapping.ctx->cache_stamp = UINT_MAX - 3;
    want = render_all(&plain);
    got = render_all(&wrapping);
    ck_assert_uint_lt(wrapping.ctx->cache_stamp, 8u); /* it started again */
    ck_assert_int_eq(memcmp(want, got, sizeof other), 0);
    render_ctx_stats(plain.ctx, &a);
    render_ctx_stats(wrapping.ctx, &b);
    ck_assert_uint_eq(a.camera_rays, b.camera_rays);
    for (i = 0; i < 8; i++)
        ck_assert_int_eq(render_row(shuffled.ctx, order[i], other + 24 * order[i], &err), 0);
    ck_assert_int_eq(memcmp(want, other, sizeof other), 0);
    free(want);
    free(got);
    rig_close(&plain);
    rig_close(&wrapping);
    rig_close(&shuffled);
}
END_TEST

START_TEST(corner_difference_sums_channels)
{
    rgb c[4];
    c[0] = rgb_make(0, 0, 0);
    c[1] = rgb_make(0.5, 0, 0);
    c[2] = rgb_make(0, 0.25, 0);
    c[3] = rgb_make(0.1, 0.1, 2.0); /* clamped to 1 */
    ck_assert(fabs(aa_corner_difference(c) - (0.5 + 0.25 + 1.0)) < 1e-15);
    c[3] = rgb_make(0, 0, 0);
    c[1] = c[2] = c[0];
    ck_assert(aa_corner_difference(c) == 0.0);
}
END_TEST

/* --gamma=srgb: the threshold compares the values as written (4.12.7). */
static void rig_use_srgb(rig *r)
{
    rl_error err;
    render_ctx_free(r->ctx);
    r->settings.srgb = 1;
    r->ctx = render_ctx_new(r->scene, &r->settings, &err);
    ck_assert_ptr_nonnull(r->ctx);
}

/* The edge scene's wall in grey `level`, against black. */
static rig rig_open_grey_edge(double level, int srgb)
{
    char text[512];
    rig r;
    snprintf(text, sizeof text,
             "Box: corners -100 10 -100 -1.6 10.0001 100 texture: color %g %g %g ambient 1 diffuse 0 phong 0 :end :end "
             "Light: location 0 0 0 :end Camera: location 0 0 0 viewpoint 0 1 0 :end",
             level, level, level);
    r = rig_open(text, 8, 4, 2, 0.3, 0.0);
    if (srgb)
        rig_use_srgb(&r);
    return r;
}

/* A dark edge: 0.03 against 0 differs by 3 x 0.03 = 0.09 in linear values
 * (no split), by 3 x 0.18975 = 0.569 written as sRGB (split). */
START_TEST(srgb_threshold_sees_dark_edges)
{
    rig r = rig_open_grey_edge(0.03, 0);
    unsigned char *pixels = render_all(&r);
    ck_assert_msg(r.ctx->stats.camera_rays == 45, "linear: %llu rays", r.ctx->stats.camera_rays);
    ck_assert_int_eq(pixels[0], 8); /* 0.03 * 255 = 7.65 */
    free(pixels);
    rig_close(&r);
    r = rig_open_grey_edge(0.03, 1);
    pixels = render_all(&r);
    ck_assert_msg(r.ctx->stats.camera_rays == 45 + 17, "sRGB: %llu rays", r.ctx->stats.camera_rays);
    ck_assert_int_eq(pixels[0], 48); /* 0.18975 * 255 = 48.39 */
    ck_assert_int_eq(pixels[6], 21); /* the split pixel: 0.03 / 4 = 0.0075 -> 20.99 */
    ck_assert_int_eq(pixels[9], 0);
    free(pixels);
    rig_close(&r);
}
END_TEST

/* A bright edge: 0.95 against 0.8 differs by 3 x 0.15 = 0.45 in linear
 * values (split), by 3 x 0.0714 = 0.214 written as sRGB (no split). */
START_TEST(srgb_threshold_ignores_bright_steps)
{
    rig r = rig_open("Box: corners -100 10 -100 -1.6 10.0001 100 texture: color 0.95 0.95 0.95 ambient 1 diffuse 0 "
                     "phong 0 :end :end Light: location 0 0 0 :end Camera: location 0 0 0 viewpoint 0 1 0 :end "
                     "Globals: backgroundcolor 0.8 0.8 0.8 :end",
                     8, 4, 2, 0.3, 0.0);
    unsigned char *pixels = render_all(&r);
    ck_assert_msg(r.ctx->stats.camera_rays == 45 + 17, "linear: %llu rays", r.ctx->stats.camera_rays);
    free(pixels);
    rig_use_srgb(&r);
    pixels = render_all(&r);
    ck_assert_msg(r.ctx->stats.camera_rays == 45, "sRGB: %llu rays", r.ctx->stats.camera_rays);
    ck_assert_int_eq(pixels[0], 249); /* 0.95 */
    ck_assert_int_eq(pixels[9], 231); /* 0.8 */
    free(pixels);
    rig_close(&r);
}
END_TEST

Suite *suite_antialias(void)
{
    Suite *s = suite_create("antialias");
    TCase *tc = tcase_create("antialias");
    tcase_add_test(tc, level_0_one_ray_per_pixel);
    tcase_add_test(tc, flat_image_one_ray_per_corner);
    tcase_add_test(tc, an_edge_subdivides_only_its_squares);
    tcase_add_test(tc, caps_at_threshold_zero);
    tcase_add_test(tc, threshold_three_never_splits);
    tcase_add_test(tc, jitter_zero_is_exact);
    tcase_add_test(tc, jitter_stays_within_its_square);
    tcase_add_test(tc, rows_do_not_depend_on_earlier_rows);
    tcase_add_test(tc, corner_difference_sums_channels);
    tcase_add_test(tc, cache_stamps_start_again);
    tcase_add_test(tc, srgb_threshold_sees_dark_edges);
    tcase_add_test(tc, srgb_threshold_ignores_bright_steps);
    suite_add_tcase(s, tc);
    return s;
}

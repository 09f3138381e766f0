/* Rows rendered apart (render.h): blocks of rows rendered in any order, in
 * one context or each in its own (as worker processes do), give the pixels
 * of a render in turn, and, once the grid-line samples both sides traced
 * are taken off, the same counts row by row. */
#include <stdlib.h>
#include <string.h>

#include "geom/world.h"
#include "raylab/parser.h"
#include "raylab/render.h"
#include "support.h"

/* Anti-aliasing, a soft light, shadows cast by several objects (each
 * light's blocker changes from ray to ray), reflection and refraction. */
#define BUSY_SCENE                                                                                           \
    "Plane: texture: pattern checker colormap 2 0 0.9 0.9 0.9 1 0.2 0.2 0.3 reflect 0.3 0.3 0.3 :end :end "  \
    "Sphere: centre -1.2 0 1 radius 1 texture: color 1 0.3 0.2 reflect 0.5 0.5 0.5 :end :end "             \
    "Sphere: centre 1.2 0.5 1 radius 1 texture: color 0.3 1 0.3 filter 0.6 0.6 0.6 ior 1.3 :end :end "     \
    "Box: corners -0.4 -2.5 0 0.4 -1.7 2.2 texture: color 0.3 0.4 1 :end :end "                            \
    "Light: location 4 -6 8 softness 2 size 1.5 :end Light: location -5 -3 6 :end "                        \
    "Camera: location 0 -7 2.5 viewpoint 0 0 0.8 :end"

/* Nothing but the background: every square is flat. */
#define EMPTY_SCENE "Sphere: centre 0 100 -1000 radius 1 :end Light: :end Camera: location 0 0 0 viewpoint 0 1 0 :end"

enum { WIDTH = 16, HEIGHT = 13, BLOCK = 4 };

typedef struct rows_rendered {
    unsigned char pixels[HEIGHT][WIDTH * 3];
    render_stats counts[HEIGHT];
    /* the top-line samples of each row that traced them itself */
    render_line_sample *top[HEIGHT];
    long top_count[HEIGHT];
    /* which points of each row's bottom line it traced */
    unsigned char *bottom[HEIGHT];
} rows_rendered;

static scene *open_scene(const char *text)
{
    scene *s;
    rl_error err;
    ck_assert_msg(scene_parse_text("t.rl", text, strlen(text), &s, NULL, &err) == 0, "%s", err.message);
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "%s", err.message);
    return s;
}

static render_ctx *open_ctx(const scene *s, int width, int height, int level, int record)
{
    render_settings rs;
    rl_error err;
    render_ctx *ctx;
    render_settings_from_globals(&rs, &s->globals);
    rs.width = width;
    rs.height = height;
    rs.aa_level = level;
    rs.aa_threshold = 0.1;
    rs.aa_jitter = 0.3;
    ctx = render_ctx_new(s, &rs, &err);
    ck_assert_ptr_nonnull(ctx);
    if (record)
        render_ctx_record_top_lines(ctx);
    return ctx;
}

/* Renders row y into r, keeping its counts and its grid lines. */
static void render_one(render_ctx *ctx, int y, rows_rendered *r)
{
    render_stats before, after;
    const render_line_sample *top;
    long columns = render_grid_columns(ctx);
    rl_error err;
    render_ctx_stats(ctx, &before);
    ck_assert_int_eq(render_row(ctx, y, r->pixels[y], &err), 0);
    render_ctx_stats(ctx, &after);
    render_stats_difference(&r->counts[y], &after, &before);
    top = render_row_top_samples(ctx, &r->top_count[y]);
    free(r->top[y]);
    r->top[y] = NULL;
    if (r->top_count[y] > 0) {
        r->top[y] = malloc((size_t)r->top_count[y] * sizeof *top);
        memcpy(r->top[y], top, (size_t)r->top_count[y] * sizeof *top);
    }
    free(r->bottom[y]);
    r->bottom[y] = malloc((size_t)columns + 1);
    render_row_bottom_traced(ctx, r->bottom[y]);
}

static rows_rendered *rows_new(void) { return calloc(1, sizeof(rows_rendered)); }

static void rows_free(rows_rendered *r)
{
    int y;
    for (y = 0; y < HEIGHT; y++) {
        free(r->top[y]);
        free(r->bottom[y]);
    }
    free(r);
}

/* What the parent of the workers does: the first row of each block, which
 * traced its top line itself, gives back the samples the row above traced
 * too. Returns the camera rays taken off. */
static unsigned long long count_as_one_process(rows_rendered *r)
{
    unsigned long long shared_rays = 0;
    int y;
    for (y = BLOCK; y < HEIGHT; y += BLOCK) {
        render_stats shared;
        render_shared_line_counts(r->top[y], r->top_count[y], r->bottom[y - 1], &shared);
        render_stats_difference(&r->counts[y], &r->counts[y], &shared);
        shared_rays += shared.camera_rays;
    }
    return shared_rays;
}

static int same_counts(const render_stats *a, const render_stats *b)
{
    int i;
    if (a->pixels != b->pixels || a->camera_rays != b->camera_rays || a->shadow_rays != b->shadow_rays ||
        a->reflected_rays != b->reflected_rays || a->refracted_rays != b->refracted_rays ||
        a->rays_cut_off != b->rays_cut_off || a->intersection_total != b->intersection_total)
        return 0;
    for (i = 0; i < 16; i++)
        if (a->intersection_tests[i] != b->intersection_tests[i])
            return 0;
    return 1;
}

static void assert_same_rows(const rows_rendered *want, const rows_rendered *got, const char *how)
{
    int y;
    for (y = 0; y < HEIGHT; y++) {
        ck_assert_msg(memcmp(want->pixels[y], got->pixels[y], WIDTH * 3) == 0, "%s: row %d's pixels differ", how, y);
        ck_assert_msg(same_counts(&want->counts[y], &got->counts[y]),
                      "%s: row %d counts %llu camera, %llu shadow rays, %llu tests; in turn %llu, %llu, %llu", how, y,
                      got->counts[y].camera_rays, got->counts[y].shadow_rays, got->counts[y].intersection_total,
                      want->counts[y].camera_rays, want->counts[y].shadow_rays, want->counts[y].intersection_total);
    }
}

static rows_rendered *render_in_turn(const scene *s, int level)
{
    rows_rendered *r = rows_new();
    render_ctx *ctx = open_ctx(s, WIDTH, HEIGHT, level, 0);
    int y;
    for (y = 0; y < HEIGHT; y++)
        render_one(ctx, y, r);
    render_ctx_free(ctx);
    return r;
}

/* Blocks in this order: every block but the first starts after a row that
 * is not the one above it. */
static const int shuffled[] = {2, 0, 3, 1};

START_TEST(blocks_out_of_order_in_one_context)
{
    int level = _i;
    scene *s = open_scene(BUSY_SCENE);
    rows_rendered *want = render_in_turn(s, level), *got = rows_new();
    render_ctx *ctx = open_ctx(s, WIDTH, HEIGHT, level, 1);
    unsigned long long shared;
    size_t b;
    int y, differs = 0;
    for (b = 0; b < sizeof shuffled / sizeof shuffled[0]; b++)
        for (y = shuffled[b] * BLOCK; y < (shuffled[b] + 1) * BLOCK && y < HEIGHT; y++)
            render_one(ctx, y, got);
    for (y = BLOCK; y < HEIGHT; y += BLOCK)
        differs += !same_counts(&want->counts[y], &got->counts[y]);
    shared = count_as_one_process(got);
    assert_same_rows(want, got, "blocks out of order");
    if (level > 0) {
        /* the test has teeth: the first rows of blocks traced more until
         * the shared samples were taken off; at least the pixel corners of
         * each of the lines between blocks were shared */
        ck_assert_int_eq(differs, HEIGHT / BLOCK);
        ck_assert_msg(shared >= (HEIGHT / BLOCK) * (WIDTH + 1), "%llu shared camera rays", shared);
    } else {
        ck_assert_int_eq(render_grid_columns(ctx), 0);
        ck_assert_uint_eq(shared, 0);
    }
    render_ctx_free(ctx);
    rows_free(want);
    rows_free(got);
    scene_free(s);
}
END_TEST

START_TEST(each_block_in_its_own_context)
{
    int level = _i;
    scene *s = open_scene(BUSY_SCENE);
    rows_rendered *want = render_in_turn(s, level), *got = rows_new();
    int b, y;
    for (b = (HEIGHT + BLOCK - 1) / BLOCK - 1; b >= 0; b--) {
        render_ctx *ctx = open_ctx(s, WIDTH, HEIGHT, level, 1);
        for (y = b * BLOCK; y < (b + 1) * BLOCK && y < HEIGHT; y++)
            render_one(ctx, y, got);
        render_ctx_free(ctx);
    }
    count_as_one_process(got);
    assert_same_rows(want, got, "a context a block");
    rows_free(want);
    rows_free(got);
    scene_free(s);
}
END_TEST

/* A flat 8 x 4 picture at level 2 traces its (8 + 1) x (4 + 1) corners in
 * turn; rows 2-3 and then rows 0-1 in another context trace 27 + 27, and
 * the 9 corners of the line between rows 1 and 2 are shared. */
START_TEST(shared_corners_counted_once)
{
    scene *s = open_scene(EMPTY_SCENE);
    render_ctx *lower = open_ctx(s, 8, 4, 2, 1), *upper = open_ctx(s, 8, 4, 2, 1);
    unsigned char row[8 * 3], bottom[17];
    const render_line_sample *top;
    render_stats counts, shared;
    long top_count, i;
    rl_error err;
    ck_assert_int_eq(render_grid_columns(lower), 17);
    ck_assert_int_eq(render_row(lower, 2, row, &err), 0);
    top = render_row_top_samples(lower, &top_count);
    ck_assert_int_eq(top_count, 9); /* the corners of the line at y = 2 */
    for (i = 0; i < top_count; i++) {
        ck_assert_int_eq(top[i].column, 2 * i);
        ck_assert_uint_eq(top[i].counts.camera_rays, 1);
    }
    ck_assert_int_eq(render_row(lower, 3, row, &err), 0);
    (void)render_row_top_samples(lower, &top_count);
    ck_assert_int_eq(top_count, 0); /* the row above came just before */
    ck_assert_int_eq(render_row(upper, 0, row, &err), 0);
    ck_assert_int_eq(render_row(upper, 1, row, &err), 0);
    render_row_bottom_traced(upper, bottom);
    for (i = 0; i < 17; i++)
        ck_assert_int_eq(bottom[i], i % 2 == 0);
    render_ctx_stats(lower, &counts);
    ck_assert_uint_eq(counts.camera_rays, 27);
    render_ctx_stats(upper, &counts);
    ck_assert_uint_eq(counts.camera_rays, 27);
    /* row 2 again, afresh, to take its shared samples off */
    render_ctx_free(lower);
    lower = open_ctx(s, 8, 4, 2, 1);
    ck_assert_int_eq(render_row(lower, 2, row, &err), 0);
    top = render_row_top_samples(lower, &top_count);
    render_shared_line_counts(top, top_count, bottom, &shared);
    ck_assert_uint_eq(shared.camera_rays, 9);
    ck_assert_uint_eq(shared.pixels, 0);
    render_ctx_free(lower);
    render_ctx_free(upper);
    scene_free(s);
}
END_TEST

/* Without render_ctx_record_top_lines a context lists nothing. */
START_TEST(nothing_recorded_unless_asked)
{
    scene *s = open_scene(EMPTY_SCENE);
    render_ctx *ctx = open_ctx(s, 8, 4, 3, 0);
    unsigned char row[8 * 3];
    long count = -1;
    rl_error err;
    ck_assert_int_eq(render_row(ctx, 2, row, &err), 0);
    (void)render_row_top_samples(ctx, &count);
    ck_assert_int_eq(count, 0);
    render_ctx_free(ctx);
    scene_free(s);
}
END_TEST

Suite *suite_rows_apart(void)
{
    Suite *s = suite_create("rows_apart");
    TCase *tc = tcase_create("rows_apart");
    tcase_add_loop_test(tc, blocks_out_of_order_in_one_context, 0, 5);
    tcase_add_loop_test(tc, each_block_in_its_own_context, 0, 5);
    tcase_add_test(tc, shared_corners_counted_once);
    tcase_add_test(tc, nothing_recorded_unless_asked);
    suite_add_tcase(s, tc);
    return s;
}

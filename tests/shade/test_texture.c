/* 4.4 textures: the defaults, deep copies, texture_color_at (the
 * texture's transforms, turbulence, image or pattern and colormap) and the
 * uniform colour texture_prepare caches. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raylab/texture.h"
#include "support.h"

#define ck_assert_rgb_near(c, er, eg, eb, tol, what)                                                           \
    do {                                                                                                        \
        rgb c_ = (c);                                                                                           \
        ck_assert_msg(fabs(c_.r - (er)) <= (tol) && fabs(c_.g - (eg)) <= (tol) && fabs(c_.b - (eb)) <= (tol), \
                      "%s: got (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", what, c_.r, c_.g, c_.b,  \
                      (double)(er), (double)(eg), (double)(eb));                                                \
    } while (0)

/* 2x2, rows top first: red green / blue white. */
static unsigned char quad_pixels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
static const raster quad = {2, 2, quad_pixels};

/* 4.4.3.1's example: blue at 0, green at 1. */
static void set_blue_green_checker(texture *t)
{
    static const colormap_entry two[2] = {{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}};
    ck_assert_int_eq(colormap_set(&t->map, two, 2), 0);
    t->pattern = PATTERN_CHECKER;
}

static void attach_quad(texture *t, int tile)
{
    t->image = malloc(sizeof *t->image);
    ck_assert_ptr_nonnull(t->image);
    image_map_init(t->image);
    t->image->image = &quad;
    t->image->tile = tile;
}

START_TEST(defaults_are_those_of_the_spec)
{
    texture t;
    ck_assert_int_eq(texture_init_default(&t), 0);
    ck_assert_int_eq(t.pattern, PATTERN_NONE);
    ck_assert(rgb_is_black(t.reflect) && rgb_is_black(t.filter));
    ck_assert(t.diffuse == 0.8 && t.ambient == 0.2 && t.phong == 0.3 && t.phongsize == 10.0);
    ck_assert(t.ior == 1.0 && t.turbulence == 0.0);
    ck_assert_int_eq(t.warp.count, 0);
    ck_assert(t.image == NULL);
    /* 4.4.2: "the default colormap has two entries: the first is red and
     * the second is black" (red being the default colour 1 0.3 0) */
    ck_assert_int_eq(t.map.count, 2);
    ck_assert_rgb_near(colormap_lookup(&t.map, 0.0), 1.0, 0.3, 0.0, 0.0, "default map at 0");
    ck_assert_rgb_near(colormap_lookup(&t.map, 1.0), 0.0, 0.0, 0.0, 0.0, "default map at 1");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.7, -3.2, 9)), 1.0, 0.3, 0.0, 0.0, "default texture");
    texture_free(&t);
}
END_TEST

START_TEST(pattern_selects_from_the_colormap)
{
    texture t;
    ck_assert_int_eq(texture_init_default(&t), 0);
    set_blue_green_checker(&t);
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.5, 0.5, 0.5)), 0, 0, 1, 0.0, "checker at (0.5,0.5,0.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.5, 0.5, 0.5)), 0, 1, 0, 0.0, "checker at (1.5,0.5,0.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(-0.5, 0.5, 0.0)), 0, 1, 0, 0.0, "checker at (-0.5,0.5,0)");
    texture_free(&t);
}
END_TEST

/* 4.6: `scale 2 2 2` inside the texture makes the pattern twice as large. */
START_TEST(texture_transform_applies_to_the_pattern)
{
    texture t;
    xform s = xform_scale(vec3_make(2, 2, 2));
    ck_assert_int_eq(texture_init_default(&t), 0);
    set_blue_green_checker(&t);
    ck_assert_int_eq(warp_append_affine(&t.warp, &s), 0);
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.5, 0.5, 0.5)), 0, 0, 1, 0.0, "scaled checker at 1.5");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(2.5, 0.5, 0.5)), 0, 1, 0, 0.0, "scaled checker at 2.5");
    texture_free(&t);
}
END_TEST

/* The stability requirement, through the whole texture: a checkered plane
 * at z = +0 or -0 is a clean chessboard. */
START_TEST(checker_plane_is_stable)
{
    texture t;
    int i, j;
    ck_assert_int_eq(texture_init_default(&t), 0);
    set_blue_green_checker(&t);
    for (i = -40; i < 40; i++) {
        for (j = -40; j < 40; j++) {
            double x = i * 0.25 + 0.125 * (i % 3), y = j * 0.25;
            rgb a = texture_color_at(&t, vec3_make(x, y, 0.0));
            rgb b = texture_color_at(&t, vec3_make(x, y, -0.0));
            int odd = (int)(((long)floor(x) + (long)floor(y)) & 1L);
            ck_assert_msg(a.g == (double)odd && a.b == (double)!odd && b.g == a.g && b.b == a.b,
                          "checker plane at (%g, %g)", x, y);
        }
    }
    texture_free(&t);
}
END_TEST

/* Turbulence distorts the pattern; 0 leaves it alone. */
START_TEST(turbulence_distorts_the_pattern)
{
    texture t;
    int i, changed = 0;
    ck_assert_int_eq(texture_init_default(&t), 0);
    t.pattern = PATTERN_GRADIENT;
    for (i = 0; i < 200; i++) {
        vec3 p = vec3_make(i * 0.13, i * -0.07, i * 0.011);
        rgb plain = texture_color_at(&t, p), expected = colormap_lookup(&t.map, pattern_value(PATTERN_GRADIENT, p));
        ck_assert(plain.r == expected.r && plain.g == expected.g && plain.b == expected.b);
    }
    t.turbulence = 0.3;
    for (i = 0; i < 200; i++) {
        vec3 p = vec3_make(i * 0.13, i * -0.07, i * 0.011);
        rgb turbulent = texture_color_at(&t, p);
        rgb expected = colormap_lookup(&t.map, pattern_value(PATTERN_GRADIENT, turbulence_displace(p, 0.3)));
        ck_assert_rgb_near(turbulent, expected.r, expected.g, expected.b, 0.0, "turbulent gradient");
        if (fabs(turbulent.r - colormap_lookup(&t.map, pattern_value(PATTERN_GRADIENT, p)).r) > 0.01)
            changed++;
    }
    ck_assert_msg(changed > 100, "turbulence changed only %d of 200 colours", changed);
    texture_free(&t);
}
END_TEST

/* 4.4.11.5: under notile, the colormap and pattern show outside the
 * image; with tile the image is everywhere. */
START_TEST(image_with_pattern_fall_back)
{
    static const colormap_entry black_white[2] = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
    texture t;
    ck_assert_int_eq(texture_init_default(&t), 0);
    ck_assert_int_eq(colormap_set(&t.map, black_white, 2), 0);
    t.pattern = PATTERN_CHECKER;
    attach_quad(&t, 0);
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.25, 0.25, 0.5)), 0, 0, 1, 0.0, "image at (0.25, 0.25)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.75, 0.75, 0.5)), 0, 1, 0, 0.0, "image at (0.75, 0.75)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.5, 0.5, 0.5)), 1, 1, 1, 0.0, "checker at (1.5, 0.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(-0.5, -0.5, 0.5)), 0, 0, 0, 0.0, "checker at (-0.5, -0.5)");
    t.image->tile = 1;
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.25, 0.25, 0.5)), 0, 0, 1, 0.0, "tiled image at (1.25, 0.25)");
    texture_free(&t);
    ck_assert(t.image == NULL);
}
END_TEST

/* 4.4.11: "If the texture is transformed, the image too will be
 * transformed"; the image's own transforms come after. */
START_TEST(texture_and_image_transforms)
{
    texture t;
    xform s = xform_scale(vec3_make(2, 2, 2)), m = xform_move(vec3_make(0.5, 0, 0));
    ck_assert_int_eq(texture_init_default(&t), 0);
    attach_quad(&t, 0);
    ck_assert_int_eq(warp_append_affine(&t.warp, &s), 0);
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.5, 0.5, 0)), 0, 0, 1, 0.0, "scaled image at (0.5, 0.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.5, 1.5, 0)), 0, 1, 0, 0.0, "scaled image at (1.5, 1.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(2.5, 0.5, 0)), 1, 0.3, 0, 0.0, "outside the scaled image");
    /* the image moved by 0.5 in its own space: texture point (0.75, 0.25)
     * is image point (0.25, 0.25), blue */
    ck_assert_int_eq(warp_append_affine(&t.image->warp, &m), 0);
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(1.5, 0.5, 0)), 0, 0, 1, 0.0, "moved image at (1.5, 0.5)");
    ck_assert_rgb_near(texture_color_at(&t, vec3_make(0.5, 0.5, 0)), 1, 0.3, 0, 0.0, "moved image at (0.5, 0.5)");
    texture_free(&t);
}
END_TEST

START_TEST(copy_is_deep_but_shares_the_raster)
{
    texture t, c;
    xform s = xform_scale(vec3_make(2, 2, 2));
    ck_assert_int_eq(texture_init_default(&t), 0);
    set_blue_green_checker(&t);
    t.phong = 0.9;
    ck_assert_int_eq(warp_append_affine(&t.warp, &s), 0);
    attach_quad(&t, 0);
    ck_assert_int_eq(warp_append_twist(&t.image->warp, 3.0), 0);
    ck_assert_int_eq(texture_copy(&c, &t), 0);
    ck_assert(c.phong == 0.9 && c.pattern == PATTERN_CHECKER);
    ck_assert_ptr_ne(c.map.entries, t.map.entries);
    ck_assert_ptr_ne(c.warp.steps, t.warp.steps);
    ck_assert_ptr_nonnull(c.image);
    ck_assert_ptr_ne(c.image, t.image);
    ck_assert_ptr_ne(c.image->warp.steps, t.image->warp.steps);
    ck_assert_ptr_eq(c.image->image, &quad);
    ck_assert_int_eq(c.image->warp.count, 1);
    texture_free(&t);
    ck_assert_rgb_near(texture_color_at(&c, vec3_make(0.5, 0.5, 0)), 0, 0, 1, 0.0, "copy after the source was freed");
    ck_assert_rgb_near(texture_color_at(&c, vec3_make(2.5, 0.5, 0.5)), 0, 1, 0, 0.0, "copy's checker");
    texture_free(&c);
}
END_TEST

START_TEST(copy_without_image)
{
    texture t, c;
    ck_assert_int_eq(texture_init_default(&t), 0);
    ck_assert_int_eq(texture_copy(&c, &t), 0);
    ck_assert(c.image == NULL);
    ck_assert_int_eq(c.map.count, 2);
    texture_free(&t);
    texture_free(&c);
}
END_TEST

/* texture_prepare caches texture_uniform_color's bits for a texture of one
 * colour (a -0 in the colormap included), nothing for a pattern or
 * an image; a copy starts unprepared. */
START_TEST(prepare_caches_the_uniform_colour)
{
    static const colormap_entry signed_zero[2] = {{0.0, {-0.0, 0.25, 1.0 / 3.0}}, {1.0, {0, 1, 0}}};
    texture t, c;
    rgb want;
    ck_assert_int_eq(texture_init_default(&t), 0);
    ck_assert_int_eq(t.prepared_uniform, 0);
    ck_assert_int_eq(colormap_set(&t.map, signed_zero, 2), 0);
    texture_prepare(&t);
    want = texture_uniform_color(&t);
    ck_assert_int_eq(t.prepared_uniform, 1);
    ck_assert(memcmp(&t.prepared_color, &want, sizeof want) == 0);
    ck_assert(t.prepared_color.g == 0.25 && t.prepared_color.b == 1.0 / 3.0);
    ck_assert_int_eq(texture_copy(&c, &t), 0);
    ck_assert_int_eq(c.prepared_uniform, 0);
    ck_assert_int_eq(c.prepared, 0);
    texture_free(&c);
    set_blue_green_checker(&t);
    texture_prepare(&t);
    ck_assert_int_eq(t.prepared_uniform, 0);
    t.pattern = PATTERN_NONE;
    attach_quad(&t, 1);
    texture_prepare(&t);
    ck_assert_int_eq(t.prepared_uniform, 0);
    free(t.image);
    t.image = NULL;
    texture_free(&t);
}
END_TEST

/* What the tracer reads at every hit (4.4.4, 4.4.8, 4.4.9): whether the
 * texture reflects and filters, from the cache once prepared (a change
 * after that shows once prepared again), and the exponent's whole part. */
START_TEST(prepare_caches_what_every_hit_reads)
{
    texture t;
    ck_assert_int_eq(texture_init_default(&t), 0);
    ck_assert_int_eq(t.prepared, 0);
    ck_assert(!texture_reflects(&t) && !texture_filters(&t));
    t.reflect = rgb_make(0, 0, 0.25);
    ck_assert(texture_reflects(&t) && !texture_filters(&t)); /* unprepared: from the fields */
    texture_prepare(&t);
    ck_assert_int_eq(t.prepared, 1);
    ck_assert(texture_reflects(&t) && !texture_filters(&t));
    ck_assert_int_eq(t.prepared_power, 10);
    t.filter = rgb_make(-0.0, 0.0, 0.0); /* black: -0 is 0 */
    t.phongsize = 2.5;
    texture_prepare(&t);
    ck_assert(!texture_filters(&t));
    ck_assert_int_eq(t.prepared_power, -1);
    t.filter = rgb_make(0.5, 0, 0);
    t.reflect = rgb_make(0, 0, 0);
    ck_assert(texture_reflects(&t)); /* the cache, until prepared again */
    texture_prepare(&t);
    ck_assert(!texture_reflects(&t) && texture_filters(&t));
    ck_assert_int_eq(highlight_whole_power(0.0), 0);
    ck_assert_int_eq(highlight_whole_power(4096.0), 4096);
    ck_assert_int_eq(highlight_whole_power(4097.0), -1);
    ck_assert_int_eq(highlight_whole_power(-1.0), -1);
    ck_assert_int_eq(highlight_whole_power(NAN), -1);
    ck_assert_int_eq(highlight_whole_power(INFINITY), -1);
    texture_free(&t);
}
END_TEST

Suite *suite_texture(void)
{
    Suite *s = suite_create("texture");
    TCase *tc = tcase_create("texture");
    tcase_add_test(tc, defaults_are_those_of_the_spec);
    tcase_add_test(tc, pattern_selects_from_the_colormap);
    tcase_add_test(tc, texture_transform_applies_to_the_pattern);
    tcase_add_test(tc, checker_plane_is_stable);
    tcase_add_test(tc, turbulence_distorts_the_pattern);
    tcase_add_test(tc, image_with_pattern_fall_back);
    tcase_add_test(tc, texture_and_image_transforms);
    tcase_add_test(tc, copy_is_deep_but_shares_the_raster);
    tcase_add_test(tc, copy_without_image);
    tcase_add_test(tc, prepare_caches_the_uniform_colour);
    tcase_add_test(tc, prepare_caches_what_every_hit_reads);
    suite_add_tcase(s, tc);
    return s;
}

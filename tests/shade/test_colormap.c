/* 4.4.2 colormaps: interpolation, hard steps, clamping, the two-entry map
 * that `color` makes, copies. */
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

/* The rainbow of 4.4.2. */
static const colormap_entry rainbow_entries[7] = {
    {0.0, {0.4, 0.0, 0.7}}, {0.3, {0.0, 0.0, 0.9}}, {0.4, {0.0, 0.4, 1.0}}, {0.6, {0.0, 1.0, 0.0}},
    {0.75, {1.0, 1.0, 0.0}}, {0.9, {1.0, 0.0, 0.0}}, {1.0, {0.4, 0.0, 0.0}}};

typedef struct lookup_case {
    double index;
    rgb expected;
} lookup_case;

static const lookup_case rainbow_cases[] = {
    /* at the entries */
    {0.0, {0.4, 0.0, 0.7}}, {0.3, {0.0, 0.0, 0.9}}, {0.4, {0.0, 0.4, 1.0}}, {0.6, {0.0, 1.0, 0.0}},
    {0.75, {1.0, 1.0, 0.0}}, {0.9, {1.0, 0.0, 0.0}}, {1.0, {0.4, 0.0, 0.0}},
    /* half-way between neighbours */
    {0.15, {0.2, 0.0, 0.8}}, {0.35, {0.0, 0.2, 0.95}}, {0.5, {0.0, 0.7, 0.5}}, {0.675, {0.5, 1.0, 0.0}},
    {0.825, {1.0, 0.5, 0.0}}, {0.95, {0.7, 0.0, 0.0}},
    /* a quarter of the way */
    {0.45, {0.0, 0.55, 0.75}}, {0.075, {0.3, 0.0, 0.75}},
    /* clamped to 0..1 */
    {-0.5, {0.4, 0.0, 0.7}}, {-1e300, {0.4, 0.0, 0.7}}, {1.5, {0.4, 0.0, 0.0}}, {1e300, {0.4, 0.0, 0.0}}};

static colormap rainbow(void)
{
    colormap m = {NULL, 0};
    ck_assert_int_eq(colormap_set(&m, rainbow_entries, 7), 0);
    return m;
}

START_TEST(rainbow_interpolates_between_neighbours)
{
    colormap m = rainbow();
    const lookup_case *c = &rainbow_cases[_i];
    char what[64];
    snprintf(what, sizeof what, "rainbow at %g", c->index);
    ck_assert_rgb_near(colormap_lookup(&m, c->index), c->expected.r, c->expected.g, c->expected.b, 1e-12, what);
    colormap_free(&m);
}
END_TEST

START_TEST(nan_index_counts_as_zero)
{
    colormap m = rainbow();
    ck_assert_rgb_near(colormap_lookup(&m, NAN), 0.4, 0.0, 0.7, 0.0, "rainbow at NaN");
    colormap_free(&m);
}
END_TEST

START_TEST(color_makes_two_entries_to_black)
{
    colormap m = {NULL, 0};
    ck_assert_int_eq(colormap_set_single(&m, rgb_make(0.2, 0.4, 0.6)), 0);
    ck_assert_int_eq(m.count, 2);
    ck_assert(m.entries[0].position == 0.0 && m.entries[1].position == 1.0);
    ck_assert_rgb_near(colormap_lookup(&m, 0.0), 0.2, 0.4, 0.6, 0.0, "single at 0");
    ck_assert_rgb_near(colormap_lookup(&m, 1.0), 0.0, 0.0, 0.0, 0.0, "single at 1");
    ck_assert_rgb_near(colormap_lookup(&m, 0.5), 0.1, 0.2, 0.3, 1e-15, "single at 0.5");
    ck_assert_rgb_near(colormap_lookup(&m, 0.75), 0.05, 0.1, 0.15, 1e-15, "single at 0.75");
    /* Setting it again replaces the map, it does not grow it. */
    ck_assert_int_eq(colormap_set_single(&m, rgb_make(1.0, 1.0, 1.0)), 0);
    ck_assert_int_eq(m.count, 2);
    ck_assert_rgb_near(colormap_lookup(&m, 0.0), 1.0, 1.0, 1.0, 0.0, "replaced single at 0");
    colormap_free(&m);
    ck_assert(m.entries == NULL && m.count == 0);
}
END_TEST

/* A map replaced by as many entries is written in place (the same
 * memory), by another count in new memory; either way it holds exactly
 * the new entries, even when they are read from the map itself. */
START_TEST(replacing_keeps_only_the_new_entries)
{
    static const colormap_entry three[3] = {{0.0, {1, 0, 0}}, {0.25, {0, 1, 0}}, {1.0, {0, 0, 1}}};
    static const colormap_entry other[3] = {{0.0, {0, 0, 0}}, {0.75, {1, 1, 1}}, {1.0, {0.5, 0.5, 0.5}}};
    colormap m = {NULL, 0};
    const colormap_entry *memory;
    ck_assert_int_eq(colormap_set(&m, three, 3), 0);
    memory = m.entries;
    ck_assert_int_eq(colormap_set(&m, other, 3), 0);
    ck_assert_ptr_eq(m.entries, memory);
    ck_assert_int_eq(m.count, 3);
    ck_assert(memcmp(m.entries, other, sizeof other) == 0);
    ck_assert_int_eq(colormap_set(&m, m.entries, 3), 0); /* from itself */
    ck_assert(memcmp(m.entries, other, sizeof other) == 0);
    ck_assert_int_eq(colormap_set_single(&m, rgb_make(0.2, 0.4, 0.6)), 0);
    ck_assert_int_eq(m.count, 2);
    ck_assert_rgb_near(colormap_lookup(&m, 0.5), 0.1, 0.2, 0.3, 1e-15, "two entries after three");
    colormap_free(&m);
}
END_TEST

/* Equal positions make a hard step; at the step the later entry wins. */
START_TEST(equal_positions_make_a_hard_step)
{
    static const colormap_entry step[4] = {
        {0.0, {1, 0, 0}}, {0.5, {1, 0, 0}}, {0.5, {0, 0, 1}}, {1.0, {0, 0, 1}}};
    colormap m = {NULL, 0};
    ck_assert_int_eq(colormap_set(&m, step, 4), 0);
    ck_assert_rgb_near(colormap_lookup(&m, 0.25), 1, 0, 0, 0.0, "step at 0.25");
    ck_assert_rgb_near(colormap_lookup(&m, 0.4999999), 1, 0, 0, 0.0, "step just below 0.5");
    ck_assert_rgb_near(colormap_lookup(&m, 0.5), 0, 0, 1, 0.0, "step at 0.5");
    ck_assert_rgb_near(colormap_lookup(&m, 0.75), 0, 0, 1, 0.0, "step at 0.75");
    colormap_free(&m);
}
END_TEST

/* The spec's ten-entry limit is gone: a 101-entry grey ramp. */
START_TEST(no_fixed_limit_on_entries)
{
    colormap_entry ramp[101];
    colormap m = {NULL, 0};
    int i;
    for (i = 0; i <= 100; i++) {
        ramp[i].position = i / 100.0;
        ramp[i].color = rgb_make(i / 100.0, 1.0 - i / 100.0, 0.5);
    }
    ck_assert_int_eq(colormap_set(&m, ramp, 101), 0);
    for (i = 0; i <= 1000; i++) {
        double x = i / 1000.0;
        char what[64];
        snprintf(what, sizeof what, "ramp at %g", x);
        ck_assert_rgb_near(colormap_lookup(&m, x), x, 1.0 - x, 0.5, 1e-12, what);
    }
    colormap_free(&m);
}
END_TEST

/* A map that does not reach 0 or 1 holds its end colours. */
START_TEST(ends_hold_outside_the_entries)
{
    static const colormap_entry inner[2] = {{0.2, {1, 0, 0}}, {0.8, {0, 1, 0}}};
    colormap m = {NULL, 0}, empty = {NULL, 0};
    ck_assert_int_eq(colormap_set(&m, inner, 2), 0);
    ck_assert_rgb_near(colormap_lookup(&m, 0.1), 1, 0, 0, 0.0, "inner at 0.1");
    ck_assert_rgb_near(colormap_lookup(&m, 0.5), 0.5, 0.5, 0, 1e-15, "inner at 0.5");
    ck_assert_rgb_near(colormap_lookup(&m, 0.9), 0, 1, 0, 0.0, "inner at 0.9");
    ck_assert_rgb_near(colormap_lookup(&empty, 0.5), 0, 0, 0, 0.0, "empty map");
    colormap_free(&m);
}
END_TEST

START_TEST(copy_is_deep)
{
    colormap src = rainbow(), dst;
    ck_assert_int_eq(colormap_copy(&dst, &src), 0);
    ck_assert_int_eq(dst.count, 7);
    ck_assert_ptr_ne(dst.entries, src.entries);
    src.entries[3].color = rgb_make(9, 9, 9);
    ck_assert_rgb_near(colormap_lookup(&dst, 0.6), 0.0, 1.0, 0.0, 0.0, "copy after the source changed");
    colormap_free(&src);
    ck_assert_rgb_near(colormap_lookup(&dst, 0.5), 0.0, 0.7, 0.5, 1e-12, "copy after the source was freed");
    colormap_free(&dst);
}
END_TEST

Suite *suite_colormap(void)
{
    Suite *s = suite_create("colormap");
    TCase *tc = tcase_create("colormap");
    tcase_add_loop_test(tc, rainbow_interpolates_between_neighbours, 0,
                        (int)(sizeof rainbow_cases / sizeof rainbow_cases[0]));
    tcase_add_test(tc, nan_index_counts_as_zero);
    tcase_add_test(tc, color_makes_two_entries_to_black);
    tcase_add_test(tc, replacing_keeps_only_the_new_entries);
    tcase_add_test(tc, equal_positions_make_a_hard_step);
    tcase_add_test(tc, no_fixed_limit_on_entries);
    tcase_add_test(tc, ends_hold_outside_the_entries);
    tcase_add_test(tc, copy_is_deep);
    suite_add_tcase(s, tc);
    return s;
}

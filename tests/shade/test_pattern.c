/* 4.4.3 patterns at known points, their periods, ranges, and the
 * stability of boundaries at exact coordinates. */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "raylab/texture.h"
#include "support.h"

typedef struct pattern_case {
    pattern_kind kind;
    vec3 p;
    double expected;
    double tolerance;
} pattern_case;

static const pattern_case known_values[] = {
    /* 4.4.3.1 checker: the parity of floor(x) + floor(y) + floor(z). */
    {PATTERN_CHECKER, {0.5, 0.5, 0.5}, 0.0, 0.0},
    {PATTERN_CHECKER, {1.5, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {0.5, 1.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {0.5, 0.5, 1.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {1.5, 1.5, 0.5}, 0.0, 0.0},
    {PATTERN_CHECKER, {-0.5, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {-0.5, -0.5, 0.5}, 0.0, 0.0},
    {PATTERN_CHECKER, {-0.5, -0.5, -0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {-1.5, 0.5, 0.5}, 0.0, 0.0},
    {PATTERN_CHECKER, {-2.5, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {2.5, 3.5, -0.25}, 0.0, 0.0},
    {PATTERN_CHECKER, {-1e-300, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {-1.0, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {1e17, 0.5, 0.5}, 0.0, 0.0},
    {PATTERN_CHECKER, {3000000000000001.0, 0.5, 0.5}, 1.0, 0.0},
    {PATTERN_CHECKER, {-3000000000000001.0, 0.5, 0.5}, 1.0, 0.0},
    /* 4.4.3.2 circles: frac(distance from the origin). */
    {PATTERN_CIRCLES, {0.5, 0.0, 0.0}, 0.5, 0.0},
    {PATTERN_CIRCLES, {0.0, -1.25, 0.0}, 0.25, 0.0},
    {PATTERN_CIRCLES, {0.0, 0.0, 2.75}, 0.75, 0.0},
    {PATTERN_CIRCLES, {1.5, 2.0, 6.0}, 0.5, 0.0},
    {PATTERN_CIRCLES, {0.0, 0.0, 0.0}, 0.0, 0.0},
    {PATTERN_CIRCLES, {3.0, 4.0, 0.0}, 0.0, 0.0},
    /* 4.4.3.3 rings: frac(distance from the z axis), whatever z. */
    {PATTERN_RINGS, {1.5, 2.0, 0.0}, 0.5, 0.0},
    {PATTERN_RINGS, {1.5, 2.0, 7.3}, 0.5, 0.0},
    {PATTERN_RINGS, {-1.5, -2.0, -100.0}, 0.5, 0.0},
    {PATTERN_RINGS, {0.0, 0.25, 5.0}, 0.25, 0.0},
    {PATTERN_RINGS, {3.0, 4.0, 0.5}, 0.0, 0.0},
    /* 4.4.3.5 gradient: frac(z). */
    {PATTERN_GRADIENT, {0.0, 0.0, 0.25}, 0.25, 0.0},
    {PATTERN_GRADIENT, {9.0, -3.0, 1.25}, 0.25, 0.0},
    {PATTERN_GRADIENT, {0.0, 0.0, -0.75}, 0.25, 0.0},
    {PATTERN_GRADIENT, {0.0, 0.0, 2.0}, 0.0, 0.0},
    {PATTERN_GRADIENT, {0.0, 0.0, -0.0}, 0.0, 0.0},
    {PATTERN_GRADIENT, {0.0, 0.0, 0.999}, 0.999, 1e-15},
    /* 4.4.3.12 angular: turns from +x counter-clockwise. */
    {PATTERN_ANGULAR, {1.0, 0.0, 0.0}, 0.0, 0.0},
    {PATTERN_ANGULAR, {1.0, -0.0, 0.0}, 0.0, 0.0},
    {PATTERN_ANGULAR, {1.0, 1.0, 3.0}, 0.125, 1e-15},
    {PATTERN_ANGULAR, {0.0, 2.0, 0.0}, 0.25, 1e-15},
    {PATTERN_ANGULAR, {-1.0, 0.0, 0.0}, 0.5, 1e-15},
    {PATTERN_ANGULAR, {-1.0, -0.0, 0.0}, 0.5, 1e-15},
    {PATTERN_ANGULAR, {0.0, -3.0, -2.0}, 0.75, 1e-15},
    {PATTERN_ANGULAR, {1.0, -1.0, 0.0}, 0.875, 1e-15},
    {PATTERN_ANGULAR, {1.0, -1e-9, 0.0}, 1.0, 1e-9},
    {PATTERN_ANGULAR, {0.0, 0.0, 5.0}, 0.0, 0.0},
    /* 4.4.3.4 spots: centres at integer points, radius 0.5. */
    {PATTERN_SPOTS, {0.0, 0.0, 0.0}, 0.0, 0.0},
    {PATTERN_SPOTS, {3.0, -2.0, 7.0}, 0.0, 0.0},
    {PATTERN_SPOTS, {0.25, 0.0, 0.0}, 0.5, 0.0},
    {PATTERN_SPOTS, {0.75, 0.0, 0.0}, 0.5, 0.0},
    {PATTERN_SPOTS, {-0.25, 5.0, 0.0}, 0.5, 0.0},
    {PATTERN_SPOTS, {0.1, 0.2, -0.2}, 0.6, 1e-14},
    {PATTERN_SPOTS, {0.5, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_SPOTS, {0.4, 0.4, 0.0}, 1.0, 0.0},
    {PATTERN_SPOTS, {0.5, 0.5, 0.5}, 1.0, 0.0},
    /* 4.4.3.6 squares: Chebyshev distance from the cell centre. */
    {PATTERN_SQUARES, {0.0, 0.0, 0.0}, 0.0, 0.0},
    {PATTERN_SQUARES, {0.25, 0.1, -0.2}, 0.5, 0.0},
    {PATTERN_SQUARES, {-0.3, 2.1, 3.0}, 0.6, 1e-14},
    {PATTERN_SQUARES, {0.49, 0.49, 0.49}, 0.98, 1e-15},
    {PATTERN_SQUARES, {0.5, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_SQUARES, {0.0, 0.0, 0.5}, 1.0, 0.0},
    {PATTERN_SQUARES, {0.5, 0.5, 0.5}, 1.0, 0.0},
    /* 4.4.3.10 mandel: inside the set 1; escaping at iteration n, (n-1)/100. */
    {PATTERN_MANDEL, {0.0, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_MANDEL, {-1.0, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_MANDEL, {-2.0, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_MANDEL, {0.25, 0.0, 0.0}, 1.0, 0.0},
    {PATTERN_MANDEL, {0.0, 1.0, 0.0}, 1.0, 0.0},
    {PATTERN_MANDEL, {2.0, 2.0, 0.0}, 0.0, 0.0},
    {PATTERN_MANDEL, {1.0, 0.0, 0.0}, 0.02, 0.0},
    {PATTERN_MANDEL, {0.5, 0.0, 0.0}, 0.04, 0.0},
    {PATTERN_MANDEL, {0.5, 0.0, -12.0}, 0.04, 0.0},
    /* 4.4.3.11 wood: on +x at z = 0 the variation is 0; on +y it is
     * 0.06 sin(3 pi/2) + 0.04 sin(7 pi/2) = -0.1. */
    {PATTERN_WOOD, {2.25, 0.0, 0.0}, 0.25, 1e-15},
    {PATTERN_WOOD, {3.5, 0.0, 0.0}, 0.5, 1e-15},
    {PATTERN_WOOD, {0.0, 2.25, 0.0}, 0.15, 1e-12},
    /* and with z: 0.06 sin(3 pi/2 + 1) + 0.04 sin(7 pi/2 - 3) = 0.0071815615 */
    {PATTERN_WOOD, {0.0, 2.25, 1.0}, 0.2571815615119295, 1e-12},
    {PATTERN_WOOD, {-2.0, 1.5, -0.5}, 0.5446258068719856, 1e-12},
    /* marble, softmarble and blurb where the noise vanishes (integer points). */
    {PATTERN_MARBLE, {3.0, -2.0, 5.0}, 0.0, 0.0},
    {PATTERN_SOFTMARBLE, {3.0, -2.0, 5.0}, 0.0, 0.0},
    {PATTERN_BLURB, {3.0, -2.0, 5.0}, 0.5, 0.0},
    /* 4.4.3.13 none */
    {PATTERN_NONE, {0.3, 0.7, -5.0}, 0.0, 0.0},
    {PATTERN_NONE, {1e9, -1e9, 1e9}, 0.0, 0.0}};

START_TEST(patterns_at_known_points)
{
    const pattern_case *c = &known_values[_i];
    double v = pattern_value(c->kind, c->p);
    ck_assert_msg(fabs(v - c->expected) <= c->tolerance, "%s at (%.17g, %.17g, %.17g) = %.17g, expected %.17g",
                  pattern_name(c->kind), c->p.x, c->p.y, c->p.z, v, c->expected);
}
END_TEST

/* The identifiers of 4.4.3, in the order listed there. */
static const struct {
    const char *name;
    pattern_kind kind;
} identifiers[] = {{"checker", PATTERN_CHECKER}, {"circles", PATTERN_CIRCLES}, {"rings", PATTERN_RINGS},
                   {"spots", PATTERN_SPOTS},     {"gradient", PATTERN_GRADIENT}, {"squares", PATTERN_SQUARES},
                   {"marble", PATTERN_MARBLE},   {"softmarble", PATTERN_SOFTMARBLE}, {"blurb", PATTERN_BLURB},
                   {"mandel", PATTERN_MANDEL},   {"wood", PATTERN_WOOD},      {"angular", PATTERN_ANGULAR},
                   {"none", PATTERN_NONE}};

START_TEST(identifiers_map_to_kinds)
{
    pattern_kind k = PATTERN_COUNT;
    ck_assert_msg(pattern_from_name(identifiers[_i].name, &k) == 0 && k == identifiers[_i].kind,
                  "pattern_from_name(\"%s\")", identifiers[_i].name);
    ck_assert_str_eq(pattern_name(identifiers[_i].kind), identifiers[_i].name);
}
END_TEST

START_TEST(identifiers_ignore_case_and_reject_unknown)
{
    pattern_kind k = PATTERN_NONE;
    ck_assert_int_eq(pattern_from_name("SoftMarble", &k), 0);
    ck_assert_int_eq(k, PATTERN_SOFTMARBLE);
    k = PATTERN_WOOD;
    ck_assert_int_ne(pattern_from_name("plaid", &k), 0);
    ck_assert_int_ne(pattern_from_name("", &k), 0);
    ck_assert_int_ne(pattern_from_name("checkers", &k), 0);
    ck_assert_int_ne(pattern_from_name("check", &k), 0);
    ck_assert_int_eq(k, PATTERN_WOOD);
    ck_assert_int_eq((int)(sizeof identifiers / sizeof identifiers[0]), PATTERN_COUNT);
}
END_TEST

/* Sample coordinates that include exact integers, halves, negatives and
 * values that are not exactly representable. */
static double sample_coordinate(int i) { return -7.0 + i * 0.37 + ((i % 5 == 0) ? 0.63 : 0.0); }

/* The issue requirement: a plane lying exactly on a boundary shows one
 * colour. z = 0 and z = -0 both belong to the cube layer [0, 1). */
START_TEST(checker_on_z_zero_is_a_clean_chessboard)
{
    int i, j;
    for (i = 0; i < 60; i++) {
        for (j = 0; j < 60; j++) {
            double x = sample_coordinate(i), y = sample_coordinate(j);
            long parity = ((long)floor(x) + (long)floor(y)) & 1L;
            double plus = pattern_value(PATTERN_CHECKER, vec3_make(x, y, 0.0));
            double minus = pattern_value(PATTERN_CHECKER, vec3_make(x, y, -0.0));
            double one = pattern_value(PATTERN_CHECKER, vec3_make(x, y, 1.0));
            ck_assert_msg(plus == (double)parity && minus == plus,
                          "checker at (%.17g, %.17g, +-0): %g and %g, expected %ld", x, y, plus, minus, parity);
            ck_assert_msg(one == 1.0 - plus, "checker at (%.17g, %.17g, 1)", x, y);
        }
    }
}
END_TEST

START_TEST(gradient_on_an_exact_plane_is_uniform)
{
    static const double heights[] = {2.0, -3.0, 0.0, -0.0, 1.0, 1e6};
    int h, i, j;
    for (h = 0; h < 6; h++) {
        for (i = 0; i < 40; i++) {
            for (j = 0; j < 40; j++) {
                vec3 p = vec3_make(sample_coordinate(i) * 3.0, sample_coordinate(j) * 11.0, heights[h]);
                double v = pattern_value(PATTERN_GRADIENT, p);
                ck_assert_msg(v == 0.0, "gradient at (%.17g, %.17g, %.17g) = %.17g", p.x, p.y, p.z, v);
            }
        }
    }
}
END_TEST

/* squares and spots on the default plane z = 0 (through the cell centres)
 * and on z = 0.5 (the cell faces: squares 1 everywhere). */
START_TEST(cells_on_exact_planes)
{
    int i, j;
    for (i = 0; i < 40; i++) {
        for (j = 0; j < 40; j++) {
            double x = sample_coordinate(i), y = sample_coordinate(j);
            double sq0 = pattern_value(PATTERN_SQUARES, vec3_make(x, y, 0.0));
            double sq0m = pattern_value(PATTERN_SQUARES, vec3_make(x, y, -0.0));
            double sqh = pattern_value(PATTERN_SQUARES, vec3_make(x, y, 0.5));
            double sp0 = pattern_value(PATTERN_SPOTS, vec3_make(x, y, 0.0));
            double sp0m = pattern_value(PATTERN_SPOTS, vec3_make(x, y, -0.0));
            ck_assert_msg(sq0 == sq0m && sp0 == sp0m, "cells at (%.17g, %.17g, +-0)", x, y);
            ck_assert_msg(sqh == 1.0, "squares at (%.17g, %.17g, 0.5) = %.17g", x, y, sqh);
        }
    }
}
END_TEST

typedef struct period_case {
    pattern_kind kind;
    vec3 p, step;
} period_case;

/* Shifting by one period gives the same value (up to rounding). */
static const period_case periods[] = {
    {PATTERN_GRADIENT, {0.3, 0.1, 0.1}, {0.0, 0.0, 1.0}},
    {PATTERN_GRADIENT, {0.3, 0.1, -3.6}, {0.0, 0.0, 5.0}},
    {PATTERN_GRADIENT, {0.3, 0.1, 0.4}, {17.0, -4.0, 0.0}},
    {PATTERN_CIRCLES, {0.3, 0.0, 0.0}, {1.0, 0.0, 0.0}},
    {PATTERN_CIRCLES, {0.0, 0.0, -0.3}, {0.0, 0.0, -2.0}},
    {PATTERN_RINGS, {0.0, 0.35, 0.0}, {0.0, 1.0, 0.0}},
    {PATTERN_RINGS, {0.35, 0.0, 0.0}, {3.0, 0.0, 9.0}},
    {PATTERN_CHECKER, {0.3, 0.6, 0.2}, {2.0, 0.0, 0.0}},
    {PATTERN_CHECKER, {0.3, 0.6, 0.2}, {1.0, 1.0, 0.0}},
    {PATTERN_SPOTS, {0.1, 0.2, 0.3}, {1.0, -2.0, 3.0}},
    {PATTERN_SQUARES, {0.1, 0.2, 0.3}, {-1.0, 1.0, 4.0}},
    {PATTERN_MANDEL, {-0.75, 0.1, 0.0}, {0.0, 0.0, 3.0}},
    {PATTERN_ANGULAR, {1.0, 0.5, 0.0}, {0.0, 0.0, 10.0}}};

START_TEST(patterns_repeat_with_their_period)
{
    const period_case *c = &periods[_i];
    double a = pattern_value(c->kind, c->p), b = pattern_value(c->kind, vec3_add(c->p, c->step));
    ck_assert_msg(fabs(a - b) <= 1e-12, "%s at (%g, %g, %g): %.17g, shifted by (%g, %g, %g): %.17g",
                  pattern_name(c->kind), c->p.x, c->p.y, c->p.z, a, c->step.x, c->step.y, c->step.z, b);
}
END_TEST

/* Every pattern stays in 0..1, also far from the origin and for
 * non-finite points. */
START_TEST(values_stay_in_range)
{
    pattern_kind k = (pattern_kind)_i;
    int i, j;
    for (i = 0; i < 50; i++) {
        for (j = 0; j < 50; j++) {
            vec3 p = vec3_make(sample_coordinate(i) * 1.7, sample_coordinate(j) * 0.9, sample_coordinate(i + j) * 0.3);
            double v = pattern_value(k, p);
            ck_assert_msg(v >= 0.0 && v <= 1.0, "%s at (%g, %g, %g) = %.17g", pattern_name(k), p.x, p.y, p.z, v);
        }
    }
    {
        static const vec3 odd[] = {{INFINITY, 0, 0}, {0, -INFINITY, 0}, {0, 0, NAN}, {1e300, -1e300, 1e300}};
        for (i = 0; i < 4; i++) {
            double v = pattern_value(k, odd[i]);
            ck_assert_msg(v >= 0.0 && v <= 1.0, "%s at (%g, %g, %g) = %.17g", pattern_name(k), odd[i].x, odd[i].y,
                          odd[i].z, v);
        }
    }
}
END_TEST

/* softmarble is marble's lines with a raised-cosine profile, so wherever
 * marble is m, softmarble is 0.5 - 0.5 cos(pi m). */
START_TEST(softmarble_is_the_smooth_profile_of_marble)
{
    int i, j;
    for (i = 0; i < 40; i++) {
        for (j = 0; j < 40; j++) {
            vec3 p = vec3_make(sample_coordinate(i) * 0.31, sample_coordinate(j) * 0.53, 0.7);
            double m = pattern_value(PATTERN_MARBLE, p), s = pattern_value(PATTERN_SOFTMARBLE, p);
            ck_assert_msg(fabs(s - (0.5 - 0.5 * cos(RL_PI * m))) <= 1e-9, "marble %.17g, softmarble %.17g at (%g, %g)", m,
                          s, p.x, p.y);
        }
    }
}
END_TEST

/* 4.4.3.7: lines parallel to the yz plane, distorted. The index changes
 * mostly with x, but not with x alone. */
START_TEST(marble_lines_are_parallel_to_yz_and_distorted)
{
    double along_x = 0.0, along_y = 0.0, along_z = 0.0, h = 1e-4, spread = 0.0;
    int i;
    for (i = 0; i < 2000; i++) {
        vec3 p = vec3_make(sample_coordinate(i % 97) * 0.77 + 0.013, sample_coordinate(i % 89) * 0.61 + 0.021,
                           sample_coordinate(i % 83) * 0.43 + 0.035);
        double m = pattern_value(PATTERN_MARBLE, p);
        along_x += fabs(pattern_value(PATTERN_MARBLE, vec3_add(p, vec3_make(h, 0, 0))) - m);
        along_y += fabs(pattern_value(PATTERN_MARBLE, vec3_add(p, vec3_make(0, h, 0))) - m);
        along_z += fabs(pattern_value(PATTERN_MARBLE, vec3_add(p, vec3_make(0, 0, h))) - m);
    }
    ck_assert_msg(along_x > 2.0 * along_y && along_x > 2.0 * along_z, "changes along x %g, y %g, z %g", along_x,
                  along_y, along_z);
    for (i = 0; i < 200; i++) {
        double a = pattern_value(PATTERN_MARBLE, vec3_make(0.25, i * 0.37, i * 0.11));
        double b = pattern_value(PATTERN_MARBLE, vec3_make(0.25, 0.0, 0.0));
        spread = fmax(spread, fabs(a - b));
    }
    ck_assert_msg(spread > 0.1, "marble along the plane x = 0.25 varies by %g only", spread);
}
END_TEST

/* 4.4.3.11: wood is rings whose radius wavers by at most 0.1. */
START_TEST(wood_is_rings_with_a_small_variation)
{
    double largest = 0.0;
    int i, j;
    for (i = 0; i < 60; i++) {
        for (j = 0; j < 60; j++) {
            vec3 p = vec3_make(sample_coordinate(i), sample_coordinate(j), sample_coordinate(i * j % 61));
            double d = fabs(pattern_value(PATTERN_WOOD, p) - pattern_value(PATTERN_RINGS, p));
            d = fmin(d, 1.0 - d); /* the indices are cyclic */
            ck_assert_msg(d <= 0.1 + 1e-12, "wood and rings at (%g, %g, %g) differ by %g", p.x, p.y, p.z, d);
            largest = fmax(largest, d);
        }
    }
    ck_assert_msg(largest > 0.05, "wood never departs from rings (largest %g)", largest);
}
END_TEST

/* blurb is the noise mapped linearly to 0..1. */
START_TEST(blurb_is_noise_mapped_to_unit_range)
{
    int i;
    for (i = 0; i < 500; i++) {
        vec3 p = vec3_make(i * 0.173, i * -0.219, i * 0.057);
        ck_assert_msg(pattern_value(PATTERN_BLURB, p) == 0.5 + 0.5 * noise3(p), "blurb at (%g, %g, %g)", p.x, p.y,
                      p.z);
    }
}
END_TEST

START_TEST(unknown_kind_behaves_as_none)
{
    ck_assert(pattern_value(PATTERN_COUNT, vec3_make(0.5, 0.5, 0.5)) == 0.0);
    ck_assert(pattern_value((pattern_kind)-1, vec3_make(0.5, 0.5, 0.5)) == 0.0);
    ck_assert_str_eq(pattern_name(PATTERN_COUNT), "unknown");
}
END_TEST

Suite *suite_pattern(void)
{
    Suite *s = suite_create("pattern");
    TCase *tc = tcase_create("pattern");
    tcase_add_loop_test(tc, patterns_at_known_points, 0, (int)(sizeof known_values / sizeof known_values[0]));
    tcase_add_loop_test(tc, identifiers_map_to_kinds, 0, (int)(sizeof identifiers / sizeof identifiers[0]));
    tcase_add_test(tc, identifiers_ignore_case_and_reject_unknown);
    tcase_add_test(tc, checker_on_z_zero_is_a_clean_chessboard);
    tcase_add_test(tc, gradient_on_an_exact_plane_is_uniform);
    tcase_add_test(tc, cells_on_exact_planes);
    tcase_add_loop_test(tc, patterns_repeat_with_their_period, 0, (int)(sizeof periods / sizeof periods[0]));
    tcase_add_loop_test(tc, values_stay_in_range, 0, PATTERN_COUNT);
    tcase_add_test(tc, softmarble_is_the_smooth_profile_of_marble);
    tcase_add_test(tc, marble_lines_are_parallel_to_yz_and_distorted);
    tcase_add_test(tc, wood_is_rings_with_a_small_variation);
    tcase_add_test(tc, blurb_is_noise_mapped_to_unit_range);
    tcase_add_test(tc, unknown_kind_behaves_as_none);
    suite_add_tcase(s, tc);
    return s;
}

/* 4.4.12 solid noise and turbulence: range, lattice zeros, continuity,
 * fixed values (so that any change of the noise is noticed), and the
 * turbulence displacement. */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "raylab/texture.h"
#include "shade/noise.h"
#include "support.h"

/* A deterministic spread of sample points (a Weyl sequence). */
static vec3 sample_point(int i, double scale)
{
    double a = fmod(i * 0.6180339887498949, 1.0), b = fmod(i * 0.7548776662466927, 1.0),
           c = fmod(i * 0.5698402909980532, 1.0);
    return vec3_make((a - 0.5) * scale, (b - 0.5) * scale, (c - 0.5) * scale);
}

START_TEST(noise_stays_in_range_and_varies)
{
    double lowest = 1.0, highest = -1.0, squares = 0.0;
    int i, n = (int)test_trials(200000, 20000);
    for (i = 0; i < n; i++) {
        vec3 p = sample_point(i, 400.0);
        double v = noise3(p);
        ck_assert_msg(v >= -1.0 && v <= 1.0, "noise3(%.17g, %.17g, %.17g) = %.17g", p.x, p.y, p.z, v);
        lowest = fmin(lowest, v);
        highest = fmax(highest, v);
        squares += v * v;
    }
    /* Measured over 20 million points: extremes about -0.96 and +0.96, root mean
     * square 0.26. */
    ck_assert_msg(lowest < -0.7 && highest > 0.7, "noise spans only %g .. %g", lowest, highest);
    ck_assert_msg(sqrt(squares / n) > 0.2 && sqrt(squares / n) < 0.35, "noise rms %g", sqrt(squares / n));
}
END_TEST

/* The largest values a hill-climbing search found stay inside [-1, 1]. */
START_TEST(noise_extremes_stay_inside)
{
    double high = noise3(vec3_make(183.355257, 16.5, 199.481492));
    double low = noise3(vec3_make(95.499427, 4.502769, 163.568729));
    ck_assert_msg(high > 0.99 && high <= 1.0, "noise at the found maximum %.17g", high);
    ck_assert_msg(low < -0.96 && low >= -1.0, "noise at the found minimum %.17g", low);
}
END_TEST

static const vec3 lattice_points[] = {{0, 0, 0},     {1, 2, 3},       {-1, -2, -3},   {-7, 0, 12},
                                      {1e10, -7, 3}, {-1e15, 2, 1e15}, {1099511627776.0, 0, -5}, {1e300, 1e300, -1e300},
                                      {-0.0, -0.0, -0.0}};

START_TEST(noise_vanishes_at_lattice_points)
{
    vec3 p = lattice_points[_i];
    vec3 v = noise3_vector(p);
    ck_assert_msg(noise3(p) == 0.0, "noise3(%g, %g, %g) = %.17g", p.x, p.y, p.z, noise3(p));
    ck_assert_msg(v.x == 0.0 && v.y == 0.0 && v.z == 0.0, "noise3_vector(%g, %g, %g)", p.x, p.y, p.z);
}
END_TEST

START_TEST(noise_of_non_finite_points_is_zero)
{
    ck_assert(noise3(vec3_make(INFINITY, 0.5, 0.5)) == 0.0);
    ck_assert(noise3(vec3_make(0.5, -INFINITY, 0.5)) == 0.0);
    ck_assert(noise3(vec3_make(0.5, 0.5, NAN)) == 0.0);
}
END_TEST

/* Small steps give small changes, also across cell faces (points just
 * below an integer stepping over it). The noise's gradient is at most
 * about 3.2 (measured), so a step of h changes it by less than 8h. */
START_TEST(noise_is_continuous)
{
    static const vec3 steps[] = {{1e-7, 0, 0}, {0, 1e-7, 0}, {0, 0, 1e-7}, {-6e-8, 5e-8, 7e-8}};
    int i, k, n = (int)test_trials(20000, 2000);
    for (i = 0; i < n; i++) {
        vec3 p = sample_point(i, 60.0);
        if (i % 4 == 1)
            p.x = floor(p.x) + 1.0 - 5e-8; /* just below a cell face */
        if (i % 4 == 2)
            p = vec3_make(floor(p.x) - 3e-8, floor(p.y) - 3e-8, floor(p.z) - 3e-8);
        for (k = 0; k < 4; k++) {
            double a = noise3(p), b = noise3(vec3_add(p, steps[k]));
            ck_assert_msg(fabs(a - b) <= 8.0 * vec3_length(steps[k]),
                          "noise jumps by %g between (%.17g, %.17g, %.17g) and a step of %g", fabs(a - b), p.x, p.y, p.z,
                          vec3_length(steps[k]));
        }
    }
}
END_TEST

typedef struct fixed_value {
    vec3 p;
    double expected;
} fixed_value;

/* Computed once with this implementation; only +, -, *, floor and fmod
 * are involved, so every conforming platform gives the same bits. */
static const fixed_value fixed_values[] = {
    {{0.5, 0.5, 0.5}, -0.1205},
    {{1.25, -2.75, 3.5}, -0.37490216827392575},
    {{-10.3, 7.9, 0.01}, -0.13332465901638674},
    {{123.456, -654.321, 42.0}, -0.10618624498593786},
    {{0.1, 0.2, 0.3}, -0.29298499913523857}};

START_TEST(noise_has_fixed_values)
{
    const fixed_value *f = &fixed_values[_i];
    double v = noise3(f->p);
    ck_assert_msg(fabs(v - f->expected) <= 1e-15, "noise3(%g, %g, %g) = %.17g, expected %.17g", f->p.x, f->p.y,
                  f->p.z, v, f->expected);
}
END_TEST

START_TEST(noise_channels_are_independent)
{
    double same = 0.0;
    int i;
    for (i = 0; i < 1000; i++) {
        vec3 p = sample_point(i, 50.0);
        vec3 v = noise3_vector(p);
        double n = noise3(p);
        if (fabs(v.x - n) < 1e-9 || fabs(v.y - v.x) < 1e-9 || fabs(v.z - v.y) < 1e-9)
            same += 1.0;
    }
    ck_assert_msg(same < 5.0, "channels agree at %g of 1000 points", same);
}
END_TEST

START_TEST(turbulence_zero_is_identity)
{
    static const vec3 points[] = {{0.3, -0.7, 1.1}, {1, 2, 3}, {-0.0, 0.0, -0.0}, {1e300, -1e-300, 5}};
    int i;
    for (i = 0; i < 4; i++) {
        vec3 q = turbulence_displace(points[i], 0.0);
        ck_assert_msg(q.x == points[i].x && q.y == points[i].y && q.z == points[i].z &&
                          signbit(q.x) == signbit(points[i].x) && signbit(q.z) == signbit(points[i].z),
                      "turbulence 0 moved (%g, %g, %g)", points[i].x, points[i].y, points[i].z);
    }
}
END_TEST

START_TEST(turbulence_has_fixed_values)
{
    vec3 q = turbulence_displace(vec3_make(0.5, 0.25, -1.5), 0.4);
    ck_assert_vec3_near(q, 0.69896149288174847, 0.48195855944546662, -1.3098299480418925, 1e-14);
    /* Integer points move too: each octave is sampled off the lattice. */
    q = turbulence_displace(vec3_make(2, 3, 4), 1.0);
    ck_assert_vec3_near(q, 2.1127309554086082, 3.037827878541187, 3.9818781051979242, 1e-14);
}
END_TEST

/* The displacement is intensity times a fixed field, about half a unit on
 * average at intensity 1 (measured 0.48); no component exceeds 1.97, the
 * sum of the octave amplitudes 1 + 1/2 + ... + 1/32. */
START_TEST(turbulence_scales_with_intensity)
{
    double total = 0.0;
    int i, n = (int)test_trials(5000, 500);
    for (i = 0; i < n; i++) {
        vec3 p = sample_point(i, 80.0);
        vec3 d1 = vec3_sub(turbulence_displace(p, 1.0), p);
        vec3 d3 = vec3_sub(turbulence_displace(p, 0.3), p);
        vec3 dn = vec3_sub(turbulence_displace(p, -1.0), p);
        ck_assert_vec3_near(d3, 0.3 * d1.x, 0.3 * d1.y, 0.3 * d1.z, 1e-12);
        ck_assert_vec3_near(dn, -d1.x, -d1.y, -d1.z, 1e-12);
        ck_assert_msg(vec3_max_abs(d1) <= 1.97, "displacement %g at (%g, %g, %g)", vec3_max_abs(d1), p.x, p.y, p.z);
        total += vec3_length(d1);
    }
    ck_assert_msg(total / n > 0.35 && total / n < 0.65, "mean displacement %g at intensity 1", total / n);
}
END_TEST

/* Turbulence is smooth: close points stay close. */
START_TEST(turbulence_is_continuous)
{
    int i, n = (int)test_trials(5000, 500);
    for (i = 0; i < n; i++) {
        vec3 p = sample_point(i, 30.0), h = vec3_make(1e-7, -1e-7, 1e-7);
        vec3 a = turbulence_displace(p, 0.5), b = turbulence_displace(vec3_add(p, h), 0.5);
        ck_assert_msg(vec3_length(vec3_sub(b, a)) < 1e-4, "turbulence jumps at (%g, %g, %g)", p.x, p.y, p.z);
    }
}
END_TEST

Suite *suite_noise(void)
{
    Suite *s = suite_create("noise");
    TCase *tc = tcase_create("noise");
    tcase_add_test(tc, noise_stays_in_range_and_varies);
    tcase_add_test(tc, noise_extremes_stay_inside);
    tcase_add_loop_test(tc, noise_vanishes_at_lattice_points, 0,
                        (int)(sizeof lattice_points / sizeof lattice_points[0]));
    tcase_add_test(tc, noise_of_non_finite_points_is_zero);
    tcase_add_test(tc, noise_is_continuous);
    tcase_add_loop_test(tc, noise_has_fixed_values, 0, (int)(sizeof fixed_values / sizeof fixed_values[0]));
    tcase_add_test(tc, noise_channels_are_independent);
    tcase_add_test(tc, turbulence_zero_is_identity);
    tcase_add_test(tc, turbulence_has_fixed_values);
    tcase_add_test(tc, turbulence_scales_with_intensity);
    tcase_add_test(tc, turbulence_is_continuous);
    suite_add_tcase(s, tc);
    return s;
}

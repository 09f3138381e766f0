/* src/util/fp.h: fp_next_up and fp_next_down step exactly as C99's
 * nextafter towards plus and minus infinity (7.12.11.3) at every kind of
 * double (zeros, subnormals, the largest finite values, infinities, NaN)
 * and at random bit patterns; fp_min and fp_max pick as documented. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "support.h"
#include "util/fp.h"

static uint64_t bits_of(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static double double_of(uint64_t b)
{
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

/* Both directions at x, bit for bit (a NaN only as a NaN). */
static void check_steps(double x)
{
    double up = fp_next_up(x), down = fp_next_down(x);
    double want_up = nextafter(x, INFINITY), want_down = nextafter(x, -INFINITY);
    if (isnan(x)) {
        ck_assert(isnan(up) && isnan(down));
        return;
    }
    ck_assert_msg(bits_of(up) == bits_of(want_up), "next up of %a: %a, expected %a", x, up, want_up);
    ck_assert_msg(bits_of(down) == bits_of(want_down), "next down of %a: %a, expected %a", x, down, want_down);
}

static const double special_cases[] = {0.0, -0.0, 4.9406564584124654e-324, -4.9406564584124654e-324,
                                       DBL_MIN, -DBL_MIN, DBL_MIN / 2, -DBL_MIN / 2, 1.0, -1.0, 0.5,
                                       -0.5, DBL_MAX, -DBL_MAX, INFINITY, -INFINITY, 1e-300, -1e300};

START_TEST(test_steps_at_special_values)
{
    check_steps(special_cases[_i]);
}
END_TEST

START_TEST(test_steps_at_nan)
{
    check_steps(NAN);
    check_steps(-NAN);
}
END_TEST

START_TEST(test_steps_at_random_bit_patterns)
{
    uint64_t state = 0x9e3779b97f4a7c15u;
    long i, n = test_trials(200000, 2000);
    for (i = 0; i < n; i++) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        check_steps(double_of(state));
    }
}
END_TEST

/* The values the tracer steps most: the exact results for a few of them. */
START_TEST(test_steps_by_one_ulp)
{
    ck_assert(fp_next_up(1.0) == 1.0 + DBL_EPSILON);
    ck_assert(fp_next_down(1.0) == 1.0 - DBL_EPSILON / 2);
    ck_assert(fp_next_up(-1.0) == -1.0 + DBL_EPSILON / 2);
    ck_assert(fp_next_up(DBL_MAX) == INFINITY);
    ck_assert(fp_next_up(-INFINITY) == -DBL_MAX);
    ck_assert(fp_next_up(0.0) == 4.9406564584124654e-324);
    ck_assert(fp_next_up(-0.0) == 4.9406564584124654e-324);
}
END_TEST

/* vec3_normalize of vectors whose largest component is subnormal (a
 * triangle's normal from corners a few ulps apart near 0): a unit vector,
 * not NaN; 4.9e-324 is the smallest subnormal. Normal-range vectors keep
 * their bits (unit.shape and the golden images). */
START_TEST(test_normalize_subnormal_vectors)
{
    static const double cases[][3] = {{1e-310, 0, 0}, {4e-320, -4e-320, 0}, {4.9e-324, 0, 0},
                                      {0, 3e-315, 4e-315}, {2e-308, 1e-309, -1e-309}};
    int i;
    for (i = 0; i < 5; i++) {
        vec3 u = vec3_normalize(vec3_make(cases[i][0], cases[i][1], cases[i][2]));
        ck_assert_msg(fabs(vec3_length(u) - 1.0) < 4e-16, "case %d: |u| = %.17g", i, vec3_length(u));
    }
    {
        vec3 u = vec3_normalize(vec3_make(0, 3e-315, 4e-315));
        ck_assert_msg(fabs(u.y - 0.6) < 1e-6 && fabs(u.z - 0.8) < 1e-6 && u.x == 0.0, "(%g %g %g)", u.x, u.y, u.z);
    }
}
END_TEST

START_TEST(test_min_and_max)
{
    ck_assert(fp_min(1.0, 2.0) == 1.0 && fp_min(2.0, 1.0) == 1.0);
    ck_assert(fp_max(1.0, 2.0) == 2.0 && fp_max(2.0, 1.0) == 2.0);
    ck_assert(fp_min(NAN, 3.0) == 3.0 && fp_max(NAN, 3.0) == 3.0); /* a NaN in a gives b */
}
END_TEST

Suite *suite_fp(void)
{
    Suite *s = suite_create("fp");
    TCase *tc = tcase_create("steps");
    tcase_add_loop_test(tc, test_steps_at_special_values, 0, (int)(sizeof special_cases / sizeof special_cases[0]));
    tcase_add_test(tc, test_steps_at_nan);
    tcase_add_test(tc, test_steps_at_random_bit_patterns);
    tcase_add_test(tc, test_steps_by_one_ulp);
    tcase_add_test(tc, test_min_and_max);
    tcase_add_test(tc, test_normalize_subnormal_vectors);
    suite_add_tcase(s, tc);
    return s;
}

/* The sRGB transfer curve (src/shade/srgb.c): the tables against the
 * formula of IEC 61966-2-1, every byte's round trip, the rounding
 * boundaries, clamping, and values worked out in 60-digit arithmetic. */
#include <check.h>
#include <math.h>

#include "shade/srgb.h"

/* The formula, with libm (its rounding of (s + 0.055) / 1.055 costs a few
 * ulps): the tables must agree to within 2e-15. */
static double decode_formula(double s) { return s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4); }

static int close_to(double a, double b) { return fabs(a - b) <= 2e-15 * fmax(fabs(b), 1e-300); }

START_TEST(tables_follow_the_formula)
{
    int b;
    ck_assert(srgb_byte_to_linear[0] == 0.0);
    ck_assert(srgb_byte_to_linear[255] == 1.0);
    for (b = 0; b < 256; b++)
        ck_assert_msg(close_to(srgb_byte_to_linear[b], decode_formula(b / 255.0)), "byte %d: %.17g, formula %.17g", b,
                      srgb_byte_to_linear[b], decode_formula(b / 255.0));
    for (b = 0; b < 255; b++)
        ck_assert_msg(close_to(srgb_byte_threshold[b], decode_formula((b + 0.5) / 255.0)), "threshold %d: %.17g", b,
                      srgb_byte_threshold[b]);
}
END_TEST

/* Each byte's linear value lies strictly between the thresholds around it. */
START_TEST(every_byte_comes_back)
{
    int b;
    for (b = 0; b < 256; b++) {
        ck_assert_msg(srgb_encode_byte(srgb_byte_to_linear[b]) == b, "byte %d came back as %d", b,
                      srgb_encode_byte(srgb_byte_to_linear[b]));
        ck_assert(b == 255 || srgb_byte_to_linear[b] < srgb_byte_threshold[b]);
        ck_assert(b == 0 || srgb_byte_to_linear[b] > srgb_byte_threshold[b - 1]);
    }
}
END_TEST

/* Halves round up: a threshold itself gives the byte above. */
START_TEST(thresholds_round_half_up)
{
    int b;
    for (b = 0; b < 255; b++) {
        ck_assert_int_eq(srgb_encode_byte(srgb_byte_threshold[b]), b + 1);
        ck_assert_int_eq(srgb_encode_byte(nextafter(srgb_byte_threshold[b], 0.0)), b);
    }
}
END_TEST

START_TEST(clamps_like_linear_output)
{
    ck_assert_int_eq(srgb_encode_byte(-1.0), 0);
    ck_assert_int_eq(srgb_encode_byte(NAN), 0);
    ck_assert_int_eq(srgb_encode_byte(1e-300), 0);
    ck_assert_int_eq(srgb_encode_byte(1.0), 255);
    ck_assert_int_eq(srgb_encode_byte(7.5), 255);
    ck_assert_int_eq(srgb_encode_byte(INFINITY), 255);
    ck_assert(srgb_encode(-2.0) == 0.0);
    ck_assert(srgb_encode(NAN) == 0.0);
    ck_assert(srgb_encode(3.0) == 1.0);
}
END_TEST

typedef struct value_case {
    double linear;
    double encoded; /* 60-digit arithmetic, rounded */
    int byte;
} value_case;

static const value_case value_cases[] = {
    {0.5, 0.73535698305244949, 188},  /* 187.516 */
    {0.18, 0.46135612950044165, 118}, /* 117.646 */
    {0.03, 0.18974828038019460, 48},  /* 48.386 */
    {0.015, 0.12835404027352191, 33}, /* 32.730 */
    {0.8, 0.90633175334405946, 231},  /* 231.115 */
    {0.95, 0.97769156208855044, 249}, /* 249.311 */
    {0.0031308, 0.040449936, 10},     /* the linear segment's end: 10.315 */
    {0.001, 0.01292, 3},              /* 3.295 */
};

START_TEST(values)
{
    const value_case *c = &value_cases[_i];
    ck_assert_msg(fabs(srgb_encode(c->linear) - c->encoded) < 1e-15, "%g encodes to %.17g, not %.17g", c->linear,
                  srgb_encode(c->linear), c->encoded);
    ck_assert_msg(srgb_encode_byte(c->linear) == c->byte, "%g: byte %d, not %d", c->linear,
                  srgb_encode_byte(c->linear), c->byte);
}
END_TEST

Suite *suite_srgb(void)
{
    Suite *s = suite_create("srgb");
    TCase *t = tcase_create("srgb");
    tcase_add_test(t, tables_follow_the_formula);
    tcase_add_test(t, every_byte_comes_back);
    tcase_add_test(t, thresholds_round_half_up);
    tcase_add_test(t, clamps_like_linear_output);
    tcase_add_loop_test(t, values, 0, (int)(sizeof value_cases / sizeof value_cases[0]));
    suite_add_tcase(s, t);
    return s;
}

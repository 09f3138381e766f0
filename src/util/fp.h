/* Floating-point helpers the hot paths use instead of libm calls. */
#ifndef RAYLAB_UTIL_FP_H
#define RAYLAB_UTIL_FP_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* nextafter(x, +infinity), by stepping the bit pattern: positive doubles
 * are ordered like their bits, negative ones in reverse. That needs IEEE
 * 754 binary64 doubles stored in the byte order of a uint64_t (every
 * machine we know; docs/portability.md); elsewhere libm's nextafter. */
#if FLT_RADIX == 2 && DBL_MANT_DIG == 53 && DBL_MAX_EXP == 1024 && DBL_MIN_EXP == -1021
#define FP_BINARY64 1
#else
#define FP_BINARY64 0
#endif

static inline double fp_next_up(double x)
{
#if !FP_BINARY64
    return nextafter(x, INFINITY);
#else
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    if (x > 0.0 && x < INFINITY) { /* the common case first: one test */
        bits++;
    } else {
        if (isnan(x) || x == INFINITY)
            return x;
        if (x == 0.0)
            return 4.9406564584124654e-324; /* the smallest subnormal */
        bits--; /* negative, down to -DBL_MAX and -infinity */
    }
    memcpy(&x, &bits, sizeof x);
    return x;
#endif
}

/* nextafter(x, -infinity). */
static inline double fp_next_down(double x) { return -fp_next_up(-x); }

/* The larger and smaller of two numbers without libm's NaN rules (a NaN
 * in a gives b). */
static inline double fp_max(double a, double b) { return a > b ? a : b; }
static inline double fp_min(double a, double b) { return a < b ? a : b; }

/* sin and cos of x for |x| <= pi/4, by their Taylor series to x^15 and
 * x^14: within 3e-15 of the true values there, with no libm call, and the
 * same bits on every platform that evaluates doubles as doubles
 * (FLT_EVAL_METHOD 0; docs/portability.md), using only + and *. */
static inline void fp_sincos_quarter(double x, double *s, double *c)
{
    double x2 = x * x;
    *s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
         x2 * (-1.0 / 39916800 + x2 * (1.0 / 6227020800.0 + x2 * (-1.0 / 1307674368000.0))))))));
    *c = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800 +
         x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0)))))));
}

#endif

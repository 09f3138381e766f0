/* Floating-point helpers the hot paths use instead of libm calls. */
#ifndef RAYLAB_UTIL_FP_H
#define RAYLAB_UTIL_FP_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* nextafter(x, +infinity), by stepping the bit pattern: positive doubles
 * are ordered like their bits, negative ones in reverse. */
static inline double fp_next_up(double x)
{
    uint64_t bits;
    if (isnan(x) || x == INFINITY)
        return x;
    if (x == 0.0)
        return 4.9406564584124654e-324; /* the smallest subnormal */
    memcpy(&bits, &x, sizeof bits);
    if (x > 0.0)
        bits++;
    else
        bits--;
    memcpy(&x, &bits, sizeof x);
    return x;
}

/* nextafter(x, -infinity). */
static inline double fp_next_down(double x) { return -fp_next_up(-x); }

/* The larger and smaller of two numbers without libm's NaN rules (a NaN
 * in a gives b). */
static inline double fp_max(double a, double b) { return a > b ? a : b; }
static inline double fp_min(double a, double b) { return a < b ? a : b; }

#endif

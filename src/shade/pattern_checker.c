/* 4.4.3.1 checker: unit cubes with corners at integer points, coloured
 * alternately from index 0 and index 1. */
#include <stdint.h>

#include "shade/pattern.h"

/* 1 when floor(x) is odd, negative ones included (floor(-0.5) = -1 is
 * odd); -0.0 counts as even like +0.0. From 2^53 on every double is an even
 * integer; below, floor(x) converts exactly to an integer, whose lowest bit
 * is its parity in two's complement (no libm fmod call). Infinities and NaN
 * fail the comparison and count as even. */
static int floor_is_odd(double x)
{
    double f = floor(x);
    if (!(fabs(f) < 9007199254740992.0))
        return 0;
    return (int)((int64_t)f & 1);
}

/* The parity of floor(x) + floor(y) + floor(z): the cube [0,1)^3 has index
 * 0, its face neighbours 1. */
static double pattern_checker_value(vec3 p)
{
    int odd = floor_is_odd(p.x) ^ floor_is_odd(p.y) ^ floor_is_odd(p.z);
    return odd ? 1.0 : 0.0;
}

const pattern_method pattern_checker_method = {PATTERN_CHECKER, "checker", pattern_checker_value};

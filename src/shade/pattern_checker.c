/* 4.4.3.1 checker: unit cubes with corners at integer points, coloured
 * alternately from index 0 and index 1. */
#include "shade/pattern.h"

/* 1 when floor(x) is odd. fmod is exact, so this is right for every
 * double, negative ones included (floor(-0.5) = -1 is odd), and -0.0
 * counts as even like +0.0. */
static int floor_is_odd(double x)
{
    double f = floor(x);
    if (!isfinite(f))
        return 0;
    return fabs(fmod(f, 2.0)) == 1.0;
}

/* The parity of floor(x) + floor(y) + floor(z): the cube [0,1)^3 has index
 * 0, its face neighbours 1. */
static double pattern_checker_value(vec3 p)
{
    int odd = floor_is_odd(p.x) ^ floor_is_odd(p.y) ^ floor_is_odd(p.z);
    return odd ? 1.0 : 0.0;
}

const pattern_method pattern_checker_method = {PATTERN_CHECKER, "checker", pattern_checker_value};

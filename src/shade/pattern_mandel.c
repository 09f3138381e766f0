/* 4.4.3.10 mandel: the Mandelbrot set on the xy plane (x real, y
 * imaginary), the same at every z. */
#include "shade/pattern.h"

/* 4.4.3.10: "a maximum of 100 iterations are performed". */
#define MANDEL_MAX_ITERATIONS 100

/* z <- z^2 + c from z = 0 until |z| > 2. A point that escapes at iteration
 * n (1..100) gets (n - 1) / 100, in bands as in RayLab 1.1 (0 for points
 * that leave at once, such as 2+2i); a point still bounded after 100
 * iterations counts as inside the set and gets 1. Only +, * and compares:
 * the same bits on every platform with FLT_EVAL_METHOD 0. */
static double pattern_mandel_value(vec3 p)
{
    double zr = 0.0, zi = 0.0;
    int n;
    for (n = 1; n <= MANDEL_MAX_ITERATIONS; n++) {
        double r2 = zr * zr, i2 = zi * zi;
        zi = 2.0 * zr * zi + p.y;
        zr = r2 - i2 + p.x;
        if (!(zr * zr + zi * zi <= 4.0))
            return (n - 1) / (double)MANDEL_MAX_ITERATIONS;
    }
    return 1.0;
}

const pattern_method pattern_mandel_method = {PATTERN_MANDEL, "mandel", pattern_mandel_value};

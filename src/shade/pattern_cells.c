/* The cellular patterns 4.4.3.4 spots and 4.4.3.6 squares. Space is cut
 * into unit cells centred on the integer points (cell (i,j,k) holds the
 * points nearer to (i,j,k) than to any other integer point), so a plane
 * through integer coordinates, such as the default plane z = 0, cuts every
 * spot and square through its centre. */
#include "shade/pattern.h"

/* 4.4.3.4: the spot radius. 0.5 is the largest radius that keeps every
 * spot inside its own cell, so neighbouring spots just touch along the
 * axes and the cell's corners lie outside any spot. */
#define SPOT_RADIUS 0.5

/* The offset of x from the nearest integer, -0.5 .. 0.5. */
static double offset_from_nearest_integer(double x)
{
    double f = pattern_fraction(x);
    return f > 0.5 ? f - 1.0 : f;
}

static vec3 offset_from_cell_centre(vec3 p)
{
    return vec3_make(offset_from_nearest_integer(p.x), offset_from_nearest_integer(p.y),
                     offset_from_nearest_integer(p.z));
}

/* 4.4.3.4: 0 at the spot's centre, rising linearly with the Euclidean
 * distance to 1 at its edge, 1 outside. */
static double pattern_spots_value(vec3 p)
{
    double d = vec3_length(offset_from_cell_centre(p)) / SPOT_RADIUS;
    return d < 1.0 ? d : 1.0;
}

/* 4.4.3.6: 0 at the cell's centre, rising linearly with the Chebyshev
 * distance (the largest of |dx|, |dy|, |dz|) to 1 at the cell's faces. */
static double pattern_squares_value(vec3 p)
{
    double d = 2.0 * vec3_max_abs(offset_from_cell_centre(p));
    return d < 1.0 ? d : 1.0;
}

const pattern_method pattern_spots_method = {PATTERN_SPOTS, "spots", pattern_spots_value};
const pattern_method pattern_squares_method = {PATTERN_SQUARES, "squares", pattern_squares_value};

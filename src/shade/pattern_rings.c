/* The concentric and sweeping patterns: 4.4.3.2 circles, 4.4.3.3 rings,
 * 4.4.3.5 gradient and 4.4.3.12 angular. Each repeats with period 1 in the
 * quantity it measures (distance, height, turns). */
#include "shade/pattern.h"

/* 4.4.3.2: the index rises from 0 to 1 over each unit of distance from the
 * origin, then drops back to 0. */
static double pattern_circles_value(vec3 p) { return pattern_fraction(vec3_length(p)); }

/* 4.4.3.3: as circles, but the distance from the z axis, so the rings
 * extend along z. */
static double pattern_rings_value(vec3 p) { return pattern_fraction(pattern_radius_around_z(p)); }

/* 4.4.3.5: frac(z). Exact: a plane at z = 2 has index 0 everywhere. */
static double pattern_gradient_value(vec3 p) { return pattern_fraction(p.z); }

/* 4.4.3.12: the angle from +x, counter-clockwise (towards +y) about z, as a
 * fraction of a turn. */
static double pattern_angular_value(vec3 p) { return pattern_turns_around_z(p); }

const pattern_method pattern_circles_method = {PATTERN_CIRCLES, "circles", pattern_circles_value};
const pattern_method pattern_rings_method = {PATTERN_RINGS, "rings", pattern_rings_value};
const pattern_method pattern_gradient_method = {PATTERN_GRADIENT, "gradient", pattern_gradient_value};
const pattern_method pattern_angular_method = {PATTERN_ANGULAR, "angular", pattern_angular_value};

/* 4.4.3.11 wood: rings about the z axis whose radius wavers with the angle
 * around z and with z. */
#include "shade/pattern.h"

/* The radius variation, in units of the ring spacing: two waves around the
 * circle (3 and 7 per turn) that drift with z, so the rings are irregular
 * and do not line up along the grain. Integer wave counts keep it
 * continuous across the angle's seam at -x. At most 0.1. */
static double ring_radius_variation(double angle, double z)
{
    return 0.06 * sin(3.0 * angle + z) + 0.04 * sin(7.0 * angle - 3.0 * z);
}

/* frac(r + variation(angle, z)), r the distance from the z axis. */
static double pattern_wood_value(vec3 p)
{
    double angle = atan2(p.y, p.x);
    return pattern_fraction(pattern_radius_around_z(p) + ring_radius_variation(angle, p.z));
}

const pattern_method pattern_wood_method = {PATTERN_WOOD, "wood", pattern_wood_value};

/* 4.4.3.7 marble and 4.4.3.8 softmarble: lines parallel to the yz plane
 * (the index varies with x, period 1), distorted by a built-in solid noise
 * so that even without turbulence they are "distorted lines". */
#include "shade/noise.h"
#include "shade/pattern.h"

/* How far, in units of x, the built-in noise shifts the lines: noise3 is
 * mostly within +-0.5, so the lines wander by up to about 0.15 of their
 * spacing; turbulence adds the rest. */
#define MARBLE_DISTORTION 0.3

/* Where p lies across the lines: x plus the built-in distortion. */
static double marble_phase(vec3 p) { return p.x + MARBLE_DISTORTION * noise3(p); }

/* A triangle wave, 0 at whole phases, 1 half-way between: veins with a
 * sharp crest. */
static double pattern_marble_value(vec3 p)
{
    double f = pattern_fraction(marble_phase(p));
    return 1.0 - fabs(2.0 * f - 1.0);
}

/* 4.4.3.8: the same lines with a raised-cosine profile, 0.5 - 0.5 cos(2 pi
 * phase): equal at whole and half phases but without the crests. */
static double pattern_softmarble_value(vec3 p)
{
    double f = pattern_fraction(marble_phase(p));
    return 0.5 - 0.5 * cos(2.0 * RL_PI * f);
}

const pattern_method pattern_marble_method = {PATTERN_MARBLE, "marble", pattern_marble_value};
const pattern_method pattern_softmarble_method = {PATTERN_SOFTMARBLE, "softmarble", pattern_softmarble_value};

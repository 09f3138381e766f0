/* Solid noise (4.4.12) for the patterns and for turbulence: improved
 * Perlin gradient noise (Perlin, "Improving Noise", SIGGRAPH 2002) on a
 * lattice hashed with our own integer hash, in several independent
 * channels. noise3() of texture.h is channel 0. */
#ifndef RAYLAB_SHADE_NOISE_H
#define RAYLAB_SHADE_NOISE_H

#include "raylab/vec3.h"

/* The number of octaves turbulence sums (docs/textures.md). */
#define TURBULENCE_OCTAVES 6

/* Smooth noise in [-1, 1]; channels are independent noises. 0 at every
 * integer lattice point and for non-finite coordinates. */
double noise3_channel(vec3 p, unsigned channel);

/* Three independent channels (1, 2, 3) as a vector: the displacement field
 * of turbulence. */
vec3 noise3_vector(vec3 p);

#endif

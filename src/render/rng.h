/* Deterministic randomness: every "random" number is a hash of the indices
 * that identify its use (sample position, ray, light, purpose), never a
 * sequence from rand() or the clock, so any region, resumed or parallel
 * render gives the same bytes as the whole render. The mixer is SplitMix64's
 * finaliser (Steele, Lea and Flood 2014). */
#ifndef RAYLAB_RENDER_RNG_H
#define RAYLAB_RENDER_RNG_H

#include <stdint.h>

enum rng_purpose {
    RNG_AA_JITTER_X = 1,
    RNG_AA_JITTER_Y,
    RNG_SOFT_SHADOW,
    RNG_CHILD_RAY
};

static inline uint64_t rng_mix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static inline uint64_t rng_hash2(uint64_t a, uint64_t b) { return rng_mix(rng_mix(a) ^ b); }

static inline uint64_t rng_hash4(uint64_t a, uint64_t b, uint64_t c, uint64_t d)
{
    return rng_hash2(rng_hash2(rng_hash2(a, b), c), d);
}

/* A double in [0, 1) from the top 53 bits. */
static inline double rng_unit(uint64_t h) { return (double)(h >> 11) * (1.0 / 9007199254740992.0); }

/* Two doubles in [0, 1) from one hash, 32 bits each (jitter needs no more). */
static inline double rng_unit_high(uint64_t h) { return (double)(h >> 32) * (1.0 / 4294967296.0); }
static inline double rng_unit_low(uint64_t h) { return (double)(h & 0xffffffffu) * (1.0 / 4294967296.0); }

#endif

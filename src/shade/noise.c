/* 4.4.12: solid noise and turbulence. The noise is Perlin's improved
 * gradient noise (Perlin 2002: quintic fade, the twelve cube-edge
 * gradients), but the gradient of a lattice point comes from an integer
 * hash of its coordinates instead of a permutation table. Only +, -, *,
 * floor and fmod are used, all exact or correctly rounded in IEEE double,
 * so every platform that evaluates doubles as doubles (FLT_EVAL_METHOD 0;
 * not the x87 unit) gives the same bits. */
#include "shade/noise.h"

#include <math.h>
#include <stdint.h>

#include "raylab/texture.h"

/* 2^32: lattice coordinates are taken modulo this, so the lattice repeats
 * only every 4294967296 units. */
#define LATTICE_PERIOD 4294967296.0

/* Improved noise with unnormalised edge gradients peaks at about +-1.0364
 * (a hill-climbing search found 1.03635 and -1.00846); this scale keeps the
 * result within [-1, 1] without clipping: the extremes become +-0.9991. */
#define NOISE_SCALE 0.964

/* Perlin 2002: the gradients are the twelve edge midpoints of a cube,
 * which avoids the clumping of random unit vectors. */
static const vec3 lattice_gradients[12] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1},
    {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

/* Turbulence (see turbulence_displace) samples each octave at a different
 * non-integer offset, so that the integer points, where every octave's
 * noise would be 0, are displaced too. */
static const vec3 octave_offsets[TURBULENCE_OCTAVES] = {
    {0.1234, 0.5678, 0.9123}, {0.3759, 0.8642, 0.2468}, {0.6180, 0.1414, 0.7320},
    {0.2718, 0.4142, 0.5772}, {0.8660, 0.3183, 0.6931}, {0.4472, 0.7071, 0.1732}};

/* The 32-bit finaliser of MurmurHash3 (Appleby): every input bit affects
 * every output bit. Unsigned arithmetic wraps, as intended. */
static uint32_t mix32(uint32_t h)
{
    h ^= h >> 16;
    h = (uint32_t)(h * 0x85ebca6bu);
    h ^= h >> 13;
    h = (uint32_t)(h * 0xc2b2ae35u);
    h ^= h >> 16;
    return h;
}

/* An integral double (finite) to its lattice coordinate modulo 2^32. fmod
 * is exact, so this is well defined for every magnitude; the common case
 * skips it (converting a negative long to uint32_t is also modulo 2^32). */
static uint32_t lattice_coordinate(double integral)
{
    double m;
    if (integral > -2147483648.0 && integral < 2147483648.0)
        return (uint32_t)(long)integral;
    m = fmod(integral, LATTICE_PERIOD);
    if (m < 0.0)
        m += LATTICE_PERIOD;
    return (uint32_t)m;
}

/* Perlin 2002: 6t^5 - 15t^4 + 10t^3, whose first and second derivatives
 * vanish at 0 and 1, so the noise is C2 across cell faces. */
static double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

static double lerp(double a, double b, double t) { return a + t * (b - a); }

/* The hashes of a cell's eight corners. A corner (x, y, z) of a channel
 * hashes as mix32(mix32(mix32(mix32(channel * A + B) ^ x) ^ (y + C)) ^
 * (z + D)): each coordinate is mixed in turn, so swapping coordinates gives
 * unrelated values, and the corners share the first steps (14 mixes per
 * cell instead of 32). */
typedef struct cell_hashes {
    uint32_t corner[2][2][2]; /* [dx][dy][dz] */
} cell_hashes;

static void hash_cell(uint32_t x, uint32_t y, uint32_t z, unsigned channel, cell_hashes *out)
{
    uint32_t seed = mix32((uint32_t)(channel * 0x9e3779b9u + 0x7f4a7c15u));
    int dx, dy, dz;
    for (dx = 0; dx < 2; dx++) {
        uint32_t hx = mix32(seed ^ (uint32_t)(x + (uint32_t)dx));
        for (dy = 0; dy < 2; dy++) {
            uint32_t hxy = mix32(hx ^ (uint32_t)(y + (uint32_t)dy + 0x632be5abu));
            for (dz = 0; dz < 2; dz++)
                out->corner[dx][dy][dz] = mix32(hxy ^ (uint32_t)(z + (uint32_t)dz + 0x85157af5u));
        }
    }
}

/* The contribution of one corner (dx, dy, dz each 0 or 1): its gradient
 * dotted with the vector from the corner to the point at `offset` (0..1
 * from the cell's lowest corner). */
static double corner_value(const cell_hashes *h, vec3 offset, int dx, int dy, int dz)
{
    const vec3 *g = &lattice_gradients[h->corner[dx][dy][dz] % 12u];
    return g->x * (offset.x - dx) + g->y * (offset.y - dy) + g->z * (offset.z - dz);
}

/* Trilinear interpolation of the corner values with faded weights. */
static double interpolate_cell(const cell_hashes *h, vec3 o)
{
    double u = fade(o.x), v = fade(o.y), w = fade(o.z);
    double x00 = lerp(corner_value(h, o, 0, 0, 0), corner_value(h, o, 1, 0, 0), u);
    double x10 = lerp(corner_value(h, o, 0, 1, 0), corner_value(h, o, 1, 1, 0), u);
    double x01 = lerp(corner_value(h, o, 0, 0, 1), corner_value(h, o, 1, 0, 1), u);
    double x11 = lerp(corner_value(h, o, 0, 1, 1), corner_value(h, o, 1, 1, 1), u);
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

double noise3_channel(vec3 p, unsigned channel)
{
    cell_hashes hashes;
    double fx = floor(p.x), fy = floor(p.y), fz = floor(p.z), n;
    if (!isfinite(fx) || !isfinite(fy) || !isfinite(fz))
        return 0.0;
    hash_cell(lattice_coordinate(fx), lattice_coordinate(fy), lattice_coordinate(fz), channel, &hashes);
    n = NOISE_SCALE * interpolate_cell(&hashes, vec3_make(p.x - fx, p.y - fy, p.z - fz));
    /* Never taken (see NOISE_SCALE); states the contract. */
    return n < -1.0 ? -1.0 : n > 1.0 ? 1.0 : n;
}

double noise3(vec3 p) { return noise3_channel(p, 0u); }

vec3 noise3_vector(vec3 p)
{
    return vec3_make(noise3_channel(p, 1u), noise3_channel(p, 2u), noise3_channel(p, 3u));
}

/* 4.4.12: q = p + intensity * sum_{k=0}^{5} 2^-k N(2^k p + o_k), where N is
 * the vector noise and o_k the octave offsets: each octave has half the
 * amplitude and twice the frequency of the one before. Intensity 0 costs
 * nothing and returns p itself. */
vec3 turbulence_displace(vec3 p, double intensity)
{
    vec3 sum = vec3_make(0.0, 0.0, 0.0);
    double amplitude = 1.0, frequency = 1.0;
    int k;
    if (intensity == 0.0)
        return p;
    for (k = 0; k < TURBULENCE_OCTAVES; k++) {
        vec3 q = vec3_add(vec3_scale(p, frequency), octave_offsets[k]);
        sum = vec3_add_scaled(sum, noise3_vector(q), amplitude);
        amplitude *= 0.5;
        frequency *= 2.0;
    }
    return vec3_add_scaled(p, sum, intensity);
}

/* Three-component vectors in double precision: points, directions, normals.
 * Coordinates are right-handed with z up (4.1): x right, y away, z up. */
#ifndef RAYLAB_VEC3_H
#define RAYLAB_VEC3_H

#include <float.h>
#include <math.h>

#define RL_PI 3.14159265358979323846

typedef struct vec3 {
    double x, y, z;
} vec3;

static inline vec3 vec3_make(double x, double y, double z)
{
    vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static inline vec3 vec3_add(vec3 a, vec3 b) { return vec3_make(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 vec3_sub(vec3 a, vec3 b) { return vec3_make(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 vec3_scale(vec3 a, double s) { return vec3_make(a.x * s, a.y * s, a.z * s); }
static inline vec3 vec3_mul(vec3 a, vec3 b) { return vec3_make(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline vec3 vec3_neg(vec3 a) { return vec3_make(-a.x, -a.y, -a.z); }
static inline double vec3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

static inline vec3 vec3_cross(vec3 a, vec3 b)
{
    return vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* a + b * s */
static inline vec3 vec3_add_scaled(vec3 a, vec3 b, double s)
{
    return vec3_make(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}

static inline double vec3_length(vec3 a) { return sqrt(vec3_dot(a, a)); }

/* Unit vector along a; the zero vector stays zero. Uses hypot-style scaling so
 * that very small and very large vectors normalise without under/overflow. */
static inline double vec3_max_abs(vec3 a)
{
    /* Plain comparisons, not fmax: this is on every ray's path. */
    double x = fabs(a.x), y = fabs(a.y), z = fabs(a.z);
    double m = x > y ? x : y;
    return m > z ? m : z;
}

static inline vec3 vec3_normalize(vec3 a)
{
    double m = vec3_max_abs(a);
    if (m == 0.0 || !isfinite(m))
        return m == 0.0 ? a : vec3_make(0.0, 0.0, 0.0);
    if (m < DBL_MIN) {
        /* a subnormal largest component: 1 / m may overflow to infinity
         * (and 0 * infinity is NaN). Scaling by 2^600 is exact. */
        a = vec3_scale(a, 0x1p600);
        m *= 0x1p600;
    }
    a = vec3_scale(a, 1.0 / m);
    return vec3_scale(a, 1.0 / sqrt(vec3_dot(a, a)));
}

static inline vec3 vec3_min(vec3 a, vec3 b) { return vec3_make(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z)); }
static inline vec3 vec3_max(vec3 a, vec3 b) { return vec3_make(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z)); }
static inline vec3 vec3_abs(vec3 a) { return vec3_make(fabs(a.x), fabs(a.y), fabs(a.z)); }

/* Component by index 0, 1, 2. */
static inline double vec3_get(vec3 a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }

#endif

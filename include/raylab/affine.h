/* Affine maps of 3-space: p' = L p + t, stored as a 3x4 row-major matrix.
 * 4.6: transforms apply in the order written, so a sequence of steps
 * s1, s2, ... composes as ... * s2 * s1. */
#ifndef RAYLAB_AFFINE_H
#define RAYLAB_AFFINE_H

#include "raylab/vec3.h"

typedef struct affine {
    double m[3][4];
} affine;

affine affine_identity(void);
affine affine_scaling(vec3 factors);
affine affine_translation(vec3 offset);

/* 4.6.3: degrees about x, then y, then z, right-hand rule. Multiples of 90
 * degrees give exact 0 and +-1 entries. */
affine affine_rotation_degrees(vec3 degrees);

/* The map "apply inner, then outer". */
affine affine_compose(const affine *outer, const affine *inner);

int affine_is_identity(const affine *a);

static inline vec3 affine_point(const affine *a, vec3 p)
{
    const double (*m)[4] = a->m;
    return vec3_make(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
                     m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
                     m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]);
}

static inline vec3 affine_vector(const affine *a, vec3 v)
{
    const double (*m)[4] = a->m;
    return vec3_make(m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                     m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z);
}

/* Normals transform by the inverse transpose: pass the inverse of the map
 * that carries points, get the (unnormalised) transformed normal. */
static inline vec3 affine_normal(const affine *inverse, vec3 n)
{
    const double (*m)[4] = inverse->m;
    return vec3_make(m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z, m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
                     m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z);
}

/* A map with its inverse, as objects carry them: to_world takes object
 * space to world space, to_local the other way. */
typedef struct xform {
    affine to_world;
    affine to_local;
    int is_identity;
} xform;

xform xform_identity(void);

/* 4.6.1-4.6.3 as maps with their exact inverses (a scale's inverse uses
 * 1/factor, a rotation's is its transpose), so that long sequences stay
 * precise. Scale factors must be non-zero. */
xform xform_scale(vec3 factors);
xform xform_move(vec3 offset);
xform xform_rotate(vec3 degrees);

/* current becomes "current, then outer". */
void xform_then(xform *current, const xform *outer);

#endif

/* Axis-aligned bounding boxes in world space. An unbounded shape (a plane, an
 * inverted sphere) has infinite extents; bbox_is_finite tells them apart. */
#ifndef RAYLAB_BBOX_H
#define RAYLAB_BBOX_H

#include "raylab/vec3.h"

typedef struct bbox {
    vec3 lo, hi;
} bbox;

static inline bbox bbox_make(vec3 lo, vec3 hi)
{
    bbox b;
    b.lo = lo;
    b.hi = hi;
    return b;
}

/* The box that contains nothing: the identity of bbox_union. */
static inline bbox bbox_empty(void)
{
    return bbox_make(vec3_make(INFINITY, INFINITY, INFINITY), vec3_make(-INFINITY, -INFINITY, -INFINITY));
}

static inline bbox bbox_infinite(void)
{
    return bbox_make(vec3_make(-INFINITY, -INFINITY, -INFINITY), vec3_make(INFINITY, INFINITY, INFINITY));
}

static inline bbox bbox_union(bbox a, bbox b) { return bbox_make(vec3_min(a.lo, b.lo), vec3_max(a.hi, b.hi)); }
static inline bbox bbox_intersection(bbox a, bbox b) { return bbox_make(vec3_max(a.lo, b.lo), vec3_min(a.hi, b.hi)); }
static inline bbox bbox_add_point(bbox a, vec3 p) { return bbox_make(vec3_min(a.lo, p), vec3_max(a.hi, p)); }

static inline int bbox_is_empty(bbox a) { return a.lo.x > a.hi.x || a.lo.y > a.hi.y || a.lo.z > a.hi.z; }

static inline int bbox_is_finite(bbox a)
{
    return isfinite(a.lo.x) && isfinite(a.lo.y) && isfinite(a.lo.z) && isfinite(a.hi.x) && isfinite(a.hi.y) &&
           isfinite(a.hi.z);
}

static inline vec3 bbox_centre(bbox a) { return vec3_scale(vec3_add(a.lo, a.hi), 0.5); }

static inline double bbox_surface_area(bbox a)
{
    vec3 d = vec3_sub(a.hi, a.lo);
    if (bbox_is_empty(a))
        return 0.0;
    return 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

#endif

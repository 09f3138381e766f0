/* 4.2.1 Sphere: default centre 0 0 0, radius 1. */
#ifndef RAYLAB_GEOM_SPHERE_H
#define RAYLAB_GEOM_SPHERE_H

#include <float.h>
#include <math.h>

#include "geom/shape.h"

typedef struct sphere_shape {
    object base;
    vec3 centre;
    double radius; /* > 0 */
} sphere_shape;

extern const shape_ops sphere_ops;

/* NULL when out of memory. */
object *sphere_new(vec3 centre, double radius);

/* Where the line origin + t * direction is inside the sphere of the given
 * radius centred at origin - oc (oc = origin - centre): t0 <= t1, or 0 when
 * the line misses. The discriminant comes from the squared distance of the
 * centre to the line, so that a small sphere far away keeps its shape (Ray
 * Tracing Gems ch. 7). Shared with the ellipsoid. */
static inline int sphere_line_chord(vec3 oc, vec3 direction, double radius, double *t0, double *t1)
{
    double a = vec3_dot(direction, direction);
    double b = vec3_dot(oc, direction); /* half the linear coefficient */
    double c = vec3_dot(oc, oc) - radius * radius;
    double distance, discriminant, squared;
    vec3 nearest;
    if (!(a > 0.0))
        return 0;
    /* b^2 - a c = a (r^2 - |oc - (b / a) d|^2): the distance from the centre
     * to the line is computed directly instead of as the difference of two
     * large numbers (Haines et al., Ray Tracing Gems ch. 7, eq. 7.5). Most
     * lines miss: compare squares before taking the root. */
    nearest = vec3_add_scaled(oc, direction, -b / a);
    squared = vec3_dot(nearest, nearest);
    if (squared > radius * radius * (1.0 + 4.0 * DBL_EPSILON))
        return 0;
    distance = sqrt(squared);
    discriminant = a * ((radius - distance) * (radius + distance));
    if (!(discriminant >= 0.0))
        return 0;
    quadratic_roots(a, b, c, discriminant, t0, t1);
    return 1;
}

/* The nearest t with tmin < t < tmax where the ray from origin (oc =
 * origin - centre, in the sphere's own space) meets the sphere: the whole
 * of a sphere's intersection test, here so that the world can run it on
 * its own copy of an untransformed sphere with the same arithmetic. A ray
 * that starts outside and moves away has both roots behind it: no
 * division, no root (the common case in a field of objects). */
static inline int sphere_ray_nearest(vec3 oc, vec3 direction, double radius, double tmin, double tmax, double *t)
{
    double t0, t1;
    if (tmin >= 0.0 && vec3_dot(oc, direction) > 0.0 && vec3_dot(oc, oc) > radius * radius)
        return 0;
    if (!sphere_line_chord(oc, direction, radius, &t0, &t1))
        return 0;
    if (t0 > tmin && t0 < tmax) {
        *t = t0;
        return 1;
    }
    if (t1 > tmin && t1 < tmax) {
        *t = t1;
        return 1;
    }
    return 0;
}

#endif

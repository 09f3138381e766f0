/* 4.2.1 Sphere: default centre 0 0 0, radius 1. */
#ifndef RAYLAB_GEOM_SPHERE_H
#define RAYLAB_GEOM_SPHERE_H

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
int sphere_line_chord(vec3 oc, vec3 direction, double radius, double *t0, double *t1);

#endif

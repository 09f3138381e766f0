/* 4.2.3 Plane: the points whose distance along the unit normal is offset.
 * Default normal 0 0 1, offset 0. In CSG the inside is the side opposite
 * the normal (4.3). */
#ifndef RAYLAB_GEOM_PLANE_H
#define RAYLAB_GEOM_PLANE_H

#include "geom/shape.h"

typedef struct plane_shape {
    object base;
    vec3 normal;   /* unit length (normalised by plane_new) */
    double offset;
    vec3 world_normal; /* normal_to_world of an untransformed plane: normal, normalised again */
} plane_shape;

extern const shape_ops plane_ops;

/* normal must be non-zero; it is normalised. */
object *plane_new(vec3 normal, double offset);

/* Where the ray origin + t * direction meets the plane normal . p = offset,
 * in the plane's own space: the whole of a plane's intersection test, here
 * so that the world can run it on its own copy of an untransformed plane
 * with the same arithmetic. 0 when parallel or outside tmin < t < tmax. */
static inline int plane_ray_hit(vec3 normal, double offset, vec3 origin, vec3 direction, double tmin, double tmax,
                                double *t)
{
    double along = vec3_dot(normal, direction);
    if (along == 0.0)
        return 0;
    *t = (offset - vec3_dot(normal, origin)) / along;
    return *t > tmin && *t < tmax;
}

#endif

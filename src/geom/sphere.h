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

#endif

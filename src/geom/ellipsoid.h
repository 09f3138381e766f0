/* 4.2.2 Ellipsoid: default centre 0 0 0, radii 1 1 1. */
#ifndef RAYLAB_GEOM_ELLIPSOID_H
#define RAYLAB_GEOM_ELLIPSOID_H

#include "geom/shape.h"

typedef struct ellipsoid_shape {
    object base;
    vec3 centre;
    vec3 radii; /* each > 0 */
} ellipsoid_shape;

extern const shape_ops ellipsoid_ops;

object *ellipsoid_new(vec3 centre, vec3 radii);

#endif

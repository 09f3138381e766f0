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
} plane_shape;

extern const shape_ops plane_ops;

/* normal must be non-zero; it is normalised. */
object *plane_new(vec3 normal, double offset);

#endif

/* 4.2.7 Disc: flat, two-sided, no inside. Default centre 0 0 0, normal
 * 0 0 1, radius 1. */
#ifndef RAYLAB_GEOM_DISC_H
#define RAYLAB_GEOM_DISC_H

#include "geom/shape.h"

typedef struct disc_shape {
    object base;
    vec3 centre;
    vec3 normal; /* unit length */
    double radius;
    double offset; /* normal . centre, correctly rounded; set by disc_new and prepare */
} disc_shape;

extern const shape_ops disc_ops;

/* normal must be non-zero; it is normalised. */
object *disc_new(vec3 centre, vec3 normal, double radius);

#endif

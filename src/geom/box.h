/* 4.2.4 Box: axis-aligned between two corners given in any order. Default
 * corners 0 0 0 and 1 1 1. */
#ifndef RAYLAB_GEOM_BOX_H
#define RAYLAB_GEOM_BOX_H

#include "geom/shape.h"

typedef struct box_shape {
    object base;
    vec3 lo, hi; /* sorted per axis by box_new */
} box_shape;

extern const shape_ops box_ops;

object *box_new(vec3 corner_a, vec3 corner_b);

#endif

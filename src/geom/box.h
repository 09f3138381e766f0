/* 4.2.4 Box: axis-aligned between two corners given in any order. Default
 * corners 0 0 0 and 1 1 1. */
#ifndef RAYLAB_GEOM_BOX_H
#define RAYLAB_GEOM_BOX_H

#include "geom/shape.h"

typedef struct box_shape {
    object base;
    vec3 lo, hi; /* sorted per axis by box_new */
} box_shape;

/* hit.part of a box: the face, 2 * axis + (1 on the high side). */
enum box_face {
    BOX_FACE_LOW_X,
    BOX_FACE_HIGH_X,
    BOX_FACE_LOW_Y,
    BOX_FACE_HIGH_Y,
    BOX_FACE_LOW_Z,
    BOX_FACE_HIGH_Z
};

extern const shape_ops box_ops;

object *box_new(vec3 corner_a, vec3 corner_b);

#endif

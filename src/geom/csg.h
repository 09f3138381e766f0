/* 4.3 Constructive solid geometry: and, or, minus, plus over closed shapes,
 * nested to any depth. Minus is and with the following shape inverted, so
 * and and minus may mix in one section. */
#ifndef RAYLAB_GEOM_CSG_H
#define RAYLAB_GEOM_CSG_H

#include "geom/shape.h"

typedef enum csg_operator {
    CSG_AND, /* also minus: the child is complemented */
    CSG_OR,
    CSG_PLUS
} csg_operator;

typedef struct csg_child {
    object *shape;
    int complemented; /* written after `minus` */
} csg_child;

typedef struct csg_shape {
    object base;
    csg_operator op;
    csg_child *children;
    int child_count, child_capacity;
} csg_shape;

extern const shape_ops csg_ops;

object *csg_new(csg_operator op);
/* Appends a child (owned by the scene, not by the CSG). 0, or -1 when out
 * of memory. */
int csg_add(object *csg, object *child, int complemented);

#endif

/* 4.2.8 Cylinder: closed by a disc at each end. Default radius 1, start
 * 0 0 0, end 0 0 1. hit.part: AXIS_SHAPE_SIDE, AXIS_SHAPE_START_CAP or
 * AXIS_SHAPE_END_CAP (geom/axis_frame.h). */
#ifndef RAYLAB_GEOM_CYLINDER_H
#define RAYLAB_GEOM_CYLINDER_H

#include "geom/axis_frame.h"
#include "geom/shape.h"

typedef struct cylinder_shape {
    object base;
    vec3 start, end;
    double radius;
    axis_frame frame; /* from start and end: set by cylinder_new and prepare */
} cylinder_shape;

extern const shape_ops cylinder_ops;

object *cylinder_new(vec3 start, vec3 end, double radius);

#endif

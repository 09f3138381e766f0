/* 4.2.9 Cone: a radius at each end, closed by discs (a radius of 0 is a
 * point). Default start 0 0 0, end 0 0 1, radii 1 and 0. hit.part:
 * AXIS_SHAPE_SIDE, AXIS_SHAPE_START_CAP or AXIS_SHAPE_END_CAP
 * (geom/axis_frame.h); the apex is part of the side. */
#ifndef RAYLAB_GEOM_CONE_H
#define RAYLAB_GEOM_CONE_H

#include "geom/axis_frame.h"
#include "geom/shape.h"

typedef struct cone_shape {
    object base;
    vec3 start, end;
    double start_radius, end_radius; /* >= 0, not both 0 */
    axis_frame frame; /* from start and end: set by cone_new and prepare */
    double slope;     /* (end_radius - start_radius) / height */
} cone_shape;

extern const shape_ops cone_ops;

object *cone_new(vec3 start, vec3 end, double start_radius, double end_radius);

#endif

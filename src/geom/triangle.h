/* 4.2.5 Triangle: three corners; default (0,0,0), (1,1,1), (-1,1,1).
 * Two-sided, no inside. Intersection is watertight (Woop, Benthin and Wald
 * 2013) so that no ray slips between triangles sharing an edge. */
#ifndef RAYLAB_GEOM_TRIANGLE_H
#define RAYLAB_GEOM_TRIANGLE_H

#include "geom/shape.h"

typedef struct triangle_shape {
    object base;
    vec3 corner[3];
} triangle_shape;

extern const shape_ops triangle_ops;

object *triangle_new(vec3 a, vec3 b, vec3 c);

/* The watertight test shared with trianglelist: the ray in the triangle's
 * space. Returns 1 with t and barycentrics (u for b, v for c) when
 * tmin < t < tmax. */
int triangle_hit_watertight(vec3 a, vec3 b, vec3 c, const ray *r, double tmin, double tmax, double *t, double *u,
                            double *v);

#endif

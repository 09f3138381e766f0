/* 4.2.5 Triangle: three corners; default (0,0,0), (1,1,1), (-1,1,1).
 * Two-sided, no inside. Intersection is watertight (Woop, Benthin and Wald
 * 2013) so that no ray slips between triangles sharing an edge. */
#ifndef RAYLAB_GEOM_TRIANGLE_H
#define RAYLAB_GEOM_TRIANGLE_H

#include "geom/shape.h"

typedef struct triangle_shape {
    object base;
    vec3 corner[3]; /* object space; the normal is (b - a) x (c - a) */
} triangle_shape;

extern const shape_ops triangle_ops;

/* NULL when out of memory. */
object *triangle_new(vec3 a, vec3 b, vec3 c);

/* The watertight test shared with trianglelist: the ray in the triangle's
 * space. Returns 1 with t and barycentrics (u for b, v for c) when
 * tmin < t < tmax. */
int triangle_hit_watertight(vec3 a, vec3 b, vec3 c, const ray *r, double tmin, double tmax, double *t, double *u,
                            double *v);

/* The per-ray half of the watertight test (Woop et al. 2013, section 3):
 * the axis the ray mostly follows becomes z, and a shear maps the ray onto
 * the +z axis. A mesh sets it up once per ray and tests many triangles. */
typedef struct watertight_ray {
    double origin[3];
    int kx, ky, kz;
    double shear_x, shear_y, shear_z;
} watertight_ray;

/* 0 when the ray can hit something, -1 when its direction is zero or not
 * finite (it then hits nothing). */
int watertight_ray_init(watertight_ray *w, const ray *r);

/* The per-triangle half; same results as triangle_hit_watertight. */
int watertight_ray_hit(const watertight_ray *w, vec3 a, vec3 b, vec3 c, double tmin, double tmax, double *t,
                       double *u, double *v);

/* Zero area as far as double precision can tell: the edge cross product is
 * below the rounding error of computing it (or a corner is not finite).
 * prepare() leaves such triangles out. */
int triangle_is_degenerate(vec3 a, vec3 b, vec3 c);

/* The unnormalised geometric normal (b - a) x (c - a). */
static inline vec3 triangle_geometric_normal(vec3 a, vec3 b, vec3 c)
{
    return vec3_cross(vec3_sub(b, a), vec3_sub(c, a));
}

/* The point with barycentrics (1 - u - v, u, v): more accurate than
 * origin + t direction, and on the triangle's plane up to rounding. */
static inline vec3 triangle_barycentric_point(vec3 a, vec3 b, vec3 c, double u, double v)
{
    double w = 1.0 - u - v;
    return vec3_make(w * a.x + u * b.x + v * c.x, w * a.y + u * b.y + v * c.y, w * a.z + u * b.z + v * c.z);
}

#endif

/* 4.2.5 Triangle: three corners; default (0,0,0), (1,1,1), (-1,1,1).
 * Two-sided, no inside. Intersection is watertight (Woop, Benthin and Wald
 * 2013) so that no ray slips between triangles sharing an edge. */
#ifndef RAYLAB_GEOM_TRIANGLE_H
#define RAYLAB_GEOM_TRIANGLE_H

#include <math.h>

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

/* The per-triangle half; same results as triangle_hit_watertight. Inline,
 * so that a mesh's leaf loop runs without calls. */
/* A vertex relative to the ray origin, sheared so that the ray is the +z
 * axis (Woop et al. 2013, section 3). The same vertex gives bitwise the same
 * result in every triangle, which is what makes shared edges agree. */
typedef struct sheared_vertex {
    double x, y, z;
} sheared_vertex;

static inline sheared_vertex shear_vertex(const watertight_ray *w, vec3 p)
{
    double relative[3];
    sheared_vertex s;
    relative[0] = p.x - w->origin[0];
    relative[1] = p.y - w->origin[1];
    relative[2] = p.z - w->origin[2];
    s.x = relative[w->kx] - w->shear_x * relative[w->kz];
    s.y = relative[w->ky] - w->shear_y * relative[w->kz];
    s.z = w->shear_z * relative[w->kz];
    return s;
}

/* The 2-D edge function of edge p -> q at the origin: q.x p.y - q.y p.x.
 * When it rounds to exactly zero the two products rounded to the same
 * double, so the exact value is the difference of their rounding errors,
 * which fma() gives exactly (barring underflow). This is our double
 * precision counterpart of the paper's fallback "recompute in higher
 * precision when U, V or W is 0": the sign becomes exact, and because it
 * depends on the edge alone, a neighbour that shares the edge (in either
 * direction) computes exactly the negated value, so the edge stays tight. */
static inline double edge_function(sheared_vertex p, sheared_vertex q)
{
    double left = q.x * p.y, right = q.y * p.x;
    double e = left - right;
    if (e == 0.0)
        e = fma(q.x, p.y, -left) - fma(q.y, p.x, -right);
    return e;
}

static inline int watertight_ray_hit(const watertight_ray *w, vec3 a, vec3 b, vec3 c, double tmin, double tmax,
                                     double *t, double *u, double *v)
{
    sheared_vertex sa = shear_vertex(w, a), sb = shear_vertex(w, b), sc = shear_vertex(w, c);
    double weight_a = edge_function(sb, sc);
    double weight_b = edge_function(sc, sa);
    double weight_c = edge_function(sa, sb);
    double det, distance;
    /* A zero weight is on the edge and accepted with either sign, so a ray
     * through a shared edge hits both triangles rather than neither. */
    if ((weight_a < 0.0 || weight_b < 0.0 || weight_c < 0.0) && (weight_a > 0.0 || weight_b > 0.0 || weight_c > 0.0))
        return 0;
    det = weight_a + weight_b + weight_c;
    if (det == 0.0 || !isfinite(det))
        return 0; /* the ray lies in the triangle's plane: it grazes, no hit */
    /* The weights share det's sign, so distance / det is a convex
     * combination of the vertex depths: no cancellation, even for slivers. */
    distance = (weight_a * sa.z + weight_b * sb.z + weight_c * sc.z) / det;
    if (!(distance > tmin && distance < tmax))
        return 0;
    *t = distance;
    *u = weight_b / det;
    *v = weight_c / det;
    return 1;
}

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

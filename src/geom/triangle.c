/* 4.2.5 Triangle, and the watertight ray/triangle test that trianglelist
 * shares: Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection",
 * JCGT 2(1), 2013. */
#include "geom/triangle.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

int watertight_ray_init(watertight_ray *w, const ray *r)
{
    double d[3];
    int swap;
    d[0] = r->direction.x;
    d[1] = r->direction.y;
    d[2] = r->direction.z;
    w->origin[0] = r->origin.x;
    w->origin[1] = r->origin.y;
    w->origin[2] = r->origin.z;
    /* Section 3: z is the dimension where the direction is largest; x and
     * y follow cyclically and swap when d_z < 0, keeping the winding. */
    w->kz = fabs(d[0]) > fabs(d[1]) ? (fabs(d[0]) > fabs(d[2]) ? 0 : 2) : (fabs(d[1]) > fabs(d[2]) ? 1 : 2);
    w->kx = (w->kz + 1) % 3;
    w->ky = (w->kx + 1) % 3;
    if (!(fabs(d[w->kz]) > 0.0) || !isfinite(d[0]) || !isfinite(d[1]) || !isfinite(d[2])) {
        w->shear_x = w->shear_y = w->shear_z = 0.0;
        return -1;
    }
    swap = d[w->kz] < 0.0;
    if (swap) {
        int k = w->kx;
        w->kx = w->ky;
        w->ky = k;
    }
    w->shear_x = d[w->kx] / d[w->kz];
    w->shear_y = d[w->ky] / d[w->kz];
    w->shear_z = 1.0 / d[w->kz];
    return 0;
}

int triangle_hit_watertight(vec3 a, vec3 b, vec3 c, const ray *r, double tmin, double tmax, double *t, double *u,
                            double *v)
{
    watertight_ray w;
    if (watertight_ray_init(&w, r) != 0)
        return 0;
    return watertight_ray_hit(&w, a, b, c, tmin, tmax, t, u, v);
}

int triangle_is_degenerate(vec3 a, vec3 b, vec3 c)
{
    vec3 e1 = vec3_sub(b, a), e2 = vec3_sub(c, a);
    double m1 = vec3_max_abs(e1), m2 = vec3_max_abs(e2);
    vec3 n;
    if (!isfinite(m1) || !isfinite(m2) || m1 == 0.0 || m2 == 0.0)
        return 1;
    /* Scaled to unit size so that neither huge nor tiny triangles overflow;
     * the sine of the angle at a is then |n| / (|e1| |e2|). Below a few
     * ulps the corners are collinear within the rounding of the cross
     * product itself, and the plane (hence the normal) is undefined. */
    e1 = vec3_scale(e1, 1.0 / m1);
    e2 = vec3_scale(e2, 1.0 / m2);
    n = vec3_cross(e1, e2);
    return vec3_length(n) <= 4.0 * DBL_EPSILON * vec3_length(e1) * vec3_length(e2);
}

static const triangle_shape *as_triangle(const object *o) { return (const triangle_shape *)o; }

static int triangle_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const triangle_shape *tri = as_triangle(o);
    ray local = ray_to_local(o, r);
    double t, u, v;
    (void)ctx;
    if (!triangle_hit_watertight(tri->corner[0], tri->corner[1], tri->corner[2], &local, tmin, tmax, &t, &u, &v))
        return 0;
    out->t = t;
    out->object = o;
    out->part = 0;
    out->u = u;
    out->v = v;
    out->flipped = 0;
    return 1;
}

static vec3 triangle_surface_point(const object *o, const hit *h, const ray *r)
{
    const triangle_shape *tri = as_triangle(o);
    (void)r;
    return point_to_world(o, triangle_barycentric_point(tri->corner[0], tri->corner[1], tri->corner[2], h->u, h->v));
}

static vec3 triangle_normal(const object *o, const hit *h, vec3 point)
{
    const triangle_shape *tri = as_triangle(o);
    (void)h;
    (void)point;
    /* 4.2.5 names no side: the geometric normal of the corner order, the
     * shading code faces it towards the viewer (two-sided). */
    return normal_to_world(o, triangle_geometric_normal(tri->corner[0], tri->corner[1], tri->corner[2]));
}

static bbox triangle_bounds(const object *o)
{
    const triangle_shape *tri = as_triangle(o);
    bbox local = bbox_add_point(bbox_add_point(bbox_add_point(bbox_empty(), tri->corner[0]), tri->corner[1]),
                                tri->corner[2]);
    return bbox_transform(&o->xf, local);
}

static int triangle_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    const triangle_shape *tri = as_triangle(o);
    (void)diag;
    (void)err;
    return triangle_is_degenerate(tri->corner[0], tri->corner[1], tri->corner[2]) ? 1 : 0;
}

static void triangle_destroy(object *o) { free(o); }

const shape_ops triangle_ops = {
    SHAPE_TRIANGLE, "triangle", 0, triangle_intersect,
    NULL, /* not closed: no crossings */
    triangle_surface_point, triangle_normal,
    NULL, /* no inside */
    triangle_bounds,
    NULL, /* no children */
    triangle_prepare, triangle_destroy,
    NULL, /* any hit: the intersection itself */
    NULL /* the surface point and the normal apart */};

object *triangle_new(vec3 a, vec3 b, vec3 c)
{
    triangle_shape *tri = malloc(sizeof *tri);
    if (!tri)
        return NULL;
    object_init(&tri->base, &triangle_ops);
    tri->corner[0] = a;
    tri->corner[1] = b;
    tri->corner[2] = c;
    return &tri->base;
}

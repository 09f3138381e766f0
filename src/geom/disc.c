/* 4.2.7 Disc: the points of the plane through the centre, orthogonal to the
 * normal, within radius of the centre. Flat and two-sided like the plane;
 * it has no inside, so it is not closed and cannot take part in CSG. */
#include "geom/disc.h"

#include <stdlib.h>

#include "geom/axis_frame.h"

/* a . b with twice the working precision, rounded once: Ogita, Rump and
 * Oishi, "Accurate Sum and Dot Product" (SIAM J. Sci. Comput. 2005),
 * algorithm Dot2, with fma giving each product's rounding error exactly.
 * The plane's offset is then as exact as a plane's written offset, so the
 * disc's rounding does not grow with the distance of the centre from the
 * hit point (a large disc seen near its rim). */
static double dot_compensated(vec3 a, vec3 b)
{
    double products[3], sum = 0.0, correction = 0.0;
    int i;
    products[0] = a.x * b.x;
    products[1] = a.y * b.y;
    products[2] = a.z * b.z;
    correction = fma(a.x, b.x, -products[0]) + fma(a.y, b.y, -products[1]) + fma(a.z, b.z, -products[2]);
    for (i = 0; i < 3; i++) {
        /* Knuth's TwoSum: sum + products[i] exactly as a rounded sum and its error. */
        double s = sum + products[i];
        double bv = s - sum;
        correction += (sum - (s - bv)) + (products[i] - bv);
        sum = s;
    }
    return sum + correction;
}

static int disc_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const disc_shape *d = (const disc_shape *)o;
    ray local = ray_to_local(o, r);
    double along = vec3_dot(d->normal, local.direction);
    double t;
    vec3 from_centre;
    (void)ctx;
    if (along == 0.0)
        return 0;
    t = (d->offset - vec3_dot(d->normal, local.origin)) / along;
    if (!(t > tmin && t < tmax))
        return 0;
    from_centre = vec3_sub(ray_at(&local, t), d->centre);
    if (!(vec3_dot(from_centre, from_centre) <= d->radius * d->radius))
        return 0;
    *out = hit_make(o, t, 0);
    return 1;
}

/* Projected onto the disc's plane (exactly along a coordinate axis). */
static vec3 disc_surface_point(const object *o, const hit *h, const ray *r)
{
    const disc_shape *d = (const disc_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 point = ray_at(&local, h->t);
    int axis = axis_of_unit_vector(d->normal);
    if (axis >= 0)
        point = vec3_with(point, axis, vec3_get(d->centre, axis));
    else
        point = vec3_add_scaled(point, d->normal, d->offset - vec3_dot(d->normal, point));
    return point_to_world(o, point);
}

static vec3 disc_normal(const object *o, const hit *h, vec3 point)
{
    const disc_shape *d = (const disc_shape *)o;
    (void)h;
    (void)point;
    return normal_to_world(o, d->normal);
}

/* The world image of the disc is an ellipse (axis_frame.h). */
static bbox disc_bounds(const object *o)
{
    const disc_shape *d = (const disc_shape *)o;
    vec3 e1, e2, half, centre = point_to_world(o, d->centre);
    orthonormal_basis(d->normal, &e1, &e2);
    half = disc_half_extents(o->xf.to_world.m, e1, e2, d->radius);
    return bbox_round_outward(bbox_make(vec3_sub(centre, half), vec3_add(centre, half)));
}

static int disc_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    disc_shape *d = (disc_shape *)o;
    (void)diag;
    (void)err;
    d->offset = dot_compensated(d->normal, d->centre);
    return 0;
}

static void disc_destroy(object *o) { free(o); }

const shape_ops disc_ops = {
    .kind = SHAPE_DISC,
    .name = "disc",
    .closed = 0,
    .intersect = disc_intersect,
    .crossings = NULL,
    .surface_point = disc_surface_point,
    .normal = disc_normal,
    .inside = NULL,
    .bounds = disc_bounds,
    .prepare = disc_prepare,
    .destroy = disc_destroy,
};

object *disc_new(vec3 centre, vec3 normal, double radius)
{
    disc_shape *d = malloc(sizeof *d);
    if (!d)
        return NULL;
    object_init(&d->base, &disc_ops);
    d->centre = centre;
    d->normal = vec3_normalize(normal);
    d->radius = radius;
    d->offset = dot_compensated(d->normal, d->centre);
    return &d->base;
}

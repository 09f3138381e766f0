/* 4.2.3 Plane: the points p with normal . p = offset. Two-sided for
 * shading; as a solid (4.3) it is the half-space normal . p <= offset, the
 * side opposite the normal ("the outside of a plane is the upside"). */
#include "geom/plane.h"

#include <stdlib.h>

#include "geom/axis_frame.h"

static int plane_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const plane_shape *p = (const plane_shape *)o;
    ray local = ray_to_local(o, r);
    double t;
    (void)ctx;
    if (!plane_ray_hit(p->normal, p->offset, local.origin, local.direction, tmin, tmax, &t))
        return 0;
    *out = hit_make(o, t, 0);
    return 1;
}

/* One crossing where the line is not parallel: entering when the ray runs
 * against the normal. At t = -infinity the line is inside exactly when it
 * runs along the normal; a parallel line stays on its origin's side. */
static int plane_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    const plane_shape *p = (const plane_shape *)o;
    ray local = ray_to_local(o, r);
    double along = vec3_dot(p->normal, local.direction);
    double height = vec3_dot(p->normal, local.origin) - p->offset;
    crossing c;
    (void)ctx;
    out->count = 0;
    if (along == 0.0) {
        out->inside_at_start = height <= 0.0;
        return 0;
    }
    out->inside_at_start = along > 0.0;
    c.hit = hit_make(o, -height / along, 0);
    c.entering = along < 0.0;
    return crossing_list_push(out, &c);
}

/* Projected onto the plane; along a coordinate axis the coordinate is set
 * to its exact value, so that the default plane gives z == 0.0 and a
 * checker pattern on it cannot speckle (4.4.3.1). */
static vec3 plane_surface_point(const object *o, const hit *h, const ray *r)
{
    const plane_shape *p = (const plane_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 point = ray_at(&local, h->t);
    int axis = axis_of_unit_vector(p->normal);
    if (axis >= 0)
        point = vec3_with(point, axis, p->offset * vec3_get(p->normal, axis) + 0.0);
    else
        point = vec3_add_scaled(point, p->normal, p->offset - vec3_dot(p->normal, point));
    return point_to_world(o, point);
}

static vec3 plane_normal(const object *o, const hit *h, vec3 point)
{
    const plane_shape *p = (const plane_shape *)o;
    (void)h;
    (void)point;
    return o->xf.is_identity ? p->world_normal : normal_to_world(o, p->normal);
}

static int plane_inside(const object *o, vec3 point)
{
    const plane_shape *p = (const plane_shape *)o;
    return vec3_dot(p->normal, point_to_local(o, point)) <= p->offset;
}

static bbox plane_bounds(const object *o)
{
    (void)o;
    return bbox_infinite();
}

static void plane_destroy(object *o) { free(o); }

const shape_ops plane_ops = {
    .kind = SHAPE_PLANE,
    .name = "plane",
    .closed = 1,
    .intersect = plane_intersect,
    .crossings = plane_crossings,
    .surface_point = plane_surface_point,
    .normal = plane_normal,
    .inside = plane_inside,
    .bounds = plane_bounds,
    .destroy = plane_destroy,
};

object *plane_new(vec3 normal, double offset)
{
    plane_shape *p = malloc(sizeof *p);
    if (!p)
        return NULL;
    object_init(&p->base, &plane_ops);
    p->normal = vec3_normalize(normal);
    p->offset = offset;
    p->world_normal = vec3_normalize(p->normal); /* (the same bits as normal_to_world's) */
    return &p->base;
}

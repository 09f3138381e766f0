/* 4.2.8 Cylinder: the points within radius of the axis from start to end,
 * "closed by two discs". Intersected in the canonical frame of its axis
 * (geom/axis_frame.h): the side is the circle x^2 + y^2 = r^2, the caps
 * the planes z = 0 and z = height. */
#include "geom/cylinder.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

/* The part of the canonical line inside the infinite cylinder. The
 * discriminant uses the distance of the axis to the line in the plane of
 * the circle, as for the sphere (Ray Tracing Gems ch. 7). A line parallel
 * to the axis is inside everywhere or nowhere. */
static int cylinder_side(vec3 o, vec3 d, double radius, chord *out)
{
    double a = d.x * d.x + d.y * d.y;
    double b = o.x * d.x + o.y * d.y;
    double c = o.x * o.x + o.y * o.y - radius * radius;
    double closest_x, closest_y, distance, discriminant;
    if (a == 0.0) {
        if (!(c <= 0.0))
            return 0;
        out->t_in = -INFINITY;
        out->t_out = INFINITY;
        out->part_in = out->part_out = -1;
        return 1;
    }
    closest_x = o.x - d.x * (b / a);
    closest_y = o.y - d.y * (b / a);
    distance = closest_x * closest_x + closest_y * closest_y;
    if (distance > radius * radius * (1.0 + 4.0 * DBL_EPSILON))
        return 0; /* most lines miss: no root needed */
    distance = sqrt(distance); /* hypot is several times slower */
    discriminant = a * ((radius - distance) * (radius + distance));
    if (!(discriminant >= 0.0))
        return 0;
    quadratic_roots(a, b, c, discriminant, &out->t_in, &out->t_out);
    out->part_in = out->part_out = AXIS_SHAPE_SIDE;
    return 1;
}

static int cylinder_chord(const object *o, const ray *r, chord *out)
{
    const cylinder_shape *c = (const cylinder_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 origin = axis_frame_point(&c->frame, c->start, local.origin);
    vec3 direction = axis_frame_vector(&c->frame, local.direction);
    chord caps, side;
    if (!axis_frame_slab(origin.z, direction.z, c->frame.height, &caps))
        return 0;
    if (!cylinder_side(origin, direction, c->radius, &side))
        return 0;
    return axis_frame_overlap(&caps, &side, out);
}

static int cylinder_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    return cylinder_chord(o, r, &c) && chord_nearest_hit(&c, o, tmin, tmax, out);
}

static int cylinder_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    out->count = 0;
    out->inside_at_start = 0;
    if (!cylinder_chord(o, r, &c))
        return 0;
    return chord_crossings(&c, o, out);
}

/* A cap hit is put on its plane (with the exact coordinate when the axis
 * runs along a coordinate axis), a side hit on the circle of its height. */
static vec3 cylinder_surface_point(const object *o, const hit *h, const ray *r)
{
    const cylinder_shape *c = (const cylinder_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 q = axis_frame_point(&c->frame, c->start, ray_at(&local, h->t));
    vec3 p;
    if (h->part == AXIS_SHAPE_SIDE) {
        q.z = fmin(fmax(q.z, 0.0), c->frame.height);
        q = axis_frame_at_radius(q, c->radius);
    } else {
        q.z = h->part == AXIS_SHAPE_START_CAP ? 0.0 : c->frame.height;
        if (hypot(q.x, q.y) > c->radius)
            q = axis_frame_at_radius(q, c->radius);
    }
    p = axis_frame_to_object(&c->frame, c->start, q);
    if (c->frame.aligned_axis >= 0 && h->part != AXIS_SHAPE_SIDE) {
        int axis = c->frame.aligned_axis;
        p = vec3_with(p, axis, vec3_get(h->part == AXIS_SHAPE_START_CAP ? c->start : c->end, axis));
    }
    return point_to_world(o, p);
}

static vec3 cylinder_normal(const object *o, const hit *h, vec3 point)
{
    const cylinder_shape *c = (const cylinder_shape *)o;
    vec3 q;
    if (h->part == AXIS_SHAPE_START_CAP)
        return normal_to_world(o, vec3_neg(c->frame.u));
    if (h->part == AXIS_SHAPE_END_CAP)
        return normal_to_world(o, c->frame.u);
    q = axis_frame_point(&c->frame, c->start, point_to_local(o, point));
    if (q.x == 0.0 && q.y == 0.0)
        return normal_to_world(o, c->frame.e1); /* on the axis: cannot be a side point */
    return normal_to_world(o, vec3_add(vec3_scale(c->frame.e1, q.x), vec3_scale(c->frame.e2, q.y)));
}

static int cylinder_inside(const object *o, vec3 point)
{
    const cylinder_shape *c = (const cylinder_shape *)o;
    vec3 q = axis_frame_point(&c->frame, c->start, point_to_local(o, point));
    return q.z >= 0.0 && q.z <= c->frame.height && q.x * q.x + q.y * q.y <= c->radius * c->radius;
}

/* The cylinder is the convex hull of its two caps: the union of the two
 * ellipses' boxes bounds it exactly. */
static bbox cylinder_bounds(const object *o)
{
    const cylinder_shape *c = (const cylinder_shape *)o;
    vec3 half = disc_half_extents(o->xf.to_world.m, c->frame.e1, c->frame.e2, c->radius);
    vec3 s = point_to_world(o, c->start), e = point_to_world(o, c->end);
    bbox b = bbox_union(bbox_make(vec3_sub(s, half), vec3_add(s, half)), bbox_make(vec3_sub(e, half), vec3_add(e, half)));
    return bbox_round_outward(b);
}

/* docs/geometry.md, "Cylinder (4.2.8) and cone (4.2.9)":
 * A zero-length axis is degenerate (the caller warns and leaves
 * the cylinder out); so is a radius the parser should have refused. */
static int cylinder_update(cylinder_shape *c)
{
    if (axis_frame_make(c->start, c->end, &c->frame) != 0)
        return 1;
    return !(c->radius > 0.0) || !isfinite(c->radius);
}

static int cylinder_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    (void)diag;
    (void)err;
    return cylinder_update((cylinder_shape *)o);
}

static void cylinder_destroy(object *o) { free(o); }

const shape_ops cylinder_ops = {
    .kind = SHAPE_CYLINDER,
    .name = "cylinder",
    .closed = 1,
    .intersect = cylinder_intersect,
    .crossings = cylinder_crossings,
    .surface_point = cylinder_surface_point,
    .normal = cylinder_normal,
    .inside = cylinder_inside,
    .bounds = cylinder_bounds,
    .prepare = cylinder_prepare,
    .destroy = cylinder_destroy,
};

object *cylinder_new(vec3 start, vec3 end, double radius)
{
    cylinder_shape *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    object_init(&c->base, &cylinder_ops);
    c->start = start;
    c->end = end;
    c->radius = radius;
    cylinder_update(c); /* a degenerate frame stays zero; prepare reports it */
    return &c->base;
}

/* 4.2.4 Box: the axis-aligned solid between two corners, intersected by
 * slabs (Kay and Kajiya 1986) in its own space. */
#include "geom/box.h"

#include <stdlib.h>

#include "geom/axis_frame.h"

static int box_chord(const object *o, const ray *r, chord *out)
{
    const box_shape *b = (const box_shape *)o;
    ray local = ray_to_local(o, r);
    int axis;
    out->t_in = -INFINITY;
    out->t_out = INFINITY;
    out->part_in = out->part_out = -1;
    for (axis = 0; axis < 3; axis++) {
        double origin = vec3_get(local.origin, axis), direction = vec3_get(local.direction, axis);
        double lo = vec3_get(b->lo, axis), hi = vec3_get(b->hi, axis);
        double t_lo, t_hi, near, far;
        if (direction == 0.0) {
            /* Parallel to this slab: inside it everywhere or nowhere (the
             * faces belong to the box, 4.3: solids are closed). */
            if (origin < lo || origin > hi)
                return 0;
            continue;
        }
        t_lo = (lo - origin) / direction;
        t_hi = (hi - origin) / direction;
        near = direction > 0.0 ? t_lo : t_hi;
        far = direction > 0.0 ? t_hi : t_lo;
        /* Strict comparisons: on a tie (a ray through an edge) the first
         * axis keeps the face. */
        if (near > out->t_in) {
            out->t_in = near;
            out->part_in = 2 * axis + (direction < 0.0);
        }
        if (far < out->t_out) {
            out->t_out = far;
            out->part_out = 2 * axis + (direction > 0.0);
        }
    }
    return out->part_in >= 0 && out->part_out >= 0 && out->t_in <= out->t_out;
}

static int box_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    return box_chord(o, r, &c) && chord_nearest_hit(&c, o, tmin, tmax, out);
}

static int box_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    out->count = 0;
    out->inside_at_start = 0;
    if (!box_chord(o, r, &c))
        return 0;
    return chord_crossings(&c, o, out);
}

/* The hit face's coordinate is set to the face's exact value (a face at
 * z = 2 yields z == 2.0) and the others are kept within the face. */
static vec3 box_surface_point(const object *o, const hit *h, const ray *r)
{
    const box_shape *b = (const box_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 point = vec3_min(vec3_max(ray_at(&local, h->t), b->lo), b->hi);
    int axis = h->part / 2;
    point = vec3_with(point, axis, vec3_get(h->part % 2 ? b->hi : b->lo, axis));
    return point_to_world(o, point);
}

static vec3 box_normal(const object *o, const hit *h, vec3 point)
{
    double sign = h->part % 2 ? 1.0 : -1.0;
    (void)point;
    return normal_to_world(o, vec3_with(vec3_make(0.0, 0.0, 0.0), h->part / 2, sign));
}

static int box_inside(const object *o, vec3 point)
{
    const box_shape *b = (const box_shape *)o;
    vec3 p = point_to_local(o, point);
    return p.x >= b->lo.x && p.x <= b->hi.x && p.y >= b->lo.y && p.y <= b->hi.y && p.z >= b->lo.z &&
           p.z <= b->hi.z;
}

static bbox box_bounds(const object *o)
{
    const box_shape *b = (const box_shape *)o;
    return bbox_transform(&o->xf, bbox_make(b->lo, b->hi));
}

static void box_destroy(object *o) { free(o); }

const shape_ops box_ops = {
    .kind = SHAPE_BOX,
    .name = "box",
    .closed = 1,
    .intersect = box_intersect,
    .crossings = box_crossings,
    .surface_point = box_surface_point,
    .normal = box_normal,
    .inside = box_inside,
    .bounds = box_bounds,
    .destroy = box_destroy,
};

object *box_new(vec3 corner_a, vec3 corner_b)
{
    box_shape *b = malloc(sizeof *b);
    if (!b)
        return NULL;
    object_init(&b->base, &box_ops);
    b->lo = vec3_min(corner_a, corner_b);
    b->hi = vec3_max(corner_a, corner_b);
    return &b->base;
}

/* 4.2.9 Cone: a frustum between a disc of start_radius at start and one of
 * end_radius at end, either of which may be a point. In the canonical frame
 * of its axis (geom/axis_frame.h) the side is x^2 + y^2 = (r0 + k z)^2 with
 * slope k = (r1 - r0) / height, the caps the planes z = 0 and z = height.
 * Within the caps r0 + k z >= 0, so the frustum is the part of that double
 * cone between them, and it is convex. */
#include "geom/cone.h"

#include <stdlib.h>

/* The radius at canonical height z. */
static double cone_radius_at(const cone_shape *c, double z) { return c->start_radius + c->slope * z; }

static chord cone_piece(double t_in, int part_in, double t_out, int part_out)
{
    chord c;
    c.t_in = t_in;
    c.t_out = t_out;
    c.part_in = part_in;
    c.part_out = part_out;
    return c;
}

/* The line inside the double cone in closed form, as up to two pieces
 * (infinite ends have part -1). f(t) = a t^2 + 2 b t + c <= 0 inside. */
static int cone_side_roots(const cone_shape *c, vec3 o, vec3 d, double t_offset, chord pieces[2])
{
    double kappa = c->slope * d.z, rho = cone_radius_at(c, o.z);
    double a = d.x * d.x + d.y * d.y - kappa * kappa;
    double b = o.x * d.x + o.y * d.y - rho * kappa;
    double cc = o.x * o.x + o.y * o.y - rho * rho;
    double discriminant, t0, t1;
    if (a == 0.0) {
        /* Parallel to a line of the side: f is linear, 2 b t + c. */
        if (b == 0.0) {
            pieces[0] = cone_piece(-INFINITY, -1, INFINITY, -1);
            return cc <= 0.0 ? 1 : 0;
        }
        t0 = t_offset - cc / (2.0 * b);
        if (b > 0.0)
            pieces[0] = cone_piece(-INFINITY, -1, t0, AXIS_SHAPE_SIDE);
        else
            pieces[0] = cone_piece(t0, AXIS_SHAPE_SIDE, INFINITY, -1);
        return 1;
    }
    discriminant = b * b - a * cc;
    if (!(discriminant >= 0.0)) {
        pieces[0] = cone_piece(-INFINITY, -1, INFINITY, -1);
        return a < 0.0 ? 1 : 0; /* f keeps the sign of a */
    }
    quadratic_roots(a, b, cc, discriminant, &t0, &t1);
    t0 += t_offset;
    t1 += t_offset;
    if (a > 0.0) {
        pieces[0] = cone_piece(t0, AXIS_SHAPE_SIDE, t1, AXIS_SHAPE_SIDE);
        return 1;
    }
    /* Steeper than the side: the line passes through both nappes. */
    pieces[0] = cone_piece(-INFINITY, -1, t0, AXIS_SHAPE_SIDE);
    pieces[1] = cone_piece(t1, AXIS_SHAPE_SIDE, INFINITY, -1);
    return 2;
}

/* docs/geometry.md, "Hit point error and ray offsets":
 * The quadratic is solved for a line re-centred at its point
 * nearest to the middle of the axis, so that its coefficients stay of the
 * size of the cone and a small cone far away keeps its shape (the sphere's
 * trick, Ray Tracing Gems ch. 7, in the form that suits an indefinite
 * quadric). */
static int cone_side(const cone_shape *c, vec3 o, vec3 d, chord pieces[2])
{
    vec3 middle = vec3_make(0.0, 0.0, 0.5 * c->frame.height);
    double dd = vec3_dot(d, d), t_centre;
    if (!(dd > 0.0))
        return 0;
    t_centre = -vec3_dot(vec3_sub(o, middle), d) / dd;
    return cone_side_roots(c, vec3_add_scaled(o, d, t_centre), d, t_centre, pieces);
}

/* A cap of radius 0 is the apex, which belongs to the side. */
static int cone_part(const cone_shape *c, int part)
{
    if ((part == AXIS_SHAPE_START_CAP && c->start_radius == 0.0) ||
        (part == AXIS_SHAPE_END_CAP && c->end_radius == 0.0))
        return AXIS_SHAPE_SIDE;
    return part;
}

static int cone_chord(const object *o, const ray *r, chord *out)
{
    const cone_shape *c = (const cone_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 origin = axis_frame_point(&c->frame, c->start, local.origin);
    vec3 direction = axis_frame_vector(&c->frame, local.direction);
    chord caps, pieces[2], overlap;
    int count, i, found = 0;
    if (!axis_frame_slab(origin.z, direction.z, c->frame.height, &caps))
        return 0;
    count = cone_side(c, origin, direction, pieces);
    /* The frustum is convex, so at most one piece meets the slab; when
     * rounding lets both touch it near the apex, the longer one wins. */
    for (i = 0; i < count; i++) {
        if (!axis_frame_overlap(&caps, &pieces[i], &overlap))
            continue;
        if (!found || overlap.t_out - overlap.t_in > out->t_out - out->t_in)
            *out = overlap;
        found = 1;
    }
    if (found) {
        out->part_in = cone_part(c, out->part_in);
        out->part_out = cone_part(c, out->part_out);
    }
    return found;
}

static int cone_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    return cone_chord(o, r, &c) && chord_nearest_hit(&c, o, tmin, tmax, out);
}

static int cone_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    out->count = 0;
    out->inside_at_start = 0;
    if (!cone_chord(o, r, &c))
        return 0;
    return chord_crossings(&c, o, out);
}

/* As for the cylinder: caps onto their planes (exact coordinate along a
 * coordinate axis), side points onto the circle of their height. */
static vec3 cone_surface_point(const object *o, const hit *h, const ray *r)
{
    const cone_shape *c = (const cone_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 q = axis_frame_point(&c->frame, c->start, ray_at(&local, h->t));
    vec3 p;
    if (h->part == AXIS_SHAPE_SIDE) {
        q.z = fmin(fmax(q.z, 0.0), c->frame.height);
        q = axis_frame_at_radius(q, fmax(cone_radius_at(c, q.z), 0.0));
    } else {
        double radius = h->part == AXIS_SHAPE_START_CAP ? c->start_radius : c->end_radius;
        q.z = h->part == AXIS_SHAPE_START_CAP ? 0.0 : c->frame.height;
        if (hypot(q.x, q.y) > radius)
            q = axis_frame_at_radius(q, radius);
    }
    p = axis_frame_to_object(&c->frame, c->start, q);
    if (c->frame.aligned_axis >= 0 && h->part != AXIS_SHAPE_SIDE) {
        int axis = c->frame.aligned_axis;
        p = vec3_with(p, axis, vec3_get(h->part == AXIS_SHAPE_START_CAP ? c->start : c->end, axis));
    }
    return point_to_world(o, p);
}

/* The side's outward normal is (radial unit, -k) in canonical
 * coordinates; at the apex, where it is undefined, the axis direction
 * pointing away from the base. */
static vec3 cone_normal(const object *o, const hit *h, vec3 point)
{
    const cone_shape *c = (const cone_shape *)o;
    vec3 q, n;
    double radial;
    if (h->part == AXIS_SHAPE_START_CAP)
        return normal_to_world(o, vec3_neg(c->frame.u));
    if (h->part == AXIS_SHAPE_END_CAP)
        return normal_to_world(o, c->frame.u);
    q = axis_frame_point(&c->frame, c->start, point_to_local(o, point));
    radial = hypot(q.x, q.y);
    if (radial == 0.0)
        return normal_to_world(o, c->end_radius == 0.0 ? c->frame.u : vec3_neg(c->frame.u));
    n = vec3_add(vec3_scale(c->frame.e1, q.x / radial), vec3_scale(c->frame.e2, q.y / radial));
    return normal_to_world(o, vec3_add_scaled(n, c->frame.u, -c->slope));
}

static int cone_inside(const object *o, vec3 point)
{
    const cone_shape *c = (const cone_shape *)o;
    vec3 q = axis_frame_point(&c->frame, c->start, point_to_local(o, point));
    double radius;
    if (!(q.z >= 0.0 && q.z <= c->frame.height))
        return 0;
    radius = cone_radius_at(c, q.z);
    return q.x * q.x + q.y * q.y <= radius * radius;
}

/* The convex hull of the two caps: the union of their ellipses' boxes. */
static bbox cone_bounds(const object *o)
{
    const cone_shape *c = (const cone_shape *)o;
    const double (*m)[4] = o->xf.to_world.m;
    vec3 half_start = disc_half_extents(m, c->frame.e1, c->frame.e2, c->start_radius);
    vec3 half_end = disc_half_extents(m, c->frame.e1, c->frame.e2, c->end_radius);
    vec3 s = point_to_world(o, c->start), e = point_to_world(o, c->end);
    bbox b = bbox_union(bbox_make(vec3_sub(s, half_start), vec3_add(s, half_start)),
                        bbox_make(vec3_sub(e, half_end), vec3_add(e, half_end)));
    return bbox_round_outward(b);
}

/* docs/geometry.md, "Cylinder (4.2.8) and cone (4.2.9)":
 * Degenerate when the axis has no length or both radii are 0 (or
 * a radius is one the parser should have refused). */
static int cone_update(cone_shape *c)
{
    if (axis_frame_make(c->start, c->end, &c->frame) != 0)
        return 1;
    c->slope = (c->end_radius - c->start_radius) / c->frame.height;
    if (!(c->start_radius >= 0.0 && c->end_radius >= 0.0) || !isfinite(c->start_radius) ||
        !isfinite(c->end_radius) || !isfinite(c->slope))
        return 1;
    return c->start_radius == 0.0 && c->end_radius == 0.0;
}

static int cone_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    (void)diag;
    (void)err;
    return cone_update((cone_shape *)o);
}

static void cone_destroy(object *o) { free(o); }

const shape_ops cone_ops = {
    .kind = SHAPE_CONE,
    .name = "cone",
    .closed = 1,
    .intersect = cone_intersect,
    .crossings = cone_crossings,
    .surface_point = cone_surface_point,
    .normal = cone_normal,
    .inside = cone_inside,
    .bounds = cone_bounds,
    .prepare = cone_prepare,
    .destroy = cone_destroy,
};

object *cone_new(vec3 start, vec3 end, double start_radius, double end_radius)
{
    cone_shape *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    object_init(&c->base, &cone_ops);
    c->start = start;
    c->end = end;
    c->start_radius = start_radius;
    c->end_radius = end_radius;
    cone_update(c); /* a degenerate frame stays zero; prepare reports it */
    return &c->base;
}

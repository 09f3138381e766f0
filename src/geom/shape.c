/* What every shape shares: the base defaults, the wrappers that honour
 * bounding volumes and inversion, and the per-render crossing-list stack. */
#include "geom/shape.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/fp.h"
#include "util/grow.h"

int crossing_list_push(crossing_list *list, const crossing *c)
{
    if (list->count == list->capacity) {
        crossing *grown = rl_grow_array(list->items, &list->capacity, list->count + 1, sizeof *list->items);
        if (!grown)
            return -1;
        list->items = grown;
    }
    list->items[list->count++] = *c;
    return 0;
}

void geom_ctx_init(geom_ctx *ctx) { memset(ctx, 0, sizeof *ctx); }

void geom_ctx_free(geom_ctx *ctx)
{
    int i;
    for (i = 0; i < ctx->list_count; i++) {
        free(ctx->lists[i]->items);
        free(ctx->lists[i]);
    }
    free(ctx->lists);
    free(ctx->shaft_items);
    memset(ctx, 0, sizeof *ctx);
}

crossing_list *geom_ctx_acquire_list(geom_ctx *ctx)
{
    crossing_list *list;
    if (ctx->lists_in_use == ctx->list_count) {
        crossing_list **grown;
        if (ctx->list_count == ctx->list_capacity) {
            grown = rl_grow_array(ctx->lists, &ctx->list_capacity, ctx->list_count + 1, sizeof *ctx->lists);
            if (!grown) {
                ctx->out_of_memory = 1;
                return NULL;
            }
            ctx->lists = grown;
        }
        list = calloc(1, sizeof *list);
        if (!list) {
            ctx->out_of_memory = 1;
            return NULL;
        }
        ctx->lists[ctx->list_count++] = list;
    }
    list = ctx->lists[ctx->lists_in_use++];
    list->count = 0;
    list->inside_at_start = 0;
    return list;
}

void geom_ctx_release_lists(geom_ctx *ctx, int count)
{
    ctx->lists_in_use -= count;
    if (ctx->lists_in_use < 0)
        ctx->lists_in_use = 0;
}

void object_init(object *o, const shape_ops *ops)
{
    memset(o, 0, sizeof *o);
    o->ops = ops;
    o->xf = xform_identity();
    o->world_to_texture = affine_identity();
    o->casts_shadow = 1;
    o->extent = -1.0;
}

/* The largest side of the shape's world bounds, 0 when unbounded. */
static double world_extent(const object *o)
{
    bbox b = o->ops->bounds(o);
    if (bbox_is_finite(b) && !bbox_is_empty(b))
        return vec3_max_abs(vec3_sub(b.hi, b.lo));
    return 0.0;
}

int object_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    int status = o->ops->prepare ? o->ops->prepare(o, diag, err) : 0;
    if (status == 0)
        o->extent = world_extent(o);
    return status;
}

int object_apply_transform(object *o, const xform *outer)
{
    if (outer->is_identity)
        return 0;
    o->extent = -1.0; /* the bounds moved */
    xform_then(&o->xf, outer);
    o->world_to_texture = affine_compose(&o->world_to_texture, &outer->to_local);
    if (o->bounding)
        xform_then(&o->bounding->xf, outer);
    if (o->ops->transform_children)
        return o->ops->transform_children(o, outer);
    return 0;
}

/* Slab test of a ray against an axis-aligned box; the interval of t where
 * the line is inside, clipped to (tmin, tmax). */
static int ray_box_interval(vec3 lo, vec3 hi, const ray *r, double tmin, double tmax)
{
    int axis;
    for (axis = 0; axis < 3; axis++) {
        double o = vec3_get(r->origin, axis), d = vec3_get(r->direction, axis);
        double l = vec3_get(lo, axis), h = vec3_get(hi, axis);
        if (d == 0.0) {
            if (o < l || o > h)
                return 0;
        } else {
            double t0 = (l - o) / d, t1 = (h - o) / d;
            if (t0 > t1) {
                double swap = t0;
                t0 = t1;
                t1 = swap;
            }
            if (t0 > tmin)
                tmin = t0;
            if (t1 < tmax)
                tmax = t1;
            if (tmin > tmax)
                return 0;
        }
    }
    return 1;
}

static int ray_sphere_interval(vec3 centre, double radius, const ray *r, double tmin, double tmax)
{
    /* Distance from the centre to the line, compared with the radius; then
     * the chord's interval against (tmin, tmax). */
    vec3 oc = vec3_sub(r->origin, centre);
    double a = vec3_dot(r->direction, r->direction);
    double b = vec3_dot(oc, r->direction);
    double d2, r2 = radius * radius, half_chord, tc;
    vec3 closest;
    if (!(a > 0.0))
        return vec3_dot(oc, oc) <= r2;
    closest = vec3_add_scaled(oc, r->direction, -b / a);
    d2 = vec3_dot(closest, closest);
    if (d2 > r2)
        return 0;
    half_chord = sqrt((r2 - d2) / a);
    tc = -b / a;
    return tc + half_chord >= tmin && tc - half_chord <= tmax;
}

/* 4.8.2: a bounding volume only saves time, so its test leans towards
 * "hit": the volume is widened by a few ulps of its size and position, so
 * that rounding never hides a surface lying exactly on it (a unit sphere
 * bounded by the box from -1 to 1). */
static double bounding_margin(vec3 a, vec3 b) { return 8.0 * DBL_EPSILON * fmax(vec3_max_abs(a), vec3_max_abs(b)); }

int bounding_volume_hit(const bounding_volume *b, const ray *r, double tmin, double tmax)
{
    ray local = *r;
    if (!b->xf.is_identity) {
        local.origin = affine_point(&b->xf.to_local, r->origin);
        local.direction = affine_vector(&b->xf.to_local, r->direction);
    }
    if (b->kind == BOUNDING_BOX) {
        double m = bounding_margin(b->corner_lo, b->corner_hi);
        vec3 margin = vec3_make(m, m, m);
        return ray_box_interval(vec3_sub(b->corner_lo, margin), vec3_add(b->corner_hi, margin), &local, tmin, tmax);
    }
    return ray_sphere_interval(b->centre, b->radius + bounding_margin(b->centre, vec3_make(b->radius, 0, 0)), &local,
                               tmin, tmax);
}

int object_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    if (o->bounding && !bounding_volume_hit(o->bounding, r, tmin, tmax))
        return 0;
    ctx->tests[o->ops->kind]++;
    if (!o->ops->intersect(o, r, tmin, tmax, out, ctx))
        return 0;
    if (o->inverted)
        out->flipped = !out->flipped;
    return 1;
}

int object_occludes(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    if (!o->ops->any_hit)
        return object_intersect(o, r, tmin, tmax, out, ctx);
    if (o->bounding && !bounding_volume_hit(o->bounding, r, tmin, tmax))
        return 0;
    ctx->tests[o->ops->kind]++;
    return o->ops->any_hit(o, r, tmin, tmax, out, ctx);
}

int object_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    int i;
    out->count = 0;
    if (!o->ops->crossings) {
        /* Flat shapes have no inside (4.3): nothing to cross. The parser
         * keeps them out of CSG; this only guards against misuse. */
        out->inside_at_start = 0;
        return 0;
    }
    if (o->bounding && !bounding_volume_hit(o->bounding, r, -INFINITY, INFINITY)) {
        /* The line misses the user's bound: the shape is taken to be absent
         * along it (4.8.1: the bound must surround the shape). */
        out->inside_at_start = o->inverted;
        return 0;
    }
    ctx->tests[o->ops->kind]++;
    if (o->ops->crossings(o, r, out, ctx) != 0)
        return -1;
    if (o->inverted) {
        out->inside_at_start = !out->inside_at_start;
        for (i = 0; i < out->count; i++) {
            out->items[i].entering = !out->items[i].entering;
            out->items[i].hit.flipped = !out->items[i].hit.flipped;
        }
    }
    return 0;
}

int object_inside(const object *o, vec3 point)
{
    if (!o->ops->inside)
        return 0; /* flat shapes have no inside */
    return o->ops->inside(o, point) != o->inverted;
}

bbox object_bounds(const object *o)
{
    if (o->inverted)
        return bbox_infinite();
    return o->ops->bounds(o);
}

vec3 hit_normal(const hit *h, vec3 point)
{
    vec3 n = h->object->ops->normal(h->object, h, point);
    return h->flipped ? vec3_neg(n) : n;
}

vec3 hit_point(const hit *h, const ray *r)
{
    const object *o = h->object;
    if (o->ops->surface_point)
        return o->ops->surface_point(o, h, r);
    return ray_at(r, h->t);
}

void hit_surface(const hit *h, const ray *r, vec3 *point, vec3 *normal)
{
    const object *o = h->object;
    if (!o->ops->surface) {
        *point = hit_point(h, r);
        *normal = hit_normal(h, *point);
        return;
    }
    o->ops->surface(o, h, r, point, normal);
    if (h->flipped)
        *normal = vec3_neg(*normal);
}

/* Largest absolute entry of the linear part of an affine map: how much it
 * magnifies a local error. */
static double linear_magnitude(const affine *a)
{
    double m = 0.0;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            m = fmax(m, fabs(a->m[i][j]));
    return m;
}

static double translation_magnitude(const affine *a)
{
    return fmax(fabs(a->m[0][3]), fmax(fabs(a->m[1][3]), fabs(a->m[2][3])));
}

/* The error bound (docs/geometry.md, "Hit point error"). Each term is a
 * magnitude that entered the computed point with a relative rounding error
 * of a few ulps:
 * - the world point, the ray origin and t * direction (o + t d, and the
 *   transform of the ray into the object's space);
 * - the world size of the shape (its bounds, when finite): a sphere's
 *   centre and radius, a triangle's corners, a cylinder's axis start enter
 *   the root finding and the re-projection and can be far larger than the
 *   point (a ground sphere of radius 1e6 touching the origin, seen from 10
 *   units away). For a mesh this is the whole mesh's size: looser, still
 *   tiny (32 ulps of it);
 * - for transformed objects the local point carried by the linear part,
 *   plus the translation (the world point is L p + T).
 * The reintersection tests (tests/geom/test_reintersection.c, 1.07 million
 * spawned rays, scales 1e-4 to 1e6, moves to 1e7, stretches to 1000:1)
 * pass with 1 ulp of this sum and first fail at 0.67 ulp (7 rays), so 32
 * ulps leave a margin of about 48. */
double hit_point_error(const hit *h, const ray *r, vec3 point)
{
    const double k = 32.0 * DBL_EPSILON;
    const object *o = h->object;
    double magnitude = vec3_max_abs(point) + vec3_max_abs(r->origin) + fabs(h->t) * vec3_max_abs(r->direction);
    /* cached by object_prepare; computed here for unprepared objects */
    magnitude += o->extent >= 0.0 ? o->extent : world_extent(o);
    if (!o->xf.is_identity) {
        vec3 local = affine_point(&o->xf.to_local, point);
        magnitude += vec3_max_abs(local) * linear_magnitude(&o->xf.to_world) + translation_magnitude(&o->xf.to_world);
    }
    return k * magnitude;
}

/* One ulp further in the direction of the sign of `away`. */
static double nudge_away(double value, double away)
{
    if (away > 0.0)
        return fp_next_up(value);
    if (away < 0.0)
        return fp_next_down(value);
    return value;
}

vec3 offset_ray_origin(vec3 point, vec3 normal, vec3 direction, double error)
{
    double side = vec3_dot(normal, direction) >= 0.0 ? 1.0 : -1.0;
    vec3 moved = vec3_add_scaled(point, normal, side * error);
    /* Each coordinate is then moved one more ulp away from the surface, so
     * that the rounding of the addition cannot land the origin back on it
     * (even for an error of 0). */
    moved.x = nudge_away(moved.x, side * normal.x);
    moved.y = nudge_away(moved.y, side * normal.y);
    moved.z = nudge_away(moved.z, side * normal.z);
    return moved;
}

bbox bbox_round_outward(bbox b)
{
    /* 4 ulps of the largest coordinate: covers the few roundings of a
     * centre plus or minus a half extent. */
    double pad;
    vec3 v;
    if (bbox_is_empty(b) || !bbox_is_finite(b))
        return b;
    pad = 4.0 * DBL_EPSILON * fmax(vec3_max_abs(b.lo), vec3_max_abs(b.hi));
    v = vec3_make(pad, pad, pad);
    return bbox_make(vec3_sub(b.lo, v), vec3_add(b.hi, v));
}

bbox bbox_transform(const xform *xf, bbox local)
{
    bbox world = bbox_empty();
    int i;
    if (xf->is_identity || bbox_is_empty(local))
        return local;
    if (!bbox_is_finite(local))
        return bbox_infinite();
    for (i = 0; i < 8; i++) {
        vec3 corner = vec3_make(i & 1 ? local.hi.x : local.lo.x, i & 2 ? local.hi.y : local.lo.y,
                                i & 4 ? local.hi.z : local.lo.z);
        world = bbox_add_point(world, affine_point(&xf->to_world, corner));
    }
    return bbox_round_outward(world);
}

int chord_nearest_hit(const chord *c, const object *o, double tmin, double tmax, hit *out)
{
    if (c->t_in > tmin && c->t_in < tmax) {
        *out = hit_make(o, c->t_in, c->part_in);
        return 1;
    }
    if (c->t_out > tmin && c->t_out < tmax) {
        *out = hit_make(o, c->t_out, c->part_out);
        return 1;
    }
    return 0;
}

int chord_crossings(const chord *c, const object *o, crossing_list *out)
{
    crossing in, leave;
    in.hit = hit_make(o, c->t_in, c->part_in);
    in.entering = 1;
    leave.hit = hit_make(o, c->t_out, c->part_out);
    leave.entering = 0;
    out->count = 0;
    out->inside_at_start = 0;
    if (crossing_list_push(out, &in) != 0 || crossing_list_push(out, &leave) != 0)
        return -1;
    return 0;
}

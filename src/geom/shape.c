/* What every shape shares: the base defaults, the wrappers that honour
 * bounding volumes and inversion, and the per-render crossing-list stack. */
#include "geom/shape.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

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
}

int object_apply_transform(object *o, const xform *outer)
{
    if (outer->is_identity)
        return 0;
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
    vec3 closest = vec3_sub(oc, vec3_scale(r->direction, b / a));
    double d2 = vec3_dot(closest, closest), r2 = radius * radius;
    double half_chord, tc;
    if (a == 0.0)
        return vec3_dot(oc, oc) <= r2;
    if (d2 > r2)
        return 0;
    half_chord = sqrt((r2 - d2) / a);
    tc = -b / a;
    return tc + half_chord >= tmin && tc - half_chord <= tmax;
}

int bounding_volume_hit(const bounding_volume *b, const ray *r, double tmin, double tmax)
{
    ray local = *r;
    if (!b->xf.is_identity) {
        local.origin = affine_point(&b->xf.to_local, r->origin);
        local.direction = affine_vector(&b->xf.to_local, r->direction);
    }
    if (b->kind == BOUNDING_BOX)
        return ray_box_interval(b->corner_lo, b->corner_hi, &local, tmin, tmax);
    return ray_sphere_interval(b->centre, b->radius, &local, tmin, tmax);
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

int object_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    int i;
    out->count = 0;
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

int object_inside(const object *o, vec3 point) { return o->ops->inside(o, point) != o->inverted; }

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

/* Largest absolute entry of an affine map: how much it magnifies rounding
 * errors of the local computation. */
static double affine_magnitude(const affine *a)
{
    double m = 0.0;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            m = fmax(m, fabs(a->m[i][j]));
    return m;
}

double hit_point_error(const hit *h, const ray *r, vec3 point)
{
    /* 64 ulps of every magnitude that entered the point: generous for the
     * quadric roots and transforms, still far below any feature size. */
    const double k = 64.0 * DBL_EPSILON;
    double magnitude = vec3_max_abs(point) + vec3_max_abs(r->origin) + fabs(h->t) * vec3_max_abs(r->direction);
    const object *o = h->object;
    if (!o->xf.is_identity) {
        /* The local point's error, carried to the world by the transform. */
        vec3 local = affine_point(&o->xf.to_local, point);
        magnitude += vec3_max_abs(local) * affine_magnitude(&o->xf.to_world) + affine_magnitude(&o->xf.to_world);
    }
    return k * magnitude;
}

vec3 offset_ray_origin(vec3 point, vec3 normal, vec3 direction, double error)
{
    double side = vec3_dot(normal, direction) >= 0.0 ? error : -error;
    /* Each coordinate is then moved one more ulp away, so that the rounding
     * of the addition cannot land the origin back on the surface. */
    vec3 moved = vec3_add_scaled(point, normal, side);
    vec3 away = vec3_scale(normal, side);
    moved.x = away.x > 0 ? nextafter(moved.x, INFINITY) : away.x < 0 ? nextafter(moved.x, -INFINITY) : moved.x;
    moved.y = away.y > 0 ? nextafter(moved.y, INFINITY) : away.y < 0 ? nextafter(moved.y, -INFINITY) : moved.y;
    moved.z = away.z > 0 ? nextafter(moved.z, INFINITY) : away.z < 0 ? nextafter(moved.z, -INFINITY) : moved.z;
    return moved;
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
    return world;
}

/* 4.3 Constructive solid geometry. A node combines the crossing lists of
 * its children along the whole line: AND (minus complements a child, 4.3,
 * 4.3.1.3) keeps where every child is inside, OR (4.3.1.2) where any is,
 * removing the surfaces inside the union. PLUS (4.3.1.4) is a group: its
 * intersect is the nearest hit of any child, inner surfaces kept; as a
 * child of another CSG, or inverted, it is taken as the union.
 *
 * Children are folded in one at a time, result = result OP child, with a
 * two-way merge in t order; lists come from the geom_ctx stack, so no
 * memory is allocated per ray once the lists have grown. */
#include "geom/csg.h"

#include <stdlib.h>

#include "util/grow.h"

static int csg_combine(csg_operator op, int inside_a, int inside_b)
{
    return op == CSG_AND ? inside_a && inside_b : inside_a || inside_b;
}

/* A child's crossings with its complement applied: the inside becomes the
 * outside, so every crossing changes direction and its normal turns. */
static int csg_child_crossings(const csg_child *child, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    int i;
    if (object_crossings(child->shape, r, out, ctx) != 0)
        return -1;
    if (child->complemented) {
        out->inside_at_start = !out->inside_at_start;
        for (i = 0; i < out->count; i++) {
            out->items[i].entering = !out->items[i].entering;
            out->items[i].hit.flipped = !out->items[i].hit.flipped;
        }
    }
    return 0;
}

/* Every crossing of `from` at parameter t, starting at *next: updates
 * *inside to the state after them, remembers in *chosen the first whose
 * direction is `wanted` and in *first the first of all (unless set). */
static void csg_take_group(const crossing_list *from, int *next, double t, int *inside, const crossing **chosen,
                           const crossing **first, int wanted)
{
    while (*next < from->count && from->items[*next].hit.t == t) {
        const crossing *c = &from->items[(*next)++];
        *inside = c->entering;
        if (!*first)
            *first = c;
        if (!*chosen && c->entering == wanted)
            *chosen = c;
    }
}

/* out = a OP b. The crossings at one value of t (coincident faces, a
 * touching ray) are applied together, and the node crosses there only when
 * its state after them differs from its state before: two boxes sharing a
 * face make one box under OR and nothing under AND. The crossing named is
 * the first (a's before b's) that goes the node's way. */
static int csg_merge(csg_operator op, const crossing_list *a, const crossing_list *b, crossing_list *out)
{
    int next_a = 0, next_b = 0;
    int inside_a = a->inside_at_start, inside_b = b->inside_at_start;
    int inside = csg_combine(op, inside_a, inside_b);
    out->count = 0;
    out->inside_at_start = inside;
    while (next_a < a->count || next_b < b->count) {
        const crossing *chosen = NULL, *first = NULL;
        int take_a = next_b >= b->count || (next_a < a->count && a->items[next_a].hit.t <= b->items[next_b].hit.t);
        double t = take_a ? a->items[next_a].hit.t : b->items[next_b].hit.t;
        int before = inside, wanted = !inside;
        /* The head is always taken, so a NaN t cannot stall the merge. */
        first = take_a ? &a->items[next_a++] : &b->items[next_b++];
        if (take_a)
            inside_a = first->entering;
        else
            inside_b = first->entering;
        if (first->entering == wanted)
            chosen = first;
        csg_take_group(a, &next_a, t, &inside_a, &chosen, &first, wanted);
        csg_take_group(b, &next_b, t, &inside_b, &chosen, &first, wanted);
        inside = csg_combine(op, inside_a, inside_b);
        if (inside != before) {
            crossing c = *(chosen ? chosen : first);
            c.entering = inside;
            if (crossing_list_push(out, &c) != 0)
                return -1;
        }
    }
    return 0;
}

/* Nothing of the line is inside, or all of it is: folding in more children
 * cannot change an AND that is empty or an OR that is full. */
static int csg_settled(csg_operator op, const crossing_list *l)
{
    return l->count == 0 && l->inside_at_start == (op != CSG_AND);
}

static void crossing_list_copy(crossing_list *to, const crossing_list *from, int *status)
{
    int i;
    to->count = 0;
    to->inside_at_start = from->inside_at_start;
    for (i = 0; i < from->count && *status == 0; i++)
        *status = crossing_list_push(to, &from->items[i]);
}

static int csg_fold(const csg_shape *csg, const ray *r, crossing_list *out, crossing_list *lists[3], geom_ctx *ctx)
{
    csg_operator op = csg->op == CSG_PLUS ? CSG_OR : csg->op;
    crossing_list *result = lists[0], *spare = lists[1], *child = lists[2], *swap;
    int i, status = csg_child_crossings(&csg->children[0], r, result, ctx);
    for (i = 1; i < csg->child_count && status == 0 && !csg_settled(op, result); i++) {
        status = csg_child_crossings(&csg->children[i], r, child, ctx);
        if (status == 0)
            status = csg_merge(op, result, child, spare);
        swap = result;
        result = spare;
        spare = swap;
    }
    if (status == 0)
        crossing_list_copy(out, result, &status);
    return status;
}

static int csg_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    const csg_shape *csg = (const csg_shape *)o;
    crossing_list *lists[3];
    int i, status;
    out->count = 0;
    out->inside_at_start = 0;
    if (csg->child_count == 0)
        return 0;
    if (csg->child_count == 1)
        return csg_child_crossings(&csg->children[0], r, out, ctx);
    for (i = 0; i < 3; i++) {
        lists[i] = geom_ctx_acquire_list(ctx);
        if (!lists[i]) {
            geom_ctx_release_lists(ctx, i);
            return -1;
        }
    }
    status = csg_fold(csg, r, out, lists, ctx);
    geom_ctx_release_lists(ctx, 3);
    if (status != 0)
        ctx->out_of_memory = 1;
    return status;
}

/* 4.3.1.4: the nearest surface of any child, inner ones included. */
static int csg_plus_intersect(const csg_shape *csg, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    int i, found = 0;
    hit h;
    for (i = 0; i < csg->child_count; i++) {
        if (!object_intersect(csg->children[i].shape, r, tmin, tmax, &h, ctx))
            continue;
        if (csg->children[i].complemented)
            h.flipped = !h.flipped;
        *out = h;
        tmax = h.t;
        found = 1;
    }
    return found;
}

static int csg_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const csg_shape *csg = (const csg_shape *)o;
    crossing_list *list;
    int i, found = 0;
    if (csg->op == CSG_PLUS)
        return csg_plus_intersect(csg, r, tmin, tmax, out, ctx);
    list = geom_ctx_acquire_list(ctx);
    if (!list)
        return 0;
    if (csg_crossings(o, r, list, ctx) == 0) {
        for (i = 0; i < list->count && !found; i++) {
            double t = list->items[i].hit.t;
            if (t > tmin && t < tmax) {
                *out = list->items[i].hit;
                found = 1;
            }
        }
    }
    geom_ctx_release_lists(ctx, 1);
    return found;
}

/* Hits always name the leaf primitive; these only pass such a hit on. */
static vec3 csg_surface_point(const object *o, const hit *h, const ray *r)
{
    if (h->object && h->object != o)
        return hit_point(h, r);
    return ray_at(r, h->t);
}

static vec3 csg_normal(const object *o, const hit *h, vec3 point)
{
    if (h->object && h->object != o)
        return h->object->ops->normal(h->object, h, point);
    return vec3_make(0.0, 0.0, 1.0);
}

static int csg_inside(const object *o, vec3 point)
{
    const csg_shape *csg = (const csg_shape *)o;
    csg_operator op = csg->op == CSG_PLUS ? CSG_OR : csg->op;
    int i, inside = op == CSG_AND;
    for (i = 0; i < csg->child_count; i++) {
        const csg_child *child = &csg->children[i];
        inside = csg_combine(op, inside, object_inside(child->shape, point) != child->complemented);
    }
    return csg->child_count > 0 && inside;
}

/* AND: within every child that is not complemented (a complement is
 * unbounded); OR and PLUS: the union, infinite when a child is. */
static bbox csg_bounds(const object *o)
{
    const csg_shape *csg = (const csg_shape *)o;
    bbox b = csg->op == CSG_AND ? bbox_infinite() : bbox_empty();
    int i;
    for (i = 0; i < csg->child_count; i++) {
        const csg_child *child = &csg->children[i];
        if (csg->op != CSG_AND)
            b = bbox_union(b, object_bounds(child->shape));
        else if (!child->complemented)
            b = bbox_intersection(b, object_bounds(child->shape));
    }
    return csg->child_count > 0 ? b : bbox_empty();
}

static int csg_transform_children(object *o, const xform *outer)
{
    csg_shape *csg = (csg_shape *)o;
    int i;
    for (i = 0; i < csg->child_count; i++)
        if (object_apply_transform(csg->children[i].shape, outer) != 0)
            return -1;
    return 0;
}

/* Prepares every child and leaves the degenerate ones out with a warning.
 * A degenerate child has no volume: leaving it out of OR and PLUS, or
 * leaving out a complemented one (its complement is everything), keeps the
 * result, but a degenerate child of an AND makes the whole node empty, so
 * the node reports itself degenerate. Also degenerate: no child left. */
static int csg_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    csg_shape *csg = (csg_shape *)o;
    int i, kept = 0, empty = 0;
    for (i = 0; i < csg->child_count; i++) {
        csg_child child = csg->children[i];
        int status = object_prepare(child.shape, diag, err);
        if (status < 0)
            return -1;
        if (status == 0) {
            csg->children[kept++] = child;
            continue;
        }
        rl_warn(diag, child.shape->loc, "degenerate %s left out of the csg", child.shape->ops->name);
        if (csg->op == CSG_AND && !child.complemented)
            empty = 1;
    }
    csg->child_count = kept;
    return empty || kept < 1;
}

static void csg_destroy(object *o)
{
    csg_shape *csg = (csg_shape *)o;
    free(csg->children); /* the children themselves belong to the scene */
    free(csg);
}

const shape_ops csg_ops = {
    .kind = SHAPE_CSG,
    .name = "csg",
    .closed = 1,
    .intersect = csg_intersect,
    .crossings = csg_crossings,
    .surface_point = csg_surface_point,
    .normal = csg_normal,
    .inside = csg_inside,
    .bounds = csg_bounds,
    .transform_children = csg_transform_children,
    .prepare = csg_prepare,
    .destroy = csg_destroy,
};

object *csg_new(csg_operator op)
{
    csg_shape *csg = calloc(1, sizeof *csg);
    if (!csg)
        return NULL;
    object_init(&csg->base, &csg_ops);
    csg->op = op;
    return &csg->base;
}

int csg_add(object *o, object *child, int complemented)
{
    csg_shape *csg = (csg_shape *)o;
    csg_child *grown;
    if (csg->child_count == csg->child_capacity) {
        grown = rl_grow_array(csg->children, &csg->child_capacity, csg->child_count + 1, sizeof *csg->children);
        if (!grown)
            return -1;
        csg->children = grown;
    }
    csg->children[csg->child_count].shape = child;
    csg->children[csg->child_count].complemented = complemented;
    csg->child_count++;
    return 0;
}

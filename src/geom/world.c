/* The world: prepares the top-level objects, puts the bounded ones into a
 * hierarchy (bvh.c) and the unbounded ones into a list, and finds the
 * nearest hit over both. 4.8's user bounding volumes stay in force: each
 * test goes through object_intersect. */
#include "geom/world.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "platform/platform.h"

#include "geom/bvh.h"
#include "util/fp.h"
#include "util/grow.h"

/* An object with its place in the file, which breaks ties. */
typedef struct world_entry {
    const object *object;
    int rank;
} world_entry;

struct scene_geometry {
    world_entry *bounded; /* item i of the hierarchy */
    int bounded_count;
    world_entry *unbounded; /* tested one by one */
    int unbounded_count;
    bvh hierarchy;
    world_stats stats;
};

/* Objects differ in cost, but a box test and a simple object test cost
 * about the same; small leaves suit scenes of simple shapes. */
static const bvh_build_options world_bvh_options = {4, 1.0, 1.0};

/* 4.8: the user's bounding volume "must surround the visible shape
 * fully", so the world may use its box as well: a bounded plane is then
 * finite and joins the hierarchy. */
static bbox bounding_volume_box(const bounding_volume *b)
{
    bbox local;
    if (b->kind == BOUNDING_BOX) {
        local = bbox_make(vec3_min(b->corner_lo, b->corner_hi), vec3_max(b->corner_lo, b->corner_hi));
    } else {
        vec3 r = vec3_make(b->radius, b->radius, b->radius);
        local = bbox_make(vec3_sub(b->centre, r), vec3_add(b->centre, r));
    }
    /* centre - radius may round inwards; the box must contain the bound. */
    return bbox_round_outward(bbox_transform(&b->xf, local));
}

static bbox world_box(const object *o)
{
    bbox box = object_bounds(o);
    if (o->bounding)
        box = bbox_intersection(box, bounding_volume_box(o->bounding));
    return box;
}

/* Only finite, non-empty boxes go into the hierarchy. Everything else
 * (planes, inverted shapes, CSG with planes, and boxes that are empty or
 * NaN, which a shape should not return but might) is tested linearly,
 * which is always correct. */
static int belongs_in_hierarchy(bbox box) { return bbox_is_finite(box) && !bbox_is_empty(box); }

void scene_geometry_free(scene_geometry *g)
{
    if (!g)
        return;
    free(g->bounded);
    free(g->unbounded);
    bvh_free(&g->hierarchy);
    free(g);
}

static scene_geometry *geometry_new(int object_count)
{
    scene_geometry *g = calloc(1, sizeof *g);
    size_t n = object_count > 0 ? (size_t)object_count : 1;
    if (!g)
        return NULL;
    g->bounded = rl_malloc_array(n, sizeof *g->bounded);
    g->unbounded = rl_malloc_array(n, sizeof *g->unbounded);
    if (!g->bounded || !g->unbounded) {
        scene_geometry_free(g);
        return NULL;
    }
    return g;
}

/* Runs one object's prepare: 0 keep it, 1 leave it out (warned), -1 error. */
static int prepare_object(object *o, rl_diagnostics *diag, rl_error *err)
{
    int status = object_prepare(o, diag, err);
    if (status == 1)
        rl_warn(diag, o->loc, "degenerate %s left out of the scene", o->ops->name);
    return status;
}

/* Prepares the objects and sorts them into the two lists; boxes[i] is the
 * box of bounded entry i. */
static int sort_objects(scene *s, scene_geometry *g, bbox *boxes, const world_options *options, rl_diagnostics *diag,
                        rl_error *err)
{
    int i;
    for (i = 0; i < s->object_count; i++) {
        object *o = s->objects[i];
        int status = prepare_object(o, diag, err);
        bbox box;
        if (status < 0)
            return -1;
        if (status == 1) {
            g->stats.left_out_objects++;
            continue;
        }
        box = world_box(o);
        if (options->use_hierarchy && belongs_in_hierarchy(box)) {
            boxes[g->bounded_count] = box;
            g->bounded[g->bounded_count].object = o;
            g->bounded[g->bounded_count++].rank = i;
        } else {
            g->unbounded[g->unbounded_count].object = o;
            g->unbounded[g->unbounded_count++].rank = i;
        }
    }
    return 0;
}

static int build_world(scene *s, scene_geometry *g, const world_options *options, rl_diagnostics *diag, rl_error *err)
{
    bbox *boxes = rl_malloc_array((size_t)s->object_count, sizeof *boxes);
    double start = platform_seconds(), prepared;
    int status = -1;
    if (!boxes) {
        rl_error_set(err, srcloc_file(s->file), "out of memory preparing %d objects", s->object_count);
        return -1;
    }
    if (sort_objects(s, g, boxes, options, diag, err) == 0) {
        prepared = platform_seconds();
        status = bvh_build_in_place(&g->hierarchy, boxes, g->bounded_count, &world_bvh_options);
        if (status != 0)
            rl_error_set(err, srcloc_file(s->file), "out of memory building the hierarchy of %d objects",
                         g->bounded_count);
        g->stats.prepare_seconds = prepared - start;
        g->stats.build_seconds = platform_seconds() - prepared;
    }
    free(boxes);
    return status;
}

int scene_prepare_with_options(scene *s, const world_options *options, rl_diagnostics *diag, rl_error *err)
{
    scene_geometry *g;
    scene_geometry_free(s->geometry);
    s->geometry = NULL;
    g = geometry_new(s->object_count);
    if (!g) {
        rl_error_set(err, srcloc_file(s->file), "out of memory preparing %d objects", s->object_count);
        return -1;
    }
    if (build_world(s, g, options, diag, err) != 0) {
        scene_geometry_free(g);
        return -1;
    }
    g->stats.bounded_objects = g->bounded_count;
    g->stats.unbounded_objects = g->unbounded_count;
    g->stats.nodes = g->hierarchy.node_count;
    g->stats.depth = g->hierarchy.depth;
    s->geometry = g;
    return 0;
}

int scene_prepare(scene *s, rl_diagnostics *diag, rl_error *err)
{
    world_options options;
    options.use_hierarchy = 1;
    return scene_prepare_with_options(s, &options, diag, err);
}

/* The nearest hit so far, and whose. */
typedef struct world_search {
    const ray *r;
    geom_ctx *ctx;
    const world_entry *bounded; /* the hierarchy's items */
    hit best;
    int best_rank, found;
} world_search;

/* Tests one object against (tmin, *tmax), where *tmax is the nearest hit
 * so far. A hit at exactly that distance is looked for too (the interval
 * is widened by one ulp), so that the earlier object in the file wins a
 * tie whatever order the hierarchy visits them in. */
static int consider_entry(world_search *ws, const world_entry *e, double tmin, double *tmax)
{
    double limit = ws->found ? fp_next_up(*tmax) : *tmax;
    hit h;
    if (!object_intersect(e->object, ws->r, tmin, limit, &h, ws->ctx))
        return 0;
    if (ws->found && (h.t > *tmax || (h.t == *tmax && e->rank > ws->best_rank)))
        return 0;
    ws->best = h;
    ws->best_rank = e->rank;
    ws->found = 1;
    *tmax = h.t;
    return 1;
}

static int consider_bounded(void *user, int item, double tmin, double *tmax)
{
    world_search *ws = user;
    return consider_entry(ws, &ws->bounded[item], tmin, tmax);
}

/* Before scene_prepare: every top-level object, in file order. */
static void search_unprepared(const scene *s, world_search *ws, double tmin, double *tmax)
{
    int i;
    for (i = 0; i < s->object_count; i++) {
        world_entry e;
        e.object = s->objects[i];
        e.rank = i;
        consider_entry(ws, &e, tmin, tmax);
    }
}

int scene_intersect(const scene *s, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    world_search ws;
    int i;
    ws.r = r;
    ws.ctx = ctx;
    ws.bounded = g ? g->bounded : NULL;
    ws.best_rank = 0;
    ws.found = 0;
    if (!g) {
        search_unprepared(s, &ws, tmin, &tmax);
    } else {
        /* Unbounded objects first: a floor plane found early prunes much
         * of the hierarchy for the rays that go down. */
        for (i = 0; i < g->unbounded_count; i++)
            consider_entry(&ws, &g->unbounded[i], tmin, &tmax);
        bvh_traverse(&g->hierarchy, r, tmin, tmax, consider_bounded, &ws);
    }
    if (ws.found)
        *out = ws.best;
    return ws.found;
}

/* ---- shadow rays ---- */

typedef struct transmission_search {
    const ray *r;
    geom_ctx *ctx;
    const world_entry *bounded;
    const object *skip;   /* already done (the cached blocker) */
    const object *blocker; /* the object that made the light black */
    rgb through;
} transmission_search;

/* Multiplies in the filter of every shadow-casting surface of one object
 * between tmin and tmax. The ray never moves, so each call finds the same
 * roots bit for bit and t > the last hit skips exactly the surfaces counted
 * already. Returns 1 when the light is black. */
static int filter_through_object(transmission_search *ts, const object *o, double tmin, double tmax)
{
    hit h;
    double from = tmin;
    while (object_intersect(o, ts->r, from, tmax, &h, ts->ctx)) {
        if (h.object->casts_shadow) {
            ts->through = rgb_mul(ts->through, h.object->texture->filter);
            if (rgb_is_black(ts->through)) {
                ts->blocker = o;
                return 1;
            }
        }
        from = h.t;
    }
    return 0;
}

static int filter_through_entry(void *user, int item, double tmin, double *tmax)
{
    transmission_search *ts = user;
    const object *o = ts->bounded[item].object;
    if (o != ts->skip && filter_through_object(ts, o, tmin, *tmax))
        *tmax = -INFINITY; /* black: prunes the rest of the hierarchy */
    return 0;
}

rgb scene_transmission(const scene *s, const ray *r, double tmin, double tmax, const object **cached, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    transmission_search ts;
    int i;
    ts.r = r;
    ts.ctx = ctx;
    ts.bounded = g ? g->bounded : NULL;
    ts.skip = cached ? *cached : NULL;
    ts.blocker = NULL;
    ts.through = rgb_make(1.0, 1.0, 1.0);
    /* The object that blocked this light last time is likely to again. */
    if (ts.skip && filter_through_object(&ts, ts.skip, tmin, tmax))
        return ts.through;
    if (!g) {
        for (i = 0; i < s->object_count && !ts.blocker; i++)
            if (s->objects[i] != ts.skip)
                filter_through_object(&ts, s->objects[i], tmin, tmax);
    } else {
        for (i = 0; i < g->unbounded_count && !ts.blocker; i++)
            if (g->unbounded[i].object != ts.skip)
                filter_through_object(&ts, g->unbounded[i].object, tmin, tmax);
        if (!ts.blocker)
            bvh_traverse(&g->hierarchy, r, tmin, tmax, filter_through_entry, &ts);
    }
    if (ts.blocker && cached)
        *cached = ts.blocker;
    return ts.through;
}

void scene_world_stats(const scene *s, world_stats *out)
{
    memset(out, 0, sizeof *out);
    if (s->geometry)
        *out = s->geometry->stats;
}

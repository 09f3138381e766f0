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
#include "geom/csg.h"
#include "geom/light_buffer.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "util/fp.h"
#include "util/grow.h"

/* How an object stands in a shadow ray's way (4.9.1, 4.4.9), decided once
 * at prepare. */
typedef enum shadow_kind {
    SHADOW_NONE,   /* no surface of it casts a shadow (noshadow): never tested */
    SHADOW_BLOCKS, /* every surface casts an opaque shadow: any hit makes black */
    SHADOW_MIXED,  /* opaque and noshadow surfaces (a Csg): surface by surface */
    SHADOW_FILTERS /* a shadow-casting surface has a filter: its colour multiplies */
} shadow_kind;

/* How the world tests an entry: a plain sphere or plane (untransformed, not
 * inverted, no bounding volume of the user's) from the entry's own copy of
 * its data, with the very arithmetic of sphere.c and plane.c; anything else
 * through object_intersect. */
typedef enum entry_test {
    ENTRY_OBJECT,
    ENTRY_SPHERE, /* vector: the centre, scalar: the radius */
    ENTRY_PLANE   /* vector: the unit normal, scalar: the offset */
} entry_test;

/* An object with its place in the file, which breaks ties, and what the
 * traversal needs of it. */
typedef struct world_entry {
    const object *object;
    int rank;
    unsigned char shadow; /* a shadow_kind */
    unsigned char test;   /* an entry_test */
    unsigned char alone;  /* a plain sphere no other bounded object comes near: scene_intersect_near */
    vec3 vector;
    double scalar;
} world_entry;

struct scene_geometry {
    world_entry *bounded; /* in the hierarchy's leaf order */
    int bounded_count;
    world_entry *unbounded; /* tested one by one */
    int unbounded_count;
    /* Every unbounded entry is a plain plane (a floor): the searches test
     * them in a loop of their own (search_unbounded); and every one casts
     * an opaque shadow: so do shadow rays (transmit_unbounded). */
    int unbounded_plain_planes, unbounded_blocking_planes;
    bvh_pair_node *pairs;
    bvh_root root;
    /* Two or more objects let filtered light through: shadow rays then meet
     * the objects in the order of the nearest-hit traversal, so that the
     * filters multiply in the same order (the same roundings) as always.
     * Otherwise the product is a single object's, and any order will do. */
    int ordered_shadows;
    /* One per light (NULL where none could be built): a light's shadow
     * rays test the objects of one cell. */
    light_buffer **light_buffers;
    int light_count;
    /* With the buffers: the box of each bounded entry, so that an object
     * of a cell that costs more than a box test is tested only when the
     * ray meets its box (as the hierarchy's leaves are). */
    bvh_node *bounded_boxes; /* (only their bounds are used) */
    double box_scale;        /* their largest coordinate (keep_boxes) */
    /* The buffer of the camera's location, where every camera ray starts:
     * its cells list what a ray in each direction may meet. */
    light_buffer *eye_buffer;
    vec3 eye;
    double *eye_distances; /* each bounded entry's box from the eye, rounded down */
    /* The bounded entry of each rank (the objects' places in the file), or
     * -1; with the margin of the alone spheres' balls. */
    int *bounded_of_rank;
    int rank_count;
    /* The way up the pair nodes (search_upward): each pair node's parent
     * and each bounded entry's leaf, as pair << 1 | child; NO_LINK for the
     * root and when the root is itself a leaf. */
    uint32_t *pair_parent, *entry_leaf;
    double alone_margin;
    world_stats stats;
};

/* No parent (the root), or no pair node at all. */
#define NO_LINK UINT32_MAX

/* Objects differ in cost, but a box test and a simple object test cost
 * about the same; small leaves suit scenes of simple shapes. */
static const bvh_build_options world_bvh_options = {4, 1.0, 1.0, BVH_LINEAR_ITEM_COUNT};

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
    free(g->pairs);
    if (g->light_buffers) {
        int i;
        for (i = 0; i < g->light_count; i++)
            light_buffer_free(g->light_buffers[i]);
        free(g->light_buffers);
    }
    free(g->bounded_boxes);
    light_buffer_free(g->eye_buffer);
    free(g->eye_distances);
    free(g->bounded_of_rank);
    free(g->pair_parent);
    free(g->entry_leaf);
    free(g);
}

static shadow_kind combine_shadow_kinds(shadow_kind a, shadow_kind b)
{
    if (a == SHADOW_FILTERS || b == SHADOW_FILTERS)
        return SHADOW_FILTERS;
    return a == b ? a : SHADOW_MIXED;
}

/* A Csg's children may differ (4.9.1: noshadow on a child); its own
 * casts_shadow only passed its setting on to them. */
static shadow_kind shadow_kind_of(const object *o)
{
    if (o->ops == &csg_ops) {
        const csg_shape *c = (const csg_shape *)o;
        shadow_kind kind;
        int i;
        if (c->child_count == 0)
            return SHADOW_NONE;
        kind = shadow_kind_of(c->children[0].shape);
        for (i = 1; i < c->child_count; i++)
            kind = combine_shadow_kinds(kind, shadow_kind_of(c->children[i].shape));
        return kind;
    }
    if (!o->casts_shadow)
        return SHADOW_NONE;
    if (o->texture && rgb_is_black(o->texture->filter))
        return SHADOW_BLOCKS;
    return SHADOW_FILTERS;
}

static world_entry make_entry(const object *o, int rank)
{
    world_entry e;
    memset(&e, 0, sizeof e);
    e.object = o;
    e.rank = rank;
    e.shadow = (unsigned char)shadow_kind_of(o);
    if (!o->xf.is_identity || o->inverted || o->bounding)
        return e;
    if (o->ops == &sphere_ops) {
        const sphere_shape *sphere = (const sphere_shape *)o;
        e.test = ENTRY_SPHERE;
        e.vector = sphere->centre;
        e.scalar = sphere->radius;
    } else if (o->ops == &plane_ops) {
        const plane_shape *plane = (const plane_shape *)o;
        e.test = ENTRY_PLANE;
        e.vector = plane->normal;
        e.scalar = plane->offset;
    }
    return e;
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
            g->bounded[g->bounded_count++] = make_entry(o, i);
        } else {
            g->unbounded[g->unbounded_count++] = make_entry(o, i);
        }
    }
    return 0;
}

/* search_upward's links: each pair node's parent, each entry's leaf. */
static int link_pairs(scene_geometry *g, int pair_count)
{
    int p, c;
    uint32_t i;
    g->pair_parent = rl_malloc_array((size_t)(pair_count > 0 ? pair_count : 1), sizeof *g->pair_parent);
    g->entry_leaf = rl_malloc_array((size_t)(g->bounded_count > 0 ? g->bounded_count : 1), sizeof *g->entry_leaf);
    if (!g->pair_parent || !g->entry_leaf)
        return -1;
    for (p = 0; p < pair_count; p++)
        g->pair_parent[p] = NO_LINK;
    for (i = 0; i < (uint32_t)g->bounded_count; i++)
        g->entry_leaf[i] = NO_LINK;
    for (p = 0; p < pair_count; p++) {
        for (c = 0; c < 2; c++) {
            const bvh_child child = g->pairs[p].child[c];
            uint32_t link = (uint32_t)p << 1 | (uint32_t)c;
            if (child.count == 0)
                g->pair_parent[child.first] = link;
            for (i = child.first; i < child.first + child.count; i++)
                g->entry_leaf[i] = link;
        }
    }
    return 0;
}

/* The flattened hierarchy, with the bounded entries put in its leaf order. */
static int adopt_hierarchy(scene_geometry *g, const bvh *tree)
{
    world_entry *ordered = rl_malloc_array((size_t)(g->bounded_count > 0 ? g->bounded_count : 1), sizeof *ordered);
    int i;
    if (!ordered || bvh_make_pairs(tree, &g->pairs, &g->root) != 0 ||
        link_pairs(g, tree->node_count > 0 ? (tree->node_count - 1) / 2 : 0) != 0) {
        free(ordered);
        return -1;
    }
    for (i = 0; i < g->bounded_count; i++)
        ordered[i] = g->bounded[tree->order[i]];
    free(g->bounded);
    g->bounded = ordered;
    g->stats.nodes = tree->node_count;
    g->stats.depth = tree->depth;
    return 0;
}

static void count_filters(scene_geometry *g)
{
    int i, filtering = 0;
    for (i = 0; i < g->bounded_count; i++)
        filtering += g->bounded[i].shadow == SHADOW_FILTERS;
    for (i = 0; i < g->unbounded_count; i++)
        filtering += g->unbounded[i].shadow == SHADOW_FILTERS;
    g->ordered_shadows = filtering >= 2;
}

/* Are the unbounded entries all plain planes, and all opaque ones? */
static void classify_unbounded(scene_geometry *g)
{
    int i;
    g->unbounded_plain_planes = g->unbounded_blocking_planes = 1;
    for (i = 0; i < g->unbounded_count; i++) {
        g->unbounded_plain_planes &= g->unbounded[i].test == ENTRY_PLANE;
        g->unbounded_blocking_planes &= g->unbounded[i].test == ENTRY_PLANE && g->unbounded[i].shadow == SHADOW_BLOCKS;
    }
}

/* Each bounded entry's box, beside the entries (for the buffers' box tests). */
static int keep_boxes(scene_geometry *g, const bbox *boxes)
{
    int i;
    g->bounded_boxes = rl_malloc_array((size_t)g->bounded_count, sizeof *g->bounded_boxes);
    if (!g->bounded_boxes)
        return -1;
    g->box_scale = 0.0;
    for (i = 0; i < g->bounded_count; i++) {
        bvh_node_set_box(&g->bounded_boxes[i], boxes[i]);
        g->box_scale = fp_max(g->box_scale, fp_max(vec3_max_abs(boxes[i].lo), vec3_max_abs(boxes[i].hi)));
    }
    return 0;
}

/* The light buffers of the point lights, over the bounded entries (boxes
 * in their order), with `casts` telling which cast shadows. Only where any
 * order of the shadow tests gives the same answer (at most one object
 * filters light); a light whose buffer cannot be built keeps the
 * hierarchy, which is always right. A point light's shadow rays all end at
 * its location (4.10.3); a soft light's end anywhere on its disc, and a
 * buffer for them (boxes widened by the disc's radius) lists so many
 * objects in each cell, once the disc is as wide as the gaps between
 * objects, that the hierarchy is cheaper (docs/performance.md, "Shadow
 * rays: the light buffer"). */
static int build_light_buffers(const scene *s, scene_geometry *g, const bbox *boxes, unsigned char *casts)
{
    int i;
    if (g->ordered_shadows || s->light_count == 0)
        return 0;
    g->light_buffers = calloc((size_t)s->light_count, sizeof *g->light_buffers);
    if (!g->light_buffers)
        return -1;
    g->light_count = s->light_count;
    for (i = 0; i < g->bounded_count; i++)
        casts[i] = g->bounded[i].shadow != SHADOW_NONE;
    for (i = 0; i < s->light_count; i++)
        if (light_is_point(&s->lights[i]))
            g->light_buffers[i] =
                light_buffer_build(s->lights[i].location, 0.0, boxes, casts, g->bounded_count, NULL);
    return 0;
}

/* How far the eye is from a box, rounded down: a lower bound of the
 * distance to any point of it. Each gap is within an ulp of the larger of
 * the two coordinates of the exact one, the rest a few roundings: taking
 * off 1e-9 of the distance and 1e-9 of the largest coordinate leaves it
 * below the exact distance at any scale. */
static double distance_to_box(vec3 eye, bbox b)
{
    double gap_x = fp_max(fp_max(b.lo.x - eye.x, eye.x - b.hi.x), 0.0);
    double gap_y = fp_max(fp_max(b.lo.y - eye.y, eye.y - b.hi.y), 0.0);
    double gap_z = fp_max(fp_max(b.lo.z - eye.z, eye.z - b.hi.z), 0.0);
    double scale = fp_max(vec3_max_abs(eye), fp_max(vec3_max_abs(b.lo), vec3_max_abs(b.hi)));
    double d = sqrt(gap_x * gap_x + gap_y * gap_y + gap_z * gap_z) * (1.0 - 1e-9) - 1e-9 * scale;
    return d > 0.0 ? d : 0.0; /* (a NaN gives 0: never a reason to stop) */
}

typedef struct item_distance {
    uint64_t key; /* the distance's bits: distances are >= +0, so they order as integers */
    uint32_t item;
} item_distance;

/* Nearer first, equal distances in item order (a is in item order): a
 * least-significant-digit radix sort, stable, eight passes of a byte.
 * Returns the sorted array (a or spare). */
static item_distance *sort_nearer_first(item_distance *a, item_distance *spare, size_t n)
{
    int pass;
    for (pass = 0; pass < 8; pass++) {
        int shift = 8 * pass;
        size_t counts[256], i, sum = 0;
        item_distance *t;
        memset(counts, 0, sizeof counts);
        for (i = 0; i < n; i++)
            counts[(a[i].key >> shift) & 0xff]++;
        for (i = 0; i < 256; i++) {
            size_t c = counts[i];
            counts[i] = sum;
            sum += c;
        }
        for (i = 0; i < n; i++)
            spare[counts[(a[i].key >> shift) & 0xff]++] = a[i];
        t = a, a = spare, spare = t;
    }
    return a;
}

/* The eye's buffer, each cell nearest box first, and each entry's distance
 * from the eye (g->eye_distances): a camera ray stops at the first whose
 * box is farther than its nearest hit. */
static int build_eye_buffer(const scene *s, scene_geometry *g, const bbox *boxes, unsigned char *casts)
{
    size_t n = (size_t)g->bounded_count;
    item_distance *pairs = rl_malloc_array(n, sizeof *pairs), *spare = rl_malloc_array(n, sizeof *spare), *sorted;
    uint32_t *order = rl_malloc_array(n, sizeof *order);
    size_t i;
    int status = -1;
    g->eye_distances = rl_malloc_array(n, sizeof *g->eye_distances);
    if (pairs && spare && order && g->eye_distances) {
        g->eye = s->camera.location;
        for (i = 0; i < n; i++) {
            g->eye_distances[i] = distance_to_box(g->eye, boxes[i]);
            memcpy(&pairs[i].key, &g->eye_distances[i], sizeof pairs[i].key);
            pairs[i].item = (uint32_t)i;
            casts[i] = 1; /* everything can be seen */
        }
        sorted = sort_nearer_first(pairs, spare, n);
        for (i = 0; i < n; i++)
            order[i] = sorted[i].item;
        g->eye_buffer = light_buffer_build(g->eye, 0.0, boxes, casts, g->bounded_count, order);
        status = 0;
    }
    free(pairs);
    free(spare);
    free(order);
    return status;
}

/* The squared distance from a point to a box (0 inside it). */
static double box_distance_squared(bbox b, vec3 p)
{
    double x = fp_max(fp_max(b.lo.x - p.x, p.x - b.hi.x), 0.0);
    double y = fp_max(fp_max(b.lo.y - p.y, p.y - b.hi.y), 0.0);
    double z = fp_max(fp_max(b.lo.z - p.z, p.z - b.hi.z), 0.0);
    return x * x + y * y + z * z;
}

/* Does bounded entry j come within `reach` of point c? A plain sphere by
 * its ball, anything else by its box (a hit lies in either, to a few ulps
 * of the largest coordinate). */
static int comes_near(const scene_geometry *g, const bbox *boxes, int j, vec3 c, double reach)
{
    const world_entry *other = &g->bounded[j];
    if (other->test == ENTRY_SPHERE) {
        vec3 d = vec3_sub(other->vector, c);
        double apart = reach + other->scalar;
        return !(vec3_dot(d, d) > apart * apart);
    }
    return !(box_distance_squared(boxes[j], c) > reach * reach);
}

/* Each rank's bounded entry, and the plain spheres that let light through
 * (so that rays start inside them) whose ball, widened by twice the margin
 * of 1e-9 of the largest coordinate (far beyond the few ulps by which a
 * computed hit may stray from its surface or box), no other bounded object
 * comes near (scene_intersect_near). A sphere is checked against every
 * other, up to a budget of 2^22 checks in all; past it spheres are not
 * marked. */
static int mark_alone_spheres(const scene *s, scene_geometry *g, const bbox *boxes)
{
    long budget = 1L << 22;
    int i, j;
    g->bounded_of_rank = rl_malloc_array((size_t)(s->object_count > 0 ? s->object_count : 1), sizeof *g->bounded_of_rank);
    if (!g->bounded_of_rank)
        return -1;
    g->rank_count = s->object_count;
    for (i = 0; i < s->object_count; i++)
        g->bounded_of_rank[i] = -1;
    for (i = 0; i < g->bounded_count; i++)
        g->bounded_of_rank[g->bounded[i].rank] = i;
    g->alone_margin = 1e-9 * g->box_scale; /* (keep_boxes has run: build_buffers) */
    for (i = 0; i < g->bounded_count && budget >= g->bounded_count; i++) {
        world_entry *e = &g->bounded[i];
        double reach = e->scalar + 2.0 * g->alone_margin;
        if (e->test != ENTRY_SPHERE || !e->object->texture || rgb_is_black(e->object->texture->filter))
            continue;
        budget -= g->bounded_count;
        e->alone = 1;
        for (j = 0; j < g->bounded_count && e->alone; j++)
            if (j != i && comes_near(g, boxes, j, e->vector, reach))
                e->alone = 0;
        g->stats.alone_spheres += e->alone;
    }
    return 0;
}

/* The buffers of the camera's location (every camera ray starts there:
 * 4.11.1) and of the point lights. */
static int build_buffers(const scene *s, scene_geometry *g, const bbox *boxes)
{
    unsigned char *casts;
    int status;
    if (g->bounded_count == 0)
        return 0;
    casts = rl_malloc_array((size_t)g->bounded_count, sizeof *casts);
    if (!casts || keep_boxes(g, boxes) != 0) {
        free(casts);
        return -1;
    }
    /* (the sort reads distances as the integers of their bits: binary64) */
    status = FP_BINARY64 ? build_eye_buffer(s, g, boxes, casts) : 0;
    if (status == 0)
        status = build_light_buffers(s, g, boxes, casts);
    free(casts);
    return status;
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
        bvh tree;
        prepared = platform_seconds();
        status = bvh_build_in_place(&tree, boxes, g->bounded_count, &world_bvh_options);
        if (status == 0) {
            status = adopt_hierarchy(g, &tree);
            bvh_free(&tree);
        }
        count_filters(g);
        classify_unbounded(g);
        if (status == 0 && options->use_hierarchy)
            status = build_buffers(s, g, boxes);
        if (status == 0 && options->use_hierarchy)
            status = mark_alone_spheres(s, g, boxes);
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
    int i;
    for (i = 0; i < s->texture_count; i++)
        texture_prepare(s->textures[i]);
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
    s->geometry = g;
    return 0;
}

int scene_prepare(scene *s, rl_diagnostics *diag, rl_error *err)
{
    world_options options;
    options.use_hierarchy = 1;
    return scene_prepare_with_options(s, &options, diag, err);
}

/* ---- the nearest hit ---- */

/* The nearest hit so far, and whose. */
typedef struct world_search {
    const ray *r;
    geom_ctx *ctx;
    hit best;
    int best_rank, found;
} world_search;

/* Is there a hit with tmin < t < tmax on a plain sphere or plane (as
 * sphere.c and plane.c find it; counted as theirs)? Inline, so that the
 * callers' loops keep the sphere test, the common case, in line. */
static inline int entry_hits_plain(const world_entry *e, const ray *r, double tmin, double tmax, double *t,
                                   geom_ctx *ctx)
{
    if (e->test == ENTRY_SPHERE) {
        ctx->tests[SHAPE_SPHERE]++;
        return sphere_ray_nearest(vec3_sub(r->origin, e->vector), r->direction, e->scalar, tmin, tmax, t);
    }
    ctx->tests[SHAPE_PLANE]++;
    return plane_ray_hit(e->vector, e->scalar, r->origin, r->direction, tmin, tmax, t);
}

/* Does the entry's object meet the ray with tmin < t < tmax? */
static inline int entry_intersect(const world_entry *e, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    double t;
    if (e->test == ENTRY_OBJECT)
        return object_intersect(e->object, r, tmin, tmax, out, ctx);
    if (!entry_hits_plain(e, r, tmin, tmax, &t, ctx))
        return 0;
    *out = hit_make(e->object, t, 0);
    return 1;
}

/* Tests one object against (tmin, *tmax), where *tmax is the nearest hit
 * so far. A hit at exactly that distance is looked for too (the interval
 * is widened by one ulp), so that the earlier object in the file wins a
 * tie whatever order the hierarchy visits them in. */
static inline void consider_hit(world_search *ws, const world_entry *e, const hit *h, double *tmax)
{
    if (ws->found && (h->t > *tmax || (h->t == *tmax && e->rank > ws->best_rank)))
        return;
    ws->best = *h;
    ws->best_rank = e->rank;
    ws->found = 1;
    *tmax = h->t;
}

/* The bound of the next entry's test: the nearest hit so far, widened by
 * an ulp for the ties (consider_hit). */
static inline double search_limit(const world_search *ws, double tmax)
{
    return ws->found ? fp_next_up(tmax) : tmax;
}

static inline void consider_entry(world_search *ws, const world_entry *e, double tmin, double *tmax)
{
    double limit = search_limit(ws, *tmax);
    hit h;
    if (entry_intersect(e, ws->r, tmin, limit, &h, ws->ctx))
        consider_hit(ws, e, &h, tmax);
}

/* Before scene_prepare: every top-level object, in file order. */
static void search_unprepared(const scene *s, world_search *ws, double tmin, double *tmax)
{
    int i;
    for (i = 0; i < s->object_count; i++) {
        world_entry e;
        memset(&e, 0, sizeof e);
        e.object = s->objects[i];
        e.rank = i;
        consider_entry(ws, &e, tmin, tmax);
    }
}

/* The unbounded objects, one by one: tested first, beside the hierarchy or
 * a cell (a floor plane found early prunes much of the hierarchy for the
 * rays that go down). */
static inline void search_unbounded(const scene_geometry *g, world_search *ws, double tmin, double *tmax)
{
    int i;
    if (g->unbounded_plain_planes) {
        /* consider_entry of each plane, without its dispatch: plane_ray_hit
         * itself, as entry_hits_plain would call it (through
         * entry_hits_plain, or a helper of the plane's half of it, the
         * sphere grid measured 10 to 24 million instructions more: the
         * inliner). Its bound is kept, though the ulp cannot matter here:
         * the unbounded entries come first, in file order, so the first of
         * two equal hits wins either way. */
        for (i = 0; i < g->unbounded_count; i++) {
            const world_entry *e = &g->unbounded[i];
            double t;
            ws->ctx->tests[SHAPE_PLANE]++;
            if (plane_ray_hit(e->vector, e->scalar, ws->r->origin, ws->r->direction, tmin, search_limit(ws, *tmax),
                              &t)) {
                hit h = hit_make(e->object, t, 0);
                consider_hit(ws, e, &h, tmax);
            }
        }
        return;
    }
    for (i = 0; i < g->unbounded_count; i++)
        consider_entry(ws, &g->unbounded[i], tmin, tmax);
}

/* Does the ray meet the root's box? */
static int enters_root(const scene_geometry *g, const bvh_ray *br, double tmin, double tmax, double *entry)
{
    return g->bounded_count > 0 &&
           bvh_ray_hits_bounds(br, (const double(*)[3])g->root.bounds, tmin, tmax, entry);
}

/* Near child first, skipping subtrees that start beyond the nearest hit so
 * far: the order of bvh_traverse, on the pair nodes, from `at`, which the
 * ray enters at `entry`. */
static inline void search_subtree(const scene_geometry *g, world_search *ws, const bvh_pair_ray *ray_data,
                                  bvh_child at, double entry, double tmin, double *tmax)
{
    const bvh_pair_ray pr = *ray_data; /* a local copy stays in registers */
    bvh_pending_child stack[BVH_STACK_SIZE];
    int top = 0;
    for (;;) {
        if (entry <= *tmax) {
            if (at.count > 0) {
                const world_entry *e = &g->bounded[at.first], *end = e + at.count;
                for (; e < end; e++)
                    consider_entry(ws, e, tmin, tmax);
            } else {
                const bvh_pair_node *n = &g->pairs[at.first];
                double entry0, entry1;
                int hit0 = bvh_pair_hits_child(&pr, &n->bounds[0][0][0], 0, tmin, *tmax, &entry0);
                int hit1 = bvh_pair_hits_child(&pr, &n->bounds[0][0][0], 1, tmin, *tmax, &entry1);
                if (hit0 | hit1) {
                    /* the other child kept when both are met (the slot is
                     * written either way; the stack has room for one more
                     * than the tree's depth) */
                    int first = bvh_pair_first(hit0, hit1, entry0, entry1);
                    stack[top].child = n->child[1 - first];
                    stack[top].entry = first ? entry0 : entry1;
                    top += hit0 & hit1;
                    at = n->child[first];
                    entry = first ? entry1 : entry0;
                    continue;
                }
            }
        }
        if (top == 0)
            return;
        at = stack[--top].child;
        entry = stack[top].entry;
    }
}

static void search_hierarchy(const scene_geometry *g, world_search *ws, double tmin, double *tmax)
{
    bvh_ray br;
    bvh_pair_ray pr;
    double entry;
    bvh_ray_init(&br, ws->r);
    if (!enters_root(g, &br, tmin, *tmax, &entry))
        return;
    bvh_pair_ray_init(&pr, &br);
    search_subtree(g, ws, &pr, g->root.child, entry, tmin, tmax);
}

/* The hierarchy from the leaf of the entry a ray leaves, upwards
 * (docs/geometry.md, "Rays that leave an object"): the leaf's entries,
 * then at each pair node on the way to the root the child not come from,
 * near child first below it. Every entry is in the leaf or below one of
 * those children, so the nearest hit is the one search_hierarchy finds
 * (ties go to the lower rank whatever the order, consider_hit); the
 * walks down from the root to the leaf, two box tests a level, are
 * saved. */
static void search_upward(const scene_geometry *g, world_search *ws, uint32_t link, double tmin, double *tmax)
{
    bvh_ray br;
    bvh_pair_ray pr;
    uint32_t pair = link >> 1;
    int slot = (int)(link & 1u);
    const bvh_child leaf = g->pairs[pair].child[slot];
    const world_entry *e = &g->bounded[leaf.first], *end = e + leaf.count;
    for (; e < end; e++)
        consider_entry(ws, e, tmin, tmax);
    bvh_ray_init(&br, ws->r);
    bvh_pair_ray_init(&pr, &br);
    for (;;) {
        const bvh_pair_node *n = &g->pairs[pair];
        double entry;
        if (bvh_pair_hits_child(&pr, &n->bounds[0][0][0], 1 - slot, tmin, *tmax, &entry))
            search_subtree(g, ws, &pr, n->child[1 - slot], entry, tmin, tmax);
        if ((link = g->pair_parent[pair]) == NO_LINK)
            return;
        pair = link >> 1;
        slot = (int)(link & 1u);
    }
}

/* Should a cell's entry be tested? A plain sphere or plane costs about a
 * box test: always; anything else only when the ray meets its box between
 * tmin and tmax (inclusive, like the hierarchy's tests; a hit lies in the
 * box). br is prepared on the first box test (*ray_ready). */
static inline int cell_entry_reached(const scene_geometry *g, uint32_t item, const ray *r, double tmin, double tmax,
                                     bvh_ray *br, int *ray_ready)
{
    double entry;
    if (g->bounded[item].test != ENTRY_OBJECT)
        return 1;
    if (!*ray_ready) {
        bvh_ray_init(br, r);
        *ray_ready = 1;
    }
    return bvh_ray_hits_bounds(br, (const double(*)[3])g->bounded_boxes[item].bounds, tmin, tmax, &entry);
}

/* The eye cell's objects, nearest box first, as search_hierarchy's leaves
 * would test them, until a box is farther than the nearest hit so far: an
 * object that costs more than a box test only when the ray reaches its box
 * before that hit (ties included: the box test is inclusive, like the
 * hierarchy's, and the stop leaves a margin of 1e-9). */
static void search_cell(const scene_geometry *g, world_search *ws, const uint32_t *items, uint32_t count,
                        double *tmax)
{
    /* t along the ray is at least distance / |direction| */
    double per_t = 1.0 / (vec3_length(ws->r->direction) * (1.0 + 1e-9));
    bvh_ray br;
    int ray_ready = 0;
    uint32_t i;
    for (i = 0; i < count; i++) {
        if (g->eye_distances[items[i]] * per_t > *tmax * (1.0 + 1e-9))
            return;
        if (cell_entry_reached(g, items[i], ws->r, 0.0, *tmax, &br, &ray_ready))
            consider_entry(ws, &g->bounded[items[i]], 0.0, tmax);
    }
}

/* The search's answer, with the rank of the object found. */
static inline int search_result(const world_search *ws, hit *out)
{
    if (!ws->found)
        return 0;
    *out = ws->best;
    out->rank = ws->best_rank;
    return 1;
}

/* An empty search along r. */
static inline void search_start(world_search *ws, const ray *r, geom_ctx *ctx)
{
    ws->r = r;
    ws->ctx = ctx;
    ws->best_rank = 0;
    ws->found = 0;
}

int scene_intersect_from_eye(const scene *s, const ray *r, hit *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    const uint32_t *items;
    world_search ws;
    double tmax = INFINITY;
    uint32_t count;
    if (!g || !g->eye_buffer || r->origin.x != g->eye.x || r->origin.y != g->eye.y || r->origin.z != g->eye.z ||
        !(items = light_buffer_items_along(g->eye_buffer, r->direction, &count)))
        return scene_intersect(s, r, 0.0, INFINITY, out, ctx);
    search_start(&ws, r, ctx);
    search_unbounded(g, &ws, 0.0, &tmax);
    search_cell(g, &ws, items, count, &tmax);
    return search_result(&ws, out);
}

int scene_intersect(const scene *s, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    world_search ws;
    search_start(&ws, r, ctx);
    if (!g) {
        search_unprepared(s, &ws, tmin, &tmax);
    } else {
        search_unbounded(g, &ws, tmin, &tmax);
        search_hierarchy(g, &ws, tmin, &tmax);
    }
    return search_result(&ws, out);
}

/* scene_intersect(s, r, 0, infinity) for a ray that leaves bounded entry
 * `index`: the unbounded objects, then the hierarchy from the entry's leaf
 * up. */
static int intersect_leaving(const scene *s, const ray *r, int index, hit *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    world_search ws;
    double tmax = INFINITY;
    uint32_t link;
    if (!g->entry_leaf || (link = g->entry_leaf[index]) == NO_LINK)
        return scene_intersect(s, r, 0.0, INFINITY, out, ctx);
    search_start(&ws, r, ctx);
    search_unbounded(g, &ws, 0.0, &tmax);
    search_upward(g, &ws, link, 0.0, &tmax);
    return search_result(&ws, out);
}

/* 4.4.9, 4.4.10: a ray that starts within an alone sphere's ball (refracted
 * into it, or reflected inside it) and meets the sphere meets nothing
 * bounded before that: every point of the ray up to the sphere lies in the
 * ball, widened by the margin, which no other bounded box comes near (a
 * hit lies in its object's box). Only the unbounded objects can be nearer.
 * A ray from outside the ball, or that misses the sphere, and a ray that
 * leaves any other bounded object, search from the object's leaf up. */
int scene_intersect_near(const scene *s, const ray *r, int near_rank, hit *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    const world_entry *e;
    world_search ws;
    double tmax = INFINITY, t, reach, limit;
    vec3 oc;
    int index;
    if (!g || !g->bounded_of_rank || near_rank < 0 || near_rank >= g->rank_count ||
        (index = g->bounded_of_rank[near_rank]) < 0)
        return scene_intersect(s, r, 0.0, INFINITY, out, ctx);
    e = &g->bounded[index];
    if (!e->alone)
        return intersect_leaving(s, r, index, out, ctx);
    oc = vec3_sub(r->origin, e->vector);
    reach = e->scalar + g->alone_margin;
    if (!(vec3_dot(oc, oc) <= reach * reach) || !entry_hits_plain(e, r, 0.0, INFINITY, &t, ctx))
        return intersect_leaving(s, r, index, out, ctx);
    search_start(&ws, r, ctx);
    search_unbounded(g, &ws, 0.0, &tmax);
    /* consider_entry's test of the sphere up to `limit` finds t exactly
     * when t < limit: its nearest root after 0, already found */
    limit = search_limit(&ws, tmax);
    if (t < limit) {
        hit h = hit_make(e->object, t, 0);
        consider_hit(&ws, e, &h, &tmax);
    }
    return search_result(&ws, out);
}

/* ---- shadow rays ---- */

typedef struct transmission_search {
    const ray *r;
    geom_ctx *ctx;
    double tmin, tmax;
    int black; /* the light is stopped */
    rgb through;
} transmission_search;

/* Multiplies in the filter of every shadow-casting surface of one object
 * between tmin and tmax. The ray never moves, so each call finds the same
 * roots bit for bit and t > the last hit skips exactly the surfaces counted
 * already. Returns 1 when the light is black. */
static int filter_through_object(transmission_search *ts, const object *o)
{
    hit h;
    double from = ts->tmin;
    while (object_intersect(o, ts->r, from, ts->tmax, &h, ts->ctx)) {
        if (h.object->casts_shadow) {
            ts->through = rgb_mul(ts->through, h.object->texture->filter);
            if (rgb_is_black(ts->through)) {
                ts->black = 1;
                return 1;
            }
        }
        from = h.t;
    }
    return 0;
}

/* The light is stopped: black, and 1. */
static inline int blacken(transmission_search *ts)
{
    ts->through = rgb_make(0.0, 0.0, 0.0);
    ts->black = 1;
    return 1;
}

/* Any hit of an opaque object makes black: filter_through_object's answer
 * without looking for the nearest. */
static inline int blocks(transmission_search *ts, const world_entry *e)
{
    hit h;
    double t;
    if (e->test != ENTRY_OBJECT) {
        if (!entry_hits_plain(e, ts->r, ts->tmin, ts->tmax, &t, ts->ctx))
            return 0;
    } else if (!object_occludes(e->object, ts->r, ts->tmin, ts->tmax, &h, ts->ctx)) {
        return 0;
    }
    return blacken(ts);
}

/* filter_through_object for a plain sphere, from its chord: the loop there
 * meets the roots in (tmin, tmax) in order, t0 and then t1 (a double root
 * once), and multiplies the filter in at each. */
static int filter_through_sphere(transmission_search *ts, const world_entry *e)
{
    vec3 oc = vec3_sub(ts->r->origin, e->vector);
    const rgb filter = e->object->texture->filter;
    double t0, t1;
    int crossings = 0, i;
    ts->ctx->tests[SHAPE_SPHERE]++;
    if (ts->tmin >= 0.0 && vec3_dot(oc, ts->r->direction) > 0.0 && vec3_dot(oc, oc) > e->scalar * e->scalar)
        return 0;
    if (!sphere_line_chord(oc, ts->r->direction, e->scalar, &t0, &t1))
        return 0;
    if (t0 > ts->tmin && t0 < ts->tmax)
        crossings++;
    if (t1 > ts->tmin && t1 < ts->tmax && t1 > t0)
        crossings++;
    for (i = 0; i < crossings; i++) {
        ts->through = rgb_mul(ts->through, filter);
        if (rgb_is_black(ts->through)) {
            ts->black = 1;
            return 1;
        }
    }
    return 0;
}

/* One entry's part of the transmission; 1 when the light is black. */
static inline int filter_through_entry(transmission_search *ts, const world_entry *e)
{
    if (e->shadow == SHADOW_NONE)
        return 0;
    if (e->shadow == SHADOW_BLOCKS)
        return blocks(ts, e);
    if (e->test == ENTRY_SPHERE && e->object->texture)
        return filter_through_sphere(ts, e);
    return filter_through_object(ts, e->object);
}

static int filter_through_leaf(transmission_search *ts, const world_entry *e, uint32_t count)
{
    const world_entry *end = e + count;
    for (; e < end; e++)
        if (filter_through_entry(ts, e))
            return 1;
    return 0;
}

/* Does the ray reach child c of the node? As in the nearest-hit search, a
 * child the ray enters beyond tmax (within the box test's widening) is
 * passed over, so that both visit the same leaves. */
static int transmission_reaches(const transmission_search *ts, const bvh_pair_ray *pr, const bvh_pair_node *n, int c,
                                double *entry)
{
    return bvh_pair_hits_child(pr, &n->bounds[0][0][0], c, ts->tmin, ts->tmax, entry) && *entry <= ts->tmax;
}

/* Every leaf the ray reaches, near child first, as search_hierarchy visits
 * them (the order the filters have always multiplied in); 1 when black. */
static int transmit_in_order(const scene_geometry *g, transmission_search *ts, const bvh_pair_ray *pr,
                             bvh_child at)
{
    const bvh_pair_ray ray_data = *pr; /* a local copy stays in registers */
    bvh_child stack[BVH_STACK_SIZE];
    int top = 0;
    for (;;) {
        if (at.count > 0) {
            if (filter_through_leaf(ts, &g->bounded[at.first], at.count))
                return 1;
        } else {
            const bvh_pair_node *n = &g->pairs[at.first];
            double entry0, entry1;
            int hit0 = transmission_reaches(ts, &ray_data, n, 0, &entry0), hit1 = transmission_reaches(ts, &ray_data, n, 1, &entry1);
            if (hit0 | hit1) {
                int first = bvh_pair_first(hit0, hit1, entry0, entry1);
                stack[top] = n->child[1 - first]; /* kept when both are met */
                top += hit0 & hit1;
                at = n->child[first];
                continue;
            }
        }
        if (top == 0)
            return 0;
        at = stack[--top];
    }
}

/* Every leaf the ray reaches, in whatever order is cheapest (no entry
 * distances): for when any blocker will do; 1 when black. (Written out
 * like transmit_in_order rather than sharing a step function with it and
 * with the mesh's searches: the shared step measured 1.5 % more
 * instructions per ray on the sphere grid.) */
static int transmit_any_order(const scene_geometry *g, transmission_search *ts, const bvh_pair_ray *pr,
                              bvh_child at)
{
    const bvh_pair_ray ray_data = *pr; /* a local copy stays in registers */
    bvh_child stack[BVH_STACK_SIZE];
    int top = 0;
    for (;;) {
        if (at.count > 0) {
            if (filter_through_leaf(ts, &g->bounded[at.first], at.count))
                return 1;
        } else {
            const bvh_pair_node *n = &g->pairs[at.first];
            double entry;
            int hit0 = transmission_reaches(ts, &ray_data, n, 0, &entry), hit1 = transmission_reaches(ts, &ray_data, n, 1, &entry);
            if (hit0) {
                if (hit1)
                    stack[top++] = n->child[1];
                at = n->child[0];
                continue;
            }
            if (hit1) {
                at = n->child[1];
                continue;
            }
        }
        if (top == 0)
            return 0;
        at = stack[--top];
    }
}

static void transmit_hierarchy(const scene_geometry *g, transmission_search *ts)
{
    bvh_ray br;
    bvh_pair_ray pr;
    double entry;
    bvh_ray_init(&br, ts->r);
    if (!enters_root(g, &br, ts->tmin, ts->tmax, &entry) || entry > ts->tmax)
        return;
    bvh_pair_ray_init(&pr, &br);
    if (g->ordered_shadows)
        transmit_in_order(g, ts, &pr, g->root.child);
    else
        transmit_any_order(g, ts, &pr, g->root.child);
}

/* Clear light along r between tmin and tmax, nothing tested yet. */
static inline void transmission_start(transmission_search *ts, const ray *r, double tmin, double tmax, geom_ctx *ctx)
{
    ts->r = r;
    ts->ctx = ctx;
    ts->tmin = tmin;
    ts->tmax = tmax;
    ts->black = 0;
    ts->through = rgb_make(1.0, 1.0, 1.0);
}

/* The unbounded objects' part (tested first, beside the hierarchy or the
 * cell); 1 when black. */
static inline int transmit_unbounded(const scene_geometry *g, transmission_search *ts)
{
    int i;
    if (g->unbounded_blocking_planes) {
        /* blocks() of each plane, without filter_through_entry's dispatch
         * (plane_ray_hit directly, as in search_unbounded) */
        for (i = 0; i < g->unbounded_count; i++) {
            const world_entry *e = &g->unbounded[i];
            double t;
            ts->ctx->tests[SHAPE_PLANE]++;
            if (plane_ray_hit(e->vector, e->scalar, ts->r->origin, ts->r->direction, ts->tmin, ts->tmax, &t))
                return blacken(ts);
        }
        return 0;
    }
    for (i = 0; i < g->unbounded_count && !ts->black; i++)
        filter_through_entry(ts, &g->unbounded[i]);
    return ts->black;
}

/* The cell's objects (only shadow-casting ones: build_light_buffers), in
 * the order of the hierarchy's leaves; 1 when black. */
static inline int transmit_cell(const scene_geometry *g, transmission_search *ts, const uint32_t *items, uint32_t count)
{
    bvh_ray br;
    int ray_ready = 0;
    uint32_t i;
    for (i = 0; i < count; i++)
        if (cell_entry_reached(g, items[i], ts->r, ts->tmin, ts->tmax, &br, &ray_ready) &&
            filter_through_entry(ts, &g->bounded[items[i]]))
            return 1;
    return 0;
}

rgb scene_light_transmission(const scene *s, int light_index, const ray *r, double tmax, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    const light_buffer *lb;
    const uint32_t *items;
    transmission_search ts;
    uint32_t count;
    if (!g || !g->light_buffers || light_index < 0 || light_index >= g->light_count ||
        !(lb = g->light_buffers[light_index]) || !(items = light_buffer_items(lb, r->origin, tmax, &count)))
        return scene_transmission(s, r, 0.0, tmax, ctx);
    transmission_start(&ts, r, 0.0, tmax, ctx);
    if (!transmit_unbounded(g, &ts))
        transmit_cell(g, &ts, items, count);
    return ts.through;
}

/* ---- soft shadows: the shaft ----
 * Every shadow ray of a soft light from one point o ends within the disc's
 * radius rho of the light's location L (4.10.3), so each point of it lies
 * within rho of the segment from o to L (o + s (q - o) against o + s (L -
 * o)). The segment from o to L, tested against the boxes widened by rho
 * and a margin of 1e-9 of the scale, finds every object any of them can
 * meet: docs/geometry.md, "Soft shadows: the shaft". */

/* The margins of the light buffers (light_buffer.c): of the scale, and the
 * reach beyond which a ray is answered by the hierarchy. */
#define SHAFT_MARGIN_OF_SCALE 1e-9
#define SHAFT_REACH_OF_SCALE 1e5

/* The slab test of a box given by its near and far planes on each axis
 * (near[a] for the ray's direction), each widened by w. */
static inline int shaft_meets_planes(const bvh_pair_ray *pr, double near_x, double far_x, double near_y,
                                     double far_y, double near_z, double far_z, const double widen[3], double tmax)
{
    double near = 0.0, far = tmax, t0, t1;
    t0 = (near_x + widen[0] - pr->origin_x) * pr->inverse_x;
    t1 = (far_x - widen[0] - pr->origin_x) * pr->inverse_x;
    near = t0 > near ? t0 : near;
    far = t1 < far ? t1 : far;
    t0 = (near_y + widen[1] - pr->origin_y) * pr->inverse_y;
    t1 = (far_y - widen[1] - pr->origin_y) * pr->inverse_y;
    near = t0 > near ? t0 : near;
    far = t1 < far ? t1 : far;
    t0 = (near_z + widen[2] - pr->origin_z) * pr->inverse_z;
    t1 = (far_z - widen[2] - pr->origin_z) * pr->inverse_z;
    near = t0 > near ? t0 : near;
    far = t1 < far ? t1 : far;
    return near <= far * BVH_WIDEN_UP;
}

static inline int shaft_meets_child(const bvh_pair_ray *pr, const bvh_pair_node *n, int c, const double widen[3],
                                    double tmax)
{
    const double *b = &n->bounds[0][0][0] + c;
    return shaft_meets_planes(pr, b[pr->near_x], b[pr->far_x], b[pr->near_y], b[pr->far_y], b[pr->near_z],
                              b[pr->far_z], widen, tmax);
}

/* Appends the shadow-casting entries of every leaf the segment meets. */
static void shaft_collect(const scene_geometry *g, const bvh_pair_ray *pr, const double widen[3], double tmax,
                          uint32_t *items, uint32_t *count)
{
    const bvh_pair_ray ray_data = *pr; /* a local copy stays in registers */
    bvh_child stack[BVH_STACK_SIZE], at = g->root.child;
    int top = 0;
    for (;;) {
        if (at.count > 0) {
            uint32_t i;
            for (i = at.first; i < at.first + at.count; i++)
                if (g->bounded[i].shadow != SHADOW_NONE)
                    items[(*count)++] = i;
        } else {
            const bvh_pair_node *n = &g->pairs[at.first];
            int hit0 = shaft_meets_child(&ray_data, n, 0, widen, tmax);
            int hit1 = shaft_meets_child(&ray_data, n, 1, widen, tmax);
            if (hit0) {
                if (hit1)
                    stack[top++] = n->child[1];
                at = n->child[0];
                continue;
            }
            if (hit1) {
                at = n->child[1];
                continue;
            }
        }
        if (top == 0)
            return;
        at = stack[--top];
    }
}

/* Can a ray from o to a point within radius of the light meet the plain
 * plane e (normal n, offset c)? plane_ray_hit's t is (c - n . o) / (n . d),
 * its numerator the same bits for every ray from o. No ray can when,
 * beyond the radius and a margin of 1e-9 of every magnitude involved
 * (far more than the roundings of n . d, t and tmax):
 * - the whole ball lies beyond o along the normal on the side away from
 *   the plane: every ray moves away from it, and n . d has the other sign
 *   than the numerator, so t < 0; or
 * - the whole ball lies on o's side of the plane: the rays end before they
 *   reach it, t > tmax. */
static int shaft_may_cross_plane(const world_entry *e, vec3 o, vec3 light, double radius, double distance)
{
    double numerator = e->scalar - vec3_dot(e->vector, o);
    double gap = vec3_dot(e->vector, vec3_sub(light, o)); /* the light beyond o, along n */
    double height = vec3_dot(e->vector, light) - e->scalar; /* the light above the plane */
    double reach = radius * (1.0 + 1e-9) +
                   1e-9 * (distance + radius + fabs(e->scalar) + 3.0 * (vec3_max_abs(light) + vec3_max_abs(o)));
    if (numerator == 0.0)
        return 0; /* t = 0 is never in (0, tmax) */
    if (numerator < 0.0) /* o above the plane: rays to it must go down */
        return !(gap > reach) && !(height > reach);
    return !(-gap > reach) && !(-height > reach);
}

/* The unbounded entries the rays may meet, in their order. */
static uint32_t shaft_unbounded(const scene_geometry *g, vec3 origin, vec3 light, double radius, double distance,
                                uint32_t *items)
{
    uint32_t count = 0;
    int i;
    for (i = 0; i < g->unbounded_count; i++) {
        const world_entry *e = &g->unbounded[i];
        if (e->shadow == SHADOW_NONE)
            continue;
        if (e->test == ENTRY_PLANE && !shaft_may_cross_plane(e, origin, light, radius, distance))
            continue;
        items[count++] = (uint32_t)i;
    }
    return count;
}

/* Clear: no entry, and no ray to the disc longer than the reach (the
 * longest is the distance and the radius, give or take their roundings). */
static void shaft_check_clear(shadow_shaft *shaft, double distance, double radius)
{
    shaft->clear = shaft->count == 0 && shaft->unbounded_count == 0 &&
                   (distance + radius * (1.0 + 1e-6)) * (1.0 + 1e-9) <= shaft->reach;
}

int scene_shadow_shaft(const scene *s, vec3 origin, vec3 light, double radius, shadow_shaft *out, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    double scale, distance, w;
    double widen[3];
    bvh_ray br;
    bvh_pair_ray pr;
    ray r;
    out->items = out->unbounded = NULL;
    out->count = out->unbounded_count = 0;
    out->clear = 0;
    /* any order of the shadow tests must give the same answer (as for the
     * light buffers), and the entries' boxes must be kept */
    if (!g || g->ordered_shadows || !g->bounded_boxes)
        return 0;
    scale = fp_max(g->box_scale, vec3_max_abs(light));
    distance = vec3_length(vec3_sub(light, origin));
    if (!(scale > 1e-290 && scale < 1e300) || !(radius >= 0.0 && radius < 1e300) ||
        !(distance > 0.0 && distance <= SHAFT_REACH_OF_SCALE * scale))
        return 0;
    if (ctx->shaft_capacity < g->bounded_count + g->unbounded_count) {
        int capacity = g->bounded_count + g->unbounded_count;
        uint32_t *grown = rl_realloc_array(ctx->shaft_items, (size_t)capacity, sizeof *grown);
        if (!grown)
            return 0;
        ctx->shaft_items = grown;
        ctx->shaft_capacity = capacity;
    }
    out->items = ctx->shaft_items;
    out->unbounded = ctx->shaft_items + g->bounded_count;
    out->unbounded_count = shaft_unbounded(g, origin, light, radius, distance, ctx->shaft_items + g->bounded_count);
    out->reach = SHAFT_REACH_OF_SCALE * scale;
    /* the radius, its roundings (1e-6 of it) and the margin, each widening
     * itself rounded up by far more than its own rounding */
    w = (radius * (1.0 + 1e-6) + SHAFT_MARGIN_OF_SCALE * scale) * (1.0 + 1e-9);
    r.origin = origin;
    r.direction = vec3_scale(vec3_sub(light, origin), 1.0 / distance);
    bvh_ray_init(&br, &r);
    /* the near plane moves against the direction, the far one with it */
    widen[0] = br.negative[0] ? w : -w;
    widen[1] = br.negative[1] ? w : -w;
    widen[2] = br.negative[2] ? w : -w;
    bvh_pair_ray_init(&pr, &br);
    {
        const double(*b)[3] = (const double(*)[3])g->root.bounds;
        if (!shaft_meets_planes(&pr, b[br.negative[0]][0], b[1 - br.negative[0]][0], b[br.negative[1]][1],
                                b[1 - br.negative[1]][1], b[br.negative[2]][2], b[1 - br.negative[2]][2], widen,
                                distance)) {
            shaft_check_clear(out, distance, radius);
            return 1;
        }
    }
    shaft_collect(g, &pr, widen, distance, ctx->shaft_items, &out->count);
    shaft_check_clear(out, distance, radius);
    return 1;
}

rgb scene_shaft_transmission(const scene *s, const shadow_shaft *shaft, const ray *r, double tmax, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    transmission_search ts;
    uint32_t i;
    if (!(tmax <= shaft->reach))
        return scene_transmission(s, r, 0.0, tmax, ctx);
    transmission_start(&ts, r, 0.0, tmax, ctx);
    for (i = 0; i < shaft->unbounded_count; i++)
        if (filter_through_entry(&ts, &g->unbounded[shaft->unbounded[i]]))
            return ts.through;
    transmit_cell(g, &ts, shaft->items, shaft->count);
    return ts.through;
}

rgb scene_transmission(const scene *s, const ray *r, double tmin, double tmax, geom_ctx *ctx)
{
    const scene_geometry *g = s->geometry;
    transmission_search ts;
    int i;
    transmission_start(&ts, r, tmin, tmax, ctx);
    if (!g) {
        for (i = 0; i < s->object_count && !ts.black; i++)
            filter_through_object(&ts, s->objects[i]);
    } else if (!transmit_unbounded(g, &ts)) {
        transmit_hierarchy(g, &ts);
    }
    return ts.through;
}

void scene_world_stats(const scene *s, world_stats *out)
{
    memset(out, 0, sizeof *out);
    if (s->geometry)
        *out = s->geometry->stats;
}

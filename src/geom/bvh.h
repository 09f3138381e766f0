/* A bounding volume hierarchy over items with boxes: a binned surface area
 * heuristic builder (Wald, "On fast Construction of SAH-based Bounding
 * Volume Hierarchies", 2007) flattened depth-first into an array, and a
 * robust ray/box slab test (Ize, "Robust BVH Ray Traversal", JCGT 2013).
 * The world builds one over its top-level objects; trianglelist builds one
 * over its triangles and stores it compactly. Private to src/geom. */
#ifndef RAYLAB_GEOM_BVH_H
#define RAYLAB_GEOM_BVH_H

#include <float.h>
#include <stddef.h>
#include <stdint.h>

#include "geom/shape.h"

/* Depth-first layout: an inner node's first child is the next node, its
 * second child is node `first`. A leaf holds items order[first ..
 * first + count - 1]. */
typedef struct bvh_node {
    double bounds[2][3]; /* [0] the low corner, [1] the high one; x, y, z */
    int first;
    int count; /* 0 for inner nodes */
} bvh_node;

static inline void bvh_node_set_box(bvh_node *n, bbox b)
{
    n->bounds[0][0] = b.lo.x, n->bounds[0][1] = b.lo.y, n->bounds[0][2] = b.lo.z;
    n->bounds[1][0] = b.hi.x, n->bounds[1][1] = b.hi.y, n->bounds[1][2] = b.hi.z;
}

static inline bbox bvh_node_box(const bvh_node *n)
{
    return bbox_make(vec3_make(n->bounds[0][0], n->bounds[0][1], n->bounds[0][2]),
                     vec3_make(n->bounds[1][0], n->bounds[1][1], n->bounds[1][2]));
}

typedef struct bvh {
    bvh_node *nodes;
    int node_count;
    int *order; /* item indices in leaf order */
    int item_count;
    int depth; /* levels below the root, at most BVH_MAX_DEPTH */
} bvh;

typedef struct bvh_build_options {
    int max_leaf_items;       /* a leaf never holds more (unless all items coincide) */
    double traversal_cost;    /* SAH cost of visiting an inner node ... */
    double intersection_cost; /* ... relative to testing one item */
    int linear_item_count;    /* from this many items on, the linear build (0: never) */
} bvh_build_options;

/* The linear build (Lauterbach et al., "Fast BVH Construction on GPUs",
 * 2009; Karras, "Maximizing Parallelism in the Construction of BVHs,
 * Octrees, and k-d Trees", 2012): the items sorted by the Morton codes of
 * their centroids, each node split at the highest bit in which its codes
 * differ. Several times faster than the SAH build, with a tree that costs
 * rays somewhat more, so only trees of at least this many items use it
 * (docs/geometry-mesh.md, "The bounding volume hierarchy"). */
#define BVH_LINEAR_ITEM_COUNT 65536

/* The tree is never deeper than this: below BVH_MEDIAN_DEPTH the builder
 * splits at the median, which halves the item count, so the depth stays
 * bounded for any input and traversal needs only a fixed stack. */
#define BVH_MEDIAN_DEPTH 64
#define BVH_MAX_DEPTH (BVH_MEDIAN_DEPTH + 33)
#define BVH_STACK_SIZE (BVH_MAX_DEPTH + 2)

/* Builds over item_count finite boxes. Returns 0, or -1 when out of memory
 * (out is then empty). item_count 0 gives an empty tree. */
int bvh_build(bvh *out, const bbox *item_boxes, int item_count, const bvh_build_options *options);
/* The same tree, built in the caller's array (no copy): item_boxes is left
 * in leaf order, item_boxes[i] the box of item order[i]. */
int bvh_build_in_place(bvh *out, bbox *item_boxes, int item_count, const bvh_build_options *options);
void bvh_free(bvh *b);

/* A ray prepared for slab tests: reciprocal direction, with +-infinity
 * for zero components (signed like the zero). */
typedef struct bvh_ray {
    double origin[3];
    double inverse[3];
    int negative[3];
} bvh_ray;

void bvh_ray_init(bvh_ray *br, const ray *r);

/* Ize 2013: the slab distances, computed with three roundings each, are
 * widened by 2 gamma(3) (gamma(n) = n u / (1 - n u), u = DBL_EPSILON / 2),
 * so a box is never missed because of rounding. */
#define BVH_GAMMA3 (3.0 * (DBL_EPSILON / 2.0) / (1.0 - 3.0 * (DBL_EPSILON / 2.0)))
#define BVH_WIDEN_UP (1.0 + 2.0 * BVH_GAMMA3)
#define BVH_WIDEN_DOWN (1.0 - 2.0 * BVH_GAMMA3)

/* Does the ray meet the box for some t in [tmin, tmax]? *entry receives
 * where it enters (at least tmin). Ize 2013: each slab distance is two
 * roundings from exact (and the reciprocal one more), so widening the far
 * distance by 2 gamma(3) before comparing never misses a box. A NaN (the
 * origin exactly on a slab plane of a zero direction component, 0 * inf)
 * compares false and leaves the interval alone: the boundary counts as
 * inside. tmin must be >= 0. */
static inline int bvh_ray_hits_bounds(const bvh_ray *br, const double bounds[2][3], double tmin, double tmax,
                                      double *entry)
{
    double near = tmin, far = tmax, t0, t1;
    int axis;
    for (axis = 0; axis < 3; axis++) {
        /* the near plane is the low one unless the direction is negative */
        t0 = (bounds[br->negative[axis]][axis] - br->origin[axis]) * br->inverse[axis];
        t1 = (bounds[1 - br->negative[axis]][axis] - br->origin[axis]) * br->inverse[axis];
        if (t0 > near)
            near = t0;
        if (t1 < far)
            far = t1;
    }
    /* Queries never start before t = 0, so a far distance below 0 misses
     * whatever it is multiplied by: widening up is enough. */
    far *= BVH_WIDEN_UP;
    *entry = near;
    return near <= far;
}

/* The same for a box given as two corners (the compact mesh nodes). */
static inline int bvh_ray_hits_box(const bvh_ray *br, const double lo[3], const double hi[3], double tmin, double tmax,
                                   double *entry)
{
    double bounds[2][3];
    int axis;
    for (axis = 0; axis < 3; axis++) {
        bounds[0][axis] = lo[axis];
        bounds[1][axis] = hi[axis];
    }
    return bvh_ray_hits_bounds(br, (const double(*)[3])bounds, tmin, tmax, entry);
}

int bvh_ray_hits_bbox(const bvh_ray *br, bbox box, double tmin, double tmax, double *entry);

/* ---- the traversal layout ----
 * The tree flattened for traversal: an inner node holds the boxes of its two
 * children side by side, so that one visit reads both (the layout of
 * Embree's wide nodes, with two children), and a child is either another
 * pair node or a leaf's range of items, which needs no node of its own.
 * The world keeps double boxes; a mesh keeps float boxes rounded outward,
 * 64 bytes a node. */
typedef struct bvh_child {
    uint32_t first; /* inner (count 0): a pair node; leaf: its first item */
    uint32_t count; /* leaf: its items (> 0); inner: 0 */
} bvh_child;

typedef struct bvh_pair_node {
    double bounds[2][3][2]; /* [low, high][axis][child] */
    bvh_child child[2];
} bvh_pair_node;

typedef struct bvh_float_pair_node {
    float bounds[2][3][2]; /* [low, high][axis][child], rounded outward */
    bvh_child child[2];
} bvh_float_pair_node;

/* The root of a flattened tree: its box and what it is. */
typedef struct bvh_root {
    double bounds[2][3]; /* for a float tree: the float box, rounded outward */
    bvh_child child;
} bvh_root;

/* The pair nodes of a tree from bvh_build: (node_count - 1) / 2 of them in
 * depth-first order (*pairs is NULL when the root is a leaf). Returns 0, or
 * -1 when out of memory. */
int bvh_make_pairs(const bvh *tree, bvh_pair_node **pairs, bvh_root *root);
int bvh_make_float_pairs(const bvh *tree, bvh_float_pair_node **pairs, bvh_root *root);

/* A ray for pair-node tests: per axis, the index into a node's flattened
 * bounds of the near plane and of the far plane of its first child (the
 * second child's are the next ones). The ray's sign data are chosen once,
 * so the tests of a traversal read them from registers. */
typedef struct bvh_pair_ray {
    /* Named members rather than arrays indexed by axis: a local copy is
     * then split into scalars that stay in registers through a traversal,
     * where an array would be reloaded after every store to a double. */
    double origin_x, origin_y, origin_z, inverse_x, inverse_y, inverse_z;
    ptrdiff_t near_x, near_y, near_z, far_x, far_y, far_z; /* pointer-sized: an address offset */
} bvh_pair_ray;

static inline void bvh_pair_ray_init(bvh_pair_ray *pr, const bvh_ray *br)
{
    pr->origin_x = br->origin[0];
    pr->origin_y = br->origin[1];
    pr->origin_z = br->origin[2];
    pr->inverse_x = br->inverse[0];
    pr->inverse_y = br->inverse[1];
    pr->inverse_z = br->inverse[2];
    pr->near_x = br->negative[0] * 6;
    pr->near_y = br->negative[1] * 6 + 2;
    pr->near_z = br->negative[2] * 6 + 4;
    pr->far_x = (1 - br->negative[0]) * 6;
    pr->far_y = (1 - br->negative[1]) * 6 + 2;
    pr->far_z = (1 - br->negative[2]) * 6 + 4;
}

/* One axis of the slab test: narrows [*near, *far] to the slab's. */
#define BVH_PAIR_SLAB(bounds, near_index, far_index, origin, inverse, near, far)                                       \
    do {                                                                                                                \
        double t0_ = ((double)(bounds)[near_index] - (origin)) * (inverse);                                          \
        double t1_ = ((double)(bounds)[far_index] - (origin)) * (inverse);                                           \
        near = t0_ > near ? t0_ : near;                                                                                \
        far = t1_ < far ? t1_ : far;                                                                                   \
    } while (0)

/* bvh_ray_hits_bounds for child c of a pair node (bounds: its flattened
 * bounds), with the same roundings, so the same answer and entry. */
static inline int bvh_pair_hits_child(const bvh_pair_ray *pr, const double *bounds, int c, double tmin, double tmax,
                                      double *entry)
{
    double near = tmin, far = tmax;
    bounds += c;
    BVH_PAIR_SLAB(bounds, pr->near_x, pr->far_x, pr->origin_x, pr->inverse_x, near, far);
    BVH_PAIR_SLAB(bounds, pr->near_y, pr->far_y, pr->origin_y, pr->inverse_y, near, far);
    BVH_PAIR_SLAB(bounds, pr->near_z, pr->far_z, pr->origin_z, pr->inverse_z, near, far);
    far *= BVH_WIDEN_UP;
    *entry = near;
    return near <= far;
}

/* The same for float bounds: each plane is converted exactly to double. */
static inline int bvh_pair_hits_float_child(const bvh_pair_ray *pr, const float *bounds, int c, double tmin,
                                            double tmax, double *entry)
{
    double near = tmin, far = tmax;
    bounds += c;
    BVH_PAIR_SLAB(bounds, pr->near_x, pr->far_x, pr->origin_x, pr->inverse_x, near, far);
    BVH_PAIR_SLAB(bounds, pr->near_y, pr->far_y, pr->origin_y, pr->inverse_y, near, far);
    BVH_PAIR_SLAB(bounds, pr->near_z, pr->far_z, pr->origin_z, pr->inverse_z, near, far);
    far *= BVH_WIDEN_UP;
    *entry = near;
    return near <= far;
}

/* A child waiting on a traversal stack, with where the ray enters it. */
typedef struct bvh_pending_child {
    bvh_child child;
    double entry;
} bvh_pending_child;

/* Of a pair node whose children the ray meets (hit0, hit1, not both 0):
 * the child to visit first, the nearer by entry distance, child 0 on a
 * tie. The searches take the other one, when both are met, by a selection
 * rather than a branch: these outcomes are as good as random, and the
 * mispredicted branches cost the sphere grid about 4 % of its time
 * (docs/performance.md, "The fourth round"). */
static inline int bvh_pair_first(int hit0, int hit1, double entry0, double entry1)
{
    return hit0 && (!hit1 || entry0 <= entry1) ? 0 : 1;
}


/* Called for each item of a leaf the ray reaches: tests it against the
 * interval (tmin, *tmax) and, on a hit, lowers *tmax to the hit's
 * distance (or keeps it, for ties) and returns 1. Setting *tmax below tmin
 * ends the traversal. */
typedef int (*bvh_item_test)(void *user, int item, double tmin, double *tmax);

typedef struct bvh_pending {
    int node;
    double entry;
} bvh_pending;

/* Visits the leaves near child first, skipping subtrees that start beyond
 * the nearest hit so far. Returns whether any item test returned 1. Inline,
 * so that a caller's static test function is inlined into its traversal. */
static inline int bvh_traverse(const bvh *b, const ray *r, double tmin, double tmax, bvh_item_test test, void *user)
{
    bvh_pending stack[BVH_STACK_SIZE];
    bvh_ray br;
    int top = 0, found = 0;
    double entry;
    if (b->node_count == 0)
        return 0;
    bvh_ray_init(&br, r);
    if (!bvh_ray_hits_bounds(&br, (const double(*)[3])b->nodes[0].bounds, tmin, tmax, &entry))
        return 0;
    stack[top].node = 0;
    stack[top++].entry = entry;
    while (top > 0) {
        const bvh_pending pending = stack[--top];
        const bvh_node *n = &b->nodes[pending.node];
        if (pending.entry > tmax)
            continue; /* a nearer hit was found after it was pushed */
        if (n->count == 0) {
            int left = pending.node + 1, right = n->first;
            double left_entry, right_entry;
            int hit_left = bvh_ray_hits_bounds(&br, (const double(*)[3])b->nodes[left].bounds, tmin, tmax, &left_entry);
            int hit_right = bvh_ray_hits_bounds(&br, (const double(*)[3])b->nodes[right].bounds, tmin, tmax, &right_entry);
            if (hit_left && hit_right) {
                /* the nearer child on top */
                int near_is_left = left_entry <= right_entry;
                stack[top].node = near_is_left ? right : left;
                stack[top++].entry = near_is_left ? right_entry : left_entry;
                stack[top].node = near_is_left ? left : right;
                stack[top++].entry = near_is_left ? left_entry : right_entry;
            } else if (hit_left || hit_right) {
                stack[top].node = hit_left ? left : right;
                stack[top++].entry = hit_left ? left_entry : right_entry;
            }
        } else {
            int i;
            for (i = n->first; i < n->first + n->count; i++)
                if (test(user, b->order[i], tmin, &tmax))
                    found = 1;
        }
    }
    return found;
}

#endif

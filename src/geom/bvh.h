/* A bounding volume hierarchy over items with boxes: a binned surface area
 * heuristic builder (Wald, "On fast Construction of SAH-based Bounding
 * Volume Hierarchies", 2007) flattened depth-first into an array, and a
 * robust ray/box slab test (Ize, "Robust BVH Ray Traversal", JCGT 2013).
 * The world builds one over its top-level objects; trianglelist builds one
 * over its triangles and stores it compactly. Private to src/geom. */
#ifndef RAYLAB_GEOM_BVH_H
#define RAYLAB_GEOM_BVH_H

#include <float.h>

#include "geom/shape.h"

/* Depth-first layout: an inner node's first child is the next node, its
 * second child is node `first`. A leaf holds items order[first ..
 * first + count - 1]. */
typedef struct bvh_node {
    bbox box;
    int first;
    int count; /* 0 for inner nodes */
} bvh_node;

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
} bvh_build_options;

/* The tree is never deeper than this: below BVH_MEDIAN_DEPTH the builder
 * splits at the median, which halves the item count, so the depth stays
 * bounded for any input and traversal needs only a fixed stack. */
#define BVH_MEDIAN_DEPTH 64
#define BVH_MAX_DEPTH (BVH_MEDIAN_DEPTH + 33)
#define BVH_STACK_SIZE (BVH_MAX_DEPTH + 2)

/* Builds over item_count finite boxes. Returns 0, or -1 when out of memory
 * (out is then empty). item_count 0 gives an empty tree. */
int bvh_build(bvh *out, const bbox *item_boxes, int item_count, const bvh_build_options *options);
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

/* One slab: narrows [*near, *far]. A NaN (origin exactly on a slab plane of
 * a zero direction component: 0 * infinity) compares false and leaves the
 * interval alone, which counts the boundary as inside. */
static inline void bvh_clip_slab(double origin, double inverse, double lo, double hi, int negative, double *near,
                                 double *far)
{
    double t0 = ((negative ? hi : lo) - origin) * inverse;
    double t1 = ((negative ? lo : hi) - origin) * inverse;
    t0 = t0 >= 0.0 ? t0 * BVH_WIDEN_DOWN : t0 * BVH_WIDEN_UP;
    t1 = t1 >= 0.0 ? t1 * BVH_WIDEN_UP : t1 * BVH_WIDEN_DOWN;
    if (t0 > *near)
        *near = t0;
    if (t1 < *far)
        *far = t1;
}

/* Does the ray meet the box [lo, hi] for some t in [tmin, tmax]? *entry
 * receives where it enters (at least tmin). */
static inline int bvh_ray_hits_box(const bvh_ray *br, const double lo[3], const double hi[3], double tmin, double tmax,
                                   double *entry)
{
    bvh_clip_slab(br->origin[0], br->inverse[0], lo[0], hi[0], br->negative[0], &tmin, &tmax);
    bvh_clip_slab(br->origin[1], br->inverse[1], lo[1], hi[1], br->negative[1], &tmin, &tmax);
    bvh_clip_slab(br->origin[2], br->inverse[2], lo[2], hi[2], br->negative[2], &tmin, &tmax);
    *entry = tmin;
    return tmin <= tmax;
}

int bvh_ray_hits_bbox(const bvh_ray *br, bbox box, double tmin, double tmax, double *entry);

/* Called for each item of a leaf the ray reaches: tests it against the
 * interval (tmin, *tmax) and, on a hit, lowers *tmax to the hit's
 * distance (or keeps it, for ties) and returns 1. */
typedef int (*bvh_item_test)(void *user, int item, double tmin, double *tmax);

/* Visits the leaves near child first, skipping subtrees that start beyond
 * the nearest hit so far. Returns whether any item test returned 1. */
int bvh_traverse(const bvh *b, const ray *r, double tmin, double tmax, bvh_item_test test, void *user);

#endif

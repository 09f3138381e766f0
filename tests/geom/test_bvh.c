/* The bounding volume hierarchy (src/geom/bvh.c): the nearest item and
 * every reachable item agree with brute force over random boxes and rays;
 * the tree's invariants hold, also for coincident and adversarial inputs;
 * the slab test is robust for zero direction components and boundaries. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "geom/bvh.h"
#include "support.h"

/* ---- a hash-based generator: no rand(), same numbers everywhere ---------- */


static const bvh_build_options test_options = {4, 1.0, 1.0, 0};
/* The linear build for every count (its threshold 1). */
static const bvh_build_options linear_options = {4, 1.0, 1.0, 1};

/* The looped tests run each case with both builders. */
static const bvh_build_options *const builders[] = {&test_options, &linear_options};
#define BUILDER_COUNT 2

/* ---- brute force --------------------------------------------------------- */

/* The exact (unwidened) slab test: where the ray enters the box, if it
 * meets it within [tmin, tmax]. */
static int ray_enters_box(const ray *r, bbox b, double tmin, double tmax, double *entry)
{
    int axis;
    for (axis = 0; axis < 3; axis++) {
        double o = vec3_get(r->origin, axis), dir = vec3_get(r->direction, axis);
        double lo = vec3_get(b.lo, axis), hi = vec3_get(b.hi, axis), t0, t1;
        if (dir == 0.0) {
            if (o < lo || o > hi)
                return 0;
            continue;
        }
        t0 = (lo - o) / dir;
        t1 = (hi - o) / dir;
        if (t0 > t1) {
            double swap = t0;
            t0 = t1;
            t1 = swap;
        }
        tmin = fmax(tmin, t0);
        tmax = fmin(tmax, t1);
    }
    *entry = tmin;
    return tmin <= tmax;
}

/* The item "hit" of these tests: the ray's entry into the item's box. */
typedef struct box_search {
    const bbox *boxes;
    const ray *r;
    int nearest_item;
    char *visited; /* NULL: search for the nearest; else mark every item */
    int visits;
} box_search;

static int test_box_item(void *user, int item, double tmin, double *tmax)
{
    box_search *s = user;
    double entry;
    s->visits++;
    if (s->visited) {
        s->visited[item] = 1;
        return 0;
    }
    if (!ray_enters_box(s->r, s->boxes[item], tmin, *tmax, &entry))
        return 0;
    if (entry == *tmax && item > s->nearest_item)
        return 0;
    *tmax = entry;
    s->nearest_item = item;
    return 1;
}

static bbox *random_boxes(int count, draw *d)
{
    bbox *boxes = malloc((size_t)(count > 0 ? count : 1) * sizeof *boxes);
    int i;
    for (i = 0; i < count; i++) {
        vec3 c = next_in_cube(d, 50.0), h = vec3_abs(next_in_cube(d, i % 7 == 0 ? 5.0 : 1.0));
        if (i % 11 == 0)
            h.z = 0.0; /* flat boxes, as a triangle in a coordinate plane has */
        boxes[i] = bbox_make(vec3_sub(c, h), vec3_add(c, h));
    }
    return boxes;
}

static ray random_ray(draw *d)
{
    ray r;
    r.origin = next_in_cube(d, 80.0);
    r.direction = vec3_sub(next_in_cube(d, 40.0), r.origin);
    /* Axis-parallel directions, with +0 and -0 components, now and then. */
    switch (d->n % 9) {
    case 0: r.direction.x = 0.0; break;
    case 1: r.direction.y = -0.0; r.direction.z = 0.0; break;
    default: break;
    }
    return r;
}

/* ---- invariants ----------------------------------------------------------- */

static int box_contains(bbox outer, bbox inner)
{
    return outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
           outer.hi.x >= inner.hi.x && outer.hi.y >= inner.hi.y && outer.hi.z >= inner.hi.z;
}

/* Every item appears in exactly one leaf, every box contains its subtree's,
 * leaves hold at most max_leaf_items unless their items coincide. */
static void check_invariants(const bvh *tree, const bbox *boxes, int count, const char *name)
{
    char *seen = calloc((size_t)(count > 0 ? count : 1), 1);
    int i, j, in_leaves = 0;
    ck_assert_int_eq(tree->item_count, count);
    ck_assert_msg(tree->node_count <= 2 * count - 1, "'%s': %d nodes for %d items", name, tree->node_count, count);
    ck_assert_msg(tree->depth <= BVH_MAX_DEPTH, "'%s': depth %d", name, tree->depth);
    for (i = 0; i < tree->node_count; i++) {
        const bvh_node *n = &tree->nodes[i];
        if (n->count == 0) {
            ck_assert_msg(n->first > i + 1 && n->first < tree->node_count, "'%s': node %d's children", name, i);
            ck_assert_msg(box_contains(bvh_node_box(n), bvh_node_box(&tree->nodes[i + 1])) && box_contains(bvh_node_box(n), bvh_node_box(&tree->nodes[n->first])),
                          "'%s': node %d does not contain its children", name, i);
            continue;
        }
        for (j = n->first; j < n->first + n->count; j++) {
            int item = tree->order[j];
            ck_assert_msg(item >= 0 && item < count && !seen[item], "'%s': item %d twice or out of range", name, item);
            seen[item] = 1;
            ck_assert_msg(box_contains(bvh_node_box(n), boxes[item]), "'%s': leaf %d does not contain item %d", name, i, item);
            if (n->count > test_options.max_leaf_items)
                ck_assert_msg(memcmp(&boxes[item], &boxes[tree->order[n->first]], sizeof(bbox)) == 0,
                              "'%s': leaf %d holds %d distinct items", name, i, n->count);
        }
        in_leaves += n->count;
    }
    ck_assert_msg(in_leaves == count, "'%s': %d items in leaves, expected %d", name, in_leaves, count);
    free(seen);
}

/* ---- against brute force --------------------------------------------------- */

static const int brute_counts[] = {1, 2, 3, 10, 100, 1000, 20000};
#define BRUTE_CASES ((int)(sizeof brute_counts / sizeof brute_counts[0]))

/* The traversal finds the nearest box of random rays exactly as a loop
 * over all of them does (ties to the lower index). */
static void check_nearest_hits(const bvh *tree, const bbox *boxes, int count, draw *d, int rays)
{
    int i, j;
    for (i = 0; i < rays; i++) {
        ray r = random_ray(d);
        double tmin = i % 3 ? 0.0 : 0.3, tmax = i % 5 ? INFINITY : 0.8, nearest = tmax, entry;
        int expected = -1, found;
        box_search s;
        for (j = 0; j < count; j++)
            if (ray_enters_box(&r, boxes[j], tmin, nearest, &entry) && (entry < nearest || expected < 0)) {
                nearest = entry;
                expected = j;
            }
        memset(&s, 0, sizeof s);
        s.boxes = boxes;
        s.r = &r;
        s.nearest_item = -1;
        found = bvh_traverse(tree, &r, tmin, tmax, test_box_item, &s);
        ck_assert_msg(found == (expected >= 0), "%d boxes, ray %d: found %d, brute force %d", count, i, found,
                      expected >= 0);
        ck_assert_msg(s.nearest_item == expected, "%d boxes, ray %d: nearest item %d, brute force %d", count, i,
                      s.nearest_item, expected);
    }
}

START_TEST(test_nearest_matches_brute_force)
{
    int count = brute_counts[_i % BRUTE_CASES];
    draw d = {100 + (uint64_t)count, 0};
    bbox *boxes = random_boxes(count, &d);
    bvh tree;
    ck_assert_int_eq(bvh_build(&tree, boxes, count, builders[_i / BRUTE_CASES]), 0);
    check_invariants(&tree, boxes, count, _i / BRUTE_CASES ? "random boxes, linear" : "random boxes");
    check_nearest_hits(&tree, boxes, count, &d, (int)test_trials(2000, 200));
    bvh_free(&tree);
    free(boxes);
}
END_TEST

/* Without pruning, the traversal reaches every item whose box the ray
 * meets (the node tests are conservative), and far fewer than all. */
START_TEST(test_every_reachable_item_is_visited)
{
    const int count = 5000;
    draw d = {5, 0};
    bbox *boxes = random_boxes(count, &d);
    char *visited = malloc(count);
    bvh tree;
    long visits = 0;
    int i, j, rays = (int)test_trials(2000, 200);
    ck_assert_int_eq(bvh_build(&tree, boxes, count, &test_options), 0);
    for (i = 0; i < rays; i++) {
        ray r = random_ray(&d);
        box_search s;
        double entry;
        memset(visited, 0, count);
        memset(&s, 0, sizeof s);
        s.boxes = boxes;
        s.r = &r;
        s.visited = visited;
        bvh_traverse(&tree, &r, 0.0, INFINITY, test_box_item, &s);
        visits += s.visits;
        for (j = 0; j < count; j++)
            if (ray_enters_box(&r, boxes[j], 0.0, INFINITY, &entry))
                ck_assert_msg(visited[j], "ray %d meets box %d but the traversal never reached it", i, j);
    }
    ck_assert_msg(visits < (long)rays * count / 10, "%ld visits: the hierarchy culls almost nothing", visits);
    bvh_free(&tree);
    free(visited);
    free(boxes);
}
END_TEST

/* ---- awkward inputs ---------------------------------------------------- */

typedef enum awkward_kind {
    ALL_THE_SAME,
    POINTS_ON_A_LINE,
    EXPONENTIAL,
    NESTED,
    SUBNORMAL_SPACING
} awkward_kind;

typedef struct awkward_case {
    const char *name;
    awkward_kind kind;
    int count;
} awkward_case;

static const awkward_case awkward_cases[] = {
    {"1000 identical boxes", ALL_THE_SAME, 1000},
    {"points on a line", POINTS_ON_A_LINE, 3000},
    {"exponentially spaced (1 : n-1 splits)", EXPONENTIAL, 1000},
    {"nested boxes sharing a centre", NESTED, 500},
    /* Centroids spread over less than 1e-307: the bin scale is infinite. */
    {"points a subnormal step apart", SUBNORMAL_SPACING, 300},
};

static bbox awkward_box(awkward_kind kind, int i)
{
    switch (kind) {
    case ALL_THE_SAME: return bbox_make(vec3_make(0, 0, 0), vec3_make(1, 1, 1));
    case POINTS_ON_A_LINE: return bbox_make(vec3_make(i, 0, 0), vec3_make(i, 0, 0));
    case EXPONENTIAL: {
        double x = ldexp(1.0, i % 900 - 450);
        return bbox_make(vec3_make(x, 0, 0), vec3_make(x * 1.5, 1, 1));
    }
    case SUBNORMAL_SPACING: {
        double x = i * 4.9406564584124654e-324;
        return bbox_make(vec3_make(x, 0, 0), vec3_make(x, 0, 0));
    }
    default: return bbox_make(vec3_make(-i, -i, -i), vec3_make(i, i, i));
    }
}

#define AWKWARD_CASES ((int)(sizeof awkward_cases / sizeof awkward_cases[0]))

START_TEST(test_awkward_inputs_stay_shallow_and_correct)
{
    const awkward_case *c = &awkward_cases[_i % AWKWARD_CASES];
    bbox *boxes = calloc((size_t)c->count, sizeof *boxes);
    char *visited = calloc((size_t)c->count, 1);
    bvh tree;
    box_search s;
    ray r;
    int i;
    for (i = 0; i < c->count; i++)
        boxes[i] = awkward_box(c->kind, i);
    ck_assert_int_eq(bvh_build(&tree, boxes, c->count, builders[_i / AWKWARD_CASES]), 0);
    check_invariants(&tree, boxes, c->count, c->name);
    /* A ray along the x axis meets every one of these boxes (their
     * boundaries included): all must be reached. */
    r.origin = vec3_make(-1e300, 0, 0);
    r.direction = vec3_make(1, 0, 0);
    memset(&s, 0, sizeof s);
    s.boxes = boxes;
    s.r = &r;
    s.visited = visited;
    bvh_traverse(&tree, &r, 0.0, INFINITY, test_box_item, &s);
    for (i = 0; i < c->count; i++)
        ck_assert_msg(visited[i], "'%s': box %d on the axis was never reached", c->name, i);
    bvh_free(&tree);
    free(visited);
    free(boxes);
}
END_TEST

START_TEST(test_empty_tree)
{
    bvh tree;
    box_search s;
    ray r;
    memset(&s, 0, sizeof s);
    r.origin = vec3_make(0, 0, 0);
    r.direction = vec3_make(1, 0, 0);
    ck_assert_int_eq(bvh_build(&tree, NULL, 0, &test_options), 0);
    ck_assert_int_eq(tree.node_count, 0);
    ck_assert_int_eq(bvh_traverse(&tree, &r, 0.0, INFINITY, test_box_item, &s), 0);
    ck_assert_int_eq(s.visits, 0);
    bvh_free(&tree);
}
END_TEST

/* ---- building in place ----------------------------------------------------- */

/* The in-place build makes the same tree as the copying one, and leaves the
 * boxes in leaf order. */
static void check_in_place(const bbox *boxes, int count, const char *name, const bvh_build_options *options)
{
    bbox *sorted = malloc((size_t)count * sizeof *sorted);
    bvh copied, in_place;
    int i;
    memcpy(sorted, boxes, (size_t)count * sizeof *sorted);
    ck_assert_int_eq(bvh_build(&copied, boxes, count, options), 0);
    ck_assert_int_eq(bvh_build_in_place(&in_place, sorted, count, options), 0);
    ck_assert_msg(copied.node_count == in_place.node_count && copied.depth == in_place.depth,
                  "'%s': %d nodes, depth %d against %d, %d", name, copied.node_count, copied.depth,
                  in_place.node_count, in_place.depth);
    ck_assert_msg(memcmp(copied.nodes, in_place.nodes, (size_t)copied.node_count * sizeof *copied.nodes) == 0,
                  "'%s': the nodes differ", name);
    ck_assert_msg(memcmp(copied.order, in_place.order, (size_t)count * sizeof *copied.order) == 0,
                  "'%s': the leaf order differs", name);
    for (i = 0; i < count; i++)
        ck_assert_msg(memcmp(&sorted[i], &boxes[in_place.order[i]], sizeof(bbox)) == 0,
                      "'%s': box %d is not the box of item %d", name, i, in_place.order[i]);
    bvh_free(&copied);
    bvh_free(&in_place);
    free(sorted);
}

START_TEST(test_in_place_build_is_the_same_tree)
{
    draw d = {31, 0};
    bbox *boxes = random_boxes(3000, &d);
    bbox *awkward = malloc(1000 * sizeof *awkward);
    int k, i, b;
    for (b = 0; b < BUILDER_COUNT; b++) {
        check_in_place(boxes, 3000, "random boxes", builders[b]);
        check_in_place(boxes, 7, "seven random boxes", builders[b]);
        for (k = 0; k < AWKWARD_CASES; k++) {
            int count = awkward_cases[k].count < 1000 ? awkward_cases[k].count : 1000;
            for (i = 0; i < count; i++)
                awkward[i] = awkward_box(awkward_cases[k].kind, i);
            check_in_place(awkward, count, awkward_cases[k].name, builders[b]);
        }
    }
    free(awkward);
    free(boxes);
}
END_TEST

/* ---- the traversal layout --------------------------------------------------- */

/* Walks the binary tree and the pair nodes together: the same leaves in the
 * same order, each child's box copied (double) or rounded outward to the
 * nearest float (float). Returns the number of leaves below. */
static int check_pairs_below(const bvh *tree, int node, const bvh_pair_node *pairs, const bvh_float_pair_node *floats,
                             bvh_child child, int *next_pair)
{
    const bvh_node *n = &tree->nodes[node];
    int c, side, axis, children[2];
    if (n->count > 0) {
        ck_assert_msg(child.count == (uint32_t)n->count && child.first == (uint32_t)n->first,
                      "leaf %d: (%u, %u), expected (%d, %d)", node, child.first, child.count, n->first, n->count);
        return 1;
    }
    ck_assert_msg(child.count == 0 && child.first == (uint32_t)*next_pair, "inner node %d: pair %u, expected %d", node,
                  child.first, *next_pair);
    (*next_pair)++;
    children[0] = node + 1;
    children[1] = n->first;
    for (c = 0; c < 2; c++)
        for (side = 0; side < 2; side++)
            for (axis = 0; axis < 3; axis++) {
                double exact = tree->nodes[children[c]].bounds[side][axis];
                float rounded = floats[child.first].bounds[side][axis][c];
                ck_assert(pairs[child.first].bounds[side][axis][c] == exact);
                ck_assert_msg(side == 0 ? rounded <= exact && nextafterf(rounded, INFINITY) > exact
                                        : rounded >= exact && nextafterf(rounded, -INFINITY) < exact,
                              "node %d child %d: %.9g does not round %.17g outward", node, c, rounded, exact);
            }
    ck_assert(memcmp(&pairs[child.first].child, &floats[child.first].child, sizeof pairs->child) == 0);
    return check_pairs_below(tree, children[0], pairs, floats, pairs[child.first].child[0], next_pair) +
           check_pairs_below(tree, children[1], pairs, floats, pairs[child.first].child[1], next_pair);
}

START_TEST(test_pair_nodes_follow_the_tree)
{
    int count = _i % 3 == 0 ? 1 : _i % 3 == 1 ? 5 : 3000;
    draw d = {57, 0};
    bbox *boxes = random_boxes(count, &d);
    bvh tree;
    bvh_pair_node *pairs;
    bvh_float_pair_node *floats;
    bvh_root root, float_root;
    int next_pair = 0, leaves = 0, i;
    ck_assert_int_eq(bvh_build(&tree, boxes, count, builders[_i / 3]), 0);
    ck_assert_int_eq(bvh_make_pairs(&tree, &pairs, &root), 0);
    ck_assert_int_eq(bvh_make_float_pairs(&tree, &floats, &float_root), 0);
    ck_assert(memcmp(root.bounds, tree.nodes[0].bounds, sizeof root.bounds) == 0);
    ck_assert(memcmp(&root.child, &float_root.child, sizeof root.child) == 0);
    for (i = 0; i < 3; i++)
        ck_assert(float_root.bounds[0][i] <= root.bounds[0][i] && float_root.bounds[1][i] >= root.bounds[1][i]);
    leaves = check_pairs_below(&tree, 0, pairs, floats, root.child, &next_pair);
    ck_assert_int_eq(next_pair, (tree.node_count - 1) / 2);
    ck_assert_int_eq(leaves, (tree.node_count + 1) / 2);
    ck_assert(count > 1 || (pairs == NULL && floats == NULL));
    free(pairs);
    free(floats);
    bvh_free(&tree);
    free(boxes);
}
END_TEST

/* ---- the linear build ---------------------------------------------------- */

static int same_tree(const bvh *a, const bvh *b)
{
    return a->node_count == b->node_count && a->item_count == b->item_count && a->depth == b->depth &&
           memcmp(a->nodes, b->nodes, (size_t)a->node_count * sizeof *a->nodes) == 0 &&
           memcmp(a->order, b->order, (size_t)a->item_count * sizeof *a->order) == 0;
}

/* ---- the SAH build against a reference ---------------------------------- */

/* The SAH builder as first written, straightforwardly: a box union for
 * every item, bin and axis, each centroid computed where it is needed. The
 * builder's faster form (high corners negated, batches, kept centroids)
 * must make the same nodes in the same order: a different tree would
 * change which triangle wins an exact tie at a shared edge. */
/* Wald 2007 finds 16 bins nearly as good as a full sweep. */
#define REF_BINS 16

/* The items' boxes are sorted with their indices (boxes[i] is the box of
 * item order[i]), so that each pass over a node's items reads memory in
 * order instead of jumping through the index. */
typedef struct ref_build_state {
    bbox *boxes;
    int *order;
    bvh_node *nodes; /* grown on demand: leaves of several items need far fewer than 2n - 1 */
    int node_count, node_capacity, item_count;
    int depth;
    int out_of_memory;
    const bvh_build_options *options;
} ref_build_state;

/* The range of centroids along each axis, and the bounds of the boxes. */
typedef struct ref_range_bounds {
    bbox box, centroids;
} ref_range_bounds;

typedef struct ref_split {
    int axis;     /* -1: no ref_split found */
    int bin;      /* items in bins below go left */
    double cost;  /* SAH cost of splitting */
    int use_area; /* measure with surface area (else with extent sums) */
    bbox left_box, right_box; /* the children's bounds: unions of their bins */
} ref_split;

/* Union and point inclusion by plain comparisons: the builder's boxes are
 * finite, and fmin/fmax (whose NaN rules keep them out of line) took a
 * fifth of the build time. */
static double ref_smaller(double a, double b) { return b < a ? b : a; }
static double ref_larger(double a, double b) { return b > a ? b : a; }

static bbox ref_finite_union(bbox a, bbox b)
{
    return bbox_make(vec3_make(ref_smaller(a.lo.x, b.lo.x), ref_smaller(a.lo.y, b.lo.y), ref_smaller(a.lo.z, b.lo.z)),
                     vec3_make(ref_larger(a.hi.x, b.hi.x), ref_larger(a.hi.y, b.hi.y), ref_larger(a.hi.z, b.hi.z)));
}

static bbox ref_finite_add_point(bbox a, vec3 p) { return ref_finite_union(a, bbox_make(p, p)); }

static vec3 ref_centroid_at(const ref_build_state *st, int position) { return bbox_centre(st->boxes[position]); }

static void ref_swap_items(ref_build_state *st, int i, int j)
{
    int index = st->order[i];
    bbox box = st->boxes[i];
    st->order[i] = st->order[j];
    st->order[j] = index;
    st->boxes[i] = st->boxes[j];
    st->boxes[j] = box;
}

static ref_range_bounds ref_bounds_of_range(const ref_build_state *st, int begin, int end)
{
    ref_range_bounds rb;
    int i;
    rb.box = bbox_empty();
    rb.centroids = bbox_empty();
    for (i = begin; i < end; i++) {
        rb.box = ref_finite_union(rb.box, st->boxes[i]);
        rb.centroids = ref_finite_add_point(rb.centroids, ref_centroid_at(st, i));
    }
    return rb;
}

/* The SAH needs a measure of how likely a ray meets a box. Surface area,
 * except for a node whose box has none (items on a line or a point): then
 * the sum of extents, which still prefers tight children. */
static double ref_box_measure(bbox b, int use_area)
{
    vec3 d;
    if (bbox_is_empty(b))
        return 0.0;
    if (use_area)
        return bbox_surface_area(b);
    d = vec3_sub(b.hi, b.lo);
    return d.x + d.y + d.z;
}

/* The bin of a centroid along an axis; the same formula bins and
 * partitions, so both agree on every item. */
static int ref_centroid_bin(double c, double lo, double scale)
{
    /* Clamped before the conversion: an infinite scale (centroids closer
     * than 1e-307) would make it undefined, and platforms differ there. */
    double f = (c - lo) * scale;
    if (!(f > 0.0))
        return 0;
    return f >= REF_BINS ? REF_BINS - 1 : (int)f;
}

static double ref_bin_scale(const bbox *centroids, int axis)
{
    double extent = vec3_get(centroids->hi, axis) - vec3_get(centroids->lo, axis);
    return (double)REF_BINS / extent;
}

/* The items of a node sorted into bins along each axis with an extent. */
typedef struct ref_binning {
    int active[3];
    double lo[3], scale[3], cost;
    bbox box[3][REF_BINS];
    int count[3][REF_BINS];
} ref_binning;

/* One pass over the items fills the bins of all three axes. */
static void ref_fill_bins(const ref_build_state *st, int begin, int end, const ref_range_bounds *rb, ref_binning *b)
{
    int axis, i;
    for (axis = 0; axis < 3; axis++) {
        b->active[axis] = vec3_get(rb->centroids.hi, axis) > vec3_get(rb->centroids.lo, axis);
        b->lo[axis] = vec3_get(rb->centroids.lo, axis);
        b->scale[axis] = b->active[axis] ? ref_bin_scale(&rb->centroids, axis) : 0.0;
        for (i = 0; i < REF_BINS; i++) {
            b->box[axis][i] = bbox_empty();
            b->count[axis][i] = 0;
        }
    }
    for (i = begin; i < end; i++) {
        bbox box = st->boxes[i];
        vec3 c = bbox_centre(box);
        for (axis = 0; axis < 3; axis++) {
            int bin;
            if (!b->active[axis])
                continue;
            bin = ref_centroid_bin(vec3_get(c, axis), b->lo[axis], b->scale[axis]);
            b->box[axis][bin] = ref_finite_union(b->box[axis][bin], box);
            b->count[axis][bin]++;
        }
    }
}

/* The best of the REF_BINS - 1 planes along one axis (Wald 2007, 4.2):
 * a sweep from the right, then one from the left. An empty bin adds
 * nothing to a union, and a plane just after an empty bin splits the items
 * as the one before it did (the same cost, which never wins the strict
 * comparison), so the sweeps visit only the bins that hold items: in the
 * many small nodes near the leaves most bins are empty. */
static void ref_best_split_on_axis(const ref_build_state *st, const ref_binning *b, int axis, double node_measure, ref_split *best)
{
    bbox right_box[REF_BINS], left = bbox_empty();
    int right_count[REF_BINS], filled[REF_BINS], n = 0, i, left_count = 0;
    for (i = 0; i < REF_BINS; i++)
        if (b->count[axis][i] > 0)
            filled[n++] = i;
    if (n < 2)
        return;
    /* right_box[m], right_count[m]: the bins filled[m ..] */
    right_box[n - 1] = b->box[axis][filled[n - 1]];
    right_count[n - 1] = b->count[axis][filled[n - 1]];
    for (i = n - 2; i >= 1; i--) {
        right_box[i] = ref_finite_union(right_box[i + 1], b->box[axis][filled[i]]);
        right_count[i] = right_count[i + 1] + b->count[axis][filled[i]];
    }
    for (i = 0; i + 1 < n; i++) {
        double cost;
        left = ref_finite_union(left, b->box[axis][filled[i]]);
        left_count += b->count[axis][filled[i]];
        cost = st->options->traversal_cost +
               st->options->intersection_cost *
                   (ref_box_measure(left, best->use_area) * left_count +
                    ref_box_measure(right_box[i + 1], best->use_area) * right_count[i + 1]) /
                   node_measure;
        if (best->axis < 0 || cost < best->cost) {
            best->axis = axis;
            best->bin = filled[i] + 1; /* the plane just after the bin */
            best->cost = cost;
            best->left_box = left;
            best->right_box = right_box[i + 1];
        }
    }
}

static ref_split ref_best_sah_split(const ref_build_state *st, int begin, int end, const ref_range_bounds *rb)
{
    ref_binning bins;
    ref_split best;
    double node_measure;
    int axis;
    best.axis = -1;
    best.bin = 0;
    best.cost = 0.0;
    best.use_area = bbox_surface_area(rb->box) > 0.0;
    node_measure = ref_box_measure(rb->box, best.use_area);
    if (node_measure == 0.0)
        return best; /* every item is one point: nothing to separate */
    ref_fill_bins(st, begin, end, rb, &bins);
    for (axis = 0; axis < 3; axis++)
        if (bins.active[axis])
            ref_best_split_on_axis(st, &bins, axis, node_measure, &best);
    return best;
}

/* Moves the items of bins below s->bin to the front; returns the middle.
 * The children's boxes are the unions of their bins (every item's box went
 * into the bin of its centroid, which is the bin it is sorted by here), and
 * their centroid ranges are gathered as the items are sorted, so that no
 * child needs another pass over its items to find its bounds. */
static int ref_partition_by_bin(ref_build_state *st, int begin, int end, const ref_range_bounds *rb, const ref_split *s,
                            ref_range_bounds *left, ref_range_bounds *right)
{
    double lo = vec3_get(rb->centroids.lo, s->axis), scale = ref_bin_scale(&rb->centroids, s->axis);
    int i = begin, j = end - 1;
    left->box = s->left_box;
    right->box = s->right_box;
    left->centroids = right->centroids = bbox_empty();
    while (i <= j) {
        vec3 c = ref_centroid_at(st, i);
        if (ref_centroid_bin(vec3_get(c, s->axis), lo, scale) < s->bin) {
            left->centroids = ref_finite_add_point(left->centroids, c);
            i++;
        } else {
            right->centroids = ref_finite_add_point(right->centroids, c);
            ref_swap_items(st, i, j);
            j--;
        }
    }
    return i;
}

static double ref_centroid_on(const ref_build_state *st, int position, int axis)
{
    return vec3_get(ref_centroid_at(st, position), axis);
}

/* Quickselect (Hoare 1961): puts the item whose centroid has rank `middle`
 * along the axis at `middle`, ref_smaller ones before, ref_larger ones after. The
 * pivot is the median of three, so sorted input stays fast. */
static void ref_select_median(ref_build_state *st, int begin, int end, int middle, int axis)
{
    int lo = begin, hi = end - 1;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2, i = lo, j = hi;
        double a = ref_centroid_on(st, lo, axis), b = ref_centroid_on(st, mid, axis), c = ref_centroid_on(st, hi, axis);
        double pivot = a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
        while (i <= j) {
            while (ref_centroid_on(st, i, axis) < pivot)
                i++;
            while (ref_centroid_on(st, j, axis) > pivot)
                j--;
            if (i <= j)
                ref_swap_items(st, i++, j--);
        }
        if (middle <= j)
            hi = j;
        else if (middle >= i)
            lo = i;
        else
            return;
    }
}

static int ref_largest_axis(bbox b)
{
    vec3 d = vec3_sub(b.hi, b.lo);
    return d.x >= d.y ? (d.x >= d.z ? 0 : 2) : (d.y >= d.z ? 1 : 2);
}

static void ref_make_leaf(ref_build_state *st, int node, int begin, int end, bbox box)
{
    bvh_node_set_box(&st->nodes[node], box);
    st->nodes[node].first = begin;
    st->nodes[node].count = end - begin;
}

/* Where to ref_split [begin, end), or end when it should be a leaf; fills the
 * children's bounds when it splits. */
static int ref_choose_split(ref_build_state *st, int begin, int end, int depth, const ref_range_bounds *rb, ref_range_bounds *left,
                        ref_range_bounds *right)
{
    int count = end - begin, max_leaf = st->options->max_leaf_items, middle;
    ref_split s;
    if (count <= 1)
        return end;
    if (depth < BVH_MEDIAN_DEPTH) {
        double leaf_cost = st->options->intersection_cost * count;
        s = ref_best_sah_split(st, begin, end, rb);
        if (s.axis >= 0 && (s.cost < leaf_cost || count > max_leaf))
            return ref_partition_by_bin(st, begin, end, rb, &s, left, right);
        if (count <= max_leaf)
            return end;
    }
    if (count <= max_leaf && depth >= BVH_MEDIAN_DEPTH)
        return end;
    /* Too many items and no useful plane (they coincide), or too deep:
     * halve at the median, which bounds the depth. */
    middle = begin + count / 2;
    ref_select_median(st, begin, end, middle, ref_largest_axis(rb->centroids));
    *left = ref_bounds_of_range(st, begin, middle);
    *right = ref_bounds_of_range(st, middle, end);
    return middle;
}

/* A new node's index, or -1 when the array cannot grow. It grows by half
 * its size, never beyond 2n - 1 (the most a tree of n items can have). */
static int ref_new_node(ref_build_state *st)
{
    if (st->node_count == st->node_capacity) {
        int limit = 2 * st->item_count - 1, capacity = st->node_capacity + st->node_capacity / 2 + 16;
        bvh_node *grown;
        if (capacity > limit)
            capacity = limit;
        grown = capacity > st->node_count ? realloc(st->nodes, (size_t)capacity * sizeof *st->nodes) : NULL;
        if (!grown) {
            st->out_of_memory = 1;
            return -1;
        }
        st->nodes = grown;
        st->node_capacity = capacity;
    }
    return st->node_count++;
}

static void ref_build_node(ref_build_state *st, int node, int begin, int end, int depth, const ref_range_bounds *rb)
{
    ref_range_bounds left_rb, right_rb;
    int middle = ref_choose_split(st, begin, end, depth, rb, &left_rb, &right_rb);
    int left, right;
    if (depth > st->depth)
        st->depth = depth;
    if (middle == end || middle == begin) {
        ref_make_leaf(st, node, begin, end, rb->box);
        return;
    }
    /* Nodes are reached by index only: the array may move as it grows. */
    bvh_node_set_box(&st->nodes[node], rb->box);
    st->nodes[node].count = 0;
    left = ref_new_node(st); /* always node + 1: depth-first layout */
    if (left < 0)
        return;
    ref_build_node(st, left, begin, middle, depth + 1, &left_rb);
    right = ref_new_node(st);
    if (right < 0)
        return;
    st->nodes[node].first = right;
    ref_build_node(st, right, middle, end, depth + 1, &right_rb);
}

static int ref_build(bbox *item_boxes, int item_count, const bvh_build_options *options, bvh *out)
{
    ref_build_state st;
    ref_range_bounds root;
    int i;
    memset(out, 0, sizeof *out);
    memset(&st, 0, sizeof st);
    out->order = malloc((size_t)item_count * sizeof *out->order);
    for (i = 0; i < item_count; i++)
        out->order[i] = i;
    st.boxes = item_boxes;
    st.order = out->order;
    st.options = options;
    st.item_count = item_count;
    st.node_capacity = item_count;
    st.nodes = malloc((size_t)item_count * sizeof *st.nodes);
    ck_assert_int_eq(ref_new_node(&st), 0);
    root = ref_bounds_of_range(&st, 0, item_count);
    ref_build_node(&st, 0, 0, item_count, 0, &root);
    out->nodes = st.nodes;
    out->node_count = st.node_count;
    out->item_count = item_count;
    out->depth = st.depth;
    return st.out_of_memory ? -1 : 0;
}

static const bvh_build_options mesh_like_options = {8, 2.0, 1.0, 0};

/* Both builds of the boxes: the same nodes, order and depth, and the boxes
 * left in the same (leaf) order, bit for bit. */
static void check_same_as_reference(const bbox *boxes, int count, const char *name)
{
    const bvh_build_options *const options[] = {&test_options, &mesh_like_options};
    int k;
    for (k = 0; k < 2; k++) {
        bbox *mine = malloc((size_t)count * sizeof *mine), *theirs = malloc((size_t)count * sizeof *theirs);
        bvh a, b;
        memcpy(mine, boxes, (size_t)count * sizeof *mine);
        memcpy(theirs, boxes, (size_t)count * sizeof *theirs);
        ck_assert_int_eq(bvh_build_in_place(&a, mine, count, options[k]), 0);
        ck_assert_int_eq(ref_build(theirs, count, options[k], &b), 0);
        ck_assert_msg(same_tree(&a, &b), "%s (%d boxes, leaves of %d): %d nodes, the reference %d", name, count,
                      options[k]->max_leaf_items, a.node_count, b.node_count);
        ck_assert_msg(memcmp(mine, theirs, (size_t)count * sizeof *mine) == 0, "%s: boxes left in another order",
                      name);
        bvh_free(&a);
        bvh_free(&b);
        free(mine);
        free(theirs);
    }
}

/* Random boxes (flat ones among them) from 1 to 30 000, around the
 * builder's batch of 64. */
static const int reference_counts[] = {1, 2, 3, 9, 63, 64, 65, 129, 1000, 30000};
#define REFERENCE_COUNTS ((int)(sizeof reference_counts / sizeof reference_counts[0]))

START_TEST(test_sah_build_matches_reference)
{
    draw d = {97 + (uint64_t)_i, 0};
    int count = reference_counts[_i];
    bbox *boxes = random_boxes(count, &d);
    check_same_as_reference(boxes, count, "random boxes");
    free(boxes);
}
END_TEST

/* Centroids all at y = 0 (a grid of spheres in a plane: an axis without
 * extent in every node), and boxes on a coarse grid whose zeros are +0 or
 * -0 at random, so that bounds tie exactly and the sign of a tied zero
 * shows which side a union kept. */
START_TEST(test_sah_build_matches_reference_at_ties)
{
    draw d = {4242, 0};
    int count = 5000, i, k;
    bbox *boxes = random_boxes(count, &d);
    for (i = 0; i < count; i++) {
        double r = 0.5 * (boxes[i].hi.x - boxes[i].lo.x);
        boxes[i].lo.y = -r;
        boxes[i].hi.y = r;
    }
    check_same_as_reference(boxes, count, "centroids in a plane");
    for (i = 0; i < count; i++) {
        double c[6];
        for (k = 0; k < 3; k++) {
            double lo = floor(next_unit(&d) * 5.0) - 2.0, hi = lo + floor(next_unit(&d) * 3.0);
            c[k] = lo == 0.0 && next_unit(&d) < 0.5 ? -0.0 : lo;
            c[k + 3] = hi == 0.0 && next_unit(&d) < 0.5 ? -0.0 : hi;
        }
        boxes[i] = bbox_make(vec3_make(c[0], c[1], c[2]), vec3_make(c[3], c[4], c[5]));
    }
    check_same_as_reference(boxes, count, "signed zeros on a grid");
    for (k = 0; k < AWKWARD_CASES; k++) {
        int n = awkward_cases[k].count;
        for (i = 0; i < n; i++)
            boxes[i] = awkward_box(awkward_cases[k].kind, i);
        check_same_as_reference(boxes, n, awkward_cases[k].name);
    }
    free(boxes);
}
END_TEST

/* Below linear_item_count the SAH tree, byte for byte; from it the linear
 * one, valid, exact for rays and the same on every build. */
START_TEST(test_linear_build_from_the_threshold)
{
    const int count = 10000;
    const bvh_build_options from_count = {4, 1.0, 1.0, 10000};
    draw d = {77, 0};
    bbox *boxes = random_boxes(count, &d);
    bvh below, sah_below, linear, again, everywhere, sah;
    ck_assert_int_eq(bvh_build(&below, boxes, count - 1, &from_count), 0);
    ck_assert_int_eq(bvh_build(&sah_below, boxes, count - 1, &test_options), 0);
    ck_assert_msg(same_tree(&below, &sah_below), "one item below the threshold: not the SAH tree");
    ck_assert_int_eq(bvh_build(&linear, boxes, count, &from_count), 0);
    ck_assert_int_eq(bvh_build(&again, boxes, count, &from_count), 0);
    ck_assert_int_eq(bvh_build(&everywhere, boxes, count, &linear_options), 0);
    ck_assert_int_eq(bvh_build(&sah, boxes, count, &test_options), 0);
    ck_assert_msg(same_tree(&linear, &again), "two linear builds differ");
    ck_assert_msg(same_tree(&linear, &everywhere), "the linear tree depends on the threshold");
    ck_assert_msg(!same_tree(&linear, &sah), "at the threshold: still the SAH tree");
    check_invariants(&linear, boxes, count, "10000 random boxes, linear");
    ck_assert_msg(linear.depth <= 64, "linear depth %d", linear.depth);
    check_nearest_hits(&linear, boxes, count, &d, (int)test_trials(1000, 100));
    bvh_free(&below);
    bvh_free(&sah_below);
    bvh_free(&linear);
    bvh_free(&again);
    bvh_free(&everywhere);
    bvh_free(&sah);
    free(boxes);
}
END_TEST

static void check_node(const bvh *tree, int node, double lo_x, double hi_x, int first, int count)
{
    const bvh_node *n = &tree->nodes[node];
    ck_assert_msg(n->bounds[0][0] == lo_x && n->bounds[1][0] == hi_x && n->bounds[0][1] == 0.0 &&
                      n->bounds[1][1] == 1.0 && n->bounds[0][2] == 0.0 && n->bounds[1][2] == 1.0,
                  "node %d: x from %g to %g, expected %g to %g", node, n->bounds[0][0], n->bounds[1][0], lo_x, hi_x);
    ck_assert_msg(n->first == first && n->count == count, "node %d: first %d, count %d; expected %d, %d", node,
                  n->first, n->count, first, count);
}

/* Four unit cubes in a row along x: the top bit of the x cells splits them
 * two and two, then each pair is split; with leaves of up to four items
 * the SAH costs (traversal 1: the pairs are leaves, cost 20 against 22 of
 * two nodes, and the root splits, 58 against 72; traversal 10: all one
 * leaf, 72 against 220) decide what is collapsed. */
START_TEST(test_linear_build_of_four_boxes)
{
    const bvh_build_options singles = {1, 1.0, 1.0, 1}, pairs = {4, 1.0, 1.0, 1}, one_leaf = {4, 10.0, 1.0, 1};
    bbox boxes[4];
    bvh tree;
    int i;
    for (i = 0; i < 4; i++)
        boxes[i] = bbox_make(vec3_make(i, 0, 0), vec3_make(i + 1, 1, 1));
    ck_assert_int_eq(bvh_build(&tree, boxes, 4, &singles), 0);
    ck_assert_int_eq(tree.node_count, 7);
    ck_assert_int_eq(tree.depth, 2);
    check_node(&tree, 0, 0, 4, 4, 0);
    check_node(&tree, 1, 0, 2, 3, 0);
    check_node(&tree, 2, 0, 1, 0, 1);
    check_node(&tree, 3, 1, 2, 1, 1);
    check_node(&tree, 4, 2, 4, 6, 0);
    check_node(&tree, 5, 2, 3, 2, 1);
    check_node(&tree, 6, 3, 4, 3, 1);
    for (i = 0; i < 4; i++)
        ck_assert_int_eq(tree.order[i], i);
    bvh_free(&tree);
    ck_assert_int_eq(bvh_build(&tree, boxes, 4, &pairs), 0);
    ck_assert_int_eq(tree.node_count, 3);
    check_node(&tree, 0, 0, 4, 2, 0);
    check_node(&tree, 1, 0, 2, 0, 2);
    check_node(&tree, 2, 2, 4, 2, 2);
    bvh_free(&tree);
    ck_assert_int_eq(bvh_build(&tree, boxes, 4, &one_leaf), 0);
    ck_assert_int_eq(tree.node_count, 1);
    check_node(&tree, 0, 0, 4, 0, 4);
    bvh_free(&tree);
}
END_TEST

/* ---- the slab test ------------------------------------------------------- */

typedef struct slab_case {
    const char *name;
    vec3 origin, direction;
    double tmin, tmax;
    int expect;
} slab_case;

/* Against the unit box [0,1]^3. */
static const slab_case slab_cases[] = {
    {"straight through", {-1, 0.5, 0.5}, {1, 0, 0}, 0, INFINITY, 1},
    {"from inside", {0.5, 0.5, 0.5}, {0, 0, -1}, 0, INFINITY, 1},
    {"behind", {2, 0.5, 0.5}, {1, 0, 0}, 0, INFINITY, 0},
    {"parallel, outside the slab", {-1, 1.5, 0.5}, {1, 0, 0}, 0, INFINITY, 0},
    {"parallel, -0 component, outside", {-1, 0.5, -0.5}, {1, 0, -0.0}, 0, INFINITY, 0},
    {"parallel, on the lower face plane (0 * inf)", {-1, 0, 0.5}, {1, 0, 0}, 0, INFINITY, 1},
    {"parallel, on the upper face plane, -0", {-1, 1, 0.5}, {1, -0.0, 0}, 0, INFINITY, 1},
    {"along an edge", {-1, 1, 1}, {1, 0, 0}, 0, INFINITY, 1},
    {"through a corner", {-1, -1, -1}, {1, 1, 1}, 0, INFINITY, 1},
    {"touching an edge from outside", {-1, 0.5, 0}, {1, 0, 1}, 0, INFINITY, 1},
    {"missing an edge by 1e-9", {-1, 0.5, 1e-9}, {1, 0, 1}, 0, INFINITY, 0},
    {"box beyond tmax", {-2, 0.5, 0.5}, {1, 0, 0}, 0, 1.5, 0},
    {"box before tmin", {-2, 0.5, 0.5}, {1, 0, 0}, 3.5, 10, 0},
    {"box reached exactly at tmax", {-2, 0.5, 0.5}, {1, 0, 0}, 0, 2.0, 1},
    {"zero direction inside", {0.5, 0.5, 0.5}, {0, 0, 0}, 0, INFINITY, 1},
    {"zero direction outside", {1.5, 0.5, 0.5}, {0, 0, 0}, 0, INFINITY, 0},
};

START_TEST(test_slab_cases)
{
    const slab_case *c = &slab_cases[_i];
    bbox unit = bbox_make(vec3_make(0, 0, 0), vec3_make(1, 1, 1));
    bvh_ray br;
    ray r;
    double entry = NAN;
    int got;
    r.origin = c->origin;
    r.direction = c->direction;
    bvh_ray_init(&br, &r);
    got = bvh_ray_hits_bbox(&br, unit, c->tmin, c->tmax, &entry);
    ck_assert_msg(got == c->expect, "'%s': %d, expected %d", c->name, got, c->expect);
    if (got)
        ck_assert_msg(!isnan(entry) && entry >= c->tmin, "'%s': entry %g", c->name, entry);
}
END_TEST

/* A flat box (zero thickness, as a triangle in a coordinate plane has) is
 * met by a ray across it, at the plane, with the interval closed. */
START_TEST(test_flat_box)
{
    bbox flat = bbox_make(vec3_make(0, 0, 2), vec3_make(1, 1, 2));
    bvh_ray br;
    ray r;
    double entry;
    r.origin = vec3_make(0.3, 0.3, 7);
    r.direction = vec3_make(0, 0, -1);
    bvh_ray_init(&br, &r);
    ck_assert(bvh_ray_hits_bbox(&br, flat, 0.0, INFINITY, &entry));
    ck_assert_msg(fabs(entry - 5.0) < 1e-14, "entry %.17g", entry);
    ck_assert(bvh_ray_hits_bbox(&br, flat, 0.0, 5.0, &entry));
    ck_assert(!bvh_ray_hits_bbox(&br, flat, 0.0, 4.999, &entry));
}
END_TEST

Suite *suite_bvh(void)
{
    Suite *s = suite_create("bvh");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, test_nearest_matches_brute_force, 0, BRUTE_CASES * BUILDER_COUNT);
    tcase_add_test(tc, test_every_reachable_item_is_visited);
    tcase_add_loop_test(tc, test_awkward_inputs_stay_shallow_and_correct, 0, AWKWARD_CASES * BUILDER_COUNT);
    tcase_add_test(tc, test_empty_tree);
    tcase_add_test(tc, test_in_place_build_is_the_same_tree);
    tcase_add_loop_test(tc, test_pair_nodes_follow_the_tree, 0, 3 * BUILDER_COUNT);
    tcase_add_test(tc, test_linear_build_from_the_threshold);
    tcase_add_loop_test(tc, test_sah_build_matches_reference, 0, REFERENCE_COUNTS);
    tcase_add_test(tc, test_sah_build_matches_reference_at_ties);
    tcase_add_test(tc, test_linear_build_of_four_boxes);
    tcase_add_loop_test(tc, test_slab_cases, 0, (int)(sizeof slab_cases / sizeof slab_cases[0]));
    tcase_add_test(tc, test_flat_box);
    suite_add_tcase(s, tc);
    return s;
}

/* The bounding volume hierarchy of bvh.h: binned SAH construction (Wald
 * 2007), the linear build for many items (Lauterbach 2009, Karras 2012)
 * and near-child-first traversal with a robust slab test (Ize 2013). */
#include "geom/bvh.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "util/grow.h"

/* Wald 2007 finds 16 bins nearly as good as a full sweep. */
#define BVH_BINS 16

/* The items' boxes are sorted with their indices (boxes[i] is the box of
 * item order[i]), so that each pass over a node's items reads memory in
 * order instead of jumping through the index. During the SAH build each
 * box's high corner is stored negated (high_negated), which makes binning
 * a box six minimums (fill_bins). */
typedef struct build_state {
    bbox *boxes;
    vec3 *centroids; /* the SAH build's: centroids[i] the centre of boxes[i] */
    int high_negated;
    int *order;
    bvh_node *nodes; /* grown on demand: leaves of several items need far fewer than 2n - 1 */
    int node_count, node_capacity, item_count;
    int depth;
    int out_of_memory;
    const bvh_build_options *options;
} build_state;

/* The range of centroids along each axis, and the bounds of the boxes. */
typedef struct range_bounds {
    bbox box, centroids;
} range_bounds;

typedef struct split {
    int axis;     /* -1: no split found */
    int bin;      /* items in bins below go left */
    double cost;  /* SAH cost of splitting */
    int use_area; /* measure with surface area (else with extent sums) */
    bbox left_box, right_box; /* the children's bounds: unions of their bins */
} split;

/* Union and point inclusion by plain comparisons: the builder's boxes are
 * finite, and fmin/fmax (whose NaN rules keep them out of line) took a
 * fifth of the build time. */
static double smaller(double a, double b) { return b < a ? b : a; }
static double larger(double a, double b) { return b > a ? b : a; }

static bbox finite_union(bbox a, bbox b)
{
    return bbox_make(vec3_make(smaller(a.lo.x, b.lo.x), smaller(a.lo.y, b.lo.y), smaller(a.lo.z, b.lo.z)),
                     vec3_make(larger(a.hi.x, b.hi.x), larger(a.hi.y, b.hi.y), larger(a.hi.z, b.hi.z)));
}

static bbox finite_add_point(bbox a, vec3 p) { return finite_union(a, bbox_make(p, p)); }

static vec3 centroid_at(const build_state *st, int position) { return bbox_centre(st->boxes[position]); }

/* An item's box while its high corner is negated. */
static bbox negated_box_at(const build_state *st, int position)
{
    bbox b = st->boxes[position];
    return bbox_make(b.lo, vec3_neg(b.hi));
}

/* The SAH build reads each centroid at every level: computed once, kept
 * beside the box (bbox_centre's value: lo - (-hi) is lo + hi exactly). */
static vec3 kept_centroid_at(const build_state *st, int position) { return st->centroids[position]; }

/* Negates every item's high corner (again: back). */
static void negate_high_corners(build_state *st)
{
    int i;
    for (i = 0; i < st->item_count; i++)
        st->boxes[i].hi = vec3_neg(st->boxes[i].hi);
    st->high_negated = !st->high_negated;
}

/* (the SAH build's: it moves the kept centroids too) */
static void swap_items(build_state *st, int i, int j)
{
    int index = st->order[i];
    bbox box = st->boxes[i];
    vec3 centroid = st->centroids[i];
    st->order[i] = st->order[j];
    st->order[j] = index;
    st->boxes[i] = st->boxes[j];
    st->boxes[j] = box;
    st->centroids[i] = st->centroids[j];
    st->centroids[j] = centroid;
}

static range_bounds bounds_of_range(const build_state *st, int begin, int end)
{
    range_bounds rb;
    int i;
    rb.box = bbox_empty();
    rb.centroids = bbox_empty();
    for (i = begin; i < end; i++) {
        bbox box = st->high_negated ? negated_box_at(st, i) : st->boxes[i];
        rb.box = finite_union(rb.box, box);
        rb.centroids = finite_add_point(rb.centroids, bbox_centre(box));
    }
    return rb;
}

/* The SAH needs a measure of how likely a ray meets a box. Surface area,
 * except for a node whose box has none (items on a line or a point): then
 * the sum of extents, which still prefers tight children. */
static double box_measure(bbox b, int use_area)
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
static int centroid_bin(double c, double lo, double scale)
{
    /* Clamped before the conversion: an infinite scale (centroids closer
     * than 1e-307) would make it undefined, and platforms differ there. */
    double f = (c - lo) * scale;
    if (!(f > 0.0))
        return 0;
    return f >= BVH_BINS ? BVH_BINS - 1 : (int)f;
}

static double bin_scale(const bbox *centroids, int axis)
{
    double extent = vec3_get(centroids->hi, axis) - vec3_get(centroids->lo, axis);
    return (double)BVH_BINS / extent;
}

/* A bin's bounds as six lower bounds: the low corner and the negated
 * high one (lo.x, lo.y, lo.z, -hi.x, -hi.y, -hi.z). Negation is exact, so
 * max(a, b) is -min(-a, -b) bit for bit, and adding an item's box (its
 * high corner negated too) is six minimums of one kind. */
typedef struct bin_bounds {
    double low[6];
} bin_bounds;

static bbox bin_box(const bin_bounds *b)
{
    return bbox_make(vec3_make(b->low[0], b->low[1], b->low[2]), vec3_make(-b->low[3], -b->low[4], -b->low[5]));
}

/* Adds a box whose high corner is negated; on a tie the bin keeps its
 * value (as finite_union does). The twelve values are read before any is
 * written, in a block without branches: then compilers do the minimums
 * two at a time (SSE2's minpd, whose rule is the expression's). */
static void bin_add(bin_bounds *b, const bbox *box)
{
    double *low = b->low;
    double b0 = box->lo.x, b1 = box->lo.y, b2 = box->lo.z, b3 = box->hi.x, b4 = box->hi.y, b5 = box->hi.z;
    double l0 = low[0], l1 = low[1], l2 = low[2], l3 = low[3], l4 = low[4], l5 = low[5];
    low[0] = b0 < l0 ? b0 : l0;
    low[1] = b1 < l1 ? b1 : l1;
    low[2] = b2 < l2 ? b2 : l2;
    low[3] = b3 < l3 ? b3 : l3;
    low[4] = b4 < l4 ? b4 : l4;
    low[5] = b5 < l5 ? b5 : l5;
}

/* The items of a node sorted into bins along each axis with an extent. */
typedef struct binning {
    int active[3];
    double lo[3], scale[3], cost;
    bin_bounds bounds[3][BVH_BINS];
    int count[3][BVH_BINS];
} binning;

/* The union of two bins' bounds: six minimums, each keeping a's value on
 * a tie (as finite_union does), so that a tied zero keeps its sign. */
static bin_bounds bounds_union(const bin_bounds *a, const bin_bounds *b)
{
    bin_bounds u;
    int k;
    for (k = 0; k < 6; k++)
        u.low[k] = b->low[k] < a->low[k] ? b->low[k] : a->low[k];
    return u;
}

/* Items binned a batch at a time: first their bins, then their boxes
 * added, so that the adding runs without the bin computation's branches. */
#define FILL_BATCH 64

/* Small nodes and those with an axis without extent: each item's bins,
 * then its box added, on the active axes only. */
static void fill_bins_one_by_one(const build_state *st, int begin, int end, binning *b)
{
    int axis, i;
    for (i = begin; i < end; i++) {
        const bbox *box = &st->boxes[i];
        vec3 c = vec3_scale(vec3_sub(box->lo, box->hi), 0.5); /* the kept centroid, from the box */
        for (axis = 0; axis < 3; axis++) {
            int bin;
            if (!b->active[axis])
                continue;
            bin = centroid_bin(vec3_get(c, axis), b->lo[axis], b->scale[axis]);
            bin_add(&b->bounds[axis][bin], box);
            b->count[axis][bin]++;
        }
    }
}

/* One pass over the items fills the bins of all three axes (of those with
 * an extent: the others are never swept). */
static void fill_bins(const build_state *st, int begin, int end, const range_bounds *rb, binning *b)
{
    int axis, i, k;
    for (axis = 0; axis < 3; axis++) {
        b->active[axis] = vec3_get(rb->centroids.hi, axis) > vec3_get(rb->centroids.lo, axis);
        b->lo[axis] = vec3_get(rb->centroids.lo, axis);
        b->scale[axis] = b->active[axis] ? bin_scale(&rb->centroids, axis) : 0.0;
        if (!b->active[axis])
            continue; /* never filled, never swept */
        for (i = 0; i < BVH_BINS; i++) {
            for (k = 0; k < 6; k++)
                b->bounds[axis][i].low[k] = INFINITY;
            b->count[axis][i] = 0;
        }
    }
    if (end - begin < FILL_BATCH || !b->active[0] || !b->active[1] || !b->active[2]) {
        fill_bins_one_by_one(st, begin, end, b);
        return;
    }
    for (i = begin; i < end; i += FILL_BATCH) {
        int bins[FILL_BATCH][3];
        int n = end - i < FILL_BATCH ? end - i : FILL_BATCH, j;
        for (j = 0; j < n; j++) {
            vec3 c = kept_centroid_at(st, i + j);
            bins[j][0] = centroid_bin(c.x, b->lo[0], b->scale[0]);
            bins[j][1] = centroid_bin(c.y, b->lo[1], b->scale[1]);
            bins[j][2] = centroid_bin(c.z, b->lo[2], b->scale[2]);
        }
        for (j = 0; j < n; j++) {
            const bbox *box = &st->boxes[i + j];
            for (axis = 0; axis < 3; axis++) {
                bin_add(&b->bounds[axis][bins[j][axis]], box);
                b->count[axis][bins[j][axis]]++;
            }
        }
    }
}

/* The best of the BVH_BINS - 1 planes along one axis (Wald 2007, 4.2):
 * a sweep from the right, then one from the left. An empty bin adds
 * nothing to a union, and a plane just after an empty bin splits the items
 * as the one before it did (the same cost, which never wins the strict
 * comparison), so the sweeps visit only the bins that hold items: in the
 * many small nodes near the leaves most bins are empty. */
static void best_split_on_axis(const build_state *st, const binning *b, int axis, double node_measure, split *best)
{
    bin_bounds right[BVH_BINS], left;
    int right_count[BVH_BINS], filled[BVH_BINS], n = 0, i, k, left_count = 0;
    for (i = 0; i < BVH_BINS; i++)
        if (b->count[axis][i] > 0)
            filled[n++] = i;
    if (n < 2)
        return;
    /* right[m], right_count[m]: the bins filled[m ..] */
    right[n - 1] = b->bounds[axis][filled[n - 1]];
    right_count[n - 1] = b->count[axis][filled[n - 1]];
    for (i = n - 2; i >= 1; i--) {
        right[i] = bounds_union(&right[i + 1], &b->bounds[axis][filled[i]]);
        right_count[i] = right_count[i + 1] + b->count[axis][filled[i]];
    }
    for (k = 0; k < 6; k++)
        left.low[k] = INFINITY;
    for (i = 0; i + 1 < n; i++) {
        double cost;
        left = bounds_union(&left, &b->bounds[axis][filled[i]]);
        left_count += b->count[axis][filled[i]];
        cost = st->options->traversal_cost +
               st->options->intersection_cost *
                   (box_measure(bin_box(&left), best->use_area) * left_count +
                    box_measure(bin_box(&right[i + 1]), best->use_area) * right_count[i + 1]) /
                   node_measure;
        if (best->axis < 0 || cost < best->cost) {
            best->axis = axis;
            best->bin = filled[i] + 1; /* the plane just after the bin */
            best->cost = cost;
            best->left_box = bin_box(&left);
            best->right_box = bin_box(&right[i + 1]);
        }
    }
}

/* best_sah_split's answer for two items, without bins. Along an axis
 * with extent the lower centroid is in bin 0 and the other in bin 15
 * (f = 0, and f >= 1), so the one plane splits them one each way, at the
 * same cost on every such axis (the two measures added in either order):
 * the first such axis is the answer, as in the sweeps' strict comparison. */
static void best_split_of_two(const build_state *st, int begin, const range_bounds *rb, double node_measure,
                              split *best)
{
    vec3 first = kept_centroid_at(st, begin), second = kept_centroid_at(st, begin + 1);
    int axis;
    for (axis = 0; axis < 3; axis++) {
        int lower;
        bbox left, right;
        if (!(vec3_get(rb->centroids.hi, axis) > vec3_get(rb->centroids.lo, axis)))
            continue;
        lower = vec3_get(first, axis) < vec3_get(second, axis) ? begin : begin + 1;
        left = negated_box_at(st, lower); /* the bins' boxes, high corners back */
        right = negated_box_at(st, lower == begin ? begin + 1 : begin);
        best->axis = axis;
        best->bin = 1;
        best->cost = st->options->traversal_cost +
                     st->options->intersection_cost *
                         (box_measure(left, best->use_area) * 1 + box_measure(right, best->use_area) * 1) /
                         node_measure;
        best->left_box = left;
        best->right_box = right;
        return;
    }
}

static split best_sah_split(const build_state *st, int begin, int end, const range_bounds *rb)
{
    binning bins;
    split best;
    double node_measure;
    int axis;
    best.axis = -1;
    best.bin = 0;
    best.cost = 0.0;
    best.use_area = bbox_surface_area(rb->box) > 0.0;
    node_measure = box_measure(rb->box, best.use_area);
    if (node_measure == 0.0)
        return best; /* every item is one point: nothing to separate */
    if (end - begin == 2) {
        best_split_of_two(st, begin, rb, node_measure, &best);
        return best;
    }
    fill_bins(st, begin, end, rb, &bins);
    for (axis = 0; axis < 3; axis++)
        if (bins.active[axis])
            best_split_on_axis(st, &bins, axis, node_measure, &best);
    return best;
}

/* Moves the items of bins below s->bin to the front; returns the middle.
 * The children's boxes are the unions of their bins (every item's box went
 * into the bin of its centroid, which is the bin it is sorted by here), and
 * their centroid ranges are gathered as the items are sorted, so that no
 * child needs another pass over its items to find its bounds. */
static int partition_by_bin(build_state *st, int begin, int end, const range_bounds *rb, const split *s,
                            range_bounds *left, range_bounds *right)
{
    double lo = vec3_get(rb->centroids.lo, s->axis), scale = bin_scale(&rb->centroids, s->axis);
    int i = begin, j = end - 1;
    left->box = s->left_box;
    right->box = s->right_box;
    left->centroids = right->centroids = bbox_empty();
    while (i <= j) {
        vec3 c = kept_centroid_at(st, i);
        if (centroid_bin(vec3_get(c, s->axis), lo, scale) < s->bin) {
            left->centroids = finite_add_point(left->centroids, c);
            i++;
        } else {
            right->centroids = finite_add_point(right->centroids, c);
            swap_items(st, i, j);
            j--;
        }
    }
    return i;
}

static double centroid_on(const build_state *st, int position, int axis)
{
    return vec3_get(kept_centroid_at(st, position), axis);
}

/* Quickselect (Hoare 1961): puts the item whose centroid has rank `middle`
 * along the axis at `middle`, smaller ones before, larger ones after. The
 * pivot is the median of three, so sorted input stays fast. */
static void select_median(build_state *st, int begin, int end, int middle, int axis)
{
    int lo = begin, hi = end - 1;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2, i = lo, j = hi;
        double a = centroid_on(st, lo, axis), b = centroid_on(st, mid, axis), c = centroid_on(st, hi, axis);
        double pivot = a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
        while (i <= j) {
            while (centroid_on(st, i, axis) < pivot)
                i++;
            while (centroid_on(st, j, axis) > pivot)
                j--;
            if (i <= j)
                swap_items(st, i++, j--);
        }
        if (middle <= j)
            hi = j;
        else if (middle >= i)
            lo = i;
        else
            return;
    }
}

static int largest_axis(bbox b)
{
    vec3 d = vec3_sub(b.hi, b.lo);
    return d.x >= d.y ? (d.x >= d.z ? 0 : 2) : (d.y >= d.z ? 1 : 2);
}

static void make_leaf(build_state *st, int node, int begin, int end, bbox box)
{
    bvh_node_set_box(&st->nodes[node], box);
    st->nodes[node].first = begin;
    st->nodes[node].count = end - begin;
}

/* Where to split [begin, end), or end when it should be a leaf; fills the
 * children's bounds when it splits. */
static int choose_split(build_state *st, int begin, int end, int depth, const range_bounds *rb, range_bounds *left,
                        range_bounds *right)
{
    int count = end - begin, max_leaf = st->options->max_leaf_items, middle;
    split s;
    if (count <= 1)
        return end;
    if (depth < BVH_MEDIAN_DEPTH) {
        double leaf_cost = st->options->intersection_cost * count;
        s = best_sah_split(st, begin, end, rb);
        if (s.axis >= 0 && (s.cost < leaf_cost || count > max_leaf))
            return partition_by_bin(st, begin, end, rb, &s, left, right);
        if (count <= max_leaf)
            return end;
    }
    if (count <= max_leaf && depth >= BVH_MEDIAN_DEPTH)
        return end;
    /* Too many items and no useful plane (they coincide), or too deep:
     * halve at the median, which bounds the depth. */
    middle = begin + count / 2;
    select_median(st, begin, end, middle, largest_axis(rb->centroids));
    *left = bounds_of_range(st, begin, middle);
    *right = bounds_of_range(st, middle, end);
    return middle;
}

/* A new node's index, or -1 when the array cannot grow. It grows by half
 * its size, never beyond 2n - 1 (the most a tree of n items can have). */
static int new_node(build_state *st)
{
    if (st->node_count == st->node_capacity) {
        int limit = 2 * st->item_count - 1, capacity = st->node_capacity + st->node_capacity / 2 + 16;
        bvh_node *grown;
        if (capacity > limit)
            capacity = limit;
        grown = capacity > st->node_count ? rl_realloc_array(st->nodes, (size_t)capacity, sizeof *st->nodes) : NULL;
        if (!grown) {
            st->out_of_memory = 1;
            return -1;
        }
        st->nodes = grown;
        st->node_capacity = capacity;
    }
    return st->node_count++;
}

static void build_node(build_state *st, int node, int begin, int end, int depth, const range_bounds *rb)
{
    range_bounds left_rb, right_rb;
    int middle = choose_split(st, begin, end, depth, rb, &left_rb, &right_rb);
    int left, right;
    if (depth > st->depth)
        st->depth = depth;
    if (middle == end || middle == begin) {
        make_leaf(st, node, begin, end, rb->box);
        return;
    }
    /* Nodes are reached by index only: the array may move as it grows. */
    bvh_node_set_box(&st->nodes[node], rb->box);
    st->nodes[node].count = 0;
    left = new_node(st); /* always node + 1: depth-first layout */
    if (left < 0)
        return;
    build_node(st, left, begin, middle, depth + 1, &left_rb);
    right = new_node(st);
    if (right < 0)
        return;
    st->nodes[node].first = right;
    build_node(st, right, middle, end, depth + 1, &right_rb);
}

/* ---- the linear build (Lauterbach 2009, Karras 2012) ---- */

/* The sort key of an item: the Morton code of its centroid's cell above
 * its index, so that every key differs, ties in the code go by index
 * and the result is the same on every platform. The index takes the
 * low index_bits bits, the code the rest: three times cell_bits, at most
 * 21 (2^21 cells an axis) and at least 11 (item_count < 2^30). */
#define MORTON_MAX_CELL_BITS 21
/* The least significant digit first radix sort of the keys, 11 bits a
 * pass (Knuth, TAOCP vol. 3, 5.2.5, "radix sorting"). */
#define RADIX_BITS 11
#define RADIX_PASSES 6 /* 66 bits cover the key's 64 */
#define RADIX_SIZE (1 << RADIX_BITS)

/* The low 21 bits of x spread to every third bit (Karras 2012,
 * "expandBits", widened to 64 bits). */
static uint64_t spread_bits(uint64_t x)
{
    x &= 0x1fffff;
    x = (x | x << 32) & UINT64_C(0x001f00000000ffff);
    x = (x | x << 16) & UINT64_C(0x001f0000ff0000ff);
    x = (x | x << 8) & UINT64_C(0x100f00f00f00f00f);
    x = (x | x << 4) & UINT64_C(0x10c30c30c30c30c3);
    x = (x | x << 2) & UINT64_C(0x1249249249249249);
    return x;
}

/* A centroid coordinate's cell among `cells` across the root's centroid
 * range; clamped before the conversion, as centroid_bin is. */
static uint64_t morton_cell(double c, double lo, double scale, double cells)
{
    double f = (c - lo) * scale;
    if (!(f > 0.0))
        return 0;
    return f >= cells - 1.0 ? (uint64_t)(cells - 1.0) : (uint64_t)f;
}

/* One scale for the three axes, from the largest extent: the cells are
 * cubes (Lauterbach 2009 quantises in the bounding cube), so that a thin
 * axis is split only as often as its extent warrants. */
static double morton_scale(const bbox *centroids, double cells)
{
    vec3 d = vec3_sub(centroids->hi, centroids->lo);
    double extent = larger(d.x, larger(d.y, d.z));
    return extent > 0.0 ? cells / extent : 0.0;
}

/* Sorts keys[] (all different); passes whose digit is the same in every
 * key are skipped. */
static int radix_sort(uint64_t *keys, int count)
{
    uint64_t *spare = rl_malloc_array((size_t)count, sizeof *spare), *from = keys, *to = spare, *swap;
    int(*histogram)[RADIX_SIZE] = rl_malloc_array(RADIX_PASSES, sizeof *histogram);
    int pass, i;
    if (!spare || !histogram) {
        free(spare);
        free(histogram);
        return -1;
    }
    memset(histogram, 0, RADIX_PASSES * sizeof *histogram);
    for (i = 0; i < count; i++)
        for (pass = 0; pass < RADIX_PASSES; pass++)
            histogram[pass][(keys[i] >> (pass * RADIX_BITS)) & (RADIX_SIZE - 1)]++;
    for (pass = 0; pass < RADIX_PASSES; pass++) {
        int *h = histogram[pass], digit, sum = 0, shift = pass * RADIX_BITS;
        if (h[(keys[0] >> shift) & (RADIX_SIZE - 1)] == count)
            continue; /* every key has this digit */
        for (digit = 0; digit < RADIX_SIZE; digit++) {
            int n = h[digit];
            h[digit] = sum;
            sum += n;
        }
        for (i = 0; i < count; i++)
            to[h[(from[i] >> shift) & (RADIX_SIZE - 1)]++] = from[i];
        swap = from, from = to, to = swap;
    }
    if (from != keys)
        memcpy(keys, from, (size_t)count * sizeof *keys);
    free(spare);
    free(histogram);
    return 0;
}

/* Puts boxes[] in the order of order[] (boxes[i] becomes the box of item
 * order[i]), one cycle of the permutation at a time; done[] marks the
 * positions already written. */
static int permute_boxes(bbox *boxes, const int *order, int count)
{
    unsigned char *done = calloc((size_t)count, 1);
    int i;
    if (!done)
        return -1;
    for (i = 0; i < count; i++) {
        bbox first;
        int j = i;
        if (done[i])
            continue;
        first = boxes[i];
        while (order[j] != i) {
            boxes[j] = boxes[order[j]];
            done[j] = 1;
            j = order[j];
        }
        boxes[j] = first;
        done[j] = 1;
    }
    free(done);
    return 0;
}

/* The highest set bit of a nonzero x. */
static int highest_bit(uint64_t x)
{
    int bit = 0, step;
    for (step = 32; step > 0; step /= 2)
        if (x >> (bit + step) != 0)
            bit += step;
    return bit;
}

/* Builds node over the sorted items [begin, end) and returns its box:
 * split where the highest bit in which the node's first and last keys
 * differ changes (Karras 2012, 4). Every split uses up a bit of the 64, so
 * the depth stays within 64 levels (below BVH_MAX_DEPTH). *cost receives
 * the SAH cost of the subtree times its box's area (MacDonald and Booth,
 * "Heuristics for ray tracing using space subdivision", 1990); a subtree
 * of at most max_leaf_items items that would cost more than one leaf is
 * collapsed into it (Karras and Aila, "Fast Parallel Construction of
 * High-Quality Bounding Volume Hierarchies", 2013, 4.3): its nodes are the
 * last ones made, so dropping them is a matter of the count. */
static bbox build_linear_node(build_state *st, const uint64_t *keys, int node, int begin, int end, int depth,
                              double *cost)
{
    bbox box, right_box;
    double area, left_cost, right_cost, leaf_cost;
    int middle, left, right, count = end - begin;
    if (depth > st->depth)
        st->depth = depth;
    if (count == 1) {
        box = st->boxes[begin];
        make_leaf(st, node, begin, end, box);
        *cost = st->options->intersection_cost * bbox_surface_area(box);
        return box;
    }
    if (count == 2 && st->options->max_leaf_items >= 2) {
        /* The costs the general case below would find, without making
         * the two leaves it would then drop. */
        double first_cost = st->options->intersection_cost * bbox_surface_area(st->boxes[begin]);
        double second_cost = st->options->intersection_cost * bbox_surface_area(st->boxes[begin + 1]);
        box = finite_union(st->boxes[begin], st->boxes[begin + 1]);
        area = bbox_surface_area(box);
        leaf_cost = st->options->intersection_cost * count * area;
        if (leaf_cost <= st->options->traversal_cost * area + first_cost + second_cost) {
            make_leaf(st, node, begin, end, box);
            *cost = leaf_cost;
            return box;
        }
    }
    {
        /* the keys share the bits above `bit`: the first one with it set */
        int bit = highest_bit(keys[begin] ^ keys[end - 1]), lo = begin + 1, hi = end - 1;
        while (lo < hi) {
            int mid = lo + (hi - lo) / 2;
            if ((keys[mid] >> bit) & 1)
                hi = mid;
            else
                lo = mid + 1;
        }
        middle = lo;
    }
    *cost = 0.0;
    st->nodes[node].count = 0;
    left = new_node(st); /* node + 1 */
    if (left < 0)
        return st->boxes[begin];
    box = build_linear_node(st, keys, left, begin, middle, depth + 1, &left_cost);
    right = new_node(st);
    if (right < 0)
        return box;
    st->nodes[node].first = right;
    right_box = build_linear_node(st, keys, right, middle, end, depth + 1, &right_cost);
    box = finite_union(box, right_box);
    bvh_node_set_box(&st->nodes[node], box);
    area = bbox_surface_area(box);
    *cost = st->options->traversal_cost * area + left_cost + right_cost;
    leaf_cost = st->options->intersection_cost * count * area;
    if (count <= st->options->max_leaf_items && leaf_cost <= *cost && !st->out_of_memory) {
        st->node_count = node + 1;
        make_leaf(st, node, begin, end, box);
        *cost = leaf_cost;
    }
    return box;
}

/* The linear build into st (its order[] the identity); 0 or -1. */
static int build_linear(build_state *st)
{
    int count = st->item_count, index_bits = 1, cell_bits, i;
    uint64_t *keys = rl_malloc_array((size_t)count, sizeof *keys), index_mask;
    bbox centroids;
    double cells, scale, cost;
    if (!keys)
        return -1;
    while (index_bits < 31 && (1L << index_bits) < count)
        index_bits++;
    cell_bits = (64 - index_bits) / 3;
    if (cell_bits > MORTON_MAX_CELL_BITS)
        cell_bits = MORTON_MAX_CELL_BITS;
    cells = (double)(UINT64_C(1) << cell_bits);
    index_mask = (UINT64_C(1) << index_bits) - 1;
    centroids = bounds_of_range(st, 0, count).centroids;
    scale = morton_scale(&centroids, cells);
    for (i = 0; i < count; i++) {
        vec3 c = centroid_at(st, i);
        uint64_t code = spread_bits(morton_cell(c.x, centroids.lo.x, scale, cells)) << 2 |
                        spread_bits(morton_cell(c.y, centroids.lo.y, scale, cells)) << 1 |
                        spread_bits(morton_cell(c.z, centroids.lo.z, scale, cells));
        keys[i] = code << index_bits | (uint64_t)i;
    }
    if (radix_sort(keys, count) != 0) {
        free(keys);
        return -1;
    }
    for (i = 0; i < count; i++)
        st->order[i] = (int)(keys[i] & index_mask);
    if (permute_boxes(st->boxes, st->order, count) != 0) {
        free(keys);
        return -1;
    }
    build_linear_node(st, keys, 0, 0, count, 0, &cost);
    free(keys);
    return st->out_of_memory ? -1 : 0;
}

int bvh_build_in_place(bvh *out, bbox *item_boxes, int item_count, const bvh_build_options *options)
{
    build_state st;
    range_bounds root;
    bvh_node *shrunk;
    int i;
    memset(out, 0, sizeof *out);
    if (item_count <= 0)
        return 0;
    if (item_count > INT_MAX / 2)
        return -1;
    out->order = rl_malloc_array((size_t)item_count, sizeof *out->order);
    if (!out->order)
        return -1;
    for (i = 0; i < item_count; i++)
        out->order[i] = i;
    memset(&st, 0, sizeof st);
    st.boxes = item_boxes;
    st.order = out->order;
    st.options = options;
    st.item_count = item_count;
    /* A first guess: leaves of two items on average. */
    st.node_capacity = item_count;
    st.nodes = rl_malloc_array((size_t)st.node_capacity, sizeof *st.nodes);
    if (!st.nodes || new_node(&st) != 0) {
        free(st.nodes);
        bvh_free(out);
        return -1;
    }
    if (options->linear_item_count > 0 && item_count >= options->linear_item_count) {
        if (build_linear(&st) != 0)
            st.out_of_memory = 1;
    } else if ((st.centroids = rl_malloc_array((size_t)item_count, sizeof *st.centroids)) == NULL) {
        st.out_of_memory = 1;
    } else {
        for (i = 0; i < item_count; i++)
            st.centroids[i] = bbox_centre(item_boxes[i]);
        root = bounds_of_range(&st, 0, item_count);
        negate_high_corners(&st);
        build_node(&st, 0, 0, item_count, 0, &root);
        negate_high_corners(&st);
        free(st.centroids);
    }
    if (st.out_of_memory) {
        free(st.nodes);
        bvh_free(out);
        return -1;
    }
    shrunk = rl_realloc_array(st.nodes, (size_t)st.node_count, sizeof *st.nodes);
    out->nodes = shrunk ? shrunk : st.nodes;
    out->node_count = st.node_count;
    out->item_count = item_count;
    out->depth = st.depth;
    return 0;
}

int bvh_build(bvh *out, const bbox *item_boxes, int item_count, const bvh_build_options *options)
{
    bbox *copy;
    int status;
    if (item_count <= 0)
        return bvh_build_in_place(out, NULL, item_count, options);
    copy = rl_malloc_array((size_t)item_count, sizeof *copy);
    if (!copy) {
        memset(out, 0, sizeof *out);
        return -1;
    }
    memcpy(copy, item_boxes, (size_t)item_count * sizeof *copy);
    status = bvh_build_in_place(out, copy, item_count, options);
    free(copy);
    return status;
}

void bvh_free(bvh *b)
{
    free(b->nodes);
    free(b->order);
    memset(b, 0, sizeof *b);
}

void bvh_ray_init(bvh_ray *br, const ray *r)
{
    double d[3];
    int axis;
    d[0] = r->direction.x;
    d[1] = r->direction.y;
    d[2] = r->direction.z;
    br->origin[0] = r->origin.x;
    br->origin[1] = r->origin.y;
    br->origin[2] = r->origin.z;
    for (axis = 0; axis < 3; axis++) {
        /* 1 / +-0 is +-infinity under IEEE 754; written out so that it
         * does not depend on the compiler's treatment of division by 0. */
        if (d[axis] == 0.0)
            br->inverse[axis] = signbit(d[axis]) ? -INFINITY : INFINITY;
        else
            br->inverse[axis] = 1.0 / d[axis];
        br->negative[axis] = signbit(br->inverse[axis]) != 0;
    }
}

int bvh_ray_hits_bbox(const bvh_ray *br, bbox box, double tmin, double tmax, double *entry)
{
    bvh_node n;
    bvh_node_set_box(&n, box);
    return bvh_ray_hits_bounds(br, (const double(*)[3])n.bounds, tmin, tmax, entry);
}

/* ---- the traversal layout ---- */

/* The nearest float at or below x (at or above for float_at_or_above), so
 * that float bounds contain the double ones; beyond float's range the
 * bound becomes infinite. */
static float float_at_or_below(double x)
{
    float f;
    if (x < -FLT_MAX)
        return -INFINITY;
    if (x > FLT_MAX)
        return FLT_MAX;
    f = (float)x;
    return (double)f > x ? nextafterf(f, -INFINITY) : f;
}

static float float_at_or_above(double x)
{
    float f;
    if (x > FLT_MAX)
        return INFINITY;
    if (x < -FLT_MAX)
        return -FLT_MAX;
    f = (float)x;
    return (double)f < x ? nextafterf(f, INFINITY) : f;
}

/* pair_of[i]: the pair node of inner node i, numbered in depth-first order. */
static int *number_pairs(const bvh *tree, int *pair_count)
{
    int *pair_of = rl_malloc_array((size_t)tree->node_count, sizeof *pair_of);
    int i, count = 0;
    if (!pair_of)
        return NULL;
    for (i = 0; i < tree->node_count; i++)
        pair_of[i] = tree->nodes[i].count == 0 ? count++ : -1;
    *pair_count = count;
    return pair_of;
}

static bvh_child child_of(const bvh *tree, const int *pair_of, int node)
{
    bvh_child c;
    const bvh_node *n = &tree->nodes[node];
    c.first = (uint32_t)(n->count == 0 ? pair_of[node] : n->first);
    c.count = (uint32_t)n->count;
    return c;
}

/* Writes child c of pair node `pair`: its box and what it is. */
typedef void (*pair_writer)(void *pairs, int pair, int c, const bvh_node *child, bvh_child what);

static void write_double_pair(void *pairs, int pair, int c, const bvh_node *child, bvh_child what)
{
    bvh_pair_node *p = &((bvh_pair_node *)pairs)[pair];
    int side, axis;
    for (side = 0; side < 2; side++)
        for (axis = 0; axis < 3; axis++)
            p->bounds[side][axis][c] = child->bounds[side][axis];
    p->child[c] = what;
}

static void write_float_pair(void *pairs, int pair, int c, const bvh_node *child, bvh_child what)
{
    bvh_float_pair_node *p = &((bvh_float_pair_node *)pairs)[pair];
    int axis;
    for (axis = 0; axis < 3; axis++) {
        p->bounds[0][axis][c] = float_at_or_below(child->bounds[0][axis]);
        p->bounds[1][axis][c] = float_at_or_above(child->bounds[1][axis]);
    }
    p->child[c] = what;
}

/* The pair nodes in a new array of node_size-byte nodes (NULL and 0 when
 * the root is a leaf); -1 when out of memory. */
static int make_pairs(const bvh *tree, size_t node_size, pair_writer write, void **pairs, bvh_root *root)
{
    int pair_count, i, c, *pair_of;
    *pairs = NULL;
    memset(root, 0, sizeof *root);
    if (tree->node_count == 0)
        return 0;
    pair_of = number_pairs(tree, &pair_count);
    if (!pair_of || (pair_count > 0 && !(*pairs = rl_malloc_array((size_t)pair_count, node_size)))) {
        free(pair_of);
        return -1;
    }
    memcpy(root->bounds, tree->nodes[0].bounds, sizeof root->bounds);
    root->child = child_of(tree, pair_of, 0);
    for (i = 0; i < tree->node_count; i++) {
        int children[2];
        if (pair_of[i] < 0)
            continue;
        children[0] = i + 1;
        children[1] = tree->nodes[i].first;
        for (c = 0; c < 2; c++)
            write(*pairs, pair_of[i], c, &tree->nodes[children[c]], child_of(tree, pair_of, children[c]));
    }
    free(pair_of);
    return 0;
}

int bvh_make_pairs(const bvh *tree, bvh_pair_node **pairs, bvh_root *root)
{
    void *made;
    int status = make_pairs(tree, sizeof **pairs, write_double_pair, &made, root);
    *pairs = made;
    return status;
}

int bvh_make_float_pairs(const bvh *tree, bvh_float_pair_node **pairs, bvh_root *root)
{
    void *made;
    int axis, status = make_pairs(tree, sizeof **pairs, write_float_pair, &made, root);
    *pairs = made;
    for (axis = 0; axis < 3 && tree->node_count > 0; axis++) {
        root->bounds[0][axis] = float_at_or_below(tree->nodes[0].bounds[0][axis]);
        root->bounds[1][axis] = float_at_or_above(tree->nodes[0].bounds[1][axis]);
    }
    return status;
}

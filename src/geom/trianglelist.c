/* 4.2.6 Trianglelist: "trianglelists consume less memory ... and are
 * faster". Triangles go straight into the mesh as they are read: each
 * corner becomes a shared vertex (found through a hash table while the list
 * is built), each triangle three vertex indices. prepare() drops zero-area
 * triangles and the vertices no triangle uses, computes the vertex normals
 * of a `smooth` list and builds a compact hierarchy in object space (float
 * bounds rounded outward, double vertices), which intersect() traverses
 * with the watertight triangle test. */
#include "geom/trianglelist.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "geom/bvh.h"
#include "geom/triangle.h"
#include "util/grow.h"

typedef struct mesh_triangle {
    uint32_t vertex[3];
} mesh_triangle;

/* The vertex table of a list being built: open addressing, at most half
 * full; and in front of it the vertices met lately, by hash (a file names a
 * vertex again soon after, in the next triangles or the next row). Each
 * entry holds a vertex index and the high half of its hash as a tag, so
 * that an entry of another vertex is passed over without reading the
 * vertex: cache misses are most of the cost of sharing. */
#define VERTEX_RECENT_SIZE 4096
#define VERTEX_ENTRY_EMPTY UINT64_MAX

typedef struct vertex_table {
    uint64_t *slots;  /* tag << 32 | index, or VERTEX_ENTRY_EMPTY */
    size_t mask;      /* slot count - 1; 0 when there is no table */
    uint64_t *recent; /* VERTEX_RECENT_SIZE entries */
} vertex_table;

struct trianglelist_shape {
    object base;
    long total_added, degenerate_count;
    int prepared, smooth;
    vec3 *vertices;
    long vertex_count;
    int vertex_capacity;
    /* NULL, or one unit normal a vertex (12 bytes, beside vertices): the
     * file's, or 0 0 0 for none. After prepare only in a smooth list, where
     * prepare computed the missing ones. */
    float (*normals)[3];
    mesh_triangle *triangles;
    long triangle_count;
    int triangle_capacity;
    vertex_table table; /* while building; freed by prepare */
    /* The hierarchy: pair nodes of float boxes rounded outward (culling
     * stays conservative while the triangle test itself is double), 64
     * bytes each, both children's boxes in one cache line. */
    bvh_float_pair_node *pairs;
    long pair_count, node_count; /* node_count: of the binary tree */
    bvh_root root;
    bbox local_bounds;
};

/* How hard the hierarchy works: a box test costs about as much as a
 * triangle test in double precision, and leaves of up to 8 triangles keep
 * the node count (and memory) well under one node per triangle. */
static const bvh_build_options mesh_bvh_options = {8, 2.0, 1.0, BVH_LINEAR_ITEM_COUNT};

static trianglelist_shape *as_list(object *o) { return (trianglelist_shape *)o; }
static const trianglelist_shape *as_const_list(const object *o) { return (const trianglelist_shape *)o; }

static vec3 mesh_corner(const trianglelist_shape *list, long triangle, int k)
{
    return list->vertices[list->triangles[triangle].vertex[k]];
}

/* ---- vertex sharing ---------------------------------------------------- */

/* splitmix64's finaliser (Steele, Lea and Flood 2014): a cheap mix whose
 * every input bit affects every output bit. */
static uint64_t mix_bits(uint64_t x)
{
    x ^= x >> 30;
    x *= UINT64_C(0xbf58476d1ce4e5b9);
    x ^= x >> 27;
    x *= UINT64_C(0x94d049bb133111eb);
    x ^= x >> 31;
    return x;
}

static uint64_t double_bits(double d)
{
    uint64_t bits;
    memcpy(&bits, &d, sizeof bits);
    return bits;
}

static uint32_t float_bits(float f)
{
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    return bits;
}

static int normal_is_none(const float n[3]) { return n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f; }

/* A vertex without a normal hashes as its position alone. */
static uint64_t vertex_hash(vec3 p, const float n[3])
{
    uint64_t h = mix_bits(double_bits(p.x) ^ mix_bits(double_bits(p.y) ^ mix_bits(double_bits(p.z))));
    if (!normal_is_none(n))
        h = mix_bits(h ^ ((uint64_t)float_bits(n[0]) << 32 | float_bits(n[1])) ^ mix_bits(float_bits(n[2])));
    return h;
}

/* -0 and +0 are one point: stored as +0 so that they share a vertex; every
 * other coordinate is compared bit for bit. */
static vec3 canonical_vertex(vec3 p)
{
    return vec3_make(p.x == 0.0 ? 0.0 : p.x, p.y == 0.0 ? 0.0 : p.y, p.z == 0.0 ? 0.0 : p.z);
}

/* The unit normal as floats, or 0 0 0 when there is none (NULL, zero or
 * not finite). Float keeps 12 bytes a vertex: its direction is good to
 * about 1e-7 radians, far below what 8-bit shading can show. */
static void unit_float_normal(const vec3 *n, float out[3])
{
    vec3 u;
    int k;
    out[0] = out[1] = out[2] = 0.0f;
    if (!n || !isfinite(n->x) || !isfinite(n->y) || !isfinite(n->z) || vec3_max_abs(*n) == 0.0)
        return;
    u = vec3_normalize(*n);
    out[0] = (float)u.x;
    out[1] = (float)u.y;
    out[2] = (float)u.z;
    for (k = 0; k < 3; k++)
        if (out[k] == 0.0f)
            out[k] = 0.0f; /* -0 is +0, as for positions */
}

static int same_bits(vec3 a, vec3 b)
{
    return double_bits(a.x) == double_bits(b.x) && double_bits(a.y) == double_bits(b.y) &&
           double_bits(a.z) == double_bits(b.z);
}

static const float no_normal[3] = {0.0f, 0.0f, 0.0f};

static const float *vertex_normal(const trianglelist_shape *list, long index)
{
    return list->normals ? list->normals[index] : no_normal;
}

static int same_vertex(const trianglelist_shape *list, long index, vec3 p, const float n[3])
{
    const float *m = vertex_normal(list, index);
    return same_bits(list->vertices[index], p) && float_bits(m[0]) == float_bits(n[0]) &&
           float_bits(m[1]) == float_bits(n[1]) && float_bits(m[2]) == float_bits(n[2]);
}

static uint64_t entry_make(uint64_t h, long index) { return (h & UINT64_C(0xffffffff00000000)) | (uint64_t)index; }
static long entry_index(uint64_t entry) { return (long)(entry & UINT32_MAX); }

/* Is the entry the vertex (p, n) of hash h? */
static int entry_holds(const trianglelist_shape *list, uint64_t entry, uint64_t h, vec3 p, const float n[3])
{
    return entry != VERTEX_ENTRY_EMPTY && (entry >> 32) == (h >> 32) && same_vertex(list, entry_index(entry), p, n);
}

/* The slot holding the vertex (p, n) of hash h, or the empty slot where it
 * belongs. */
static size_t find_slot(const trianglelist_shape *list, uint64_t h, vec3 p, const float n[3])
{
    const vertex_table *table = &list->table;
    size_t slot;
    for (slot = (size_t)h & table->mask;; slot = (slot + 1) & table->mask)
        if (table->slots[slot] == VERTEX_ENTRY_EMPTY || entry_holds(list, table->slots[slot], h, p, n))
            return slot;
}

/* A table of at least twice `vertices` slots holding every vertex so far;
 * 0, or -1 when out of memory (the old table is kept). */
static int resize_table(trianglelist_shape *list, long vertices)
{
    vertex_table old = list->table;
    size_t size = 16;
    long i;
    /* (a size_t may be 32 bits: the doubling must not wrap) */
    if (vertices < 0 || (unsigned long)vertices > SIZE_MAX / 4 / sizeof *old.slots)
        return -1;
    while (size < (size_t)vertices * 2)
        size *= 2;
    if (old.slots && size <= old.mask + 1)
        return 0;
    if (!old.recent) {
        old.recent = rl_malloc_array(VERTEX_RECENT_SIZE, sizeof *old.recent);
        if (!old.recent)
            return -1;
        memset(old.recent, 0xff, VERTEX_RECENT_SIZE * sizeof *old.recent);
    }
    list->table.recent = old.recent;
    list->table.slots = rl_malloc_array(size, sizeof *list->table.slots);
    if (!list->table.slots) {
        list->table = old;
        return -1;
    }
    memset(list->table.slots, 0xff, size * sizeof *list->table.slots);
    list->table.mask = size - 1;
    for (i = 0; i < list->vertex_count; i++) {
        const float *n = vertex_normal(list, i);
        uint64_t h = vertex_hash(list->vertices[i], n);
        list->table.slots[find_slot(list, h, list->vertices[i], n)] = entry_make(h, i);
    }
    free(old.slots);
    return 0;
}

/* Vertex storage (and normals, when the list has them) for `capacity`. */
static int resize_vertices(trianglelist_shape *list, int capacity)
{
    vec3 *vertices = rl_realloc_array(list->vertices, (size_t)capacity, sizeof *list->vertices);
    if (!vertices)
        return -1;
    list->vertices = vertices;
    if (list->normals) {
        float(*normals)[3] = rl_realloc_array(list->normals, (size_t)capacity, sizeof *list->normals);
        if (!normals)
            return -1; /* the vertices stay grown: the capacity is not raised */
        list->normals = normals;
    }
    list->vertex_capacity = capacity;
    return 0;
}

/* Room for `needed` vertices, doubling. */
static int grow_vertices(trianglelist_shape *list, long needed)
{
    long capacity = list->vertex_capacity > 0 ? list->vertex_capacity : 8;
    if (needed <= list->vertex_capacity)
        return 0;
    if (needed > TRIANGLELIST_MAX_VERTICES)
        return -1;
    while (capacity < needed)
        capacity = capacity > TRIANGLELIST_MAX_VERTICES / 2 ? TRIANGLELIST_MAX_VERTICES : 2 * capacity;
    return resize_vertices(list, (int)capacity);
}

/* The first normal a list is given: every vertex so far has none. */
static int start_normals(trianglelist_shape *list)
{
    list->normals = rl_malloc_array((size_t)list->vertex_capacity, sizeof *list->normals);
    if (!list->normals)
        return -1;
    memset(list->normals, 0, (size_t)list->vertex_count * sizeof *list->normals);
    return 0;
}

static long append_vertex(trianglelist_shape *list, size_t slot, uint64_t h, vec3 p, const float n[3])
{
    long index = list->vertex_count;
    if (grow_vertices(list, index + 1) != 0)
        return -1;
    if (!normal_is_none(n) && !list->normals && start_normals(list) != 0)
        return -1;
    list->vertices[index] = p;
    if (list->normals)
        memcpy(list->normals[index], n, sizeof list->normals[index]);
    list->table.slots[slot] = entry_make(h, index);
    list->vertex_count++;
    return index;
}

/* ---- hierarchy --------------------------------------------------------- */

/* fmin and fmax by comparisons (libm's are calls): a NaN gives way to the
 * other operand, as there. */
static double lower(double a, double b) { return b < a || a != a ? b : a; }
static double higher(double a, double b) { return b > a || a != a ? b : a; }


static bbox mesh_triangle_box(const trianglelist_shape *list, long i)
{
    vec3 a = mesh_corner(list, i, 0), b = mesh_corner(list, i, 1), c = mesh_corner(list, i, 2);
    return bbox_make(vec3_make(lower(lower(a.x, b.x), c.x), lower(lower(a.y, b.y), c.y), lower(lower(a.z, b.z), c.z)),
                     vec3_make(higher(higher(a.x, b.x), c.x), higher(higher(a.y, b.y), c.y),
                               higher(higher(a.z, b.z), c.z)));
}

/* Reorders the triangles into leaf order and keeps the pair nodes. */
static int adopt_hierarchy(trianglelist_shape *list, const bvh *tree)
{
    mesh_triangle *ordered = rl_malloc_array((size_t)list->triangle_count, sizeof *ordered);
    long i;
    if (!ordered || bvh_make_float_pairs(tree, &list->pairs, &list->root) != 0) {
        free(ordered);
        return -1;
    }
    for (i = 0; i < list->triangle_count; i++)
        ordered[i] = list->triangles[tree->order[i]];
    free(list->triangles);
    list->triangles = ordered;
    list->node_count = tree->node_count;
    list->pair_count = (tree->node_count - 1) / 2;
    return 0;
}

static int build_hierarchy(trianglelist_shape *list, rl_error *err)
{
    bbox *boxes = rl_malloc_array((size_t)list->triangle_count, sizeof *boxes);
    bvh tree;
    long i;
    int status = -1;
    if (boxes) {
        for (i = 0; i < list->triangle_count; i++)
            boxes[i] = mesh_triangle_box(list, i);
        status = bvh_build_in_place(&tree, boxes, (int)list->triangle_count, &mesh_bvh_options);
        free(boxes); /* before the compact copy: it lowers the peak */
        if (status == 0) {
            list->local_bounds = bvh_node_box(&tree.nodes[0]);
            status = adopt_hierarchy(list, &tree);
            bvh_free(&tree);
        }
    }
    if (status != 0)
        rl_error_set(err, list->base.loc, "out of memory building the hierarchy of a trianglelist of %ld triangles",
                     list->triangle_count);
    return status;
}


/* ---- preparing: what intersection and shading need ---------------------- */

/* Keeps the triangles with an area, in order; returns how many were not. */
static long drop_degenerate(trianglelist_shape *list)
{
    long i, kept = 0, total = list->triangle_count;
    for (i = 0; i < total; i++) {
        if (triangle_is_degenerate(mesh_corner(list, i, 0), mesh_corner(list, i, 1), mesh_corner(list, i, 2)))
            continue;
        list->triangles[kept++] = list->triangles[i];
    }
    list->triangle_count = kept;
    return total - kept;
}

/* Drops the vertices no kept triangle uses (those of degenerate triangles,
 * a file's unused ones), keeping the order of the others. */
static int drop_unused_vertices(trianglelist_shape *list)
{
    uint32_t *renumber;
    long i, used = 0;
    int k;
    if (list->vertex_count == 0)
        return 0;
    renumber = rl_malloc_array((size_t)list->vertex_count, sizeof *renumber);
    if (!renumber)
        return -1;
    memset(renumber, 0xff, (size_t)list->vertex_count * sizeof *renumber);
    for (i = 0; i < list->triangle_count; i++)
        for (k = 0; k < 3; k++)
            renumber[list->triangles[i].vertex[k]] = 0;
    for (i = 0; i < list->vertex_count; i++) {
        if (renumber[i] == UINT32_MAX)
            continue;
        renumber[i] = (uint32_t)used;
        list->vertices[used] = list->vertices[i];
        if (list->normals)
            memcpy(list->normals[used], list->normals[i], sizeof list->normals[used]);
        used++;
    }
    if (used < list->vertex_count)
        for (i = 0; i < list->triangle_count; i++)
            for (k = 0; k < 3; k++)
                list->triangles[i].vertex[k] = renumber[list->triangles[i].vertex[k]];
    list->vertex_count = used;
    free(renumber);
    return 0;
}

/* Angle-weighted vertex normals (Thurmer and Wuthrich, "Computing Vertex
 * Normals from Polygonal Facets", JGT 3(1), 1998): each triangle adds its
 * unit normal times its angle at the vertex, so that how a surface is cut
 * into triangles does not tilt the result. The angle at a corner is
 * atan2(|e1 x e2|, e1 . e2) of its two edges, accurate for small and large
 * angles alike; |e1 x e2| is the same at every corner (twice the area), and
 * the third angle is pi less the other two. Only vertices without a normal
 * of their own get one; a sum that cancels to zero stays "none" (the
 * triangle's own normal is used there). */
static void add_triangle_angles(vec3 *sum, const vec3 *vertices, const uint32_t v[3])
{
    vec3 a = vertices[v[0]], b = vertices[v[1]], c = vertices[v[2]];
    vec3 n = triangle_geometric_normal(a, b, c);
    double twice_area = vec3_length(n), angle_a, angle_b, angle_c;
    if (!(twice_area > 0.0 && twice_area <= DBL_MAX))
        return; /* too small or too large for doubles: adds nothing */
    angle_a = atan2(twice_area, vec3_dot(vec3_sub(b, a), vec3_sub(c, a)));
    angle_b = atan2(twice_area, vec3_dot(vec3_sub(c, b), vec3_sub(a, b)));
    angle_c = RL_PI - angle_a - angle_b;
    n = vec3_scale(n, 1.0 / twice_area);
    sum[v[0]] = vec3_add_scaled(sum[v[0]], n, angle_a);
    sum[v[1]] = vec3_add_scaled(sum[v[1]], n, angle_b);
    sum[v[2]] = vec3_add_scaled(sum[v[2]], n, angle_c > 0.0 ? angle_c : 0.0);
}

static int compute_vertex_normals(trianglelist_shape *list)
{
    vec3 *sum;
    long i;
    if (!list->normals && start_normals(list) != 0)
        return -1;
    sum = calloc((size_t)list->vertex_count > 0 ? (size_t)list->vertex_count : 1, sizeof *sum);
    if (!sum)
        return -1;
    for (i = 0; i < list->triangle_count; i++)
        add_triangle_angles(sum, list->vertices, list->triangles[i].vertex);
    for (i = 0; i < list->vertex_count; i++)
        if (normal_is_none(list->normals[i]))
            unit_float_normal(&sum[i], list->normals[i]);
    free(sum);
    return 0;
}

/* Gives back what growing reserved beyond the counts. */
static void shrink_to_fit(trianglelist_shape *list)
{
    vec3 *vertices = rl_realloc_array(list->vertices, (size_t)list->vertex_count, sizeof *list->vertices);
    mesh_triangle *triangles = rl_realloc_array(list->triangles, (size_t)list->triangle_count,
                                                sizeof *list->triangles);
    if (vertices)
        list->vertices = vertices;
    if (triangles)
        list->triangles = triangles;
    if (list->normals) {
        float(*normals)[3] = rl_realloc_array(list->normals, (size_t)list->vertex_count, sizeof *list->normals);
        if (normals)
            list->normals = normals;
    }
    list->vertex_capacity = (int)list->vertex_count;
    list->triangle_capacity = (int)list->triangle_count;
}

/* Degenerate triangles out, unused vertices out, normals for a smooth list
 * (none kept for a flat one), arrays trimmed. */
/* A flat list keeps no normals: the vertices that differed only by the
 * file's normals (a PLY written corner by corner with each facet's normal)
 * become one, as if the file had given none. The positions stay in the
 * order they first appear. 0, or -1 when out of memory. */
static int merge_by_position(trianglelist_shape *list)
{
    long count = list->vertex_count, i;
    uint32_t *renumber = rl_malloc_array((size_t)count, sizeof *renumber);
    int k;
    if (!renumber)
        return -1;
    free(list->normals);
    list->normals = NULL;
    list->vertex_count = 0; /* the table starts empty */
    if (resize_table(list, count) != 0) {
        list->vertex_count = count;
        free(renumber);
        return -1;
    }
    for (i = 0; i < count; i++) {
        vec3 p = list->vertices[i];
        uint64_t h = vertex_hash(p, no_normal);
        size_t slot = find_slot(list, h, p, no_normal);
        if (list->table.slots[slot] == VERTEX_ENTRY_EMPTY) {
            list->vertices[list->vertex_count] = p; /* (never ahead of i) */
            list->table.slots[slot] = entry_make(h, list->vertex_count++);
        }
        renumber[i] = (uint32_t)entry_index(list->table.slots[slot]);
    }
    for (i = 0; i < list->triangle_count; i++)
        for (k = 0; k < 3; k++)
            list->triangles[i].vertex[k] = renumber[list->triangles[i].vertex[k]];
    free(renumber);
    return 0;
}

static void free_table(trianglelist_shape *list)
{
    free(list->table.slots);
    free(list->table.recent);
    memset(&list->table, 0, sizeof list->table);
}

/* Degenerate triangles out, unused vertices out, normals for a smooth list
 * (none kept for a flat one), arrays trimmed. */
static int finish_mesh(trianglelist_shape *list, rl_error *err)
{
    int status = 0;
    free_table(list);
    list->degenerate_count = drop_degenerate(list);
    if (list->normals && (!list->smooth || list->triangle_count == 0)) {
        status = merge_by_position(list);
        free_table(list);
    }
    if (status != 0 || drop_unused_vertices(list) != 0 ||
        (list->smooth && list->triangle_count > 0 && compute_vertex_normals(list) != 0)) {
        rl_error_set(err, list->base.loc, "out of memory preparing a trianglelist of %ld triangles",
                     list->triangle_count);
        return -1;
    }
    shrink_to_fit(list);
    return 0;
}

/* ---- the shape's methods ----------------------------------------------- */

static int trianglelist_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    trianglelist_shape *list = as_list(o);
    if (list->prepared)
        return list->triangle_count > 0 ? 0 : 1;
    list->prepared = 1;
    if (finish_mesh(list, err) != 0)
        return -1;
    if (list->triangle_count > 0 && build_hierarchy(list, err) != 0)
        return -1;
    if (list->triangle_count == 0)
        return 1; /* the world warns that the whole list is left out */
    if (list->degenerate_count > 0)
        rl_warn(diag, o->loc, "%ld degenerate triangle%s left out of the trianglelist", list->degenerate_count,
                list->degenerate_count == 1 ? "" : "s");
    return 0;
}

typedef struct mesh_search {
    watertight_ray triangle_ray;
    bvh_pair_ray box_ray;
    double tmin, nearest;
    long triangle;
    double u, v;
} mesh_search;

/* Does the ray meet the root's box? (Both searches: false ends them.) */
static int mesh_search_init(mesh_search *s, const trianglelist_shape *list, const object *o, const ray *r,
                            double tmin, double tmax, double *entry)
{
    ray local = ray_to_local(o, r);
    bvh_ray box_ray;
    if (list->node_count == 0 || watertight_ray_init(&s->triangle_ray, &local) != 0)
        return 0;
    bvh_ray_init(&box_ray, &local);
    s->tmin = tmin;
    s->nearest = tmax;
    s->triangle = -1;
    if (!bvh_ray_hits_bounds(&box_ray, (const double(*)[3])list->root.bounds, tmin, tmax, entry))
        return 0;
    bvh_pair_ray_init(&s->box_ray, &box_ray);
    return 1;
}

static int search_leaf(const trianglelist_shape *list, bvh_child leaf, mesh_search *s)
{
    uint32_t i;
    int found = 0;
    for (i = leaf.first; i < leaf.first + leaf.count; i++) {
        double t, u, v;
        if (watertight_ray_hit(&s->triangle_ray, mesh_corner(list, i, 0), mesh_corner(list, i, 1),
                               mesh_corner(list, i, 2), s->tmin, s->nearest, &t, &u, &v)) {
            s->nearest = t;
            s->triangle = (long)i;
            s->u = u;
            s->v = v;
            found = 1;
        }
    }
    return found;
}

/* Near child first (by entry distance), skipping any subtree that starts
 * beyond the nearest hit found so far. Of triangles hit at the same
 * distance the first one met wins, so this order is kept exactly. */
static void search_hierarchy(const trianglelist_shape *list, mesh_search *s, double entry)
{
    const bvh_pair_ray box_ray = s->box_ray; /* a local copy stays in registers */
    bvh_pending_child stack[BVH_STACK_SIZE];
    bvh_child at = list->root.child;
    int top = 0;
    for (;;) {
        if (entry <= s->nearest) {
            if (at.count > 0) {
                search_leaf(list, at, s);
            } else {
                const bvh_float_pair_node *n = &list->pairs[at.first];
                double entry0, entry1;
                int hit0 = bvh_pair_hits_float_child(&box_ray, &n->bounds[0][0][0], 0, s->tmin, s->nearest, &entry0);
                int hit1 = bvh_pair_hits_float_child(&box_ray, &n->bounds[0][0][0], 1, s->tmin, s->nearest, &entry1);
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

/* Stops at the first triangle hit, in no particular order (children are
 * passed over as the nearest search passes them over before its first hit). */
static void search_any(const trianglelist_shape *list, mesh_search *s)
{
    const bvh_pair_ray box_ray = s->box_ray; /* a local copy stays in registers */
    bvh_child stack[BVH_STACK_SIZE];
    bvh_child at = list->root.child;
    int top = 0;
    for (;;) {
        if (at.count > 0) {
            if (search_leaf(list, at, s))
                return;
        } else {
            const bvh_float_pair_node *n = &list->pairs[at.first];
            double entry0, entry1;
            int hit0 = bvh_pair_hits_float_child(&box_ray, &n->bounds[0][0][0], 0, s->tmin, s->nearest, &entry0) &&
                       entry0 <= s->nearest;
            int hit1 = bvh_pair_hits_float_child(&box_ray, &n->bounds[0][0][0], 1, s->tmin, s->nearest, &entry1) &&
                       entry1 <= s->nearest;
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

static int mesh_hit(const object *o, const mesh_search *s, hit *out)
{
    if (s->triangle < 0)
        return 0;
    out->t = s->nearest;
    out->object = o;
    out->part = (int)s->triangle;
    out->u = s->u;
    out->v = s->v;
    out->flipped = 0;
    return 1;
}

static int trianglelist_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const trianglelist_shape *list = as_const_list(o);
    mesh_search s;
    double entry;
    (void)ctx;
    if (!mesh_search_init(&s, list, o, r, tmin, tmax, &entry))
        return 0;
    search_hierarchy(list, &s, entry);
    return mesh_hit(o, &s, out);
}

static int trianglelist_any_hit(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const trianglelist_shape *list = as_const_list(o);
    mesh_search s;
    double entry;
    (void)ctx;
    if (!mesh_search_init(&s, list, o, r, tmin, tmax, &entry) || entry > tmax)
        return 0;
    search_any(list, &s);
    return mesh_hit(o, &s, out);
}

static vec3 trianglelist_surface_point(const object *o, const hit *h, const ray *r)
{
    const trianglelist_shape *list = as_const_list(o);
    (void)r;
    return point_to_world(o, triangle_barycentric_point(mesh_corner(list, h->part, 0), mesh_corner(list, h->part, 1),
                                                        mesh_corner(list, h->part, 2), h->u, h->v));
}

/* A corner's normal facing the same side as the triangle's normal g (the
 * file's normals and the winding need not agree); g where it has none. */
static vec3 corner_normal(const trianglelist_shape *list, uint32_t vertex, vec3 g)
{
    const float *n = list->normals[vertex];
    vec3 v = vec3_make(n[0], n[1], n[2]);
    if (normal_is_none(n))
        return g;
    return vec3_dot(v, g) < 0.0 ? vec3_neg(v) : v;
}

/* `smooth`: the corners' normals weighted by the hit's barycentrics (Phong
 * 1975). The result is on the triangle's side (it faces where the
 * triangle's normal does), so the side a ray meets is the triangle's. */
static vec3 interpolated_normal(const trianglelist_shape *list, const hit *h, vec3 g)
{
    const uint32_t *v = list->triangles[h->part].vertex;
    vec3 n = vec3_scale(corner_normal(list, v[0], g), 1.0 - h->u - h->v);
    n = vec3_add_scaled(n, corner_normal(list, v[1], g), h->u);
    n = vec3_add_scaled(n, corner_normal(list, v[2], g), h->v);
    return vec3_dot(n, g) > 0.0 ? n : g;
}

static vec3 trianglelist_normal(const object *o, const hit *h, vec3 point)
{
    const trianglelist_shape *list = as_const_list(o);
    vec3 g = triangle_geometric_normal(mesh_corner(list, h->part, 0), mesh_corner(list, h->part, 1),
                                       mesh_corner(list, h->part, 2));
    (void)point;
    /* Flat shading unless `smooth`: 4.2.6 gives corners only. */
    if (!list->normals)
        return normal_to_world(o, g);
    return normal_to_world(o, interpolated_normal(list, h, vec3_normalize(g)));
}

static bbox built_bounds(const trianglelist_shape *list)
{
    bbox b = bbox_empty();
    long i;
    int k;
    for (i = 0; i < list->triangle_count; i++)
        for (k = 0; k < 3; k++)
            b = bbox_add_point(b, mesh_corner(list, i, k));
    return b;
}

static bbox trianglelist_bounds(const object *o)
{
    const trianglelist_shape *list = as_const_list(o);
    return bbox_transform(&o->xf, list->prepared ? list->local_bounds : built_bounds(list));
}

static void trianglelist_destroy(object *o)
{
    trianglelist_shape *list = as_list(o);
    free_table(list);
    free(list->vertices);
    free(list->normals);
    free(list->triangles);
    free(list->pairs);
    free(list);
}

const shape_ops trianglelist_ops = {
    SHAPE_TRIANGLELIST, "trianglelist", 0, trianglelist_intersect,
    NULL, /* not closed: no crossings, never in CSG */
    trianglelist_surface_point, trianglelist_normal,
    NULL, /* no inside */
    trianglelist_bounds,
    NULL, /* no children */
    trianglelist_prepare, trianglelist_destroy, trianglelist_any_hit,
    NULL /* the surface point and the normal apart */};

/* ---- building ------------------------------------------------------------ */

object *trianglelist_new(void)
{
    trianglelist_shape *list = calloc(1, sizeof *list);
    if (!list)
        return NULL;
    object_init(&list->base, &trianglelist_ops);
    list->local_bounds = bbox_empty();
    return &list->base;
}

int trianglelist_reserve(object *o, long vertices, long triangles)
{
    trianglelist_shape *list = as_list(o);
    long vertex_total = list->vertex_count + vertices, triangle_total = list->triangle_count + triangles;
    if (list->prepared || vertices < 0 || triangles < 0 || vertices > TRIANGLELIST_MAX_VERTICES ||
        triangles > TRIANGLELIST_MAX_TRIANGLES || vertex_total > TRIANGLELIST_MAX_VERTICES ||
        triangle_total > TRIANGLELIST_MAX_TRIANGLES)
        return -1;
    if (vertex_total > list->vertex_capacity && resize_vertices(list, (int)vertex_total) != 0)
        return -1;
    if (triangle_total > list->triangle_capacity) {
        mesh_triangle *grown = rl_realloc_array(list->triangles, (size_t)triangle_total, sizeof *list->triangles);
        if (!grown)
            return -1;
        list->triangles = grown;
        list->triangle_capacity = (int)triangle_total;
    }
    return resize_table(list, vertex_total);
}

/* Room in the table for `more` vertices beyond those stored. */
static int table_room(trianglelist_shape *list, long more)
{
    if ((size_t)(list->vertex_count + more) * 2 <= list->table.mask + 1 && list->table.slots)
        return 0;
    return resize_table(list, list->vertex_count + more);
}

static uint64_t *recent_slot(trianglelist_shape *list, uint64_t h)
{
    return &list->table.recent[(h >> 20) & (VERTEX_RECENT_SIZE - 1)];
}
static uint64_t recent_entry(trianglelist_shape *list, uint64_t h) { return *recent_slot(list, h); }

/* The vertex (p, n) of hash h, found or appended (the table has room). */
static long share_vertex(trianglelist_shape *list, uint64_t h, vec3 p, const float n[3])
{
    uint64_t *recent = recent_slot(list, h);
    size_t slot;
    long index;
    if (entry_holds(list, *recent, h, p, n))
        return entry_index(*recent);
    slot = find_slot(list, h, p, n);
    if (list->table.slots[slot] != VERTEX_ENTRY_EMPTY)
        index = entry_index(list->table.slots[slot]);
    else if ((index = append_vertex(list, slot, h, p, n)) < 0)
        return -1;
    *recent = entry_make(h, index);
    return index;
}

long trianglelist_vertex(object *o, vec3 position, const vec3 *normal)
{
    trianglelist_shape *list = as_list(o);
    float n[3];
    if (list->prepared || table_room(list, 1) != 0)
        return -1;
    position = canonical_vertex(position);
    unit_float_normal(normal, n);
    return share_vertex(list, vertex_hash(position, n), position, n);
}

/* A hint that the line holding p is wanted soon (GCC and clang); nothing
 * elsewhere. */
static void prefetch(const void *p)
{
#if defined(__GNUC__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

/* Triangles are shared in batches: all corners of a batch are hashed and
 * their table slots fetched before any is looked up, so that the cache
 * misses of a batch overlap instead of following one another. */
#define CORNER_BATCH 32

int trianglelist_add_triangles(object *o, const vec3 *corners, long count)
{
    trianglelist_shape *list = as_list(o);
    long start;
    if (list->prepared || count < 0 || count > TRIANGLELIST_MAX_TRIANGLES - list->triangle_count)
        return -1;
    for (start = 0; start < count; start += CORNER_BATCH) {
        long m = count - start < CORNER_BATCH ? count - start : CORNER_BATCH, i;
        vec3 p[3 * CORNER_BATCH];
        uint64_t h[3 * CORNER_BATCH];
        long index[3 * CORNER_BATCH];
        if (table_room(list, 3 * m) != 0)
            return -1;
        for (i = 0; i < 3 * m; i++) {
            p[i] = canonical_vertex(corners[3 * start + i]);
            h[i] = vertex_hash(p[i], no_normal);
            /* (a recent vertex of that tag will most likely be found there) */
            if ((recent_entry(list, h[i]) >> 32) != (h[i] >> 32))
                prefetch(&list->table.slots[(size_t)h[i] & list->table.mask]);
        }
        for (i = 0; i < 3 * m; i++)
            if ((index[i] = share_vertex(list, h[i], p[i], no_normal)) < 0)
                return -1;
        for (i = 0; i < m; i++)
            if (trianglelist_add_indexed(o, index[3 * i], index[3 * i + 1], index[3 * i + 2]) != 0)
                return -1;
    }
    return 0;
}

vec3 trianglelist_vertex_position(const object *o, long index) { return as_const_list(o)->vertices[index]; }

int trianglelist_add_indexed(object *o, long a, long b, long c)
{
    trianglelist_shape *list = as_list(o);
    mesh_triangle *t;
    if (list->prepared || list->triangle_count >= TRIANGLELIST_MAX_TRIANGLES || a < 0 || b < 0 || c < 0 ||
        a >= list->vertex_count || b >= list->vertex_count || c >= list->vertex_count)
        return -1;
    if (list->triangle_count == list->triangle_capacity) {
        int capacity = list->triangle_capacity;
        mesh_triangle *grown = rl_grow_array(list->triangles, &capacity, (int)list->triangle_count + 1,
                                             sizeof *list->triangles);
        if (!grown)
            return -1;
        list->triangles = grown;
        list->triangle_capacity = capacity;
    }
    t = &list->triangles[list->triangle_count++];
    t->vertex[0] = (uint32_t)a;
    t->vertex[1] = (uint32_t)b;
    t->vertex[2] = (uint32_t)c;
    list->total_added++;
    return 0;
}

int trianglelist_add(object *o, vec3 a, vec3 b, vec3 c)
{
    vec3 corners[3];
    corners[0] = a;
    corners[1] = b;
    corners[2] = c;
    return trianglelist_add_triangles(o, corners, 1);
}

void trianglelist_set_smooth(object *o, int smooth) { as_list(o)->smooth = smooth != 0; }
int trianglelist_is_smooth(const object *o) { return as_const_list(o)->smooth; }

/* ---- what it holds ------------------------------------------------------- */

long trianglelist_count(const object *o) { return as_const_list(o)->total_added; }
long trianglelist_kept_count(const object *o) { return as_const_list(o)->triangle_count; }
long trianglelist_degenerate_count(const object *o) { return as_const_list(o)->degenerate_count; }
long trianglelist_vertex_count(const object *o) { return as_const_list(o)->vertex_count; }
long trianglelist_node_count(const object *o) { return as_const_list(o)->node_count; }
int trianglelist_has_normals(const object *o) { return as_const_list(o)->normals != NULL; }

void trianglelist_corners(const object *o, long i, vec3 corner[3])
{
    const trianglelist_shape *list = as_const_list(o);
    int k;
    for (k = 0; k < 3; k++)
        corner[k] = mesh_corner(list, i, k);
}

vec3 trianglelist_corner_normal(const object *o, long i, int k)
{
    const trianglelist_shape *list = as_const_list(o);
    const float *n = vertex_normal(list, list->triangles[i].vertex[k]);
    return vec3_make(n[0], n[1], n[2]);
}

size_t trianglelist_memory(const object *o)
{
    const trianglelist_shape *list = as_const_list(o);
    size_t table = list->table.slots ? (list->table.mask + 1 + VERTEX_RECENT_SIZE) * sizeof *list->table.slots : 0;
    return sizeof *list + (size_t)list->vertex_capacity * sizeof *list->vertices +
           (list->normals ? (size_t)list->vertex_capacity * sizeof *list->normals : 0) +
           (size_t)list->triangle_capacity * sizeof *list->triangles + (size_t)list->pair_count * sizeof *list->pairs +
           table;
}

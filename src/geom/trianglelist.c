/* 4.2.6 Trianglelist: "trianglelists consume less memory ... and are
 * faster". The parser appends corners; prepare() shares identical vertices,
 * drops zero-area triangles and builds a compact hierarchy in object space
 * (float bounds rounded outward, double vertices), which intersect()
 * traverses with the watertight triangle test. */
#include "geom/trianglelist.h"

#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "geom/bvh.h"
#include "geom/triangle.h"
#include "util/grow.h"

/* Vertex and node indices are 32-bit to keep the budget of 64 bytes per
 * triangle; every vertex index must fit, hence the cap. */
#define TRIANGLELIST_MAX_TRIANGLES (INT_MAX / 3)

/* A triangle as written, until prepare. */
typedef struct added_triangle {
    vec3 corner[3];
} added_triangle;

typedef struct mesh_triangle {
    uint32_t vertex[3];
} mesh_triangle;

struct trianglelist_shape {
    object base;
    added_triangle *added; /* freed by prepare */
    int added_count, added_capacity;
    long total_added, degenerate_count;
    int prepared;
    vec3 *vertices;
    long vertex_count;
    mesh_triangle *triangles;
    long triangle_count;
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
static const bvh_build_options mesh_bvh_options = {8, 2.0, 1.0};

static trianglelist_shape *as_list(object *o) { return (trianglelist_shape *)o; }
static const trianglelist_shape *as_const_list(const object *o) { return (const trianglelist_shape *)o; }

static vec3 mesh_corner(const trianglelist_shape *list, long triangle, int k)
{
    return list->vertices[list->triangles[triangle].vertex[k]];
}

/* ---- vertex sharing ---------------------------------------------------- */

typedef struct vertex_table {
    uint32_t *slots; /* vertex index, or UINT32_MAX when empty */
    size_t mask;
} vertex_table;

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

static uint64_t vertex_hash(vec3 p)
{
    return mix_bits(double_bits(p.x) ^ mix_bits(double_bits(p.y) ^ mix_bits(double_bits(p.z))));
}

/* -0 and +0 are one point: stored as +0 so that they share a vertex; every
 * other coordinate is compared bit for bit. */
static vec3 canonical_vertex(vec3 p)
{
    return vec3_make(p.x == 0.0 ? 0.0 : p.x, p.y == 0.0 ? 0.0 : p.y, p.z == 0.0 ? 0.0 : p.z);
}

static int same_bits(vec3 a, vec3 b)
{
    return double_bits(a.x) == double_bits(b.x) && double_bits(a.y) == double_bits(b.y) &&
           double_bits(a.z) == double_bits(b.z);
}

static int vertex_table_init(vertex_table *table, long max_vertices)
{
    size_t size = 16;
    /* (a size_t may be 32 bits: the doubling must not wrap) */
    if (max_vertices < 0 || (unsigned long)max_vertices > SIZE_MAX / 4 / sizeof *table->slots)
        return -1;
    while (size < (size_t)max_vertices * 2) /* load factor at most 1/2 */
        size *= 2;
    table->slots = rl_malloc_array(size, sizeof *table->slots);
    if (!table->slots)
        return -1;
    memset(table->slots, 0xff, size * sizeof *table->slots);
    table->mask = size - 1;
    return 0;
}

/* The index of p in list->vertices, appending it when new; -1 when out of
 * memory. Linear probing. */
static long share_vertex(trianglelist_shape *list, vertex_table *table, int *vertex_capacity, vec3 p)
{
    size_t slot;
    p = canonical_vertex(p);
    for (slot = (size_t)vertex_hash(p) & table->mask;; slot = (slot + 1) & table->mask) {
        uint32_t index = table->slots[slot];
        if (index == UINT32_MAX)
            break;
        if (same_bits(list->vertices[index], p))
            return (long)index;
    }
    if (list->vertex_count == *vertex_capacity) {
        vec3 *grown = rl_grow_array(list->vertices, vertex_capacity, (int)list->vertex_count + 1,
                                    sizeof *list->vertices);
        if (!grown)
            return -1;
        list->vertices = grown;
    }
    list->vertices[list->vertex_count] = p;
    table->slots[slot] = (uint32_t)list->vertex_count;
    return list->vertex_count++;
}

/* Fills vertices and triangles from the kept (non-degenerate) triangles. */
static int share_vertices(trianglelist_shape *list, long kept, rl_error *err)
{
    vertex_table table;
    int vertex_capacity = 0, i, k;
    vec3 *shrunk;
    list->triangles = rl_malloc_array((size_t)kept, sizeof *list->triangles);
    if (!list->triangles || vertex_table_init(&table, kept * 3) != 0) {
        rl_error_set(err, list->base.loc, "out of memory preparing a trianglelist of %ld triangles", kept);
        return -1;
    }
    for (i = 0; i < list->added_count; i++) {
        const added_triangle *a = &list->added[i];
        mesh_triangle *m = &list->triangles[list->triangle_count];
        if (triangle_is_degenerate(a->corner[0], a->corner[1], a->corner[2]))
            continue;
        for (k = 0; k < 3; k++) {
            long index = share_vertex(list, &table, &vertex_capacity, a->corner[k]);
            if (index < 0) {
                free(table.slots);
                rl_error_set(err, list->base.loc, "out of memory preparing a trianglelist of %ld triangles", kept);
                return -1;
            }
            m->vertex[k] = (uint32_t)index;
        }
        list->triangle_count++;
    }
    free(table.slots);
    shrunk = rl_realloc_array(list->vertices, (size_t)list->vertex_count, sizeof *list->vertices);
    if (shrunk)
        list->vertices = shrunk;
    return 0;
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

/* ---- the shape's methods ----------------------------------------------- */

static long count_degenerate(const trianglelist_shape *list)
{
    long degenerate = 0;
    int i;
    for (i = 0; i < list->added_count; i++) {
        const added_triangle *a = &list->added[i];
        degenerate += triangle_is_degenerate(a->corner[0], a->corner[1], a->corner[2]);
    }
    return degenerate;
}

static int trianglelist_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    trianglelist_shape *list = as_list(o);
    long kept;
    if (list->prepared)
        return list->triangle_count > 0 ? 0 : 1;
    list->degenerate_count = count_degenerate(list);
    kept = list->added_count - list->degenerate_count;
    list->prepared = 1;
    if (kept > 0 && share_vertices(list, kept, err) != 0)
        return -1;
    /* The corners as written are not needed any more: freeing them before
     * the hierarchy is built lowers the peak by 72 bytes per triangle. */
    free(list->added);
    list->added = NULL;
    list->added_count = list->added_capacity = 0;
    if (kept > 0 && build_hierarchy(list, err) != 0)
        return -1;
    if (kept == 0)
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
                if (hit0 && hit1) {
                    int near = entry1 < entry0 ? 1 : 0;
                    stack[top].child = n->child[1 - near];
                    stack[top++].entry = near ? entry0 : entry1;
                    at = n->child[near];
                    entry = near ? entry1 : entry0;
                    continue;
                }
                if (hit0 || hit1) {
                    at = n->child[hit0 ? 0 : 1];
                    entry = hit0 ? entry0 : entry1;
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

static vec3 trianglelist_normal(const object *o, const hit *h, vec3 point)
{
    const trianglelist_shape *list = as_const_list(o);
    (void)point;
    /* Flat shading: 4.2.6 gives corners only, no vertex normals. */
    return normal_to_world(o, triangle_geometric_normal(mesh_corner(list, h->part, 0), mesh_corner(list, h->part, 1),
                                                        mesh_corner(list, h->part, 2)));
}

static bbox added_bounds(const trianglelist_shape *list)
{
    bbox b = bbox_empty();
    int i, k;
    for (i = 0; i < list->added_count; i++)
        for (k = 0; k < 3; k++)
            b = bbox_add_point(b, list->added[i].corner[k]);
    return b;
}

static bbox trianglelist_bounds(const object *o)
{
    const trianglelist_shape *list = as_const_list(o);
    return bbox_transform(&o->xf, list->prepared ? list->local_bounds : added_bounds(list));
}

static void trianglelist_destroy(object *o)
{
    trianglelist_shape *list = as_list(o);
    free(list->added);
    free(list->vertices);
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
    trianglelist_prepare, trianglelist_destroy, trianglelist_any_hit};

object *trianglelist_new(void)
{
    trianglelist_shape *list = calloc(1, sizeof *list);
    if (!list)
        return NULL;
    object_init(&list->base, &trianglelist_ops);
    list->local_bounds = bbox_empty();
    return &list->base;
}

int trianglelist_add(object *o, vec3 a, vec3 b, vec3 c)
{
    trianglelist_shape *list = as_list(o);
    added_triangle *grown;
    if (list->prepared || list->added_count >= TRIANGLELIST_MAX_TRIANGLES)
        return -1;
    grown = rl_grow_array(list->added, &list->added_capacity, list->added_count + 1, sizeof *list->added);
    if (!grown)
        return -1;
    list->added = grown;
    list->added[list->added_count].corner[0] = a;
    list->added[list->added_count].corner[1] = b;
    list->added[list->added_count].corner[2] = c;
    list->added_count++;
    list->total_added++;
    return 0;
}

long trianglelist_count(const object *o) { return as_const_list(o)->total_added; }

long trianglelist_kept_count(const object *o)
{
    const trianglelist_shape *list = as_const_list(o);
    return list->prepared ? list->triangle_count : list->added_count;
}

long trianglelist_degenerate_count(const object *o) { return as_const_list(o)->degenerate_count; }
long trianglelist_vertex_count(const object *o) { return as_const_list(o)->vertex_count; }
long trianglelist_node_count(const object *o) { return as_const_list(o)->node_count; }

void trianglelist_corners(const object *o, long i, vec3 corner[3])
{
    const trianglelist_shape *list = as_const_list(o);
    int k;
    for (k = 0; k < 3; k++)
        corner[k] = list->prepared ? mesh_corner(list, i, k) : list->added[i].corner[k];
}

size_t trianglelist_memory(const object *o)
{
    const trianglelist_shape *list = as_const_list(o);
    return sizeof *list + (size_t)list->added_capacity * sizeof *list->added +
           (size_t)list->vertex_count * sizeof *list->vertices +
           (size_t)list->triangle_count * sizeof *list->triangles + (size_t)list->pair_count * sizeof *list->pairs;
}

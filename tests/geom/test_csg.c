/* 4.3 CSG: truth tables against the children's inside tests, cutters,
 * and/minus mixes, nesting, inversion, rays from inside, plus versus or,
 * coincident faces, bounds, prepare, deep nesting, list reuse. */
#include "geom/csg.h"

#include <stdio.h>
#include <string.h>

#include "geom/box.h"
#include "geom/cone.h"
#include "geom/cylinder.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "quadrics_support.h"

/* ---- building ---------------------------------------------------------- */

/* The objects a test made, freed together (the scene's role). */
typedef struct pool {
    object *items[2100];
    int count;
} pool;

static object *pool_add(pool *p, object *o)
{
    ck_assert_ptr_nonnull(o);
    ck_assert_int_lt(p->count, (int)(sizeof p->items / sizeof p->items[0]));
    p->items[p->count++] = o;
    return o;
}

static void pool_free(pool *p)
{
    int i;
    for (i = 0; i < p->count; i++)
        p->items[i]->ops->destroy(p->items[i]);
    p->count = 0;
}

static object *csg2(pool *p, csg_operator op, object *a, object *b, int complement_b)
{
    object *c = pool_add(p, csg_new(op));
    ck_assert_int_eq(csg_add(c, a, 0), 0);
    ck_assert_int_eq(csg_add(c, b, complement_b), 0);
    return c;
}

static object *sphere(pool *p, double x, double y, double z, double r) { return pool_add(p, sphere_new(v3(x, y, z), r)); }

static object *box(pool *p, vec3 lo, vec3 hi) { return pool_add(p, box_new(lo, hi)); }

/* ---- checking ---------------------------------------------------------- */

/* The boolean a node should have at a point, from its leaves' own inside
 * tests (not from the node's). */
static int expected_inside(const object *o, vec3 point)
{
    const csg_shape *c;
    int i, inside;
    if (o->ops != &csg_ops)
        return object_inside(o, point);
    c = (const csg_shape *)o;
    inside = c->op == CSG_AND;
    for (i = 0; i < c->child_count; i++) {
        int child = expected_inside(c->children[i].shape, point) != c->children[i].complemented;
        inside = c->op == CSG_AND ? inside && child : inside || child;
    }
    return inside != o->inverted;
}

/* The state the crossing list implies at t. */
static int state_at(const crossing_list *list, double t)
{
    int i, state = list->inside_at_start;
    for (i = 0; i < list->count && list->items[i].hit.t < t; i++)
        state = list->items[i].entering;
    return state;
}

/* Samples all along the line (it passes through the region within t = +-6),
 * away from the node's crossings: also where the node has no surface, so
 * that an AND is told from an OR. */
static void check_line_samples(const object *o, const ray *r, const crossing_list *list, const char *name, int index)
{
    int k, i;
    for (k = 0; k < 256; k++) {
        double t = -6.0 + 12.0 * (k + 0.5) / 256.0;
        int near_crossing = 0;
        for (i = 0; i < list->count; i++)
            near_crossing |= fabs(list->items[i].hit.t - t) < 1e-7;
        if (!near_crossing)
            require(state_at(list, t) == expected_inside(o, ray_at(r, t)), "%s line %d: state at t = %g", name,
                          index, t);
    }
}

/* Walks the crossing list of a line and checks, between and around the
 * crossings, that the state it implies is the boolean of the leaves; that
 * the directions alternate; that each crossing's normal faces the way the
 * ray goes; and that intersect finds the first crossing after a tmin. */
static void check_line(const object *o, const ray *r, const char *name, int index, geom_ctx *ctx)
{
    crossing_list list = {NULL, 0, 0, 0};
    int i, state;
    double far = 1e4;
    hit h;
    require(object_crossings(o, r, &list, ctx) == 0, "%s line %d: crossings failed", name, index);
    state = list.inside_at_start;
    require(state == expected_inside(o, ray_at(r, -far)), "%s line %d: inside_at_start %d", name, index, state);
    for (i = 0; i < list.count; i++) {
        const crossing *c = &list.items[i];
        vec3 p = hit_point(&c->hit, r);
        double facing = vec3_dot(hit_normal(&c->hit, p), vec3_normalize(r->direction));
        require(c->entering == !state, "%s line %d: crossing %d does not alternate", name, index, i);
        require(c->hit.object && c->hit.object->ops != &csg_ops, "%s line %d: hit names a csg", name, index);
        require(fabs(facing) < 1e-6 || (facing < 0) == c->entering,
                      "%s line %d: crossing %d (entering %d) has a normal facing %g", name, index, i, c->entering,
                      facing);
        if (i > 0)
            require(c->hit.t >= list.items[i - 1].hit.t, "%s line %d: unsorted", name, index);
        state = c->entering;
        if (i + 1 < list.count && list.items[i + 1].hit.t - c->hit.t > 1e-9) {
            double mid = 0.5 * (c->hit.t + list.items[i + 1].hit.t);
            require(state == expected_inside(o, ray_at(r, mid)), "%s line %d: state %d after crossing %d",
                          name, index, state, i);
            require(state == object_inside(o, ray_at(r, mid)), "%s line %d: node inside test", name, index);
        }
    }
    require(state == expected_inside(o, ray_at(r, far)), "%s line %d: state at the end %d", name, index, state);
    check_line_samples(o, r, &list, name, index);
    /* intersect is the first crossing after tmin (plus: any surface). */
    if (((const csg_shape *)o)->op != CSG_PLUS) {
        double tmin = list.count ? list.items[0].hit.t : 0.0;
        int found = object_intersect(o, r, tmin, INFINITY, &h, ctx);
        require(found == (list.count > 1 && list.items[1].hit.t > tmin), "%s line %d: intersect", name, index);
        if (found)
            require(h.t == list.items[1].hit.t, "%s line %d: intersect t", name, index);
    }
    free(list.items);
}

/* Lines through the region around the shapes, in every direction. */
static void check_lines(const object *o, const char *name, int count)
{
    geom_ctx ctx;
    int i;
    count = (int)test_trials(count, 200);
    geom_ctx_init(&ctx);
    for (i = 0; i < count; i++) {
        vec3 through = v3(hash_range(i, 1, -3, 3), hash_range(i, 2, -3, 3), hash_range(i, 3, -3, 3));
        ray r = ray_make(through, hash_direction(i, 4));
        check_line(o, &r, name, i, &ctx);
    }
    /* The axes through the middle, where faces and centres line up. */
    for (i = 0; i < 3; i++) {
        ray r = ray_make(v3(0.1, 0.2, 0.3), vec3_with(v3(0, 0, 0), i, 1.0));
        check_line(o, &r, name, count + i, &ctx);
    }
    ck_assert_int_eq(ctx.lists_in_use, 0);
    geom_ctx_free(&ctx);
}

/* ---- truth tables ------------------------------------------------------ */

typedef struct pair_case {
    const char *name;
    csg_operator op;
    int complement_b;
    int shapes; /* 0 spheres, 1 boxes, 2 sphere and box, 3 plane and sphere, 4 cylinder and cone */
} pair_case;

static const pair_case pair_cases[] = {
    {"spheres and", CSG_AND, 0, 0},       {"spheres or", CSG_OR, 0, 0},
    {"spheres minus", CSG_AND, 1, 0},     {"spheres plus", CSG_PLUS, 0, 0},
    {"boxes and", CSG_AND, 0, 1},         {"boxes or", CSG_OR, 0, 1},
    {"boxes minus", CSG_AND, 1, 1},       {"boxes plus", CSG_PLUS, 0, 1},
    {"sphere and box", CSG_AND, 0, 2},    {"sphere minus box", CSG_AND, 1, 2},
    {"sphere or box", CSG_OR, 0, 2},      {"plane and sphere", CSG_AND, 0, 3},
    {"plane or sphere", CSG_OR, 0, 3},    {"plane minus sphere", CSG_AND, 1, 3},
    {"cylinder and cone", CSG_AND, 0, 4}, {"cylinder minus cone", CSG_AND, 1, 4},
    {"cylinder or cone", CSG_OR, 0, 4},
};

static void make_pair(pool *p, int shapes, object **a, object **b)
{
    switch (shapes) {
    case 0:
        *a = sphere(p, -0.5, 0, 0, 1);
        *b = sphere(p, 0.5, 0.2, 0, 1);
        break;
    case 1:
        *a = box(p, v3(-1, -1, -1), v3(1, 1, 1));
        *b = box(p, v3(0, -0.5, -0.5), v3(2, 0.5, 1.5));
        break;
    case 2:
        *a = sphere(p, 0, 0, 0, 1.2);
        *b = box(p, v3(-1, -1, -1), v3(1, 1, 1));
        break;
    case 3:
        *a = pool_add(p, plane_new(v3(0, 1, 1), 0.3));
        *b = sphere(p, 0, 0, 0, 1.5);
        break;
    default:
        *a = pool_add(p, cylinder_new(v3(0, 0, -1.5), v3(0, 0, 1.5), 0.8));
        *b = pool_add(p, cone_new(v3(-2, 0, 0), v3(2, 0, 0), 1.5, 0));
        break;
    }
}

START_TEST(test_csg_truth_tables)
{
    const pair_case *c = &pair_cases[_i];
    pool p = {{NULL}, 0};
    object *a, *b, *node;
    make_pair(&p, c->shapes, &a, &b);
    node = csg2(&p, c->op, a, b, c->complement_b);
    check_lines(node, c->name, 3000);
    pool_free(&p);
}
END_TEST

/* inside_at_start and inside agree with the children on a grid. */
START_TEST(test_csg_inside_grid)
{
    const pair_case *c = &pair_cases[_i];
    pool p = {{NULL}, 0};
    object *a, *b, *node;
    int i, j, k;
    make_pair(&p, c->shapes, &a, &b);
    node = csg2(&p, c->op, a, b, c->complement_b);
    for (i = 0; i < 13; i++)
        for (j = 0; j < 13; j++)
            for (k = 0; k < 13; k++) {
                vec3 q = v3(-3 + 0.5 * i + 0.013, -3 + 0.5 * j + 0.007, -3 + 0.5 * k + 0.011);
                int ia = object_inside(a, q), ib = object_inside(b, q) != c->complement_b;
                int want = c->op == CSG_AND ? ia && ib : ia || ib;
                require(object_inside(node, q) == want, "%s: inside at (%g, %g, %g)", c->name, q.x, q.y, q.z);
            }
    pool_free(&p);
}
END_TEST

/* ---- analytic CSG results ---------------------------------------------- */

typedef struct expected_crossing {
    double t;
    int entering;
    int leaf; /* index into the test's leaves */
    vec3 normal;
} expected_crossing;

static void check_crossings(const object *o, ray r, const expected_crossing *want, int count, object *const *leaves,
                            const char *name)
{
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    int i;
    geom_ctx_init(&ctx);
    ck_assert_int_eq(object_crossings(o, &r, &list, &ctx), 0);
    ck_assert_msg(list.count == count, "%s: %d crossings, expected %d", name, list.count, count);
    for (i = 0; i < count; i++) {
        const crossing *c = &list.items[i];
        ck_assert_msg(fabs(c->hit.t - want[i].t) <= 1e-12, "%s: crossing %d at t = %.17g, expected %.17g", name, i,
                      c->hit.t, want[i].t);
        ck_assert_msg(c->entering == want[i].entering, "%s: crossing %d direction", name, i);
        ck_assert_msg(c->hit.object == leaves[want[i].leaf], "%s: crossing %d names the wrong leaf", name, i);
        ck_assert_vec3_near_msg(hit_normal(&c->hit, hit_point(&c->hit, &r)), want[i].normal, 1e-12, name);
    }
    free(list.items);
    geom_ctx_free(&ctx);
}

/* A box with two cylindrical holes: minus with several cutters. */
START_TEST(test_csg_minus_several_cutters)
{
    pool p = {{NULL}, 0};
    object *leaves[3], *node = pool_add(&p, csg_new(CSG_AND));
    leaves[0] = box(&p, v3(-2, -2, -2), v3(2, 2, 2));
    leaves[1] = pool_add(&p, cylinder_new(v3(0, 0, -3), v3(0, 0, 3), 1));   /* along z */
    leaves[2] = pool_add(&p, cylinder_new(v3(-3, 0, 0), v3(3, 0, 0), 0.5)); /* along x */
    csg_add(node, leaves[0], 0);
    csg_add(node, leaves[1], 1);
    csg_add(node, leaves[2], 1);
    {
        /* Along x at z = 0.75: through the z hole only. */
        expected_crossing want[] = {{3, 1, 0, {-1, 0, 0}}, {4, 0, 1, {1, 0, 0}}, {6, 1, 1, {-1, 0, 0}}, {7, 0, 0, {1, 0, 0}}};
        check_crossings(node, ray_make(v3(-5, 0, 0.75), v3(1, 0, 0)), want, 4, leaves, "along x");
    }
    {
        /* Along z at x = 1.5: through the x hole only. */
        expected_crossing want[] = {{3, 1, 0, {0, 0, -1}}, {4.5, 0, 2, {0, 0, 1}}, {5.5, 1, 2, {0, 0, -1}}, {7, 0, 0, {0, 0, 1}}};
        check_crossings(node, ray_make(v3(1.5, 0, -5), v3(0, 0, 1)), want, 4, leaves, "along z");
    }
    /* Down the z hole: nothing left. */
    check_crossings(node, ray_make(v3(0, 0.75, -5), v3(0, 0, 1)), NULL, 0, leaves, "down the hole");
    check_lines(node, "box with holes", 2000);
    pool_free(&p);
}
END_TEST

/* and and minus in one section: a box rounded by a sphere, hollowed by a
 * small sphere. */
START_TEST(test_csg_and_minus_mix)
{
    pool p = {{NULL}, 0};
    object *leaves[3], *node = pool_add(&p, csg_new(CSG_AND));
    leaves[0] = sphere(&p, 0, 0, 0, 1.2);
    leaves[1] = box(&p, v3(-1, -1, -1), v3(1, 1, 1));
    leaves[2] = sphere(&p, 0, 0, 0, 0.5);
    csg_add(node, leaves[0], 0);
    csg_add(node, leaves[1], 0);
    csg_add(node, leaves[2], 1);
    {
        expected_crossing want[] = {{4, 1, 1, {-1, 0, 0}}, {4.5, 0, 2, {1, 0, 0}}, {5.5, 1, 2, {-1, 0, 0}}, {6, 0, 1, {1, 0, 0}}};
        check_crossings(node, ray_make(v3(-5, 0, 0), v3(1, 0, 0)), want, 4, leaves, "through the middle");
    }
    /* Near the box's edge the sphere has rounded it away. */
    check_crossings(node, ray_make(v3(-5, 0.9, 0.9), v3(1, 0, 0)), NULL, 0, leaves, "rounded edge");
    check_lines(node, "rounded hollow box", 2000);
    pool_free(&p);
}
END_TEST

/* ((A or B) minus C) and D: three levels. */
START_TEST(test_csg_nested_three_levels)
{
    pool p = {{NULL}, 0};
    object *leaves[4], *level1, *level2, *level3;
    leaves[0] = box(&p, v3(0, 0, 0), v3(2, 1, 1));
    leaves[1] = box(&p, v3(1, 0, 0), v3(3, 1, 1));
    leaves[2] = sphere(&p, 1.5, 0.5, 0.5, 0.3);
    leaves[3] = box(&p, v3(-1, -1, -1), v3(2.5, 2, 2));
    level1 = csg2(&p, CSG_OR, leaves[0], leaves[1], 0);
    level2 = csg2(&p, CSG_AND, level1, leaves[2], 1);
    level3 = csg2(&p, CSG_AND, level2, leaves[3], 0);
    {
        expected_crossing want[] = {
            {5, 1, 0, {-1, 0, 0}}, {6.2, 0, 2, {1, 0, 0}}, {6.8, 1, 2, {-1, 0, 0}}, {7.5, 0, 3, {1, 0, 0}}};
        check_crossings(level3, ray_make(v3(-5, 0.5, 0.5), v3(1, 0, 0)), want, 4, leaves, "three levels");
    }
    check_lines(level3, "three levels", 2000);
    pool_free(&p);
}
END_TEST

/* Two crossing lists are the same: t, direction, kind of leaf and part,
 * flipped. */
static void check_same_crossings(const object *x, const object *y, const char *name)
{
    geom_ctx ctx;
    crossing_list lx = {NULL, 0, 0, 0}, ly = {NULL, 0, 0, 0};
    int i, k, lines = (int)test_trials(3000, 300);
    geom_ctx_init(&ctx);
    for (i = 0; i < lines; i++) {
        ray r = ray_make(v3(hash_range(i, 1, -2, 2), hash_range(i, 2, -2, 2), hash_range(i, 3, -2, 2)),
                         hash_direction(i, 4));
        require(object_crossings(x, &r, &lx, &ctx) == 0, "crossings");
        require(object_crossings(y, &r, &ly, &ctx) == 0, "crossings");
        require(lx.count == ly.count && lx.inside_at_start == ly.inside_at_start, "%s line %d: %d vs %d", name,
                      i, lx.count, ly.count);
        for (k = 0; k < lx.count; k++) {
            require(lx.items[k].hit.t == ly.items[k].hit.t && lx.items[k].entering == ly.items[k].entering &&
                              lx.items[k].hit.object->ops == ly.items[k].hit.object->ops &&
                              lx.items[k].hit.part == ly.items[k].hit.part &&
                              lx.items[k].hit.flipped == ly.items[k].hit.flipped,
                          "%s line %d: crossing %d differs", name, i, k);
        }
    }
    free(lx.items);
    free(ly.items);
    geom_ctx_free(&ctx);
}

/* 4.3.2: an inverted sphere in an AND is a minus. */
START_TEST(test_csg_invert_sphere)
{
    pool p = {{NULL}, 0};
    object *b = box(&p, v3(-1, -1, -1), v3(1, 1, 1));
    object *cutter = sphere(&p, 0.5, 0, 0, 0.8), *inverted = sphere(&p, 0.5, 0, 0, 0.8);
    object *minus = csg2(&p, CSG_AND, b, cutter, 1), *with_inverted = csg2(&p, CSG_AND, b, inverted, 0);
    inverted->inverted = 1;
    check_same_crossings(with_inverted, minus, "inverted sphere vs minus");
    check_lines(with_inverted, "box and inverted sphere", 2000);
    pool_free(&p);
}
END_TEST

/* An inverted plane keeps the other half-space: box and (not z <= 0) is
 * the top half, whose bottom is the plane with its normal turned down. */
START_TEST(test_csg_invert_plane)
{
    pool p = {{NULL}, 0};
    object *leaves[2], *node;
    leaves[0] = box(&p, v3(-1, -1, -1), v3(1, 1, 1));
    leaves[1] = pool_add(&p, plane_new(v3(0, 0, 1), 0));
    leaves[1]->inverted = 1;
    node = csg2(&p, CSG_AND, leaves[0], leaves[1], 0);
    {
        expected_crossing want[] = {{5, 1, 1, {0, 0, -1}}, {6, 0, 0, {0, 0, 1}}};
        check_crossings(node, ray_make(v3(0.2, 0.3, -5), v3(0, 0, 1)), want, 2, leaves, "up through the half box");
    }
    {
        expected_crossing want[] = {{4, 1, 0, {0, 0, 1}}, {5, 0, 1, {0, 0, -1}}};
        check_crossings(node, ray_make(v3(0.2, 0.3, 5), v3(0, 0, -1)), want, 2, leaves, "down through the half box");
    }
    ck_assert_msg(object_inside(node, v3(0, 0, 0.5)) && !object_inside(node, v3(0, 0, -0.5)), "half box inside");
    check_lines(node, "box and inverted plane", 2000);
    pool_free(&p);
}
END_TEST

/* An inverted CSG node: C and not (A or B) is C minus A minus B. */
START_TEST(test_csg_invert_node)
{
    pool p = {{NULL}, 0};
    object *a = sphere(&p, -0.5, 0, 0, 0.7), *b = sphere(&p, 0.6, 0.1, 0, 0.6);
    object *c = box(&p, v3(-1.5, -1, -1), v3(1.5, 1, 1));
    object *both = csg2(&p, CSG_OR, a, b, 0);
    object *with_inverted = csg2(&p, CSG_AND, c, both, 0);
    object *with_minus = pool_add(&p, csg_new(CSG_AND));
    csg_add(with_minus, c, 0);
    csg_add(with_minus, a, 1);
    csg_add(with_minus, b, 1);
    both->inverted = 1;
    check_same_crossings(with_inverted, with_minus, "inverted or vs two minus");
    check_lines(with_inverted, "box and inverted union", 2000);
    ck_assert_msg(!bbox_is_finite(object_bounds(both)), "an inverted node is unbounded");
    pool_free(&p);
}
END_TEST

/* A ray starting inside: the first crossing ahead is an exit, and
 * intersect from t = 0 finds it. */
START_TEST(test_csg_ray_from_inside)
{
    pool p = {{NULL}, 0};
    object *node = csg2(&p, CSG_OR, sphere(&p, -0.5, 0, 0, 1), sphere(&p, 0.5, 0, 0, 1), 0);
    object *cut = csg2(&p, CSG_AND, box(&p, v3(-1, -1, -1), v3(1, 1, 1)), sphere(&p, 0, 0, 0, 0.5), 1);
    geom_ctx ctx;
    hit h;
    geom_ctx_init(&ctx);
    ck_assert_msg(first_hit(node, v3(0, 0, 0), v3(1, 0, 0), &h, &ctx), "union from inside");
    ck_assert_near_msg(h.t, 1.5, 1e-15, "union from inside");
    ck_assert_msg(vec3_dot(hit_normal(&h, hit_point(&h, &(ray){v3(0, 0, 0), v3(1, 0, 0)})), v3(1, 0, 0)) > 0.99,
                  "exit normal points out");
    /* Inside the cut box's wall, looking into the cavity. */
    ck_assert_msg(first_hit(cut, v3(-0.75, 0, 0), v3(1, 0, 0), &h, &ctx), "wall from inside");
    ck_assert_near_msg(h.t, 0.25, 1e-15, "wall from inside");
    ck_assert_msg(h.object->ops == &sphere_ops && h.flipped, "the cavity's surface, flipped");
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* 4.3.1.4: plus keeps the inner surfaces, or removes them. */
START_TEST(test_csg_plus_keeps_inner_surfaces)
{
    pool p = {{NULL}, 0};
    object *a = sphere(&p, -0.5, 0, 0, 1), *b = sphere(&p, 0.5, 0, 0, 1);
    object *plus = csg2(&p, CSG_PLUS, a, b, 0), *or = csg2(&p, CSG_OR, a, b, 0);
    const double expected_plus[] = {3.5, 4.5, 5.5, 6.5}, expected_or[] = {3.5, 6.5};
    ray r = ray_make(v3(-5, 0, 0), v3(1, 0, 0));
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    double tmin = 0;
    hit h;
    int n = 0;
    geom_ctx_init(&ctx);
    while (object_intersect(plus, &r, tmin, INFINITY, &h, &ctx)) {
        ck_assert_int_lt(n, 4);
        ck_assert_near_msg(h.t, expected_plus[n], 1e-15, "plus");
        tmin = h.t;
        n++;
    }
    ck_assert_int_eq(n, 4);
    for (n = 0, tmin = 0; object_intersect(or, &r, tmin, INFINITY, &h, &ctx); n++) {
        ck_assert_int_lt(n, 2);
        ck_assert_near_msg(h.t, expected_or[n], 1e-15, "or");
        tmin = h.t;
    }
    ck_assert_int_eq(n, 2);
    /* As a solid (in another CSG) plus is the union. */
    ck_assert_int_eq(object_crossings(plus, &r, &list, &ctx), 0);
    ck_assert_int_eq(list.count, 2);
    free(list.items);
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* Coincident faces (docs/geometry.md, "Ties"): crossings at the same t are
 * applied together. */
START_TEST(test_csg_coincident_faces)
{
    pool p = {{NULL}, 0};
    object *leaves[4];
    ray r = ray_make(v3(-5, 0.5, 0.5), v3(1, 0, 0));
    leaves[0] = box(&p, v3(0, 0, 0), v3(1, 1, 1));
    leaves[1] = box(&p, v3(1, 0, 0), v3(2, 1, 1));
    leaves[2] = box(&p, v3(0, 0, 0), v3(2, 1, 1));
    leaves[3] = box(&p, v3(1, 0, 0), v3(3, 1, 1));
    {
        /* Touching boxes: one box under or, nothing under and. */
        expected_crossing want[] = {{5, 1, 0, {-1, 0, 0}}, {7, 0, 1, {1, 0, 0}}};
        check_crossings(csg2(&p, CSG_OR, leaves[0], leaves[1], 0), r, want, 2, leaves, "or of touching boxes");
        check_crossings(csg2(&p, CSG_AND, leaves[0], leaves[1], 0), r, NULL, 0, leaves, "and of touching boxes");
    }
    {
        /* [0,2] minus [1,2]: the shared face at x = 2 goes with the cut. */
        expected_crossing want[] = {{5, 1, 2, {-1, 0, 0}}, {6, 0, 1, {1, 0, 0}}};
        check_crossings(csg2(&p, CSG_AND, leaves[2], leaves[1], 1), r, want, 2, leaves, "minus sharing the far face");
    }
    {
        /* [0,2] minus [0,1]: the shared face at x = 0 goes with the cut. */
        expected_crossing want[] = {{6, 1, 0, {-1, 0, 0}}, {7, 0, 2, {1, 0, 0}}};
        check_crossings(csg2(&p, CSG_AND, leaves[2], leaves[0], 1), r, want, 2, leaves, "minus sharing the near face");
    }
    {
        /* [0,2] and [1,3], entering together with a shared face elsewhere:
         * the first child names the surface on a tie. */
        expected_crossing want[] = {{5, 1, 2, {-1, 0, 0}}, {6, 0, 0, {1, 0, 0}}};
        check_crossings(csg2(&p, CSG_AND, leaves[2], leaves[0], 0), r, want, 2, leaves, "and sharing the near face");
        (void)leaves[3];
    }
    pool_free(&p);
}
END_TEST

START_TEST(test_csg_bounds)
{
    pool p = {{NULL}, 0};
    object *s = sphere(&p, 1, 2, 3, 1), *pl = pool_add(&p, plane_new(v3(0, 0, 1), 0));
    object *b = box(&p, v3(-1, -1, -1), v3(1, 1, 1)), *far = box(&p, v3(5, 5, 5), v3(6, 6, 6));
    bbox bb;
    bb = object_bounds(csg2(&p, CSG_AND, pl, s, 0));
    ck_assert_msg(bbox_is_finite(bb), "plane and sphere is bounded");
    ck_assert_vec3_near(bb.lo, 0, 1, 2, 1e-14);
    ck_assert_vec3_near(bb.hi, 2, 3, 4, 1e-14);
    ck_assert_msg(!bbox_is_finite(object_bounds(csg2(&p, CSG_OR, s, pl, 0))), "sphere or plane is unbounded");
    ck_assert_msg(!bbox_is_finite(object_bounds(csg2(&p, CSG_PLUS, s, pl, 0))), "sphere plus plane is unbounded");
    bb = object_bounds(csg2(&p, CSG_AND, b, s, 1));
    ck_assert_vec3_near(bb.lo, -1, -1, -1, 0);
    ck_assert_vec3_near(bb.hi, 1, 1, 1, 0);
    bb = object_bounds(csg2(&p, CSG_OR, b, far, 0));
    ck_assert_vec3_near(bb.lo, -1, -1, -1, 0);
    ck_assert_vec3_near(bb.hi, 6, 6, 6, 0);
    ck_assert_msg(bbox_is_empty(object_bounds(csg2(&p, CSG_AND, b, far, 0))), "disjoint and is empty");
    pool_free(&p);
}
END_TEST

/* ---- prepare ----------------------------------------------------------- */

typedef struct warnings {
    int count;
    int line;
    char last[256];
} warnings;

static void record_warning(void *user, srcloc loc, const char *message)
{
    warnings *w = user;
    w->count++;
    w->line = loc.line;
    snprintf(w->last, sizeof w->last, "%s", message);
}

START_TEST(test_csg_prepare_degenerate_children)
{
    pool p = {{NULL}, 0};
    warnings w = {0, 0, ""};
    rl_diagnostics diag;
    rl_error err;
    object *flat = pool_add(&p, cylinder_new(v3(0, 0, 0), v3(0, 0, 0), 1));
    object *point = pool_add(&p, cone_new(v3(0, 0, 0), v3(0, 0, 1), 0, 0));
    object *s = sphere(&p, 0, 0, 0, 1), *node;
    geom_ctx ctx;
    hit h;
    memset(&diag, 0, sizeof diag);
    diag.warning = record_warning;
    diag.user = &w;
    flat->loc = srcloc_make("scene.rl", 12, 5);
    geom_ctx_init(&ctx);
    /* or: the degenerate child is left out, the rest stays. */
    node = csg2(&p, CSG_OR, s, flat, 0);
    ck_assert_int_eq(node->ops->prepare(node, &diag, &err), 0);
    ck_assert_int_eq(((csg_shape *)node)->child_count, 1);
    ck_assert_int_eq(w.count, 1);
    ck_assert_int_eq(w.line, 12);
    ck_assert_str_eq(w.last, "degenerate cylinder left out of the csg");
    ck_assert_msg(first_hit(node, v3(-5, 0, 0), v3(1, 0, 0), &h, &ctx) && h.t == 4.0, "the sphere remains");
    /* minus: a degenerate cutter cuts nothing. */
    node = csg2(&p, CSG_AND, s, point, 1);
    ck_assert_int_eq(node->ops->prepare(node, &diag, &err), 0);
    ck_assert_int_eq(((csg_shape *)node)->child_count, 1);
    /* and: a degenerate operand empties the node. */
    node = csg2(&p, CSG_AND, s, point, 0);
    ck_assert_int_eq(node->ops->prepare(node, &diag, &err), 1);
    /* or of degenerate shapes only: nothing left. */
    node = csg2(&p, CSG_OR, flat, point, 0);
    ck_assert_int_eq(node->ops->prepare(node, &diag, &err), 1);
    /* Nested: the inner node's emptiness reaches the outer one. */
    node = csg2(&p, CSG_OR, csg2(&p, CSG_AND, s, flat, 0), s, 0);
    ck_assert_int_eq(node->ops->prepare(node, &diag, &err), 0);
    ck_assert_int_eq(((csg_shape *)node)->child_count, 1);
    ck_assert_str_eq(w.last, "degenerate csg left out of the csg");
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* ---- structure --------------------------------------------------------- */

/* 1000 nested nodes, alternately "inner and a big box" and "inner or a
 * sphere far off the ray", the innermost a sphere: the hit is the inner
 * sphere's, and the stack holds. */
START_TEST(test_csg_deep_nesting)
{
    pool p = {{NULL}, 0};
    object *inner = sphere(&p, 0, 0, 0, 1), *node = inner;
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray r = ray_make(v3(-5, 0, 0), v3(1, 0, 0));
    hit h;
    int i;
    for (i = 0; i < 1000; i++) {
        if (i % 2)
            node = csg2(&p, CSG_AND, node, box(&p, v3(-2, -2, -2), v3(2, 2, 2)), 0);
        else
            node = csg2(&p, CSG_OR, node, sphere(&p, 0, 0, 10 + i, 0.5), 0);
    }
    geom_ctx_init(&ctx);
    ck_assert_msg(node->ops->prepare(node, NULL, NULL) == 0, "prepare");
    ck_assert_msg(first_hit(node, v3(-5, 0, 0), v3(1, 0, 0), &h, &ctx), "deep hit");
    ck_assert_msg(h.object == inner && h.t == 4.0, "deep hit is the inner sphere's at t = 4 (t = %g)", h.t);
    ck_assert_int_eq(object_crossings(node, &r, &list, &ctx), 0);
    ck_assert_int_eq(list.count, 2);
    ck_assert_msg(list.items[1].hit.t == 6.0 && !list.items[1].entering, "deep exit");
    ck_assert_int_eq(ctx.lists_in_use, 0);
    free(list.items);
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* docs/geometry.md, "CSG (4.3)":
 * After the first rays the lists on the stack are reused, so no
 * memory is allocated per ray. */
START_TEST(test_csg_reuses_lists)
{
    pool p = {{NULL}, 0};
    object *node = csg2(&p, CSG_AND, csg2(&p, CSG_OR, sphere(&p, -0.5, 0, 0, 1), sphere(&p, 0.5, 0, 0, 1), 0),
                        box(&p, v3(-1, -1, -1), v3(1, 1, 1)), 1);
    geom_ctx ctx;
    hit h;
    int i, lists = 0, capacity = 0, k;
    geom_ctx_init(&ctx);
    for (i = 0; i < 2000; i++) {
        ray r = ray_make(v3(-5, hash_range(i, 1, -1, 1), hash_range(i, 2, -1, 1)), v3(1, 0, 0));
        object_intersect(node, &r, 0, INFINITY, &h, &ctx);
        if (i == 99) {
            lists = ctx.list_count;
            for (k = 0; k < ctx.list_count; k++)
                capacity += ctx.lists[k]->capacity;
        }
    }
    ck_assert_int_eq(ctx.list_count, lists);
    for (k = 0; k < ctx.list_count; k++)
        capacity -= ctx.lists[k]->capacity;
    ck_assert_int_eq(capacity, 0);
    ck_assert_int_eq(ctx.lists_in_use, 0);
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* A transform at the end of a CSG section moves every child (4.3). */
START_TEST(test_csg_transform_children)
{
    pool p = {{NULL}, 0};
    object *a = sphere(&p, 0, 0, 0, 1), *b = box(&p, v3(-0.5, -0.5, -0.5), v3(0.5, 0.5, 0.5));
    object *node = csg2(&p, CSG_AND, a, b, 1);
    xform x = xform_scale_rotate_move(v3(2, 2, 2), v3(0, 0, 90), v3(0, 0, 10));
    geom_ctx ctx;
    hit h;
    geom_ctx_init(&ctx);
    object_apply_transform(node, &x);
    /* Sphere radius 2 at (0, 0, 10) minus a cube of half side 1. */
    ck_assert_msg(first_hit(node, v3(0, -5, 10), v3(0, 1, 0), &h, &ctx) && fabs(h.t - 3) < 1e-14, "sphere side");
    ck_assert_msg(first_hit(node, v3(0, -1.5, 10), v3(0, 1, 0), &h, &ctx) && fabs(h.t - 0.5) < 1e-14, "cube side");
    ck_assert_msg(h.object == b && h.flipped, "cube side is the cut's surface");
    ck_assert_vec3_near(hit_normal(&h, hit_point(&h, &(ray){v3(0, -1.5, 10), v3(0, 1, 0)})), 0, 1, 0, 1e-14);
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

/* The node's own normal and surface_point pass a leaf's hit on. */
START_TEST(test_csg_delegates_to_leaves)
{
    pool p = {{NULL}, 0};
    object *s = sphere(&p, 0, 0, 0, 1), *node = csg2(&p, CSG_OR, s, sphere(&p, 3, 0, 0, 1), 0);
    ray r = ray_make(v3(-5, 0, 0), v3(1, 0, 0));
    hit h;
    geom_ctx ctx;
    geom_ctx_init(&ctx);
    ck_assert(object_intersect(node, &r, 0, INFINITY, &h, &ctx));
    ck_assert_vec3_near(node->ops->normal(node, &h, v3(-1, 0, 0)), -1, 0, 0, 1e-15);
    ck_assert_vec3_near(node->ops->surface_point(node, &h, &r), -1, 0, 0, 1e-15);
    geom_ctx_free(&ctx);
    pool_free(&p);
}
END_TEST

Suite *suite_csg(void)
{
    Suite *s = suite_create("csg");
    TCase *tc = tcase_create("csg");
    int pairs = (int)(sizeof pair_cases / sizeof pair_cases[0]);
    tcase_add_loop_test(tc, test_csg_truth_tables, 0, pairs);
    tcase_add_loop_test(tc, test_csg_inside_grid, 0, pairs);
    tcase_add_test(tc, test_csg_minus_several_cutters);
    tcase_add_test(tc, test_csg_and_minus_mix);
    tcase_add_test(tc, test_csg_nested_three_levels);
    tcase_add_test(tc, test_csg_invert_sphere);
    tcase_add_test(tc, test_csg_invert_plane);
    tcase_add_test(tc, test_csg_invert_node);
    tcase_add_test(tc, test_csg_ray_from_inside);
    tcase_add_test(tc, test_csg_plus_keeps_inner_surfaces);
    tcase_add_test(tc, test_csg_coincident_faces);
    tcase_add_test(tc, test_csg_bounds);
    tcase_add_test(tc, test_csg_prepare_degenerate_children);
    tcase_add_test(tc, test_csg_deep_nesting);
    tcase_add_test(tc, test_csg_reuses_lists);
    tcase_add_test(tc, test_csg_transform_children);
    tcase_add_test(tc, test_csg_delegates_to_leaves);
    suite_add_tcase(s, tc);
    return s;
}

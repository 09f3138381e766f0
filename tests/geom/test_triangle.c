/* 4.2.5 Triangle: analytic hits, edges and vertices, parallel and back-side
 * rays, barycentrics, normals, degenerate corners, and the watertightness
 * of shared edges (Woop et al. 2013) over a million hashed rays. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "geom/triangle.h"
#include "support.h"

/* ---- a hash-based generator: no rand(), same numbers everywhere ---------- */


static vec3 next_direction(draw *d)
{
    /* Uniform on the sphere (Archimedes: z uniform, angle uniform). */
    double z = next_range(d, -1.0, 1.0), phi = next_range(d, 0.0, 2.0 * RL_PI);
    double s = sqrt(fmax(0.0, 1.0 - z * z));
    return vec3_make(s * cos(phi), s * sin(phi), z);
}

static vec3 any_perpendicular(vec3 e, vec3 random)
{
    vec3 w = vec3_sub(random, vec3_scale(e, vec3_dot(random, e) / vec3_dot(e, e)));
    return vec3_normalize(w);
}

/* ---- analytic hits ------------------------------------------------------ */

typedef struct ray_case {
    const char *name;
    vec3 origin, direction;
    int expect_hit;
    double t, u, v;
} ray_case;

/* The triangle (0,0,0), (1,0,0), (0,1,0): u weights b = (1,0,0), v weights
 * c = (0,1,0), so the hit point is (u, v, 0). */
static const ray_case unit_cases[] = {
    {"inside from above", {0.25, 0.25, 5}, {0, 0, -1}, 1, 5.0, 0.25, 0.25},
    {"inside from below (two-sided)", {0.25, 0.25, -5}, {0, 0, 1}, 1, 5.0, 0.25, 0.25},
    {"slanted", {0.5, 0.25, 2}, {-0.25, 0, -1}, 1, 2.0, 0.0, 0.25},
    {"unnormalised direction", {0.125, 0.5, 8}, {0, 0, -4}, 1, 2.0, 0.125, 0.5},
    {"on edge a-b", {0.5, 0.0, 1}, {0, 0, -1}, 1, 1.0, 0.5, 0.0},
    {"on edge a-c", {0.0, 0.75, 1}, {0, 0, -1}, 1, 1.0, 0.0, 0.75},
    {"on edge b-c", {0.5, 0.5, 1}, {0, 0, -1}, 1, 1.0, 0.5, 0.5},
    {"at vertex a", {0, 0, 3}, {0, 0, -1}, 1, 3.0, 0.0, 0.0},
    {"at vertex b", {1, 0, 3}, {0, 0, -1}, 1, 3.0, 1.0, 0.0},
    {"at vertex c", {0, 1, 3}, {0, 0, -1}, 1, 3.0, 0.0, 1.0},
    {"outside past b-c", {0.5, 0.5000001, 1}, {0, 0, -1}, 0, 0, 0, 0},
    {"outside left of a-c", {-1e-9, 0.5, 1}, {0, 0, -1}, 0, 0, 0, 0},
    {"outside below a-b", {0.5, -1e-300, 1}, {0, 0, -1}, 0, 0, 0, 0},
    {"behind the origin", {0.25, 0.25, 5}, {0, 0, 1}, 0, 0, 0, 0},
    {"parallel, in the plane", {-1, 0.25, 0}, {1, 0, 0}, 0, 0, 0, 0},
    {"parallel, above the plane", {-1, 0.25, 1}, {1, 0, 0}, 0, 0, 0, 0},
    {"zero direction", {0.25, 0.25, 0}, {0, 0, 0}, 0, 0, 0, 0},
};

START_TEST(test_unit_triangle_hits)
{
    const ray_case *c = &unit_cases[_i];
    vec3 a = vec3_make(0, 0, 0), b = vec3_make(1, 0, 0), cc = vec3_make(0, 1, 0);
    ray r;
    double t = -1, u = -1, v = -1;
    int got;
    r.origin = c->origin;
    r.direction = c->direction;
    got = triangle_hit_watertight(a, b, cc, &r, 0.0, INFINITY, &t, &u, &v);
    ck_assert_msg(got == c->expect_hit, "'%s': hit %d, expected %d", c->name, got, c->expect_hit);
    if (c->expect_hit) {
        ck_assert_msg(fabs(t - c->t) <= 1e-15 * c->t, "'%s': t = %.17g, expected %.17g", c->name, t, c->t);
        ck_assert_msg(fabs(u - c->u) <= 1e-15 && fabs(v - c->v) <= 1e-15, "'%s': u, v = %.17g, %.17g, expected %g, %g",
                      c->name, u, v, c->u, c->v);
    }
}
END_TEST

START_TEST(test_interval_is_open)
{
    vec3 a = vec3_make(0, 0, 0), b = vec3_make(1, 0, 0), c = vec3_make(0, 1, 0);
    ray r;
    double t, u, v;
    r.origin = vec3_make(0.25, 0.25, 5);
    r.direction = vec3_make(0, 0, -1);
    ck_assert_msg(!triangle_hit_watertight(a, b, c, &r, 0.0, 5.0, &t, &u, &v), "t = tmax must miss");
    ck_assert_msg(!triangle_hit_watertight(a, b, c, &r, 5.0, 10.0, &t, &u, &v), "t = tmin must miss");
    ck_assert_msg(triangle_hit_watertight(a, b, c, &r, 4.999, 5.001, &t, &u, &v) && t == 5.0, "t inside (tmin, tmax)");
}
END_TEST

/* The barycentrics of a general triangle reproduce the hit point. */
START_TEST(test_barycentrics_reproduce_the_point)
{
    vec3 a = vec3_make(0, 0, -1), b = vec3_make(3, -2, 4), c = vec3_make(-5, -1, 3); /* 4.2.5's example */
    draw d = {1, 0};
    int i;
    for (i = 0; i < 1000; i++) {
        double wb = next_unit(&d), wc = next_unit(&d) * (1.0 - wb);
        vec3 target = triangle_barycentric_point(a, b, c, wb, wc);
        ray r;
        double t, u, v;
        r.origin = vec3_add(target, vec3_scale(next_direction(&d), 10.0));
        r.direction = vec3_sub(target, r.origin);
        ck_assert_msg(triangle_hit_watertight(a, b, c, &r, 0.0, INFINITY, &t, &u, &v), "ray %d misses", i);
        ck_assert_msg(fabs(t - 1.0) < 1e-12, "ray %d: t = %.17g, expected 1", i, t);
        ck_assert_msg(fabs(u - wb) < 1e-12 && fabs(v - wc) < 1e-12, "ray %d: u, v = %g, %g, expected %g, %g", i, u, v,
                      wb, wc);
    }
}
END_TEST

/* ---- the object: normal, surface point, bounds, transform, prepare ------ */

START_TEST(test_object_normal_and_point)
{
    object *o = triangle_new(vec3_make(0, 0, 0), vec3_make(2, 0, 0), vec3_make(0, 2, 0));
    geom_ctx ctx;
    ray r;
    hit h;
    ck_assert_ptr_nonnull(o);
    geom_ctx_init(&ctx);
    r.origin = vec3_make(0.5, 0.5, -3);
    r.direction = vec3_make(0, 0, 1);
    ck_assert(object_intersect(o, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert(h.object == o && h.t == 3.0 && h.part == 0 && !h.flipped);
    ck_assert_vec3_near(hit_normal(&h, hit_point(&h, &r)), 0, 0, 1, 0.0); /* (b - a) x (c - a) */
    ck_assert_vec3_near(hit_point(&h, &r), 0.5, 0.5, 0, 0.0);
    ck_assert_uint_eq(ctx.tests[SHAPE_TRIANGLE], 1);
    ck_assert(triangle_ops.crossings == NULL);
    ck_assert(triangle_ops.inside == NULL);
    ck_assert_int_eq(triangle_ops.closed, 0);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_default_corners_bounds)
{
    /* 4.2.5's default corners (the parser supplies them). */
    object *o = triangle_new(vec3_make(0, 0, 0), vec3_make(1, 1, 1), vec3_make(-1, 1, 1));
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, 0, 0, 0.0);
    ck_assert_vec3_near(b.hi, 1, 1, 1, 0.0);
    ck_assert_int_eq(o->ops->prepare(o, NULL, NULL), 0);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_transformed_triangle)
{
    object *o = triangle_new(vec3_make(0, 0, 0), vec3_make(1, 0, 0), vec3_make(0, 1, 0));
    xform scale = xform_scale(vec3_make(2, 2, 2)), move = xform_move(vec3_make(10, 0, 0));
    geom_ctx ctx;
    ray r;
    hit h;
    bbox b;
    geom_ctx_init(&ctx);
    object_apply_transform(o, &scale);
    object_apply_transform(o, &move); /* corners now (10,0,0), (12,0,0), (10,2,0) */
    r.origin = vec3_make(11.5, 0.25, 4);
    r.direction = vec3_make(0, 0, -2);
    ck_assert(object_intersect(o, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert_msg(fabs(h.t - 2.0) < 1e-15, "t = %.17g", h.t);
    ck_assert_vec3_near(hit_point(&h, &r), 11.5, 0.25, 0, 1e-14);
    ck_assert_vec3_near(hit_normal(&h, hit_point(&h, &r)), 0, 0, 1, 1e-15);
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 10, 0, 0, 1e-13); /* rounded outward by a few ulps */
    ck_assert_vec3_near(b.hi, 12, 2, 0, 1e-13);
    ck_assert(b.lo.x <= 10 && b.lo.y <= 0 && b.lo.z <= 0 && b.hi.x >= 12 && b.hi.y >= 2 && b.hi.z >= 0);
    r.origin = vec3_make(0.25, 0.25, 4); /* where the untransformed triangle was */
    ck_assert(!object_intersect(o, &r, 0.0, INFINITY, &h, &ctx));
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

typedef struct degenerate_case {
    const char *name;
    vec3 a, b, c;
    int degenerate;
} degenerate_case;

static const degenerate_case degenerate_cases[] = {
    {"all corners equal", {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, 1},
    {"two corners equal", {0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1},
    {"collinear", {0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 1},
    {"collinear, inexact", {0.1, 0.2, 0.3}, {0.3, 0.6, 0.9}, {0.7, 1.4, 2.1}, 1},
    {"infinite corner", {0, 0, 0}, {INFINITY, 0, 0}, {0, 1, 0}, 1},
    {"NaN corner", {0, 0, 0}, {1, 0, 0}, {0, NAN, 0}, 1},
    {"unit", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0},
    {"sliver 1e-12", {0, 0, 0}, {1, 0, 0}, {0.5, 1e-12, 0}, 0},
    {"tiny 1e-200", {0, 0, 0}, {1e-200, 0, 0}, {0, 1e-200, 0}, 0},
    {"huge 1e200", {0, 0, 0}, {1e200, 0, 0}, {0, 1e200, 0}, 0},
    {"far away, unit size", {1e6, 1e6, 1e6}, {1e6 + 1, 1e6, 1e6}, {1e6, 1e6 + 1, 1e6}, 0},
};

START_TEST(test_degenerate_triangles)
{
    const degenerate_case *c = &degenerate_cases[_i];
    object *o = triangle_new(c->a, c->b, c->c);
    int status = o->ops->prepare(o, NULL, NULL);
    ck_assert_msg(triangle_is_degenerate(c->a, c->b, c->c) == c->degenerate, "'%s': degenerate %d, expected %d",
                  c->name, !c->degenerate, c->degenerate);
    ck_assert_msg(status == c->degenerate, "'%s': prepare returned %d", c->name, status);
    o->ops->destroy(o);
}
END_TEST

/* An edge whose 2-D edge function rounds to exactly 0 although the ray
 * passes 1e-17 to one side of it: the two products q.x p.y and q.y p.x
 * round to the same double. The ray (0,0,10) -> -z shears to the identity
 * with x and y swapped, so these are the sheared coordinates (found by a
 * search with exact rational arithmetic, which also gives the signs). The
 * fallback computes the exact sign: the triangle on the ray's side is hit,
 * the neighbour across the edge is not (without it, both would be). */
START_TEST(test_exact_sign_when_an_edge_function_rounds_to_zero)
{
    vec3 p = vec3_make(3.542301210811698, 1.4030927323372038, 0);
    vec3 q = vec3_make(-5.829430241788003, -2.309016291713158, 0);
    vec3 beside = vec3_make(1.0, -3.0, 0), across = vec3_make(-1.0, 3.0, 0);
    ray r;
    double t, u, v;
    r.origin = vec3_make(0, 0, 10);
    r.direction = vec3_make(0, 0, -1);
    ck_assert_msg(p.y * q.x == p.x * q.y, "the products must round alike for this test to mean anything");
    ck_assert_msg(triangle_hit_watertight(p, q, beside, &r, 0.0, INFINITY, &t, &u, &v), "the ray's side: missed");
    ck_assert_msg(fabs(t - 10.0) < 1e-14, "t = %.17g", t);
    ck_assert_msg(v > 0.0 && v < 1e-15, "on the edge p-q, just inside: v = %.17g", v);
    ck_assert_msg(triangle_hit_watertight(q, p, beside, &r, 0.0, INFINITY, &t, &u, &v), "reversed winding: missed");
    ck_assert_msg(!triangle_hit_watertight(q, p, across, &r, 0.0, INFINITY, &t, &u, &v), "across the edge: hit");
    ck_assert_msg(!triangle_hit_watertight(across, p, q, &r, 0.0, INFINITY, &t, &u, &v), "across, rotated: hit");
}
END_TEST

/* ---- watertightness ----------------------------------------------------- */

/* Two triangles sharing the edge p-q, c on one side, d on the other, the
 * second folded by up to +-80 degrees about the edge. */
typedef struct edge_pair {
    vec3 p, q, c, d;
} edge_pair;

static const char *const pair_kinds[] = {"unit size at the origin", "unit size at 1e6", "size 1e6 at 1e6",
                                         "slivers at the origin (heights 1e-10 .. 1e-6)",
                                         "slivers at 1e6 (heights 1e-4 .. 1e-2)"};
#define PAIR_KINDS 5

/* A sliver's height relative to its edge: at 1e6 a coordinate's ulp is
 * 1e-10, so thinner slivers would not be triangles any more. Near the
 * shared edge, at a fraction s along it, the pair covers a band of width
 * about height * min(s, 1 - s); the ray, whose origin is rounded too,
 * passes the target within about 1e-14 (origin up to 50 away), so the band
 * must be wider than that or the ray rightly misses both. */
static double pair_height(draw *d, int kind, double size)
{
    if (kind == 3)
        return size * pow(10.0, next_range(d, -10, -6));
    if (kind == 4)
        return size * pow(10.0, next_range(d, -4, -2));
    return size * next_range(d, 0.05, 2.0);
}

static edge_pair make_edge_pair(draw *d, int kind)
{
    edge_pair e;
    double size = kind == 2 ? 1e6 : 1.0;
    vec3 offset = kind == 1 || kind == 2 || kind == 4 ? vec3_scale(next_direction(d), 1e6) : vec3_make(0, 0, 0);
    vec3 edge, side, up, fold;
    double theta = next_range(d, -1.4, 1.4);
    double height_c = pair_height(d, kind, size);
    double height_d = next_unit(d) < 0.5 ? pair_height(d, kind, size) : size * next_range(d, 0.05, 2.0);
    e.p = vec3_add(offset, vec3_scale(next_direction(d), size * next_unit(d)));
    edge = vec3_scale(next_direction(d), size * next_range(d, 0.1, 2.0));
    e.q = vec3_add(e.p, edge);
    side = any_perpendicular(edge, next_direction(d));
    up = vec3_normalize(vec3_cross(edge, side));
    fold = vec3_add(vec3_scale(side, -cos(theta)), vec3_scale(up, sin(theta)));
    e.c = vec3_add(vec3_add(e.p, vec3_scale(edge, next_range(d, -0.5, 1.5))), vec3_scale(side, height_c));
    e.d = vec3_add(vec3_add(e.p, vec3_scale(edge, next_range(d, -0.5, 1.5))), vec3_scale(fold, height_d));
    return e;
}

/* Does the direction see the pair as a surface crossed from one side (the
 * two triangles' projections lie on opposite sides of the edge)? Near the
 * silhouette of a fold, missing both is right, so those rays are skipped. */
static int crosses_surface(const edge_pair *e, vec3 direction)
{
    vec3 edge = vec3_sub(e->q, e->p);
    vec3 n1 = vec3_normalize(vec3_cross(edge, vec3_sub(e->c, e->p)));
    vec3 n2 = vec3_normalize(vec3_cross(vec3_sub(e->d, e->p), edge));
    double s1 = vec3_dot(n1, direction), s2 = vec3_dot(n2, direction);
    return s1 * s2 > 0.0 && fabs(s1) > 1e-3 && fabs(s2) > 1e-3;
}

/* The second triangle written in every order: the shared edge appears as
 * each of the three edges, in both directions. */
static int hit_second(const edge_pair *e, int order, const ray *r, double *t)
{
    double u, v;
    switch (order % 6) {
    case 0: return triangle_hit_watertight(e->q, e->p, e->d, r, 0.0, INFINITY, t, &u, &v);
    case 1: return triangle_hit_watertight(e->p, e->q, e->d, r, 0.0, INFINITY, t, &u, &v);
    case 2: return triangle_hit_watertight(e->d, e->q, e->p, r, 0.0, INFINITY, t, &u, &v);
    case 3: return triangle_hit_watertight(e->p, e->d, e->q, r, 0.0, INFINITY, t, &u, &v);
    case 4: return triangle_hit_watertight(e->q, e->d, e->p, r, 0.0, INFINITY, t, &u, &v);
    default: return triangle_hit_watertight(e->d, e->p, e->q, r, 0.0, INFINITY, t, &u, &v);
    }
}

START_TEST(test_shared_edges_are_watertight)
{
    const long rays = test_trials(1000000, 10000);
    draw d = {7, 0};
    long i, tested = 0, both = 0;
    for (i = 0; i < rays; i++) {
        int kind = (int)(i % PAIR_KINDS);
        edge_pair e = make_edge_pair(&d, kind);
        double s = next_range(&d, 0.01, 0.99), t1 = 0, t2 = 0, u, v;
        vec3 target = vec3_add(e.p, vec3_scale(vec3_sub(e.q, e.p), s)), direction;
        ray r;
        int hit1, hit2;
        do
            direction = next_direction(&d);
        while (!crosses_surface(&e, direction));
        r.origin = vec3_sub(target, vec3_scale(direction, next_range(&d, 0.5, 50.0) * (kind == 2 ? 1e6 : 1.0)));
        r.direction = vec3_sub(target, r.origin);
        hit1 = triangle_hit_watertight(e.p, e.q, e.c, &r, 0.0, INFINITY, &t1, &u, &v);
        hit2 = hit_second(&e, (int)(i / PAIR_KINDS), &r, &t2);
        ck_assert_msg(hit1 || hit2,
                      "ray %ld (%s) slipped between the triangles: origin (%.17g, %.17g, %.17g) direction (%.17g, "
                      "%.17g, %.17g)",
                      i, pair_kinds[kind], r.origin.x, r.origin.y, r.origin.z, r.direction.x, r.direction.y,
                      r.direction.z);
        both += hit1 && hit2;
        tested++;
    }
    ck_assert_int_eq(tested, rays);
    (void)both;
}
END_TEST

/* A closed fan of triangles around one vertex, rays aimed at the vertex
 * and near it: one of the fan's triangles is always hit. */
START_TEST(test_vertex_fans_are_watertight)
{
    draw d = {11, 0};
    int i, k, fans = (int)test_trials(100000, 1000);
    for (i = 0; i < fans; i++) {
        int n = 4 + (int)(next_unit(&d) * 6);
        vec3 centre = vec3_scale(next_direction(&d), i % 2 ? 1e6 : 1.0);
        vec3 normal = next_direction(&d), side = any_perpendicular(normal, next_direction(&d));
        vec3 other = vec3_cross(normal, side), rim[9], direction, target;
        ray r;
        int found = 0;
        /* Spokes at 2 pi (k + jitter) / n: every gap is below pi, so the
         * fan covers a disc around the centre. */
        for (k = 0; k < n; k++) {
            double angle = 2.0 * RL_PI * (k + next_range(&d, 0.0, 0.8)) / n, length = next_range(&d, 0.5, 2.0);
            rim[k] = vec3_add(centre, vec3_add(vec3_scale(side, cos(angle) * length),
                                               vec3_scale(other, sin(angle) * length)));
        }
        do
            direction = next_direction(&d);
        while (fabs(vec3_dot(direction, normal)) < 1e-3);
        target = i % 3 ? centre : vec3_add(centre, vec3_scale(side, 1e-15 * next_range(&d, -1, 1)));
        r.origin = vec3_sub(target, vec3_scale(direction, 10.0));
        r.direction = vec3_sub(target, r.origin);
        for (k = 0; k < n && !found; k++) {
            double t, u, v;
            found = triangle_hit_watertight(centre, rim[k], rim[(k + 1) % n], &r, 0.0, INFINITY, &t, &u, &v);
        }
        ck_assert_msg(found, "fan %d of %d triangles: the ray through its centre hit none", i, n);
    }
}
END_TEST

Suite *suite_triangle(void)
{
    Suite *s = suite_create("triangle");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, test_unit_triangle_hits, 0, (int)(sizeof unit_cases / sizeof unit_cases[0]));
    tcase_add_test(tc, test_interval_is_open);
    tcase_add_test(tc, test_barycentrics_reproduce_the_point);
    tcase_add_test(tc, test_object_normal_and_point);
    tcase_add_test(tc, test_default_corners_bounds);
    tcase_add_test(tc, test_transformed_triangle);
    tcase_add_loop_test(tc, test_degenerate_triangles, 0,
                        (int)(sizeof degenerate_cases / sizeof degenerate_cases[0]));
    tcase_add_test(tc, test_exact_sign_when_an_edge_function_rounds_to_zero);
    tcase_add_test(tc, test_shared_edges_are_watertight);
    tcase_add_test(tc, test_vertex_fans_are_watertight);
    suite_add_tcase(s, tc);
    return s;
}

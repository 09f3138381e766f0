/* 4.2.1 Sphere: analytic hits, normals, inside, bounds, transforms, the
 * re-projected hit point and a small sphere far away. */
#include "geom/sphere.h"

#include <float.h>
#include <string.h>

#include "quadrics_support.h"

#define S2 1.4142135623730951 /* sqrt(2) */

typedef struct sphere_case {
    vec3 centre;
    double radius;
    int transform; /* 1: scale 2 1 1, rotate 0 0 90, move 0 0 5 */
    ray_case ray;
} sphere_case;

static const sphere_case sphere_cases[] = {
    {{0, 0, 0}, 1, 0, {"along +x", {-5, 0, 0}, {1, 0, 0}, 1, 4, 6, {-1, 0, 0}, {1, 0, 0}, 0, 0}},
    {{0, 0, 3}, 2, 0, {"spec sphere along -z", {0, 0, 10}, {0, 0, -1}, 1, 5, 9, {0, 0, 1}, {0, 0, -1}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"oblique chord", {-5, 0.6, 0}, {1, 0, 0}, 1, 4.2, 5.8, {-0.8, 0.6, 0}, {0.8, 0.6, 0}, 0, 0}},
    {{1, 2, 3}, 1, 0, {"diagonal", {1 - 3, 2 - 3, 3}, {1, 1, 0}, 1, 3 - 1 / S2, 3 + 1 / S2, {-1 / S2, -1 / S2, 0},
                       {1 / S2, 1 / S2, 0}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"unnormalised direction", {-5, 0, 0}, {2, 0, 0}, 1, 2, 3, {-1, 0, 0}, {1, 0, 0}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"from inside", {0, 0, 0}, {0, 1, 0}, 1, -1, 1, {0, -1, 0}, {0, 1, 0}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"tangent", {-5, 1, 0}, {1, 0, 0}, 1, 5, 5, {0, 1, 0}, {0, 1, 0}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"misses by a hair", {-5, 1 + 1e-12, 0}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    {{0, 0, 0}, 1, 0, {"misses above", {-5, 0, 2}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    /* Under scale 2 1 1, rotate 90 about z, move 0 0 5: the ellipsoid
     * x^2 + (y/2)^2 + (z-5)^2 = 1. */
    {{0, 0, 0}, 1, 1, {"transformed along y", {0, -10, 5}, {0, 1, 0}, 1, 8, 12, {0, -1, 0}, {0, 1, 0}, 0, 0}},
    {{0, 0, 0}, 1, 1, {"transformed along x", {-10, 0, 5}, {1, 0, 0}, 1, 9, 11, {-1, 0, 0}, {1, 0, 0}, 0, 0}},
    /* Down onto (0, sqrt 2, 5 + sqrt 0.5): normal (0, 1, 2) / sqrt 5. */
    {{0, 0, 0}, 1, 1, {"transformed oblique normal", {0, S2, 15}, {0, 0, -1}, 1, 10 - 1 / S2, 10 + 1 / S2,
                       {0, 0.44721359549995793, 0.89442719099991586}, {0, 0.44721359549995793, -0.89442719099991586},
                       0, 0}},
};

static object *make_case_sphere(const sphere_case *c)
{
    object *o = sphere_new(c->centre, c->radius);
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(2, 1, 1), v3(0, 0, 90), v3(0, 0, 5)));
    return o;
}

START_TEST(test_sphere_rays)
{
    const sphere_case *c = &sphere_cases[_i];
    object *o = make_case_sphere(c);
    check_ray_case(o, &c->ray, 1e-12);
    o->ops->destroy(o);
}
END_TEST

typedef struct inside_case {
    const char *name;
    vec3 point;
    int inside;
} inside_case;

static const inside_case sphere_inside_cases[] = {
    {"centre", {1, 2, 3}, 1},
    {"just inside", {1, 2, 3 + 1.999}, 1},
    {"on the surface", {1, 2, 5}, 1},
    {"just outside", {1, 2, 5.001}, 0},
    {"far away", {100, 0, 0}, 0},
    {"diagonal inside", {1 + 1.1, 2 + 1.1, 3 + 1.1}, 1},
    {"diagonal outside", {1 + 1.2, 2 + 1.2, 3 + 1.2}, 0},
};

START_TEST(test_sphere_inside)
{
    const inside_case *c = &sphere_inside_cases[_i];
    object *o = sphere_new(v3(1, 2, 3), 2);
    ck_assert_msg(object_inside(o, c->point) == c->inside, "inside '%s'", c->name);
    o->inverted = 1;
    ck_assert_msg(object_inside(o, c->point) == !c->inside, "inverted inside '%s'", c->name);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_sphere_bounds)
{
    object *o = sphere_new(v3(1, 2, 3), 2);
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, 0, 1, 1e-14);
    ck_assert_vec3_near(b.hi, 3, 4, 5, 1e-14);
    ck_assert_msg(b.lo.x <= -1 && b.hi.z >= 5, "bounds must contain the sphere");
    /* scale 2 1 1, rotate 90 about z, move 0 0 5: x in [-2, 2] becomes y. */
    transformed(o, xform_scale_rotate_move(v3(2, 1, 1), v3(0, 0, 90), v3(0, 0, 5)));
    b = object_bounds(o);
    /* centre (1, 2, 3) -> (2, 2, 3) -> (-2, 2, 3) -> (-2, 2, 8); half
     * extents (4, 2, 2) -> (2, 4, 2). */
    ck_assert_vec3_near(b.lo, -4, -2, 6, 1e-13);
    ck_assert_vec3_near(b.hi, 0, 6, 10, 1e-13);
    /* Rotated 45 degrees about z, the stretched sphere reaches sqrt(2.5). */
    o->ops->destroy(o);
    o = transformed(sphere_new(v3(0, 0, 0), 1), xform_scale_rotate_move(v3(2, 1, 1), v3(0, 0, 45), v3(0, 0, 0)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -sqrt(2.5), -sqrt(2.5), -1, 1e-13);
    ck_assert_vec3_near(b.hi, sqrt(2.5), sqrt(2.5), 1, 1e-13);
    o->inverted = 1;
    ck_assert_msg(!bbox_is_finite(object_bounds(o)), "an inverted sphere is unbounded");
    o->ops->destroy(o);
}
END_TEST

/* The re-projected point lies on the sphere to the last few ulps, however
 * far the ray came from. */
START_TEST(test_sphere_surface_point_on_surface)
{
    object *o = sphere_new(v3(3, -2, 1), 0.75);
    geom_ctx ctx;
    int i, hits = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < 2000; i++) {
        double distance = pow(10.0, hash_range(i, 1, 0, 6));
        vec3 target = vec3_add_scaled(v3(3, -2, 1), hash_direction(i, 2), 0.7);
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 4), distance);
        hit h;
        if (!first_hit(o, origin, vec3_sub(target, origin), &h, &ctx))
            continue;
        {
            ray r = ray_make(origin, vec3_sub(target, origin));
            vec3 p = hit_point(&h, &r);
            double radius = vec3_length(vec3_sub(p, v3(3, -2, 1)));
            require(fabs(radius - 0.75) <= 4e-16 * 4, "ray %d from %g: |p - c| = %.17g", i, distance, radius);
            hits++;
        }
    }
    ck_assert_int_gt(hits, 1900);
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

/* hit_surface: the point of hit_point, bit for bit, and as the normal the
 * unit radial direction that placed it, within a few ulps of hit_normal's
 * (renormalised from the point); a flipped hit turns it around; a
 * transformed sphere keeps hit_normal's exactly. */
START_TEST(test_sphere_surface_normal_is_the_radial_direction)
{
    object *plain = sphere_new(v3(3, -2, 1), 0.75), *moved = sphere_new(v3(0, 0, 0), 1);
    geom_ctx ctx;
    int i, hits = 0;
    transformed(moved, xform_scale_rotate_move(v3(2, 1, 1), v3(0, 0, 90), v3(0, 0, 5)));
    geom_ctx_init(&ctx);
    for (i = 0; i < 2000; i++) {
        object *o = i % 4 == 3 ? moved : plain;
        vec3 centre = o == moved ? v3(0, 0, 5) : v3(3, -2, 1);
        vec3 target = vec3_add_scaled(centre, hash_direction(i, 2), 0.7);
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 4), pow(10.0, hash_range(i, 1, 0, 4)));
        vec3 p, n, q, m;
        hit h;
        ray r;
        if (!first_hit(o, origin, vec3_sub(target, origin), &h, &ctx))
            continue;
        r = ray_make(origin, vec3_sub(target, origin));
        hit_surface(&h, &r, &p, &n);
        q = hit_point(&h, &r);
        m = hit_normal(&h, q);
        require(p.x == q.x && p.y == q.y && p.z == q.z, "ray %d: the point differs from hit_point", i);
        if (o == moved)
            require(n.x == m.x && n.y == m.y && n.z == m.z, "ray %d: a transformed sphere's normal changed", i);
        else
            require(vec3_length(vec3_sub(n, m)) <= 8.0 * DBL_EPSILON && fabs(vec3_length(n) - 1.0) <= 4.0 * DBL_EPSILON &&
                        vec3_length(vec3_sub(vec3_add_scaled(centre, n, 0.75), p)) <= 1e-15 * 8,
                    "ray %d: normal (%.17g %.17g %.17g) against (%.17g %.17g %.17g)", i, n.x, n.y, n.z, m.x, m.y, m.z);
        h.flipped = 1;
        hit_surface(&h, &r, &p, &m);
        require(m.x == -n.x && m.y == -n.y && m.z == -n.z, "ray %d: a flipped hit keeps its normal", i);
        hits++;
    }
    ck_assert_int_gt(hits, 1900);
    plain->ops->destroy(plain);
    moved->ops->destroy(moved);
    geom_ctx_free(&ctx);
}
END_TEST

/* docs/geometry.md, "Hit point error and ray offsets":
 * Radius 1e-4 at distance 1e6 keeps its shape: rays just inside
 * the silhouette hit, rays just outside miss, and the chord has the
 * analytic length. The classic b^2 - 4ac loses every digit here. */
START_TEST(test_sphere_small_and_far)
{
    const double r = 1e-4, distance = 1e6;
    vec3 centre = v3(distance, 0.0, 0.0);
    object *o = sphere_new(centre, r);
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i <= 40; i++) {
        /* Offsets of the line from the centre, from 0 to 1.01 r. */
        double offset = r * (i < 40 ? i / 39.0 * 0.999999 : 1.000001);
        ray ry = ray_make(v3(0, offset, 0), v3(1, 0, 0));
        ck_assert_int_eq(object_crossings(o, &ry, &list, &ctx), 0);
        if (i < 40) {
            double half = sqrt(r * r - offset * offset);
            require(list.count == 2, "offset %.17g r: %d crossings", offset / r, list.count);
            require(fabs((list.items[1].hit.t - list.items[0].hit.t) - 2.0 * half) <= 1e-9,
                          "offset %.17g r: chord %.17g, expected %.17g", offset / r,
                          list.items[1].hit.t - list.items[0].hit.t, 2.0 * half);
            require(fabs(list.items[0].hit.t - (distance - half)) <= 1e-9, "offset %.17g r: entry", offset / r);
        } else {
            require(list.count == 0, "a line 1.000001 r from the centre must miss");
        }
    }
    /* Aimed at points of the silhouette circle from the origin. */
    for (i = 0; i < 1000; i++) {
        double angle = 2.0 * RL_PI * i / 1000.0, scale = i % 2 ? 0.99999 : 1.00001;
        vec3 target = v3(distance, r * scale * cos(angle), r * scale * sin(angle));
        ray ry = ray_make(v3(0, 0, 0), target);
        hit h;
        int found = object_intersect(o, &ry, 0.0, INFINITY, &h, &ctx);
        ck_assert_msg(found == (i % 2), "silhouette sample %d (scale %.5f): hit %d", i, scale, found);
    }
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

/* Inversion (4.3.2) through the wrappers: crossings swap direction and
 * turn the normal; inside_at_start becomes true. */
START_TEST(test_sphere_inverted_crossings)
{
    object *o = sphere_new(v3(0, 0, 0), 1);
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray r = ray_make(v3(-5, 0, 0), v3(1, 0, 0));
    hit h;
    geom_ctx_init(&ctx);
    o->inverted = 1;
    ck_assert_int_eq(object_crossings(o, &r, &list, &ctx), 0);
    ck_assert_int_eq(list.count, 2);
    ck_assert_int_eq(list.inside_at_start, 1);
    ck_assert_msg(!list.items[0].entering && list.items[1].entering, "inverted directions");
    ck_assert_msg(list.items[0].hit.flipped && list.items[1].hit.flipped, "inverted hits are flipped");
    ck_assert_vec3_near(hit_normal(&list.items[0].hit, v3(-1, 0, 0)), 1, 0, 0, 1e-15);
    ck_assert_msg(object_intersect(o, &r, 0, INFINITY, &h, &ctx) && h.flipped && h.t == 4.0, "inverted hit");
    ck_assert_uint_eq(ctx.tests[SHAPE_SPHERE], 2);
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

/* 4.8: a bounding volume that the line misses hides the sphere. */
START_TEST(test_sphere_bounding_volume)
{
    object *o = sphere_new(v3(0, 0, 0), 1);
    bounding_volume bv;
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray hits = ray_make(v3(-5, 0, 0), v3(1, 0, 0)), misses = ray_make(v3(-5, 0, 3), v3(1, 0, 0));
    hit h;
    geom_ctx_init(&ctx);
    memset(&bv, 0, sizeof bv);
    bv.kind = BOUNDING_BOX;
    bv.corner_lo = v3(-1, -1, -1);
    bv.corner_hi = v3(1, 1, 1);
    bv.xf = xform_identity();
    o->bounding = &bv;
    ck_assert_msg(object_intersect(o, &hits, 0, INFINITY, &h, &ctx) && h.t == 4.0, "bounded hit");
    ck_assert_msg(!object_intersect(o, &misses, 0, INFINITY, &h, &ctx), "bounded miss");
    ck_assert_uint_eq(ctx.tests[SHAPE_SPHERE], 1); /* the miss never reached the sphere */
    ck_assert_int_eq(object_crossings(o, &misses, &list, &ctx), 0);
    ck_assert_int_eq(list.count, 0);
    o->bounding = NULL;
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

Suite *suite_sphere(void)
{
    Suite *s = suite_create("sphere");
    TCase *tc = tcase_create("sphere");
    tcase_add_loop_test(tc, test_sphere_rays, 0, (int)(sizeof sphere_cases / sizeof sphere_cases[0]));
    tcase_add_loop_test(tc, test_sphere_inside, 0, (int)(sizeof sphere_inside_cases / sizeof sphere_inside_cases[0]));
    tcase_add_test(tc, test_sphere_bounds);
    tcase_add_test(tc, test_sphere_surface_point_on_surface);
    tcase_add_test(tc, test_sphere_surface_normal_is_the_radial_direction);
    tcase_add_test(tc, test_sphere_small_and_far);
    tcase_add_test(tc, test_sphere_inverted_crossings);
    tcase_add_test(tc, test_sphere_bounding_volume);
    suite_add_tcase(s, tc);
    return s;
}

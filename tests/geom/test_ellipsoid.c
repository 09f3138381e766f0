/* 4.2.2 Ellipsoid: axis hits, normals through the scaling's inverse
 * transpose, inside, bounds, and agreement with a scaled sphere. */
#include "geom/ellipsoid.h"

#include "geom/sphere.h"
#include "quadrics_support.h"

#define S2 1.4142135623730951

/* Centre (1, 2, 3), radii (2, 1, 0.5) unless transformed. */
typedef struct ellipsoid_case {
    int transform; /* 1: rotate 90 0 0 (y -> z, z -> -y), then move 0 0 10 */
    ray_case ray;
} ellipsoid_case;

static const ellipsoid_case ellipsoid_cases[] = {
    {0, {"along +x", {-9, 2, 3}, {1, 0, 0}, 1, 8, 12, {-1, 0, 0}, {1, 0, 0}, 0, 0}},
    {0, {"along -y", {1, 12, 3}, {0, -1, 0}, 1, 9, 11, {0, 1, 0}, {0, -1, 0}, 0, 0}},
    {0, {"along +z", {1, 2, -7}, {0, 0, 1}, 1, 9.5, 10.5, {0, 0, -1}, {0, 0, 1}, 0, 0}},
    /* Down -y onto c + (sqrt 2, sqrt 0.5, 0): normal (1, 2, 0) / sqrt 5. */
    {0, {"oblique normal", {1 + S2, 7, 3}, {0, -1, 0}, 1, 5 - 1 / S2, 5 + 1 / S2,
         {0.44721359549995793, 0.89442719099991586, 0}, {0.44721359549995793, -0.89442719099991586, 0}, 0, 0}},
    {0, {"from inside", {1, 2, 3}, {0, 0, 2}, 1, -0.25, 0.25, {0, 0, -1}, {0, 0, 1}, 0, 0}},
    {0, {"tangent", {-9, 3, 3}, {1, 0, 0}, 1, 10, 10, {0, 1, 0}, {0, 1, 0}, 0, 0}},
    {0, {"misses by a hair", {-9, 3 + 1e-12, 3}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    /* Rotated: centre (1, -3, 12), radius 2 along x, 0.5 along y, 1 along z. */
    {1, {"rotated along z", {1, -3, 0}, {0, 0, 1}, 1, 11, 13, {0, 0, -1}, {0, 0, 1}, 0, 0}},
    {1, {"rotated along y", {1, 0, 12}, {0, -1, 0}, 1, 2.5, 3.5, {0, 1, 0}, {0, -1, 0}, 0, 0}},
};

static object *make_case_ellipsoid(const ellipsoid_case *c)
{
    object *o = ellipsoid_new(v3(1, 2, 3), v3(2, 1, 0.5));
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(1, 1, 1), v3(90, 0, 0), v3(0, 0, 10)));
    return o;
}

START_TEST(test_ellipsoid_rays)
{
    const ellipsoid_case *c = &ellipsoid_cases[_i];
    object *o = make_case_ellipsoid(c);
    check_ray_case(o, &c->ray, 1e-12);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_ellipsoid_inside)
{
    object *o = ellipsoid_new(v3(1, 2, 3), v3(2, 1, 0.5));
    ck_assert_msg(object_inside(o, v3(1, 2, 3)), "centre");
    ck_assert_msg(object_inside(o, v3(2.9, 2, 3)), "along x inside");
    ck_assert_msg(!object_inside(o, v3(3.1, 2, 3)), "along x outside");
    ck_assert_msg(object_inside(o, v3(1, 2, 3.49)), "along z inside");
    ck_assert_msg(!object_inside(o, v3(1, 2, 3.51)), "along z outside");
    ck_assert_msg(!object_inside(o, v3(1, 2.9, 3.4)), "beyond the surface between y and z");
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_ellipsoid_bounds)
{
    object *o = ellipsoid_new(v3(1, 2, 3), v3(2, 1, 0.5));
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, 1, 2.5, 1e-14);
    ck_assert_vec3_near(b.hi, 3, 3, 3.5, 1e-14);
    transformed(o, xform_scale_rotate_move(v3(1, 1, 1), v3(90, 0, 0), v3(0, 0, 10)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, -3.5, 11, 1e-13);
    ck_assert_vec3_near(b.hi, 3, -2.5, 13, 1e-13);
    o->ops->destroy(o);
}
END_TEST

/* An ellipsoid is a sphere scaled by its radii and moved to its centre:
 * both must agree on every ray (t, normal, point). */
START_TEST(test_ellipsoid_matches_scaled_sphere)
{
    vec3 centre = v3(-2, 0.5, 4), radii = v3(3, 0.25, 1.5);
    object *e = ellipsoid_new(centre, radii);
    object *s = transformed(sphere_new(v3(0, 0, 0), 1), xform_scale_rotate_move(radii, v3(0, 0, 0), centre));
    geom_ctx ctx;
    int i, hits = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < 5000; i++) {
        vec3 target = vec3_add(centre, vec3_mul(hash_direction(i, 1), vec3_scale(radii, 1.1)));
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 3), 20.0);
        ray r = ray_make(origin, vec3_sub(target, origin));
        hit he, hs;
        int found_e = object_intersect(e, &r, 0, INFINITY, &he, &ctx);
        int found_s = object_intersect(s, &r, 0, INFINITY, &hs, &ctx);
        ck_assert_msg(found_e == found_s, "ray %d: ellipsoid %d, scaled sphere %d", i, found_e, found_s);
        if (found_e && found_s) {
            vec3 pe = hit_point(&he, &r), ps = hit_point(&hs, &r);
            require(rel_error(he.t, hs.t) <= 1e-12, "ray %d: t %.17g vs %.17g", i, he.t, hs.t);
            ck_assert_vec3_near_msg(pe, ps, 1e-11, "scaled sphere");
            ck_assert_vec3_near_msg(hit_normal(&he, pe), hit_normal(&hs, ps), 1e-9, "scaled sphere normal");
            hits++;
        }
    }
    ck_assert_int_gt(hits, 2000);
    e->ops->destroy(e);
    s->ops->destroy(s);
    geom_ctx_free(&ctx);
}
END_TEST

/* The re-projected point satisfies the ellipsoid's equation. */
START_TEST(test_ellipsoid_surface_point)
{
    vec3 centre = v3(5, -1, 2), radii = v3(0.5, 2, 1);
    object *o = ellipsoid_new(centre, radii);
    geom_ctx ctx;
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i < 2000; i++) {
        vec3 target = vec3_add(centre, vec3_mul(hash_direction(i, 5), vec3_scale(radii, 0.9)));
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 7), pow(10.0, hash_range(i, 9, 0, 5)));
        ray r = ray_make(origin, vec3_sub(target, origin));
        hit h;
        vec3 p, q;
        ck_assert_msg(object_intersect(o, &r, 0, INFINITY, &h, &ctx), "ray %d must hit", i);
        p = hit_point(&h, &r);
        q = vec3_sub(p, centre);
        q = v3(q.x / radii.x, q.y / radii.y, q.z / radii.z);
        ck_assert_msg(fabs(vec3_length(q) - 1.0) <= 4e-15, "ray %d: |q| - 1 = %g", i, vec3_length(q) - 1.0);
    }
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

Suite *suite_ellipsoid(void)
{
    Suite *s = suite_create("ellipsoid");
    TCase *tc = tcase_create("ellipsoid");
    tcase_add_loop_test(tc, test_ellipsoid_rays, 0, (int)(sizeof ellipsoid_cases / sizeof ellipsoid_cases[0]));
    tcase_add_test(tc, test_ellipsoid_inside);
    tcase_add_test(tc, test_ellipsoid_bounds);
    tcase_add_test(tc, test_ellipsoid_matches_scaled_sphere);
    tcase_add_test(tc, test_ellipsoid_surface_point);
    suite_add_tcase(s, tc);
    return s;
}

/* 4.2.7 Disc: hits from both sides, the rim, misses, the spec's tilted
 * disc, exact projected points, bounds, no inside. */
#include "geom/disc.h"

#include "quadrics_support.h"

typedef struct disc_case {
    const char *name;
    vec3 centre, normal;
    double radius;
    int transform; /* 1: scale 2 2 1 (radius 2 in the world) */
    vec3 origin, direction;
    int hits;
    double t;
    vec3 normal_world;
} disc_case;

#define SPEC_N {0.40824829046386302, -0.81649658092772603, 0.40824829046386302} /* (1, -2, 1) / sqrt 6 */
#define SPEC_C {2, -3, 2}

static const disc_case disc_cases[] = {
    {"default from above", {0, 0, 0}, {0, 0, 1}, 1, 0, {0.5, 0, 5}, {0, 0, -1}, 1, 5, {0, 0, 1}},
    {"default from below", {0, 0, 0}, {0, 0, 1}, 1, 0, {0.5, 0.5, -2}, {0, 0, 1}, 1, 2, {0, 0, 1}},
    {"on the rim", {0, 0, 0}, {0, 0, 1}, 1, 0, {1, 0, 5}, {0, 0, -1}, 1, 5, {0, 0, 1}},
    {"outside the rim", {0, 0, 0}, {0, 0, 1}, 1, 0, {1.0000001, 0, 5}, {0, 0, -1}, 0, 0, {0, 0, 0}},
    {"parallel", {0, 0, 0}, {0, 0, 1}, 1, 0, {-5, 0, 0}, {1, 0, 0}, 0, 0, {0, 0, 0}},
    {"behind the ray", {0, 0, 0}, {0, 0, 1}, 1, 0, {0, 0, 5}, {0, 0, 1}, 0, 0, {0, 0, 0}},
    {"oblique", {1, 1, 2}, {0, 0, 1}, 0.5, 0, {0, 0, 0}, {1, 1, 2}, 1, 1, {0, 0, 1}},
    /* The spec's disc (centre 2 -3 2, normal 1 -2 1, radius 1.5) seen
     * along its normal; (1, 1, 1) / sqrt 3 lies in its plane. */
    {"spec disc, centre", SPEC_C, {1, -2, 1}, 1.5, 0, {2 + 5 * 0.40824829046386302, -3 - 5 * 0.81649658092772603,
                                                          2 + 5 * 0.40824829046386302},
     {-0.40824829046386302, 0.81649658092772603, -0.40824829046386302}, 1, 5, SPEC_N},
    {"spec disc, 1.4 from the centre", SPEC_C, {1, -2, 1}, 1.5, 0,
     {2 + 1.4 * 0.57735026918962573 + 0.40824829046386302, -3 + 1.4 * 0.57735026918962573 - 0.81649658092772603,
      2 + 1.4 * 0.57735026918962573 + 0.40824829046386302},
     {-0.40824829046386302, 0.81649658092772603, -0.40824829046386302}, 1, 1, SPEC_N},
    {"spec disc, 1.6 from the centre", SPEC_C, {1, -2, 1}, 1.5, 0,
     {2 + 1.6 * 0.57735026918962573 + 0.40824829046386302, -3 + 1.6 * 0.57735026918962573 - 0.81649658092772603,
      2 + 1.6 * 0.57735026918962573 + 0.40824829046386302},
     {-0.40824829046386302, 0.81649658092772603, -0.40824829046386302}, 0, 0, {0, 0, 0}},
    {"scaled, inside radius 2", {0, 0, 0}, {0, 0, 1}, 1, 1, {1.9, 0, 3}, {0, 0, -1}, 1, 3, {0, 0, 1}},
    {"scaled, outside radius 2", {0, 0, 0}, {0, 0, 1}, 1, 1, {0, 2.1, 3}, {0, 0, -1}, 0, 0, {0, 0, 0}},
};

START_TEST(test_disc_rays)
{
    const disc_case *c = &disc_cases[_i];
    object *o = disc_new(c->centre, c->normal, c->radius);
    geom_ctx ctx;
    ray r = ray_make(c->origin, c->direction);
    hit h;
    int found;
    geom_ctx_init(&ctx);
    if (c->transform)
        transformed(o, xform_scale(v3(2, 2, 1)));
    found = object_intersect(o, &r, 0, INFINITY, &h, &ctx);
    ck_assert_msg(found == c->hits, "%s: hit %d", c->name, found);
    if (found) {
        vec3 p = hit_point(&h, &r);
        ck_assert_near_msg(h.t, c->t, 1e-14, c->name);
        ck_assert_vec3_near_msg(hit_normal(&h, p), c->normal_world, 1e-15, c->name);
        ck_assert_vec3_near_msg(p, ray_at(&r, c->t), 1e-14, c->name);
    }
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

/* The hit point of an axis-aligned disc has the disc's exact coordinate;
 * a tilted one is projected onto its plane. */
START_TEST(test_disc_surface_point)
{
    object *flat = disc_new(v3(0.3, -0.2, 2), v3(0, 0, -3), 1.5);
    vec3 n = vec3_normalize(v3(1, -2, 1));
    object *tilted = disc_new(v3(2, -3, 2), v3(1, -2, 1), 1.5);
    geom_ctx ctx;
    int i, hits_flat = 0, hits_tilted = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < 5000; i++) {
        vec3 target = vec3_add(v3(0.3, -0.2, 2), v3(hash_range(i, 1, -1, 1), hash_range(i, 2, -1, 1), 0));
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 3), pow(10.0, hash_range(i, 5, -2, 5)));
        ray r = ray_make(origin, vec3_sub(target, origin));
        hit h;
        if (object_intersect(flat, &r, 0, INFINITY, &h, &ctx)) {
            vec3 p = hit_point(&h, &r);
            require(p.z == 2.0, "flat ray %d: z = %.17g", i, p.z);
            hits_flat++;
        }
        target = vec3_add(v3(2, -3, 2), vec3_scale(v3(1, 1, 1), hash_range(i, 7, -0.8, 0.8)));
        r = ray_make(origin, vec3_sub(target, origin));
        if (object_intersect(tilted, &r, 0, INFINITY, &h, &ctx)) {
            vec3 p = hit_point(&h, &r);
            double residual = vec3_dot(n, vec3_sub(p, v3(2, -3, 2)));
            require(fabs(residual) <= 1e-14, "tilted ray %d: off the plane by %g", i, residual);
            hits_tilted++;
        }
    }
    ck_assert_int_gt(hits_flat, 4000);
    ck_assert_int_gt(hits_tilted, 4000);
    flat->ops->destroy(flat);
    tilted->ops->destroy(tilted);
    geom_ctx_free(&ctx);
}
END_TEST

START_TEST(test_disc_bounds)
{
    object *o = disc_new(v3(0, 0, 0), v3(0, 0, 1), 1);
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, -1, 0, 1e-15);
    ck_assert_vec3_near(b.hi, 1, 1, 0, 1e-15);
    o->ops->destroy(o);
    /* Normal (1, 0, 1) / sqrt 2: the half extent along axis i is
     * r sqrt(1 - n_i^2). */
    o = disc_new(v3(1, 2, 3), v3(1, 0, 1), 2);
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 1 - sqrt(2.0), 0, 3 - sqrt(2.0), 1e-14);
    ck_assert_vec3_near(b.hi, 1 + sqrt(2.0), 4, 3 + sqrt(2.0), 1e-14);
    /* Scaled 2 1 1 and moved: the ellipse's extents follow. */
    transformed(o, xform_scale_rotate_move(v3(2, 1, 1), v3(0, 0, 0), v3(0, 0, 10)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 2 - 2 * sqrt(2.0), 0, 13 - sqrt(2.0), 1e-13);
    ck_assert_vec3_near(b.hi, 2 + 2 * sqrt(2.0), 4, 13 + sqrt(2.0), 1e-13);
    o->ops->destroy(o);
}
END_TEST

/* 4.3: a disc has no inside; it is not closed and has no crossings. */
START_TEST(test_disc_is_flat)
{
    object *o = disc_new(v3(0, 0, 0), v3(0, 0, 1), 1);
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray r = ray_make(v3(0, 0, 5), v3(0, 0, -1));
    geom_ctx_init(&ctx);
    ck_assert_int_eq(o->ops->closed, 0);
    ck_assert_int_eq(object_inside(o, v3(0, 0, 0)), 0);
    ck_assert_int_eq(object_crossings(o, &r, &list, &ctx), 0);
    ck_assert_int_eq(list.count, 0);
    ck_assert_int_eq(o->ops->prepare(o, NULL, NULL), 0);
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

Suite *suite_disc(void)
{
    Suite *s = suite_create("disc");
    TCase *tc = tcase_create("disc");
    tcase_add_loop_test(tc, test_disc_rays, 0, (int)(sizeof disc_cases / sizeof disc_cases[0]));
    tcase_add_test(tc, test_disc_surface_point);
    tcase_add_test(tc, test_disc_bounds);
    tcase_add_test(tc, test_disc_is_flat);
    suite_add_tcase(s, tc);
    return s;
}

/* src/geom/shape.c: the stable quadratic, chords, transformed bounds, ray
 * offsets, the crossing-list stack and the wrappers' guards. */
#include "geom/shape.h"

#include <float.h>
#include <string.h>

#include "geom/box.h"
#include "geom/disc.h"
#include "geom/sphere.h"
#include "quadrics_support.h"

typedef struct quadratic_case {
    const char *name;
    double a, b, c; /* a t^2 + 2 b t + c */
    double t0, t1;
} quadratic_case;

static const quadratic_case quadratic_cases[] = {
    {"two roots", 1, -1.5, 2, 1, 2},
    {"negative a", -1, 1.5, -2, 1, 2},
    {"double root", 1, -2, 4, 2, 2},
    {"double root at 0", 1, 0, 0, 0, 0},
    {"symmetric", 4, 0, -1, -0.5, 0.5},
    /* t^2 - 2e8 t + 1: the small root 5e-9 is lost to cancellation by
     * (-b - sqrt(b^2 - ac)) / a; c / q keeps it. */
    {"cancellation", 1, -1e8, 1, 5.0000000000000001e-9, 2e8},
    {"tiny a", 1e-20, -1, 1, 0.5, 2e20},
};

START_TEST(test_quadratic_roots)
{
    const quadratic_case *q = &quadratic_cases[_i];
    double t0, t1;
    quadratic_roots(q->a, q->b, q->c, q->b * q->b - q->a * q->c, &t0, &t1);
    ck_assert_msg(fabs(t0 - q->t0) <= 4 * DBL_EPSILON * fabs(q->t0), "%s: t0 = %.17g, expected %.17g", q->name, t0,
                  q->t0);
    ck_assert_msg(fabs(t1 - q->t1) <= 4 * DBL_EPSILON * fabs(q->t1), "%s: t1 = %.17g, expected %.17g", q->name, t1,
                  q->t1);
    ck_assert_msg(t0 <= t1, "%s: roots out of order", q->name);
}
END_TEST

/* The relative accuracy of the small root is what matters for a hit next
 * to the ray origin. */
START_TEST(test_quadratic_small_root_relative)
{
    double t0, t1;
    quadratic_roots(1, -1e8, 1, 1e16 - 1, &t0, &t1);
    ck_assert_msg(fabs(t0 / 5e-9 - 1.0) < 1e-15, "small root %.17g", t0);
}
END_TEST

START_TEST(test_chord_results)
{
    object *o = sphere_new(v3(0, 0, 0), 1);
    chord c = {-1.0, 2.0, 3, 4};
    crossing_list list = {NULL, 0, 0, 1};
    hit h;
    ck_assert_msg(chord_nearest_hit(&c, o, -5, 5, &h) && h.t == -1.0 && h.part == 3 && h.object == o, "entry");
    ck_assert_msg(chord_nearest_hit(&c, o, 0, 5, &h) && h.t == 2.0 && h.part == 4 && !h.flipped, "exit");
    ck_assert_msg(!chord_nearest_hit(&c, o, 2, 5, &h), "tmin at the exit is exclusive");
    ck_assert_msg(!chord_nearest_hit(&c, o, -5, -1, &h), "tmax at the entry is exclusive");
    ck_assert_int_eq(chord_crossings(&c, o, &list), 0);
    ck_assert_int_eq(list.count, 2);
    ck_assert_int_eq(list.inside_at_start, 0);
    ck_assert_msg(list.items[0].entering && !list.items[1].entering, "directions");
    free(list.items);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_bbox_transform)
{
    xform x = xform_scale_rotate_move(v3(1, 2, 3), v3(0, 0, 90), v3(10, 0, 0));
    bbox local = bbox_make(v3(0, 0, 0), v3(1, 1, 1)), b = bbox_transform(&x, local);
    xform id = xform_identity();
    ck_assert_msg(b.lo.x <= 8 && b.lo.y <= 0 && b.lo.z <= 0 && b.hi.x >= 10 && b.hi.y >= 1 && b.hi.z >= 3,
                  "contains the transformed box");
    ck_assert_vec3_near(b.lo, 8, 0, 0, 1e-14);
    ck_assert_vec3_near(b.hi, 10, 1, 3, 1e-14);
    b = bbox_transform(&id, local);
    ck_assert_msg(b.lo.x == 0 && b.hi.z == 1, "identity is exact");
    ck_assert_msg(!bbox_is_finite(bbox_transform(&x, bbox_infinite())), "infinite stays infinite");
    ck_assert_msg(bbox_is_empty(bbox_round_outward(bbox_empty())), "empty stays empty");
}
END_TEST

/* The offset origin is on the side the ray leaves by, at least `error`
 * from the surface point along the normal. */
START_TEST(test_offset_ray_origin)
{
    vec3 p = v3(1e6, -3, 0.5), n = vec3_normalize(v3(1, 2, 2));
    double error = 1e-9;
    vec3 out = offset_ray_origin(p, n, v3(0, 0, 1), error), in = offset_ray_origin(p, n, v3(0, 0, -1), error);
    ck_assert_msg(vec3_dot(vec3_sub(out, p), n) >= error * (1 - 1e-6), "outward offset %g",
                  vec3_dot(vec3_sub(out, p), n));
    ck_assert_msg(vec3_dot(vec3_sub(in, p), n) <= -error * (1 - 1e-6), "inward offset %g",
                  vec3_dot(vec3_sub(in, p), n));
    /* A zero error still moves by an ulp, away from the surface. */
    out = offset_ray_origin(v3(0, 0, 2), v3(0, 0, 1), v3(1, 0, 1), 0.0);
    ck_assert_msg(out.z > 2.0 && out.x == 0.0 && out.y == 0.0, "ulp nudge: (%g, %g, %.17g)", out.x, out.y, out.z);
}
END_TEST

/* The stack hands lists out and takes them back last first. */
START_TEST(test_geom_ctx_lists)
{
    geom_ctx ctx;
    crossing_list *a, *b, *c;
    geom_ctx_init(&ctx);
    a = geom_ctx_acquire_list(&ctx);
    b = geom_ctx_acquire_list(&ctx);
    ck_assert_msg(a && b && a != b && ctx.lists_in_use == 2, "two lists");
    geom_ctx_release_lists(&ctx, 1);
    c = geom_ctx_acquire_list(&ctx);
    ck_assert_msg(c == b && c->count == 0, "the released list is reused, emptied");
    geom_ctx_release_lists(&ctx, 2);
    ck_assert_int_eq(ctx.lists_in_use, 0);
    ck_assert_int_eq(ctx.list_count, 2);
    geom_ctx_free(&ctx);
}
END_TEST

/* Flat shapes have no crossings and no inside through the wrappers. */
START_TEST(test_wrappers_on_flat_shapes)
{
    object *d = disc_new(v3(0, 0, 0), v3(0, 0, 1), 1);
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 1};
    ray r = ray_make(v3(0, 0, 1), v3(0, 0, -1));
    geom_ctx_init(&ctx);
    ck_assert_int_eq(object_crossings(d, &r, &list, &ctx), 0);
    ck_assert_msg(list.count == 0 && list.inside_at_start == 0, "no crossings");
    ck_assert_int_eq(object_inside(d, v3(0, 0, 0)), 0);
    free(list.items);
    geom_ctx_free(&ctx);
    d->ops->destroy(d);
}
END_TEST

/* The bound includes the shape's size: a ground sphere of radius 1e6
 * touching the origin, seen from 10 units away, has a bound of the size
 * of its centre's ulps, not of the point's. */
START_TEST(test_error_bound_includes_size)
{
    object *ground = sphere_new(v3(0, 0, -1e6), 1e6), *box = box_new(v3(-1, -1, -1), v3(1, 1, 1));
    ray r = ray_make(v3(0, -10, 1), v3(0, 1, -0.1));
    geom_ctx ctx;
    hit h;
    double e;
    geom_ctx_init(&ctx);
    ck_assert(object_intersect(ground, &r, 0, INFINITY, &h, &ctx));
    e = hit_point_error(&h, &r, hit_point(&h, &r));
    ck_assert_msg(e >= 1e6 * DBL_EPSILON && e <= 1e3 * 2e6 * DBL_EPSILON, "ground sphere bound %g", e);
    ck_assert(first_hit(box, v3(0, 0, 5), v3(0, 0, -1), &h, &ctx));
    r = ray_make(v3(0, 0, 5), v3(0, 0, -1));
    e = hit_point_error(&h, &r, hit_point(&h, &r));
    ck_assert_msg(e > 0 && e < 1e3 * DBL_EPSILON, "unit box bound %g", e);
    ground->ops->destroy(ground);
    box->ops->destroy(box);
    geom_ctx_free(&ctx);
}
END_TEST

/* 4.8: a bounding volume that fits the shape exactly (a unit sphere in the
 * sphere of radius 1 or the box from -1 to 1), moved with it by a
 * transform, never hides a hit, even on the silhouette. */
START_TEST(test_bounding_volume_never_hides_a_hit)
{
    bounding_volume bv[2];
    geom_ctx ctx;
    int k, i, hits = 0;
    geom_ctx_init(&ctx);
    memset(bv, 0, sizeof bv);
    bv[0].kind = BOUNDING_SPHERE;
    bv[0].radius = 1;
    bv[0].xf = xform_identity();
    bv[1].kind = BOUNDING_BOX;
    bv[1].corner_lo = v3(-1, -1, -1);
    bv[1].corner_hi = v3(1, 1, 1);
    bv[1].xf = xform_identity();
    for (k = 0; k < 2; k++) {
        object *bare = sphere_new(v3(0, 0, 0), 1), *bounded = sphere_new(v3(0, 0, 0), 1);
        xform x = xform_scale_rotate_move(v3(3, 0.5, 2), v3(17, 29, 41), v3(1e3, -7, 0.25));
        bounded->bounding = &bv[k];
        object_apply_transform(bare, &x);
        object_apply_transform(bounded, &x);
        for (i = 0; i < 20000; i++) {
            /* Aimed at points just inside and outside the silhouette. */
            vec3 local = vec3_scale(hash_direction(i, 1), 1.0 + hash_range(i, 2, -1e-9, 1e-9));
            vec3 target = affine_point(&bare->xf.to_world, local);
            vec3 origin = vec3_add_scaled(target, hash_direction(i, 3), 50.0);
            ray r = ray_make(origin, vec3_sub(target, origin));
            hit h1, h2;
            int found = object_intersect(bare, &r, 0, INFINITY, &h1, &ctx);
            require(found == object_intersect(bounded, &r, 0, INFINITY, &h2, &ctx),
                    "bounding %s, ray %d: the bound hides a hit", k ? "box" : "sphere", i);
            hits += found;
        }
        bounded->bounding = NULL;
        bare->ops->destroy(bare);
        bounded->ops->destroy(bounded);
    }
    ck_assert_int_gt(hits, 10000);
    geom_ctx_free(&ctx);
}
END_TEST

Suite *suite_shape(void)
{
    Suite *s = suite_create("shape");
    TCase *tc = tcase_create("shape");
    tcase_add_loop_test(tc, test_quadratic_roots, 0, (int)(sizeof quadratic_cases / sizeof quadratic_cases[0]));
    tcase_add_test(tc, test_quadratic_small_root_relative);
    tcase_add_test(tc, test_chord_results);
    tcase_add_test(tc, test_bbox_transform);
    tcase_add_test(tc, test_offset_ray_origin);
    tcase_add_test(tc, test_geom_ctx_lists);
    tcase_add_test(tc, test_wrappers_on_flat_shapes);
    tcase_add_test(tc, test_error_bound_includes_size);
    tcase_add_test(tc, test_bounding_volume_never_hides_a_hit);
    suite_add_tcase(s, tc);
    return s;
}

/* 4.2.3 Plane: hits from both sides, crossings and inside_at_start, the
 * exact projected point, inside, bounds, transforms. */
#include "geom/plane.h"

#include <float.h>
#include <string.h>

#include "quadrics_support.h"

typedef struct plane_case {
    const char *name;
    vec3 normal;
    double offset;
    int transform; /* 1: rotate 90 0 0 (normal z -> -y), move 0 3 0 */
    vec3 origin, direction;
    int hits;
    double t;
    vec3 normal_world; /* the geometric normal, whichever side is hit */
    int inside_at_start, entering;
} plane_case;

static const plane_case plane_cases[] = {
    {"default from above", {0, 0, 1}, 0, 0, {0, 0, 5}, {0, 0, -1}, 1, 5, {0, 0, 1}, 0, 1},
    {"default from below", {0, 0, 1}, 0, 0, {1, 2, -4}, {0, 0, 2}, 1, 2, {0, 0, 1}, 1, 0},
    {"default oblique", {0, 0, 1}, 0, 0, {-3, 1, 2}, {1, 1, -1}, 1, 2, {0, 0, 1}, 0, 1},
    {"parallel above", {0, 0, 1}, 0, 0, {0, 0, 1}, {1, 0, 0}, 0, 0, {0, 0, 1}, 0, 0},
    {"parallel below", {0, 0, 1}, 0, 0, {0, 0, -1}, {1, 0, 0}, 0, 0, {0, 0, 1}, 1, 0},
    {"parallel within", {0, 0, 1}, 0, 0, {0, 0, 0}, {1, 0, 0}, 0, 0, {0, 0, 1}, 1, 0},
    {"spec x = -1", {1, 0, 0}, -1, 0, {5, 0, 0}, {-1, 0, 0}, 1, 6, {1, 0, 0}, 0, 1},
    {"unnormalised normal", {0, 0, 2}, 3, 0, {0, 0, 0}, {0, 0, 1}, 1, 3, {0, 0, 1}, 1, 0},
    {"tilted", {1, 1, 0}, 0, 0, {2, 0, 0}, {-1, 0, 0}, 1, 2, {0.70710678118654746, 0.70710678118654746, 0}, 0, 1},
    {"behind the origin", {0, 0, 1}, 0, 0, {0, 0, 5}, {0, 0, 1}, 1, -5, {0, 0, 1}, 1, 0},
    /* The world plane y = 3 with normal -y: inside is y >= 3, where the ray
     * comes from. */
    {"transformed", {0, 0, 1}, 0, 1, {0, 10, 0}, {0, -1, 0}, 1, 7, {0, -1, 0}, 1, 0},
};

/* An untransformed plane's normal is cached at plane_new as the very bits
 * normal_to_world gives (the unit normal normalised again); a transformed
 * one is taken through the transform. */
START_TEST(test_plane_normal_cached_bits)
{
    static const double normals[][3] = {{1, 2, 3}, {-0.1, 7, 1e-9}, {3, 0, 0}, {1e-200, -3e-200, 2e-200}};
    int i;
    for (i = 0; i < 4; i++) {
        object *o = plane_new(v3(normals[i][0], normals[i][1], normals[i][2]), 0.5);
        const plane_shape *p = (const plane_shape *)o;
        vec3 want = vec3_normalize(p->normal), got;
        hit h;
        memset(&h, 0, sizeof h);
        h.object = o;
        got = hit_normal(&h, v3(0, 0, 0));
        ck_assert_msg(got.x == want.x && got.y == want.y && got.z == want.z, "normal %d: not normal_to_world's bits", i);
        transformed(o, xform_scale_rotate_move(v3(1, 1, 1), v3(90, 0, 0), v3(0, 3, 0)));
        want = vec3_normalize(affine_normal(&o->xf.to_local, p->normal));
        got = hit_normal(&h, v3(0, 0, 0));
        ck_assert_msg(got.x == want.x && got.y == want.y && got.z == want.z, "normal %d: not transformed", i);
        o->ops->destroy(o);
    }
}
END_TEST

START_TEST(test_plane_rays)
{
    const plane_case *c = &plane_cases[_i];
    object *o = plane_new(c->normal, c->offset);
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray r = ray_make(c->origin, c->direction);
    hit h;
    int found;
    geom_ctx_init(&ctx);
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(1, 1, 1), v3(90, 0, 0), v3(0, 3, 0)));
    found = object_intersect(o, &r, 0, INFINITY, &h, &ctx);
    ck_assert_msg(found == (c->hits && c->t > 0), "%s: hit %d", c->name, found);
    if (found) {
        ck_assert_near_msg(h.t, c->t, 1e-14, c->name);
        ck_assert_vec3_near_msg(hit_normal(&h, hit_point(&h, &r)), c->normal_world, 1e-15, c->name);
    }
    ck_assert_int_eq(object_crossings(o, &r, &list, &ctx), 0);
    ck_assert_msg(list.count == c->hits, "%s: %d crossings", c->name, list.count);
    ck_assert_msg(list.inside_at_start == c->inside_at_start, "%s: inside at start %d", c->name, list.inside_at_start);
    if (c->hits) {
        ck_assert_near_msg(list.items[0].hit.t, c->t, 1e-14, c->name);
        ck_assert_msg(list.items[0].entering == c->entering, "%s: entering", c->name);
    }
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

/* docs/geometry.md, "Hit point error and ray offsets":
 * The hit point on an axis-aligned plane has the plane's exact
 * coordinate, from any ray, so a checker texture on z = 0 cannot speckle. */
START_TEST(test_plane_surface_point_exact)
{
    struct {
        const char *name;
        vec3 normal;
        double offset;
        vec3 move;
        int axis;
        double value;
    } planes[] = {
        {"z = 0", {0, 0, 1}, 0, {0, 0, 0}, 2, 0.0},
        {"z = -1 seen from below (normal -z)", {0, 0, -1}, 1, {0, 0, 0}, 2, -1.0},
        {"x = 0.1", {1, 0, 0}, 0.1, {0, 0, 0}, 0, 0.1},
        {"z = 0 moved to z = 2", {0, 0, 1}, 0, {0.3, -7, 2}, 2, 2.0},
    };
    geom_ctx ctx;
    int p, i;
    geom_ctx_init(&ctx);
    for (p = 0; p < 4; p++) {
        object *o = plane_new(planes[p].normal, planes[p].offset);
        if (planes[p].move.x != 0 || planes[p].move.z != 0)
            transformed(o, xform_move(planes[p].move));
        for (i = 0; i < 5000; i++) {
            vec3 origin = vec3_scale(hash_direction(i, 11), pow(10.0, hash_range(i, 12, -2, 6)));
            vec3 direction = hash_direction(i, 14);
            ray r = ray_make(origin, direction);
            hit h;
            vec3 point;
            if (!object_intersect(o, &r, 0, INFINITY, &h, &ctx))
                continue;
            point = hit_point(&h, &r);
            require(vec3_get(point, planes[p].axis) == planes[p].value, "%s, ray %d: coordinate %.17g",
                          planes[p].name, i, vec3_get(point, planes[p].axis));
        }
        o->ops->destroy(o);
    }
    geom_ctx_free(&ctx);
}
END_TEST

/* A tilted plane projects its point to within a few ulps. */
START_TEST(test_plane_surface_point_tilted)
{
    vec3 n = vec3_normalize(v3(1, -2, 3));
    object *o = plane_new(v3(1, -2, 3), 4);
    geom_ctx ctx;
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i < 2000; i++) {
        ray r = ray_make(vec3_scale(hash_direction(i, 21), 1000.0), hash_direction(i, 23));
        hit h;
        if (object_intersect(o, &r, 0, INFINITY, &h, &ctx)) {
            vec3 p = hit_point(&h, &r);
            /* The residual is that of evaluating n . p: a few ulps of |p|. */
            require(fabs(vec3_dot(n, p) - 4.0) <= 4 * DBL_EPSILON * (4.0 + vec3_max_abs(p)),
                          "ray %d: n.p - d = %g at |p| = %g", i, vec3_dot(n, p) - 4.0, vec3_max_abs(p));
        }
    }
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

/* 4.3: the inside is the side opposite the normal (the boundary counts). */
START_TEST(test_plane_inside)
{
    object *o = plane_new(v3(0, 0, 1), 1);
    ck_assert_msg(object_inside(o, v3(5, -3, 0)), "below");
    ck_assert_msg(object_inside(o, v3(5, -3, 1)), "on the plane");
    ck_assert_msg(!object_inside(o, v3(5, -3, 1.0000001)), "above");
    o->inverted = 1;
    ck_assert_msg(!object_inside(o, v3(5, -3, 0)), "inverted below");
    ck_assert_msg(object_inside(o, v3(0, 0, 2)), "inverted above");
    o->ops->destroy(o);
    /* Rotated so that the normal is -y, moved to y = 3: inside is y >= 3. */
    o = transformed(plane_new(v3(0, 0, 1), 0), xform_scale_rotate_move(v3(1, 1, 1), v3(90, 0, 0), v3(0, 3, 0)));
    ck_assert_msg(object_inside(o, v3(0, 4, 0)), "transformed: y = 4");
    ck_assert_msg(!object_inside(o, v3(0, 2, 0)), "transformed: y = 2");
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_plane_bounds)
{
    object *o = plane_new(v3(0, 0, 1), 0);
    bbox b = object_bounds(o);
    ck_assert_msg(!bbox_is_finite(b) && !bbox_is_empty(b), "a plane is unbounded");
    ck_assert_msg(o->ops->closed, "a plane is a solid (4.3)");
    o->ops->destroy(o);
}
END_TEST

Suite *suite_plane(void)
{
    Suite *s = suite_create("plane");
    TCase *tc = tcase_create("plane");
    tcase_add_loop_test(tc, test_plane_rays, 0, (int)(sizeof plane_cases / sizeof plane_cases[0]));
    tcase_add_test(tc, test_plane_normal_cached_bits);
    tcase_add_test(tc, test_plane_surface_point_exact);
    tcase_add_test(tc, test_plane_surface_point_tilted);
    tcase_add_test(tc, test_plane_inside);
    tcase_add_test(tc, test_plane_bounds);
    suite_add_tcase(s, tc);
    return s;
}

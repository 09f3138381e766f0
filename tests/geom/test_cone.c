/* 4.2.9 Cone: side and caps, the apex, rays parallel to the side, steep
 * rays through both nappes, frustums, exact caps, inside, bounds,
 * transforms, degenerate cones. */
#include "geom/cone.h"

#include "quadrics_support.h"

#define SIDE AXIS_SHAPE_SIDE
#define START AXIS_SHAPE_START_CAP
#define END AXIS_SHAPE_END_CAP
#define H 0.70710678118654757 /* 1 / sqrt 2 */

typedef struct cone_case {
    vec3 start, end;
    double start_radius, end_radius;
    int transform; /* 1: scale 2 2 2, rotate 0 90 0 (z -> x), move 0 0 1 */
    ray_case ray;
} cone_case;

/* The default cone: radius 1 at z = 0 narrowing to the apex at z = 1. */
#define DEFAULT_CONE {0, 0, 0}, {0, 0, 1}, 1, 0

static const cone_case cone_cases[] = {
    {DEFAULT_CONE, 0, {"across the side", {-5, 0, 0.5}, {1, 0, 0}, 1, 4.5, 5.5, {-H, 0, H}, {H, 0, H}, SIDE, SIDE}},
    {DEFAULT_CONE, 0, {"up the axis to the apex", {0, 0, -5}, {0, 0, 1}, 1, 5, 6, {0, 0, -1}, {0, 0, 1}, START, SIDE}},
    {DEFAULT_CONE, 0, {"down the axis from the apex", {0, 0, 5}, {0, 0, -1}, 1, 4, 5, {0, 0, 1}, {0, 0, -1}, SIDE, START}},
    /* Steep ray beside the axis: the double cone's other nappe (z > 1)
     * must not count. Inside while |x| <= 1 - z, so from z = 0.99. */
    {DEFAULT_CONE, 0, {"steep, beside the axis", {0.01, 0, 5}, {0, 0, -1}, 1, 4.01, 5, {H, 0, H}, {0, 0, -1}, SIDE, START}},
    /* Parallel to the side line x + z = 1: a == 0, the linear case. */
    {DEFAULT_CONE, 0, {"parallel to the side", {1.5, 0, -1}, {-1, 0, 1}, 1, 1, 1.75, {0, 0, -1}, {-H, 0, H}, START, SIDE}},
    {DEFAULT_CONE, 0, {"parallel to the side, outside", {3, 0, -1}, {-1, 0, 1}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    {DEFAULT_CONE, 0, {"touching the apex", {-1, 0, 1}, {1, 0, 0}, 1, 1, 1, {0, 0, 1}, {0, 0, 1}, SIDE, SIDE}},
    {DEFAULT_CONE, 0, {"over the apex by a hair", {-1, 0, 1 + 1e-12}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    {DEFAULT_CONE, 0, {"from inside", {0, 0, 0.25}, {0, 1, 0}, 1, -0.75, 0.75, {0, -H, H}, {0, H, H}, SIDE, SIDE}},
    {DEFAULT_CONE, 0, {"tangent to the side", {-5, 0.5, 0.5}, {1, 0, 0}, 1, 5, 5, {0, H, H}, {0, H, H}, SIDE, SIDE}},
    {DEFAULT_CONE, 0, {"misses the side by a hair", {-5, 0.5 + 1e-12, 0.5}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    /* A frustum: radius 2 at z = 0, 1 at z = 2 (slope -1/2); the normal
     * is (1, 0, 1/2) / sqrt 1.25 on the +x side. */
    {{0, 0, 0}, {0, 0, 2}, 2, 1, 0, {"frustum side", {-5, 0, 1}, {1, 0, 0}, 1, 3.5, 6.5, {-0.89442719099991586, 0, 0.44721359549995793}, {0.89442719099991586, 0, 0.44721359549995793}, SIDE, SIDE}},
    {{0, 0, 0}, {0, 0, 2}, 2, 1, 0, {"frustum caps", {0.5, 0.5, 7}, {0, 0, -2}, 1, 2.5, 3.5, {0, 0, 1}, {0, 0, -1}, END, START}},
    /* The apex at the start: the normal there points back along -u. */
    {{0, 0, 0}, {0, 0, 1}, 0, 1, 0, {"apex at the start", {0, 0, -3}, {0, 0, 1}, 1, 3, 4, {0, 0, -1}, {0, 0, 1}, SIDE, END}},
    /* The spec's cone, start 0 0 0, end 3 -2 1, radii 1.5 and 0.5, along
     * its axis. */
    {{0, 0, 0}, {3, -2, 1}, 1.5, 0.5, 0, {"spec cone along its axis", {-3, 2, -1}, {3, -2, 1}, 1, 1, 2, {-0.80178372573727319, 0.53452248382484879, -0.26726124191242440}, {0.80178372573727319, -0.53452248382484879, 0.26726124191242440}, START, END}},
    /* scale 2, rotate 90 about y (z -> x), move 0 0 1: base radius 2 at
     * (0, 0, 1), apex at (2, 0, 1). */
    {DEFAULT_CONE, 1, {"transformed across the side", {1, -5, 1}, {0, 1, 0}, 1, 4, 6, {H, -H, 0}, {H, H, 0}, SIDE, SIDE}},
    {DEFAULT_CONE, 1, {"transformed along the axis", {-3, 0, 1}, {1, 0, 0}, 1, 3, 5, {-1, 0, 0}, {1, 0, 0}, START, SIDE}},
};

static object *make_case_cone(const cone_case *c)
{
    object *o = cone_new(c->start, c->end, c->start_radius, c->end_radius);
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(2, 2, 2), v3(0, 90, 0), v3(0, 0, 1)));
    return o;
}

START_TEST(test_cone_rays)
{
    const cone_case *c = &cone_cases[_i];
    object *o = make_case_cone(c);
    ck_assert_msg(o->ops->prepare(o, NULL, NULL) == 0, "%s: prepare", c->ray.name);
    check_ray_case(o, &c->ray, 1e-12);
    o->ops->destroy(o);
}
END_TEST

/* Rays parallel to the side lines, all around the axis, through the base:
 * one entry through the base and one exit through the side, at the
 * analytic t. */
START_TEST(test_cone_parallel_to_side)
{
    object *o = cone_new(v3(0, 0, 0), v3(0, 0, 2), 1, 0); /* slope -1/2 */
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i < 360; i++) {
        double angle = i * RL_PI / 180.0, c = cos(angle), s = sin(angle);
        /* Enters the base at radius 0.5 towards the axis, running parallel
         * to the far side line: x(z) = 0.5 - z / 2 in its meridian plane. */
        vec3 direction = v3(-0.5 * c, -0.5 * s, 1);
        ray r = ray_make(v3(0.5 * c + 0.5 * c, 0.5 * s + 0.5 * s, -1), direction);
        ck_assert_int_eq(object_crossings(o, &r, &list, &ctx), 0);
        ck_assert_msg(list.count == 2, "angle %d: %d crossings", i, list.count);
        ck_assert_msg(fabs(list.items[0].hit.t - 1.0) <= 1e-14, "angle %d: entry t %.17g", i, list.items[0].hit.t);
        ck_assert_msg(list.items[0].hit.part == AXIS_SHAPE_START_CAP, "angle %d: entry part", i);
        /* In the meridian plane the line is x = 1 - t / 2, z = t - 1,
         * always 0.5 inside the near side line (radius 1 - z / 2); it
         * leaves through the far one, -x = 1 - z / 2, at t = 2.5. */
        ck_assert_msg(fabs(list.items[1].hit.t - 2.5) <= 1e-14, "angle %d: exit t %.17g", i, list.items[1].hit.t);
        ck_assert_msg(list.items[1].hit.part == AXIS_SHAPE_SIDE, "angle %d: exit part", i);
    }
    free(list.items);
    geom_ctx_free(&ctx);
    o->ops->destroy(o);
}
END_TEST

/* Caps of an axis-aligned cone yield their exact coordinate; side points
 * lie on the circle of their height. */
START_TEST(test_cone_surface_point)
{
    object *o = cone_new(v3(0, 0, -1), v3(0, 0, 2), 2, 0.5); /* slope -1/2 */
    geom_ctx ctx;
    int i, start_caps = 0, end_caps = 0, sides = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < 6000; i++) {
        vec3 aim = v3(0, 0, i % 3 == 0 ? -1 : i % 3 == 1 ? 2 : 0.5);
        vec3 origin = vec3_add_scaled(aim, hash_direction(i, 2), pow(10.0, hash_range(i, 3, 1, 5)));
        ray r = ray_make(origin, vec3_sub(aim, origin));
        hit h;
        vec3 p;
        ck_assert_msg(object_intersect(o, &r, 0, INFINITY, &h, &ctx), "ray %d aimed at the axis", i);
        p = hit_point(&h, &r);
        if (h.part == AXIS_SHAPE_SIDE) {
            double expected = 2.0 - 0.5 * (p.z + 1.0);
            require(fabs(hypot(p.x, p.y) - expected) <= 2e-15, "ray %d: radius %.17g at z %.17g", i,
                          hypot(p.x, p.y), p.z);
            sides++;
        } else if (h.part == AXIS_SHAPE_START_CAP) {
            require(p.z == -1.0, "ray %d: start cap z %.17g", i, p.z);
            start_caps++;
        } else {
            require(p.z == 2.0, "ray %d: end cap z %.17g", i, p.z);
            end_caps++;
        }
    }
    ck_assert_msg(start_caps > 500 && end_caps > 300 && sides > 1000, "%d, %d, %d hits", start_caps, end_caps, sides);
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

typedef struct cone_inside_case {
    const char *name;
    vec3 point;
    int inside;
} cone_inside_case;

static const cone_inside_case cone_inside_cases[] = {
    {"near the base centre", {0, 0, 0.01}, 1}, {"inside the side", {0.45, 0, 0.5}, 1},
    {"outside the side", {0.55, 0, 0.5}, 0},  {"the apex", {0, 0, 1}, 1},
    {"above the apex", {0, 0, 1.01}, 0},     {"other nappe", {0.5, 0, 1.5}, 0},
    {"below the base", {0, 0, -0.01}, 0},
};

START_TEST(test_cone_inside)
{
    const cone_inside_case *c = &cone_inside_cases[_i];
    object *o = cone_new(v3(0, 0, 0), v3(0, 0, 1), 1, 0);
    ck_assert_msg(object_inside(o, c->point) == c->inside, "inside '%s'", c->name);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_cone_bounds)
{
    object *o = cone_new(v3(0, 0, 0), v3(0, 0, 1), 1, 0);
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, -1, 0, 1e-15);
    ck_assert_vec3_near(b.hi, 1, 1, 1, 1e-15);
    o->ops->destroy(o);
    o = cone_new(v3(0, 0, 0), v3(4, 0, 0), 0.5, 2);
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 0, -2, -2, 1e-14);
    ck_assert_vec3_near(b.hi, 4, 2, 2, 1e-14);
    o->ops->destroy(o);
    o = make_case_cone(&cone_cases[sizeof cone_cases / sizeof cone_cases[0] - 1]);
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 0, -2, -1, 1e-14);
    ck_assert_vec3_near(b.hi, 2, 2, 3, 1e-14);
    o->ops->destroy(o);
}
END_TEST

/* docs/geometry.md, "Cylinder (4.2.8) and cone (4.2.9)":
 * Both radii 0, or a zero-length axis, is degenerate. */
START_TEST(test_cone_degenerate)
{
    object *points = cone_new(v3(0, 0, 0), v3(0, 0, 1), 0, 0);
    object *flat = cone_new(v3(1, 1, 1), v3(1, 1, 1), 1, 2);
    object *fine = cone_new(v3(0, 0, 0), v3(0, 0, 1), 0, 2);
    ck_assert_int_eq(points->ops->prepare(points, NULL, NULL), 1);
    ck_assert_int_eq(flat->ops->prepare(flat, NULL, NULL), 1);
    ck_assert_int_eq(fine->ops->prepare(fine, NULL, NULL), 0);
    points->ops->destroy(points);
    flat->ops->destroy(flat);
    fine->ops->destroy(fine);
}
END_TEST

Suite *suite_cone(void)
{
    Suite *s = suite_create("cone");
    TCase *tc = tcase_create("cone");
    tcase_add_loop_test(tc, test_cone_rays, 0, (int)(sizeof cone_cases / sizeof cone_cases[0]));
    tcase_add_test(tc, test_cone_parallel_to_side);
    tcase_add_test(tc, test_cone_surface_point);
    tcase_add_loop_test(tc, test_cone_inside, 0, (int)(sizeof cone_inside_cases / sizeof cone_inside_cases[0]));
    tcase_add_test(tc, test_cone_bounds);
    tcase_add_test(tc, test_cone_degenerate);
    suite_add_tcase(s, tc);
    return s;
}

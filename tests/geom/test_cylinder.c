/* 4.2.8 Cylinder: side and caps along and across the axis, oblique, from
 * inside, tangent, parallel to the axis, exact caps, inside, bounds,
 * transforms, degenerate axes. */
#include "geom/cylinder.h"

#include "quadrics_support.h"

#define SIDE AXIS_SHAPE_SIDE
#define START AXIS_SHAPE_START_CAP
#define END AXIS_SHAPE_END_CAP

typedef struct cylinder_case {
    vec3 start, end;
    double radius;
    int transform; /* 1: scale 1 1 3, rotate 90 0 0 (z -> -y), move 0 0 5 */
    ray_case ray;
} cylinder_case;

static const cylinder_case cylinder_cases[] = {
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"across the side", {-5, 0, 0.5}, {1, 0, 0}, 1, 4, 6, {-1, 0, 0}, {1, 0, 0}, SIDE, SIDE}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"down through the caps", {0.5, 0, 5}, {0, 0, -1}, 1, 4, 5, {0, 0, 1}, {0, 0, -1}, END, START}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"parallel to the axis", {0.5, 0, -3}, {0, 0, 1}, 1, 3, 4, {0, 0, -1}, {0, 0, 1}, START, END}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"parallel to the axis, outside", {1.5, 0, -3}, {0, 0, 1}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"start cap, then the side", {0, 0, -1}, {0.6, 0, 1}, 1, 1, 1 / 0.6, {0, 0, -1}, {1, 0, 0}, START, SIDE}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"from inside", {0, 0, 0.5}, {0, 1, 0}, 1, -1, 1, {0, -1, 0}, {0, 1, 0}, SIDE, SIDE}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"tangent to the side", {-5, 1, 0.5}, {1, 0, 0}, 1, 5, 5, {0, 1, 0}, {0, 1, 0}, SIDE, SIDE}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"misses the side by a hair", {-5, 1 + 1e-12, 0.5}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"grazing the end cap", {-5, 0, 1}, {1, 0, 0}, 1, 4, 6, {-1, 0, 0}, {1, 0, 0}, SIDE, SIDE}},
    {{0, 0, 0}, {0, 0, 1}, 1, 0, {"misses above the end cap", {-5, 0, 1 + 1e-12}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    /* The spec's cylinder along x, radius 1.4 from -3 to 3. */
    {{-3, 0, 0}, {3, 0, 0}, 1.4, 0, {"spec cylinder along its axis", {-10, 0.2, 0.1}, {1, 0, 0}, 1, 7, 13, {-1, 0, 0}, {1, 0, 0}, START, END}},
    {{-3, 0, 0}, {3, 0, 0}, 1.4, 0, {"spec cylinder from above", {1, 0, 10}, {0, 0, -1}, 1, 8.6, 11.4, {0, 0, 1}, {0, 0, -1}, SIDE, SIDE}},
    {{3, 0, 0}, {-3, 0, 0}, 1.4, 0, {"reversed axis", {-10, 0.2, 0.1}, {1, 0, 0}, 1, 7, 13, {-1, 0, 0}, {1, 0, 0}, END, START}},
    /* Axis (0, 3, 4) / 5 from (1, 2, 3): a ray along the axis, and one
     * across it through the middle along x. */
    {{1, 2, 3}, {1, 5, 7}, 0.5, 0, {"tilted axis, along it", {1, -1, -1}, {0, 0.6, 0.8}, 1, 5, 10, {0, -0.6, -0.8}, {0, 0.6, 0.8}, START, END}},
    {{1, 2, 3}, {1, 5, 7}, 0.5, 0, {"tilted axis, across it", {-4, 3.5, 5}, {1, 0, 0}, 1, 4.5, 5.5, {-1, 0, 0}, {1, 0, 0}, SIDE, SIDE}},
    /* scale 1 1 3, rotate 90 about x, move 0 0 5: axis from (0, 0, 5) to
     * (0, -3, 5), radius 1. */
    {{0, 0, 0}, {0, 0, 1}, 1, 1, {"transformed along the axis", {0, 5, 5}, {0, -1, 0}, 1, 5, 8, {0, 1, 0}, {0, -1, 0}, START, END}},
    {{0, 0, 0}, {0, 0, 1}, 1, 1, {"transformed across", {0, -1.5, 0}, {0, 0, 1}, 1, 4, 6, {0, 0, -1}, {0, 0, 1}, SIDE, SIDE}},
};

static object *make_case_cylinder(const cylinder_case *c)
{
    object *o = cylinder_new(c->start, c->end, c->radius);
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(1, 1, 3), v3(90, 0, 0), v3(0, 0, 5)));
    return o;
}

START_TEST(test_cylinder_rays)
{
    const cylinder_case *c = &cylinder_cases[_i];
    object *o = make_case_cylinder(c);
    ck_assert_msg(o->ops->prepare(o, NULL, NULL) == 0, "%s: prepare", c->ray.name);
    check_ray_case(o, &c->ray, 1e-12);
    o->ops->destroy(o);
}
END_TEST

/* Caps of an axis-aligned cylinder yield their exact coordinate; side
 * points lie on the circle. */
START_TEST(test_cylinder_surface_point)
{
    struct {
        const char *name;
        vec3 start, end;
        int axis;
    } cylinders[] = {
        {"along +z", {0.25, -1, 0}, {0.25, -1, 2}, 2},
        {"along -x", {5, 0, 0}, {-3, 0, 0}, 0},
        {"along +y, moved", {0, -0.1, 0}, {0, 0.7, 0}, 1},
    };
    geom_ctx ctx;
    int k, i;
    geom_ctx_init(&ctx);
    for (k = 0; k < 3; k++) {
        object *o = cylinder_new(cylinders[k].start, cylinders[k].end, 0.75);
        int caps = 0, sides = 0;
        vec3 middle = vec3_scale(vec3_add(cylinders[k].start, cylinders[k].end), 0.5);
        for (i = 0; i < 5000; i++) {
            /* Aimed at a point of the axis: alternately the middle and
             * one of the caps' centres, from all around. */
            vec3 aim = i % 3 == 0 ? middle : i % 3 == 1 ? cylinders[k].start : cylinders[k].end;
            vec3 origin = vec3_add_scaled(aim, hash_direction(i, 2), pow(10.0, hash_range(i, 3, 1, 5)));
            ray r = ray_make(origin, vec3_sub(aim, origin));
            hit h;
            vec3 p;
            require(object_intersect(o, &r, 0, INFINITY, &h, &ctx), "%s ray %d aimed at the middle", cylinders[k].name, i);
            p = hit_point(&h, &r);
            if (h.part == AXIS_SHAPE_SIDE) {
                vec3 q = vec3_sub(p, cylinders[k].start);
                double radial = hypot(cylinders[k].axis == 0 ? q.y : q.x, cylinders[k].axis == 2 ? q.y : q.z);
                require(fabs(radial - 0.75) <= 1e-15, "%s ray %d: radius %.17g", cylinders[k].name, i, radial);
                sides++;
            } else {
                vec3 cap = h.part == AXIS_SHAPE_START_CAP ? cylinders[k].start : cylinders[k].end;
                int a = cylinders[k].axis;
                require(vec3_get(p, a) == vec3_get(cap, a), "%s ray %d: cap coordinate %.17g", cylinders[k].name, i,
                              vec3_get(p, a));
                caps++;
            }
        }
        ck_assert_msg(caps > 500 && sides > 500, "%s: %d cap and %d side hits", cylinders[k].name, caps, sides);
        o->ops->destroy(o);
    }
    geom_ctx_free(&ctx);
}
END_TEST

typedef struct cylinder_inside_case {
    const char *name;
    vec3 point;
    int inside;
} cylinder_inside_case;

/* The spec's cylinder: radius 1.4 from (-3, 0, 0) to (3, 0, 0). */
static const cylinder_inside_case cylinder_inside_cases[] = {
    {"middle", {0, 0, 0}, 1},           {"near the start cap", {-2.99, 1, 0.9}, 1},
    {"beyond the start cap", {-3.01, 0, 0}, 0}, {"beyond the end cap", {3.01, 0, 0}, 0},
    {"on the side", {1, 1.4, 0}, 1},    {"outside the side", {1, 1, 1}, 0},
};

START_TEST(test_cylinder_inside)
{
    const cylinder_inside_case *c = &cylinder_inside_cases[_i];
    object *o = cylinder_new(v3(-3, 0, 0), v3(3, 0, 0), 1.4);
    ck_assert_msg(object_inside(o, c->point) == c->inside, "inside '%s'", c->name);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_cylinder_bounds)
{
    object *o = cylinder_new(v3(0, 0, 0), v3(0, 0, 1), 1);
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, -1, 0, 1e-15);
    ck_assert_vec3_near(b.hi, 1, 1, 1, 1e-15);
    o->ops->destroy(o);
    /* Axis (1, 0, 1) / sqrt 2: each cap reaches sqrt(1 - u_i^2) r. */
    o = cylinder_new(v3(0, 0, 0), v3(1, 0, 1), 1);
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -sqrt(0.5), -1, -sqrt(0.5), 1e-14);
    ck_assert_vec3_near(b.hi, 1 + sqrt(0.5), 1, 1 + sqrt(0.5), 1e-14);
    o->ops->destroy(o);
    o = transformed(cylinder_new(v3(0, 0, 0), v3(0, 0, 1), 1), xform_scale_rotate_move(v3(1, 1, 3), v3(90, 0, 0), v3(0, 0, 5)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -1, -3, 4, 1e-14);
    ck_assert_vec3_near(b.hi, 1, 0, 6, 1e-14);
    o->ops->destroy(o);
}
END_TEST

/* docs/geometry.md, "Cylinder (4.2.8) and cone (4.2.9)":
 * A zero-length axis is degenerate (prepare returns 1). */
START_TEST(test_cylinder_degenerate)
{
    object *o = cylinder_new(v3(1, 2, 3), v3(1, 2, 3), 1);
    geom_ctx ctx;
    hit h;
    geom_ctx_init(&ctx);
    ck_assert_int_eq(o->ops->prepare(o, NULL, NULL), 1);
    ck_assert_msg(!first_hit(o, v3(1, 2, 10), v3(0, 0, -1), &h, &ctx), "a degenerate cylinder is never hit");
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

Suite *suite_cylinder(void)
{
    Suite *s = suite_create("cylinder");
    TCase *tc = tcase_create("cylinder");
    tcase_add_loop_test(tc, test_cylinder_rays, 0, (int)(sizeof cylinder_cases / sizeof cylinder_cases[0]));
    tcase_add_test(tc, test_cylinder_surface_point);
    tcase_add_loop_test(tc, test_cylinder_inside, 0, (int)(sizeof cylinder_inside_cases / sizeof cylinder_inside_cases[0]));
    tcase_add_test(tc, test_cylinder_bounds);
    tcase_add_test(tc, test_cylinder_degenerate);
    suite_add_tcase(s, tc);
    return s;
}

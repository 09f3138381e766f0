/* 4.2.4 Box: faces and normals along axes, oblique, from inside, grazing,
 * touching an edge, the exact face coordinate, inside, bounds, transforms. */
#include "geom/box.h"

#include "quadrics_support.h"

typedef struct box_case {
    vec3 corner_a, corner_b;
    int transform; /* 1: scale 1 2 3, rotate 0 0 90, move 10 0 0: [8,10] x [0,1] x [0,3] */
    ray_case ray;
} box_case;

static const box_case box_cases[] = {
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"along +x", {-5, 0.5, 0.5}, {1, 0, 0}, 1, 5, 6, {-1, 0, 0}, {1, 0, 0}, BOX_FACE_LOW_X, BOX_FACE_HIGH_X}},
    {{1, 1, 1}, {0, 0, 0}, 0,
     {"corners reversed, along -y", {0.5, 4, 0.5}, {0, -1, 0}, 1, 3, 4, {0, 1, 0}, {0, -1, 0}, BOX_FACE_HIGH_Y,
      BOX_FACE_LOW_Y}},
    {{0, 0, 0}, {2, 2, 2}, 0,
     {"spec cube along -z", {1, 1, 9}, {0, 0, -1}, 1, 7, 9, {0, 0, 1}, {0, 0, -1}, BOX_FACE_HIGH_Z, BOX_FACE_LOW_Z}},
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"oblique, x face then y face", {-1, -0.5, 0.5}, {1, 1, 0}, 1, 1, 1.5, {-1, 0, 0}, {0, 1, 0}, BOX_FACE_LOW_X,
      BOX_FACE_HIGH_Y}},
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"from inside", {0.5, 0.5, 0.5}, {0, 0, 1}, 1, -0.5, 0.5, {0, 0, -1}, {0, 0, 1}, BOX_FACE_LOW_Z,
      BOX_FACE_HIGH_Z}},
    /* Along the top face: the faces belong to the (closed) box. */
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"grazing the top face", {-1, 0.5, 1}, {1, 0, 0}, 1, 1, 2, {-1, 0, 0}, {1, 0, 0}, BOX_FACE_LOW_X,
      BOX_FACE_HIGH_X}},
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"misses the top face by a hair", {-1, 0.5, 1 + 1e-12}, {1, 0, 0}, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, 0}},
    /* Touches the edge x = y = 0 only: a chord of length 0. */
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"touching an edge", {-1, 1, 0.5}, {1, -1, 0}, 1, 1, 1, {-1, 0, 0}, {0, -1, 0}, BOX_FACE_LOW_X,
      BOX_FACE_LOW_Y}},
    {{0, 0, 0}, {1, 1, 1}, 0,
     {"through the edge, into the box", {-1, -1, 0.5}, {1, 1, 0}, 1, 1, 2, {-1, 0, 0}, {1, 0, 0}, BOX_FACE_LOW_X,
      BOX_FACE_HIGH_X}},
    {{0, 0, 0}, {1, 1, 1}, 1,
     /* world x = 10 - 2 y (local): x = 8 is the local face y = 1 */
     {"transformed along +x", {5, 0.5, 1}, {1, 0, 0}, 1, 3, 5, {-1, 0, 0}, {1, 0, 0}, BOX_FACE_HIGH_Y,
      BOX_FACE_LOW_Y}},
    {{0, 0, 0}, {1, 1, 1}, 1,
     {"transformed along -z", {9, 0.5, 10}, {0, 0, -1}, 1, 7, 10, {0, 0, 1}, {0, 0, -1}, BOX_FACE_HIGH_Z,
      BOX_FACE_LOW_Z}},
};

static object *make_case_box(const box_case *c)
{
    object *o = box_new(c->corner_a, c->corner_b);
    if (c->transform)
        transformed(o, xform_scale_rotate_move(v3(1, 2, 3), v3(0, 0, 90), v3(10, 0, 0)));
    return o;
}

START_TEST(test_box_rays)
{
    const box_case *c = &box_cases[_i];
    object *o = make_case_box(c);
    check_ray_case(o, &c->ray, 1e-14);
    o->ops->destroy(o);
}
END_TEST

/* docs/geometry.md, "Hit point error and ray offsets":
 * A box face at z = 2 yields z == 2.0 exactly, from any ray, and
 * the point stays on the face. */
START_TEST(test_box_surface_point_exact)
{
    object *o = box_new(v3(-1, -1, -1), v3(2, 2, 2));
    geom_ctx ctx;
    int i, on_top = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < 20000; i++) {
        vec3 target = v3(hash_range(i, 1, -1, 2), hash_range(i, 2, -1, 2), 2.0);
        vec3 origin = vec3_add_scaled(target, hash_direction(i, 3), pow(10.0, hash_range(i, 5, -3, 6)));
        ray r = ray_make(origin, vec3_sub(target, origin));
        hit h;
        vec3 p;
        if (!object_intersect(o, &r, 0, INFINITY, &h, &ctx))
            continue;
        p = hit_point(&h, &r);
        ck_assert_msg(p.x >= -1 && p.x <= 2 && p.y >= -1 && p.y <= 2 && p.z >= -1 && p.z <= 2,
                      "ray %d: point off the box", i);
        if (h.part == BOX_FACE_HIGH_Z) {
            require(p.z == 2.0, "ray %d: z = %.17g", i, p.z);
            on_top++;
        } else if (h.part == BOX_FACE_LOW_X) {
            require(p.x == -1.0, "ray %d: x = %.17g", i, p.x);
        }
    }
    ck_assert_int_gt(on_top, 5000);
    o->ops->destroy(o);
    geom_ctx_free(&ctx);
}
END_TEST

typedef struct box_inside_case {
    const char *name;
    vec3 point;
    int inside;
} box_inside_case;

static const box_inside_case box_inside_cases[] = {
    {"centre", {1, 1, 1}, 1},    {"corner", {0, 0, 0}, 1},       {"on a face", {2, 1, 1}, 1},
    {"beyond x", {2.01, 1, 1}, 0}, {"below z", {1, 1, -0.01}, 0}, {"beyond y", {1, 3, 1}, 0},
};

START_TEST(test_box_inside)
{
    const box_inside_case *c = &box_inside_cases[_i];
    object *o = box_new(v3(2, 2, 2), v3(0, 0, 0));
    ck_assert_msg(object_inside(o, c->point) == c->inside, "inside '%s'", c->name);
    transformed(o, xform_move(v3(0, 0, 10)));
    ck_assert_msg(object_inside(o, vec3_add(c->point, v3(0, 0, 10))) == c->inside, "moved inside '%s'", c->name);
    o->ops->destroy(o);
}
END_TEST

START_TEST(test_box_bounds)
{
    object *o = box_new(v3(1, 5, -2), v3(-3, 2, 4));
    bbox b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -3, 2, -2, 0);
    ck_assert_vec3_near(b.hi, 1, 5, 4, 0);
    o->ops->destroy(o);
    o = transformed(box_new(v3(0, 0, 0), v3(1, 1, 1)), xform_scale_rotate_move(v3(1, 2, 3), v3(0, 0, 90), v3(10, 0, 0)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, 8, 0, 0, 1e-14);
    ck_assert_vec3_near(b.hi, 10, 1, 3, 1e-14);
    ck_assert_msg(b.lo.x <= 8 && b.hi.x >= 10 && b.hi.z >= 3, "rounded outward");
    o->ops->destroy(o);
    /* 45 degrees about z: the unit square's diagonal becomes the x extent. */
    o = transformed(box_new(v3(0, 0, 0), v3(1, 1, 1)), xform_rotate(v3(0, 0, 45)));
    b = object_bounds(o);
    ck_assert_vec3_near(b.lo, -sqrt(0.5), 0, 0, 1e-14);
    ck_assert_vec3_near(b.hi, sqrt(0.5), sqrt(2.0), 1, 1e-14);
    o->ops->destroy(o);
}
END_TEST

Suite *suite_box(void)
{
    Suite *s = suite_create("box");
    TCase *tc = tcase_create("box");
    tcase_add_loop_test(tc, test_box_rays, 0, (int)(sizeof box_cases / sizeof box_cases[0]));
    tcase_add_test(tc, test_box_surface_point_exact);
    tcase_add_loop_test(tc, test_box_inside, 0, (int)(sizeof box_inside_cases / sizeof box_inside_cases[0]));
    tcase_add_test(tc, test_box_bounds);
    suite_add_tcase(s, tc);
    return s;
}

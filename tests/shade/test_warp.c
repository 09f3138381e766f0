/* 4.6 texture transforms: merging of affine steps, the inverse order of a
 * lookup, whirl (4.6.4) and twist (4.6.5) at known points. */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "raylab/texture.h"
#include "support.h"

static warp warp_of_scale_then_move(vec3 scale, vec3 move)
{
    warp w;
    xform s = xform_scale(scale), m = xform_move(move);
    warp_init(&w);
    ck_assert_int_eq(warp_append_affine(&w, &s), 0);
    ck_assert_int_eq(warp_append_affine(&w, &m), 0);
    return w;
}

START_TEST(empty_warp_is_identity)
{
    warp w;
    vec3 p = vec3_make(0.1, -2.5, 1e9);
    warp_init(&w);
    ck_assert_vec3_near(warp_to_local(&w, p), 0.1, -2.5, 1e9, 0.0);
    warp_free(&w);
}
END_TEST

/* 4.6: steps apply in the order written; a lookup undoes them last first.
 * scale 2 then move 1: q -> 2q + 1, so the point 3 came from 1.
 * move 1 then scale 2: q -> 2(q + 1), so the point 3 came from 0.5. */
START_TEST(lookup_undoes_steps_last_first)
{
    warp a = warp_of_scale_then_move(vec3_make(2, 2, 2), vec3_make(1, 0, 0));
    warp b;
    xform m = xform_move(vec3_make(1, 0, 0)), s = xform_scale(vec3_make(2, 2, 2));
    warp_init(&b);
    ck_assert_int_eq(warp_append_affine(&b, &m), 0);
    ck_assert_int_eq(warp_append_affine(&b, &s), 0);
    ck_assert_vec3_near(warp_to_local(&a, vec3_make(3, 0, 4)), 1.0, 0.0, 2.0, 1e-15);
    ck_assert_vec3_near(warp_to_local(&b, vec3_make(3, 0, 4)), 0.5, 0.0, 2.0, 1e-15);
    warp_free(&a);
    warp_free(&b);
}
END_TEST

START_TEST(consecutive_affine_steps_merge)
{
    warp w = warp_of_scale_then_move(vec3_make(2, 3, 4), vec3_make(1, 1, 1));
    xform r = xform_rotate(vec3_make(0, 0, 90)), id = xform_identity();
    ck_assert_int_eq(w.count, 1);
    ck_assert_int_eq(warp_append_affine(&w, &r), 0);
    ck_assert_int_eq(w.count, 1);
    ck_assert_int_eq(warp_append_affine(&w, &id), 0);
    ck_assert_int_eq(w.count, 1);
    /* scale (2,3,4), move (1,1,1), rotate 90 about z: q = (1,1,1) goes to
     * (3,4,5) then to (-4,3,5). */
    ck_assert_vec3_near(warp_to_local(&w, vec3_make(-4, 3, 5)), 1.0, 1.0, 1.0, 1e-15);
    ck_assert_int_eq(warp_append_whirl(&w, 1.0, 0.5), 0);
    ck_assert_int_eq(warp_append_affine(&w, &r), 0);
    ck_assert_int_eq(warp_append_affine(&w, &r), 0);
    ck_assert_int_eq(w.count, 3);
    ck_assert_int_eq(w.steps[0].kind, WARP_AFFINE);
    ck_assert_int_eq(w.steps[1].kind, WARP_WHIRL);
    ck_assert_int_eq(w.steps[2].kind, WARP_AFFINE);
    warp_free(&w);
}
END_TEST

typedef struct whirl_case {
    double radius, intensity;
    vec3 p, expected;
} whirl_case;

/* angle(r) = 2 pi intensity (1 - r/radius)^2; the lookup turns by -angle.
 * radius 2, intensity 0.25, r = 1: angle = pi/8. */
#define C8 0.92387953251128674 /* cos(pi/8) */
#define S8 0.38268343236508978 /* sin(pi/8) */
static const whirl_case whirl_cases[] = {
    {2.0, 0.25, {1, 0, 0}, {C8, -S8, 0}},
    {2.0, 0.25, {1, 0, 7}, {C8, -S8, 7}},
    {2.0, 0.25, {0, 1, 0}, {S8, C8, 0}},
    {2.0, -0.25, {1, 0, 0}, {C8, S8, 0}},
    /* radius 4, intensity 1, r = 2: angle = 2 pi / 4, a quarter turn */
    {4.0, 1.0, {2, 0, -1}, {0, -2, -1}},
    {4.0, 1.0, {0, -2, 3}, {-2, 0, 3}},
    /* at and beyond the radius nothing turns; at the centre nothing moves */
    {2.0, 0.25, {2, 0, 0}, {2, 0, 0}},
    {2.0, 0.25, {3, 0, 0}, {3, 0, 0}},
    {2.0, -0.25, {0, -3.5, 2}, {0, -3.5, 2}},
    {2.0, 0.25, {3, -4, 1}, {3, -4, 1}},
    {2.0, 0.25, {0, 0, 5}, {0, 0, 5}},
    /* intensity 1 at r -> 0 is a whole turn */
    {2.0, 1.0, {1e-9, 0, 0}, {1e-9, 0, 0}}};

START_TEST(whirl_turns_by_the_faded_angle)
{
    const whirl_case *c = &whirl_cases[_i];
    warp w;
    vec3 q;
    warp_init(&w);
    ck_assert_int_eq(warp_append_whirl(&w, c->radius, c->intensity), 0);
    q = warp_to_local(&w, c->p);
    ck_assert_msg(vec3_length(vec3_sub(q, c->expected)) <= 1e-14,
                  "whirl %g %g at (%g, %g, %g): (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", c->radius,
                  c->intensity, c->p.x, c->p.y, c->p.z, q.x, q.y, q.z, c->expected.x, c->expected.y, c->expected.z);
    warp_free(&w);
}
END_TEST

/* 4.6.4: "rotates in the positive direction around the z-axis": an
 * angular pattern seen through the whirl is turned counter-clockwise. At
 * a quarter turn, with angle pi/8 = 1/16 turn, it shows what was at 3/16. */
START_TEST(whirl_turns_the_pattern_counter_clockwise)
{
    warp w;
    double v;
    warp_init(&w);
    ck_assert_int_eq(warp_append_whirl(&w, 2.0, 0.25), 0);
    v = pattern_value(PATTERN_ANGULAR, warp_to_local(&w, vec3_make(0, 1, 0)));
    ck_assert_msg(fabs(v - 0.1875) <= 1e-15, "angular through the whirl %.17g", v);
    warp_free(&w);
}
END_TEST

typedef struct twist_case {
    double height;
    vec3 p, expected;
} twist_case;

/* angle(z) = 2 pi z / height; the lookup turns by -angle. */
static const twist_case twist_cases[] = {
    {4.0, {1, 0, 1}, {0, -1, 1}},  {4.0, {0, 1, 1}, {1, 0, 1}},     {4.0, {1, 0, 2}, {-1, 0, 2}},
    {4.0, {1, 0, 4}, {1, 0, 4}},   {4.0, {1, 0, -1}, {0, 1, -1}},   {-4.0, {1, 0, 1}, {0, 1, 1}},
    {8.0, {2, 0, 1}, {1.4142135623730951, -1.4142135623730951, 1}}, {4.0, {3, -2, 0}, {3, -2, 0}},
    {4.0, {0, 0, 1.7}, {0, 0, 1.7}}};

START_TEST(twist_turns_with_height)
{
    const twist_case *c = &twist_cases[_i];
    warp w;
    vec3 q;
    warp_init(&w);
    ck_assert_int_eq(warp_append_twist(&w, c->height), 0);
    q = warp_to_local(&w, c->p);
    ck_assert_msg(vec3_length(vec3_sub(q, c->expected)) <= 1e-14,
                  "twist %g at (%g, %g, %g): (%.17g, %.17g, %.17g), expected (%g, %g, %g)", c->height, c->p.x, c->p.y,
                  c->p.z, q.x, q.y, q.z, c->expected.x, c->expected.y, c->expected.z);
    warp_free(&w);
}
END_TEST

/* At z = 0 a twist leaves the point exactly as it was. */
START_TEST(twist_is_exact_at_z_zero)
{
    warp w;
    int i;
    warp_init(&w);
    ck_assert_int_eq(warp_append_twist(&w, 3.0), 0);
    for (i = 0; i < 100; i++) {
        vec3 p = vec3_make(i * 0.37 - 11.0, 5.0 - i * 0.29, i % 2 ? 0.0 : -0.0);
        vec3 q = warp_to_local(&w, p);
        ck_assert_msg(q.x == p.x && q.y == p.y && q.z == p.z, "twist moved (%.17g, %.17g, 0)", p.x, p.y);
    }
    warp_free(&w);
}
END_TEST

/* whirl then move 2: the whirl's centre travels to (2,0,0). move then
 * whirl: the whirl stays at the origin and acts on the moved texture. */
START_TEST(whirl_and_move_compose_in_order)
{
    warp a, b;
    xform m = xform_move(vec3_make(2, 0, 0));
    warp_init(&a);
    warp_init(&b);
    ck_assert_int_eq(warp_append_whirl(&a, 2.0, 0.25), 0);
    ck_assert_int_eq(warp_append_affine(&a, &m), 0);
    ck_assert_int_eq(warp_append_affine(&b, &m), 0);
    ck_assert_int_eq(warp_append_whirl(&b, 2.0, 0.25), 0);
    ck_assert_vec3_near(warp_to_local(&a, vec3_make(3, 0, 0)), C8, -S8, 0.0, 1e-15);
    ck_assert_vec3_near(warp_to_local(&b, vec3_make(1, 0, 0)), C8 - 2.0, -S8, 0.0, 1e-15);
    warp_free(&a);
    warp_free(&b);
}
END_TEST

START_TEST(invalid_steps_are_refused)
{
    warp w;
    warp_init(&w);
    ck_assert_int_ne(warp_append_whirl(&w, 0.0, 1.0), 0);
    ck_assert_int_ne(warp_append_whirl(&w, -1.0, 1.0), 0);
    ck_assert_int_ne(warp_append_whirl(&w, NAN, 1.0), 0);
    ck_assert_int_ne(warp_append_whirl(&w, 1.0, INFINITY), 0);
    ck_assert_int_ne(warp_append_twist(&w, 0.0), 0);
    ck_assert_int_ne(warp_append_twist(&w, INFINITY), 0);
    ck_assert_int_eq(w.count, 0);
    warp_free(&w);
}
END_TEST

START_TEST(clear_and_copy)
{
    warp w = warp_of_scale_then_move(vec3_make(2, 2, 2), vec3_make(1, 0, 0)), copy;
    ck_assert_int_eq(warp_append_twist(&w, 4.0), 0);
    ck_assert_int_eq(warp_copy(&copy, &w), 0);
    ck_assert_ptr_ne(copy.steps, w.steps);
    ck_assert_int_eq(copy.count, 2);
    warp_clear(&w); /* 4.6.6 none */
    ck_assert_int_eq(w.count, 0);
    ck_assert_vec3_near(warp_to_local(&w, vec3_make(3, 0, 1)), 3.0, 0.0, 1.0, 0.0);
    /* the copy still twists (a quarter turn at z = 1) then unscales */
    ck_assert_vec3_near(warp_to_local(&copy, vec3_make(1, 1, 1)), 0.0, -0.5, 0.5, 1e-15);
    warp_free(&w);
    warp_free(&copy);
    ck_assert(copy.steps == NULL && copy.count == 0);
}
END_TEST

Suite *suite_warp(void)
{
    Suite *s = suite_create("warp");
    TCase *tc = tcase_create("warp");
    tcase_add_test(tc, empty_warp_is_identity);
    tcase_add_test(tc, lookup_undoes_steps_last_first);
    tcase_add_test(tc, consecutive_affine_steps_merge);
    tcase_add_loop_test(tc, whirl_turns_by_the_faded_angle, 0, (int)(sizeof whirl_cases / sizeof whirl_cases[0]));
    tcase_add_test(tc, whirl_turns_the_pattern_counter_clockwise);
    tcase_add_loop_test(tc, twist_turns_with_height, 0, (int)(sizeof twist_cases / sizeof twist_cases[0]));
    tcase_add_test(tc, twist_is_exact_at_z_zero);
    tcase_add_test(tc, whirl_and_move_compose_in_order);
    tcase_add_test(tc, invalid_steps_are_refused);
    tcase_add_test(tc, clear_and_copy);
    suite_add_tcase(s, tc);
    return s;
}

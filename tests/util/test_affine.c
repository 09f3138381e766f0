/* Affine maps (4.6): rotations about each axis by multiples of 90 degrees
 * are exact and agree with the general formula, in every direction and
 * beyond a full turn; other angles follow the formula; composition order;
 * the inverse of each step. */
#include <math.h>
#include <string.h>

#include "raylab/affine.h"
#include "support.h"

/* The general formula, right-hand rule: about x, y turns towards z; about
 * y, z towards x; about z, x towards y. */
static void formula_rotation(int axis, double degrees, double m[3][3])
{
    double radians = degrees * (RL_PI / 180.0), c = cos(radians), s = sin(radians);
    int i = (axis + 1) % 3, j = (axis + 2) % 3, r, k;
    for (r = 0; r < 3; r++)
        for (k = 0; k < 3; k++)
            m[r][k] = r == k ? 1.0 : 0.0;
    m[i][i] = c;
    m[i][j] = -s;
    m[j][i] = s;
    m[j][j] = c;
}

static vec3 axis_degrees(int axis, double degrees)
{
    return vec3_make(axis == 0 ? degrees : 0.0, axis == 1 ? degrees : 0.0, axis == 2 ? degrees : 0.0);
}

static const double quarter_turns[] = {0, 90, 180, 270, -90, -180, -270, 360, 450, 540, 630, -450, 3600 + 270};

START_TEST(quarter_turns_are_exact)
{
    double degrees = quarter_turns[_i];
    int axis, r, k;
    for (axis = 0; axis < 3; axis++) {
        affine a = affine_rotation_degrees(axis_degrees(axis, degrees));
        double formula[3][3];
        formula_rotation(axis, degrees, formula);
        for (r = 0; r < 3; r++) {
            for (k = 0; k < 3; k++) {
                /* the formula's value, rounded to the exact 0 or +-1 it approximates */
                double exact = formula[r][k] > 0.5 ? 1.0 : formula[r][k] < -0.5 ? -1.0 : 0.0;
                ck_assert_msg(fabs(formula[r][k] - exact) < 1e-13, "formula for %g about %c", degrees, "xyz"[axis]);
                ck_assert_msg(a.m[r][k] == exact, "rotate %g about %c: m[%d][%d] = %.17g, expected %g", degrees,
                              "xyz"[axis], r, k, a.m[r][k], exact);
            }
            ck_assert_msg(a.m[r][3] == 0.0, "rotate %g about %c moves the origin", degrees, "xyz"[axis]);
        }
    }
}
END_TEST

/* Where (1, 2, 3) goes: worked by hand from the right-hand rule. */
typedef struct point_case {
    int axis;
    double degrees;
    vec3 expected;
} point_case;

static const point_case point_cases[] = {
    {0, 90, {1, -3, 2}},   {0, 180, {1, -2, -3}}, {0, 270, {1, 3, -2}},  {0, -90, {1, 3, -2}},  {0, 450, {1, -3, 2}},
    {1, 90, {3, 2, -1}},   {1, 180, {-1, 2, -3}}, {1, 270, {-3, 2, 1}},  {1, -90, {-3, 2, 1}},  {1, 450, {3, 2, -1}},
    {2, 90, {-2, 1, 3}},   {2, 180, {-1, -2, 3}}, {2, 270, {2, -1, 3}},  {2, -90, {2, -1, 3}},  {2, 450, {-2, 1, 3}},
};

START_TEST(quarter_turns_move_points_exactly)
{
    const point_case *c = &point_cases[_i];
    affine a = affine_rotation_degrees(axis_degrees(c->axis, c->degrees));
    vec3 p = affine_point(&a, vec3_make(1, 2, 3));
    ck_assert_msg(p.x == c->expected.x && p.y == c->expected.y && p.z == c->expected.z,
                  "rotate %g about %c: (1, 2, 3) -> (%.17g, %.17g, %.17g), expected (%g, %g, %g)", c->degrees,
                  "xyz"[c->axis], p.x, p.y, p.z, c->expected.x, c->expected.y, c->expected.z);
}
END_TEST

START_TEST(other_angles_follow_the_formula)
{
    static const double angles[] = {30, -30, 45, 89.5, 90.5, 123.456, 179.999, 181, 269, 271, -89, 1000};
    size_t n;
    int axis, r, k;
    for (n = 0; n < sizeof angles / sizeof angles[0]; n++) {
        for (axis = 0; axis < 3; axis++) {
            affine a = affine_rotation_degrees(axis_degrees(axis, angles[n]));
            double formula[3][3];
            formula_rotation(axis, angles[n], formula);
            for (r = 0; r < 3; r++)
                for (k = 0; k < 3; k++)
                    ck_assert_msg(fabs(a.m[r][k] - formula[r][k]) < 1e-14,
                                  "rotate %g about %c: m[%d][%d] = %.17g, formula %.17g", angles[n], "xyz"[axis], r, k,
                                  a.m[r][k], formula[r][k]);
        }
    }
}
END_TEST

START_TEST(rotations_apply_x_then_y_then_z)
{
    /* 4.6.3: rotate 90 0 90 turns about x first: (0, 1, 0) goes to
     * (0, 0, 1), which z leaves; x then z takes (1, 0, 0) to (0, 1, 0). */
    affine a = affine_rotation_degrees(vec3_make(90, 0, 90));
    vec3 p = affine_point(&a, vec3_make(0, 1, 0)), q = affine_point(&a, vec3_make(1, 0, 0));
    ck_assert(p.x == 0.0 && p.y == 0.0 && p.z == 1.0);
    ck_assert(q.x == 0.0 && q.y == 1.0 && q.z == 0.0);
    /* all three: (1, 0, 0) -> x: (1, 0, 0) -> y 90: (0, 0, -1) -> z: (0, 0, -1) */
    a = affine_rotation_degrees(vec3_make(90, 90, 90));
    p = affine_point(&a, vec3_make(1, 0, 0));
    ck_assert_msg(p.x == 0.0 && p.y == 0.0 && p.z == -1.0, "(%g %g %g)", p.x, p.y, p.z);
    p = affine_point(&a, vec3_make(0, 1, 0)); /* x: (0,0,1) -> y: (1,0,0) -> z: (0,1,0) */
    ck_assert_msg(p.x == 0.0 && p.y == 1.0 && p.z == 0.0, "(%g %g %g)", p.x, p.y, p.z);
}
END_TEST

START_TEST(steps_and_their_inverses)
{
    xform x = xform_rotate(vec3_make(90, 180, 270)), s = xform_scale(vec3_make(2, -4, 0.5));
    xform m = xform_move(vec3_make(1, -2, 3));
    affine back;
    vec3 p;
    xform_then(&x, &s);
    xform_then(&x, &m);
    back = affine_compose(&x.to_local, &x.to_world);
    ck_assert(!x.is_identity);
    p = affine_point(&back, vec3_make(0.25, -7, 3));
    ck_assert_vec3_near(p, 0.25, -7, 3, 1e-15);
    /* rotate, then scale, then move, in that order */
    p = affine_point(&x.to_world, vec3_make(1, 2, 3));
    /* rotate 90 about x: (1, -3, 2); 180 about y: (-1, -3, -2); 270 about z:
     * (-3, 1, -2); scale: (-6, -4, -1); move: (-5, -6, 2) */
    ck_assert_msg(p.x == -5.0 && p.y == -6.0 && p.z == 2.0, "(%g %g %g)", p.x, p.y, p.z);
    /* a step that is the identity leaves a map alone */
    x = xform_identity();
    s = xform_rotate(vec3_make(360, -720, 0));
    ck_assert(s.is_identity);
    xform_then(&x, &s);
    ck_assert(x.is_identity);
}
END_TEST

/* The product by the formula, each entry summed left to right. */
static affine formula_compose(const affine *outer, const affine *inner)
{
    affine r;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) {
            r.m[i][j] = outer->m[i][0] * inner->m[0][j] + outer->m[i][1] * inner->m[1][j] +
                        outer->m[i][2] * inner->m[2][j];
            if (j == 3)
                r.m[i][j] += outer->m[i][3];
        }
    return r;
}

/* affine_compose is the formula bit for bit, its short cut for two
 * identities included, and maps that only compare equal to the identity
 * (a -0 in them) take the formula's signs of zero. */
START_TEST(compose_is_the_formula_bit_for_bit)
{
    affine id = affine_identity(), signed_zero = affine_identity(), moved = affine_translation(vec3_make(-0.0, 2, 0));
    affine turned = affine_rotation_degrees(vec3_make(30, -45, 10));
    const affine *maps[4];
    int a, b;
    signed_zero.m[0][1] = -0.0;
    signed_zero.m[2][3] = -0.0;
    ck_assert(affine_is_identity(&id) && !affine_is_identity(&signed_zero));
    maps[0] = &id, maps[1] = &signed_zero, maps[2] = &moved, maps[3] = &turned;
    for (a = 0; a < 4; a++)
        for (b = 0; b < 4; b++) {
            affine got = affine_compose(maps[a], maps[b]), want = formula_compose(maps[a], maps[b]);
            if (memcmp(&got.m, &want.m, sizeof got.m) != 0)
                ck_abort_msg("maps %d and %d: not the formula's bits", a, b);
        }
}
END_TEST

Suite *suite_affine(void)
{
    Suite *s = suite_create("affine");
    TCase *tc = tcase_create("rotations");
    tcase_add_loop_test(tc, quarter_turns_are_exact, 0, (int)(sizeof quarter_turns / sizeof quarter_turns[0]));
    tcase_add_loop_test(tc, quarter_turns_move_points_exactly, 0, (int)(sizeof point_cases / sizeof point_cases[0]));
    tcase_add_test(tc, other_angles_follow_the_formula);
    tcase_add_test(tc, rotations_apply_x_then_y_then_z);
    tcase_add_test(tc, steps_and_their_inverses);
    tcase_add_test(tc, compose_is_the_formula_bit_for_bit);
    suite_add_tcase(s, tc);
    return s;
}

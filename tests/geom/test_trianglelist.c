/* 4.2.6 Trianglelist: the same nearest hits as its triangles tested one by
 * one, shared vertices and the 64-byte budget, degenerate triangles left
 * out with a warning, a closed mesh that no ray slips through. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/triangle.h"
#include "geom/trianglelist.h"
#include "support.h"

/* ---- a hash-based generator: no rand(), same numbers everywhere ---------- */

static vec3 next_direction(draw *d)
{
    double z = next_range(d, -1.0, 1.0), phi = next_range(d, 0.0, 2.0 * RL_PI);
    double s = sqrt(fmax(0.0, 1.0 - z * z));
    return vec3_make(s * cos(phi), s * sin(phi), z);
}

/* ---- a warning sink that remembers ------------------------------------- */


static rl_diagnostics capturing(captured *c)
{
    rl_diagnostics d;
    memset(c, 0, sizeof *c);
    d.warning = capture_warning;
    d.user = c;
    d.warning_count = 0;
    return d;
}

static int prepare_quietly(object *o)
{
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    return o->ops->prepare(o, &diag, &err);
}

/* ---- meshes ------------------------------------------------------------- */

/* A height field over an n x n grid of unit cells, two triangles each. */
static object *grid_mesh(int n)
{
    object *list = trianglelist_new();
    int i, j;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            vec3 p00 = vec3_make(i, j, sin(0.3 * i) * cos(0.2 * j));
            vec3 p10 = vec3_make(i + 1, j, sin(0.3 * (i + 1)) * cos(0.2 * j));
            vec3 p01 = vec3_make(i, j + 1, sin(0.3 * i) * cos(0.2 * (j + 1)));
            vec3 p11 = vec3_make(i + 1, j + 1, sin(0.3 * (i + 1)) * cos(0.2 * (j + 1)));
            ck_assert_int_eq(trianglelist_add(list, p00, p10, p11), 0);
            ck_assert_int_eq(trianglelist_add(list, p00, p11, p01), 0);
        }
    return list;
}

static vec3 sphere_vertex(int stack, int slice, int stacks, int slices)
{
    double theta = RL_PI * stack / stacks, phi = 2.0 * RL_PI * (slice % slices) / slices;
    if (stack == 0)
        return vec3_make(0, 0, 1);
    if (stack == stacks)
        return vec3_make(0, 0, -1);
    return vec3_make(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
}

/* A unit sphere of stacks x slices quads, each split into two triangles:
 * at the poles one of the two has two equal corners (degenerate). */
static object *sphere_mesh(int stacks, int slices)
{
    object *list = trianglelist_new();
    int i, j;
    for (i = 0; i < stacks; i++)
        for (j = 0; j < slices; j++) {
            vec3 a = sphere_vertex(i, j, stacks, slices), b = sphere_vertex(i + 1, j, stacks, slices);
            vec3 c = sphere_vertex(i + 1, j + 1, stacks, slices), d = sphere_vertex(i, j + 1, stacks, slices);
            ck_assert_int_eq(trianglelist_add(list, a, b, c), 0);
            ck_assert_int_eq(trianglelist_add(list, a, c, d), 0);
        }
    return list;
}

START_TEST(test_grid_shares_vertices_within_budget)
{
    object *list = grid_mesh(100);
    size_t bytes;
    ck_assert_int_eq(trianglelist_count(list), 20000);
    ck_assert_int_eq(prepare_quietly(list), 0);
    ck_assert_int_eq(trianglelist_kept_count(list), 20000);
    ck_assert_int_eq(trianglelist_degenerate_count(list), 0);
    ck_assert_int_eq(trianglelist_vertex_count(list), 101 * 101);
    bytes = trianglelist_memory(list);
    ck_assert_msg(bytes <= 64 * 20000, "100x100 grid: %zu bytes, %.1f per triangle (budget 64)", bytes,
                  bytes / 20000.0);
    list->ops->destroy(list);
}
END_TEST

START_TEST(test_sphere_shares_vertices_and_drops_pole_slivers)
{
    const int stacks = 32, slices = 64;
    object *list = sphere_mesh(stacks, slices);
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    long kept;
    size_t bytes;
    list->loc = srcloc_make("ball.rl", 12, 3);
    ck_assert_int_eq(list->ops->prepare(list, &diag, &err), 0);
    kept = trianglelist_kept_count(list);
    ck_assert_int_eq(trianglelist_count(list), 2 * stacks * slices);
    ck_assert_int_eq(trianglelist_degenerate_count(list), 2 * slices);
    ck_assert_int_eq(kept, 2 * stacks * slices - 2 * slices);
    ck_assert_int_eq(trianglelist_vertex_count(list), (stacks - 1) * slices + 2);
    ck_assert_int_eq(c.count, 1);
    ck_assert_str_eq(c.message, "128 degenerate triangles left out of the trianglelist");
    ck_assert_int_eq(c.loc.line, 12);
    bytes = trianglelist_memory(list);
    ck_assert_msg(bytes <= 64 * (size_t)kept, "sphere: %zu bytes, %.1f per triangle (budget 64)", bytes,
                  (double)bytes / kept);
    list->ops->destroy(list);
}
END_TEST

/* A closed mesh: every ray from outside towards the inside enters it, and
 * every ray from the centre leaves it, whichever vertex or edge it meets. */
START_TEST(test_closed_sphere_lets_no_ray_through)
{
    object *list = sphere_mesh(16, 24);
    geom_ctx ctx;
    draw d = {21, 0};
    int i, rays = (int)test_trials(200000, 2000);
    geom_ctx_init(&ctx);
    ck_assert_int_eq(prepare_quietly(list), 0);
    for (i = 0; i < rays; i++) {
        ray r;
        hit h;
        vec3 corner[3];
        if (i % 2) {
            /* Aimed at a vertex or an edge's midpoint, from a point that sees
             * it at least 30 degrees above the tangent plane: the line then
             * enters the solid there. (A grazing ray may rightly miss a
             * silhouette vertex, whose fan folds away in projection.) */
            long tri = (long)(next_unit(&d) * trianglelist_kept_count(list));
            vec3 target, away;
            trianglelist_corners(list, tri, corner);
            target = i % 4 == 1 ? corner[0] : vec3_scale(vec3_add(corner[0], corner[1]), 0.5);
            do
                away = next_direction(&d);
            while (vec3_dot(away, vec3_normalize(target)) < 0.5);
            r.origin = vec3_add(target, vec3_scale(away, 3.0));
            r.direction = vec3_sub(target, r.origin);
        } else {
            r.origin = vec3_make(0, 0, 0);
            r.direction = next_direction(&d);
        }
        ck_assert_msg(object_intersect(list, &r, 0.0, INFINITY, &h, &ctx), "ray %d slipped through the sphere", i);
    }
    geom_ctx_free(&ctx);
    list->ops->destroy(list);
}
END_TEST

/* ---- the list against its triangles one by one ------------------------- */

typedef struct soup_case {
    const char *name;
    vec3 offset;
    double scale;
    int transformed;
} soup_case;

static const soup_case soup_cases[] = {
    {"unit cube at the origin", {0, 0, 0}, 1.0, 0},
    {"transformed", {0, 0, 0}, 1.0, 1},
    {"tiny triangles at 1e6 (float bounds rounded outward)", {1e6, -1e6, 3e5}, 1e-3, 0},
    {"huge coordinates beyond float range", {1e39, -1e39, 0}, 1e38, 0},
};

static int nearest_one_by_one(const vec3 *corners, int count, const ray *r, double *t_out, int *which)
{
    int i, found = 0;
    double nearest = INFINITY;
    for (i = 0; i < count; i++) {
        double t, u, v;
        if (triangle_hit_watertight(corners[3 * i], corners[3 * i + 1], corners[3 * i + 2], r, 0.0, nearest, &t, &u,
                                    &v)) {
            nearest = t;
            *which = i;
            found = 1;
        }
    }
    *t_out = nearest;
    return found;
}

START_TEST(test_list_matches_triangles_one_by_one)
{
    const soup_case *sc = &soup_cases[_i];
    enum { count = 1000 };
    const int rays = (int)test_trials(10000, 500);
    vec3 *corners = malloc(3 * count * sizeof *corners);
    object *list = trianglelist_new();
    xform move = xform_move(vec3_make(1, 2, 3)), turn = xform_rotate(vec3_make(10, 20, 30));
    geom_ctx ctx;
    draw d = {31, 0};
    int i, hits = 0;
    geom_ctx_init(&ctx);
    for (i = 0; i < count; i++) {
        vec3 centre = vec3_add(sc->offset, next_in_cube(&d, 10.0 * sc->scale));
        int k;
        for (k = 0; k < 3; k++)
            corners[3 * i + k] = vec3_add(centre, next_in_cube(&d, sc->scale));
        ck_assert_int_eq(trianglelist_add(list, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]), 0);
    }
    if (sc->transformed) {
        object_apply_transform(list, &turn);
        object_apply_transform(list, &move);
    }
    ck_assert_int_eq(prepare_quietly(list), 0);
    ck_assert_int_eq(trianglelist_kept_count(list), count);
    for (i = 0; i < rays; i++) {
        ray r, local;
        hit h;
        double t;
        int which = -1, expected, got;
        vec3 target = vec3_add(sc->offset, next_in_cube(&d, 10.0 * sc->scale)), kept[3];
        r.origin = vec3_add(sc->offset, vec3_scale(next_direction(&d), 30.0 * sc->scale));
        r.direction = vec3_sub(target, r.origin);
        if (sc->transformed) {
            /* The list is in world space: ask it with the world ray, and
             * the triangles one by one with the same local ray it uses. */
            local = r;
            r.origin = affine_point(&list->xf.to_world, local.origin);
            r.direction = affine_vector(&list->xf.to_world, local.direction);
            local = ray_to_local(list, &r);
        } else {
            local = r;
        }
        expected = nearest_one_by_one(corners, count, &local, &t, &which);
        got = object_intersect(list, &r, 0.0, INFINITY, &h, &ctx);
        ck_assert_msg(got == expected, "'%s' ray %d: list hit %d, triangles %d", sc->name, i, got, expected);
        /* Shadow rays ask for any hit: one exists exactly when the nearest
         * does, none before the nearest, and one just after it. */
        ck_assert_msg(object_occludes(list, &r, 0.0, INFINITY, &h, &ctx) == expected, "'%s' ray %d: any hit", sc->name,
                      i);
        if (!got)
            continue;
        ck_assert_msg(!object_occludes(list, &r, 0.0, t, &h, &ctx), "'%s' ray %d: a hit before the nearest", sc->name, i);
        ck_assert_msg(object_occludes(list, &r, 0.0, nextafter(t, INFINITY), &h, &ctx) && h.t == t,
                      "'%s' ray %d: no hit up to just past the nearest", sc->name, i);
        got = object_intersect(list, &r, 0.0, INFINITY, &h, &ctx);
        hits++;
        ck_assert_msg(h.t == t, "'%s' ray %d: list t = %.17g, triangles %.17g", sc->name, i, h.t, t);
        trianglelist_corners(list, h.part, kept);
        if (vec3_dot(vec3_sub(kept[0], corners[3 * which]), vec3_sub(kept[0], corners[3 * which])) == 0.0) {
            ck_assert_msg(kept[1].x == corners[3 * which + 1].x && kept[2].x == corners[3 * which + 2].x,
                          "'%s' ray %d: hit.part names another triangle", sc->name, i);
        }
    }
    ck_assert_msg(hits > rays / 20, "'%s': only %d of %d rays hit: the test is too weak", sc->name, hits, rays);
    free(corners);
    geom_ctx_free(&ctx);
    list->ops->destroy(list);
}
END_TEST

/* ---- hits, normals, points, bounds -------------------------------------- */

START_TEST(test_hit_part_barycentrics_normal)
{
    object *list = trianglelist_new();
    geom_ctx ctx;
    ray r;
    hit h;
    vec3 corner[3], p;
    bbox b;
    geom_ctx_init(&ctx);
    /* A floor triangle and a wall triangle facing -y. */
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(4, 0, 0), vec3_make(0, 4, 0));
    trianglelist_add(list, vec3_make(0, 5, 0), vec3_make(0, 5, 4), vec3_make(4, 5, 0));
    ck_assert_int_eq(prepare_quietly(list), 0);
    r.origin = vec3_make(1, 1, 10);
    r.direction = vec3_make(0, 0, -1);
    ck_assert(object_intersect(list, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert(h.t == 10.0 && h.object == list);
    trianglelist_corners(list, h.part, corner);
    ck_assert_vec3_near(corner[1], 4, 0, 0, 0.0);
    ck_assert_msg(h.u == 0.25 && h.v == 0.25, "u, v = %.17g, %.17g", h.u, h.v);
    p = hit_point(&h, &r);
    ck_assert_vec3_near(p, 1, 1, 0, 0.0);
    ck_assert_vec3_near(hit_normal(&h, p), 0, 0, 1, 0.0);
    r.origin = vec3_make(1, -10, 1);
    r.direction = vec3_make(0, 1, 0);
    ck_assert(object_intersect(list, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert(h.t == 15.0);
    ck_assert_vec3_near(hit_normal(&h, hit_point(&h, &r)), 0, 1, 0, 0.0); /* (0,0,4) x (4,0,0) */
    ck_assert(!object_intersect(list, &r, 0.0, 15.0, &h, &ctx));
    b = object_bounds(list);
    ck_assert_vec3_near(b.lo, 0, 0, 0, 0.0);
    ck_assert_vec3_near(b.hi, 4, 5, 4, 0.0);
    ck_assert(trianglelist_ops.crossings == NULL);
    ck_assert_int_eq(trianglelist_ops.closed, 0);
    geom_ctx_free(&ctx);
    list->ops->destroy(list);
}
END_TEST

START_TEST(test_bounds_before_and_after_prepare_transformed)
{
    object *list = trianglelist_new();
    xform move = xform_move(vec3_make(0, 0, 10));
    bbox before, after;
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(1, 1, 1), vec3_make(-1, 1, 1)); /* 4.2.6's default */
    object_apply_transform(list, &move);
    before = object_bounds(list);
    ck_assert_int_eq(prepare_quietly(list), 0);
    after = object_bounds(list);
    /* bbox_transform rounds outward by a few ulps. */
    ck_assert_vec3_near(before.lo, -1, 0, 10, 1e-13);
    ck_assert_vec3_near(before.hi, 1, 1, 11, 1e-13);
    ck_assert_vec3_near(after.lo, -1, 0, 10, 1e-13);
    ck_assert_vec3_near(after.hi, 1, 1, 11, 1e-13);
    ck_assert(before.lo.x <= -1 && before.lo.y <= 0 && before.lo.z <= 10 && before.hi.z >= 11);
    list->ops->destroy(list);
}
END_TEST

/* ---- degenerate triangles ------------------------------------------------ */

START_TEST(test_degenerate_triangles_are_left_out)
{
    object *list = trianglelist_new();
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    vec3 corner[3];
    list->loc = srcloc_make("mesh.rl", 7, 1);
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(1, 0, 0), vec3_make(0, 1, 0));
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(1, 1, 1), vec3_make(2, 2, 2)); /* collinear */
    trianglelist_add(list, vec3_make(5, 0, 0), vec3_make(6, 0, 0), vec3_make(5, 1, 0));
    ck_assert_int_eq(list->ops->prepare(list, &diag, &err), 0);
    ck_assert_int_eq(trianglelist_count(list), 3);
    ck_assert_int_eq(trianglelist_kept_count(list), 2);
    ck_assert_int_eq(trianglelist_degenerate_count(list), 1);
    ck_assert_int_eq(c.count, 1);
    ck_assert_str_eq(c.message, "1 degenerate triangle left out of the trianglelist");
    ck_assert_str_eq(c.loc.file, "mesh.rl");
    ck_assert_int_eq(c.loc.line, 7);
    trianglelist_corners(list, 0, corner);
    ck_assert_msg(corner[0].x == 0.0 || corner[0].x == 5.0, "kept triangle 0 starts at x = %g", corner[0].x);
    /* A second prepare changes nothing and warns no more. */
    ck_assert_int_eq(list->ops->prepare(list, &diag, &err), 0);
    ck_assert_int_eq(c.count, 1);
    ck_assert_int_eq(trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(1, 0, 0), vec3_make(0, 1, 0)), -1);
    list->ops->destroy(list);
}
END_TEST

START_TEST(test_all_degenerate_or_empty_is_left_out)
{
    object *list = trianglelist_new(), *empty = trianglelist_new();
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    trianglelist_add(list, vec3_make(1, 1, 1), vec3_make(1, 1, 1), vec3_make(2, 2, 2));
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(0, 0, 1), vec3_make(0, 0, 2));
    ck_assert_int_eq(list->ops->prepare(list, &diag, &err), 1);
    ck_assert_int_eq(empty->ops->prepare(empty, &diag, &err), 1);
    ck_assert_int_eq(c.count, 0); /* the world warns about the whole list */
    ck_assert_int_eq(trianglelist_kept_count(list), 0);
    ck_assert_int_eq(trianglelist_degenerate_count(list), 2);
    list->ops->destroy(list);
    empty->ops->destroy(empty);
}
END_TEST

/* ---- vertex sharing is exact --------------------------------------------- */

START_TEST(test_vertex_sharing_is_bitwise)
{
    object *list = trianglelist_new();
    double next = nextafter(1.0, 2.0);
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(1, 0, 0), vec3_make(0, 1, 0));
    trianglelist_add(list, vec3_make(-0.0, 0, -0.0), vec3_make(1, 0, 0), vec3_make(0, -1, 0)); /* -0 is 0 */
    trianglelist_add(list, vec3_make(next, 0, 0), vec3_make(0, 1, 0), vec3_make(1, 1, 0));     /* not 1 */
    ck_assert_int_eq(prepare_quietly(list), 0);
    /* 0, (1,0,0), (0,1,0), (0,-1,0), (next,0,0), (1,1,0) */
    ck_assert_int_eq(trianglelist_vertex_count(list), 6);
    list->ops->destroy(list);
}
END_TEST

Suite *suite_trianglelist(void)
{
    Suite *s = suite_create("trianglelist");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_grid_shares_vertices_within_budget);
    tcase_add_test(tc, test_sphere_shares_vertices_and_drops_pole_slivers);
    tcase_add_test(tc, test_closed_sphere_lets_no_ray_through);
    tcase_add_loop_test(tc, test_list_matches_triangles_one_by_one, 0, (int)(sizeof soup_cases / sizeof soup_cases[0]));
    tcase_add_test(tc, test_hit_part_barycentrics_normal);
    tcase_add_test(tc, test_bounds_before_and_after_prepare_transformed);
    tcase_add_test(tc, test_degenerate_triangles_are_left_out);
    tcase_add_test(tc, test_all_degenerate_or_empty_is_left_out);
    tcase_add_test(tc, test_vertex_sharing_is_bitwise);
    suite_add_tcase(s, tc);
    return s;
}

/* The world (src/geom/world.c): the hierarchy finds the same hits as the
 * linear list (ties too), unbounded objects are found beside it, the test
 * count grows about logarithmically with the object count, degenerate
 * objects are left out with a warning naming their line, prepare errors
 * come back as values. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/box.h"
#include "geom/bvh.h"
#include "geom/csg.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "geom/triangle.h"
#include "geom/trianglelist.h"
#include "geom/world.h"
#include "shade/lighting.h"
#include "support.h"

/* ---- a hash-based generator: no rand(), same numbers everywhere ---------- */


/* ---- scenes without the parser ----------------------------------------- */


static rl_diagnostics capturing(captured *c)
{
    rl_diagnostics d;
    memset(c, 0, sizeof *c);
    d.warning = capture_warning;
    d.user = c;
    d.warning_count = 0;
    return d;
}

/* Owns o and adds it at top level, "written" at the given line. */
static object *add(scene *s, object *o, int line)
{
    ck_assert_ptr_nonnull(o);
    o->loc = srcloc_make(s->file, line, 1);
    ck_assert_int_eq(scene_own_object(s, o), 0);
    ck_assert_int_eq(scene_add_top_level(s, o), 0);
    return o;
}

static void prepare(scene *s, int use_hierarchy)
{
    world_options options;
    rl_error err;
    options.use_hierarchy = use_hierarchy;
    ck_assert_msg(scene_prepare_with_options(s, &options, NULL, &err) == 0, "prepare: %s", err.message);
}

static unsigned long long total_tests(const geom_ctx *ctx)
{
    unsigned long long sum = 0;
    int k;
    for (k = 0; k < SHAPE_KIND_COUNT; k++)
        sum += ctx->tests[k];
    return sum;
}

/* Spheres of radius 0.5 at hashed positions, at a constant density (one
 * per 64 unit cubes), so that a ray crosses about as much of any scene. */
static scene *sphere_cloud(int count)
{
    scene *s = scene_new("cloud.rl");
    double half = 0.5 * cbrt(64.0 * count);
    draw d = {77, 0};
    int i;
    for (i = 0; i < count; i++)
        add(s, sphere_new(next_in_cube(&d, half), 0.5), i + 1);
    return s;
}

/* ---- the cost grows about logarithmically -------------------------------- */

/* Fixed rays from outside the cloud, each aimed at the centre of one of
 * its spheres (so every ray hits, possibly an earlier sphere). */
static ray fixed_ray(const scene *s, int i, double half)
{
    draw d = {900, (uint64_t)i * 8};
    const sphere_shape *target = (const sphere_shape *)s->objects[(i * 7919) % s->object_count];
    ray r;
    r.origin = vec3_make(-3.0 * half, next_range(&d, -1.0, 1.0) * half, next_range(&d, -1.0, 1.0) * half);
    r.direction = vec3_sub(target->centre, r.origin);
    return r;
}

static double mean_tests_per_ray(int count, int use_hierarchy, int *hits)
{
    scene *s = sphere_cloud(count);
    double half = 0.5 * cbrt(64.0 * count);
    geom_ctx ctx;
    int i, rays = 64;
    double mean;
    geom_ctx_init(&ctx);
    prepare(s, use_hierarchy);
    *hits = 0;
    for (i = 0; i < rays; i++) {
        ray r = fixed_ray(s, i, half);
        hit h;
        *hits += scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx);
    }
    mean = (double)total_tests(&ctx) / rays;
    geom_ctx_free(&ctx);
    scene_free(s);
    return mean;
}

START_TEST(test_cost_grows_logarithmically)
{
    /* 100000 spheres, or 10000 under an emulator (test_trials) */
    int largest = (int)test_trials(100000, 10000), hits10, hits1000, hits_largest;
    double t10 = mean_tests_per_ray(10, 1, &hits10);
    double t1000 = mean_tests_per_ray(1000, 1, &hits1000);
    double t_largest = mean_tests_per_ray(largest, 1, &hits_largest);
    /* Measured: 1.02, 1.20 and 1.48 object tests per ray, where a linear
     * search makes 10, 1000 and 100000. */
    ck_assert_msg(hits10 == 64 && hits1000 == 64 && hits_largest == 64, "rays aimed at spheres missed: %d %d %d",
                  hits10, hits1000, hits_largest);
    ck_assert_msg(t10 <= 3.0, "10 spheres: %.2f tests per ray", t10);
    ck_assert_msg(t1000 <= 5.0, "1000 spheres: %.2f tests per ray", t1000);
    ck_assert_msg(t_largest <= 10.0, "%d spheres: %.2f tests per ray", largest, t_largest);
    ck_assert_msg(t_largest <= 3.0 * t10, "%dx the objects cost %.1fx the tests (%.2f -> %.2f)", largest / 10,
                  t_largest / t10, t10, t_largest);
}
END_TEST

START_TEST(test_without_hierarchy_every_object_is_tested)
{
    int hits;
    double t = mean_tests_per_ray(1000, 0, &hits);
    ck_assert_msg(t == 1000.0, "1000 spheres without the hierarchy: %.1f tests per ray", t);
}
END_TEST

/* ---- the hierarchy against the linear list -------------------------------- */

/* Every kind that can be at top level, bounded or not, with duplicates
 * (exact ties), transforms, an inverted sphere and a plane. */
static scene *mixed_scene(void)
{
    scene *s = scene_new("mixed.rl");
    draw d = {3, 0};
    xform turn = xform_rotate(vec3_make(30, 40, 50));
    object *list, *o;
    int i, line = 1;
    for (i = 0; i < 300; i++) {
        vec3 c = next_in_cube(&d, 20.0);
        switch (i % 5) {
        case 0: add(s, sphere_new(c, next_range(&d, 0.2, 2.0)), line++); break;
        case 1: add(s, box_new(c, vec3_add(c, vec3_abs(next_in_cube(&d, 2.0)))), line++); break;
        case 2:
            add(s, triangle_new(c, vec3_add(c, next_in_cube(&d, 2.0)), vec3_add(c, next_in_cube(&d, 2.0))), line++);
            break;
        case 3:
            o = add(s, box_new(c, vec3_add(c, vec3_make(1, 2, 3))), line++);
            object_apply_transform(o, &turn);
            break;
        default:
            /* An exact duplicate of the previous sphere: a tie at every hit. */
            add(s, sphere_new(c, 1.0), line++);
            add(s, sphere_new(c, 1.0), line++);
            break;
        }
    }
    list = add(s, trianglelist_new(), line++);
    for (i = 0; i < 200; i++) {
        vec3 c = next_in_cube(&d, 20.0);
        trianglelist_add(list, c, vec3_add(c, next_in_cube(&d, 1.5)), vec3_add(c, next_in_cube(&d, 1.5)));
    }
    add(s, plane_new(vec3_make(0, 0, 1), -25.0), line++);
    o = add(s, sphere_new(vec3_make(0, 0, 0), 60.0), line++);
    o->inverted = 1; /* unbounded: everything outside radius 60 */
    return s;
}

START_TEST(test_hierarchy_matches_linear_search)
{
    scene *with = mixed_scene(), *without = mixed_scene();
    geom_ctx ctx;
    draw d = {12, 0};
    world_stats stats;
    int i, hits = 0, rays = (int)test_trials(20000, 1000);
    geom_ctx_init(&ctx);
    prepare(with, 1);
    prepare(without, 0);
    scene_world_stats(with, &stats);
    ck_assert_int_eq(stats.unbounded_objects, 2); /* the plane, the inverted sphere */
    ck_assert_int_eq(stats.bounded_objects, with->object_count - 2);
    scene_world_stats(without, &stats);
    ck_assert_int_eq(stats.unbounded_objects, without->object_count);
    ck_assert_int_eq(stats.nodes, 0);
    for (i = 0; i < rays; i++) {
        ray r;
        hit a, b;
        int got_a, got_b, index_a, index_b;
        r.origin = next_in_cube(&d, 30.0);
        r.direction = vec3_sub(next_in_cube(&d, 20.0), r.origin);
        got_a = scene_intersect(with, &r, 1e-9, INFINITY, &a, &ctx);
        got_b = scene_intersect(without, &r, 1e-9, INFINITY, &b, &ctx);
        ck_assert_msg(got_a == got_b, "ray %d: hierarchy %d, linear %d", i, got_a, got_b);
        if (!got_a)
            continue;
        hits++;
        /* Same object by position in the file, same t, same part. */
        for (index_a = 0; with->objects[index_a] != a.object; index_a++)
            ;
        for (index_b = 0; without->objects[index_b] != b.object; index_b++)
            ;
        ck_assert_msg(index_a == index_b && a.t == b.t && a.part == b.part,
                      "ray %d: hierarchy object %d t %.17g part %d, linear object %d t %.17g part %d", i, index_a,
                      a.t, a.part, index_b, b.t, b.part);
    }
    ck_assert_msg(hits > rays / 4, "only %d of %d rays hit: the test is too weak", hits, rays);
    geom_ctx_free(&ctx);
    scene_free(with);
    scene_free(without);
}
END_TEST

/* Is object `rank` a sphere the next one duplicates (mixed_scene's ties)? */
static int is_first_twin(const scene *s, int rank)
{
    const sphere_shape *a, *b;
    if (rank + 1 >= s->object_count || s->objects[rank]->ops->kind != SHAPE_SPHERE ||
        s->objects[rank + 1]->ops->kind != SHAPE_SPHERE)
        return 0;
    a = (const sphere_shape *)s->objects[rank];
    b = (const sphere_shape *)s->objects[rank + 1];
    return a->radius == b->radius && a->centre.x == b->centre.x && a->centre.y == b->centre.y &&
           a->centre.z == b->centre.z;
}

/* Rays that leave an object, as the tracer spawns them (from the hit
 * point, offset off the surface, reflected or in any direction), with the
 * object's rank as the hint: scene_intersect_near walks the hierarchy up
 * from the object's leaf, and finds scene_intersect's hit bit for bit, rank
 * included (the exact ties of the duplicate spheres among them), for every
 * kind of object the mixed scene holds. */
START_TEST(test_rays_leaving_objects_match_the_whole_search)
{
    scene *s = mixed_scene();
    geom_ctx ctx;
    draw d = {29, 0};
    int i, rays = (int)test_trials(20000, 1000), left = 0, hits = 0, ties = 0;
    geom_ctx_init(&ctx);
    prepare(s, 1);
    for (i = 0; i < rays; i++) {
        ray first, leaving;
        hit h, a, b;
        vec3 point, normal;
        int found_a, found_b;
        first.origin = next_in_cube(&d, 30.0);
        first.direction = vec3_sub(next_in_cube(&d, 20.0), first.origin);
        if (!scene_intersect(s, &first, 0.0, INFINITY, &h, &ctx) || h.object->ops->kind == SHAPE_PLANE ||
            h.object->inverted)
            continue; /* only objects of the hierarchy */
        hit_surface(&h, &first, &point, &normal);
        leaving.direction = i % 2 ? vec3_normalize(next_in_cube(&d, 1.0)) : reflect_direction(first.direction, normal);
        leaving.origin = offset_ray_origin(point, normal, leaving.direction, hit_point_error(&h, &first, point));
        found_a = scene_intersect_near(s, &leaving, h.rank, &a, &ctx);
        found_b = scene_intersect(s, &leaving, 0.0, INFINITY, &b, &ctx);
        left++;
        if (!(found_a == found_b && (!found_a || (same_hit(&a, &b) && a.rank == b.rank))))
            ck_abort_msg("ray %d leaving line %d: upwards %d at %.17g (line %d), whole search %d at %.17g (line %d)",
                         i, h.object->loc.line, found_a, found_a ? a.t : 0.0, found_a ? a.object->loc.line : 0,
                         found_b, found_b ? b.t : 0.0, found_b ? b.object->loc.line : 0);
        if (found_a && a.object->ops->kind != SHAPE_PLANE && !a.object->inverted)
            hits++; /* an object of the hierarchy */
        if (found_a && is_first_twin(s, a.rank))
            ties++;
    }
    ck_assert_msg(left > rays / 4 && hits > left / 10 && ties > 0,
                  "%d rays left objects, %d met another, %d at a tie: the test is too weak", left, hits, ties);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

/* Of two identical spheres the one written first is hit, whatever the
 * order the hierarchy visits them in. */
START_TEST(test_ties_go_to_the_earlier_object)
{
    int use_hierarchy;
    for (use_hierarchy = 0; use_hierarchy <= 1; use_hierarchy++) {
        scene *s = scene_new("ties.rl");
        object *first, *second;
        geom_ctx ctx;
        ray r;
        hit h;
        int i;
        geom_ctx_init(&ctx);
        /* Many decoys so that the twins land in different leaves. */
        for (i = 0; i < 50; i++)
            add(s, sphere_new(vec3_make(10.0 * i, 50, 0), 1.0), i + 1);
        first = add(s, sphere_new(vec3_make(0, 0, 0), 1.0), 100);
        for (i = 0; i < 50; i++)
            add(s, sphere_new(vec3_make(-10.0 * i, 50, 0), 1.0), 200 + i);
        second = add(s, sphere_new(vec3_make(0, 0, 0), 1.0), 300);
        prepare(s, use_hierarchy);
        r.origin = vec3_make(0, -10, 0);
        r.direction = vec3_make(0, 1, 0);
        ck_assert(scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
        ck_assert_msg(h.object == first, "hierarchy %d: the later twin (line %d) won", use_hierarchy,
                      h.object == second ? 300 : -1);
        ck_assert_msg(h.t == 9.0, "t = %.17g", h.t);
        geom_ctx_free(&ctx);
        scene_free(s);
    }
}
END_TEST

/* ---- plain spheres and shadow rays ------------------------------------------ */

/* The world tests an untransformed sphere from its own copy of the centre
 * and radius: the hit must be the one object_intersect finds, to the bit. */
START_TEST(test_plain_spheres_match_object_intersect)
{
    scene *s = sphere_cloud(500);
    geom_ctx ctx;
    draw d = {41, 0};
    int i, j, hits = 0, rays = (int)test_trials(5000, 500);
    geom_ctx_init(&ctx);
    prepare(s, 1);
    for (i = 0; i < rays; i++) {
        ray r;
        hit h, best;
        int found = 0, best_index = -1, got;
        double tmin = i % 4 ? 0.0 : 2.0;
        r.origin = next_in_cube(&d, 12.0);
        r.direction = vec3_sub(next_in_cube(&d, 12.0), r.origin);
        for (j = 0; j < s->object_count; j++)
            if (object_intersect(s->objects[j], &r, tmin, found ? best.t : INFINITY, &h, &ctx)) {
                best = h;
                best_index = j;
                found = 1;
            }
        got = scene_intersect(s, &r, tmin, INFINITY, &h, &ctx);
        ck_assert_msg(got == found, "ray %d: world %d, object_intersect %d", i, got, found);
        if (!found)
            continue;
        hits++;
        ck_assert_msg(h.object == s->objects[best_index] && h.t == best.t && h.part == 0 && h.u == 0.0 && h.v == 0.0 &&
                          !h.flipped,
                      "ray %d: world t %.17g, object_intersect t %.17g (object %d)", i, h.t, best.t, best_index);
    }
    ck_assert_msg(hits > rays / 5, "only %d hits of %d rays: the test is too weak", hits, rays);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

static const texture *owned_texture(scene *s, rgb filter)
{
    texture *t = malloc(sizeof *t);
    ck_assert_ptr_nonnull(t);
    ck_assert_int_eq(texture_init_default(t), 0);
    t->filter = filter;
    ck_assert_int_eq(scene_own_texture(s, t), 0);
    return t;
}

/* Opaque and noshadow objects of every kind, plain and transformed spheres,
 * a Csg of an opaque and a noshadow sphere, a mesh, a floor (transparent
 * when glass_floor), and `filtering` transparent spheres. */
static scene *shadow_scene(int filtering, int glass_floor)
{
    scene *s = scene_new("shadows.rl");
    const texture *opaque = owned_texture(s, rgb_make(0, 0, 0));
    const texture *glass[3];
    draw d = {7, 0};
    xform stretch = xform_scale(vec3_make(1.0, 2.0, 0.5));
    object *o, *list, *csg;
    int i, line = 1;
    glass[0] = owned_texture(s, rgb_make(0.9, 0.8, 0.7));
    glass[1] = owned_texture(s, rgb_make(0.3, 0.6, 0.95));
    glass[2] = owned_texture(s, rgb_make(0.5, 0.25, 0.75));
    for (i = 0; i < 200; i++) {
        vec3 c = next_in_cube(&d, 15.0);
        switch (i % 4) {
        case 0: o = add(s, sphere_new(c, next_range(&d, 0.3, 1.5)), line++); break;
        case 1: o = add(s, box_new(c, vec3_add(c, vec3_abs(next_in_cube(&d, 1.5)))), line++); break;
        case 2:
            o = add(s, sphere_new(c, 0.8), line++);
            object_apply_transform(o, &stretch);
            break;
        default:
            o = add(s, triangle_new(c, vec3_add(c, next_in_cube(&d, 2.0)), vec3_add(c, next_in_cube(&d, 2.0))), line++);
            break;
        }
        o->texture = opaque;
        o->casts_shadow = i % 7 != 3;
    }
    list = add(s, trianglelist_new(), line++);
    for (i = 0; i < 100; i++) {
        vec3 c = next_in_cube(&d, 15.0);
        trianglelist_add(list, c, vec3_add(c, next_in_cube(&d, 1.5)), vec3_add(c, next_in_cube(&d, 1.5)));
    }
    list->texture = opaque;
    csg = csg_new(CSG_OR);
    ck_assert_int_eq(scene_own_object(s, csg), 0);
    for (i = 0; i < 2; i++) {
        o = sphere_new(vec3_make(3.0 * i, 1, 2), 2.0);
        ck_assert_int_eq(scene_own_object(s, o), 0);
        o->texture = opaque;
        o->casts_shadow = i == 0;
        ck_assert_int_eq(csg_add(csg, o, 0), 0);
    }
    ck_assert_int_eq(scene_add_top_level(s, csg), 0);
    o = add(s, plane_new(vec3_make(0, 0, 1), -16.0), line++);
    o->texture = glass_floor ? glass[2] : opaque;
    for (i = 0; i < filtering; i++) {
        o = add(s, sphere_new(vec3_make(-4.0 + 4.0 * i, 0, 0), 3.0), line++);
        o->texture = glass[i];
    }
    return s;
}

/* Shadow rays see what a plain walk over every object sees (the prepared
 * objects without the world: each object's surfaces one by one, in file
 * order): with at most one object that filters light, exactly (the product
 * is that object's alone); with three, up to the rounding of a product of
 * a different order. Every run of the same ray gives the same bits. Runs 0
 * to 2 have 0, 1 and 3 glass spheres over an opaque floor (the world's own
 * loop over unbounded planes that block); run 3 a glass floor and no glass
 * sphere (the loop over every kind of unbounded object). */
START_TEST(test_transmission_matches_every_object)
{
    int glass_floor = _i == 3, spheres = _i == 1 ? 1 : _i == 2 ? 3 : 0, filtering = spheres + glass_floor;
    scene *with = shadow_scene(spheres, glass_floor), *without = shadow_scene(spheres, glass_floor);
    geom_ctx ctx;
    draw d = {19, 0};
    int i, black = 0, tinted = 0, clear = 0, rays = (int)test_trials(20000, 2000);
    geom_ctx_init(&ctx);
    prepare(with, 1);
    prepare(without, 0);
    scene_geometry_free(without->geometry);
    without->geometry = NULL;
    for (i = 0; i < rays; i++) {
        vec3 from = next_in_cube(&d, 18.0), to = next_in_cube(&d, 18.0);
        vec3 delta = vec3_sub(to, from);
        double distance = vec3_length(delta);
        rgb a, b, again;
        ray r;
        r.origin = from;
        r.direction = vec3_scale(delta, 1.0 / distance);
        a = scene_transmission(with, &r, 0.0, distance, &ctx);
        again = scene_transmission(with, &r, 0.0, distance, &ctx);
        b = scene_transmission(without, &r, 0.0, distance, &ctx);
        ck_assert_msg(a.r == again.r && a.g == again.g && a.b == again.b, "ray %d: not the same twice", i);
        if (filtering <= 1)
            ck_assert_msg(a.r == b.r && a.g == b.g && a.b == b.b,
                          "%d filtering, ray %d: world (%.17g %.17g %.17g), every object (%.17g %.17g %.17g)",
                          filtering, i, a.r, a.g, a.b, b.r, b.g, b.b);
        else
            ck_assert_msg(fabs(a.r - b.r) <= 1e-15 && fabs(a.g - b.g) <= 1e-15 && fabs(a.b - b.b) <= 1e-15,
                          "%d filtering, ray %d: world (%.17g %.17g %.17g), every object (%.17g %.17g %.17g)",
                          filtering, i, a.r, a.g, a.b, b.r, b.g, b.b);
        tally_light(a, &black, &clear, &tinted);
    }
    ck_assert_msg(black > rays / 20 && clear > rays / 20 && (filtering == 0 ? tinted == 0 : tinted > rays / 200),
                  "%d filtering: %d black, %d clear, %d tinted: the test is too weak", filtering, black, clear, tinted);
    geom_ctx_free(&ctx);
    scene_free(with);
    scene_free(without);
}
END_TEST

/* ---- unbounded objects, bounding volumes ------------------------------------ */

START_TEST(test_unbounded_objects_are_found_beside_the_hierarchy)
{
    scene *s = scene_new("floor.rl");
    object *floor, *ball;
    geom_ctx ctx;
    world_stats stats;
    ray r;
    hit h;
    geom_ctx_init(&ctx);
    ball = add(s, sphere_new(vec3_make(0, 0, 1), 1.0), 1);
    floor = add(s, plane_new(vec3_make(0, 0, 1), 0.0), 2);
    prepare(s, 1);
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.bounded_objects, 1);
    ck_assert_int_eq(stats.unbounded_objects, 1);
    r.origin = vec3_make(5, -5, 5);
    r.direction = vec3_make(0, 0, -1);
    ck_assert(scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert(h.object == floor && h.t == 5.0);
    r.origin = vec3_make(0, 0, 5);
    ck_assert(scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert_msg(h.object == ball && fabs(h.t - 3.0) < 1e-15, "t = %.17g", h.t);
    ck_assert(!scene_intersect(s, &r, 0.0, 3.0 - 1e-9, &h, &ctx)); /* tmax is honoured */
    r.direction = vec3_make(0, 0, 1);
    ck_assert(!scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

/* 4.8: a user's bounding box makes even a plane finite, so it joins the
 * hierarchy; a ray that misses the bound makes no test of the object. */
START_TEST(test_user_bounding_volumes)
{
    scene *s = scene_new("bounded.rl");
    object *bounded_plane, *ball;
    geom_ctx ctx;
    world_stats stats;
    ray r;
    hit h;
    geom_ctx_init(&ctx);
    bounded_plane = add(s, plane_new(vec3_make(0, 0, 1), 0.0), 1);
    bounded_plane->bounding = calloc(1, sizeof *bounded_plane->bounding);
    bounded_plane->bounding->kind = BOUNDING_BOX;
    bounded_plane->bounding->corner_lo = vec3_make(-1, -1, -1);
    bounded_plane->bounding->corner_hi = vec3_make(1, 1, 1);
    bounded_plane->bounding->xf = xform_identity();
    ball = add(s, sphere_new(vec3_make(10, 0, 0), 1.0), 2);
    ball->bounding = calloc(1, sizeof *ball->bounding);
    ball->bounding->kind = BOUNDING_SPHERE;
    ball->bounding->centre = vec3_make(10, 0, 0);
    ball->bounding->radius = 2.0;
    ball->bounding->xf = xform_identity();
    prepare(s, 1);
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.bounded_objects, 2);
    ck_assert_int_eq(stats.unbounded_objects, 0);
    r.origin = vec3_make(0.5, 0.5, 3);
    r.direction = vec3_make(0, 0, -1);
    ck_assert(scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert(h.object == bounded_plane && h.t == 3.0);
    memset(ctx.tests, 0, sizeof ctx.tests);
    r.origin = vec3_make(5, 0.5, 3); /* beyond the plane's bound */
    ck_assert(!scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert_uint_eq(total_tests(&ctx), 0);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

/* ---- degenerate objects, errors, re-preparing ------------------------------ */

START_TEST(test_degenerate_objects_are_left_out_with_a_warning)
{
    scene *s = scene_new("flat.rl");
    object *list;
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    world_stats stats;
    geom_ctx ctx;
    ray r;
    hit h;
    geom_ctx_init(&ctx);
    add(s, triangle_new(vec3_make(0, 0, 0), vec3_make(1, 1, 1), vec3_make(2, 2, 2)), 4);
    list = add(s, trianglelist_new(), 9);
    trianglelist_add(list, vec3_make(0, 0, 0), vec3_make(0, 0, 0), vec3_make(1, 0, 0));
    add(s, sphere_new(vec3_make(0, 0, 0), 1.0), 12);
    ck_assert_int_eq(scene_prepare(s, &diag, &err), 0);
    ck_assert_int_eq(c.count, 2);
    ck_assert_str_eq(c.message, "degenerate trianglelist left out of the scene");
    ck_assert_int_eq(c.loc.line, 9);
    ck_assert_str_eq(c.loc.file, "flat.rl");
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.left_out_objects, 2);
    ck_assert_int_eq(stats.bounded_objects, 1);
    r.origin = vec3_make(0.5, -5, 0.5);
    r.direction = vec3_make(0, 1, 0);
    ck_assert(scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    ck_assert_int_eq(h.object->ops->kind, SHAPE_SPHERE);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

START_TEST(test_degenerate_triangle_warning_names_its_line)
{
    scene *s = scene_new("one.rl");
    captured c;
    rl_diagnostics diag = capturing(&c);
    rl_error err;
    add(s, triangle_new(vec3_make(1, 1, 1), vec3_make(1, 1, 1), vec3_make(0, 0, 0)), 17);
    ck_assert_int_eq(scene_prepare(s, &diag, &err), 0);
    ck_assert_int_eq(c.count, 1);
    ck_assert_str_eq(c.message, "degenerate triangle left out of the scene");
    ck_assert_int_eq(c.loc.line, 17);
    scene_free(s);
}
END_TEST

/* A shape whose prepare fails, to see the error come back. */
static int failing_prepare(object *o, rl_diagnostics *diag, rl_error *err)
{
    (void)diag;
    rl_error_set(err, o->loc, "cannot prepare this");
    return -1;
}

static bbox failing_bounds(const object *o)
{
    (void)o;
    return bbox_make(vec3_make(0, 0, 0), vec3_make(1, 1, 1));
}

static const shape_ops failing_ops = {SHAPE_SPHERE, "failing", 0,    NULL, NULL, NULL, NULL, NULL, failing_bounds,
                                      NULL,         failing_prepare, NULL, NULL, NULL};

START_TEST(test_prepare_errors_come_back)
{
    scene *s = scene_new("fail.rl");
    object *o = malloc(sizeof *o);
    rl_error err;
    object_init(o, &failing_ops);
    add(s, sphere_new(vec3_make(0, 0, 0), 1.0), 1);
    add(s, o, 5);
    memset(&err, 0, sizeof err);
    ck_assert_int_eq(scene_prepare(s, NULL, &err), -1);
    ck_assert_str_eq(err.message, "cannot prepare this");
    ck_assert_int_eq(err.loc.line, 5);
    ck_assert_ptr_null(s->geometry);
    scene_free(s);
}
END_TEST

START_TEST(test_prepare_twice_and_before_prepare)
{
    scene *s = sphere_cloud(100);
    geom_ctx ctx;
    world_stats stats;
    ray r;
    hit before, after;
    double half = 0.5 * cbrt(64.0 * 100);
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i < 50; i++) {
        int got_before, got_after;
        r = fixed_ray(s, i, half);
        got_before = scene_intersect(s, &r, 0.0, INFINITY, &before, &ctx); /* linear, unprepared */
        prepare(s, 1);
        prepare(s, 1); /* rebuilds; nothing leaks (ASan) */
        got_after = scene_intersect(s, &r, 0.0, INFINITY, &after, &ctx);
        ck_assert_int_eq(got_before, got_after);
        if (got_before)
            ck_assert(before.object == after.object && before.t == after.t);
        scene_geometry_free(s->geometry);
        s->geometry = NULL;
    }
    prepare(s, 1);
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.bounded_objects, 100);
    ck_assert_msg(stats.nodes >= 2 * (100 / 4) - 1 && stats.nodes <= 199, "%d nodes", stats.nodes);
    ck_assert_msg(stats.depth >= 5 && stats.depth <= BVH_MAX_DEPTH, "depth %d", stats.depth);
    ck_assert(stats.build_seconds >= 0.0);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

START_TEST(test_empty_scene)
{
    scene *s = scene_new("empty.rl");
    geom_ctx ctx;
    world_stats stats;
    ray r;
    hit h;
    geom_ctx_init(&ctx);
    r.origin = vec3_make(0, 0, 0);
    r.direction = vec3_make(0, 1, 0);
    ck_assert(!scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    prepare(s, 1);
    ck_assert(!scene_intersect(s, &r, 0.0, INFINITY, &h, &ctx));
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.bounded_objects + stats.unbounded_objects + stats.nodes, 0);
    geom_ctx_free(&ctx);
    scene_free(s);
}
END_TEST

Suite *suite_world(void)
{
    Suite *s = suite_create("world");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_cost_grows_logarithmically);
    tcase_add_test(tc, test_without_hierarchy_every_object_is_tested);
    tcase_add_test(tc, test_hierarchy_matches_linear_search);
    tcase_add_test(tc, test_ties_go_to_the_earlier_object);
    tcase_add_test(tc, test_rays_leaving_objects_match_the_whole_search);
    tcase_add_test(tc, test_plain_spheres_match_object_intersect);
    tcase_add_loop_test(tc, test_transmission_matches_every_object, 0, 4);
    tcase_add_test(tc, test_unbounded_objects_are_found_beside_the_hierarchy);
    tcase_add_test(tc, test_user_bounding_volumes);
    tcase_add_test(tc, test_degenerate_objects_are_left_out_with_a_warning);
    tcase_add_test(tc, test_degenerate_triangle_warning_names_its_line);
    tcase_add_test(tc, test_prepare_errors_come_back);
    tcase_add_test(tc, test_prepare_twice_and_before_prepare);
    tcase_add_test(tc, test_empty_scene);
    suite_add_tcase(s, tc);
    return s;
}

/* The light buffer (src/geom/light_buffer.c): the cell of a shadow ray
 * holds every box the ray meets by the hierarchy's own slab test
 * (bvh_ray_hits_bbox between 0 and the distance), in increasing order and
 * without repeats, at every scale and for rays to a soft light's disc; lights inside boxes, boxes straddling
 * faces, rays aimed at box corners (on cell edges) and boxes seen in a
 * small window of one face included; rays too
 * long for the margins and lights out of range get no answer. Through the
 * world: shadow rays to a point light give scene_transmission's bits, and
 * camera rays scene_intersect's hits; so do the shadow rays of a soft light
 * through the shaft of their origin (scene_shadow_shaft). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "geom/bvh.h"
#include "geom/light_buffer.h"
#include "geom/sphere.h"
#include "geom/box.h"
#include "geom/plane.h"
#include "geom/world.h"
#include "shade/lighting.h"
#include "support.h"

#define BOXES 60

/* Boxes of many sizes around the origin (scale s): small ones, long thin
 * ones, big ones, a few around the light. */
static void make_boxes(draw *d, double s, vec3 light, bbox *boxes, unsigned char *casts)
{
    int i;
    for (i = 0; i < BOXES; i++) {
        vec3 c = vec3_scale(next_in_cube(d, 10.0), s), half;
        if (i % 10 == 0)
            c = vec3_add(light, vec3_scale(next_in_cube(d, 0.5), s)); /* near or around the light */
        half = vec3_make(next_range(d, 0.01, i % 3 == 0 ? 6.0 : 1.0) * s, next_range(d, 0.01, 1.0) * s,
                         next_range(d, 0.01, i % 4 == 0 ? 8.0 : 1.0) * s);
        boxes[i] = bbox_make(vec3_sub(c, half), vec3_add(c, half));
        casts[i] = i % 9 != 4;
    }
}

/* A ray origin: anywhere, or on the line from the light through a box
 * corner (beyond it, so that the ray grazes the corner: a direction on the
 * edge of the box's cells). */
static vec3 ray_origin(draw *d, double s, vec3 light, const bbox *boxes)
{
    if (next_unit(d) < 0.5)
        return vec3_scale(next_in_cube(d, 14.0), s);
    {
        const bbox *b = &boxes[(int)(next_unit(d) * BOXES) % BOXES];
        vec3 corner = vec3_make(next_unit(d) < 0.5 ? b->lo.x : b->hi.x, next_unit(d) < 0.5 ? b->lo.y : b->hi.y,
                                next_unit(d) < 0.5 ? b->lo.z : b->hi.z);
        return vec3_add(corner, vec3_scale(vec3_sub(corner, light), next_range(d, 0.01, 2.0)));
    }
}

/* A point of the disc (here: the ball) of the given radius around c. */
static vec3 near_point(draw *d, vec3 c, double radius)
{
    vec3 p;
    do
        p = next_in_cube(d, 1.0);
    while (vec3_dot(p, p) > 1.0);
    return vec3_add(c, vec3_scale(p, radius));
}

/* One ray from origin to target (a point of the light or of its disc):
 * the buffer answers, its cell is in increasing order, holds no box that
 * casts no shadow and every box the ray meets by the hierarchy's own slab
 * test. Returns the boxes met; *listed is the cell's size. */
static int check_ray(const light_buffer *lb, const bbox *boxes, const unsigned char *casts, vec3 origin, vec3 target,
                     double s, int i, uint32_t *listed)
{
    vec3 delta = vec3_sub(target, origin);
    double distance = vec3_length(delta);
    const uint32_t *items;
    uint32_t count, k;
    int n, met = 0;
    bvh_ray br;
    ray r;
    *listed = 0;
    if (distance == 0.0)
        return 0;
    r.origin = origin;
    r.direction = vec3_scale(delta, 1.0 / distance);
    items = light_buffer_items(lb, origin, distance, &count);
    if (items == NULL)
        ck_abort_msg("scale %g, ray %d: no answer", s, i);
    for (k = 1; k < count; k++)
        if (items[k - 1] >= items[k])
            ck_abort_msg("scale %g, ray %d: the cell is not in increasing order", s, i);
    bvh_ray_init(&br, &r);
    for (n = 0, k = 0; n < BOXES; n++) {
        double entry;
        int in_cell;
        while (k < count && items[k] < (uint32_t)n)
            k++;
        in_cell = k < count && items[k] == (uint32_t)n;
        if (!casts[n] && in_cell)
            ck_abort_msg("scale %g, ray %d: box %d casts no shadow but is in the cell", s, i, n);
        if (!casts[n] || !bvh_ray_hits_bbox(&br, boxes[n], 0.0, distance, &entry))
            continue;
        met++;
        if (!in_cell)
            ck_abort_msg("scale %g, ray %d from (%.17g %.17g %.17g): meets box %d, not in its cell", s, i, origin.x,
                         origin.y, origin.z, n);
    }
    *listed = count;
    return met;
}

/* Rays end at the light, or (radius > 0) within that radius of it: every
 * box a ray meets is in its cell. Returns the buffer's resolution. */
static int check_cells_of(draw *d, double s, double radius, vec3 light, const bbox *boxes,
                          const unsigned char *casts)
{
    light_buffer *lb;
    int i, rays = (int)test_trials(20000, 1000), met = 0, resolution;
    uint32_t listed;
    lb = light_buffer_build(light, radius * s, boxes, casts, BOXES, NULL);
    ck_assert_ptr_nonnull(lb);
    resolution = light_buffer_resolution(lb);
    ck_assert_int_ge(resolution, 1);
    for (i = 0; i < rays; i++) {
        vec3 origin = ray_origin(d, s, light, boxes);
        met += check_ray(lb, boxes, casts, origin, near_point(d, light, radius * s), s, i, &listed);
    }
    ck_assert_msg(met > rays / 2, "scale %g: only %d boxes met by %d rays: the test is too weak", s, met, rays);
    light_buffer_free(lb);
    return resolution;
}

static void check_cells(double s, double radius, uint64_t seed)
{
    bbox boxes[BOXES];
    unsigned char casts[BOXES];
    draw d;
    vec3 light;
    d.seed = seed;
    d.n = 0;
    light = vec3_scale(next_in_cube(&d, 6.0), s);
    make_boxes(&d, s, light, boxes, casts);
    check_cells_of(&d, s, radius, light, boxes, casts);
}

START_TEST(test_cells_hold_every_box_the_ray_meets)
{
    static const double scales[] = {1.0, 1e-6, 1e6, 1e-100, 1e100, 3.7e-140, 2.9e140};
    check_cells(scales[_i], 0.0, 101 + (uint64_t)_i);
}
END_TEST

/* Rays to points of a soft light's disc (within its radius). */
START_TEST(test_cells_hold_every_box_a_ray_to_the_disc_meets)
{
    static const double radii[] = {0.05, 0.5, 3.0};
    check_cells(1.0, radii[_i], 201 + (uint64_t)_i);
}
END_TEST

/* Boxes so large that their lists would pass the entries' limit at the
 * first resolution: the cells are made coarser (each item's cells found
 * again), and still hold every box a ray meets. */
START_TEST(test_cells_made_coarser_hold_every_box)
{
    bbox boxes[BOXES];
    unsigned char casts[BOXES];
    draw d = {301, 0};
    vec3 light = vec3_make(1.0, -2.0, 0.5);
    int i;
    for (i = 0; i < BOXES; i++) {
        vec3 c = next_in_cube(&d, 10.0), half = vec3_make(next_range(&d, 3.0, 9.0), next_range(&d, 3.0, 9.0),
                                                        next_range(&d, 3.0, 9.0));
        boxes[i] = bbox_make(vec3_sub(c, half), vec3_add(c, half));
        casts[i] = i % 7 != 3;
    }
    ck_assert_int_lt(check_cells_of(&d, 1.0, 0.0, light, boxes, casts), 64);
}
END_TEST

/* Boxes seen from the light in a small part of one face (a cluster 40
 * away, a fortieth of a face wide): the cells cut only that window, so
 * every box a ray meets is still in its cell, a ray outside the window
 * gets an empty cell (not "no answer"), and the cells are fine enough to
 * list a small part of the boxes (cells over the whole face would put the
 * cluster in one or two of them). */
START_TEST(test_cells_cut_only_the_window)
{
    static const double scales[] = {1.0, 1e-120, 1e120};
    double s = scales[_i];
    bbox boxes[BOXES];
    unsigned char casts[BOXES];
    draw d = {401 + (uint64_t)_i, 0};
    vec3 light = vec3_make(0.0, 0.0, 0.0), centre = vec3_make(0.3 * s, 40.0 * s, -0.2 * s);
    light_buffer *lb;
    unsigned long long listed = 0;
    int i, rays = (int)test_trials(4000, 400), met = 0, outside = 0;
    for (i = 0; i < BOXES; i++) {
        vec3 c = vec3_add(centre, vec3_scale(next_in_cube(&d, 0.5), s));
        vec3 half = vec3_scale(vec3_make(next_range(&d, 0.001, 0.05), next_range(&d, 0.001, 0.05),
                                         next_range(&d, 0.001, 0.05)), s);
        boxes[i] = bbox_make(vec3_sub(c, half), vec3_add(c, half));
        casts[i] = i % 9 != 4;
    }
    lb = light_buffer_build(light, 0.0, boxes, casts, BOXES, NULL);
    ck_assert_ptr_nonnull(lb);
    for (i = 0; i < rays; i++) {
        /* beyond a point of the cluster's cube widened by a fifth, or beyond a box corner */
        const bbox *b = &boxes[i % BOXES];
        vec3 through = i % 2 ? vec3_add(centre, vec3_scale(next_in_cube(&d, 0.6), s))
                             : vec3_make(next_unit(&d) < 0.5 ? b->lo.x : b->hi.x, next_unit(&d) < 0.5 ? b->lo.y : b->hi.y,
                                         next_unit(&d) < 0.5 ? b->lo.z : b->hi.z);
        vec3 origin = vec3_add(through, vec3_scale(vec3_sub(through, light), next_range(&d, 0.001, 0.2)));
        uint32_t count;
        met += check_ray(lb, boxes, casts, origin, light, s, i, &count) > 0;
        listed += count;
        outside += count == 0;
    }
    ck_assert_msg(met > rays / 4, "scale %g: only %d of %d rays met a box: the test is too weak", s, met, rays);
    ck_assert_msg(outside > rays / 20, "scale %g: only %d of %d rays had an empty cell", s, outside, rays);
    ck_assert_msg(listed < (unsigned long long)rays * BOXES / 8, "scale %g: %llu boxes listed for %d rays", s, listed,
                  rays);
    light_buffer_free(lb);
}
END_TEST

/* The cells are fine enough to save the hierarchy's work: rays from a
 * floor below the boxes up to a light above them find a small part of the
 * boxes in their cell (with one cell a face they would find nearly all of
 * them: a property of the resolution, not of correctness). */
START_TEST(test_cells_are_selective)
{
    bbox boxes[BOXES];
    unsigned char casts[BOXES];
    draw d = {7, 0};
    vec3 light = vec3_make(0.0, 0.0, 30.0);
    light_buffer *lb;
    unsigned long long listed = 0;
    int i, rays = 2000;
    make_boxes(&d, 1.0, vec3_make(100.0, 100.0, 100.0), boxes, casts);
    lb = light_buffer_build(light, 0.0, boxes, casts, BOXES, NULL);
    ck_assert_ptr_nonnull(lb);
    for (i = 0; i < rays; i++) {
        uint32_t count;
        vec3 origin = vec3_make(next_range(&d, -15, 15), next_range(&d, -15, 15), -12.0);
        if (!light_buffer_items(lb, origin, vec3_length(vec3_sub(light, origin)), &count))
            ck_abort_msg("ray %d: no answer", i);
        listed += count;
    }
    ck_assert_msg(listed < (unsigned long long)rays * BOXES / 4, "%llu boxes listed for %d rays", listed, rays);
    light_buffer_free(lb);
}
END_TEST

START_TEST(test_out_of_range)
{
    bbox boxes[2];
    unsigned char casts[2] = {1, 1};
    uint32_t count;
    light_buffer *lb;
    boxes[0] = bbox_make(vec3_make(-1, -1, -1), vec3_make(1, 1, 1));
    boxes[1] = bbox_make(vec3_make(2, 2, 2), vec3_make(3, 3, 3));
    /* a light beyond 1e300, or not finite: no buffer (the hierarchy answers) */
    ck_assert_ptr_null(light_buffer_build(vec3_make(0, 0, 2e300), 0.0, boxes, casts, 2, NULL));
    ck_assert_ptr_null(light_buffer_build(vec3_make(0, 0, INFINITY), 0.0, boxes, casts, 2, NULL));
    ck_assert_ptr_null(light_buffer_build(vec3_make(0, 0, NAN), 0.0, boxes, casts, 2, NULL));
    ck_assert_ptr_null(light_buffer_build(vec3_make(0, 0, 5), 0.0, boxes, casts, 0, NULL));
    lb = light_buffer_build(vec3_make(0, 0, 5), 0.0, boxes, casts, 2, NULL);
    ck_assert_ptr_nonnull(lb);
    /* the scale is 5: rays up to 5e5 long are answered, longer ones not */
    ck_assert_ptr_nonnull(light_buffer_items(lb, vec3_make(0, 0, 5 - 4.9e5), 4.9e5, &count));
    ck_assert_uint_eq(count, 1); /* the unit box below the light, not the other */
    ck_assert_ptr_null(light_buffer_items(lb, vec3_make(0, 0, 5 - 5.1e5), 5.1e5, &count));
    /* the origin at the light, or not a number: no answer */
    ck_assert_ptr_null(light_buffer_items(lb, vec3_make(0, 0, 5), 0.0, &count));
    ck_assert_ptr_null(light_buffer_items(lb, vec3_make(NAN, 0, 0), 1.0, &count));
    light_buffer_free(lb);
}
END_TEST

/* A box around the light is in every cell; one wholly on the +x side of
 * the light in none of the -x face's cells. */
START_TEST(test_boxes_around_the_light)
{
    bbox boxes[2];
    unsigned char casts[2] = {1, 1};
    vec3 light = vec3_make(0.5, 0.25, 0.0);
    light_buffer *lb;
    draw d = {3, 0};
    int i;
    boxes[0] = bbox_make(vec3_make(-1, -1, -1), vec3_make(1, 1, 1)); /* holds the light */
    boxes[1] = bbox_make(vec3_make(4, -1, -1), vec3_make(5, 1, 1));  /* on +x only */
    lb = light_buffer_build(light, 0.0, boxes, casts, 2, NULL);
    ck_assert_ptr_nonnull(lb);
    for (i = 0; i < 500; i++) {
        uint32_t count;
        vec3 origin = vec3_add(light, vec3_scale(next_in_cube(&d, 1.0), 20.0));
        const uint32_t *items = light_buffer_items(lb, origin, vec3_length(vec3_sub(light, origin)), &count);
        vec3 w = vec3_sub(origin, light);
        ck_assert_ptr_nonnull(items);
        ck_assert_uint_ge(count, 1);
        ck_assert_uint_eq(items[0], 0);
        if (w.x < 0.0 && -w.x >= fabs(w.y) && -w.x >= fabs(w.z)) /* the -x face */
            ck_assert_uint_eq(count, 1);
    }
    light_buffer_free(lb);
}
END_TEST

/* ---- through the world -------------------------------------------------- */

/* An opaque texture and a glass one (its light tinted 0.9 0.5 0.25), the
 * defaults otherwise; free_scene frees them with the scene. */
static void make_textures(texture **opaque, texture **glass)
{
    *opaque = calloc(1, sizeof **opaque);
    *glass = calloc(1, sizeof **glass);
    ck_assert_ptr_nonnull(*opaque);
    ck_assert_ptr_nonnull(*glass);
    ck_assert_int_eq(texture_init_default(*opaque), 0);
    ck_assert_int_eq(texture_init_default(*glass), 0);
    (*glass)->filter = rgb_make(0.9, 0.5, 0.25);
}

static void free_scene(scene *s, geom_ctx *ctx, texture *opaque, texture *glass)
{
    geom_ctx_free(ctx);
    scene_free(s);
    texture_free(opaque);
    texture_free(glass);
    free(opaque);
    free(glass);
}

static void add_object(scene *s, object *o, const texture *t, int line)
{
    ck_assert_ptr_nonnull(o);
    o->loc = srcloc_make(s->file, line, 1);
    o->texture = t;
    ck_assert_int_eq(scene_own_object(s, o), 0);
    ck_assert_int_eq(scene_add_top_level(s, o), 0);
}

/* Shadow rays to each light of a scene of spheres and boxes, one of them
 * glass (so the light through it is tinted), lights among them and inside
 * one: the bits of scene_transmission, and the buffer is used. */
START_TEST(test_world_shadow_rays_match_the_hierarchy)
{
    scene *s = scene_new("lights.rl");
    texture *opaque, *glass;
    static const double light_places[][3] = {{0, 0, 30}, {3, -2, 1}, {0.2, 0.1, 0.3}, {-40, 25, 9}};
    geom_ctx ctx;
    draw d = {11, 0};
    rl_error err;
    int i, k, rays = (int)test_trials(20000, 1000), black = 0, tinted = 0, clear = 0;
    unsigned long long tests_buffer = 0, tests_hierarchy = 0;
    make_textures(&opaque, &glass);
    for (i = 0; i < 200; i++) {
        vec3 c = next_in_cube(&d, 12.0);
        if (i % 2)
            add_object(s, sphere_new(c, next_range(&d, 0.1, 1.0)), opaque, i + 1);
        else
            add_object(s, box_new(c, vec3_add(c, vec3_make(next_range(&d, 0.1, 2), 0.3, next_range(&d, 0.1, 3)))),
                       opaque, i + 1);
    }
    add_object(s, sphere_new(vec3_make(0, 0, 0), 1.0), opaque, 201); /* holds the third light */
    add_object(s, sphere_new(vec3_make(0, 0, 8), 3.0), glass, 202);
    for (k = 0; k < 4; k++) {
        light l;
        light_init_default(&l);
        l.location = vec3_make(light_places[k][0], light_places[k][1], light_places[k][2]);
        ck_assert_int_eq(scene_add_light(s, &l), 0);
    }
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    geom_ctx_init(&ctx);
    for (i = 0; i < rays; i++) {
        int light_index = i % 4;
        vec3 to = s->lights[light_index].location, from = next_in_cube(&d, 16.0), delta = vec3_sub(to, from);
        double distance = vec3_length(delta);
        unsigned long long before;
        rgb a, b;
        ray r;
        r.origin = from;
        r.direction = vec3_scale(delta, 1.0 / distance);
        before = ctx.tests[SHAPE_SPHERE] + ctx.tests[SHAPE_BOX];
        a = scene_light_transmission(s, light_index, &r, distance, &ctx);
        tests_buffer += ctx.tests[SHAPE_SPHERE] + ctx.tests[SHAPE_BOX] - before;
        before = ctx.tests[SHAPE_SPHERE] + ctx.tests[SHAPE_BOX];
        b = scene_transmission(s, &r, 0.0, distance, &ctx);
        tests_hierarchy += ctx.tests[SHAPE_SPHERE] + ctx.tests[SHAPE_BOX] - before;
        if (!(a.r == b.r && a.g == b.g && a.b == b.b))
            ck_abort_msg("light %d, ray %d: buffer (%.17g %.17g %.17g), hierarchy (%.17g %.17g %.17g)", light_index, i,
                         a.r, a.g, a.b, b.r, b.g, b.b);
        tally_light(a, &black, &clear, &tinted);
    }
    ck_assert_msg(black > rays / 10 && clear > rays / 10 && tinted > rays / 200,
                  "%d black, %d clear, %d tinted: the test is too weak", black, clear, tinted);
    /* the buffer answered (it tests other objects than the hierarchy) */
    ck_assert_msg(tests_buffer != tests_hierarchy, "the same %llu tests: was the buffer used?", tests_buffer);
    free_scene(s, &ctx, opaque, glass);
}
END_TEST

/* A soft light's shadow rays through the shaft of their origin: the bits
 * of scene_transmission for rays from points among the objects to points
 * of the disc, as the tracer samples it (jitter 1, the rim included: u, v
 * of 0 and 1), and to any point of the ball of the disc's radius, at
 * several scales; lights among the objects and inside one; a shaft that
 * leaves objects out (it is selective), and none with two filters. */
START_TEST(test_soft_shadow_rays_match_the_hierarchy)
{
    static const double light_places[][3] = {{0, 0, 30}, {3, -2, 1}, {0.2, 0.1, 0.3}, {-40, 25, 9}};
    static const double scales[] = {1.0, 1e-120, 1e120, 1e-4};
    static const double sizes[] = {6.0, 1.0, 0.5, 20.0};
    double k = scales[_i];
    scene *s = scene_new("soft.rl");
    texture *opaque, *glass;
    geom_ctx ctx;
    draw d = {41 + (uint64_t)_i, 0};
    rl_error err;
    int i, j, points = (int)test_trials(2000, 400), black = 0, tinted = 0, clear = 0, selective = 0;
    int clear_shafts = 0;
    make_textures(&opaque, &glass);
    for (i = 0; i < 200; i++) {
        vec3 c = vec3_scale(next_in_cube(&d, 12.0), k);
        if (i % 2)
            add_object(s, sphere_new(c, next_range(&d, 0.1, 1.0) * k), opaque, i + 1);
        else
            add_object(s, box_new(c, vec3_add(c, vec3_scale(vec3_make(next_range(&d, 0.1, 2), 0.3, next_range(&d, 0.1, 3)), k))),
                       opaque, i + 1);
    }
    add_object(s, sphere_new(vec3_make(0, 0, 0), k), opaque, 201); /* holds the third light */
    add_object(s, sphere_new(vec3_scale(vec3_make(0, 0, 8), k), 4.5 * k), glass, 202);
    /* planes: a floor below everything, a tilted one through the objects,
     * and one through the second light */
    add_object(s, plane_new(vec3_make(0, 0, 1), -13 * k), opaque, 204);
    add_object(s, plane_new(vec3_make(1, 2, 3), 12 * k), opaque, 205);
    add_object(s, plane_new(vec3_make(0.3, -1, 0.2), 2.3 * k), opaque, 206);
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    geom_ctx_init(&ctx);
    for (i = 0; i < points; i++) {
        int place = i % 4;
        vec3 light = vec3_scale(vec3_make(light_places[place][0], light_places[place][1], light_places[place][2]), k);
        double radius = 0.5 * sizes[(i / 4) % 4] * k;
        vec3 from = vec3_scale(next_in_cube(&d, 16.0), k);
        light_disc disc;
        shadow_shaft shaft;
        if (!scene_shadow_shaft(s, from, light, radius, &shaft, &ctx))
            ck_abort_msg("point %d: no shaft", i);
        if (shaft.count < 100)
            selective++;
        if (shaft.clear)
            clear_shafts++;
        light_disc_facing(&disc, light, 2.0 * radius, 4, from);
        for (j = 0; j < 30; j++) {
            /* j < 12: on the rim (a cell at the edge, jittered to its outer side) */
            int rim = j < 12, edge = j & 1 ? 4 : 0, across = (int)(next_unit(&d) * 5.0) % 5;
            double outer = j & 1 ? 1.0 : 0.0, free_u = next_unit(&d), free_v = next_unit(&d);
            vec3 to;
            if (j < 25 && j % 4 < 2)
                to = light_disc_sample(&disc, rim ? edge : j % 5, rim ? across : (j / 5) % 5, 1.0, rim ? outer : free_u,
                                       free_v);
            else if (j < 25)
                to = light_disc_sample(&disc, rim ? across : j % 5, rim ? edge : (j / 5) % 5, 1.0, free_u,
                                       rim ? outer : free_v);
            else /* any point of the ball, or of its surface */
                to = j % 2 ? near_point(&d, light, radius)
                           : vec3_add(light, vec3_scale(vec3_normalize(next_in_cube(&d, 1.0)), radius));
            vec3 delta = vec3_sub(to, from);
            double distance = vec3_length(delta);
            rgb a, b;
            ray r;
            r.origin = from;
            r.direction = vec3_scale(delta, 1.0 / distance);
            a = scene_shaft_transmission(s, &shaft, &r, distance, &ctx);
            b = scene_transmission(s, &r, 0.0, distance, &ctx);
            if (!(a.r == b.r && a.g == b.g && a.b == b.b))
                ck_abort_msg("point %d, ray %d: shaft (%.17g %.17g %.17g), hierarchy (%.17g %.17g %.17g)", i, j, a.r,
                             a.g, a.b, b.r, b.g, b.b);
            if (shaft.clear && !(b.r == 1.0 && b.g == 1.0 && b.b == 1.0))
                ck_abort_msg("point %d, ray %d: a clear shaft, but the hierarchy finds (%.17g %.17g %.17g)", i, j, b.r,
                             b.g, b.b);
            tally_light(a, &black, &clear, &tinted);
        }
    }
    ck_assert_msg(black > points && clear > points && tinted > points / 20 && selective > points / 4 &&
                      clear_shafts > points / 100,
                  "%d black, %d clear, %d tinted, %d selective and %d clear shafts: the test is too weak", black, clear,
                  tinted, selective, clear_shafts);
    /* two objects that filter light: the shadows keep the hierarchy's order */
    add_object(s, sphere_new(vec3_scale(vec3_make(5, 5, 8), k), k), glass, 203);
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    {
        shadow_shaft shaft;
        ck_assert_int_eq(scene_shadow_shaft(s, vec3_make(0, 0, 20 * k), vec3_make(0, 0, 30 * k), k, &shaft, &ctx), 0);
    }
    free_scene(s, &ctx, opaque, glass);
}
END_TEST

/* The shaft's widening is the disc's whole radius: a box, or a plane,
 * just under the segment from the origin to the light (a millionth of the
 * radius inside it) blocks the ray to the disc's point nearest to it, at
 * every scale. */
START_TEST(test_soft_shadow_shaft_reaches_the_rim)
{
    static const double scales[] = {1.0, 1e-120, 1e120, 1e-4};
    int use_plane = _i >= 4;
    double k = scales[_i % 4], radius = 0.5 * k, height = k + radius * (1.0 - 1e-6);
    scene *s = scene_new("rim.rl");
    texture *opaque = calloc(1, sizeof *opaque);
    vec3 light = vec3_make(0, 0, height), from = vec3_make(5 * k, 0, height);
    vec3 to = vec3_add(light, vec3_make(0, 0, -radius * (1.0 - 1e-12)));
    vec3 delta = vec3_sub(to, from);
    double distance = vec3_length(delta);
    geom_ctx ctx;
    shadow_shaft shaft;
    rl_error err;
    rgb through;
    ray r;
    ck_assert_ptr_nonnull(opaque);
    ck_assert_int_eq(texture_init_default(opaque), 0);
    if (use_plane) /* z = k, the box's top face */
        add_object(s, plane_new(vec3_make(0, 0, 1), k), opaque, 1);
    else
        add_object(s, box_new(vec3_make(-k, -k, -k), vec3_make(k, k, k)), opaque, 1);
    add_object(s, sphere_new(vec3_make(0, 30 * k, 0), k), opaque, 2); /* far from the shaft */
    add_object(s, plane_new(vec3_make(0, 0, 1), -40 * k), opaque, 3); /* far below it */
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    geom_ctx_init(&ctx);
    ck_assert_int_eq(scene_shadow_shaft(s, from, light, radius, &shaft, &ctx), 1);
    /* the box or the plane, not the far sphere or the far plane */
    ck_assert_uint_eq(shaft.count, use_plane ? 0 : 1);
    ck_assert_uint_eq(shaft.unbounded_count, use_plane ? 1 : 0);
    r.origin = from;
    r.direction = vec3_scale(delta, 1.0 / distance);
    through = scene_transmission(s, &r, 0.0, distance, &ctx);
    ck_assert_msg(rgb_is_black(through), "the ray to the rim misses the box: the test is wrong");
    through = scene_shaft_transmission(s, &shaft, &r, distance, &ctx);
    ck_assert_msg(rgb_is_black(through), "scale %g: the shaft left out the box", k);
    geom_ctx_free(&ctx);
    scene_free(s);
    texture_free(opaque);
    free(opaque);
}
END_TEST

/* Camera rays: the nearest hit through the eye's buffer is
 * scene_intersect's, bit for bit (ties to the earlier object included:
 * coincident spheres), for eyes outside, among and inside the objects, at
 * several scales; a ray from anywhere else is passed on. */
START_TEST(test_camera_rays_match_the_hierarchy)
{
    static const double eyes[][3] = {{0, -30, 8}, {2, 1, 0.5}, {0.1, 0.2, 0.05}, {0, 0, 60}};
    static const double scales[] = {1.0, 1e-120, 1e120, 1e-4};
    double k = scales[_i];
    scene *s = scene_new("eye.rl");
    texture *t = calloc(1, sizeof *t);
    geom_ctx ctx;
    draw d = {23 + (uint64_t)_i, 0};
    rl_error err;
    int i, rays = (int)test_trials(20000, 1000), hits = 0, misses = 0;
    ck_assert_ptr_nonnull(t);
    ck_assert_int_eq(texture_init_default(t), 0);
    for (i = 0; i < 150; i++) {
        vec3 c = vec3_scale(next_in_cube(&d, 12.0), k);
        if (i % 3)
            add_object(s, sphere_new(c, next_range(&d, 0.1, 1.5) * k), t, i + 1);
        else
            add_object(s, box_new(c, vec3_add(c, vec3_scale(vec3_make(next_range(&d, 0.1, 2), 0.4, 1), k))), t, i + 1);
    }
    add_object(s, sphere_new(vec3_make(0, 0, 0), k), t, 151); /* holds the third eye */
    add_object(s, sphere_new(vec3_make(0, 0, 0), k), t, 152); /* the same sphere again: a tie every time */
    s->camera.location = vec3_scale(vec3_make(eyes[_i][0], eyes[_i][1], eyes[_i][2]), k);
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    geom_ctx_init(&ctx);
    for (i = 0; i < rays; i++) {
        hit a, b;
        int found_a, found_b;
        ray r;
        r.origin = i % 50 == 49 ? vec3_scale(next_in_cube(&d, 5.0), k) : s->camera.location;
        do /* at random, or towards a point among the objects */
            r.direction = i % 2 ? next_in_cube(&d, 1.0) : vec3_sub(vec3_scale(next_in_cube(&d, 12.0), k), r.origin);
        while (vec3_dot(r.direction, r.direction) == 0.0);
        r.direction = vec3_normalize(r.direction);
        found_a = scene_intersect_from_eye(s, &r, &a, &ctx);
        found_b = scene_intersect(s, &r, 0.0, INFINITY, &b, &ctx);
        if (!(found_a == found_b && (!found_a || same_hit(&a, &b))))
            ck_abort_msg("eye %d, ray %d: buffer %d at %.17g (line %d), hierarchy %d at %.17g (line %d)", _i, i,
                         found_a, found_a ? a.t : 0.0, found_a ? a.object->loc.line : 0, found_b, found_b ? b.t : 0.0,
                         found_b ? b.object->loc.line : 0);
        if (found_a)
            hits++;
        else
            misses++;
    }
    /* (the third eye is inside a sphere: every ray from it hits) */
    ck_assert_msg(hits > rays / 20 && (misses > rays / 20 || _i == 2), "%d hits, %d misses: the test is too weak",
                  hits, misses);
    geom_ctx_free(&ctx);
    scene_free(s);
    texture_free(t);
    free(t);
}
END_TEST

/* Rays from inside glass spheres (refracted into them, reflected inside)
 * with the sphere's rank as the hint: scene_intersect's hit, bit for bit,
 * rank included, at several scales; for a glass sphere alone, one that
 * another sphere overlaps and one that a box comes near (both searched
 * from their leaf up), one a plane cuts (the plane can be nearer), and rays
 * from just outside. Two of the four are alone. */
START_TEST(test_rays_near_glass_spheres_match_the_hierarchy)
{
    static const double scales[] = {1.0, 1e-120, 1e120, 1e-4};
    /* centre, radius: alone; overlapped by the next; cut by the plane x = 20;
     * a box's corner within reach */
    static const double glass[][4] = {{0, 0, 0, 2}, {8, 0, 0, 2}, {20, 0, 0, 2}, {0, 9, 0, 2}};
    double k = scales[_i];
    scene *s = scene_new("near.rl");
    texture *opaque = calloc(1, sizeof *opaque), *clear = calloc(1, sizeof *clear);
    geom_ctx ctx;
    draw d = {61 + (uint64_t)_i, 0};
    rl_error err;
    int i, g, rays = (int)test_trials(20000, 1000), hits = 0;
    world_stats stats;
    ck_assert_ptr_nonnull(opaque);
    ck_assert_ptr_nonnull(clear);
    ck_assert_int_eq(texture_init_default(opaque), 0);
    ck_assert_int_eq(texture_init_default(clear), 0);
    clear->filter = rgb_make(0.9, 0.9, 0.9);
    for (g = 0; g < 4; g++)
        add_object(s, sphere_new(vec3_scale(vec3_make(glass[g][0], glass[g][1], glass[g][2]), k), glass[g][3] * k), clear,
                   g + 1);
    add_object(s, sphere_new(vec3_scale(vec3_make(9.5, 0, 0), k), k), opaque, 5); /* overlaps the second */
    add_object(s, plane_new(vec3_make(1, 0, 0), 20 * k), opaque, 6);               /* cuts the third */
    add_object(s, box_new(vec3_scale(vec3_make(1, 10, 1), k), vec3_scale(vec3_make(3, 12, 3), k)), opaque, 7);
    for (i = 0; i < 40; i++) { /* others all around, none near the first */
        vec3 c = vec3_scale(vec3_add(next_in_cube(&d, 14.0), vec3_make(0, 0, 20)), k);
        add_object(s, sphere_new(c, next_range(&d, 0.2, 1.0) * k), opaque, 8 + i);
    }
    ck_assert_msg(scene_prepare(s, NULL, &err) == 0, "prepare: %s", err.message);
    geom_ctx_init(&ctx);
    for (i = 0; i < rays; i++) {
        int which = i % 4;
        vec3 centre = vec3_scale(vec3_make(glass[which][0], glass[which][1], glass[which][2]), k), p;
        double radius = glass[which][3] * k;
        hit a, b;
        int found_a, found_b;
        ray r;
        do
            p = next_in_cube(&d, 1.0);
        while (vec3_dot(p, p) > 1.0 || vec3_dot(p, p) == 0.0);
        /* inside, on the surface, or a hair outside it */
        r.origin = i % 3 == 0   ? vec3_add(centre, vec3_scale(p, radius))
                   : i % 3 == 1 ? vec3_add(centre, vec3_scale(vec3_normalize(p), radius * (1.0 - 1e-14)))
                                : vec3_add(centre, vec3_scale(vec3_normalize(p), radius * (1.0 + 1e-12)));
        r.direction = vec3_normalize(next_in_cube(&d, 1.0));
        found_a = scene_intersect_near(s, &r, which, &a, &ctx);
        found_b = scene_intersect(s, &r, 0.0, INFINITY, &b, &ctx);
        if (!(found_a == found_b && (!found_a || (same_hit(&a, &b) && a.rank == b.rank))))
            ck_abort_msg("sphere %d, ray %d: near %d at %.17g (rank %d), whole search %d at %.17g (rank %d)", which, i,
                         found_a, found_a ? a.t : 0.0, found_a ? a.rank : -2, found_b, found_b ? b.t : 0.0,
                         found_b ? b.rank : -2);
        if (found_a && a.rank != which)
            hits++; /* something else was nearer */
    }
    ck_assert_msg(hits > rays / 20, "%d rays met another object first: the test is too weak", hits);
    /* the first (alone) and the third (the plane is unbounded: tested
     * beside it); not the overlapped one, nor the one the box comes near */
    scene_world_stats(s, &stats);
    ck_assert_int_eq(stats.alone_spheres, 2);
    geom_ctx_free(&ctx);
    scene_free(s);
    texture_free(opaque);
    texture_free(clear);
    free(opaque);
    free(clear);
}
END_TEST

Suite *suite_light_buffer(void)
{
    Suite *s = suite_create("light_buffer");
    TCase *tc = tcase_create("cells");
    tcase_add_loop_test(tc, test_cells_hold_every_box_the_ray_meets, 0, 7);
    tcase_add_loop_test(tc, test_cells_hold_every_box_a_ray_to_the_disc_meets, 0, 3);
    tcase_add_test(tc, test_cells_made_coarser_hold_every_box);
    tcase_add_test(tc, test_cells_are_selective);
    tcase_add_loop_test(tc, test_cells_cut_only_the_window, 0, 3);
    tcase_add_test(tc, test_out_of_range);
    tcase_add_test(tc, test_boxes_around_the_light);
    tcase_add_test(tc, test_world_shadow_rays_match_the_hierarchy);
    tcase_add_loop_test(tc, test_camera_rays_match_the_hierarchy, 0, 4);
    tcase_add_loop_test(tc, test_soft_shadow_rays_match_the_hierarchy, 0, 4);
    tcase_add_loop_test(tc, test_soft_shadow_shaft_reaches_the_rim, 0, 8);
    tcase_add_loop_test(tc, test_rays_near_glass_spheres_match_the_hierarchy, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}

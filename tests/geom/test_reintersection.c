/* docs/geometry.md, "Hit point error and ray offsets":
 * Reintersection: rays spawned from hit points (offset_ray_origin
 * with hit_point_error) in random directions never hit the same surface at
 * distance ~0, at scales 1e-4 to 1e6, translations up to 1e7, rotated and
 * stretched, both leaving on the side the ray came from ("reflected") and
 * through the surface ("refracted"). Directions come from a hash of the
 * sample index, so every failure can be replayed on its own. */
#include <stdio.h>

#include "geom/box.h"
#include "geom/cone.h"
#include "geom/csg.h"
#include "geom/cylinder.h"
#include "geom/disc.h"
#include "geom/ellipsoid.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "quadrics_support.h"

#define SAMPLES_PER_KIND test_trials(70000, 2000)

typedef enum solid_class {
    SOLID_CONVEX, /* a bounded convex primitive */
    SOLID_FLAT,   /* plane and disc: nothing to hit again on either side */
    SOLID_ANY     /* CSG: only "not the same surface at ~0" */
} solid_class;

typedef struct made {
    object *root;
    object *parts[3];
    int count;
} made;

typedef struct solid_kind {
    const char *name;
    solid_class class;
    void (*make)(made *m);
    vec3 inside; /* a local point well inside (convex kinds) */
} solid_kind;

static object *keep(made *m, object *o)
{
    m->parts[m->count++] = o;
    return o;
}

static void make_sphere(made *m) { m->root = keep(m, sphere_new(v3(0.1, -0.2, 0.3), 1)); }
static void make_ellipsoid(made *m) { m->root = keep(m, ellipsoid_new(v3(0, 0, 0), v3(1, 0.5, 0.25))); }
static void make_box(made *m) { m->root = keep(m, box_new(v3(-1, -0.5, -0.25), v3(1, 0.5, 0.25))); }
static void make_cylinder(made *m) { m->root = keep(m, cylinder_new(v3(0, 0, -1), v3(0, 0, 1), 0.5)); }
static void make_tilted_cylinder(made *m) { m->root = keep(m, cylinder_new(v3(-0.5, -0.3, -1), v3(0.6, 0.4, 0.9), 0.4)); }
static void make_cone(made *m) { m->root = keep(m, cone_new(v3(0, 0, -1), v3(0, 0, 1), 1, 0)); }
static void make_frustum(made *m) { m->root = keep(m, cone_new(v3(0.2, -1, 0.1), v3(-0.3, 0.8, 0.2), 0.3, 0.9)); }
static void make_plane(made *m) { m->root = keep(m, plane_new(v3(0, 0, 1), 0)); }
static void make_tilted_plane(made *m) { m->root = keep(m, plane_new(v3(1, -2, 3), 0.25)); }
static void make_disc(made *m) { m->root = keep(m, disc_new(v3(0.2, 0.1, -0.3), v3(1, 2, 3), 1)); }

static void make_box_minus_sphere(made *m)
{
    object *b = keep(m, box_new(v3(-1, -1, -1), v3(1, 1, 1)));
    object *s = keep(m, sphere_new(v3(1, 1, 1), 1.2));
    m->root = keep(m, csg_new(CSG_AND));
    csg_add(m->root, b, 0);
    csg_add(m->root, s, 1);
}

static const solid_kind kinds[] = {
    {"sphere", SOLID_CONVEX, make_sphere, {0.1, -0.2, 0.3}},
    {"ellipsoid", SOLID_CONVEX, make_ellipsoid, {0, 0, 0}},
    {"box", SOLID_CONVEX, make_box, {0, 0, 0}},
    {"cylinder", SOLID_CONVEX, make_cylinder, {0, 0, 0}},
    {"tilted cylinder", SOLID_CONVEX, make_tilted_cylinder, {0.05, 0.05, -0.05}},
    {"cone", SOLID_CONVEX, make_cone, {0, 0, -0.5}},
    {"frustum", SOLID_CONVEX, make_frustum, {-0.05, -0.1, 0.15}},
    {"plane", SOLID_FLAT, make_plane, {0, 0, 0}},
    {"tilted plane", SOLID_FLAT, make_tilted_plane, {0, 0, 0}},
    {"disc", SOLID_FLAT, make_disc, {0.2, 0.1, -0.3}},
    {"box minus sphere", SOLID_ANY, make_box_minus_sphere, {0, 0, 0}},
};

static void made_free(made *m)
{
    int i;
    for (i = 0; i < m->count; i++)
        m->parts[i]->ops->destroy(m->parts[i]);
}

/* Sample i's transform: a scale 1e-4 .. 1e6 (every third one stretched by
 * 0.03 to 30 along each axis), a rotation, a move up to 1e7. */
static xform sample_transform(uint64_t i, double *scale)
{
    double s = pow(10.0, hash_range(i, 101, -4, 6));
    vec3 factors = v3(s, s, s), degrees, offset;
    if (i % 3 == 0)
        factors = vec3_mul(factors, v3(pow(10.0, hash_range(i, 102, -1.5, 1.5)), pow(10.0, hash_range(i, 103, -1.5, 1.5)),
                                       pow(10.0, hash_range(i, 104, -1.5, 1.5))));
    degrees = v3(hash_range(i, 105, 0, 360), hash_range(i, 106, 0, 360), hash_range(i, 107, 0, 360));
    offset = i % 5 == 0 ? v3(0, 0, 0) : vec3_scale(hash_direction(i, 108), pow(10.0, hash_range(i, 110, -2, 7)));
    *scale = s;
    return xform_scale_rotate_move(factors, degrees, offset);
}

/* A unit direction on the given side of n (side > 0: along it), at least
 * 0.01 away from tangent so that a true second hit is not ~0 away. */
static vec3 direction_on_side(vec3 n, double side, uint64_t i, uint64_t stream)
{
    double c = hash_range(i, stream, 0.01, 1.0);
    vec3 t1, t2, d;
    double phi = hash_range(i, stream + 1, 0, 2 * RL_PI);
    orthonormal_basis(n, &t1, &t2);
    d = vec3_add(vec3_scale(t1, cos(phi) * sqrt(1 - c * c)), vec3_scale(t2, sin(phi) * sqrt(1 - c * c)));
    return vec3_normalize(vec3_add_scaled(d, n, side > 0 ? c : -c));
}

typedef struct tally {
    long secondary;
    long failures;
    char first_failure[320];
} tally;

static void record_failure(tally *t, const solid_kind *k, uint64_t i, const char *what, double scale, double err)
{
    if (t->failures++ == 0)
        snprintf(t->first_failure, sizeof t->first_failure, "%s sample %llu (scale %g, error bound %g): %s", k->name,
                 (unsigned long long)i, scale, err, what);
}

/* The side of the surface the line is on just after t = 0, by its own
 * crossings (those at t <= 0 are behind the origin). */
static int side_after_origin(const crossing_list *list)
{
    int i, inside = list->inside_at_start;
    for (i = 0; i < list->count && list->items[i].hit.t <= 0.0; i++)
        inside = list->items[i].entering;
    return inside;
}

/* One spawned ray from the hit point p, checked by class. Flat shapes must
 * not be hit again at all. For solids the test is exact, with no distance
 * threshold: the spawned origin must be on the side the ray leaves to, for
 * the inside test and for the crossings alike, and the first hit ahead
 * must cross back, not be the surface it started on. A convex solid is
 * never hit after leaving it, and always left after entering. */
static void check_spawned(const solid_kind *k, const object *o, vec3 p, vec3 n, double err, vec3 dir, uint64_t i,
                          double scale, geom_ctx *ctx, tally *t)
{
    vec3 origin = offset_ray_origin(p, n, dir, err);
    ray r = ray_make(origin, dir);
    hit h2;
    int found = object_intersect(o, &r, 0.0, INFINITY, &h2, ctx);
    int going_out = vec3_dot(n, dir) > 0.0, side, c;
    crossing_list list = {NULL, 0, 0, 0};
    t->secondary++;
    if (k->class == SOLID_FLAT) {
        if (found)
            record_failure(t, k, i, going_out ? "flat shape hit again (same side)" : "flat shape hit again (through)",
                           scale, err);
        return;
    }
    if (object_inside(o, origin) == going_out)
        record_failure(t, k, i, going_out ? "offset origin still inside" : "offset origin not inside", scale, err);
    require(object_crossings(o, &r, &list, ctx) == 0, "%s sample %llu: crossings failed", k->name, (unsigned long long)i);
    side = side_after_origin(&list);
    if (side == going_out)
        record_failure(t, k, i, going_out ? "crossings: the origin is still inside" : "crossings: the origin is outside",
                       scale, err);
    for (c = 0; c < list.count && list.items[c].hit.t <= 0.0; c++)
        continue;
    if (found && (c == list.count || list.items[c].hit.t != h2.t || list.items[c].entering != going_out))
        record_failure(t, k, i, "the first hit ahead does not cross back", scale, err);
    if (k->class == SOLID_CONVEX && found == going_out)
        record_failure(t, k, i, going_out ? "hit again after leaving a convex solid" : "no exit from a convex solid",
                       scale, err);
    free(list.items);
}

static void run_kind(const solid_kind *k, tally *t)
{
    geom_ctx ctx;
    uint64_t i, samples = (uint64_t)SAMPLES_PER_KIND;
    geom_ctx_init(&ctx);
    for (i = 0; i < samples; i++) {
        made m = {NULL, {NULL}, 0};
        double scale, size, err, arrival;
        xform x = sample_transform(i, &scale);
        vec3 local_target, target, origin, p, n, d;
        ray r;
        hit h;
        k->make(&m);
        object_apply_transform(m.root, &x);
        {
            bbox b = object_bounds(m.root);
            size = bbox_is_finite(b) ? vec3_max_abs(vec3_sub(b.hi, b.lo)) : scale;
        }
        /* A ray from outside towards a point near the shape, from close by
         * or far away; every fourth convex sample starts inside instead. */
        local_target = v3(hash_range(i, 1, -1.2, 1.2), hash_range(i, 2, -1.2, 1.2), hash_range(i, 3, -1.2, 1.2));
        if (i % 2)
            local_target = vec3_add_scaled(k->inside, local_target, 0.1); /* into the shape */
        target = affine_point(&m.root->xf.to_world, local_target);
        if (k->class == SOLID_CONVEX && i % 4 == 3) {
            origin = affine_point(&m.root->xf.to_world, vec3_add_scaled(k->inside, hash_direction(i, 4), 0.05));
            d = hash_direction(i, 5);
        } else {
            origin = vec3_add_scaled(target, hash_direction(i, 4), size * pow(10.0, hash_range(i, 6, -3, 3)));
            d = vec3_sub(target, origin);
        }
        r = ray_make(origin, d);
        if (!object_intersect(m.root, &r, 0.0, INFINITY, &h, &ctx)) {
            made_free(&m);
            continue;
        }
        p = hit_point(&h, &r);
        err = hit_point_error(&h, &r, p);
        n = hit_normal(&h, p);
        arrival = vec3_dot(n, d);
        /* Reflected: back to the side the ray came from; refracted: on. */
        check_spawned(k, m.root, p, n, err, direction_on_side(n, -arrival, i, 20), i, scale, &ctx, t);
        check_spawned(k, m.root, p, n, err, direction_on_side(n, arrival, i, 30), i, scale, &ctx, t);
        made_free(&m);
    }
    geom_ctx_free(&ctx);
}

START_TEST(test_reintersection)
{
    const solid_kind *k = &kinds[_i];
    tally t = {0, 0, ""};
    run_kind(k, &t);
    ck_assert_msg(t.failures == 0, "%ld of %ld spawned rays failed; first: %s", t.failures, t.secondary,
                  t.first_failure);
    /* Most samples must have produced a hit, or the test proves nothing. */
    ck_assert_msg(t.secondary > SAMPLES_PER_KIND, "%s: only %ld spawned rays", k->name, t.secondary);
}
END_TEST

/* The bound grows with the magnitudes, never a fixed epsilon: the same
 * hit scaled by 1e6 has a bound 1e6 times larger. */
START_TEST(test_error_bound_scales)
{
    object *small = sphere_new(v3(0, 0, 0), 1), *large = sphere_new(v3(0, 0, 0), 1e6);
    ray rs = ray_make(v3(-5, 0.3, 0), v3(1, 0, 0)), rl = ray_make(v3(-5e6, 0.3e6, 0), v3(1, 0, 0));
    geom_ctx ctx;
    hit hs, hl;
    double es, el;
    geom_ctx_init(&ctx);
    ck_assert(object_intersect(small, &rs, 0, INFINITY, &hs, &ctx));
    ck_assert(object_intersect(large, &rl, 0, INFINITY, &hl, &ctx));
    es = hit_point_error(&hs, &rs, hit_point(&hs, &rs));
    el = hit_point_error(&hl, &rl, hit_point(&hl, &rl));
    ck_assert_msg(es > 0 && es < 1e-12, "unit sphere bound %g", es);
    ck_assert_msg(fabs(el / es - 1e6) < 1e-3 * 1e6, "bound ratio %g", el / es);
    small->ops->destroy(small);
    large->ops->destroy(large);
    geom_ctx_free(&ctx);
}
END_TEST

Suite *suite_reintersection(void)
{
    Suite *s = suite_create("reintersection");
    TCase *tc = tcase_create("reintersection");
    tcase_add_loop_test(tc, test_reintersection, 0, (int)(sizeof kinds / sizeof kinds[0]));
    tcase_add_test(tc, test_error_bound_scales);
    suite_add_tcase(s, tc);
    return s;
}

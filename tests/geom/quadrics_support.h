/* Helpers shared by the quadric and CSG suites: rays, transforms, a
 * hash-based generator (no rand()), and checks on hits and crossings. */
#ifndef RAYLAB_TESTS_QUADRICS_SUPPORT_H
#define RAYLAB_TESTS_QUADRICS_SUPPORT_H

#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "geom/shape.h"
#include "raylab/affine.h"
#include "support.h"

/* An assertion for hot loops: check's ck_assert records every passing
 * assertion's location with the parent process (a write per call), which
 * costs seconds over millions of samples; this calls into check only when
 * the condition fails. */
#define require(cond, ...)                                                                                   \
    do {                                                                                                     \
        if (!(cond))                                                                                         \
            ck_abort_msg(__VA_ARGS__);                                                                       \
    } while (0)

static inline vec3 v3(double x, double y, double z) { return vec3_make(x, y, z); }

static inline ray ray_make(vec3 origin, vec3 direction)
{
    ray r;
    r.origin = origin;
    r.direction = direction;
    return r;
}

/* scale, then rotate (degrees), then move: the order a transform section
 * applies them in (4.6). */
static inline xform xform_scale_rotate_move(vec3 scale, vec3 degrees, vec3 offset)
{
    xform x = xform_scale(scale), r = xform_rotate(degrees), m = xform_move(offset);
    xform_then(&x, &r);
    xform_then(&x, &m);
    return x;
}

static inline object *transformed(object *o, xform x)
{
    object_apply_transform(o, &x);
    return o;
}

/* SplitMix64's finaliser (Steele, Lea and Flood 2014): a well-mixed 64-bit
 * hash of an index, so every sample is reproducible on its own. */
static inline uint64_t hash64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/* A uniform double in [0, 1) for sample `index`, stream `stream`. */
static inline double hash_uniform(uint64_t index, uint64_t stream)
{
    return (double)(hash64(index * 0x100000001b3ull ^ hash64(stream)) >> 11) * 0x1.0p-53;
}

static inline double hash_range(uint64_t index, uint64_t stream, double lo, double hi)
{
    return lo + (hi - lo) * hash_uniform(index, stream);
}

/* A uniform unit vector (Marsaglia's cylinder projection). */
static inline vec3 hash_direction(uint64_t index, uint64_t stream)
{
    double z = hash_range(index, stream, -1.0, 1.0);
    double phi = hash_range(index, stream + 1, 0.0, 2.0 * RL_PI);
    double s = sqrt(fmax(0.0, 1.0 - z * z));
    return vec3_make(s * cos(phi), s * sin(phi), z);
}

/* The nearest hit with tmin = 0 and no upper limit. */
static inline int first_hit(const object *o, vec3 origin, vec3 direction, hit *h, geom_ctx *ctx)
{
    ray r = ray_make(origin, direction);
    return object_intersect(o, &r, 0.0, INFINITY, h, ctx);
}

static inline double rel_error(double got, double expected)
{
    return fabs(got - expected) / fmax(1.0, fabs(expected));
}

#define ck_assert_near_msg(got, expected, tol, name)                                                         \
    ck_assert_msg(fabs((got) - (expected)) <= (tol), "%s: %s = %.17g, expected %.17g", (name), #got,       \
                  (double)(got), (double)(expected))

#define ck_assert_vec3_near_msg(v, e, tol, name)                                                             \
    do {                                                                                                     \
        vec3 v_ = (v), e_ = (e);                                                                             \
        ck_assert_msg(fabs(v_.x - e_.x) <= (tol) && fabs(v_.y - e_.y) <= (tol) && fabs(v_.z - e_.z) <= (tol), \
                      "%s: %s = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", (name), #v, v_.x,     \
                      v_.y, v_.z, e_.x, e_.y, e_.z);                                                         \
    } while (0)

/* One row of a ray table: a ray and what it should meet. hits is 0 (the
 * line misses), or the chord's two ends with their world normals and
 * parts. */
typedef struct ray_case {
    const char *name;
    vec3 origin, direction;
    int hits;
    double t_in, t_out;
    vec3 normal_in, normal_out;
    int part_in, part_out;
} ray_case;

/* Checks crossings (two, entering then leaving, at t_in and t_out with the
 * expected normals and parts), and the nearest hits for tmin = -inf and for
 * tmin between the two ends. */
static inline void check_ray_case(const object *o, const ray_case *c, double tol)
{
    geom_ctx ctx;
    crossing_list list = {NULL, 0, 0, 0};
    ray r = ray_make(c->origin, c->direction);
    hit h;
    int found;
    geom_ctx_init(&ctx);
    ck_assert_msg(object_crossings(o, &r, &list, &ctx) == 0, "%s: crossings failed", c->name);
    ck_assert_msg(list.inside_at_start == 0, "%s: inside at start", c->name);
    if (!c->hits) {
        ck_assert_msg(list.count == 0, "%s: %d crossings, expected none", c->name, list.count);
        ck_assert_msg(!object_intersect(o, &r, -INFINITY, INFINITY, &h, &ctx), "%s: unexpected hit at t = %.17g",
                      c->name, h.t);
    } else {
        vec3 p_in, p_out;
        ck_assert_msg(list.count == 2, "%s: %d crossings, expected 2", c->name, list.count);
        ck_assert_msg(list.items[0].entering && !list.items[1].entering, "%s: crossing directions", c->name);
        ck_assert_near_msg(list.items[0].hit.t, c->t_in, tol, c->name);
        ck_assert_near_msg(list.items[1].hit.t, c->t_out, tol, c->name);
        ck_assert_msg(list.items[0].hit.part == c->part_in, "%s: part in %d, expected %d", c->name,
                      list.items[0].hit.part, c->part_in);
        ck_assert_msg(list.items[1].hit.part == c->part_out, "%s: part out %d, expected %d", c->name,
                      list.items[1].hit.part, c->part_out);
        p_in = hit_point(&list.items[0].hit, &r);
        p_out = hit_point(&list.items[1].hit, &r);
        ck_assert_vec3_near_msg(hit_normal(&list.items[0].hit, p_in), c->normal_in, tol, c->name);
        ck_assert_vec3_near_msg(hit_normal(&list.items[1].hit, p_out), c->normal_out, tol, c->name);
        ck_assert_vec3_near_msg(p_in, ray_at(&r, c->t_in), tol * (1.0 + vec3_max_abs(p_in)), c->name);
        found = object_intersect(o, &r, -INFINITY, INFINITY, &h, &ctx);
        ck_assert_msg(found && h.t == list.items[0].hit.t, "%s: nearest hit is not the entry", c->name);
        if (c->t_out > c->t_in) {
            double between = 0.5 * (c->t_in + c->t_out);
            found = object_intersect(o, &r, between, INFINITY, &h, &ctx);
            ck_assert_msg(found && h.t == list.items[1].hit.t, "%s: hit from inside is not the exit", c->name);
            ck_assert_msg(object_inside(o, ray_at(&r, between)), "%s: the chord's middle is not inside", c->name);
        }
        ck_assert_msg(!object_intersect(o, &r, c->t_out, INFINITY, &h, &ctx), "%s: hit beyond the exit", c->name);
    }
    free(list.items);
    geom_ctx_free(&ctx);
}

#endif

/* The method table every shape kind exposes (Rayshade's one file per
 * primitive), rays, hits and the crossing lists CSG combines.
 *
 * Transforms are flattened: each primitive's xf maps its own space to the
 * world with every enclosing CSG transform and Deftransform included, so
 * every method takes and returns world-space quantities and transforms the
 * ray itself (ray_to_local). Ray directions are not renormalised in object
 * space, so t means the same in both spaces. */
#ifndef RAYLAB_GEOM_SHAPE_H
#define RAYLAB_GEOM_SHAPE_H

#include <stdint.h>
#include "raylab/bbox.h"
#include "raylab/error.h"
#include "raylab/scene.h"
#include "raylab/vec3.h"

typedef struct ray {
    vec3 origin, direction;
} ray;

static inline vec3 ray_at(const ray *r, double t) { return vec3_add_scaled(r->origin, r->direction, t); }

typedef enum shape_kind {
    SHAPE_SPHERE,
    SHAPE_ELLIPSOID,
    SHAPE_PLANE,
    SHAPE_BOX,
    SHAPE_TRIANGLE,
    SHAPE_TRIANGLELIST,
    SHAPE_DISC,
    SHAPE_CYLINDER,
    SHAPE_CONE,
    SHAPE_CSG,
    SHAPE_KIND_COUNT
} shape_kind;

typedef struct hit {
    double t;
    const object *object; /* the primitive whose surface was hit (never a CSG node) */
    int part;             /* primitive-specific: box face, cylinder side or cap, triangle index */
    int rank;             /* scene_intersect's: the top-level object's place in the file; else -1 */
    double u, v;          /* primitive-specific surface coordinates (triangle barycentrics) */
    int flipped;          /* the normal is reversed: invert or minus along the path (4.3.2) */
} hit;

/* A point where a ray crosses the surface of a closed solid. */
typedef struct crossing {
    hit hit;
    int entering; /* the ray goes from outside to inside here */
} crossing;

typedef struct crossing_list {
    crossing *items;
    int count, capacity;
    int inside_at_start; /* is the point at t = -infinity inside the solid? */
} crossing_list;

int crossing_list_push(crossing_list *list, const crossing *c); /* 0, or -1 when out of memory */

/* Per-render scratch space and counters for the geometry code; one per
 * render context, never shared, so nothing here is global. */
typedef struct geom_ctx {
    crossing_list **lists; /* a stack of reusable lists, grown on demand */
    int list_count, list_capacity, lists_in_use;
    unsigned long long tests[SHAPE_KIND_COUNT]; /* intersection tests by kind */
    int out_of_memory;                          /* set when a list could not grow */
    uint32_t *shaft_items;                      /* scene_shadow_shaft's list */
    int shaft_capacity;
} geom_ctx;

void geom_ctx_init(geom_ctx *ctx);
void geom_ctx_free(geom_ctx *ctx);
/* An empty list from the stack; NULL when out of memory. */
crossing_list *geom_ctx_acquire_list(geom_ctx *ctx);
/* Gives back the `count` most recently acquired lists. */
void geom_ctx_release_lists(geom_ctx *ctx, int count);

struct shape_ops {
    shape_kind kind;
    const char *name; /* as in scene files: "sphere" */
    int closed;       /* has an inside and outside: CSG and invert accept it */

    /* The nearest hit with tmin < t < tmax, or 0. Ignores o->inverted and
     * o->bounding (object_intersect handles them). */
    int (*intersect)(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx);
    /* Closed shapes: every crossing along the whole line (all t), sorted by
     * t, and whether t = -infinity is inside. Ignores o->inverted. Returns 0,
     * or -1 when out of memory. */
    int (*crossings)(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx);
    /* The hit point in world space, refined where the shape allows (a plane
     * projects it onto itself, a box snaps the face coordinate) so that a
     * surface at an exact coordinate yields that exact coordinate. NULL:
     * ray_at(r, h->t). */
    vec3 (*surface_point)(const object *o, const hit *h, const ray *r);
    /* The unit outward normal in world space at a hit on this primitive. */
    vec3 (*normal)(const object *o, const hit *h, vec3 point);
    /* Closed shapes: is a world point inside? Ignores o->inverted. */
    int (*inside)(const object *o, vec3 point);
    /* World bounds of the shape (infinite when unbounded). Ignores o->inverted. */
    bbox (*bounds)(const object *o);
    /* Optional: apply an enclosing transform to children (CSG). */
    int (*transform_children)(object *o, const xform *outer);
    /* Optional: after parsing, build what intersection needs. Returns 0, 1
     * when the shape is degenerate (the caller warns and leaves it out), or
     * -1 on failure with err filled. */
    int (*prepare)(object *o, rl_diagnostics *diag, rl_error *err);
    void (*destroy)(object *o);
    /* Optional: some hit with tmin < t < tmax, not necessarily the nearest
     * (shadow rays past an opaque shape: a mesh stops at the first
     * triangle). Returns 1 exactly when intersect would. NULL: intersect. */
    int (*any_hit)(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx);
    /* Optional: surface_point and the outward normal at once, where one
     * computation serves both (the sphere's radial direction). NULL: the
     * two. */
    void (*surface)(const object *o, const hit *h, const ray *r, vec3 *point, vec3 *normal);
};

/* Base defaults: identity transform, no texture, shadows on, not inverted. */
void object_init(object *o, const shape_ops *ops);

/* Runs ops->prepare (0 keep, 1 degenerate, -1 error) and, for a kept
 * object, caches what the tracer needs of it (its extent). */
int object_prepare(object *o, rl_diagnostics *diag, rl_error *err);

/* An enclosing transform (a CSG's end transform, Deftransform): moves the
 * object, its texture frame and its bounding volume; recurses into CSG
 * children. Returns 0. */
int object_apply_transform(object *o, const xform *outer);

/* The ray in the object's own space (direction not renormalised). */
static inline ray ray_to_local(const object *o, const ray *r)
{
    ray local;
    if (o->xf.is_identity)
        return *r;
    local.origin = affine_point(&o->xf.to_local, r->origin);
    local.direction = affine_vector(&o->xf.to_local, r->direction);
    return local;
}

/* A normal from object space to world space, normalised. */
static inline vec3 normal_to_world(const object *o, vec3 n)
{
    if (o->xf.is_identity)
        return vec3_normalize(n);
    return vec3_normalize(affine_normal(&o->xf.to_local, n));
}

static inline vec3 point_to_world(const object *o, vec3 p)
{
    return o->xf.is_identity ? p : affine_point(&o->xf.to_world, p);
}

static inline vec3 point_to_local(const object *o, vec3 p)
{
    return o->xf.is_identity ? p : affine_point(&o->xf.to_local, p);
}

/* The wrappers the tracer and CSG call: they honour the user's bounding
 * volume (4.8), inversion (4.3.2) and count the test. */
int object_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx);
/* object_intersect's answer (is there a hit?) by ops->any_hit where there
 * is one: the hit found need not be the nearest. */
int object_occludes(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx);
int object_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx);
int object_inside(const object *o, vec3 point);
bbox object_bounds(const object *o);
/* The unit normal at a hit, facing out of the solid as inverted/minus leave it. */
vec3 hit_normal(const hit *h, vec3 point);
/* The refined world point of a hit (ops->surface_point or ray_at). */
vec3 hit_point(const hit *h, const ray *r);
/* hit_point and hit_normal at that point, by ops->surface where there is one. */
void hit_surface(const hit *h, const ray *r, vec3 *point, vec3 *normal);

/* A bound on the absolute error of a computed hit point: a small multiple
 * of the machine epsilon times the magnitudes that went into it (the point,
 * the ray origin, t times the direction, the size of the shape's bounds,
 * and the object's transform). Never a fixed epsilon, so scenes behave
 * alike at scale 1e-4 and 1e6 (docs/geometry.md, "Hit point error"). */
double hit_point_error(const hit *h, const ray *r, vec3 point);

/* Where a secondary ray leaving `point` in `direction` starts: moved off the
 * surface along the geometric normal, to the side the ray leaves by, by
 * `error`, so that it cannot hit the same surface at t ~ 0. */
vec3 offset_ray_origin(vec3 point, vec3 normal, vec3 direction, double error);

/* Does the ray meet the user's bounding volume at all (for any t > tmin)? */
int bounding_volume_hit(const bounding_volume *b, const ray *r, double tmin, double tmax);

/* World bounds of a local-space box under a transform (rounded outward). */
bbox bbox_transform(const xform *xf, bbox local);

/* The box widened by a few ulps of its coordinates, so that bounds computed
 * with rounding still contain the shape. Infinite and empty boxes stay. */
bbox bbox_round_outward(bbox b);

/* The roots t0 <= t1 of a t^2 + 2 b t + c = 0 (a != 0), given its
 * discriminant b^2 - a c >= 0 computed by the caller in whatever stable form
 * the shape allows. Cancellation-free: q = -(b + sign(b) sqrt(disc)), roots
 * q / a and c / q (Press et al., Numerical Recipes, 5.6; Haines, Guenther and
 * Akenine-Moller, "Precision Improvements for Ray/Sphere Intersection", Ray
 * Tracing Gems ch. 7, 2019). */
static inline void quadratic_roots(double a, double b, double c, double discriminant, double *t0, double *t1)
{
    double q = -(b + copysign(sqrt(discriminant), b));
    double r0, r1;
    if (q == 0.0) {
        /* b == 0 and a double root: both are -b / a, which is 0. */
        *t0 = *t1 = -b / a;
        return;
    }
    r0 = q / a;
    r1 = c / q;
    /* fmin and fmax by comparisons (libm's are calls), a NaN giving way to
     * the other root as there; r0 is never 0, so no -0/+0 tie arises. */
    *t0 = r1 < r0 || r0 != r0 ? r1 : r0;
    *t1 = r1 > r0 || r0 != r0 ? r1 : r0;
}

/* The part of a line inside a convex closed shape: from t_in, where it
 * enters through part_in, to t_out >= t_in, where it leaves through
 * part_out (t_in == t_out when it only touches). Every bounded primitive
 * computes one; these turn it into the intersect and crossings results. */
typedef struct chord {
    double t_in, t_out;
    int part_in, part_out;
} chord;

/* The nearest of the chord's ends with tmin < t < tmax, as a hit on o. */
int chord_nearest_hit(const chord *c, const object *o, double tmin, double tmax, hit *out);
/* The chord as a crossing list (entering at t_in, leaving at t_out; the
 * point at t = -infinity is outside). Returns 0 or -1 (out of memory). */
int chord_crossings(const chord *c, const object *o, crossing_list *out);
/* An empty hit on o with the given t and part. */
static inline hit hit_make(const object *o, double t, int part)
{
    hit h;
    h.t = t;
    h.object = o;
    h.part = part;
    h.rank = -1;
    h.u = h.v = 0.0;
    h.flipped = 0;
    return h;
}

#endif

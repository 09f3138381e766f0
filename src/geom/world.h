/* The world as the tracer sees it: every top-level object, the bounded ones
 * in a bounding volume hierarchy (surface area heuristic), the unbounded
 * ones (planes, ...) in a list beside it. */
#ifndef RAYLAB_GEOM_WORLD_H
#define RAYLAB_GEOM_WORLD_H

#include "geom/shape.h"

/* Prepares every object (dropping degenerate ones with a warning naming
 * their line) and builds the hierarchy. Returns 0, or -1 with err. */
int scene_prepare(scene *s, rl_diagnostics *diag, rl_error *err);

typedef struct world_options {
    /* 0: every object goes into the linear list (for benchmarks and for
     * checking the hierarchy against brute force). */
    int use_hierarchy;
} world_options;

/* scene_prepare with a choice; scene_prepare uses the hierarchy. Calling
 * it again frees and rebuilds the world and runs each object's prepare
 * again, so prepare methods must be idempotent (triangle's and
 * trianglelist's are). */
int scene_prepare_with_options(scene *s, const world_options *options, rl_diagnostics *diag, rl_error *err);

/* Frees what scene_prepare built (scene_free calls it). */
void scene_geometry_free(scene_geometry *g);

/* The nearest hit along the ray with tmin < t < tmax. Of hits at exactly
 * the same distance, the object written first in the file wins, with or
 * without the hierarchy. Before scene_prepare: a linear search. */
int scene_intersect(const scene *s, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx);

/* scene_intersect(s, r, 0, infinity, out, ctx), bit for bit, for a ray
 * from the camera's location (4.11.1; any other ray is passed on to it):
 * found through the buffer of that location (geom/light_buffer.h), whose
 * cells list what a ray in each direction may meet. */
int scene_intersect_from_eye(const scene *s, const ray *r, hit *out, geom_ctx *ctx);

/* scene_intersect(s, r, 0, infinity, out, ctx) for a ray that leaves the
 * surface of the object of rank near_rank (its place in the file; -1:
 * none): a ray inside a glass sphere that nothing else comes near meets the
 * sphere or an unbounded object, without the hierarchy; a ray that leaves
 * another bounded object searches the hierarchy from that object's leaf up
 * (docs/geometry.md, "Rays that leave an object": the same hit). */
int scene_intersect_near(const scene *s, const ray *r, int near_rank, hit *out, geom_ctx *ctx);

/* For shadow rays (4.9.1, 4.4.9): the light that passes between tmin and
 * tmax, the product of the filters of every shadow-casting surface in
 * between (noshadow surfaces are ignored); black as soon as an opaque one
 * is met. One pass over the hierarchy finds them all; when two or more
 * objects let filtered light through, they are met in the order of the
 * nearest-hit traversal, so that the product is rounded the same way on
 * every run. */
rgb scene_transmission(const scene *s, const ray *r, double tmin, double tmax, geom_ctx *ctx);

/* The same for a shadow ray from r->origin to light s->lights[light_index]
 * (its location, or a point of its disc for a soft light, 4.10.3), tmax the
 * distance between them: scene_transmission(s, r, 0, tmax, ctx), bit for
 * bit, found through the light's buffer (geom/light_buffer.h) where it has
 * one. */
rgb scene_light_transmission(const scene *s, int light_index, const ray *r, double tmax, geom_ctx *ctx);

/* The objects the shadow rays of a soft light from one point can meet:
 * every ray from `origin` to a point within `radius` of `light` (4.10.3).
 * Returns 1 and fills *out (its items live in ctx until the next call), or
 * 0 when the shaft cannot answer (two or more objects filter light, no
 * hierarchy, or out of range): use scene_light_transmission. */
typedef struct shadow_shaft {
    const uint32_t *items; /* bounded entries, in the hierarchy's leaf order */
    uint32_t count;
    const uint32_t *unbounded; /* the unbounded entries the rays may meet */
    uint32_t unbounded_count;
    double reach; /* longer rays are passed to the hierarchy */
    /* Nothing in it, and every ray to the disc within reach: each ray's
     * transmission is 1 1 1 exactly, without being cast. */
    int clear;
} shadow_shaft;

int scene_shadow_shaft(const scene *s, vec3 origin, vec3 light, double radius, shadow_shaft *out, geom_ctx *ctx);

/* scene_transmission(s, r, 0, tmax, ctx), bit for bit, for a ray from the
 * shaft's origin to a point within its radius of the light. */
rgb scene_shaft_transmission(const scene *s, const shadow_shaft *shaft, const ray *r, double tmax, geom_ctx *ctx);

/* Statistics of the hierarchy for benchmarks. */
typedef struct world_stats {
    int bounded_objects, unbounded_objects, nodes;
    double build_seconds;
    int left_out_objects;   /* degenerate, warned about and not traced */
    int depth;              /* levels of the hierarchy below its root */
    double prepare_seconds; /* the objects' own prepare (trianglelist hierarchies) */
    int alone_spheres;      /* glass spheres nothing bounded comes near (scene_intersect_near) */
} world_stats;

void scene_world_stats(const scene *s, world_stats *out);

#endif

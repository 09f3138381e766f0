/* 4.2.2 Ellipsoid: a sphere stretched by its three radii along x, y and z.
 * Intersected as the unit sphere in the space scaled by 1 / radii (t is the
 * same there); the normal is the gradient of |(p - centre) / radii|^2, the
 * scaling's inverse transpose applied to the unit sphere's normal. */
#include "geom/ellipsoid.h"

#include <stdlib.h>

#include "geom/sphere.h"

/* Componentwise a / b. */
static vec3 vec3_divide(vec3 a, vec3 b) { return vec3_make(a.x / b.x, a.y / b.y, a.z / b.z); }

static int ellipsoid_chord(const object *o, const ray *r, chord *out)
{
    const ellipsoid_shape *e = (const ellipsoid_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 oc = vec3_divide(vec3_sub(local.origin, e->centre), e->radii);
    vec3 d = vec3_divide(local.direction, e->radii);
    if (!sphere_line_chord(oc, d, 1.0, &out->t_in, &out->t_out))
        return 0;
    out->part_in = out->part_out = 0;
    return 1;
}

static int ellipsoid_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    return ellipsoid_chord(o, r, &c) && chord_nearest_hit(&c, o, tmin, tmax, out);
}

static int ellipsoid_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    out->count = 0;
    out->inside_at_start = 0;
    if (!ellipsoid_chord(o, r, &c))
        return 0;
    return chord_crossings(&c, o, out);
}

/* Re-projected onto the surface along the unit sphere's radius. */
static vec3 ellipsoid_surface_point(const object *o, const hit *h, const ray *r)
{
    const ellipsoid_shape *e = (const ellipsoid_shape *)o;
    ray local = ray_to_local(o, r);
    vec3 unit = vec3_normalize(vec3_divide(vec3_sub(ray_at(&local, h->t), e->centre), e->radii));
    if (unit.x == 0.0 && unit.y == 0.0 && unit.z == 0.0)
        return ray_at(r, h->t);
    return point_to_world(o, vec3_add(e->centre, vec3_mul(unit, e->radii)));
}

static vec3 ellipsoid_normal(const object *o, const hit *h, vec3 point)
{
    const ellipsoid_shape *e = (const ellipsoid_shape *)o;
    vec3 scaled = vec3_divide(vec3_sub(point_to_local(o, point), e->centre), e->radii);
    (void)h;
    return normal_to_world(o, vec3_divide(scaled, e->radii));
}

static int ellipsoid_inside(const object *o, vec3 point)
{
    const ellipsoid_shape *e = (const ellipsoid_shape *)o;
    vec3 scaled = vec3_divide(vec3_sub(point_to_local(o, point), e->centre), e->radii);
    return vec3_dot(scaled, scaled) <= 1.0;
}

/* The ellipsoid is centre + L diag(radii) (unit ball): its half extent
 * along world axis i is the length of row i of L diag(radii). */
static bbox ellipsoid_bounds(const object *o)
{
    const ellipsoid_shape *e = (const ellipsoid_shape *)o;
    const double (*m)[4] = o->xf.to_world.m;
    vec3 centre = point_to_world(o, e->centre);
    vec3 half = e->radii;
    if (!o->xf.is_identity) {
        double h[3];
        int i;
        for (i = 0; i < 3; i++) {
            vec3 row = vec3_mul(vec3_make(m[i][0], m[i][1], m[i][2]), e->radii);
            h[i] = vec3_length(row);
        }
        half = vec3_make(h[0], h[1], h[2]);
    }
    return bbox_round_outward(bbox_make(vec3_sub(centre, half), vec3_add(centre, half)));
}

static void ellipsoid_destroy(object *o) { free(o); }

const shape_ops ellipsoid_ops = {
    .kind = SHAPE_ELLIPSOID,
    .name = "ellipsoid",
    .closed = 1,
    .intersect = ellipsoid_intersect,
    .crossings = ellipsoid_crossings,
    .surface_point = ellipsoid_surface_point,
    .normal = ellipsoid_normal,
    .inside = ellipsoid_inside,
    .bounds = ellipsoid_bounds,
    .destroy = ellipsoid_destroy,
};

object *ellipsoid_new(vec3 centre, vec3 radii)
{
    ellipsoid_shape *e = malloc(sizeof *e);
    if (!e)
        return NULL;
    object_init(&e->base, &ellipsoid_ops);
    e->centre = centre;
    e->radii = radii;
    return &e->base;
}

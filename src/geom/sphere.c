/* 4.2.1 Sphere: the points within radius of the centre. Intersected in the
 * sphere's own space; the hit point is re-projected onto the surface. */
#include "geom/sphere.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

static int sphere_chord(const object *o, const ray *r, chord *out)
{
    const sphere_shape *s = (const sphere_shape *)o;
    ray local = ray_to_local(o, r);
    if (!sphere_line_chord(vec3_sub(local.origin, s->centre), local.direction, s->radius, &out->t_in, &out->t_out))
        return 0;
    out->part_in = out->part_out = 0;
    return 1;
}

static int sphere_intersect(const object *o, const ray *r, double tmin, double tmax, hit *out, geom_ctx *ctx)
{
    const sphere_shape *s = (const sphere_shape *)o;
    ray local = ray_to_local(o, r);
    double t;
    (void)ctx;
    if (!sphere_ray_nearest(vec3_sub(local.origin, s->centre), local.direction, s->radius, tmin, tmax, &t))
        return 0;
    *out = hit_make(o, t, 0);
    return 1;
}

static int sphere_crossings(const object *o, const ray *r, crossing_list *out, geom_ctx *ctx)
{
    chord c;
    (void)ctx;
    out->count = 0;
    out->inside_at_start = 0;
    if (!sphere_chord(o, r, &c))
        return 0;
    return chord_crossings(&c, o, out);
}

/* docs/geometry.md, "Hit point error and ray offsets":
 * The point moved onto the sphere along its radius, so that its
 * error no longer grows with the distance the ray travelled. */
static vec3 sphere_surface_along(const object *o, const hit *h, const ray *r, vec3 *radial)
{
    const sphere_shape *s = (const sphere_shape *)o;
    vec3 at; /* the hit in the sphere's space (no copy of the ray when untransformed) */
    if (o->xf.is_identity) {
        at = ray_at(r, h->t);
    } else {
        ray local = ray_to_local(o, r);
        at = ray_at(&local, h->t);
    }
    *radial = vec3_normalize(vec3_sub(at, s->centre));
    if (radial->x == 0.0 && radial->y == 0.0 && radial->z == 0.0)
        return ray_at(r, h->t);
    return point_to_world(o, vec3_add_scaled(s->centre, *radial, s->radius));
}

static vec3 sphere_surface_point(const object *o, const hit *h, const ray *r)
{
    vec3 radial;
    return sphere_surface_along(o, h, r, &radial);
}

static vec3 sphere_normal(const object *o, const hit *h, vec3 point)
{
    const sphere_shape *s = (const sphere_shape *)o;
    (void)h;
    return normal_to_world(o, vec3_sub(point_to_local(o, point), s->centre));
}

/* The point and, for an untransformed sphere, the unit radial direction
 * that put it there as the normal (not normalised again from the point:
 * the same direction, within an ulp or so). */
static void sphere_surface(const object *o, const hit *h, const ray *r, vec3 *point, vec3 *normal)
{
    vec3 radial;
    *point = sphere_surface_along(o, h, r, &radial);
    if (o->xf.is_identity && !(radial.x == 0.0 && radial.y == 0.0 && radial.z == 0.0))
        *normal = radial;
    else
        *normal = sphere_normal(o, h, *point);
}

static int sphere_inside(const object *o, vec3 point)
{
    const sphere_shape *s = (const sphere_shape *)o;
    vec3 d = vec3_sub(point_to_local(o, point), s->centre);
    return vec3_dot(d, d) <= s->radius * s->radius;
}

/* The image of the ball under L p + T is an ellipsoid whose half extent
 * along world axis i is the radius times the length of row i of L. */
static bbox sphere_bounds(const object *o)
{
    const sphere_shape *s = (const sphere_shape *)o;
    const double (*m)[4] = o->xf.to_world.m;
    vec3 centre = point_to_world(o, s->centre);
    vec3 half;
    if (o->xf.is_identity)
        half = vec3_make(s->radius, s->radius, s->radius);
    else
        half = vec3_make(s->radius * sqrt(m[0][0] * m[0][0] + m[0][1] * m[0][1] + m[0][2] * m[0][2]),
                         s->radius * sqrt(m[1][0] * m[1][0] + m[1][1] * m[1][1] + m[1][2] * m[1][2]),
                         s->radius * sqrt(m[2][0] * m[2][0] + m[2][1] * m[2][1] + m[2][2] * m[2][2]));
    return bbox_round_outward(bbox_make(vec3_sub(centre, half), vec3_add(centre, half)));
}

static void sphere_destroy(object *o) { free(o); }

const shape_ops sphere_ops = {
    .kind = SHAPE_SPHERE,
    .name = "sphere",
    .closed = 1,
    .intersect = sphere_intersect,
    .crossings = sphere_crossings,
    .surface_point = sphere_surface_point,
    .normal = sphere_normal,
    .surface = sphere_surface,
    .inside = sphere_inside,
    .bounds = sphere_bounds,
    .destroy = sphere_destroy,
};

object *sphere_new(vec3 centre, double radius)
{
    sphere_shape *s = malloc(sizeof *s);
    if (!s)
        return NULL;
    object_init(&s->base, &sphere_ops);
    s->centre = centre;
    s->radius = radius;
    return &s->base;
}

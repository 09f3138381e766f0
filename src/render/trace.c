/* The Whitted tracer (1.2, docs/shading.md). The colour of a ray is linear
 * in the colours of the rays it spawns,
 *     C = fog * F + (1 - fog) * (local + reflect * C_reflected + filter * C_refracted),
 * so instead of recursing the tracer keeps an explicit stack of rays, each
 * with the weight its colour carries into the pixel, and adds every ray's
 * own part straight into the pixel. Any recdepth, even 100000 between two
 * mirrors, runs in constant C stack. */
#include <math.h>

#include "geom/world.h"
#include "render/render_internal.h"
#include "render/rng.h"
#include "shade/lighting.h"
#include "util/grow.h"

static void push_ray(render_ctx *ctx, const pending_ray *pr)
{
    if (ctx->stack_count == ctx->stack_capacity) {
        pending_ray *grown =
            rl_grow_array(ctx->stack, &ctx->stack_capacity, ctx->stack_count + 1, sizeof *ctx->stack);
        if (!grown) {
            ctx->out_of_memory = 1;
            return;
        }
        ctx->stack = grown;
    }
    ctx->stack[ctx->stack_count++] = *pr;
}

/* The shadow ray from `from` to `to` (4.9.1, 4.4.9: shadow-casting
 * surfaces in between multiply the light by their filter; an opaque one
 * stops it; refraction does not bend shadow rays), and its length; 0 when
 * the two points are the same (the light passes). */
static inline int shadow_ray(render_ctx *ctx, vec3 from, vec3 to, ray *r, double *distance)
{
    vec3 delta = vec3_sub(to, from);
    *distance = vec3_length(delta);
    ctx->stats.shadow_rays++;
    if (*distance == 0.0)
        return 0;
    r->origin = from;
    r->direction = vec3_scale(delta, 1.0 / *distance);
    return 1;
}

/* The light that reaches `from` from light light_index at `to`. */
static rgb shadow_transmission(render_ctx *ctx, vec3 from, vec3 to, int light_index)
{
    ray r;
    double distance;
    if (!shadow_ray(ctx, from, to, &r, &distance))
        return rgb_make(1.0, 1.0, 1.0);
    return scene_light_transmission(ctx->scene, light_index, &r, distance, &ctx->geom);
}

/* The same to a point `to` of a soft light's disc, through the shaft of
 * `from` (NULL: the hierarchy). */
static rgb soft_shadow_transmission(render_ctx *ctx, vec3 from, vec3 to, const shadow_shaft *shaft)
{
    ray r;
    double distance;
    if (!shadow_ray(ctx, from, to, &r, &distance))
        return rgb_make(1.0, 1.0, 1.0);
    if (!shaft)
        return scene_transmission(ctx->scene, &r, 0.0, distance, &ctx->geom);
    return scene_shaft_transmission(ctx->scene, shaft, &r, distance, &ctx->geom);
}

/* The mean of the (softness + 1)^2 shadow rays over a soft light's disc
 * (4.10.3), from p = origin. */
static rgb soft_light_transmission(render_ctx *ctx, const light *l, int light_index, vec3 origin, uint64_t id)
{
    rgb sum = rgb_make(0.0, 0.0, 0.0);
    light_disc disc;
    shadow_shaft shaft;
    int i, j, cells = l->softness + 1, by_shaft;
    light_disc_facing(&disc, l->location, l->size, l->softness, origin);
    /* every ray ends within the disc's radius of the light */
    by_shaft = scene_shadow_shaft(ctx->scene, origin, l->location, 0.5 * l->size, &shaft, &ctx->geom);
    if (by_shaft && shaft.clear) {
        /* every ray would give 1 1 1: the sum below is exactly cells^2 */
        double rays = (double)cells * cells;
        ctx->stats.shadow_rays += (unsigned long long)cells * (unsigned long long)cells;
        return rgb_scale(rgb_make(rays, rays, rays), 1.0 / ((double)cells * cells));
    }
    for (j = 0; j < cells; j++) {
        for (i = 0; i < cells; i++) {
            /* one hash of (ray, light, cell) gives both coordinates of the jitter */
            uint64_t key = ((uint64_t)light_index << 32 | (uint64_t)(j * cells + i)) ^ ((uint64_t)RNG_SOFT_SHADOW << 60);
            uint64_t h = rng_hash2(id, key);
            double u = rng_unit_high(h), v = rng_unit_low(h);
            vec3 target = light_disc_sample(&disc, i, j, l->jitter, u, v);
            sum = rgb_add(sum, soft_shadow_transmission(ctx, origin, target, by_shaft ? &shaft : NULL));
        }
    }
    return rgb_scale(sum, 1.0 / ((double)cells * cells));
}

/* The unshadowed part of a light seen from p: one shadow ray for a point
 * light, the mean over its disc for a soft one. */
static inline rgb light_transmission(render_ctx *ctx, const light *l, int light_index, vec3 origin, uint64_t id)
{
    /* light_is_point, written out: the call moved gcc's link-time
     * inlining of the tracer (14 million more instructions on the sphere
     * grid, docs/performance.md, "The fourth round") */
    if (l->softness == 0 || l->size <= 0.0)
        return shadow_transmission(ctx, origin, l->location, light_index);
    return soft_light_transmission(ctx, l, light_index, origin, id);
}

/* Everything a hit needs for shading. */
typedef struct shading_point {
    vec3 point;
    vec3 normal;   /* unit, facing the incoming ray */
    int entering;  /* the ray meets the outside of the surface (4.3.2) */
    double error;  /* bound on the point's error, for ray offsets */
    const texture *texture;
    rgb color;     /* the texture's colour at the point */
    int rank;      /* the hit object's place in the file: the rays it spawns leave it */
} shading_point;

static void shading_point_init(const pending_ray *pr, const hit *h, shading_point *sp)
{
    vec3 outward;
    hit_surface(h, &pr->r, &sp->point, &outward);
    /* Which side the ray meets decides entering or leaving; invert has
     * already flipped the outward normal (4.3.2). */
    sp->entering = vec3_dot(outward, pr->r.direction) < 0.0;
    sp->normal = sp->entering ? outward : vec3_neg(outward);
    sp->error = hit_point_error(h, &pr->r, sp->point);
    sp->texture = h->object->texture;
    sp->rank = h->rank;
}

/* ambient + the lights (4.4.5-4.4.8), before fog. */
static rgb local_light(render_ctx *ctx, const pending_ray *pr, const shading_point *sp)
{
    const scene *s = ctx->scene;
    vec3 to_eye = vec3_neg(pr->r.direction);
    rgb local = ambient_contribution(sp->texture, sp->color);
    int i;
    for (i = 0; i < s->light_count; i++) {
        const light *l = &s->lights[i];
        vec3 to_light = vec3_sub(l->location, sp->point);
        vec3 origin;
        rgb through;
        if (vec3_dot(to_light, sp->normal) <= 0.0)
            continue; /* the light is behind the surface: no diffuse, no highlight */
        to_light = vec3_normalize(to_light);
        origin = offset_ray_origin(sp->point, sp->normal, to_light, sp->error);
        through = light_transmission(ctx, l, i, origin, pr->id);
        if (rgb_is_black(through))
            continue;
        local = rgb_add(local, light_contribution(sp->texture, sp->color, sp->normal, to_light, to_eye, l->color,
                                                  through));
    }
    return local;
}

/* Inline (a hint gcc's link-time inliner takes): out of line it cost the
 * sphere grid 12 million instructions (docs/performance.md, "The fifth
 * round"). */
static inline void spawn(render_ctx *ctx, const pending_ray *parent, const shading_point *sp, vec3 direction,
                         rgb weight, uint64_t kind, unsigned long long *counter)
{
    pending_ray child;
    if (rgb_max_component(weight) < ctx->settings.weight_cutoff) {
        ctx->stats.rays_cut_off++;
        return;
    }
    child.r.direction = direction;
    child.r.origin = offset_ray_origin(sp->point, sp->normal, direction, sp->error);
    child.weight = weight;
    child.depth = parent->depth + 1;
    child.near_rank = sp->rank;
    child.id = ctx->ray_ids_used ? rng_hash2(parent->id, kind) : parent->id; /* no soft light: nothing reads it */
    (*counter)++;
    push_ray(ctx, &child);
}

/* 4.4.4, 4.4.9, 4.4.10: the mirrored and the refracted ray. */
static void spawn_children(render_ctx *ctx, const pending_ray *pr, const shading_point *sp, rgb keep)
{
    const texture *t = sp->texture;
    vec3 d = pr->r.direction;
    if (pr->depth >= ctx->settings.recdepth)
        return;
    if (texture_reflects(t))
        spawn(ctx, pr, sp, reflect_direction(d, sp->normal), rgb_mul(keep, t->reflect), RNG_CHILD_RAY + 1,
              &ctx->stats.reflected_rays);
    if (texture_filters(t)) {
        double eta = sp->entering ? 1.0 / t->ior : t->ior;
        vec3 refracted;
        if (t->ior == 1.0)
            refracted = d;
        else if (!refract_direction(d, sp->normal, eta, &refracted))
            refracted = reflect_direction(d, sp->normal); /* total internal reflection */
        spawn(ctx, pr, sp, refracted, rgb_mul(keep, t->filter), RNG_CHILD_RAY + 2, &ctx->stats.refracted_rays);
    }
}

/* One ray: adds its own part to the pixel and pushes the rays it spawns. */
static void trace_pending(render_ctx *ctx, const pending_ray *pr, rgb *pixel)
{
    const render_settings *rs = &ctx->settings;
    shading_point sp;
    hit h;
    double fog;
    rgb keep;
    /* depth 1: a camera ray, from the camera's location */
    if (!(pr->depth == 1 ? scene_intersect_from_eye(ctx->scene, &pr->r, &h, &ctx->geom)
                         : scene_intersect_near(ctx->scene, &pr->r, pr->near_rank, &h, &ctx->geom))) {
        /* 4.12.12: with fog, a ray to infinity sees only fog. */
        *pixel = rgb_add(*pixel, rgb_mul(pr->weight, rs->fog_distance > 0.0 ? rs->fog_color : rs->background));
        return;
    }
    shading_point_init(pr, &h, &sp);
    fog = fog_intensity(h.t, rs->fog_distance);
    if (fog > 0.0)
        *pixel = rgb_add(*pixel, rgb_scale(rgb_mul(pr->weight, rs->fog_color), fog));
    keep = fog > 0.0 ? rgb_scale(pr->weight, 1.0 - fog) : pr->weight; /* (x * 1.0 is x) */
    if (rs->quickscan) {
        /* 4.12.9: the colormap's colour at 0, lit from the eye. */
        rgb base = colormap_lookup(&sp.texture->map, 0.0);
        double facing = -vec3_dot(sp.normal, pr->r.direction);
        *pixel = rgb_add(*pixel, rgb_mul(keep, rgb_scale(base, facing)));
        return;
    }
    /* A texture of one colour needs no point in texture space (and once
     * prepared, no call). */
    if (sp.texture->prepared_uniform)
        sp.color = sp.texture->prepared_color;
    else if (texture_is_uniform(sp.texture))
        sp.color = texture_uniform_color(sp.texture);
    else
        sp.color = texture_color_at(sp.texture, affine_point(&h.object->world_to_texture, sp.point));
    *pixel = rgb_add(*pixel, rgb_mul(keep, local_light(ctx, pr, &sp)));
    spawn_children(ctx, pr, &sp, keep);
}

rgb trace_camera_ray(render_ctx *ctx, const ray *r, uint64_t id)
{
    rgb pixel = rgb_make(0.0, 0.0, 0.0);
    pending_ray pr;
    int base = ctx->stack_count;
    pr.r = *r;
    pr.weight = rgb_make(1.0, 1.0, 1.0);
    pr.depth = 1;
    pr.near_rank = -1;
    pr.id = id;
    ctx->stats.camera_rays++;
    /* the camera ray first, then the rays it spawns, last pushed first (the
     * camera ray needs no trip through the stack) */
    for (;;) {
        trace_pending(ctx, &pr, &pixel);
        if (ctx->stack_count == base)
            return pixel;
        pr = ctx->stack[--ctx->stack_count];
    }
}

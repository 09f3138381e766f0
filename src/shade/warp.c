/* 4.6 for textures: a sequence of scale/move/rotate (merged into affine
 * maps) and the texture-only whirl (4.6.4) and twist (4.6.5). A step maps
 * the texture's own space to the space it lives in; lookups go the other
 * way, through the inverse of each step, last step first. */
#include <stdlib.h>
#include <string.h>

#include "raylab/texture.h"
#include "util/grow.h"

void warp_init(warp *w)
{
    w->steps = NULL;
    w->count = 0;
    w->capacity = 0;
}

void warp_free(warp *w)
{
    free(w->steps);
    warp_init(w);
}

int warp_copy(warp *dst, const warp *src)
{
    warp_init(dst);
    if (src->count == 0)
        return 0;
    dst->steps = rl_grow_array(NULL, &dst->capacity, src->count, sizeof *dst->steps);
    if (!dst->steps) {
        warp_init(dst);
        return -1;
    }
    memcpy(dst->steps, src->steps, (size_t)src->count * sizeof *dst->steps);
    dst->count = src->count;
    return 0;
}

/* 4.6.6 none: the sequence becomes empty (the memory stays for reuse). */
void warp_clear(warp *w) { w->count = 0; }

static warp_step *warp_push(warp *w)
{
    warp_step *grown = rl_grow_array(w->steps, &w->capacity, w->count + 1, sizeof *w->steps);
    if (!grown)
        return NULL;
    w->steps = grown;
    memset(&w->steps[w->count], 0, sizeof *w->steps);
    return &w->steps[w->count++];
}

/* Consecutive affine steps become one xform ("the last, then this"), so a
 * lookup pays for one matrix however many scale/move/rotate were written. */
int warp_append_affine(warp *w, const xform *step)
{
    warp_step *s;
    if (step->is_identity)
        return 0;
    if (w->count > 0 && w->steps[w->count - 1].kind == WARP_AFFINE) {
        xform_then(&w->steps[w->count - 1].map, step);
        return 0;
    }
    s = warp_push(w);
    if (!s)
        return -1;
    s->kind = WARP_AFFINE;
    s->map = *step;
    return 0;
}

int warp_append_whirl(warp *w, double radius, double intensity)
{
    warp_step *s;
    if (!(radius > 0.0) || !isfinite(radius) || !isfinite(intensity))
        return -1;
    s = warp_push(w);
    if (!s)
        return -1;
    s->kind = WARP_WHIRL;
    s->whirl_radius = radius;
    s->whirl_intensity = intensity;
    return 0;
}

int warp_append_twist(warp *w, double height)
{
    warp_step *s;
    if (height == 0.0 || !isfinite(height))
        return -1;
    s = warp_push(w);
    if (!s)
        return -1;
    s->kind = WARP_TWIST;
    s->twist_height = height;
    return 0;
}

/* p turned by `angle` radians about +z (right-hand rule: +x towards +y). */
static vec3 rotate_about_z(vec3 p, double angle)
{
    double s = sin(angle), c = cos(angle);
    return vec3_make(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}

/* 4.6.4: the whirl turns the texture about +z by
 *   angle(r) = 2 pi intensity (1 - r / radius)^2   for r < radius, else 0,
 * r the distance from the z axis: a full `intensity` turns at the axis,
 * fading smoothly (with zero slope) to nothing at the radius. Turning keeps
 * r, so the lookup undoes it by turning the point by -angle(r). */
static vec3 whirl_to_local(const warp_step *s, vec3 p)
{
    double r = sqrt(p.x * p.x + p.y * p.y), fade;
    if (!(r < s->whirl_radius))
        return p;
    fade = 1.0 - r / s->whirl_radius;
    return rotate_about_z(p, -2.0 * RL_PI * s->whirl_intensity * fade * fade);
}

/* 4.6.5: the twist turns the texture about +z by angle(z) = 2 pi z / height,
 * one full turn per `height` of z (negative height: the other way). The
 * lookup turns the point by -angle(z). At z = 0 the point is unchanged. */
static vec3 twist_to_local(const warp_step *s, vec3 p)
{
    if (p.z == 0.0)
        return p;
    return rotate_about_z(p, -2.0 * RL_PI * p.z / s->twist_height);
}

static vec3 affine_to_local(const warp_step *s, vec3 p)
{
    return s->map.is_identity ? p : affine_point(&s->map.to_local, p);
}

/* The inverse of one step, by kind (indexed by warp_kind). */
static vec3 (*const step_to_local[])(const warp_step *s, vec3 p) = {affine_to_local, whirl_to_local,
                                                                      twist_to_local};

vec3 warp_to_local(const warp *w, vec3 p)
{
    int i;
    for (i = w->count - 1; i >= 0; i--)
        p = step_to_local[w->steps[i].kind](&w->steps[i], p);
    return p;
}

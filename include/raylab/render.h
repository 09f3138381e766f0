/* Rendering: the camera of 4.11, the Whitted tracer, the shading model and
 * the adaptive anti-aliasing of 4.12.6-4.12.8, row by row. All state lives in
 * a render context, so regions can render in parallel processes and a row's
 * bytes never depend on which rows were rendered before it. */
#ifndef RAYLAB_RENDER_H
#define RAYLAB_RENDER_H

#include "raylab/color.h"
#include "raylab/error.h"
#include "raylab/scene.h"

/* Rays whose weight (the largest channel of the factor their colour is
 * multiplied by before it reaches the pixel) falls below this are not traced;
 * see docs/shading.md for what it saves and changes. */
#define RENDER_DEFAULT_WEIGHT_CUTOFF (1.0 / 1024.0)

typedef struct render_settings {
    int width, height;
    int recdepth;        /* 4.12.4: 1 = no reflection or transparency */
    int aa_level;        /* 4.12.6: 0..4 */
    double aa_threshold; /* 4.12.7 */
    double aa_jitter;    /* 4.12.8 */
    int quickscan;       /* 4.12.9 */
    rgb background;      /* 4.12.11 */
    double fog_distance; /* 4.12.12: <= 0 disables fog */
    rgb fog_color;       /* 4.12.13 */
    double weight_cutoff;
    int srgb;            /* --gamma=srgb: written values are sRGB-encoded (docs/images.md) */
} render_settings;

/* The scene's globals as settings (the command line may then override). */
void render_settings_from_globals(render_settings *rs, const globals *g);

typedef struct render_stats {
    unsigned long long pixels;
    unsigned long long camera_rays, shadow_rays, reflected_rays, refracted_rays;
    unsigned long long rays_cut_off; /* below the weight cutoff */
    unsigned long long intersection_tests[16]; /* by shape kind (geom/shape.h) */
    unsigned long long intersection_total;
} render_stats;

typedef struct render_ctx render_ctx;

/* The scene must have been prepared (scene_prepare). NULL and err on failure. */
render_ctx *render_ctx_new(const scene *s, const render_settings *rs, rl_error *err);
void render_ctx_free(render_ctx *ctx);

/* Renders picture row y (0 = top) into width * 3 bytes of 8-bit RGB.
 * Returns 0, or -1 with err when out of memory. */
int render_row(render_ctx *ctx, int y, unsigned char *rgb_out, rl_error *err);

/* Called after each pixel of a row is done (progress within a slow row);
 * it must not touch the render. NULL (the default) for none. */
typedef void (*render_pixel_hook)(void *user, int y, int x);
void render_ctx_set_pixel_hook(render_ctx *ctx, render_pixel_hook hook, void *user);

/* Counters so far (intersection tests are gathered when called). */
void render_ctx_stats(render_ctx *ctx, render_stats *out);

#endif

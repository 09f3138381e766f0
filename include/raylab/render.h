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

/* ---- rows rendered apart (docs/output.md, "Several processes") ----
 * A row's pixels never depend on the rows rendered before it (every sample
 * is a function of its position), and neither do the counts of a camera
 * ray: no light's blocker is carried from one camera ray to the next. What
 * depends on the order is the anti-aliasing grid line a row shares with the
 * row above. Rendered in turn, the two trace it once; a row rendered without
 * the row above just before it traces the samples of that line it needs
 * itself. So that rows rendered apart (blocks of rows in several processes)
 * add up to what one process counts, such a row lists the samples of its top
 * line it traced, with what each cost, the row above tells which samples of
 * its bottom line it traced, and the counts of the samples both traced are
 * taken off once (render_shared_line_counts). */

/* A sample of a row's top grid line and what tracing it counted. */
typedef struct render_line_sample {
    long column; /* 0 .. render_grid_columns() - 1 */
    render_stats counts;
} render_line_sample;

/* The points of a grid line (width * cells + 1); 0 at level 0, which has
 * no grid. */
long render_grid_columns(const render_ctx *ctx);

/* Makes render_row list the top-line samples it traces itself (off by
 * default: one process rendering the rows in turn needs none of it). */
void render_ctx_record_top_lines(render_ctx *ctx);

/* After render_row(y): the samples of row y's top grid line that it traced
 * itself because the row above was not the last rendered in this context
 * (*count 0 otherwise, at level 0, and without render_ctx_record_top_lines). */
const render_line_sample *render_row_top_samples(const render_ctx *ctx, long *count);

/* After render_row(y): for each point of row y's bottom grid line, 1 when it
 * was traced, else 0 (render_grid_columns bytes). */
void render_row_bottom_traced(const render_ctx *ctx, unsigned char *traced);

/* The counts of the top-line samples of a row that the row above traced too
 * (traced_above: that row's render_row_bottom_traced). */
void render_shared_line_counts(const render_line_sample *top, long count, const unsigned char *traced_above,
                               render_stats *shared);

/* sum += part, field by field. */
void render_stats_add(render_stats *sum, const render_stats *part);
/* out = later - earlier, field by field (the counts of what happened in
 * between). */
void render_stats_difference(render_stats *out, const render_stats *later, const render_stats *earlier);

#endif

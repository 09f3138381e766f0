/* The render context and the parts of the renderer that share it: the
 * camera (camera.c), the tracer (trace.c) and the rows with their adaptive
 * anti-aliasing (render.c). */
#ifndef RAYLAB_RENDER_INTERNAL_H
#define RAYLAB_RENDER_INTERNAL_H

#include <stdint.h>

#include "geom/shape.h"
#include "raylab/render.h"

/* 4.11: the eye, the unit viewing direction and the image plane's axes,
 * scaled to the plane's width and height at its distance. */
typedef struct camera_frame {
    vec3 eye;
    vec3 forward; /* unit, times the aspect's z: the plane's centre */
    vec3 right;   /* the plane's full width, left to right */
    vec3 up;      /* the plane's full height, bottom to top */
    int width, height;
} camera_frame;

/* A ray waiting to be traced and how much of its colour reaches the pixel. */
typedef struct pending_ray {
    ray r;
    rgb weight;
    int depth;
    int near_rank; /* the object whose surface the ray leaves (its rank), or -1: a hint for the world */
    uint64_t id; /* identifies the ray for hashed randomness */
} pending_ray;

/* One grid point of the anti-aliasing sample cache. */
typedef struct aa_sample {
    rgb color;
    unsigned stamp; /* traced for the row whose stamp this is (render_ctx.cache_stamp) */
} aa_sample;

struct render_ctx {
    const scene *scene;
    render_settings settings;
    camera_frame camera;
    geom_ctx geom;
    render_stats stats;

    pending_ray *stack; /* the tracer's explicit stack: no C recursion */
    int stack_count, stack_capacity;
    int out_of_memory;
    /* Some light is soft (4.10.3): its shadow rays are jittered by their
     * ray's id, so spawned rays need ids of their own. */
    int ray_ids_used;

    /* Anti-aliasing: the finest grid has `cells` points per pixel side;
     * the cache holds one row of pixels: (cells + 1) grid rows. */
    int cells;
    aa_sample *cache;
    long cache_columns;
    int cache_row; /* the picture row the cache holds, -1 none */
    /* The samples of the row the cache holds are those with this stamp: a
     * new row takes the next one instead of clearing the cache (never 0,
     * the stamp of a sample never traced). */
    unsigned cache_stamp;

    /* Rows rendered apart (render_row_top_samples): the top-line samples
     * this row traced itself, when it traced that line afresh. */
    int record_top, top_fresh;
    render_line_sample *top_samples;
    long top_count;

    render_pixel_hook pixel_hook; /* progress; NULL for none */
    void *pixel_hook_user;
};

void camera_frame_init(camera_frame *frame, const camera *c, int width, int height);
/* The unit direction through picture point (x, y) in pixels, 0,0 top-left. */
vec3 camera_direction(const camera_frame *frame, double x, double y);

/* 4.12.7: the sum of the largest red, green and blue differences of four
 * corner colours, clamped to 0..1 as they would be written. */
double aa_corner_difference(const rgb corner[4]);

/* Where grid point (gx, gy) of the anti-aliasing grid samples the picture,
 * in pixels: the point itself, moved by its hashed jitter. */
void aa_grid_position(const render_ctx *ctx, long gx, long gy, double *px, double *py);

/* The colour seen along a camera ray; `id` seeds its hashed randomness. */
rgb trace_camera_ray(render_ctx *ctx, const ray *r, uint64_t id);

#endif

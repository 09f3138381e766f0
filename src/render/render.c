/* Rows of pixels and the adaptive anti-aliasing of 4.12.6-4.12.8.
 *
 * Level 0 traces one ray through each pixel's centre. From level 1 on, rays
 * go through the corners of squares: a pixel is a square; when its four
 * corner colours differ by more than the threshold (the sum of the largest
 * red, green and blue differences) it is split into four, recursively, at
 * most level - 1 times, and its colour is the mean of its parts. Corners are
 * shared between neighbouring squares, pixels and rows through a cache, so
 * levels 0..4 take at most 1, 4, 9, 25, 81 rays a pixel. Jitter moves each
 * grid point by up to antialiasjitter of the square it first appears in,
 * from a hash of its position: a point has the same position whichever
 * square asks for it, and whatever rows were rendered before. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/render_internal.h"
#include "render/rng.h"
#include "shade/srgb.h"
#include "util/fp.h"
#include "util/grow.h"

void render_settings_from_globals(render_settings *rs, const globals *g)
{
    memset(rs, 0, sizeof *rs);
    rs->width = g->picwidth;
    rs->height = g->picheight;
    rs->recdepth = g->recdepth;
    rs->aa_level = g->antialiasrec;
    rs->aa_threshold = g->antialiasthreshold;
    rs->aa_jitter = g->antialiasjitter;
    rs->quickscan = g->quickscan;
    rs->background = g->backgroundcolor;
    rs->fog_distance = g->fogdistance;
    rs->fog_color = g->fogcolor;
    rs->weight_cutoff = RENDER_DEFAULT_WEIGHT_CUTOFF;
    rs->srgb = g->srgb;
}

static int allocate_cache(render_ctx *ctx, rl_error *err)
{
    long columns = (long)ctx->settings.width * ctx->cells + 1;
    size_t rows = (size_t)ctx->cells + 1;
    if (columns <= 0 || (size_t)columns > ((size_t)-1) / (rows * sizeof(aa_sample))) {
        rl_error_set(err, srcloc_file(ctx->scene->file), "the picture is too wide to anti-alias");
        return -1;
    }
    ctx->cache_columns = columns;
    ctx->cache = calloc(rows * (size_t)columns, sizeof *ctx->cache);
    if (!ctx->cache) {
        rl_error_set(err, srcloc_file(ctx->scene->file), "out of memory for the anti-aliasing rows");
        return -1;
    }
    return 0;
}

static int any_soft_light(const scene *s)
{
    int i;
    for (i = 0; i < s->light_count; i++)
        if (!light_is_point(&s->lights[i]))
            return 1;
    return 0;
}

render_ctx *render_ctx_new(const scene *s, const render_settings *rs, rl_error *err)
{
    render_ctx *ctx = calloc(1, sizeof *ctx);
    if (!ctx) {
        rl_error_set(err, srcloc_file(s->file), "out of memory");
        return NULL;
    }
    ctx->scene = s;
    ctx->settings = *rs;
    /* 4.12.9: anti-aliasing settings have no effect under quickscan. */
    if (ctx->settings.quickscan)
        ctx->settings.aa_level = 0;
    camera_frame_init(&ctx->camera, &s->camera, rs->width, rs->height);
    geom_ctx_init(&ctx->geom);
    ctx->cache_row = -1;
    ctx->cache_stamp = 1;
    ctx->ray_ids_used = any_soft_light(s);
    ctx->cells = ctx->settings.aa_level >= 1 ? 1 << (ctx->settings.aa_level - 1) : 0;
    if (ctx->cells && allocate_cache(ctx, err) != 0) {
        render_ctx_free(ctx);
        return NULL;
    }
    return ctx;
}

void render_ctx_free(render_ctx *ctx)
{
    if (!ctx)
        return;
    geom_ctx_free(&ctx->geom);
    free(ctx->stack);
    free(ctx->cache);
    free(ctx->top_samples);
    free(ctx);
}

void render_ctx_stats(render_ctx *ctx, render_stats *out)
{
    int i;
    *out = ctx->stats;
    out->intersection_total = 0;
    for (i = 0; i < SHAPE_KIND_COUNT && i < 16; i++) {
        out->intersection_tests[i] = ctx->geom.tests[i];
        out->intersection_total += ctx->geom.tests[i];
    }
}

static unsigned long long combine(unsigned long long a, unsigned long long b, int subtract)
{
    return subtract ? a - b : a + b;
}

/* out = a + b or a - b, counter by counter (out may be a). */
static void stats_combine(render_stats *out, const render_stats *a, const render_stats *b, int subtract)
{
    int i;
    out->pixels = combine(a->pixels, b->pixels, subtract);
    out->camera_rays = combine(a->camera_rays, b->camera_rays, subtract);
    out->shadow_rays = combine(a->shadow_rays, b->shadow_rays, subtract);
    out->reflected_rays = combine(a->reflected_rays, b->reflected_rays, subtract);
    out->refracted_rays = combine(a->refracted_rays, b->refracted_rays, subtract);
    out->rays_cut_off = combine(a->rays_cut_off, b->rays_cut_off, subtract);
    for (i = 0; i < 16; i++)
        out->intersection_tests[i] = combine(a->intersection_tests[i], b->intersection_tests[i], subtract);
    out->intersection_total = combine(a->intersection_total, b->intersection_total, subtract);
}

void render_stats_add(render_stats *sum, const render_stats *part) { stats_combine(sum, sum, part, 0); }

void render_stats_difference(render_stats *out, const render_stats *later, const render_stats *earlier)
{
    stats_combine(out, later, earlier, 1);
}

/* A camera ray's counts depend on that ray alone (render.h): nothing is
 * carried from ray to ray (there is no shadow cache: docs/performance.md,
 * "No shadow cache"). */
static rgb trace_through(render_ctx *ctx, double x, double y, uint64_t id)
{
    ray r;
    r.origin = ctx->camera.eye;
    r.direction = camera_direction(&ctx->camera, x, y);
    return trace_camera_ray(ctx, &r, id);
}

static unsigned char to_byte(double v)
{
    v = fp_min(fp_max(v, 0.0), 1.0); /* NaN becomes 0 */
    return (unsigned char)(v * 255.0 + 0.5);
}

static void store_pixel(const render_ctx *ctx, unsigned char *out, int x, rgb c)
{
    if (ctx->settings.srgb) {
        out[3 * x] = srgb_encode_byte(c.r);
        out[3 * x + 1] = srgb_encode_byte(c.g);
        out[3 * x + 2] = srgb_encode_byte(c.b);
        return;
    }
    out[3 * x] = to_byte(c.r);
    out[3 * x + 1] = to_byte(c.g);
    out[3 * x + 2] = to_byte(c.b);
}

void render_ctx_set_pixel_hook(render_ctx *ctx, render_pixel_hook hook, void *user)
{
    ctx->pixel_hook = hook;
    ctx->pixel_hook_user = user;
}

static void pixel_done(const render_ctx *ctx, int y, int x)
{
    if (ctx->pixel_hook)
        ctx->pixel_hook(ctx->pixel_hook_user, y, x);
}

/* ---- level 0 ---- */

/* A pixel's camera ray's id, the hash of its place: only soft lights read
 * ids (their jittered samples), so without one it is not hashed. (The
 * anti-aliasing grid's samples hash theirs always: skipping it there cost
 * aa 4 million instructions more, through the inliner.) */
static inline uint64_t centre_ray_id(const render_ctx *ctx, int x, int y)
{
    return ctx->ray_ids_used ? rng_hash4((uint64_t)x, (uint64_t)y, 0, 0) : 0;
}

static void render_row_centres(render_ctx *ctx, int y, unsigned char *out)
{
    int x;
    for (x = 0; x < ctx->settings.width; x++) {
        uint64_t id = centre_ray_id(ctx, x, y);
        store_pixel(ctx, out, x, trace_through(ctx, x + 0.5, y + 0.5, id));
        pixel_done(ctx, y, x);
    }
}

/* ---- levels 1..4 ---- */

/* The size (in finest-grid cells) of the largest square that has the grid
 * point (gx, gy) as a corner: the square whose jitter it uses. */
static int corner_square(int cells, long gx, long gy)
{
    int s = cells;
    while (s > 1 && (gx % s != 0 || gy % s != 0))
        s /= 2;
    return s;
}

void aa_grid_position(const render_ctx *ctx, long gx, long gy, double *px, double *py)
{
    int cells = ctx->cells;
    *px = (double)gx / cells;
    *py = (double)gy / cells;
    if (ctx->settings.aa_jitter > 0.0) {
        uint64_t id = rng_hash4((uint64_t)gx, (uint64_t)gy, (uint64_t)ctx->settings.aa_level, 1);
        double square = (double)corner_square(cells, gx, gy) / cells;
        double amount = ctx->settings.aa_jitter * square;
        *px += amount * (rng_unit(rng_hash2(id, RNG_AA_JITTER_X)) - 0.5);
        *py += amount * (rng_unit(rng_hash2(id, RNG_AA_JITTER_Y)) - 0.5);
    }
}

/* Traces a sample of the row's top grid line, noting what it counted. */
static rgb trace_top_sample(render_ctx *ctx, long gx, double px, double py, uint64_t id)
{
    render_line_sample *sample = &ctx->top_samples[ctx->top_count++];
    render_stats before, after;
    rgb color;
    render_ctx_stats(ctx, &before);
    color = trace_through(ctx, px, py, id);
    render_ctx_stats(ctx, &after);
    sample->column = gx;
    render_stats_difference(&sample->counts, &after, &before);
    return color;
}

static rgb grid_sample(render_ctx *ctx, long gx, int local_y, int y)
{
    aa_sample *cell = &ctx->cache[(long)local_y * ctx->cache_columns + gx];
    if (cell->stamp != ctx->cache_stamp) {
        long gy = (long)y * ctx->cells + local_y;
        uint64_t id = rng_hash4((uint64_t)gx, (uint64_t)gy, (uint64_t)ctx->settings.aa_level, 1);
        double px, py;
        aa_grid_position(ctx, gx, gy, &px, &py);
        if (local_y == 0 && ctx->top_fresh)
            cell->color = trace_top_sample(ctx, gx, px, py, id);
        else
            cell->color = trace_through(ctx, px, py, id);
        cell->stamp = ctx->cache_stamp;
    }
    return cell->color;
}

static double clamp_unit(double v) { return fp_min(fp_max(v, 0.0), 1.0); }

/* 4.12.7: the sum of the largest red, green and blue differences among the
 * four corners, of colours as they would be written (clamped to 0..1). */
double aa_corner_difference(const rgb corner[4])
{
    double lo[3] = {1.0, 1.0, 1.0}, hi[3] = {0.0, 0.0, 0.0};
    int i, c;
    for (i = 0; i < 4; i++) {
        double v[3];
        v[0] = clamp_unit(corner[i].r);
        v[1] = clamp_unit(corner[i].g);
        v[2] = clamp_unit(corner[i].b);
        for (c = 0; c < 3; c++) {
            lo[c] = fp_min(lo[c], v[c]);
            hi[c] = fp_max(hi[c], v[c]);
        }
    }
    return (hi[0] - lo[0]) + (hi[1] - lo[1]) + (hi[2] - lo[2]);
}

/* The corners as they would be written under sRGB (4.12.7 compares
 * written values; docs/images.md). */
static double aa_corner_difference_srgb(const rgb corner[4])
{
    rgb encoded[4];
    int i;
    for (i = 0; i < 4; i++)
        encoded[i] = rgb_make(srgb_encode(corner[i].r), srgb_encode(corner[i].g), srgb_encode(corner[i].b));
    return aa_corner_difference(encoded);
}

static int aa_corners_differ(const render_ctx *ctx, const rgb corner[4])
{
    double difference = ctx->settings.srgb ? aa_corner_difference_srgb(corner) : aa_corner_difference(corner);
    return difference > ctx->settings.aa_threshold;
}

static rgb mean4(rgb a, rgb b, rgb c, rgb d)
{
    return rgb_scale(rgb_add(rgb_add(a, b), rgb_add(c, d)), 0.25);
}

/* The colour of the square with top-left grid point (gx, local_y) and side
 * `size` cells. 4.12.7: a threshold of 0 casts every ray of the level. */
static rgb aa_square(render_ctx *ctx, long gx, int local_y, int size, int y)
{
    rgb corner[4];
    corner[0] = grid_sample(ctx, gx, local_y, y);
    corner[1] = grid_sample(ctx, gx + size, local_y, y);
    corner[2] = grid_sample(ctx, gx, local_y + size, y);
    corner[3] = grid_sample(ctx, gx + size, local_y + size, y);
    if (size > 1 && (ctx->settings.aa_threshold <= 0.0 || aa_corners_differ(ctx, corner))) {
        int half = size / 2;
        return mean4(aa_square(ctx, gx, local_y, half, y), aa_square(ctx, gx + half, local_y, half, y),
                     aa_square(ctx, gx, local_y + half, half, y), aa_square(ctx, gx + half, local_y + half, half, y));
    }
    return mean4(corner[0], corner[1], corner[2], corner[3]);
}

/* Makes the cache hold picture row y: the bottom grid line of row y - 1 is
 * the top line of row y; everything else is yet to be traced. */
static void cache_move_to_row(render_ctx *ctx, int y)
{
    size_t line = (size_t)ctx->cache_columns * sizeof *ctx->cache;
    int cells = ctx->cells;
    ctx->top_fresh = 0;
    ctx->top_count = 0;
    /* Stamps only grow, so no sample of another row has the next one;
     * after 2^32 - 1 rows they start again from a cleared cache. */
    unsigned old = ctx->cache_stamp, next = old == UINT_MAX ? 1 : old + 1;
    if (ctx->cache_row == y - 1 && y > 0) {
        long x;
        memmove(ctx->cache, ctx->cache + (size_t)cells * ctx->cache_columns, line);
        if (next == 1) /* starting again: the lines below are cleared */
            memset(ctx->cache + ctx->cache_columns, 0, line * (size_t)cells);
        for (x = 0; x < ctx->cache_columns; x++) /* the line carried over keeps what was traced on it */
            ctx->cache[x].stamp = ctx->cache[x].stamp == old ? next : next == 1 ? 0 : ctx->cache[x].stamp;
        ctx->cache_stamp = next;
    } else if (ctx->cache_row != y) {
        if (next == 1)
            memset(ctx->cache, 0, line * ((size_t)cells + 1));
        ctx->cache_stamp = next;
        ctx->top_fresh = ctx->record_top;
    }
    ctx->cache_row = y;
}

long render_grid_columns(const render_ctx *ctx) { return ctx->cells ? ctx->cache_columns : 0; }

void render_ctx_record_top_lines(render_ctx *ctx)
{
    if (!ctx->cells || ctx->top_samples)
        return;
    /* each point of the line is traced at most once a row */
    ctx->top_samples = rl_malloc_array((size_t)ctx->cache_columns, sizeof *ctx->top_samples);
    if (ctx->top_samples)
        ctx->record_top = 1;
    else
        ctx->out_of_memory = 1;
}

const render_line_sample *render_row_top_samples(const render_ctx *ctx, long *count)
{
    *count = ctx->top_fresh ? ctx->top_count : 0;
    return ctx->top_samples;
}

void render_row_bottom_traced(const render_ctx *ctx, unsigned char *traced)
{
    const aa_sample *line = ctx->cache + (size_t)ctx->cells * ctx->cache_columns;
    long x;
    for (x = 0; ctx->cells && x < ctx->cache_columns; x++)
        traced[x] = line[x].stamp == ctx->cache_stamp ? 1 : 0;
}

void render_shared_line_counts(const render_line_sample *top, long count, const unsigned char *traced_above,
                               render_stats *shared)
{
    long i;
    memset(shared, 0, sizeof *shared);
    for (i = 0; i < count; i++)
        if (traced_above[top[i].column])
            render_stats_add(shared, &top[i].counts);
}

static void render_row_adaptive(render_ctx *ctx, int y, unsigned char *out)
{
    int x;
    cache_move_to_row(ctx, y);
    for (x = 0; x < ctx->settings.width; x++) {
        store_pixel(ctx, out, x, aa_square(ctx, (long)x * ctx->cells, 0, ctx->cells, y));
        pixel_done(ctx, y, x);
    }
}

int render_row(render_ctx *ctx, int y, unsigned char *rgb_out, rl_error *err)
{
    if (ctx->cells)
        render_row_adaptive(ctx, y, rgb_out);
    else
        render_row_centres(ctx, y, rgb_out);
    ctx->stats.pixels += (unsigned long long)ctx->settings.width;
    if (ctx->out_of_memory || ctx->geom.out_of_memory) {
        rl_error_set(err, srcloc_file(ctx->scene->file), "out of memory while tracing row %d", y);
        return -1;
    }
    return 0;
}

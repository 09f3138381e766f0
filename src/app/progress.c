/* Progress on a terminal and statistics at the end, like POV-Ray's. */
#include "app/app.h"

#include <stdlib.h>
#include <string.h>


#include "geom/shape.h"
#include "platform/platform.h"

static void progress_draw(progress *p, int pixels);

/* How often the line may be redrawn, in seconds: 0.2, or
 * RAYLAB_PROGRESS_INTERVAL (the tests set 0 to see every update). */
double progress_redraw_interval(void)
{
    const char *text = getenv("RAYLAB_PROGRESS_INTERVAL");
    double interval = text ? strtod(text, NULL) : 0.2;
    return interval >= 0.0 && interval <= 60.0 ? interval : 0.2;
}

void progress_start(progress *p, int enabled, int rows_total, int rows_before, int row_width)
{
    memset(p, 0, sizeof *p);
    p->enabled = enabled;
    p->start = platform_seconds();
    p->last_shown = -1.0;
    p->interval = progress_redraw_interval();
    p->rows_total = rows_total;
    p->rows_before = rows_before;
    p->rows_done = rows_before;
    p->row_width = row_width;
    p->stride = p->countdown = 1;
    p->last_checked = p->start;
    if (enabled)
        progress_draw(p, 0);
}

static void format_duration(double seconds, char *buffer, size_t size)
{
    long s;
    /* (a long may be 32 bits; an estimate past 30 years is no estimate) */
    if (!(seconds >= 0.0 && seconds < 1e9)) {
        snprintf(buffer, size, "?");
        return;
    }
    s = (long)(seconds + 0.5);
    if (s >= 3600)
        snprintf(buffer, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        snprintf(buffer, size, "%ld:%02ld", s / 60, s % 60);
}

/* The parts of the line, in the order shown; when the line would not fit
 * the terminal, parts go in the order of their rank (elapsed first) until
 * it does, and the row count is cut last (docs/output.md). */
enum { PART_ROW, PART_PIXEL, PART_PERCENT, PART_ELAPSED, PART_LEFT, PART_COUNT };
static const int part_rank[PART_COUNT] = {0, 1, 3, 4, 2};

static void progress_parts(const progress *p, int pixels, double now, char part[PART_COUNT][48])
{
    double elapsed = now - p->start, row_part = p->row_width > 0 ? (double)pixels / p->row_width : 0.0;
    double done = p->rows_done + row_part, done_now = done - p->rows_before;
    char spent[32], left[32];
    format_duration(elapsed, spent, sizeof spent);
    if (done_now > 0.0)
        format_duration(elapsed / done_now * (p->rows_total - done), left, sizeof left);
    else
        snprintf(left, sizeof left, "?");
    snprintf(part[PART_ROW], sizeof part[0], "row %d/%d", p->rows_done, p->rows_total);
    part[PART_PIXEL][0] = '\0';
    if (pixels > 0 && p->rows_done < p->rows_total)
        snprintf(part[PART_PIXEL], sizeof part[0], "px %d/%d", pixels, p->row_width);
    snprintf(part[PART_PERCENT], sizeof part[0], "%.1f%%", p->rows_total ? 100.0 * done / p->rows_total : 100.0);
    snprintf(part[PART_ELAPSED], sizeof part[0], "elapsed %s", spent);
    snprintf(part[PART_LEFT], sizeof part[0], "left %s", left);
}

static size_t join_parts(char part[PART_COUNT][48], const int *shown, char *line, size_t size)
{
    size_t length = 0;
    int i;
    line[0] = '\0';
    for (i = 0; i < PART_COUNT; i++) {
        if (!shown[i] || !part[i][0])
            continue;
        length += (size_t)snprintf(line + length, size - length, "%s%s", length ? "  " : "", part[i]);
    }
    return length;
}

/* One line that fits `limit` columns. */
static size_t progress_line(char part[PART_COUNT][48], size_t limit, char *line, size_t size)
{
    int shown[PART_COUNT] = {1, 1, 1, 1, 1}, rank, i;
    size_t length = join_parts(part, shown, line, size);
    for (rank = PART_COUNT - 1; rank > 0 && length > limit; rank--) {
        for (i = 0; i < PART_COUNT; i++)
            if (part_rank[i] == rank)
                shown[i] = 0;
        length = join_parts(part, shown, line, size);
    }
    if (length > limit) {
        line[limit] = '\0';
        length = limit;
    }
    return length;
}

static void progress_draw(progress *p, int pixels)
{
    char part[PART_COUNT][48], line[300];
    double now = platform_seconds();
    int columns = platform_stderr_columns();
    /* One column short of the width: a line that reaches the last column
     * wraps on some terminals. */
    size_t limit = columns > 1 ? (size_t)columns - 1 : 1, length, pad;
    if (limit > sizeof line - 1)
        limit = sizeof line - 1;
    p->last_shown = now;
    progress_parts(p, pixels, now, part);
    length = progress_line(part, limit, line, sizeof line);
    pad = p->shown_length > length ? p->shown_length - length : 0;
    if (length + pad > limit)
        pad = limit - length;
    fprintf(stderr, "\r%s%*s", line, (int)pad, "");
    p->shown_length = length;
    fflush(stderr);
}

void progress_update(progress *p, int rows_done)
{
    if (!p->enabled)
        return;
    p->rows_done = rows_done;
    if (rows_done < p->rows_total && platform_seconds() - p->last_shown < p->interval)
        return;
    progress_draw(p, 0);
}

/* The clock is read every `stride` pixels: every pixel when pixels are
 * slow (checks more than 10 ms apart), up to every 8th when they are fast
 * (less than 1 ms), so that a quick render pays little for its progress
 * line and a slow pixel after fast ones is noticed within 8 pixels. */
void progress_pixel(void *user, int y, int x)
{
    progress *p = user;
    double now, since;
    (void)y;
    if (--p->countdown > 0)
        return;
    now = platform_seconds();
    since = now - p->last_checked;
    p->last_checked = now;
    if (p->interval > 0.0 && since < 0.001 && p->stride < 8)
        p->stride *= 2;
    else if (since > 0.01 && p->stride > 1)
        p->stride /= 2;
    p->countdown = p->stride;
    if (now - p->last_shown >= p->interval)
        progress_draw(p, x + 1);
}

void progress_finish(progress *p)
{
    if (!p->enabled)
        return;
    progress_draw(p, 0);
    fputc('\n', stderr);
    p->enabled = 0;
}

static const char *const kind_names[SHAPE_KIND_COUNT] = {"sphere", "ellipsoid", "plane", "box", "triangle",
                                                        "trianglelist", "disc", "cylinder", "cone", "csg"};

static unsigned long long total_rays(const render_stats *s)
{
    return s->camera_rays + s->shadow_rays + s->reflected_rays + s->refracted_rays;
}

void stats_print(FILE *out, const run_summary *r, const render_stats *s)
{
    double pixels = s->pixels ? (double)s->pixels : 1.0;
    int i;
    if (r->rows_kept == 0)
        fprintf(out, "Statistics: %d x %d pixels, %d of %d rows rendered%s\n", r->width, r->height, r->rows_done,
                r->rows_total, r->interrupted ? " (interrupted)" : "");
    else
        fprintf(out,
                "Statistics: %d x %d pixels, %d of %d rows in the picture%s: %d kept from the earlier run (-c), "
                "%d rendered by this run\n  (the rays and the time below are this run's)\n",
                r->width, r->height, r->rows_done, r->rows_total, r->interrupted ? " (interrupted)" : "",
                r->rows_kept, r->rows_done - r->rows_kept);
    fprintf(out, "  camera rays     %14llu  (%.2f per pixel)\n", s->camera_rays, s->camera_rays / pixels);
    fprintf(out, "  shadow rays     %14llu\n", s->shadow_rays);
    fprintf(out, "  reflected rays  %14llu\n", s->reflected_rays);
    fprintf(out, "  refracted rays  %14llu\n", s->refracted_rays);
    fprintf(out, "  total rays      %14llu  (%.2f per pixel)\n", total_rays(s), total_rays(s) / pixels);
    fprintf(out, "  rays cut off    %14llu  (weight below %g)\n", s->rays_cut_off, RENDER_DEFAULT_WEIGHT_CUTOFF);
    fprintf(out, "  intersection tests %11llu\n", s->intersection_total);
    for (i = 0; i < SHAPE_KIND_COUNT; i++)
        if (s->intersection_tests[i])
            fprintf(out, "    %-14s %14llu\n", kind_names[i], s->intersection_tests[i]);
    fprintf(out, "  time            %14.3f s  (CPU %.3f s)\n", r->seconds, r->cpu_seconds);
    fprintf(out, "  processes       %14d", r->processes);
    if (r->processes > 1)
        fprintf(out, "  (rays traced twice where their blocks meet: %llu)", r->rays_traced_again);
    fputc('\n', out);
}

int stats_write_json(FILE *f, const run_summary *r, const render_stats *s)
{
    int i, first = 1;
    fprintf(f, "{\n  \"width\": %d,\n  \"height\": %d,\n  \"rows_total\": %d,\n  \"rows_done\": %d,\n", r->width,
            r->height, r->rows_total, r->rows_done);
    /* After -c, rows_done counts the picture's rows; the counts below are
     * this run's, over rows_rendered rows. */
    fprintf(f, "  \"rows_kept\": %d,\n  \"rows_rendered\": %d,\n", r->rows_kept, r->rows_done - r->rows_kept);
    fprintf(f, "  \"interrupted\": %s,\n  \"pixels\": %llu,\n", r->interrupted ? "true" : "false", s->pixels);
    fprintf(f, "  \"camera_rays\": %llu,\n  \"shadow_rays\": %llu,\n  \"reflected_rays\": %llu,\n", s->camera_rays,
            s->shadow_rays, s->reflected_rays);
    fprintf(f, "  \"refracted_rays\": %llu,\n  \"total_rays\": %llu,\n  \"rays_cut_off\": %llu,\n",
            s->refracted_rays, total_rays(s), s->rays_cut_off);
    fprintf(f, "  \"rays_per_pixel\": %.6f,\n", s->pixels ? (double)s->camera_rays / (double)s->pixels : 0.0);
    fprintf(f, "  \"intersection_tests\": %llu,\n  \"intersection_tests_by_kind\": {", s->intersection_total);
    for (i = 0; i < SHAPE_KIND_COUNT; i++) {
        if (!s->intersection_tests[i])
            continue;
        fprintf(f, "%s\"%s\": %llu", first ? "" : ", ", kind_names[i], s->intersection_tests[i]);
        first = 0;
    }
    fprintf(f, "},\n  \"seconds\": %.6f,\n  \"cpu_seconds\": %.6f,\n", r->seconds, r->cpu_seconds);
    fprintf(f, "  \"processes\": %d,\n  \"rays_traced_again\": %llu\n}\n", r->processes, r->rays_traced_again);
    return ferror(f) ? -1 : 0;
}

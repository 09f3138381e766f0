/* Progress on a terminal and statistics at the end, like POV-Ray's. */
#include "app/app.h"

#include <errno.h>
#include <string.h>

#include "geom/shape.h"
#include "platform/platform.h"

void progress_start(progress *p, int enabled, int rows_total)
{
    p->enabled = enabled;
    p->start = platform_seconds();
    p->last_shown = -1.0;
    p->rows_total = rows_total;
    progress_update(p, 0);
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

void progress_update(progress *p, int rows_done)
{
    double now, elapsed;
    char spent[32], left[32];
    if (!p->enabled)
        return;
    now = platform_seconds();
    if (rows_done < p->rows_total && p->last_shown >= 0.0 && now - p->last_shown < 0.2)
        return;
    p->last_shown = now;
    elapsed = now - p->start;
    format_duration(elapsed, spent, sizeof spent);
    if (rows_done > 0)
        format_duration(elapsed / rows_done * (p->rows_total - rows_done), left, sizeof left);
    else
        snprintf(left, sizeof left, "?");
    fprintf(stderr, "\rrow %d/%d  %5.1f%%  elapsed %s  left %s   ", rows_done, p->rows_total,
            p->rows_total ? 100.0 * rows_done / p->rows_total : 100.0, spent, left);
    fflush(stderr);
}

void progress_finish(progress *p)
{
    if (p->enabled)
        fputc('\n', stderr);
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
    fprintf(out, "Statistics: %d x %d pixels, %d of %d rows rendered%s\n", r->width, r->height, r->rows_done,
            r->rows_total, r->interrupted ? " (interrupted)" : "");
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

int stats_write_json(const char *path, const run_summary *r, const render_stats *s, rl_error *err)
{
    FILE *f = fopen(path, "w");
    int i, first = 1, ok;
    if (!f) {
        rl_error_set(err, srcloc_file(path), "cannot write the statistics: %s", strerror(errno));
        return -1;
    }
    fprintf(f, "{\n  \"width\": %d,\n  \"height\": %d,\n  \"rows_total\": %d,\n  \"rows_done\": %d,\n", r->width,
            r->height, r->rows_total, r->rows_done);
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
    ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    if (!ok) {
        rl_error_set(err, srcloc_file(path), "cannot write the statistics");
        return -1;
    }
    return 0;
}

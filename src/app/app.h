/* The program behind the command line: parse, prepare, render, write. */
#ifndef RAYLAB_APP_H
#define RAYLAB_APP_H

#include <stdio.h>

#include "raylab/error.h"
#include "raylab/image.h"
#include "raylab/render.h"

/* Runs raylab with these arguments; returns the exit status. */
int raylab_main(int argc, char **argv);

/* ---- output files that never destroy an earlier image ----
 * Rows go to a temporary file beside the target, renamed into place when
 * the render completes or is interrupted; a failure leaves the target as
 * it was. The target's name is not copied: errors point at it, so it must
 * outlive the output_file (it is the command line's). */
typedef struct output_file {
    const char *target;
    char *temp;
    FILE *file;
    image_writer *writer;
} output_file;

/* Opens a temporary file beside target (o->temp names it) and starts the
 * image in it. */
int output_open(output_file *o, const char *target, image_format format, int width, int height, rl_error *err);
int output_write_row(output_file *o, const unsigned char *rgb, rl_error *err);
/* Completes the image with `rows` rows and renames it into place. */
int output_commit(output_file *o, int rows, rl_error *err);
/* Removes the temporary file; the target is untouched. */
void output_discard(output_file *o);

/* ---- progress and statistics ---- */
typedef struct progress {
    int enabled;
    double start, last_shown;
    int rows_total;
} progress;

void progress_start(progress *p, int enabled, int rows_total);
void progress_update(progress *p, int rows_done);
void progress_finish(progress *p);

typedef struct run_summary {
    int width, height, rows_done, rows_total;
    double seconds, cpu_seconds;
    int interrupted;
} run_summary;

void stats_print(FILE *out, const run_summary *summary, const render_stats *stats);
int stats_write_json(const char *path, const run_summary *summary, const render_stats *stats, rl_error *err);

#endif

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

/* ---- several tracer processes (jobs.c, docs/output.md) ---- */
/* Where the parent hands each finished row, in order (the output, the
 * display, the progress line). 0, or -1 with err to stop the render. */
typedef int (*jobs_row_sink)(void *user, int y, const unsigned char *rgb, rl_error *err);

typedef struct jobs jobs;

/* Starts up to `processes` workers (no more than there are blocks) to
 * render rows first_row to row_end - 1 in blocks of block_rows counted from
 * first_row. Each worker renders with its own copy of ctx (fresh, never
 * used) into its copy of row (width * 3 bytes). Returns NULL when the rows
 * are rendered in this process instead: err's message is then empty when
 * one process is all the render needs, or says why no worker could start.
 * A non-NULL result with a message started fewer workers than asked. */
jobs *jobs_start(render_ctx *ctx, unsigned char *row, int width, int first_row, int row_end, int block_rows,
                 int processes, rl_error *err);
/* Deals the blocks and hands every row to the sink in order, until all are
 * handed on or an interrupt (platform_interrupt_count) stops it. 0, or -1
 * with err (a row lost, a worker's error, the sink's). */
int jobs_run(jobs *j, jobs_row_sink sink, void *user, rl_error *err);
/* The workers started. */
int jobs_process_count(const jobs *j);
/* The counts of the rows handed to the sink, summed as one process counts
 * them; and what the workers traced twice (the grid lines blocks share). */
void jobs_stats(const jobs *j, render_stats *out, render_stats *traced_again);
/* Stops the workers (at once, if they are busy), waits for them and frees
 * everything. NULL is allowed. */
void jobs_end(jobs *j);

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
    double seconds, cpu_seconds; /* CPU: this process and its workers */
    int interrupted;
    int processes; /* tracer processes: 1, or the workers started */
    unsigned long long rays_traced_again; /* by workers, where blocks meet */
} run_summary;

void stats_print(FILE *out, const run_summary *summary, const render_stats *stats);
int stats_write_json(const char *path, const run_summary *summary, const render_stats *stats, rl_error *err);

#endif

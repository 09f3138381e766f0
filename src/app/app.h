/* The program behind the command line: parse, prepare, render, write. */
#ifndef RAYLAB_APP_H
#define RAYLAB_APP_H

#include <stdio.h>

#include "raylab/error.h"
#include "raylab/image.h"
#include "raylab/render.h"
#include "platform/platform.h"

/* Runs raylab with these arguments; returns the exit status. */
int raylab_main(int argc, char **argv);

/* ---- outputs that never destroy an earlier image (docs/output.md) ----
 * A destination is where bytes go: a regular file (or a new name, or a
 * symbolic link's target) through a temporary file renamed into place at
 * commit, or a stream (character device, FIFO, socket, "-" for standard
 * output) written directly. A failure leaves a file as it was. The
 * target's name is not copied: errors point at it, so it must outlive the
 * destination (it is the command line's). */
typedef struct output_destination {
    const char *target;
    char *replaced; /* the file renamed over: target, links followed */
    platform_temp *temp;
    FILE *file;    /* the temporary file, or the stream */
    int stream;    /* written directly */
    int owns_file; /* 0 for standard output */
} output_destination;

/* How messages name target ("standard output" for "-"). */
const char *output_name(const char *target);
/* Before any work: refuses what cannot be written (a directory, a block
 * device, a folder that takes no new file; with resume, anything but a
 * file). what names it in messages ("the output", "the statistics file");
 * *status is the exit status for the error. */
int output_destination_check(const char *target, const char *what, int resume, rl_error *err, int *status);
int output_destination_open(output_destination *d, const char *target, rl_error *err);
/* Flushes and puts the bytes in place (a file) or closes the stream. */
int output_destination_commit(output_destination *d, rl_error *err);
void output_destination_discard(output_destination *d);

/* An image on a destination. On a stream that cannot seek back, TGA and
 * PPM go out row by row, PNG at the end, IFF is held in memory and sent
 * complete at the end. */
typedef struct output_file {
    output_destination destination;
    const char *target;
    image_format format;
    int height;
    memory_buffer held; /* IFF on a stream */
    int holding;
    image_writer *writer;
} output_file;

/* Opens the destination and starts the image in it. */
int output_open(output_file *o, const char *target, image_format format, int width, int height, rl_error *err);
int output_write_row(output_file *o, const unsigned char *rgb, rl_error *err);
/* Completes the image with `rows` rows and puts it in place (on a stream
 * whose header is already sent, the rows sent are what the reader has). */
int output_commit(output_file *o, int rows, rl_error *err);
/* Removes the temporary file; the target is untouched. */
void output_discard(output_file *o);
int output_is_stream(const output_file *o);

/* ---- several tracer processes (jobs.c, docs/output.md) ---- */
/* Where the parent hands each finished row, in order (the output, the
 * display, the progress line). 0, or -1 with err to stop the render. */
typedef int (*jobs_row_sink)(void *user, int y, const unsigned char *rgb, rl_error *err);

typedef struct jobs jobs;

/* Starts up to `processes` workers (no more than there are blocks) to
 * render rows first_row to row_end - 1 in blocks of block_rows counted from
 * first_row. Each worker renders with its own copy of ctx (fresh, never
 * used) into its copy of row (width * 3 bytes), and reports the pixels of
 * its row every pixel_interval seconds (never when < 0). Returns NULL when the rows
 * are rendered in this process instead: err's message is then empty when
 * one process is all the render needs, or says why no worker could start.
 * A non-NULL result with a message started fewer workers than asked. */
jobs *jobs_start(render_ctx *ctx, unsigned char *row, int width, int first_row, int row_end, int block_rows,
                 int processes, double pixel_interval, rl_error *err);
/* Where the parent hands the pixels done in the next row to hand on, as
 * workers report them (a render_pixel_hook). */
typedef void (*jobs_pixel_sink)(void *user, int y, int x);
/* Deals the blocks and hands every row to the sink in order, until all are
 * handed on or an interrupt (platform_interrupt_count) stops it; with a
 * pixel_interval >= 0 at the start, the pixels of the next row go to the
 * pixel sink as the workers report them, at most every pixel_interval
 * seconds. 0, or -1 with err (a row lost, a worker's error, the sink's). */
int jobs_run(jobs *j, jobs_row_sink sink, jobs_pixel_sink pixels, void *user, void *pixels_user, rl_error *err);
/* The workers started. */
int jobs_process_count(const jobs *j);
/* The counts of the rows handed to the sink, summed as one process counts
 * them; and what the workers traced twice (the grid lines blocks share). */
void jobs_stats(const jobs *j, render_stats *out, render_stats *traced_again);
/* Stops the workers (at once, if they are busy), waits for them and frees
 * everything. NULL is allowed. */
void jobs_end(jobs *j);

/* ---- progress and statistics ---- */
/* The progress line on stderr (docs/output.md): rows, the pixel within a
 * slow row, percent, elapsed and estimated time, cut to the terminal's
 * width so that it never wraps. */
typedef struct progress {
    int enabled;
    double start, last_shown, interval;
    int rows_total, rows_done;
    int rows_before; /* rows already in the output (-c): not this run's */
    int row_width;   /* pixels a row */
    size_t shown_length;
    double last_checked;   /* when progress_pixel last read the clock */
    int stride, countdown; /* it reads it every stride pixels */
} progress;

/* How often the line may be redrawn, in seconds (RAYLAB_PROGRESS_INTERVAL,
 * 0.2 by default); workers report their pixels as often. */
double progress_redraw_interval(void);
/* rows_before: rows kept from an earlier run (-c), left out of the estimate. */
void progress_start(progress *p, int enabled, int rows_total, int rows_before, int row_width);
/* After each row: redrawn at most every 0.2 s (and at the last row). */
void progress_update(progress *p, int rows_done);
/* A render_pixel_hook (user: the progress): within a slow row, the line
 * is redrawn with the pixel count once 0.2 s have passed. */
void progress_pixel(void *user, int y, int x);
/* Draws the final state and ends the line (completed, interrupted or
 * failed alike). */
void progress_finish(progress *p);

typedef struct run_summary {
    int width, height, rows_done, rows_total;
    int rows_kept; /* of rows_done, those -c kept from the earlier file */
    double seconds, cpu_seconds; /* CPU: this process and its workers */
    int interrupted;
    int processes; /* tracer processes: 1, or the workers started */
    unsigned long long rays_traced_again; /* by workers, where blocks meet */
} run_summary;

void stats_print(FILE *out, const run_summary *summary, const render_stats *stats);
/* Returns 0, or -1 when the stream reports an error. */
int stats_write_json(FILE *out, const run_summary *summary, const render_stats *stats);

#endif

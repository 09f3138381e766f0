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
    double seconds, cpu_seconds;
    int interrupted;
} run_summary;

void stats_print(FILE *out, const run_summary *summary, const render_stats *stats);
/* Returns 0, or -1 when the stream reports an error. */
int stats_write_json(FILE *out, const run_summary *summary, const render_stats *stats);

#endif

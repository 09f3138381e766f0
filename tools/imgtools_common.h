/* What the image tools (rl-imgdiff, rl-join, rl-convert) share: an output
 * written as raylab writes its own (docs/output.md, "The output, by kind"):
 * a regular file (or a symbolic link's target) under a temporary name
 * beside it, put in place only when complete, so a failed run never leaves
 * a partial picture under the real name and never replaces a link, a
 * device or a FIFO with a file; a stream (a device, a FIFO, "-") written
 * directly. */
#ifndef RAYLAB_TOOLS_IMGTOOLS_COMMON_H
#define RAYLAB_TOOLS_IMGTOOLS_COMMON_H

#include <stdio.h>

#include "app/app.h"
#include "raylab/error.h"
#include "raylab/image.h"

typedef struct tool_output {
    output_destination destination;
    FILE *file; /* where the bytes go: the temporary file or the stream */
} tool_output;

/* Opens the destination path (it must outlive out). Returns 0, or fills
 * err. */
int tool_output_open(tool_output *out, const char *path, rl_error *err);
/* Puts the finished bytes in place. Returns 0, or fills err and leaves an
 * earlier file as it was. */
int tool_output_commit(tool_output *out, rl_error *err);
/* Abandons the output: an earlier file stays as it was. */
void tool_output_discard(tool_output *out);

/* The format named by `name` (when not NULL), else by path's extension,
 * else `fallback` (when not NONE). Returns 0, or fills err. */
int tool_output_format(const char *path, const char *name, image_format fallback, image_format *format,
                       rl_error *err);

/* Copies every row of a freshly opened reader to writer (same width). */
int tool_copy_rows(image_reader *reader, image_writer *writer, rl_error *err);

#endif

/* What the image tools (rl-imgdiff, rl-join, rl-convert) share: an output
 * file written under a temporary name beside its destination and renamed
 * into place only when complete, so a failed run never leaves a partial
 * picture under the real name. */
#ifndef RAYLAB_TOOLS_IMGTOOLS_COMMON_H
#define RAYLAB_TOOLS_IMGTOOLS_COMMON_H

#include <stdio.h>

#include "raylab/error.h"
#include "raylab/image.h"

typedef struct tool_output {
    const char *path;    /* the destination */
    char *temporary;     /* path.XXXXXX, while being written */
    FILE *file;
} tool_output;

/* Creates the temporary file beside path. Returns 0, or fills err. */
int tool_output_open(tool_output *out, const char *path, rl_error *err);
/* Closes the temporary file and renames it to path. Returns 0, or fills
 * err and removes the temporary file. */
int tool_output_commit(tool_output *out, rl_error *err);
/* Closes and removes the temporary file. */
void tool_output_discard(tool_output *out);

/* The format named by `name` (when not NULL), else by path's extension,
 * else `fallback` (when not NONE). Returns 0, or fills err. */
int tool_output_format(const char *path, const char *name, image_format fallback, image_format *format,
                       rl_error *err);

/* Copies every row of a freshly opened reader to writer (same width). */
int tool_copy_rows(image_reader *reader, image_writer *writer, rl_error *err);

#endif

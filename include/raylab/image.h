/* Image files: the writers of 4.12.3 (IFF ILBM, TGA, PPM, PNG) and the
 * readers of 4.4.11 (IFF ILBM, TGA, PPM). Pixels are 8-bit RGB, rows top
 * first, whatever order the file stores them in.
 *
 * Codecs follow stb's shape: an encoder writes to a byte sink (a file or a
 * memory buffer, for tests), a decoder reads from a byte source. Both stream
 * by rows, so memory does not grow with the picture's height:
 * begin(width, height), write_row, end(rows_written). */
#ifndef RAYLAB_IMAGE_H
#define RAYLAB_IMAGE_H

#include <stddef.h>
#include <stdio.h>

#include "raylab/error.h"

typedef enum image_format {
    IMAGE_FORMAT_IFF,
    IMAGE_FORMAT_TGA,
    IMAGE_FORMAT_PPM,
    IMAGE_FORMAT_PNG,
    IMAGE_FORMAT_NONE,
    IMAGE_FORMAT_AUTO /* readers only: decide from the file's first bytes */
} image_format;

/* Largest width or height a reader accepts, and the largest pixel count it
 * will load whole (a texture); see docs/limits.md. */
#define IMAGE_MAX_DIMENSION 65535
#define IMAGE_MAX_PIXELS (1L << 27)

const char *image_format_name(image_format format);
/* "iff", "tga", "ppm", "png", "none" (lower case). Returns 0 on success. */
int image_format_from_name(const char *name, image_format *format);
/* .iff .ilbm .lbm -> iff, .tga -> tga, .ppm .pnm -> ppm, .png -> png (any
 * case). Returns 0 when the extension names a format. */
int image_format_from_extension(const char *path, image_format *format);
/* PNG needs libpng at build time; the others are always there. */
int image_format_available(image_format format);
/* The largest width and height the format can store (TGA and IFF: 65535). */
long image_format_max_dimension(image_format format);

/* A whole image in memory. */
typedef struct raster {
    int width, height;
    unsigned char *pixels; /* width * height * 3 bytes, rows top first */
} raster;

void raster_free(raster *r);

/* ---- byte sinks ---- */

typedef struct image_sink {
    int (*write)(void *user, const void *data, size_t size); /* 0 on success */
    int (*seek)(void *user, long offset);                     /* from the start; 0 on success */
    void *user;
} image_sink;

image_sink image_sink_file(FILE *file);

typedef struct memory_buffer {
    unsigned char *data;
    size_t size, capacity, position;
} memory_buffer;

image_sink image_sink_memory(memory_buffer *buffer);
void memory_buffer_free(memory_buffer *buffer);

/* ---- writers ---- */

typedef struct image_writer image_writer;

/* Writes the header (with the full height, patched by _end when fewer rows
 * arrive). format must not be NONE or AUTO. Returns NULL and fills err when
 * the format is unavailable or the size cannot be stored. */
image_writer *image_writer_begin(image_format format, image_sink sink, int width, int height, rl_error *err);
/* One row of width * 3 bytes; rows arrive top first. */
int image_writer_write_row(image_writer *writer, const unsigned char *rgb, rl_error *err);
/* Completes the file so that it holds exactly rows_written rows, frees the
 * writer. A file with 0 rows is still a valid file where the format allows
 * it. Returns 0 on success. */
int image_writer_end(image_writer *writer, int rows_written, rl_error *err);
/* Frees the writer without completing the file. */
void image_writer_abort(image_writer *writer);

/* The whole raster at once (tests and tools). */
int image_write_file(const char *path, image_format format, const raster *r, rl_error *err);

/* ---- readers ---- */

typedef struct image_reader image_reader;

/* name is used in messages ("tex.iff: error: truncated BODY chunk"). */
image_reader *image_reader_open_file(const char *path, image_format format, rl_error *err);
image_reader *image_reader_open_memory(const unsigned char *data, size_t size, image_format format,
                                       const char *name, rl_error *err);
int image_reader_width(const image_reader *reader);
int image_reader_height(const image_reader *reader);
image_format image_reader_format(const image_reader *reader);
/* The next row, top first, as width * 3 bytes. Returns 0 on success. */
int image_reader_read_row(image_reader *reader, unsigned char *rgb, rl_error *err);
void image_reader_close(image_reader *reader);

/* A whole image (textures); refuses more than IMAGE_MAX_PIXELS. */
int image_read_file(const char *path, image_format format, raster *out, rl_error *err);
int image_read_memory(const unsigned char *data, size_t size, image_format format, const char *name, raster *out,
                      rl_error *err);

/* Guesses the format from the first bytes: "FORM....ILBM", "P6", the PNG
 * signature, else TGA when the header is plausible. Returns 0 on success. */
int image_detect_format(const unsigned char *data, size_t size, image_format *format);

#endif

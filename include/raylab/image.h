/* Image files: the writers of 4.12.3 (IFF ILBM, TGA, PPM, PNG) and the
 * readers of 4.4.11 (IFF ILBM, TGA, PPM, and PNG). docs/images.md says
 * which variants each reads and every decision taken. Pixels are 8-bit RGB, rows top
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
 * will load whole (a texture); see docs/images.md. */
#define IMAGE_MAX_DIMENSION 65535
#define IMAGE_MAX_PIXELS (1L << 27)

const char *image_format_name(image_format format);
/* "iff", "tga", "ppm", "png", "none" (any case; 4.12.3). Returns 0 on
 * success. image_format_name gives the lower-case name ("auto" for AUTO). */
int image_format_from_name(const char *name, image_format *format);
/* .iff .ilbm .lbm -> iff, .tga -> tga, .ppm .pnm -> ppm, .png -> png (any
 * case). Returns 0 when the extension names a format. */
int image_format_from_extension(const char *path, image_format *format);
/* PNG needs libpng at build time; the others are always there. */
int image_format_available(image_format format);
/* The largest width and height the format can store (TGA and IFF: 65535;
 * PPM and PNG: 2^31 - 1, though the readers take at most
 * IMAGE_MAX_DIMENSION); 0 for NONE and AUTO. */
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

/* fwrite and fseek on an open file (opened "wb"). */
image_sink image_sink_file(FILE *file);

/* Start it zeroed; the sink grows data and keeps size (the bytes written)
 * and position (where the next write goes, moved by seek). */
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
/* The same, with the name errors are reported under (the output file's
 * path; NULL prints as "raylab"). name must outlive the writer. */
image_writer *image_writer_begin_named(image_format format, image_sink sink, int width, int height, const char *name,
                                       rl_error *err);
/* Says that the rows are sRGB-encoded (--gamma=srgb): PNG then carries an
 * sRGB chunk (with the gAMA and cHRM that go with it); the other formats
 * have no such tag. Untagged (0) by default. */
void image_writer_set_srgb(image_writer *writer, int srgb);
/* One row of width * 3 bytes; rows arrive top first. */
int image_writer_write_row(image_writer *writer, const unsigned char *rgb, rl_error *err);
/* Completes the file so that it holds exactly rows_written rows (which
 * must be the number of rows given to write_row: fewer than the height
 * after an interrupted render, 3.2), and frees the writer either way.
 * rows_written 0 is an error ("no rows were written"): no format here can
 * hold an empty picture, so the application decides what to do with the
 * file. The height is patched by seeking the sink back (IFF always, TGA
 * and PPM only when rows_written < height). Returns 0 on success. */
int image_writer_end(image_writer *writer, int rows_written, rl_error *err);
/* Frees the writer without completing the file. */
void image_writer_abort(image_writer *writer);

/* The whole raster at once (tests and tools); a file that cannot be
 * completed is removed. */
int image_write_file(const char *path, image_format format, const raster *r, rl_error *err);

/* ---- readers ---- */

typedef struct image_reader image_reader;

/* name is used in messages ("tex.iff: error: truncated BODY chunk"); the
 * error records point at it, so it must outlive the reader and the errors.
 * A file must be a regular file (its size bounds what a header may
 * promise). With a format other than AUTO, a file whose first bytes say it
 * is another format (IFF, PPM, PNG) is refused with a message naming both. */
image_reader *image_reader_open_file(const char *path, image_format format, rl_error *err);
/* For continuing an interrupted render (-c): also opens a file whose
 * picture data ends before the rows its header promises (an IFF whose
 * BODY is cut short; the TGA, PPM and PNG readers still refuse one at
 * once), so that the whole rows can be read until the first cut one. */
image_reader *image_reader_open_partial(const char *path, image_format format, rl_error *err);
image_reader *image_reader_open_memory(const unsigned char *data, size_t size, image_format format,
                                       const char *name, rl_error *err);
int image_reader_width(const image_reader *reader);
int image_reader_height(const image_reader *reader);
image_format image_reader_format(const image_reader *reader);
/* Whether the file says its values are sRGB-encoded (a PNG's sRGB chunk,
 * as RayLab writes under --gamma=srgb); the tools keep the tag. */
int image_reader_srgb(const image_reader *reader);
/* The next row, top first, as width * 3 bytes. Returns 0 on success. */
int image_reader_read_row(image_reader *reader, unsigned char *rgb, rl_error *err);
/* 1 when the last read_row failed because the data ended there (the file
 * is truncated at that row), 0 otherwise. */
int image_reader_truncated(const image_reader *reader);
void image_reader_close(image_reader *reader);

/* A whole image (textures); refuses more than IMAGE_MAX_PIXELS. On failure
 * *out is left empty (pixels NULL). */
int image_read_file(const char *path, image_format format, raster *out, rl_error *err);
int image_read_memory(const unsigned char *data, size_t size, image_format format, const char *name, raster *out,
                      rl_error *err);

/* Guesses the format from the first bytes: "FORM" (IFF), "P1".."P7"
 * (netpbm: the PPM reader then says which kind), the PNG signature, else
 * TGA when the 18-byte header is plausible. Returns 0 on success. */
int image_detect_format(const unsigned char *data, size_t size, image_format *format);

#endif

/* What the image formats share behind include/raylab/image.h: the byte
 * source readers pull from, the base structs of writers and readers, and
 * the const table of operations each format (iff.c, tga.c, ppm.c, png.c)
 * exposes. image.c dispatches through that table and does every check
 * that does not depend on the format (sizes, row counts). */
#ifndef RAYLAB_IMAGE_PRIVATE_H
#define RAYLAB_IMAGE_PRIVATE_H

#include <stddef.h>
#include <stdio.h>

#include "raylab/image.h"

/* ---- byte sources (source.c) ---- */

/* A file or a memory block, read front to back with the odd seek. The size
 * is known from the start so that a header promising more data than the
 * file holds is refused before anything is allocated. */
typedef struct image_source {
    FILE *file;                /* NULL for a memory source */
    const unsigned char *data; /* memory source */
    unsigned long long size;
    unsigned long long position;
    const char *name; /* for messages; owned by the caller */
} image_source;

/* Opens path for reading and learns its size. Returns 0, or fills err. */
int image_source_open_file(image_source *source, const char *path, rl_error *err);
void image_source_memory(image_source *source, const unsigned char *data, size_t size, const char *name);
void image_source_close(image_source *source);

/* Reads exactly size bytes; returns 0, or -1 when the data ends first
 * (source->position is then unspecified). */
int image_source_read(image_source *source, void *buffer, size_t size);
/* The next byte, or -1 at the end. */
int image_source_read_byte(image_source *source);
int image_source_seek(image_source *source, unsigned long long position);
unsigned long long image_source_remaining(const image_source *source);

/* Big- and little-endian fields of the headers. */
unsigned image_get_u16_be(const unsigned char *p);
unsigned image_get_u16_le(const unsigned char *p);
unsigned long image_get_u32_be(const unsigned char *p);
void image_put_u16_be(unsigned char *p, unsigned value);
void image_put_u16_le(unsigned char *p, unsigned value);
void image_put_u32_be(unsigned char *p, unsigned long value);

/* A 4-byte chunk id (IFF, PNG) as text for messages, unprintable bytes
 * shown as '?'; text holds 5 bytes. */
void image_printable_id(const unsigned char *id, char *text);

/* ---- writers and readers ---- */

typedef struct image_codec image_codec;

/* Every format's writer struct starts with this (one cast reaches it). */
struct image_writer {
    const image_codec *codec;
    image_sink sink;
    const char *name; /* for messages; may be NULL */
    int width, height;
    int rows_received;
    int srgb; /* image_writer_set_srgb */
};

struct image_reader {
    const image_codec *codec;
    image_source source;
    int width, height;
    int rows_read;
    int srgb; /* the file says its values are sRGB-encoded (PNG's sRGB chunk) */
    int partial;   /* opened by image_reader_open_partial: short data is allowed */
    int truncated; /* set by a codec when a row fails because the data ended */
};

/* Writes to the sink; on failure fills err with "cannot write ..." and the
 * reason, and returns -1. */
int image_writer_put(image_writer *writer, const void *data, size_t size, rl_error *err);
/* Seeks the sink back to patch a header field. */
int image_writer_seek(image_writer *writer, long offset, rl_error *err);

/* One entry per format. image.c allocates writer_size / reader_size bytes
 * (zeroed), fills the base struct, and calls the format's functions with
 * sizes and row counts already checked: 1 <= width, height <= max_dimension
 * for writers, write_row at most height times, end with 1 <= rows_written
 * == rows received. release frees what begin or open allocated (never the
 * struct itself) and must cope with a half-done begin or open. */
struct image_codec {
    image_format format;
    const char *name;        /* "iff" */
    const char *description; /* "IFF ILBM", for messages */
    const char *extensions[4];
    long max_dimension;
    /* NULL when the format works; else why not and what to do about it. */
    const char *unavailable_reason;

    size_t writer_size;
    int (*writer_begin)(image_writer *writer, rl_error *err); /* writes the header */
    int (*writer_write_row)(image_writer *writer, const unsigned char *rgb, rl_error *err);
    int (*writer_end)(image_writer *writer, int rows_written, rl_error *err);
    void (*writer_release)(image_writer *writer);

    size_t reader_size;
    /* Parses the header from reader->source, then calls image_reader_set_size
     * before sizing any buffer. */
    int (*reader_open)(image_reader *reader, rl_error *err);
    int (*reader_read_row)(image_reader *reader, unsigned char *rgb, rl_error *err);
    void (*reader_release)(image_reader *reader);
};

extern const image_codec iff_codec;
extern const image_codec tga_codec;
extern const image_codec ppm_codec;
extern const image_codec png_codec;

/* width * per_pixel when it fits in a size_t, else 0 (overflow-safe). */
size_t image_row_bytes(int width, size_t per_pixel);
/* malloc(image_row_bytes(width, per_pixel)); NULL when that overflows. */
void *image_malloc_row(int width, size_t per_pixel);

/* Checks the size a header gives (1 to IMAGE_MAX_DIMENSION each way) and
 * stores it in the reader. Returns 0, or fills err. */
int image_reader_set_size(image_reader *reader, unsigned long width, unsigned long height, rl_error *err);

/* Fills err with the reader's file name and the formatted sentence;
 * returns -1. */
int image_reader_fail(const image_reader *reader, rl_error *err, const char *format, ...) RL_PRINTF(3, 4);

/* The error every codec gives when an allocation fails. */
void image_error_out_of_memory(rl_error *err, const char *name, const char *what);

#endif

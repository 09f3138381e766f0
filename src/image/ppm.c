/* Netpbm PPM, binary kind P6 (4.12.3, 4.4.11.3). RayLab writes maxval 255;
 * it reads maxval 1 to 255 (one byte per sample) and, as an extension, 256
 * to 65535 (two bytes, big-endian), both scaled to 0..255 with rounding.
 *
 * Header: "P6", whitespace, width, whitespace, height, whitespace, maxval,
 * then exactly one whitespace byte; '#' starts a comment that runs to the
 * end of the line wherever whitespace may stand. */
#include "image/image_private.h"

#include <stdlib.h>
#include <string.h>

/* ---- writer ---- */

typedef struct ppm_writer {
    image_writer base;
    long height_at;   /* offset of the height's first digit */
    int height_chars; /* its number of digits */
} ppm_writer;

static int ppm_writer_begin(image_writer *base, rl_error *err)
{
    ppm_writer *writer = (ppm_writer *)base;
    char header[64];
    int width_chars = snprintf(header, sizeof header, "%d", base->width);
    int length = snprintf(header, sizeof header, "P6\n%d %d\n255\n", base->width, base->height);
    writer->height_at = 3 + width_chars + 1;
    writer->height_chars = length - (int)writer->height_at - 5; /* "\n255\n" follows */
    return image_writer_put(base, header, (size_t)length, err);
}

static int ppm_writer_write_row(image_writer *base, const unsigned char *rgb, rl_error *err)
{
    return image_writer_put(base, rgb, (size_t)base->width * 3, err);
}

/* 3.2 left ppm untruncated; we patch it like the others: the new height
 * is right-aligned in the old one's digits ("P6\n320  99\n255\n"), so the
 * header keeps its length and the pixels need not move. */
static int ppm_writer_end(image_writer *base, int rows_written, rl_error *err)
{
    ppm_writer *writer = (ppm_writer *)base;
    char height[16];
    if (rows_written == base->height)
        return 0;
    snprintf(height, sizeof height, "%*d", writer->height_chars, rows_written);
    if (image_writer_seek(base, writer->height_at, err) != 0)
        return -1;
    return image_writer_put(base, height, (size_t)writer->height_chars, err);
}

static void ppm_writer_release(image_writer *base) { (void)base; }

/* ---- reader ---- */

typedef struct ppm_reader {
    image_reader base;
    unsigned maxval;
    size_t bytes_per_sample; /* 1 or 2 */
    unsigned char *row;
} ppm_reader;

/* Whitespace as netpbm has it. */
static int ppm_is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

/* Skips whitespace and comments; returns the first other byte (or -1). */
static int ppm_skip_space(image_source *source)
{
    int c = image_source_read_byte(source);
    for (;;) {
        if (c == '#') {
            while (c >= 0 && c != '\n' && c != '\r')
                c = image_source_read_byte(source);
        } else if (!ppm_is_space(c)) {
            return c;
        }
        c = image_source_read_byte(source);
    }
}

/* One header number and the single whitespace byte that ends it. */
static int ppm_read_number(image_source *source, const char *what, unsigned long *value, rl_error *err)
{
    int c = ppm_skip_space(source);
    if (c < 0) {
        rl_error_set(err, srcloc_file(source->name), "the file ends inside the PPM header, before the %s", what);
        return -1;
    }
    if (c < '0' || c > '9') {
        rl_error_set(err, srcloc_file(source->name), "the PPM header is damaged: the %s is not a number", what);
        return -1;
    }
    *value = 0;
    for (; c >= '0' && c <= '9'; c = image_source_read_byte(source)) {
        *value = *value * 10 + (unsigned long)(c - '0');
        if (*value > 999999999UL) {
            rl_error_set(err, srcloc_file(source->name), "the PPM header gives an absurdly large %s", what);
            return -1;
        }
    }
    /* netpbm reads a comment right after a number as the whitespace
     * that ends it. */
    if (c == '#') {
        while (c >= 0 && c != '\n' && c != '\r')
            c = image_source_read_byte(source);
    }
    if (!ppm_is_space(c)) {
        rl_error_set(err, srcloc_file(source->name), "the PPM header is damaged: no whitespace after the %s", what);
        return -1;
    }
    return 0;
}

static int ppm_check_magic(image_source *source, rl_error *err)
{
    unsigned char magic[2];
    if (image_source_read(source, magic, 2) != 0 || magic[0] != 'P' || magic[1] < '1' || magic[1] > '7') {
        rl_error_set(err, srcloc_file(source->name), "not a PPM file (it does not start with P6)");
        return -1;
    }
    if (magic[1] != '6') {
        rl_error_set(err, srcloc_file(source->name),
                     "this is a netpbm P%c file; RayLab reads only binary colour PPM (P6)", magic[1]);
        return -1;
    }
    return 0;
}

static int ppm_read_header(ppm_reader *reader, unsigned long *width, unsigned long *height, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned long maxval;
    /* After the maxval's single whitespace byte come the pixels (a second
     * whitespace byte would already be data). */
    if (ppm_check_magic(source, err) != 0 || ppm_read_number(source, "width", width, err) != 0 ||
        ppm_read_number(source, "height", height, err) != 0 || ppm_read_number(source, "maxval", &maxval, err) != 0)
        return -1;
    if (maxval < 1 || maxval > 65535) {
        rl_error_set(err, srcloc_file(source->name), "the PPM maxval is %lu; it must be 1 to 65535", maxval);
        return -1;
    }
    reader->maxval = (unsigned)maxval;
    reader->bytes_per_sample = maxval > 255 ? 2 : 1;
    return 0;
}

/* The pixels the header promises must be in the file (more is allowed:
 * netpbm streams may hold several images). */
static int ppm_check_data_size(const ppm_reader *reader, rl_error *err)
{
    const image_source *source = &reader->base.source;
    unsigned long long row = (unsigned long long)reader->base.width * 3 * reader->bytes_per_sample;
    unsigned long long needed = row * (unsigned long long)reader->base.height;
    unsigned long long available = image_source_remaining(source);
    if (available >= needed)
        return 0;
    rl_error_set(err, srcloc_file(source->name),
                 "the file is truncated: a %dx%d PPM image needs %llu bytes of pixels, the file holds %llu "
                 "(enough for %llu of the %d rows)",
                 reader->base.width, reader->base.height, needed, available, available / row, reader->base.height);
    return -1;
}

static int ppm_reader_open(image_reader *base, rl_error *err)
{
    ppm_reader *reader = (ppm_reader *)base;
    unsigned long width, height;
    if (ppm_read_header(reader, &width, &height, err) != 0)
        return -1;
    if (image_reader_set_size(base, width, height, err) != 0 || ppm_check_data_size(reader, err) != 0)
        return -1;
    reader->row = image_malloc_row(base->width, 3 * reader->bytes_per_sample);
    if (!reader->row) {
        image_error_out_of_memory(err, base->source.name, "a PPM row");
        return -1;
    }
    return 0;
}

/* v / maxval as 0..255, rounded to nearest; samples above maxval (invalid)
 * count as maxval. */
static unsigned char ppm_scale(unsigned long value, unsigned long maxval)
{
    if (value > maxval)
        value = maxval;
    return (unsigned char)((value * 255 + maxval / 2) / maxval);
}

static void ppm_convert_row(const ppm_reader *reader, unsigned char *rgb)
{
    size_t i, samples = (size_t)reader->base.width * 3;
    const unsigned char *in = reader->row;
    if (reader->bytes_per_sample == 2) {
        for (i = 0; i < samples; i++)
            rgb[i] = ppm_scale((unsigned long)in[2 * i] << 8 | in[2 * i + 1], reader->maxval);
    } else if (reader->maxval == 255) {
        memcpy(rgb, in, samples);
    } else {
        for (i = 0; i < samples; i++)
            rgb[i] = ppm_scale(in[i], reader->maxval);
    }
}

static int ppm_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    ppm_reader *reader = (ppm_reader *)base;
    size_t row = (size_t)base->width * 3 * reader->bytes_per_sample;
    if (image_source_read(&base->source, reader->row, row) != 0) {
        rl_error_set(err, srcloc_file(base->source.name), "cannot read row %d of the PPM image",
                     base->rows_read + 1);
        return -1;
    }
    ppm_convert_row(reader, rgb);
    return 0;
}

static void ppm_reader_release(image_reader *base)
{
    ppm_reader *reader = (ppm_reader *)base;
    free(reader->row);
}

const image_codec ppm_codec = {
    IMAGE_FORMAT_PPM,
    "ppm",
    "PPM",
    {"ppm", "pnm", NULL, NULL},
    2147483647L, /* the format has no limit; ours is int */
    NULL,
    sizeof(ppm_writer),
    ppm_writer_begin,
    ppm_writer_write_row,
    ppm_writer_end,
    ppm_writer_release,
    sizeof(ppm_reader),
    ppm_reader_open,
    ppm_reader_read_row,
    ppm_reader_release,
};

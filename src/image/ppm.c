/* Netpbm. RayLab writes binary colour PPM (P6, 4.12.3) with maxval 255.
 * It reads the P6 of 4.4.11.3 and, beyond RayLab 1.1, the whole family
 * (netpbm's pbm(5), pgm(5), ppm(5)): PBM, PGM and PPM, each plain (P1, P2,
 * P3: samples as decimal text) or raw (P4: bits, P5, P6: bytes). Maxval 1
 * to 255 (one byte per raw sample) and 256 to 65535 (two bytes,
 * big-endian), scaled to 0..255 with rounding; grey becomes R = G = B; a
 * PBM 1 is black.
 *
 * Header: "Pn", whitespace, width, whitespace, height (then, except for
 * PBM, whitespace and maxval), then exactly one whitespace byte; '#'
 * starts a comment that runs to the end of the line wherever whitespace
 * may stand (in plain pixel data too). */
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
    char magic;              /* '1' to '6' */
    const char *kind;        /* "PBM", "PGM" or "PPM", for messages */
    int plain;               /* P1, P2, P3: samples written as decimal text */
    int bitmap;              /* P1, P4: 1 is black, 0 white */
    unsigned channels;       /* 1 (PBM, PGM) or 3 (PPM) */
    unsigned maxval;         /* 1 for PBM */
    size_t bytes_per_sample; /* raw kinds: 1 or 2 */
    unsigned char *row;      /* raw kinds: one stored row */
} ppm_reader;

/* The reader's error: its file and the sentence. Returns -1. */
#define ppm_fail(reader, err, ...) image_reader_fail(&(reader)->base, err, __VA_ARGS__)

/* Whitespace as netpbm has it. */
static int ppm_is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

static int ppm_skip_comment(image_source *source)
{
    int c = '#';
    while (c >= 0 && c != '\n' && c != '\r')
        c = image_source_read_byte(source);
    return c;
}

/* Skips whitespace and comments; returns the first other byte (or -1). */
static int ppm_skip_space(image_source *source)
{
    int c = image_source_read_byte(source);
    for (;;) {
        if (c == '#')
            c = ppm_skip_comment(source);
        else if (!ppm_is_space(c))
            return c;
        c = image_source_read_byte(source);
    }
}

/* One header number and the single whitespace byte that ends it. */
static int ppm_read_number(ppm_reader *reader, const char *what, unsigned long *value, rl_error *err)
{
    image_source *source = &reader->base.source;
    int c = ppm_skip_space(source);
    if (c < 0)
        return ppm_fail(reader, err, "the file ends inside the %s header, before the %s", reader->kind, what);
    if (c < '0' || c > '9')
        return ppm_fail(reader, err, "the %s header is damaged: the %s is not a number", reader->kind, what);
    *value = 0;
    for (; c >= '0' && c <= '9'; c = image_source_read_byte(source)) {
        *value = *value * 10 + (unsigned long)(c - '0');
        if (*value > 999999999UL)
            return ppm_fail(reader, err, "the %s header gives an absurdly large %s", reader->kind, what);
    }
    /* netpbm reads a comment right after a number as the whitespace
     * that ends it. */
    if (c == '#')
        c = ppm_skip_comment(source);
    if (!ppm_is_space(c))
        return ppm_fail(reader, err, "the %s header is damaged: no whitespace after the %s", reader->kind, what);
    return 0;
}

/* The kinds of netpbm's formats: P1 to P6 are read, P7 (PAM) is not. */
static int ppm_read_magic(ppm_reader *reader, rl_error *err)
{
    static const char *const kinds[] = {"PBM", "PGM", "PPM"};
    unsigned char magic[2];
    if (image_source_read(&reader->base.source, magic, 2) != 0 || magic[0] != 'P' || magic[1] < '1' ||
        magic[1] > '7')
        return ppm_fail(reader, err, "not a netpbm file (it does not start with P1 to P6: PBM, PGM or PPM)");
    if (magic[1] == '7')
        return ppm_fail(reader, err, "this is a netpbm PAM (P7) file; RayLab reads PBM, PGM and PPM (P1 to P6)");
    reader->magic = (char)magic[1];
    reader->plain = magic[1] <= '3';
    reader->kind = kinds[(magic[1] - '1') % 3];
    reader->bitmap = magic[1] == '1' || magic[1] == '4';
    reader->channels = magic[1] == '3' || magic[1] == '6' ? 3 : 1;
    return 0;
}

static int ppm_read_header(ppm_reader *reader, unsigned long *width, unsigned long *height, rl_error *err)
{
    unsigned long maxval = 1;
    /* After the last field's single whitespace byte come the pixels (in a
     * raw file a second whitespace byte would already be data). */
    if (ppm_read_magic(reader, err) != 0 || ppm_read_number(reader, "width", width, err) != 0 ||
        ppm_read_number(reader, "height", height, err) != 0)
        return -1;
    if (!reader->bitmap && ppm_read_number(reader, "maxval", &maxval, err) != 0)
        return -1;
    if (maxval < 1 || maxval > 65535)
        return ppm_fail(reader, err, "the %s maxval is %lu; it must be 1 to 65535", reader->kind, maxval);
    reader->maxval = (unsigned)maxval;
    reader->bytes_per_sample = maxval > 255 ? 2 : 1;
    return 0;
}

/* Bytes of one stored row of a raw file. */
static unsigned long long ppm_raw_row_bytes(const ppm_reader *reader)
{
    if (reader->bitmap)
        return ((unsigned long long)reader->base.width + 7) / 8;
    return (unsigned long long)reader->base.width * reader->channels * reader->bytes_per_sample;
}

/* The pixels the header promises must be in the file, refused before
 * anything is sized by them (more is allowed: netpbm streams may hold
 * several images). Plain files need a byte per PBM pixel, and a digit and
 * a separator per other sample. */
static int ppm_check_data_size(const ppm_reader *reader, rl_error *err)
{
    unsigned long long pixels = (unsigned long long)reader->base.width * (unsigned long long)reader->base.height;
    unsigned long long available = image_source_remaining(&reader->base.source), row, needed;
    if (reader->plain) {
        needed = reader->bitmap ? pixels : pixels * reader->channels * 2 - 1;
        if (available >= needed)
            return 0;
        return ppm_fail(reader, err,
                        "the file is truncated: a %dx%d plain %s image needs at least %llu bytes of pixel text, the "
                        "file holds %llu",
                        reader->base.width, reader->base.height, reader->kind, needed, available);
    }
    row = ppm_raw_row_bytes(reader);
    needed = row * (unsigned long long)reader->base.height;
    if (available >= needed)
        return 0;
    return ppm_fail(reader, err,
                    "the file is truncated: a %dx%d %s image needs %llu bytes of pixels, the file holds %llu "
                    "(enough for %llu of the %d rows)",
                    reader->base.width, reader->base.height, reader->kind, needed, available, available / row,
                    reader->base.height);
}

static int ppm_reader_open(image_reader *base, rl_error *err)
{
    ppm_reader *reader = (ppm_reader *)base;
    unsigned long width, height;
    reader->kind = "PPM";
    if (ppm_read_header(reader, &width, &height, err) != 0)
        return -1;
    if (image_reader_set_size(base, width, height, err) != 0 || ppm_check_data_size(reader, err) != 0)
        return -1;
    if (reader->plain)
        return 0;
    reader->row = image_malloc_row(base->width, reader->channels * reader->bytes_per_sample);
    if (!reader->row) {
        image_error_out_of_memory(err, base->source.name, "a netpbm row");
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

/* Sample i of the stored row, as 0..255. */
static unsigned char ppm_raw_sample(const ppm_reader *reader, size_t i)
{
    const unsigned char *in = reader->row;
    if (reader->bitmap)
        return in[i / 8] & (0x80 >> (i % 8)) ? 0 : 255;
    if (reader->bytes_per_sample == 2)
        return ppm_scale((unsigned long)in[2 * i] << 8 | in[2 * i + 1], reader->maxval);
    if (reader->maxval == 255)
        return in[i];
    return ppm_scale(in[i], reader->maxval);
}

static int ppm_read_raw_row(ppm_reader *reader, unsigned char *rgb, rl_error *err)
{
    size_t x, width = (size_t)reader->base.width;
    if (image_source_read(&reader->base.source, reader->row, (size_t)ppm_raw_row_bytes(reader)) != 0)
        return ppm_fail(reader, err, "cannot read row %d of the %s image", reader->base.rows_read + 1, reader->kind);
    if (reader->channels == 3 && reader->maxval == 255) {
        memcpy(rgb, reader->row, width * 3);
        return 0;
    }
    if (reader->channels == 3) {
        for (x = 0; x < width * 3; x++)
            rgb[x] = ppm_raw_sample(reader, x);
        return 0;
    }
    for (x = 0; x < width; x++)
        rgb[3 * x] = rgb[3 * x + 1] = rgb[3 * x + 2] = ppm_raw_sample(reader, x);
    return 0;
}

/* One sample of a plain file: a 0 or 1 (PBM, no separator needed) or a
 * decimal number; a number ends at whitespace, a comment or the file's end.
 * Returns 0 with *value as 0..255. */
static int ppm_plain_sample(ppm_reader *reader, unsigned char *value, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned long v = 0;
    int c = ppm_skip_space(source), row = reader->base.rows_read + 1;
    if (c < 0)
        return ppm_fail(reader, err, "the file is truncated: it ends in row %d of the %d of the plain %s image", row,
                        reader->base.height, reader->kind);
    if (reader->bitmap) {
        if (c != '0' && c != '1')
            return ppm_fail(reader, err, "the plain PBM data is damaged: row %d holds '%c' where 0 or 1 should be",
                            row, c >= 0x20 && c < 0x7f ? c : '?');
        *value = c == '1' ? 0 : 255;
        return 0;
    }
    if (c < '0' || c > '9')
        return ppm_fail(reader, err, "the plain %s data is damaged: row %d holds '%c' where a number should be",
                        reader->kind, row, c >= 0x20 && c < 0x7f ? c : '?');
    for (; c >= '0' && c <= '9'; c = image_source_read_byte(source))
        if (v < 1000000UL)
            v = v * 10 + (unsigned long)(c - '0'); /* anything larger counts as maxval */
    if (c == '#')
        c = ppm_skip_comment(source);
    if (c >= 0 && !ppm_is_space(c))
        return ppm_fail(reader, err, "the plain %s data is damaged: row %d holds '%c' right after a number",
                        reader->kind, row, c >= 0x20 && c < 0x7f ? c : '?');
    *value = ppm_scale(v, reader->maxval);
    return 0;
}

static int ppm_read_plain_row(ppm_reader *reader, unsigned char *rgb, rl_error *err)
{
    size_t x, c, width = (size_t)reader->base.width;
    for (x = 0; x < width; x++) {
        for (c = 0; c < reader->channels; c++)
            if (ppm_plain_sample(reader, &rgb[3 * x + c], err) != 0)
                return -1;
        if (reader->channels == 1)
            rgb[3 * x + 1] = rgb[3 * x + 2] = rgb[3 * x];
    }
    return 0;
}

static int ppm_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    ppm_reader *reader = (ppm_reader *)base;
    return reader->plain ? ppm_read_plain_row(reader, rgb, err) : ppm_read_raw_row(reader, rgb, err);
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

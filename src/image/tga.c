/* Truevision TGA. RayLab writes 24-bit uncompressed files (4.12.3) and
 * reads them (4.4.11.2), plus 32-bit ones with the alpha ignored.
 *
 * Layout: an 18-byte little-endian header (ID length, colour map type,
 * image type, colour map spec, x/y origin, width, height, bits per pixel,
 * descriptor), the ID field, the colour map, then the pixels as B, G, R
 * (A). Descriptor bit 5 set: the first row stored is the top one; clear:
 * the bottom one. Bit 4 set: each row is stored right to left. */
#include "image/image_private.h"

#include <stdlib.h>
#include <string.h>

#define TGA_HEADER_SIZE 18
#define TGA_HEIGHT_AT 14
#define TGA_TYPE_MAPPED 1
#define TGA_TYPE_TRUE_COLOR 2
#define TGA_TYPE_GREY 3
#define TGA_TYPE_RLE_MAPPED 9
#define TGA_TYPE_RLE_TRUE_COLOR 10
#define TGA_TYPE_RLE_GREY 11
#define TGA_TOP_FIRST 0x20
#define TGA_RIGHT_TO_LEFT 0x10

/* ---- writer ---- */

typedef struct tga_writer {
    image_writer base;
    unsigned char *row; /* B, G, R */
} tga_writer;

static int tga_writer_begin(image_writer *base, rl_error *err)
{
    tga_writer *writer = (tga_writer *)base;
    unsigned char header[TGA_HEADER_SIZE];
    writer->row = image_malloc_row(base->width, 3);
    if (!writer->row) {
        image_error_out_of_memory(err, base->name, "a TGA row");
        return -1;
    }
    memset(header, 0, sizeof header);
    header[2] = TGA_TYPE_TRUE_COLOR;
    image_put_u16_le(header + 12, (unsigned)base->width);
    image_put_u16_le(header + TGA_HEIGHT_AT, (unsigned)base->height);
    header[16] = 24;
    /* Top row first, so rows stream in render order and a truncated file
     * only needs its height patched (3.2). */
    header[17] = TGA_TOP_FIRST;
    return image_writer_put(base, header, sizeof header, err);
}

static int tga_writer_write_row(image_writer *base, const unsigned char *rgb, rl_error *err)
{
    tga_writer *writer = (tga_writer *)base;
    int x;
    for (x = 0; x < base->width; x++) {
        writer->row[3 * x] = rgb[3 * x + 2];
        writer->row[3 * x + 1] = rgb[3 * x + 1];
        writer->row[3 * x + 2] = rgb[3 * x];
    }
    return image_writer_put(base, writer->row, (size_t)base->width * 3, err);
}

static int tga_writer_end(image_writer *base, int rows_written, rl_error *err)
{
    unsigned char height[2];
    if (rows_written == base->height)
        return 0;
    image_put_u16_le(height, (unsigned)rows_written);
    if (image_writer_seek(base, TGA_HEIGHT_AT, err) != 0)
        return -1;
    return image_writer_put(base, height, 2, err);
}

static void tga_writer_release(image_writer *base)
{
    tga_writer *writer = (tga_writer *)base;
    free(writer->row);
}

/* ---- reader ---- */

typedef struct tga_reader {
    image_reader base;
    unsigned bytes_per_pixel; /* 3 or 4 */
    int top_first, right_to_left;
    unsigned long long data_start;
    unsigned char *row;
} tga_reader;

/* 4.4.11.2: only uncompressed true colour. */
static int tga_check_type(const unsigned char *header, const char *name, rl_error *err)
{
    unsigned type = header[2], depth = header[16];
    if (header[1] > 1) {
        rl_error_set(err, srcloc_file(name), "not a TGA file (colour map type %u is unknown)", header[1]);
        return -1;
    }
    if (type == TGA_TYPE_RLE_MAPPED || type == TGA_TYPE_RLE_TRUE_COLOR || type == TGA_TYPE_RLE_GREY) {
        rl_error_set(err, srcloc_file(name),
                     "run-length compressed TGA files are not supported: save it uncompressed (24-bit)");
        return -1;
    }
    if (type == TGA_TYPE_MAPPED || type == TGA_TYPE_GREY) {
        rl_error_set(err, srcloc_file(name), "%s TGA files are not supported: RayLab reads 24-bit true colour",
                     type == TGA_TYPE_MAPPED ? "colour-mapped" : "greyscale");
        return -1;
    }
    if (type != TGA_TYPE_TRUE_COLOR) {
        rl_error_set(err, srcloc_file(name), "not a TGA file RayLab knows (image type %u)", type);
        return -1;
    }
    if (depth != 24 && depth != 32) {
        rl_error_set(err, srcloc_file(name),
                     "%u-bit TGA files are not supported: RayLab reads 24-bit (and 32-bit) true colour", depth);
        return -1;
    }
    return 0;
}

/* The ID field and any colour map come before the pixels (even a true
 * colour file may carry a colour map, which is then skipped). */
static unsigned long long tga_data_offset(const unsigned char *header)
{
    unsigned long long map_entries = header[1] ? image_get_u16_le(header + 5) : 0;
    unsigned long long entry_bytes = ((unsigned long long)header[7] + 7) / 8;
    return TGA_HEADER_SIZE + (unsigned long long)header[0] + map_entries * entry_bytes;
}

/* The pixels the header promises must be in the file: refused before
 * anything is allocated. */
static int tga_check_data_size(const tga_reader *reader, rl_error *err)
{
    const image_source *source = &reader->base.source;
    unsigned long long row = (unsigned long long)reader->base.width * reader->bytes_per_pixel;
    unsigned long long needed = row * (unsigned long long)reader->base.height;
    unsigned long long available = source->size > reader->data_start ? source->size - reader->data_start : 0;
    if (available >= needed)
        return 0;
    rl_error_set(err, srcloc_file(source->name),
                 "the file is truncated: a %dx%d TGA image needs %llu bytes of pixels, the file holds %llu "
                 "(enough for %llu of the %d rows)",
                 reader->base.width, reader->base.height, needed, available, available / row, reader->base.height);
    return -1;
}

static int tga_reader_open(image_reader *base, rl_error *err)
{
    tga_reader *reader = (tga_reader *)base;
    unsigned char header[TGA_HEADER_SIZE];
    image_source *source = &base->source;
    if (image_source_read(source, header, sizeof header) != 0) {
        rl_error_set(err, srcloc_file(source->name), "not a TGA file: it is shorter than the 18-byte header");
        return -1;
    }
    if (tga_check_type(header, source->name, err) != 0)
        return -1;
    if (image_reader_set_size(base, image_get_u16_le(header + 12), image_get_u16_le(header + 14), err) != 0)
        return -1;
    reader->bytes_per_pixel = header[16] / 8u;
    reader->top_first = (header[17] & TGA_TOP_FIRST) != 0;
    reader->right_to_left = (header[17] & TGA_RIGHT_TO_LEFT) != 0;
    reader->data_start = tga_data_offset(header);
    if (tga_check_data_size(reader, err) != 0)
        return -1;
    reader->row = image_malloc_row(base->width, reader->bytes_per_pixel);
    if (!reader->row) {
        image_error_out_of_memory(err, source->name, "a TGA row");
        return -1;
    }
    return image_source_seek(source, reader->data_start);
}

static void tga_convert_row(const tga_reader *reader, unsigned char *rgb)
{
    int x, width = reader->base.width;
    unsigned step = reader->bytes_per_pixel;
    for (x = 0; x < width; x++) {
        const unsigned char *bgr = reader->row + (size_t)(reader->right_to_left ? width - 1 - x : x) * step;
        rgb[3 * x] = bgr[2];
        rgb[3 * x + 1] = bgr[1];
        rgb[3 * x + 2] = bgr[0];
    }
}

static int tga_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    tga_reader *reader = (tga_reader *)base;
    size_t row = (size_t)base->width * reader->bytes_per_pixel;
    /* Rows come out top first; a bottom-first file is read backwards. */
    int stored = reader->top_first ? base->rows_read : base->height - 1 - base->rows_read;
    unsigned long long at = reader->data_start + (unsigned long long)stored * row;
    if ((base->source.position != at && image_source_seek(&base->source, at) != 0) ||
        image_source_read(&base->source, reader->row, row) != 0) {
        rl_error_set(err, srcloc_file(base->source.name), "cannot read row %d of the TGA image", stored + 1);
        return -1;
    }
    tga_convert_row(reader, rgb);
    return 0;
}

static void tga_reader_release(image_reader *base)
{
    tga_reader *reader = (tga_reader *)base;
    free(reader->row);
}

const image_codec tga_codec = {
    IMAGE_FORMAT_TGA,
    "tga",
    "TGA",
    {"tga", NULL, NULL, NULL},
    65535, /* the header's width and height are 16-bit */
    NULL,
    sizeof(tga_writer),
    tga_writer_begin,
    tga_writer_write_row,
    tga_writer_end,
    tga_writer_release,
    sizeof(tga_reader),
    tga_reader_open,
    tga_reader_read_row,
    tga_reader_release,
};

/* Truevision TGA. RayLab writes 24-bit uncompressed files (4.12.3). It
 * reads the uncompressed 24-bit files of 4.4.11.2 and, beyond RayLab 1.1,
 * the files people save: colour-mapped (type 1), true colour (2) of 15,
 * 16, 24 and 32 bits (alpha ignored), greyscale (3), and the run-length
 * compressed forms of each (9, 10, 11), in either origin.
 *
 * Layout (Truevision TGA File Format Specification 2.0): an 18-byte
 * little-endian header (ID length, colour map type, image type, colour map
 * first entry, length and entry size, x/y origin, width, height, bits per
 * pixel, descriptor), the ID field, the colour map, then the pixels as
 * B, G, R (A), or 16-bit x RRRRR GGGGG BBBBB, or a grey or index byte.
 * Descriptor bit 5 set: the first row stored is the top one; clear: the
 * bottom one. Bit 4 set: each row is stored right to left. Run-length
 * data is a sequence of packets: a byte whose top bit says repeat (one
 * pixel follows, used 1 + low 7 bits times) or literal (that many pixels
 * follow). */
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

/* What the pixels hold: an index into the colour map, a colour, a grey. */
typedef enum tga_kind { TGA_KIND_MAPPED, TGA_KIND_TRUE_COLOR, TGA_KIND_GREY } tga_kind;

/* Where the run-length decoder stands: the next byte of the source, and
 * what is left of the current packet (a packet may run on into the next
 * row, as most writers let it). */
typedef struct tga_rle_state {
    unsigned long long position;
    unsigned left;          /* pixels still to come from the packet */
    int repeat;             /* the packet repeats `pixel` */
    unsigned char pixel[4]; /* as stored */
} tga_rle_state;

typedef struct tga_reader {
    image_reader base;
    tga_kind kind;
    int run_length;           /* types 9, 10, 11 */
    unsigned depth;           /* bits per stored pixel */
    unsigned bytes_per_pixel; /* 1 to 4 */
    int top_first, right_to_left;
    unsigned long long data_start;
    unsigned char *row;       /* one stored row */
    unsigned char *palette;   /* colour-mapped: map_length RGB triples */
    unsigned map_first, map_length;
    tga_rle_state rle;
    tga_rle_state *row_starts; /* run-length, bottom first: the state at each stored row */
} tga_reader;

/* The reader's error: its file and the sentence. Returns -1. */
#define tga_fail(reader, err, ...) image_reader_fail(&(reader)->base, err, __VA_ARGS__)

static tga_kind tga_kind_of(unsigned type)
{
    if (type == TGA_TYPE_MAPPED || type == TGA_TYPE_RLE_MAPPED)
        return TGA_KIND_MAPPED;
    if (type == TGA_TYPE_GREY || type == TGA_TYPE_RLE_GREY)
        return TGA_KIND_GREY;
    return TGA_KIND_TRUE_COLOR;
}

static int tga_known_type(unsigned type)
{
    return type == TGA_TYPE_MAPPED || type == TGA_TYPE_TRUE_COLOR || type == TGA_TYPE_GREY ||
           type == TGA_TYPE_RLE_MAPPED || type == TGA_TYPE_RLE_TRUE_COLOR || type == TGA_TYPE_RLE_GREY;
}

static int tga_colour_bits(unsigned bits) { return bits == 15 || bits == 16 || bits == 24 || bits == 32; }

/* The colour map a colour-mapped file needs: present, 15- to 32-bit
 * entries, not empty. */
static int tga_check_map(const tga_reader *reader, const unsigned char *header, rl_error *err)
{
    if (header[1] != 1)
        return tga_fail(reader, err, "the TGA file is colour-mapped (image type %u) but has no colour map", header[2]);
    if (!tga_colour_bits(header[7]))
        return tga_fail(reader, err,
                        "TGA colour maps of %u-bit entries are not supported: RayLab reads 15, 16, 24 and 32 bits",
                        header[7]);
    if (image_get_u16_le(header + 5) == 0)
        return tga_fail(reader, err, "the TGA colour map is empty (it has 0 entries)");
    return 0;
}

/* Types 1, 2, 3 and their run-length forms 9, 10, 11, with the depths
 * each may have (docs/images.md). */
static int tga_check_type(const tga_reader *reader, const unsigned char *header, rl_error *err)
{
    unsigned type = header[2], depth = header[16];
    if (header[1] > 1)
        return tga_fail(reader, err, "not a TGA file (colour map type %u is unknown)", header[1]);
    if (!tga_known_type(type))
        return tga_fail(reader, err, "not a TGA file RayLab knows (image type %u)", type);
    switch (tga_kind_of(type)) {
    case TGA_KIND_MAPPED:
        if (depth != 8)
            return tga_fail(reader, err,
                            "colour-mapped TGA files with %u-bit indices are not supported: RayLab reads 8-bit indices",
                            depth);
        return tga_check_map(reader, header, err);
    case TGA_KIND_GREY:
        if (depth != 8 && depth != 16)
            return tga_fail(reader, err,
                            "%u-bit greyscale TGA files are not supported: RayLab reads 8-bit grey (and 16-bit grey "
                            "with alpha)",
                            depth);
        return 0;
    default:
        if (!tga_colour_bits(depth))
            return tga_fail(reader, err,
                            "%u-bit true-colour TGA files are not supported: RayLab reads 15, 16, 24 and 32 bits",
                            depth);
        return 0;
    }
}

/* The ID field and any colour map come before the pixels. */
static unsigned long long tga_map_offset(const unsigned char *header) { return TGA_HEADER_SIZE + header[0]; }

static unsigned long long tga_map_bytes(const unsigned char *header)
{
    unsigned long long entries = header[1] ? image_get_u16_le(header + 5) : 0;
    return entries * (((unsigned long long)header[7] + 7) / 8);
}

/* 5 bits to 8, rounded to nearest as netpbm and ImageMagick do: the same
 * as a PPM of maxval 31. */
static unsigned char tga_scale_5(unsigned v) { return (unsigned char)((v * 255 + 15) / 31); }

/* One stored colour (15/16 bits: x RRRRR GGGGG BBBBB, little-endian; 24/32
 * bits: B, G, R (, A)) as R, G, B; alpha and attribute bits are ignored. */
static void tga_colour_rgb(const unsigned char *p, unsigned bytes, unsigned char *rgb)
{
    if (bytes == 2) {
        unsigned v = image_get_u16_le(p);
        rgb[0] = tga_scale_5(v >> 10 & 31);
        rgb[1] = tga_scale_5(v >> 5 & 31);
        rgb[2] = tga_scale_5(v & 31);
    } else {
        rgb[0] = p[2];
        rgb[1] = p[1];
        rgb[2] = p[0];
    }
}

/* The colour map as RGB triples; its size was checked against the file. */
static int tga_read_palette(tga_reader *reader, const unsigned char *header, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned entry_bytes = (header[7] + 7u) / 8u, i;
    unsigned char entry[4];
    reader->map_first = image_get_u16_le(header + 3);
    reader->map_length = image_get_u16_le(header + 5);
    reader->palette = malloc((size_t)reader->map_length * 3);
    if (!reader->palette) {
        image_error_out_of_memory(err, source->name, "the TGA colour map");
        return -1;
    }
    if (image_source_seek(source, tga_map_offset(header)) != 0)
        return tga_fail(reader, err, "the file is truncated inside the TGA colour map");
    for (i = 0; i < reader->map_length; i++) {
        if (image_source_read(source, entry, entry_bytes) != 0)
            return tga_fail(reader, err, "the file is truncated inside the TGA colour map");
        tga_colour_rgb(entry, entry_bytes, reader->palette + 3 * (size_t)i);
    }
    return 0;
}

/* The pixels the header promises must be in the file, refused before
 * anything is sized by them: exactly when uncompressed; run-length data
 * holds at most 128 pixels per packet of 1 + bytes_per_pixel bytes. */
static int tga_check_data_size(const tga_reader *reader, rl_error *err)
{
    const image_source *source = &reader->base.source;
    unsigned long long row = (unsigned long long)reader->base.width * reader->bytes_per_pixel;
    unsigned long long pixels = (unsigned long long)reader->base.width * (unsigned long long)reader->base.height;
    unsigned long long available = source->size > reader->data_start ? source->size - reader->data_start : 0;
    unsigned long long needed;
    if (source->size < reader->data_start)
        return tga_fail(reader, err,
                        "the file is truncated: its header, ID field and colour map need %llu bytes, the file holds "
                        "%llu",
                        reader->data_start, source->size);
    if (reader->run_length) {
        needed = (pixels + 127) / 128 * (1 + reader->bytes_per_pixel);
        if (available >= needed)
            return 0;
        return tga_fail(reader, err,
                        "the file is truncated: a %dx%d run-length TGA image needs at least %llu bytes of pixel "
                        "data, the file holds %llu",
                        reader->base.width, reader->base.height, needed, available);
    }
    needed = row * (unsigned long long)reader->base.height;
    if (available >= needed)
        return 0;
    return tga_fail(reader, err,
                    "the file is truncated: a %dx%d TGA image needs %llu bytes of pixels, the file holds %llu "
                    "(enough for %llu of the %d rows)",
                    reader->base.width, reader->base.height, needed, available, available / row, reader->base.height);
}

/* ---- run-length data (types 9, 10, 11) ---- */

/* Decodes one stored row from reader->rle into reader->row. */
static int tga_rle_row(tga_reader *reader, int stored, rl_error *err)
{
    image_source *source = &reader->base.source;
    tga_rle_state *state = &reader->rle;
    unsigned bpp = reader->bytes_per_pixel;
    unsigned width = (unsigned)reader->base.width, x = 0;
    while (x < width) {
        unsigned n;
        if (state->left == 0) {
            int c = image_source_read_byte(source);
            if (c < 0)
                break;
            state->repeat = (c & 0x80) != 0;
            state->left = (unsigned)(c & 0x7f) + 1;
            if (state->repeat && image_source_read(source, state->pixel, bpp) != 0)
                break;
        }
        n = state->left < width - x ? state->left : width - x;
        if (state->repeat) {
            unsigned i;
            for (i = 0; i < n; i++)
                memcpy(reader->row + (size_t)(x + i) * bpp, state->pixel, bpp);
        } else if (image_source_read(source, reader->row + (size_t)x * bpp, (size_t)n * bpp) != 0) {
            break;
        }
        x += n;
        state->left -= n;
    }
    state->position = source->position;
    if (x == width)
        return 0;
    return tga_fail(reader, err,
                    "the file is truncated: the run-length data ends in row %d of the %d stored in the TGA image",
                    stored + 1, reader->base.height);
}

/* A bottom-first file stores the top row last: one pass over the data
 * notes where each stored row starts (and finds any damage at open), so
 * rows can be read top first without holding the picture. */
static int tga_index_rows(tga_reader *reader, rl_error *err)
{
    int y;
    reader->row_starts = malloc(sizeof *reader->row_starts * (size_t)reader->base.height);
    if (!reader->row_starts) {
        image_error_out_of_memory(err, reader->base.source.name, "the TGA row index");
        return -1;
    }
    for (y = 0; y < reader->base.height; y++) {
        reader->row_starts[y] = reader->rle;
        if (tga_rle_row(reader, y, err) != 0)
            return -1;
    }
    return 0;
}

static int tga_start_data(tga_reader *reader, rl_error *err)
{
    image_source *source = &reader->base.source;
    memset(&reader->rle, 0, sizeof reader->rle);
    reader->rle.position = reader->data_start;
    if (image_source_seek(source, reader->data_start) != 0)
        return tga_fail(reader, err, "the file is truncated before the TGA pixels");
    if (!reader->run_length || reader->top_first)
        return 0;
    if (tga_index_rows(reader, err) != 0)
        return -1;
    return 0;
}

static int tga_reader_open(image_reader *base, rl_error *err)
{
    tga_reader *reader = (tga_reader *)base;
    unsigned char header[TGA_HEADER_SIZE];
    image_source *source = &base->source;
    if (image_source_read(source, header, sizeof header) != 0)
        return tga_fail(reader, err, "not a TGA file: it is shorter than the 18-byte header");
    if (tga_check_type(reader, header, err) != 0)
        return -1;
    if (image_reader_set_size(base, image_get_u16_le(header + 12), image_get_u16_le(header + 14), err) != 0)
        return -1;
    reader->kind = tga_kind_of(header[2]);
    reader->run_length = header[2] >= TGA_TYPE_RLE_MAPPED;
    reader->depth = header[16];
    reader->bytes_per_pixel = (header[16] + 7u) / 8u;
    reader->top_first = (header[17] & TGA_TOP_FIRST) != 0;
    reader->right_to_left = (header[17] & TGA_RIGHT_TO_LEFT) != 0;
    reader->data_start = tga_map_offset(header) + tga_map_bytes(header);
    if (tga_check_data_size(reader, err) != 0)
        return -1;
    if (reader->kind == TGA_KIND_MAPPED && tga_read_palette(reader, header, err) != 0)
        return -1;
    reader->row = image_malloc_row(base->width, reader->bytes_per_pixel);
    if (!reader->row) {
        image_error_out_of_memory(err, source->name, "a TGA row");
        return -1;
    }
    return tga_start_data(reader, err);
}

/* The colour of map entry `index` (stored as index + map_first). */
static int tga_map_colour(const tga_reader *reader, unsigned index, int x, int y, unsigned char *rgb, rl_error *err)
{
    unsigned first = reader->map_first;
    if (index < first || index - first >= reader->map_length)
        return tga_fail(reader, err, "pixel (%d, %d) uses colour %u, but the TGA colour map holds colours %u to %u", x,
                        y, index, first, first + reader->map_length - 1);
    memcpy(rgb, reader->palette + 3 * (size_t)(index - first), 3);
    return 0;
}

/* Picture row y (top first) from the stored row in reader->row. */
static int tga_convert_row(const tga_reader *reader, int y, unsigned char *rgb, rl_error *err)
{
    int x, width = reader->base.width;
    unsigned step = reader->bytes_per_pixel;
    for (x = 0; x < width; x++) {
        const unsigned char *p = reader->row + (size_t)(reader->right_to_left ? width - 1 - x : x) * step;
        unsigned char *out = rgb + 3 * (size_t)x;
        if (reader->kind == TGA_KIND_MAPPED) {
            if (tga_map_colour(reader, p[0], x, y, out, err) != 0)
                return -1;
        } else if (reader->kind == TGA_KIND_GREY) {
            out[0] = out[1] = out[2] = p[0]; /* a second byte is alpha */
        } else {
            tga_colour_rgb(p, step, out);
        }
    }
    return 0;
}

static int tga_read_stored_row(tga_reader *reader, int stored, rl_error *err)
{
    image_source *source = &reader->base.source;
    size_t row = (size_t)reader->base.width * reader->bytes_per_pixel;
    unsigned long long at;
    if (reader->run_length) {
        if (reader->row_starts)
            reader->rle = reader->row_starts[stored];
        if (source->position != reader->rle.position && image_source_seek(source, reader->rle.position) != 0)
            return tga_fail(reader, err, "cannot read row %d of the TGA image", stored + 1);
        return tga_rle_row(reader, stored, err);
    }
    at = reader->data_start + (unsigned long long)stored * row;
    if ((source->position != at && image_source_seek(source, at) != 0) ||
        image_source_read(source, reader->row, row) != 0)
        return tga_fail(reader, err, "cannot read row %d of the TGA image", stored + 1);
    return 0;
}

static int tga_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    tga_reader *reader = (tga_reader *)base;
    /* Rows come out top first; a bottom-first file is read backwards. */
    int stored = reader->top_first ? base->rows_read : base->height - 1 - base->rows_read;
    if (tga_read_stored_row(reader, stored, err) != 0)
        return -1;
    return tga_convert_row(reader, base->rows_read, rgb, err);
}

static void tga_reader_release(image_reader *base)
{
    tga_reader *reader = (tga_reader *)base;
    free(reader->row);
    free(reader->palette);
    free(reader->row_starts);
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

/* IFF ILBM (EA IFF 85, "ILBM" form). RayLab writes the 24-bit deep kind of
 * 4.12.3 ("24-bit compressed IFF ILBM") and reads that and the 1-8 bitplane
 * colour-mapped kind of 4.4.11.1.
 *
 * Layout: "FORM" size "ILBM", then chunks (4-byte id, 4-byte big-endian
 * size, data, a pad byte when the size is odd). BMHD gives the size, the
 * number of bitplanes, the masking and the compression; CMAP the colours;
 * CAMG the Amiga display mode; BODY the rows. Each row holds every bitplane
 * in turn (then the mask plane when masking is 1), each plane row
 * ((width + 15) / 16) * 2 bytes with the leftmost pixel in the top bit. A
 * 24-bit picture has 24 planes: red bits 0..7, then green, then blue. */
#include "image/byterun.h"
#include "image/image_private.h"

#include <stdlib.h>
#include <string.h>

#define IFF_HEADER_SIZE 48
/* Offsets in the header we write (FORM, BMHD, BODY), patched by end(). */
#define IFF_FORM_SIZE_AT 4
#define IFF_BMHD_HEIGHT_AT 22
#define IFF_BMHD_PAGE_HEIGHT_AT 38
#define IFF_BODY_SIZE_AT 44
/* FORM's size counts "ILBM", the BMHD chunk and the BODY header. */
#define IFF_FORM_OVERHEAD (4 + 8 + 20 + 8)

#define IFF_DEEP_PLANES 24
#define IFF_MAX_PLANES 33 /* 24 or 8 planes, plus a mask plane */

#define CAMG_HAM 0x800UL
#define CAMG_EXTRA_HALFBRITE 0x80UL

enum { IFF_MASK_NONE, IFF_MASK_PLANE, IFF_MASK_TRANSPARENT_COLOR, IFF_MASK_LASSO };
enum { IFF_COMPRESSION_NONE, IFF_COMPRESSION_BYTERUN1 };

static size_t iff_plane_row_bytes(int width) { return ((size_t)width + 15) / 16 * 2; }

/* ---- writer ---- */

typedef struct iff_writer {
    image_writer base;
    size_t plane_row_bytes;
    unsigned char *planes; /* the 24 plane rows of one row */
    unsigned char *packed; /* one plane row, ByteRun1-packed */
    unsigned long long body_size;
} iff_writer;

static void iff_build_header(unsigned char *header, int width, int height)
{
    memset(header, 0, IFF_HEADER_SIZE);
    memcpy(header, "FORM", 4);
    memcpy(header + 8, "ILBM", 4);
    memcpy(header + 12, "BMHD", 4);
    image_put_u32_be(header + 16, 20);
    image_put_u16_be(header + 20, (unsigned)width);
    image_put_u16_be(header + 22, (unsigned)height);
    /* x, y origin 0; then nPlanes, masking, compression, pad, transparent colour. */
    header[28] = IFF_DEEP_PLANES;
    header[29] = IFF_MASK_NONE;
    header[30] = IFF_COMPRESSION_BYTERUN1;
    header[34] = 1; /* xAspect: square pixels */
    header[35] = 1; /* yAspect */
    image_put_u16_be(header + 36, (unsigned)width);
    image_put_u16_be(header + 38, (unsigned)height);
    memcpy(header + 40, "BODY", 4);
    image_put_u32_be(header + IFF_FORM_SIZE_AT, IFF_FORM_OVERHEAD);
}

/* FORM and BODY sizes are 32-bit: refuse at the start a picture whose rows
 * might not fit, rather than fail after hours of rendering. */
static int iff_check_worst_size(const image_writer *writer, size_t plane_row_bytes, rl_error *err)
{
    unsigned long long row = (unsigned long long)byterun_max_packed_size(plane_row_bytes) * IFF_DEEP_PLANES;
    unsigned long long worst = row * (unsigned long long)writer->height + IFF_FORM_OVERHEAD + 1;
    if (worst <= 0xffffffffULL)
        return 0;
    rl_error_set(err, srcloc_file(writer->name),
                 "a %dx%d IFF ILBM file might exceed the format's 4 GiB limit; "
                 "IFF can hold at most %llu rows of this width (use TGA or PPM for larger pictures)",
                 writer->width, writer->height, (0xffffffffULL - IFF_FORM_OVERHEAD - 1) / row);
    return -1;
}

static int iff_writer_begin(image_writer *base, rl_error *err)
{
    iff_writer *writer = (iff_writer *)base;
    unsigned char header[IFF_HEADER_SIZE];
    writer->plane_row_bytes = iff_plane_row_bytes(base->width);
    if (iff_check_worst_size(base, writer->plane_row_bytes, err) != 0)
        return -1;
    writer->planes = malloc(writer->plane_row_bytes * IFF_DEEP_PLANES);
    writer->packed = malloc(byterun_max_packed_size(writer->plane_row_bytes));
    if (!writer->planes || !writer->packed) {
        image_error_out_of_memory(err, base->name, "an IFF row");
        return -1;
    }
    iff_build_header(header, base->width, base->height);
    return image_writer_put(base, header, sizeof header, err);
}

/* The 8x8 bit matrix transpose of Hacker's Delight (Warren, 2nd ed., 7-3,
 * transpose8rS64): byte k of x (k = 0 the top byte) holding channel bytes
 * of 8 pixels becomes byte 7 - b holding bit b of each, pixel 0 in the top
 * bit; the transpose is its own inverse, so the reader uses it too. */
static unsigned long long iff_transpose8(unsigned long long x)
{
    x = (x & 0xAA55AA55AA55AA55ULL) | ((x & 0x00AA00AA00AA00AAULL) << 7) | ((x >> 7) & 0x00AA00AA00AA00AAULL);
    x = (x & 0xCCCC3333CCCC3333ULL) | ((x & 0x0000CCCC0000CCCCULL) << 14) | ((x >> 14) & 0x0000CCCC0000CCCCULL);
    x = (x & 0xF0F0F0F00F0F0F0FULL) | ((x & 0x00000000F0F0F0F0ULL) << 28) | ((x >> 28) & 0x00000000F0F0F0F0ULL);
    return x;
}

/* Channel `channel` of pixels 8 * group ... 8 * group + 7 (0 past the
 * row's end), pixel 0 in the top byte. */
static unsigned long long iff_gather_channel(const unsigned char *rgb, int width, int group, int channel)
{
    unsigned long long x = 0;
    int k, pixel;
    for (k = 0; k < 8; k++) {
        pixel = 8 * group + k;
        x = x << 8 | (pixel < width ? rgb[3 * pixel + channel] : 0u);
    }
    return x;
}

/* All 24 plane rows of one picture row: plane 8 * channel + bit. */
static void iff_split_planes(const unsigned char *rgb, int width, unsigned char *planes, size_t plane_row_bytes)
{
    int group, groups = (width + 7) / 8, channel, bit;
    memset(planes, 0, plane_row_bytes * IFF_DEEP_PLANES);
    for (group = 0; group < groups; group++) {
        for (channel = 0; channel < 3; channel++) {
            unsigned long long x = iff_transpose8(iff_gather_channel(rgb, width, group, channel));
            for (bit = 0; bit < 8; bit++)
                planes[(size_t)(8 * channel + bit) * plane_row_bytes + (size_t)group] =
                    (unsigned char)(x >> (8 * bit) & 0xff);
        }
    }
}

static int iff_writer_write_row(image_writer *base, const unsigned char *rgb, rl_error *err)
{
    iff_writer *writer = (iff_writer *)base;
    int plane;
    size_t packed;
    iff_split_planes(rgb, base->width, writer->planes, writer->plane_row_bytes);
    for (plane = 0; plane < IFF_DEEP_PLANES; plane++) {
        packed = byterun_pack(writer->planes + (size_t)plane * writer->plane_row_bytes, writer->plane_row_bytes,
                              writer->packed);
        if (image_writer_put(base, writer->packed, packed, err) != 0)
            return -1;
        writer->body_size += packed;
    }
    return 0;
}

static int iff_patch(image_writer *base, long offset, unsigned char *field, size_t size, rl_error *err)
{
    if (image_writer_seek(base, offset, err) != 0)
        return -1;
    return image_writer_put(base, field, size, err);
}

static int iff_writer_end(image_writer *base, int rows_written, rl_error *err)
{
    iff_writer *writer = (iff_writer *)base;
    unsigned char form_size[4], body_size[4], height[2];
    unsigned long long pad = writer->body_size & 1;
    /* Every chunk is padded to an even length (EA IFF 85). */
    if (pad && image_writer_put(base, "", 1, err) != 0)
        return -1;
    image_put_u32_be(form_size, (unsigned long)(IFF_FORM_OVERHEAD + writer->body_size + pad));
    image_put_u32_be(body_size, (unsigned long)writer->body_size);
    image_put_u16_be(height, (unsigned)rows_written);
    if (iff_patch(base, IFF_FORM_SIZE_AT, form_size, 4, err) != 0 ||
        iff_patch(base, IFF_BODY_SIZE_AT, body_size, 4, err) != 0)
        return -1;
    if (rows_written == base->height)
        return 0;
    /* 3.2: an interrupted render is truncated to the rows done. */
    if (iff_patch(base, IFF_BMHD_HEIGHT_AT, height, 2, err) != 0)
        return -1;
    return iff_patch(base, IFF_BMHD_PAGE_HEIGHT_AT, height, 2, err);
}

static void iff_writer_release(image_writer *base)
{
    iff_writer *writer = (iff_writer *)base;
    free(writer->planes);
    free(writer->packed);
}

/* ---- reader ---- */

typedef struct iff_bitmap_header {
    int present;
    unsigned width, height;
    unsigned planes, masking, compression;
} iff_bitmap_header;

typedef struct iff_reader {
    image_reader base;
    iff_bitmap_header bmhd;
    unsigned char colormap[256][3];
    int colormap_size; /* -1: no CMAP chunk */
    unsigned long camg;
    unsigned long long body_start;
    unsigned long long body_size;  /* as the chunk header says */
    unsigned long long body_limit; /* where reading must stop */
    int stored_planes;             /* planes per row, with the mask plane */
    size_t plane_row_bytes;
    unsigned char *planes; /* stored_planes plane rows */
} iff_reader;

static int iff_read_form(iff_reader *reader, unsigned long long *form_end, rl_error *err)
{
    unsigned char header[12];
    char type[5];
    image_source *source = &reader->base.source;
    if (image_source_read(source, header, 12) != 0 || memcmp(header, "FORM", 4) != 0) {
        rl_error_set(err, srcloc_file(source->name), "not an IFF file (it does not start with a FORM header)");
        return -1;
    }
    image_printable_id(header + 8, type);
    if (memcmp(header + 8, "PBM ", 4) == 0) {
        rl_error_set(err, srcloc_file(source->name),
                     "this is a chunky IFF PBM picture (PC Deluxe Paint); RayLab reads only planar IFF ILBM");
        return -1;
    }
    if (memcmp(header + 8, "ILBM", 4) != 0) {
        rl_error_set(err, srcloc_file(source->name), "this is an IFF '%s' file, not an ILBM picture", type);
        return -1;
    }
    /* A FORM size beyond the file's end: the BODY check below reports it. */
    *form_end = 8 + (unsigned long long)image_get_u32_be(header + 4);
    if (*form_end > source->size)
        *form_end = source->size;
    return 0;
}

static int iff_read_bmhd(iff_reader *reader, unsigned long size, rl_error *err)
{
    unsigned char data[20];
    image_source *source = &reader->base.source;
    if (size < 20 || image_source_read(source, data, 20) != 0) {
        rl_error_set(err, srcloc_file(source->name), "the BMHD chunk is %lu bytes long; it must hold 20", size);
        return -1;
    }
    reader->bmhd.present = 1;
    reader->bmhd.width = image_get_u16_be(data);
    reader->bmhd.height = image_get_u16_be(data + 2);
    reader->bmhd.planes = data[8];
    reader->bmhd.masking = data[9];
    reader->bmhd.compression = data[10];
    return 0;
}

static int iff_read_cmap(iff_reader *reader, unsigned long size, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned long count = size / 3;
    if (count > 256)
        count = 256; /* more colours than 8 planes can index: the rest is skipped */
    if (image_source_read(source, reader->colormap, count * 3) != 0) {
        rl_error_set(err, srcloc_file(source->name), "the CMAP chunk is cut short");
        return -1;
    }
    reader->colormap_size = (int)count;
    return 0;
}

static int iff_read_camg(iff_reader *reader, unsigned long size, rl_error *err)
{
    unsigned char data[4];
    image_source *source = &reader->base.source;
    if (size < 4 || image_source_read(source, data, 4) != 0) {
        rl_error_set(err, srcloc_file(source->name), "the CAMG chunk is %lu bytes long; it must hold 4", size);
        return -1;
    }
    reader->camg = image_get_u32_be(data);
    return 0;
}

static int iff_read_known_chunk(iff_reader *reader, const unsigned char *id, unsigned long size, rl_error *err)
{
    if (memcmp(id, "BMHD", 4) == 0)
        return iff_read_bmhd(reader, size, err);
    if (memcmp(id, "CMAP", 4) == 0)
        return iff_read_cmap(reader, size, err);
    if (memcmp(id, "CAMG", 4) == 0)
        return iff_read_camg(reader, size, err);
    return 0; /* anything else is skipped */
}

/* Reads chunks up to the BODY, leaving the source at its first byte. */
static int iff_find_body(iff_reader *reader, unsigned long long form_end, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned char chunk[8];
    char id[5];
    unsigned long size;
    unsigned long long start, next;
    while (source->position + 8 <= form_end && image_source_read(source, chunk, 8) == 0) {
        size = image_get_u32_be(chunk + 4);
        start = source->position;
        if (memcmp(chunk, "BODY", 4) == 0) {
            reader->body_start = start;
            reader->body_size = size;
            reader->body_limit = start + size < source->size ? start + size : source->size;
            return 0;
        }
        next = start + size + (size & 1); /* chunks are padded to even lengths */
        image_printable_id(chunk, id);
        if (start + size > source->size) {
            rl_error_set(err, srcloc_file(source->name),
                         "the file is truncated: the %s chunk needs %lu bytes, %llu are left", id, size,
                         source->size - start);
            return -1;
        }
        if (iff_read_known_chunk(reader, chunk, size, err) != 0)
            return -1;
        if (image_source_seek(source, next < source->size ? next : source->size) != 0) {
            rl_error_set(err, srcloc_file(source->name), "cannot skip the %s chunk", id);
            return -1;
        }
    }
    rl_error_set(err, srcloc_file(source->name), "the IFF file has no BODY chunk (no picture data)");
    return -1;
}

/* 4.4.11.1: 1-8 bitplanes through a colour map, or 24-bit; not HAM, EHB,
 * 12-, 15- or 16-bit. */
static int iff_check_kind(const iff_reader *reader, rl_error *err)
{
    const iff_bitmap_header *bmhd = &reader->bmhd;
    const char *name = reader->base.source.name;
    if (reader->camg & CAMG_HAM) {
        rl_error_set(err, srcloc_file(name), "HAM (hold-and-modify) IFF pictures are not supported");
        return -1;
    }
    if (reader->camg & CAMG_EXTRA_HALFBRITE) {
        rl_error_set(err, srcloc_file(name), "Extra Half-Brite (EHB) IFF pictures are not supported");
        return -1;
    }
    if (bmhd->planes != IFF_DEEP_PLANES && (bmhd->planes < 1 || bmhd->planes > 8)) {
        rl_error_set(err, srcloc_file(name),
                     "IFF pictures with %u bitplanes are not supported: RayLab reads 1 to 8 bitplanes "
                     "(colour-mapped) and 24 (true colour)",
                     bmhd->planes);
        return -1;
    }
    if (bmhd->planes <= 8 && reader->colormap_size < 0) {
        rl_error_set(err, srcloc_file(name), "the IFF picture has %u bitplanes but no CMAP chunk (colour map)",
                     bmhd->planes);
        return -1;
    }
    return 0;
}

static int iff_check_coding(const iff_reader *reader, rl_error *err)
{
    const iff_bitmap_header *bmhd = &reader->bmhd;
    const char *name = reader->base.source.name;
    if (bmhd->compression > IFF_COMPRESSION_BYTERUN1) {
        rl_error_set(err, srcloc_file(name),
                     "IFF compression method %u is unknown (ILBM has 0 = none and 1 = ByteRun1)", bmhd->compression);
        return -1;
    }
    if (bmhd->masking > IFF_MASK_LASSO) {
        rl_error_set(err, srcloc_file(name), "IFF masking method %u is unknown (ILBM has 0 to 3)", bmhd->masking);
        return -1;
    }
    return 0;
}

/* The declared BODY runs past the end of the file. */
static int iff_body_truncated(const iff_reader *reader)
{
    return reader->body_start + reader->body_size > reader->base.source.size;
}

/* Refuses, before anything is allocated, a BODY that cannot hold the rows
 * the header promises. ByteRun1 turns 2 bytes into at most 128. */
static int iff_check_body_size(const iff_reader *reader, rl_error *err)
{
    const image_source *source = &reader->base.source;
    unsigned long long row = (unsigned long long)reader->plane_row_bytes * (unsigned)reader->stored_planes;
    unsigned long long available = reader->body_limit - source->position;
    unsigned long long capacity =
        reader->bmhd.compression == IFF_COMPRESSION_BYTERUN1 ? available * 64 : available;
    unsigned long long rows = capacity / row;
    /* -c reads what whole rows there are and continues after them. */
    if (rows >= (unsigned long long)reader->base.height || reader->base.partial)
        return 0;
    if (reader->bmhd.compression == IFF_COMPRESSION_BYTERUN1)
        rl_error_set(err, srcloc_file(source->name),
                     "%sthe BODY chunk holds %llu bytes, too few for %d rows even if perfectly packed",
                     iff_body_truncated(reader) ? "the file is truncated: " : "", available,
                     reader->base.height);
    else
        rl_error_set(err, srcloc_file(source->name), "%sthe BODY chunk ends after %llu of %d rows",
                     iff_body_truncated(reader) ? "the file is truncated: " : "", rows, reader->base.height);
    return -1;
}

static int iff_reader_open(image_reader *base, rl_error *err)
{
    iff_reader *reader = (iff_reader *)base;
    unsigned long long form_end;
    reader->colormap_size = -1;
    if (iff_read_form(reader, &form_end, err) != 0 || iff_find_body(reader, form_end, err) != 0)
        return -1;
    if (!reader->bmhd.present) {
        rl_error_set(err, srcloc_file(base->source.name), "the IFF file has no BMHD chunk before its BODY");
        return -1;
    }
    if (iff_check_kind(reader, err) != 0 || iff_check_coding(reader, err) != 0)
        return -1;
    if (image_reader_set_size(base, reader->bmhd.width, reader->bmhd.height, err) != 0)
        return -1;
    reader->stored_planes = (int)reader->bmhd.planes + (reader->bmhd.masking == IFF_MASK_PLANE);
    reader->plane_row_bytes = iff_plane_row_bytes(base->width);
    if (iff_check_body_size(reader, err) != 0)
        return -1;
    reader->planes = malloc(reader->plane_row_bytes * (size_t)reader->stored_planes);
    if (!reader->planes) {
        image_error_out_of_memory(err, base->source.name, "an IFF row");
        return -1;
    }
    return 0;
}

static void iff_error_short_body(iff_reader *reader, rl_error *err)
{
    reader->base.truncated = 1;
    if (reader->base.partial)
        rl_error_set(err, srcloc_file(reader->base.source.name),
                     "the file is truncated at row %d: its BODY chunk holds %d whole rows of the %d its header says",
                     reader->base.rows_read, reader->base.rows_read, reader->base.height);
    else
        rl_error_set(err, srcloc_file(reader->base.source.name), "%sthe BODY chunk ends after %d of %d rows",
                     iff_body_truncated(reader) ? "the file is truncated: " : "", reader->base.rows_read,
                     reader->base.height);
}

static int iff_read_planes(iff_reader *reader, rl_error *err)
{
    image_source *source = &reader->base.source;
    size_t bytes = reader->plane_row_bytes;
    byterun_status status = BYTERUN_OK;
    int plane;
    for (plane = 0; plane < reader->stored_planes && status == BYTERUN_OK; plane++) {
        unsigned char *row = reader->planes + (size_t)plane * bytes;
        if (reader->bmhd.compression == IFF_COMPRESSION_BYTERUN1)
            status = byterun_unpack(source, reader->body_limit, row, bytes);
        else if (source->position + bytes > reader->body_limit || image_source_read(source, row, bytes) != 0)
            status = BYTERUN_END_OF_DATA;
    }
    if (status == BYTERUN_OVERRUN) {
        rl_error_set(err, srcloc_file(source->name),
                     "corrupt BODY chunk: a ByteRun1 run goes past the end of row %d (bitplane %d of %d)",
                     reader->base.rows_read + 1, plane, reader->stored_planes);
        return -1;
    }
    if (status == BYTERUN_END_OF_DATA) {
        iff_error_short_body(reader, err);
        return -1;
    }
    return 0;
}

static unsigned iff_plane_bit(const unsigned char *plane, int x) { return plane[x >> 3] >> (7 - (x & 7)) & 1; }

/* 24 planes back to pixels, 8 at a time: the writer's transpose undone. */
static void iff_deep_pixels(const iff_reader *reader, unsigned char *rgb)
{
    int group, groups = (reader->base.width + 7) / 8, channel, bit, k, pixel;
    size_t row = reader->plane_row_bytes;
    for (group = 0; group < groups; group++) {
        for (channel = 0; channel < 3; channel++) {
            unsigned long long x = 0;
            for (bit = 7; bit >= 0; bit--)
                x = x << 8 | reader->planes[(size_t)(8 * channel + bit) * row + (size_t)group];
            x = iff_transpose8(x);
            for (k = 0; k < 8; k++) {
                pixel = 8 * group + k;
                if (pixel < reader->base.width)
                    rgb[3 * pixel + channel] = (unsigned char)(x >> (56 - 8 * k) & 0xff);
            }
        }
    }
}

static int iff_mapped_pixels(const iff_reader *reader, unsigned char *rgb, rl_error *err)
{
    int x, plane, width = reader->base.width, planes = (int)reader->bmhd.planes;
    for (x = 0; x < width; x++) {
        unsigned index = 0;
        for (plane = 0; plane < planes; plane++)
            index |= iff_plane_bit(reader->planes + (size_t)plane * reader->plane_row_bytes, x) << plane;
        /* Decision (docs/images.md): a colour the CMAP lacks is an error,
         * not black, so a damaged file is noticed. */
        if ((int)index >= reader->colormap_size) {
            rl_error_set(err, srcloc_file(reader->base.source.name),
                         "pixel (%d, %d) uses colour %u, but the CMAP chunk holds only %d colours", x,
                         reader->base.rows_read, index, reader->colormap_size);
            return -1;
        }
        memcpy(rgb + 3 * x, reader->colormap[index], 3);
    }
    return 0;
}

static int iff_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    iff_reader *reader = (iff_reader *)base;
    if (iff_read_planes(reader, err) != 0)
        return -1;
    if (reader->bmhd.planes == IFF_DEEP_PLANES) {
        iff_deep_pixels(reader, rgb);
        return 0;
    }
    return iff_mapped_pixels(reader, rgb, err);
}

static void iff_reader_release(image_reader *base)
{
    iff_reader *reader = (iff_reader *)base;
    free(reader->planes);
}

const image_codec iff_codec = {
    IMAGE_FORMAT_IFF,
    "iff",
    "IFF ILBM",
    {"iff", "ilbm", "lbm", NULL},
    65535, /* BMHD's width and height are 16-bit */
    NULL,
    sizeof(iff_writer),
    iff_writer_begin,
    iff_writer_write_row,
    iff_writer_end,
    iff_writer_release,
    sizeof(iff_reader),
    iff_reader_open,
    iff_reader_read_row,
    iff_reader_release,
};

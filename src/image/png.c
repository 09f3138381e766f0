/* PNG through libpng, when the build found it (RAYLAB_HAVE_PNG). 8-bit RGB,
 * not interlaced, no gamma chunk, or an sRGB chunk (with gAMA and cHRM)
 * when the writer is told the rows are sRGB-encoded (--gamma=srgb).
 *
 * libpng writes the height in IHDR before any pixel and cannot patch it, so
 * the writer spools the raw rows to tmpfile() and encodes them at end(),
 * when the final height (3.2: the rows done before ctrl-c) is known.
 *
 * The reader takes any PNG (palette, grey, 16-bit, alpha, interlaced) and
 * returns 8-bit RGB: alpha is dropped, 16-bit samples are scaled with
 * rounding, gamma is ignored (the stored values are used as they are).
 *
 * libpng reports errors by longjmp to a setjmp in the function that called
 * it; everything that must survive the jump lives in the heap struct. */
#include "image/image_private.h"

#include <stdlib.h>
#include <string.h>

#define PNG_MISSING_REASON "libpng was not found when RayLab was built (on Debian: apt-get install libpng-dev, then rebuild)"

#ifdef RAYLAB_HAVE_PNG

#include <errno.h>
#include <png.h>
#include <setjmp.h>

/* deflate cannot expand data by more than about 1032:1 (zlib's technical
 * notes), so a file holding fewer bytes than rows / 1032 cannot be real. */
#define PNG_MAX_DEFLATE_RATIO 1032ULL
/* No chunk RayLab cares about (only IHDR, PLTE, tRNS, IDAT) is bigger. */
#define PNG_MAX_CHUNK_BYTES 8000000

typedef struct png_problem {
    char message[200];
    int reported; /* err is already filled (a sink failure, a size check) */
} png_problem;

static void png_on_error(png_structp png, png_const_charp message)
{
    png_problem *problem = png_get_error_ptr(png);
    snprintf(problem->message, sizeof problem->message, "%s", message);
    png_longjmp(png, 1);
}

static void png_on_warning(png_structp png, png_const_charp message)
{
    (void)png;
    (void)message; /* warnings are about harmless oddities: ignored */
}

/* ---- writer ---- */

typedef struct png_writer {
    image_writer base;
    FILE *spool;
    unsigned char *row;
    png_structp png;
    png_infop info;
    png_problem problem;
    rl_error *err;
} png_writer;

static int png_writer_begin(image_writer *base, rl_error *err)
{
    png_writer *writer = (png_writer *)base;
    writer->row = image_malloc_row(base->width, 3);
    if (!writer->row) {
        image_error_out_of_memory(err, base->name, "a PNG row");
        return -1;
    }
    writer->spool = tmpfile();
    if (!writer->spool) {
        rl_error_set(err, srcloc_file(base->name), "cannot create the temporary file that holds the PNG rows: %s",
                     strerror(errno));
        return -1;
    }
    return 0;
}

static int png_writer_write_row(image_writer *base, const unsigned char *rgb, rl_error *err)
{
    png_writer *writer = (png_writer *)base;
    size_t size = (size_t)base->width * 3;
    if (fwrite(rgb, 1, size, writer->spool) != size) {
        rl_error_set(err, srcloc_file(base->name), "cannot write the PNG rows to a temporary file: %s",
                     strerror(errno));
        return -1;
    }
    return 0;
}

static void png_write_to_sink(png_structp png, png_bytep data, png_size_t size)
{
    png_writer *writer = png_get_io_ptr(png);
    if (image_writer_put(&writer->base, data, size, writer->err) != 0) {
        writer->problem.reported = 1;
        png_error(png, "write failed");
    }
}

static void png_flush_sink(png_structp png) { (void)png; }

static void png_encode_rows(png_writer *writer, int rows)
{
    size_t size = (size_t)writer->base.width * 3;
    int y;
    png_set_write_fn(writer->png, writer, png_write_to_sink, png_flush_sink);
    /* libpng's default limit of a million pixels each way is for readers. */
    png_set_user_limits(writer->png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    png_set_IHDR(writer->png, writer->info, (png_uint_32)writer->base.width, (png_uint_32)rows, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    /* PNG 1.2 section 4.2.2.5: an sRGB chunk, with the gAMA and cHRM a
     * reader without sRGB support should use instead. */
    if (writer->base.srgb)
        png_set_sRGB_gAMA_and_cHRM(writer->png, writer->info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(writer->png, writer->info);
    for (y = 0; y < rows; y++) {
        if (fread(writer->row, 1, size, writer->spool) != size)
            png_error(writer->png, "cannot read back the rows from the temporary file");
        png_write_row(writer->png, writer->row);
    }
    png_write_end(writer->png, NULL);
}

static int png_writer_end(image_writer *base, int rows_written, rl_error *err)
{
    png_writer *writer = (png_writer *)base;
    writer->err = err;
    if (fflush(writer->spool) != 0 || fseek(writer->spool, 0, SEEK_SET) != 0) {
        rl_error_set(err, srcloc_file(base->name), "cannot read back the PNG rows: %s", strerror(errno));
        return -1;
    }
    writer->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &writer->problem, png_on_error, png_on_warning);
    writer->info = writer->png ? png_create_info_struct(writer->png) : NULL;
    if (!writer->info) {
        image_error_out_of_memory(err, base->name, "the PNG encoder");
        return -1;
    }
    if (setjmp(png_jmpbuf(writer->png))) {
        if (!writer->problem.reported)
            rl_error_set(err, srcloc_file(base->name), "cannot write the PNG image: %s", writer->problem.message);
        return -1;
    }
    png_encode_rows(writer, rows_written);
    return 0;
}

static void png_writer_release(image_writer *base)
{
    png_writer *writer = (png_writer *)base;
    if (writer->png)
        png_destroy_write_struct(&writer->png, writer->info ? &writer->info : NULL);
    if (writer->spool)
        fclose(writer->spool);
    free(writer->row);
}

/* ---- reader ---- */

typedef struct png_reader {
    image_reader base;
    png_structp png;
    png_infop info;
    png_problem problem;
    unsigned char *image;    /* interlaced files: all rows, decoded at open */
    unsigned char **rows;    /* row pointers into image */
} png_reader;

static void png_read_from_source(png_structp png, png_bytep data, png_size_t size)
{
    png_reader *reader = png_get_io_ptr(png);
    if (image_source_read(&reader->base.source, data, size) != 0)
        png_error(png, "the file is truncated");
}

static void png_fail(png_reader *reader, const char *what)
{
    snprintf(reader->problem.message, sizeof reader->problem.message, "%s", what);
    png_longjmp(reader->png, 1);
}

/* Samples per pixel of each PNG colour type (0 for an unknown type). */
static unsigned png_channels_of_type(unsigned color_type)
{
    switch (color_type) {
    case 0: return 1; /* grey */
    case 2: return 3; /* RGB */
    case 3: return 1; /* palette index */
    case 4: return 2; /* grey, alpha */
    case 6: return 4; /* RGBA */
    default: return 0;
    }
}

/* Walks the chunk headers from the first chunk to IEND: each chunk's data
 * must be in the file (libpng would allocate a chunk's size before finding
 * its data missing). Returns the IDAT bytes, or -1 with err filled. */
static long long png_walk_chunks(png_reader *reader, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned char header[8];
    unsigned long long idat = 0, length;
    char id[5];
    while (image_source_read(source, header, 8) == 0) {
        length = image_get_u32_be(header);
        image_printable_id(header + 4, id);
        if (length + 4 > image_source_remaining(source)) {
            rl_error_set(err, srcloc_file(source->name),
                         "cannot read the PNG image: the file is truncated: the %s chunk claims %llu bytes "
                         "(and a CRC), but only %llu are left",
                         id, length, image_source_remaining(source));
            return -1;
        }
        if (memcmp(header + 4, "IEND", 4) == 0)
            return (long long)idat;
        if (memcmp(header + 4, "IDAT", 4) == 0)
            idat += length;
        if (image_source_seek(source, source->position + length + 4) != 0)
            break;
    }
    rl_error_set(err, srcloc_file(source->name), "cannot read the PNG image: the file is truncated (no IEND chunk)");
    return -1;
}

/* Before libpng sees the file: the size in IHDR (the first chunk) must be
 * one RayLab reads, every chunk must be complete, and the rows must fit in
 * the IDAT chunks even at deflate's best ratio, so a lying header is
 * refused before any buffer is sized by it. A file that does not start
 * with a signature and IHDR is left to libpng to describe. */
static int png_check_header(png_reader *reader, rl_error *err)
{
    image_source *source = &reader->base.source;
    unsigned char start[33];
    unsigned long long bits, raw;
    long long idat;
    if (image_source_read(source, start, sizeof start) != 0 || memcmp(start + 12, "IHDR", 4) != 0)
        return image_source_seek(source, 0);
    if (image_reader_set_size(&reader->base, image_get_u32_be(start + 16), image_get_u32_be(start + 20), err) != 0)
        return -1;
    if (image_source_seek(source, 8) != 0 || (idat = png_walk_chunks(reader, err)) < 0)
        return -1;
    bits = (unsigned long long)reader->base.width * png_channels_of_type(start[25]) * start[24];
    raw = ((bits + 7) / 8 + 1) * (unsigned long long)reader->base.height; /* a filter byte per row */
    if (raw > (unsigned long long)idat * PNG_MAX_DEFLATE_RATIO + 1024) {
        rl_error_set(err, srcloc_file(source->name),
                     "cannot read the PNG image: a %dx%d picture cannot fit in %lld bytes of IDAT data",
                     reader->base.width, reader->base.height, idat);
        return -1;
    }
    return image_source_seek(source, 0);
}

/* Any kind of PNG becomes 8-bit RGB. */
static void png_request_rgb8(png_reader *reader)
{
    png_structp png = reader->png;
    int color_type = png_get_color_type(png, reader->info);
    int bit_depth = png_get_bit_depth(png, reader->info);
    if (color_type == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    /* Expanding a palette also turns a tRNS chunk into alpha. */
    if ((color_type & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, reader->info, PNG_INFO_tRNS))
        png_set_strip_alpha(png);
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (bit_depth == 16) {
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
        png_set_scale_16(png);
#else
        png_set_strip_16(png);
#endif
    }
}

static void png_read_interlaced(png_reader *reader)
{
    size_t row_bytes = (size_t)reader->base.width * 3;
    int y;
    if ((long long)reader->base.width * reader->base.height > IMAGE_MAX_PIXELS)
        png_fail(reader, "the image is interlaced and too large to be decoded whole");
    reader->image = malloc(row_bytes * (size_t)reader->base.height);
    reader->rows = malloc(sizeof *reader->rows * (size_t)reader->base.height);
    if (!reader->image || !reader->rows)
        png_fail(reader, "out of memory for the interlaced image");
    for (y = 0; y < reader->base.height; y++)
        reader->rows[y] = reader->image + (size_t)y * row_bytes;
    png_read_image(reader->png, reader->rows);
    png_read_end(reader->png, NULL);
}

static void png_open_rows(png_reader *reader, rl_error *err)
{
    png_uint_32 width, height;
    int passes;
    png_set_read_fn(reader->png, reader, png_read_from_source);
    /* An ancillary chunk claiming hundreds of megabytes would otherwise be
     * allocated before its (missing) data is read. */
    png_set_chunk_malloc_max(reader->png, PNG_MAX_CHUNK_BYTES);
    png_read_info(reader->png, reader->info);
    width = png_get_image_width(reader->png, reader->info);
    height = png_get_image_height(reader->png, reader->info);
    if (image_reader_set_size(&reader->base, width, height, err) != 0) {
        reader->problem.reported = 1;
        png_longjmp(reader->png, 1);
    }
    reader->base.srgb = png_get_valid(reader->png, reader->info, PNG_INFO_sRGB) != 0;
    png_request_rgb8(reader);
    passes = png_set_interlace_handling(reader->png);
    png_read_update_info(reader->png, reader->info);
    if (png_get_rowbytes(reader->png, reader->info) != (size_t)width * 3)
        png_fail(reader, "libpng could not convert the image to 8-bit RGB");
    if (passes > 1)
        png_read_interlaced(reader);
}

static int png_reader_open(image_reader *base, rl_error *err)
{
    png_reader *reader = (png_reader *)base;
    if (png_check_header(reader, err) != 0)
        return -1;
    reader->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader->problem, png_on_error, png_on_warning);
    reader->info = reader->png ? png_create_info_struct(reader->png) : NULL;
    if (!reader->info) {
        image_error_out_of_memory(err, base->source.name, "the PNG decoder");
        return -1;
    }
    if (setjmp(png_jmpbuf(reader->png))) {
        if (!reader->problem.reported)
            rl_error_set(err, srcloc_file(base->source.name), "cannot read the PNG image: %s",
                         reader->problem.message);
        return -1;
    }
    png_open_rows(reader, err);
    return 0;
}

static int png_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    png_reader *reader = (png_reader *)base;
    if (reader->image) {
        memcpy(rgb, reader->rows[base->rows_read], (size_t)base->width * 3);
        return 0;
    }
    if (setjmp(png_jmpbuf(reader->png))) {
        rl_error_set(err, srcloc_file(base->source.name), "cannot read row %d of the PNG image: %s",
                     base->rows_read + 1, reader->problem.message);
        return -1;
    }
    png_read_row(reader->png, rgb, NULL);
    /* The last row: the rest of the file (IDAT's checksums, IEND) must be
     * there too, or a truncated file would pass. */
    if (base->rows_read + 1 == base->height)
        png_read_end(reader->png, NULL);
    return 0;
}

static void png_reader_release(image_reader *base)
{
    png_reader *reader = (png_reader *)base;
    if (reader->png)
        png_destroy_read_struct(&reader->png, reader->info ? &reader->info : NULL, NULL);
    free(reader->image);
    free(reader->rows);
}

#define PNG_UNAVAILABLE NULL

#else /* no libpng: the registry says why, these are never called */

typedef struct png_writer {
    image_writer base;
} png_writer;

typedef struct png_reader {
    image_reader base;
} png_reader;

static int png_writer_begin(image_writer *base, rl_error *err)
{
    rl_error_set(err, srcloc_file(base->name), "cannot write PNG images: %s", PNG_MISSING_REASON);
    return -1;
}

static int png_writer_write_row(image_writer *base, const unsigned char *rgb, rl_error *err)
{
    (void)rgb;
    return png_writer_begin(base, err);
}

static int png_writer_end(image_writer *base, int rows_written, rl_error *err)
{
    (void)rows_written;
    return png_writer_begin(base, err);
}

static void png_writer_release(image_writer *base) { (void)base; }

static int png_reader_open(image_reader *base, rl_error *err)
{
    rl_error_set(err, srcloc_file(base->source.name), "cannot read PNG images: %s", PNG_MISSING_REASON);
    return -1;
}

static int png_reader_read_row(image_reader *base, unsigned char *rgb, rl_error *err)
{
    (void)rgb;
    return png_reader_open(base, err);
}

static void png_reader_release(image_reader *base) { (void)base; }

#define PNG_UNAVAILABLE PNG_MISSING_REASON

#endif

const image_codec png_codec = {
    IMAGE_FORMAT_PNG,
    "png",
    "PNG",
    {"png", NULL, NULL, NULL},
    2147483647L, /* PNG allows 2^31 - 1 */
    PNG_UNAVAILABLE,
    sizeof(png_writer),
    png_writer_begin,
    png_writer_write_row,
    png_writer_end,
    png_writer_release,
    sizeof(png_reader),
    png_reader_open,
    png_reader_read_row,
    png_reader_release,
};

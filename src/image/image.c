/* The format registry and the checks every format shares: names and
 * extensions, detection by magic bytes, dispatch through each format's const
 * table (image_private.h), row counting, and the whole-raster helpers. */
#include "image/image_private.h"

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Indexed by image_format. */
static const image_codec *const image_codecs[] = {&iff_codec, &tga_codec, &ppm_codec, &png_codec};

#define IMAGE_CODEC_COUNT ((int)(sizeof image_codecs / sizeof image_codecs[0]))

static const image_codec *codec_for(image_format format)
{
    if ((int)format < 0 || (int)format >= IMAGE_CODEC_COUNT)
        return NULL;
    return image_codecs[format];
}

const char *image_format_name(image_format format)
{
    const image_codec *codec = codec_for(format);
    if (codec)
        return codec->name;
    return format == IMAGE_FORMAT_AUTO ? "auto" : "none";
}

/* ASCII only: file names and format names must not depend on the locale. */
static int ascii_lower(int c) { return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c; }

static int ascii_equal_ignoring_case(const char *a, const char *b)
{
    while (*a && ascii_lower((unsigned char)*a) == ascii_lower((unsigned char)*b)) {
        a++;
        b++;
    }
    return *a == '\0' && *b == '\0';
}

int image_format_from_name(const char *name, image_format *format)
{
    int i;
    for (i = 0; i < IMAGE_CODEC_COUNT; i++) {
        if (ascii_equal_ignoring_case(name, image_codecs[i]->name)) {
            *format = image_codecs[i]->format;
            return 0;
        }
    }
    /* 3.2: -fnone renders without an output file. */
    if (ascii_equal_ignoring_case(name, "none")) {
        *format = IMAGE_FORMAT_NONE;
        return 0;
    }
    return -1;
}

int image_format_from_extension(const char *path, image_format *format)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    int i, j;
    if (!dot || (slash && slash > dot))
        return -1;
    for (i = 0; i < IMAGE_CODEC_COUNT; i++) {
        for (j = 0; j < 4 && image_codecs[i]->extensions[j]; j++) {
            if (ascii_equal_ignoring_case(dot + 1, image_codecs[i]->extensions[j])) {
                *format = image_codecs[i]->format;
                return 0;
            }
        }
    }
    return -1;
}

int image_format_available(image_format format)
{
    const image_codec *codec = codec_for(format);
    return codec && codec->unavailable_reason == NULL;
}

long image_format_max_dimension(image_format format)
{
    const image_codec *codec = codec_for(format);
    return codec ? codec->max_dimension : 0;
}

void raster_free(raster *r)
{
    free(r->pixels);
    r->pixels = NULL;
    r->width = r->height = 0;
}

size_t image_row_bytes(int width, size_t per_pixel)
{
    if (width <= 0 || per_pixel == 0 || (size_t)width > SIZE_MAX / per_pixel)
        return 0;
    return (size_t)width * per_pixel;
}

void *image_malloc_row(int width, size_t per_pixel)
{
    size_t size = image_row_bytes(width, per_pixel);
    return size ? malloc(size) : NULL;
}

void image_error_out_of_memory(rl_error *err, const char *name, const char *what)
{
    rl_error_set(err, srcloc_file(name), "out of memory for %s", what);
}

/* ---- detection ---- */

static int looks_like_tga(const unsigned char *data, size_t size)
{
    unsigned color_map_type, image_type, depth;
    if (size < 18)
        return 0;
    color_map_type = data[1];
    image_type = data[2];
    depth = data[16];
    if (color_map_type > 1)
        return 0;
    if (!(image_type == 1 || image_type == 2 || image_type == 3 || image_type == 9 || image_type == 10 ||
          image_type == 11))
        return 0;
    if (!(depth == 8 || depth == 15 || depth == 16 || depth == 24 || depth == 32))
        return 0;
    return image_get_u16_le(data + 12) > 0 && image_get_u16_le(data + 14) > 0;
}

/* Detection by magic bytes; TGA has none, so its test is only plausible. */
static int detect_by_magic(const unsigned char *data, size_t size, image_format *format)
{
    static const unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size >= 4 && memcmp(data, "FORM", 4) == 0) {
        *format = IMAGE_FORMAT_IFF;
        return 0;
    }
    /* Every netpbm kind (P1..P7), so the PPM reader can say which it is. */
    if (size >= 2 && data[0] == 'P' && data[1] >= '1' && data[1] <= '7') {
        *format = IMAGE_FORMAT_PPM;
        return 0;
    }
    if (size >= 8 && memcmp(data, png_signature, 8) == 0) {
        *format = IMAGE_FORMAT_PNG;
        return 0;
    }
    return -1;
}

int image_detect_format(const unsigned char *data, size_t size, image_format *format)
{
    if (detect_by_magic(data, size, format) == 0)
        return 0;
    if (looks_like_tga(data, size)) {
        *format = IMAGE_FORMAT_TGA;
        return 0;
    }
    return -1;
}

/* ---- writers ---- */

int image_writer_put(image_writer *writer, const void *data, size_t size, rl_error *err)
{
    errno = 0;
    if (writer->sink.write(writer->sink.user, data, size) == 0)
        return 0;
    rl_error_set(err, srcloc_file(writer->name), "cannot write the %s image: %s", writer->codec->description,
                 errno ? strerror(errno) : "the output refused the data");
    return -1;
}

int image_writer_seek(image_writer *writer, long offset, rl_error *err)
{
    errno = ESPIPE; /* what a sink without seek amounts to */
    if (writer->sink.seek && (errno = 0, writer->sink.seek(writer->sink.user, offset) == 0))
        return 0;
    rl_error_set(err, srcloc_file(writer->name), "cannot complete the %s header: the output cannot seek back (%s)",
                 writer->codec->description, errno ? strerror(errno) : "seek failed");
    return -1;
}

static int writable_format(image_format format, const char *name, rl_error *err)
{
    const image_codec *codec = codec_for(format);
    if (!codec) {
        rl_error_set(err, srcloc_file(name), "no image format to write ('%s' is not a file format)",
                     image_format_name(format));
        return -1;
    }
    if (codec->unavailable_reason) {
        rl_error_set(err, srcloc_file(name), "cannot write %s images: %s", codec->description,
                     codec->unavailable_reason);
        return -1;
    }
    return 0;
}

static int writable_size(const image_codec *codec, int width, int height, const char *name, rl_error *err)
{
    if (width < 1 || height < 1) {
        rl_error_set(err, srcloc_file(name), "cannot write a %dx%d image: width and height must be at least 1",
                     width, height);
        return -1;
    }
    if (width > codec->max_dimension || height > codec->max_dimension) {
        rl_error_set(err, srcloc_file(name),
                     "%s files cannot store a %dx%d image: width and height are limited to %ld", codec->description,
                     width, height, codec->max_dimension);
        return -1;
    }
    return 0;
}

image_writer *image_writer_begin_named(image_format format, image_sink sink, int width, int height, const char *name,
                                       rl_error *err)
{
    const image_codec *codec;
    image_writer *writer;
    if (writable_format(format, name, err) != 0)
        return NULL;
    codec = codec_for(format);
    if (writable_size(codec, width, height, name, err) != 0)
        return NULL;
    writer = calloc(1, codec->writer_size);
    if (!writer) {
        image_error_out_of_memory(err, name, "the image writer");
        return NULL;
    }
    writer->codec = codec;
    writer->sink = sink;
    writer->name = name;
    writer->width = width;
    writer->height = height;
    if (codec->writer_begin(writer, err) != 0) {
        image_writer_abort(writer);
        return NULL;
    }
    return writer;
}

image_writer *image_writer_begin(image_format format, image_sink sink, int width, int height, rl_error *err)
{
    return image_writer_begin_named(format, sink, width, height, NULL, err);
}

void image_writer_set_srgb(image_writer *writer, int srgb) { writer->srgb = srgb; }

int image_writer_write_row(image_writer *writer, const unsigned char *rgb, rl_error *err)
{
    if (writer->rows_received >= writer->height) {
        rl_error_set(err, srcloc_file(writer->name), "more rows than the %d the image was begun with",
                     writer->height);
        return -1;
    }
    if (writer->codec->writer_write_row(writer, rgb, err) != 0)
        return -1;
    writer->rows_received++;
    return 0;
}

static int check_rows_written(const image_writer *writer, int rows_written, rl_error *err)
{
    /* 3.2: an interrupted render keeps the rows done so far; with none the
     * application decides what to do (the formats cannot hold 0 rows). */
    if (rows_written <= 0) {
        rl_error_set(err, srcloc_file(writer->name), "no rows were written");
        return -1;
    }
    if (rows_written != writer->rows_received) {
        rl_error_set(err, srcloc_file(writer->name),
                     "the image was ended at %d rows but was given %d", rows_written, writer->rows_received);
        return -1;
    }
    return 0;
}

int image_writer_end(image_writer *writer, int rows_written, rl_error *err)
{
    int status = check_rows_written(writer, rows_written, err);
    if (status == 0)
        status = writer->codec->writer_end(writer, rows_written, err);
    image_writer_abort(writer);
    return status;
}

void image_writer_abort(image_writer *writer)
{
    if (!writer)
        return;
    writer->codec->writer_release(writer);
    free(writer);
}

static int write_raster(image_writer *writer, const raster *r, rl_error *err)
{
    size_t row_bytes = image_row_bytes(r->width, 3);
    int y;
    for (y = 0; y < r->height; y++) {
        if (image_writer_write_row(writer, r->pixels + (size_t)y * row_bytes, err) != 0) {
            image_writer_abort(writer);
            return -1;
        }
    }
    return image_writer_end(writer, r->height, err);
}

int image_write_file(const char *path, image_format format, const raster *r, rl_error *err)
{
    image_writer *writer;
    FILE *file;
    int status;
    if (writable_format(format, path, err) != 0)
        return -1;
    file = fopen(path, "wb");
    if (!file) {
        rl_error_set(err, srcloc_file(path), "cannot create the image: %s", strerror(errno));
        return -1;
    }
    writer = image_writer_begin_named(format, image_sink_file(file), r->width, r->height, path, err);
    status = writer ? write_raster(writer, r, err) : -1;
    if (fclose(file) != 0 && status == 0) {
        rl_error_set(err, srcloc_file(path), "cannot write the image: %s", strerror(errno));
        status = -1;
    }
    /* A half-written file would only mislead. */
    if (status != 0)
        remove(path);
    return status;
}

/* ---- readers ---- */

int image_reader_set_size(image_reader *reader, unsigned long width, unsigned long height, rl_error *err)
{
    if (width < 1 || height < 1) {
        rl_error_set(err, srcloc_file(reader->source.name),
                     "the %s header says the image is %lux%lu pixels, which is empty", reader->codec->description,
                     width, height);
        return -1;
    }
    if (width > IMAGE_MAX_DIMENSION || height > IMAGE_MAX_DIMENSION) {
        rl_error_set(err, srcloc_file(reader->source.name),
                     "the image is %lux%lu pixels: RayLab reads images up to %d pixels wide and high", width,
                     height, IMAGE_MAX_DIMENSION);
        return -1;
    }
    reader->width = (int)width;
    reader->height = (int)height;
    return 0;
}

int image_reader_fail(const image_reader *reader, rl_error *err, const char *format, ...)
{
    va_list args;
    err->loc = srcloc_file(reader->source.name);
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
    return -1;
}

/* The first bytes, for detection; the source is left at the start. */
static int peek_format(image_source *source, image_format *format)
{
    unsigned char start[32];
    size_t size = source->size < sizeof start ? (size_t)source->size : sizeof start;
    int status = -1;
    if (image_source_read(source, start, size) == 0)
        status = image_detect_format(start, size, format);
    if (image_source_seek(source, 0) != 0)
        status = -1;
    return status;
}

static int choose_format(image_source *source, image_format *format, rl_error *err)
{
    image_format found;
    int detected = peek_format(source, &found) == 0;
    if (*format == IMAGE_FORMAT_AUTO) {
        if (detected) {
            *format = found;
            return 0;
        }
        rl_error_set(err, srcloc_file(source->name),
                     "not an image RayLab can read: the first bytes match none of IFF ILBM, TGA, PPM or PNG");
        return -1;
    }
    if (!codec_for(*format)) {
        rl_error_set(err, srcloc_file(source->name), "no image format to read ('%s')", image_format_name(*format));
        return -1;
    }
    /* A file named as one format but made as another (4.4.11: "tga
     * tex.ppm") deserves a message naming both. TGA has no magic bytes, so
     * it is never the "found" side. */
    if (detected && found != *format && found != IMAGE_FORMAT_TGA) {
        rl_error_set(err, srcloc_file(source->name), "the file is in %s format, not %s",
                     codec_for(found)->description, codec_for(*format)->description);
        return -1;
    }
    return 0;
}

static image_reader *open_reader(image_source *source, image_format format, int partial, rl_error *err)
{
    const image_codec *codec;
    image_reader *reader;
    if (choose_format(source, &format, err) != 0)
        return NULL;
    codec = codec_for(format);
    if (codec->unavailable_reason) {
        rl_error_set(err, srcloc_file(source->name), "cannot read %s images: %s", codec->description,
                     codec->unavailable_reason);
        return NULL;
    }
    reader = calloc(1, codec->reader_size);
    if (!reader) {
        image_error_out_of_memory(err, source->name, "the image reader");
        return NULL;
    }
    reader->codec = codec;
    reader->source = *source;
    reader->partial = partial;
    if (codec->reader_open(reader, err) != 0) {
        codec->reader_release(reader);
        free(reader);
        return NULL;
    }
    return reader;
}

static image_reader *open_file(const char *path, image_format format, int partial, rl_error *err)
{
    image_source source;
    image_reader *reader;
    if (image_source_open_file(&source, path, err) != 0)
        return NULL;
    reader = open_reader(&source, format, partial, err);
    if (!reader)
        image_source_close(&source);
    return reader;
}

image_reader *image_reader_open_file(const char *path, image_format format, rl_error *err)
{
    return open_file(path, format, 0, err);
}

image_reader *image_reader_open_partial(const char *path, image_format format, rl_error *err)
{
    return open_file(path, format, 1, err);
}

image_reader *image_reader_open_memory(const unsigned char *data, size_t size, image_format format,
                                       const char *name, rl_error *err)
{
    image_source source;
    image_source_memory(&source, data, size, name);
    return open_reader(&source, format, 0, err);
}

int image_reader_width(const image_reader *reader) { return reader->width; }

int image_reader_height(const image_reader *reader) { return reader->height; }

image_format image_reader_format(const image_reader *reader) { return reader->codec->format; }

int image_reader_srgb(const image_reader *reader) { return reader->srgb; }

int image_reader_read_row(image_reader *reader, unsigned char *rgb, rl_error *err)
{
    if (reader->rows_read >= reader->height) {
        rl_error_set(err, srcloc_file(reader->source.name), "all %d rows of the image have been read",
                     reader->height);
        return -1;
    }
    reader->truncated = 0;
    if (reader->codec->reader_read_row(reader, rgb, err) != 0)
        return -1;
    reader->rows_read++;
    return 0;
}

int image_reader_truncated(const image_reader *reader) { return reader->truncated; }

void image_reader_close(image_reader *reader)
{
    if (!reader)
        return;
    reader->codec->reader_release(reader);
    image_source_close(&reader->source);
    free(reader);
}

static int load_rows(image_reader *reader, raster *out, rl_error *err)
{
    long long pixels = (long long)reader->width * reader->height;
    size_t row_bytes = image_row_bytes(reader->width, 3);
    int y;
    /* Textures are loaded whole; the cap keeps a hostile header from
     * asking for gigabytes (the readers have already checked that the file
     * can hold that many pixels). */
    if (pixels > IMAGE_MAX_PIXELS) {
        rl_error_set(err, srcloc_file(reader->source.name),
                     "the image is %dx%d pixels, more than the %ld pixels RayLab loads as a whole", reader->width,
                     reader->height, (long)IMAGE_MAX_PIXELS);
        return -1;
    }
    out->pixels = malloc((size_t)pixels * 3);
    if (!out->pixels) {
        image_error_out_of_memory(err, reader->source.name, "the image");
        return -1;
    }
    out->width = reader->width;
    out->height = reader->height;
    for (y = 0; y < reader->height; y++) {
        if (image_reader_read_row(reader, out->pixels + (size_t)y * row_bytes, err) != 0) {
            raster_free(out);
            return -1;
        }
    }
    return 0;
}

static int load_whole(image_reader *reader, raster *out, rl_error *err)
{
    int status;
    if (!reader)
        return -1;
    status = load_rows(reader, out, err);
    image_reader_close(reader);
    return status;
}

int image_read_file(const char *path, image_format format, raster *out, rl_error *err)
{
    memset(out, 0, sizeof *out);
    return load_whole(image_reader_open_file(path, format, err), out, err);
}

int image_read_memory(const unsigned char *data, size_t size, image_format format, const char *name, raster *out,
                      rl_error *err)
{
    memset(out, 0, sizeof *out);
    return load_whole(image_reader_open_memory(data, size, format, name, err), out, err);
}

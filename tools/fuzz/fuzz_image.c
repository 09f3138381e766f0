/* libFuzzer harness for the image readers (built by tools/fuzz.cmake with
 * -DRAYLAB_FUZZ=ON and clang). Every input goes through image_read_memory
 * for each format and for AUTO; whatever decodes (when small) is written
 * back through every writer and read again, and must come back unchanged.
 *
 *   build-fuzz/tools/rl-fuzz-image -max_total_time=120 CORPUS_DIR
 *
 * A crash found here becomes a unit test in tests/image/. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "raylab/image.h"

static const image_format read_formats[] = {IMAGE_FORMAT_AUTO, IMAGE_FORMAT_IFF, IMAGE_FORMAT_TGA,
                                            IMAGE_FORMAT_PPM, IMAGE_FORMAT_PNG};
static const image_format write_formats[] = {IMAGE_FORMAT_IFF, IMAGE_FORMAT_TGA, IMAGE_FORMAT_PPM,
                                             IMAGE_FORMAT_PNG};

#define ROUND_TRIP_MAX_PIXELS 4096

static int encode(image_format format, const raster *r, memory_buffer *out)
{
    rl_error err;
    image_writer *writer;
    int y;
    memset(out, 0, sizeof *out);
    writer = image_writer_begin(format, image_sink_memory(out), r->width, r->height, &err);
    if (!writer)
        return -1;
    for (y = 0; y < r->height; y++) {
        if (image_writer_write_row(writer, r->pixels + (size_t)y * (size_t)r->width * 3, &err) != 0) {
            image_writer_abort(writer);
            return -1;
        }
    }
    return image_writer_end(writer, r->height, &err);
}

static void round_trip(const raster *r)
{
    size_t i;
    for (i = 0; i < sizeof write_formats / sizeof write_formats[0]; i++) {
        memory_buffer file;
        raster back;
        rl_error err;
        if (!image_format_available(write_formats[i]))
            continue;
        if (encode(write_formats[i], r, &file) != 0)
            abort(); /* any decoded picture of this size must be writable */
        if (image_read_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "again", &back, &err) != 0)
            abort();
        if (back.width != r->width || back.height != r->height ||
            memcmp(back.pixels, r->pixels, (size_t)r->width * (size_t)r->height * 3) != 0)
            abort();
        raster_free(&back);
        memory_buffer_free(&file);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t i;
    for (i = 0; i < sizeof read_formats / sizeof read_formats[0]; i++) {
        raster r;
        rl_error err;
        if (image_read_memory(data, size, read_formats[i], "fuzz", &r, &err) != 0) {
            if (r.pixels != NULL || err.message[0] == '\0')
                abort(); /* a failure must free everything and say why */
            continue;
        }
        if ((long)r.width * r.height <= ROUND_TRIP_MAX_PIXELS && i == 0)
            round_trip(&r);
        raster_free(&r);
    }
    return 0;
}

/* Helpers shared by the image suites: deterministic test pictures and
 * in-memory encode / decode through the public API. */
#ifndef RAYLAB_TESTS_IMAGE_TESTING_H
#define RAYLAB_TESTS_IMAGE_TESTING_H

#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "raylab/image.h"
#include "test_pattern.h"

static inline raster test_raster(int width, int height, unsigned seed)
{
    raster r;
    int x, y, c;
    r.width = width;
    r.height = height;
    r.pixels = malloc((size_t)width * (size_t)height * 3);
    ck_assert_ptr_nonnull(r.pixels);
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++)
            for (c = 0; c < 3; c++)
                r.pixels[((size_t)y * (size_t)width + (size_t)x) * 3 + (size_t)c] = test_pixel(x, y, c, seed);
    return r;
}

/* Encodes rows 0..rows-1 of r (rows <= r->height) with a writer begun at
 * r->height; returns the status of end() and leaves the bytes in out. */
static inline int test_encode(image_format format, const raster *r, int rows, memory_buffer *out, rl_error *err)
{
    image_writer *writer;
    int y;
    memset(out, 0, sizeof *out);
    writer = image_writer_begin(format, image_sink_memory(out), r->width, r->height, err);
    if (!writer)
        return -1;
    for (y = 0; y < rows; y++) {
        if (image_writer_write_row(writer, r->pixels + (size_t)y * (size_t)r->width * 3, err) != 0) {
            image_writer_abort(writer);
            return -1;
        }
    }
    return image_writer_end(writer, rows, err);
}

/* Asserts that decoded holds exactly the first `rows` rows of expected. */
static inline void test_assert_rows_equal(const raster *decoded, const raster *expected, int rows, const char *what)
{
    size_t i, n;
    ck_assert_msg(decoded->width == expected->width && decoded->height == rows,
                  "%s: decoded %dx%d, expected %dx%d", what, decoded->width, decoded->height, expected->width, rows);
    n = (size_t)expected->width * (size_t)rows * 3;
    for (i = 0; i < n; i++) {
        if (decoded->pixels[i] != expected->pixels[i])
            ck_abort_msg("%s: byte %zu (pixel %zu, %zu) is %u, expected %u", what, i,
                         i / 3 % (size_t)expected->width, i / 3 / (size_t)expected->width, decoded->pixels[i],
                         expected->pixels[i]);
    }
}

/* Every proper prefix of data must be refused (and, under ASan/valgrind,
 * neither crash nor leak); the error must name the file. */
static inline void test_assert_every_prefix_fails(const unsigned char *data, size_t size, image_format format,
                                                  const char *what)
{
    size_t cut;
    raster r;
    rl_error err;
    for (cut = 0; cut < size; cut++) {
        memset(&err, 0, sizeof err);
        ck_assert_msg(image_read_memory(data, cut, format, "cut.img", &r, &err) != 0,
                      "%s truncated to %zu of %zu bytes was accepted", what, cut, size);
        ck_assert_msg(r.pixels == NULL, "%s truncated to %zu bytes: pixels left allocated", what, cut);
        ck_assert_msg(err.loc.file && strcmp(err.loc.file, "cut.img") == 0 && err.message[0],
                      "%s truncated to %zu bytes: the error names no file ('%s')", what, cut, err.message);
    }
}

#endif

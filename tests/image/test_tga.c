/* TGA (src/image/tga.c): the writer's exact header and BGR order, round
 * trips, the height patch, files stored bottom first or right to left,
 * with an ID field, a colour map or alpha, and every refusal. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "image/image_private.h"
#include "image_testing.h"

static const int widths[] = {1, 2, 15, 16, 17, 127, 128, 129, 300};

START_TEST(test_round_trip)
{
    int width = widths[_i % 9], height = _i < 9 ? 1 : 6;
    raster r = test_raster(width, height, (unsigned)_i + 100), back;
    memory_buffer file;
    rl_error err;
    char what[64];
    snprintf(what, sizeof what, "TGA %dx%d", width, height);
    ck_assert_msg(test_encode(IMAGE_FORMAT_TGA, &r, height, &file, &err) == 0, "%s: %s", what, err.message);
    ck_assert_msg(file.size == 18 + (size_t)width * (size_t)height * 3, "%s: %zu bytes", what, file.size);
    ck_assert_msg(image_read_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "rt.tga", &back, &err) == 0, "%s: %s",
                  what, err.message);
    test_assert_rows_equal(&back, &r, height, what);
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_exact_bytes)
{
    static const unsigned char pixels[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    static const unsigned char expected[18 + 12] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, 0x20,
                                                    3, 2, 1, 6, 5, 4, 9, 8, 7, 12, 11, 10};
    raster r = {2, 2, NULL};
    memory_buffer file;
    rl_error err;
    r.pixels = (unsigned char *)pixels;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_TGA, &r, 2, &file, &err), 0);
    ck_assert_uint_eq(file.size, sizeof expected);
    ck_assert_mem_eq(file.data, expected, sizeof expected);
    memory_buffer_free(&file);
}
END_TEST

START_TEST(test_interrupted_height_is_patched)
{
    raster r = test_raster(300, 260, 7), back;
    memory_buffer file;
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_TGA, &r, 257, &file, &err), 0);
    ck_assert_uint_eq(image_get_u16_le(file.data + 14), 257);
    ck_assert_uint_eq(file.size, 18 + 300 * 257 * 3);
    ck_assert_int_eq(image_read_memory(file.data, file.size, IMAGE_FORMAT_TGA, "cut.tga", &back, &err), 0);
    test_assert_rows_equal(&back, &r, 257, "TGA 300x260 cut to 257 rows");
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_every_prefix_fails)
{
    raster r = test_raster(5, 4, 3);
    memory_buffer file;
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_TGA, &r, 4, &file, &err), 0);
    test_assert_every_prefix_fails(file.data, file.size, IMAGE_FORMAT_TGA, "TGA 5x4");
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_writer_refuses_sizes)
{
    memory_buffer file;
    rl_error err;
    memset(&file, 0, sizeof file);
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_TGA, image_sink_memory(&file), 10, 65536, &err));
    ck_assert_str_eq(err.message, "TGA files cannot store a 10x65536 image: width and height are limited to 65535");
}
END_TEST

/* ---- hand-made files ---- */

typedef struct tga_spec {
    unsigned id_length, map_type, type, map_entries, map_entry_bits, depth, descriptor;
    unsigned width, height;
} tga_spec;

/* Pixel (x, y) of the picture, y = 0 the top row. */
static void spec_pixel(int x, int y, unsigned char *rgb)
{
    rgb[0] = (unsigned char)(10 * x + y);
    rgb[1] = (unsigned char)(200 - x);
    rgb[2] = (unsigned char)(7 * y + 1);
}

/* A file for spec whose rows are stored as its descriptor says. */
static unsigned char *build_tga(const tga_spec *spec, size_t *size)
{
    size_t bpp = spec->depth / 8, map = spec->map_type ? spec->map_entries * ((spec->map_entry_bits + 7) / 8) : 0;
    size_t data = 18 + spec->id_length + map, x, y;
    unsigned char *file;
    *size = data + spec->width * spec->height * bpp;
    file = calloc(1, *size);
    ck_assert_ptr_nonnull(file);
    file[0] = (unsigned char)spec->id_length;
    file[1] = (unsigned char)spec->map_type;
    file[2] = (unsigned char)spec->type;
    image_put_u16_le(file + 5, spec->map_entries);
    file[7] = (unsigned char)spec->map_entry_bits;
    image_put_u16_le(file + 12, spec->width);
    image_put_u16_le(file + 14, spec->height);
    file[16] = (unsigned char)spec->depth;
    file[17] = (unsigned char)spec->descriptor;
    memset(file + 18, 'I', spec->id_length);
    memset(file + 18 + spec->id_length, 0xee, map);
    if (bpp < 3)
        return file; /* refused kinds: the pixels do not matter */
    for (y = 0; y < spec->height; y++)
        for (x = 0; x < spec->width; x++) {
            size_t sy = spec->descriptor & 0x20 ? y : spec->height - 1 - y;
            size_t sx = spec->descriptor & 0x10 ? spec->width - 1 - x : x;
            unsigned char rgb[3], *p = file + data + (sy * spec->width + sx) * bpp;
            spec_pixel((int)x, (int)y, rgb);
            p[0] = rgb[2];
            p[1] = rgb[1];
            p[2] = rgb[0];
            if (bpp == 4)
                p[3] = 0x42;
        }
    return file;
}

typedef struct layout_case {
    const char *name;
    tga_spec spec;
} layout_case;

static const layout_case layout_cases[] = {
    {"bottom-left origin", {0, 0, 2, 0, 0, 24, 0x00, 7, 5}},
    {"top-left origin", {0, 0, 2, 0, 0, 24, 0x20, 7, 5}},
    {"bottom-right origin", {0, 0, 2, 0, 0, 24, 0x10, 3, 4}},
    {"top-right origin", {0, 0, 2, 0, 0, 24, 0x30, 3, 4}},
    {"ID field of 9 bytes", {9, 0, 2, 0, 0, 24, 0x00, 4, 3}},
    {"ID field of 255 bytes", {255, 0, 2, 0, 0, 24, 0x20, 2, 2}},
    {"colour map in a true colour file", {3, 1, 2, 5, 24, 24, 0x00, 4, 2}},
    {"colour map of 15-bit entries", {0, 1, 2, 3, 15, 24, 0x20, 4, 2}},
    {"32-bit with alpha bits in descriptor", {0, 0, 2, 0, 0, 32, 0x08, 6, 3}},
    {"32-bit top-left", {0, 0, 2, 0, 0, 32, 0x28, 1, 1}},
};

START_TEST(test_layouts)
{
    const layout_case *c = &layout_cases[_i];
    size_t size;
    unsigned char *file = build_tga(&c->spec, &size), expected[3];
    raster r;
    rl_error err;
    int x, y;
    ck_assert_msg(image_read_memory(file, size, IMAGE_FORMAT_TGA, "layout.tga", &r, &err) == 0, "%s: %s", c->name,
                  err.message);
    ck_assert_msg(r.width == (int)c->spec.width && r.height == (int)c->spec.height, "%s: size", c->name);
    for (y = 0; y < r.height; y++)
        for (x = 0; x < r.width; x++) {
            spec_pixel(x, y, expected);
            ck_assert_msg(memcmp(r.pixels + ((size_t)y * (size_t)r.width + (size_t)x) * 3, expected, 3) == 0,
                          "%s: pixel (%d, %d) differs", c->name, x, y);
        }
    raster_free(&r);
    free(file);
}
END_TEST

typedef struct refusal_case {
    const char *name;
    tga_spec spec;
    const char *expected;
} refusal_case;

static const refusal_case refusal_cases[] = {
    {"RLE true colour", {0, 0, 10, 0, 0, 24, 0, 2, 2},
     "run-length compressed TGA files are not supported: save it uncompressed (24-bit)"},
    {"RLE colour-mapped", {0, 1, 9, 2, 24, 8, 0, 2, 2}, "run-length compressed TGA files are not supported"},
    {"RLE grey", {0, 0, 11, 0, 0, 8, 0, 2, 2}, "run-length compressed TGA files are not supported"},
    {"colour-mapped", {0, 1, 1, 2, 24, 8, 0, 2, 2},
     "colour-mapped TGA files are not supported: RayLab reads 24-bit true colour"},
    {"grey", {0, 0, 3, 0, 0, 8, 0, 2, 2}, "greyscale TGA files are not supported"},
    {"16-bit", {0, 0, 2, 0, 0, 16, 0, 2, 2},
     "16-bit TGA files are not supported: RayLab reads 24-bit (and 32-bit) true colour"},
    {"15-bit", {0, 0, 2, 0, 0, 15, 0, 2, 2}, "15-bit TGA files are not supported"},
    {"no image data", {0, 0, 0, 0, 0, 24, 0, 2, 2}, "not a TGA file RayLab knows (image type 0)"},
    {"colour map type 2", {0, 2, 2, 0, 0, 24, 0, 2, 2}, "not a TGA file (colour map type 2 is unknown)"},
    {"zero width", {0, 0, 2, 0, 0, 24, 0, 0, 2}, "the TGA header says the image is 0x2 pixels, which is empty"},
};

START_TEST(test_refusals)
{
    const refusal_case *c = &refusal_cases[_i];
    size_t size;
    unsigned char *file = build_tga(&c->spec, &size);
    raster r;
    rl_error err;
    ck_assert_msg(image_read_memory(file, size, IMAGE_FORMAT_TGA, "bad.tga", &r, &err) != 0, "%s: accepted",
                  c->name);
    ck_assert_msg(strcmp(err.loc.file, "bad.tga") == 0, "%s: no file name", c->name);
    ck_assert_msg(strstr(err.message, c->expected) != NULL, "%s: message '%s'", c->name, err.message);
    free(file);
}
END_TEST

/* Promised pixels beyond the end of the file: refused at open, with the
 * number of complete rows; a 65535x65535 header alone is refused at once. */
START_TEST(test_short_data)
{
    tga_spec spec = {4, 0, 2, 0, 0, 24, 0, 10, 8};
    size_t size;
    unsigned char *file = build_tga(&spec, &size);
    unsigned char header[18];
    rl_error err;
    ck_assert_ptr_null(image_reader_open_memory(file, size - 1, IMAGE_FORMAT_TGA, "short.tga", &err));
    ck_assert_str_eq(err.message, "the file is truncated: a 10x8 TGA image needs 240 bytes of pixels, the file "
                                  "holds 239 (enough for 7 of the 8 rows)");
    free(file);
    memset(header, 0, sizeof header);
    header[2] = 2;
    header[12] = header[13] = header[14] = header[15] = 0xff;
    header[16] = 24;
    ck_assert_ptr_null(image_reader_open_memory(header, sizeof header, IMAGE_FORMAT_TGA, "huge.tga", &err));
    ck_assert_str_eq(err.message, "the file is truncated: a 65535x65535 TGA image needs 12884508675 bytes of "
                                  "pixels, the file holds 0 (enough for 0 of the 65535 rows)");
}
END_TEST

/* Trailing bytes (a TGA 2.0 footer) are fine. */
START_TEST(test_trailing_footer)
{
    tga_spec spec = {0, 0, 2, 0, 0, 24, 0x20, 3, 2};
    size_t size;
    unsigned char *file = build_tga(&spec, &size), *longer = malloc(size + 26);
    raster r;
    rl_error err;
    ck_assert_ptr_nonnull(longer);
    memcpy(longer, file, size);
    memcpy(longer + size, "\0\0\0\0\0\0\0\0TRUEVISION-XFILE.", 26);
    ck_assert_int_eq(image_read_memory(longer, size + 26, IMAGE_FORMAT_AUTO, "footer.tga", &r, &err), 0);
    ck_assert_int_eq(r.width, 3);
    raster_free(&r);
    free(longer);
    free(file);
}
END_TEST

Suite *suite_tga(void)
{
    Suite *s = suite_create("tga");
    TCase *t = tcase_create("tga");
    tcase_add_loop_test(t, test_round_trip, 0, 18);
    tcase_add_test(t, test_exact_bytes);
    tcase_add_test(t, test_interrupted_height_is_patched);
    tcase_add_test(t, test_every_prefix_fails);
    tcase_add_test(t, test_writer_refuses_sizes);
    tcase_add_loop_test(t, test_layouts, 0, (int)(sizeof layout_cases / sizeof layout_cases[0]));
    tcase_add_loop_test(t, test_refusals, 0, (int)(sizeof refusal_cases / sizeof refusal_cases[0]));
    tcase_add_test(t, test_short_data);
    tcase_add_test(t, test_trailing_footer);
    suite_add_tcase(s, t);
    return s;
}

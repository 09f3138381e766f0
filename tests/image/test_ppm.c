/* Netpbm (src/image/ppm.c): the exact P6 header, the padded height after
 * an interrupted render, header syntax (comments, whitespace), maxval
 * scaling for 1- and 2-byte samples, PBM and PGM, plain and raw, and
 * every refusal. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "image_testing.h"

static const int widths[] = {1, 2, 15, 16, 17, 127, 128, 129, 300};

START_TEST(test_round_trip)
{
    int width = widths[_i % 9], height = _i < 9 ? 1 : 4;
    raster r = test_raster(width, height, (unsigned)_i + 200), back;
    memory_buffer file;
    rl_error err;
    char what[64];
    snprintf(what, sizeof what, "PPM %dx%d", width, height);
    ck_assert_msg(test_encode(IMAGE_FORMAT_PPM, &r, height, &file, &err) == 0, "%s: %s", what, err.message);
    ck_assert_msg(image_read_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "rt.ppm", &back, &err) == 0, "%s: %s",
                  what, err.message);
    test_assert_rows_equal(&back, &r, height, what);
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_exact_bytes)
{
    static const unsigned char pixels[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};
    raster r = {3, 2, NULL};
    memory_buffer file;
    rl_error err;
    r.pixels = (unsigned char *)pixels;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PPM, &r, 2, &file, &err), 0);
    ck_assert_uint_eq(file.size, 11 + 18);
    ck_assert_mem_eq(file.data, "P6\n3 2\n255\n", 11);
    ck_assert_mem_eq(file.data + 11, pixels, 18);
    memory_buffer_free(&file);
}
END_TEST

typedef struct patch_case {
    int width, height, rows;
    const char *header;
} patch_case;

/* 3.2's example (320x240 stopped at row 100: 99 rows) and the others: the
 * new height right-aligned in the old one's digits. */
static const patch_case patch_cases[] = {
    {320, 240, 99, "P6\n320  99\n255\n"}, {4, 240, 240, "P6\n4 240\n255\n"}, {4, 10, 9, "P6\n4  9\n255\n"},
    {4, 1000, 1, "P6\n4    1\n255\n"},   {4, 1000, 999, "P6\n4  999\n255\n"}, {1, 2, 1, "P6\n1 1\n255\n"},
};

START_TEST(test_interrupted_height_is_padded)
{
    const patch_case *c = &patch_cases[_i];
    raster r = test_raster(c->width, c->height, 11), back;
    memory_buffer file;
    rl_error err;
    size_t header = strlen(c->header);
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PPM, &r, c->rows, &file, &err), 0);
    ck_assert_msg(file.size == header + (size_t)c->width * (size_t)c->rows * 3, "%s: %zu bytes", c->header,
                  file.size);
    ck_assert_msg(memcmp(file.data, c->header, header) == 0, "header '%.*s', expected '%s'", (int)header,
                  (const char *)file.data, c->header);
    ck_assert_int_eq(image_read_memory(file.data, file.size, IMAGE_FORMAT_PPM, "cut.ppm", &back, &err), 0);
    test_assert_rows_equal(&back, &r, c->rows, c->header);
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_every_prefix_fails)
{
    raster r = test_raster(4, 3, 1);
    memory_buffer file;
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PPM, &r, 3, &file, &err), 0);
    test_assert_every_prefix_fails(file.data, file.size, IMAGE_FORMAT_PPM, "PPM 4x3");
    test_assert_every_prefix_fails(file.data, file.size, IMAGE_FORMAT_AUTO, "PPM 4x3 (auto)");
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

typedef struct header_case {
    const char *name;
    const char *header; /* followed by the samples below */
    unsigned char samples[12];
    size_t sample_bytes;
    unsigned char expected[6]; /* 2x1 pixels after scaling */
} header_case;

static const header_case header_cases[] = {
    {"plain", "P6 2 1 255\n", {1, 2, 3, 4, 5, 6}, 6, {1, 2, 3, 4, 5, 6}},
    {"comments everywhere", "P6#c1\n2#c2\n\t1 # c3 \r255\n", {1, 2, 3, 4, 5, 6}, 6, {1, 2, 3, 4, 5, 6}},
    {"comment ends the maxval", "P6\n2 1\n255#x\n", {9, 9, 9, 0, 0, 0}, 6, {9, 9, 9, 0, 0, 0}},
    {"CR LF and tabs", "P6\r\n2\t1\r\n255\r", {10, 0, 0, 0, 0, 10}, 6, {10, 0, 0, 0, 0, 10}},
    {"data starting with whitespace", "P6 2 1 255 ", {' ', '\n', 9, 13, 12, 11}, 6, {' ', '\n', 9, 13, 12, 11}},
    {"maxval 1", "P6 2 1 1\n", {0, 1, 0, 1, 1, 1}, 6, {0, 255, 0, 255, 255, 255}},
    /* 15: v * 255 / 15 = 17 v exactly. */
    {"maxval 15", "P6 2 1 15\n", {0, 1, 7, 8, 14, 15}, 6, {0, 17, 119, 136, 238, 255}},
    /* 100: 1 -> 2.55 -> 3; 50 -> 127.5 -> 128 (halves round up); 99 -> 252.45 -> 252. */
    {"maxval 100", "P6 2 1 100\n", {0, 1, 2, 50, 99, 100}, 6, {0, 3, 5, 128, 252, 255}},
    {"maxval 254", "P6 2 1 254\n", {0, 1, 127, 128, 253, 254}, 6, {0, 1, 128, 129, 254, 255}},
    /* samples above maxval count as maxval */
    {"sample above maxval", "P6 2 1 10\n", {11, 200, 10, 5, 0, 255}, 6, {255, 255, 255, 128, 0, 255}},
    /* 2-byte samples, big-endian. 65535: v * 255 / 65535 = v / 257. */
    {"maxval 65535",
     "P6 2 1 65535\n",
     {0, 0, 0x01, 0x01, 0x80, 0x80, 0x7f, 0xff, 0xff, 0xfe, 0xff, 0xff},
     12,
     {0, 1, 128, 127, 255, 255}},
    /* 256: 1 -> 0.996 -> 1; 128 -> 127.5 -> 128; 255 -> 254.0 */
    {"maxval 256", "P6 2 1 256\n", {0, 1, 0, 128, 0, 255, 1, 0, 0, 0, 0, 2}, 12, {1, 128, 254, 255, 0, 2}},
    {"maxval 1000", "P6 2 1 1000\n", {0, 2, 3, 0xe8, 1, 0xf4, 0, 0, 0, 1, 0x01, 0xf3}, 12, {1, 255, 128, 0, 0, 127}},
};

START_TEST(test_headers)
{
    const header_case *c = &header_cases[_i];
    size_t header = strlen(c->header);
    unsigned char file[64];
    raster r;
    rl_error err;
    memcpy(file, c->header, header);
    memcpy(file + header, c->samples, c->sample_bytes);
    ck_assert_msg(image_read_memory(file, header + c->sample_bytes, IMAGE_FORMAT_AUTO, "h.ppm", &r, &err) == 0,
                  "%s: %s", c->name, err.message);
    ck_assert_msg(r.width == 2 && r.height == 1, "%s: %dx%d", c->name, r.width, r.height);
    ck_assert_msg(memcmp(r.pixels, c->expected, 6) == 0, "%s: got %u %u %u %u %u %u", c->name, r.pixels[0],
                  r.pixels[1], r.pixels[2], r.pixels[3], r.pixels[4], r.pixels[5]);
    raster_free(&r);
}
END_TEST

typedef struct refusal_case {
    const char *name;
    const char *file;
    const char *expected;
} refusal_case;

static const refusal_case refusal_cases[] = {
    {"PAM", "P7\nWIDTH 1\n", "this is a netpbm PAM (P7) file; RayLab reads PBM, PGM and PPM (P1 to P6)"},
    {"plain PGM, a letter", "P2 2 1 255\n1 x", "the plain PGM data is damaged: row 1 holds 'x' where a number should be"},
    {"plain PPM, glued", "P3 1 1 255\n1 2 3x", "the plain PPM data is damaged: row 1 holds 'x' right after a number"},
    {"plain PBM, a 2", "P1 2 1 0 2", "the plain PBM data is damaged: row 1 holds '2' where 0 or 1 should be"},
    {"plain PGM, too little text", "P2 2 2 255\n1 2 3 ",
     "the file is truncated: a 2x2 plain PGM image needs at least 7 bytes of pixel text, the file holds 6"},
    {"plain PGM, a sample missing", "P2 2 2 255\n1 2 3       ",
     "the file is truncated: it ends in row 2 of the 2 of the plain PGM image"},
    {"plain PBM, huge", "P1 65535 65535\n0",
     "the file is truncated: a 65535x65535 plain PBM image needs at least 4294836225 bytes of pixel text, the file "
     "holds 1"},
    {"raw PBM, short", "P4 10 2\n\x01\x02\x03",
     "the file is truncated: a 10x2 PBM image needs 4 bytes of pixels, the file holds 3 (enough for 1 of the 2 rows)"},
    {"raw PGM, short 16-bit", "P5 2 1 300\n\x01\x02\x03",
     "the file is truncated: a 2x1 PGM image needs 4 bytes of pixels, the file holds 3"},
    {"PGM maxval 0", "P5 1 1 0\n\x01", "the PGM maxval is 0; it must be 1 to 65535"},
    {"PBM header", "P4 8", "the PBM header is damaged: no whitespace after the width"},
    {"not netpbm", "P9 1 1 255 abc", "not a netpbm file (it does not start with P1 to P6: PBM, PGM or PPM)"},
    {"empty", "", "not a netpbm file (it does not start with P1 to P6: PBM, PGM or PPM)"},
    {"header only", "P6", "the file ends inside the PPM header, before the width"},
    {"no height", "P6 3 ", "the file ends inside the PPM header, before the height"},
    {"letters", "P6 3 x 255\nabc", "the PPM header is damaged: the height is not a number"},
    {"glued", "P6 3x 2 255\nabc", "the PPM header is damaged: no whitespace after the width"},
    {"maxval glued", "P6 1 1 255abc", "the PPM header is damaged: no whitespace after the maxval"},
    {"maxval at the end", "P6 1 1 255", "the PPM header is damaged: no whitespace after the maxval"},
    {"maxval 0", "P6 1 1 0\nabc", "the PPM maxval is 0; it must be 1 to 65535"},
    {"maxval 65536", "P6 1 1 65536\nabcdef", "the PPM maxval is 65536; it must be 1 to 65535"},
    {"huge number", "P6 99999999999 1 255\n", "the PPM header gives an absurdly large width"},
    {"zero width", "P6 0 1 255\n", "the PPM header says the image is 0x1 pixels, which is empty"},
    {"too wide", "P6 65536 1 255\n", "the image is 65536x1 pixels: RayLab reads images up to 65535 pixels"},
    {"short data", "P6 2 2 255\n0123456789", "the file is truncated: a 2x2 PPM image needs 12 bytes of pixels, "
                                              "the file holds 10 (enough for 1 of the 2 rows)"},
    {"short 16-bit data", "P6 1 1 300\n12345", "needs 6 bytes of pixels, the file holds 5 (enough for 0 of the 1 rows)"},
    {"huge header", "P6 65535 65535 255\n", "the file is truncated: a 65535x65535 PPM image needs 12884508675"},
};

START_TEST(test_refusals)
{
    const refusal_case *c = &refusal_cases[_i];
    raster r;
    rl_error err;
    ck_assert_msg(image_read_memory((const unsigned char *)c->file, strlen(c->file), IMAGE_FORMAT_PPM, "bad.ppm",
                                    &r, &err) != 0,
                  "%s: accepted", c->name);
    ck_assert_msg(strcmp(err.loc.file, "bad.ppm") == 0, "%s: no file name", c->name);
    ck_assert_msg(strstr(err.message, c->expected) != NULL, "%s: message '%s'", c->name, err.message);
}
END_TEST

/* ---- the other kinds: PBM, PGM, plain and raw ---- */

typedef struct kind_case {
    const char *name;
    const char *file;
    size_t size; /* 0: strlen(file) */
    int width, height;
    unsigned char expected[18];
} kind_case;

static const kind_case kind_cases[] = {
    {"plain PBM", "P1\n3 2\n0 1 0\n1 1 0\n", 0, 3, 2,
     {255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255}},
    {"plain PBM without separators", "P1 3 2 010110", 0, 3, 2,
     {255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255}},
    {"plain PBM with comments", "P1 3 2\n01# one\n0 1#\n10", 0, 3, 2,
     {255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255}},
    {"plain PGM, maxval 15", "P2 3 1 15\n0 15 8\n", 0, 3, 1, {0, 0, 0, 255, 255, 255, 136, 136, 136}},
    {"plain PGM, maxval 65535, no final newline", "P2 2 1 65535 257 65535", 0, 2, 1, {1, 1, 1, 255, 255, 255}},
    {"plain PGM, above maxval", "P2 2 1 10 11 99999999999999", 0, 2, 1, {255, 255, 255, 255, 255, 255}},
    {"plain PPM", "P3 2 1 255\n1 2 3\t4 5 6\r\n", 0, 2, 1, {1, 2, 3, 4, 5, 6}},
    {"plain PPM, maxval 100, comment after a number", "P3 2 1 100\n1 2#x\n50 99 100 0", 0, 2, 1,
     {3, 5, 128, 252, 255, 0}},
    {"raw PGM", "P5 3 1 255\n\x00\x80\xff", 14, 3, 1, {0, 0, 0, 128, 128, 128, 255, 255, 255}},
    {"raw PGM, maxval 1000", "P5 2 1 1000\n\x01\xf4\x03\xe8", 16, 2, 1, {128, 128, 128, 255, 255, 255}},
    {"raw PGM, maxval 3", "P5 3 1 3\n\x01\x02\x03", 12, 3, 1, {85, 85, 85, 170, 170, 170, 255, 255, 255}},
};

START_TEST(test_kinds)
{
    const kind_case *c = &kind_cases[_i];
    size_t size = c->size ? c->size : strlen(c->file);
    size_t compared = (size_t)c->width * 3 * (size_t)c->height;
    raster r;
    rl_error err;
    ck_assert_msg(image_read_memory((const unsigned char *)c->file, size, IMAGE_FORMAT_AUTO, "kind.pnm", &r, &err) == 0,
                  "%s: %s", c->name, err.message);
    ck_assert_msg(r.width == c->width && r.height == c->height, "%s: %dx%d", c->name, r.width, r.height);
    ck_assert_msg(memcmp(r.pixels, c->expected, compared) == 0, "%s: pixels differ (first %u %u %u)", c->name,
                  r.pixels[0], r.pixels[1], r.pixels[2]);
    raster_free(&r);
}
END_TEST

/* PBM rows are padded to whole bytes: a 10x2 file, every pixel checked. */
START_TEST(test_raw_pbm_rows)
{
    static const unsigned char file[] = "P4 10 2\n\xa5\xff\x00\x40";
    static const int black[2][10] = {{1, 0, 1, 0, 0, 1, 0, 1, 1, 1}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 1}};
    raster r;
    rl_error err;
    int x, y;
    ck_assert_int_eq(image_read_memory(file, sizeof file - 1, IMAGE_FORMAT_PPM, "bits.pbm", &r, &err), 0);
    ck_assert_int_eq(r.width, 10);
    ck_assert_int_eq(r.height, 2);
    for (y = 0; y < 2; y++)
        for (x = 0; x < 10; x++) {
            const unsigned char *p = r.pixels + ((size_t)y * 10 + (size_t)x) * 3;
            unsigned want = black[y][x] ? 0 : 255;
            ck_assert_msg(p[0] == want && p[1] == want && p[2] == want, "pixel (%d, %d) is %u", x, y, p[0]);
        }
    raster_free(&r);
}
END_TEST

/* netpbm streams may hold several images: bytes after the first are left. */
START_TEST(test_trailing_data)
{
    static const char file[] = "P6 1 1 255\nabcP6 1 1 255\nxyz";
    raster r;
    rl_error err;
    ck_assert_int_eq(image_read_memory((const unsigned char *)file, sizeof file - 1, IMAGE_FORMAT_PPM, "two.ppm",
                                       &r, &err),
                     0);
    ck_assert_mem_eq(r.pixels, "abc", 3);
    raster_free(&r);
}
END_TEST

Suite *suite_ppm(void)
{
    Suite *s = suite_create("ppm");
    TCase *t = tcase_create("ppm");
    tcase_add_loop_test(t, test_round_trip, 0, 18);
    tcase_add_test(t, test_exact_bytes);
    tcase_add_loop_test(t, test_interrupted_height_is_padded, 0,
                        (int)(sizeof patch_cases / sizeof patch_cases[0]));
    tcase_add_test(t, test_every_prefix_fails);
    tcase_add_loop_test(t, test_headers, 0, (int)(sizeof header_cases / sizeof header_cases[0]));
    tcase_add_loop_test(t, test_refusals, 0, (int)(sizeof refusal_cases / sizeof refusal_cases[0]));
    tcase_add_loop_test(t, test_kinds, 0, (int)(sizeof kind_cases / sizeof kind_cases[0]));
    tcase_add_test(t, test_raw_pbm_rows);
    tcase_add_test(t, test_trailing_data);
    suite_add_tcase(s, t);
    return s;
}

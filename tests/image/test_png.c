/* PNG (src/image/png.c): with libpng, round trips, the spooled height
 * after an interrupted render, the chunks written (no gamma), truncation
 * and a lying IHDR; without it, the messages saying how to get it. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "image/image_private.h"
#include "image_testing.h"

/* CRC-32 of PNG chunks (ISO 3309), bit by bit: slow, obviously right. */
static unsigned long png_crc(const unsigned char *data, size_t size)
{
    unsigned long crc = 0xffffffffUL;
    size_t i;
    int bit;
    for (i = 0; i < size; i++) {
        crc ^= data[i];
        for (bit = 0; bit < 8; bit++)
            crc = crc & 1 ? (crc >> 1) ^ 0xedb88320UL : crc >> 1;
    }
    return crc ^ 0xffffffffUL;
}

START_TEST(test_unavailable_messages)
{
    memory_buffer file;
    rl_error err;
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (image_format_available(IMAGE_FORMAT_PNG))
        return;
    memset(&file, 0, sizeof file);
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_PNG, image_sink_memory(&file), 4, 4, &err));
    ck_assert_msg(strstr(err.message, "cannot write PNG images: libpng was not found when RayLab was built") &&
                      strstr(err.message, "libpng-dev"),
                  "message: %s", err.message);
    ck_assert_ptr_null(image_reader_open_memory(signature, 8, IMAGE_FORMAT_AUTO, "x.png", &err));
    ck_assert_msg(strstr(err.message, "cannot read PNG images: libpng") != NULL, "message: %s", err.message);
}
END_TEST

static const int widths[] = {1, 2, 15, 16, 17, 127, 128, 129, 300};

START_TEST(test_round_trip)
{
    int width = widths[_i % 9], height = _i < 9 ? 1 : 5;
    raster r, back;
    memory_buffer file;
    rl_error err;
    char what[64];
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    r = test_raster(width, height, (unsigned)_i + 300);
    snprintf(what, sizeof what, "PNG %dx%d", width, height);
    ck_assert_msg(test_encode(IMAGE_FORMAT_PNG, &r, height, &file, &err) == 0, "%s: %s", what, err.message);
    ck_assert_msg(image_read_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "rt.png", &back, &err) == 0, "%s: %s",
                  what, err.message);
    test_assert_rows_equal(&back, &r, height, what);
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

/* Signature, IHDR (8-bit RGB, not interlaced) with the rows actually
 * written, then only IDAT chunks and IEND: no gamma or other chunk. */
START_TEST(test_chunks_and_interrupted_height)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char ihdr[17] = {'I', 'H', 'D', 'R', 0, 0, 1, 44, 0, 0, 0, 3, 8, 2, 0, 0, 0};
    raster r, back;
    memory_buffer file;
    rl_error err;
    size_t at = 8;
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    r = test_raster(300, 10, 4);
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PNG, &r, 3, &file, &err), 0);
    ck_assert_mem_eq(file.data, signature, 8);
    ck_assert_uint_eq(image_get_u32_be(file.data + 8), 13);
    ck_assert_mem_eq(file.data + 12, ihdr, 17);
    ck_assert_uint_eq(image_get_u32_be(file.data + 29), png_crc(ihdr, 17));
    for (at = 33; at + 12 <= file.size && memcmp(file.data + at + 4, "IEND", 4) != 0;) {
        ck_assert_msg(memcmp(file.data + at + 4, "IDAT", 4) == 0, "unexpected chunk %.4s", file.data + at + 4);
        at += 12 + image_get_u32_be(file.data + at);
    }
    ck_assert_uint_eq(at + 12, file.size);
    ck_assert_int_eq(image_read_memory(file.data, file.size, IMAGE_FORMAT_PNG, "cut.png", &back, &err), 0);
    test_assert_rows_equal(&back, &r, 3, "PNG 300x10 cut to 3 rows");
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_every_prefix_fails)
{
    raster r;
    memory_buffer file;
    rl_error err;
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    r = test_raster(9, 4, 8);
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PNG, &r, 4, &file, &err), 0);
    test_assert_every_prefix_fails(file.data, file.size, IMAGE_FORMAT_PNG, "PNG 9x4");
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

static void put_chunk(unsigned char *at, const char *id, const unsigned char *data, unsigned long size)
{
    image_put_u32_be(at, size);
    memcpy(at + 4, id, 4);
    memcpy(at + 8, data, size);
    image_put_u32_be(at + 8 + size, png_crc(at + 4, size + 4));
}

/* A valid IHDR of 65535x65535 followed by IEND: refused at open. */
START_TEST(test_huge_header_fails_at_open)
{
    static const unsigned char ihdr[13] = {0, 0, 0xff, 0xff, 0, 0, 0xff, 0xff, 8, 2, 0, 0, 0};
    unsigned char file[8 + 25 + 12];
    rl_error err;
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    memcpy(file, "\x89PNG\r\n\x1a\n", 8);
    put_chunk(file + 8, "IHDR", ihdr, 13);
    put_chunk(file + 33, "IEND", ihdr, 0);
    ck_assert_ptr_null(image_reader_open_memory(file, sizeof file, IMAGE_FORMAT_AUTO, "huge.png", &err));
    ck_assert_str_eq(err.message, "cannot read the PNG image: a 65535x65535 picture cannot fit in 0 bytes of IDAT data");
    ck_assert_str_eq(err.loc.file, "huge.png");
}
END_TEST

/* Found by rl-fuzz-image: a 1x1 file whose tEXt chunk claims 788 MB made
 * libpng allocate and clear that much before finding the data missing. */
START_TEST(test_chunk_longer_than_file)
{
    static const unsigned char ihdr[13] = {0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0, 0, 0};
    unsigned char file[8 + 25 + 20];
    rl_error err;
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    memcpy(file, "\x89PNG\r\n\x1a\n", 8);
    put_chunk(file + 8, "IHDR", ihdr, 13);
    memcpy(file + 33, "\x2f\x00\x00\x25tEXtComment\0abc", 20);
    ck_assert_ptr_null(image_reader_open_memory(file, sizeof file, IMAGE_FORMAT_AUTO, "text.png", &err));
    ck_assert_str_eq(err.message, "cannot read the PNG image: the file is truncated: the tEXt chunk claims "
                                  "788529189 bytes (and a CRC), but only 12 are left");
}
END_TEST

/* A damaged CRC is libpng's to find; the message must say it is a PNG. */
START_TEST(test_corrupt_crc)
{
    raster r, back;
    memory_buffer file;
    rl_error err;
    if (!image_format_available(IMAGE_FORMAT_PNG))
        return;
    r = test_raster(4, 4, 1);
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PNG, &r, 4, &file, &err), 0);
    file.data[30] ^= 0x55; /* inside IHDR's CRC */
    ck_assert_int_ne(image_read_memory(file.data, file.size, IMAGE_FORMAT_PNG, "crc.png", &back, &err), 0);
    ck_assert_msg(strncmp(err.message, "cannot read the PNG image: ", 27) == 0, "message: %s", err.message);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

Suite *suite_png(void)
{
    Suite *s = suite_create("png");
    TCase *t = tcase_create("png");
    tcase_add_test(t, test_unavailable_messages);
    tcase_add_loop_test(t, test_round_trip, 0, 18);
    tcase_add_test(t, test_chunks_and_interrupted_height);
    tcase_add_test(t, test_every_prefix_fails);
    tcase_add_test(t, test_huge_header_fails_at_open);
    tcase_add_test(t, test_corrupt_crc);
    tcase_add_test(t, test_chunk_longer_than_file);
    suite_add_tcase(s, t);
    return s;
}

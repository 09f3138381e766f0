/* IFF ILBM (src/image/iff.c): the 24-bit writer's exact bytes and round
 * trips, the height patch after an interrupted render, colour-mapped files
 * built here chunk by chunk (masking, padding, unknown chunks), and every
 * refusal the reader makes. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "image/byterun.h"
#include "image/image_private.h"
#include "image_testing.h"

/* ---- building ILBM files in memory ---- */

static void put(memory_buffer *b, const void *data, size_t size)
{
    image_sink sink = image_sink_memory(b);
    ck_assert_int_eq(sink.write(sink.user, data, size), 0);
}

static void put_chunk(memory_buffer *b, const char *id, const void *data, unsigned long size)
{
    unsigned char header[8];
    memcpy(header, id, 4);
    image_put_u32_be(header + 4, size);
    put(b, header, 8);
    put(b, data, size);
    if (size & 1)
        put(b, "", 1);
}

static void begin_form(memory_buffer *b, const char *type)
{
    memset(b, 0, sizeof *b);
    put(b, "FORM\0\0\0\0", 8);
    put(b, type, 4);
}

static void end_form(memory_buffer *b) { image_put_u32_be(b->data + 4, (unsigned long)b->size - 8); }

static void put_bmhd(memory_buffer *b, unsigned width, unsigned height, unsigned planes, unsigned masking,
                     unsigned compression)
{
    unsigned char bmhd[20];
    memset(bmhd, 0, sizeof bmhd);
    image_put_u16_be(bmhd, width);
    image_put_u16_be(bmhd + 2, height);
    bmhd[8] = (unsigned char)planes;
    bmhd[9] = (unsigned char)masking;
    bmhd[10] = (unsigned char)compression;
    bmhd[14] = bmhd[15] = 1;
    put_chunk(b, "BMHD", bmhd, 20);
}

/* A grey-ish ramp colour map: entry i is (i, 255 - i, i * 3). */
static void put_cmap(memory_buffer *b, int entries)
{
    unsigned char cmap[256 * 3];
    int i;
    for (i = 0; i < entries; i++) {
        cmap[3 * i] = (unsigned char)i;
        cmap[3 * i + 1] = (unsigned char)(255 - i);
        cmap[3 * i + 2] = (unsigned char)(i * 3);
    }
    put_chunk(b, "CMAP", cmap, (unsigned long)entries * 3);
}

static void put_camg(memory_buffer *b, unsigned long mode)
{
    unsigned char camg[4];
    image_put_u32_be(camg, mode);
    put_chunk(b, "CAMG", camg, 4);
}

static int index_at(int x, int y, int planes) { return (int)(test_hash((unsigned)(x + 1000 * y)) % (1u << planes)); }

/* The BODY of a colour-mapped picture whose pixel (x, y) is index_at();
 * the mask plane (masking 1) is all ones. */
static void put_mapped_body(memory_buffer *b, int width, int height, int planes, int masking, int compression)
{
    size_t row_bytes = ((size_t)width + 15) / 16 * 2;
    unsigned char plane_row[64], packed[80];
    memory_buffer body;
    int y, p, x, stored = planes + (masking == 1);
    memset(&body, 0, sizeof body);
    ck_assert_uint_le(row_bytes, sizeof plane_row);
    for (y = 0; y < height; y++) {
        for (p = 0; p < stored; p++) {
            memset(plane_row, 0, row_bytes);
            for (x = 0; x < width; x++)
                if (p == planes || (index_at(x, y, planes) >> p & 1))
                    plane_row[x >> 3] |= (unsigned char)(0x80 >> (x & 7));
            if (compression)
                put(&body, packed, byterun_pack(plane_row, row_bytes, packed));
            else
                put(&body, plane_row, row_bytes);
        }
    }
    put_chunk(b, "BODY", body.data, (unsigned long)body.size);
    memory_buffer_free(&body);
}

static void assert_mapped_pixels(const raster *r, int width, int height, int planes, const char *what)
{
    int x, y, i;
    ck_assert_msg(r->width == width && r->height == height, "%s: %dx%d", what, r->width, r->height);
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++) {
            const unsigned char *px = r->pixels + ((size_t)y * (size_t)width + (size_t)x) * 3;
            i = index_at(x, y, planes);
            ck_assert_msg(px[0] == i && px[1] == 255 - i && px[2] == (unsigned char)(i * 3),
                          "%s: pixel (%d, %d) is %u %u %u, expected colour %d", what, x, y, px[0], px[1], px[2], i);
        }
}

static void assert_read_fails(const memory_buffer *b, const char *expected, const char *what)
{
    raster r;
    rl_error err;
    memset(&err, 0, sizeof err);
    ck_assert_msg(image_read_memory(b->data, b->size, IMAGE_FORMAT_IFF, "tex.iff", &r, &err) != 0,
                  "%s: accepted", what);
    ck_assert_msg(r.pixels == NULL, "%s: pixels left", what);
    ck_assert_msg(err.loc.file && strcmp(err.loc.file, "tex.iff") == 0, "%s: error names no file", what);
    ck_assert_msg(strstr(err.message, expected) != NULL, "%s: message '%s' lacks '%s'", what, err.message,
                  expected);
}

/* ---- the writer ---- */

static const int widths[] = {1, 2, 15, 16, 17, 127, 128, 129, 300};

START_TEST(test_round_trip)
{
    int width = widths[_i % 9], height = _i < 9 ? 1 : 11;
    raster r = test_raster(width, height, (unsigned)_i), back;
    memory_buffer file;
    rl_error err;
    char what[64];
    snprintf(what, sizeof what, "IFF %dx%d", width, height);
    ck_assert_msg(test_encode(IMAGE_FORMAT_IFF, &r, height, &file, &err) == 0, "%s: %s", what, err.message);
    ck_assert_msg(file.size % 2 == 0, "%s: odd file size %zu", what, file.size);
    ck_assert_msg(image_read_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "rt.iff", &back, &err) == 0, "%s: %s",
                  what, err.message);
    test_assert_rows_equal(&back, &r, height, what);
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

/* A 1x1 picture, byte for byte: red 0x81 sets planes 0 and 7, green none,
 * blue all 8. A plane row is 2 bytes: {0x80, 0} packs as a literal of 2,
 * {0, 0} as a repeat of 2. */
START_TEST(test_exact_bytes)
{
    static const unsigned char pixel[3] = {0x81, 0x00, 0xff};
    static const unsigned char header[48] = {
        'F', 'O', 'R', 'M', 0, 0, 0, 40 + 58, 'I', 'L', 'B', 'M', 'B', 'M', 'H', 'D', 0, 0, 0, 20,
        0, 1, 0, 1, 0, 0, 0, 0, 24, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1,
        'B', 'O', 'D', 'Y', 0, 0, 0, 58};
    static const unsigned char set[3] = {0x01, 0x80, 0x00}, clear[2] = {0xff, 0x00};
    raster r = {1, 1, NULL};
    memory_buffer file;
    rl_error err;
    size_t at = 48;
    int plane;
    r.pixels = (unsigned char *)pixel;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_IFF, &r, 1, &file, &err), 0);
    ck_assert_uint_eq(file.size, 48 + 58);
    ck_assert_mem_eq(file.data, header, 48);
    for (plane = 0; plane < 24; plane++) {
        int bit = pixel[plane / 8] >> (plane % 8) & 1;
        if (bit) {
            ck_assert_msg(memcmp(file.data + at, set, 3) == 0, "plane %d: not a literal {0x80, 0}", plane);
            at += 3;
        } else {
            ck_assert_msg(memcmp(file.data + at, clear, 2) == 0, "plane %d: not a repeat of 0", plane);
            at += 2;
        }
    }
    ck_assert_uint_eq(at, file.size);
    memory_buffer_free(&file);
}
END_TEST

/* An odd BODY gets a pad byte, counted in FORM but not in BODY. */
START_TEST(test_odd_body_is_padded)
{
    static const unsigned char pixel[3] = {0x01, 0x00, 0x00};
    raster r = {1, 1, NULL}, back;
    memory_buffer file;
    rl_error err;
    r.pixels = (unsigned char *)pixel;
    /* plane 0 literal (3 bytes), 23 repeats (46): 49, odd. */
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_IFF, &r, 1, &file, &err), 0);
    ck_assert_uint_eq(file.size, 48 + 49 + 1);
    ck_assert_uint_eq(image_get_u32_be(file.data + 44), 49);
    ck_assert_uint_eq(image_get_u32_be(file.data + 4), 40 + 49 + 1);
    ck_assert_uint_eq(file.data[file.size - 1], 0);
    ck_assert_int_eq(image_read_memory(file.data, file.size, IMAGE_FORMAT_IFF, "pad.iff", &back, &err), 0);
    ck_assert_mem_eq(back.pixels, pixel, 3);
    raster_free(&back);
    memory_buffer_free(&file);
}
END_TEST

/* 3.2: begun at 10 rows, interrupted after 4: BMHD height, page height,
 * BODY and FORM sizes say 4 rows. */
START_TEST(test_interrupted_height_is_patched)
{
    raster r = test_raster(129, 10, 5), back;
    memory_buffer file;
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_IFF, &r, 4, &file, &err), 0);
    ck_assert_uint_eq(image_get_u16_be(file.data + 22), 4);
    ck_assert_uint_eq(image_get_u16_be(file.data + 38), 4);
    ck_assert_uint_eq(image_get_u32_be(file.data + 4), file.size - 8);
    ck_assert_uint_eq(image_get_u32_be(file.data + 44) + 48 + (image_get_u32_be(file.data + 44) & 1), file.size);
    ck_assert_int_eq(image_read_memory(file.data, file.size, IMAGE_FORMAT_IFF, "cut.iff", &back, &err), 0);
    test_assert_rows_equal(&back, &r, 4, "IFF 129x10 cut to 4 rows");
    raster_free(&back);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

START_TEST(test_writer_refuses_sizes)
{
    memory_buffer file;
    rl_error err;
    memset(&file, 0, sizeof file);
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_IFF, image_sink_memory(&file), 65536, 10, &err));
    ck_assert_str_eq(err.message,
                     "IFF ILBM files cannot store a 65536x10 image: width and height are limited to 65535");
    /* 65535 wide, worst-case rows of 24 * 8256 bytes: at most 21675 rows
     * fit the 32-bit FORM size. */
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_IFF, image_sink_memory(&file), 65535, 21676, &err));
    ck_assert_msg(strstr(err.message, "at most 21675 rows") != NULL, "message: %s", err.message);
    ck_assert_uint_eq(file.size, 0);
    memory_buffer_free(&file);
}
END_TEST

START_TEST(test_every_prefix_fails)
{
    raster r = test_raster(17, 3, 9);
    memory_buffer file;
    rl_error err;
    size_t body;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_IFF, &r, 3, &file, &err), 0);
    body = image_get_u32_be(file.data + 44);
    /* Only the pad byte may be missing. */
    test_assert_every_prefix_fails(file.data, 48 + body, IMAGE_FORMAT_IFF, "IFF 17x3");
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

/* ---- colour-mapped files ---- */

typedef struct mapped_case {
    const char *name;
    int width, height, planes, masking, compression;
} mapped_case;

static const mapped_case mapped_cases[] = {
    {"1 plane, uncompressed", 17, 3, 1, 0, 0},     {"2 planes, ByteRun1", 33, 4, 2, 0, 1},
    {"4 planes, ByteRun1", 16, 5, 4, 0, 1},        {"4 planes, mask plane", 21, 4, 4, 1, 1},
    {"5 planes, transparent colour", 9, 2, 5, 2, 0}, {"8 planes, lasso", 40, 3, 8, 3, 1},
    {"8 planes, mask plane, raw", 1, 7, 8, 1, 0},
};

START_TEST(test_mapped)
{
    const mapped_case *c = &mapped_cases[_i];
    memory_buffer b;
    raster r;
    rl_error err;
    begin_form(&b, "ILBM");
    put_bmhd(&b, (unsigned)c->width, (unsigned)c->height, (unsigned)c->planes, (unsigned)c->masking,
             (unsigned)c->compression);
    put_cmap(&b, 1 << c->planes);
    put_camg(&b, 0x8000); /* hires: harmless */
    put_mapped_body(&b, c->width, c->height, c->planes, c->masking, c->compression);
    end_form(&b);
    ck_assert_msg(image_read_memory(b.data, b.size, IMAGE_FORMAT_IFF, "map.iff", &r, &err) == 0, "%s: %s", c->name,
                  err.message);
    assert_mapped_pixels(&r, c->width, c->height, c->planes, c->name);
    raster_free(&r);
    memory_buffer_free(&b);
}
END_TEST

/* Unknown chunks of odd length are skipped with their pad byte; a CMAP of
 * odd length (3 colours) too; chunks after the BODY are ignored. */
START_TEST(test_unknown_and_odd_chunks)
{
    memory_buffer b;
    raster r;
    rl_error err;
    begin_form(&b, "ILBM");
    put_chunk(&b, "ANNO", "odd", 3);
    put_bmhd(&b, 5, 2, 2, 0, 1);
    put_chunk(&b, "DPI ", "\0\x48\0\x48", 4);
    put_chunk(&b, "X\x01YZ", "z", 1);
    put_cmap(&b, 4);
    put_chunk(&b, "GRAB", "\0\0\0", 3);
    put_mapped_body(&b, 5, 2, 2, 0, 1);
    put_chunk(&b, "AUTH", "someone", 7);
    end_form(&b);
    ck_assert_msg(image_read_memory(b.data, b.size, IMAGE_FORMAT_AUTO, "chunks.iff", &r, &err) == 0, "%s",
                  err.message);
    assert_mapped_pixels(&r, 5, 2, 2, "unknown chunks");
    raster_free(&r);
    memory_buffer_free(&b);
}
END_TEST

/* A 3-colour CMAP (9 bytes, odd) with 2 planes: index 3 is missing. */
START_TEST(test_index_outside_cmap)
{
    memory_buffer b;
    begin_form(&b, "ILBM");
    put_bmhd(&b, 64, 4, 2, 0, 0);
    put_cmap(&b, 3);
    put_mapped_body(&b, 64, 4, 2, 0, 0);
    end_form(&b);
    assert_read_fails(&b, "uses colour 3, but the CMAP chunk holds only 3 colours", "short CMAP");
    memory_buffer_free(&b);
}
END_TEST

typedef struct refusal_case {
    const char *name;
    unsigned planes, masking, compression;
    long camg; /* -1: none */
    int cmap;  /* entries; -1: none */
    const char *expected;
} refusal_case;

static const refusal_case refusal_cases[] = {
    {"HAM6", 6, 0, 1, 0x800, 16, "HAM (hold-and-modify) IFF pictures are not supported"},
    {"HAM8", 8, 0, 1, 0x804, 64, "HAM (hold-and-modify)"},
    {"EHB", 6, 0, 1, 0x80, 32, "Extra Half-Brite (EHB) IFF pictures are not supported"},
    {"12-bit", 12, 0, 1, -1, -1, "IFF pictures with 12 bitplanes are not supported"},
    {"15-bit", 15, 0, 1, -1, -1, "with 15 bitplanes"},
    {"16-bit", 16, 0, 1, -1, -1, "with 16 bitplanes"},
    {"32-bit", 32, 0, 1, -1, -1, "with 32 bitplanes"},
    {"0 planes", 0, 0, 1, -1, 2, "with 0 bitplanes"},
    {"no CMAP", 4, 0, 1, -1, -1, "the IFF picture has 4 bitplanes but no CMAP chunk (colour map)"},
    {"compression 2", 24, 0, 2, -1, -1, "IFF compression method 2 is unknown (ILBM has 0 = none and 1 = ByteRun1)"},
    {"masking 4", 24, 4, 1, -1, -1, "IFF masking method 4 is unknown"},
};

START_TEST(test_refusals)
{
    const refusal_case *c = &refusal_cases[_i];
    unsigned char body[64];
    memory_buffer b;
    memset(body, 0, sizeof body);
    begin_form(&b, "ILBM");
    put_bmhd(&b, 4, 1, c->planes, c->masking, c->compression);
    if (c->cmap >= 0)
        put_cmap(&b, c->cmap);
    if (c->camg >= 0)
        put_camg(&b, (unsigned long)c->camg);
    put_chunk(&b, "BODY", body, sizeof body);
    end_form(&b);
    assert_read_fails(&b, c->expected, c->name);
    memory_buffer_free(&b);
}
END_TEST

START_TEST(test_structure_errors)
{
    memory_buffer b;
    unsigned char body[8] = {0};
    begin_form(&b, "PBM ");
    end_form(&b);
    assert_read_fails(&b, "chunky IFF PBM picture", "PBM");
    memory_buffer_free(&b);
    begin_form(&b, "8SVX");
    end_form(&b);
    assert_read_fails(&b, "this is an IFF '8SVX' file, not an ILBM picture", "8SVX");
    memory_buffer_free(&b);
    begin_form(&b, "ILBM");
    put_bmhd(&b, 4, 1, 24, 0, 0);
    end_form(&b);
    assert_read_fails(&b, "the IFF file has no BODY chunk (no picture data)", "no BODY");
    memory_buffer_free(&b);
    begin_form(&b, "ILBM");
    put_chunk(&b, "BODY", body, sizeof body);
    end_form(&b);
    assert_read_fails(&b, "the IFF file has no BMHD chunk before its BODY", "no BMHD");
    memory_buffer_free(&b);
    begin_form(&b, "ILBM");
    put_chunk(&b, "BMHD", body, 8);
    end_form(&b);
    assert_read_fails(&b, "the BMHD chunk is 8 bytes long; it must hold 20", "short BMHD");
    memory_buffer_free(&b);
    begin_form(&b, "ILBM");
    put_bmhd(&b, 0, 1, 24, 0, 0);
    put_chunk(&b, "BODY", body, sizeof body);
    end_form(&b);
    assert_read_fails(&b, "says the image is 0x1 pixels", "empty");
    memory_buffer_free(&b);
    /* A chunk whose size runs past the end of the file. */
    begin_form(&b, "ILBM");
    put_bmhd(&b, 4, 1, 24, 0, 0);
    put(&b, "CMAP\0\0\x10\0abc", 11);
    end_form(&b);
    assert_read_fails(&b, "the file is truncated: the CMAP chunk needs 4096 bytes, 3 are left", "long CMAP");
    memory_buffer_free(&b);
}
END_TEST

/* Uncompressed rows are counted exactly: 3 of 5 rows of 24 plane rows. */
START_TEST(test_short_body)
{
    unsigned char body[3 * 24 * 2];
    memory_buffer b;
    memset(body, 0x55, sizeof body);
    begin_form(&b, "ILBM");
    put_bmhd(&b, 16, 5, 24, 0, 0);
    put_chunk(&b, "BODY", body, sizeof body);
    end_form(&b);
    assert_read_fails(&b, "the BODY chunk ends after 3 of 5 rows", "short raw BODY");
    memory_buffer_free(&b);
    /* ByteRun1: the bound passes (2 bytes may give 128), the rows run out. */
    begin_form(&b, "ILBM");
    put_bmhd(&b, 16, 5, 24, 0, 1);
    put_chunk(&b, "BODY", "\xff\x00\xff\x00", 4);
    end_form(&b);
    assert_read_fails(&b, "the BODY chunk ends after 0 of 5 rows", "short packed BODY");
    memory_buffer_free(&b);
}
END_TEST

START_TEST(test_overrun_in_body)
{
    memory_buffer b;
    begin_form(&b, "ILBM");
    put_bmhd(&b, 16, 1, 24, 0, 1);
    put_chunk(&b, "BODY", "\xff\x00\xfd\x00", 4); /* row 1, plane 1: a run of 4 in a 2-byte row */
    end_form(&b);
    assert_read_fails(&b, "corrupt BODY chunk: a ByteRun1 run goes past the end of row 1 (bitplane 2 of 24)", "overrun");
    memory_buffer_free(&b);
}
END_TEST

/* 65535x65535, 24 planes, a tiny BODY: refused when the header is read,
 * so no picture-sized buffer is ever allocated. */
START_TEST(test_huge_header_fails_at_open)
{
    memory_buffer b;
    rl_error err;
    begin_form(&b, "ILBM");
    put_bmhd(&b, 65535, 65535, 24, 0, 1);
    put_chunk(&b, "BODY", "\x81\x00", 2);
    end_form(&b);
    ck_assert_ptr_null(image_reader_open_memory(b.data, b.size, IMAGE_FORMAT_IFF, "huge.iff", &err));
    ck_assert_str_eq(err.message,
                     "the BODY chunk holds 2 bytes, too few for 65535 rows even if perfectly packed");
    memory_buffer_free(&b);
    /* The same with the declared BODY far beyond the end of the file. */
    begin_form(&b, "ILBM");
    put_bmhd(&b, 65535, 65535, 24, 0, 0);
    put(&b, "BODY\x7f\xff\xff\xff", 8);
    end_form(&b);
    ck_assert_ptr_null(image_reader_open_memory(b.data, b.size, IMAGE_FORMAT_IFF, "huge.iff", &err));
    ck_assert_str_eq(err.message, "the file is truncated: the BODY chunk ends after 0 of 65535 rows");
    memory_buffer_free(&b);
}
END_TEST

/* A 1-bitplane 65535x2100 picture packs into 269 KB but is 137 million
 * pixels: it streams, yet a whole load is refused (IMAGE_MAX_PIXELS). */
START_TEST(test_whole_load_cap)
{
    const size_t row_bytes = 8192, rows = 2100;
    size_t pairs = row_bytes * rows / 128, i;
    unsigned char *body = malloc(pairs * 2);
    unsigned char row[65535 * 3];
    memory_buffer b;
    image_reader *reader;
    raster r;
    rl_error err;
    ck_assert_ptr_nonnull(body);
    for (i = 0; i < pairs; i++) {
        body[2 * i] = 0x81; /* 128 times ... */
        body[2 * i + 1] = 0xff; /* ... colour 1 */
    }
    begin_form(&b, "ILBM");
    put_bmhd(&b, 65535, (unsigned)rows, 1, 0, 1);
    put_cmap(&b, 2);
    put_chunk(&b, "BODY", body, (unsigned long)pairs * 2);
    end_form(&b);
    free(body);
    ck_assert_int_ne(image_read_memory(b.data, b.size, IMAGE_FORMAT_IFF, "big.iff", &r, &err), 0);
    ck_assert_str_eq(err.message,
                     "the image is 65535x2100 pixels, more than the 134217728 pixels RayLab loads as a whole");
    reader = image_reader_open_memory(b.data, b.size, IMAGE_FORMAT_IFF, "big.iff", &err);
    ck_assert_ptr_nonnull(reader);
    ck_assert_int_eq(image_reader_read_row(reader, row, &err), 0);
    ck_assert_msg(row[0] == 1 && row[1] == 254 && row[2] == 3 && row[65534 * 3] == 1, "colour 1 expected");
    image_reader_close(reader);
    memory_buffer_free(&b);
}
END_TEST

Suite *suite_iff(void)
{
    Suite *s = suite_create("iff");
    TCase *t = tcase_create("iff");
    tcase_add_loop_test(t, test_round_trip, 0, 18);
    tcase_add_test(t, test_exact_bytes);
    tcase_add_test(t, test_odd_body_is_padded);
    tcase_add_test(t, test_interrupted_height_is_patched);
    tcase_add_test(t, test_writer_refuses_sizes);
    tcase_add_test(t, test_every_prefix_fails);
    tcase_add_loop_test(t, test_mapped, 0, (int)(sizeof mapped_cases / sizeof mapped_cases[0]));
    tcase_add_test(t, test_unknown_and_odd_chunks);
    tcase_add_test(t, test_index_outside_cmap);
    tcase_add_loop_test(t, test_refusals, 0, (int)(sizeof refusal_cases / sizeof refusal_cases[0]));
    tcase_add_test(t, test_structure_errors);
    tcase_add_test(t, test_short_body);
    tcase_add_test(t, test_overrun_in_body);
    tcase_add_test(t, test_huge_header_fails_at_open);
    tcase_add_test(t, test_whole_load_cap);
    suite_add_tcase(s, t);
    return s;
}

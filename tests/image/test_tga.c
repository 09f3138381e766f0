/* TGA (src/image/tga.c): the writer's exact header and BGR order, round
 * trips, the height patch, files stored bottom first or right to left,
 * with an ID field, a colour map or alpha; every type (colour-mapped, true
 * colour, grey), depth and run-length form; damage and every refusal. */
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
    {"colour-mapped without a map", {0, 0, 1, 0, 0, 8, 0, 2, 2},
     "the TGA file is colour-mapped (image type 1) but has no colour map"},
    {"RLE colour-mapped without a map", {0, 0, 9, 0, 0, 8, 0, 2, 2},
     "the TGA file is colour-mapped (image type 9) but has no colour map"},
    {"empty colour map", {0, 1, 1, 0, 24, 8, 0, 2, 2}, "the TGA colour map is empty (it has 0 entries)"},
    {"8-bit map entries", {0, 1, 1, 2, 8, 8, 0, 2, 2},
     "TGA colour maps of 8-bit entries are not supported: RayLab reads 15, 16, 24 and 32 bits"},
    {"16-bit indices", {0, 1, 1, 2, 24, 16, 0, 2, 2},
     "colour-mapped TGA files with 16-bit indices are not supported: RayLab reads 8-bit indices"},
    {"24-bit grey", {0, 0, 3, 0, 0, 24, 0, 2, 2},
     "24-bit greyscale TGA files are not supported: RayLab reads 8-bit grey (and 16-bit grey with alpha)"},
    {"RLE 32-bit grey", {0, 0, 11, 0, 0, 32, 0, 2, 2}, "32-bit greyscale TGA files are not supported"},
    {"8-bit true colour", {0, 0, 2, 0, 0, 8, 0, 2, 2},
     "8-bit true-colour TGA files are not supported: RayLab reads 15, 16, 24 and 32 bits"},
    {"RLE 12-bit true colour", {0, 0, 10, 0, 0, 12, 0, 2, 2}, "12-bit true-colour TGA files are not supported"},
    {"no image data", {0, 0, 0, 0, 0, 24, 0, 2, 2}, "not a TGA file RayLab knows (image type 0)"},
    {"type 32 (Huffman)", {0, 0, 32, 0, 0, 24, 0, 2, 2}, "not a TGA file RayLab knows (image type 32)"},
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

/* ---- every kind, depth, origin and compression ----
 * kind_file() stores a picture in one of the layouts; kind_expected() says
 * what each pixel must decode to, worked out independently of the reader
 * (5-bit channels: round(v * 255 / 31)). */

typedef struct kind_case {
    const char *name;
    unsigned type, depth, map_bits, map_first, descriptor;
    int width, height;
} kind_case;

static const kind_case kind_cases[] = {
    {"mapped, 24-bit map", 1, 8, 24, 0, 0x00, 9, 4},
    {"mapped, 32-bit map, top first", 1, 8, 32, 0, 0x20, 9, 4},
    {"mapped, 16-bit map, map starts at 20", 1, 8, 16, 20, 0x00, 5, 3},
    {"mapped, 15-bit map, right to left", 1, 8, 15, 0, 0x10, 6, 2},
    {"true colour 15-bit", 2, 15, 0, 0, 0x00, 7, 3},
    {"true colour 16-bit, top first", 2, 16, 0, 0, 0x20, 7, 3},
    {"grey 8-bit", 3, 8, 0, 0, 0x00, 7, 5},
    {"grey 16-bit (alpha), top right", 3, 16, 0, 0, 0x30, 7, 5},
    {"RLE mapped", 9, 8, 24, 0, 0x00, 9, 4},
    {"RLE mapped, 16-bit map, top first", 9, 8, 16, 3, 0x20, 9, 4},
    {"RLE true colour 24-bit", 10, 24, 0, 0, 0x00, 130, 3},
    {"RLE true colour 24-bit, top first", 10, 24, 0, 0, 0x20, 130, 3},
    {"RLE true colour 32-bit, right to left", 10, 32, 0, 0, 0x18, 17, 6},
    {"RLE true colour 16-bit", 10, 16, 0, 0, 0x00, 17, 6},
    {"RLE grey 8-bit, top first", 11, 8, 0, 0, 0x20, 300, 2},
    {"RLE grey 16-bit", 11, 16, 0, 0, 0x00, 31, 3},
    {"RLE 1x1", 10, 24, 0, 0, 0x00, 1, 1},
};

#define KIND_MAP_ENTRIES 40u

static unsigned kind_is_mapped(const kind_case *c) { return c->type == 1 || c->type == 9; }

/* The stored value of picture pixel (x, y), y = 0 the top row: flat runs
 * (for repeat packets) and noise (for literal ones). */
static unsigned kind_value(const kind_case *c, int x, int y)
{
    unsigned v = (x / 5) % 2 ? test_hash((unsigned)(x * 31 + y * 977)) : (unsigned)(y * 7 + x / 5);
    if (kind_is_mapped(c))
        return c->map_first + v % KIND_MAP_ENTRIES;
    return v;
}

static void kind_store(const kind_case *c, unsigned v, unsigned char *p)
{
    switch (c->depth) {
    case 8:
        p[0] = (unsigned char)v;
        break;
    case 15:
    case 16:
        image_put_u16_le(p, v & 0xffff); /* bit 15 (alpha/attribute) varies and must be ignored */
        break;
    default:
        p[0] = (unsigned char)v;
        p[1] = (unsigned char)(v >> 8);
        p[2] = (unsigned char)(v >> 16);
        if (c->depth == 32)
            p[3] = (unsigned char)(v >> 24);
    }
    if (c->type % 8 == 3 && c->depth == 16)
        p[1] = 0x42; /* grey + alpha: the alpha byte */
}

static unsigned char scale5(unsigned v) { return (unsigned char)((v * 255 + 15) / 31); }

static void colour_of_stored(const unsigned char *p, unsigned bits, unsigned char *rgb)
{
    if (bits == 15 || bits == 16) {
        unsigned v = (unsigned)p[0] | (unsigned)p[1] << 8;
        rgb[0] = scale5(v >> 10 & 31);
        rgb[1] = scale5(v >> 5 & 31);
        rgb[2] = scale5(v & 31);
    } else {
        rgb[0] = p[2];
        rgb[1] = p[1];
        rgb[2] = p[0];
    }
}

static void kind_map_entry(const kind_case *c, unsigned i, unsigned char *p)
{
    kind_case entry = *c;
    entry.type = 2;
    entry.depth = c->map_bits;
    kind_store(&entry, test_hash(i + 5) | (i & 1) << 15, p);
}

static void kind_expected(const kind_case *c, int x, int y, unsigned char *rgb)
{
    unsigned char stored[4];
    unsigned v = kind_value(c, x, y);
    if (kind_is_mapped(c)) {
        kind_map_entry(c, v - c->map_first, stored);
        colour_of_stored(stored, c->map_bits, rgb);
    } else if (c->type % 8 == 3) {
        rgb[0] = rgb[1] = rgb[2] = (unsigned char)v;
    } else {
        kind_store(c, v, stored);
        colour_of_stored(stored, c->depth, rgb);
    }
}

/* Run-length packets over the stored pixels in order, crossing rows:
 * repeat packets for 2 or more equal pixels, literal ones otherwise, at
 * most 128 pixels each. Returns the bytes written. */
static size_t rle_pack(const unsigned char *pixels, size_t count, size_t bpp, unsigned char *out)
{
    size_t i = 0, n = 0;
    while (i < count) {
        size_t run = 1, literal;
        while (i + run < count && run < 128 && memcmp(pixels + (i + run) * bpp, pixels + i * bpp, bpp) == 0)
            run++;
        if (run >= 2) {
            out[n++] = (unsigned char)(0x80 | (run - 1));
            memcpy(out + n, pixels + i * bpp, bpp);
            n += bpp;
            i += run;
            continue;
        }
        literal = 1;
        while (i + literal < count && literal < 128 &&
               (i + literal + 1 >= count ||
                memcmp(pixels + (i + literal) * bpp, pixels + (i + literal + 1) * bpp, bpp) != 0))
            literal++;
        out[n++] = (unsigned char)(literal - 1);
        memcpy(out + n, pixels + i * bpp, literal * bpp);
        n += literal * bpp;
        i += literal;
    }
    return n;
}

static unsigned char *kind_file(const kind_case *c, size_t *size)
{
    size_t bpp = (c->depth + 7) / 8, map_bytes = kind_is_mapped(c) ? KIND_MAP_ENTRIES * ((c->map_bits + 7) / 8) : 0;
    size_t pixels = (size_t)c->width * (size_t)c->height, header = 18 + map_bytes, i;
    unsigned char *stored = malloc(pixels * bpp), *file = calloc(1, header + pixels * (bpp + 1) + 1);
    int x, y;
    ck_assert_ptr_nonnull(stored);
    ck_assert_ptr_nonnull(file);
    for (y = 0; y < c->height; y++)
        for (x = 0; x < c->width; x++) {
            int sy = c->descriptor & 0x20 ? y : c->height - 1 - y;
            int sx = c->descriptor & 0x10 ? c->width - 1 - x : x;
            kind_store(c, kind_value(c, x, y), stored + ((size_t)sy * (size_t)c->width + (size_t)sx) * bpp);
        }
    file[1] = kind_is_mapped(c) ? 1 : 0;
    file[2] = (unsigned char)c->type;
    image_put_u16_le(file + 3, c->map_first);
    image_put_u16_le(file + 5, kind_is_mapped(c) ? KIND_MAP_ENTRIES : 0);
    file[7] = (unsigned char)c->map_bits;
    image_put_u16_le(file + 12, (unsigned)c->width);
    image_put_u16_le(file + 14, (unsigned)c->height);
    file[16] = (unsigned char)c->depth;
    file[17] = (unsigned char)c->descriptor;
    for (i = 0; kind_is_mapped(c) && i < KIND_MAP_ENTRIES; i++)
        kind_map_entry(c, (unsigned)i, file + 18 + i * ((c->map_bits + 7) / 8));
    if (c->type >= 9) {
        *size = header + rle_pack(stored, pixels, bpp, file + header);
    } else {
        memcpy(file + header, stored, pixels * bpp);
        *size = header + pixels * bpp;
    }
    free(stored);
    return file;
}

START_TEST(test_kinds)
{
    const kind_case *c = &kind_cases[_i];
    size_t size;
    unsigned char *file = kind_file(c, &size), expected[3];
    raster r;
    rl_error err;
    int x, y;
    ck_assert_msg(image_read_memory(file, size, IMAGE_FORMAT_AUTO, "kind.tga", &r, &err) == 0, "%s: %s", c->name,
                  err.message);
    ck_assert_msg(r.width == c->width && r.height == c->height, "%s: %dx%d", c->name, r.width, r.height);
    for (y = 0; y < r.height; y++)
        for (x = 0; x < r.width; x++) {
            const unsigned char *got = r.pixels + ((size_t)y * (size_t)r.width + (size_t)x) * 3;
            kind_expected(c, x, y, expected);
            ck_assert_msg(memcmp(got, expected, 3) == 0, "%s: pixel (%d, %d) is %u %u %u, expected %u %u %u", c->name,
                          x, y, got[0], got[1], got[2], expected[0], expected[1], expected[2]);
        }
    raster_free(&r);
    if (c->type >= 9 || c->width * c->height < 64)
        test_assert_every_prefix_fails(file, size, IMAGE_FORMAT_TGA, c->name);
    free(file);
}
END_TEST

/* The run-length packets of a 3x2 file, by hand: a repeat packet that
 * runs on from the bottom row into the top one, then a literal one. */
START_TEST(test_rle_packets_cross_rows)
{
    static const unsigned char file[] = {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 2, 0, 24, 0,
                                         0x83, 1, 2, 3,     /* 4 x (B 1, G 2, R 3) */
                                         0x01, 7, 8, 9, 10, 11, 12};
    static const unsigned char expected[] = {3, 2, 1, 9, 8, 7, 12, 11, 10, /* top row */
                                             3, 2, 1, 3, 2, 1, 3, 2, 1};
    raster r;
    rl_error err;
    ck_assert_int_eq(image_read_memory(file, sizeof file, IMAGE_FORMAT_AUTO, "cross.tga", &r, &err), 0);
    ck_assert_int_eq(r.width, 3);
    ck_assert_int_eq(r.height, 2);
    ck_assert_mem_eq(r.pixels, expected, sizeof expected);
    raster_free(&r);
}
END_TEST

typedef struct damage_case {
    const char *name;
    unsigned char file[40];
    size_t size;
    const char *expected;
} damage_case;

static const damage_case damage_cases[] = {
    {"index beyond the map",
     {0, 1, 1, 2, 0, 2, 0, 24, 0, 0, 0, 0, 2, 0, 1, 0, 8, 0x20, 1, 1, 1, 2, 2, 2, 2, 4},
     26,
     "pixel (1, 0) uses colour 4, but the TGA colour map holds colours 2 to 3"},
    {"index below the map's first entry",
     {0, 1, 9, 2, 0, 2, 0, 24, 0, 0, 0, 0, 2, 0, 1, 0, 8, 0x20, 1, 1, 1, 2, 2, 2, 0x81, 1},
     26,
     "pixel (0, 0) uses colour 1, but the TGA colour map holds colours 2 to 3"},
    {"run-length data ends early",
     {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 2, 0, 24, 0, 0x83, 1, 2, 3, 0x02, 1, 2, 3, 4, 5},
     28,
     "the file is truncated: the run-length data ends in row 2 of the 2 stored in the TGA image"},
    {"run-length data ends early, top first",
     {0, 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 3, 0, 8, 0x20, 0x87, 9, 0x00},
     21,
     "the file is truncated: the run-length data ends in row 3 of the 3 stored in the TGA image"},
    {"colour map cut short",
     {0, 1, 1, 0, 0, 200, 0, 24, 0, 0, 0, 0, 1, 0, 1, 0, 8, 0, 0, 0, 0},
     21,
     "the file is truncated: its header, ID field and colour map need 618 bytes, the file holds 21"},
    {"huge run-length header",
     {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xff, 24, 0, 0xff, 1, 2, 3},
     22,
     "the file is truncated: a 65535x65535 run-length TGA image needs at least 134213636 bytes of pixel data, the "
     "file holds 4"},
};

START_TEST(test_damage)
{
    const damage_case *c = &damage_cases[_i];
    raster r;
    rl_error err;
    ck_assert_msg(image_read_memory(c->file, c->size, IMAGE_FORMAT_AUTO, "bad.tga", &r, &err) != 0, "%s: accepted",
                  c->name);
    ck_assert_ptr_null(r.pixels);
    ck_assert_msg(strcmp(err.message, c->expected) == 0, "%s: message '%s'", c->name, err.message);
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
    tcase_add_loop_test(t, test_kinds, 0, (int)(sizeof kind_cases / sizeof kind_cases[0]));
    tcase_add_test(t, test_rle_packets_cross_rows);
    tcase_add_loop_test(t, test_damage, 0, (int)(sizeof damage_cases / sizeof damage_cases[0]));
    tcase_add_test(t, test_short_data);
    tcase_add_test(t, test_trailing_footer);
    suite_add_tcase(s, t);
    return s;
}

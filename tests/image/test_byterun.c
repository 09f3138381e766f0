/* ByteRun1 (src/image/byterun.c): exact packed bytes for literal and repeat
 * runs at the 128-byte boundaries, round trips, and the decoder's edge
 * cases (no-op byte, runs past the row end, data ending early). */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "image/byterun.h"
#include "image_testing.h"

/* size bytes, every one different from its neighbours (a literal run). */
static void fill_distinct(unsigned char *data, size_t size)
{
    size_t i;
    for (i = 0; i < size; i++)
        data[i] = (unsigned char)(i * 7 + 1);
}

typedef struct run_case {
    const char *name;
    size_t size;
    int repeat;             /* 1: all bytes equal; 0: all distinct */
    unsigned char head[4];  /* expected control bytes of the packed form */
    size_t packed_size;
} run_case;

/* A repeat run of n is -(n - 1); a literal run of n is n - 1; longer runs
 * split at 128. A single byte is a literal of 1. */
static const run_case run_cases[] = {
    {"repeat 1", 1, 1, {0x00}, 2},
    {"repeat 2", 2, 1, {0xff}, 2},
    {"repeat 3", 3, 1, {0xfe}, 2},
    {"repeat 127", 127, 1, {0x82}, 2},
    {"repeat 128", 128, 1, {0x81}, 2},
    {"repeat 129", 129, 1, {0x81}, 4},  /* 128, then a literal of 1 */
    {"repeat 130", 130, 1, {0x81}, 4},  /* 128, then a repeat of 2 */
    {"repeat 256", 256, 1, {0x81}, 4},
    {"literal 1", 1, 0, {0x00}, 2},
    {"literal 2", 2, 0, {0x01}, 3},
    {"literal 127", 127, 0, {0x7e}, 128},
    {"literal 128", 128, 0, {0x7f}, 129},
    {"literal 129", 129, 0, {0x7f}, 131}, /* 128, then a literal of 1 */
};

START_TEST(test_pack_runs)
{
    const run_case *c = &run_cases[_i];
    unsigned char in[300], out[400], back[300];
    size_t packed;
    image_source source;
    if (c->repeat)
        memset(in, 0x5a, c->size);
    else
        fill_distinct(in, c->size);
    packed = byterun_pack(in, c->size, out);
    ck_assert_msg(packed == c->packed_size, "%s: packed to %zu bytes, expected %zu", c->name, packed,
                  c->packed_size);
    ck_assert_msg(out[0] == c->head[0], "%s: control byte 0x%02x, expected 0x%02x", c->name, out[0], c->head[0]);
    ck_assert_msg(packed <= byterun_max_packed_size(c->size), "%s: beyond the worst case", c->name);
    image_source_memory(&source, out, packed, "runs");
    ck_assert_msg(byterun_unpack(&source, packed, back, c->size) == BYTERUN_OK, "%s: does not unpack", c->name);
    ck_assert_msg(memcmp(back, in, c->size) == 0, "%s: unpacks to other bytes", c->name);
    ck_assert_msg(source.position == packed, "%s: %llu of %zu packed bytes consumed", c->name, source.position,
                  packed);
}
END_TEST

/* The second run of "repeat 129" / "literal 129" etc., byte for byte. */
START_TEST(test_pack_exact_bytes)
{
    unsigned char in[200], out[260];
    static const unsigned char mixed[] = {1, 2, 3, 3, 3, 3, 4, 5, 5, 6};
    static const unsigned char mixed_packed[] = {0x01, 1, 2, 0xfd, 3, 0x03, 4, 5, 5, 6};
    size_t packed;
    memset(in, 9, 129);
    packed = byterun_pack(in, 129, out);
    ck_assert_uint_eq(packed, 4);
    ck_assert_uint_eq(out[0], 0x81);
    ck_assert_uint_eq(out[1], 9);
    ck_assert_uint_eq(out[2], 0x00);
    ck_assert_uint_eq(out[3], 9);
    /* A pair inside literals stays literal; three equal bytes are a run. */
    packed = byterun_pack(mixed, sizeof mixed, out);
    ck_assert_uint_eq(packed, sizeof mixed_packed);
    ck_assert_mem_eq(out, mixed_packed, sizeof mixed_packed);
    /* A pair at the start of a run is a repeat of 2. */
    in[0] = 7;
    in[1] = 7;
    in[2] = 8;
    packed = byterun_pack(in, 3, out);
    ck_assert_uint_eq(packed, 4);
    ck_assert_uint_eq(out[0], 0xff);
    ck_assert_uint_eq(out[1], 7);
    ck_assert_uint_eq(out[2], 0x00);
    ck_assert_uint_eq(out[3], 8);
}
END_TEST

/* Rows of odd widths (plane rows of 2..300 bytes) from a mixed picture. */
START_TEST(test_pack_round_trip_widths)
{
    unsigned char in[301], out[320], back[301];
    size_t size, i, packed;
    image_source source;
    for (size = 1; size <= 301; size += 2) {
        for (i = 0; i < size; i++)
            in[i] = test_pixel((int)i, (int)size, 0, 3) & 0x03; /* few values: many runs */
        packed = byterun_pack(in, size, out);
        ck_assert_msg(packed <= byterun_max_packed_size(size), "size %zu: %zu bytes", size, packed);
        image_source_memory(&source, out, packed, "row");
        ck_assert_msg(byterun_unpack(&source, packed, back, size) == BYTERUN_OK, "size %zu: no unpack", size);
        ck_assert_msg(memcmp(in, back, size) == 0, "size %zu: round trip differs", size);
    }
}
END_TEST

typedef struct unpack_case {
    const char *name;
    unsigned char data[8];
    size_t data_size;
    size_t row_size;
    byterun_status status;
    unsigned char expected[4];
} unpack_case;

static const unpack_case unpack_cases[] = {
    {"no-op bytes are skipped", {0x80, 0x80, 0x01, 'a', 'b', 0x80}, 6, 2, BYTERUN_OK, {'a', 'b'}},
    {"no-op then repeat", {0x80, 0xfe, 'z'}, 3, 3, BYTERUN_OK, {'z', 'z', 'z'}},
    {"literal past the row end", {0x02, 'a', 'b', 'c'}, 4, 2, BYTERUN_OVERRUN, {0}},
    {"repeat past the row end", {0xfd, 'a'}, 2, 3, BYTERUN_OVERRUN, {0}},
    {"repeat after partial row overruns", {0x00, 'a', 0xfe, 'b'}, 4, 3, BYTERUN_OVERRUN, {0}},
    {"data ends before the control byte", {0x00, 'a'}, 2, 2, BYTERUN_END_OF_DATA, {0}},
    {"data ends inside a literal", {0x03, 'a', 'b'}, 3, 4, BYTERUN_END_OF_DATA, {0}},
    {"data ends before the repeated byte", {0xfe}, 1, 3, BYTERUN_END_OF_DATA, {0}},
    {"only no-op bytes", {0x80, 0x80}, 2, 1, BYTERUN_END_OF_DATA, {0}},
    {"exact fit, extra data untouched", {0xff, 'q', 0x00, 'r'}, 4, 2, BYTERUN_OK, {'q', 'q'}},
};

START_TEST(test_unpack_cases)
{
    const unpack_case *c = &unpack_cases[_i];
    unsigned char out[8];
    image_source source;
    byterun_status status;
    image_source_memory(&source, c->data, c->data_size, "case");
    status = byterun_unpack(&source, c->data_size, out, c->row_size);
    ck_assert_msg(status == c->status, "%s: status %d, expected %d", c->name, status, c->status);
    if (c->status == BYTERUN_OK)
        ck_assert_msg(memcmp(out, c->expected, c->row_size) == 0, "%s: wrong bytes", c->name);
}
END_TEST

/* The limit (the BODY chunk's end) stops reading even when the source
 * holds more. */
START_TEST(test_unpack_respects_limit)
{
    static const unsigned char data[] = {0x03, 'a', 'b', 'c', 'd'};
    unsigned char out[4];
    image_source source;
    image_source_memory(&source, data, sizeof data, "limit");
    ck_assert_int_eq(byterun_unpack(&source, 4, out, 4), BYTERUN_END_OF_DATA);
    image_source_memory(&source, data, sizeof data, "limit");
    ck_assert_int_eq(byterun_unpack(&source, 1, out, 4), BYTERUN_END_OF_DATA);
    image_source_memory(&source, data, sizeof data, "limit");
    ck_assert_int_eq(byterun_unpack(&source, 5, out, 4), BYTERUN_OK);
    ck_assert_mem_eq(out, "abcd", 4);
}
END_TEST

Suite *suite_byterun(void)
{
    Suite *s = suite_create("byterun");
    TCase *t = tcase_create("byterun");
    tcase_add_loop_test(t, test_pack_runs, 0, (int)(sizeof run_cases / sizeof run_cases[0]));
    tcase_add_test(t, test_pack_exact_bytes);
    tcase_add_test(t, test_pack_round_trip_widths);
    tcase_add_loop_test(t, test_unpack_cases, 0, (int)(sizeof unpack_cases / sizeof unpack_cases[0]));
    tcase_add_test(t, test_unpack_respects_limit);
    suite_add_tcase(s, t);
    return s;
}

/* The tokenizer: words, sections, :end, comments (4.13), case (4.1),
 * positions, and the bytes it refuses. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/lexer.h"
#include "support.h"

static void lex_all(const char *text, token *tokens, int max, int *count)
{
    lexer lx;
    rl_error err;
    int n = 0;
    lexer_init(&lx, "t.rl", text, strlen(text));
    for (;;) {
        ck_assert_int_lt(n, max);
        ck_assert_msg(lexer_next(&lx, &tokens[n], &err) == 0, "lexing '%s': %s", text, err.message);
        if (tokens[n++].kind == TOKEN_EOF)
            break;
    }
    *count = n;
}

START_TEST(words_sections_and_end)
{
    token t[16];
    int n;
    lex_all("Sphere:\n  centre 0 0 2   # a comment\n  RADIUS 2\n:END\n", t, 16, &n);
    ck_assert_int_eq(n, 9);
    ck_assert_int_eq(t[0].kind, TOKEN_SECTION);
    ck_assert(token_is(&t[0], "sphere:"));
    ck_assert_int_eq(t[0].loc.line, 1);
    ck_assert_int_eq(t[0].loc.column, 1);
    ck_assert_int_eq(t[1].kind, TOKEN_WORD);
    ck_assert(token_is(&t[1], "centre"));
    ck_assert_int_eq(t[1].loc.line, 2);
    ck_assert_int_eq(t[1].loc.column, 3);
    ck_assert_int_eq(t[4].loc.column, 14);
    ck_assert(token_is(&t[5], "radius"));
    ck_assert_int_eq(t[5].loc.line, 3);
    ck_assert_int_eq(t[6].loc.line, 3);
    ck_assert_int_eq(t[6].loc.column, 10);
    ck_assert_int_eq(t[n - 2].kind, TOKEN_END);
    ck_assert_int_eq(t[n - 2].loc.line, 4);
    ck_assert_int_eq(t[n - 1].kind, TOKEN_EOF);
}
END_TEST

START_TEST(comments_of_4_13)
{
    token t[16];
    int n;
    /* The example of 4.13: all three comment identifiers, one between a
     * keyword and its value. */
    lex_all("Sphere:           # This is a sphere\n"
            "  centre 0 0 0    ; and it is placed in (0,0,0)\n"
            "  radius          ***** ok, here comes the radius:\n"
            "  2\n"
            ":end\n",
            t, 16, &n);
    ck_assert_int_eq(n, 9);
    ck_assert(token_is(&t[5], "radius"));
    ck_assert(token_is(&t[6], "2"));
    ck_assert_int_eq(t[6].loc.line, 4);
    ck_assert_int_eq(t[7].kind, TOKEN_END);
}
END_TEST

START_TEST(line_endings_and_tabs)
{
    token t[8];
    int n;
    lex_all("a\r\nb\rc\n\td", t, 8, &n);
    ck_assert_int_eq(n, 5);
    ck_assert_int_eq(t[1].loc.line, 2);
    ck_assert_int_eq(t[2].loc.line, 3);
    ck_assert_int_eq(t[3].loc.line, 4);
    ck_assert_int_eq(t[3].loc.column, 2);
}
END_TEST

START_TEST(comment_only_and_empty)
{
    token t[4];
    int n;
    lex_all("", t, 4, &n);
    ck_assert_int_eq(n, 1);
    ck_assert_int_eq(t[0].loc.line, 1);
    lex_all("# nothing\n; at all\n* here", t, 4, &n);
    ck_assert_int_eq(n, 1);
    ck_assert_int_eq(t[0].loc.line, 3);
}
END_TEST

typedef struct bad_input {
    const char *text;
    size_t size;
    int line, column;
    const char *message;
} bad_input;

static const bad_input bad_inputs[] = {
    {"Sphere:\n  radius\0 2", 19, 2, 9, "NUL byte"},
    {"# comment \0 with NUL", 20, 1, 11, "NUL byte"},
    {"a \x01 b", 5, 1, 3, "invalid character 0x01"},
    {"ab\x7f", 3, 1, 3, "invalid character 0x7f"},
};

START_TEST(refused_bytes)
{
    const bad_input *b = &bad_inputs[_i];
    lexer lx;
    token t;
    rl_error err;
    int status = 0, guard;
    lexer_init(&lx, "t.rl", b->text, b->size);
    for (guard = 0; guard < 10; guard++) {
        status = lexer_next(&lx, &t, &err);
        if (status != 0 || t.kind == TOKEN_EOF)
            break;
    }
    ck_assert_msg(status == -1, "case %d: no error", _i);
    ck_assert_int_eq(err.loc.line, b->line);
    ck_assert_int_eq(err.loc.column, b->column);
    ck_assert_msg(strstr(err.message, b->message) != NULL, "case %d: '%s'", _i, err.message);
}
END_TEST

START_TEST(long_token_refused)
{
    static char text[LEXER_MAX_TOKEN + 10];
    lexer lx;
    token t;
    rl_error err;
    memset(text, 'x', sizeof text - 1);
    text[0] = ' ';
    lexer_init(&lx, "t.rl", text, strlen(text));
    ck_assert_int_eq(lexer_next(&lx, &t, &err), -1);
    ck_assert_int_eq(err.loc.column, 2);
    ck_assert_ptr_nonnull(strstr(err.message, "longer than 4096"));
    /* exactly the limit is fine */
    lexer_init(&lx, "t.rl", text, LEXER_MAX_TOKEN + 1);
    ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
    ck_assert_uint_eq(t.length, LEXER_MAX_TOKEN);
}
END_TEST

/* Words of every length from 1 to 20, which the tokenizer scans eight
 * bytes a step: each one ends where it should, at a blank, a line end, a
 * refused byte or the end of an unterminated buffer, with comment
 * characters inside it kept. */
START_TEST(word_lengths)
{
    char text[64];
    lexer lx;
    token t;
    rl_error err;
    size_t length, i;
    for (length = 1; length <= 20; length++) {
        for (i = 0; i < length; i++)
            text[i] = i % 5 == 3 ? '#' : (char)('a' + (int)(i % 26));
        text[0] = 'w';
        memcpy(text + length, "\tx\ny", 4);
        lexer_init(&lx, "t.rl", text, length + 4);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
        ck_assert_msg(t.length == length, "length %u: scanned %u", (unsigned)length, (unsigned)t.length);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
        ck_assert_msg(t.length == 1 && t.text[0] == 'x' && t.loc.column == (int)length + 2, "after %u", (unsigned)length);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
        ck_assert_int_eq(t.loc.line, 2);
        ck_assert_uint_eq(t.length, 1);
        /* the buffer ends with the word (no terminator looked at) */
        lexer_init(&lx, "t.rl", text, length);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
        ck_assert_uint_eq(t.length, length);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), 0);
        ck_assert_int_eq(t.kind, TOKEN_EOF);
        /* a refused byte right after it */
        text[length] = '\x01';
        lexer_init(&lx, "t.rl", text, length + 1);
        ck_assert_int_eq(lexer_next(&lx, &t, &err), -1);
        ck_assert_int_eq(err.loc.column, (int)length + 1);
        ck_assert_ptr_nonnull(strstr(err.message, "invalid character 0x01"));
    }
}
END_TEST

typedef struct number_case {
    const char *text;
    double value;
} number_case;

static const number_case good_numbers[] = {
    {"0", 0.0},          {"2", 2.0},       {"-8", -8.0},      {"+4", 4.0},         {"1.5", 1.5},
    {"0.1", 0.1},        {".5", 0.5},      {"5.", 5.0},       {"-.25", -0.25},     {"1e3", 1000.0},
    {"1E-3", 0.001},     {"2.5e+2", 250.0}, {"0.3", 0.3},     {"123456789012345678901234567890", 123456789012345678901234567890.0},
    {"1e300", 1e300},    {"3.14159265358979323846", 3.14159265358979323846}, {"1e-300", 1e-300},
    {"0000.000100", 1e-4}, {"9007199254740993", 9007199254740992.0},
    /* fractions read four digits at a time: 4, 5, 8 and 12 of them */
    {"0.1234", 0.1234},  {"-3.96708", -3.96708}, {"1.00000009", 1.00000009}, {".999999999999", .999999999999},
    /* around the 19 significant digits the mantissa holds */
    {"1000000000000000000", 1e18}, {"9999999999999999999", 9999999999999999999.0},
    {"12345678901234567890", 12345678901234567890.0}, {"0000000000000000000000123", 123.0},
    {"0.0000000000000000000000001234", 0.0000000000000000000000001234},
    {"1234567890123456789.5", 1234567890123456789.5}, {"0.1234567890123456789", 0.1234567890123456789},
    {"-0.000", -0.0}, {"4.00000", 4.0}, {"-3.96000", -3.96},
};

START_TEST(numbers_read_exactly)
{
    const number_case *c = &good_numbers[_i];
    token t;
    double v;
    const char *why;
    t.kind = TOKEN_WORD;
    t.text = c->text;
    t.length = strlen(c->text);
    ck_assert_msg(token_number(&t, &v, &why) == 0, "'%s' refused", c->text);
    ck_assert_msg(v == c->value, "'%s' read as %.17g, expected %.17g", c->text, v, c->value);
}
END_TEST

/* Random decimals of every length up to 22 digits, with and without a sign,
 * a point and an exponent, read as strtod reads them (correctly rounded;
 * the test runs in the C locale). */
START_TEST(numbers_match_strtod)
{
    draw d = {404, 0};
    char text[64];
    int i;
    for (i = 0; i < 50000; i++) {
        int digits = 1 + (int)(next_unit(&d) * 22), point = (int)(next_unit(&d) * (digits + 2)), k, n = 0;
        token t;
        double v, expected;
        const char *why;
        if (next_unit(&d) < 0.3)
            text[n++] = next_unit(&d) < 0.5 ? '-' : '+';
        for (k = 0; k < digits; k++) {
            if (k == point)
                text[n++] = '.';
            text[n++] = (char)('0' + (int)(next_unit(&d) * (k == 0 && next_unit(&d) < 0.3 ? 1 : 10)));
        }
        if (next_unit(&d) < 0.1)
            n += snprintf(text + n, sizeof text - (size_t)n, "e%d", (int)(next_unit(&d) * 40) - 20);
        text[n] = '\0';
        t.kind = TOKEN_WORD;
        t.text = text;
        t.length = (size_t)n;
        expected = strtod(text, NULL);
        ck_assert_msg(token_number(&t, &v, &why) == 0, "'%s' refused: %s", text, why);
        ck_assert_msg(v == expected && signbit(v) == signbit(expected), "'%s' read as %.17g, strtod %.17g", text, v,
                      expected);
    }
}
END_TEST

static const char *const bad_numbers[] = {"1e999", "-1e999", "1e-999", "nan", "inf", "-inf", "1.2.3", "1e",
                                          "--1",   "0x10",   "1,5",    "",    ".",   "e5",  "1e+",  "2#x",
                                          "12abc", "+",      "1 ",
                                          /* a non-digit next to '0' or '9' in a group of four */
                                          "1.12:4", "1.1/34", "0.999:", "0.0/00", "0.1234:", "0.12345/1"};

START_TEST(numbers_refused)
{
    token t;
    double v;
    const char *why = NULL;
    t.kind = TOKEN_WORD;
    t.text = bad_numbers[_i];
    t.length = strlen(bad_numbers[_i]);
    ck_assert_msg(token_number(&t, &v, &why) != 0, "'%s' accepted as %g", bad_numbers[_i], v);
    ck_assert_ptr_nonnull(why);
}
END_TEST

START_TEST(integers)
{
    token t;
    long v;
    const char *why;
    t.kind = TOKEN_WORD;
    t.text = "320";
    t.length = 3;
    ck_assert_int_eq(token_integer(&t, &v, &why), 0);
    ck_assert_int_eq(v, 320);
    t.text = "2147483647";
    t.length = 10;
    ck_assert_int_eq(token_integer(&t, &v, &why), 0);
    t.text = "2147483648";
    ck_assert_int_eq(token_integer(&t, &v, &why), -1);
    ck_assert_str_eq(why, "too large");
    t.text = "3.5";
    t.length = 3;
    ck_assert_int_eq(token_integer(&t, &v, &why), -1);
    ck_assert_str_eq(why, "not a whole number");
    t.text = "abc";
    ck_assert_int_eq(token_integer(&t, &v, &why), -1);
    ck_assert_str_eq(why, "not a number");
}
END_TEST

Suite *suite_lexer(void)
{
    Suite *s = suite_create("lexer");
    TCase *tc = tcase_create("lexer");
    tcase_add_test(tc, words_sections_and_end);
    tcase_add_test(tc, comments_of_4_13);
    tcase_add_test(tc, line_endings_and_tabs);
    tcase_add_test(tc, comment_only_and_empty);
    tcase_add_loop_test(tc, refused_bytes, 0, (int)(sizeof bad_inputs / sizeof bad_inputs[0]));
    tcase_add_test(tc, long_token_refused);
    tcase_add_test(tc, word_lengths);
    tcase_add_loop_test(tc, numbers_read_exactly, 0, (int)(sizeof good_numbers / sizeof good_numbers[0]));
    tcase_add_test(tc, numbers_match_strtod);
    tcase_add_loop_test(tc, numbers_refused, 0, (int)(sizeof bad_numbers / sizeof bad_numbers[0]));
    tcase_add_test(tc, integers);
    suite_add_tcase(s, tc);
    return s;
}

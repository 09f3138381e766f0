#include "parse/lexer.h"

#include <float.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void lexer_init(lexer *lx, const char *file, const char *source, size_t size)
{
    lx->source = source;
    lx->size = size;
    lx->position = 0;
    lx->line_start = 0;
    lx->line = 1;
    lx->file = file;
}

/* What each byte is to the tokenizer: one table lookup per byte. Bytes
 * that may not appear in a scene file at all are NUL and the control
 * characters other than white space; bytes >= 0x80 are allowed (UTF-8
 * comments and file names). A comment character starts a comment only at
 * the start of a word. */
enum char_class { CHAR_WORD, CHAR_COMMENT, CHAR_BLANK, CHAR_LINE_END, CHAR_FORBIDDEN };

static const unsigned char char_classes[256] = {
    [0x00] = CHAR_FORBIDDEN, [0x01] = CHAR_FORBIDDEN, [0x02] = CHAR_FORBIDDEN, [0x03] = CHAR_FORBIDDEN,
    [0x04] = CHAR_FORBIDDEN, [0x05] = CHAR_FORBIDDEN, [0x06] = CHAR_FORBIDDEN, [0x07] = CHAR_FORBIDDEN,
    [0x08] = CHAR_FORBIDDEN, ['\t'] = CHAR_BLANK,      ['\n'] = CHAR_LINE_END,  ['\v'] = CHAR_BLANK,
    ['\f'] = CHAR_BLANK,      ['\r'] = CHAR_LINE_END,  [0x0e] = CHAR_FORBIDDEN, [0x0f] = CHAR_FORBIDDEN,
    [0x10] = CHAR_FORBIDDEN, [0x11] = CHAR_FORBIDDEN, [0x12] = CHAR_FORBIDDEN, [0x13] = CHAR_FORBIDDEN,
    [0x14] = CHAR_FORBIDDEN, [0x15] = CHAR_FORBIDDEN, [0x16] = CHAR_FORBIDDEN, [0x17] = CHAR_FORBIDDEN,
    [0x18] = CHAR_FORBIDDEN, [0x19] = CHAR_FORBIDDEN, [0x1a] = CHAR_FORBIDDEN, [0x1b] = CHAR_FORBIDDEN,
    [0x1c] = CHAR_FORBIDDEN, [0x1d] = CHAR_FORBIDDEN, [0x1e] = CHAR_FORBIDDEN, [0x1f] = CHAR_FORBIDDEN,
    [' '] = CHAR_BLANK,      ['#'] = CHAR_COMMENT,    [';'] = CHAR_COMMENT,    ['*'] = CHAR_COMMENT,
    [0x7f] = CHAR_FORBIDDEN};

static srcloc lexer_location(const lexer *lx, size_t position)
{
    return srcloc_make(lx->file, lx->line, (int)(position - lx->line_start) + 1);
}

static srcloc lexer_here(const lexer *lx) { return lexer_location(lx, lx->position); }

/* Moves past a line end: "\n", "\r\n" and a lone "\r" each end a line. */
static void lexer_end_line(lexer *lx)
{
    char c = lx->source[lx->position++];
    if (c == '\r' && lx->position < lx->size && lx->source[lx->position] == '\n')
        return; /* the '\r' of "\r\n" is in the line; the '\n' ends it */
    lx->line++;
    lx->line_start = lx->position; /* a line starts at column 1 */
}

static int forbidden_byte(lexer *lx, rl_error *err)
{
    unsigned char c = (unsigned char)lx->source[lx->position];
    if (c == 0)
        rl_error_set(err, lexer_here(lx), "NUL byte in the scene file (is this a binary file?)");
    else
        rl_error_set(err, lexer_here(lx), "invalid character 0x%02x in the scene file", c);
    return -1;
}

/* 4.13: a comment runs from its identifier to the end of the line; any
 * byte but NUL may be in it. */
static int skip_comment(lexer *lx, rl_error *err)
{
    size_t i = lx->position;
    while (i < lx->size && lx->source[i] != '\n' && lx->source[i] != '\r' && lx->source[i] != '\0')
        i++;
    lx->position = i;
    if (i < lx->size && lx->source[i] == '\0')
        return forbidden_byte(lx, err);
    return 0;
}

/* White space and comments before the next token: returns 0 with the
 * position at the token (or the end), or -1. A run of blanks is skipped in
 * one loop. */
static int skip_blanks(lexer *lx, rl_error *err)
{
    const char *source = lx->source;
    const size_t size = lx->size;
    for (;;) {
        size_t i = lx->position;
        int class;
        while (i < size && char_classes[(unsigned char)source[i]] == CHAR_BLANK)
            i++;
        lx->position = i;
        if (i >= size)
            return 0;
        class = char_classes[(unsigned char)source[i]];
        if (class == CHAR_WORD)
            return 0;
        if (class == CHAR_LINE_END)
            lexer_end_line(lx);
        else if (class == CHAR_COMMENT) {
            if (skip_comment(lx, err) != 0)
                return -1;
        } else {
            return forbidden_byte(lx, err);
        }
    }
}

/* A word runs to white space; comment characters inside it are part of it. */
static int is_word_byte(char c) { return char_classes[(unsigned char)c] <= CHAR_COMMENT; }

/* Where the word from source[i] ends, looking no further than limit: eight
 * bytes a step while eight remain, so that the bound is checked once for
 * eight bytes. */
static size_t word_end(const char *source, size_t i, size_t limit)
{
    while (limit - i >= 8) {
        int k;
        for (k = 0; k < 8; k++)
            if (!is_word_byte(source[i + (size_t)k]))
                return i + (size_t)k;
        i += 8;
    }
    while (i < limit && is_word_byte(source[i]))
        i++;
    return i;
}

int lexer_next(lexer *lx, token *out, rl_error *err)
{
    const char *source = lx->source;
    const size_t size = lx->size;
    size_t start = lx->position, i;
    /* A word most often starts right after the blank that ended the last
     * one (consumed with it): then there is nothing to skip. */
    if ((start >= size || char_classes[(unsigned char)source[start]] != CHAR_WORD) && skip_blanks(lx, err) != 0)
        return -1;
    start = lx->position;
    out->loc = lexer_location(lx, start);
    if (start >= size) {
        out->kind = TOKEN_EOF;
        out->text = source + size;
        out->length = 0;
        return 0;
    }
    /* One byte past the longest word is looked at, no further. */
    i = word_end(source, start, size - start > LEXER_MAX_TOKEN ? start + LEXER_MAX_TOKEN + 1 : size);
    if (i - start > LEXER_MAX_TOKEN) {
        rl_error_set(err, out->loc, "word longer than %d characters", LEXER_MAX_TOKEN);
        return -1;
    }
    lx->position = i;
    if (i < size) {
        int class = char_classes[(unsigned char)source[i]];
        if (class == CHAR_FORBIDDEN)
            return forbidden_byte(lx, err);
        if (class == CHAR_BLANK)
            lx->position = i + 1; /* the blank after the word, while its class is at hand */
    }
    out->text = source + start;
    out->length = i - start;
    if (out->text[0] == ':' && token_is(out, ":end"))
        out->kind = TOKEN_END;
    else if (out->length > 1 && out->text[out->length - 1] == ':')
        out->kind = TOKEN_SECTION;
    else
        out->kind = TOKEN_WORD;
    return 0;
}

static char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c; }

int token_is(const token *t, const char *keyword)
{
    const char *text = t->text;
    size_t i, n = t->length;
    for (i = 0; i < n; i++) {
        char c = ascii_lower(text[i]);
        /* a keyword's NUL ends the comparison even when the text has one */
        if (c != keyword[i] || c == '\0')
            return 0;
    }
    return keyword[n] == '\0';
}

void token_quote(const token *t, char *buffer, size_t size)
{
    size_t n = t->length, i;
    const size_t shown = 60;
    if (size == 0)
        return;
    if (t->kind == TOKEN_EOF) {
        snprintf(buffer, size, "end of file");
        return;
    }
    if (n > shown)
        n = shown;
    if (n > size - 4)
        n = size - 4;
    for (i = 0; i < n; i++) {
        unsigned char c = (unsigned char)t->text[i];
        buffer[i] = c < 0x20 || c == 0x7f ? '?' : (char)c;
    }
    if (t->length > n && n >= 3)
        memcpy(buffer + n - 3, "...", 3);
    buffer[n] = '\0';
}

/* ---- numbers ---- */

typedef struct decimal {
    int negative;
    uint64_t mantissa;  /* the first significant digits */
    int digit_count;    /* significant digits in mantissa */
    int truncated;      /* more significant digits followed */
    long exponent;      /* value = mantissa * 10^exponent */
} decimal;

/* Significant digits gathered into a mantissa: at most 19 (they fit in 64
 * bits); leading zeros are not significant. */
typedef struct digit_sink {
    uint64_t mantissa;
    int count, truncated;
} digit_sink;

/* Reads the digits from s[i]; returns the index after them. Each digit is
 * counted in *digits; *exponent goes up by one for each integer digit that
 * does not fit and down by one for each fraction digit that does (or is a
 * leading zero). The mantissa takes a digit while it has fewer than 19
 * significant ones, that is while it is below 10^18. */
static size_t scan_digits(const char *s, size_t i, size_t n, int fraction, digit_sink *sink, long *exponent,
                          int *digits)
{
    const char *p = s + i, *end = s + n;
    uint64_t mantissa = sink->mantissa;
    int count = sink->count;
    long moved = 0;
    for (; p < end; p++) {
        unsigned digit = (unsigned)(*p - '0');
        if (digit > 9u)
            break;
        if (mantissa < UINT64_C(1000000000000000000)) {
            mantissa = mantissa * 10 + digit;
            count += mantissa != 0; /* leading zeros are not significant */
            moved -= fraction;
        } else {
            sink->truncated = 1;
            moved += !fraction;
        }
    }
    sink->mantissa = mantissa;
    sink->count = count;
    *exponent += moved;
    *digits += (int)(p - (s + i));
    return (size_t)(p - s);
}

/* Syntax of 4.1's decimal numbers, read into a decimal. 0 when well formed. */
static int scan_decimal(const char *s, size_t n, decimal *d)
{
    size_t i = 0;
    int digits = 0;
    long exponent = 0;
    digit_sink sink = {0, 0, 0};
    d->negative = 0;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        d->negative = s[i++] == '-';
    i = scan_digits(s, i, n, 0, &sink, &exponent, &digits);
    if (i < n && s[i] == '.')
        i = scan_digits(s, i + 1, n, 1, &sink, &exponent, &digits);
    if (digits == 0)
        return -1;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        int exponent_negative = 0, exponent_digits = 0;
        long written = 0;
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            exponent_negative = s[i++] == '-';
        for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, exponent_digits++)
            if (written < 100000)
                written = written * 10 + (s[i] - '0');
        if (exponent_digits == 0)
            return -1;
        exponent += exponent_negative ? -written : written;
    }
    d->mantissa = sink.mantissa;
    d->digit_count = sink.count;
    d->truncated = sink.truncated;
    d->exponent = exponent;
    return i == n ? 0 : -1;
}

/* Exact powers of ten up to 1e22 are representable in a double. */
static const double exact_powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Clinger's fast path: a mantissa below 2^53 and a power of ten up to 1e22
 * are both exact, so one multiplication or division rounds correctly. */
static int convert_fast(const decimal *d, double *value)
{
    double m;
    /* Where arithmetic is carried in a wider format (x87: FLT_EVAL_METHOD
     * 2), the product would be rounded twice, so strtod does it all. */
    if (FLT_EVAL_METHOD != 0)
        return -1;
    if (d->truncated || d->mantissa > ((uint64_t)1 << 53) || d->exponent < -22 || d->exponent > 22)
        return -1;
    m = (double)d->mantissa;
    *value = d->exponent >= 0 ? m * exact_powers_of_ten[d->exponent] : m / exact_powers_of_ten[-d->exponent];
    return 0;
}

/* Everything else goes to strtod, which rounds correctly but reads the
 * decimal point of the program's locale (LC_NUMERIC). The token has 4.1's
 * syntax, checked by scan_decimal, so its one '.' is replaced by that
 * locale's decimal point: the number means the same in every locale. */
static int convert_with_strtod(const char *s, size_t n, double *value)
{
    char buffer[LEXER_MAX_TOKEN + 16];
    const char *point = localeconv()->decimal_point;
    size_t point_length = point && point[0] ? strlen(point) : 0;
    size_t i, out = 0;
    if (point_length == 0 || point_length > 8) {
        point = ".";
        point_length = 1;
    }
    if (n > LEXER_MAX_TOKEN)
        return -1;
    for (i = 0; i < n; i++) {
        if (s[i] == '.') {
            memcpy(buffer + out, point, point_length);
            out += point_length;
        } else {
            buffer[out++] = s[i];
        }
    }
    buffer[out] = '\0';
    *value = strtod(buffer, NULL);
    return 0;
}

/* Four digits read at once (Lemire, "Number Parsing at a Gigabyte per
 * Second", 2021, 6: eight there, four here): 1 and their value in *value
 * when p[0..3] are all digits, else 0. The bytes are assembled in text
 * order, so the arithmetic is the same on every byte order: p[0] is the
 * low byte. A byte is a digit when its high nibble is 3 and stays 3 after
 * adding 6; no carry crosses from a byte that passes into the next. */
static int four_digits(const char *p, uint32_t *value)
{
    uint32_t v = (uint32_t)(unsigned char)p[0] | (uint32_t)(unsigned char)p[1] << 8 |
                 (uint32_t)(unsigned char)p[2] << 16 | (uint32_t)(unsigned char)p[3] << 24;
    if (((v & 0xf0f0f0f0u) | (((v + 0x06060606u) & 0xf0f0f0f0u) >> 4)) != 0x33333333u)
        return 0;
    v -= 0x30303030u;
    v = v * 10 + (v >> 8); /* bytes 0 and 2: 10 * p[0] + p[1], 10 * p[2] + p[3] */
    *value = (v & 0xffu) * 100 + ((v >> 16) & 0xffu);
    return 1;
}

/* The numbers scene files are mostly made of, [+-] digits [. digits] with
 * at most 18 digits in all, read in one pass: the same value as the general
 * path below (the digits are the mantissa, the fraction digits the negative
 * exponent, and Clinger's fast path applies). Returns -1 for anything else,
 * which the general path then reads or refuses. */
static int number_fast(const char *s, size_t n, double *value)
{
    const char *p = s, *end = s + n, *digits_start;
    uint64_t mantissa = 0;
    int negative = 0, fraction = 0, digits;
    double v;
    if (FLT_EVAL_METHOD != 0)
        return -1;
    if (p < end && (*p == '+' || *p == '-'))
        negative = *p++ == '-';
    for (digits_start = p; p < end && (unsigned)(*p - '0') <= 9u; p++)
        mantissa = mantissa * 10 + (unsigned)(*p - '0');
    digits = (int)(p - digits_start);
    if (p < end && *p == '.') {
        uint32_t four;
        for (digits_start = ++p; end - p >= 4 && four_digits(p, &four); p += 4)
            mantissa = mantissa * 10000 + four; /* wraps only beyond 18 digits, refused below */
        for (; p < end && (unsigned)(*p - '0') <= 9u; p++)
            mantissa = mantissa * 10 + (unsigned)(*p - '0');
        fraction = (int)(p - digits_start);
    }
    /* 1 to 18 digits (so fraction <= 18 and the power of ten is exact);
     * a zero mantissa gives +0.0 and, negated, -0.0 */
    if (p != end || (unsigned)(digits + fraction - 1) > 17u || mantissa > ((uint64_t)1 << 53))
        return -1;
    v = (double)mantissa / exact_powers_of_ten[fraction];
    *value = negative ? -v : v;
    return 0;
}

/* Out of line where the compiler allows it: inlined, its registers would
 * be saved and restored for every number, most of which the fast path
 * reads. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int number_general(const token *t, double *value, const char **why)
{
    decimal d;
    double v;
    if (t->kind != TOKEN_WORD || scan_decimal(t->text, t->length, &d) != 0) {
        *why = "not a number";
        return -1;
    }
    if (d.mantissa == 0) {
        *value = d.negative ? -0.0 : 0.0;
        return 0;
    }
    if (d.exponent + d.digit_count > 310) {
        *why = "too large (out of the range of double precision)";
        return -1;
    }
    if (d.exponent + d.digit_count < -306) {
        *why = "too close to zero (out of the range of double precision)";
        return -1;
    }
    if (convert_fast(&d, &v) != 0 && convert_with_strtod(t->text, t->length, &v) != 0) {
        *why = "not a number";
        return -1;
    }
    v = fabs(v);
    if (!isfinite(v)) {
        *why = "too large (out of the range of double precision)";
        return -1;
    }
    if (v < DBL_MIN) {
        *why = "too close to zero (out of the range of double precision)";
        return -1;
    }
    *value = d.negative ? -v : v;
    return 0;
}

int token_number(const token *t, double *value, const char **why)
{
    if (t->kind == TOKEN_WORD && number_fast(t->text, t->length, value) == 0)
        return 0;
    return number_general(t, value, why);
}

int token_integer(const token *t, long *value, const char **why)
{
    size_t i = 0;
    int negative = 0;
    long v = 0;
    if (t->kind != TOKEN_WORD || t->length == 0) {
        *why = "not a whole number";
        return -1;
    }
    if (t->text[0] == '+' || t->text[0] == '-')
        negative = t->text[i++] == '-';
    if (i == t->length) {
        *why = "not a whole number";
        return -1;
    }
    for (; i < t->length; i++) {
        char c = t->text[i];
        if (c < '0' || c > '9') {
            double ignored;
            *why = token_number(t, &ignored, why) == 0 ? "not a whole number" : "not a number";
            return -1;
        }
        if (v > (INT_MAX - (c - '0')) / 10) {
            *why = "too large";
            return -1;
        }
        v = v * 10 + (c - '0');
    }
    *value = negative ? -v : v;
    return 0;
}

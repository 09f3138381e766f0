/* The tokenizer of the scene language (4.1, 4.13). Tokens are words
 * separated by white space; a word ending in ':' opens a section, ':end'
 * closes one, and a word starting with '#', ';' or '*' begins a comment that
 * runs to the end of the line. Keywords are compared without regard to case.
 * Tokens point into the source text, so nothing is copied. */
#ifndef RAYLAB_PARSE_LEXER_H
#define RAYLAB_PARSE_LEXER_H

#include <stddef.h>

#include "raylab/error.h"

/* The longest word accepted (a file name, a number, a keyword). */
#define LEXER_MAX_TOKEN 4096

typedef enum token_kind {
    TOKEN_EOF,
    TOKEN_WORD,    /* a keyword, a number or a file name */
    TOKEN_SECTION, /* a word ending in ':' ("Sphere:", "texture:") */
    TOKEN_END      /* ":end" in any case */
} token_kind;

typedef struct token {
    token_kind kind;
    const char *text; /* into the source; not NUL-terminated */
    size_t length;
    srcloc loc;
} token;

typedef struct lexer {
    const char *source;
    size_t size, position;
    size_t line_start; /* where the line of source[position] starts */
    int line;          /* of source[position]; columns count bytes from 1 at line_start */
    const char *file;
} lexer;

void lexer_init(lexer *lx, const char *file, const char *source, size_t size);

/* The next token. Returns 0, or -1 with err filled (a NUL byte, a control
 * character, a token longer than LEXER_MAX_TOKEN). */
int lexer_next(lexer *lx, token *out, rl_error *err);

/* Does the token's text equal the lower-case keyword, ignoring case? */
int token_is(const token *t, const char *keyword);

/* Copies the token's text, NUL-terminated and cut to fit, for messages. */
void token_quote(const token *t, char *buffer, size_t size);

/* Numbers as 4.1 writes them: [+-] digits [. digits] [e [+-] digits], or
 * starting with '.'. Converted without the C locale, so a comma-decimal
 * locale cannot change them. Returns 0, or -1 with a reason in `why` (not a
 * number, out of range). */
int token_number(const token *t, double *value, const char **why);

/* A whole number in int range (no fraction, no exponent). */
int token_integer(const token *t, long *value, const char **why);

#endif

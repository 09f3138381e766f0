/* What the three parts of the parser share: the parser state, the four
 * checking helpers of Lua's parser (test-and-skip, check, check-and-skip,
 * check-match), and readers for numbers, vectors and colours.
 *
 * Errors longjmp back to scene_parse_text, so every allocation is handed to
 * the scene (which frees it) the moment it is made. */
#ifndef RAYLAB_PARSE_INTERNAL_H
#define RAYLAB_PARSE_INTERNAL_H

#include <setjmp.h>

#include "parse/lexer.h"
#include "raylab/parser.h"
#include "raylab/scene.h"

typedef struct parser {
    lexer lx;
    token tok; /* the current token: one token of look-ahead */
    scene *scene;
    rl_error *err;
    rl_diagnostics *diag;
    jmp_buf on_error;
    int depth;                 /* sections open now */
    const texture *deftexture; /* 4.5: the texture of objects that name none */
    xform deftransform;        /* 4.7: applied to every following object */
} parser;

/* A keyword table: the words a section accepts, for dispatch and messages. */
typedef struct keyword_list {
    const char *section;          /* "Sphere" */
    const char *const *keywords;  /* NULL-terminated, lower case */
} keyword_list;

/* ---- errors ---- */
void parse_error(parser *p, srcloc loc, const char *format, ...) RL_PRINTF(3, 4);
void parse_out_of_memory(parser *p);
/* "unknown keyword 'raduis' in Sphere: expected centre, radius, ..." */
void parse_error_unknown(parser *p, const keyword_list *list, const char *extra);
void parse_warn(parser *p, srcloc loc, const char *format, ...) RL_PRINTF(3, 4);

/* ---- tokens ---- */
void parse_next(parser *p);
/* test-and-skip: consumes the current token when it is the keyword. */
int parse_test_next(parser *p, const char *keyword);
/* check-match: the current token must be ':end' closing `opener`; consumes it. */
void parse_check_end(parser *p, const token *opener);
/* Index of the current token in a keyword list, or -1. */
int parse_keyword_index(const parser *p, const keyword_list *list);
/* Enter/leave a section, with the nesting cap. */
void parse_enter(parser *p, const token *opener);
void parse_leave(parser *p);

/* ---- values ---- */
void parse_format_number(double value, char *buffer, size_t size);
double parse_number(parser *p, const char *what);
double parse_number_in(parser *p, const char *what, double lo, double hi);
double parse_positive(parser *p, const char *what);     /* > 0 */
double parse_non_negative(parser *p, const char *what); /* >= 0 */
long parse_integer_in(parser *p, const char *what, long lo, long hi);
vec3 parse_vec3(parser *p, const char *what);
vec3 parse_positive_vec3(parser *p, const char *what);   /* each > 0 */
vec3 parse_nonzero_vec3(parser *p, const char *what);    /* not all 0 */
rgb parse_color(parser *p, const char *what);            /* each 0..1 */
/* The same for the entry-th of `entries` values (colormap entries): the
 * message names "<what> <entry> of <entries>". */
double parse_counted_number_in(parser *p, const char *what, long entry, long entries, double lo, double hi);
rgb parse_counted_color(parser *p, const char *what, long entry, long entries);
/* A file name: the next word exactly as written (case kept). */
const char *parse_file_name(parser *p, const char *what);

/* ---- the words of each part's tables (words.c gathers them) ---- */
/* Visits each word of a NULL-terminated table: a word ending in ':' as a
 * section, any other as `kind`. */
void parse_visit_words(scene_word_visitor visit, void *user, const char *const *words, scene_word_kind kind);
void parse_scene_words(scene_word_visitor visit, void *user);   /* parser.c */
void parse_object_words(scene_word_visitor visit, void *user);  /* parse_object.c */
void parse_texture_words(scene_word_visitor visit, void *user); /* parse_texture.c */

/* ---- the parts ---- */
/* objects: a shape or Csg section (the current token is its opener). */
object *parse_object_section(parser *p, int in_csg);
int parse_is_object_section(const token *t);
/* textures */
texture *parse_texture_section(parser *p, const texture *base);
void parse_texture_item(parser *p, texture *t, const keyword_list *list);
texture *parse_new_texture(parser *p, const texture *base, srcloc loc);
/* transforms: object form (scale, move, rotate, none) into an xform; the
 * flags report a `none` (the sequence so far was cleared). */
void parse_object_transform_section(parser *p, xform *xf, int *cleared);
void parse_texture_transform_section(parser *p, warp *w);

#endif

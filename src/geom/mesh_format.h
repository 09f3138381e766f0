/* What the mesh readers (mesh_stl.c, mesh_obj.c, mesh_ply.c) share behind
 * mesh_reader.h: the reader state with its byte source, the text
 * tokenizer, little- and big-endian fields, and located errors. Private to
 * src/geom. */
#ifndef RAYLAB_GEOM_MESH_FORMAT_H
#define RAYLAB_GEOM_MESH_FORMAT_H

#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "geom/mesh_reader.h"
#include "raylab/vec3.h"

/* Binary fields are assembled from bytes into an integer and copied into
 * a float or double of the same width, which is right on every host
 * whose floating point is IEEE 754 (big-endian ones included). */
typedef char mesh_float_is_binary32[(FLT_RADIX == 2 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128 &&
                                     sizeof(float) == 4) ? 1 : -1];
typedef char mesh_double_is_binary64[(DBL_MANT_DIG == 53 && DBL_MAX_EXP == 1024 && sizeof(double) == 8) ? 1 : -1];

/* The window of a file source; the most a binary reader asks for at once. */
#define MESH_BUFFER_SIZE 65536
/* The longest word of a text format (keywords, numbers, indices). */
#define MESH_TOKEN_MAX 255

typedef struct mesh_reader {
    /* the byte source: a memory block, or a file read through a window */
    FILE *file;
    unsigned char *buffer;           /* file sources: the window */
    const unsigned char *next, *end; /* the unread bytes of the window */
    unsigned long long size;         /* of the whole input */
    unsigned long long window_end;   /* input offset of `end` */
    int io_error;                    /* errno of a failed read, or 0 */

    const char *name; /* for messages; outlives the error */
    object *list;
    rl_diagnostics *diag;
    rl_error *err;
    long triangles; /* added so far */

    /* text formats */
    int line, column;  /* of the next byte; columns count bytes from 1 */
    char comment;      /* a word starting with it runs to the end of the line ('#' in OBJ), or 0 */
    int continuation;  /* a backslash at the end of a line joins the next (OBJ) */
    char token[MESH_TOKEN_MAX + 1];
    int token_length, token_line, token_column;
} mesh_reader;

/* One entry per format. read() appends the triangles through
 * trianglelist_vertex and trianglelist_add_indexed (or mesh_add_triangle),
 * counting them in r->triangles; it returns 0, or -1 after one of the
 * error functions below. */
typedef struct mesh_format_ops {
    mesh_format format;
    const char *keyword; /* "stl" */
    const char *title;   /* "STL" */
    int (*read)(mesh_reader *r);
} mesh_format_ops;

extern const mesh_format_ops mesh_stl_ops;
extern const mesh_format_ops mesh_obj_ops;
extern const mesh_format_ops mesh_ply_ops;

/* ---- the byte source ---- */

/* Refills the window so that at least `wanted` bytes are unread (wanted <=
 * MESH_BUFFER_SIZE); 0, or -1 when the input ends first. */
int mesh_refill(mesh_reader *r, size_t wanted);

/* Where the next byte is in the input, and how many follow. */
static inline unsigned long long mesh_offset(const mesh_reader *r)
{
    return r->window_end - (unsigned long long)(r->end - r->next);
}
static inline unsigned long long mesh_remaining(const mesh_reader *r) { return r->size - mesh_offset(r); }

/* The next n bytes (n <= MESH_BUFFER_SIZE), consumed; NULL when fewer are
 * left (then nothing is consumed). */
static inline const unsigned char *mesh_bytes(mesh_reader *r, size_t n)
{
    const unsigned char *p;
    if ((size_t)(r->end - r->next) < n && mesh_refill(r, n) != 0)
        return NULL;
    p = r->next;
    r->next += n;
    return p;
}

/* The next byte without consuming it, or -1 at the end. */
static inline int mesh_peek(mesh_reader *r)
{
    if (r->next == r->end && mesh_refill(r, 1) != 0)
        return -1;
    return *r->next;
}

/* ---- binary fields ---- */

static inline uint32_t mesh_u32_le(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static inline uint32_t mesh_u32_be(const unsigned char *p)
{
    return (uint32_t)p[3] | (uint32_t)p[2] << 8 | (uint32_t)p[1] << 16 | (uint32_t)p[0] << 24;
}
static inline float mesh_float_from_bits(uint32_t bits)
{
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}
static inline double mesh_double_from_bits(uint64_t bits)
{
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

/* ---- text ---- */

/* The next word into r->token. within_line: stop at the end of the line
 * (which is not consumed). Returns 1 for a word, 0 when there is none
 * (the end of the line, or of the file), -1 on an error (a control
 * character, a word longer than MESH_TOKEN_MAX). */
int mesh_token(mesh_reader *r, int within_line);
/* Consumes the rest of the line and its line break; 0, or -1 with an error
 * at a byte that is not text. */
int mesh_skip_line(mesh_reader *r);
/* Does the word equal the lower-case keyword, ignoring case? */
int mesh_token_is(const mesh_reader *r, const char *keyword);
/* The word as a number, in the scene language's syntax and conversion
 * (4.1; no locale): 0, or -1 with "expected a number for WHAT" at the word. */
int mesh_token_number(mesh_reader *r, double *value, const char *what);
/* The word as a number without reporting: 0, or -1 with the reason. */
int mesh_token_value(const mesh_reader *r, double *value, const char **why);
/* The next word of the line as a number: as above, and "... but the line
 * ends" when there is none. */
int mesh_next_number(mesh_reader *r, double *value, const char *what);

/* ---- errors and warnings: each error function returns -1 ---- */

int mesh_error_at_token(mesh_reader *r, const char *format, ...) RL_PRINTF(2, 3);
int mesh_error_at_line(mesh_reader *r, int line, int column, const char *format, ...) RL_PRINTF(4, 5);
/* "at byte N: ..." for the binary formats. */
int mesh_error_at_offset(mesh_reader *r, unsigned long long offset, const char *format, ...) RL_PRINTF(3, 4);
/* The whole file ("the STL file holds no triangles"). */
int mesh_error_in_file(mesh_reader *r, const char *format, ...) RL_PRINTF(2, 3);
/* The input ended (or could not be read) where `offset` needed `what`. */
int mesh_error_truncated(mesh_reader *r, unsigned long long offset, const char *what);
void mesh_warn(mesh_reader *r, srcloc loc, const char *format, ...) RL_PRINTF(3, 4);

/* ---- the mesh ---- */

/* The error when the list takes no more: out of memory, or past its caps. */
int mesh_error_cannot_add(mesh_reader *r);
/* trianglelist_vertex, with an error when it fails (out of memory or too
 * many vertices); -1 then. */
long mesh_vertex(mesh_reader *r, vec3 position, const vec3 *normal);
/* A triangle of three vertices of the list, counted; 0, or -1 with an
 * error. */
int mesh_add_triangle(mesh_reader *r, long a, long b, long c);
/* A polygon's corners, fanned into triangles as they come: (c0 c1 c2),
 * (c0 c2 c3), ... */
typedef struct mesh_fan {
    long first, previous;
    long corners;
} mesh_fan;

static inline void mesh_fan_start(mesh_fan *fan) { fan->first = fan->previous = -1, fan->corners = 0; }
/* Adds a corner (a vertex of the list); 0, or -1 with an error. */
int mesh_fan_add(mesh_reader *r, mesh_fan *fan, long vertex);

/* What a value that is not finite is, for messages: "not a number (NaN)",
 * "infinite". */
const char *mesh_not_finite(double value);

#endif

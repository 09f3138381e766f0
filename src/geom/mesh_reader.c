/* What the mesh readers share: opening the file (found by the scene's
 * rule, scene_find_file), a byte source read through a 64 KiB window (so
 * a 50 MB file is never held whole), the text tokenizer with lines and
 * columns, numbers converted exactly as the scene language's (4.1, no
 * locale), and errors located in the mesh file. */
#include "geom/mesh_format.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>

#include "geom/trianglelist.h"
#include "parse/lexer.h"
#include "platform/platform.h"

static const mesh_format_ops *const mesh_formats[MESH_FORMAT_COUNT] = {&mesh_stl_ops, &mesh_obj_ops, &mesh_ply_ops};

const char *mesh_format_keyword(mesh_format format) { return mesh_formats[format]->keyword; }
const char *mesh_format_title(mesh_format format) { return mesh_formats[format]->title; }

/* ---- the byte source ---- */

int mesh_refill(mesh_reader *r, size_t wanted)
{
    size_t kept = (size_t)(r->end - r->next), got;
    if (!r->file || wanted > MESH_BUFFER_SIZE)
        return -1; /* a memory source is one window: nothing more to read */
    memmove(r->buffer, r->next, kept);
    got = fread(r->buffer + kept, 1, MESH_BUFFER_SIZE - kept, r->file);
    if (got < MESH_BUFFER_SIZE - kept && ferror(r->file) && !r->io_error)
        r->io_error = errno ? errno : EIO;
    r->next = r->buffer;
    r->end = r->buffer + kept + got;
    r->window_end += got;
    if (r->window_end > r->size)
        r->size = r->window_end; /* the file grew while being read */
    return kept + got >= wanted ? 0 : -1;
}

/* ---- errors ---- */

static int error_at(mesh_reader *r, srcloc loc, const char *prefix, const char *format, va_list args)
{
    char message[RL_MESSAGE_MAX];
    vsnprintf(message, sizeof message, format, args);
    rl_error_set(r->err, loc, "%s%s", prefix, message);
    return -1;
}

int mesh_error_at_token(mesh_reader *r, const char *format, ...)
{
    va_list args;
    int status;
    va_start(args, format);
    status = error_at(r, srcloc_make(r->name, r->token_line, r->token_column), "", format, args);
    va_end(args);
    return status;
}

int mesh_error_at_line(mesh_reader *r, int line, int column, const char *format, ...)
{
    va_list args;
    int status;
    va_start(args, format);
    status = error_at(r, srcloc_make(r->name, line, column), "", format, args);
    va_end(args);
    return status;
}

int mesh_error_at_offset(mesh_reader *r, unsigned long long offset, const char *format, ...)
{
    char prefix[48];
    va_list args;
    int status;
    snprintf(prefix, sizeof prefix, "at byte %llu: ", offset);
    va_start(args, format);
    status = error_at(r, srcloc_file(r->name), prefix, format, args);
    va_end(args);
    return status;
}

int mesh_error_in_file(mesh_reader *r, const char *format, ...)
{
    va_list args;
    int status;
    va_start(args, format);
    status = error_at(r, srcloc_file(r->name), "", format, args);
    va_end(args);
    return status;
}

int mesh_error_truncated(mesh_reader *r, unsigned long long offset, const char *what)
{
    if (r->io_error)
        return mesh_error_at_offset(r, offset, "cannot read %s: %s", what, strerror(r->io_error));
    return mesh_error_at_offset(r, offset, "the file is truncated: it ends before %s", what);
}

void mesh_warn(mesh_reader *r, srcloc loc, const char *format, ...)
{
    char message[RL_MESSAGE_MAX];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    rl_warn(r->diag, loc, "%s", message);
}

const char *mesh_not_finite(double value) { return isnan(value) ? "not a number (NaN)" : "infinite"; }

/* ---- text ---- */

static int text_byte(mesh_reader *r)
{
    int c = mesh_peek(r);
    if (c < 0)
        return -1;
    r->next++;
    if (c == '\n') {
        r->line++;
        r->column = 1;
    } else {
        r->column++;
    }
    return c;
}

static int is_blank(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/* Bytes below 32 other than white space do not occur in text (a NUL is
 * the usual sign of a binary file read as text). */
static int is_control(int c) { return (c < 32 && !is_blank(c) && c != '\n') || c == 127; }

/* Consumes the bytes up to the end of the line (not its line break); 0, or
 * -1 with an error at a byte that is not text. */
static int skip_to_line_end(mesh_reader *r)
{
    int c;
    while ((c = mesh_peek(r)) >= 0 && c != '\n') {
        if (is_control(c))
            return mesh_error_at_line(r, r->line, r->column, "byte 0x%02x is not text (is this a binary file?)", c);
        text_byte(r);
    }
    return 0;
}

int mesh_skip_line(mesh_reader *r)
{
    if (skip_to_line_end(r) != 0)
        return -1;
    text_byte(r); /* the line break, if any */
    return 0;
}

/* A backslash followed by the end of the line (OBJ's continuation). */
static int at_continuation(mesh_reader *r)
{
    size_t left;
    if (mesh_peek(r) != '\\')
        return 0;
    if ((size_t)(r->end - r->next) < 3)
        mesh_refill(r, 3); /* may fail near the end: then fewer are left */
    left = (size_t)(r->end - r->next);
    return (left >= 2 && r->next[1] == '\n') || (left >= 3 && r->next[1] == '\r' && r->next[2] == '\n');
}

/* Skips blanks (and line breaks unless within_line); returns the next byte,
 * -1 at the end (or at the end of the line, within_line), or -2 after an
 * error. */
static int skip_blanks(mesh_reader *r, int within_line)
{
    for (;;) {
        int c = mesh_peek(r);
        if (c < 0 || (c == '\n' && within_line))
            return -1;
        if (r->continuation && at_continuation(r)) {
            text_byte(r); /* the backslash; then the line break */
            if (mesh_skip_line(r) != 0)
                return -2;
            continue;
        }
        if (c == r->comment && c != 0) {
            if (skip_to_line_end(r) != 0)
                return -2;
            if (within_line)
                return -1;
            continue;
        }
        if (!is_blank(c) && c != '\n')
            return c;
        text_byte(r);
    }
}

int mesh_token(mesh_reader *r, int within_line)
{
    int c = skip_blanks(r, within_line);
    r->token_length = 0;
    r->token[0] = '\0';
    r->token_line = r->line;
    r->token_column = r->column;
    if (c == -2)
        return -1;
    if (c < 0)
        return 0;
    while ((c = mesh_peek(r)) >= 0 && !is_blank(c) && c != '\n') {
        if (is_control(c))
            return mesh_error_at_line(r, r->line, r->column, "byte 0x%02x is not text (is this a binary file?)", c);
        if (r->token_length == MESH_TOKEN_MAX)
            return mesh_error_at_token(r, "a word longer than %d characters", MESH_TOKEN_MAX);
        r->token[r->token_length++] = (char)c;
        text_byte(r);
    }
    r->token[r->token_length] = '\0';
    return 1;
}

int mesh_token_is(const mesh_reader *r, const char *keyword)
{
    int i;
    for (i = 0; i < r->token_length; i++) {
        char c = r->token[i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != keyword[i])
            return 0;
    }
    return keyword[i] == '\0';
}

int mesh_token_value(const mesh_reader *r, double *value, const char **why)
{
    token t;
    t.kind = TOKEN_WORD;
    t.text = r->token;
    t.length = (size_t)r->token_length;
    t.loc = srcloc_make(r->name, r->token_line, r->token_column);
    return token_number(&t, value, why);
}

int mesh_token_number(mesh_reader *r, double *value, const char *what)
{
    const char *why;
    if (mesh_token_value(r, value, &why) != 0)
        return mesh_error_at_token(r, "expected a number for %s but found '%s': %s", what, r->token, why);
    return 0;
}

int mesh_next_number(mesh_reader *r, double *value, const char *what)
{
    int status = mesh_token(r, 1);
    if (status < 0)
        return -1;
    if (status == 0)
        return mesh_error_at_line(r, r->line, r->column, "expected a number for %s but the line ends", what);
    return mesh_token_number(r, value, what);
}

/* ---- the mesh ---- */

int mesh_error_cannot_add(mesh_reader *r)
{
    if (trianglelist_vertex_count(r->list) >= TRIANGLELIST_MAX_VERTICES ||
        trianglelist_count(r->list) >= TRIANGLELIST_MAX_TRIANGLES)
        return mesh_error_in_file(r, "more than %d triangles or vertices in one Trianglelist", TRIANGLELIST_MAX_TRIANGLES);
    return mesh_error_in_file(r, "out of memory after %ld triangles", r->triangles);
}

long mesh_vertex(mesh_reader *r, vec3 position, const vec3 *normal)
{
    long index = trianglelist_vertex(r->list, position, normal);
    if (index < 0)
        mesh_error_cannot_add(r);
    return index;
}

int mesh_add_triangle(mesh_reader *r, long a, long b, long c)
{
    if (trianglelist_add_indexed(r->list, a, b, c) != 0)
        return mesh_error_cannot_add(r);
    r->triangles++;
    return 0;
}

int mesh_fan_add(mesh_reader *r, mesh_fan *fan, long vertex)
{
    if (fan->corners == 0)
        fan->first = vertex;
    else if (fan->corners >= 2 && mesh_add_triangle(r, fan->first, fan->previous, vertex) != 0)
        return -1;
    fan->previous = vertex;
    fan->corners++;
    return 0;
}

/* ---- reading a file ---- */

static int read_with(mesh_reader *r, mesh_format format, long *triangles)
{
    const mesh_format_ops *ops = mesh_formats[format];
    r->line = r->column = 1;
    if (ops->read(r) != 0)
        return -1;
    if (r->triangles == 0)
        return mesh_error_in_file(r, "the %s file holds no triangles", ops->title);
    if (triangles)
        *triangles = r->triangles;
    return 0;
}

static void reader_init(mesh_reader *r, object *list, const char *name, rl_diagnostics *diag, rl_error *err)
{
    memset(r, 0, sizeof *r);
    r->list = list;
    r->name = name;
    r->diag = diag;
    r->err = err;
}

int mesh_read_memory(object *list, const unsigned char *data, size_t size, const char *name, mesh_format format,
                     rl_diagnostics *diag, rl_error *err, long *triangles)
{
    mesh_reader r;
    static const unsigned char nothing[1] = {0};
    reader_init(&r, list, name, diag, err);
    r.next = data ? data : nothing;
    r.end = r.next + (data ? size : 0);
    r.size = r.window_end = data ? size : 0;
    return read_with(&r, format, triangles);
}

int mesh_read_file(object *list, const char *path, mesh_format format, srcloc origin, rl_diagnostics *diag,
                   rl_error *err, long *triangles)
{
    mesh_reader r;
    const char *title = mesh_formats[format]->title;
    int status;
    reader_init(&r, list, path, diag, err);
    r.file = fopen(path, "rb");
    if (!r.file) {
        rl_error_set(err, origin, "cannot read the %s file '%s': %s", title, path, strerror(errno));
        return -1;
    }
    status = platform_regular_file_size(r.file, &r.size);
    if (status != 0) {
        if (status > 0)
            rl_error_set(err, origin, "cannot read the %s file '%s': it is not a regular file", title, path);
        else
            rl_error_set(err, origin, "cannot read the %s file '%s': %s", title, path, strerror(errno));
        fclose(r.file);
        return -1;
    }
    r.buffer = malloc(MESH_BUFFER_SIZE);
    if (!r.buffer) {
        fclose(r.file);
        rl_error_set(err, origin, "out of memory reading the %s file '%s'", title, path);
        return -1;
    }
    r.next = r.end = r.buffer;
    status = read_with(&r, format, triangles);
    if (r.io_error) {
        /* The system could not read it (a directory, where the ISO platform
         * layer cannot tell one from a file; a failing disk): that, rather
         * than what the missing bytes made of the file. */
        rl_error_set(err, origin, "cannot read the %s file '%s': %s", title, path, strerror(r.io_error));
        status = -1;
    }
    free(r.buffer);
    fclose(r.file);
    return status;
}

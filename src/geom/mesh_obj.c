/* Wavefront OBJ (the "Object Files (.obj)" appendix of the Advanced
 * Visualizer manual): the geometry statements RayLab uses are
 *
 *   v x y z [w]           a vertex (further numbers, such as colours, ignored)
 *   vn x y z              a normal, for `smooth`
 *   f c1 c2 c3 [c4 ...]   a face: corners v, v/vt, v//vn or v/vt/vn,
 *                         fanned into triangles (c1 c2 c3, c1 c3 c4, ...)
 *
 * Indices count from 1 in the order of the file; negative ones count back
 * from the latest (-1 is the vertex just before). Everything else (vt, g,
 * o, s, usemtl, mtllib, l, p, curves ...) is ignored with one summary
 * warning; '#' starts a comment, a backslash at the end of a line joins the
 * next. A face may only name vertices defined above it. */
#include <stdlib.h>

#include "geom/mesh_format.h"
#include "geom/trianglelist.h"
#include "util/grow.h"

/* The statements ignored, by keyword, for the summary warning. */
#define OBJ_IGNORED_KINDS 8

typedef struct obj_ignored {
    char keyword[16];
    long count;
} obj_ignored;

typedef struct obj_state {
    long *positions; /* `v` i is the list's vertex positions[i] */
    int position_count, position_capacity;
    vec3 *normals; /* `vn` i */
    int normal_count, normal_capacity;
    long texture_count; /* `vt`, only to check the indices */
    obj_ignored ignored[OBJ_IGNORED_KINDS];
    int ignored_kinds;
    long ignored_total;
    int first_ignored_line;
} obj_state;

static int read_position(mesh_reader *r, obj_state *s)
{
    static const char *const what[] = {"a vertex's x", "a vertex's y", "a vertex's z"};
    double v[3];
    long index;
    int k;
    long *grown;
    for (k = 0; k < 3; k++)
        if (mesh_next_number(r, &v[k], what[k]) != 0)
            return -1;
    if (mesh_skip_line(r) != 0) /* w, or the colours some tools add */
        return -1;
    grown = rl_grow_array(s->positions, &s->position_capacity, s->position_count + 1, sizeof *s->positions);
    if (!grown)
        return mesh_error_in_file(r, "out of memory after %d vertices", s->position_count);
    s->positions = grown;
    if ((index = mesh_vertex(r, vec3_make(v[0], v[1], v[2]), NULL)) < 0)
        return -1;
    s->positions[s->position_count++] = index;
    return 0;
}

static int read_normal(mesh_reader *r, obj_state *s)
{
    static const char *const what[] = {"a normal's x", "a normal's y", "a normal's z"};
    double v[3];
    int k;
    vec3 *grown;
    for (k = 0; k < 3; k++)
        if (mesh_next_number(r, &v[k], what[k]) != 0)
            return -1;
    if (mesh_skip_line(r) != 0)
        return -1;
    grown = rl_grow_array(s->normals, &s->normal_capacity, s->normal_count + 1, sizeof *s->normals);
    if (!grown)
        return mesh_error_in_file(r, "out of memory after %d normals", s->normal_count);
    s->normals = grown;
    s->normals[s->normal_count++] = vec3_make(v[0], v[1], v[2]);
    return 0;
}

/* An index of a corner, text[0 .. length), into 0 .. count - 1. */
typedef struct obj_index_kind {
    const char *name, *plural;
} obj_index_kind;

static const obj_index_kind vertex_kind = {"vertex", "vertices"};
static const obj_index_kind texture_kind = {"texture coordinate", "texture coordinates"};
static const obj_index_kind normal_kind = {"normal", "normals"};

static int resolve_index(mesh_reader *r, const char *text, int length, long count, const obj_index_kind *kind,
                         long *out)
{
    long value = 0;
    int i = 0, negative = 0;
    if (length > 0 && (text[0] == '-' || text[0] == '+'))
        negative = text[i++] == '-';
    if (i == length)
        return mesh_error_at_token(r, "expected a %s index in the face corner '%s'", kind->name, r->token);
    for (; i < length; i++) {
        if (text[i] < '0' || text[i] > '9')
            return mesh_error_at_token(r, "the %s index of the face corner '%s' is not a whole number", kind->name,
                                       r->token);
        if (value > (TRIANGLELIST_MAX_VERTICES - (text[i] - '0')) / 10)
            return mesh_error_at_token(r, "the %s index of the face corner '%s' is too large", kind->name,
                                       r->token);
        value = value * 10 + (text[i] - '0');
    }
    if (value == 0)
        return mesh_error_at_token(r, "the %s index of the face corner '%s' is 0: OBJ indices count from 1",
                                   kind->name, r->token);
    if (value > count)
        return mesh_error_at_token(r, "the %s index %s%ld of the face corner '%s' is out of range: %ld %s so far",
                                   kind->name, negative ? "-" : "", value, r->token, count,
                                   count == 1 ? kind->name : kind->plural);
    *out = negative ? count - value : value - 1;
    return 0;
}

/* One corner: v, v/vt, v//vn or v/vt/vn. */
static int read_corner(mesh_reader *r, obj_state *s, long *vertex)
{
    const char *t = r->token, *slash1 = strchr(t, '/'), *slash2 = slash1 ? strchr(slash1 + 1, '/') : NULL;
    int v_length = slash1 ? (int)(slash1 - t) : r->token_length;
    long v = 0, ignored = 0, n = 0;
    if (slash2 && strchr(slash2 + 1, '/'))
        return mesh_error_at_token(r, "the face corner '%s' has more than three parts (v/vt/vn)", t);
    if (resolve_index(r, t, v_length, s->position_count, &vertex_kind, &v) != 0)
        return -1;
    if (slash1) {
        int vt_length = (int)((slash2 ? slash2 : t + r->token_length) - (slash1 + 1));
        if ((vt_length > 0 || !slash2) &&
            resolve_index(r, slash1 + 1, vt_length, s->texture_count, &texture_kind, &ignored) != 0)
            return -1;
    }
    if (!slash2) {
        *vertex = s->positions[v];
        return 0;
    }
    if (resolve_index(r, slash2 + 1, (int)(t + r->token_length - (slash2 + 1)), s->normal_count, &normal_kind, &n) != 0)
        return -1;
    *vertex = mesh_vertex(r, trianglelist_vertex_position(r->list, s->positions[v]), &s->normals[n]);
    return *vertex < 0 ? -1 : 0;
}

static int read_face(mesh_reader *r, obj_state *s)
{
    mesh_fan fan;
    long vertex = -1;
    int line = r->token_line, column = r->token_column, status;
    mesh_fan_start(&fan);
    while ((status = mesh_token(r, 1)) > 0)
        if (read_corner(r, s, &vertex) != 0 || mesh_fan_add(r, &fan, vertex) != 0)
            return -1;
    if (status < 0)
        return -1;
    if (fan.corners < 3)
        return mesh_error_at_line(r, line, column, "a face with %ld corner%s: a face needs at least 3", fan.corners,
                                  fan.corners == 1 ? "" : "s");
    return 0;
}

static void note_ignored(mesh_reader *r, obj_state *s)
{
    int i;
    if (s->ignored_total++ == 0)
        s->first_ignored_line = r->token_line;
    for (i = 0; i < s->ignored_kinds; i++)
        if (strcmp(s->ignored[i].keyword, r->token) == 0)
            break;
    if (i == s->ignored_kinds) {
        if (i == OBJ_IGNORED_KINDS || r->token_length >= (int)sizeof s->ignored[i].keyword)
            return; /* counted in the total, not named */
        memcpy(s->ignored[i].keyword, r->token, (size_t)r->token_length + 1);
        s->ignored_kinds++;
    }
    s->ignored[i].count++;
}

/* "ignored 5 statements RayLab does not use: mtllib (1), usemtl (2), ..." */
static void warn_ignored(mesh_reader *r, const obj_state *s)
{
    char list[RL_MESSAGE_MAX / 2];
    size_t used = 0;
    long named = 0;
    int i;
    if (s->ignored_total == 0)
        return;
    list[0] = '\0';
    for (i = 0; i < s->ignored_kinds && used < sizeof list; i++) {
        int n = snprintf(list + used, sizeof list - used, "%s%s (%ld)", i ? ", " : "", s->ignored[i].keyword,
                         s->ignored[i].count);
        used += n > 0 ? (size_t)n : 0;
        named += s->ignored[i].count;
    }
    mesh_warn(r, srcloc_make(r->name, s->first_ignored_line, 1),
              "%ld statement%s RayLab does not use ignored, the first on this line: %s%s", s->ignored_total,
              s->ignored_total == 1 ? "" : "s", list, named < s->ignored_total ? ", and others" : "");
}

static int read_statement(mesh_reader *r, obj_state *s)
{
    if (strcmp(r->token, "v") == 0)
        return read_position(r, s);
    if (strcmp(r->token, "vn") == 0)
        return read_normal(r, s);
    if (strcmp(r->token, "f") == 0)
        return read_face(r, s);
    if (strcmp(r->token, "vt") == 0)
        s->texture_count++;
    note_ignored(r, s);
    return mesh_skip_line(r);
}

static int read_obj(mesh_reader *r)
{
    obj_state s;
    int status;
    memset(&s, 0, sizeof s);
    r->comment = '#';
    r->continuation = 1;
    while ((status = mesh_token(r, 0)) > 0)
        if ((status = read_statement(r, &s)) != 0)
            break;
    if (status == 0)
        warn_ignored(r, &s);
    free(s.positions);
    free(s.normals);
    return status;
}

const mesh_format_ops mesh_obj_ops = {MESH_FORMAT_OBJ, "obj", "OBJ", read_obj};

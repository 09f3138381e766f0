/* What the mesh reader tests share: reading a file from memory into a
 * fresh trianglelist, with its warnings captured, and little- and
 * big-endian fields for hand-made binary files. */
#ifndef RAYLAB_TESTS_MESH_SUPPORT_H
#define RAYLAB_TESTS_MESH_SUPPORT_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "geom/mesh_reader.h"
#include "geom/trianglelist.h"
#include "support.h"

typedef struct mesh_result {
    object *list;
    int status;
    long triangles;
    rl_error err;
    captured warnings;
} mesh_result;

/* Reads data as the format into a new list named "mesh.<ext>" in
 * messages; the caller frees r->list with mesh_result_free. */
static inline int mesh_read_bytes(mesh_format format, const void *data, size_t size, mesh_result *r)
{
    static const char *const names[] = {"mesh.stl", "mesh.obj", "mesh.ply"};
    rl_diagnostics diag;
    memset(r, 0, sizeof *r);
    diag.warning = capture_warning;
    diag.user = &r->warnings;
    diag.warning_count = 0;
    r->list = trianglelist_new();
    ck_assert_ptr_nonnull(r->list);
    r->status = mesh_read_memory(r->list, data, size, names[format], format, &diag, &r->err, &r->triangles);
    return r->status;
}

static inline int mesh_read_text(mesh_format format, const char *text, mesh_result *r)
{
    return mesh_read_bytes(format, text, strlen(text), r);
}

static inline void mesh_result_free(mesh_result *r)
{
    if (r->list)
        r->list->ops->destroy(r->list);
    r->list = NULL;
}

/* The error must be this message at this place (line 0: the whole file). */
#define ck_assert_mesh_error(r, want_file, want_line, want_column, want_text)                                   \
    do {                                                                                                       \
        ck_assert_int_eq((r)->status, -1);                                                                     \
        ck_assert_str_eq((r)->err.loc.file, (want_file));                                                      \
        ck_assert_msg((r)->err.loc.line == (want_line) && (r)->err.loc.column == (want_column),                 \
                      "error at %d:%d, expected %d:%d: %s", (r)->err.loc.line, (r)->err.loc.column, (want_line),  \
                      (want_column), (r)->err.message);                                                        \
        ck_assert_str_eq((r)->err.message, (want_text));                                                       \
    } while (0)

/* Corner k of triangle i as read (before prepare: in the order added). */
static inline vec3 mesh_corner_of(const mesh_result *r, long i, int k)
{
    vec3 c[3];
    trianglelist_corners(r->list, i, c);
    return c[k];
}

#define ck_assert_corner(r, i, k, ex, ey, ez) ck_assert_vec3_near(mesh_corner_of((r), (i), (k)), ex, ey, ez, 0.0)

/* ---- binary fields ---- */

static inline void put_u16_le(unsigned char *p, unsigned v)
{
    p[0] = (unsigned char)(v & 0xff);
    p[1] = (unsigned char)(v >> 8 & 0xff);
}
static inline void put_u32_le(unsigned char *p, uint32_t v)
{
    int i;
    for (i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i) & 0xff);
}
static inline void put_u32_be(unsigned char *p, uint32_t v)
{
    int i;
    for (i = 0; i < 4; i++)
        p[3 - i] = (unsigned char)(v >> (8 * i) & 0xff);
}
static inline uint32_t float_bits_of(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}
static inline void put_float_le(unsigned char *p, float f) { put_u32_le(p, float_bits_of(f)); }
static inline void put_float_be(unsigned char *p, float f) { put_u32_be(p, float_bits_of(f)); }
static inline void put_double_be(unsigned char *p, double d)
{
    uint64_t b;
    int i;
    memcpy(&b, &d, sizeof b);
    for (i = 0; i < 8; i++)
        p[7 - i] = (unsigned char)(b >> (8 * i) & 0xff);
}
static inline void put_double_le(unsigned char *p, double d)
{
    uint64_t b;
    int i;
    memcpy(&b, &d, sizeof b);
    for (i = 0; i < 8; i++)
        p[i] = (unsigned char)(b >> (8 * i) & 0xff);
}

#endif

/* STL, ASCII and binary (the format of 3D Systems' StereoLithography
 * Interface Specification, 1989; every modelling tool writes it).
 *
 * Binary: an 80-byte header, a little-endian uint32 triangle count, then
 * 50 bytes a triangle: a normal (ignored: often zero or wrong, and the
 * corners define the triangle), three corners of three float32, two
 * attribute bytes. ASCII: "solid name", then facets "facet normal n n n
 * outer loop vertex x y z (x3) endloop endfacet", then "endsolid name".
 *
 * Told apart by content, never by the name: a file whose size is exactly
 * 84 + 50 x its count is binary, even when its header starts with "solid"
 * (many exporters write that); otherwise one starting with "solid" is
 * ASCII. The float32 corners become doubles exactly, so a binary STL and
 * the same triangles written as `corners` with those values are one mesh. */
#include <math.h>

#include "geom/mesh_format.h"
#include "geom/trianglelist.h"
#include "raylab/vec3.h"

#define STL_HEADER_SIZE 84
#define STL_TRIANGLE_SIZE 50

/* ---- binary ---- */

static double float_le(const unsigned char *p) { return (double)mesh_float_from_bits(mesh_u32_le(p)); }

static int check_corner(mesh_reader *r, vec3 c, unsigned long long offset, unsigned long triangle)
{
    static const char axis[] = "xyz";
    double value[3];
    int k;
    value[0] = c.x, value[1] = c.y, value[2] = c.z;
    for (k = 0; k < 3; k++)
        if (!isfinite(value[k]))
            return mesh_error_at_offset(r, offset + 4u * (unsigned)k, "the %c coordinate of triangle %lu is %s",
                                        axis[k], triangle + 1, mesh_not_finite(value[k]));
    return 0;
}

/* Triangles are decoded a block at a time and shared in one call. */
#define STL_BLOCK 256

static int add_block(mesh_reader *r, const vec3 *corners, long count)
{
    if (trianglelist_add_triangles(r->list, corners, count) != 0)
        return mesh_error_cannot_add(r);
    r->triangles += count;
    return 0;
}

static int read_binary_triangles(mesh_reader *r, unsigned long count)
{
    vec3 corners[3 * STL_BLOCK];
    unsigned long i;
    long filled = 0;
    if (count > (unsigned long)TRIANGLELIST_MAX_TRIANGLES)
        return mesh_error_at_offset(r, 80, "%lu triangles are more than a Trianglelist holds (%d)", count,
                                    TRIANGLELIST_MAX_TRIANGLES);
    /* A closed mesh has about half as many vertices as triangles. */
    if (trianglelist_reserve(r->list, (long)(count / 2 + 2), (long)count) != 0)
        return mesh_error_in_file(r, "out of memory for %lu triangles", count);
    for (i = 0; i < count; i++) {
        unsigned long long at = mesh_offset(r);
        const unsigned char *p = mesh_bytes(r, STL_TRIANGLE_SIZE);
        int k;
        if (!p)
            return mesh_error_truncated(r, at, "the triangles it promises");
        for (k = 0; k < 3; k++) {
            const unsigned char *q = p + 12 + 12 * k;
            vec3 *corner = &corners[3 * filled + k];
            *corner = vec3_make(float_le(q), float_le(q + 4), float_le(q + 8));
            if (check_corner(r, *corner, at + 12u + 12u * (unsigned)k, i) != 0)
                return -1;
        }
        if (++filled == STL_BLOCK) {
            if (add_block(r, corners, filled) != 0)
                return -1;
            filled = 0;
        }
    }
    return add_block(r, corners, filled);
}

/* ---- ASCII ---- */

static int expect_word(mesh_reader *r, const char *keyword, const char *context)
{
    int status = mesh_token(r, 0);
    if (status < 0)
        return -1;
    if (status == 0)
        return mesh_error_at_token(r, "the file ends %s: expected '%s' (is it truncated?)", context, keyword);
    if (!mesh_token_is(r, keyword))
        return mesh_error_at_token(r, "expected '%s' %s but found '%s'", keyword, context, r->token);
    return 0;
}

static int read_point(mesh_reader *r, vec3 *p, const char *what)
{
    double v[3];
    int k;
    for (k = 0; k < 3; k++) {
        int status = mesh_token(r, 0);
        if (status < 0)
            return -1;
        if (status == 0)
            return mesh_error_at_token(r, "the file ends in the middle of %s (is it truncated?)", what);
        if (mesh_token_number(r, &v[k], what) != 0)
            return -1;
    }
    *p = vec3_make(v[0], v[1], v[2]);
    return 0;
}

/* facet normal n n n outer loop vertex ... endloop endfacet; a loop of more
 * than three vertices (some exporters write them) is fanned. */
static int read_facet(mesh_reader *r)
{
    vec3 normal, p;
    mesh_fan fan;
    int line = r->token_line, column = r->token_column;
    mesh_fan_start(&fan);
    if (expect_word(r, "normal", "after 'facet'") != 0 || read_point(r, &normal, "a facet's normal") != 0 ||
        expect_word(r, "outer", "after a facet's normal") != 0 || expect_word(r, "loop", "after 'outer'") != 0)
        return -1;
    for (;;) {
        int status = mesh_token(r, 0);
        long index;
        if (status < 0)
            return -1;
        if (status == 0)
            return mesh_error_at_token(r, "the file ends inside the facet of line %d (is it truncated?)", line);
        if (mesh_token_is(r, "endloop"))
            break;
        if (!mesh_token_is(r, "vertex"))
            return mesh_error_at_token(r, "expected 'vertex' or 'endloop' but found '%s'", r->token);
        if (read_point(r, &p, "a vertex") != 0 || (index = mesh_vertex(r, p, NULL)) < 0 ||
            mesh_fan_add(r, &fan, index) != 0)
            return -1;
    }
    if (fan.corners < 3)
        return mesh_error_at_line(r, line, column, "a facet with %ld vertices: a facet needs 3", fan.corners);
    return expect_word(r, "endfacet", "after 'endloop'");
}

/* solid name { facet } endsolid name, one solid after another. */
static int read_ascii(mesh_reader *r)
{
    int status;
    while ((status = mesh_token(r, 0)) > 0) {
        if (!mesh_token_is(r, "solid"))
            return mesh_error_at_token(r, "expected 'solid' but found '%s'", r->token);
        if (mesh_skip_line(r) != 0) /* the name */
            return -1;
        for (;;) {
            if ((status = mesh_token(r, 0)) < 0)
                return -1;
            if (status == 0)
                return mesh_error_at_token(r, "the file ends before 'endsolid' (is it truncated?)");
            if (mesh_token_is(r, "endsolid"))
                break;
            if (!mesh_token_is(r, "facet"))
                return mesh_error_at_token(r, "expected 'facet' or 'endsolid' but found '%s'", r->token);
            if (read_facet(r) != 0)
                return -1;
        }
        if (mesh_skip_line(r) != 0)
            return -1;
    }
    return status;
}

/* ---- telling them apart ---- */

static int starts_with_solid(const unsigned char *p, unsigned long long size)
{
    unsigned long long i = 0;
    while (i < size && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n'))
        i++;
    return size - i >= 5 && memcmp(p + i, "solid", 5) == 0;
}

/* ASCII STL has no control characters; a binary header's count and
 * triangles almost always do (a zero byte above all). */
static int looks_binary(const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if ((p[i] < 32 && p[i] != '\t' && p[i] != '\n' && p[i] != '\r' && p[i] != '\f' && p[i] != '\v') ||
            p[i] == 127)
            return 1;
    return 0;
}

static int read_stl(mesh_reader *r)
{
    unsigned long long size = r->size, expected;
    size_t head = size < STL_HEADER_SIZE ? (size_t)size : STL_HEADER_SIZE;
    const unsigned char *p;
    unsigned long count;
    if (mesh_refill(r, head) != 0 && (size_t)(r->end - r->next) < head)
        return mesh_error_truncated(r, 0, "its header");
    p = r->next;
    if (size >= STL_HEADER_SIZE) {
        count = (unsigned long)mesh_u32_le(p + 80);
        expected = STL_HEADER_SIZE + (unsigned long long)STL_TRIANGLE_SIZE * count;
        size_t window = (size_t)(r->end - r->next) < 512 ? (size_t)(r->end - r->next) : 512;
        if (expected == size || !starts_with_solid(p, head) || looks_binary(p, window)) {
            if (expected > size)
                return mesh_error_at_offset(r, 80, "the file is truncated: %sits header promises %lu triangles "
                                                   "(%llu bytes), the file has %llu bytes (room for %llu)",
                                            starts_with_solid(p, head) ? "it starts with 'solid' as ASCII STL does, "
                                                                         "but holds binary data, and as binary STL "
                                                                       : "",
                                            count, expected, size, (size - STL_HEADER_SIZE) / STL_TRIANGLE_SIZE);
            if (expected < size)
                mesh_warn(r, srcloc_file(r->name), "%llu bytes after the last of the %lu triangles are ignored",
                          size - expected, count);
            r->next += STL_HEADER_SIZE;
            return read_binary_triangles(r, count);
        }
    } else if (!starts_with_solid(p, head)) {
        return mesh_error_in_file(r, "not an STL file: it is %s (a binary STL file starts with an 84-byte "
                                     "header, an ASCII one with 'solid')",
                                  size == 0 ? "empty" : "shorter than 84 bytes and does not start with 'solid'");
    }
    return read_ascii(r);
}

const mesh_format_ops mesh_stl_ops = {MESH_FORMAT_STL, "stl", "STL", read_stl};

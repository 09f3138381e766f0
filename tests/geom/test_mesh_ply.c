/* PLY (src/geom/mesh_ply.c): ASCII, binary little- and big-endian with
 * the same values, every scalar type, vertex properties in any order,
 * normals, polygons fanned, other elements skipped, and every bad header,
 * count, index or value with its line or byte offset. */
#include <stdlib.h>
#include <string.h>

#include "mesh_support.h"

static const char ascii_file[] = "ply\n"
                                 "format ascii 1.0\n"
                                 "comment properties in an unusual order, colours and an edge element\n"
                                 "element vertex 5\n"
                                 "property float z\n"
                                 "property uchar red\n"
                                 "property double x\n"
                                 "property list uchar int extra\n"
                                 "property float y\n"
                                 "element face 2\n"
                                 "property uchar flags\n"
                                 "property list uchar uint vertex_indices\n"
                                 "element edge 1\n"
                                 "property int vertex1\n"
                                 "property int vertex2\n"
                                 "end_header\n"
                                 "0.5 255 0 2 7 8 0\n"
                                 "0.5 0 1 0 0\n"
                                 "0.5 0 1 0 1\n"
                                 "0.5 0 0 0 1\n"
                                 "-1.25 9 0.5 1 3 0.5\n"
                                 "0 4 0 1 2 3\n"
                                 "1 3 0 1 4\n"
                                 "0 1\n";

START_TEST(test_ascii_any_order_lists_and_other_elements)
{
    mesh_result r;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_PLY, ascii_file, &r), 0);
    ck_assert_int_eq(r.triangles, 3); /* a quad and a triangle */
    ck_assert_int_eq(trianglelist_vertex_count(r.list), 5);
    ck_assert_corner(&r, 0, 0, 0, 0, 0.5);
    ck_assert_corner(&r, 0, 2, 1, 1, 0.5);
    ck_assert_corner(&r, 1, 2, 0, 1, 0.5);
    ck_assert_corner(&r, 2, 2, 0.5, 0.5, -1.25);
    ck_assert_int_eq(r.warnings.count, 0);
    ck_assert(!trianglelist_has_normals(r.list));
    mesh_result_free(&r);
}
END_TEST

/* One mesh, written little- and big-endian: a vertex of x as float, y as
 * double, z as short, normals as float; a face of uchar count and ushort
 * indices, and a trailing int. */
typedef struct ply_writer {
    unsigned char *data;
    size_t size, capacity;
    int big;
} ply_writer;

static void put_bytes(ply_writer *w, const void *p, size_t n)
{
    if (w->size + n > w->capacity) {
        w->capacity = 2 * (w->size + n);
        w->data = realloc(w->data, w->capacity);
        ck_assert_ptr_nonnull(w->data);
    }
    memcpy(w->data + w->size, p, n);
    w->size += n;
}
static void put_text(ply_writer *w, const char *text) { put_bytes(w, text, strlen(text)); }
static void put_float(ply_writer *w, float f)
{
    unsigned char b[4];
    if (w->big)
        put_float_be(b, f);
    else
        put_float_le(b, f);
    put_bytes(w, b, 4);
}
static void put_double(ply_writer *w, double d)
{
    unsigned char b[8];
    if (w->big)
        put_double_be(b, d);
    else
        put_double_le(b, d);
    put_bytes(w, b, 8);
}
static void put_int(ply_writer *w, uint32_t v, int size)
{
    unsigned char b[4];
    int i;
    for (i = 0; i < size; i++)
        b[w->big ? size - 1 - i : i] = (unsigned char)(v >> (8 * i) & 0xff);
    put_bytes(w, b, (size_t)size);
}

static const float xs[4] = {0.1f, 1.0f, 1.0f, 0.0f};
static const double ys[4] = {0.0, 0.0, 1.0 / 3.0, 1.0};
static const int zs[4] = {-2, -2, 3, 300};

static ply_writer binary_file(int big, unsigned face_count)
{
    ply_writer w;
    int i;
    memset(&w, 0, sizeof w);
    w.big = big;
    put_text(&w, big ? "ply\nformat binary_big_endian 1.0\n" : "ply\nformat binary_little_endian 1.0\n");
    put_text(&w, "element vertex 4\nproperty float32 x\nproperty float64 y\nproperty int16 z\n"
                 "property float nx\nproperty float ny\nproperty float nz\n"
                 "element face 1\nproperty list uint8 uint16 vertex_index\nproperty int32 tag\nend_header\n");
    for (i = 0; i < 4; i++) {
        put_float(&w, xs[i]);
        put_double(&w, ys[i]);
        put_int(&w, (uint32_t)zs[i], 2);
        put_float(&w, 0.0f);
        put_float(&w, 0.0f);
        put_float(&w, i == 3 ? -2.0f : 1.0f);
    }
    put_int(&w, face_count, 1);
    for (i = 0; i < 4; i++)
        put_int(&w, (uint32_t)i, 2);
    put_int(&w, 0xdeadbeefu, 4);
    return w;
}

static void check_binary_mesh(const mesh_result *r)
{
    ck_assert_int_eq(r->status, 0);
    ck_assert_int_eq(r->triangles, 2);
    ck_assert_corner(r, 0, 0, (double)xs[0], 0.0, -2.0); /* the float 0.1 (see test_mesh_stl.c) */
    ck_assert_corner(r, 0, 2, 1.0, 1.0 / 3.0, 3.0);
    ck_assert_corner(r, 1, 2, 0.0, 1.0, 300.0);
    ck_assert(trianglelist_has_normals(r->list));
    ck_assert_vec3_near(trianglelist_corner_normal(r->list, 0, 0), 0, 0, 1, 0.0);
    ck_assert_vec3_near(trianglelist_corner_normal(r->list, 1, 2), 0, 0, -1, 0.0); /* normalised */
}

START_TEST(test_binary_both_byte_orders_read_the_same_values)
{
    ply_writer little = binary_file(0, 4), big = binary_file(1, 4);
    mesh_result a, b;
    long i;
    ck_assert_int_eq(little.size + 3, big.size + 6); /* "little" is 3 letters longer than "big" */
    ck_assert(memcmp(little.data + little.size - 100, big.data + big.size - 100, 100) != 0);
    mesh_read_bytes(MESH_FORMAT_PLY, little.data, little.size, &a);
    check_binary_mesh(&a);
    mesh_read_bytes(MESH_FORMAT_PLY, big.data, big.size, &b);
    check_binary_mesh(&b);
    for (i = 0; i < 2; i++) {
        vec3 ca[3], cb[3];
        trianglelist_corners(a.list, i, ca);
        trianglelist_corners(b.list, i, cb);
        ck_assert(memcmp(ca, cb, sizeof ca) == 0);
    }
    mesh_result_free(&a);
    mesh_result_free(&b);
    free(little.data);
    free(big.data);
}
END_TEST

/* Every scalar type, signed ones negative, as x of one vertex each. */
START_TEST(test_every_scalar_type)
{
    static const struct {
        const char *type;
        int size;
        uint32_t bits;
        double value;
    } types[] = {{"char", 1, 0xfe, -2},       {"int8", 1, 0x7f, 127},        {"uchar", 1, 0xfe, 254},
                 {"uint8", 1, 0x80, 128},     {"short", 2, 0x8000, -32768},  {"int16", 2, 0xffff, -1},
                 {"ushort", 2, 0xfffe, 65534}, {"uint16", 2, 0x8001, 32769}, {"int", 4, 0xfffffffd, -3},
                 {"int32", 4, 0x80000000u, -2147483648.0}, {"uint", 4, 0xffffffffu, 4294967295.0},
                 {"uint32", 4, 7, 7}};
    int i, big;
    for (big = 0; big < 2; big++)
        for (i = 0; i < (int)(sizeof types / sizeof types[0]); i++) {
            ply_writer w;
            mesh_result r;
            char header[256];
            memset(&w, 0, sizeof w);
            w.big = big;
            snprintf(header, sizeof header,
                     "ply\nformat %s 1.0\nelement vertex 3\nproperty %s x\nproperty uchar y\nproperty uchar z\n"
                     "element face 1\nproperty list uchar uchar vertex_indices\nend_header\n",
                     big ? "binary_big_endian" : "binary_little_endian", types[i].type);
            put_text(&w, header);
            put_int(&w, types[i].bits, types[i].size);
            put_int(&w, 0, 1), put_int(&w, 0, 1);
            put_int(&w, 0, types[i].size);
            put_int(&w, 1, 1), put_int(&w, 0, 1);
            put_int(&w, 0, types[i].size);
            put_int(&w, 0, 1), put_int(&w, 1, 1);
            put_int(&w, 3, 1), put_int(&w, 0, 1), put_int(&w, 1, 1), put_int(&w, 2, 1);
            ck_assert_msg(mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r) == 0, "%s: %s", types[i].type,
                          r.err.message);
            ck_assert_msg(mesh_corner_of(&r, 0, 0).x == types[i].value, "%s (%s): x = %.17g, expected %.17g",
                          types[i].type, big ? "big-endian" : "little-endian", mesh_corner_of(&r, 0, 0).x,
                          types[i].value);
            mesh_result_free(&r);
            free(w.data);
        }
}
END_TEST

START_TEST(test_binary_trailing_bytes_warn)
{
    ply_writer w = binary_file(0, 4);
    mesh_result r;
    put_text(&w, "xyz");
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    check_binary_mesh(&r);
    ck_assert_int_eq(r.warnings.count, 1);
    ck_assert_str_eq(r.warnings.message, "3 bytes after the last element are ignored");
    mesh_result_free(&r);
    free(w.data);
}
END_TEST

static size_t header_size(const ply_writer *w)
{
    const char *end = strstr((const char *)w->data, "end_header\n");
    ck_assert_ptr_nonnull(end);
    return (size_t)(end + 11 - (const char *)w->data);
}

START_TEST(test_binary_errors_name_the_byte)
{
    /* After the header h: four vertices of 26 bytes, then the face: its
     * count at h + 104, the indices (2 bytes each) from h + 105. */
    ply_writer w = binary_file(0, 2);
    mesh_result r;
    size_t h = header_size(&w);
    char expected[256];
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    snprintf(expected, sizeof expected,
             "at byte %zu: property 'vertex_index' of face 1 lists 2 vertices: a face needs at least 3", h + 104);
    ck_assert_mesh_error(&r, "mesh.ply", 0, 0, expected);
    mesh_result_free(&r);
    free(w.data);
    w = binary_file(1, 4);
    h = header_size(&w);
    w.data[h + 105 + 2 * 2 + 1] = 9; /* the third index, big-endian: 9 */
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    snprintf(expected, sizeof expected,
             "at byte %zu: a vertex index of property 'vertex_index' of face 1 is 9, but the file has 4 vertices "
             "(indices count from 0)",
             h + 109);
    ck_assert_mesh_error(&r, "mesh.ply", 0, 0, expected);
    mesh_result_free(&r);
    w.data[h + 26] = 0x7f; /* x of vertex 2, a big-endian float: a NaN */
    w.data[h + 26 + 1] = 0xc0;
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    snprintf(expected, sizeof expected, "at byte %zu: property 'x' of vertex 2 is not a number (NaN)", h + 26);
    ck_assert_mesh_error(&r, "mesh.ply", 0, 0, expected);
    mesh_result_free(&r);
    w.data[h + 26] = 0xff; /* -infinity */
    w.data[h + 26 + 1] = 0x80;
    w.data[h + 26 + 2] = w.data[h + 26 + 3] = 0;
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    snprintf(expected, sizeof expected, "at byte %zu: property 'x' of vertex 2 is infinite", h + 26);
    ck_assert_mesh_error(&r, "mesh.ply", 0, 0, expected);
    mesh_result_free(&r);
    free(w.data);
    /* Cut in the face: the header's counts promise more than is left. */
    w = binary_file(0, 4);
    h = header_size(&w);
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, h + 106, &r);
    ck_assert_mesh_error(&r, "mesh.ply", 10, 1,
                         "the header promises more data than the file holds: 1 'face' elements need at least 115 "
                         "bytes with those before them, 106 follow the header");
    mesh_result_free(&r);
    /* A list longer than the file: found when its count is read. */
    w.data[h + 104] = 200;
    mesh_read_bytes(MESH_FORMAT_PLY, w.data, w.size, &r);
    snprintf(expected, sizeof expected,
             "at byte %zu: the list count of property 'vertex_index' of face 1 is larger than the rest of the file can "
             "hold",
             h + 104);
    ck_assert_mesh_error(&r, "mesh.ply", 0, 0, expected);
    mesh_result_free(&r);
    free(w.data);
}
END_TEST

static const struct {
    const char *text;
    int line, column; /* 0 0: the whole file */
    const char *message;
} error_cases[] = {
    {"", 1, 1, "not a PLY file (it does not start with 'ply')"},
    {"solid x\n", 1, 1, "not a PLY file (it does not start with 'ply')"},
    {"ply\nformat binary_middle_endian 1.0\n", 2, 8,
     "unknown PLY format 'binary_middle_endian': expected ascii, binary_little_endian or binary_big_endian"},
    {"ply\nformat ascii 2.0\n", 2, 14, "PLY version '2.0' is not supported: RayLab reads version 1.0"},
    {"ply\nformat ascii 1.0\nelement vertex 3\n", 4, 1, "the file ends in the PLY header: expected 'end_header'"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\n", 4, 10,
     "unknown PLY property type 'real': expected char, uchar, short, ushort, int, uint, float, double (or int8 ... "
     "float64) or list"},
    {"ply\nformat ascii 1.0\nelement vertex -3\n", 3, 16,
     "the count of element 'vertex' must be a whole number from 0 to 4294967295, not '-3'"},
    {"ply\nformat ascii 1.0\nproperty float x\n", 3, 1, "a property before any element"},
    {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n", 5, 16,
     "element 'vertex' has a second property 'x'"},
    {"ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n", 4, 15,
     "a list's count must be of an integer type, not 'float'"},
    {"ply\nformat ascii 1.0\nelementary\n", 3, 1,
     "unknown PLY header line 'elementary': expected format, comment, element, property or end_header"},
    {"ply\nelement vertex 1\nend_header\n", 1, 1, "the PLY header has no 'format' line"},
    {"ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n", 0, 0,
     "the PLY file has no vertex element"},
    {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
     "0 0 0\n",
     0, 0, "the PLY file has no face element (a point cloud?): RayLab reads faces"},
    {"ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nelement vertex 0\nproperty "
     "float x\nproperty float y\nproperty float z\nend_header\n",
     3, 1, "the face element comes before the vertex element: RayLab reads vertices first"},
    {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nelement face 0\nproperty list "
     "uchar int vertex_indices\nend_header\n",
     3, 1, "the vertex element has no property 'z'"},
    {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "0\nproperty list uchar int corners\nend_header\n",
     7, 1, "the face element has no list property 'vertex_indices' (or 'vertex_index')"},
    {"ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\nproperty float z\nelement "
     "face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
     3, 1,
     "the header promises more data than the file holds: 1000000 'vertex' elements need at least 6000000 bytes "
     "with those before them, 6 follow the header"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
     13, 7,
     "a vertex index of property 'vertex_indices' of face 1 is 3, but the file has 3 vertices (indices count from 0)"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n",
     13, 7, "expected a number for property 'vertex_indices' of face 1 but found '1.5': not a whole number"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n",
     12, 3, "expected a number for property 'y' of vertex 3 but found 'nan': not a number"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1      \n",
     14, 1, "the file ends before property 'vertex_indices' of face 1 (is it truncated?)"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
     13, 1, "the list count of property 'vertex_indices' of face 1 is negative"},
    {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face "
     "0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
     0, 0, "the PLY file holds no triangles"},
};

START_TEST(test_errors_are_located)
{
    mesh_result r;
    mesh_read_text(MESH_FORMAT_PLY, error_cases[_i].text, &r);
    ck_assert_msg(r.status == -1, "case %d accepted", _i);
    ck_assert_msg(r.err.loc.line == error_cases[_i].line && r.err.loc.column == error_cases[_i].column,
                  "case %d: at %d:%d, expected %d:%d (%s)", _i, r.err.loc.line, r.err.loc.column, error_cases[_i].line,
                  error_cases[_i].column, r.err.message);
    ck_assert_str_eq(r.err.message, error_cases[_i].message);
    mesh_result_free(&r);
}
END_TEST

Suite *suite_mesh_ply(void)
{
    Suite *s = suite_create("mesh_ply");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_ascii_any_order_lists_and_other_elements);
    tcase_add_test(tc, test_binary_both_byte_orders_read_the_same_values);
    tcase_add_test(tc, test_every_scalar_type);
    tcase_add_test(tc, test_binary_trailing_bytes_warn);
    tcase_add_test(tc, test_binary_errors_name_the_byte);
    tcase_add_loop_test(tc, test_errors_are_located, 0, (int)(sizeof error_cases / sizeof error_cases[0]));
    suite_add_tcase(s, tc);
    return s;
}

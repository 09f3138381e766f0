/* STL (src/geom/mesh_stl.c): binary and ASCII told apart by content, the
 * float32 corners kept exactly, shared vertices, and every bad file with
 * its message and place; a binary STL renders byte for byte like the same
 * triangles written as corners. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/world.h"
#include "mesh_support.h"
#include "raylab/parser.h"
#include "raylab/render.h"

/* ---- hand-made binary files ---------------------------------------------- */

/* An 84-byte header (text padded with spaces), the count, and the
 * triangles: a zero normal, three corners of three floats, 0 attributes. */
static unsigned char *binary_stl(const char *header, const float (*corners)[9], unsigned long count,
                                 unsigned long written, size_t *size)
{
    unsigned char *p;
    unsigned long i;
    int k;
    *size = 84 + 50 * (size_t)written;
    p = calloc(1, *size);
    ck_assert_ptr_nonnull(p);
    memset(p, ' ', 80);
    memcpy(p, header, strlen(header));
    put_u32_le(p + 80, (uint32_t)count);
    for (i = 0; i < written; i++)
        for (k = 0; k < 9; k++)
            put_float_le(p + 84 + 50 * i + 12 + 4 * k, corners[i][k]);
    return p;
}

/* Two triangles of a unit square sharing an edge; the float 0.1 is not
 * 0.1. (Expected values are read back from the array: where float
 * arithmetic is carried in double, FLT_EVAL_METHOD 1 as on s390x, the
 * constant 0.1f itself may keep double precision; a float object may not.) */
static const float square[2][9] = {{0, 0, 0, 1, 0, 0, 1, 1, 0.1f}, {0, 0, 0, 1, 1, 0.1f, 0, 1, 0}};

START_TEST(test_binary_corners_are_the_floats_exactly)
{
    size_t size;
    unsigned char *file = binary_stl("binary", square, 2, 2, &size);
    mesh_result r;
    ck_assert_int_eq(mesh_read_bytes(MESH_FORMAT_STL, file, size, &r), 0);
    ck_assert_int_eq(r.triangles, 2);
    ck_assert_int_eq(trianglelist_count(r.list), 2);
    ck_assert_int_eq(trianglelist_vertex_count(r.list), 4); /* the shared edge: 4, not 6 */
    ck_assert_corner(&r, 0, 1, 1.0, 0.0, 0.0);
    ck_assert_corner(&r, 0, 2, 1.0, 1.0, (double)square[0][8]);
    ck_assert(mesh_corner_of(&r, 0, 2).z != 0.1 && (double)square[0][8] != 0.1);
    ck_assert_corner(&r, 1, 2, 0.0, 1.0, 0.0);
    ck_assert_int_eq(r.warnings.count, 0);
    mesh_result_free(&r);
    free(file);
}
END_TEST

/* Many exporters start the binary header with "solid": the size decides. */
START_TEST(test_binary_starting_with_solid_is_binary)
{
    size_t size;
    unsigned char *file = binary_stl("solid ascii-looking", square, 2, 2, &size);
    mesh_result r;
    ck_assert_int_eq(mesh_read_bytes(MESH_FORMAT_STL, file, size, &r), 0);
    ck_assert_int_eq(r.triangles, 2);
    ck_assert_corner(&r, 1, 1, 1.0, 1.0, (double)square[1][5]);
    mesh_result_free(&r);
    free(file);
}
END_TEST

/* ... and a truncated one is still told from text by its zero bytes. */
START_TEST(test_truncated_binary_starting_with_solid)
{
    size_t size;
    unsigned char *file = binary_stl("solid x", square, 3, 2, &size);
    mesh_result r;
    mesh_read_bytes(MESH_FORMAT_STL, file, size, &r);
    ck_assert_mesh_error(&r, "mesh.stl", 0, 0,
                         "at byte 80: the file is truncated: it starts with 'solid' as ASCII STL does, but holds "
                         "binary data, and as binary STL its header promises 3 triangles (234 bytes), the file has 184 "
                         "bytes (room for 2)");
    mesh_result_free(&r);
    free(file);
}
END_TEST

START_TEST(test_binary_trailing_bytes_are_ignored_with_a_warning)
{
    size_t size;
    unsigned char *file = binary_stl("binary", square, 1, 2, &size);
    mesh_result r;
    ck_assert_int_eq(mesh_read_bytes(MESH_FORMAT_STL, file, size, &r), 0);
    ck_assert_int_eq(r.triangles, 1);
    ck_assert_int_eq(r.warnings.count, 1);
    ck_assert_str_eq(r.warnings.message, "50 bytes after the last of the 1 triangles are ignored");
    ck_assert_str_eq(r.warnings.loc.file, "mesh.stl");
    mesh_result_free(&r);
    free(file);
}
END_TEST

static const struct {
    const char *name;
    float value;
    int index; /* of the coordinate among the 9 of triangle 2 */
    const char *message;
} not_finite_cases[] = {
    {"NaN x", NAN, 3, "at byte 158: the x coordinate of triangle 2 is not a number (NaN)"},
    {"infinite z", INFINITY, 8, "at byte 178: the z coordinate of triangle 2 is infinite"},
    {"-infinite y", -INFINITY, 1, "at byte 150: the y coordinate of triangle 2 is infinite"},
};

START_TEST(test_binary_coordinates_must_be_finite)
{
    float corners[2][9];
    size_t size;
    unsigned char *file;
    mesh_result r;
    memcpy(corners, square, sizeof corners);
    corners[1][not_finite_cases[_i].index] = not_finite_cases[_i].value;
    file = binary_stl("binary", (const float(*)[9])corners, 2, 2, &size);
    mesh_read_bytes(MESH_FORMAT_STL, file, size, &r);
    ck_assert_msg(r.status == -1, "%s: accepted", not_finite_cases[_i].name);
    ck_assert_str_eq(r.err.message, not_finite_cases[_i].message);
    mesh_result_free(&r);
    free(file);
}
END_TEST

START_TEST(test_binary_header_errors)
{
    size_t size;
    unsigned char *file = binary_stl("binary", square, 0, 0, &size);
    mesh_result r;
    mesh_read_bytes(MESH_FORMAT_STL, file, size, &r);
    ck_assert_mesh_error(&r, "mesh.stl", 0, 0, "the STL file holds no triangles");
    mesh_result_free(&r);
    put_u32_le(file + 80, 0xffffffffu); /* a count no file of 84 bytes can hold */
    mesh_read_bytes(MESH_FORMAT_STL, file, size, &r);
    ck_assert_mesh_error(&r, "mesh.stl", 0, 0,
                         "at byte 80: the file is truncated: its header promises 4294967295 triangles (214748364834 "
                         "bytes), the file has 84 bytes (room for 0)");
    mesh_result_free(&r);
    mesh_read_bytes(MESH_FORMAT_STL, file, 40, &r);
    ck_assert_mesh_error(&r, "mesh.stl", 0, 0,
                         "not an STL file: it is shorter than 84 bytes and does not start with 'solid' (a binary "
                         "STL file starts with an 84-byte header, an ASCII one with 'solid')");
    mesh_result_free(&r);
    mesh_read_bytes(MESH_FORMAT_STL, file, 0, &r);
    ck_assert_mesh_error(&r, "mesh.stl", 0, 0,
                         "not an STL file: it is empty (a binary STL file starts with an 84-byte header, an ASCII "
                         "one with 'solid')");
    mesh_result_free(&r);
    free(file);
}
END_TEST

/* ---- ASCII ---------------------------------------------------------------- */

static const char ascii_square[] = "solid square made by hand\n"
                                   "  facet normal 0 0 1\n"
                                   "    outer loop\n"
                                   "      vertex 0 0 0\n"
                                   "      vertex 1 0 0\n"
                                   "      vertex 1 1 0.1\n"
                                   "    endloop\n"
                                   "  endfacet\n"
                                   "  FACET NORMAL 0 0 1 OUTER LOOP\r\n"
                                   "      VERTEX 0 0 0 VERTEX 1 1 0.1 VERTEX 0 1 0\r\n"
                                   "  ENDLOOP ENDFACET\r\n"
                                   "endsolid square\n"
                                   "solid second\n"
                                   "facet normal 0 0 0 outer loop vertex 5 5 5 vertex 6 5 5 vertex 6 6 5 vertex 5 6 5 "
                                   "endloop endfacet\n"
                                   "endsolid";

START_TEST(test_ascii_facets_solids_and_fans)
{
    mesh_result r;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_STL, ascii_square, &r), 0);
    ck_assert_int_eq(r.triangles, 4); /* 2, then a quad fanned into 2 */
    ck_assert_int_eq(trianglelist_vertex_count(r.list), 8);
    ck_assert_corner(&r, 0, 2, 1.0, 1.0, 0.1); /* decimal text is read as double */
    ck_assert_corner(&r, 1, 1, 1.0, 1.0, 0.1);
    ck_assert_corner(&r, 2, 0, 5.0, 5.0, 5.0);
    ck_assert_corner(&r, 3, 1, 6.0, 6.0, 5.0);
    ck_assert_corner(&r, 3, 2, 5.0, 6.0, 5.0);
    mesh_result_free(&r);
}
END_TEST

static const struct {
    const char *text;
    int line, column;
    const char *message;
} ascii_error_cases[] = {
    {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1", 6, 11,
     "the file ends in the middle of a vertex (is it truncated?)"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 1 0 endloop endfacet\n", 3, 1,
     "the file ends before 'endsolid' (is it truncated?)"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 endloop endfacet\nendsolid\n", 2, 1,
     "a facet with 2 vertices: a facet needs 3"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 1 z endloop endfacet\n", 2, 68,
     "expected a number for a vertex but found 'z': not a number"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 nan\n", 2, 55,
     "expected a number for a vertex but found 'nan': not a number"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 1e999\n", 2, 42,
     "expected a number for a vertex but found '1e999': too large (out of the range of double precision)"},
    {"solid x\nfacet 0 0 1\n", 2, 7, "expected 'normal' after 'facet' but found '0'"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 1 0 endloop\n", 3, 1,
     "the file ends after 'endloop': expected 'endfacet' (is it truncated?)"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 1 0 endloop endfacet\nfoo\n", 3, 1,
     "expected 'facet' or 'endsolid' but found 'foo'"},
    {"solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 verteks 1 0 0\n", 2, 44,
     "expected 'vertex' or 'endloop' but found 'verteks'"},
    {"solid x\nendsolid x\ngarbage\n", 3, 1, "expected 'solid' but found 'garbage'"},
    {"solid x\nfacet\x01 normal\n", 2, 6, "byte 0x01 is not text (is this a binary file?)"},
    {"solid x\nendsolid x\n", 0, 0, "the STL file holds no triangles"},
};

START_TEST(test_ascii_errors_are_located)
{
    mesh_result r;
    mesh_read_text(MESH_FORMAT_STL, ascii_error_cases[_i].text, &r);
    ck_assert_msg(r.status == -1, "case %d accepted", _i);
    ck_assert_msg(r.err.loc.line == ascii_error_cases[_i].line && r.err.loc.column == ascii_error_cases[_i].column,
                  "case %d: at %d:%d, expected %d:%d (%s)", _i, r.err.loc.line, r.err.loc.column,
                  ascii_error_cases[_i].line, ascii_error_cases[_i].column, r.err.message);
    ck_assert_str_eq(r.err.message, ascii_error_cases[_i].message);
    mesh_result_free(&r);
}
END_TEST

/* ---- a binary STL renders like the same corners ---------------------------- */

/* A bumpy ball of float32 corners: 2 x 12 x 24 triangles. */
static float *ball_corners(int *count)
{
    const int stacks = 12, slices = 24;
    float *c = malloc(sizeof *c * 9 * 2 * stacks * slices);
    int i, j, n = 0, k;
    ck_assert_ptr_nonnull(c);
    for (i = 0; i < stacks; i++)
        for (j = 0; j < slices; j++) {
            double p[4][3];
            static const int quad[2][3] = {{0, 1, 2}, {0, 2, 3}};
            int q, a;
            for (q = 0; q < 4; q++) {
                int si = i + (q == 1 || q == 2), sj = j + (q >= 2);
                double theta = RL_PI * si / stacks, phi = 2.0 * RL_PI * sj / slices;
                double radius = 1.0 + 0.1 * sin(5.0 * phi) * sin(3.0 * theta);
                p[q][0] = radius * sin(theta) * cos(phi);
                p[q][1] = radius * sin(theta) * sin(phi);
                p[q][2] = radius * cos(theta) + 1.2;
            }
            for (q = 0; q < 2; q++, n++)
                for (a = 0; a < 3; a++)
                    for (k = 0; k < 3; k++)
                        c[9 * n + 3 * a + k] = (float)p[quad[q][a]][k];
        }
    *count = n;
    return c;
}

static const char scene_head[] = "Globals: picwidth 48 picheight 36 antialiasrec 1 :end\n"
                                 "Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.2 0.3 0.4 :end :end\n";
static const char scene_tail[] = "texture: color 0.9 0.5 0.2 phong 0.7 reflect 0.2 0.2 0.2 :end\n"
                                 "transform: rotate 0 0 30 move 0.2 0 0 :end :end\n"
                                 "Light: location 4 -6 8 :end\n"
                                 "Camera: location 0.5 -4 2.5 viewpoint 0 0 1 :end\n";

static unsigned char *render_scene(const char *path, scene **out)
{
    scene *s;
    rl_error err;
    render_settings rs;
    render_ctx *ctx;
    unsigned char *pixels;
    int y;
    ck_assert_msg(scene_parse_file(path, &s, NULL, &err) == 0, "%s", err.message);
    ck_assert_int_eq(scene_prepare(s, NULL, &err), 0);
    render_settings_from_globals(&rs, &s->globals);
    ctx = render_ctx_new(s, &rs, &err);
    ck_assert_ptr_nonnull(ctx);
    pixels = malloc((size_t)rs.width * rs.height * 3);
    ck_assert_ptr_nonnull(pixels);
    for (y = 0; y < rs.height; y++)
        ck_assert_int_eq(render_row(ctx, y, pixels + (size_t)y * rs.width * 3, &err), 0);
    render_ctx_free(ctx);
    *out = s;
    return pixels;
}

START_TEST(test_binary_stl_renders_like_its_corners)
{
    char *dir = make_temp_dir(), path[1024];
    int count, i, k;
    float *c = ball_corners(&count);
    size_t size;
    unsigned char *file = binary_stl("solid ball", (const float(*)[9])c, (unsigned long)count, (unsigned long)count,
                                     &size), *from_stl, *from_corners;
    FILE *f;
    scene *a, *b;
    object *la, *lb;
    snprintf(path, sizeof path, "%s/ball.stl", dir);
    ck_assert_int_eq(write_whole_file(path, file, size), 0);
    snprintf(path, sizeof path, "%s/stl.rl", dir);
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "%sTrianglelist: stl ball.stl\n%s", scene_head, scene_tail); /* found beside the scene */
    fclose(f);
    from_stl = render_scene(path, &a);
    snprintf(path, sizeof path, "%s/corners.rl", dir);
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "%sTrianglelist:\n", scene_head);
    for (i = 0; i < count; i++) {
        fprintf(f, "corners");
        for (k = 0; k < 9; k++)
            fprintf(f, " %.17g", (double)c[9 * i + k]);
        fprintf(f, "\n");
    }
    fprintf(f, "%s", scene_tail);
    fclose(f);
    from_corners = render_scene(path, &b);
    /* The same mesh: kept triangles, vertices and every corner bit for bit. */
    la = a->objects[1];
    lb = b->objects[1];
    ck_assert_int_eq(trianglelist_count(la), count);
    ck_assert_int_eq(trianglelist_kept_count(la), trianglelist_kept_count(lb));
    ck_assert_int_eq(trianglelist_vertex_count(la), trianglelist_vertex_count(lb));
    ck_assert_int_lt(trianglelist_vertex_count(la), count); /* shared */
    for (i = 0; i < trianglelist_kept_count(la); i++) {
        vec3 ca[3], cb[3];
        trianglelist_corners(la, i, ca);
        trianglelist_corners(lb, i, cb);
        ck_assert_msg(memcmp(ca, cb, sizeof ca) == 0, "triangle %d differs", i);
    }
    ck_assert_msg(memcmp(from_stl, from_corners, 48 * 36 * 3) == 0, "the renders differ");
    scene_free(a);
    scene_free(b);
    free(from_stl);
    free(from_corners);
    free(file);
    free(c);
    remove_tree(dir);
    free(dir);
}
END_TEST

Suite *suite_mesh_stl(void)
{
    Suite *s = suite_create("mesh_stl");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_binary_corners_are_the_floats_exactly);
    tcase_add_test(tc, test_binary_starting_with_solid_is_binary);
    tcase_add_test(tc, test_truncated_binary_starting_with_solid);
    tcase_add_test(tc, test_binary_trailing_bytes_are_ignored_with_a_warning);
    tcase_add_loop_test(tc, test_binary_coordinates_must_be_finite, 0,
                        (int)(sizeof not_finite_cases / sizeof not_finite_cases[0]));
    tcase_add_test(tc, test_binary_header_errors);
    tcase_add_test(tc, test_ascii_facets_solids_and_fans);
    tcase_add_loop_test(tc, test_ascii_errors_are_located, 0,
                        (int)(sizeof ascii_error_cases / sizeof ascii_error_cases[0]));
    tcase_add_test(tc, test_binary_stl_renders_like_its_corners);
    suite_add_tcase(s, tc);
    return s;
}

/* OBJ (src/geom/mesh_obj.c): v, vn and f in all four corner forms,
 * negative indices, polygons fanned, comments and continued lines, one
 * summary warning for what is ignored, and every bad index or number with
 * its line and column. */
#include <stdlib.h>
#include <string.h>

#include "mesh_support.h"

START_TEST(test_vertices_faces_and_fans)
{
    static const char text[] = "# a unit square and a pentagon\n"
                               "v 0 0 0\n"
                               "v 1 0 0\n"
                               "v 1 1 0 1.0\n"            /* w */
                               "v 0 1 0 0.5 0.5 0.5\n"    /* colours */
                               "f 1 2 3 4\n"              /* a quad: two triangles */
                               "v 3 0 0\nv 4 0 0\nv 4 1 0\nv 3.5 2 0\nv 3 1 0\n"
                               "f -5 -4 -3 -2 -1\n";      /* relative: the last five */
    mesh_result r;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_OBJ, text, &r), 0);
    ck_assert_int_eq(r.triangles, 5);
    ck_assert_int_eq(trianglelist_vertex_count(r.list), 9);
    ck_assert_corner(&r, 0, 0, 0, 0, 0);
    ck_assert_corner(&r, 1, 1, 1, 1, 0);
    ck_assert_corner(&r, 1, 2, 0, 1, 0);
    ck_assert_corner(&r, 2, 0, 3, 0, 0);
    ck_assert_corner(&r, 4, 1, 3.5, 2, 0);
    ck_assert_corner(&r, 4, 2, 3, 1, 0);
    ck_assert_int_eq(r.warnings.count, 0);
    ck_assert(!trianglelist_has_normals(r.list));
    mesh_result_free(&r);
}
END_TEST

/* v//vn and v/vt/vn give vertices with the file's (normalised) normal; a
 * position met with two normals becomes two vertices. */
START_TEST(test_normals_are_kept_per_corner)
{
    static const char text[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                               "vt 0 0\nvt 1 0\nvt 0 1\n"
                               "vn 0 0 2\nvn 0.6 0 0.8\n"
                               "f 1//1 2//1 3//2\n"
                               "f 2/2/2 4/1/1 3/3/2\n"
                               "f 1/1 2/2 4/3\n";
    mesh_result r;
    vec3 n;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_OBJ, text, &r), 0);
    ck_assert_int_eq(r.triangles, 3);
    ck_assert(trianglelist_has_normals(r.list));
    /* the four of the v lines (no normal), and five (position, normal)
     * pairs: (0,0,0) 1, (1,0,0) 1, (0,1,0) 2, (1,0,0) 2, (1,1,0) 1 */
    ck_assert_int_eq(trianglelist_vertex_count(r.list), 4 + 5);
    n = trianglelist_corner_normal(r.list, 0, 0);
    ck_assert_vec3_near(n, 0, 0, 1, 0.0);
    n = trianglelist_corner_normal(r.list, 0, 2);
    ck_assert_vec3_near(n, (float)0.6, 0, (float)0.8, 0.0);
    n = trianglelist_corner_normal(r.list, 1, 0);
    ck_assert_vec3_near(n, (float)0.6, 0, (float)0.8, 0.0);
    n = trianglelist_corner_normal(r.list, 2, 1);
    ck_assert_vec3_near(n, 0, 0, 0, 0.0); /* none */
    ck_assert_int_eq(r.warnings.count, 1); /* vt */
    mesh_result_free(&r);
}
END_TEST

START_TEST(test_ignored_statements_one_warning)
{
    static const char text[] = "# made by hand\n"
                               "mtllib box.mtl\n"
                               "o box\n"
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                               "vt 0 0\n"
                               "usemtl red\ns 1\n"
                               "g side\ng top\n"
                               "l 1 2\n"
                               "f 1 2 3 # a comment after a face\n"
                               "cstype bezier\ndeg 3\ncurv 0 1 1 2\nparm u 0 1\nend\n";
    mesh_result r;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_OBJ, text, &r), 0);
    ck_assert_int_eq(r.triangles, 1);
    ck_assert_int_eq(r.warnings.count, 1);
    ck_assert_str_eq(r.warnings.message, "13 statements RayLab does not use ignored, the first on this line: "
                                         "mtllib (1), o (1), vt (1), usemtl (1), s (1), g (2), l (1), cstype (1), "
                                         "and others");
    ck_assert_int_eq(r.warnings.loc.line, 2);
    ck_assert_int_eq(r.warnings.loc.column, 1);
    mesh_result_free(&r);
}
END_TEST

START_TEST(test_continued_lines_and_blank_space)
{
    static const char text[] = "v 0 0 \\\n 0\r\n"
                               "\tv   2 0 0   \r\n"
                               "\n\n"
                               "v 0 2 0\n"
                               "f 1 \\\r\n 2 \\\n3";
    mesh_result r;
    ck_assert_int_eq(mesh_read_text(MESH_FORMAT_OBJ, text, &r), 0);
    ck_assert_int_eq(r.triangles, 1);
    ck_assert_corner(&r, 0, 1, 2, 0, 0);
    ck_assert_corner(&r, 0, 2, 0, 2, 0);
    mesh_result_free(&r);
}
END_TEST

static const struct {
    const char *text;
    size_t size; /* 0: strlen(text) */
    int line, column;
    const char *message;
} error_cases[] = {
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 0, 4, 7,
     "the vertex index of the face corner '0' is 0: OBJ indices count from 1"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 0, 4, 7,
     "the vertex index 4 of the face corner '4' is out of range: 3 vertices so far"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", 0, 4, 3,
     "the vertex index -4 of the face corner '-4' is out of range: 3 vertices so far"},
    {"v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", 0, 3, 7,
     "the vertex index 3 of the face corner '3' is out of range: 2 vertices so far"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 0, 4, 1, "a face with 2 corners: a face needs at least 3"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", 0, 4, 7,
     "the vertex index of the face corner '3x' is not a whole number"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/1\n", 0, 4, 7,
     "the texture coordinate index 1 of the face corner '3/1' is out of range: 0 texture coordinates so far"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", 0, 5, 13,
     "the normal index 2 of the face corner '3//2' is out of range: 1 normal so far"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", 0, 4, 3,
     "the face corner '1/1/1/1' has more than three parts (v/vt/vn)"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n", 0, 4, 3, "expected a vertex index in the face corner '/1'"},
    {"v 0 0\n", 0, 1, 6, "expected a number for a vertex's z but the line ends"},
    {"v 0 0 zero\n", 0, 1, 7, "expected a number for a vertex's z but found 'zero': not a number"},
    {"v 0 inf 0\n", 0, 1, 5, "expected a number for a vertex's y but found 'inf': not a number"},
    {"v 0 0 0\nvn 1 0\n", 0, 2, 7, "expected a number for a normal's z but the line ends"},
    {"v 0 0 0\nv 1\x00 0 0\n", 17, 2, 4, "byte 0x00 is not text (is this a binary file?)"},
    {"# only a comment\n", 0, 0, 0, "the OBJ file holds no triangles"},
    {"# a comment \x01\n", 0, 1, 13, "byte 0x01 is not text (is this a binary file?)"},
    {"mtllib a\x02" "b\n", 0, 1, 9, "byte 0x02 is not text (is this a binary file?)"},
    {"v 0 0 0 \x7f\n", 0, 1, 9, "byte 0x7f is not text (is this a binary file?)"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", 0, 4, 7,
     "the vertex index of the face corner '99999999999999999999' is too large"},
};

START_TEST(test_errors_are_located)
{
    mesh_result r;
    const char *text = error_cases[_i].text;
    mesh_read_bytes(MESH_FORMAT_OBJ, text, error_cases[_i].size ? error_cases[_i].size : strlen(text), &r);
    ck_assert_msg(r.status == -1, "case %d accepted", _i);
    ck_assert_msg(r.err.loc.line == error_cases[_i].line && r.err.loc.column == error_cases[_i].column,
                  "case %d: at %d:%d, expected %d:%d (%s)", _i, r.err.loc.line, r.err.loc.column, error_cases[_i].line,
                  error_cases[_i].column, r.err.message);
    ck_assert_str_eq(r.err.message, error_cases[_i].message);
    ck_assert_str_eq(r.err.loc.file, "mesh.obj");
    mesh_result_free(&r);
}
END_TEST

/* A word longer than the tokenizer takes is an error, not a cut. */
START_TEST(test_long_word)
{
    char text[400];
    mesh_result r;
    memset(text, '1', sizeof text);
    memcpy(text, "v 0 0 ", 6);
    text[sizeof text - 1] = '\0';
    mesh_read_text(MESH_FORMAT_OBJ, text, &r);
    ck_assert_mesh_error(&r, "mesh.obj", 1, 7, "a word longer than 255 characters");
    mesh_result_free(&r);
}
END_TEST

Suite *suite_mesh_obj(void)
{
    Suite *s = suite_create("mesh_obj");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_vertices_faces_and_fans);
    tcase_add_test(tc, test_normals_are_kept_per_corner);
    tcase_add_test(tc, test_ignored_statements_one_warning);
    tcase_add_test(tc, test_continued_lines_and_blank_space);
    tcase_add_loop_test(tc, test_errors_are_located, 0, (int)(sizeof error_cases / sizeof error_cases[0]));
    tcase_add_test(tc, test_long_word);
    suite_add_tcase(s, tc);
    return s;
}

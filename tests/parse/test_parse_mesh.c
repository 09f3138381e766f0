/* The Trianglelist extensions: `stl`, `obj` and `ply` FILE (repeated and
 * mixed with corners, found as image files are: from the current
 * directory, else beside the scene) and `smooth`; what goes wrong with a
 * file is reported at the file's name in the scene or inside the file. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "geom/shape.h"
#include "geom/trianglelist.h"
#include "raylab/parser.h"
#include "support.h"

static const char stl_text[] = "solid t\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 "
                               "endloop endfacet\nendsolid t\n";
static const char obj_text[] = "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 2 3 4\n";
static const char ply_text[] = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n0 0 2\n2 0 2\n0 2 2\n3 0 1 2\n";

typedef struct mesh_scene {
    char *dir;
    char path[1024];
    scene *s;
    rl_error err;
    captured warnings;
} mesh_scene;

static void put_file(const char *dir, const char *name, const char *text)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    ck_assert_int_eq(write_whole_file(path, text, strlen(text)), 0);
}

/* Writes the three meshes and the scene into a fresh directory and parses
 * the scene from there; 0 or -1. */
static int parse_in_dir(mesh_scene *m, const char *scene_text)
{
    rl_diagnostics diag;
    m->dir = make_temp_dir();
    ck_assert_ptr_nonnull(m->dir);
    put_file(m->dir, "t.stl", stl_text);
    put_file(m->dir, "t.obj", obj_text);
    put_file(m->dir, "t.ply", ply_text);
    snprintf(m->path, sizeof m->path, "%s/scene.rl", m->dir);
    put_file(m->dir, "scene.rl", scene_text);
    memset(&diag, 0, sizeof diag);
    memset(&m->warnings, 0, sizeof m->warnings);
    diag.warning = capture_warning;
    diag.user = &m->warnings;
    m->s = NULL;
    return scene_parse_file(m->path, &m->s, &diag, &m->err);
}

static void mesh_scene_free(mesh_scene *m)
{
    scene_free(m->s);
    remove_tree(m->dir);
    free(m->dir);
}

START_TEST(test_files_repeated_and_mixed_with_corners)
{
    mesh_scene m;
    object *list;
    bbox b;
    ck_assert_msg(parse_in_dir(&m, "Trianglelist:\n"
                                   "  stl t.stl\n"
                                   "  corners 5 5 5 6 5 5 5 6 5\n"
                                   "  OBJ t.obj  ply t.ply\n"
                                   "  stl t.stl\n"
                                   "  texture: color 1 0 0 :end\n"
                                   "  transform: move 0 0 10 :end\n"
                                   ":end\n"
                                   "Light: :end\n") == 0,
                  "%s", m.err.message);
    list = m.s->objects[0];
    ck_assert_ptr_eq(list->ops, &trianglelist_ops);
    ck_assert_int_eq(trianglelist_count(list), 1 + 1 + 2 + 1 + 1);
    ck_assert(!trianglelist_is_smooth(list));
    /* stl's (0,0,0) is shared by the second stl, not with obj's (0,0,1) */
    ck_assert_int_eq(trianglelist_vertex_count(list), 3 + 3 + 4 + 3);
    b = object_bounds(list);
    ck_assert_vec3_near(b.lo, 0, 0, 10, 1e-13);
    ck_assert_vec3_near(b.hi, 6, 6, 15, 1e-13);
    ck_assert_int_eq(m.warnings.count, 0);
    mesh_scene_free(&m);
}
END_TEST

START_TEST(test_smooth)
{
    mesh_scene m;
    ck_assert_int_eq(parse_in_dir(&m, "Trianglelist: smooth obj t.obj :end Light: :end"), 0);
    ck_assert(trianglelist_is_smooth(m.s->objects[0]));
    ck_assert_int_eq(trianglelist_count(m.s->objects[0]), 2);
    mesh_scene_free(&m);
    /* smooth alone: 4.2.6's default triangle, smooth */
    ck_assert_int_eq(parse_in_dir(&m, "Trianglelist: smooth :end Light: :end"), 0);
    ck_assert_int_eq(trianglelist_count(m.s->objects[0]), 1);
    mesh_scene_free(&m);
}
END_TEST

/* From the current directory first, then beside the scene. */
START_TEST(test_files_are_found_as_images_are)
{
    mesh_scene m;
    char here[64];
    FILE *f;
    snprintf(here, sizeof here, "raylab-test-mesh-%ld.obj", (long)getpid());
    ck_assert_int_eq(parse_in_dir(&m, "Trianglelist: obj t.obj :end Light: :end"), 0); /* beside the scene */
    ck_assert_int_eq(trianglelist_count(m.s->objects[0]), 2);
    scene_free(m.s);
    m.s = NULL;
    /* the same name in the current directory wins */
    f = fopen(here, "w");
    ck_assert_ptr_nonnull(f);
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", f);
    fclose(f);
    {
        char text[256];
        rl_error err;
        snprintf(text, sizeof text, "Trianglelist: obj %s :end Light: :end", here);
        put_file(m.dir, here, obj_text);
        put_file(m.dir, "scene.rl", text);
        ck_assert_int_eq(scene_parse_file(m.path, &m.s, NULL, &err), 0);
        ck_assert_int_eq(trianglelist_count(m.s->objects[0]), 1);
    }
    remove(here);
    mesh_scene_free(&m);
}
END_TEST

/* The tests' environment names the platform layer (tests/CMakeLists.txt). */
static int platform_is_iso(void)
{
    const char *layer = getenv("RAYLAB_PLATFORM");
    return layer && strcmp(layer, "iso") == 0;
}

/* Every error is at the file's name in the scene; one inside the file
 * names its place there first ("DIR/t.obj:1:1: ..."). */
static const struct {
    const char *scene;
    int line, column;
    const char *mesh_place; /* after the directory; NULL: not in a mesh */
    const char *message;
} error_cases[] = {
    {"Trianglelist:\n  stl missing.stl\n:end Light: :end", 2, 7, NULL, "cannot read the STL file 'missing.stl': "},
    /* (the ISO platform layer cannot tell a directory from a file: reading it fails instead) */
    {"Trianglelist:\n  obj .\n:end Light: :end", 2, 7, NULL, "cannot read the OBJ file '.': "},
    {"Trianglelist:\n  ply t.obj\n:end Light: :end", 2, 7, "/t.obj:1:1: ",
     "not a PLY file (it does not start with 'ply')"},
    {"Trianglelist:\n  obj t.ply\n:end Light: :end", 2, 7, "/t.ply: ", "the OBJ file holds no triangles"},
    {"Trianglelist:\n  stl t.obj\n:end Light: :end", 2, 7, "/t.obj: ",
     "not an STL file: it is shorter than 84 bytes and does not start with 'solid'"},
    {"Trianglelist:\n  stl\n:end Light: :end", 3, 1, NULL, "expected a file name for the STL mesh"},
    {"Trianglelist:\n  stl t.stl smoothly\n:end Light: :end", 2, 13, NULL,
     "unknown keyword 'smoothly' in Trianglelist"},
};

START_TEST(test_errors)
{
    mesh_scene m;
    const char *message;
    ck_assert_int_eq(parse_in_dir(&m, error_cases[_i].scene), -1);
    ck_assert_ptr_null(m.s);
    ck_assert_str_eq(m.err.loc.file, m.path);
    ck_assert_msg(m.err.loc.line == error_cases[_i].line && m.err.loc.column == error_cases[_i].column,
                  "case %d: at %d:%d, expected %d:%d: %s", _i, m.err.loc.line, m.err.loc.column, error_cases[_i].line,
                  error_cases[_i].column, m.err.message);
    message = m.err.message;
    if (error_cases[_i].mesh_place) {
        size_t n = strlen(m.dir);
        ck_assert_msg(strncmp(message, m.dir, n) == 0, "case %d: '%s' does not name the mesh", _i, message);
        message += n;
        ck_assert_msg(strncmp(message, error_cases[_i].mesh_place, strlen(error_cases[_i].mesh_place)) == 0,
                      "case %d: '%s', expected '%s'", _i, message, error_cases[_i].mesh_place);
        message += strlen(error_cases[_i].mesh_place);
    }
    ck_assert_msg(strncmp(message, error_cases[_i].message, strlen(error_cases[_i].message)) == 0,
                  "case %d: '%s', expected '%s...'", _i, message, error_cases[_i].message);
    if (strstr(error_cases[_i].scene, "obj .") && !platform_is_iso())
        ck_assert_str_eq(message, "cannot read the OBJ file '.': it is not a regular file");
    mesh_scene_free(&m);
}
END_TEST

Suite *suite_parse_mesh(void)
{
    Suite *s = suite_create("parse_mesh");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_files_repeated_and_mixed_with_corners);
    tcase_add_test(tc, test_smooth);
    tcase_add_test(tc, test_files_are_found_as_images_are);
    tcase_add_loop_test(tc, test_errors, 0, (int)(sizeof error_cases / sizeof error_cases[0]));
    suite_add_tcase(s, tc);
    return s;
}

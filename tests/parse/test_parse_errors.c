/* Every class of scene error is reported at its exact line and column with
 * a message saying what was found and what was expected. */
#include <stdlib.h>
#include <string.h>

#include "raylab/parser.h"
#include "support.h"

typedef struct error_case {
    const char *text;
    int line, column;
    const char *message; /* a part of the expected message */
} error_case;

#define L " Light: :end"

static const error_case cases[] = {
    /* empty and comment-only files, no light */
    {"", 1, 1, "the scene has no objects"},
    {"# only a comment\n", 2, 1, "the scene has no objects"},
    {"Light: :end", 1, 12, "the scene has no objects"},
    {"Sphere: :end\n", 2, 1, "the scene has no Light section"},
    /* unterminated sections, stray :end, unknown sections and keywords */
    {"Sphere:\n  radius 2\n", 3, 1, "unterminated section 'Sphere:' (opened at line 1)"},
    {"Sphere: texture: color 1 1 1 :end", 1, 34, "unterminated section 'Sphere:' (opened at line 1)"},
    {":end", 1, 1, "':end' without a section to close"},
    {"Sphere: :end :end" L, 1, 14, "':end' without a section to close"},
    {"Spere: :end" L, 1, 1, "unknown section 'Spere:' in the scene (did you mean 'sphere:'?)"},
    {"sphere radius 1 :end" L, 1, 1, "'sphere' must be written 'sphere:'"},
    {"radius 2" L, 1, 1, "expected a section such as 'Sphere:' or 'Light:' but found 'radius'"},
    {"Sphere:\n  raduis 2\n:end" L, 2, 3, "unknown keyword 'raduis' in Sphere (did you mean 'radius'?): expected centre, center, radius, texture:"},
    {"Sphere: Light: :end :end", 1, 9, "unknown section 'Light:' in Sphere"},
    {"Globals: picwidth 320 Sphere: :end" L, 1, 23, "unknown section 'Sphere:' in Globals"},
    {"Light: brightness 2 :end Sphere: :end", 1, 8, "unknown keyword 'brightness' in Light"},
    {"Camera: lookat 0 0 0 :end Sphere: :end" L, 1, 9, "unknown keyword 'lookat' in Camera"},
    {"Sphere: texture: shiny :end :end" L, 1, 18, "unknown keyword 'shiny' in texture"},
    {"Sphere: transform: spin 1 2 3 :end :end" L, 1, 20, "unknown keyword 'spin' in transform"},
    /* missing and malformed numbers */
    {"Sphere: centre 1 2 :end" L, 1, 20, "expected a number for the sphere's centre (z) but found ':end'"},
    {"Sphere: radius abc :end" L, 1, 16, "expected a number for the sphere's radius but found 'abc': not a number"},
    {"Sphere: radius 1e999 :end" L, 1, 16, "too large"},
    {"Sphere: radius -1e999 :end" L, 1, 16, "too large"},
    {"Sphere: radius nan :end" L, 1, 16, "not a number"},
    {"Sphere: radius inf :end" L, 1, 16, "not a number"},
    {"Sphere: radius 2#big :end" L, 1, 16, "separated from a number by white space"},
    {"Sphere: radius 1,5 :end" L, 1, 16, "not a number"},
    {"Globals: picwidth 320.5 :end Sphere: :end" L, 1, 19, "expected a whole number for picwidth but found '320.5': not a whole number"},
    {"Globals: picwidth 99999999999999999999 :end Sphere: :end" L, 1, 19, "too large"},
    {"Globals: picheight x :end Sphere: :end" L, 1, 20, "not a number"},
    /* out-of-range values */
    {"Sphere: radius -1 :end" L, 1, 16, "the sphere's radius must be greater than 0, not -1"},
    {"Sphere: radius 0 :end" L, 1, 16, "the sphere's radius must be greater than 0, not 0"},
    {"Ellipsoid: radius 1 0 1 :end" L, 1, 21, "the ellipsoid's radius (y) must be greater than 0"},
    {"Disc: radius -2 :end" L, 1, 14, "the disc's radius must be greater than 0"},
    {"Cylinder: radius 0 :end" L, 1, 18, "the cylinder's radius must be greater than 0"},
    {"Cone: radius start -1 end 1 :end" L, 1, 20, "the cone's start radius must be 0 or more"},
    {"Cone: radius start 0 end 0 :end" L, 1, 1, "a cone needs a radius greater than 0"},
    {"Cone: radius 1 :end" L, 1, 14, "'radius start <r> end <r>'"},
    {"Cylinder: end 1 1 1 height 2 :end" L, 1, 21, "either 'end' or RayLab 1.0's 'height'"},
    {"Plane: normal 0 0 0 :end" L, 1, 15, "the plane's normal must not be the zero vector"},
    {"Disc: normal 0 0 0 :end" L, 1, 14, "the disc's normal must not be the zero vector"},
    {"Sphere: transform: scale 1 0 1 :end :end" L, 1, 28, "scale (y) must be greater than 0, not 0"},
    {"Sphere: transform: scale -1 1 1 :end :end" L, 1, 26, "scale (x) must be greater than 0"},
    {"Globals: picwidth 0 :end Sphere: :end" L, 1, 19, "picwidth must be between 1 and 1000000, not 0"},
    {"Globals: recdepth 0 :end Sphere: :end" L, 1, 19, "recdepth must be between 1"},
    {"Globals: antialiasrec 5 :end Sphere: :end" L, 1, 23, "antialiasrec must be between 0 and 4, not 5"},
    {"Globals: antialiasthreshold 3.5 :end Sphere: :end" L, 1, 29, "antialiasthreshold must be between 0 and 3"},
    {"Globals: antialiasjitter -0.1 :end Sphere: :end" L, 1, 26, "antialiasjitter must be between 0 and 1"},
    {"Globals: backgroundcolor 0 1.5 0 :end Sphere: :end" L, 1, 28, "backgroundcolor (green) must be between 0 and 1, not 1.5"},
    {"Globals: format gif :end Sphere: :end" L, 1, 17, "unknown format 'gif': expected iff, tga, ppm, png or none"},
    {"Globals: rendermethod slow :end Sphere: :end" L, 1, 23, "unknown render method 'slow'"},
    {"Sphere: texture: color 1 0.3 2 :end :end" L, 1, 30, "color (blue) must be between 0 and 1, not 2"},
    {"Sphere: texture: diffuse 1.2 :end :end" L, 1, 26, "diffuse must be between 0 and 1"},
    {"Sphere: texture: ambient -1 :end :end" L, 1, 26, "ambient must be between 0 and 1"},
    {"Sphere: texture: phongsize -3 :end :end" L, 1, 28, "phongsize must be 0 or more"},
    {"Sphere: texture: ior 0.5 :end :end" L, 1, 22, "ior must be between 1 and"},
    {"Sphere: texture: turbulence -1 :end :end" L, 1, 29, "turbulence must be 0 or more"},
    {"Sphere: texture: reflect 0 0 1.1 :end :end" L, 1, 30, "reflect (blue) must be between 0 and 1"},
    {"Sphere: texture: filter 2 0 0 :end :end" L, 1, 25, "filter (red) must be between 0 and 1"},
    {"Sphere: texture: pattern stripes :end :end" L, 1, 26, "unknown pattern 'stripes': expected checker, circles"},
    {"Light: softness 101 :end Sphere: :end", 1, 17, "softness must be between 0 and 100"},
    {"Light: jitter 2 :end Sphere: :end", 1, 15, "the light's jitter must be between 0 and 1"},
    {"Light: size -1 :end Sphere: :end", 1, 13, "the light's size must be 0 or more"},
    {"Light: color 1 1 2 :end Sphere: :end", 1, 18, "the light's color (blue) must be between 0 and 1"},
    {"Camera: aspect 4 0 5 :end Sphere: :end" L, 1, 18, "the camera's aspect (y) must be greater than 0"},
    {"Camera: location 1 2 3 viewpoint 1 2 3 :end Sphere: :end" L, 1, 40, "the camera's viewpoint is its location"},
    /* colormaps (4.4.2) */
    {"Sphere: texture: colormap 2 0 1 1 1 0.5 0 0 0 :end :end" L, 1, 37, "the last colormap entry must be at 1.0, not 0.5"},
    {"Sphere: texture: colormap 2 0.1 1 1 1 1 0 0 0 :end :end" L, 1, 29, "the first colormap entry must be at 0.0, not 0.1"},
    {"Sphere: texture: colormap 3 0 1 1 1 0.6 0 0 0 0.5 1 1 1 :end :end" L, 1, 47, "ascending order: 0.5 comes after 0.6"},
    {"Sphere: texture: colormap 3 0 1 1 1 1 0 0 0 :end :end" L, 1, 45, "expected a number for the position of colormap entry 3 of 3 but found ':end'"},
    {"Sphere: texture: colormap 1 0 1 1 1 :end :end" L, 1, 27, "the number of colormap entries must be between 2 and"},
    {"Sphere: texture: colormap 2 0 1 1 :end :end" L, 1, 35, "the colour of colormap entry 1 of 2 (blue) but found ':end'"},
    {"Sphere: texture: colormap 2 0 1 2 1 1 0 0 0 :end :end" L, 1, 33, "the colour of colormap entry 1 of 2 (green) must be between 0 and 1, not 2"},
    {"Sphere: texture: colormap 2 0 1 1 1 1.5 0 0 0 :end :end" L, 1, 37, "the position of colormap entry 2 of 2 must be between 0 and 1, not 1.5"},
    {"Sphere: centre 1 x 3 :end" L, 1, 18, "expected a number for the sphere's centre (y) but found 'x': not a number"},
    /* transforms */
    {"Sphere: transform: whirl 2.5 0.3 :end :end" L, 1, 20, "whirl is a texture transform (4.6.4): it cannot transform an object"},
    {"Sphere: transform: twist 2 :end :end" L, 1, 20, "twist is a texture transform"},
    {"Deftransform: twist 2 :end Sphere: :end" L, 1, 15, "twist is a texture transform"},
    {"Sphere: texture: transform: twist 0 :end :end :end" L, 1, 35, "the twist's height (of one full turn, 4.6.5) must not be 0"},
    {"Sphere: texture: transform: whirl 0 1 :end :end :end" L, 1, 35, "the whirl's radius must be greater than 0"},
    /* bounding volumes (4.8.1) */
    {"Sphere: bounding box: corners 0 0 0 1 1 1 texture: :end :end :end" L, 1, 43, "unknown section 'texture:' in a bounding box (only shape data is allowed, 4.8.1)"},
    {"Sphere: bounding sphere: transform: :end :end :end" L, 1, 26, "in a bounding sphere (only shape data"},
    {"Sphere: bounding cylinder: :end :end" L, 1, 18, "expected 'box:' or 'sphere:' after 'bounding'"},
    {"Sphere: bounding sphere: radius 0 :end :end" L, 1, 33, "the radius of the bounding sphere must be greater than 0"},
    /* CSG (4.3) */
    {"Csg: Triangle: :end and Sphere: :end :end" L, 1, 6, "a Triangle cannot be part of a Csg: it has no inside"},
    {"Csg: Sphere: :end or Trianglelist: :end :end" L, 1, 22, "a Trianglelist cannot be part of a Csg"},
    {"Csg: Sphere: :end minus Disc: :end :end" L, 1, 25, "a Disc cannot be part of a Csg"},
    {"Csg: Sphere: :end and Sphere: :end or Sphere: :end :end" L, 1, 36, "mixed operators in one Csg: 'or' after 'and'"},
    {"Csg: Sphere: :end plus Sphere: :end minus Sphere: :end :end" L, 1, 37, "mixed operators in one Csg: 'minus' after 'plus'"},
    {"Csg: Sphere: :end :end" L, 1, 19, "a Csg needs at least two shapes"},
    {"Csg: :end" L, 1, 6, "expected a shape (Plane:, Sphere:"},
    {"Csg: Sphere: :end Box: :end :end" L, 1, 19, "expected an operator (and, or, minus, plus) between the shapes"},
    {"Csg: Sphere: :end and :end" L, 1, 23, "expected a shape"},
    {"Csg: Sphere: :end and Box: :end texture: :end :end" L, 1, 33, "a Csg cannot have a texture"},
    {"Csg: Sphere: :end and Box: :end noshadow and Box: :end :end" L, 1, 42, "'and' after the general keywords"},
    {"Csg: Sphere: :end and Box: :end xor Box: :end :end" L, 1, 33, "unknown keyword 'xor' in Csg"},
    {"Triangle: invert :end" L, 1, 11, "a Triangle cannot be inverted"},
    {"Disc: invert :end" L, 1, 7, "a Disc cannot be inverted"},
    /* images */
    {"Sphere: texture: image: tile :end :end :end" L, 1, 30, "the image section has no file"},
    {"Sphere: texture: image: iff /nonexistent/x.iff :end :end :end" L, 1, 29, "cannot use image '/nonexistent/x.iff'"},
    {"Sphere: texture: image: iff a.iff matype flat :end :end :end" L, 1, 29, "cannot use image"},
    {"Sphere: texture: image: maptype flat :end :end :end" L, 1, 33, "unknown map type 'flat': expected planar, spherical or cylindrical"},
    {"Sphere: texture: image: gif x.gif :end :end :end" L, 1, 25, "unknown keyword 'gif' in image"},
    /* bytes */
    {"Sphere: radius \x01 :end" L, 1, 16, "invalid character 0x01"},
};

START_TEST(error_at_line_and_column)
{
    const error_case *c = &cases[_i];
    scene *s = NULL;
    rl_error err;
    memset(&err, 0, sizeof err);
    ck_assert_msg(scene_parse_text("bad.rl", c->text, strlen(c->text), &s, NULL, &err) != 0, "case %d parsed: %s", _i,
                  c->text);
    ck_assert_ptr_null(s);
    ck_assert_str_eq(err.loc.file, "bad.rl");
    ck_assert_msg(err.loc.line == c->line && err.loc.column == c->column,
                  "case %d: '%s' reported at %d:%d (%s), expected %d:%d", _i, c->text, err.loc.line, err.loc.column,
                  err.message, c->line, c->column);
    ck_assert_msg(strstr(err.message, c->message) != NULL, "case %d: '%s'\n  message: %s\n  expected: %s", _i,
                  c->text, err.message, c->message);
}
END_TEST

START_TEST(nul_byte_reported)
{
    static const char text[] = "Sphere:\n  radius 2\0\n:end";
    scene *s = NULL;
    rl_error err;
    ck_assert_int_eq(scene_parse_text("bad.rl", text, sizeof text - 1, &s, NULL, &err), -1);
    ck_assert_int_eq(err.loc.line, 2);
    ck_assert_int_eq(err.loc.column, 11);
    ck_assert_ptr_nonnull(strstr(err.message, "NUL byte"));
}
END_TEST

START_TEST(nesting_is_capped)
{
    /* 20 000 nested Csg sections must not exhaust the stack. */
    const int depth = 20000;
    size_t size = (size_t)depth * 5 + 64, used = 0;
    char *text = malloc(size);
    scene *s = NULL;
    rl_error err;
    int i;
    ck_assert_ptr_nonnull(text);
    for (i = 0; i < depth; i++) {
        memcpy(text + used, "Csg: ", 5);
        used += 5;
    }
    text[used] = '\0';
    ck_assert_int_eq(scene_parse_text("deep.rl", text, used, &s, NULL, &err), -1);
    ck_assert_int_eq(err.loc.line, 1);
    ck_assert_int_eq(err.loc.column, 5 * PARSER_MAX_NESTING + 1);
    ck_assert_ptr_nonnull(strstr(err.message, "nested more than 256 deep"));
    free(text);
}
END_TEST

START_TEST(missing_file)
{
    scene *s = NULL;
    rl_error err;
    ck_assert_int_eq(scene_parse_file("/nonexistent/scene.rl", &s, NULL, &err), -1);
    ck_assert_int_eq(err.loc.line, 0);
    ck_assert_str_eq(err.loc.file, "/nonexistent/scene.rl");
    ck_assert_ptr_nonnull(strstr(err.message, "cannot open the scene file: No such file or directory"));
}
END_TEST

Suite *suite_parse_errors(void)
{
    Suite *s = suite_create("parse_errors");
    TCase *tc = tcase_create("errors");
    tcase_add_loop_test(tc, error_at_line_and_column, 0, (int)(sizeof cases / sizeof cases[0]));
    tcase_add_test(tc, nul_byte_reported);
    tcase_add_test(tc, nesting_is_capped);
    tcase_add_test(tc, missing_file);
    suite_add_tcase(s, tc);
    return s;
}

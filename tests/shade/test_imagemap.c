/* 4.4.11 image maps: planar, spherical and cylindrical mappings, tile and
 * notile, nearest and bilinear texels, on small rasters built here. */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "raylab/texture.h"
#include "support.h"

#define ck_assert_rgb_near(c, er, eg, eb, tol, what)                                                           \
    do {                                                                                                        \
        rgb c_ = (c);                                                                                           \
        ck_assert_msg(fabs(c_.r - (er)) <= (tol) && fabs(c_.g - (eg)) <= (tol) && fabs(c_.b - (eb)) <= (tol), \
                      "%s: got (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", what, c_.r, c_.g, c_.b,  \
                      (double)(er), (double)(eg), (double)(eb));                                                \
    } while (0)

/* 2x2, rows top first: red green / blue white. So the lower-left texel
 * (u, v near 0) is blue and the upper-right green. */
static unsigned char quad_pixels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
static const raster quad = {2, 2, quad_pixels};

/* 4x2: column c of the top row is (50(c+1), 0, 0), of the bottom row
 * (0, 50(c+1), 0). */
static unsigned char strip_pixels[24] = {50, 0, 0, 100, 0, 0, 150, 0, 0, 200, 0, 0,
                                         0, 50, 0, 0, 100, 0, 0, 150, 0, 0, 200, 0};
static const raster strip = {4, 2, strip_pixels};

static image_map map_of(const raster *image, image_mapping mapping, int tile, int interpolate)
{
    image_map m;
    image_map_init(&m);
    m.image = image;
    m.mapping = mapping;
    m.tile = tile;
    m.interpolate = interpolate;
    return m;
}

typedef struct uv_case {
    int tile, interpolate;
    vec3 p;
    int found;
    rgb expected;
} uv_case;

#define BLUE {0, 0, 1}
#define WHITE {1, 1, 1}
#define RED {1, 0, 0}
#define GREEN {0, 1, 0}
#define NOTHING {-1, -1, -1}

static const uv_case planar_cases[] = {
    /* nearest, tiled: the texel containing (x, y); z is ignored */
    {1, 0, {0.25, 0.25, 0}, 1, BLUE},     {1, 0, {0.75, 0.25, 0}, 1, WHITE},
    {1, 0, {0.25, 0.75, 0}, 1, RED},      {1, 0, {0.75, 0.75, 0}, 1, GREEN},
    {1, 0, {0.0, 0.0, 0}, 1, BLUE},       {1, 0, {0.999, 0.999, 100}, 1, GREEN},
    {1, 0, {0.5, 0.5, -3}, 1, GREEN},     {1, 0, {0.25, 0.25, -1e9}, 1, BLUE},
    /* tiled: repeats over the plane */
    {1, 0, {1.25, 0.25, 0}, 1, BLUE},     {1, 0, {-0.75, -0.25, 0}, 1, RED},
    {1, 0, {3.75, 2.75, 0}, 1, GREEN},    {1, 0, {-1e-20, 0.25, 0}, 1, WHITE},
    /* notile: only [0,1)^2 */
    {0, 0, {0.25, 0.25, 0}, 1, BLUE},     {0, 0, {0.0, 0.0, 0}, 1, BLUE},
    {0, 0, {1.25, 0.25, 0}, 0, NOTHING},  {0, 0, {-0.01, 0.5, 0}, 0, NOTHING},
    {0, 0, {0.5, 1.0, 0}, 0, NOTHING},    {0, 0, {1.0, 0.5, 0}, 0, NOTHING},
    {0, 0, {0.5, -1e-300, 0}, 0, NOTHING},
    /* bilinear: exact at texel centres, averages between them */
    {1, 1, {0.25, 0.25, 0}, 1, BLUE},     {1, 1, {0.75, 0.75, 0}, 1, GREEN},
    {1, 1, {0.5, 0.5, 0}, 1, {0.5, 0.5, 0.5}}, {1, 1, {0.5, 0.25, 0}, 1, {0.5, 0.5, 1.0}},
    {1, 1, {0.25, 0.5, 0}, 1, {0.5, 0.0, 0.5}}, {1, 1, {0.375, 0.25, 0}, 1, {0.25, 0.25, 1.0}},
    /* tiled bilinear wraps across the edge: x = 0 lies half-way between
     * the last column and the first */
    {1, 1, {0.0, 0.25, 0}, 1, {0.5, 0.5, 1.0}}, {1, 1, {1.0, 0.25, 0}, 1, {0.5, 0.5, 1.0}},
    {1, 1, {0.25, 0.0, 0}, 1, {0.5, 0.0, 0.5}},
    /* notile bilinear clamps at the edge */
    {0, 1, {0.0, 0.25, 0}, 1, BLUE},      {0, 1, {0.1, 0.1, 0}, 1, BLUE},
    {0, 1, {0.9, 0.9, 0}, 1, GREEN}};

START_TEST(planar_mapping)
{
    const uv_case *c = &planar_cases[_i];
    image_map m = map_of(&quad, MAPPING_PLANAR, c->tile, c->interpolate);
    rgb out = rgb_make(-1, -1, -1);
    char what[128];
    int found = image_map_lookup(&m, c->p, &out);
    snprintf(what, sizeof what, "planar %s %s at (%g, %g, %g)", c->tile ? "tile" : "notile",
             c->interpolate ? "interpolate" : "nointerpolate", c->p.x, c->p.y, c->p.z);
    ck_assert_msg(found == c->found, "%s: found %d", what, found);
    ck_assert_rgb_near(out, c->expected.r, c->expected.g, c->expected.b, 1e-15, what);
    image_map_free(&m);
}
END_TEST

/* The strip's texel as (column, row from the bottom), from its colour. */
static void strip_texel_of(rgb c, int *column, int *row_from_bottom)
{
    double value = c.r > 0.0 ? c.r : c.g;
    *column = (int)floor(value * 255.0 / 50.0 + 0.5) - 1;
    *row_from_bottom = c.r > 0.0 ? 1 : 0;
}

typedef struct wrap_case {
    image_mapping mapping;
    int tile;
    vec3 p;
    int found, column, row_from_bottom;
} wrap_case;

static const wrap_case wrap_cases[] = {
    /* spherical: the centre (u = 0.5, column 2) faces -y; from there +x is
     * on the right (u 0.75, column 3) and -x on the left (u 0.25, column 1);
     * the seam (u = 0) is at +y */
    {MAPPING_SPHERICAL, 1, {0, -1, 0.1}, 1, 2, 1},
    {MAPPING_SPHERICAL, 1, {0, -1, -0.1}, 1, 2, 0},
    {MAPPING_SPHERICAL, 1, {0, -5, 0.5}, 1, 2, 1},
    {MAPPING_SPHERICAL, 1, {1, -0.001, 0.1}, 1, 2, 1},
    {MAPPING_SPHERICAL, 1, {1, 0.001, 0.1}, 1, 3, 1},
    {MAPPING_SPHERICAL, 1, {1, 0.2, 0.1}, 1, 3, 1},
    {MAPPING_SPHERICAL, 1, {-1, -0.2, 0.1}, 1, 1, 1},
    {MAPPING_SPHERICAL, 1, {-0.001, 1, 0.1}, 1, 0, 1},
    {MAPPING_SPHERICAL, 1, {0.001, 1, 0.1}, 1, 3, 1},
    /* poles: north is the top row, south the bottom */
    {MAPPING_SPHERICAL, 1, {0, 0, 1}, 1, 0, 1},
    {MAPPING_SPHERICAL, 1, {0, 0, -1}, 1, 0, 0},
    {MAPPING_SPHERICAL, 1, {0.01, -0.01, 1}, 1, 2, 1},
    {MAPPING_SPHERICAL, 1, {-0.01, -0.01, -1}, 1, 1, 0},
    /* tile and notile make no difference */
    {MAPPING_SPHERICAL, 0, {0, -1, 0.1}, 1, 2, 1},
    {MAPPING_SPHERICAL, 0, {0, 3, -2}, 1, 0, 0},
    /* cylindrical: the same turn around z, v = z */
    {MAPPING_CYLINDRICAL, 1, {0, -1, 0.75}, 1, 2, 1},
    {MAPPING_CYLINDRICAL, 1, {0, -1, 0.25}, 1, 2, 0},
    {MAPPING_CYLINDRICAL, 1, {2, 0.3, 0.25}, 1, 3, 0},
    {MAPPING_CYLINDRICAL, 1, {-2, -0.3, 0.25}, 1, 1, 0},
    {MAPPING_CYLINDRICAL, 1, {0.001, 1, 0.25}, 1, 3, 0},
    {MAPPING_CYLINDRICAL, 1, {-0.001, 1, 0.25}, 1, 0, 0},
    /* tiled: repeats every unit of z */
    {MAPPING_CYLINDRICAL, 1, {0, -1, 1.75}, 1, 2, 1},
    {MAPPING_CYLINDRICAL, 1, {0, -1, -0.25}, 1, 2, 1},
    {MAPPING_CYLINDRICAL, 1, {0, -1, 7.25}, 1, 2, 0},
    /* notile: only 0 <= z < 1 */
    {MAPPING_CYLINDRICAL, 0, {0, -1, 0.0}, 1, 2, 0},
    {MAPPING_CYLINDRICAL, 0, {0, -1, 0.75}, 1, 2, 1},
    {MAPPING_CYLINDRICAL, 0, {0, -1, 1.0}, 0, -1, -1},
    {MAPPING_CYLINDRICAL, 0, {0, -1, 1.75}, 0, -1, -1},
    {MAPPING_CYLINDRICAL, 0, {0, -1, -0.25}, 0, -1, -1}};

START_TEST(wrapped_mappings)
{
    const wrap_case *c = &wrap_cases[_i];
    image_map m = map_of(&strip, c->mapping, c->tile, 0);
    rgb out = rgb_make(0, 0, 0);
    int found = image_map_lookup(&m, c->p, &out), column = -1, row = -1;
    if (found)
        strip_texel_of(out, &column, &row);
    ck_assert_msg(found == c->found && column == c->column && row == c->row_from_bottom,
                  "%s %s at (%g, %g, %g): found %d, texel (%d, %d), expected %d, (%d, %d)",
                  c->mapping == MAPPING_SPHERICAL ? "spherical" : "cylindrical", c->tile ? "tile" : "notile", c->p.x,
                  c->p.y, c->p.z, found, column, row, c->found, c->column, c->row_from_bottom);
    image_map_free(&m);
}
END_TEST

/* Bilinear across the seam at +y: u = 0 is half-way between the last
 * column and the first. Column centres are at u = 0.125 + c/4. */
START_TEST(wrapped_bilinear_crosses_the_seam)
{
    image_map cyl = map_of(&strip, MAPPING_CYLINDRICAL, 1, 1), sph = map_of(&strip, MAPPING_SPHERICAL, 1, 1);
    rgb out;
    ck_assert(image_map_lookup(&cyl, vec3_make(0, 1, 0.25), &out));
    ck_assert_rgb_near(out, 0.0, 125.0 / 255.0, 0.0, 1e-12, "cylindrical bilinear at the seam, bottom row");
    ck_assert(image_map_lookup(&cyl, vec3_make(0, 1, 0.75), &out));
    ck_assert_rgb_near(out, 125.0 / 255.0, 0.0, 0.0, 1e-12, "cylindrical bilinear at the seam, top row");
    /* v = 0.5 (the equator) is between the rows; u = 0.5 is between
     * columns 1 and 2 */
    ck_assert(image_map_lookup(&sph, vec3_make(0, -1, 0), &out));
    ck_assert_rgb_near(out, 62.5 / 255.0, 62.5 / 255.0, 0.0, 1e-12, "spherical bilinear facing -y");
    /* the poles clamp to their row instead of wrapping to the other pole */
    ck_assert(image_map_lookup(&sph, vec3_make(0, -1e-9, 1), &out));
    ck_assert_rgb_near(out, 125.0 / 255.0, 0.0, 0.0, 1e-6, "spherical bilinear at the north pole");
    image_map_free(&cyl);
    image_map_free(&sph);
}
END_TEST

/* The image's own transforms apply before the mapping. */
START_TEST(image_transforms_apply_first)
{
    image_map m = map_of(&quad, MAPPING_PLANAR, 0, 0);
    xform s = xform_scale(vec3_make(2, 2, 1));
    rgb out;
    ck_assert_int_eq(warp_append_affine(&m.warp, &s), 0);
    ck_assert(image_map_lookup(&m, vec3_make(1.5, 0.5, 0), &out));
    ck_assert_rgb_near(out, 1, 1, 1, 0.0, "scaled image at (1.5, 0.5)");
    ck_assert(!image_map_lookup(&m, vec3_make(2.5, 0.5, 0), &out));
    image_map_free(&m);
}
END_TEST

START_TEST(missing_image_gives_nothing)
{
    image_map m = map_of(NULL, MAPPING_PLANAR, 1, 0);
    raster empty = {0, 0, NULL};
    rgb out = rgb_make(7, 7, 7);
    ck_assert(!image_map_lookup(&m, vec3_make(0.5, 0.5, 0), &out));
    m.image = &empty;
    ck_assert(!image_map_lookup(&m, vec3_make(0.5, 0.5, 0), &out));
    ck_assert(out.r == 7 && out.g == 7 && out.b == 7);
}
END_TEST

START_TEST(defaults_and_copy)
{
    image_map m, copy;
    xform t = xform_move(vec3_make(1, 0, 0));
    image_map_init(&m);
    ck_assert(m.image == NULL);
    ck_assert_int_eq(m.mapping, MAPPING_PLANAR);
    ck_assert_int_eq(m.tile, 1);
    ck_assert_int_eq(m.interpolate, 0);
    ck_assert_int_eq(m.warp.count, 0);
    m.image = &quad;
    ck_assert_int_eq(warp_append_affine(&m.warp, &t), 0);
    ck_assert_int_eq(image_map_copy(&copy, &m), 0);
    ck_assert_ptr_eq(copy.image, &quad);
    ck_assert_ptr_ne(copy.warp.steps, m.warp.steps);
    ck_assert_int_eq(copy.warp.count, 1);
    image_map_free(&m);
    ck_assert_vec3_near(warp_to_local(&copy.warp, vec3_make(1, 0, 0)), 0, 0, 0, 0.0);
    image_map_free(&copy);
}
END_TEST

Suite *suite_imagemap(void)
{
    Suite *s = suite_create("imagemap");
    TCase *tc = tcase_create("imagemap");
    tcase_add_loop_test(tc, planar_mapping, 0, (int)(sizeof planar_cases / sizeof planar_cases[0]));
    tcase_add_loop_test(tc, wrapped_mappings, 0, (int)(sizeof wrap_cases / sizeof wrap_cases[0]));
    tcase_add_test(tc, wrapped_bilinear_crosses_the_seam);
    tcase_add_test(tc, image_transforms_apply_first);
    tcase_add_test(tc, missing_image_gives_nothing);
    tcase_add_test(tc, defaults_and_copy);
    suite_add_tcase(s, tc);
    return s;
}

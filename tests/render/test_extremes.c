/* docs/geometry.md, "Hit point error and ray offsets":
 * Numerical stability at the extremes: one scene with
 * reflection, refraction, CSG, triangles and shadows, modelled at scales
 * 1e-4 to 1e6 and moved up to 1e7 from the origin, renders like the same
 * scene at unit scale; a camera looking straight down uses the documented
 * fallback up direction. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom/world.h"
#include "raylab/parser.h"
#include "raylab/render.h"
#include "support.h"

#define WIDTH 96
#define HEIGHT 72

/* The scene with every length multiplied by s and every point moved by t:
 * all objects through one transform written after their textures, so
 * patterns scale too; lights and camera by hand. */
static char *scene_text(double s, double t)
{
    size_t size = 4096;
    char *text = malloc(size);
    ck_assert_ptr_nonnull(text);
    snprintf(text, size,
             "Globals: backgroundcolor 0.2 0.3 0.5 :end\n"
             "Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.2 0.2 0.25 reflect 0.3 0.3 0.3 :end "
             "transform: scale %.17g %.17g %.17g move %.17g %.17g %.17g :end :end\n"
             "Sphere: centre -1.5 0 1 radius 1 texture: color 1 1 1 filter 0.9 0.9 0.9 ior 1.5 phong 0.8 :end "
             "transform: scale %.17g %.17g %.17g move %.17g %.17g %.17g :end :end\n"
             "Csg: Box: corners 0 -0.8 0 1.6 0.8 1.6 texture: color 1 0.4 0.2 :end :end minus "
             "Sphere: centre 0.8 -0.8 1.6 radius 0.9 texture: color 0.3 0.6 1 :end :end "
             "transform: scale %.17g %.17g %.17g move %.17g %.17g %.17g :end :end\n"
             "Trianglelist: corners 2.2 1 0  3.4 1 0  2.8 2 0  corners 2.2 1 0  2.8 2 0  2.8 1.4 1.5 "
             "corners 3.4 1 0  2.8 2 0  2.8 1.4 1.5  corners 2.2 1 0  3.4 1 0  2.8 1.4 1.5 "
             "texture: color 0.3 1 0.4 reflect 0.2 0.2 0.2 :end "
             "transform: scale %.17g %.17g %.17g move %.17g %.17g %.17g :end :end\n"
             "Sphere: centre 0.5 2.5 0.6 radius 0.6 texture: color 0.1 0.1 0.1 reflect 0.9 0.9 0.9 :end "
             "transform: scale %.17g %.17g %.17g move %.17g %.17g %.17g :end :end\n"
             "Light: location %.17g %.17g %.17g :end\n"
             "Camera: location %.17g %.17g %.17g viewpoint %.17g %.17g %.17g :end\n",
             s, s, s, t, t, t, s, s, s, t, t, t, s, s, s, t, t, t, s, s, s, t, t, t, s, s, s, t, t, t,
             4 * s + t, -6 * s + t, 9 * s + t, 1 * s + t, -9 * s + t, 4 * s + t, 0.6 * s + t, 0.5 * s + t,
             0.7 * s + t);
    return text;
}

static unsigned char *render_text(const char *text, int width, int height)
{
    scene *sc;
    rl_error err;
    render_settings rs;
    render_ctx *ctx;
    unsigned char *pixels = malloc((size_t)width * height * 3);
    int y;
    ck_assert_msg(scene_parse_text("x.rl", text, strlen(text), &sc, NULL, &err) == 0, "%s", err.message);
    ck_assert(scene_prepare(sc, NULL, &err) == 0);
    render_settings_from_globals(&rs, &sc->globals);
    rs.width = width;
    rs.height = height;
    ctx = render_ctx_new(sc, &rs, &err);
    ck_assert_ptr_nonnull(ctx);
    for (y = 0; y < height; y++)
        ck_assert(render_row(ctx, y, pixels + (size_t)y * width * 3, &err) == 0);
    render_ctx_free(ctx);
    scene_free(sc);
    return pixels;
}

/* Pixels whose largest channel differs by more than one level. */
static double differing_fraction(const unsigned char *a, const unsigned char *b, int pixels)
{
    int i, c, differ = 0;
    for (i = 0; i < pixels; i++) {
        for (c = 0; c < 3; c++) {
            int d = a[3 * i + c] - b[3 * i + c];
            if (d > 1 || d < -1) {
                differ++;
                break;
            }
        }
    }
    return (double)differ / pixels;
}

typedef struct extreme {
    double scale, move;
} extreme;

static const extreme extremes[] = {{1e-4, 0}, {1e-2, 0}, {1e2, 0}, {1e4, 0}, {1e6, 0}, {1, 1e3}, {1, 1e5}, {1, 1e7}};

START_TEST(scene_at_extreme_scales)
{
    const extreme *e = &extremes[_i];
    char *unit_text = scene_text(1.0, 0.0), *text = scene_text(e->scale, e->move);
    unsigned char *unit = render_text(unit_text, WIDTH, HEIGHT), *got = render_text(text, WIDTH, HEIGHT);
    double fraction = differing_fraction(unit, got, WIDTH * HEIGHT);
    ck_assert_msg(fraction <= 0.005, "scale %g, moved by %g: %.2f %% of the pixels differ", e->scale, e->move,
                  100 * fraction);
    free(unit_text);
    free(text);
    free(unit);
    free(got);
}
END_TEST

START_TEST(unit_scene_is_not_empty)
{
    /* the comparison above means something only if the picture has content */
    char *text = scene_text(1.0, 0.0);
    unsigned char *unit = render_text(text, WIDTH, HEIGHT);
    int i, distinct = 0;
    for (i = 1; i < WIDTH * HEIGHT; i++)
        if (memcmp(unit + 3 * i, unit, 3) != 0)
            distinct++;
    ck_assert(distinct > WIDTH * HEIGHT / 2);
    free(text);
    free(unit);
}
END_TEST

START_TEST(camera_straight_down)
{
    /* Looking down the z axis, +y is the top of the picture and +x its
     * right (docs/language.md, Camera): a red sphere at +x, a green one at
     * +y, on a grey floor. */
    static const char text[] = "Plane: texture: color 0.5 0.5 0.5 ambient 1 diffuse 0 phong 0 :end :end "
                               "Sphere: centre 3 0 0 radius 1 texture: color 1 0 0 ambient 1 diffuse 0 phong 0 :end :end "
                               "Sphere: centre 0 3 0 radius 1 texture: color 0 1 0 ambient 1 diffuse 0 phong 0 :end :end "
                               "Light: :end Camera: location 0 0 20 viewpoint 0 0 0 :end";
    unsigned char *p = render_text(text, 64, 48);
    int right = (24 * 64 + 32 + 10) * 3, top = ((24 - 10) * 64 + 32) * 3;
    ck_assert_msg(p[right] == 255 && p[right + 1] == 0, "right of centre: %d %d %d", p[right], p[right + 1],
                  p[right + 2]);
    ck_assert_msg(p[top] == 0 && p[top + 1] == 255, "above centre: %d %d %d", p[top], p[top + 1], p[top + 2]);
    free(p);
}
END_TEST

Suite *suite_extremes(void)
{
    Suite *s = suite_create("extremes");
    TCase *tc = tcase_create("extremes");
    tcase_add_test(tc, unit_scene_is_not_empty);
    tcase_add_loop_test(tc, scene_at_extreme_scales, 0, (int)(sizeof extremes / sizeof extremes[0]));
    tcase_add_test(tc, camera_straight_down);
    suite_add_tcase(s, tc);
    return s;
}

/* The parser: every section and keyword, every default of chapter 4, and
 * what textures and transforms attach to. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/box.h"
#include "geom/cone.h"
#include "geom/csg.h"
#include "geom/cylinder.h"
#include "geom/disc.h"
#include "geom/ellipsoid.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "geom/triangle.h"
#include "geom/trianglelist.h"
#include "raylab/parser.h"
#include "support.h"

static captured last_warnings;

static scene *parse_ok(const char *text)
{
    scene *s = NULL;
    rl_error err;
    rl_diagnostics diag;
    memset(&diag, 0, sizeof diag);
    memset(&last_warnings, 0, sizeof last_warnings);
    diag.warning = capture_warning;
    diag.user = &last_warnings;
    ck_assert_msg(scene_parse_text("t.rl", text, strlen(text), &s, &diag, &err) == 0, "parse failed: %d:%d: %s\n%s",
                  err.loc.line, err.loc.column, err.message, text);
    return s;
}

#define LIGHT " Light: :end "

static const texture *only_texture(const scene *s) { return s->objects[0]->texture; }

START_TEST(demo1_of_3_1)
{
    size_t size;
    unsigned char *text = read_whole_file(source_path("scenes/demo1.rl"), &size);
    scene *s = NULL;
    rl_error err;
    const sphere_shape *sp;
    ck_assert_ptr_nonnull(text);
    ck_assert_int_eq(scene_parse_text("demo1.rl", (const char *)text, size, &s, NULL, &err), 0);
    ck_assert_int_eq(s->globals.picwidth, 320);
    ck_assert_int_eq(s->globals.picheight, 240);
    ck_assert_int_eq(s->object_count, 1);
    ck_assert_ptr_eq(s->objects[0]->ops, &sphere_ops);
    sp = (const sphere_shape *)s->objects[0];
    ck_assert_vec3_near(sp->centre, 0, 0, 2, 0);
    ck_assert(sp->radius == 2.0);
    ck_assert_int_eq(s->light_count, 1);
    ck_assert_vec3_near(s->lights[0].location, 3, -8, 4, 0);
    ck_assert_vec3_near(s->camera.location, -1, -9, 2, 0);
    ck_assert_vec3_near(s->camera.viewpoint, 0, 0, 2, 0);
    ck_assert_vec3_near(s->camera.aspect, 4, 3, 5, 0);
    ck_assert_int_eq(s->objects[0]->loc.line, 9);
    ck_assert_int_eq(s->objects[0]->loc.column, 1);
    scene_free(s);
    free(text);
}
END_TEST

START_TEST(every_default)
{
    scene *s = parse_ok("Sphere: :end Light: :end");
    const globals *g = &s->globals;
    const texture *t = only_texture(s);
    const light *l = &s->lights[0];
    const sphere_shape *sp = (const sphere_shape *)s->objects[0];
    /* 4.12 */
    ck_assert_int_eq(g->picwidth, 200);
    ck_assert_int_eq(g->picheight, 150);
    ck_assert_int_eq(g->format, IMAGE_FORMAT_IFF);
    ck_assert_int_eq(g->recdepth, 10);
    ck_assert_int_eq(g->display, 0);
    ck_assert_int_eq(g->antialiasrec, 0);
    ck_assert(g->antialiasthreshold == 0.3);
    ck_assert(g->antialiasjitter == 0.05);
    ck_assert_int_eq(g->quickscan, 0);
    ck_assert(rgb_is_black(g->backgroundcolor));
    ck_assert(g->fogdistance == 0.0);
    ck_assert(g->fogcolor.r == 0.8 && g->fogcolor.g == 0.8 && g->fogcolor.b == 0.8);
    /* 4.11 */
    ck_assert_vec3_near(s->camera.location, 0, -10, 1, 0);
    ck_assert_vec3_near(s->camera.viewpoint, 0, 0, 0, 0);
    ck_assert_vec3_near(s->camera.aspect, 4, 3, 5, 0);
    /* 4.10 */
    ck_assert_vec3_near(l->location, 10, -10, 10, 0);
    ck_assert(l->color.r == 1.0 && l->color.g == 1.0 && l->color.b == 1.0);
    ck_assert(l->size == 0.5);
    ck_assert_int_eq(l->softness, 0);
    ck_assert(l->jitter == 0.1);
    /* 4.2.1 */
    ck_assert_vec3_near(sp->centre, 0, 0, 0, 0);
    ck_assert(sp->radius == 1.0);
    /* 4.4 and 4.9 */
    ck_assert_int_eq(t->map.count, 2);
    ck_assert(t->map.entries[0].position == 0.0 && t->map.entries[1].position == 1.0);
    ck_assert(t->map.entries[0].color.r == 1.0 && t->map.entries[0].color.g == 0.3 && t->map.entries[0].color.b == 0.0);
    ck_assert(rgb_is_black(t->map.entries[1].color));
    ck_assert_int_eq(t->pattern, PATTERN_NONE);
    ck_assert(rgb_is_black(t->reflect) && rgb_is_black(t->filter));
    ck_assert(t->diffuse == 0.8 && t->ambient == 0.2 && t->phong == 0.3 && t->phongsize == 10.0);
    ck_assert(t->ior == 1.0 && t->turbulence == 0.0);
    ck_assert_ptr_null(t->image);
    ck_assert_int_eq(s->objects[0]->casts_shadow, 1);
    ck_assert_int_eq(s->objects[0]->inverted, 0);
    ck_assert(s->objects[0]->xf.is_identity);
    ck_assert_ptr_null(s->objects[0]->bounding);
    scene_free(s);
}
END_TEST

START_TEST(primitive_defaults)
{
    scene *s = parse_ok("Ellipsoid: :end Plane: :end Box: :end Triangle: :end Trianglelist: :end Disc: :end "
                        "Cylinder: :end Cone: :end" LIGHT);
    const ellipsoid_shape *e = (const ellipsoid_shape *)s->objects[0];
    const plane_shape *pl = (const plane_shape *)s->objects[1];
    const box_shape *b = (const box_shape *)s->objects[2];
    const triangle_shape *tr = (const triangle_shape *)s->objects[3];
    const disc_shape *d = (const disc_shape *)s->objects[5];
    const cylinder_shape *cy = (const cylinder_shape *)s->objects[6];
    const cone_shape *co = (const cone_shape *)s->objects[7];
    vec3 corner[3];
    ck_assert_int_eq(s->object_count, 8);
    ck_assert_vec3_near(e->centre, 0, 0, 0, 0);
    ck_assert_vec3_near(e->radii, 1, 1, 1, 0);
    ck_assert_vec3_near(pl->normal, 0, 0, 1, 0);
    ck_assert(pl->offset == 0.0);
    ck_assert_vec3_near(b->lo, 0, 0, 0, 0);
    ck_assert_vec3_near(b->hi, 1, 1, 1, 0);
    ck_assert_vec3_near(tr->corner[0], 0, 0, 0, 0);
    ck_assert_vec3_near(tr->corner[1], 1, 1, 1, 0);
    ck_assert_vec3_near(tr->corner[2], -1, 1, 1, 0);
    ck_assert_int_eq(trianglelist_count(s->objects[4]), 1);
    trianglelist_corners(s->objects[4], 0, corner);
    ck_assert_vec3_near(corner[2], -1, 1, 1, 0);
    ck_assert_vec3_near(d->centre, 0, 0, 0, 0);
    ck_assert_vec3_near(d->normal, 0, 0, 1, 0);
    ck_assert(d->radius == 1.0);
    ck_assert_vec3_near(cy->start, 0, 0, 0, 0);
    ck_assert_vec3_near(cy->end, 0, 0, 1, 0);
    ck_assert(cy->radius == 1.0);
    ck_assert_vec3_near(co->start, 0, 0, 0, 0);
    ck_assert_vec3_near(co->end, 0, 0, 1, 0);
    ck_assert(co->start_radius == 1.0 && co->end_radius == 0.0);
    scene_free(s);
}
END_TEST

START_TEST(primitive_keywords)
{
    scene *s = parse_ok("Sphere: center 1 2 3 radius 4 :end "
                        "Ellipsoid: centre 0 0 3 radius 2 1.5 4 :end "
                        "Plane: normal 2 0 0 offset -1 :end "
                        "Box: corners 2 2 2 0 -1 0 :end "
                        "Triangle: corners 0 0 -1 3 -2 4 -5 -1 3 :end "
                        "Trianglelist: corners 0 0 0 1 0 0 1 0 1 corners 0 0 0 0 1 1 1 0 1 :end "
                        "Disc: centre 2 -3 2 normal 1 -2 1 radius 1.5 :end "
                        "Cylinder: radius 1.4 start -3 0 0 end 3 0 0 :end "
                        "Cylinder: start 1 2 3 height 4 :end "
                        "Cone: start 0 0 0 end 3 -2 1 radius start 1.5 end 0.5 :end "
                        "Cone: radius end 2 start 0 :end" LIGHT);
    const ellipsoid_shape *e = (const ellipsoid_shape *)s->objects[1];
    const plane_shape *pl = (const plane_shape *)s->objects[2];
    const box_shape *b = (const box_shape *)s->objects[3];
    const disc_shape *d = (const disc_shape *)s->objects[6];
    const cylinder_shape *old = (const cylinder_shape *)s->objects[8];
    const cone_shape *co = (const cone_shape *)s->objects[9];
    const cone_shape *co2 = (const cone_shape *)s->objects[10];
    ck_assert_vec3_near(((const sphere_shape *)s->objects[0])->centre, 1, 2, 3, 0);
    ck_assert(((const sphere_shape *)s->objects[0])->radius == 4.0);
    ck_assert_vec3_near(e->radii, 2, 1.5, 4, 0);
    /* 4.2.3: the normal is made unit; the plane is x = -1. */
    ck_assert_vec3_near(pl->normal, 1, 0, 0, 0);
    ck_assert(pl->offset == -1.0);
    /* 4.2.4: corners in any order. */
    ck_assert_vec3_near(b->lo, 0, -1, 0, 0);
    ck_assert_vec3_near(b->hi, 2, 2, 2, 0);
    ck_assert_int_eq(trianglelist_count(s->objects[5]), 2);
    ck_assert_vec3_near(d->centre, 2, -3, 2, 0);
    ck_assert_vec3_near(d->normal, 1 / sqrt(6.0), -2 / sqrt(6.0), 1 / sqrt(6.0), 1e-15);
    ck_assert(d->radius == 1.5);
    /* 4.2.8: RayLab 1.0's height form. */
    ck_assert_vec3_near(old->start, 1, 2, 3, 0);
    ck_assert_vec3_near(old->end, 1, 2, 7, 0);
    ck_assert(co->start_radius == 1.5 && co->end_radius == 0.5);
    ck_assert(co2->start_radius == 0.0 && co2->end_radius == 2.0);
    scene_free(s);
}
END_TEST

START_TEST(globals_keywords)
{
    scene *s = parse_ok("GLOBALS: PicWidth 640 picheight 480 format tga recdepth 3 display 0 antialiasrec 2 "
                        "antialiasthreshold 0.4 antialiasjitter 0.5 quickscan backgroundcolor 0.3 0 0 "
                        "fogdistance 20 fogcolor 0.9 0.8 1.0 :end Sphere: :end" LIGHT);
    const globals *g = &s->globals;
    ck_assert_int_eq(g->picwidth, 640);
    ck_assert_int_eq(g->picheight, 480);
    ck_assert_int_eq(g->format, IMAGE_FORMAT_TGA);
    ck_assert_int_eq(g->recdepth, 3);
    ck_assert_int_eq(g->antialiasrec, 2);
    ck_assert(g->antialiasthreshold == 0.4 && g->antialiasjitter == 0.5);
    ck_assert_int_eq(g->quickscan, 1);
    ck_assert(g->backgroundcolor.r == 0.3);
    ck_assert(g->fogdistance == 20.0);
    ck_assert(g->fogcolor.b == 1.0);
    ck_assert(g->given & GIVEN_FORMAT);
    ck_assert(g->given & GIVEN_DISPLAY);
    ck_assert(g->given & GIVEN_FOGDISTANCE);
    scene_free(s);
    /* 4.12.10 and 5.6 */
    s = parse_ok("Globals: quickscan trace :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.quickscan, 0);
    scene_free(s);
    s = parse_ok("Globals: rendermethod quick :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.quickscan, 1);
    scene_free(s);
    s = parse_ok("Globals: rendermethod QuickScan format PPM :end Globals: format none :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.quickscan, 1);
    ck_assert_int_eq(s->globals.format, IMAGE_FORMAT_NONE);
    scene_free(s);
}
END_TEST

/* The gamma extension (docs/images.md): linear unless the scene says srgb;
 * the last one wins. */
START_TEST(globals_gamma)
{
    scene *s = parse_ok("Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.srgb, 0);
    scene_free(s);
    s = parse_ok("Globals: gamma SRGB :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.srgb, 1);
    scene_free(s);
    s = parse_ok("Globals: gamma srgb :end Globals: gamma Linear :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.srgb, 0);
    scene_free(s);
}
END_TEST

START_TEST(light_and_camera_keywords)
{
    scene *s = parse_ok("Sphere: :end Light: location 1 2 3 color 0.5 0.25 1 size 2 softness 3 jitter 0.7 :end "
                        "Light: colour 0 1 0 :end Camera: location 0 -100 30 viewpoint 0 0 0 aspect 4 3 20 :end");
    ck_assert_int_eq(s->light_count, 2);
    ck_assert_vec3_near(s->lights[0].location, 1, 2, 3, 0);
    ck_assert(s->lights[0].color.g == 0.25);
    ck_assert(s->lights[0].size == 2.0 && s->lights[0].softness == 3 && s->lights[0].jitter == 0.7);
    ck_assert(s->lights[1].color.g == 1.0 && s->lights[1].color.r == 0.0);
    ck_assert_vec3_near(s->camera.aspect, 4, 3, 20, 0);
    ck_assert_int_eq(s->camera.loc.line, 1);
    scene_free(s);
}
END_TEST

START_TEST(texture_keywords)
{
    static const char *const patterns[] = {"checker", "circles", "rings",  "spots",   "gradient",
                                           "squares", "marble",  "softmarble", "blurb", "mandel",
                                           "wood",    "angular", "none"};
    static const pattern_kind kinds[] = {PATTERN_CHECKER, PATTERN_CIRCLES,  PATTERN_RINGS,      PATTERN_SPOTS,
                                         PATTERN_GRADIENT, PATTERN_SQUARES, PATTERN_MARBLE,     PATTERN_SOFTMARBLE,
                                         PATTERN_BLURB,   PATTERN_MANDEL,   PATTERN_WOOD,       PATTERN_ANGULAR,
                                         PATTERN_NONE};
    char text[512];
    scene *s;
    const texture *t;
    int i;
    for (i = 0; i < 13; i++) {
        snprintf(text, sizeof text, "Sphere: texture: pattern %s :end :end" LIGHT, patterns[i]);
        s = parse_ok(text);
        ck_assert_msg(only_texture(s)->pattern == kinds[i], "pattern %s", patterns[i]);
        scene_free(s);
    }
    s = parse_ok("Plane: normal 0 0 1 offset -2 texture: color 0.5 0.4 0.8 reflect 0.5 0.4 0.5 phong 0.6 "
                 "diffuse 0.7 ambient 0.1 phongsize 40 filter 0.9 0.8 0.7 ior 1.5 turbulence 0.3 :end :end" LIGHT);
    t = only_texture(s);
    ck_assert(t->map.count == 2 && t->map.entries[0].color.b == 0.8 && rgb_is_black(t->map.entries[1].color));
    ck_assert(t->reflect.g == 0.4 && t->phong == 0.6 && t->diffuse == 0.7 && t->ambient == 0.1);
    ck_assert(t->phongsize == 40.0 && t->filter.r == 0.9 && t->ior == 1.5 && t->turbulence == 0.3);
    scene_free(s);
    /* 4.4.2: the rainbow colormap */
    s = parse_ok("Sphere: texture: colormap 7 0.0 0.4 0.0 0.7 0.3 0.0 0.0 0.9 0.4 0.0 0.4 1.0 0.6 0.0 1.0 0.0 "
                 "0.75 1.0 1.0 0.0 0.9 1.0 0.0 0.0 1.0 0.4 0.0 0.0 :end :end" LIGHT);
    t = only_texture(s);
    ck_assert_int_eq(t->map.count, 7);
    ck_assert(t->map.entries[4].position == 0.75 && t->map.entries[4].color.g == 1.0);
    scene_free(s);
    /* 4.4.13: default returns to the hard-coded texture */
    s = parse_ok("Sphere: texture: color 0 0 1 phong 0.9 default :end :end" LIGHT);
    t = only_texture(s);
    ck_assert(t->phong == 0.3 && t->map.entries[0].color.r == 1.0);
    scene_free(s);
}
END_TEST

START_TEST(deftexture_applies_forward)
{
    scene *s = parse_ok("Sphere: :end "
                        "Deftexture: reflect 0.6 0.6 0.6 pattern spots colormap 4 0.0 1 0 0 0.7 1 0 0 0.8 0.2 0.2 0.2 "
                        "1.0 0 0 0 :end "
                        "Sphere: :end "
                        "Sphere: texture: phong 0.9 :end :end "
                        "Sphere: texture: default :end :end "
                        "Deftexture: default :end "
                        "Sphere: :end" LIGHT);
    ck_assert(only_texture(s)->pattern == PATTERN_NONE);
    /* objects without a texture share the Deftexture */
    ck_assert_int_eq(s->objects[1]->texture->pattern, PATTERN_SPOTS);
    ck_assert(s->objects[1]->texture->reflect.r == 0.6);
    /* a texture section starts from the Deftexture ... */
    ck_assert_int_eq(s->objects[2]->texture->pattern, PATTERN_SPOTS);
    ck_assert(s->objects[2]->texture->phong == 0.9);
    ck_assert_int_eq(s->objects[2]->texture->map.count, 4);
    /* ... but `default` is RayLab's, not the Deftexture (4.5) */
    ck_assert_int_eq(s->objects[3]->texture->pattern, PATTERN_NONE);
    ck_assert(s->objects[3]->texture->reflect.r == 0.0);
    ck_assert_int_eq(s->objects[4]->texture->pattern, PATTERN_NONE);
    scene_free(s);
}
END_TEST

static vec3 world_of(const object *o, vec3 p) { return affine_point(&o->xf.to_world, p); }

START_TEST(transform_order_of_4_6)
{
    scene *s = parse_ok("Sphere: transform: rotate 30 0 0 scale 3 0.6 1 move -3 0 4 :end :end "
                        "Sphere: transform: move -3 0 4 rotate 30 0 0 scale 3 0.6 1 :end :end" LIGHT);
    double c = cos(30.0 * RL_PI / 180.0), sn = sin(30.0 * RL_PI / 180.0);
    vec3 p;
    p = world_of(s->objects[0], vec3_make(1, 0, 0));
    ck_assert_vec3_near(p, 0, 0, 4, 1e-15);
    p = world_of(s->objects[0], vec3_make(0, 1, 0));
    ck_assert_vec3_near(p, -3, 0.6 * c, 4 + sn, 1e-15);
    /* the other order: move, rotate about x, scale */
    p = world_of(s->objects[1], vec3_make(0, 0, 0));
    ck_assert_vec3_near(p, -9, 0.6 * (-4 * sn), 4 * c, 1e-14);
    /* and the inverse is kept with it */
    p = affine_point(&s->objects[1]->xf.to_local, world_of(s->objects[1], vec3_make(0.25, -2, 7)));
    ck_assert_vec3_near(p, 0.25, -2, 7, 1e-14);
    scene_free(s);
}
END_TEST

START_TEST(rotation_right_handed)
{
    scene *s = parse_ok("Sphere: transform: rotate 0 0 90 :end :end Sphere: transform: rotate 90 0 0 :end :end "
                        "Sphere: transform: rotate 0 90 0 :end :end" LIGHT);
    /* exact at multiples of 90 degrees: x -> y about z, y -> z about x, z -> x about y */
    vec3 p = world_of(s->objects[0], vec3_make(1, 0, 0));
    ck_assert(p.x == 0.0 && p.y == 1.0 && p.z == 0.0);
    p = world_of(s->objects[1], vec3_make(0, 1, 0));
    ck_assert(p.x == 0.0 && p.y == 0.0 && p.z == 1.0);
    p = world_of(s->objects[2], vec3_make(0, 0, 1));
    ck_assert(p.x == 1.0 && p.y == 0.0 && p.z == 0.0);
    scene_free(s);
}
END_TEST

START_TEST(texture_before_and_after_transform)
{
    scene *s = parse_ok("Sphere: texture: pattern checker :end transform: move 5 0 0 :end :end "
                        "Sphere: transform: move 5 0 0 :end texture: pattern checker :end :end "
                        "Sphere: transform: move 5 0 0 :end :end "
                        "Sphere: transform: move 1 0 0 :end texture: :end transform: none move 2 0 0 :end :end" LIGHT);
    vec3 p;
    /* 4.6: a texture before the transform moves with the object */
    p = affine_point(&s->objects[0]->world_to_texture, vec3_make(5, 0, 0));
    ck_assert_vec3_near(p, 0, 0, 0, 0);
    /* after it, it stays in the world */
    p = affine_point(&s->objects[1]->world_to_texture, vec3_make(5, 0, 0));
    ck_assert_vec3_near(p, 5, 0, 0, 0);
    /* the default texture moves with the object */
    p = affine_point(&s->objects[2]->world_to_texture, vec3_make(5, 0, 0));
    ck_assert_vec3_near(p, 0, 0, 0, 0);
    /* 4.6.6: none undoes what came before it, for the texture too */
    p = affine_point(&s->objects[3]->world_to_texture, vec3_make(2, 0, 0));
    ck_assert_vec3_near(p, 0, 0, 0, 0);
    p = world_of(s->objects[3], vec3_make(0, 0, 0));
    ck_assert_vec3_near(p, 2, 0, 0, 0);
    scene_free(s);
}
END_TEST

START_TEST(texture_transforms)
{
    scene *s = parse_ok("Sphere: texture: transform: scale 2 2 2 rotate 0 0 90 whirl 2.5 -0.3 twist 4 move 1 0 0 "
                        ":end :end :end" LIGHT);
    const warp *w = &only_texture(s)->warp;
    vec3 p;
    ck_assert_int_eq(w->count, 4);
    ck_assert_int_eq(w->steps[0].kind, WARP_AFFINE);
    ck_assert_int_eq(w->steps[1].kind, WARP_WHIRL);
    ck_assert(w->steps[1].whirl_radius == 2.5 && w->steps[1].whirl_intensity == -0.3);
    ck_assert_int_eq(w->steps[2].kind, WARP_TWIST);
    ck_assert(w->steps[2].twist_height == 4.0);
    ck_assert_int_eq(w->steps[3].kind, WARP_AFFINE);
    /* scale then rotate merged into one step: (1,0,0) -> (2,0,0) -> (0,2,0) */
    p = affine_point(&w->steps[0].map.to_world, vec3_make(1, 0, 0));
    ck_assert_vec3_near(p, 0, 2, 0, 0);
    scene_free(s);
    s = parse_ok("Sphere: texture: transform: scale 2 2 2 none :end :end :end" LIGHT);
    ck_assert_int_eq(only_texture(s)->warp.count, 0);
    scene_free(s);
}
END_TEST

START_TEST(deftransform_is_outermost)
{
    scene *s = parse_ok("Deftransform: rotate 0 0 90 :end "
                        "Sphere: transform: move 1 0 0 :end :end "
                        "Deftransform: move 0 0 10 :end "
                        "Sphere: :end "
                        "Deftransform: none :end "
                        "Sphere: :end" LIGHT);
    vec3 p;
    /* the object's own move, then the Deftransform's rotation */
    p = world_of(s->objects[0], vec3_make(0, 0, 0));
    ck_assert_vec3_near(p, 0, 1, 0, 0);
    /* a second Deftransform section extends the first */
    p = world_of(s->objects[1], vec3_make(1, 0, 0));
    ck_assert_vec3_near(p, 0, 1, 10, 0);
    ck_assert(s->objects[2]->xf.is_identity);
    /* and the texture moves with the object */
    p = affine_point(&s->objects[1]->world_to_texture, vec3_make(0, 1, 10));
    ck_assert_vec3_near(p, 1, 0, 0, 1e-15);
    scene_free(s);
}
END_TEST

START_TEST(csg_structure)
{
    scene *s = parse_ok("Csg: Sphere: :end minus Box: :end and Cylinder: :end minus Cone: radius start 1 end 0 :end "
                        "transform: move 0 0 3 :end noshadow :end "
                        "Csg: Plane: :end or Csg: Sphere: shadow :end plus Sphere: :end :end :end "
                        "Csg: Sphere: :end PLUS Ellipsoid: :end :end" LIGHT);
    const csg_shape *a = (const csg_shape *)s->objects[0];
    const csg_shape *b = (const csg_shape *)s->objects[1];
    const csg_shape *inner;
    vec3 p;
    ck_assert_int_eq(s->object_count, 3);
    ck_assert_ptr_eq(a->base.ops, &csg_ops);
    ck_assert_int_eq(a->op, CSG_AND);
    ck_assert_int_eq(a->child_count, 4);
    ck_assert_int_eq(a->children[0].complemented, 0);
    ck_assert_int_eq(a->children[1].complemented, 1);
    ck_assert_int_eq(a->children[2].complemented, 0);
    ck_assert_int_eq(a->children[3].complemented, 1);
    /* the Csg's transform moves its shapes */
    p = world_of(a->children[0].shape, vec3_make(0, 0, 0));
    ck_assert_vec3_near(p, 0, 0, 3, 0);
    /* noshadow on a Csg overrides its shapes (4.9.1) */
    ck_assert_int_eq(a->children[2].shape->casts_shadow, 0);
    ck_assert_int_eq(b->op, CSG_OR);
    inner = (const csg_shape *)b->children[1].shape;
    ck_assert_ptr_eq(inner->base.ops, &csg_ops);
    ck_assert_int_eq(inner->op, CSG_PLUS);
    ck_assert_int_eq(inner->children[0].shape->casts_shadow, 1);
    ck_assert_int_eq(((const csg_shape *)s->objects[2])->op, CSG_PLUS);
    scene_free(s);
}
END_TEST

START_TEST(modifiers_and_bounding)
{
    scene *s = parse_ok("Cylinder: start -3 2 1 end 3 2 1 radius 1 bounding box: corners 3 3 2 -3 1 0 :end :end "
                        "Sphere: transform: move 1 0 0 :end bounding sphere: centre 0 0 0 radius 2 :end "
                        "transform: move 0 5 0 :end noshadow invert :end" LIGHT);
    const bounding_volume *b = s->objects[0]->bounding;
    vec3 p;
    ck_assert_ptr_nonnull(b);
    ck_assert_int_eq(b->kind, BOUNDING_BOX);
    ck_assert_vec3_near(b->corner_lo, -3, 1, 0, 0);
    ck_assert_vec3_near(b->corner_hi, 3, 3, 2, 0);
    ck_assert(b->xf.is_identity);
    b = s->objects[1]->bounding;
    ck_assert_int_eq(b->kind, BOUNDING_SPHERE);
    ck_assert(b->radius == 2.0);
    /* 4.8.1: moved by the transform after it, not the one before */
    p = affine_point(&b->xf.to_world, vec3_make(0, 0, 0));
    ck_assert_vec3_near(p, 0, 5, 0, 0);
    ck_assert_int_eq(s->objects[1]->casts_shadow, 0);
    ck_assert_int_eq(s->objects[1]->inverted, 1);
    scene_free(s);
}
END_TEST

START_TEST(case_and_layout)
{
    scene *s = parse_ok("sPhErE:\tCENTRE\n1\n2\n3\rRADIUS 2 :END\nlIgHt: :EnD");
    ck_assert_vec3_near(((const sphere_shape *)s->objects[0])->centre, 1, 2, 3, 0);
    scene_free(s);
}
END_TEST

START_TEST(late_shape_keyword_warns)
{
    scene *s = parse_ok("Sphere:\n  texture: :end\n  radius 3\n:end" LIGHT);
    ck_assert(((const sphere_shape *)s->objects[0])->radius == 3.0);
    ck_assert_int_eq(last_warnings.count, 1);
    ck_assert_int_eq(last_warnings.loc.line, 3);
    ck_assert_int_eq(last_warnings.loc.column, 3);
    ck_assert_ptr_nonnull(strstr(last_warnings.message, "shape keywords should come first"));
    scene_free(s);
    s = parse_ok("Sphere: radius 1 radius 2 :end" LIGHT);
    ck_assert_int_eq(last_warnings.count, 1);
    ck_assert_ptr_nonnull(strstr(last_warnings.message, "more than once"));
    scene_free(s);
    s = parse_ok("Globals: picwidth 10 picwidth 20 :end Sphere: :end" LIGHT);
    ck_assert_int_eq(s->globals.picwidth, 20);
    ck_assert_int_eq(last_warnings.count, 1);
    scene_free(s);
}
END_TEST

/* Many textures (the scene keeps them in blocks of 16, 32, 64, ...):
 * each object has its own, with its own colour and what the Deftexture
 * before it gives; the hard-coded default among them, and a texture
 * given to the scene on its own beside them, all freed with the scene. */
START_TEST(many_textures_each_its_own)
{
    enum { SPHERES = 300 };
    size_t size = 200 + SPHERES * 96, used = 0;
    char *text = malloc(size);
    texture *lone = malloc(sizeof *lone);
    scene *s;
    int i, k;
    ck_assert_ptr_nonnull(text);
    ck_assert_ptr_nonnull(lone);
    for (i = 0; i < SPHERES; i++) {
        if (i == SPHERES / 2)
            used += (size_t)snprintf(text + used, size - used, "Deftexture: phong 0.75 :end ");
        used += (size_t)snprintf(text + used, size - used, "Sphere: centre %d 0 0 texture: color %d 0 1 :end :end ",
                                 i, i % 2);
    }
    snprintf(text + used, size - used, "%s", LIGHT);
    s = parse_ok(text);
    ck_assert_int_eq(s->object_count, SPHERES);
    ck_assert_int_eq(s->texture_count, SPHERES + 2); /* and the hard-coded default and the Deftexture */
    for (i = 0; i < SPHERES; i++) {
        const texture *t = s->objects[i]->texture;
        if (t->map.count != 2 || t->map.entries[0].color.r != (double)(i % 2) || t->map.entries[0].color.b != 1.0)
            ck_abort_msg("sphere %d: not its own colour", i);
        if (t->phong != (i < SPHERES / 2 ? 0.3 : 0.75))
            ck_abort_msg("sphere %d: phong %g, not its Deftexture's", i, t->phong);
        for (k = 0; k < i; k++)
            if (s->objects[k]->texture == t)
                ck_abort_msg("spheres %d and %d share a texture", k, i);
    }
    ck_assert_int_eq(texture_init_default(lone), 0);
    ck_assert_int_eq(scene_own_texture(s, lone), 0);
    ck_assert_int_eq(s->texture_count, SPHERES + 3);
    scene_free(s);
    free(text);
}
END_TEST

Suite *suite_parser(void)
{
    Suite *s = suite_create("parser");
    TCase *tc = tcase_create("parser");
    tcase_add_test(tc, demo1_of_3_1);
    tcase_add_test(tc, every_default);
    tcase_add_test(tc, globals_gamma);
    tcase_add_test(tc, primitive_defaults);
    tcase_add_test(tc, primitive_keywords);
    tcase_add_test(tc, globals_keywords);
    tcase_add_test(tc, light_and_camera_keywords);
    tcase_add_test(tc, texture_keywords);
    tcase_add_test(tc, deftexture_applies_forward);
    tcase_add_test(tc, transform_order_of_4_6);
    tcase_add_test(tc, rotation_right_handed);
    tcase_add_test(tc, texture_before_and_after_transform);
    tcase_add_test(tc, texture_transforms);
    tcase_add_test(tc, deftransform_is_outermost);
    tcase_add_test(tc, csg_structure);
    tcase_add_test(tc, modifiers_and_bounding);
    tcase_add_test(tc, case_and_layout);
    tcase_add_test(tc, late_shape_keyword_warns);
    tcase_add_test(tc, many_textures_each_its_own);
    suite_add_tcase(s, tc);
    return s;
}

/* The tracer through whole scenes: shadows, noshadow, filtered shadows,
 * soft shadows, reflection, refraction, fog, quickscan, deep recursion. */
#include <math.h>
#include <string.h>

#include "geom/world.h"
#include "raylab/parser.h"
#include "raylab/render.h"
#include "render/render_internal.h"
#include "render/rng.h"
#include "shade/lighting.h"
#include "support.h"

typedef struct rig {
    scene *scene;
    render_ctx *ctx;
} rig;

static rig rig_open(const char *text, int width, int height)
{
    rig r;
    rl_error err;
    render_settings rs;
    ck_assert_msg(scene_parse_text("t.rl", text, strlen(text), &r.scene, NULL, &err) == 0, "%d:%d: %s",
                  err.loc.line, err.loc.column, err.message);
    ck_assert_msg(scene_prepare(r.scene, NULL, &err) == 0, "%s", err.message);
    render_settings_from_globals(&rs, &r.scene->globals);
    rs.width = width;
    rs.height = height;
    r.ctx = render_ctx_new(r.scene, &rs, &err);
    ck_assert_ptr_nonnull(r.ctx);
    return r;
}

static void rig_close(rig *r)
{
    render_ctx_free(r->ctx);
    scene_free(r->scene);
}

/* The colour of the ray from `from` towards `at`. */
static rgb trace_towards(rig *r, vec3 from, vec3 at)
{
    ray ray_;
    ray_.origin = from;
    ray_.direction = vec3_normalize(vec3_sub(at, from));
    return trace_camera_ray(r->ctx, &ray_, 7);
}

#define NEAR(a, b) (fabs((a) - (b)) < 1e-12)

/* A white plane z = 0 lit from straight above; a sphere between the light
 * and the point (0, 0, 0). Eye above the light's side. */
#define SHADOW_SCENE(sphere_extra)                                                                     \
    "Plane: texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "                           \
    "Sphere: centre 0 0 5 radius 1 texture: color 1 1 1 " sphere_extra " :end :end "                   \
    "Light: location 0 0 10 :end "

static const vec3 eye = {3.0, -3.0, 3.0};

START_TEST(shadow_and_noshadow)
{
    rig r = rig_open(SHADOW_SCENE("") "Globals: :end", 8, 8);
    rgb c = trace_towards(&r, eye, vec3_make(0, 0, 0));
    /* in the shadow: only the ambient 0.2 */
    ck_assert_msg(NEAR(c.r, 0.2) && NEAR(c.g, 0.2) && NEAR(c.b, 0.2), "(%g %g %g)", c.r, c.g, c.b);
    /* beside the shadow: ambient + diffuse * N.L (the light is overhead) */
    c = trace_towards(&r, eye, vec3_make(4, 0, 0));
    ck_assert(NEAR(c.r, 0.2 + 0.8 * 10.0 / sqrt(116.0)));
    rig_close(&r);
    r = rig_open("Plane: texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "
                 "Sphere: centre 0 0 5 radius 1 noshadow :end Light: location 0 0 10 :end",
                 8, 8);
    c = trace_towards(&r, eye, vec3_make(0, 0, 0));
    /* 4.9.1: a noshadow object casts none: fully lit, N.L = 1 */
    ck_assert_msg(NEAR(c.r, 1.0), "%g", c.r);
    rig_close(&r);
}
END_TEST

START_TEST(filtered_shadow_is_tinted)
{
    /* A filtering sphere tints the light twice (in and out): 0.5 * 0.5 on
     * red, 1 * 1 on green, 0 on blue. */
    rig r = rig_open(SHADOW_SCENE("filter 0.5 1 0") "", 8, 8);
    rgb c = trace_towards(&r, eye, vec3_make(0, 0, 0));
    ck_assert_msg(NEAR(c.r, 0.2 + 0.8 * 0.25) && NEAR(c.g, 0.2 + 0.8) && NEAR(c.b, 0.2), "(%g %g %g)", c.r, c.g,
                  c.b);
    rig_close(&r);
}
END_TEST

START_TEST(soft_shadow_half_occluded)
{
    /* A soft light of diameter 2 at (0,0,10) above the point (0,0,0) and a
     * box covering exactly the y > 0 half of the light: an even grid with
     * no jitter sees half of it. */
    static const char *const scene_text =
        "Plane: texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "
        "Box: corners -5 0 8 5 5 8.5 :end "
        "Light: location 0 0 10 size 2 softness %d jitter 0 :end";
    char text[512];
    int softness;
    for (softness = 1; softness <= 5; softness += 2) {
        rig r;
        rgb c;
        snprintf(text, sizeof text, scene_text, softness);
        r = rig_open(text, 8, 8);
        c = trace_towards(&r, vec3_make(0, -3, 3), vec3_make(0, 0, 0));
        ck_assert_msg(NEAR(c.r, 0.2 + 0.8 * 0.5), "softness %d: %.17g", softness, c.r);
        ck_assert_uint_eq(r.ctx->stats.shadow_rays, (unsigned)((softness + 1) * (softness + 1)));
        rig_close(&r);
    }
}
END_TEST

/* A shadow ray stops at the light: an object beyond it casts no shadow,
 * even one that has just blocked the same light for another point (the
 * per-light cache of the last blocker). A sphere at z = 15 and a ceiling
 * z = 20 lie beyond a light at z = 10 from the floor; the ceiling point
 * (0, 0, 20) is shadowed by the sphere, the floor point (0, 0, 0) is not. */
#define BEYOND_SCENE(light_extra)                                                                          \
    "Plane: texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "                               \
    "Plane: normal 0 0 -1 offset -20 texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "      \
    "Sphere: centre 0 0 15 radius 2 texture: color 1 1 1 :end :end "                                       \
    "Light: location 0 0 10 " light_extra " :end "

START_TEST(occluder_beyond_the_light_casts_no_shadow)
{
    static const char *const lights[] = {"", "size 2 softness 3 jitter 0", "size 2 softness 4 jitter 1"};
    static const char *const scenes[] = {BEYOND_SCENE(""), BEYOND_SCENE("size 2 softness 3 jitter 0"),
                                         BEYOND_SCENE("size 2 softness 4 jitter 1")};
    int n;
    for (n = 0; n < 3; n++) {
        rig r = rig_open(scenes[n], 8, 8);
        rgb c;
        unsigned long long rays = n == 0 ? 1 : n == 1 ? 16 : 25;
        /* the ceiling point, from below the ceiling and above the sphere:
         * every shadow ray meets the sphere; only the ambient 0.2 */
        c = trace_towards(&r, vec3_make(3, -3, 18), vec3_make(0, 0, 20));
        ck_assert_msg(NEAR(c.r, 0.2) && NEAR(c.g, 0.2) && NEAR(c.b, 0.2), "light '%s', ceiling: (%.17g %g %g)",
                      lights[n], c.r, c.g, c.b);
        ck_assert_uint_eq(r.ctx->stats.shadow_rays, rays);
        /* the floor point: the sphere and the ceiling are beyond the light:
         * fully lit, N.L = 1 */
        c = trace_towards(&r, eye, vec3_make(0, 0, 0));
        ck_assert_msg(NEAR(c.r, 1.0) && NEAR(c.g, 1.0) && NEAR(c.b, 1.0), "light '%s', floor: (%.17g %g %g)",
                      lights[n], c.r, c.g, c.b);
        ck_assert_uint_eq(r.ctx->stats.shadow_rays, 2 * rays);
        rig_close(&r);
    }
}
END_TEST

/* The soft shadow of an edge that cuts the light's cells, with jitter 1:
 * a box over y > 0.5 at 8 <= z <= 8.5 above the floor point (0, 0, 0),
 * under a light of diameter 2 at z = 10. A shadow ray to the disc point
 * (x, y, 10) is blocked when 0.85 y > 0.5. The disc points are those the
 * tracer draws (the hash of the camera ray's id and the cell, 4.10.3), so
 * the lit fraction is known exactly; it differs from the unjittered one. */
static int blocked_samples(int softness, double jitter, uint64_t id)
{
    light_disc disc;
    int i, j, cells = softness + 1, blocked = 0;
    light_disc_facing(&disc, vec3_make(0, 0, 10), 2.0, softness, vec3_make(0, 0, 0));
    for (j = 0; j < cells; j++) {
        for (i = 0; i < cells; i++) {
            uint64_t key = (uint64_t)(j * cells + i) ^ ((uint64_t)RNG_SOFT_SHADOW << 60);
            uint64_t h = rng_hash2(id, key);
            vec3 p = light_disc_sample(&disc, i, j, jitter, rng_unit_high(h), rng_unit_low(h));
            ck_assert_msg(fabs(0.85 * p.y - 0.5) > 1e-6, "cell %d %d: too close to the edge to tell", i, j);
            blocked += 0.85 * p.y > 0.5;
        }
    }
    return blocked;
}

START_TEST(soft_shadow_with_jitter)
{
    static const char *const scene_text =
        "Plane: texture: color 1 1 1 ambient 0.2 diffuse 0.8 phong 0 :end :end "
        "Box: corners -5 0.5 8 5 5 8.5 :end "
        "Light: location 0 0 10 size 2 softness %d jitter %g :end";
    static const double jitters[] = {0.0, 0.5, 1.0};
    char text[512];
    int softness, n, unjittered = -1;
    for (softness = 3; softness <= 7; softness += 4) {
        for (n = 0; n < 3; n++) {
            int cells = (softness + 1) * (softness + 1);
            int blocked = blocked_samples(softness, jitters[n], 7);
            rig r;
            rgb c;
            snprintf(text, sizeof text, scene_text, softness, jitters[n]);
            r = rig_open(text, 8, 8);
            c = trace_towards(&r, vec3_make(0, -3, 3), vec3_make(0, 0, 0));
            ck_assert_msg(NEAR(c.r, 0.2 + 0.8 * (double)(cells - blocked) / cells),
                          "softness %d jitter %g: %.17g, expected %d of %d samples blocked", softness, jitters[n],
                          c.r, blocked, cells);
            ck_assert_uint_eq(r.ctx->stats.shadow_rays, (unsigned)cells);
            if (n == 0)
                unjittered = blocked;
            else if (n == 2)
                ck_assert_msg(blocked != unjittered, "softness %d: jitter 1 blocks as many samples (%d) as none",
                              softness, blocked);
            rig_close(&r);
        }
    }
}
END_TEST

START_TEST(mirror_reflects)
{
    /* A perfect black mirror (no local light: ambient, diffuse, phong 0)
     * shows exactly what the mirrored ray sees. */
    rig r = rig_open("Plane: texture: color 0 0 0 ambient 0 diffuse 0 phong 0 reflect 1 1 1 :end :end "
                     "Sphere: centre 0 3 1 radius 0.8 :end Light: location 5 -5 10 :end",
                     8, 8);
    rgb via_mirror = trace_towards(&r, vec3_make(0, -3, 1), vec3_make(0, 0, 0));
    rgb direct;
    ck_assert_msg(r.ctx->stats.reflected_rays == 1, "%llu reflected rays", r.ctx->stats.reflected_rays);
    /* the mirrored ray, from just above the mirror point, sees the sphere's
     * underside as the mirror does */
    direct = trace_towards(&r, vec3_make(0, 0, 1e-7), vec3_make(0, 3, 1 + 1e-7));
    ck_assert_msg(fabs(via_mirror.r - direct.r) < 1e-5 && fabs(via_mirror.g - direct.g) < 1e-5 &&
                      fabs(via_mirror.b - direct.b) < 1e-5,
                  "mirror (%g %g %g) direct (%g %g %g)", via_mirror.r, via_mirror.g, via_mirror.b, direct.r,
                  direct.g, direct.b);
    ck_assert(via_mirror.r > 0.0);
    rig_close(&r);
}
END_TEST

START_TEST(clear_glass_is_invisible)
{
    /* 4.4.9-4.4.10: filter 1 1 1 with ior 1 and no local light lets the
     * background through unchanged; with ior 1.5 a ray through the centre
     * of a sphere is not bent either. */
    rig r = rig_open("Globals: backgroundcolor 0.25 0.5 0.75 :end "
                     "Sphere: texture: filter 1 1 1 ambient 0 diffuse 0 phong 0 ior 1.5 :end :end "
                     "Light: :end",
                     8, 8);
    rgb c = trace_towards(&r, vec3_make(0, -5, 0), vec3_make(0, 0, 0));
    ck_assert_msg(NEAR(c.r, 0.25) && NEAR(c.g, 0.5) && NEAR(c.b, 0.75), "(%g %g %g)", c.r, c.g, c.b);
    ck_assert(r.ctx->stats.refracted_rays == 2);
    rig_close(&r);
}
END_TEST

START_TEST(refraction_through_a_slab)
{
    /* A glass slab 0 < z < 1 over a floor z = -1 whose colour encodes x
     * (red = frac(x), a gradient turned onto the x axis). A ray entering
     * the slab at 45 degrees bends by Snell's law and leaves parallel to
     * itself, so it meets the floor at x0 + 1 + tan(r) + 1 - 1. */
    rig r = rig_open("Box: corners -10 -10 0 10 10 1 texture: filter 1 1 1 ambient 0 diffuse 0 phong 0 ior 1.5 "
                     ":end :end "
                     "Plane: offset -1 texture: pattern gradient colormap 2 0 0 0 0 1 1 0 0 ambient 1 diffuse 0 "
                     "phong 0 transform: rotate 0 90 0 :end :end :end "
                     "Light: location 0 0 100 :end",
                     8, 8);
    ray in;
    rgb c;
    double sin_r = sin(RL_PI / 4) / 1.5, tan_r = sin_r / sqrt(1 - sin_r * sin_r);
    double x_floor = -1.2 + 1.0 + tan_r + 1.0, expected = x_floor - floor(x_floor);
    in.origin = vec3_make(-1.2, 0, 2);
    in.direction = vec3_normalize(vec3_make(1, 0, -1));
    c = trace_camera_ray(r.ctx, &in, 1);
    /* 4.4.3.5: gradient is frac(z) in texture space; rotate 0 90 0 carries
     * texture z to world +x, so the red is frac(x), rising with x */
    ck_assert_msg(fabs(c.r - expected) < 1e-9 && c.g == 0.0 && c.b == 0.0,
                  "(%.17g %g %g), expected red frac(x) = %.17g of x = %.17g", c.r, c.g, c.b, expected, x_floor);
    ck_assert(r.ctx->stats.refracted_rays == 2);
    rig_close(&r);
}
END_TEST

START_TEST(total_internal_reflection)
{
    /* Inside a glass slab, a ray meeting the top face beyond the critical
     * angle is reflected, not transmitted: the background (blue) above
     * cannot be seen, the red floor inside the glass can. */
    rig r = rig_open("Globals: backgroundcolor 0 0 1 :end "
                     "Box: corners -100 -100 0 100 100 1 texture: filter 1 1 1 ambient 0 diffuse 0 phong 0 "
                     "ior 1.5 :end :end "
                     "Plane: offset 0.25 texture: color 1 0 0 ambient 1 diffuse 0 phong 0 :end :end "
                     "Light: location 0 0 100 :end",
                     8, 8);
    double angle = asin(1.0 / 1.5) + 0.05; /* just past the critical angle */
    ray in;
    rgb c;
    in.origin = vec3_make(0, 0, 0.5);
    in.direction = vec3_make(sin(angle), 0, cos(angle));
    c = trace_camera_ray(r.ctx, &in, 1);
    ck_assert_msg(c.b == 0.0 && c.r > 0.99, "(%g %g %g)", c.r, c.g, c.b);
    /* just inside the critical angle the sky shows through */
    in.direction = vec3_make(sin(angle - 0.1), 0, cos(angle - 0.1));
    c = trace_camera_ray(r.ctx, &in, 1);
    ck_assert_msg(c.b > 0.99, "(%g %g %g)", c.r, c.g, c.b);
    rig_close(&r);
}
END_TEST

START_TEST(fog_mixes_towards_fogcolor)
{
    /* An unlit white wall (ambient 1 only) 10 units away, fogdistance 10:
     * (1 - f) * 1 + f * fogcolor with f = 1 - e^-1; a miss is pure fog. */
    rig r = rig_open("Globals: fogdistance 10 fogcolor 0 0.5 1 backgroundcolor 1 0 0 :end "
                     "Plane: normal 0 -1 0 offset -10 texture: color 1 1 1 ambient 1 diffuse 0 phong 0 :end :end "
                     "Light: :end",
                     8, 8);
    double f = 1.0 - exp(-1.0);
    rgb c = trace_towards(&r, vec3_make(0, 0, 0), vec3_make(0, 1, 0));
    ck_assert_msg(NEAR(c.r, 1 - f) && NEAR(c.g, 1 - f + 0.5 * f) && NEAR(c.b, 1.0), "(%.17g %.17g %.17g)", c.r,
                  c.g, c.b);
    c = trace_towards(&r, vec3_make(0, 0, 0), vec3_make(0, -1, 0));
    ck_assert(c.r == 0.0 && c.g == 0.5 && c.b == 1.0);
    rig_close(&r);
}
END_TEST

START_TEST(quickscan_lit_from_the_eye)
{
    rig r = rig_open("Globals: quickscan :end "
                     "Plane: texture: pattern checker colormap 2 0 0.5 0.25 1 1 1 1 1 reflect 1 1 1 :end :end "
                     "Light: location 0 0 1 :end",
                     8, 8);
    /* 4.12.9: the colormap's colour at 0, times the cosine to the eye; no
     * pattern, no reflection, no shadow rays */
    rgb c = trace_towards(&r, vec3_make(0, -1, 1), vec3_make(0.5, 0.5, 0));
    double cosine = 1.0 / sqrt(1 + 1.5 * 1.5 + 0.25);
    ck_assert_msg(NEAR(c.r, 0.5 * cosine) && NEAR(c.g, 0.25 * cosine) && NEAR(c.b, cosine), "(%g %g %g)", c.r, c.g,
                  c.b);
    ck_assert(r.ctx->stats.shadow_rays == 0 && r.ctx->stats.reflected_rays == 0);
    rig_close(&r);
}
END_TEST

START_TEST(deep_recursion_between_mirrors)
{
    /* 4.12.4: recdepth 100000 between two perfect mirrors finishes in
     * constant stack, with exactly recdepth - 1 reflections. */
    rig r = rig_open("Globals: recdepth 100000 :end "
                     "Plane: normal 0 0 1 offset 0 texture: reflect 1 1 1 :end :end "
                     "Plane: normal 0 0 -1 offset -1 texture: reflect 1 1 1 :end :end "
                     "Light: location 0 0 0.5 :end",
                     8, 8);
    ray in;
    rgb c;
    in.origin = vec3_make(0, 0, 0.5);
    in.direction = vec3_normalize(vec3_make(0.001, 0, 1));
    c = trace_camera_ray(r.ctx, &in, 1);
    ck_assert(isfinite(c.r) && c.r > 0.0);
    ck_assert_uint_eq(r.ctx->stats.reflected_rays, 99999);
    rig_close(&r);
}
END_TEST

START_TEST(recdepth_one_means_no_secondary_rays)
{
    rig r = rig_open("Globals: recdepth 1 :end Plane: texture: reflect 1 1 1 filter 0.5 0.5 0.5 :end :end "
                     "Light: :end",
                     8, 8);
    trace_towards(&r, vec3_make(0, -1, 1), vec3_make(0, 0, 0));
    ck_assert(r.ctx->stats.reflected_rays == 0 && r.ctx->stats.refracted_rays == 0);
    rig_close(&r);
}
END_TEST

/* A child ray is cut off when its weight is below the cutoff (1/1024 by
 * default) in every channel, not in one: a mirror that reflects only
 * green or only blue still spawns its ray; a dim grey one does not. */
START_TEST(weight_cutoff_takes_the_largest_channel)
{
    static const char *const mirrors[] = {"0 0.5 0", "0.0005 0.0005 0.5", "0.5 0.0005 0.0005", "0.0005 0.0005 0.0005"};
    char text[256];
    int n;
    for (n = 0; n < 4; n++) {
        rig r;
        snprintf(text, sizeof text,
                 "Plane: texture: color 0 0 0 ambient 0 diffuse 0 phong 0 reflect %s :end :end Light: :end",
                 mirrors[n]);
        r = rig_open(text, 8, 8);
        trace_towards(&r, vec3_make(0, -1, 1), vec3_make(0, 0, 0));
        ck_assert_msg(r.ctx->stats.reflected_rays == (n < 3 ? 1u : 0u) &&
                          r.ctx->stats.rays_cut_off == (n < 3 ? 0u : 1u),
                      "reflect %s: %llu reflected, %llu cut off", mirrors[n], r.ctx->stats.reflected_rays,
                      r.ctx->stats.rays_cut_off);
        rig_close(&r);
    }
}
END_TEST

Suite *suite_trace(void)
{
    Suite *s = suite_create("trace");
    TCase *tc = tcase_create("trace");
    tcase_add_test(tc, shadow_and_noshadow);
    tcase_add_test(tc, filtered_shadow_is_tinted);
    tcase_add_test(tc, soft_shadow_half_occluded);
    tcase_add_test(tc, occluder_beyond_the_light_casts_no_shadow);
    tcase_add_test(tc, soft_shadow_with_jitter);
    tcase_add_test(tc, mirror_reflects);
    tcase_add_test(tc, clear_glass_is_invisible);
    tcase_add_test(tc, refraction_through_a_slab);
    tcase_add_test(tc, total_internal_reflection);
    tcase_add_test(tc, fog_mixes_towards_fogcolor);
    tcase_add_test(tc, quickscan_lit_from_the_eye);
    tcase_add_test(tc, deep_recursion_between_mirrors);
    tcase_add_test(tc, recdepth_one_means_no_secondary_rays);
    tcase_add_test(tc, weight_cutoff_takes_the_largest_channel);
    suite_add_tcase(s, tc);
    return s;
}

/* Each term of the shading model at known angles (docs/shading.md). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "shade/lighting.h"
#include "util/fp.h"
#include "support.h"

static vec3 unit(double x, double y, double z) { return vec3_normalize(vec3_make(x, y, z)); }

START_TEST(lambert_at_known_angles)
{
    vec3 n = vec3_make(0, 0, 1);
    ck_assert(lambert_term(n, vec3_make(0, 0, 1)) == 1.0);
    ck_assert(fabs(lambert_term(n, unit(1, 0, 1)) - sqrt(0.5)) < 1e-15);
    ck_assert(fabs(lambert_term(n, unit(sqrt(3.0), 0, 1)) - 0.5) < 1e-15); /* 60 degrees */
    ck_assert(lambert_term(n, vec3_make(1, 0, 0)) == 0.0);
    ck_assert(lambert_term(n, unit(0, 1, -1)) == 0.0); /* behind: clamped */
}
END_TEST

START_TEST(highlight_peak_and_width)
{
    vec3 n = vec3_make(0, 0, 1);
    vec3 l = unit(1, 0, 1);
    vec3 mirror = unit(-1, 0, 1);
    /* peak: the eye on the light's mirror direction */
    ck_assert(fabs(phong_term(n, l, mirror, 10.0) - 1.0) < 1e-14);
    /* width: 10 degrees off the mirror direction, cos(10 deg)^phongsize */
    {
        double a = 10.0 * RL_PI / 180.0;
        vec3 off = vec3_make(-sin(RL_PI / 4 + a), 0, cos(RL_PI / 4 + a));
        ck_assert(fabs(phong_term(n, l, off, 10.0) - pow(cos(a), 10.0)) < 1e-12);
        ck_assert(fabs(phong_term(n, l, off, 100.0) - pow(cos(a), 100.0)) < 1e-12);
        ck_assert(phong_term(n, l, off, 100.0) < phong_term(n, l, off, 10.0));
    }
    /* no highlight from a light behind the surface */
    ck_assert(phong_term(n, unit(1, 0, -1), mirror, 10.0) == 0.0);
}
END_TEST

/* The highlight's power: for whole exponents up to 4096 within n + 1
 * ulps of pow (which is within one of c^n), exactly 1 at c = 1 and at
 * n = 0, monotone in n; other exponents are pow's own bits. */
START_TEST(highlight_power_against_pow)
{
    static const double exponents[] = {0, 1, 2, 3, 7, 10, 40, 80, 100, 255, 1000, 4095, 4096};
    int i, k;
    for (k = 0; k < (int)(sizeof exponents / sizeof exponents[0]); k++) {
        double n = exponents[k], rounds = n + 1.0;
        ck_assert(highlight_power(1.0, n) == 1.0);
        for (i = 0; i < 2000; i++) {
            double c = 1.0 - pow(10.0, -6.0 * (i + 0.5) / 2000.0) * (i % 3 ? 1.0 : 0.9);
            double want = pow(c, n), got = highlight_power(c, n);
            if (!(fabs(got - want) <= rounds * DBL_EPSILON * want || (want < 1e-290 && fabs(got - want) < 1e-290)))
                ck_abort_msg("%.17g^%g: %.17g, pow %.17g", c, n, got, want);
        }
    }
    ck_assert(highlight_power(0.5, 0.0) == 1.0);
    ck_assert(highlight_power(0.5, 10.0) == 1.0 / 1024.0); /* exact: powers of two */
    ck_assert(highlight_power(0.7, 40.0) < highlight_power(0.7, 39.0));
    ck_assert(highlight_power(0.7, 2.5) == pow(0.7, 2.5));
    ck_assert(highlight_power(0.7, 4097.0) == pow(0.7, 4097.0));
    ck_assert(highlight_power(0.999, 1e6) == pow(0.999, 1e6));
}
END_TEST

START_TEST(contribution_colours)
{
    texture t;
    rgb c;
    vec3 n = vec3_make(0, 0, 1);
    memset(&t, 0, sizeof t);
    t.diffuse = 0.8;
    t.phong = 0.5;
    t.phongsize = 10.0;
    /* 4.4.7: the highlight has the light's colour, not the object's: a
     * black object under a green light shows a green highlight */
    c = light_contribution(&t, rgb_make(0, 0, 0), n, n, n, rgb_make(0, 1, 0), rgb_make(1, 1, 1));
    ck_assert(c.r == 0.0 && fabs(c.g - 0.5) < 1e-15 && c.b == 0.0);
    /* diffuse: object colour x light colour x diffuse x N.L */
    t.phong = 0.0;
    c = light_contribution(&t, rgb_make(1, 0.5, 0.25), n, unit(sqrt(3.0), 0, 1), n, rgb_make(1, 1, 0.5),
                           rgb_make(1, 1, 1));
    ck_assert(fabs(c.r - 0.4) < 1e-15 && fabs(c.g - 0.2) < 1e-15 && fabs(c.b - 0.05) < 1e-15);
    /* a filtered (shadowed through glass) light is tinted */
    c = light_contribution(&t, rgb_make(1, 1, 1), n, n, n, rgb_make(1, 1, 1), rgb_make(0.5, 0, 1));
    ck_assert(fabs(c.r - 0.4) < 1e-15 && c.g == 0.0 && fabs(c.b - 0.8) < 1e-15);
    /* 4.4.6: ambient x colour; and the local colour scaled by 1 - filter */
    t.ambient = 0.2;
    t.filter = rgb_make(1, 0.5, 0);
    c = ambient_contribution(&t, rgb_make(1, 1, 1));
    ck_assert(c.r == 0.0 && fabs(c.g - 0.1) < 1e-15 && fabs(c.b - 0.2) < 1e-15);
}
END_TEST

/* light_contribution reads the exponent's whole part from a prepared
 * texture: the same bits as an unprepared one's (which finds it again),
 * for whole exponents, fractional ones, those beyond 4096 (pow), 0, and
 * normals that are not numbers; and phong_term's highlight, which the
 * contribution shares N.L with. */
START_TEST(prepared_contribution_is_the_same)
{
    static const double sizes[] = {10.0, 40.0, 0.0, 1.0, 2.5, 4096.0, 4097.0, 1e6, -3.0};
    const vec3 normals[] = {vec3_make(0, 0, 1), unit(0.3, -0.2, 1), vec3_make(NAN, 0, 1)};
    vec3 to_light = unit(1, 0.5, 2), to_eye = unit(-0.9, -0.4, 2);
    size_t i, j;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        for (j = 0; j < sizeof normals / sizeof normals[0]; j++) {
            texture raw, prepared;
            rgb a, b;
            double want_highlight = phong_term(normals[j], to_light, to_eye, sizes[i]);
            ck_assert_int_eq(texture_init_default(&raw), 0);
            raw.phong = 0.5;
            raw.phongsize = sizes[i];
            ck_assert_int_eq(texture_copy(&prepared, &raw), 0);
            texture_prepare(&prepared);
            ck_assert_int_eq(raw.prepared, 0);
            ck_assert_int_eq(prepared.prepared, 1);
            a = light_contribution(&raw, rgb_make(0, 0, 0), normals[j], to_light, to_eye, rgb_make(1, 1, 1),
                                   rgb_make(1, 1, 1));
            b = light_contribution(&prepared, rgb_make(0, 0, 0), normals[j], to_light, to_eye, rgb_make(1, 1, 1),
                                   rgb_make(1, 1, 1));
            ck_assert_msg(memcmp(&a, &b, sizeof a) == 0, "phongsize %g, normal %zu: prepared differs", sizes[i], j);
            /* a black object shows only the highlight: phong * phong_term */
            if (isnan(want_highlight))
                ck_assert(isnan(a.r));
            else
                ck_assert_msg(a.r == 0.5 * want_highlight, "phongsize %g: %.17g, want %.17g", sizes[i], a.r,
                              0.5 * want_highlight);
            if (j == 0 && sizes[i] == 40.0)
                ck_assert(a.r > 0.1); /* near the mirror direction: a highlight to compare */
            texture_free(&raw);
            texture_free(&prepared);
        }
    }
}
END_TEST

START_TEST(mirror_direction)
{
    vec3 r = reflect_direction(unit(1, 0, -1), vec3_make(0, 0, 1));
    ck_assert_vec3_near(r, sqrt(0.5), 0, sqrt(0.5), 1e-15);
}
END_TEST

START_TEST(snell_at_known_angles)
{
    vec3 n = vec3_make(0, 0, 1), t;
    double eta = 1.0 / 1.5;
    double incidence = 45.0 * RL_PI / 180.0;
    vec3 d = vec3_make(sin(incidence), 0, -cos(incidence));
    double sin_t;
    ck_assert_int_eq(refract_direction(d, n, eta, &t), 1);
    /* n1 sin(i) = n2 sin(t) */
    sin_t = sin(incidence) / 1.5;
    ck_assert_vec3_near(t, sin_t, 0, -sqrt(1 - sin_t * sin_t), 1e-15);
    /* straight in, straight through */
    ck_assert_int_eq(refract_direction(vec3_make(0, 0, -1), n, eta, &t), 1);
    ck_assert_vec3_near(t, 0, 0, -1, 1e-15);
    /* leaving glass: the critical angle is asin(1/1.5) = 41.81 degrees */
    {
        double critical = asin(1.0 / 1.5);
        vec3 below = vec3_make(sin(critical - 1e-6), 0, -cos(critical - 1e-6));
        vec3 beyond = vec3_make(sin(critical + 1e-6), 0, -cos(critical + 1e-6));
        ck_assert_int_eq(refract_direction(below, n, 1.5, &t), 1);
        ck_assert(fabs(t.z) < 1e-2); /* nearly grazing */
        ck_assert_int_eq(refract_direction(beyond, n, 1.5, &t), 0); /* total internal reflection */
    }
}
END_TEST

START_TEST(fog_at_known_distances)
{
    /* 4.12.12: 63 % at the fog distance */
    ck_assert(fabs(fog_intensity(20.0, 20.0) - (1.0 - exp(-1.0))) < 1e-15);
    ck_assert(fabs(fog_intensity(20.0, 20.0) - 0.6321205588285577) < 1e-15);
    ck_assert(fog_intensity(0.0, 20.0) == 0.0);
    ck_assert(fabs(fog_intensity(40.0, 20.0) - (1.0 - exp(-2.0))) < 1e-15);
    ck_assert(fog_intensity(INFINITY, 20.0) == 1.0);
    ck_assert(fog_intensity(5.0, 0.0) == 0.0);
    ck_assert(fog_intensity(5.0, -3.0) == 0.0);
}
END_TEST

START_TEST(soft_light_samples_on_the_disc)
{
    vec3 centre = vec3_make(0, 0, 10), towards = vec3_make(0, 0, 0);
    int i, j, n = 4;
    double size = 2.0;
    vec3 sum = vec3_make(0, 0, 0);
    light_disc disc;
    light_disc_facing(&disc, centre, size, n, towards);
    for (j = 0; j <= n; j++) {
        for (i = 0; i <= n; i++) {
            vec3 p = light_disc_sample(&disc, i, j, 0.0, 0.5, 0.5);
            vec3 d = vec3_sub(p, centre);
            /* in the plane facing the point, within the radius */
            ck_assert(fabs(d.z) < 1e-15);
            ck_assert(vec3_length(d) <= 0.5 * size + 1e-15);
            sum = vec3_add(sum, d);
        }
    }
    /* the jitter-free grid is symmetric about the centre */
    ck_assert(vec3_length(sum) < 1e-12);
    /* the middle cell of an odd grid is the centre */
    light_disc_facing(&disc, centre, size, 2, towards);
    ck_assert_vec3_near(light_disc_sample(&disc, 1, 1, 0.0, 0.9, 0.1), 0, 0, 10, 1e-15);
    /* the outer cells reach out to the rim: the corner cell's centre of a
     * 2 x 2 grid is at (+-0.5, +-0.5) of the square, radius 0.5 on the disc */
    light_disc_facing(&disc, centre, size, 1, towards);
    ck_assert(fabs(vec3_length(vec3_sub(light_disc_sample(&disc, 0, 0, 0.0, 0.5, 0.5), centre)) - 0.5) < 1e-15);
    /* jitter moves within the cell */
    {
        vec3 a;
        light_disc_facing(&disc, centre, size, 2, towards);
        a = light_disc_sample(&disc, 1, 1, 1.0, 0.9, 0.1);
        ck_assert(vec3_length(vec3_sub(a, centre)) > 0.0);
        ck_assert(vec3_length(vec3_sub(a, centre)) <= size / 3.0 * 0.5 * sqrt(2.0) + 1e-12);
    }
}
END_TEST

/* Jittered samples at known places: cell (i, j) of the grid on [-1, 1]^2
 * moved by jitter * (u - 0.5, v - 0.5) cells, then Shirley and Chiu's
 * concentric map (1997), written out here with libm's sin and cos. */
typedef struct jitter_case {
    int softness, i, j;
    double jitter, u, v;
} jitter_case;

static const jitter_case jitter_cases[] = {
    {1, 1, 0, 0.5, 0.9, 0.2}, {1, 0, 1, 1.0, 0.0, 0.999}, {3, 2, 3, 1.0, 0.25, 0.75}, {4, 0, 0, 0.3, 0.5, 0.1},
    {4, 2, 2, 1.0, 0.8, 0.3}, {2, 1, 1, 0.0, 0.99, 0.01}, {5, 5, 1, 0.7, 0.05, 0.95},
};

START_TEST(soft_light_jittered_samples)
{
    const jitter_case *k = &jitter_cases[_i];
    vec3 centre = vec3_make(1, 2, 10), towards = vec3_make(1, 2, 0), p;
    double cell = 2.0 / (k->softness + 1), size = 3.0, x, y;
    double a = -1.0 + cell * (k->i + 0.5 + k->jitter * (k->u - 0.5));
    double b = -1.0 + cell * (k->j + 0.5 + k->jitter * (k->v - 0.5));
    light_disc disc;
    if (a == 0.0 && b == 0.0) {
        x = y = 0.0; /* the middle of an odd grid, unjittered */
    } else if (fabs(a) > fabs(b)) {
        x = a * cos(RL_PI / 4 * b / a);
        y = a * sin(RL_PI / 4 * b / a);
    } else {
        x = b * cos(RL_PI / 2 - RL_PI / 4 * a / b);
        y = b * sin(RL_PI / 2 - RL_PI / 4 * a / b);
    }
    light_disc_facing(&disc, centre, size, k->softness, towards);
    p = light_disc_sample(&disc, k->i, k->j, k->jitter, k->u, k->v);
    /* facing straight down (w = -z, helper +x): across = w x helper = -y,
     * up = w x across = -x, each half the diameter long */
    ck_assert_vec3_near(p, 1.0 - 0.5 * size * y, 2.0 - 0.5 * size * x, 10.0, 1e-14);
}
END_TEST

START_TEST(quarter_sincos_is_accurate)
{
    int i;
    for (i = -1000; i <= 1000; i++) {
        double x = (RL_PI / 4.0) * i / 1000.0, s, c;
        fp_sincos_quarter(x, &s, &c);
        ck_assert_msg(fabs(s - sin(x)) < 3e-15 && fabs(c - cos(x)) < 3e-15, "x = %.17g: %.17g %.17g", x, s - sin(x),
                      c - cos(x));
    }
}
END_TEST

Suite *suite_lighting(void)
{
    Suite *s = suite_create("lighting");
    TCase *tc = tcase_create("terms");
    tcase_add_test(tc, lambert_at_known_angles);
    tcase_add_test(tc, highlight_peak_and_width);
    tcase_add_test(tc, highlight_power_against_pow);
    tcase_add_test(tc, contribution_colours);
    tcase_add_test(tc, prepared_contribution_is_the_same);
    tcase_add_test(tc, mirror_direction);
    tcase_add_test(tc, snell_at_known_angles);
    tcase_add_test(tc, fog_at_known_distances);
    tcase_add_test(tc, soft_light_samples_on_the_disc);
    tcase_add_loop_test(tc, soft_light_jittered_samples, 0, (int)(sizeof jitter_cases / sizeof jitter_cases[0]));
    tcase_add_test(tc, quarter_sincos_is_accurate);
    suite_add_tcase(s, tc);
    return s;
}

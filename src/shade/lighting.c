/* The Whitted shading terms; formulas in docs/shading.md. */
#include "shade/lighting.h"

#include <math.h>

#include "util/fp.h"

/* max(0, N.L), from N.L */
static double lambert_of(double nl) { return nl > 0.0 ? nl : 0.0; }

double lambert_term(vec3 normal, vec3 to_light) { return lambert_of(vec3_dot(normal, to_light)); }

/* c^n for the highlight, 0 < c <= 1: for a whole n up to 4096 (4.4.8's
 * typical 1 to 100 and the default 10, and far beyond) by repeated squaring, a dozen
 * multiplications instead of pow's hundred-odd instructions, with a
 * relative error under n ulps (each squaring doubles the error before it:
 * (n - 1) u to first order; docs/shading.md, "The highlight's power");
 * otherwise pow. */
static double power_by_squaring(double c, int whole, double n)
{
    double result = 1.0, base = c;
    unsigned bits;
    if (whole < 0)
        return pow(c, n);
    for (bits = (unsigned)whole; bits != 0; bits >>= 1) {
        if (bits & 1u)
            result *= base;
        base *= base;
    }
    return result;
}

double highlight_power(double c, double n) { return power_by_squaring(c, highlight_whole_power(n), n); }

/* phong_term with N.L already found and the exponent's whole part (or -1)
 * beside it: light_contribution's lambert term has the same N.L. */
static double phong_with(double nl, vec3 normal, vec3 to_light, vec3 to_eye, int whole, double phongsize)
{
    /* R = 2 (N.L) N - L, the light's mirror direction (4.4.7). */
    vec3 r = vec3_sub(vec3_scale(normal, 2.0 * nl), to_light);
    double c = vec3_dot(r, to_eye);
    if (nl <= 0.0 || c <= 0.0)
        return 0.0;
    return power_by_squaring(c > 1.0 ? 1.0 : c, whole, phongsize);
}

double phong_term(vec3 normal, vec3 to_light, vec3 to_eye, double phongsize)
{
    return phong_with(vec3_dot(normal, to_light), normal, to_light, to_eye, highlight_whole_power(phongsize),
                      phongsize);
}

rgb filtered_local(const texture *t, rgb local)
{
    return rgb_make(local.r * (1.0 - t->filter.r), local.g * (1.0 - t->filter.g), local.b * (1.0 - t->filter.b));
}

rgb ambient_contribution(const texture *t, rgb color) { return filtered_local(t, rgb_scale(color, t->ambient)); }

rgb light_contribution(const texture *t, rgb color, vec3 normal, vec3 to_light, vec3 to_eye, rgb light_color,
                       rgb transmission)
{
    rgb arriving = rgb_mul(light_color, transmission);
    /* lambert_term and phong_term, sharing N.L and the prepared exponent */
    double nl = vec3_dot(normal, to_light);
    double diffuse = t->diffuse * lambert_of(nl);
    double highlight =
        t->phong > 0.0 ? t->phong * phong_with(nl, normal, to_light, to_eye, texture_whole_power(t), t->phongsize) : 0.0;
    rgb result = filtered_local(t, rgb_scale(rgb_mul(color, arriving), diffuse));
    return rgb_add_scaled(result, arriving, highlight);
}

vec3 reflect_direction(vec3 d, vec3 n) { return vec3_sub(d, vec3_scale(n, 2.0 * vec3_dot(d, n))); }

int refract_direction(vec3 d, vec3 n, double eta, vec3 *out)
{
    double cos_i = -vec3_dot(d, n);
    double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    double cos_t;
    if (sin2_t > 1.0)
        return 0;
    cos_t = sqrt(1.0 - sin2_t);
    *out = vec3_normalize(vec3_add(vec3_scale(d, eta), vec3_scale(n, eta * cos_i - cos_t)));
    return 1;
}

double fog_intensity(double distance, double fog_distance)
{
    if (fog_distance <= 0.0)
        return 0.0;
    if (!isfinite(distance))
        return 1.0;
    return -expm1(-distance / fog_distance);
}

/* Shirley and Chiu's concentric map from [-1,1]^2 onto the unit disc:
 * r = a, phi = (pi/4) b/a when |a| > |b|, else r = b, phi = pi/2 - (pi/4)
 * a/b. cos and sin of pi/2 - t are sin and cos of t, so only angles up to
 * pi/4 are needed (fp_sincos_quarter, no libm call per shadow ray). */
static void concentric_disc(double a, double b, double *x, double *y)
{
    double s, c;
    if (a == 0.0 && b == 0.0) {
        *x = *y = 0.0;
        return;
    }
    if (fabs(a) > fabs(b)) {
        fp_sincos_quarter((RL_PI / 4.0) * (b / a), &s, &c);
        *x = a * c;
        *y = a * s;
    } else {
        fp_sincos_quarter((RL_PI / 4.0) * (a / b), &s, &c);
        *x = b * s;
        *y = b * c;
    }
}

void light_disc_facing(light_disc *disc, vec3 centre, double size, int softness, vec3 towards)
{
    vec3 w = vec3_normalize(vec3_sub(towards, centre));
    vec3 helper = fabs(w.x) < 0.9 ? vec3_make(1.0, 0.0, 0.0) : vec3_make(0.0, 1.0, 0.0);
    vec3 e1 = vec3_normalize(vec3_cross(w, helper));
    vec3 e2 = vec3_cross(w, e1);
    disc->centre = centre;
    disc->across = vec3_scale(e1, 0.5 * size);
    disc->up = vec3_scale(e2, 0.5 * size);
    disc->cells = softness + 1;
    disc->cell = 2.0 / disc->cells;
}

vec3 light_disc_sample(const light_disc *disc, int i, int j, double jitter, double u, double v)
{
    double a = -1.0 + disc->cell * ((double)i + 0.5 + jitter * (u - 0.5));
    double b = -1.0 + disc->cell * ((double)j + 0.5 + jitter * (v - 0.5));
    double x, y;
    concentric_disc(a, b, &x, &y);
    return vec3_add(disc->centre, vec3_add(vec3_scale(disc->across, x), vec3_scale(disc->up, y)));
}

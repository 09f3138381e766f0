/* Colours: red, green and blue, 0.0 to 1.0 in scene files (4.1). Sums of
 * light may exceed 1; they are clamped only when a pixel is written. */
#ifndef RAYLAB_COLOR_H
#define RAYLAB_COLOR_H

typedef struct rgb {
    double r, g, b;
} rgb;

static inline rgb rgb_make(double r, double g, double b)
{
    rgb c;
    c.r = r;
    c.g = g;
    c.b = b;
    return c;
}

static inline rgb rgb_add(rgb a, rgb b) { return rgb_make(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline rgb rgb_mul(rgb a, rgb b) { return rgb_make(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline rgb rgb_scale(rgb a, double s) { return rgb_make(a.r * s, a.g * s, a.b * s); }

/* a + b * s */
static inline rgb rgb_add_scaled(rgb a, rgb b, double s)
{
    return rgb_make(a.r + b.r * s, a.g + b.g * s, a.b + b.b * s);
}

/* (1 - f) * a + f * b */
static inline rgb rgb_mix(rgb a, rgb b, double f)
{
    return rgb_make(a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f);
}

static inline double rgb_max_component(rgb a)
{
    double m = a.r > a.g ? a.r : a.g;
    return m > a.b ? m : a.b;
}

static inline int rgb_is_black(rgb a) { return a.r == 0.0 && a.g == 0.0 && a.b == 0.0; }

#endif

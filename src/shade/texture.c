/* 4.4 textures: the defaults, ownership, and the colour at a point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "raylab/texture.h"

int texture_init_default(texture *t)
{
    memset(t, 0, sizeof *t);
    t->map.entries = NULL;
    t->image = NULL;
    warp_init(&t->warp);
    t->pattern = PATTERN_NONE;             /* 4.4.3.13 */
    t->reflect = rgb_make(0.0, 0.0, 0.0);  /* 4.4.4 */
    t->filter = rgb_make(0.0, 0.0, 0.0);   /* 4.4.9 */
    t->diffuse = 0.8;                      /* 4.4.5 */
    t->ambient = 0.2;                      /* 4.4.6 */
    t->phong = 0.3;                        /* 4.4.7 */
    t->phongsize = 10.0;                   /* 4.4.8 */
    t->ior = 1.0;                          /* 4.4.10 */
    t->turbulence = 0.0;                   /* 4.4.12 */
    /* 4.4.1, 4.4.2: colour 1 0.3 0, which makes the map red to black. */
    return colormap_set_single(&t->map, rgb_make(1.0, 0.3, 0.0));
}

static int copy_image_map(texture *dst, const image_map *src)
{
    dst->image = malloc(sizeof *dst->image);
    if (!dst->image)
        return -1;
    if (image_map_copy(dst->image, src) != 0) {
        free(dst->image);
        dst->image = NULL;
        return -1;
    }
    return 0;
}

int texture_copy(texture *dst, const texture *src)
{
    *dst = *src;
    dst->prepared_uniform = 0; /* the copy may be changed */
    dst->prepared = 0;
    dst->map.entries = NULL;
    dst->map.count = 0;
    warp_init(&dst->warp);
    dst->image = NULL;
    if (colormap_copy(&dst->map, &src->map) != 0 || warp_copy(&dst->warp, &src->warp) != 0 ||
        (src->image && copy_image_map(dst, src->image) != 0)) {
        texture_free(dst);
        return -1;
    }
    return 0;
}

void texture_free(texture *t)
{
    colormap_free(&t->map);
    warp_free(&t->warp);
    if (t->image) {
        image_map_free(t->image);
        free(t->image);
        t->image = NULL;
    }
}

/* The order of 4.4.11 and 4.4.12: the texture's transforms, then its
 * turbulence (which distorts "the pattern or image"), then the image's
 * own transforms inside image_map_lookup. Outside an image under notile,
 * the pattern and colormap show (4.4.11.5). */
rgb texture_color_at(const texture *t, vec3 p)
{
    rgb color;
    vec3 q = warp_to_local(&t->warp, p);
    if (t->turbulence != 0.0)
        q = turbulence_displace(q, t->turbulence);
    if (t->image && image_map_lookup(t->image, q, &color))
        return color;
    return colormap_lookup(&t->map, pattern_value(t->pattern, q));
}

int texture_is_uniform(const texture *t) { return t->pattern == PATTERN_NONE && !t->image; }

/* 4.4.3.13: pattern none takes the colour at index 0. */
rgb texture_uniform_color(const texture *t) { return colormap_lookup(&t->map, 0.0); }

void texture_prepare(texture *t)
{
    t->prepared_uniform = texture_is_uniform(t);
    t->prepared_color = t->prepared_uniform ? texture_uniform_color(t) : rgb_make(0.0, 0.0, 0.0);
    t->prepared_reflects = !rgb_is_black(t->reflect);
    t->prepared_filters = !rgb_is_black(t->filter);
    t->prepared_power = highlight_whole_power(t->phongsize);
    t->prepared = 1;
}

int highlight_whole_power(double n)
{
    return n >= 0.0 && n <= 4096.0 && n == floor(n) ? (int)n : -1;
}

/* Textures (4.4): a colormap indexed by a pattern or replaced by an image,
 * surface coefficients for the shading model, turbulence, and texture
 * transforms including the texture-only whirl and twist (4.6.4, 4.6.5). */
#ifndef RAYLAB_TEXTURE_H
#define RAYLAB_TEXTURE_H

#include "raylab/affine.h"
#include "raylab/color.h"
#include "raylab/error.h"
#include "raylab/image.h"
#include "raylab/vec3.h"

/* ---- texture transforms ---- */

typedef enum warp_kind {
    WARP_AFFINE, /* scale, move, rotate: kept as a map with its inverse */
    WARP_WHIRL,  /* 4.6.4 */
    WARP_TWIST   /* 4.6.5 */
} warp_kind;

typedef struct warp_step {
    warp_kind kind;
    xform map;              /* WARP_AFFINE */
    double whirl_radius;    /* WARP_WHIRL: > 0 */
    double whirl_intensity; /* WARP_WHIRL: turns at the centre; negative turns clockwise */
    double twist_height;    /* WARP_TWIST: z-height of one full turn, non-zero */
} warp_step;

/* A sequence of texture transforms in the order written. Consecutive affine
 * steps are merged into one as they are appended. */
typedef struct warp {
    warp_step *steps;
    int count, capacity;
} warp;

void warp_init(warp *w);
void warp_free(warp *w);
/* dst is taken as uninitialised (not freed first). 0 on success; on
 * failure dst is left empty. */
int warp_copy(warp *dst, const warp *src);
void warp_clear(warp *w);                  /* 4.6.6 none */
/* Each returns 0, or -1 when out of memory or an argument is invalid
 * (whirl radius <= 0, twist height 0, or a non-finite value); the parser
 * checks the arguments first so that it can say which one is wrong. An
 * identity affine step adds nothing. */
int warp_append_affine(warp *w, const xform *step);
/* 4.6.4: the texture turns about +z by 2 pi intensity (1 - r/radius)^2 at
 * distance r < radius from the z axis, not at all beyond. */
int warp_append_whirl(warp *w, double radius, double intensity);
/* 4.6.5: the texture turns about +z by 2 pi z / height. */
int warp_append_twist(warp *w, double height);
/* Takes a point from the space the texture lives in to the texture's own
 * space: applies the inverse of every step, last step first. */
vec3 warp_to_local(const warp *w, vec3 p);

/* ---- colormaps (4.4.2) ---- */

typedef struct colormap_entry {
    double position; /* 0 .. 1, ascending */
    rgb color;
} colormap_entry;

typedef struct colormap {
    colormap_entry *entries;
    int count;
} colormap;

/* Linear interpolation between the entries around index (clamped to 0..1;
 * NaN counts as 0). At equal positions (a hard step) the later entry wins.
 * Before the first entry: its colour; after the last: the last colour; an
 * empty map: black. */
rgb colormap_lookup(const colormap *map, double index);
/* Replaces the entries with a copy of `count` entries (ascending positions,
 * the caller checks). 0 on success; on failure the map is unchanged. */
int colormap_set(colormap *map, const colormap_entry *entries, int count);
/* 4.4.2: `color c` makes the two-entry map c at 0, black at 1. */
int colormap_set_single(colormap *map, rgb color);
/* dst is taken as uninitialised. 0 on success; on failure dst is empty. */
int colormap_copy(colormap *dst, const colormap *src);
void colormap_free(colormap *map);

/* ---- patterns (4.4.3) ---- */

typedef enum pattern_kind {
    PATTERN_NONE,
    PATTERN_CHECKER,
    PATTERN_CIRCLES,
    PATTERN_RINGS,
    PATTERN_SPOTS,
    PATTERN_GRADIENT,
    PATTERN_SQUARES,
    PATTERN_MARBLE,
    PATTERN_SOFTMARBLE,
    PATTERN_BLURB,
    PATTERN_MANDEL,
    PATTERN_WOOD,
    PATTERN_ANGULAR,
    PATTERN_COUNT
} pattern_kind;

/* The colormap index, 0..1, of a pattern at a point in texture space. */
double pattern_value(pattern_kind kind, vec3 p);
const char *pattern_name(pattern_kind kind);
/* Lower-case identifier to kind; returns 0 when known. */
int pattern_from_name(const char *name, pattern_kind *kind);

/* ---- noise and turbulence (4.4.12) ---- */

/* Smooth deterministic solid noise in [-1, 1], 0 at every integer point
 * (improved Perlin noise on a hashed lattice; docs/textures.md). */
double noise3(vec3 p);
/* The point displaced by turbulence of the given intensity (0: unchanged,
 * and no noise is evaluated): p + intensity * six octaves of vector noise. */
vec3 turbulence_displace(vec3 p, double intensity);

/* ---- image maps (4.4.11) ---- */

typedef enum image_mapping {
    MAPPING_PLANAR,
    MAPPING_SPHERICAL,
    MAPPING_CYLINDRICAL
} image_mapping;

typedef struct image_map {
    const raster *image; /* shared: an image used by many textures is loaded once */
    image_mapping mapping;
    int tile;        /* 4.4.11.5, default on */
    int interpolate; /* 4.4.11.6, default off */
    warp warp;       /* the image section's own transforms */
    srcloc loc;
    int srgb;        /* the texels are sRGB-encoded (--gamma=srgb): decoded to linear */
} image_map;

/* The image colour at a point in the image's space. Returns 0 (and leaves
 * *out alone) when the point falls outside the image under notile. */
int image_map_lookup(const image_map *map, vec3 p, rgb *out);
/* No image, planar, tile, nointerpolate, no transforms. */
void image_map_init(image_map *map);
/* dst is taken as uninitialised; the raster stays shared. 0 on success. */
int image_map_copy(image_map *dst, const image_map *src);
/* Frees the map's transforms, never the raster (the scene owns it). */
void image_map_free(image_map *map);

/* ---- textures ---- */

typedef struct texture {
    srcloc loc;
    colormap map;
    pattern_kind pattern;
    rgb reflect, filter;
    double diffuse, ambient, phong, phongsize, ior, turbulence;
    warp warp;        /* transform: inside the texture */
    image_map *image; /* NULL when the texture has no image section; owned
                         (malloc'd), freed by texture_free */
    /* Set by texture_prepare (scene_prepare runs it on every texture of the
     * scene): 1 when the texture is uniform, with its colour; 0 otherwise
     * or not prepared (texture_init_default and texture_copy clear it). */
    int prepared_uniform;
    rgb prepared_color;
    /* Also set by texture_prepare, for what the tracer reads at every hit,
     * and valid only while `prepared` is 1 (texture_init_default and
     * texture_copy clear it): whether reflect and filter are other than
     * black (4.4.4, 4.4.9), and phongsize as highlight_whole_power gives
     * it. */
    int prepared;
    int prepared_reflects, prepared_filters;
    int prepared_power;
} texture;

/* The hard-coded defaults of 4.4: colour 1 0.3 0 (to black), pattern none,
 * reflect and filter 0, diffuse 0.8, ambient 0.2, phong 0.3, phongsize 10,
 * ior 1, turbulence 0, no transform, no image. Returns 0 on success. */
int texture_init_default(texture *t);
/* Deep copy (the image raster stays shared). dst is taken as
 * uninitialised. 0 on success; on failure dst holds nothing to free. */
int texture_copy(texture *dst, const texture *src);
/* Frees what the texture owns (not the struct itself, not the raster). */
void texture_free(texture *t);

/* The surface colour at a point given in the frame the texture was declared
 * in: applies the texture's transforms, turbulence, then the image or the
 * pattern and colormap. */
rgb texture_color_at(const texture *t, vec3 p);

/* Does the texture have one colour everywhere (pattern none and no image:
 * transforms and turbulence then move nothing that shows)? Its colour is
 * texture_uniform_color, which is texture_color_at's at every point. */
int texture_is_uniform(const texture *t);
rgb texture_uniform_color(const texture *t);

/* Caches whether the texture is uniform and its colour (texture_uniform_
 * color's, the same bits), for the tracer to read without a call; to be
 * run again after any change to the texture. */
void texture_prepare(texture *t);

/* Does the texture reflect (4.4.4), let light through (4.4.9)? From the
 * cache when prepared. */
static inline int texture_reflects(const texture *t)
{
    return t->prepared ? t->prepared_reflects : !rgb_is_black(t->reflect);
}

static inline int texture_filters(const texture *t)
{
    return t->prepared ? t->prepared_filters : !rgb_is_black(t->filter);
}

/* 4.4.8: the exponent n as a whole number of squarings' worth, 0 to 4096,
 * or -1 when it is not one (highlight_power then uses pow). */
int highlight_whole_power(double n);

/* The texture's phongsize as highlight_whole_power gives it, from the
 * cache when prepared. */
static inline int texture_whole_power(const texture *t)
{
    return t->prepared ? t->prepared_power : highlight_whole_power(t->phongsize);
}

#endif

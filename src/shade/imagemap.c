/* 4.4.11 image maps: a point in the image's space becomes image
 * coordinates (u, v) in [0,1]^2 by one of the three mappings of 4.4.11.4,
 * then a texel colour (4.4.11.6). u = 0 is the left column, v = 0 the
 * bottom row and v = 1 the top (raster rows are stored top first). The
 * conventions are drawn in docs/textures.md. */
#include <math.h>
#include <string.h>

#include "raylab/texture.h"
#include "shade/srgb.h"

/* Image coordinates and, per axis, whether the image repeats along it
 * (bilinear filtering then wraps across the edge instead of clamping). */
typedef struct image_uv {
    double u, v;
    int wrap_u, wrap_v;
} image_uv;

/* x - floor(x) in [0, 1]; non-finite x gives 0. */
static double wrap_unit(double x)
{
    double f = x - floor(x);
    return f == f ? f : 0.0;
}

static int inside_unit(double x) { return x >= 0.0 && x < 1.0; }

/* The angle around z, counter-clockwise seen from +z, as a fraction of a
 * turn starting at +y: +y 0, -x 0.25, -y 0.5, +x 0.75. So the image centre
 * faces -y (where the default camera of 4.11.1 stands) and the image's
 * left-to-right runs from -x to +x as seen from there: unmirrored from
 * outside. The seam is at +y, behind the object. */
static double turns_from_positive_y(vec3 p)
{
    double a = atan2(-p.x, p.y) + 0.0; /* + 0.0 turns -0 into +0 */
    if (a < 0.0)
        a += 2.0 * RL_PI;
    return a / (2.0 * RL_PI);
}

/* 4.4.11.4.1: z is thrown away; the image's lower-left corner is (0,0),
 * its upper-right (1,1). Tiled, it repeats over the whole xy plane. */
static int planar_uv(const image_map *map, vec3 p, image_uv *uv)
{
    uv->wrap_u = uv->wrap_v = map->tile;
    if (map->tile) {
        uv->u = wrap_unit(p.x);
        uv->v = wrap_unit(p.y);
        return 1;
    }
    if (!inside_unit(p.x) || !inside_unit(p.y))
        return 0;
    uv->u = p.x;
    uv->v = p.y;
    return 1;
}

/* 4.4.11.4.2: one copy wrapped round the origin like a world map: u from
 * the angle around z, v from the latitude, 0 at the south pole (-z), 1 at
 * the north pole (+z). tile/notile have no effect (4.4.11.5). */
static int spherical_uv(const image_map *map, vec3 p, image_uv *uv)
{
    double latitude = atan2(p.z, sqrt(p.x * p.x + p.y * p.y));
    (void)map;
    uv->u = turns_from_positive_y(p);
    uv->v = 0.5 + latitude / RL_PI;
    uv->wrap_u = 1;
    uv->wrap_v = 0;
    return 1;
}

/* 4.4.11.4.3: one turn around z (u as for spherical), v = z from 0 to 1,
 * repeating every unit of z when tiled. */
static int cylindrical_uv(const image_map *map, vec3 p, image_uv *uv)
{
    uv->u = turns_from_positive_y(p);
    uv->wrap_u = 1;
    uv->wrap_v = map->tile;
    if (map->tile) {
        uv->v = wrap_unit(p.z);
        return 1;
    }
    if (!inside_unit(p.z))
        return 0;
    uv->v = p.z;
    return 1;
}

/* Indexed by image_mapping. */
static int (*const mapping_uv[])(const image_map *map, vec3 p, image_uv *uv) = {planar_uv, spherical_uv,
                                                                                  cylindrical_uv};

static int clamp_index(long i, int size) { return i < 0 ? 0 : i >= size ? size - 1 : (int)i; }

static int wrap_index(long i, int size)
{
    long m = i % size;
    return (int)(m < 0 ? m + size : m);
}

static int texel_index(long i, int size, int wrap) { return wrap ? wrap_index(i, size) : clamp_index(i, size); }

/* The texel in column x, row y counted from the bottom, as 0..1 linear
 * colour: the bytes themselves, or their sRGB decoding (docs/images.md). */
static rgb texel(const image_map *map, int x, int y_from_bottom)
{
    const raster *image = map->image;
    const unsigned char *px =
        image->pixels + ((size_t)(image->height - 1 - y_from_bottom) * (size_t)image->width + (size_t)x) * 3;
    if (map->srgb)
        return rgb_make(srgb_byte_to_linear[px[0]], srgb_byte_to_linear[px[1]], srgb_byte_to_linear[px[2]]);
    return rgb_make(px[0] / 255.0, px[1] / 255.0, px[2] / 255.0);
}

/* 4.4.11.6 nointerpolate: the texel containing (u, v). u = 1 (from rounding
 * a tiny negative u) stays in the last column. */
static rgb nearest_texel(const image_map *map, const image_uv *uv)
{
    const raster *image = map->image;
    int x = clamp_index((long)floor(uv->u * image->width), image->width);
    int y = clamp_index((long)floor(uv->v * image->height), image->height);
    return texel(map, x, y);
}

/* 4.4.11.6 interpolate: bilinear between the four texel centres around
 * (u, v); texel (i, j) has its centre at ((i + 0.5) / width, (j + 0.5) /
 * height). Across an edge the image wraps where it repeats and clamps
 * where it does not. */
static rgb bilinear_texel(const image_map *map, const image_uv *uv)
{
    const raster *image = map->image;
    double s = uv->u * image->width - 0.5, t = uv->v * image->height - 0.5;
    double s0 = floor(s), t0 = floor(t), fs = s - s0, ft = t - t0;
    int x0 = texel_index((long)s0, image->width, uv->wrap_u);
    int x1 = texel_index((long)s0 + 1, image->width, uv->wrap_u);
    int y0 = texel_index((long)t0, image->height, uv->wrap_v);
    int y1 = texel_index((long)t0 + 1, image->height, uv->wrap_v);
    rgb bottom = rgb_mix(texel(map, x0, y0), texel(map, x1, y0), fs);
    rgb top = rgb_mix(texel(map, x0, y1), texel(map, x1, y1), fs);
    return rgb_mix(bottom, top, ft);
}

int image_map_lookup(const image_map *map, vec3 p, rgb *out)
{
    image_uv uv;
    const raster *image = map->image;
    if (!image || image->width <= 0 || image->height <= 0 || !image->pixels)
        return 0;
    if ((int)map->mapping < 0 || map->mapping > MAPPING_CYLINDRICAL)
        return 0;
    p = warp_to_local(&map->warp, p);
    if (!mapping_uv[map->mapping](map, p, &uv))
        return 0;
    /* Keeps NaN (from a non-finite point) away from the integer casts. */
    uv.u = fmin(fmax(uv.u, 0.0), 1.0);
    uv.v = fmin(fmax(uv.v, 0.0), 1.0);
    *out = map->interpolate ? bilinear_texel(map, &uv) : nearest_texel(map, &uv);
    return 1;
}

void image_map_init(image_map *map)
{
    memset(map, 0, sizeof *map);
    map->image = NULL;
    map->mapping = MAPPING_PLANAR; /* 4.4.11.4 */
    map->tile = 1;                 /* 4.4.11.5 */
    map->interpolate = 0;          /* 4.4.11.6 */
    warp_init(&map->warp);
}

int image_map_copy(image_map *dst, const image_map *src)
{
    *dst = *src;
    return warp_copy(&dst->warp, &src->warp);
}

void image_map_free(image_map *map) { warp_free(&map->warp); }

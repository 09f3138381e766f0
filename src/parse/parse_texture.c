/* Texture, image and transform sections (4.4, 4.6).
 *
 *   texture      -> 'texture:' { texture_item } ':end'
 *   texture_item -> 'color' rgb | 'colormap' N { position rgb } | 'pattern' NAME
 *                 | 'reflect' rgb | 'diffuse' n | 'ambient' n | 'phong' n
 *                 | 'phongsize' n | 'filter' rgb | 'ior' n | 'turbulence' n
 *                 | 'default' | texture_transform | image
 *   image        -> 'image:' { image_item } ':end'
 *   image_item   -> ('iff'|'tga'|'ppm'|'png') FILE | ('matype'|'maptype') MAPPING
 *                 | 'tile' | 'notile' | 'interpolate' | 'nointerpolate' | texture_transform
 *   transform    -> 'transform:' { 'scale' v | 'move' v | 'rotate' v | 'none'
 *                                | 'whirl' r i | 'twist' h } ':end'
 *                   (whirl and twist in texture and image transforms only) */
#include <stdlib.h>
#include <string.h>

#include "parse/parser_internal.h"
#include "util/grow.h"

texture *parse_new_texture(parser *p, const texture *base, srcloc loc)
{
    texture *t = scene_new_texture(p->scene, base);
    if (!t)
        parse_out_of_memory(p);
    t->loc = loc;
    return t;
}

/* ---- transforms (4.6) ---- */

static const char *const transform_words[] = {"scale", "move", "rotate", "none", "whirl", "twist", NULL};
static const keyword_list transform_keywords = {"transform", transform_words};

enum { T_SCALE, T_MOVE, T_ROTATE, T_NONE, T_WHIRL, T_TWIST };

/* One of scale, move, rotate as a map with its inverse. */
static xform affine_step(parser *p, int which)
{
    if (which == T_SCALE)
        /* 4.6.1: the scaling value must be larger than 0.0. */
        return xform_scale(parse_positive_vec3(p, "scale"));
    if (which == T_MOVE)
        return xform_move(parse_vec3(p, "move"));
    return xform_rotate(parse_vec3(p, "rotate (degrees)"));
}

static int transform_keyword(parser *p, const token *opener)
{
    int which = parse_keyword_index(p, &transform_keywords);
    if (which < 0) {
        if (p->tok.kind == TOKEN_EOF)
            parse_check_end(p, opener);
        parse_error_unknown(p, &transform_keywords, "or :end");
    }
    return which;
}

void parse_object_transform_section(parser *p, xform *xf, int *cleared)
{
    token opener = p->tok;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        srcloc loc = p->tok.loc;
        int which = transform_keyword(p, &opener);
        xform step;
        parse_next(p);
        if (which == T_WHIRL || which == T_TWIST)
            parse_error(p, loc, "%s is a texture transform (4.6.%d): it cannot transform an object",
                        which == T_WHIRL ? "whirl" : "twist", which == T_WHIRL ? 4 : 5);
        if (which == T_NONE) {
            /* 4.6.6: none clears the whole sequence. */
            *xf = xform_identity();
            *cleared = 1;
            continue;
        }
        step = affine_step(p, which);
        xform_then(xf, &step);
    }
    parse_check_end(p, &opener);
    parse_leave(p);
}

void parse_texture_transform_section(parser *p, warp *w)
{
    token opener = p->tok;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = transform_keyword(p, &opener);
        int status = 0;
        parse_next(p);
        if (which == T_NONE) {
            warp_clear(w);
        } else if (which == T_WHIRL) {
            /* 4.6.4: the radius, then the intensity (negative turns the other way). */
            double radius = parse_positive(p, "the whirl's radius");
            double intensity = parse_number(p, "the whirl's intensity");
            status = warp_append_whirl(w, radius, intensity);
        } else if (which == T_TWIST) {
            srcloc loc = p->tok.loc;
            double height = parse_number(p, "the twist's height");
            if (height == 0.0)
                parse_error(p, loc, "the twist's height (of one full turn, 4.6.5) must not be 0");
            status = warp_append_twist(w, height);
        } else {
            xform step = affine_step(p, which);
            status = warp_append_affine(w, &step);
        }
        if (status != 0)
            parse_out_of_memory(p);
    }
    parse_check_end(p, &opener);
    parse_leave(p);
}

/* ---- colormaps (4.4.2) ---- */

/* No fixed limit (RayLab had 10); the entries grow as they are read. */
#define COLORMAP_MAX_ENTRIES 1000000L

/* 4.4.2: positions ascend from 0.0 at the first entry to 1.0 at the last. */
static void check_colormap_position(parser *p, srcloc loc, const colormap *map, long i, long count, double position)
{
    char here[40], before[40];
    if (i == 0 && position != 0.0) {
        parse_format_number(position, here, sizeof here);
        parse_error(p, loc, "the first colormap entry must be at 0.0, not %s (4.4.2)", here);
    }
    if (i > 0 && position < map->entries[i - 1].position) {
        parse_format_number(position, here, sizeof here);
        parse_format_number(map->entries[i - 1].position, before, sizeof before);
        parse_error(p, loc, "colormap entries must be in ascending order: %s comes after %s (4.4.2)", here, before);
    }
    if (i == count - 1 && position != 1.0) {
        parse_format_number(position, here, sizeof here);
        parse_error(p, loc, "the last colormap entry must be at 1.0, not %s (4.4.2)", here);
    }
}

static void colormap_item(parser *p, texture *t)
{
    long count = parse_integer_in(p, "the number of colormap entries", 2, COLORMAP_MAX_ENTRIES);
    int capacity = 0;
    long i;
    /* Read into the texture's map as we go, so an error frees it with the
     * texture. */
    colormap_free(&t->map);
    for (i = 0; i < count; i++) {
        srcloc loc = p->tok.loc;
        double position = parse_counted_number_in(p, "the position of colormap entry", i + 1, count, 0.0, 1.0);
        colormap_entry *grown;
        check_colormap_position(p, loc, &t->map, i, count, position);
        grown = rl_grow_array(t->map.entries, &capacity, (int)i + 1, sizeof *t->map.entries);
        if (!grown)
            parse_out_of_memory(p);
        t->map.entries = grown;
        t->map.entries[i].position = position;
        t->map.count = (int)i; /* the colour is not read yet */
        t->map.entries[i].color = parse_counted_color(p, "the colour of colormap entry", i + 1, count);
        t->map.count = (int)i + 1;
    }
}

/* ---- patterns (4.4.3) ---- */

static void pattern_item(parser *p, texture *t)
{
    char name[32], found[80];
    size_t i;
    if (p->tok.kind == TOKEN_WORD && p->tok.length < sizeof name) {
        for (i = 0; i < p->tok.length; i++) {
            char c = p->tok.text[i];
            name[i] = c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c;
        }
        name[i] = '\0';
        if (pattern_from_name(name, &t->pattern) == 0) {
            parse_next(p);
            return;
        }
    }
    token_quote(&p->tok, found, sizeof found);
    parse_error(p, p->tok.loc, "unknown pattern '%s': expected checker, circles, rings, spots, gradient, squares, marble, softmarble, blurb, mandel, wood, angular or none (4.4.3)",
                found);
}

/* ---- image sections (4.4.11) ---- */

static const char *const image_words[] = {"iff",  "tga",         "ppm",           "png",       "matype",
                                          "maptype", "tile",     "notile",        "interpolate", "nointerpolate",
                                          "transform:", NULL};
static const keyword_list image_keywords = {"image", image_words};

static void image_file(parser *p, image_map *m, int which, int *has_file)
{
    static const image_format formats[] = {IMAGE_FORMAT_IFF, IMAGE_FORMAT_TGA, IMAGE_FORMAT_PPM, IMAGE_FORMAT_PNG};
    srcloc loc = p->tok.loc;
    const char *path;
    rl_error load_error;
    if (*has_file)
        parse_error(p, loc, "an image section takes one image file; this is the second");
    if (formats[which] == IMAGE_FORMAT_PNG && !image_format_available(IMAGE_FORMAT_PNG))
        parse_error(p, loc, "PNG images need libpng: rebuild RayLab with libpng-dev installed");
    path = parse_file_name(p, "the image");
    m->image = scene_load_image(p->scene, path, formats[which], loc, &load_error);
    if (!m->image)
        parse_error(p, loc, "%s", load_error.message);
    *has_file = 1;
}

/* 4.4.11.4, in the order of image_mapping. */
static const char *const mapping_words[] = {"planar", "spherical", "cylindrical", NULL};
static const keyword_list mapping_keywords = {"matype", mapping_words};

static void image_mapping_item(parser *p, image_map *m)
{
    int which = parse_keyword_index(p, &mapping_keywords);
    if (which < 0) {
        char found[80];
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "unknown map type '%s': expected planar, spherical or cylindrical (4.4.11.4)",
                    found);
    }
    m->mapping = (image_mapping)which;
    parse_next(p);
}

static void image_section(parser *p, texture *t)
{
    token opener = p->tok;
    image_map *m;
    int has_file = 0;
    if (t->image)
        parse_warn(p, opener.loc, "a second image section replaces the first");
    else {
        t->image = calloc(1, sizeof *t->image);
        if (!t->image)
            parse_out_of_memory(p);
        warp_init(&t->image->warp);
    }
    m = t->image;
    warp_clear(&m->warp);
    m->image = NULL;
    m->mapping = MAPPING_PLANAR; /* 4.4.11.4 */
    m->tile = 1;                 /* 4.4.11.5 */
    m->interpolate = 0;          /* 4.4.11.6 */
    m->loc = opener.loc;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &image_keywords);
        if (which < 0) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            parse_error_unknown(p, &image_keywords, "or :end");
        }
        if (which == 10) {
            parse_texture_transform_section(p, &m->warp);
            continue;
        }
        parse_next(p);
        if (which <= 3)
            image_file(p, m, which, &has_file);
        else if (which <= 5)
            image_mapping_item(p, m);
        else if (which <= 7)
            m->tile = which == 6;
        else
            m->interpolate = which == 8;
    }
    if (!has_file)
        parse_error(p, p->tok.loc, "the image section has no file: write iff, tga or ppm and the file's name (4.4.11)");
    parse_check_end(p, &opener);
    parse_leave(p);
}

/* ---- textures (4.4) ---- */

static const char *const texture_words[] = {"color",   "colour",   "colormap",   "pattern",    "reflect",
                                            "diffuse", "ambient",  "phong",      "phongsize",  "filter",
                                            "ior",     "turbulence", "default",  "transform:", "image:",
                                            NULL};
static const keyword_list texture_keywords = {"texture", texture_words};
static const keyword_list deftexture_keywords = {"Deftexture", texture_words};

enum {
    X_COLOR,
    X_COLOUR,
    X_COLORMAP,
    X_PATTERN,
    X_REFLECT,
    X_DIFFUSE,
    X_AMBIENT,
    X_PHONG,
    X_PHONGSIZE,
    X_FILTER,
    X_IOR,
    X_TURBULENCE,
    X_DEFAULT,
    X_TRANSFORM,
    X_IMAGE
};

static void texture_value(parser *p, texture *t, int which)
{
    switch (which) {
    case X_COLOR:
    case X_COLOUR:
        if (colormap_set_single(&t->map, parse_color(p, "color")) != 0)
            parse_out_of_memory(p);
        break;
    case X_COLORMAP:
        colormap_item(p, t);
        break;
    case X_PATTERN:
        pattern_item(p, t);
        break;
    case X_REFLECT:
        t->reflect = parse_color(p, "reflect");
        break;
    case X_DIFFUSE:
        t->diffuse = parse_number_in(p, "diffuse", 0.0, 1.0);
        break;
    case X_AMBIENT:
        t->ambient = parse_number_in(p, "ambient", 0.0, 1.0);
        break;
    case X_PHONG:
        t->phong = parse_number_in(p, "phong", 0.0, 1.0);
        break;
    case X_PHONGSIZE:
        t->phongsize = parse_non_negative(p, "phongsize");
        break;
    case X_FILTER:
        t->filter = parse_color(p, "filter");
        break;
    case X_IOR:
        /* 4.4.10: the index is 1.0 or more. */
        t->ior = parse_number_in(p, "ior", 1.0, 1e6);
        break;
    default:
        t->turbulence = parse_non_negative(p, "turbulence");
        break;
    }
}

static void texture_default(parser *p, texture *t)
{
    srcloc loc = t->loc;
    texture_free(t);
    if (texture_init_default(t) != 0)
        parse_out_of_memory(p);
    t->loc = loc;
}

void parse_texture_item(parser *p, texture *t, const keyword_list *list)
{
    int which = parse_keyword_index(p, list);
    if (which < 0)
        parse_error_unknown(p, list, "or :end");
    if (which == X_TRANSFORM) {
        parse_texture_transform_section(p, &t->warp);
    } else if (which == X_IMAGE) {
        image_section(p, t);
    } else {
        parse_next(p);
        if (which == X_DEFAULT)
            /* 4.4.13: back to RayLab's hard-coded defaults (not Deftexture's). */
            texture_default(p, t);
        else
            texture_value(p, t, which);
    }
}

texture *parse_texture_section(parser *p, const texture *base)
{
    token opener = p->tok;
    const keyword_list *list = token_is(&opener, "deftexture:") ? &deftexture_keywords : &texture_keywords;
    texture *t = parse_new_texture(p, base, opener.loc);
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        if (p->tok.kind == TOKEN_EOF)
            parse_check_end(p, &opener);
        parse_texture_item(p, t, list);
    }
    parse_check_end(p, &opener);
    parse_leave(p);
    return t;
}

void parse_texture_words(scene_word_visitor visit, void *user)
{
    parse_visit_words(visit, user, texture_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, image_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, transform_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, mapping_words, SCENE_WORD_VALUE);
}

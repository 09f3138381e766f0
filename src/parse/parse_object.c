/* Object sections (4.2, 4.3, 4.8, 4.9): the nine primitives and Csg.
 *
 *   object      -> shape_section | csg
 *   shape_section -> SHAPE ':' { shape_item } { object_item } ':end'
 *   object_item -> texture | transform | bounding | 'noshadow' | 'shadow' | 'invert'
 *   bounding    -> 'bounding' ( 'box:' box_items | 'sphere:' sphere_items ) ':end'
 *   csg         -> 'csg:' csg_shape { operator csg_shape } { csg_item } ':end'
 *   operator    -> 'and' | 'or' | 'minus' | 'plus'
 *
 * 4.1 asks for the shape keywords before the general ones; one written late
 * is accepted with a warning (its meaning is the same wherever it stands,
 * since shape data is always in the object's own space). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/box.h"
#include "geom/cone.h"
#include "geom/csg.h"
#include "geom/cylinder.h"
#include "geom/disc.h"
#include "geom/ellipsoid.h"
#include "geom/mesh_reader.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "geom/triangle.h"
#include "geom/trianglelist.h"
#include "parse/parser_internal.h"

/* Everything an object section says besides its shape data. */
typedef struct object_build {
    token opener;
    const char *kind;          /* "Sphere", for messages */
    int closed;                /* may be inverted and used in a Csg */
    int is_csg;
    const texture *texture;    /* NULL: the default texture */
    xform xf;                  /* the object's own transforms so far */
    xform texture_frame;       /* xf when the texture was declared */
    int has_bounding;
    bounding_volume bounding;
    xform bounding_frame;      /* xf when the bound was declared */
    int inverted, shadow_set, casts_shadow;
    int general_seen;          /* a general keyword came already */
    srcloc general_loc;
} object_build;

static void build_init(object_build *b, const token *opener, const char *kind, int closed)
{
    /* Field by field: the bounding volume (most of the struct) is read
     * only once bounding_section has written it (has_bounding). */
    b->opener = *opener;
    b->kind = kind;
    b->closed = closed;
    b->is_csg = 0;
    b->texture = NULL;
    b->xf = xform_identity();
    b->texture_frame = b->xf;
    b->has_bounding = 0;
    b->bounding_frame = b->xf;
    b->inverted = b->shadow_set = 0;
    b->casts_shadow = 1;
    b->general_seen = 0;
    b->general_loc = opener->loc;
}

/* ---- bounding volumes (4.8.1) ---- */

static const char *const bounding_box_words[] = {"corners", NULL};
static const keyword_list bounding_box_keywords = {"a bounding box (only shape data is allowed, 4.8.1)",
                                                   bounding_box_words};
static const char *const bounding_sphere_words[] = {"centre", "center", "radius", NULL};
static const keyword_list bounding_sphere_keywords = {"a bounding sphere (only shape data is allowed, 4.8.1)",
                                                      bounding_sphere_words};

static void bounding_section(parser *p, object_build *b)
{
    token opener;
    bounding_volume *v = &b->bounding;
    int is_box;
    srcloc loc = p->tok.loc;
    parse_next(p); /* 'bounding' */
    opener = p->tok;
    is_box = token_is(&opener, "box:");
    if (!is_box && !token_is(&opener, "sphere:")) {
        char found[80];
        token_quote(&opener, found, sizeof found);
        parse_error(p, opener.loc, "expected 'box:' or 'sphere:' after 'bounding' but found '%s' (4.8.1)", found);
    }
    if (b->has_bounding)
        parse_warn(p, loc, "a second bounding volume replaces the first");
    memset(v, 0, sizeof *v);
    v->kind = is_box ? BOUNDING_BOX : BOUNDING_SPHERE;
    v->loc = loc;
    v->corner_hi = vec3_make(1.0, 1.0, 1.0); /* the defaults of Box: and Sphere: */
    v->radius = 1.0;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        const keyword_list *list = is_box ? &bounding_box_keywords : &bounding_sphere_keywords;
        int which = parse_keyword_index(p, list);
        if (which < 0) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            parse_error_unknown(p, list, "or :end");
        }
        parse_next(p);
        if (is_box) {
            vec3 a = parse_vec3(p, "the first corner of the bounding box");
            vec3 c = parse_vec3(p, "the second corner of the bounding box");
            v->corner_lo = vec3_min(a, c);
            v->corner_hi = vec3_max(a, c);
        } else if (which < 2) {
            v->centre = parse_vec3(p, "the centre of the bounding sphere");
        } else {
            v->radius = parse_positive(p, "the radius of the bounding sphere");
        }
    }
    parse_check_end(p, &opener);
    parse_leave(p);
    b->has_bounding = 1;
    b->bounding_frame = b->xf;
}

/* ---- general object keywords ---- */

static const char *const general_words[] = {"texture:", "transform:", "bounding", "noshadow", "shadow", "invert",
                                            NULL};

/* Consumes one general keyword; returns 0 when the token is none. */
static int object_item(parser *p, object_build *b)
{
    srcloc loc = p->tok.loc;
    if (token_is(&p->tok, "texture:")) {
        if (b->is_csg)
            parse_error(p, loc, "a Csg cannot have a texture: give each shape its texture, or use Deftexture before the Csg (4.3)");
        /* 4.6: a texture declared before a transform is transformed by it. */
        b->texture = parse_texture_section(p, b->texture ? b->texture : p->deftexture);
        b->texture_frame = b->xf;
    } else if (token_is(&p->tok, "transform:")) {
        int cleared = 0;
        parse_object_transform_section(p, &b->xf, &cleared);
        if (cleared) {
            /* 4.6.6: `none` undoes the transforms written so far, as if they
             * had never been written, for the texture and bound too. */
            b->texture_frame = xform_identity();
            b->bounding_frame = xform_identity();
        }
    } else if (token_is(&p->tok, "bounding")) {
        bounding_section(p, b);
    } else if (token_is(&p->tok, "noshadow") || token_is(&p->tok, "shadow")) {
        b->casts_shadow = token_is(&p->tok, "shadow");
        b->shadow_set = 1;
        parse_next(p);
    } else if (token_is(&p->tok, "invert")) {
        if (!b->closed)
            parse_error(p, loc, "a %s cannot be inverted: it has no inside and no outside (4.3.2)", b->kind);
        if (b->inverted)
            parse_warn(p, loc, "'invert' is given more than once; the object is inverted once");
        b->inverted = 1;
        parse_next(p);
    } else {
        return 0;
    }
    if (!b->general_seen) {
        b->general_seen = 1;
        b->general_loc = loc;
    }
    return 1;
}

/* Copies the build onto the created object. */
static void finish_object(parser *p, object_build *b, object *o)
{
    o->loc = b->opener.loc;
    o->texture = b->texture ? b->texture : p->deftexture;
    o->inverted = b->inverted;
    o->casts_shadow = b->casts_shadow;
    o->shadow_set = b->shadow_set;
    if (b->has_bounding) {
        bounding_volume *v = malloc(sizeof *v);
        if (!v)
            parse_out_of_memory(p);
        *v = b->bounding;
        /* 4.8.1: the bound moves with the transforms written after it. A
         * Csg's own transform reaches the bound through
         * object_apply_transform below, so it starts from the inverse of
         * the transforms written before it. */
        if (b->is_csg) {
            v->xf.to_world = b->bounding_frame.to_local;
            v->xf.to_local = b->bounding_frame.to_world;
        } else {
            v->xf.to_world = affine_compose(&b->xf.to_world, &b->bounding_frame.to_local);
            v->xf.to_local = affine_compose(&b->bounding_frame.to_world, &b->xf.to_local);
        }
        v->xf.is_identity = affine_is_identity(&v->xf.to_world);
        o->bounding = v;
    }
    if (!b->is_csg) {
        o->xf = b->xf;
        /* world -> object space -> the frame the texture was declared in */
        o->world_to_texture = affine_compose(&b->texture_frame.to_world, &b->xf.to_local);
    } else {
        /* A Csg's transform moves its shapes (their textures included). */
        object_apply_transform(o, &b->xf);
    }
}

/* Creates an object, hands it to the scene and finishes it. */
static object *adopt(parser *p, object_build *b, object *o)
{
    if (!o)
        parse_out_of_memory(p);
    if (scene_own_object(p->scene, o) != 0)
        parse_out_of_memory(p);
    finish_object(p, b, o);
    return o;
}

/* ---- the shape sections ----
 * Each shape is a table row: its name, its keywords, and a function that
 * reads one of its keywords into the parameters. */

typedef struct shape_params {
    vec3 v[3];         /* centre / normal / corners / start, end */
    double radius, radius2, offset, height;
    int has_height, has_end;
    object *list;      /* trianglelist: made first, triangles added as read */
    long list_count;
    srcloc keyword_loc; /* of the keyword being read, for messages */
} shape_params;

typedef struct shape_syntax {
    const char *section;    /* "sphere:" */
    const char *kind;       /* "Sphere" */
    int closed;
    const char *const *keywords;
    void (*defaults)(shape_params *s);
    void (*item)(parser *p, shape_params *s, int which);
    object *(*create)(parser *p, shape_params *s, const token *opener);
} shape_syntax;

/* Sphere (4.2.1) */
static const char *const sphere_words[] = {"centre", "center", "radius", NULL};
static void sphere_defaults(shape_params *s) { s->radius = 1.0; }
static void sphere_item(parser *p, shape_params *s, int which)
{
    if (which < 2)
        s->v[0] = parse_vec3(p, "the sphere's centre");
    else
        s->radius = parse_positive(p, "the sphere's radius");
}
static object *sphere_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return sphere_new(s->v[0], s->radius);
}

/* Ellipsoid (4.2.2) */
static void ellipsoid_defaults(shape_params *s) { s->v[1] = vec3_make(1.0, 1.0, 1.0); }
static void ellipsoid_item(parser *p, shape_params *s, int which)
{
    if (which < 2)
        s->v[0] = parse_vec3(p, "the ellipsoid's centre");
    else
        s->v[1] = parse_positive_vec3(p, "the ellipsoid's radius");
}
static object *ellipsoid_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return ellipsoid_new(s->v[0], s->v[1]);
}

/* Plane (4.2.3) */
static const char *const plane_words[] = {"normal", "offset", NULL};
static void plane_defaults(shape_params *s) { s->v[0] = vec3_make(0.0, 0.0, 1.0); }
static void plane_item(parser *p, shape_params *s, int which)
{
    if (which == 0)
        s->v[0] = parse_nonzero_vec3(p, "the plane's normal");
    else
        s->offset = parse_number(p, "the plane's offset");
}
static object *plane_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return plane_new(s->v[0], s->offset);
}

/* Box (4.2.4) */
static const char *const box_words[] = {"corners", NULL};
static void box_defaults(shape_params *s) { s->v[1] = vec3_make(1.0, 1.0, 1.0); }
static void box_item(parser *p, shape_params *s, int which)
{
    (void)which;
    s->v[0] = parse_vec3(p, "the box's first corner");
    s->v[1] = parse_vec3(p, "the box's second corner");
}
static object *box_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return box_new(s->v[0], s->v[1]);
}

/* Triangle (4.2.5) and Trianglelist (4.2.6): default corners (0,0,0),
 * (1,1,1), (-1,1,1). */
static const char *const triangle_words[] = {"corners", NULL};
static void triangle_defaults(shape_params *s)
{
    s->v[1] = vec3_make(1.0, 1.0, 1.0);
    s->v[2] = vec3_make(-1.0, 1.0, 1.0);
}
static void read_corners(parser *p, vec3 corner[3])
{
    corner[0] = parse_vec3(p, "the first corner");
    corner[1] = parse_vec3(p, "the second corner");
    corner[2] = parse_vec3(p, "the third corner");
}
static void triangle_item(parser *p, shape_params *s, int which)
{
    (void)which;
    read_corners(p, s->v);
}
static object *triangle_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return triangle_new(s->v[0], s->v[1], s->v[2]);
}

/* Trianglelist keywords: 4.2.6's corners, and the extensions (beyond
 * RayLab 1.1) `stl FILE`, `obj FILE`, `ply FILE` (every triangle of a mesh
 * file, found as image files are) and `smooth` (interpolated normals). */
static const char *const trianglelist_words[] = {"corners", "stl", "obj", "ply", "smooth", NULL};
static const mesh_format trianglelist_mesh_formats[] = {MESH_FORMAT_STL, MESH_FORMAT_OBJ, MESH_FORMAT_PLY};

static void trianglelist_mesh_file(parser *p, shape_params *s, mesh_format format)
{
    srcloc loc = p->tok.loc;
    char what[32];
    const char *name, *path;
    rl_error load_error;
    long added;
    snprintf(what, sizeof what, "the %s mesh", mesh_format_title(format));
    name = parse_file_name(p, what);
    path = scene_find_file(p->scene, name);
    if (!path)
        parse_out_of_memory(p);
    if (mesh_read_file(s->list, path, format, loc, p->diag, &load_error, &added) != 0) {
        char where[1024];
        if (load_error.loc.file == loc.file)
            parse_error(p, loc, "%s", load_error.message); /* the file cannot be opened */
        /* A place in the mesh file: named in the message, since the scene
         * (which owns the path) is freed with the parse. */
        srcloc_format(load_error.loc, where, sizeof where);
        parse_error(p, loc, "%s: %s", where, load_error.message);
    }
    if (scene_add_input_file(p->scene, path, "mesh file") != 0) /* never an output */
        parse_out_of_memory(p);
    s->list_count += added;
}

static void trianglelist_item(parser *p, shape_params *s, int which)
{
    vec3 corner[3];
    if (which == 4) {
        trianglelist_set_smooth(s->list, 1);
        return;
    }
    if (which > 0) {
        trianglelist_mesh_file(p, s, trianglelist_mesh_formats[which - 1]);
        return;
    }
    read_corners(p, corner);
    if (trianglelist_add(s->list, corner[0], corner[1], corner[2]) != 0)
        parse_out_of_memory(p);
    s->list_count++;
}
static object *trianglelist_create(parser *p, shape_params *s, const token *opener)
{
    (void)opener;
    if (s->list_count == 0) {
        vec3 corner[3];
        shape_params d;
        memset(&d, 0, sizeof d);
        triangle_defaults(&d);
        memcpy(corner, d.v, sizeof corner);
        if (trianglelist_add(s->list, corner[0], corner[1], corner[2]) != 0)
            parse_out_of_memory(p);
    }
    return s->list;
}

/* Disc (4.2.7) */
static const char *const disc_words[] = {"centre", "center", "normal", "radius", NULL};
static void disc_defaults(shape_params *s)
{
    s->v[1] = vec3_make(0.0, 0.0, 1.0);
    s->radius = 1.0;
}
static void disc_item(parser *p, shape_params *s, int which)
{
    if (which < 2)
        s->v[0] = parse_vec3(p, "the disc's centre");
    else if (which == 2)
        s->v[1] = parse_nonzero_vec3(p, "the disc's normal");
    else
        s->radius = parse_positive(p, "the disc's radius");
}
static object *disc_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    return disc_new(s->v[0], s->v[1], s->radius);
}

/* Cylinder (4.2.8): start/end, or RayLab 1.0's height (end = start + height
 * along z). */
static const char *const cylinder_words[] = {"radius", "start", "end", "height", NULL};
static void cylinder_defaults(shape_params *s)
{
    s->v[1] = vec3_make(0.0, 0.0, 1.0);
    s->radius = 1.0;
}
static void cylinder_item(parser *p, shape_params *s, int which)
{
    srcloc loc = s->keyword_loc;
    if (which == 0) {
        s->radius = parse_positive(p, "the cylinder's radius");
    } else if (which == 1) {
        s->v[0] = parse_vec3(p, "the cylinder's start");
    } else if (which == 2) {
        if (s->has_height)
            parse_error(p, loc, "a cylinder takes either 'end' or RayLab 1.0's 'height', not both (4.2.8)");
        s->v[1] = parse_vec3(p, "the cylinder's end");
        s->has_end = 1;
    } else {
        if (s->has_end)
            parse_error(p, loc, "a cylinder takes either 'end' or RayLab 1.0's 'height', not both (4.2.8)");
        srcloc value_loc = p->tok.loc;
        s->height = parse_number(p, "the cylinder's height");
        if (s->height == 0.0)
            parse_error(p, value_loc, "the cylinder's height must not be 0");
        s->has_height = 1;
    }
}
static object *cylinder_create(parser *p, shape_params *s, const token *opener)
{
    (void)p, (void)opener;
    if (s->has_height)
        s->v[1] = vec3_add(s->v[0], vec3_make(0.0, 0.0, s->height));
    return cylinder_new(s->v[0], s->v[1], s->radius);
}

/* Cone (4.2.9): `radius start R end R`. */
static const char *const cone_words[] = {"start", "end", "radius", NULL};
static void cone_defaults(shape_params *s)
{
    s->v[1] = vec3_make(0.0, 0.0, 1.0);
    s->radius = 1.0;
    s->radius2 = 0.0;
}
static void cone_radii(parser *p, shape_params *s)
{
    char found[80];
    int seen_start = 0, seen_end = 0;
    /* Both parts, in either order; at least one. */
    for (;;) {
        if (!seen_start && parse_test_next(p, "start")) {
            s->radius = parse_non_negative(p, "the cone's start radius");
            seen_start = 1;
        } else if (!seen_end && parse_test_next(p, "end")) {
            s->radius2 = parse_non_negative(p, "the cone's end radius");
            seen_end = 1;
        } else {
            break;
        }
    }
    if (!seen_start || !seen_end) {
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "a cone's radius is written 'radius start <r> end <r>' (4.2.9); found '%s'", found);
    }
}
static void cone_item(parser *p, shape_params *s, int which)
{
    if (which == 0)
        s->v[0] = parse_vec3(p, "the cone's start");
    else if (which == 1)
        s->v[1] = parse_vec3(p, "the cone's end");
    else
        cone_radii(p, s);
}
static object *cone_create(parser *p, shape_params *s, const token *opener)
{
    if (s->radius == 0.0 && s->radius2 == 0.0)
        parse_error(p, opener->loc, "a cone needs a radius greater than 0 at one end at least (4.2.9)");
    return cone_new(s->v[0], s->v[1], s->radius, s->radius2);
}

static const shape_syntax shape_table[] = {
    {"sphere:", "Sphere", 1, sphere_words, sphere_defaults, sphere_item, sphere_create},
    {"ellipsoid:", "Ellipsoid", 1, sphere_words, ellipsoid_defaults, ellipsoid_item, ellipsoid_create},
    {"plane:", "Plane", 1, plane_words, plane_defaults, plane_item, plane_create},
    {"box:", "Box", 1, box_words, box_defaults, box_item, box_create},
    {"triangle:", "Triangle", 0, triangle_words, triangle_defaults, triangle_item, triangle_create},
    {"trianglelist:", "Trianglelist", 0, trianglelist_words, NULL, trianglelist_item, trianglelist_create},
    {"disc:", "Disc", 0, disc_words, disc_defaults, disc_item, disc_create},
    {"cylinder:", "Cylinder", 1, cylinder_words, cylinder_defaults, cylinder_item, cylinder_create},
    {"cone:", "Cone", 1, cone_words, cone_defaults, cone_item, cone_create},
};

#define SHAPE_COUNT ((int)(sizeof shape_table / sizeof shape_table[0]))

static const shape_syntax *find_shape(const token *t)
{
    int i;
    for (i = 0; i < SHAPE_COUNT; i++)
        if (token_is(t, shape_table[i].section))
            return &shape_table[i];
    return NULL;
}

int parse_is_object_section(const token *t) { return find_shape(t) != NULL || token_is(t, "csg:"); }

/* The unknown-keyword message lists the shape's keywords, then the general ones. */
static void unknown_in_shape(parser *p, const shape_syntax *syntax)
{
    const char *all[16];
    keyword_list list;
    int n = 0, i;
    for (i = 0; syntax->keywords[i] && n < 8; i++)
        all[n++] = syntax->keywords[i];
    for (i = 0; general_words[i]; i++)
        if (strcmp(general_words[i], "invert") != 0 || syntax->closed)
            all[n++] = general_words[i];
    all[n] = NULL;
    list.section = syntax->kind;
    list.keywords = all;
    parse_error_unknown(p, &list, "or :end");
}

static object *shape_section(parser *p, const shape_syntax *syntax)
{
    token opener = p->tok;
    object_build b;
    shape_params params;
    keyword_list list;
    unsigned long seen = 0;
    build_init(&b, &opener, syntax->kind, syntax->closed);
    memset(&params, 0, sizeof params);
    if (syntax->defaults)
        syntax->defaults(&params);
    if (syntax->item == trianglelist_item) {
        params.list = trianglelist_new();
        if (!params.list || scene_own_object(p->scene, params.list) != 0)
            parse_out_of_memory(p);
    }
    list.section = syntax->kind;
    list.keywords = syntax->keywords;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &list);
        if (which >= 0) {
            char found[80];
            int late = b.general_seen, repeated = syntax->item != trianglelist_item && (seen & (1ul << which));
            if (late || repeated)
                token_quote(&p->tok, found, sizeof found);
            if (late)
                parse_warn(p, p->tok.loc, "'%s' comes after the general keywords of this %s (line %d); shape keywords should come first (4.1)",
                           found, syntax->kind, b.general_loc.line);
            if (repeated)
                parse_warn(p, p->tok.loc, "'%s' is given more than once in this %s; the last one is used", found,
                           syntax->kind);
            seen |= 1ul << which;
            params.keyword_loc = p->tok.loc;
            parse_next(p);
            syntax->item(p, &params, which);
        } else if (!object_item(p, &b)) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            unknown_in_shape(p, syntax);
        }
    }
    parse_check_end(p, &opener);
    parse_leave(p);
    if (syntax->item == trianglelist_item) {
        object *o = trianglelist_create(p, &params, &opener);
        finish_object(p, &b, o);
        return o;
    }
    return adopt(p, &b, syntax->create(p, &params, &opener));
}

/* ---- Csg (4.3) ---- */

static const char *const csg_words[] = {"and", "or", "minus", "plus", NULL};
static const keyword_list csg_operator_keywords = {"Csg", csg_words};

static void set_shadow_everywhere(object *o, int casts_shadow)
{
    int i;
    o->casts_shadow = casts_shadow;
    if (o->ops == &csg_ops) {
        csg_shape *c = (csg_shape *)o;
        for (i = 0; i < c->child_count; i++)
            set_shadow_everywhere(c->children[i].shape, casts_shadow);
    }
}

/* One shape of a Csg section: any closed shape or another Csg. */
static object *csg_member(parser *p)
{
    const shape_syntax *syntax = find_shape(&p->tok);
    char found[80];
    if (syntax && !syntax->closed)
        parse_error(p, p->tok.loc, "a %s cannot be part of a Csg: it has no inside and no outside (4.3)", syntax->kind);
    if (!syntax && !token_is(&p->tok, "csg:")) {
        if (p->tok.kind == TOKEN_EOF)
            parse_error(p, p->tok.loc, "unexpected end of file in Csg: expected a shape (Sphere:, Box:, ...)");
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "expected a shape (Plane:, Sphere:, Ellipsoid:, Box:, Cylinder:, Cone: or Csg:) in Csg but found '%s'",
                    found);
    }
    return parse_object_section(p, 1);
}

/* The operator's family: and and minus may mix, the others not (4.3). */
static int operator_family(int which) { return which == 1 ? 1 : which == 3 ? 2 : 0; }

static object *csg_section(parser *p)
{
    token opener = p->tok;
    object_build b;
    object *members_first;
    object *node;
    int family = -1, first_operator = -1, count = 0, pending_complement = 0;
    csg_operator op = CSG_AND;
    build_init(&b, &opener, "Csg", 1);
    b.is_csg = 1;
    parse_enter(p, &opener);
    parse_next(p);
    node = csg_new(CSG_AND);
    if (!node || scene_own_object(p->scene, node) != 0)
        parse_out_of_memory(p);
    members_first = csg_member(p);
    if (csg_add(node, members_first, 0) != 0)
        parse_out_of_memory(p);
    count = 1;
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &csg_operator_keywords);
        if (which >= 0) {
            char found[80];
            if (b.general_seen || (family >= 0 && operator_family(which) != family))
                token_quote(&p->tok, found, sizeof found);
            if (b.general_seen)
                parse_error(p, p->tok.loc, "'%s' after the general keywords of this Csg (line %d): shapes and operators come first",
                            found, b.general_loc.line);
            if (family >= 0 && operator_family(which) != family)
                parse_error(p, p->tok.loc, "mixed operators in one Csg: '%s' after '%s' (4.3: all operators of a Csg must be alike; only and and minus may mix)",
                            found, csg_words[first_operator]);
            if (family < 0) {
                family = operator_family(which);
                first_operator = which;
            }
            pending_complement = which == 2;
            parse_next(p);
            if (csg_add(node, csg_member(p), pending_complement) != 0)
                parse_out_of_memory(p);
            count++;
        } else if (parse_is_object_section(&p->tok)) {
            parse_error(p, p->tok.loc, "expected an operator (and, or, minus, plus) between the shapes of a Csg");
        } else if (!object_item(p, &b)) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            {
                static const char *const all[] = {"and", "or", "minus", "plus", "transform:", "bounding",
                                                  "noshadow", "shadow", "invert", NULL};
                keyword_list list = {"Csg", all};
                parse_error_unknown(p, &list, "or :end");
            }
        }
    }
    if (count < 2)
        parse_error(p, p->tok.loc, "a Csg needs at least two shapes joined by an operator (4.3)");
    parse_check_end(p, &opener);
    parse_leave(p);
    op = family == 1 ? CSG_OR : family == 2 ? CSG_PLUS : CSG_AND;
    ((csg_shape *)node)->op = op;
    finish_object(p, &b, node);
    /* 4.9.1: noshadow/shadow on a Csg overrides its shapes' own. */
    if (b.shadow_set)
        set_shadow_everywhere(node, b.casts_shadow);
    return node;
}

object *parse_object_section(parser *p, int in_csg)
{
    const shape_syntax *syntax = find_shape(&p->tok);
    (void)in_csg;
    if (syntax)
        return shape_section(p, syntax);
    return csg_section(p);
}

void parse_object_words(scene_word_visitor visit, void *user)
{
    int i;
    for (i = 0; i < SHAPE_COUNT; i++) {
        visit(user, SCENE_WORD_SECTION, shape_table[i].section);
        parse_visit_words(visit, user, shape_table[i].keywords, SCENE_WORD_KEYWORD);
    }
    parse_visit_words(visit, user, general_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, bounding_box_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, bounding_sphere_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, csg_words, SCENE_WORD_KEYWORD);
}

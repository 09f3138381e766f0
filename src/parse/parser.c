/* The top of the scene grammar (4.1): the sections Globals, Light, Camera,
 * Deftexture and Deftransform, the helpers every rule uses, and the entry
 * points. Objects are in parse_object.c, textures and transforms in
 * parse_texture.c.
 *
 *   scene   -> { section } EOF
 *   section -> globals | light | camera | deftexture | deftransform | object */
#include "parse/parser_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "geom/shape.h"
#include "platform/platform.h"

/* ---- errors ---- */

void parse_error(parser *p, srcloc loc, const char *format, ...)
{
    va_list args;
    p->err->loc = loc;
    va_start(args, format);
    vsnprintf(p->err->message, sizeof p->err->message, format, args);
    va_end(args);
    longjmp(p->on_error, 1);
}

void parse_out_of_memory(parser *p) { parse_error(p, p->tok.loc, "out of memory"); }

void parse_warn(parser *p, srcloc loc, const char *format, ...)
{
    char message[RL_MESSAGE_MAX];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    rl_warn(p->diag, loc, "%s", message);
}

/* Levenshtein distance, capped, for "did you mean" hints. */
static int edit_distance(const token *t, const char *word)
{
    int previous[64], current[64];
    size_t n = strlen(word), i, j;
    if (t->length >= 63 || n >= 63)
        return 99;
    for (j = 0; j <= n; j++)
        previous[j] = (int)j;
    for (i = 1; i <= t->length; i++) {
        char c = t->text[i - 1];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        current[0] = (int)i;
        for (j = 1; j <= n; j++) {
            int cost = c == word[j - 1] ? 0 : 1;
            int best = previous[j - 1] + cost;
            if (previous[j] + 1 < best)
                best = previous[j] + 1;
            if (current[j - 1] + 1 < best)
                best = current[j - 1] + 1;
            current[j] = best;
        }
        memcpy(previous, current, sizeof(int) * (n + 1));
    }
    return previous[n];
}

void parse_error_unknown(parser *p, const keyword_list *list, const char *extra)
{
    char found[80], expected[RL_MESSAGE_MAX / 2], hint[96] = "";
    size_t used = 0;
    int i, best = 3;
    const char *closest = NULL;
    token_quote(&p->tok, found, sizeof found);
    expected[0] = '\0';
    for (i = 0; list->keywords[i]; i++) {
        int d = edit_distance(&p->tok, list->keywords[i]);
        if (d < best) {
            best = d;
            closest = list->keywords[i];
        }
        used += (size_t)snprintf(expected + used, used < sizeof expected ? sizeof expected - used : 0, "%s%s",
                                 i ? ", " : "", list->keywords[i]);
        if (used >= sizeof expected)
            used = sizeof expected - 1;
    }
    if (closest)
        snprintf(hint, sizeof hint, " (did you mean '%s'?)", closest);
    if (p->tok.kind == TOKEN_EOF)
        parse_error(p, p->tok.loc, "unexpected end of file in %s: expected %s%s%s", list->section, expected,
                    extra ? ", " : "", extra ? extra : "");
    parse_error(p, p->tok.loc, "unknown %s '%s' in %s%s: expected %s%s%s",
                p->tok.kind == TOKEN_SECTION ? "section" : "keyword", found, list->section, hint, expected,
                extra ? ", " : "", extra ? extra : "");
}

/* ---- tokens ---- */

void parse_next(parser *p)
{
    if (lexer_next(&p->lx, &p->tok, p->err) != 0)
        longjmp(p->on_error, 1);
}

int parse_test_next(parser *p, const char *keyword)
{
    if (!token_is(&p->tok, keyword))
        return 0;
    parse_next(p);
    return 1;
}

void parse_check_end(parser *p, const token *opener)
{
    char found[80], name[80];
    if (p->tok.kind == TOKEN_END) {
        parse_next(p);
        return;
    }
    token_quote(&p->tok, found, sizeof found);
    token_quote(opener, name, sizeof name);
    if (p->tok.kind == TOKEN_EOF)
        parse_error(p, p->tok.loc, "unterminated section '%s' (opened at line %d): ':end' expected before the end of the file",
                    name, opener->loc.line);
    parse_error(p, p->tok.loc, "':end' expected (to close '%s' at line %d) but found '%s'", name, opener->loc.line,
                found);
}

int parse_keyword_index(const parser *p, const keyword_list *list)
{
    /* Keywords are lower case: one byte of the token, lowered once,
     * passes over most of them without a call. */
    char first = p->tok.length > 0 ? p->tok.text[0] : '\0';
    int i;
    if (first >= 'A' && first <= 'Z')
        first = (char)(first - 'A' + 'a');
    for (i = 0; list->keywords[i]; i++)
        if (list->keywords[i][0] == first && token_is(&p->tok, list->keywords[i]))
            return i;
    return -1;
}

void parse_enter(parser *p, const token *opener)
{
    if (++p->depth > PARSER_MAX_NESTING)
        parse_error(p, opener->loc, "sections nested more than %d deep", PARSER_MAX_NESTING);
}

void parse_leave(parser *p) { p->depth--; }

/* ---- values ----
 * A value's name ("the sphere's centre (x)", "the colour of colormap entry
 * 3 of 5 (green)") and the found token are formatted only when an error or
 * warning is reported: reading a good value formats nothing. */

typedef struct value_name {
    const char *what;    /* "the sphere's centre", "the colour of colormap entry" */
    long entry, entries; /* when entries > 0, " 3 of 5" follows what */
    const char *part;    /* "x", "green", or NULL */
} value_name;

static value_name plain_name(const char *what)
{
    value_name n;
    n.what = what;
    n.entry = n.entries = 0;
    n.part = NULL;
    return n;
}

static value_name part_name(const value_name *whole, const char *part)
{
    value_name n = *whole;
    n.part = part;
    return n;
}

static void format_value_name(const value_name *n, char *buffer, size_t size)
{
    char counted[160];
    if (n->entries > 0)
        snprintf(counted, sizeof counted, "%s %ld of %ld", n->what, n->entry, n->entries);
    else
        snprintf(counted, sizeof counted, "%s", n->what);
    if (n->part)
        snprintf(buffer, size, "%s (%s)", counted, n->part);
    else
        snprintf(buffer, size, "%s", counted);
}

static void number_error(parser *p, const value_name *name, const char *why)
{
    char found[80], what[200];
    token_quote(&p->tok, found, sizeof found);
    format_value_name(name, what, sizeof what);
    if (p->tok.kind != TOKEN_WORD)
        parse_error(p, p->tok.loc, "expected a number for %s but found '%s'", what, found);
    if (memchr(p->tok.text, '#', p->tok.length) || memchr(p->tok.text, ';', p->tok.length))
        parse_error(p, p->tok.loc, "expected a number for %s but found '%s' (a comment must be separated from a number by white space, 4.13)",
                    what, found);
    parse_error(p, p->tok.loc, "expected a number for %s but found '%s': %s", what, found, why);
}

static double named_number(parser *p, const value_name *name)
{
    double value = 0.0;
    const char *why = NULL;
    if (p->tok.kind != TOKEN_WORD || token_number(&p->tok, &value, &why) != 0)
        number_error(p, name, why);
    parse_next(p);
    return value;
}

double parse_number(parser *p, const char *what)
{
    value_name name = plain_name(what);
    return named_number(p, &name);
}

/* The shortest of %.15g and %.17g that reads back as the same number. */
void parse_format_number(double value, char *buffer, size_t size)
{
    snprintf(buffer, size, "%.15g", value);
    if (strtod(buffer, NULL) != value)
        snprintf(buffer, size, "%.17g", value);
}

static void range_error(parser *p, srcloc loc, const value_name *name, double value, const char *range)
{
    char number[40], what[200];
    parse_format_number(value, number, sizeof number);
    format_value_name(name, what, sizeof what);
    parse_error(p, loc, "%s must be %s, not %s", what, range, number);
}

static double named_number_in(parser *p, const value_name *name, double lo, double hi)
{
    srcloc loc = p->tok.loc;
    double v = named_number(p, name);
    if (v < lo || v > hi) {
        char range[96], low[40], high[40];
        parse_format_number(lo, low, sizeof low);
        parse_format_number(hi, high, sizeof high);
        snprintf(range, sizeof range, "between %s and %s", low, high);
        range_error(p, loc, name, v, range);
    }
    return v;
}

double parse_number_in(parser *p, const char *what, double lo, double hi)
{
    value_name name = plain_name(what);
    return named_number_in(p, &name, lo, hi);
}

double parse_counted_number_in(parser *p, const char *what, long entry, long entries, double lo, double hi)
{
    value_name name = plain_name(what);
    name.entry = entry;
    name.entries = entries;
    return named_number_in(p, &name, lo, hi);
}

static double named_positive(parser *p, const value_name *name)
{
    srcloc loc = p->tok.loc;
    double v = named_number(p, name);
    if (!(v > 0.0))
        range_error(p, loc, name, v, "greater than 0");
    return v;
}

double parse_positive(parser *p, const char *what)
{
    value_name name = plain_name(what);
    return named_positive(p, &name);
}

double parse_non_negative(parser *p, const char *what)
{
    value_name name = plain_name(what);
    srcloc loc = p->tok.loc;
    double v = named_number(p, &name);
    if (v < 0.0)
        range_error(p, loc, &name, v, "0 or more");
    return v;
}

static void integer_error(parser *p, const char *what, const char *why)
{
    char found[80];
    token_quote(&p->tok, found, sizeof found);
    if (p->tok.kind != TOKEN_WORD)
        parse_error(p, p->tok.loc, "expected a whole number for %s but found '%s'", what, found);
    parse_error(p, p->tok.loc, "expected a whole number for %s but found '%s': %s", what, found, why);
}

long parse_integer_in(parser *p, const char *what, long lo, long hi)
{
    long value = 0;
    const char *why = NULL;
    srcloc loc = p->tok.loc;
    if (p->tok.kind != TOKEN_WORD || token_integer(&p->tok, &value, &why) != 0)
        integer_error(p, what, why);
    if (value < lo || value > hi)
        parse_error(p, loc, "%s must be between %ld and %ld, not %ld", what, lo, hi, value);
    parse_next(p);
    return value;
}

static const char *const xyz_names[3] = {"x", "y", "z"};

vec3 parse_vec3(parser *p, const char *what)
{
    value_name name = plain_name(what);
    value_name x = part_name(&name, xyz_names[0]), y = part_name(&name, xyz_names[1]),
               z = part_name(&name, xyz_names[2]);
    double v[3];
    v[0] = named_number(p, &x);
    v[1] = named_number(p, &y);
    v[2] = named_number(p, &z);
    return vec3_make(v[0], v[1], v[2]);
}

vec3 parse_positive_vec3(parser *p, const char *what)
{
    value_name name = plain_name(what), part;
    double v[3];
    int i;
    for (i = 0; i < 3; i++) {
        part = part_name(&name, xyz_names[i]);
        v[i] = named_positive(p, &part);
    }
    return vec3_make(v[0], v[1], v[2]);
}

vec3 parse_nonzero_vec3(parser *p, const char *what)
{
    srcloc loc = p->tok.loc;
    vec3 v = parse_vec3(p, what);
    if (v.x == 0.0 && v.y == 0.0 && v.z == 0.0)
        parse_error(p, loc, "%s must not be the zero vector", what);
    return v;
}

static rgb named_color(parser *p, const value_name *name)
{
    static const char *const names[3] = {"red", "green", "blue"};
    value_name part;
    double v[3];
    int i;
    /* 4.1: each colour component ranges from 0.0 to 1.0. */
    for (i = 0; i < 3; i++) {
        part = part_name(name, names[i]);
        v[i] = named_number_in(p, &part, 0.0, 1.0);
    }
    return rgb_make(v[0], v[1], v[2]);
}

rgb parse_color(parser *p, const char *what)
{
    value_name name = plain_name(what);
    return named_color(p, &name);
}

rgb parse_counted_color(parser *p, const char *what, long entry, long entries)
{
    value_name name = plain_name(what);
    name.entry = entry;
    name.entries = entries;
    return named_color(p, &name);
}

const char *parse_file_name(parser *p, const char *what)
{
    char name[LEXER_MAX_TOKEN + 1];
    const char *kept;
    if (p->tok.kind != TOKEN_WORD)
        parse_error(p, p->tok.loc, "expected a file name for %s", what);
    memcpy(name, p->tok.text, p->tok.length);
    name[p->tok.length] = '\0';
    kept = scene_keep_string(p->scene, name);
    if (!kept)
        parse_out_of_memory(p);
    parse_next(p);
    return kept;
}

/* ---- Globals (4.12) ----
 *   globals -> 'globals:' { global_item } ':end' */

static const char *const globals_words[] = {"picwidth",  "picheight",      "format",      "recdepth",
                                            "display",   "antialiasrec",   "antialiasthreshold",
                                            "antialiasjitter", "quickscan", "trace",      "rendermethod",
                                            "backgroundcolor", "fogdistance", "fogcolor", "gamma", NULL};
static const keyword_list globals_keywords = {"Globals", globals_words};

enum {
    G_PICWIDTH,
    G_PICHEIGHT,
    G_FORMAT,
    G_RECDEPTH,
    G_DISPLAY,
    G_ANTIALIASREC,
    G_ANTIALIASTHRESHOLD,
    G_ANTIALIASJITTER,
    G_QUICKSCAN,
    G_TRACE,
    G_RENDERMETHOD,
    G_BACKGROUNDCOLOR,
    G_FOGDISTANCE,
    G_FOGCOLOR,
    G_GAMMA
};

/* The largest picture side the parser accepts; formats may store less. */
#define PICTURE_MAX_SIDE 1000000L
#define RECDEPTH_MAX 100000000L

static void parse_format(parser *p, globals *g)
{
    char name[32], found[80];
    size_t i = 0;
    if (p->tok.kind == TOKEN_WORD && p->tok.length < sizeof name) {
        for (i = 0; i < p->tok.length; i++)
            name[i] = (char)(p->tok.text[i] >= 'A' && p->tok.text[i] <= 'Z' ? p->tok.text[i] - 'A' + 'a' : p->tok.text[i]);
        name[i] = '\0';
    }
    if (p->tok.kind != TOKEN_WORD || p->tok.length >= sizeof name || image_format_from_name(name, &g->format) != 0) {
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "unknown format '%s': expected iff, tga, ppm, png or none", found);
    }
    g->format_loc = p->tok.loc;
    parse_next(p);
}

/* 5.6: `rendermethod quickscan` and `rendermethod quick` select quickscan;
 * `rendermethod trace` (our addition) the full trace. */
static const char *const rendermethod_words[] = {"quickscan", "quick", "trace", NULL};
static const keyword_list rendermethod_keywords = {"rendermethod", rendermethod_words};

static void parse_rendermethod(parser *p, globals *g)
{
    int which = parse_keyword_index(p, &rendermethod_keywords);
    if (which < 0) {
        char found[80];
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "unknown render method '%s': expected quickscan, quick or trace", found);
    }
    g->quickscan = which < 2;
    parse_next(p);
}

/* Extension (docs/images.md): `gamma srgb` encodes the written values
 * with the sRGB curve and decodes image maps; `gamma linear` (the
 * default) writes them as they are. */
static const char *const gamma_words[] = {"linear", "srgb", NULL};
static const keyword_list gamma_keywords = {"gamma", gamma_words};

static void parse_gamma(parser *p, globals *g)
{
    int which = parse_keyword_index(p, &gamma_keywords);
    if (which < 0) {
        char found[80];
        token_quote(&p->tok, found, sizeof found);
        parse_error(p, p->tok.loc, "unknown gamma '%s': expected linear or srgb", found);
    }
    g->srgb = which == 1;
    parse_next(p);
}

static void global_item(parser *p, globals *g, int which)
{
    switch (which) {
    case G_PICWIDTH:
        g->picwidth = (int)parse_integer_in(p, "picwidth", 1, PICTURE_MAX_SIDE);
        g->given |= GIVEN_PICWIDTH;
        break;
    case G_PICHEIGHT:
        g->picheight = (int)parse_integer_in(p, "picheight", 1, PICTURE_MAX_SIDE);
        g->given |= GIVEN_PICHEIGHT;
        break;
    case G_FORMAT:
        parse_format(p, g);
        g->given |= GIVEN_FORMAT;
        break;
    case G_RECDEPTH:
        g->recdepth = (int)parse_integer_in(p, "recdepth", 1, RECDEPTH_MAX);
        g->given |= GIVEN_RECDEPTH;
        break;
    case G_DISPLAY:
        g->display_loc = p->tok.loc;
        g->display = (int)parse_integer_in(p, "display", 0, 1000);
        g->given |= GIVEN_DISPLAY;
        break;
    case G_ANTIALIASREC:
        g->antialiasrec = (int)parse_integer_in(p, "antialiasrec", 0, 4);
        g->given |= GIVEN_ANTIALIASREC;
        break;
    case G_ANTIALIASTHRESHOLD:
        g->antialiasthreshold = parse_number_in(p, "antialiasthreshold", 0.0, 3.0);
        g->given |= GIVEN_ANTIALIASTHRESHOLD;
        break;
    case G_ANTIALIASJITTER:
        g->antialiasjitter = parse_number_in(p, "antialiasjitter", 0.0, 1.0);
        g->given |= GIVEN_ANTIALIASJITTER;
        break;
    case G_QUICKSCAN:
        g->quickscan = 1;
        g->given |= GIVEN_QUICKSCAN;
        break;
    case G_TRACE:
        g->quickscan = 0;
        g->given |= GIVEN_QUICKSCAN;
        break;
    case G_RENDERMETHOD:
        parse_rendermethod(p, g);
        g->given |= GIVEN_QUICKSCAN;
        break;
    case G_BACKGROUNDCOLOR:
        g->backgroundcolor = parse_color(p, "backgroundcolor");
        g->given |= GIVEN_BACKGROUNDCOLOR;
        break;
    case G_FOGDISTANCE:
        /* 4.12.12: a distance <= 0 disables fog, so any number is valid. */
        g->fogdistance = parse_number(p, "fogdistance");
        g->given |= GIVEN_FOGDISTANCE;
        break;
    case G_FOGCOLOR:
        g->fogcolor = parse_color(p, "fogcolor");
        g->given |= GIVEN_FOGCOLOR;
        break;
    default:
        parse_gamma(p, g);
        break;
    }
}

/* Warns once per keyword written twice in one section: the last one wins. */
static void note_repeat(parser *p, unsigned long *seen, int which, const char *section)
{
    char found[80];
    if (which >= (int)(sizeof *seen * 8))
        return;
    if (*seen & (1ul << which)) {
        token_quote(&p->tok, found, sizeof found);
        parse_warn(p, p->tok.loc, "'%s' is given more than once in %s; the last one is used", found, section);
    }
    *seen |= 1ul << which;
}

static void globals_section(parser *p)
{
    token opener = p->tok;
    unsigned long seen = 0;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &globals_keywords);
        if (which < 0) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            parse_error_unknown(p, &globals_keywords, "or :end");
        }
        note_repeat(p, &seen, which, "Globals");
        parse_next(p);
        global_item(p, &p->scene->globals, which);
    }
    parse_check_end(p, &opener);
    parse_leave(p);
}

/* ---- Light (4.10) ----
 *   light -> 'light:' { light_item } ':end' */

static const char *const light_words[] = {"location", "color", "colour", "size", "softness", "jitter", NULL};
static const keyword_list light_keywords = {"Light", light_words};

/* Softness n traces (n+1)^2 shadow rays per light (4.10.3.2). */
#define SOFTNESS_MAX 100

static void light_section(parser *p)
{
    token opener = p->tok;
    light l;
    unsigned long seen = 0;
    light_init_default(&l);
    l.loc = opener.loc;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &light_keywords);
        if (which < 0) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            parse_error_unknown(p, &light_keywords, "or :end");
        }
        note_repeat(p, &seen, which == 2 ? 1 : which, "Light");
        parse_next(p);
        switch (which) {
        case 0:
            l.location = parse_vec3(p, "the light's location");
            break;
        case 1:
        case 2:
            l.color = parse_color(p, "the light's color");
            break;
        case 3:
            l.size = parse_non_negative(p, "the light's size");
            break;
        case 4:
            l.softness = (int)parse_integer_in(p, "softness", 0, SOFTNESS_MAX);
            break;
        default:
            l.jitter = parse_number_in(p, "the light's jitter", 0.0, 1.0);
            break;
        }
    }
    parse_check_end(p, &opener);
    parse_leave(p);
    if (scene_add_light(p->scene, &l) != 0)
        parse_out_of_memory(p);
}

/* ---- Camera (4.11) ----
 *   camera -> 'camera:' { camera_item } ':end' */

static const char *const camera_words[] = {"location", "viewpoint", "aspect", NULL};
static const keyword_list camera_keywords = {"Camera", camera_words};

static void camera_section(parser *p)
{
    token opener = p->tok;
    camera c;
    unsigned long seen = 0;
    if (p->scene->camera_given)
        parse_warn(p, opener.loc, "a second Camera section replaces the first (line %d)", p->scene->camera.loc.line);
    camera_init_default(&c);
    c.loc = opener.loc;
    parse_enter(p, &opener);
    parse_next(p);
    while (p->tok.kind != TOKEN_END) {
        int which = parse_keyword_index(p, &camera_keywords);
        if (which < 0) {
            if (p->tok.kind == TOKEN_EOF)
                parse_check_end(p, &opener);
            parse_error_unknown(p, &camera_keywords, "or :end");
        }
        note_repeat(p, &seen, which, "Camera");
        parse_next(p);
        if (which == 0)
            c.location = parse_vec3(p, "the camera's location");
        else if (which == 1)
            c.viewpoint = parse_vec3(p, "the camera's viewpoint");
        else
            c.aspect = parse_positive_vec3(p, "the camera's aspect");
    }
    if (vec3_length(vec3_sub(c.viewpoint, c.location)) == 0.0)
        parse_error(p, p->tok.loc, "the camera's viewpoint is its location: it looks nowhere (4.11.2)");
    parse_check_end(p, &opener);
    parse_leave(p);
    p->scene->camera = c;
    p->scene->camera_given = 1;
}

/* ---- Deftexture (4.5) and Deftransform (4.7) ----
 *   deftexture   -> 'deftexture:' { texture_item } ':end'
 *   deftransform -> 'deftransform:' { transform_item } ':end'
 * Both start from the current default and change it; `default` and `none`
 * return to RayLab's own defaults. */

static void deftexture_section(parser *p)
{
    p->deftexture = parse_texture_section(p, p->deftexture);
}

static void deftransform_section(parser *p)
{
    int cleared = 0;
    parse_object_transform_section(p, &p->deftransform, &cleared);
}

/* ---- the scene ---- */

static const char *const section_words[] = {"globals:", "sphere:",   "ellipsoid:", "plane:",        "box:",
                                            "triangle:", "trianglelist:", "disc:", "cylinder:",     "cone:",
                                            "csg:",      "light:",    "camera:",    "deftexture:",   "deftransform:",
                                            NULL};
static const keyword_list section_keywords = {"the scene", section_words};

static void top_level_object(parser *p)
{
    object *o = parse_object_section(p, 0);
    object_apply_transform(o, &p->deftransform);
    if (scene_add_top_level(p->scene, o) != 0)
        parse_out_of_memory(p);
}

static void stray_token(parser *p)
{
    char found[80];
    token_quote(&p->tok, found, sizeof found);
    if (p->tok.kind == TOKEN_END)
        parse_error(p, p->tok.loc, "':end' without a section to close");
    if (p->tok.kind == TOKEN_SECTION)
        parse_error_unknown(p, &section_keywords, NULL);
    if (parse_keyword_index(p, &section_keywords) < 0) {
        size_t n = p->tok.length;
        char with_colon[96];
        snprintf(with_colon, sizeof with_colon, "%.*s:", (int)(n < 80 ? n : 80), p->tok.text);
        {
            token t = p->tok;
            int i;
            for (i = 0; section_words[i]; i++) {
                t.text = with_colon;
                t.length = strlen(with_colon);
                if (token_is(&t, section_words[i]))
                    parse_error(p, p->tok.loc, "'%s' must be written '%s' (a section keyword ends in a colon)",
                                found, with_colon);
            }
        }
    }
    parse_error(p, p->tok.loc, "expected a section such as 'Sphere:' or 'Light:' but found '%s'", found);
}

static void scene_rule(parser *p)
{
    parse_next(p);
    while (p->tok.kind != TOKEN_EOF) {
        /* objects first: a scene is mostly made of them (the section
         * words are all different, so the order decides nothing else) */
        if (parse_is_object_section(&p->tok))
            top_level_object(p);
        else if (token_is(&p->tok, "globals:"))
            globals_section(p);
        else if (token_is(&p->tok, "light:"))
            light_section(p);
        else if (token_is(&p->tok, "camera:"))
            camera_section(p);
        else if (token_is(&p->tok, "deftexture:"))
            deftexture_section(p);
        else if (token_is(&p->tok, "deftransform:"))
            deftransform_section(p);
        else
            stray_token(p);
    }
    /* 3.0: a scene needs at least one object and one light-source. */
    if (p->scene->object_count == 0)
        parse_error(p, p->tok.loc, "the scene has no objects (a scene needs at least one object and one Light, 3.0)");
    if (p->scene->light_count == 0)
        parse_error(p, p->tok.loc, "the scene has no Light section (a scene needs at least one light-source, 4.10)");
}

/* A byte-order mark: UTF-8's is skipped (many Windows editors write one);
 * UTF-16 and UTF-32 text is refused with what to do about it. Returns the
 * bytes to skip, or -1 with err filled. */
static int byte_order_mark(const char *name, const char *text, size_t size, rl_error *err)
{
    const unsigned char *b = (const unsigned char *)text;
    const char *encoding = NULL;
    if (size >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
        return 3;
    if (size >= 4 && ((b[0] == 0xFF && b[1] == 0xFE && b[2] == 0 && b[3] == 0) ||
                      (b[0] == 0 && b[1] == 0 && b[2] == 0xFE && b[3] == 0xFF)))
        encoding = "UTF-32";
    else if (size >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
        encoding = "UTF-16";
    if (!encoding)
        return 0;
    rl_error_set(err, srcloc_make(name, 1, 1), "this file is %s; save it as UTF-8 or ASCII", encoding);
    return -1;
}

int scene_parse_text(const char *name, const char *text, size_t size, scene **out, rl_diagnostics *diag,
                     rl_error *err)
{
    parser *p;
    texture *hardcoded;
    int skip = byte_order_mark(name, text, size, err);
    *out = NULL;
    if (skip < 0)
        return -1;
    text += skip;
    size -= (size_t)skip;
    p = calloc(1, sizeof *p);
    if (!p) {
        rl_error_set(err, srcloc_file(name), "out of memory");
        return -1;
    }
    p->scene = scene_new(name);
    p->err = err;
    p->diag = diag;
    p->deftransform = xform_identity();
    if (!p->scene) {
        free(p);
        rl_error_set(err, srcloc_file(name), "out of memory");
        return -1;
    }
    lexer_init(&p->lx, p->scene->file, text, size);
    if (setjmp(p->on_error) != 0) {
        /* The scene owned the file name the location points to; the
         * caller's copy outlives it. */
        if (err->loc.file == p->scene->file)
            err->loc.file = name;
        scene_free(p->scene);
        free(p);
        return -1;
    }
    hardcoded = parse_new_texture(p, NULL, srcloc_file(p->scene->file));
    p->deftexture = hardcoded;
    scene_rule(p);
    *out = p->scene;
    free(p);
    return 0;
}

/* path "-" is standard input (-i-). */
static char *read_scene_file(const char *path, size_t *size, rl_error *err)
{
    int from_stdin = strcmp(path, "-") == 0;
    FILE *f = from_stdin ? stdin : fopen(path, "rb");
    char *data = NULL;
    size_t used = 0, capacity = 0, first_capacity = 65536;
    unsigned long long file_size;
    if (!f) {
        rl_error_set(err, srcloc_file(path), "cannot open the scene file: %s", strerror(errno));
        return NULL;
    }
    /* The limit is checked before reading (a pipe has no size: its bytes
     * are counted as they come). A regular file is read in one go, into a
     * buffer of its size plus the byte of the read that finds the end. */
    if (platform_regular_file_size(f, &file_size) == 0) {
        if (file_size > (unsigned long long)PARSER_MAX_FILE_SIZE) {
            rl_error_set(err, srcloc_file(path), "the scene file is larger than %ld bytes", PARSER_MAX_FILE_SIZE);
            if (!from_stdin)
                fclose(f);
            return NULL;
        }
        first_capacity = (size_t)file_size + 1;
    }
    for (;;) {
        size_t n;
        if (used == capacity) {
            char *grown;
            if (capacity >= (size_t)PARSER_MAX_FILE_SIZE) {
                rl_error_set(err, srcloc_file(path), "the scene file is larger than %ld bytes", PARSER_MAX_FILE_SIZE);
                break;
            }
            capacity = capacity ? capacity * 2 : first_capacity;
            grown = realloc(data, capacity);
            if (!grown) {
                rl_error_set(err, srcloc_file(path), "out of memory reading the scene file");
                break;
            }
            data = grown;
        }
        n = fread(data + used, 1, capacity - used, f);
        used += n;
        if (n == 0) {
            if (ferror(f)) {
                rl_error_set(err, srcloc_file(path), "cannot read the scene file: %s", strerror(errno));
                break;
            }
            if (!from_stdin)
                fclose(f);
            *size = used;
            return data ? data : calloc(1, 1);
        }
    }
    if (!from_stdin)
        fclose(f);
    free(data);
    return NULL;
}

int scene_parse_file(const char *path, scene **out, rl_diagnostics *diag, rl_error *err)
{
    /* Standard input has no folder: its image maps are found from the
     * current one. */
    const char *name = strcmp(path, "-") == 0 ? PARSER_STDIN_NAME : path;
    size_t size = 0;
    char *text = read_scene_file(path, &size, err);
    int status;
    *out = NULL;
    if (!text) {
        if (err->loc.file == path)
            err->loc.file = name;
        return -1;
    }
    status = scene_parse_text(name, text, size, out, diag, err);
    free(text);
    return status;
}

void parse_scene_words(scene_word_visitor visit, void *user)
{
    parse_visit_words(visit, user, section_words, SCENE_WORD_SECTION);
    parse_visit_words(visit, user, globals_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, light_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, camera_words, SCENE_WORD_KEYWORD);
    parse_visit_words(visit, user, rendermethod_words, SCENE_WORD_VALUE);
    parse_visit_words(visit, user, gamma_words, SCENE_WORD_VALUE);
}

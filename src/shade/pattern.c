/* 4.4.3: the table from pattern identifiers to pattern functions, and the
 * dispatch through it. */
#include "shade/pattern.h"

/* 4.4.3.13: a monocoloured surface, coloured from index 0. */
static double pattern_none_value(vec3 p)
{
    (void)p;
    return 0.0;
}

const pattern_method pattern_none_method = {PATTERN_NONE, "none", pattern_none_value};

/* Indexed by pattern_kind (a test checks every entry's kind and name). */
static const pattern_method *const pattern_table[PATTERN_COUNT] = {
    [PATTERN_NONE] = &pattern_none_method,
    [PATTERN_CHECKER] = &pattern_checker_method,
    [PATTERN_CIRCLES] = &pattern_circles_method,
    [PATTERN_RINGS] = &pattern_rings_method,
    [PATTERN_SPOTS] = &pattern_spots_method,
    [PATTERN_GRADIENT] = &pattern_gradient_method,
    [PATTERN_SQUARES] = &pattern_squares_method,
    [PATTERN_MARBLE] = &pattern_marble_method,
    [PATTERN_SOFTMARBLE] = &pattern_softmarble_method,
    [PATTERN_BLURB] = &pattern_blurb_method,
    [PATTERN_MANDEL] = &pattern_mandel_method,
    [PATTERN_WOOD] = &pattern_wood_method,
    [PATTERN_ANGULAR] = &pattern_angular_method};

static const pattern_method *pattern_method_of(pattern_kind kind)
{
    if ((int)kind < 0 || kind >= PATTERN_COUNT)
        return &pattern_none_method;
    return pattern_table[kind];
}

double pattern_value(pattern_kind kind, vec3 p)
{
    double v = pattern_method_of(kind)->value(p);
    /* Every family already stays in 0..1; this only guards the colormap
     * against a NaN from a hostile transform (NaN compares false). */
    return v >= 0.0 ? (v <= 1.0 ? v : 1.0) : 0.0;
}

const char *pattern_name(pattern_kind kind)
{
    if ((int)kind < 0 || kind >= PATTERN_COUNT)
        return "unknown";
    return pattern_table[kind]->name;
}

/* 4.1: RayLab is case insensitive; ASCII only, never the C locale. */
static int same_identifier(const char *lower, const char *text)
{
    for (; *lower && *text; lower++, text++) {
        char c = *text >= 'A' && *text <= 'Z' ? (char)(*text - 'A' + 'a') : *text;
        if (c != *lower)
            return 0;
    }
    return *lower == *text;
}

int pattern_from_name(const char *name, pattern_kind *kind)
{
    int i;
    for (i = 0; i < PATTERN_COUNT; i++) {
        if (same_identifier(pattern_table[i]->name, name)) {
            *kind = pattern_table[i]->kind;
            return 0;
        }
    }
    return -1;
}

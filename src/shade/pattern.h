/* The pattern families of 4.4.3: each family file exposes one const method
 * per pattern, and pattern.c holds the table that maps the identifiers of
 * 4.4.3 to them. A pattern is a pure function of a point in texture space
 * whose value, 0..1, indexes the colormap (4.4.2). Formulas and the
 * decisions the spec leaves open are in docs/textures.md. */
#ifndef RAYLAB_SHADE_PATTERN_H
#define RAYLAB_SHADE_PATTERN_H

#include <math.h>

#include "raylab/texture.h"
#include "raylab/vec3.h"

typedef struct pattern_method {
    pattern_kind kind;
    const char *name; /* the identifier of 4.4.3, lower case */
    double (*value)(vec3 p);
} pattern_method;

extern const pattern_method pattern_none_method;       /* pattern.c */
extern const pattern_method pattern_checker_method;    /* pattern_checker.c */
extern const pattern_method pattern_circles_method;    /* pattern_rings.c */
extern const pattern_method pattern_rings_method;      /* pattern_rings.c */
extern const pattern_method pattern_gradient_method;   /* pattern_rings.c */
extern const pattern_method pattern_angular_method;    /* pattern_rings.c */
extern const pattern_method pattern_spots_method;      /* pattern_cells.c */
extern const pattern_method pattern_squares_method;    /* pattern_cells.c */
extern const pattern_method pattern_marble_method;     /* pattern_marble.c */
extern const pattern_method pattern_softmarble_method; /* pattern_marble.c */
extern const pattern_method pattern_blurb_method;      /* pattern_blurb.c */
extern const pattern_method pattern_mandel_method;     /* pattern_mandel.c */
extern const pattern_method pattern_wood_method;       /* pattern_wood.c */

/* x - floor(x): 0 <= result <= 1 (1 only when rounding a tiny negative x).
 * Exact at integers, so a surface at an integer coordinate gets index 0
 * everywhere (the stability requirement of docs/textures.md). */
static inline double pattern_fraction(double x)
{
    double f = x - floor(x);
    return f == f ? f : 0.0; /* infinities and NaN: index 0, never NaN */
}

/* The angle of (x, y) from +x, counter-clockwise towards +y, in [0, 1]
 * turns; 0 at the origin and on +x (also for y = -0). */
static inline double pattern_turns_around_z(vec3 p)
{
    double a = atan2(p.y, p.x) + 0.0; /* + 0.0 turns -0 into +0 */
    if (a < 0.0)
        a += 2.0 * RL_PI;
    return a / (2.0 * RL_PI);
}

/* Distance from the z axis. sqrt is correctly rounded, hypot is not, so the
 * same inputs give the same bits on every platform (FLT_EVAL_METHOD 0). */
static inline double pattern_radius_around_z(vec3 p) { return sqrt(p.x * p.x + p.y * p.y); }

#endif

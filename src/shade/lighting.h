/* The shading model (docs/shading.md), as pure functions the tracer calls:
 * each term of 4.4.4-4.4.10 and 4.12.12, and the sample points of a soft
 * light (4.10.3). */
#ifndef RAYLAB_SHADE_LIGHTING_H
#define RAYLAB_SHADE_LIGHTING_H

#include "raylab/color.h"
#include "raylab/texture.h"
#include "raylab/vec3.h"

/* 4.4.5: diffuse * max(0, N.L); N and L unit, L towards the light. */
double lambert_term(vec3 normal, vec3 to_light);

/* 4.4.7-4.4.8: max(0, R.V)^phongsize with R the mirror of L about N and V
 * towards the eye. */
/* c^n, 0 < c <= 1, as the highlight raises it: repeated squaring for a
 * whole n up to 4096, pow otherwise. */
double highlight_power(double c, double n);
double phong_term(vec3 normal, vec3 to_light, vec3 to_eye, double phongsize);

/* The light a surface sends back from one light: the diffuse part in the
 * object's colour and the highlight in the light's colour whatever the
 * object's (4.4.7), both scaled by the light's colour and its unshadowed
 * transmission. `color` is the texture colour at the point. The diffuse
 * part is scaled by (1 - filter), see filtered_local. */
rgb light_contribution(const texture *t, rgb color, vec3 normal, vec3 to_light, vec3 to_eye, rgb light_color,
                       rgb transmission);

/* 4.4.6: ambient * colour, scaled by (1 - filter). */
rgb ambient_contribution(const texture *t, rgb color);

/* The local colour a transparent surface keeps: each channel scaled by
 * (1 - filter) for that channel, so a perfectly transparent surface
 * (filter 1 1 1) shows only its highlights, reflection and what is behind
 * it (the specification is silent; docs/shading.md). */
rgb filtered_local(const texture *t, rgb local);

/* 4.4.4: the mirror direction of d about the unit normal n facing -d. */
vec3 reflect_direction(vec3 d, vec3 n);

/* 4.4.10: Snell's law. d unit incoming, n unit normal facing -d, eta = n1/n2.
 * Returns 1 and the refracted unit direction, or 0 on total internal
 * reflection. */
int refract_direction(vec3 d, vec3 n, double eta, vec3 *out);

/* 4.12.12: 1 - exp(-distance / fogdistance); 0 when fogdistance <= 0. */
double fog_intensity(double distance, double fog_distance);

/* 4.10.3: a soft light seen from a point: a disc of diameter `size`
 * around the light's centre, facing the point. */
typedef struct light_disc {
    vec3 centre;
    vec3 across, up; /* the disc's radius along two perpendicular directions */
    int cells;       /* softness + 1 cells a side */
    double cell;     /* a cell's side in [-1, 1]^2 */
} light_disc;

void light_disc_facing(light_disc *disc, vec3 centre, double size, int softness, vec3 towards);

/* The point for cell (i, j) of the (n+1) x (n+1) grid over the disc,
 * moved within its cell by jitter * (u - 0.5, v - 0.5) for u, v in [0, 1).
 * The square grid maps onto the disc with Shirley and Chiu's concentric map
 * (1997), which keeps the cells equal in area. */
vec3 light_disc_sample(const light_disc *disc, int i, int j, double jitter, double u, double v);

#endif

/* A light buffer (Haines and Greenberg, "The Light Buffer: A Shadow-Testing
 * Accelerator", IEEE CG&A 1986): a cube of direction cells around a point
 * light, each listing the objects whose box may be seen from the light in
 * that direction. A shadow ray from a point to the light (or to a point of
 * a soft light's disc) then tests the objects of one cell instead of
 * walking the hierarchy. The cells are
 * conservative (docs/geometry.md, "Shadow rays: the light buffer"): every
 * object the hierarchy would find in the ray's way is in the ray's cell, so
 * the answer is the same. Private to src/geom. */
#ifndef RAYLAB_GEOM_LIGHT_BUFFER_H
#define RAYLAB_GEOM_LIGHT_BUFFER_H

#include <stdint.h>

#include "geom/shape.h"

typedef struct light_buffer light_buffer;

/* Builds the buffer of a light at `light` whose shadow rays end within
 * `radius` of it (0 for a point light, the disc's radius for a soft one)
 * over count boxes (boxes[i] the world box of item i; items with casts[i]
 * == 0 are left out). Each cell lists its items in the order of `order`
 * (a permutation of 0 .. count - 1), or of their indices when it is NULL.
 * Returns NULL when out of memory or when the light or
 * the boxes are too far out of range for the buffer's margins (the caller
 * then walks the hierarchy, which is always right). */
light_buffer *light_buffer_build(vec3 light, double radius, const bbox *boxes, const unsigned char *casts, int count,
                                 const uint32_t *order);
void light_buffer_free(light_buffer *lb);

/* The items a shadow ray from origin to a point within the radius of the
 * light (distance apart, along the line) may meet, in the build's order:
 * *count of them from the returned array. NULL when the buffer cannot
 * answer for this ray (origin too far from the light for the margins):
 * walk the hierarchy. */
const uint32_t *light_buffer_items(const light_buffer *lb, vec3 origin, double distance, uint32_t *count);

/* The items a ray from the light's own location (a point light's, or the
 * camera's) in the given direction may meet, however far: the cell of that
 * direction. NULL when the direction is zero or not a number. */
const uint32_t *light_buffer_items_along(const light_buffer *lb, vec3 direction, uint32_t *count);

/* The number of cells along each edge of a face, for tests and statistics. */
int light_buffer_resolution(const light_buffer *lb);

#endif

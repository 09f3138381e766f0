/* 4.2.6 Trianglelist: many triangles with one texture and one transform,
 * stored once (shared vertices) with its own bounding volume hierarchy.
 * Default: one triangle (0,0,0), (1,1,1), (-1,1,1). */
#ifndef RAYLAB_GEOM_TRIANGLELIST_H
#define RAYLAB_GEOM_TRIANGLELIST_H

#include <stddef.h>

#include "geom/shape.h"

typedef struct trianglelist_shape trianglelist_shape;

extern const shape_ops trianglelist_ops;

/* An empty list; NULL when out of memory. */
object *trianglelist_new(void);
/* Appends a triangle as written in the file; 0, or -1 when out of memory
 * (or after prepare, which freezes the list). */
int trianglelist_add(object *list, vec3 a, vec3 b, vec3 c);
/* The number of triangles added (before prepare drops degenerate ones). */
long trianglelist_count(const object *list);
/* The triangles intersection uses: after prepare the kept ones, before it
 * every one added. Triangle i of trianglelist_corners and hit.part count
 * in this range. */
long trianglelist_kept_count(const object *list);
/* The zero-area triangles prepare left out. */
long trianglelist_degenerate_count(const object *list);
/* The distinct vertices after prepare (0 before). */
long trianglelist_vertex_count(const object *list);
/* Nodes of the hierarchy after prepare (0 before). */
long trianglelist_node_count(const object *list);
/* Corners of triangle i (after prepare: of the kept triangles). */
void trianglelist_corners(const object *list, long i, vec3 corner[3]);
/* Bytes the list holds after prepare: vertices, triangles and hierarchy. */
size_t trianglelist_memory(const object *list);

#endif

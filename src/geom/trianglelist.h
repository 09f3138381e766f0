/* 4.2.6 Trianglelist: many triangles with one texture and one transform,
 * stored once (shared vertices) with its own bounding volume hierarchy.
 * Default: one triangle (0,0,0), (1,1,1), (-1,1,1).
 *
 * Building: corners (trianglelist_add) or shared vertices and triangles of
 * their indices (trianglelist_vertex, trianglelist_add_indexed), appended
 * straight into the mesh; the mesh readers (mesh_reader.h) use the second
 * form. prepare() freezes the list. */
#ifndef RAYLAB_GEOM_TRIANGLELIST_H
#define RAYLAB_GEOM_TRIANGLELIST_H

#include <limits.h>
#include <stddef.h>

#include "geom/shape.h"

typedef struct trianglelist_shape trianglelist_shape;

extern const shape_ops trianglelist_ops;

/* Vertex and node indices are 32-bit to keep the budget of 64 bytes per
 * triangle; the hierarchy counts triangles in an int. */
#define TRIANGLELIST_MAX_TRIANGLES (INT_MAX / 3)
#define TRIANGLELIST_MAX_VERTICES (INT_MAX - 1)

/* An empty list; NULL when out of memory. */
object *trianglelist_new(void);

/* Appends a triangle as written in the file; 0, or -1 when out of memory
 * (or after prepare, which freezes the list). Its corners are shared with
 * the vertices already in the list (trianglelist_vertex). */
int trianglelist_add(object *list, vec3 a, vec3 b, vec3 c);

/* Appends `count` triangles given as corners: triangle i is corners[3 i],
 * corners[3 i + 1], corners[3 i + 2], each corner shared as by
 * trianglelist_add (which is this with a count of 1). 0, or -1 when out of
 * memory or past the cap (the list may then hold some of them). */
int trianglelist_add_triangles(object *list, const vec3 *corners, long count);

/* Room for this many more vertices and triangles, so that a reader that
 * knows its counts grows the arrays once; 0, or -1 when out of memory or
 * past the caps. Optional. */
int trianglelist_reserve(object *list, long vertices, long triangles);

/* The index of the vertex at `position` with the file's `normal` (any
 * length; NULL, zero or not finite for none): an existing vertex with the
 * same position and normal bit for bit (-0 and +0 alike), else a new one.
 * -1 when out of memory, past the cap, or after prepare. */
long trianglelist_vertex(object *list, vec3 position, const vec3 *normal);
/* Its position as stored. */
vec3 trianglelist_vertex_position(const object *list, long index);

/* Appends the triangle of three vertex indices; 0, or -1 when out of
 * memory, an index is not a vertex of the list, or after prepare. */
int trianglelist_add_indexed(object *list, long a, long b, long c);

/* `smooth`: shade with normals interpolated from the vertices' (the
 * file's, else computed by prepare); off by default (flat, as 4.2.6). */
void trianglelist_set_smooth(object *list, int smooth);
int trianglelist_is_smooth(const object *list);

/* The number of triangles added (before prepare drops degenerate ones). */
long trianglelist_count(const object *list);
/* The triangles intersection uses: after prepare the kept ones, before it
 * every one added. Triangle i of trianglelist_corners and hit.part count
 * in this range. */
long trianglelist_kept_count(const object *list);
/* The zero-area triangles prepare left out. */
long trianglelist_degenerate_count(const object *list);
/* The distinct vertices stored (after prepare: those the kept triangles
 * use). */
long trianglelist_vertex_count(const object *list);
/* Nodes of the hierarchy after prepare (0 before). */
long trianglelist_node_count(const object *list);
/* Corners of triangle i (after prepare: of the kept triangles). */
void trianglelist_corners(const object *list, long i, vec3 corner[3]);
/* Whether the list holds vertex normals (after prepare: a smooth list). */
int trianglelist_has_normals(const object *list);
/* The unit normal of corner k of triangle i in object space (0 0 0 for
 * none), as stored in floats. */
vec3 trianglelist_corner_normal(const object *list, long i, int k);
/* Bytes the list holds: vertices (and normals), triangles, hierarchy, and
 * while building the vertex table. */
size_t trianglelist_memory(const object *list);

#endif

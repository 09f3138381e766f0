/* Meshes from modelling tools (an extension beyond RayLab 1.1): the STL,
 * OBJ and PLY readers that load a file's triangles into a Trianglelist
 * (docs/geometry-mesh.md, "Importing meshes"). One file per format
 * (mesh_stl.c, mesh_obj.c, mesh_ply.c), each a const table of its reader;
 * mesh_reader.c holds what they share: a buffered byte source, the text
 * tokenizer and located errors. */
#ifndef RAYLAB_GEOM_MESH_READER_H
#define RAYLAB_GEOM_MESH_READER_H

#include <stddef.h>

#include "raylab/error.h"
#include "raylab/scene.h"

typedef enum mesh_format {
    MESH_FORMAT_STL, /* ASCII or binary, told apart by content */
    MESH_FORMAT_OBJ, /* Wavefront OBJ: v, vn, f */
    MESH_FORMAT_PLY, /* ASCII, binary little- or big-endian */
    MESH_FORMAT_COUNT
} mesh_format;

/* The format's scene keyword ("stl") and its name in messages ("STL"). */
const char *mesh_format_keyword(mesh_format format);
const char *mesh_format_title(mesh_format format);

/* Appends every triangle of the file to the trianglelist (the list's
 * vertices are shared with what it holds already). `origin` is where the
 * scene names the file: a file that cannot be opened is reported there.
 * Everything wrong inside the file is reported at the file's own place:
 * path:line:column for the text formats, the path and "at byte N" for the
 * binary ones. Warnings (ignored OBJ statements, data after the end) go to
 * diag. Returns 0 with *triangles (when not NULL) set to the number added,
 * or -1 with err filled; the list may then hold part of the file. */
int mesh_read_file(object *list, const char *path, mesh_format format, srcloc origin, rl_diagnostics *diag,
                   rl_error *err, long *triangles);

/* The same for a file already in memory; `name` is used in messages. */
int mesh_read_memory(object *list, const unsigned char *data, size_t size, const char *name, mesh_format format,
                     rl_diagnostics *diag, rl_error *err, long *triangles);

#endif

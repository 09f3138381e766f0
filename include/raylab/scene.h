/* The scene graph a parsed .rl file becomes: objects (primitives and CSG
 * nodes, each with its transform, texture and source location), lights, the
 * camera and the globals. Textures are shared by reference; the scene owns
 * every node and frees them together. */
#ifndef RAYLAB_SCENE_H
#define RAYLAB_SCENE_H

#include "raylab/affine.h"
#include "raylab/bbox.h"
#include "raylab/color.h"
#include "raylab/error.h"
#include "raylab/image.h"
#include "raylab/texture.h"
#include "raylab/vec3.h"

typedef struct shape_ops shape_ops; /* the per-kind method table, src/geom/shape.h */
typedef struct object object;

/* 4.8: a user's bounding box or sphere, tested before the object it bounds.
 * Stored in its own frame with the transforms that followed it. */
typedef enum bounding_kind {
    BOUNDING_BOX,
    BOUNDING_SPHERE
} bounding_kind;

typedef struct bounding_volume {
    bounding_kind kind;
    vec3 corner_lo, corner_hi; /* box */
    vec3 centre;               /* sphere */
    double radius;             /* sphere */
    xform xf;                  /* bound frame -> world */
    srcloc loc;
} bounding_volume;

/* What every object has; a primitive's struct begins with one. */
struct object {
    const shape_ops *ops;
    srcloc loc;
    xform xf;                /* object space -> world, every enclosing transform included */
    const texture *texture;  /* shared; owned by the scene */
    affine world_to_texture; /* world -> the frame the texture was declared in */
    int inverted;            /* 4.3.2 */
    int casts_shadow;        /* 4.9.1 */
    int shadow_set;          /* noshadow/shadow written on this object */
    bounding_volume *bounding; /* 4.8, NULL when none */
    double extent;           /* the world size of the shape, for error bounds; < 0 until prepared */
};

typedef struct light {
    srcloc loc;
    vec3 location; /* 4.10.1: default 10 -10 10 */
    rgb color;     /* 4.10.2: default 1 1 1 */
    double size;   /* 4.10.3.1: diameter, default 0.5 */
    int softness;  /* 4.10.3.2: (softness+1)^2 shadow rays, default 0 */
    double jitter; /* 4.10.3.3: default 0.1 */
} light;

/* 4.10.3: a light is soft (a disc of shadow rays) with a softness and a
 * size; otherwise it is a point. */
static inline int light_is_point(const light *l) { return l->softness == 0 || l->size <= 0.0; }

typedef struct camera {
    srcloc loc;
    vec3 location;  /* 4.11.1: default 0 -10 1 */
    vec3 viewpoint; /* 4.11.2: default 0 0 0 */
    vec3 aspect;    /* 4.11.3: default 4 3 5 */
} camera;

/* Bits of globals.given: which keywords the scene wrote. */
enum {
    GIVEN_PICWIDTH = 1u << 0,
    GIVEN_PICHEIGHT = 1u << 1,
    GIVEN_FORMAT = 1u << 2,
    GIVEN_RECDEPTH = 1u << 3,
    GIVEN_DISPLAY = 1u << 4,
    GIVEN_ANTIALIASREC = 1u << 5,
    GIVEN_ANTIALIASTHRESHOLD = 1u << 6,
    GIVEN_ANTIALIASJITTER = 1u << 7,
    GIVEN_QUICKSCAN = 1u << 8,
    GIVEN_BACKGROUNDCOLOR = 1u << 9,
    GIVEN_FOGDISTANCE = 1u << 10,
    GIVEN_FOGCOLOR = 1u << 11
};

typedef struct globals {
    int picwidth, picheight; /* 4.12.1-2: 200 x 150 */
    image_format format;     /* 4.12.3: iff */
    int recdepth;            /* 4.12.4: 10 */
    int display;             /* 4.12.5: 0 */
    int antialiasrec;        /* 4.12.6: 0 */
    double antialiasthreshold; /* 4.12.7: 0.3 */
    double antialiasjitter;  /* 4.12.8: 0.05 */
    int quickscan;           /* 4.12.9-10: 0 (trace) */
    rgb backgroundcolor;     /* 4.12.11: black */
    double fogdistance;      /* 4.12.12: 0, no fog */
    rgb fogcolor;            /* 4.12.13: 0.8 0.8 0.8 */
    int srgb;                /* extension: gamma srgb (1) or linear (0, the default) */
    unsigned given;          /* GIVEN_* bits */
    srcloc format_loc;       /* where `format` was written, for later errors */
    srcloc display_loc;      /* where `display` was written */
} globals;

typedef struct scene_geometry scene_geometry; /* acceleration, built by scene_prepare */
typedef struct scene_texture_block scene_texture_block; /* scene_new_texture's storage */

typedef struct scene {
    char *file; /* the scene's path; every srcloc.file points here */
    globals globals;
    camera camera;
    int camera_given;

    object **objects; /* top level, in file order */
    int object_count, object_capacity;
    light *lights;
    int light_count, light_capacity;

    /* Ownership lists: everything the parser made, freed by scene_free. */
    object **all_objects;
    int all_object_count, all_object_capacity;
    texture **textures; /* every texture: what each holds is freed by scene_free */
    int texture_count, texture_capacity;
    texture **lone_textures; /* those of scene_own_texture, whose memory is freed one by one */
    int lone_texture_count, lone_texture_capacity;
    scene_texture_block *texture_blocks; /* those of scene_new_texture, freed a block at a time */
    struct scene_image **images; /* loaded image files, each once; stable addresses */
    int image_count, image_capacity;
    char **strings;
    int string_count, string_capacity;
    /* Every file the scene reads (image maps and mesh files, as opened),
     * so that the output can never be one of them (docs/output.md), and
     * what each is ("image file", "mesh file"), for the message. */
    char **input_files;
    int input_file_count, input_file_capacity;
    const char **input_file_kinds;
    int input_file_kind_capacity;

    scene_geometry *geometry;
} scene;

struct scene_image {
    char *path;
    image_format format;
    raster raster;
};

void globals_init_default(globals *g);
void camera_init_default(camera *c);
void light_init_default(light *l);

/* An empty scene with every default. Returns NULL when out of memory. */
scene *scene_new(const char *file);
void scene_free(scene *s);

/* Ownership: each returns 0 on success, -1 when out of memory (in which case
 * the item is freed). */
int scene_own_object(scene *s, object *o);
int scene_own_texture(scene *s, texture *t);
/* A new texture the scene owns, a copy of base (texture_copy) or, when
 * base is NULL, the defaults (texture_init_default); NULL when out of
 * memory. Its memory is one of a block of many, freed with the scene: no
 * allocation of its own, as a malloc'd texture given to scene_own_texture
 * has. */
texture *scene_new_texture(scene *s, const texture *base);
int scene_add_top_level(scene *s, object *o);
int scene_add_light(scene *s, const light *l);
/* A copy of text that lives as long as the scene (NULL when out of memory). */
const char *scene_keep_string(scene *s, const char *text);

/* Notes a file the scene reads, by the path it was opened with, and what
 * it is (a string that outlives the scene: "image file"). 0, or -1 when out
 * of memory. */
int scene_add_input_file(scene *s, const char *path, const char *kind);

/* Loads an image file once per (path, format); later calls share it.
 * Relative paths are tried as given, then beside the scene file. */
const raster *scene_load_image(scene *s, const char *path, image_format format, srcloc loc, rl_error *err);
/* Every image map of the scene takes its texels as sRGB-encoded (decoded
 * to linear before use, --gamma=srgb) or, srgb 0, as linear values. */
void scene_set_image_maps_srgb(scene *s, int srgb);

/* The path to open for a file the scene names, by the rule of the images:
 * as given when it exists (from the current directory), else beside the
 * scene file when it exists there, else as given (so that opening it
 * fails with the name as written). The result lives as long as the scene;
 * NULL only when out of memory. */
const char *scene_find_file(scene *s, const char *path);

#endif

/* The scene graph's container: defaults of chapter 4, ownership of every
 * node the parser makes, and the image cache of 4.4.11. */
#include "raylab/scene.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "geom/shape.h"
#include "geom/world.h"
#include "util/grow.h"

void globals_init_default(globals *g)
{
    memset(g, 0, sizeof *g);
    g->picwidth = 200;  /* 4.12.1 */
    g->picheight = 150; /* 4.12.2 */
    g->format = IMAGE_FORMAT_IFF; /* 4.12.3 */
    g->recdepth = 10;   /* 4.12.4 */
    g->display = 0;     /* 4.12.5 */
    g->antialiasrec = 0;          /* 4.12.6 */
    g->antialiasthreshold = 0.3;  /* 4.12.7 */
    g->antialiasjitter = 0.05;    /* 4.12.8 */
    g->quickscan = 0;             /* 4.12.9, 4.12.10 */
    g->backgroundcolor = rgb_make(0.0, 0.0, 0.0);  /* 4.12.11 */
    g->fogdistance = 0.0;                          /* 4.12.12: no fog */
    g->fogcolor = rgb_make(0.8, 0.8, 0.8);         /* 4.12.13 */
}

void camera_init_default(camera *c)
{
    memset(c, 0, sizeof *c);
    c->location = vec3_make(0.0, -10.0, 1.0); /* 4.11.1 */
    c->viewpoint = vec3_make(0.0, 0.0, 0.0);  /* 4.11.2 */
    c->aspect = vec3_make(4.0, 3.0, 5.0);     /* 4.11.3 */
}

void light_init_default(light *l)
{
    memset(l, 0, sizeof *l);
    l->location = vec3_make(10.0, -10.0, 10.0); /* 4.10.1 */
    l->color = rgb_make(1.0, 1.0, 1.0);         /* 4.10.2 */
    l->size = 0.5;                              /* 4.10.3.1 */
    l->softness = 0;                            /* 4.10.3.2 */
    l->jitter = 0.1;                            /* 4.10.3.3 */
}

scene *scene_new(const char *file)
{
    scene *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->file = rl_strdup(file ? file : "<scene>");
    if (!s->file) {
        free(s);
        return NULL;
    }
    globals_init_default(&s->globals);
    camera_init_default(&s->camera);
    s->camera.loc = srcloc_file(s->file);
    return s;
}

/* scene_new_texture's blocks, newest first; each holds twice the
 * textures of the one before. */
struct scene_texture_block {
    scene_texture_block *next;
    int capacity, used;
    texture textures[]; /* capacity of them */
};

#define FIRST_TEXTURE_BLOCK 16

static void free_texture_blocks(scene_texture_block *b)
{
    while (b) {
        scene_texture_block *next = b->next;
        free(b);
        b = next;
    }
}

void scene_free(scene *s)
{
    int i;
    if (!s)
        return;
    if (s->geometry)
        scene_geometry_free(s->geometry);
    for (i = 0; i < s->all_object_count; i++) {
        object *o = s->all_objects[i];
        if (o->bounding)
            free(o->bounding);
        if (o->ops && o->ops->destroy)
            o->ops->destroy(o);
        else
            free(o);
    }
    for (i = 0; i < s->texture_count; i++)
        texture_free(s->textures[i]);
    for (i = 0; i < s->lone_texture_count; i++)
        free(s->lone_textures[i]);
    free_texture_blocks(s->texture_blocks);
    for (i = 0; i < s->image_count; i++) {
        free(s->images[i]->path);
        raster_free(&s->images[i]->raster);
        free(s->images[i]);
    }
    for (i = 0; i < s->string_count; i++)
        free(s->strings[i]);
    for (i = 0; i < s->input_file_count; i++)
        free(s->input_files[i]);
    free(s->input_files);
    free(s->input_file_kinds);
    free(s->all_objects);
    free(s->objects);
    free(s->lights);
    free(s->textures);
    free(s->lone_textures);
    free(s->images);
    free(s->strings);
    free(s->file);
    free(s);
}

int scene_own_object(scene *s, object *o)
{
    object **grown = rl_grow_array(s->all_objects, &s->all_object_capacity, s->all_object_count + 1,
                                   sizeof *s->all_objects);
    if (!grown) {
        free(o->bounding);
        if (o->ops && o->ops->destroy)
            o->ops->destroy(o);
        else
            free(o);
        return -1;
    }
    s->all_objects = grown;
    s->all_objects[s->all_object_count++] = o;
    return 0;
}

/* Adds t to textures[] (0), or -1 when out of memory. */
static int list_texture(scene *s, texture *t)
{
    texture **grown = rl_grow_array(s->textures, &s->texture_capacity, s->texture_count + 1, sizeof *s->textures);
    if (!grown)
        return -1;
    s->textures = grown;
    s->textures[s->texture_count++] = t;
    return 0;
}

int scene_own_texture(scene *s, texture *t)
{
    texture **grown = rl_grow_array(s->lone_textures, &s->lone_texture_capacity, s->lone_texture_count + 1,
                                    sizeof *s->lone_textures);
    if (grown)
        s->lone_textures = grown;
    if (!grown || list_texture(s, t) != 0) {
        texture_free(t);
        free(t);
        return -1;
    }
    s->lone_textures[s->lone_texture_count++] = t;
    return 0;
}

/* The newest block, with a place free (a new one when it is full), or
 * NULL when out of memory. */
static scene_texture_block *texture_block_with_room(scene *s)
{
    scene_texture_block *b = s->texture_blocks, *grown;
    int capacity;
    if (b && b->used < b->capacity)
        return b;
    capacity = b ? (b->capacity < INT_MAX / 2 ? 2 * b->capacity : b->capacity) : FIRST_TEXTURE_BLOCK;
    if ((size_t)capacity > ((size_t)-1 - sizeof *grown) / sizeof grown->textures[0])
        return NULL;
    grown = malloc(sizeof *grown + (size_t)capacity * sizeof grown->textures[0]);
    if (!grown)
        return NULL;
    grown->next = b;
    grown->capacity = capacity;
    grown->used = 0;
    s->texture_blocks = grown;
    return grown;
}

texture *scene_new_texture(scene *s, const texture *base)
{
    scene_texture_block *b = texture_block_with_room(s);
    texture *t;
    if (!b)
        return NULL;
    t = &b->textures[b->used];
    if ((base ? texture_copy(t, base) : texture_init_default(t)) != 0)
        return NULL;
    if (list_texture(s, t) != 0) {
        texture_free(t);
        return NULL;
    }
    b->used++;
    return t;
}

int scene_add_top_level(scene *s, object *o)
{
    object **grown = rl_grow_array(s->objects, &s->object_capacity, s->object_count + 1, sizeof *s->objects);
    if (!grown)
        return -1;
    s->objects = grown;
    s->objects[s->object_count++] = o;
    return 0;
}

int scene_add_light(scene *s, const light *l)
{
    light *grown = rl_grow_array(s->lights, &s->light_capacity, s->light_count + 1, sizeof *s->lights);
    if (!grown)
        return -1;
    s->lights = grown;
    s->lights[s->light_count++] = *l;
    return 0;
}

const char *scene_keep_string(scene *s, const char *text)
{
    char *copy;
    char **grown = rl_grow_array(s->strings, &s->string_capacity, s->string_count + 1, sizeof *s->strings);
    if (!grown)
        return NULL;
    s->strings = grown;
    copy = rl_strdup(text);
    if (!copy)
        return NULL;
    s->strings[s->string_count++] = copy;
    return copy;
}

int scene_add_input_file(scene *s, const char *path, const char *kind)
{
    char *copy;
    char **grown = rl_grow_array(s->input_files, &s->input_file_capacity, s->input_file_count + 1,
                                 sizeof *s->input_files);
    const char **kinds;
    if (!grown)
        return -1;
    s->input_files = grown;
    kinds = rl_grow_array(s->input_file_kinds, &s->input_file_kind_capacity, s->input_file_count + 1,
                          sizeof *s->input_file_kinds);
    if (!kinds)
        return -1;
    s->input_file_kinds = kinds;
    kinds[s->input_file_count] = kind;
    copy = rl_strdup(path);
    if (!copy)
        return -1;
    s->input_files[s->input_file_count++] = copy;
    return 0;
}

/* 4.4.11.1: file names are used as written (case-sensitive where the system
 * is). A relative name that is not found from the current directory is
 * tried beside the scene file, so scenes render from any directory. The
 * mesh files of a Trianglelist follow the same rule. */
static char *path_beside_scene(const char *scene_file, const char *path)
{
    const char *slash = strrchr(scene_file, '/');
    size_t dir_length, path_length;
    char *joined;
    if (path[0] == '/' || !slash)
        return NULL;
    dir_length = (size_t)(slash - scene_file) + 1;
    path_length = strlen(path);
    joined = malloc(dir_length + path_length + 1);
    if (!joined)
        return NULL;
    memcpy(joined, scene_file, dir_length);
    memcpy(joined + dir_length, path, path_length + 1);
    return joined;
}

static int file_exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    fclose(f);
    return 1;
}

void scene_set_image_maps_srgb(scene *s, int srgb)
{
    int i;
    for (i = 0; i < s->texture_count; i++)
        if (s->textures[i]->image)
            s->textures[i]->image->srgb = srgb;
}

const raster *scene_load_image(scene *s, const char *path, image_format format, srcloc loc, rl_error *err)
{
    struct scene_image **grown, *entry;
    char *beside = NULL;
    const char *chosen = path;
    rl_error read_error;
    int i;
    for (i = 0; i < s->image_count; i++)
        if (s->images[i]->format == format && strcmp(s->images[i]->path, path) == 0)
            return &s->images[i]->raster;
    if (!file_exists(path)) {
        beside = path_beside_scene(s->file, path);
        if (beside && file_exists(beside))
            chosen = beside;
    }
    grown = rl_grow_array(s->images, &s->image_capacity, s->image_count + 1, sizeof *s->images);
    entry = grown ? calloc(1, sizeof *entry) : NULL;
    if (grown)
        s->images = grown;
    if (!entry || !(entry->path = rl_strdup(path))) {
        free(entry);
        free(beside);
        rl_error_set(err, loc, "out of memory loading image '%s'", path);
        return NULL;
    }
    if (image_read_file(chosen, format, &entry->raster, &read_error) != 0) {
        rl_error_set(err, loc, "cannot use image '%s': %s", path, read_error.message);
        free(entry->path);
        free(entry);
        free(beside);
        return NULL;
    }
    if (scene_add_input_file(s, chosen, "image file") != 0) {
        rl_error_set(err, loc, "out of memory loading image '%s'", path);
        raster_free(&entry->raster);
        free(entry->path);
        free(entry);
        free(beside);
        return NULL;
    }
    free(beside);
    entry->format = format;
    s->images[s->image_count++] = entry;
    return &entry->raster;
}

const char *scene_find_file(scene *s, const char *path)
{
    char *beside;
    const char *kept = path;
    if (file_exists(path))
        return path;
    beside = path_beside_scene(s->file, path);
    if (!beside)
        return path;
    if (file_exists(beside))
        kept = scene_keep_string(s, beside);
    free(beside);
    return kept;
}

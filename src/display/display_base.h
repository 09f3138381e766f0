/* What every display mode shares: the base struct each mode's own struct
 * begins with (so one cast reaches it and the wrappers in display.c can
 * dispatch), the ops tables of the modes, and small helpers. */
#ifndef RAYLAB_DISPLAY_BASE_H
#define RAYLAB_DISPLAY_BASE_H

#include <stddef.h>

#include "raylab/display.h"

struct display {
    const display_ops *ops;
    int width;
    int height;
};

/* Defined by null.c, x11.c and sdl.c; display.c refers only to those the
 * build compiled in. */
extern const display_ops display_null_ops;
extern const display_ops display_x11_ops;
extern const display_ops display_sdl_ops;

/* 0 when width x height is a size a display can open; otherwise fills err
 * ("the x11 display cannot open a 0x48 window ...") and returns -1. */
int display_check_size(const char *mode_name, int width, int height, rl_error *err);

/* "RayLab: <scene>", or "RayLab" without a scene name; always terminated. */
void display_format_title(const char *scene, char *buffer, size_t size);

/* A location for display errors: they come from no scene file. */
srcloc display_error_location(void);

#endif

/* Live displays (2.6, 4.12.5): show the picture row by row as it renders.
 * Mode 0 is the null display; others exist when their library was found at
 * build time. `raylab -l` lists them. */
#ifndef RAYLAB_DISPLAY_H
#define RAYLAB_DISPLAY_H

#include <stdio.h>

#include "raylab/error.h"

typedef struct display display;

typedef struct display_ops {
    int mode;                /* the number given to -d and `display` */
    const char *name;        /* "null", "x11", "sdl" */
    const char *description; /* one line for -l */
    /* NULL and err filled when the display cannot open (no $DISPLAY ...). */
    display *(*open)(int width, int height, const char *title, rl_error *err);
    /* A finished row of width * 3 bytes (8-bit RGB). */
    void (*show_row)(display *d, int y, const unsigned char *rgb);
    /* The render is over. When wait_for_user is set, keep the window until
     * a key is pressed or the window is closed. */
    void (*finish)(display *d, int wait_for_user);
    void (*close)(display *d);
} display_ops;

/* NULL when the mode is not compiled in. */
const display_ops *display_find(int mode);
int display_mode_count(void);
const display_ops *display_mode_at(int index);
/* The list `raylab -l` prints. */
void display_list(FILE *out);

#endif

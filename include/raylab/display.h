/* Live displays (2.6, 4.12.5): show the picture row by row as it renders.
 * Mode 0 is the null display; others exist when their library was found at
 * build time. `raylab -l` lists them. docs/display.md tells the whole story.
 *
 * A display is used from one thread: open, show_row for each finished row
 * (cheap: a copy and a non-blocking look at the window's events), finish,
 * close. Closing the window mid-render is not an error: further rows are
 * ignored and finish returns at once. */
#ifndef RAYLAB_DISPLAY_H
#define RAYLAB_DISPLAY_H

#include <stddef.h>
#include <stdio.h>

#include "raylab/error.h"

typedef struct display display;

/* The largest width or height a display opens (X11 window sizes are 16-bit
 * signed); a larger picture is refused by open with a clear error. */
#define DISPLAY_MAX_SIDE 32767

typedef struct display_ops {
    int mode;                /* the number given to -d and `display` */
    const char *name;        /* "null", "x11", "sdl" */
    const char *description; /* one line for -l */
    /* NULL and err filled when the display cannot open (no $DISPLAY ...).
     * title is the scene's name: the window is titled "RayLab: <title>"
     * (just "RayLab" when title is NULL or empty). */
    display *(*open)(int width, int height, const char *title, rl_error *err);
    /* A finished row of width * 3 bytes (8-bit RGB). Rows outside the
     * picture are ignored. */
    void (*show_row)(display *d, int y, const unsigned char *rgb);
    /* The render is over. When wait_for_user is set, keep the window until
     * a key is pressed or the window is closed. */
    void (*finish)(display *d, int wait_for_user);
    void (*close)(display *d);
    /* Added by the display stage: make every row shown so far visible now
     * (a round trip to the window system) and answer pending repaints.
     * Tests call it before capturing the window; the renderer need not. */
    void (*sync)(display *d);
} display_ops;

/* NULL when the mode is not compiled in. */
const display_ops *display_find(int mode);
int display_mode_count(void);
const display_ops *display_mode_at(int index);
/* The list `raylab -l` prints. */
void display_list(FILE *out);

/* ---- added by the display stage ---- */

/* Why display_find(mode) is NULL, as one sentence for an error message:
 * "display mode 2 (sdl) is not built in: install libsdl2-dev and rebuild"
 * or "there is no display mode 7 (raylab -l lists the modes)". */
void display_unavailable_message(int mode, char *buffer, size_t size);

/* Wrappers that dispatch through the display's own ops, so a caller keeps
 * only the display pointer. open returns NULL (err filled) when ops is NULL
 * or the mode cannot open; the others do nothing when d is NULL. */
display *display_open(const display_ops *ops, int width, int height, const char *title,
                      rl_error *err);
void display_show_row(display *d, int y, const unsigned char *rgb);
void display_sync(display *d);
void display_finish(display *d, int wait_for_user);
void display_close(display *d);

#endif

/* Display mode 0 (4.12.5: "Zero (0) means no display, which is the default
 * setting"). It opens at any valid size and shows nothing, so the renderer
 * never needs a special case for "no display". */
#include "display_base.h"

#include <stdlib.h>

static display *null_open(int width, int height, const char *title, rl_error *err)
{
    display *d;
    (void)title;
    /* No size check: nothing is drawn, so any picture the renderer accepts
     * is fine (DISPLAY_MAX_SIDE is a window limit). */
    d = malloc(sizeof *d);
    if (!d) {
        rl_error_set(err, display_error_location(), "out of memory opening the null display");
        return NULL;
    }
    d->ops = &display_null_ops;
    d->width = width;
    d->height = height;
    return d;
}

static void null_show_row(display *d, int y, const unsigned char *rgb)
{
    (void)d;
    (void)y;
    (void)rgb;
}

static void null_finish(display *d, int wait_for_user)
{
    (void)d;
    (void)wait_for_user;
}

static void null_sync(display *d) { (void)d; }

static void null_close(display *d) { free(d); }

const display_ops display_null_ops = {
    0, "null", "no display (the default)", null_open, null_show_row, null_finish, null_close, null_sync,
};

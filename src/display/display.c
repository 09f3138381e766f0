/* The registry of display modes (2.6, 4.12.5) and the wrappers that
 * dispatch through a display's ops. 4.12.5 leaves the numbers to each
 * platform; ours are fixed so that a scene's `display 1` means the same
 * thing on every machine that built the mode: 0 null, 1 x11, 2 sdl. */
#include "display_base.h"

#include <string.h>

/* Every mode RayLab knows, built in or not, so that -l can say what a
 * missing one would need. RAYLAB_DISPLAY_HAVE_X11 / _SDL are defined for
 * this file only, by src/display/CMakeLists.txt, when the library was
 * found. */
typedef struct display_mode_entry {
    int mode;
    const char *name;
    const char *package; /* the Debian package that enables it */
    const display_ops *ops; /* NULL when not compiled in */
} display_mode_entry;

static const display_mode_entry display_known_modes[] = {
    {0, "null", NULL, &display_null_ops},
#ifdef RAYLAB_DISPLAY_HAVE_X11
    {1, "x11", "libx11-dev", &display_x11_ops},
#else
    {1, "x11", "libx11-dev", NULL},
#endif
#ifdef RAYLAB_DISPLAY_HAVE_SDL
    {2, "sdl", "libsdl2-dev", &display_sdl_ops},
#else
    {2, "sdl", "libsdl2-dev", NULL},
#endif
};

enum { DISPLAY_KNOWN_MODE_COUNT = sizeof display_known_modes / sizeof display_known_modes[0] };

static const display_mode_entry *display_known_mode(int mode)
{
    int i;
    for (i = 0; i < DISPLAY_KNOWN_MODE_COUNT; i++)
        if (display_known_modes[i].mode == mode)
            return &display_known_modes[i];
    return NULL;
}

const display_ops *display_find(int mode)
{
    const display_mode_entry *entry = display_known_mode(mode);
    return entry ? entry->ops : NULL;
}

int display_mode_count(void)
{
    int i, count = 0;
    for (i = 0; i < DISPLAY_KNOWN_MODE_COUNT; i++)
        if (display_known_modes[i].ops)
            count++;
    return count;
}

/* index counts only the modes compiled in, in mode order. */
const display_ops *display_mode_at(int index)
{
    int i;
    if (index < 0)
        return NULL;
    for (i = 0; i < DISPLAY_KNOWN_MODE_COUNT; i++) {
        if (!display_known_modes[i].ops)
            continue;
        if (index-- == 0)
            return display_known_modes[i].ops;
    }
    return NULL;
}

/* 3.2 -l: "List all available display-modes, then exit". */
void display_list(FILE *out)
{
    int i;
    fputs("Display modes (-d<mode> on the command line, `display <mode>` in globals):\n", out);
    for (i = 0; i < DISPLAY_KNOWN_MODE_COUNT; i++) {
        const display_mode_entry *entry = &display_known_modes[i];
        if (entry->ops)
            fprintf(out, "  %d %-4s  %s\n", entry->mode, entry->name, entry->ops->description);
        else
            fprintf(out, "  %d %-4s  (not built: install %s and rebuild)\n", entry->mode, entry->name,
                    entry->package);
    }
}

void display_unavailable_message(int mode, char *buffer, size_t size)
{
    const display_mode_entry *entry = display_known_mode(mode);
    if (!buffer || size == 0)
        return;
    if (!entry)
        snprintf(buffer, size, "there is no display mode %d (raylab -l lists the modes)", mode);
    else if (!entry->ops)
        snprintf(buffer, size, "display mode %d (%s) is not built in: install %s and rebuild", mode,
                 entry->name, entry->package);
    else
        snprintf(buffer, size, "display mode %d (%s) is built in", mode, entry->name);
}

/* ---- helpers shared by the modes ---- */

srcloc display_error_location(void) { return srcloc_make(NULL, 0, 0); }

int display_check_size(const char *mode_name, int width, int height, rl_error *err)
{
    if (width >= 1 && height >= 1 && width <= DISPLAY_MAX_SIDE && height <= DISPLAY_MAX_SIDE)
        return 0;
    rl_error_set(err, display_error_location(),
                 "the %s display cannot open a %dx%d window (each side must be 1 to %d)", mode_name,
                 width, height, DISPLAY_MAX_SIDE);
    return -1;
}

void display_format_title(const char *scene, char *buffer, size_t size)
{
    if (size == 0)
        return;
    if (scene && *scene)
        snprintf(buffer, size, "RayLab: %s", scene);
    else
        snprintf(buffer, size, "RayLab");
}

/* ---- wrappers ---- */

display *display_open(const display_ops *ops, int width, int height, const char *title,
                      rl_error *err)
{
    display *d;
    if (!ops) {
        rl_error_set(err, display_error_location(), "no display mode given");
        return NULL;
    }
    d = ops->open(width, height, title, err);
    if (d)
        d->ops = ops;
    return d;
}

void display_show_row(display *d, int y, const unsigned char *rgb)
{
    if (d)
        d->ops->show_row(d, y, rgb);
}

void display_sync(display *d)
{
    if (d && d->ops->sync)
        d->ops->sync(d);
}

void display_finish(display *d, int wait_for_user)
{
    if (d)
        d->ops->finish(d, wait_for_user);
}

void display_close(display *d)
{
    if (d)
        d->ops->close(d);
}

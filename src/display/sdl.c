/* Display mode 2: the picture in an SDL2 window as it renders (2.6, 4.12.5),
 * for systems where SDL reaches the screen and Xlib does not (Wayland,
 * KMS/DRM consoles, ...). SDL chooses its video driver; SDL_VIDEODRIVER
 * overrides it (the tests use "x11" under Xvfb).
 *
 * Rows are copied into an RGB24 surface of the whole picture, then blitted
 * to the window's surface and pushed with SDL_UpdateWindowSurfaceRects; an
 * exposed window repaints from the copy. No renderer or texture: the window
 * surface works with every driver, GPU or not.
 *
 * SDL keeps process-wide state of its own (SDL_Init); RayLab's part lives in
 * the struct. The video subsystem is started by open and stopped by close.
 *
 * libSDL2 is loaded with dlopen when the display opens, not linked: it
 * brings some forty libraries with it, whose loading cost every render
 * 6 ms of start-up whether it showed a window or not (docs/display.md).
 * Its headers are still needed at build time. */
#include "display_base.h"

#include <SDL.h>
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

/* The SDL functions this display calls, resolved from the library. */
typedef struct sdl_api {
    void *library;
    int (*UpperBlit)(SDL_Surface *, const SDL_Rect *, SDL_Surface *, SDL_Rect *);
    SDL_Surface *(*CreateRGBSurfaceWithFormat)(Uint32, int, int, int, Uint32);
    SDL_Window *(*CreateWindow)(const char *, int, int, int, int, Uint32);
    void (*Delay)(Uint32);
    void (*DestroyWindow)(SDL_Window *);
    void (*FreeSurface)(SDL_Surface *);
    const char *(*GetCurrentVideoDriver)(void);
    const char *(*GetError)(void);
    Uint32 (*GetWindowID)(SDL_Window *);
    SDL_Surface *(*GetWindowSurface)(SDL_Window *);
    int (*InitSubSystem)(Uint32);
    int (*PollEvent)(SDL_Event *);
    void (*Quit)(void);
    void (*QuitSubSystem)(Uint32);
    SDL_bool (*SetHint)(const char *, const char *);
    int (*UpdateWindowSurfaceRects)(SDL_Window *, const SDL_Rect *, int);
    Uint32 (*WasInit)(Uint32);
} sdl_api;

/* ISO C has no conversion from dlsym's void * to a function pointer; the
 * bytes are copied instead (POSIX guarantees they are the function's). */
static int sdl_resolve(void *library, const char *name, void *function_pointer, size_t size)
{
    void *symbol = dlsym(library, name);
    if (!symbol)
        return -1;
    memcpy(function_pointer, &symbol, size);
    return 0;
}

#define SDL_RESOLVE(api, name) sdl_resolve((api)->library, "SDL_" #name, &(api)->name, sizeof (api)->name)

static int sdl_load(sdl_api *api, rl_error *err)
{
    memset(api, 0, sizeof *api);
    api->library = dlopen("libSDL2-2.0.so.0", RTLD_NOW | RTLD_LOCAL);
    if (!api->library) {
        rl_error_set(err, display_error_location(), "cannot load SDL2 (libSDL2-2.0.so.0): %s", dlerror());
        return -1;
    }
    if (SDL_RESOLVE(api, UpperBlit) || SDL_RESOLVE(api, CreateRGBSurfaceWithFormat) || SDL_RESOLVE(api, CreateWindow) ||
        SDL_RESOLVE(api, Delay) || SDL_RESOLVE(api, DestroyWindow) || SDL_RESOLVE(api, FreeSurface) ||
        SDL_RESOLVE(api, GetCurrentVideoDriver) || SDL_RESOLVE(api, GetError) || SDL_RESOLVE(api, GetWindowID) ||
        SDL_RESOLVE(api, GetWindowSurface) || SDL_RESOLVE(api, InitSubSystem) || SDL_RESOLVE(api, PollEvent) ||
        SDL_RESOLVE(api, Quit) || SDL_RESOLVE(api, QuitSubSystem) || SDL_RESOLVE(api, SetHint) ||
        SDL_RESOLVE(api, UpdateWindowSurfaceRects) || SDL_RESOLVE(api, WasInit)) {
        rl_error_set(err, display_error_location(), "the SDL2 library lacks a function RayLab needs (SDL 2.0.5 or later)");
        return -1;
    }
    return 0;
}

typedef struct sdl_display {
    display base;
    sdl_api sdl;
    SDL_Window *window;   /* NULL once the window is closed */
    Uint32 window_id;
    SDL_Surface *picture; /* every row shown so far, RGB24, black elsewhere */
    int video_started;
} sdl_display;

static void sdl_close(display *base);

/* Copies rows [y, y + rows) of the picture to the window and shows them. */
static void sdl_present_rows(sdl_display *d, int y, int rows)
{
    SDL_Surface *screen;
    SDL_Rect area;
    if (!d->window)
        return;
    /* Asked for each time: SDL replaces it when the window changes. */
    screen = d->sdl.GetWindowSurface(d->window);
    if (!screen)
        return;
    area.x = 0;
    area.y = y;
    area.w = d->base.width;
    area.h = rows;
    d->sdl.UpperBlit(d->picture, &area, screen, &area);
    d->sdl.UpdateWindowSurfaceRects(d->window, &area, 1);
}

static void sdl_close_window(sdl_display *d)
{
    if (d->window)
        d->sdl.DestroyWindow(d->window);
    d->window = NULL;
}

/* Shift, Control and the like do not count as "a key" for finish. */
static int sdl_is_modifier_key(SDL_Scancode code)
{
    return (code >= SDL_SCANCODE_LCTRL && code <= SDL_SCANCODE_RGUI) || code == SDL_SCANCODE_CAPSLOCK ||
           code == SDL_SCANCODE_NUMLOCKCLEAR || code == SDL_SCANCODE_MODE;
}

static void sdl_handle_window_event(sdl_display *d, const SDL_WindowEvent *event)
{
    if (event->windowID != d->window_id)
        return;
    if (event->event == SDL_WINDOWEVENT_CLOSE)
        sdl_close_window(d);
    else if (event->event == SDL_WINDOWEVENT_EXPOSED)
        sdl_present_rows(d, 0, d->base.height);
}

static void sdl_handle_event(sdl_display *d, const SDL_Event *event, int *key_pressed)
{
    switch (event->type) {
    case SDL_QUIT:
        sdl_close_window(d);
        break;
    case SDL_WINDOWEVENT:
        sdl_handle_window_event(d, &event->window);
        break;
    case SDL_KEYDOWN:
        /* windowID is 0 when SDL thinks no window has the keyboard focus
         * (after the window was unmapped and mapped again, say): the key
         * was still pressed in our window. */
        if (key_pressed && (event->key.windowID == d->window_id || event->key.windowID == 0) &&
            !sdl_is_modifier_key(event->key.keysym.scancode))
            *key_pressed = 1;
        break;
    default:
        break;
    }
}

/* key_pressed is NULL while rendering: keys pressed then are not the answer
 * finish waits for. */
static void sdl_handle_pending_events(sdl_display *d, int *key_pressed)
{
    SDL_Event event;
    while (d->window && d->sdl.PollEvent(&event))
        sdl_handle_event(d, &event, key_pressed);
}

static int sdl_start_video(sdl_display *d, rl_error *err)
{
    /* SDL would turn ctrl-c into an SDL_QUIT event; 3.2 wants ctrl-c to
     * interrupt RayLab, so the signals stay RayLab's. A long preview should
     * not keep the screensaver away either. */
    d->sdl.SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    d->sdl.SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
    if (d->sdl.InitSubSystem(SDL_INIT_VIDEO) != 0) {
        rl_error_set(err, display_error_location(),
                     "cannot start SDL video: %s (is DISPLAY or WAYLAND_DISPLAY set?)", d->sdl.GetError());
        return -1;
    }
    d->video_started = 1;
    /* On X11 SDL would otherwise put the window surface in an OpenGL
     * texture (software Mesa on a headless server); the driver's own
     * framebuffer (XShm) needs no GL and shows exactly the bytes given.
     * Other drivers (Wayland) keep SDL's choice: they may have no other. */
    if (strcmp(d->sdl.GetCurrentVideoDriver(), "x11") == 0)
        d->sdl.SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    return 0;
}

static int sdl_create_window(sdl_display *d, const char *title, rl_error *err)
{
    d->window = d->sdl.CreateWindow(title, SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, d->base.width,
                                 d->base.height, SDL_WINDOW_SHOWN);
    if (!d->window) {
        rl_error_set(err, display_error_location(), "cannot create a %dx%d SDL window: %s",
                     d->base.width, d->base.height, d->sdl.GetError());
        return -1;
    }
    d->window_id = d->sdl.GetWindowID(d->window);
    /* SDL zeroes a new surface: black until rows arrive. */
    d->picture = d->sdl.CreateRGBSurfaceWithFormat(0, d->base.width, d->base.height, 24, SDL_PIXELFORMAT_RGB24);
    if (!d->picture) {
        rl_error_set(err, display_error_location(), "cannot make a %dx%d picture for the SDL display: %s",
                     d->base.width, d->base.height, d->sdl.GetError());
        return -1;
    }
    return 0;
}

static display *sdl_open(int width, int height, const char *scene, rl_error *err)
{
    sdl_display *d;
    char title[512];
    if (display_check_size("sdl", width, height, err) != 0)
        return NULL;
    d = calloc(1, sizeof *d);
    if (!d) {
        rl_error_set(err, display_error_location(), "out of memory opening the SDL display");
        return NULL;
    }
    d->base.ops = &display_sdl_ops;
    d->base.width = width;
    d->base.height = height;
    display_format_title(scene, title, sizeof title);
    if (sdl_load(&d->sdl, err) != 0 || sdl_start_video(d, err) != 0 || sdl_create_window(d, title, err) != 0) {
        sdl_close(&d->base);
        return NULL;
    }
    sdl_handle_pending_events(d, NULL);
    sdl_present_rows(d, 0, height);
    return &d->base;
}

static void sdl_show_row(display *base, int y, const unsigned char *rgb)
{
    sdl_display *d = (sdl_display *)base;
    if (!rgb || y < 0 || y >= base->height || !d->window)
        return;
    memcpy((unsigned char *)d->picture->pixels + (size_t)y * (size_t)d->picture->pitch, rgb,
           (size_t)base->width * 3);
    sdl_handle_pending_events(d, NULL);
    sdl_present_rows(d, y, 1);
}

/* SDL's update of the window surface is complete when it returns (the x11
 * driver syncs with the server), so a repaint of everything is a round
 * trip; the events it brought are handled after it (keys among them: not
 * the answer finish waits for). */
static void sdl_sync(display *base)
{
    sdl_display *d = (sdl_display *)base;
    sdl_handle_pending_events(d, NULL);
    sdl_present_rows(d, 0, base->height);
    sdl_handle_pending_events(d, NULL);
}

/* Not SDL_WaitEvent: while it blocks, SDL's x11 driver wakes itself by
 * XSendEvent to our window over a second X connection, and when the key
 * that ends the wait is followed at once by closing the window, that
 * request can reach the server after the window is gone: BadWindow, and
 * Xlib's default handler exits the process (seen once in 32 runs of the
 * Xvfb test). Polling every 20 ms never blocks inside SDL. */
static void sdl_finish(display *base, int wait_for_user)
{
    sdl_display *d = (sdl_display *)base;
    int key_pressed = 0;
    sdl_sync(base);
    if (!wait_for_user)
        return;
    while (d->window && !key_pressed) {
        sdl_handle_pending_events(d, &key_pressed);
        if (d->window && !key_pressed)
            d->sdl.Delay(20);
    }
}

static void sdl_close(display *base)
{
    sdl_display *d = (sdl_display *)base;
    if (!d)
        return;
    sdl_close_window(d);
    if (d->picture)
        d->sdl.FreeSurface(d->picture);
    if (d->video_started) {
        d->sdl.QuitSubSystem(SDL_INIT_VIDEO);
        /* The last SDL user in the process also frees SDL's own state. */
        if (d->sdl.WasInit(SDL_INIT_EVERYTHING) == 0)
            d->sdl.Quit();
    }
    /* The library stays loaded (no dlclose): SDL and what it loads (D-Bus)
     * keep state that outlives SDL_Quit, and unloading it under them is not
     * safe. dlopen of a loaded library is cheap, so a second open costs
     * nothing. */
    free(d);
}

const display_ops display_sdl_ops = {
    2,        "sdl",        "a window through SDL2 (X11, Wayland, KMS ...; any key closes it)",
    sdl_open, sdl_show_row, sdl_finish, sdl_close, sdl_sync,
};

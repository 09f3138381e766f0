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
 * the struct. The video subsystem is started by open and stopped by close. */
#include "display_base.h"

#include <SDL.h>
#include <stdlib.h>
#include <string.h>

typedef struct sdl_display {
    display base;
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
    screen = SDL_GetWindowSurface(d->window);
    if (!screen)
        return;
    area.x = 0;
    area.y = y;
    area.w = d->base.width;
    area.h = rows;
    SDL_BlitSurface(d->picture, &area, screen, &area);
    SDL_UpdateWindowSurfaceRects(d->window, &area, 1);
}

static void sdl_close_window(sdl_display *d)
{
    if (d->window)
        SDL_DestroyWindow(d->window);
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
    while (d->window && SDL_PollEvent(&event))
        sdl_handle_event(d, &event, key_pressed);
}

static int sdl_start_video(sdl_display *d, rl_error *err)
{
    /* SDL would turn ctrl-c into an SDL_QUIT event; 3.2 wants ctrl-c to
     * interrupt RayLab, so the signals stay RayLab's. A long preview should
     * not keep the screensaver away either. */
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        rl_error_set(err, display_error_location(),
                     "cannot start SDL video: %s (is DISPLAY or WAYLAND_DISPLAY set?)", SDL_GetError());
        return -1;
    }
    d->video_started = 1;
    /* On X11 SDL would otherwise put the window surface in an OpenGL
     * texture (software Mesa on a headless server); the driver's own
     * framebuffer (XShm) needs no GL and shows exactly the bytes given.
     * Other drivers (Wayland) keep SDL's choice: they may have no other. */
    if (strcmp(SDL_GetCurrentVideoDriver(), "x11") == 0)
        SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    return 0;
}

static int sdl_create_window(sdl_display *d, const char *title, rl_error *err)
{
    d->window = SDL_CreateWindow(title, SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, d->base.width,
                                 d->base.height, SDL_WINDOW_SHOWN);
    if (!d->window) {
        rl_error_set(err, display_error_location(), "cannot create a %dx%d SDL window: %s",
                     d->base.width, d->base.height, SDL_GetError());
        return -1;
    }
    d->window_id = SDL_GetWindowID(d->window);
    /* SDL zeroes a new surface: black until rows arrive. */
    d->picture = SDL_CreateRGBSurfaceWithFormat(0, d->base.width, d->base.height, 24, SDL_PIXELFORMAT_RGB24);
    if (!d->picture) {
        rl_error_set(err, display_error_location(), "cannot make a %dx%d picture for the SDL display: %s",
                     d->base.width, d->base.height, SDL_GetError());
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
    if (sdl_start_video(d, err) != 0 || sdl_create_window(d, title, err) != 0) {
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
            SDL_Delay(20);
    }
}

static void sdl_close(display *base)
{
    sdl_display *d = (sdl_display *)base;
    if (!d)
        return;
    sdl_close_window(d);
    if (d->picture)
        SDL_FreeSurface(d->picture);
    if (d->video_started) {
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        /* The last SDL user in the process also frees SDL's own state. */
        if (SDL_WasInit(SDL_INIT_EVERYTHING) == 0)
            SDL_Quit();
    }
    free(d);
}

const display_ops display_sdl_ops = {
    2,        "sdl",        "a window through SDL2 (X11, Wayland, KMS ...; any key closes it)",
    sdl_open, sdl_show_row, sdl_finish, sdl_close, sdl_sync,
};

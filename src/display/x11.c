/* Display mode 1: the picture in an X11 window as it renders (2.6, 4.12.5).
 *
 * Every row shown is converted once to the window's pixel format and kept in
 * a client-side XImage of the whole picture; the row is then sent with one
 * XPutImage, and an Expose (the window was covered) repaints from that copy.
 * Any TrueColor visual works (24-bit, 16-bit, 8-bit 3-3-2 ...): pixels are
 * built from the visual's masks and stored with XPutPixel, which knows every
 * byte order and pixel size. Other visual classes are refused with a clear
 * error rather than shown in wrong colours.
 *
 * Closing the window mid-render is not an error (docs/display.md): the close
 * button (WM_DELETE_WINDOW), another client destroying the window, or the X
 * connection breaking (xkill) all leave the display "gone"; further rows are
 * ignored and finish returns at once. Everything RayLab keeps lives in the
 * struct; Xlib's error handlers are process-wide, so open installs ours and
 * close puts the previous ones back. */
#include "display_base.h"

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>

typedef struct x11_display {
    display base;
    Display *connection;
    Window window; /* None once the window is gone */
    GC gc;
    Colormap colormap; /* ours to free when own_colormap */
    int own_colormap;
    XImage *picture;         /* every row shown so far, in the window's format */
    unsigned char *pixels;   /* picture's data, ours (not Xlib's) to free */
    unsigned long red[256];  /* 8-bit level -> pixel bits, from the visual's masks */
    unsigned long green[256];
    unsigned long blue[256];
    Atom wm_protocols;
    Atom wm_delete_window;
    XErrorHandler previous_error_handler;
    XIOErrorHandler previous_io_error_handler;
    int exposed;         /* the first Expose has come */
    int connection_lost; /* set by the I/O error exit handler */
    char display_name[256];
} x11_display;

/* ---- errors from the X server ---- */

/* Requests on a window another client destroyed fail with BadWindow or
 * BadDrawable before its DestroyNotify reaches us; Xlib's default handler
 * would exit the process for them. This handler is installed while a display
 * is open (Xlib keeps it process-wide; the previous one is restored by
 * close). Other errors are reported, not fatal: a preview must not kill the
 * render. */
static int x11_error_handler(Display *connection, XErrorEvent *error)
{
    char text[256];
    if (error->error_code == BadWindow || error->error_code == BadDrawable)
        return 0;
    XGetErrorText(connection, error->error_code, text, sizeof text);
    fprintf(stderr, "raylab: warning: X error ignored by the x11 display: %s (request %d)\n", text,
            error->request_code);
    return 0;
}

#ifdef RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER
/* The connection broke (xkill, the server went away). Xlib's default
 * handler would exit the process; this one only says so. libX11 >= 1.8 then
 * calls the display's exit handler below instead of exit(1), marks the
 * connection dead and makes further calls on it no-ops; we stop making
 * them. Like the error handler, it is process-wide while a display is open
 * and the previous one is restored by close. */
static int x11_io_error_handler(Display *connection)
{
    fprintf(stderr,
            "raylab: warning: lost the connection to X display '%s'; rendering goes on without the "
            "x11 display\n",
            DisplayString(connection));
    return 0;
}

static void x11_connection_lost(Display *connection, void *user)
{
    (void)connection;
    ((x11_display *)user)->connection_lost = 1;
}
#endif

static int x11_gone(const x11_display *d) { return d->connection_lost || d->window == None; }

/* ---- pixel format ---- */

/* Fills table with the pixel bits of each 8-bit level for one channel mask
 * (contiguous, as TrueColor masks are), rounding to the nearest level. */
static void x11_build_channel(unsigned long mask, unsigned long table[256])
{
    unsigned long shift = 0, max_level;
    int level;
    if (mask == 0) {
        memset(table, 0, 256 * sizeof table[0]);
        return;
    }
    while (!((mask >> shift) & 1UL))
        shift++;
    max_level = mask >> shift;
    for (level = 0; level < 256; level++)
        table[level] = (((unsigned long)level * max_level + 127) / 255) << shift;
}

/* How much a TrueColor visual of this depth is wanted: 24 first, then the
 * deepest other, 32 last (its alpha can make the window transparent under a
 * compositor). */
static int x11_visual_preference(int depth)
{
    if (depth == 24)
        return 1000;
    return depth == 32 ? 1 : depth;
}

/* The default visual when it is TrueColor, else the preferred TrueColor
 * visual of the screen. 0 when the screen has none. */
static int x11_choose_visual(Display *connection, int screen, XVisualInfo *chosen)
{
    XVisualInfo wanted, *list;
    int count = 0, i, best = -1;
    memset(&wanted, 0, sizeof wanted);
    wanted.screen = screen;
    wanted.class = TrueColor;
    list = XGetVisualInfo(connection, VisualScreenMask | VisualClassMask, &wanted, &count);
    for (i = 0; i < count; i++) {
        if (list[i].visual == DefaultVisual(connection, screen)) {
            best = i;
            break;
        }
        if (best < 0 || x11_visual_preference(list[i].depth) > x11_visual_preference(list[best].depth))
            best = i;
    }
    if (best >= 0)
        *chosen = list[best];
    if (list)
        XFree(list);
    return best >= 0;
}

/* ---- opening ---- */

static Display *x11_connect(char *name, size_t name_size, rl_error *err)
{
    const char *variable = getenv("DISPLAY");
    Display *connection;
    if (!variable || !*variable) {
        rl_error_set(err, display_error_location(), "cannot open X display: DISPLAY is not set");
        return NULL;
    }
    snprintf(name, name_size, "%s", variable);
    connection = XOpenDisplay(NULL);
    if (!connection)
        rl_error_set(err, display_error_location(),
                     "cannot open X display '%s': is DISPLAY set and the X server running?", name);
    return connection;
}

/* The client-side copy of the picture, black (pixel 0 in TrueColor). */
static int x11_create_picture(x11_display *d, const XVisualInfo *visual, rl_error *err)
{
    size_t bytes;
    d->picture = XCreateImage(d->connection, visual->visual, (unsigned)visual->depth, ZPixmap, 0, NULL,
                              (unsigned)d->base.width, (unsigned)d->base.height,
                              BitmapPad(d->connection), 0);
    if (!d->picture) {
        rl_error_set(err, display_error_location(), "cannot make a %dx%d image for the x11 display",
                     d->base.width, d->base.height);
        return -1;
    }
    /* bytes_per_line <= 4 * 32767 and height <= 32767: fits a 64-bit size_t;
     * the check keeps 32-bit size_t honest. */
    bytes = (size_t)d->picture->bytes_per_line;
    if (bytes != 0 && (size_t)d->base.height > (size_t)-1 / bytes) {
        rl_error_set(err, display_error_location(), "a %dx%d picture is too large for the x11 display",
                     d->base.width, d->base.height);
        return -1;
    }
    d->pixels = calloc((size_t)d->base.height, bytes);
    if (!d->pixels) {
        rl_error_set(err, display_error_location(), "out of memory for a %dx%d x11 display",
                     d->base.width, d->base.height);
        return -1;
    }
    d->picture->data = (char *)d->pixels;
    x11_build_channel(visual->red_mask, d->red);
    x11_build_channel(visual->green_mask, d->green);
    x11_build_channel(visual->blue_mask, d->blue);
    return 0;
}

static void x11_set_window_properties(x11_display *d, const char *title)
{
    XSizeHints size;
    XClassHint class_hint;
    char res_name[] = "raylab", res_class[] = "RayLab";
    Atom net_wm_name = XInternAtom(d->connection, "_NET_WM_NAME", False);
    Atom utf8_string = XInternAtom(d->connection, "UTF8_STRING", False);
    XStoreName(d->connection, d->window, title);
    XChangeProperty(d->connection, d->window, net_wm_name, utf8_string, 8, PropModeReplace,
                    (const unsigned char *)title, (int)strlen(title));
    /* The picture has one size: ask the window manager not to resize it. */
    memset(&size, 0, sizeof size);
    size.flags = PMinSize | PMaxSize;
    size.min_width = size.max_width = d->base.width;
    size.min_height = size.max_height = d->base.height;
    XSetWMNormalHints(d->connection, d->window, &size);
    class_hint.res_name = res_name;
    class_hint.res_class = res_class;
    XSetClassHint(d->connection, d->window, &class_hint);
    d->wm_protocols = XInternAtom(d->connection, "WM_PROTOCOLS", False);
    d->wm_delete_window = XInternAtom(d->connection, "WM_DELETE_WINDOW", False);
    XSetWMProtocols(d->connection, d->window, &d->wm_delete_window, 1);
}

static int x11_create_window(x11_display *d, const XVisualInfo *visual, const char *title)
{
    int screen = DefaultScreen(d->connection);
    Window root = RootWindow(d->connection, screen);
    XSetWindowAttributes attributes;
    if (visual->visual == DefaultVisual(d->connection, screen)) {
        d->colormap = DefaultColormap(d->connection, screen);
    } else {
        /* A window of another visual needs its own colormap and border
         * pixel, or XCreateWindow fails with BadMatch. */
        d->colormap = XCreateColormap(d->connection, root, visual->visual, AllocNone);
        d->own_colormap = 1;
    }
    memset(&attributes, 0, sizeof attributes);
    attributes.colormap = d->colormap;
    attributes.background_pixel = 0;
    attributes.border_pixel = 0;
    attributes.event_mask = ExposureMask | KeyPressMask | StructureNotifyMask;
    d->window = XCreateWindow(d->connection, root, 0, 0, (unsigned)d->base.width,
                              (unsigned)d->base.height, 0, visual->depth, InputOutput, visual->visual,
                              CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attributes);
    if (d->window == None)
        return -1;
    x11_set_window_properties(d, title);
    d->gc = XCreateGC(d->connection, d->window, 0, NULL);
    XMapWindow(d->connection, d->window);
    return 0;
}

/* ---- events ---- */

static void x11_repaint(x11_display *d, int x, int y, int width, int height)
{
    if (x11_gone(d) || x >= d->base.width || y >= d->base.height)
        return;
    if (x + width > d->base.width)
        width = d->base.width - x;
    if (y + height > d->base.height)
        height = d->base.height - y;
    if (width > 0 && height > 0)
        XPutImage(d->connection, d->window, d->gc, d->picture, x, y, x, y, (unsigned)width,
                  (unsigned)height);
}

static void x11_destroy_window(x11_display *d)
{
    if (d->window == None)
        return;
    if (!d->connection_lost) {
        XDestroyWindow(d->connection, d->window);
        XFlush(d->connection);
    }
    d->window = None;
}

/* Shift, Control and the like do not count as "a key" for finish. */
static int x11_is_modifier_key(XKeyEvent *event)
{
    KeySym symbol = XLookupKeysym(event, 0);
    return IsModifierKey(symbol);
}

static void x11_handle_event(x11_display *d, XEvent *event, int *key_pressed)
{
    switch (event->type) {
    case Expose:
        d->exposed = 1;
        x11_repaint(d, event->xexpose.x, event->xexpose.y, event->xexpose.width, event->xexpose.height);
        break;
    case KeyPress:
        if (key_pressed && !x11_is_modifier_key(&event->xkey))
            *key_pressed = 1;
        break;
    case ClientMessage:
        /* The window manager's close button. */
        if (event->xclient.message_type == d->wm_protocols && event->xclient.format == 32 &&
            (Atom)event->xclient.data.l[0] == d->wm_delete_window)
            x11_destroy_window(d);
        break;
    case DestroyNotify:
        /* Destroyed by another client (xdotool windowclose ...). */
        if (event->xdestroywindow.window == d->window)
            d->window = None;
        break;
    default:
        break;
    }
}

/* Handles every event already sent, without blocking. key_pressed is NULL
 * while rendering: keys pressed then are not the answer finish waits for. */
static void x11_handle_pending_events(x11_display *d, int *key_pressed)
{
    XEvent event;
    while (!x11_gone(d) && XPending(d->connection) > 0 && !d->connection_lost) {
        XNextEvent(d->connection, &event);
        x11_handle_event(d, &event, key_pressed);
    }
}

/* Blocks until the connection has something to read (or breaks); 0 when
 * timeout_ms passed first (-1: no timeout). */
static int x11_wait_for_input(x11_display *d, int timeout_ms)
{
    struct pollfd watched;
    watched.fd = ConnectionNumber(d->connection);
    watched.events = POLLIN;
    watched.revents = 0;
    return poll(&watched, 1, timeout_ms) != 0;
}

/* A window manager maps the window when it likes, and rows drawn before
 * then are invisible until an Expose repaints them. Waiting here for the
 * first Expose makes the display deterministic; the wait gives up after
 * about a second so that a window started minimised cannot hang the
 * render (its first Expose repaints it later). */
static void x11_wait_until_exposed(x11_display *d)
{
    int quiet_periods = 0;
    XFlush(d->connection);
    while (!d->exposed && !x11_gone(d) && quiet_periods < 10) {
        x11_handle_pending_events(d, NULL);
        if (d->exposed || x11_gone(d))
            break;
        if (!x11_wait_for_input(d, 100))
            quiet_periods++;
    }
}

/* ---- the display ops ---- */

static void x11_close(display *base);

static display *x11_open(int width, int height, const char *scene, rl_error *err)
{
    x11_display *d;
    XVisualInfo visual;
    char title[512];
    if (display_check_size("x11", width, height, err) != 0)
        return NULL;
    d = calloc(1, sizeof *d);
    if (!d) {
        rl_error_set(err, display_error_location(), "out of memory opening the x11 display");
        return NULL;
    }
    d->base.ops = &display_x11_ops;
    d->base.width = width;
    d->base.height = height;
    d->window = None;
    d->connection = x11_connect(d->display_name, sizeof d->display_name, err);
    if (!d->connection) {
        free(d);
        return NULL;
    }
    d->previous_error_handler = XSetErrorHandler(x11_error_handler);
#ifdef RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER
    d->previous_io_error_handler = XSetIOErrorHandler(x11_io_error_handler);
    XSetIOErrorExitHandler(d->connection, x11_connection_lost, d);
#endif
    if (!x11_choose_visual(d->connection, DefaultScreen(d->connection), &visual)) {
        rl_error_set(err, display_error_location(),
                     "X display '%s' has no TrueColor visual (its default depth is %d): the x11 "
                     "display needs TrueColor",
                     d->display_name, DefaultDepth(d->connection, DefaultScreen(d->connection)));
        x11_close(&d->base);
        return NULL;
    }
    if (x11_create_picture(d, &visual, err) != 0) {
        x11_close(&d->base);
        return NULL;
    }
    display_format_title(scene, title, sizeof title);
    if (x11_create_window(d, &visual, title) != 0) {
        rl_error_set(err, display_error_location(), "cannot create a %dx%d window on X display '%s'",
                     width, height, d->display_name);
        x11_close(&d->base);
        return NULL;
    }
    x11_wait_until_exposed(d);
    return &d->base;
}

static void x11_show_row(display *base, int y, const unsigned char *rgb)
{
    x11_display *d = (x11_display *)base;
    int x;
    if (!rgb || y < 0 || y >= base->height || x11_gone(d))
        return;
    for (x = 0; x < base->width; x++, rgb += 3)
        XPutPixel(d->picture, x, y, d->red[rgb[0]] | d->green[rgb[1]] | d->blue[rgb[2]]);
    XPutImage(d->connection, d->window, d->gc, d->picture, 0, y, 0, y, (unsigned)base->width, 1);
    /* XPending flushes the row to the server, then reads what came back. */
    x11_handle_pending_events(d, NULL);
}

/* A round trip, then the events it brought; twice, so that repaints asked
 * for by the first events are done too. Every event the server sent before
 * the last round trip is handled here (keys among them: not the answer
 * finish waits for). */
static void x11_sync(display *base)
{
    x11_display *d = (x11_display *)base;
    int round;
    for (round = 0; round < 2 && !x11_gone(d); round++) {
        XSync(d->connection, False);
        x11_handle_pending_events(d, NULL);
    }
}

static void x11_finish(display *base, int wait_for_user)
{
    x11_display *d = (x11_display *)base;
    int key_pressed = 0;
    x11_sync(base);
    if (!wait_for_user)
        return;
    while (!x11_gone(d)) {
        x11_handle_pending_events(d, &key_pressed);
        if (key_pressed || x11_gone(d))
            break;
        x11_wait_for_input(d, -1);
    }
}

static void x11_close(display *base)
{
    x11_display *d = (x11_display *)base;
    if (!d)
        return;
    if (d->connection) {
        /* After a broken connection these only free client memory: Xlib
         * sends nothing on a dead connection. */
        x11_destroy_window(d);
        if (d->gc)
            XFreeGC(d->connection, d->gc);
        if (d->own_colormap)
            XFreeColormap(d->connection, d->colormap);
    }
    if (d->picture) {
        d->picture->data = NULL; /* ours: freed below, not by Xlib */
        XDestroyImage(d->picture);
    }
    free(d->pixels);
    if (d->connection) {
        XCloseDisplay(d->connection);
        XSetErrorHandler(d->previous_error_handler);
#ifdef RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER
        XSetIOErrorHandler(d->previous_io_error_handler);
#endif
    }
    free(d);
}

const display_ops display_x11_ops = {
    1,          "x11",     "a window on the X server named by $DISPLAY (any key closes it)",
    x11_open,   x11_show_row, x11_finish, x11_close, x11_sync,
};

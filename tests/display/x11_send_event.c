/* Sends one event to a window for the Xvfb tests, and returns only once the
 * X server has processed it (XSync), so that the test can tell the driver
 * to go on knowing the event is already on its way to the driver:
 *   x11_send_event delete WINDOW   the window manager's close button
 *                                  (WM_DELETE_WINDOW, ICCCM 4.2.8.1; Xvfb
 *                                  has no window manager to send it)
 *   x11_send_event key WINDOW NAME a key press, NAME a keysym ("q")
 * WINDOW is decimal or 0x hex. */
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void make_delete(Display *connection, Window window, XEvent *event)
{
    event->xclient.type = ClientMessage;
    event->xclient.window = window;
    event->xclient.message_type = XInternAtom(connection, "WM_PROTOCOLS", False);
    event->xclient.format = 32;
    event->xclient.data.l[0] = (long)XInternAtom(connection, "WM_DELETE_WINDOW", False);
    event->xclient.data.l[1] = CurrentTime;
}

static int make_key(Display *connection, Window window, const char *name, XEvent *event)
{
    KeySym symbol = XStringToKeysym(name);
    if (symbol == NoSymbol)
        return -1;
    event->xkey.type = KeyPress;
    event->xkey.window = window;
    event->xkey.root = DefaultRootWindow(connection);
    event->xkey.subwindow = None;
    event->xkey.time = CurrentTime;
    event->xkey.same_screen = True;
    event->xkey.keycode = XKeysymToKeycode(connection, symbol);
    return event->xkey.keycode == 0 ? -1 : 0;
}

int main(int argc, char **argv)
{
    Display *connection;
    XEvent event;
    Window window;
    long mask = NoEventMask;
    int is_key = argc == 4 && strcmp(argv[1], "key") == 0;
    if (!is_key && !(argc == 3 && strcmp(argv[1], "delete") == 0)) {
        fputs("usage: x11_send_event delete WINDOW | x11_send_event key WINDOW KEYSYM\n", stderr);
        return 64;
    }
    window = (Window)strtoul(argv[2], NULL, 0);
    connection = XOpenDisplay(NULL);
    if (!connection) {
        fputs("x11_send_event: cannot open the X display\n", stderr);
        return 1;
    }
    memset(&event, 0, sizeof event);
    if (is_key) {
        if (make_key(connection, window, argv[3], &event) != 0) {
            fprintf(stderr, "x11_send_event: no key for '%s'\n", argv[3]);
            XCloseDisplay(connection);
            return 1;
        }
        mask = KeyPressMask;
    } else {
        make_delete(connection, window, &event);
    }
    XSendEvent(connection, window, False, mask, &event);
    XSync(connection, False);
    XCloseDisplay(connection);
    return 0;
}

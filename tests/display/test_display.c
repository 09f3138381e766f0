/* The display registry (2.6, 3.2 -l, 4.12.5), the null display, the
 * wrappers, and the failures every mode must report cleanly without a
 * screen. The live windows are tested under Xvfb by test_x11_display.sh. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "display/display_base.h"
#include "raylab/display.h"
#include "support.h"

typedef struct known_mode {
    int mode;
    const char *name;
    const char *built_line;     /* the -l line when built in */
    const char *not_built_line; /* ... and when not */
} known_mode;

static const known_mode known_modes[] = {
    {0, "null", "  0 null  no display (the default)\n", NULL},
    {1, "x11", "  1 x11   a window on the X server named by $DISPLAY (any key closes it)\n",
     "  1 x11   (not built: install libx11-dev and rebuild)\n"},
    {2, "sdl", "  2 sdl   a window through SDL2 (X11, Wayland, KMS ...; any key closes it)\n",
     "  2 sdl   (not built: install libsdl2-dev and rebuild)\n"},
};
enum { KNOWN_MODE_COUNT = sizeof known_modes / sizeof known_modes[0] };

START_TEST(test_null_mode_is_always_there)
{
    const display_ops *ops = display_find(0);
    ck_assert_ptr_nonnull(ops);
    ck_assert_int_eq(ops->mode, 0);
    ck_assert_str_eq(ops->name, "null");
    ck_assert_ptr_eq(display_mode_at(0), ops);
}
END_TEST

static const int unknown_modes[] = {-1, 3, 7, 99, -2147483647 - 1};

START_TEST(test_unknown_mode_is_not_found)
{
    int mode = unknown_modes[_i];
    char message[200];
    ck_assert_msg(display_find(mode) == NULL, "display_find(%d) should be NULL", mode);
    display_unavailable_message(mode, message, sizeof message);
    {
        char expected[200];
        snprintf(expected, sizeof expected, "there is no display mode %d (raylab -l lists the modes)", mode);
        ck_assert_str_eq(message, expected);
    }
}
END_TEST

/* Every compiled-in mode has the number and name docs/display.md gives it. */
START_TEST(test_known_mode_numbers_and_names)
{
    const known_mode *k = &known_modes[_i];
    const display_ops *ops = display_find(k->mode);
    char message[200], expected[200];
    if (ops) {
        ck_assert_msg(ops->mode == k->mode, "mode of '%s'", k->name);
        ck_assert_msg(strcmp(ops->name, k->name) == 0, "name of mode %d is '%s'", k->mode, ops->name);
        ck_assert_msg(ops->open && ops->show_row && ops->finish && ops->close && ops->sync,
                      "every method of '%s' is set", k->name);
        return;
    }
    ck_assert_msg(k->not_built_line != NULL, "mode %d must always be built", k->mode);
    display_unavailable_message(k->mode, message, sizeof message);
    snprintf(expected, sizeof expected, "display mode %d (%s) is not built in: install %s and rebuild",
             k->mode, k->name, k->mode == 1 ? "libx11-dev" : "libsdl2-dev");
    ck_assert_str_eq(message, expected);
}
END_TEST

START_TEST(test_mode_at_walks_the_built_modes_in_order)
{
    int count = display_mode_count(), i, previous = -1;
    int built = 0;
    for (i = 0; i < KNOWN_MODE_COUNT; i++)
        built += display_find(known_modes[i].mode) != NULL;
    ck_assert_int_eq(count, built);
    for (i = 0; i < count; i++) {
        const display_ops *ops = display_mode_at(i);
        ck_assert_msg(ops != NULL, "display_mode_at(%d)", i);
        ck_assert_msg(ops->mode > previous, "mode at %d is in order", i);
        ck_assert_msg(display_find(ops->mode) == ops, "display_find(%d) agrees with index %d", ops->mode, i);
        previous = ops->mode;
    }
    ck_assert_ptr_null(display_mode_at(count));
    ck_assert_ptr_null(display_mode_at(-1));
}
END_TEST

START_TEST(test_list_text)
{
    char *text = NULL, expected[2048];
    size_t size = 0;
    FILE *out = open_memstream(&text, &size);
    int i;
    ck_assert_ptr_nonnull(out);
    display_list(out);
    fclose(out);
    snprintf(expected, sizeof expected, "%s",
             "Display modes (-d<mode> on the command line, `display <mode>` in globals):\n");
    for (i = 0; i < KNOWN_MODE_COUNT; i++) {
        const known_mode *k = &known_modes[i];
        strcat(expected, display_find(k->mode) ? k->built_line : k->not_built_line);
    }
    ck_assert_str_eq(text, expected);
    free(text);
}
END_TEST

/* The null display opens at any size (nothing is drawn) and never waits:
 * it is mode 0 at the size asked, and leaves the rows it is shown (inside
 * the picture or not) and the error record alone. */
START_TEST(test_null_display_does_nothing)
{
    static const int sizes[][2] = {{1, 1}, {64, 48}, {65535, 65535}};
    unsigned char row[3 * 64], copy[3 * 64];
    rl_error err;
    display *d;
    int i;
    for (i = 0; i < (int)sizeof row; i++)
        row[i] = (unsigned char)(i * 7);
    memcpy(copy, row, sizeof row);
    memset(&err, 0x5a, sizeof err);
    d = display_open(display_find(0), sizes[_i][0], sizes[_i][1], "scene.rl", &err);
    ck_assert_msg(d != NULL, "null display at %dx%d", sizes[_i][0], sizes[_i][1]);
    ck_assert_ptr_eq(d->ops, &display_null_ops);
    ck_assert_int_eq(d->ops->mode, 0);
    ck_assert_int_eq(d->width, sizes[_i][0]);
    ck_assert_int_eq(d->height, sizes[_i][1]);
    display_show_row(d, 0, sizes[_i][0] <= 64 ? row : NULL);
    display_show_row(d, -1, row);
    display_show_row(d, sizes[_i][1], row);
    display_sync(d);
    display_finish(d, 1);
    ck_assert_msg(memcmp(row, copy, sizeof row) == 0, "the null display changed a row it was shown");
    {
        unsigned char untouched[sizeof err];
        memset(untouched, 0x5a, sizeof untouched);
        ck_assert_msg(memcmp(&err, untouched, sizeof err) == 0, "the null display wrote an error on success");
    }
    display_close(d);
}
END_TEST

typedef struct bad_size {
    int width, height;
    const char *message_tail;
} bad_size;

static const bad_size bad_sizes[] = {
    {0, 48, "a 0x48 window (each side must be 1 to 32767)"},
    {64, 0, "a 64x0 window (each side must be 1 to 32767)"},
    {-5, 10, "a -5x10 window (each side must be 1 to 32767)"},
    {32768, 1, "a 32768x1 window (each side must be 1 to 32767)"},
    {1, 40000, "a 1x40000 window (each side must be 1 to 32767)"},
};
enum { BAD_SIZE_COUNT = sizeof bad_sizes / sizeof bad_sizes[0] };

/* Checked before any connection is tried, so no screen is needed. */
START_TEST(test_window_modes_refuse_bad_sizes)
{
    int mode = 1 + _i / BAD_SIZE_COUNT;
    const bad_size *b = &bad_sizes[_i % BAD_SIZE_COUNT];
    const display_ops *ops = display_find(mode);
    char expected[300];
    rl_error err;
    if (!ops)
        return;
    memset(&err, 0, sizeof err);
    ck_assert_msg(ops->open(b->width, b->height, "t", &err) == NULL, "%s at %dx%d", ops->name, b->width,
                  b->height);
    snprintf(expected, sizeof expected, "the %s display cannot open %s", ops->name, b->message_tail);
    ck_assert_str_eq(err.message, expected);
    ck_assert_ptr_null(err.loc.file);
    ck_assert_int_eq(err.loc.line, 0);
}
END_TEST

typedef struct display_variable {
    const char *value; /* NULL: unset */
    const char *message;
} display_variable;

static const display_variable x11_failures[] = {
    {NULL, "cannot open X display: DISPLAY is not set"},
    {"", "cannot open X display: DISPLAY is not set"},
    {":59999", "cannot open X display ':59999': is DISPLAY set and the X server running?"},
};

/* check forks each test, so changing the environment stays in the test. */
START_TEST(test_x11_open_fails_cleanly_without_a_server)
{
    const display_ops *ops = display_find(1);
    const display_variable *v = &x11_failures[_i];
    rl_error err;
    if (!ops)
        return;
    if (v->value)
        setenv("DISPLAY", v->value, 1);
    else
        unsetenv("DISPLAY");
    ck_assert_msg(ops->open(64, 48, "t", &err) == NULL, "x11 open with DISPLAY='%s'",
                  v->value ? v->value : "(unset)");
    ck_assert_str_eq(err.message, v->message);
}
END_TEST

/* A driver SDL does not have fails in SDL_VideoInit: the same path as a
 * machine without any video device, without depending on this machine. */
START_TEST(test_sdl_open_fails_cleanly_without_video)
{
    const display_ops *ops = display_find(2);
    const char *prefix = "cannot start SDL video: ";
    const char *suffix = " (is DISPLAY or WAYLAND_DISPLAY set?)";
    size_t length;
    rl_error err;
    if (!ops)
        return;
    setenv("SDL_VIDEODRIVER", "raylab-no-such-driver", 1);
    ck_assert_ptr_null(ops->open(64, 48, "t", &err));
    length = strlen(err.message);
    ck_assert_msg(strncmp(err.message, prefix, strlen(prefix)) == 0, "message '%s'", err.message);
    ck_assert_msg(length > strlen(suffix) && strcmp(err.message + length - strlen(suffix), suffix) == 0,
                  "message '%s'", err.message);
}
END_TEST

/* ---- the wrappers dispatch through the display's own ops ---- */

typedef struct recording_display {
    display base;
    char calls[256];
} recording_display;

static void record(display *d, const char *format, int a, int b)
{
    recording_display *r = (recording_display *)d;
    size_t used = strlen(r->calls);
    snprintf(r->calls + used, sizeof r->calls - used, format, a, b);
}

static display *recording_open(int width, int height, const char *title, rl_error *err)
{
    recording_display *r = calloc(1, sizeof *r);
    (void)err;
    r->base.width = width;
    r->base.height = height;
    snprintf(r->calls, sizeof r->calls, "open %dx%d %s;", width, height, title);
    return &r->base;
}
static void recording_show_row(display *d, int y, const unsigned char *rgb) { record(d, "row %d %d;", y, rgb[0]); }
static void recording_finish(display *d, int wait) { record(d, "finish %d;", wait, 0); }
static void recording_sync(display *d) { record(d, "sync;", 0, 0); }
static void recording_close(display *d) { free(d); }

static const display_ops recording_ops = {
    9, "recording", "records calls", recording_open, recording_show_row, recording_finish, recording_close,
    recording_sync,
};

START_TEST(test_wrappers_dispatch)
{
    unsigned char row[6] = {17, 0, 0, 0, 0, 0};
    rl_error err;
    display *d = display_open(&recording_ops, 2, 3, "s.rl", &err);
    ck_assert_ptr_nonnull(d);
    ck_assert_ptr_eq(d->ops, &recording_ops);
    display_show_row(d, 1, row);
    display_sync(d);
    display_finish(d, 1);
    ck_assert_str_eq(((recording_display *)d)->calls, "open 2x3 s.rl;row 1 17;sync;finish 1;");
    display_close(d);
    /* A NULL display is no display. */
    display_show_row(NULL, 0, row);
    display_sync(NULL);
    display_finish(NULL, 1);
    display_close(NULL);
}
END_TEST

START_TEST(test_open_without_a_mode)
{
    rl_error err;
    ck_assert_ptr_null(display_open(NULL, 64, 48, "t", &err));
    ck_assert_str_eq(err.message, "no display mode given");
}
END_TEST

static const char *const titles[][2] = {
    {"scenes/demo1.rl", "RayLab: scenes/demo1.rl"},
    {"", "RayLab"},
    {NULL, "RayLab"},
};

START_TEST(test_window_title)
{
    char title[64];
    display_format_title(titles[_i][0], title, sizeof title);
    ck_assert_msg(strcmp(title, titles[_i][1]) == 0, "title for '%s' is '%s'",
                  titles[_i][0] ? titles[_i][0] : "(null)", title);
}
END_TEST

START_TEST(test_window_title_is_truncated_safely)
{
    char title[10];
    memset(title, 'x', sizeof title);
    display_format_title("a-very-long-scene-name.rl", title, sizeof title);
    ck_assert_str_eq(title, "RayLab: a");
}
END_TEST

Suite *suite_display(void)
{
    Suite *s = suite_create("display");
    TCase *registry = tcase_create("registry");
    TCase *modes = tcase_create("modes");
    tcase_add_test(registry, test_null_mode_is_always_there);
    tcase_add_loop_test(registry, test_unknown_mode_is_not_found, 0,
                        (int)(sizeof unknown_modes / sizeof unknown_modes[0]));
    tcase_add_loop_test(registry, test_known_mode_numbers_and_names, 0, KNOWN_MODE_COUNT);
    tcase_add_test(registry, test_mode_at_walks_the_built_modes_in_order);
    tcase_add_test(registry, test_list_text);
    tcase_add_test(registry, test_wrappers_dispatch);
    tcase_add_test(registry, test_open_without_a_mode);
    tcase_add_loop_test(registry, test_window_title, 0, (int)(sizeof titles / sizeof titles[0]));
    tcase_add_test(registry, test_window_title_is_truncated_safely);
    tcase_add_loop_test(modes, test_null_display_does_nothing, 0, 3);
    tcase_add_loop_test(modes, test_window_modes_refuse_bad_sizes, 0, 2 * BAD_SIZE_COUNT);
    tcase_add_loop_test(modes, test_x11_open_fails_cleanly_without_a_server, 0,
                        (int)(sizeof x11_failures / sizeof x11_failures[0]));
    tcase_add_test(modes, test_sdl_open_fails_cleanly_without_video);
    suite_add_tcase(s, registry);
    suite_add_tcase(s, modes);
    return s;
}

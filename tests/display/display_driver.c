/* Drives one display mode the way the renderer will, for the Xvfb tests
 * (docs/display.md): opens MODE at WIDTH x HEIGHT, shows the rows of a known
 * pattern one by one, then finishes and closes. It talks to the test on
 * stdout, one line per step, each written after the step is complete:
 *
 *   open              the window is open
 *   paused N          rows 0..N-1 are shown and synced; reads a line from
 *                     stdin before going on (--pause-after N)
 *   shown             every row is shown and synced
 *   finished          finish returned (with --wait: a key or a close)
 *
 * so a test can capture the window at each step without sleeping. With
 * --expect-dir it first writes the pictures the window should show at the
 * pause (partial.ppm: rows below N black) and at the end (full.ppm), as
 * binary PPMs with maxval 255, or as a screen of --levels R G B bits per
 * channel shows them once read back by xwd | xwdtopnm. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raylab/display.h"

typedef struct driver_options {
    int mode, width, height;
    int pause_after; /* -1: no pause */
    int wait_for_user;
    const char *title;
    const char *expect_dir;
    int levels[3]; /* bits per channel of the screen, for expected pictures */
} driver_options;

/* A pattern where neighbouring pixels and rows all differ, and every bit
 * of every channel is exercised. */
static void pattern_pixel(int x, int y, unsigned char rgb[3])
{
    rgb[0] = (unsigned char)((x * 4 + y) & 255);
    rgb[1] = (unsigned char)((y * 5 + x * 3) & 255);
    rgb[2] = (unsigned char)(((x ^ y) * 7 + 16) & 255);
}

/* What a channel of `bits` bits shows for an 8-bit level, read back: the
 * display rounds to the nearest of 2^bits levels (x11.c), xwdtopnm scales
 * back to 0..255 by truncation (measured: 5-bit 4 reads back as 32). */
static unsigned char screen_level(unsigned char level, int bits)
{
    unsigned max = (1u << bits) - 1u;
    unsigned stored = ((unsigned)level * max + 127u) / 255u;
    return (unsigned char)(stored * 255u / max);
}

static void pattern_row(const driver_options *o, int y, unsigned char *row)
{
    int x;
    for (x = 0; x < o->width; x++)
        pattern_pixel(x, y, row + 3 * x);
}

static int write_expected(const driver_options *o, const char *name, int rows_shown)
{
    char path[4096];
    unsigned char *row = malloc((size_t)o->width * 3);
    FILE *file;
    int x, y, c;
    snprintf(path, sizeof path, "%s/%s", o->expect_dir, name);
    file = fopen(path, "wb");
    if (!file || !row) {
        fprintf(stderr, "display_driver: cannot write %s\n", path);
        if (file)
            fclose(file);
        free(row);
        return -1;
    }
    fprintf(file, "P6\n%d %d\n255\n", o->width, o->height);
    for (y = 0; y < o->height; y++) {
        pattern_row(o, y, row);
        for (x = 0; x < o->width * 3; x++) {
            c = x % 3;
            row[x] = y < rows_shown ? screen_level(row[x], o->levels[c]) : 0;
        }
        fwrite(row, 1, (size_t)o->width * 3, file);
    }
    free(row);
    return fclose(file) == 0 ? 0 : -1;
}

static void say(const char *line, int number)
{
    if (number >= 0)
        printf("%s %d\n", line, number);
    else
        printf("%s\n", line);
    fflush(stdout);
}

static void wait_for_go_ahead(void)
{
    char line[64];
    if (!fgets(line, sizeof line, stdin))
        clearerr(stdin);
}

static int run_display(const driver_options *o)
{
    const display_ops *ops = display_find(o->mode);
    rl_error err;
    display *d;
    unsigned char *row;
    int y;
    if (!ops) {
        /* What the renderer will say for a mode that is not there. */
        display_unavailable_message(o->mode, err.message, sizeof err.message);
        err.loc = srcloc_make(NULL, 0, 0);
        rl_error_print(&err, stderr);
        return 2;
    }
    row = malloc((size_t)o->width * 3);
    d = display_open(ops, o->width, o->height, o->title, &err);
    if (!d || !row) {
        if (!d)
            rl_error_print(&err, stderr);
        free(row);
        display_close(d);
        return 2;
    }
    say("open", -1);
    for (y = 0; y < o->height; y++) {
        if (y == o->pause_after) {
            display_sync(d);
            say("paused", y);
            wait_for_go_ahead();
        }
        pattern_row(o, y, row);
        display_show_row(d, y, row);
    }
    display_sync(d);
    say("shown", -1);
    display_finish(d, o->wait_for_user);
    say("finished", -1);
    display_close(d);
    free(row);
    return 0;
}

static int usage(void)
{
    fputs("usage: display_driver [--title NAME] [--pause-after N] [--expect-dir DIR]\n"
          "                      [--levels R G B] [--no-wait] MODE WIDTH HEIGHT\n"
          "       display_driver --list\n",
          stderr);
    return 64;
}

/* Parses the options; returns the index of the first positional argument,
 * or -1 on a usage error. */
static int parse_options(int argc, char **argv, driver_options *o)
{
    int i;
    for (i = 1; i < argc && strncmp(argv[i], "--", 2) == 0; i++) {
        if (strcmp(argv[i], "--no-wait") == 0)
            o->wait_for_user = 0;
        else if (strcmp(argv[i], "--title") == 0 && i + 1 < argc)
            o->title = argv[++i];
        else if (strcmp(argv[i], "--pause-after") == 0 && i + 1 < argc)
            o->pause_after = atoi(argv[++i]);
        else if (strcmp(argv[i], "--expect-dir") == 0 && i + 1 < argc)
            o->expect_dir = argv[++i];
        else if (strcmp(argv[i], "--levels") == 0 && i + 3 < argc) {
            o->levels[0] = atoi(argv[++i]);
            o->levels[1] = atoi(argv[++i]);
            o->levels[2] = atoi(argv[++i]);
        } else
            return -1;
    }
    return i;
}

int main(int argc, char **argv)
{
    driver_options o = {0, 0, 0, -1, 1, "display test", NULL, {8, 8, 8}};
    int first;
    if (argc == 2 && strcmp(argv[1], "--list") == 0) {
        display_list(stdout);
        return 0;
    }
    first = parse_options(argc, argv, &o);
    if (first < 0 || argc - first != 3)
        return usage();
    o.mode = atoi(argv[first]);
    o.width = atoi(argv[first + 1]);
    o.height = atoi(argv[first + 2]);
    if (o.width < 1 || o.height < 1 || o.levels[0] < 1 || o.levels[0] > 8 || o.levels[1] < 1 ||
        o.levels[1] > 8 || o.levels[2] < 1 || o.levels[2] > 8)
        return usage();
    if (o.expect_dir) {
        int partial_rows = o.pause_after >= 0 ? o.pause_after : o.height;
        if (write_expected(&o, "partial.ppm", partial_rows) != 0 ||
            write_expected(&o, "full.ppm", o.height) != 0)
            return 1;
    }
    return run_display(&o);
}

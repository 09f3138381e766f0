/* The platform layer for any hosted ISO C99 implementation (platform.h):
 * what C99 alone can do, and what it cannot, said where it matters. */
#include "platform/platform.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "platform/temp_name.h"
#include "raylab/options.h"

const char *platform_name(void) { return "iso"; }

/* C99 has no wall clock finer than time()'s second; the processor time of
 * a single-threaded render tracks its wall time closely enough for a
 * progress line. */
double platform_seconds(void) { return platform_cpu_seconds(); }

void platform_tune_memory(void) {} /* ISO C has no say in how malloc keeps memory */

/* C99's only processor clock; where clock_t is a 32-bit count of
 * microseconds it wraps after 72 minutes. */
double platform_cpu_seconds(void)
{
    clock_t used = clock();
    return used == (clock_t)-1 ? 0.0 : (double)used / CLOCKS_PER_SEC;
}

/* errno values C99 lacks (it has EDOM, ERANGE and EILSEQ), where the
 * system has them. */
static void set_errno_no_memory(void)
{
#ifdef ENOMEM
    errno = ENOMEM;
#endif
}

/* C99 cannot ask; without a terminal there is no progress line by default
 * (--progress still forces it) and no wait for a key. */
int platform_stderr_is_terminal(void) { return 0; }

/* getenv is C99's; a terminal's own width is not. */
int platform_stderr_columns(void)
{
    const char *text = getenv("COLUMNS");
    long columns = text ? strtol(text, NULL, 10) : 0;
    return columns > 0 && columns < 100000 ? (int)columns : 80;
}

/* What cannot be opened exists unless the system says there is no such
 * file (ENOENT is not C99's, but every hosted errno.h we know has it). */
int platform_path_exists(const char *path)
{
    FILE *file = fopen(path, "rb");
    if (file) {
        fclose(file);
        return 1;
    }
#ifdef ENOENT
    return errno != ENOENT;
#else
    return 0;
#endif
}

/* C99 cannot tell a directory from a file; writing over one then fails at
 * the final rename, with the system's message. */
int platform_is_directory(const char *path)
{
    (void)path;
    return 0;
}

/* The size from seeking to the end: a pipe or terminal cannot seek (so it
 * is taken for not a regular file), and a file too large for ftell's long
 * is refused rather than misread. (C99 does not promise SEEK_END on binary
 * streams; hosted systems with files provide it.) */
int platform_regular_file_size(FILE *file, unsigned long long *size)
{
    long end;
    if (fseek(file, 0, SEEK_END) != 0)
        return 1;
    end = ftell(file);
    if (end < 0 || fseek(file, 0, SEEK_SET) != 0)
        return -1;
    *size = (unsigned long long)end;
    return 0;
}

/* ---- what a path names ----
 * C99 cannot tell one kind of file from another: whatever exists is taken
 * for a regular file (written through a temporary file and a rename, as
 * before), and links are not followed. */
int platform_file_kind_of(const char *path, platform_file_kind *kind)
{
    *kind = platform_path_exists(path) ? PLATFORM_FILE_REGULAR : PLATFORM_FILE_NONE;
    return 0;
}

static char *copy_text(const char *text)
{
    char *copy = malloc(strlen(text) + 1);
    if (!copy) {
        set_errno_no_memory();
        return NULL;
    }
    strcpy(copy, text);
    return copy;
}

char *platform_follow_links(const char *path) { return copy_text(path); }

/* Only the spelling: "./scene.rl" and "scene.rl" are not seen as one. */
int platform_same_file(const char *a, const char *b) { return strcmp(a, b) == 0 && platform_path_exists(a); }

int platform_same_file_as_stdin(const char *path)
{
    (void)path;
    return 0;
}

/* An existing file must open for update; a new one is created and
 * removed again. */
int platform_check_writable(const char *path)
{
    FILE *file;
    if (platform_path_exists(path)) {
        file = fopen(path, "r+b");
        if (!file)
            return -1;
        fclose(file);
        return 0;
    }
    file = fopen(path, "wb");
    if (!file)
        return -1;
    fclose(file);
    remove(path);
    return 0;
}

/* Never called: nothing is a stream here. */
FILE *platform_open_stream(const char *path) { return fopen(path, "wb"); }

/* ---- temporary files that become the output ----
 * C99 has no exclusive create (C11's "x" mode), no locks and no way to
 * list a folder: names are numbered from 000000, a name is taken when no
 * file opens under it, and the sweep removes, from 000000 on, each name
 * that exists until one does not, except this process's own. Two programs
 * choosing at the same moment could pick the same name; RayLab runs
 * writing one target at once are not expected (docs/portability.md). */
#define ISO_NAME_LIMIT 255

struct platform_temp {
    FILE *file;
    char *target, *name;
    platform_temp *next_live;
};

static platform_temp *live_temps;

static int is_live(const char *name)
{
    const platform_temp *t;
    for (t = live_temps; t; t = t->next_live)
        if (strcmp(t->name, name) == 0)
            return 1;
    return 0;
}

static char *numbered_name(const char *target, unsigned long number)
{
    char suffix[TEMP_NAME_SUFFIX_LENGTH + 1];
    char *name;
    temp_name_make_suffix(number, suffix);
    name = temp_name_template(target, suffix, ISO_NAME_LIMIT, TEMP_NAME_SUFFIX_LENGTH);
    if (!name)
        set_errno_no_memory();
    return name;
}

static void sweep_debris(const char *target)
{
    unsigned long number;
    for (number = 0; number < 10000; number++) {
        char *name = numbered_name(target, number);
        int exists = name && platform_path_exists(name);
        if (exists && !is_live(name))
            remove(name);
        free(name);
        if (!exists)
            return;
    }
}

static void temp_free(platform_temp *temp)
{
    platform_temp **p;
    for (p = &live_temps; *p; p = &(*p)->next_live)
        if (*p == temp) {
            *p = temp->next_live;
            break;
        }
    if (temp->file)
        fclose(temp->file);
    free(temp->target);
    free(temp->name);
    free(temp);
}

platform_temp *platform_temp_create(const char *target)
{
    platform_temp *temp = calloc(1, sizeof *temp);
    unsigned long number;
    int saved;
    if (!temp || !(temp->target = copy_text(target))) {
        free(temp);
        set_errno_no_memory();
        return NULL;
    }
    sweep_debris(target);
    for (number = 0; number < 10000; number++) {
        free(temp->name);
        temp->name = numbered_name(target, number);
        if (!temp->name)
            break;
        if (platform_path_exists(temp->name))
            continue;
        temp->file = fopen(temp->name, "w+b");
        if (!temp->file)
            break;
        temp->next_live = live_temps;
        live_temps = temp;
        return temp;
    }
    saved = errno;
    temp_free(temp);
    errno = saved;
    return NULL;
}

FILE *platform_temp_file(platform_temp *temp) { return temp->file; }

const char *platform_temp_name(const platform_temp *temp) { return temp->name; }

int platform_temp_publish(platform_temp *temp)
{
    int status = platform_sync_file(temp->file);
    int closed = fclose(temp->file);
    int saved;
    temp->file = NULL;
    if (status != 0 || closed != 0 || rename(temp->name, temp->target) != 0) {
        saved = errno;
        remove(temp->name);
        temp_free(temp);
        errno = saved;
        return -1;
    }
    temp_free(temp);
    return 0;
}

void platform_temp_discard(platform_temp *temp)
{
    if (!temp)
        return;
    if (temp->file)
        fclose(temp->file);
    temp->file = NULL;
    remove(temp->name);
    temp_free(temp);
}

/* C99 can only hand the bytes to the system. */
int platform_sync_file(FILE *file) { return fflush(file) == 0 ? 0 : -1; }

/* ---- stopping ----
 * A C99 signal handler may only assign a volatile sig_atomic_t, call
 * signal for its own signal, and call _Exit or abort (7.14.1.1): so it
 * re-arms itself (the disposition may have been reset to SIG_DFL), says
 * nothing at once, and the second signal exits without removing the
 * temporary file (the next run does). C99 has SIGINT and SIGTERM, not
 * SIGHUP. */
static volatile sig_atomic_t interrupt_count;
static volatile sig_atomic_t interrupt_terminated;

static void on_interrupt(int signal_number)
{
    signal(signal_number, on_interrupt);
    if (interrupt_count == 0)
        interrupt_terminated = signal_number == SIGTERM;
    if (interrupt_count < 2)
        interrupt_count++;
    if (interrupt_count >= 2)
        _Exit(interrupt_terminated ? EXIT_RAYLAB_TERMINATED : EXIT_RAYLAB_INTERRUPTED);
}

void platform_interrupt_install(void)
{
    signal(SIGINT, on_interrupt);
    signal(SIGTERM, on_interrupt);
}

int platform_interrupt_count(void) { return (int)interrupt_count; }

int platform_interrupt_status(void) { return interrupt_terminated ? EXIT_RAYLAB_TERMINATED : EXIT_RAYLAB_INTERRUPTED; }

const char *platform_interrupt_name(void) { return interrupt_terminated ? "SIGTERM" : "SIGINT"; }

void platform_interrupt_set_notice(int mode) { (void)mode; }

int platform_raise(platform_signal which)
{
    if (which == PLATFORM_SIGNAL_INT)
        return raise(SIGINT);
    if (which == PLATFORM_SIGNAL_TERM)
        return raise(SIGTERM);
    return -1;
}

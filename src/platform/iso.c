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

/* C99 has no exclusive create (C11's "x" mode): a name is taken when no
 * file opens under it. Two programs choosing at the same moment could pick
 * the same name; RayLab runs writing one target at once are not expected. */
FILE *platform_create_temp_beside(const char *target, char **temp_path)
{
    unsigned attempt;
    *temp_path = NULL;
    for (attempt = 0; attempt < 10000; attempt++) {
        char suffix[8];
        char *name;
        FILE *file;
        sprintf(suffix, "%04u", attempt);
        name = temp_name_template(target, suffix);
        if (!name) {
            set_errno_no_memory();
            return NULL;
        }
        file = fopen(name, "rb");
        if (file) {
            fclose(file);
            free(name);
            continue;
        }
        file = fopen(name, "w+b");
        if (!file) {
            int saved = errno;
            free(name);
            errno = saved;
            return NULL;
        }
        *temp_path = name;
        return file;
    }
#ifdef EEXIST
    errno = EEXIST;
#endif
    return NULL;
}

/* C99 can only hand the bytes to the system. */
int platform_sync_file(FILE *file) { return fflush(file) == 0 ? 0 : -1; }

/* ---- ctrl-c ----
 * A C99 signal handler may only assign a volatile sig_atomic_t, call
 * signal for its own signal, and call _Exit or abort (7.14.1.1): so it
 * re-arms itself (the disposition may have been reset to SIG_DFL) and the
 * second ctrl-c exits without removing the temporary file. */
static volatile sig_atomic_t interrupt_count;

static void on_interrupt(int signal_number)
{
    signal(signal_number, on_interrupt);
    if (interrupt_count < 2)
        interrupt_count++;
    if (interrupt_count >= 2)
        _Exit(EXIT_RAYLAB_INTERRUPTED);
}

void platform_interrupt_install(void)
{
    signal(SIGINT, on_interrupt);
    signal(SIGTERM, on_interrupt); /* stops a render as ctrl-c does */
}

int platform_interrupt_count(void) { return (int)interrupt_count; }

void platform_interrupt_set_temp(const char *path) { (void)path; }

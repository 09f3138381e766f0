/* The platform layer on POSIX.1-2008 systems (platform.h). */
#define _POSIX_C_SOURCE 200809L

#include "platform/platform.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "platform/temp_name.h"
#include "raylab/options.h"

const char *platform_name(void) { return "posix"; }

double platform_seconds(void)
{
    struct timespec now;
    if (clock_gettime(CLOCK_MONOTONIC, &now) != 0)
        return (double)time(NULL);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

/* clock() would wrap after 72 minutes where clock_t is a 32-bit long. */
double platform_cpu_seconds(void)
{
    struct timespec used;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &used) != 0)
        return (double)clock() / CLOCKS_PER_SEC;
    return (double)used.tv_sec + 1e-9 * (double)used.tv_nsec;
}

int platform_stderr_is_terminal(void) { return isatty(STDERR_FILENO); }

int platform_path_exists(const char *path) { return access(path, F_OK) == 0 || errno != ENOENT; }

int platform_is_directory(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 && S_ISDIR(info.st_mode);
}

int platform_regular_file_size(FILE *file, unsigned long long *size)
{
    struct stat info;
    if (fstat(fileno(file), &info) != 0)
        return -1;
    if (!S_ISREG(info.st_mode))
        return 1;
    *size = (unsigned long long)info.st_size;
    return 0;
}

FILE *platform_create_temp_beside(const char *target, char **temp_path)
{
    char *name = temp_name_template(target, "XXXXXX");
    mode_t mask;
    FILE *file;
    int fd, saved;
    *temp_path = NULL;
    if (!name) {
        errno = ENOMEM;
        return NULL;
    }
    fd = mkstemp(name);
    if (fd < 0) {
        saved = errno;
        free(name);
        errno = saved;
        return NULL;
    }
    /* mkstemp makes the file private (0600); give it the usual mode. */
    mask = umask(0);
    umask(mask);
    (void)fchmod(fd, (mode_t)(0666 & ~mask)); /* failing only narrows who may read it */
    file = fdopen(fd, "w+b");
    if (!file) {
        saved = errno;
        close(fd);
        remove(name);
        free(name);
        errno = saved;
        return NULL;
    }
    *temp_path = name;
    return file;
}

int platform_sync_file(FILE *file)
{
    if (fflush(file) != 0)
        return -1;
    return fsync(fileno(file));
}

/* ---- ctrl-c ---- only async-signal-safe calls in the handler. */
static volatile sig_atomic_t interrupt_count;
static char interrupt_temp_path[4096];

static void on_interrupt(int signal_number)
{
    (void)signal_number;
    interrupt_count++;
    if (interrupt_count >= 2) {
        if (interrupt_temp_path[0])
            unlink(interrupt_temp_path);
        _exit(EXIT_RAYLAB_INTERRUPTED);
    }
}

void platform_interrupt_install(void)
{
    struct sigaction action;
    memset(&action, 0, sizeof action);
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, NULL);
    /* SIGTERM and SIGHUP stop a render as ctrl-c does. */
    sigaction(SIGTERM, &action, NULL);
    sigaction(SIGHUP, &action, NULL);
}

int platform_interrupt_count(void) { return (int)interrupt_count; }

void platform_interrupt_set_temp(const char *path)
{
    /* A path too long to copy is not removed by a second ctrl-c; the
     * temporary file then stays beside the target. */
    if (path && strlen(path) < sizeof interrupt_temp_path)
        memcpy(interrupt_temp_path, path, strlen(path) + 1);
    else
        interrupt_temp_path[0] = '\0';
}

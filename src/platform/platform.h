/* The platform layer (docs/portability.md): the few things RayLab needs
 * that ISO C99 does not give. Everything else under src/ is plain C99 and
 * includes only the standard headers.
 *
 * posix.c implements this with POSIX.1-2008; iso.c is the fallback for any
 * hosted C99 implementation. CMake picks one (RAYLAB_PLATFORM). */
#ifndef RAYLAB_PLATFORM_PLATFORM_H
#define RAYLAB_PLATFORM_PLATFORM_H

#include <stdio.h>

/* The name of the implementation, "posix" or "iso", for --version. */
const char *platform_name(void);

/* Seconds on a clock that only moves forward, for progress and
 * statistics (never for anything a render's pixels depend on). */
double platform_seconds(void);

/* Processor seconds used by the program so far. */
double platform_cpu_seconds(void);

/* 1 when standard error is a terminal (the progress line and the key
 * wait of 3.2 only make sense there); the ISO fallback says 0. */
int platform_stderr_is_terminal(void);

/* 1 when something exists under path (even if it cannot be read), 0
 * when nothing does. */
int platform_path_exists(const char *path);

/* 1 when path names an existing directory; 0 otherwise or when the
 * platform cannot tell. */
int platform_is_directory(const char *path);

/* The size in bytes of a file just opened ("rb"), which must be a regular
 * file (the size bounds what an image header may promise); the stream is
 * left at its start. 0 on success; 1 when the file is not a regular file;
 * -1, with errno set, when the size cannot be found. */
int platform_regular_file_size(FILE *file, unsigned long long *size);

/* Creates a new, empty file for writing ("w+b") beside target, under a
 * name no other file has; *temp_path receives the name (malloc'd; the
 * caller frees it). Returns NULL with errno set on failure. */
FILE *platform_create_temp_beside(const char *target, char **temp_path);

/* Flushes the stream and asks the system to put it on stable storage
 * before the rename that publishes it. 0 on success. */
int platform_sync_file(FILE *file);

/* ---- ctrl-c (3.2) ----
 * The first SIGINT only counts; the render checks the count after each
 * row. The second exits at once with EXIT_RAYLAB_INTERRUPTED, removing the
 * file named
 * by platform_interrupt_set_temp (where the platform can do that safely
 * in a signal handler; the ISO fallback cannot, and leaves it). */
void platform_interrupt_install(void);
int platform_interrupt_count(void);
/* path is copied; NULL or "" means there is nothing to remove. */
void platform_interrupt_set_temp(const char *path);

#endif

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

/* Called once at the start of the program: keeps large blocks that are
 * freed for the allocations after them, instead of giving their pages back
 * to the system to be faulted in again (with glibc: mallopt; elsewhere
 * nothing). A scene's text, freed after parsing, then holds its hierarchy
 * (docs/performance.md, "Page faults"). */
void platform_tune_memory(void);

/* 1 when standard error is a terminal (the progress line and the key
 * wait of 3.2 only make sense there); the ISO fallback says 0. */
int platform_stderr_is_terminal(void);

/* How many columns a line on standard error may use without wrapping:
 * the terminal's width (asked each time: it may be resized), else the
 * COLUMNS environment variable, else 80. The ISO fallback cannot ask. */
int platform_stderr_columns(void);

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

/* ---- what a path names (docs/output.md, "The output, by kind") ---- */
typedef enum platform_file_kind {
    PLATFORM_FILE_NONE, /* nothing there yet: a new name */
    PLATFORM_FILE_REGULAR,
    PLATFORM_FILE_DIRECTORY,
    PLATFORM_FILE_CHARACTER_DEVICE,
    PLATFORM_FILE_FIFO,
    PLATFORM_FILE_SOCKET,
    PLATFORM_FILE_BLOCK_DEVICE,
    PLATFORM_FILE_OTHER
} platform_file_kind;

/* What path names, symbolic links followed (a dangling link is NONE:
 * writing through it creates its target). 0, or -1 with errno when it
 * cannot be told (a loop of links, a folder that cannot be searched). The
 * ISO fallback says REGULAR for whatever exists. */
int platform_file_kind_of(const char *path, platform_file_kind *kind);

/* The file that writing through path must replace: path with the symbolic
 * links of its last component followed, however many (malloc'd; a copy of
 * path when it is not a link). NULL with errno (ELOOP past 40 links). */
char *platform_follow_links(const char *path);

/* 1 when a and b name the same existing file (the same device and inode:
 * hard links, symbolic links and spellings such as ./x all match), else 0.
 * The ISO fallback compares the spellings. */
int platform_same_file(const char *a, const char *b);
/* The same test against whatever standard input reads from. */
int platform_same_file_as_stdin(const char *path);

/* 0 when the file at path could be replaced (its folder takes new files)
 * or, when it does not exist, created; -1 with errno when not. */
int platform_check_writable(const char *path);

/* Opens an existing character device, FIFO or socket for writing, to be
 * written to directly (a socket is connected to, as a stream). Waits, like
 * any writer, until a FIFO has a reader. NULL with errno. */
FILE *platform_open_stream(const char *path);

/* ---- temporary files that become the output ----
 * A new, empty file ("w+b") beside target, in its folder, so that putting
 * it in place is one atomic rename. On Linux it has no name until then
 * (O_TMPFILE), so nothing of it outlives a killed process. Elsewhere, or
 * where the file system lacks O_TMPFILE, or when the environment sets
 * RAYLAB_NAMED_TEMP (the tests), it is named ".<name>.raylab-XXXXXX" and
 * locked while this process lives: creating one first removes every such
 * file beside the same target that no process holds locked, the debris of
 * a killed run (docs/output.md). */
typedef struct platform_temp platform_temp;

/* NULL with errno on failure. */
platform_temp *platform_temp_create(const char *target);
FILE *platform_temp_file(platform_temp *temp);
/* The temporary file's name, "" while it has none (O_TMPFILE). */
const char *platform_temp_name(const platform_temp *temp);
/* Flushes it to stable storage, gives it the usual mode (0666 less the
 * umask), puts it in place of its target in one step and frees temp. 0, or
 * -1 with errno: the temporary file is then removed, the target untouched. */
int platform_temp_publish(platform_temp *temp);
/* Closes and removes it (NULL is allowed); the target is untouched. */
void platform_temp_discard(platform_temp *temp);

/* Flushes the stream and asks the system to put it on stable storage. 0
 * on success. */
int platform_sync_file(FILE *file);

/* ---- stopping: ctrl-c (3.2), SIGTERM and SIGHUP ----
 * The first of SIGINT, SIGTERM and SIGHUP only counts (and, where the
 * platform can, says at once on stderr that the render stops after this
 * row); the render polls the count after each row. A second signal of any
 * of the three exits at once, with the first one's status, removing a
 * named temporary file (where a signal handler may: the ISO fallback
 * leaves it for the next run). */
void platform_interrupt_install(void);
int platform_interrupt_count(void);
/* 128 + the first signal's number: 130 for SIGINT (also when none came),
 * 143 for SIGTERM, 129 for SIGHUP. */
int platform_interrupt_status(void);
/* "SIGINT", "SIGTERM" or "SIGHUP": the first signal (SIGINT when none). */
const char *platform_interrupt_name(void);
/* What the first signal prints at once: 0 nothing, 1 a line, 2 a line
 * after a newline (a progress line is showing). Default 1. */
void platform_interrupt_set_notice(int mode);

/* The test hook of --interrupt-after: sends this process the signal. */
typedef enum platform_signal {
    PLATFORM_SIGNAL_INT,
    PLATFORM_SIGNAL_TERM,
    PLATFORM_SIGNAL_HUP,
    PLATFORM_SIGNAL_KILL
} platform_signal;
/* 0, or -1 when this platform has no such signal (ISO C: SIGHUP, SIGKILL). */
int platform_raise(platform_signal which);

#endif

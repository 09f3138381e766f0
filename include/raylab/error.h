/* Errors are values: a function that can fail returns non-zero and fills an
 * rl_error with where it happened and a sentence saying what is wrong. */
#ifndef RAYLAB_ERROR_H
#define RAYLAB_ERROR_H

#include <stdio.h>

/* A place in a scene file. line 0 means "the whole file" (or no file). */
typedef struct srcloc {
    const char *file;
    int line;
    int column;
} srcloc;

#define RL_MESSAGE_MAX 640

typedef struct rl_error {
    srcloc loc;
    char message[RL_MESSAGE_MAX];
} rl_error;

#if defined(__GNUC__)
#define RL_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define RL_PRINTF(f, a)
#endif

static inline srcloc srcloc_make(const char *file, int line, int column)
{
    srcloc l;
    l.file = file;
    l.line = line;
    l.column = column;
    return l;
}

/* A location naming only a file (image readers, whole-scene checks). */
static inline srcloc srcloc_file(const char *file) { return srcloc_make(file, 0, 0); }

void rl_error_set(rl_error *err, srcloc loc, const char *format, ...) RL_PRINTF(3, 4);

/* Prints "file:line:column: error: message" (or "file: error: message" when
 * the location has no line) and a newline. */
void rl_error_print(const rl_error *err, FILE *out);

/* Formats a location as the prefix used in messages ("scene.rl:3:7"). */
void srcloc_format(srcloc loc, char *buffer, size_t size);

/* Warnings do not stop anything; they go to a sink the caller chooses. */
typedef struct rl_diagnostics {
    void (*warning)(void *user, srcloc loc, const char *message);
    void *user;
    int warning_count;
} rl_diagnostics;

void rl_warn(rl_diagnostics *diag, srcloc loc, const char *format, ...) RL_PRINTF(3, 4);

/* A sink that prints "file:line:column: warning: message" to stderr. */
void rl_diagnostics_print_to_stderr(void *user, srcloc loc, const char *message);

#endif

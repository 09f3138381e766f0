#include "raylab/error.h"

#include <stdarg.h>
#include <string.h>

void srcloc_format(srcloc loc, char *buffer, size_t size)
{
    const char *file = loc.file ? loc.file : "raylab";
    if (loc.line > 0)
        snprintf(buffer, size, "%s:%d:%d", file, loc.line, loc.column);
    else
        snprintf(buffer, size, "%s", file);
}

void rl_error_set(rl_error *err, srcloc loc, const char *format, ...)
{
    va_list args;
    if (!err)
        return;
    err->loc = loc;
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
}

void rl_error_print(const rl_error *err, FILE *out)
{
    char where[1024];
    srcloc_format(err->loc, where, sizeof where);
    fprintf(out, "%s: error: %s\n", where, err->message);
}

void rl_warn(rl_diagnostics *diag, srcloc loc, const char *format, ...)
{
    char message[RL_MESSAGE_MAX];
    va_list args;
    if (!diag)
        return;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    diag->warning_count++;
    if (diag->warning)
        diag->warning(diag->user, loc, message);
}

void rl_diagnostics_print_to_stderr(void *user, srcloc loc, const char *message)
{
    char where[1024];
    (void)user;
    srcloc_format(loc, where, sizeof where);
    fprintf(stderr, "%s: warning: %s\n", where, message);
}

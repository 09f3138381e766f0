/* Nothing lost (issue 6): an image is written under a temporary name in the
 * target's directory and renamed over the target only once it is complete
 * (or holds every row finished before an interrupt). rename() within one
 * directory is atomic, so readers see the old image or the new, never half. */
#include "app/app.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/grow.h"

/* "dir/name.tga" -> "dir/.name.tga.raylab-XXXXXX" */
static char *temp_template(const char *target)
{
    const char *slash = strrchr(target, '/');
    size_t dir_length = slash ? (size_t)(slash - target) + 1 : 0;
    const char *base = target + dir_length;
    size_t n = strlen(target) + 32;
    char *t = malloc(n);
    if (!t)
        return NULL;
    snprintf(t, n, "%.*s.%s.raylab-XXXXXX", (int)dir_length, target, base);
    return t;
}

static int fail_target(rl_error *err, const char *target, const char *what)
{
    rl_error_set(err, srcloc_file(target), "%s: %s", what, strerror(errno));
    return -1;
}

int output_open(output_file *o, const char *target, image_format format, int width, int height,
                char *temp_path_out, size_t temp_path_size, rl_error *err)
{
    struct stat st;
    mode_t mask;
    int fd;
    memset(o, 0, sizeof *o);
    if (stat(target, &st) == 0 && S_ISDIR(st.st_mode)) {
        rl_error_set(err, srcloc_file(target), "the output is a directory");
        return -1;
    }
    o->target = rl_strdup(target);
    o->temp = temp_template(target);
    if (!o->target || !o->temp) {
        output_discard(o);
        rl_error_set(err, srcloc_file(target), "out of memory");
        return -1;
    }
    fd = mkstemp(o->temp);
    if (fd < 0) {
        free(o->temp);
        o->temp = NULL;
        output_discard(o);
        return fail_target(err, target, "cannot create the output file");
    }
    if (temp_path_out && strlen(o->temp) < temp_path_size)
        memcpy(temp_path_out, o->temp, strlen(o->temp) + 1);
    /* mkstemp makes the file private; give it the usual mode. */
    mask = umask(0);
    umask(mask);
    fchmod(fd, (mode_t)(0666 & ~mask));
    o->file = fdopen(fd, "w+b");
    if (!o->file) {
        close(fd);
        output_discard(o);
        return fail_target(err, target, "cannot create the output file");
    }
    o->writer = image_writer_begin(format, image_sink_file(o->file), width, height, err);
    if (!o->writer) {
        err->loc = srcloc_file(target);
        output_discard(o);
        return -1;
    }
    return 0;
}

int output_write_row(output_file *o, const unsigned char *rgb, rl_error *err)
{
    if (image_writer_write_row(o->writer, rgb, err) != 0) {
        err->loc = srcloc_file(o->target);
        return -1;
    }
    return 0;
}

int output_commit(output_file *o, int rows, rl_error *err)
{
    int status = image_writer_end(o->writer, rows, err);
    o->writer = NULL;
    if (status != 0) {
        err->loc = srcloc_file(o->target);
        output_discard(o);
        return -1;
    }
    if (fflush(o->file) != 0 || fsync(fileno(o->file)) != 0) {
        fail_target(err, o->target, "cannot write the output file");
        output_discard(o);
        return -1;
    }
    if (fclose(o->file) != 0) {
        o->file = NULL;
        fail_target(err, o->target, "cannot write the output file");
        output_discard(o);
        return -1;
    }
    o->file = NULL;
    if (rename(o->temp, o->target) != 0) {
        fail_target(err, o->target, "cannot put the finished image in place");
        output_discard(o);
        return -1;
    }
    free(o->temp);
    o->temp = NULL;
    output_discard(o);
    return 0;
}

void output_discard(output_file *o)
{
    if (o->writer)
        image_writer_abort(o->writer);
    if (o->file)
        fclose(o->file);
    if (o->temp)
        remove(o->temp);
    free(o->temp);
    free(o->target);
    memset(o, 0, sizeof *o);
}

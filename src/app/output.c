/* Nothing lost (issue 6): an image is written under a temporary name in the
 * target's directory and renamed over the target only once it is complete
 * (or holds every row finished before an interrupt). rename() within one
 * directory is atomic, so readers see the old image or the new, never half. */
#include "app/app.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "platform/platform.h"

static int fail_target(rl_error *err, const char *target, const char *what)
{
    rl_error_set(err, srcloc_file(target), "%s: %s", what, strerror(errno));
    return -1;
}

int output_open(output_file *o, const char *target, image_format format, int width, int height, rl_error *err)
{
    memset(o, 0, sizeof *o);
    if (platform_is_directory(target)) {
        rl_error_set(err, srcloc_file(target), "the output is a directory");
        return -1;
    }
    o->target = target;
    o->file = platform_create_temp_beside(target, &o->temp);
    if (!o->file) {
        fail_target(err, target, "cannot create the output file");
        output_discard(o);
        return -1;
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
    if (platform_sync_file(o->file) != 0) {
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
    memset(o, 0, sizeof *o);
}

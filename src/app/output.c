/* Nothing lost (docs/output.md, "The output, by kind"): a regular file, a
 * new name or a symbolic link's target is written under a temporary name
 * in its folder and renamed over it only once the image is complete (or
 * holds every row finished before an interrupt); rename() within one
 * folder is atomic, so readers see the old image or the new, never half.
 * A character device, FIFO, socket or standard output is written to
 * directly, as the rows come. Anything else is refused before any work. */
#include "app/app.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "platform/platform.h"
#include "raylab/options.h"

const char *output_name(const char *target) { return strcmp(target, "-") == 0 ? "standard output" : target; }

static int fail_target(rl_error *err, const char *target, const char *what)
{
    rl_error_set(err, srcloc_file(output_name(target)), "%s: %s", what, strerror(errno));
    return -1;
}

static const char *stream_kind_name(platform_file_kind kind)
{
    switch (kind) {
    case PLATFORM_FILE_CHARACTER_DEVICE:
        return "a character device";
    case PLATFORM_FILE_FIFO:
        return "a FIFO";
    case PLATFORM_FILE_SOCKET:
        return "a socket";
    default:
        return NULL;
    }
}

/* What target names, refusing what cannot be written: what says what it
 * is for ("the output", "the statistics file"). */
static int destination_kind(const char *target, const char *what, platform_file_kind *kind, rl_error *err)
{
    if (platform_file_kind_of(target, kind) != 0) {
        rl_error_set(err, srcloc_file(target), "cannot use %s: %s", what, strerror(errno));
        return -1;
    }
    switch (*kind) {
    case PLATFORM_FILE_DIRECTORY:
        rl_error_set(err, srcloc_file(target), "%s is a directory", what);
        return -1;
    case PLATFORM_FILE_BLOCK_DEVICE:
        rl_error_set(err, srcloc_file(target),
                     "%s is a block device: RayLab writes to files, character devices, FIFOs and sockets", what);
        return -1;
    case PLATFORM_FILE_OTHER:
        rl_error_set(err, srcloc_file(target), "%s is neither a file nor something RayLab can stream to", what);
        return -1;
    default:
        return 0;
    }
}

int output_destination_check(const char *target, const char *what, int resume, rl_error *err, int *status)
{
    platform_file_kind kind;
    char *replaced;
    int writable, saved;
    *status = EXIT_RAYLAB_USAGE;
    if (strcmp(target, "-") == 0) {
        if (!resume)
            return 0;
        rl_error_set(err, srcloc_file("raylab"), "-c cannot continue standard output (-o-): it continues a file");
        return -1;
    }
    *status = EXIT_RAYLAB_ERROR;
    if (destination_kind(target, what, &kind, err) != 0)
        return -1;
    if (stream_kind_name(kind)) {
        if (!resume)
            return 0;
        rl_error_set(err, srcloc_file(target), "-c continues a file, and %s is %s", what, stream_kind_name(kind));
        *status = EXIT_RAYLAB_USAGE;
        return -1;
    }
    replaced = platform_follow_links(target);
    writable = replaced ? platform_check_writable(replaced) : -1;
    saved = errno;
    free(replaced);
    if (writable != 0) {
        rl_error_set(err, srcloc_file(target), "cannot create %s%s: %s", what,
                     strcmp(what, "the output") == 0 ? " file" : "", strerror(saved));
        return -1;
    }
    return 0;
}

int output_destination_open(output_destination *d, const char *target, rl_error *err)
{
    platform_file_kind kind;
    memset(d, 0, sizeof *d);
    d->target = target;
    if (strcmp(target, "-") == 0) {
        d->file = stdout;
        d->stream = 1;
        return 0;
    }
    if (destination_kind(target, "the output", &kind, err) != 0)
        return -1;
    if (stream_kind_name(kind)) {
        d->file = platform_open_stream(target);
        if (!d->file)
            return fail_target(err, target, "cannot open the output");
        d->stream = 1;
        d->owns_file = 1;
        return 0;
    }
    /* A link is followed: its target is replaced, the link kept. */
    d->replaced = platform_follow_links(target);
    d->temp = d->replaced ? platform_temp_create(d->replaced) : NULL;
    if (!d->temp) {
        fail_target(err, target, "cannot create the output file");
        output_destination_discard(d);
        return -1;
    }
    d->file = platform_temp_file(d->temp);
    d->owns_file = 1;
    return 0;
}

int output_destination_commit(output_destination *d, rl_error *err)
{
    if (fflush(d->file) != 0 || ferror(d->file)) {
        fail_target(err, d->target, d->stream ? "cannot write the output" : "cannot write the output file");
        output_destination_discard(d);
        return -1;
    }
    if (d->stream) {
        int closed = d->owns_file ? fclose(d->file) : 0;
        d->file = NULL;
        if (closed != 0) {
            fail_target(err, d->target, "cannot write the output");
            output_destination_discard(d);
            return -1;
        }
    } else {
        platform_temp *temp = d->temp;
        d->temp = NULL;
        d->file = NULL;
        if (platform_temp_publish(temp) != 0) {
            fail_target(err, d->target, "cannot put the finished image in place");
            output_destination_discard(d);
            return -1;
        }
    }
    output_destination_discard(d);
    return 0;
}

void output_destination_discard(output_destination *d)
{
    if (d->temp)
        platform_temp_discard(d->temp); /* closes the file too */
    else if (d->file && d->owns_file)
        fclose(d->file);
    free(d->replaced);
    memset(d, 0, sizeof *d);
}

/* ---- images on a destination ----
 * A stream cannot seek back to patch a header (docs/output.md): TGA and
 * PPM are sent as the rows come (their header is right unless the render
 * is interrupted); PNG is spooled anyway and sent whole at the end; IFF,
 * whose chunk sizes are known only at the end, is held in memory and sent
 * complete. */
static int sent_row_by_row(image_format format) { return format == IMAGE_FORMAT_TGA || format == IMAGE_FORMAT_PPM; }

static int sent_at_end(image_format format) { return format == IMAGE_FORMAT_PNG; }

static int stream_sink_write(void *user, const void *data, size_t size)
{
    return fwrite(data, 1, size, (FILE *)user) == size ? 0 : -1;
}

static image_sink stream_sink(FILE *file)
{
    image_sink sink;
    sink.write = stream_sink_write;
    sink.seek = NULL; /* image_writer_seek then says the output cannot seek */
    sink.user = file;
    return sink;
}

int output_open(output_file *o, const char *target, image_format format, int width, int height, rl_error *err)
{
    output_destination *d = &o->destination;
    image_sink sink;
    memset(o, 0, sizeof *o);
    o->target = target;
    o->format = format;
    o->height = height;
    if (output_destination_open(d, target, err) != 0)
        return -1;
    if (!d->stream)
        sink = image_sink_file(d->file);
    else if (sent_row_by_row(format) || sent_at_end(format))
        sink = stream_sink(d->file);
    else {
        sink = image_sink_memory(&o->held);
        o->holding = 1;
    }
    o->writer = image_writer_begin_named(format, sink, width, height, output_name(target), err);
    if (!o->writer) {
        output_discard(o);
        return -1;
    }
    return 0;
}

int output_is_stream(const output_file *o) { return o->destination.stream; }

int output_write_row(output_file *o, const unsigned char *rgb, rl_error *err)
{
    if (image_writer_write_row(o->writer, rgb, err) != 0)
        return -1;
    /* A reader at the other end sees each row when it is done. */
    if (o->destination.stream && !o->holding && fflush(o->destination.file) != 0)
        return fail_target(err, o->target, "cannot write the output");
    return 0;
}

static int send_held(output_file *o, rl_error *err)
{
    FILE *file = o->destination.file;
    if (o->held.size > 0 && fwrite(o->held.data, 1, o->held.size, file) != o->held.size)
        return fail_target(err, o->target, "cannot write the output");
    return 0;
}

int output_commit(output_file *o, int rows, rl_error *err)
{
    int status = 0;
    if (o->destination.stream && sent_row_by_row(o->format) && rows < o->height) {
        /* The header sent promised more rows and cannot be taken back:
         * what was sent is the partial image. */
        image_writer_abort(o->writer);
    } else {
        status = image_writer_end(o->writer, rows, err);
    }
    o->writer = NULL;
    if (status == 0 && o->holding)
        status = send_held(o, err);
    if (status == 0)
        status = output_destination_commit(&o->destination, err);
    if (status != 0) {
        output_discard(o);
        return -1;
    }
    output_discard(o);
    return 0;
}

void output_discard(output_file *o)
{
    if (o->writer)
        image_writer_abort(o->writer);
    memory_buffer_free(&o->held);
    output_destination_discard(&o->destination);
    memset(o, 0, sizeof *o);
}

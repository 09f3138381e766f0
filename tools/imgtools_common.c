/* Shared parts of the image tools (imgtools_common.h). */
#include "imgtools_common.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int tool_output_open(tool_output *out, const char *path, rl_error *err)
{
    size_t length = strlen(path);
    int fd;
    memset(out, 0, sizeof *out);
    out->path = path;
    out->temporary = malloc(length + 8);
    if (!out->temporary) {
        rl_error_set(err, srcloc_file(path), "out of memory");
        return -1;
    }
    memcpy(out->temporary, path, length);
    memcpy(out->temporary + length, ".XXXXXX", 8);
    fd = mkstemp(out->temporary);
    if (fd < 0 || !(out->file = fdopen(fd, "wb"))) {
        rl_error_set(err, srcloc_file(path), "cannot create a temporary file beside the output: %s",
                     strerror(errno));
        if (fd >= 0) {
            close(fd);
            unlink(out->temporary);
        }
        free(out->temporary);
        out->temporary = NULL;
        return -1;
    }
    return 0;
}

/* mkstemp makes the file private (0600); the result should have the
 * permissions any new file gets. */
static void give_usual_permissions(const char *path)
{
    mode_t mask = umask(022);
    umask(mask);
    chmod(path, 0666 & ~mask);
}

int tool_output_commit(tool_output *out, rl_error *err)
{
    int status = fclose(out->file);
    out->file = NULL;
    if (status != 0) {
        rl_error_set(err, srcloc_file(out->path), "cannot write the output: %s", strerror(errno));
        tool_output_discard(out);
        return -1;
    }
    give_usual_permissions(out->temporary);
    if (rename(out->temporary, out->path) != 0) {
        rl_error_set(err, srcloc_file(out->path), "cannot rename the finished output into place: %s",
                     strerror(errno));
        tool_output_discard(out);
        return -1;
    }
    free(out->temporary);
    out->temporary = NULL;
    return 0;
}

void tool_output_discard(tool_output *out)
{
    if (out->file)
        fclose(out->file);
    out->file = NULL;
    if (out->temporary)
        unlink(out->temporary);
    free(out->temporary);
    out->temporary = NULL;
}

int tool_output_format(const char *path, const char *name, image_format fallback, image_format *format,
                       rl_error *err)
{
    if (name) {
        if (image_format_from_name(name, format) == 0 && *format != IMAGE_FORMAT_NONE)
            return 0;
        rl_error_set(err, srcloc_file(path), "'%s' is not an image format (iff, tga, ppm or png)", name);
        return -1;
    }
    if (image_format_from_extension(path, format) == 0)
        return 0;
    if (fallback != IMAGE_FORMAT_NONE) {
        *format = fallback;
        return 0;
    }
    rl_error_set(err, srcloc_file(path),
                 "cannot tell the output format from the name: use .iff, .tga, .ppm or .png, or name the format");
    return -1;
}

int tool_copy_rows(image_reader *reader, image_writer *writer, rl_error *err)
{
    size_t row_bytes = (size_t)image_reader_width(reader) * 3;
    unsigned char *row = malloc(row_bytes);
    int y, status = 0;
    if (!row) {
        rl_error_set(err, srcloc_file(NULL), "out of memory for a row");
        return -1;
    }
    for (y = 0; y < image_reader_height(reader) && status == 0; y++) {
        status = image_reader_read_row(reader, row, err);
        if (status == 0)
            status = image_writer_write_row(writer, row, err);
    }
    free(row);
    return status;
}

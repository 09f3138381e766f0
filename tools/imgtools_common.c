/* Shared parts of the image tools (imgtools_common.h). */
#include "imgtools_common.h"

#include <stdlib.h>
#include <string.h>

int tool_output_open(tool_output *out, const char *path, rl_error *err)
{
    int status;
    memset(out, 0, sizeof *out);
    if (output_destination_check(path, "the output", 0, err, &status) != 0 ||
        output_destination_open(&out->destination, path, err) != 0)
        return -1;
    out->file = out->destination.file;
    return 0;
}

int tool_output_commit(tool_output *out, rl_error *err)
{
    out->file = NULL;
    return output_destination_commit(&out->destination, err);
}

void tool_output_discard(tool_output *out)
{
    out->file = NULL;
    output_destination_discard(&out->destination);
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

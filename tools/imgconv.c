/* rl-convert IN OUT [FORMAT]: converts an image between the formats RayLab
 * reads and writes, row by row. The input format is detected; the output
 * format is FORMAT, else OUT's extension. Exit 0 on success, 2 on errors. */
#include <stdio.h>
#include <string.h>

#include "imgtools_common.h"

static int usage(void)
{
    fprintf(stderr, "usage: rl-convert IN OUT [iff|tga|ppm|png]\n"
                    "  converts IN (any format RayLab reads) to OUT, in FORMAT or the format of OUT's extension\n");
    return 2;
}

static int convert(const char *in_path, const char *out_path, const char *format_name, rl_error *err)
{
    image_reader *reader;
    image_writer *writer;
    image_format format;
    tool_output out;
    int status;
    if (tool_output_format(out_path, format_name, IMAGE_FORMAT_NONE, &format, err) != 0)
        return -1;
    reader = image_reader_open_file(in_path, IMAGE_FORMAT_AUTO, err);
    if (!reader)
        return -1;
    if (tool_output_open(&out, out_path, err) != 0) {
        image_reader_close(reader);
        return -1;
    }
    writer = image_writer_begin_named(format, image_sink_file(out.file), image_reader_width(reader),
                                      image_reader_height(reader), out_path, err);
    if (writer)
        image_writer_set_srgb(writer, image_reader_srgb(reader));
    status = writer ? tool_copy_rows(reader, writer, err) : -1;
    if (writer && status == 0)
        status = image_writer_end(writer, image_reader_height(reader), err);
    else
        image_writer_abort(writer);
    image_reader_close(reader);
    if (status != 0) {
        tool_output_discard(&out);
        return -1;
    }
    return tool_output_commit(&out, err);
}

int main(int argc, char **argv)
{
    rl_error err;
    if (argc < 3 || argc > 4 || argv[1][0] == '-')
        return usage();
    if (convert(argv[1], argv[2], argc == 4 ? argv[3] : NULL, &err) != 0) {
        rl_error_print(&err, stderr);
        return 2;
    }
    return 0;
}

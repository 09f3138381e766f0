/* rl-join OUT STRIP1 STRIP2 ...: joins strips rendered separately (same
 * width, same format, given top to bottom) into one image, streaming row by
 * row. OUT gets its extension's format, else the strips' format. It is
 * written beside OUT under a temporary name and renamed into place only
 * when complete. Exit 0 on success, 2 on errors. */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "imgtools_common.h"

static int usage(void)
{
    fprintf(stderr, "usage: rl-join OUT STRIP1 [STRIP2 ...]\n"
                    "  joins strips of the same width and format, given top to bottom, into OUT\n");
    return 2;
}

typedef struct strip_plan {
    int width;
    long height; /* all strips */
    image_format format;
    int srgb; /* every strip is tagged sRGB (PNG under --gamma=srgb) */
} strip_plan;

/* Reads every strip's header: same width, same format. */
static int plan_strips(char **strips, int count, strip_plan *plan, rl_error *err)
{
    int i, mismatch;
    for (i = 0; i < count; i++) {
        image_reader *reader = image_reader_open_file(strips[i], IMAGE_FORMAT_AUTO, err);
        if (!reader)
            return -1;
        if (i == 0) {
            plan->width = image_reader_width(reader);
            plan->format = image_reader_format(reader);
            plan->height = 0;
            plan->srgb = 1;
        }
        plan->srgb = plan->srgb && image_reader_srgb(reader);
        mismatch = 1;
        if (image_reader_width(reader) != plan->width) {
            rl_error_set(err, srcloc_file(strips[i]), "this strip is %d pixels wide but %s is %d: strips must "
                         "all have the same width", image_reader_width(reader), strips[0], plan->width);
        } else if (image_reader_format(reader) != plan->format) {
            rl_error_set(err, srcloc_file(strips[i]), "this strip is a %s file but %s is %s: strips must all be "
                         "in the same format", image_format_name(image_reader_format(reader)), strips[0],
                         image_format_name(plan->format));
        } else {
            plan->height += image_reader_height(reader);
            mismatch = 0;
        }
        image_reader_close(reader);
        if (mismatch)
            return -1;
    }
    if (plan->height > INT_MAX) {
        rl_error_set(err, srcloc_file(strips[0]), "the strips hold %ld rows together: too many", plan->height);
        return -1;
    }
    return 0;
}

static int copy_strips(char **strips, int count, image_writer *writer, rl_error *err)
{
    int i, status = 0;
    for (i = 0; i < count && status == 0; i++) {
        image_reader *reader = image_reader_open_file(strips[i], IMAGE_FORMAT_AUTO, err);
        if (!reader)
            return -1;
        status = tool_copy_rows(reader, writer, err);
        image_reader_close(reader);
    }
    return status;
}

static int join(const char *out_path, char **strips, int count, rl_error *err)
{
    strip_plan plan;
    image_format format;
    image_writer *writer;
    tool_output out;
    int status;
    if (plan_strips(strips, count, &plan, err) != 0 ||
        tool_output_format(out_path, NULL, plan.format, &format, err) != 0 ||
        tool_output_open(&out, out_path, err) != 0)
        return -1;
    writer = image_writer_begin_named(format, image_sink_file(out.file), plan.width, (int)plan.height, out_path,
                                      err);
    if (writer)
        image_writer_set_srgb(writer, plan.srgb);
    status = writer ? copy_strips(strips, count, writer, err) : -1;
    if (writer && status == 0)
        status = image_writer_end(writer, (int)plan.height, err);
    else
        image_writer_abort(writer);
    if (status != 0) {
        tool_output_discard(&out);
        return -1;
    }
    return tool_output_commit(&out, err);
}

int main(int argc, char **argv)
{
    rl_error err;
    if (argc < 3 || argv[1][0] == '-')
        return usage();
    if (join(argv[1], argv + 2, argc - 2, &err) != 0) {
        rl_error_print(&err, stderr);
        return 2;
    }
    return 0;
}

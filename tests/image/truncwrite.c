/* rl-truncwrite FORMAT OUT WIDTH HEIGHT ROWS: writes the test picture
 * through RayLab's streaming writer begun at HEIGHT rows but ended after
 * ROWS, as an interrupted render does (3.2), so the shell tests can check
 * the patched headers with independent decoders. */
#include <stdio.h>
#include <stdlib.h>

#include "raylab/image.h"
#include "test_pattern.h"

static int write_rows(image_writer *writer, int width, int rows, rl_error *err)
{
    unsigned char *row = malloc((size_t)width * 3);
    int x, y, c, status = 0;
    if (!row)
        return -1;
    for (y = 0; y < rows && status == 0; y++) {
        for (x = 0; x < width; x++)
            for (c = 0; c < 3; c++)
                row[3 * x + c] = test_pixel(x, y, c, 1);
        status = image_writer_write_row(writer, row, err);
    }
    free(row);
    return status;
}

int main(int argc, char **argv)
{
    image_format format;
    image_writer *writer;
    rl_error err;
    FILE *out;
    int width, height, rows, status;
    if (argc != 6 || image_format_from_name(argv[1], &format) != 0) {
        fprintf(stderr, "usage: rl-truncwrite iff|tga|ppm|png OUT WIDTH HEIGHT ROWS\n");
        return 2;
    }
    width = atoi(argv[3]);
    height = atoi(argv[4]);
    rows = atoi(argv[5]);
    out = fopen(argv[2], "wb");
    if (!out) {
        perror(argv[2]);
        return 2;
    }
    writer = image_writer_begin_named(format, image_sink_file(out), width, height, argv[2], &err);
    status = writer ? write_rows(writer, width, rows, &err) : -1;
    if (writer && status == 0)
        status = image_writer_end(writer, rows, &err);
    else
        image_writer_abort(writer);
    if (fclose(out) != 0)
        status = -1;
    if (status != 0) {
        rl_error_print(&err, stderr);
        return 1;
    }
    return 0;
}

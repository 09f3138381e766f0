/* The format registry and the checks shared by every format
 * (src/image/image.c, sink.c, source.c): names, extensions, detection,
 * sinks, row counting, files on disk, and the messages of each misuse. */
#include <check.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "image_testing.h"
#include "platform/platform.h"
#include "support.h"

typedef struct name_case {
    const char *text;
    int found;
    image_format format;
} name_case;

static const name_case name_cases[] = {
    {"iff", 1, IMAGE_FORMAT_IFF}, {"tga", 1, IMAGE_FORMAT_TGA}, {"ppm", 1, IMAGE_FORMAT_PPM},
    {"png", 1, IMAGE_FORMAT_PNG}, {"none", 1, IMAGE_FORMAT_NONE}, {"IFF", 1, IMAGE_FORMAT_IFF},
    {"Tga", 1, IMAGE_FORMAT_TGA}, {"gif", 0, IMAGE_FORMAT_NONE},  {"", 0, IMAGE_FORMAT_NONE},
    {"ilbm", 0, IMAGE_FORMAT_NONE}, {"ppmx", 0, IMAGE_FORMAT_NONE}, {"pp", 0, IMAGE_FORMAT_NONE},
};

START_TEST(test_format_from_name)
{
    const name_case *c = &name_cases[_i];
    image_format format = IMAGE_FORMAT_AUTO;
    int status = image_format_from_name(c->text, &format);
    ck_assert_msg((status == 0) == c->found, "'%s': status %d", c->text, status);
    if (c->found)
        ck_assert_msg(format == c->format, "'%s': format %d, expected %d", c->text, format, c->format);
}
END_TEST

static const name_case extension_cases[] = {
    {"pics/test.iff", 1, IMAGE_FORMAT_IFF}, {"a.ILBM", 1, IMAGE_FORMAT_IFF},  {"a.lbm", 1, IMAGE_FORMAT_IFF},
    {"x.tga", 1, IMAGE_FORMAT_TGA},         {"X.TGA", 1, IMAGE_FORMAT_TGA},   {"y.ppm", 1, IMAGE_FORMAT_PPM},
    {"y.pnm", 1, IMAGE_FORMAT_PPM},         {"z.png", 1, IMAGE_FORMAT_PNG},   {"z.PnG", 1, IMAGE_FORMAT_PNG},
    {"noext", 0, IMAGE_FORMAT_NONE},        {"dir.tga/file", 0, IMAGE_FORMAT_NONE}, {"a.gif", 0, IMAGE_FORMAT_NONE},
    {"a.tga.bak", 0, IMAGE_FORMAT_NONE},    {"a.", 0, IMAGE_FORMAT_NONE},
};

START_TEST(test_format_from_extension)
{
    const name_case *c = &extension_cases[_i];
    image_format format = IMAGE_FORMAT_AUTO;
    int status = image_format_from_extension(c->text, &format);
    ck_assert_msg((status == 0) == c->found, "'%s': status %d", c->text, status);
    if (c->found)
        ck_assert_msg(format == c->format, "'%s': format %d, expected %d", c->text, format, c->format);
}
END_TEST

START_TEST(test_registry)
{
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_IFF), "iff");
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_TGA), "tga");
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_PPM), "ppm");
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_PNG), "png");
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_NONE), "none");
    ck_assert_str_eq(image_format_name(IMAGE_FORMAT_AUTO), "auto");
    ck_assert_int_eq(image_format_available(IMAGE_FORMAT_IFF), 1);
    ck_assert_int_eq(image_format_available(IMAGE_FORMAT_TGA), 1);
    ck_assert_int_eq(image_format_available(IMAGE_FORMAT_PPM), 1);
    ck_assert_int_eq(image_format_available(IMAGE_FORMAT_NONE), 0);
    ck_assert_int_eq(image_format_available(IMAGE_FORMAT_AUTO), 0);
    ck_assert_int_eq(image_format_max_dimension(IMAGE_FORMAT_IFF), 65535);
    ck_assert_int_eq(image_format_max_dimension(IMAGE_FORMAT_TGA), 65535);
    ck_assert_int_eq(image_format_max_dimension(IMAGE_FORMAT_PPM), 2147483647L);
    ck_assert_int_eq(image_format_max_dimension(IMAGE_FORMAT_PNG), 2147483647L);
    ck_assert_int_eq(image_format_max_dimension(IMAGE_FORMAT_NONE), 0);
}
END_TEST

typedef struct detect_case {
    const char *name;
    const unsigned char *data;
    size_t size;
    int found;
    image_format format;
} detect_case;

static const unsigned char tga_header[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 3, 0, 24, 0x20};
static const unsigned char tga_bad_depth[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 3, 0, 23, 0};
static const unsigned char tga_rle[18] = {5, 1, 9, 0, 0, 2, 0, 24, 0, 0, 0, 0, 1, 0, 1, 0, 8, 0};
static const unsigned char tga_zero_width[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 24, 0};
static const unsigned char png_start[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

static const detect_case detect_cases[] = {
    {"IFF", (const unsigned char *)"FORM\0\0\0\x04ILBM", 12, 1, IMAGE_FORMAT_IFF},
    {"IFF of another type", (const unsigned char *)"FORM\0\0\0\x04" "8SVX", 12, 1, IMAGE_FORMAT_IFF},
    {"P6", (const unsigned char *)"P6\n1 1\n255\n", 11, 1, IMAGE_FORMAT_PPM},
    {"P3 (refused later, by the PPM reader)", (const unsigned char *)"P3", 2, 1, IMAGE_FORMAT_PPM},
    {"PNG", png_start, 8, 1, IMAGE_FORMAT_PNG},
    {"TGA", tga_header, 18, 1, IMAGE_FORMAT_TGA},
    {"TGA RLE with a colour map", tga_rle, 18, 1, IMAGE_FORMAT_TGA},
    {"TGA with 23 bits", tga_bad_depth, 18, 0, IMAGE_FORMAT_NONE},
    {"TGA of width 0", tga_zero_width, 18, 0, IMAGE_FORMAT_NONE},
    {"short TGA", tga_header, 17, 0, IMAGE_FORMAT_NONE},
    {"P alone", (const unsigned char *)"P", 1, 0, IMAGE_FORMAT_NONE},
    {"P8", (const unsigned char *)"P8", 2, 0, IMAGE_FORMAT_NONE},
    {"FOR", (const unsigned char *)"FOR", 3, 0, IMAGE_FORMAT_NONE},
    {"nothing", (const unsigned char *)"", 0, 0, IMAGE_FORMAT_NONE},
    {"GIF", (const unsigned char *)"GIF89a\x01\0\x01\0\0\0\0,\0\0\0\0\x01", 18, 0, IMAGE_FORMAT_NONE},
};

START_TEST(test_detect)
{
    const detect_case *c = &detect_cases[_i];
    image_format format = IMAGE_FORMAT_AUTO;
    int status = image_detect_format(c->data, c->size, &format);
    ck_assert_msg((status == 0) == c->found, "%s: status %d", c->name, status);
    if (c->found)
        ck_assert_msg(format == c->format, "%s: format %s", c->name, image_format_name(format));
}
END_TEST

START_TEST(test_memory_sink)
{
    memory_buffer buffer;
    image_sink sink;
    memset(&buffer, 0, sizeof buffer);
    sink = image_sink_memory(&buffer);
    ck_assert_int_eq(sink.write(sink.user, "hello world", 11), 0);
    ck_assert_int_eq(sink.seek(sink.user, 6), 0);
    ck_assert_int_eq(sink.write(sink.user, "W", 1), 0);
    ck_assert_uint_eq(buffer.size, 11);
    ck_assert_mem_eq(buffer.data, "hello World", 11);
    ck_assert_int_eq(sink.seek(sink.user, 11), 0);
    ck_assert_int_eq(sink.write(sink.user, "!", 1), 0);
    ck_assert_mem_eq(buffer.data, "hello World!", 12);
    ck_assert_int_ne(sink.seek(sink.user, 13), 0); /* past the end */
    ck_assert_int_ne(sink.seek(sink.user, -1), 0);
    memory_buffer_free(&buffer);
    ck_assert_ptr_null(buffer.data);
    ck_assert_uint_eq(buffer.size, 0);
}
END_TEST

START_TEST(test_begin_refusals)
{
    memory_buffer buffer;
    rl_error err;
    memset(&buffer, 0, sizeof buffer);
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_NONE, image_sink_memory(&buffer), 4, 4, &err));
    ck_assert_str_eq(err.message, "no image format to write ('none' is not a file format)");
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_AUTO, image_sink_memory(&buffer), 4, 4, &err));
    ck_assert_str_eq(err.message, "no image format to write ('auto' is not a file format)");
    ck_assert_ptr_null(image_writer_begin_named(IMAGE_FORMAT_PPM, image_sink_memory(&buffer), 0, 4, "out.ppm", &err));
    ck_assert_str_eq(err.message, "cannot write a 0x4 image: width and height must be at least 1");
    ck_assert_str_eq(err.loc.file, "out.ppm");
    ck_assert_ptr_null(image_writer_begin(IMAGE_FORMAT_TGA, image_sink_memory(&buffer), 4, -1, &err));
    ck_assert_str_eq(err.message, "cannot write a 4x-1 image: width and height must be at least 1");
    ck_assert_uint_eq(buffer.size, 0);
}
END_TEST

static const image_format writable[] = {IMAGE_FORMAT_IFF, IMAGE_FORMAT_TGA, IMAGE_FORMAT_PPM, IMAGE_FORMAT_PNG};

/* The row count checks are the registry's, the same for every format. */
START_TEST(test_row_counting)
{
    image_format format = writable[_i];
    unsigned char row[6] = {1, 2, 3, 4, 5, 6};
    memory_buffer buffer;
    image_writer *writer;
    rl_error err;
    if (!image_format_available(format))
        return;
    memset(&buffer, 0, sizeof buffer);
    writer = image_writer_begin(format, image_sink_memory(&buffer), 2, 2, &err);
    ck_assert_ptr_nonnull(writer);
    ck_assert_int_eq(image_writer_end(writer, 0, &err), -1);
    ck_assert_str_eq(err.message, "no rows were written");
    memory_buffer_free(&buffer);

    writer = image_writer_begin(format, image_sink_memory(&buffer), 2, 2, &err);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    ck_assert_int_eq(image_writer_end(writer, 2, &err), -1);
    ck_assert_str_eq(err.message, "the image was ended at 2 rows but was given 1");
    memory_buffer_free(&buffer);

    writer = image_writer_begin(format, image_sink_memory(&buffer), 2, 2, &err);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), -1);
    ck_assert_str_eq(err.message, "more rows than the 2 the image was begun with");
    ck_assert_int_eq(image_writer_end(writer, 2, &err), 0);
    memory_buffer_free(&buffer);

    writer = image_writer_begin(format, image_sink_memory(&buffer), 2, 3, &err);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    ck_assert_int_eq(image_writer_end(writer, 1, &err), -1);
    ck_assert_str_eq(err.message, "the image was ended at 1 rows but was given 2");
    memory_buffer_free(&buffer);

    writer = image_writer_begin(format, image_sink_memory(&buffer), 2, 2, &err);
    image_writer_abort(writer);
    image_writer_abort(NULL);
    memory_buffer_free(&buffer);
}
END_TEST

static int failing_write(void *user, const void *data, size_t size)
{
    (void)user;
    (void)data;
    (void)size;
    errno = ENOSPC;
    return -1;
}

START_TEST(test_sink_failure)
{
    image_format format = writable[_i];
    image_sink sink = {failing_write, NULL, NULL};
    unsigned char row[3] = {0};
    image_writer *writer;
    rl_error err;
    char expected[128];
    if (!image_format_available(format))
        return;
    snprintf(expected, sizeof expected, "cannot write the %s image: %s",
             format == IMAGE_FORMAT_IFF ? "IFF ILBM" : format == IMAGE_FORMAT_TGA ? "TGA"
                                                   : format == IMAGE_FORMAT_PPM ? "PPM" : "PNG",
             strerror(ENOSPC));
    writer = image_writer_begin_named(format, sink, 1, 1, "full.img", &err);
    if (writer) { /* PNG writes nothing before end() */
        ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
        ck_assert_int_ne(image_writer_end(writer, 1, &err), 0);
    }
    ck_assert_str_eq(err.message, expected);
    ck_assert_str_eq(err.loc.file, "full.img");
}
END_TEST

/* A sink that cannot seek: complete TGA, PPM and PNG files stream fine (to
 * a pipe); a shortened one says why it cannot be completed. IFF always
 * patches its sizes. */
START_TEST(test_sink_without_seek)
{
    image_format format = writable[_i];
    memory_buffer buffer;
    image_sink sink;
    unsigned char row[3] = {9, 8, 7};
    image_writer *writer;
    rl_error err;
    int status;
    if (!image_format_available(format))
        return;
    memset(&buffer, 0, sizeof buffer);
    sink = image_sink_memory(&buffer);
    sink.seek = NULL;
    writer = image_writer_begin(format, sink, 1, 1, &err);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    status = image_writer_end(writer, 1, &err);
    ck_assert_int_eq(status, format == IMAGE_FORMAT_IFF ? -1 : 0);
    memory_buffer_free(&buffer);
    writer = image_writer_begin(format, sink, 1, 2, &err);
    ck_assert_int_eq(image_writer_write_row(writer, row, &err), 0);
    status = image_writer_end(writer, 1, &err);
    ck_assert_int_eq(status, format == IMAGE_FORMAT_PNG ? 0 : -1);
    if (status != 0)
        ck_assert_msg(strstr(err.message, "header: the output cannot seek back (Illegal seek)") != NULL,
                      "message: %s", err.message);
    memory_buffer_free(&buffer);
}
END_TEST

/* Files on disk: every writable format through image_write_file, a
 * shortened one through a FILE sink, and the reader's file errors. */
START_TEST(test_files)
{
    image_format format = writable[_i];
    char *dir = make_temp_dir(), path[4200];
    raster r = test_raster(33, 7, 77), back;
    image_writer *writer;
    FILE *file;
    rl_error err;
    int y;
    ck_assert_ptr_nonnull(dir);
    if (!image_format_available(format))
        goto done;
    snprintf(path, sizeof path, "%s/whole.%s", dir, image_format_name(format));
    ck_assert_msg(image_write_file(path, format, &r, &err) == 0, "%s", err.message);
    ck_assert_msg(image_read_file(path, IMAGE_FORMAT_AUTO, &back, &err) == 0, "%s", err.message);
    test_assert_rows_equal(&back, &r, 7, path);
    raster_free(&back);

    snprintf(path, sizeof path, "%s/cut.%s", dir, image_format_name(format));
    file = fopen(path, "wb");
    ck_assert_ptr_nonnull(file);
    writer = image_writer_begin_named(format, image_sink_file(file), 33, 7, path, &err);
    ck_assert_ptr_nonnull(writer);
    for (y = 0; y < 5; y++)
        ck_assert_int_eq(image_writer_write_row(writer, r.pixels + (size_t)y * 33 * 3, &err), 0);
    ck_assert_msg(image_writer_end(writer, 5, &err) == 0, "%s", err.message);
    ck_assert_int_eq(fclose(file), 0);
    ck_assert_msg(image_read_file(path, format, &back, &err) == 0, "%s", err.message);
    test_assert_rows_equal(&back, &r, 5, path);
    raster_free(&back);
done:
    raster_free(&r);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(test_file_errors)
{
    char *dir = make_temp_dir(), path[4200];
    raster r = test_raster(2, 2, 1), back;
    rl_error err;
    ck_assert_ptr_nonnull(dir);
    snprintf(path, sizeof path, "%s/missing.tga", dir);
    ck_assert_int_ne(image_read_file(path, IMAGE_FORMAT_TGA, &back, &err), 0);
    ck_assert_str_eq(err.loc.file, path);
    ck_assert_str_eq(err.message, "cannot open the image: No such file or directory");
    ck_assert_int_ne(image_read_file(dir, IMAGE_FORMAT_AUTO, &back, &err), 0);
    ck_assert_str_eq(err.loc.file, dir);
    if (strcmp(platform_name(), "posix") == 0)
        ck_assert_str_eq(err.message, "cannot read the image: it is not a regular file");
    /* (The ISO C layer cannot tell a directory; it fails when reading.) */
    snprintf(path, sizeof path, "%s/no/such/dir.ppm", dir);
    ck_assert_int_ne(image_write_file(path, IMAGE_FORMAT_PPM, &r, &err), 0);
    ck_assert_str_eq(err.message, "cannot create the image: No such file or directory");
    /* A failed write leaves no file behind. */
    snprintf(path, sizeof path, "%s/big.tga", dir);
    r.width = 70000;
    ck_assert_int_ne(image_write_file(path, IMAGE_FORMAT_TGA, &r, &err), 0);
    ck_assert_int_ne(access(path, F_OK), 0);
    r.width = 2;
    raster_free(&r);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* A file made as one format and named as another gets both names. */
START_TEST(test_format_mismatch)
{
    raster r = test_raster(3, 3, 2);
    memory_buffer file;
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_PPM, &r, 3, &file, &err), 0);
    ck_assert_ptr_null(image_reader_open_memory(file.data, file.size, IMAGE_FORMAT_TGA, "tex.tga", &err));
    ck_assert_str_eq(err.message, "the file is in PPM format, not TGA");
    ck_assert_ptr_null(image_reader_open_memory(file.data, file.size, IMAGE_FORMAT_IFF, "tex.iff", &err));
    ck_assert_str_eq(err.message, "the file is in PPM format, not IFF ILBM");
    memory_buffer_free(&file);
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_IFF, &r, 3, &file, &err), 0);
    ck_assert_ptr_null(image_reader_open_memory(file.data, file.size, IMAGE_FORMAT_PPM, "tex.ppm", &err));
    ck_assert_str_eq(err.message, "the file is in IFF ILBM format, not PPM");
    memory_buffer_free(&file);
    ck_assert_ptr_null(image_reader_open_memory((const unsigned char *)"GIF89a", 6, IMAGE_FORMAT_AUTO, "x.gif", &err));
    ck_assert_str_eq(err.message,
                     "not an image RayLab can read: the first bytes match none of IFF ILBM, TGA, PPM or PNG");
    ck_assert_ptr_null(image_reader_open_memory(file.data, file.size, IMAGE_FORMAT_NONE, "x", &err));
    ck_assert_str_eq(err.message, "no image format to read ('none')");
    raster_free(&r);
}
END_TEST

/* The streaming reader: sizes, format, and no row past the last. */
START_TEST(test_reader_rows)
{
    raster r = test_raster(4, 2, 3);
    memory_buffer file;
    image_reader *reader;
    unsigned char row[12];
    rl_error err;
    ck_assert_int_eq(test_encode(IMAGE_FORMAT_TGA, &r, 2, &file, &err), 0);
    reader = image_reader_open_memory(file.data, file.size, IMAGE_FORMAT_AUTO, "rows.tga", &err);
    ck_assert_ptr_nonnull(reader);
    ck_assert_int_eq(image_reader_width(reader), 4);
    ck_assert_int_eq(image_reader_height(reader), 2);
    ck_assert_int_eq(image_reader_format(reader), IMAGE_FORMAT_TGA);
    ck_assert_int_eq(image_reader_read_row(reader, row, &err), 0);
    ck_assert_mem_eq(row, r.pixels, 12);
    ck_assert_int_eq(image_reader_read_row(reader, row, &err), 0);
    ck_assert_mem_eq(row, r.pixels + 12, 12);
    ck_assert_int_eq(image_reader_read_row(reader, row, &err), -1);
    ck_assert_str_eq(err.message, "all 2 rows of the image have been read");
    image_reader_close(reader);
    image_reader_close(NULL);
    memory_buffer_free(&file);
    raster_free(&r);
}
END_TEST

Suite *suite_imagefmt(void)
{
    Suite *s = suite_create("imagefmt");
    TCase *t = tcase_create("imagefmt");
    tcase_add_loop_test(t, test_format_from_name, 0, (int)(sizeof name_cases / sizeof name_cases[0]));
    tcase_add_loop_test(t, test_format_from_extension, 0, (int)(sizeof extension_cases / sizeof extension_cases[0]));
    tcase_add_test(t, test_registry);
    tcase_add_loop_test(t, test_detect, 0, (int)(sizeof detect_cases / sizeof detect_cases[0]));
    tcase_add_test(t, test_memory_sink);
    tcase_add_test(t, test_begin_refusals);
    tcase_add_loop_test(t, test_row_counting, 0, 4);
    tcase_add_loop_test(t, test_sink_failure, 0, 4);
    tcase_add_loop_test(t, test_sink_without_seek, 0, 4);
    tcase_add_loop_test(t, test_files, 0, 4);
    tcase_add_test(t, test_file_errors);
    tcase_add_test(t, test_format_mismatch);
    tcase_add_test(t, test_reader_rows);
    suite_add_tcase(s, t);
    return s;
}

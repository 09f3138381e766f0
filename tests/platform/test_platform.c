/* The platform layer (platform.h) and the overflow-checked allocators: what
 * either implementation, posix.c or iso.c, must do. The build under test
 * names its own (platform_name); the few differences are in docs/portability.md. */
#include <check.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "platform/platform.h"
#include "support.h"
#include "util/grow.h"

static int is_posix(void) { return strcmp(platform_name(), "posix") == 0; }

START_TEST(test_name_is_posix_or_iso)
{
    ck_assert_msg(is_posix() || strcmp(platform_name(), "iso") == 0, "platform '%s'", platform_name());
}
END_TEST

START_TEST(test_clocks_move_forward)
{
    double wall = platform_seconds(), cpu = platform_cpu_seconds(), later_wall, later_cpu;
    volatile double sink = 0.0;
    long i;
    ck_assert(cpu >= 0.0);
    for (i = 0; i < 20000000L; i++)
        sink += 1e-9 * (double)i;
    later_wall = platform_seconds();
    later_cpu = platform_cpu_seconds();
    ck_assert(sink > 0.0);
    ck_assert(later_wall >= wall);
    ck_assert_msg(later_cpu > cpu, "cpu %.6f then %.6f", cpu, later_cpu);
}
END_TEST

START_TEST(test_paths)
{
    char *dir = make_temp_dir(), path[4200];
    ck_assert_ptr_nonnull(dir);
    snprintf(path, sizeof path, "%s/file", dir);
    ck_assert_int_eq(platform_path_exists(path), 0);
    ck_assert_int_eq(write_whole_file(path, "12345", 5), 0);
    ck_assert_int_eq(platform_path_exists(path), 1);
    ck_assert_int_eq(platform_is_directory(path), 0);
    /* Only POSIX can tell a directory (iso.c says 0). */
    ck_assert_int_eq(platform_is_directory(dir), is_posix());
    ck_assert_int_eq(platform_path_exists(dir), 1);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(test_regular_file_size)
{
    char *dir = make_temp_dir(), path[4200];
    unsigned long long size = 99;
    FILE *f;
    ck_assert_ptr_nonnull(dir);
    snprintf(path, sizeof path, "%s/five", dir);
    ck_assert_int_eq(write_whole_file(path, "12345", 5), 0);
    f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(platform_regular_file_size(f, &size), 0);
    ck_assert_uint_eq(size, 5);
    /* A stream just opened is left at its start. */
    ck_assert_int_eq(getc(f), '1');
    fclose(f);
    snprintf(path, sizeof path, "%s/empty", dir);
    ck_assert_int_eq(write_whole_file(path, "", 0), 0);
    f = fopen(path, "rb");
    ck_assert_int_eq(platform_regular_file_size(f, &size), 0);
    ck_assert_uint_eq(size, 0);
    fclose(f);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* Two temporary files beside one target: different names, both in the
 * target's directory, hidden, writable, and the target itself untouched. */
START_TEST(test_temporary_files)
{
    char *dir = make_temp_dir(), target[4200], prefix[4300];
    char *first = NULL, *second = NULL;
    FILE *a, *b;
    ck_assert_ptr_nonnull(dir);
    snprintf(target, sizeof target, "%s/out.tga", dir);
    snprintf(prefix, sizeof prefix, "%s/.out.tga.raylab-", dir);
    a = platform_create_temp_beside(target, &first);
    b = platform_create_temp_beside(target, &second);
    ck_assert_ptr_nonnull(a);
    ck_assert_ptr_nonnull(b);
    ck_assert_str_ne(first, second);
    ck_assert_msg(strncmp(first, prefix, strlen(prefix)) == 0, "'%s' is not beside '%s'", first, target);
    ck_assert_msg(strncmp(second, prefix, strlen(prefix)) == 0, "'%s' is not beside '%s'", second, target);
    ck_assert_int_eq(fputs("bytes", a) >= 0, 1);
    ck_assert_int_eq(platform_sync_file(a), 0);
    ck_assert_int_eq(platform_path_exists(target), 0);
    fclose(a);
    fclose(b);
    ck_assert_int_eq(platform_path_exists(first), 1);
    remove(first);
    remove(second);
    free(first);
    free(second);
    /* No directory, no file: NULL with errno. */
    snprintf(target, sizeof target, "%s/no/such/out.tga", dir);
    first = (char *)"unchanged";
    ck_assert_ptr_null(platform_create_temp_beside(target, &first));
    ck_assert_ptr_null(first);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(test_no_interrupt_yet)
{
    ck_assert_int_eq(platform_interrupt_count(), 0);
    platform_interrupt_set_temp("/nonexistent/x");
    platform_interrupt_set_temp(NULL);
}
END_TEST

/* rl_malloc_array and rl_realloc_array refuse products that wrap a size_t
 * (32 bits on the -m32 build) instead of allocating too little. */
START_TEST(test_array_sizes_that_wrap_are_refused)
{
    void *p;
    ck_assert_ptr_null(rl_malloc_array(SIZE_MAX / 8 + 1, 8));
    ck_assert_ptr_null(rl_malloc_array((size_t)1 << (sizeof(size_t) * 8 - 4), 16));
    ck_assert_ptr_null(rl_malloc_array(3, 0));
    p = rl_malloc_array(0, 24);
    ck_assert_ptr_nonnull(p);
    p = rl_realloc_array(p, 10, 24);
    ck_assert_ptr_nonnull(p);
    memset(p, 0, 240);
    ck_assert_ptr_null(rl_realloc_array(p, SIZE_MAX / 24 + 1, 24));
    free(p); /* still ours: a refused realloc leaves the block alone */
}
END_TEST

Suite *suite_platform(void)
{
    Suite *s = suite_create("platform");
    TCase *tc = tcase_create("platform");
    tcase_add_test(tc, test_name_is_posix_or_iso);
    tcase_add_test(tc, test_clocks_move_forward);
    tcase_add_test(tc, test_paths);
    tcase_add_test(tc, test_regular_file_size);
    tcase_add_test(tc, test_temporary_files);
    tcase_add_test(tc, test_no_interrupt_yet);
    tcase_add_test(tc, test_array_sizes_that_wrap_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

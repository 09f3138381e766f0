/* The platform layer (platform.h) and the overflow-checked allocators: what
 * either implementation, posix.c or iso.c, must do. The build under test
 * names its own (platform_name); the few differences are in docs/portability.md. */
#include <check.h>
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

/* The names in a folder (hidden ones too), sorted, joined by spaces. */
static void list_folder(const char *dir, char *out, size_t size)
{
    struct dirent **entries;
    int n = scandir(dir, &entries, NULL, alphasort), i;
    out[0] = '\0';
    for (i = 0; i < n; i++) {
        if (strcmp(entries[i]->d_name, ".") != 0 && strcmp(entries[i]->d_name, "..") != 0) {
            if (out[0])
                strncat(out, " ", size - strlen(out) - 1);
            strncat(out, entries[i]->d_name, size - strlen(out) - 1);
        }
        free(entries[i]);
    }
    if (n >= 0)
        free(entries);
}

static void write_and_publish(platform_temp *t, const char *text)
{
    ck_assert_ptr_nonnull(t);
    ck_assert_int_eq(fputs(text, platform_temp_file(t)) >= 0, 1);
    ck_assert_int_eq(platform_temp_publish(t), 0);
}

/* Two temporary files beside one target: in the target's folder, hidden
 * under the documented name (or nameless, with O_TMPFILE), the target
 * untouched until one is published, and nothing left after. */
static void check_two_temporary_files(const char *dir, int named)
{
    char target[4200], prefix[4300], listing[1000];
    platform_temp *a, *b;
    snprintf(target, sizeof target, "%s/out.tga", dir);
    snprintf(prefix, sizeof prefix, "%s/.out.tga.raylab-", dir);
    a = platform_temp_create(target);
    b = platform_temp_create(target);
    ck_assert_ptr_nonnull(a);
    ck_assert_ptr_nonnull(b);
    if (named || platform_temp_name(a)[0]) {
        ck_assert_str_ne(platform_temp_name(a), platform_temp_name(b));
        ck_assert_msg(strncmp(platform_temp_name(a), prefix, strlen(prefix)) == 0 &&
                          strlen(platform_temp_name(a)) == strlen(prefix) + 6,
                      "'%s' is not beside '%s'", platform_temp_name(a), target);
        ck_assert_int_eq(platform_path_exists(platform_temp_name(b)), 1);
    } else {
        list_folder(dir, listing, sizeof listing);
        ck_assert_msg(listing[0] == '\0', "unnamed temporary files show in the folder: %s", listing);
    }
    ck_assert_int_eq(platform_path_exists(target), 0);
    write_and_publish(a, "bytes");
    platform_temp_discard(b);
    list_folder(dir, listing, sizeof listing);
    ck_assert_str_eq(listing, "out.tga");
    ck_assert_int_eq(platform_path_exists(target), 1);
}

START_TEST(test_temporary_files)
{
    char *dir = make_temp_dir(), target[4200];
    ck_assert_ptr_nonnull(dir);
    check_two_temporary_files(dir, !is_posix());
    remove_tree(dir);
    if (is_posix()) { /* the named way, as where O_TMPFILE is missing */
        free(dir);
        dir = make_temp_dir();
        setenv("RAYLAB_NAMED_TEMP", "1", 1);
        check_two_temporary_files(dir, 1);
        unsetenv("RAYLAB_NAMED_TEMP");
        remove_tree(dir);
    }
    /* No folder, no file: NULL with errno. */
    snprintf(target, sizeof target, "%s/no/such/out.tga", dir);
    errno = 0;
    ck_assert_ptr_null(platform_temp_create(target));
    ck_assert_int_ne(errno, 0);
    free(dir);
}
END_TEST

/* Debris of a killed run (a name the rule makes, unlocked) is removed
 * when the next temporary file for that target is made; names the rule
 * does not make are left alone. */
START_TEST(test_debris_is_swept)
{
    static const char *const debris[] = {".out.tga.raylab-abc123", ".out.tga.raylab-000000"};
    static const char *const kept[] = {".out.tga.raylab-abc12", ".out.tga.raylab-abc1234", ".out.tga.raylab-ab_123",
                                       ".other.tga.raylab-abc123", "out.tga.raylab-abc123"};
    char *dir = make_temp_dir(), path[4200], target[4200], listing[1000];
    size_t i;
    ck_assert_ptr_nonnull(dir);
    for (i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, debris[i]);
        ck_assert_int_eq(write_whole_file(path, "old", 3), 0);
    }
    for (i = 0; i < sizeof kept / sizeof kept[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, kept[i]);
        ck_assert_int_eq(write_whole_file(path, "keep", 4), 0);
    }
    snprintf(target, sizeof target, "%s/out.tga", dir);
    write_and_publish(platform_temp_create(target), "new");
    list_folder(dir, listing, sizeof listing);
    /* The ISO fallback cannot list a folder: it tries the numbered names. */
    if (is_posix())
        ck_assert_str_eq(listing, ".other.tga.raylab-abc123 .out.tga.raylab-ab_123 .out.tga.raylab-abc12 "
                                  ".out.tga.raylab-abc1234 out.tga out.tga.raylab-abc123");
    else
        ck_assert_str_eq(listing, ".other.tga.raylab-abc123 .out.tga.raylab-ab_123 .out.tga.raylab-abc12 "
                                  ".out.tga.raylab-abc123 .out.tga.raylab-abc1234 out.tga out.tga.raylab-abc123");
    remove_tree(dir);
    free(dir);
}
END_TEST

/* A temporary file another live process holds is not debris: a child
 * makes one and waits; the parent's sweep must leave it. */
START_TEST(test_live_temporary_file_is_kept)
{
    char *dir = make_temp_dir(), target[4200], listing[1000], byte = 0;
    int ready[2], go[2];
    pid_t child;
    if (!is_posix()) { /* the ISO fallback has no locks (docs/portability.md) */
        remove_tree(dir);
        free(dir);
        return;
    }
    snprintf(target, sizeof target, "%s/out.tga", dir);
    ck_assert_int_eq(pipe(ready), 0);
    ck_assert_int_eq(pipe(go), 0);
    setenv("RAYLAB_NAMED_TEMP", "1", 1);
    child = fork();
    ck_assert_int_ge(child, 0);
    if (child == 0) {
        platform_temp *t = platform_temp_create(target);
        (void)!write(ready[1], t ? "y" : "n", 1);
        (void)!read(go[0], &byte, 1);
        _exit(t ? 0 : 1);
    }
    ck_assert_int_eq(read(ready[0], &byte, 1), 1);
    ck_assert_int_eq(byte, 'y');
    write_and_publish(platform_temp_create(target), "parent");
    list_folder(dir, listing, sizeof listing);
    ck_assert_msg(strncmp(listing, ".out.tga.raylab-", 16) == 0 && strlen(listing) == 22 + 8,
                  "the child's temporary file is gone: '%s'", listing);
    ck_assert_int_eq(write(go[1], "x", 1), 1);
    waitpid(child, NULL, 0);
    /* Its process is gone: now it is debris, swept by the next run. */
    write_and_publish(platform_temp_create(target), "again");
    list_folder(dir, listing, sizeof listing);
    ck_assert_str_eq(listing, "out.tga");
    unsetenv("RAYLAB_NAMED_TEMP");
    close(ready[0]);
    close(ready[1]);
    close(go[0]);
    close(go[1]);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* An output name of 250 characters (the file system takes 255): the
 * temporary name is cut to fit, publishing works, and the cut name is
 * still recognised as debris. */
START_TEST(test_long_names)
{
    char *dir = make_temp_dir(), target[4400], base[251], path[4400], listing[1000];
    size_t i;
    for (i = 0; i < 246; i++)
        base[i] = (char)('a' + i % 26);
    memcpy(base + 246, ".tga", 5);
    snprintf(target, sizeof target, "%s/%s", dir, base);
    setenv("RAYLAB_NAMED_TEMP", "1", 1);
    write_and_publish(platform_temp_create(target), "long");
    /* A killed run's leftover under the cut name (255 bytes in all). */
    snprintf(path, sizeof path, "%s/.%.240s.raylab-000000", dir, base);
    ck_assert_int_eq(write_whole_file(path, "old", 3), 0);
    write_and_publish(platform_temp_create(target), "again");
    unsetenv("RAYLAB_NAMED_TEMP");
    list_folder(dir, listing, sizeof listing);
    ck_assert_str_eq(listing, base);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(test_file_kinds_and_links)
{
    char *dir = make_temp_dir(), file[4200], link1[4200], link2[4200], fifo[4200], none[4200], loop[4200];
    platform_file_kind kind;
    char *followed;
    snprintf(file, sizeof file, "%s/real.tga", dir);
    snprintf(link1, sizeof link1, "%s/link1.tga", dir);
    snprintf(link2, sizeof link2, "%s/link2.tga", dir);
    snprintf(fifo, sizeof fifo, "%s/fifo", dir);
    snprintf(none, sizeof none, "%s/none.tga", dir);
    snprintf(loop, sizeof loop, "%s/loop", dir);
    ck_assert_int_eq(write_whole_file(file, "x", 1), 0);
    ck_assert_int_eq(platform_file_kind_of(none, &kind), 0);
    ck_assert_int_eq(kind, PLATFORM_FILE_NONE);
    ck_assert_int_eq(platform_file_kind_of(file, &kind), 0);
    ck_assert_int_eq(kind, PLATFORM_FILE_REGULAR);
    ck_assert_int_eq(platform_same_file(file, file), 1);
    ck_assert_int_eq(platform_same_file(file, none), 0);
    ck_assert_int_eq(platform_check_writable(file), 0);
    ck_assert_int_eq(platform_check_writable(none), 0);
    snprintf(none, sizeof none, "%s/no/such.tga", dir);
    ck_assert_int_eq(platform_check_writable(none), -1);
    if (is_posix()) {
        char spelled[4300];
        ck_assert_int_eq(platform_file_kind_of(dir, &kind), 0);
        ck_assert_int_eq(kind, PLATFORM_FILE_DIRECTORY);
        ck_assert_int_eq(mkfifo(fifo, 0600), 0);
        ck_assert_int_eq(platform_file_kind_of(fifo, &kind), 0);
        ck_assert_int_eq(kind, PLATFORM_FILE_FIFO);
        /* link2 -> link1 -> real.tga (relative), followed to the end */
        ck_assert_int_eq(symlink("real.tga", link1), 0);
        ck_assert_int_eq(symlink(link1, link2), 0);
        followed = platform_follow_links(link2);
        ck_assert_str_eq(followed, file);
        free(followed);
        ck_assert_int_eq(platform_file_kind_of(link2, &kind), 0);
        ck_assert_int_eq(kind, PLATFORM_FILE_REGULAR);
        ck_assert_int_eq(platform_same_file(link2, file), 1);
        snprintf(spelled, sizeof spelled, "%s/./real.tga", dir);
        ck_assert_int_eq(platform_same_file(spelled, file), 1);
        /* a dangling link names a new file: its target */
        snprintf(none, sizeof none, "%s/dangling.tga", dir);
        ck_assert_int_eq(symlink("new.tga", none), 0);
        ck_assert_int_eq(platform_file_kind_of(none, &kind), 0);
        ck_assert_int_eq(kind, PLATFORM_FILE_NONE);
        followed = platform_follow_links(none);
        snprintf(spelled, sizeof spelled, "%s/new.tga", dir);
        ck_assert_str_eq(followed, spelled);
        free(followed);
        /* a loop of links */
        ck_assert_int_eq(symlink("loop", loop), 0);
        errno = 0;
        ck_assert_ptr_null(platform_follow_links(loop));
        ck_assert_int_eq(errno, ELOOP);
        ck_assert_int_eq(platform_file_kind_of(loop, &kind), -1);
    } else {
        followed = platform_follow_links(file);
        ck_assert_str_eq(followed, file);
        free(followed);
    }
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(test_no_interrupt_yet)
{
    ck_assert_int_eq(platform_interrupt_count(), 0);
    ck_assert_int_eq(platform_interrupt_status(), 130);
    ck_assert_str_eq(platform_interrupt_name(), "SIGINT");
    platform_interrupt_set_notice(0);
    platform_interrupt_set_notice(1);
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
    tcase_add_test(tc, test_debris_is_swept);
    tcase_add_test(tc, test_live_temporary_file_is_kept);
    tcase_add_test(tc, test_long_names);
    tcase_add_test(tc, test_file_kinds_and_links);
    tcase_add_test(tc, test_no_interrupt_yet);
    tcase_add_test(tc, test_array_sizes_that_wrap_are_refused);
    suite_add_tcase(s, tc);
    return s;
}

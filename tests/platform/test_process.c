/* Worker processes (src/platform/process.h): what posix_process.c must do
 * for -j, and that iso_process.c starts none. */
#include <check.h>
#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "platform/platform.h"
#include "platform/process.h"
#include "support.h"

static int is_posix(void) { return strcmp(platform_name(), "posix") == 0; }

/* Sends its process id, then answers each number with twice it, until the
 * stream ends; exits with 0. */
static int doubler(void *user, platform_link *parent)
{
    long pid = (long)getpid(), n;
    (void)user;
    if (platform_link_write(parent, &pid, sizeof pid) != 0)
        return 3;
    while (platform_link_read(parent, &n, sizeof n) == 0) {
        n *= 2;
        if (platform_link_write(parent, &n, sizeof n) != 0)
            return 4;
    }
    return 0;
}

static int exits_with(void *user, platform_link *parent)
{
    (void)parent;
    return *(const int *)user;
}

static long ask(platform_worker *w, long n)
{
    long answer = -1;
    ck_assert_int_eq(platform_link_write(platform_worker_link(w), &n, sizeof n), 0);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w), &answer, sizeof answer), 0);
    return answer;
}

START_TEST(test_processor_count)
{
    int n = platform_processor_count();
    if (is_posix())
        ck_assert_int_ge(n, 1);
    else
        ck_assert_int_eq(n, 1);
}
END_TEST

START_TEST(test_iso_starts_no_worker)
{
    char how[64];
    if (is_posix())
        return;
    ck_assert_ptr_null(platform_worker_start(doubler, NULL, NULL, 0));
    ck_assert_int_eq(platform_worker_reap(NULL, how, sizeof how), 1);
    ck_assert_str_eq(how, "was never started");
}
END_TEST

/* A worker answers through its pipes, exits with 0 when the parent hangs
 * up, and is reaped with that status. */
START_TEST(test_worker_talks_and_exits)
{
    platform_worker *w;
    char how[64];
    long pid = 0;
    if (!is_posix())
        return;
    w = platform_worker_start(doubler, NULL, NULL, 0);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w), &pid, sizeof pid), 0);
    ck_assert_int_ne(pid, (long)getpid());
    ck_assert_int_eq(ask(w, 21), 42);
    ck_assert_int_eq(ask(w, -7), -14);
    platform_worker_hang_up(w);
    ck_assert_int_eq(platform_worker_reap(w, how, sizeof how), 0);
    ck_assert_str_eq(how, "exited with status 0");
}
END_TEST

START_TEST(test_exit_status_is_told)
{
    platform_worker *w;
    char how[64];
    int status = 7;
    if (!is_posix())
        return;
    w = platform_worker_start(exits_with, &status, NULL, 0);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(platform_worker_reap(w, how, sizeof how), 1);
    ck_assert_str_eq(how, "exited with status 7");
}
END_TEST

/* A killed worker: the parent's wait says it is ready, the read says the
 * stream ended, and the reap says how. */
START_TEST(test_killed_worker_ends_its_stream)
{
    platform_worker *w;
    char how[64];
    int ready = 0;
    long pid, n;
    if (!is_posix())
        return;
    w = platform_worker_start(doubler, NULL, NULL, 0);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w), &pid, sizeof pid), 0);
    platform_worker_kill(w);
    while (platform_workers_wait(&w, 1, 1000, &ready) == 0)
        continue; /* until it is gone, however long that takes */
    ck_assert_int_eq(ready, 1);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w), &n, sizeof n), 1);
    /* Once it is gone (not yet reaped: its pipes may close a moment after
     * the first), writing to it fails instead of killing the parent with
     * SIGPIPE. */
    {
        siginfo_t info;
        ck_assert_int_eq(waitid(P_PID, (id_t)pid, &info, WEXITED | WNOWAIT), 0);
    }
    n = 1;
    ck_assert_int_eq(platform_link_write(platform_worker_link(w), &n, sizeof n), -1);
    ck_assert_int_eq(platform_worker_reap(w, how, sizeof how), 1);
    ck_assert_str_eq(how, "was killed by signal 9");
}
END_TEST

/* The stopping signals are the parent's to act on: a worker ignores them. */
START_TEST(test_worker_ignores_stopping_signals)
{
    platform_worker *w;
    char how[64];
    long pid;
    if (!is_posix())
        return;
    w = platform_worker_start(doubler, NULL, NULL, 0);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w), &pid, sizeof pid), 0);
    ck_assert_int_eq(kill((pid_t)pid, SIGINT), 0);
    ck_assert_int_eq(kill((pid_t)pid, SIGTERM), 0);
    ck_assert_int_eq(kill((pid_t)pid, SIGHUP), 0);
    ck_assert_int_eq(ask(w, 5), 10);
    platform_worker_hang_up(w);
    ck_assert_int_eq(platform_worker_reap(w, how, sizeof how), 0);
}
END_TEST

/* Two workers: the wait reports only the one that wrote; hanging up the
 * first ends it although the second, started after it, is alive (the
 * second holds no copy of the first one's pipes). */
START_TEST(test_two_workers_apart)
{
    platform_worker *w[2];
    char how[64];
    int ready[2] = {-1, -1};
    long pid[2];
    if (!is_posix())
        return;
    w[0] = platform_worker_start(doubler, NULL, NULL, 0);
    ck_assert_ptr_nonnull(w[0]);
    w[1] = platform_worker_start(doubler, NULL, w, 1);
    ck_assert_ptr_nonnull(w[1]);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w[0]), &pid[0], sizeof pid[0]), 0);
    ck_assert_int_eq(platform_link_read(platform_worker_link(w[1]), &pid[1], sizeof pid[1]), 0);
    ck_assert_int_ne(pid[0], pid[1]);
    {
        long n = 4;
        ck_assert_int_eq(platform_link_write(platform_worker_link(w[1]), &n, sizeof n), 0);
    }
    while (platform_workers_wait(w, 2, 1000, ready) == 0)
        continue;
    ck_assert_int_eq(ready[0], 0);
    ck_assert_int_eq(ready[1], 1);
    {
        long n = 0;
        ck_assert_int_eq(platform_link_read(platform_worker_link(w[1]), &n, sizeof n), 0);
        ck_assert_int_eq(n, 8);
    }
    platform_worker_hang_up(w[0]);
    ck_assert_int_eq(platform_worker_reap(w[0], how, sizeof how), 0);
    ck_assert_int_eq(ask(w[1], 3), 6);
    platform_worker_hang_up(w[1]);
    ck_assert_int_eq(platform_worker_reap(w[1], how, sizeof how), 0);
    ck_assert(platform_workers_cpu_seconds() >= 0.0);
}
END_TEST

Suite *suite_process(void)
{
    Suite *s = suite_create("process");
    TCase *tc = tcase_create("process");
    tcase_add_test(tc, test_processor_count);
    tcase_add_test(tc, test_iso_starts_no_worker);
    tcase_add_test(tc, test_worker_talks_and_exits);
    tcase_add_test(tc, test_exit_status_is_told);
    tcase_add_test(tc, test_killed_worker_ends_its_stream);
    tcase_add_test(tc, test_worker_ignores_stopping_signals);
    tcase_add_test(tc, test_two_workers_apart);
    suite_add_tcase(s, tc);
    return s;
}

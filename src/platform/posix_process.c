/* Worker processes on POSIX.1-2008 systems (process.h): fork after the
 * scene is prepared, a connected pair of sockets a worker (a two-way pipe
 * that can be written without SIGPIPE), poll to wait on all of them. */
#define _POSIX_C_SOURCE 200809L

#include "platform/process.h"

#include <errno.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* Writing to a side that is gone fails with EPIPE instead of raising
 * SIGPIPE, which would end the parent (whose SIGPIPE is the output's:
 * docs/output.md) or a worker before it could exit on its own. */
#ifndef MSG_NOSIGNAL
#define MSG_NOSIGNAL 0 /* (then SIGPIPE is ignored instead: platform_worker_start) */
#define RAYLAB_IGNORE_SIGPIPE 1
#endif

struct platform_link {
    int fd;        /* one end of the socket pair; -1 once closed */
    int can_write; /* 0 once this side has hung up */
};

struct platform_worker {
    pid_t pid;
    platform_link link; /* the parent's end */
};

int platform_processor_count(void)
{
#ifdef _SC_NPROCESSORS_ONLN
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n >= 1)
        return n > INT_MAX ? INT_MAX : (int)n;
#endif
    return 1;
}

double platform_workers_cpu_seconds(void)
{
    struct rusage used;
    if (getrusage(RUSAGE_CHILDREN, &used) != 0)
        return 0.0;
    return (double)used.ru_utime.tv_sec + 1e-6 * (double)used.ru_utime.tv_usec + (double)used.ru_stime.tv_sec +
           1e-6 * (double)used.ru_stime.tv_usec;
}

int platform_link_read(platform_link *link, void *data, size_t size)
{
    unsigned char *p = data;
    while (size > 0) {
        ssize_t n = link->fd < 0 ? 0 : read(link->fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return -1;
        if (n == 0)
            return 1;
        p += n;
        size -= (size_t)n;
    }
    return 0;
}

int platform_link_write(platform_link *link, const void *data, size_t size)
{
    const unsigned char *p = data;
    while (size > 0) {
        ssize_t n = link->fd < 0 || !link->can_write ? -1 : send(link->fd, p, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return -1;
        p += n;
        size -= (size_t)n;
    }
    return 0;
}

static void close_fd(int *fd)
{
    if (*fd >= 0)
        close(*fd);
    *fd = -1;
}

static void set_signal(int signal_number, void (*handler)(int))
{
    struct sigaction action;
    memset(&action, 0, sizeof action);
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    sigaction(signal_number, &action, NULL);
}

/* In the new process: keep only its own end of its own sockets, leave the
 * stopping signals to the parent, run, and leave without touching the
 * parent's stdio buffers or exit handlers (_exit). A write to a parent
 * that is gone fails, and the body returns. */
static void run_worker(platform_worker_body body, void *user, platform_worker *const *others, int other_count,
                       int pair[2], const sigset_t *mask)
{
    platform_link link;
    int i, status;
    for (i = 0; i < other_count; i++)
        close_fd(&others[i]->link.fd);
    close(pair[0]);
    set_signal(SIGINT, SIG_IGN);
    set_signal(SIGTERM, SIG_IGN);
    set_signal(SIGHUP, SIG_IGN);
    sigprocmask(SIG_SETMASK, mask, NULL);
    link.fd = pair[1];
    link.can_write = 1;
    status = body(user, &link);
    _exit(status);
}

platform_worker *platform_worker_start(platform_worker_body body, void *user, platform_worker *const *others,
                                       int other_count)
{
    platform_worker *w = malloc(sizeof *w);
    int pair[2], saved;
    sigset_t stopping, before;
    if (!w)
        return NULL;
    if (socketpair(AF_UNIX, SOCK_STREAM, 0, pair) != 0) {
        saved = errno;
        free(w);
        errno = saved;
        return NULL;
    }
#ifdef RAYLAB_IGNORE_SIGPIPE
    set_signal(SIGPIPE, SIG_IGN);
#endif
    /* Nothing buffered may be written twice (the worker never flushes, but
     * a stream flushed here is one less surprise). */
    fflush(NULL);
    /* Until the worker ignores them, a ctrl-c must not run the parent's
     * handler in it (a second one would remove the parent's temporary
     * file): the stopping signals wait, blocked, across the fork. */
    sigemptyset(&stopping);
    sigaddset(&stopping, SIGINT);
    sigaddset(&stopping, SIGTERM);
    sigaddset(&stopping, SIGHUP);
    sigprocmask(SIG_BLOCK, &stopping, &before);
    w->pid = fork();
    if (w->pid == 0)
        run_worker(body, user, others, other_count, pair, &before);
    saved = errno;
    sigprocmask(SIG_SETMASK, &before, NULL);
    close(pair[1]);
    if (w->pid < 0) {
        close(pair[0]);
        free(w);
        errno = saved;
        return NULL;
    }
    w->link.fd = pair[0];
    w->link.can_write = 1;
    return w;
}

platform_link *platform_worker_link(platform_worker *worker) { return &worker->link; }

int platform_workers_wait(platform_worker *const *workers, int count, int timeout_ms, int *ready)
{
    struct pollfd stack_fds[16], *fds;
    int i, n, found = 0;
    if (count <= 0)
        return -1;
    fds = count <= 16 ? stack_fds : malloc((size_t)count * sizeof *fds);
    if (!fds)
        return -1;
    for (i = 0; i < count; i++) {
        fds[i].fd = workers[i]->link.fd;
        fds[i].events = POLLIN;
        fds[i].revents = 0;
        ready[i] = 0;
    }
    n = poll(fds, (nfds_t)count, timeout_ms);
    if (n < 0 && errno == EINTR)
        n = 0;
    for (i = 0; n > 0 && i < count; i++) {
        if (fds[i].fd >= 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL))) {
            ready[i] = 1;
            found++;
        }
    }
    if (fds != stack_fds)
        free(fds);
    return n < 0 ? -1 : found;
}

/* Only this direction: what the worker sent can still be read. */
void platform_worker_hang_up(platform_worker *worker)
{
    if (worker->link.fd >= 0 && worker->link.can_write)
        shutdown(worker->link.fd, SHUT_WR);
    worker->link.can_write = 0;
}

void platform_worker_kill(platform_worker *worker) { kill(worker->pid, SIGKILL); }

int platform_worker_reap(platform_worker *worker, char *how, size_t size)
{
    int status = 0, result = 1;
    pid_t done;
    close_fd(&worker->link.fd);
    do
        done = waitpid(worker->pid, &status, 0);
    while (done < 0 && errno == EINTR);
    if (done < 0)
        snprintf(how, size, "could not be waited for (%s)", strerror(errno));
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        snprintf(how, size, "exited with status 0");
        result = 0;
    } else if (WIFEXITED(status))
        snprintf(how, size, "exited with status %d", WEXITSTATUS(status));
    else if (WIFSIGNALED(status))
        snprintf(how, size, "was killed by signal %d", WTERMSIG(status));
    else
        snprintf(how, size, "ended with wait status %d", status);
    free(worker);
    return result;
}

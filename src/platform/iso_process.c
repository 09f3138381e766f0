/* Worker processes in plain ISO C99 (process.h): C99 cannot start a
 * process, so there is one processor and no worker; the program renders in
 * its own process (docs/portability.md). */
#include "platform/process.h"

#include <stdio.h>

int platform_processor_count(void) { return 1; }

double platform_workers_cpu_seconds(void) { return 0.0; }

int platform_link_read(platform_link *link, void *data, size_t size)
{
    (void)link;
    (void)data;
    (void)size;
    return -1;
}

int platform_link_write(platform_link *link, const void *data, size_t size)
{
    (void)link;
    (void)data;
    (void)size;
    return -1;
}

platform_worker *platform_worker_start(platform_worker_body body, void *user, platform_worker *const *others,
                                       int other_count)
{
    (void)body;
    (void)user;
    (void)others;
    (void)other_count;
    return NULL;
}

platform_link *platform_worker_link(platform_worker *worker)
{
    (void)worker;
    return NULL;
}

int platform_workers_wait(platform_worker *const *workers, int count, int timeout_ms, int *ready)
{
    (void)workers;
    (void)count;
    (void)timeout_ms;
    (void)ready;
    return -1;
}

void platform_worker_hang_up(platform_worker *worker) { (void)worker; }

void platform_worker_kill(platform_worker *worker) { (void)worker; }

int platform_worker_reap(platform_worker *worker, char *how, size_t size)
{
    (void)worker;
    if (size > 0)
        snprintf(how, size, "was never started");
    return 1;
}

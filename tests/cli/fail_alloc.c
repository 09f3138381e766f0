/* A preloaded allocator for the allocation-failure test
 * (test_alloc_failures.sh): with RAYLAB_FAIL_ALLOC=N in the environment,
 * the Nth call of malloc, calloc or realloc in the process fails with
 * ENOMEM and every other succeeds; with RAYLAB_ALLOC_COUNT=FILE, the
 * number of calls is written to FILE at exit. glibc only (__libc_malloc). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

extern void *__libc_malloc(size_t size);
extern void *__libc_calloc(size_t count, size_t size);
extern void *__libc_realloc(void *block, size_t size);

static long calls, failing_call = -1;

static int this_call_fails(void)
{
    if (failing_call < 0) {
        const char *n = getenv("RAYLAB_FAIL_ALLOC");
        failing_call = n ? atol(n) : 0;
    }
    return ++calls == failing_call;
}

void *malloc(size_t size)
{
    if (this_call_fails()) {
        errno = ENOMEM;
        return NULL;
    }
    return __libc_malloc(size);
}

void *calloc(size_t count, size_t size)
{
    if (this_call_fails()) {
        errno = ENOMEM;
        return NULL;
    }
    return __libc_calloc(count, size);
}

void *realloc(void *block, size_t size)
{
    if (this_call_fails()) {
        errno = ENOMEM;
        return NULL;
    }
    return __libc_realloc(block, size);
}

__attribute__((destructor)) static void report_calls(void)
{
    const char *path = getenv("RAYLAB_ALLOC_COUNT");
    char text[32];
    int fd, length;
    if (!path)
        return;
    fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
        return;
    length = snprintf(text, sizeof text, "%ld\n", calls);
    (void)!write(fd, text, (size_t)length);
    close(fd);
}

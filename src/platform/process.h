/* Worker processes for rendering with several tracer processes
 * (docs/output.md, "Several processes"): the part of the platform layer
 * (platform.h) that starts copies of the program and talks to them through
 * two-way pipes. posix_process.c implements it with fork, socketpair and poll;
 * iso_process.c, for plain ISO C99, reports one processor and starts none.
 *
 * A worker is a copy of the parent made at the moment it starts: whatever
 * the parent had prepared (the scene, its hierarchy, image maps) is there,
 * shared copy-on-write, and never read again. The worker leaves SIGINT,
 * SIGTERM and SIGHUP to its parent (a terminal's ctrl-c reaches the whole
 * process group; the parent decides when to stop), never returns into the
 * parent's code and never runs its exit handlers or flushes its streams: it
 * writes nothing but its messages. */
#ifndef RAYLAB_PLATFORM_PROCESS_H
#define RAYLAB_PLATFORM_PROCESS_H

#include <stddef.h>

/* The processors online; 1 where the platform cannot tell. */
int platform_processor_count(void);

/* Processor seconds of the worker processes that have ended and been
 * reaped (platform_worker_reap), all of them together; 0 where the
 * platform cannot tell. */
double platform_workers_cpu_seconds(void);

/* One end of the two-way byte stream between a parent and a worker. */
typedef struct platform_link platform_link;

/* Reads exactly `size` bytes: 0; 1 at the end of the stream (the other
 * side is gone, even after part of the bytes); -1 on an error. */
int platform_link_read(platform_link *link, void *data, size_t size);
/* Writes all `size` bytes: 0, or -1 when the other side is gone (never a
 * SIGPIPE). */
int platform_link_write(platform_link *link, const void *data, size_t size);

typedef struct platform_worker platform_worker;

/* What a worker runs; it exits with the status body returns (0..125). */
typedef int (*platform_worker_body)(void *user, platform_link *parent);

/* Starts a worker that runs body(user, its end of the link). `others` are
 * the workers started before it and not yet reaped: the new one closes its
 * copies of their streams, so that each worker sees the end of its own
 * when the parent closes it (or dies). Returns NULL where the platform
 * cannot start processes (the ISO fallback: always) or when the system
 * refuses (errno set). */
platform_worker *platform_worker_start(platform_worker_body body, void *user, platform_worker *const *others,
                                       int other_count);

/* The parent's end of the worker's link. */
platform_link *platform_worker_link(platform_worker *worker);

/* Waits until at least one of the workers has something to read, or has
 * ended (its read then reports the end), or timeout_ms have passed, or a
 * signal came. Sets ready[i] to 1 for each such worker and 0 for the others;
 * returns how many are ready (0 on a timeout or a signal), or -1 on an
 * error. */
int platform_workers_wait(platform_worker *const *workers, int count, int timeout_ms, int *ready);

/* Closes the parent's end of the stream to the worker: the worker reads the
 * end of it and exits once it has finished what it was doing. */
void platform_worker_hang_up(platform_worker *worker);

/* Ends the worker at once (SIGKILL). */
void platform_worker_kill(platform_worker *worker);

/* Waits for the worker to end and frees it. Returns 0 when it exited with
 * status 0; otherwise 1, with how it ended in `how` ("exited with status 3",
 * "was killed by signal 9"). */
int platform_worker_reap(platform_worker *worker, char *how, size_t size);

#endif

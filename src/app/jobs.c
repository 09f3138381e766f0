/* Several tracer processes over one picture (docs/output.md, "Several
 * processes"). The parent has parsed and prepared the scene; each worker is
 * a copy of it (platform/process.h) that renders the blocks of rows it is
 * dealt and sends every finished row back through its pipe, with the row's
 * counts. The parent deals blocks on demand, so that a slow region does not
 * leave the others idle, and hands the rows, in order, to the one sink that
 * writes the output, the display and the progress line. Workers write
 * nothing else; the tracer stays single-threaded.
 *
 * Rows do not depend on which process renders them; their counts do only
 * through the anti-aliasing grid line a block's first row shares with the
 * row above, which both processes trace (render.h, "rows rendered apart").
 * The worker of the block below lists the samples of that line it traced
 * and what each cost, the worker of the block above says which it traced,
 * and the parent takes off the counts of those both traced: the statistics
 * are one process's, for any number of workers.
 *
 * A worker that dies has its block dealt to another; a block whose worker
 * dies twice, or a render whose workers are all gone, stops with an error
 * naming the rows lost. */
#include "app/app.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "platform/platform.h"
#include "platform/process.h"
#include "util/grow.h"

/* The parent waits this long at most before looking at the interrupt flag
 * again (a signal normally cuts the wait short at once). */
#define JOBS_WAIT_MS 250
/* Rows the parent holds while waiting for an earlier one: at most this many
 * bytes of pixels (but always a block a worker and one more). */
#define JOBS_WINDOW_BYTES (64L * 1024 * 1024)
#define JOBS_ERROR_MAX 1024
/* How often a worker without a progress line to feed still tells its
 * parent how far it is, to learn whether the parent is alive. */
#define JOBS_LIVENESS_SECONDS 0.25

enum { MESSAGE_ROW = 1, MESSAGE_ERROR = 2, MESSAGE_PIXELS = 3 };

/* What a worker sends before each row's bytes, or an error's text. Parent
 * and worker are the same program on the same machine: the layout is the
 * same at both ends. A row's pixels follow, then top_count samples of its
 * top grid line, then bottom_bytes bytes that tell which points of its
 * bottom grid line it traced. */
typedef struct row_message {
    int kind;
    int y;              /* the row; for an error, the length of its text */
    long top_count;     /* render_row_top_samples; for pixels, those done */
    long bottom_bytes;  /* render_row_bottom_traced, or 0 */
    render_stats stats; /* the row's counts, as this worker traced it */
} row_message;

/* ---- the worker ---- */

typedef struct worker_args {
    render_ctx *ctx;
    unsigned char *row, *bottom;
    long grid_columns;
    int width, first_row, row_end, block_rows;
    int number;      /* in the order started */
    int crash_after; /* the test hook: abort after sending this many rows; -1 never */
    int rows_sent;
    /* Pixels of the row being traced, sent every pixel_interval seconds;
     * the clock is read every `stride` pixels. Sent without a progress
     * line too (every JOBS_LIVENESS_SECONDS, the parent ignoring them): a
     * report that cannot be sent tells the worker that its parent is
     * gone, within a fraction of a second rather than at the end of a row
     * that may take minutes. */
    double pixel_interval, last_report, last_checked;
    int stride, countdown;
    platform_link *parent;
} worker_args;

static void send_error(platform_link *parent, const rl_error *err)
{
    row_message m;
    memset(&m, 0, sizeof m);
    m.kind = MESSAGE_ERROR;
    m.y = (int)strlen(err->message);
    if (platform_link_write(parent, &m, sizeof m) == 0)
        (void)platform_link_write(parent, err->message, (size_t)m.y);
}

/* Row y and what the parent needs of its grid lines: its top-line samples
 * (when it traced them afresh) and, for the last row of a block, which
 * points of its bottom line it traced. */
static int send_row(worker_args *a, platform_link *parent, int y, int last_of_block, const render_stats *counts)
{
    const render_line_sample *top = NULL;
    row_message m;
    memset(&m, 0, sizeof m);
    m.kind = MESSAGE_ROW;
    m.y = y;
    m.stats = *counts;
    if (a->grid_columns > 0) {
        top = render_row_top_samples(a->ctx, &m.top_count);
        if (last_of_block && y + 1 < a->row_end) {
            render_row_bottom_traced(a->ctx, a->bottom);
            m.bottom_bytes = a->grid_columns;
        }
    }
    if (platform_link_write(parent, &m, sizeof m) != 0 ||
        platform_link_write(parent, a->row, (size_t)a->width * 3) != 0 ||
        (m.top_count > 0 && platform_link_write(parent, top, (size_t)m.top_count * sizeof *top) != 0) ||
        (m.bottom_bytes > 0 && platform_link_write(parent, a->bottom, (size_t)m.bottom_bytes) != 0))
        return -1;
    return 0;
}

static int worker_render_block(worker_args *a, platform_link *parent, int block)
{
    int y = a->first_row + block * a->block_rows, end = y + a->block_rows;
    rl_error err;
    if (end > a->row_end || end < y)
        end = a->row_end;
    for (; y < end; y++) {
        render_stats before, after, counts;
        render_ctx_stats(a->ctx, &before);
        if (render_row(a->ctx, y, a->row, &err) != 0) {
            send_error(parent, &err);
            return -1;
        }
        render_ctx_stats(a->ctx, &after);
        render_stats_difference(&counts, &after, &before);
        if (send_row(a, parent, y, y + 1 == end, &counts) != 0)
            return -1;
        if (++a->rows_sent == a->crash_after)
            abort(); /* the test hook: a crash part-way through a block */
    }
    return 0;
}

/* The render's pixel hook in a worker: what the parent's progress line
 * shows within a slow row. As progress_pixel does, the clock is read every
 * pixel when pixels are slow and every 8th when they are fast; a lost
 * report is no loss (the row's own message is what counts). */
static void worker_pixel(void *user, int y, int x)
{
    worker_args *a = user;
    row_message m;
    double now;
    if (--a->countdown > 0)
        return;
    now = platform_seconds();
    if (a->pixel_interval > 0.0 && now - a->last_checked < 0.001 && a->stride < 8)
        a->stride *= 2;
    else if (now - a->last_checked > 0.01 && a->stride > 1)
        a->stride /= 2;
    a->countdown = a->stride;
    a->last_checked = now;
    if (now - a->last_report < a->pixel_interval)
        return;
    a->last_report = now;
    memset(&m, 0, sizeof m);
    m.kind = MESSAGE_PIXELS;
    m.y = y;
    m.top_count = x + 1;
    if (platform_link_write(a->parent, &m, sizeof m) != 0)
        _Exit(0); /* the parent is gone (process.h): no one to render for; _Exit
                   * runs no atexit handler of the parent's */
}

/* Renders each block the parent deals (its number, an int) until the
 * parent closes the stream. */
static int worker_main(void *user, platform_link *parent)
{
    worker_args *a = user;
    int block;
    /* A worker leaves the signals to the parent (process.h); were one to
     * reach it anyway, it would say nothing. */
    platform_interrupt_set_notice(0);
    render_ctx_record_top_lines(a->ctx);
    render_ctx_set_pixel_hook(a->ctx, worker_pixel, a);
    a->parent = parent;
    a->stride = a->countdown = 1;
    a->last_report = a->last_checked = platform_seconds();
    if (a->grid_columns > 0 && !(a->bottom = malloc((size_t)a->grid_columns)))
        return 5;
    for (;;) {
        int status = platform_link_read(parent, &block, sizeof block);
        if (status != 0)
            return status > 0 ? 0 : 3;
        if (a->crash_after == 0)
            abort(); /* the test hook: a crash before the first row */
        if (block < 0 || worker_render_block(a, parent, block) != 0)
            return 4;
    }
}

/* ---- the parent ---- */

typedef struct worker_slot {
    platform_worker *process;
    int number; /* in the order started, for messages and the test hook */
    int block;  /* the block it is rendering, -1 when idle */
    int rows_received;
    int killed; /* by the test hook: deal it nothing more */
} worker_slot;

/* A row received and waiting for the rows above it. */
typedef struct held_row {
    int ready;
    render_stats stats;
    render_line_sample *top; /* grid_columns of room, when needed */
    long top_count;
    unsigned char *bottom; /* grid_columns bytes, when needed */
    int has_bottom;
} held_row;

struct jobs {
    worker_args args; /* what every worker starts from */
    int block_count, started;
    worker_slot *workers;
    platform_worker **processes; /* the live ones, for waiting */
    int *ready;
    int live;

    int next_block; /* the first block never dealt */
    int *deaths;    /* per block: workers that died rendering it */
    int *redo;      /* blocks to deal again, after a death */
    int redo_count;

    /* A ring of window_blocks blocks of rows from the block of next_row. */
    int window_blocks, ring_rows;
    unsigned char *ring_pixels, *discard;
    held_row *held;
    int next_row;           /* the next row to hand to the sink */
    unsigned char *above;   /* the bottom line traced by row next_row - 1 */
    int above_known;
    render_stats stats, traced_again;

    int kill_number, kill_after_rows; /* the test hook (RAYLAB_TEST_KILL_WORKER) */
    jobs_pixel_sink pixels;
    int pixels_wanted; /* a progress line: hand the reports on */
    void *pixels_user;
};

static int block_first_row(const jobs *j, int block) { return j->args.first_row + block * j->args.block_rows; }

static int block_end_row(const jobs *j, int block)
{
    int end = block_first_row(j, block) + j->args.block_rows;
    return end > j->args.row_end ? j->args.row_end : end;
}

static int block_of_row(const jobs *j, int y) { return (y - j->args.first_row) / j->args.block_rows; }

static size_t row_bytes(const jobs *j) { return (size_t)j->args.width * 3; }

static held_row *held_row_of(jobs *j, int y) { return &j->held[(y - j->args.first_row) % j->ring_rows]; }

static unsigned char *pixels_of(jobs *j, int y)
{
    return j->ring_pixels + (size_t)((y - j->args.first_row) % j->ring_rows) * row_bytes(j);
}

/* Rows a block. A block's first row traces again the grid line it shares
 * with the row above (at anti-aliasing levels 1 to 4): a part of the work
 * that falls as 1/K. The last block to finish leaves the other workers idle
 * for half a block on average: a part that grows as n K / rows. Their sum is
 * least near K = sqrt(rows / n) (docs/performance.md has the figures). */
static int choose_block_rows(int rows, int processes)
{
    long k = 1;
    while ((k + 1) * (k + 1) * processes <= rows)
        k++;
    return k < 4 ? 4 : k > 32 ? 32 : (int)k;
}

/* The test hooks, built only into test builds (tests/cli/test_jobs_faults.sh):
 * RAYLAB_TEST_KILL_WORKER=K:M makes the parent kill worker K (numbered
 * from 0 in the order started; "all" for every one) with SIGKILL once it has
 * received M rows from it; RAYLAB_TEST_CRASH_WORKER=K:M makes worker K
 * abort right after sending its M-th row (0: on being dealt its first
 * block). Each returns the worker number (-1 for all), or -2 when unset. */
static int read_test_hook(const char *name, int *rows)
{
#ifdef RAYLAB_TEST_HOOKS
    const char *hook = getenv(name);
    const char *colon = hook ? strchr(hook, ':') : NULL;
    int number;
    if (!colon)
        return -2;
    number = strncmp(hook, "all:", 4) == 0 ? -1 : atoi(hook);
    *rows = atoi(colon + 1);
    if (number < 0)
        fprintf(stderr, "raylab: warning: test hook %s: every worker, after %d rows\n", name, *rows);
    else
        fprintf(stderr, "raylab: warning: test hook %s: worker %d, after %d rows\n", name, number, *rows);
    return number;
#else
    (void)name;
    (void)rows;
    return -2;
#endif
}

static void apply_test_hook(jobs *j, worker_slot *w)
{
    if (j->kill_number == -2 || (j->kill_number >= 0 && j->kill_number != w->number))
        return;
    if (w->rows_received == j->kill_after_rows && !w->killed) {
        platform_worker_kill(w->process);
        w->killed = 1;
    }
}

/* Room for a row's pixels, its bottom grid line, or an error's text. */
static size_t discard_bytes(const jobs *j)
{
    size_t bytes = row_bytes(j) > JOBS_ERROR_MAX ? row_bytes(j) : JOBS_ERROR_MAX;
    return (size_t)j->args.grid_columns > bytes ? (size_t)j->args.grid_columns : bytes;
}

static int allocate_window(jobs *j, int processes)
{
    size_t block_bytes = (size_t)j->args.block_rows * row_bytes(j);
    j->window_blocks = 2 * processes + 2;
    if ((size_t)j->window_blocks > (size_t)JOBS_WINDOW_BYTES / block_bytes)
        j->window_blocks = (int)((size_t)JOBS_WINDOW_BYTES / block_bytes);
    if (j->window_blocks < processes + 1)
        j->window_blocks = processes + 1;
    if (j->window_blocks > j->block_count)
        j->window_blocks = j->block_count;
    j->ring_rows = j->window_blocks * j->args.block_rows;
    j->ring_pixels = rl_malloc_array((size_t)j->ring_rows, row_bytes(j));
    j->held = calloc((size_t)j->ring_rows, sizeof *j->held);
    j->discard = malloc(discard_bytes(j));
    j->deaths = calloc((size_t)j->block_count, sizeof *j->deaths);
    j->redo = rl_malloc_array((size_t)j->block_count, sizeof *j->redo);
    j->workers = rl_malloc_array((size_t)processes, sizeof *j->workers);
    j->processes = rl_malloc_array((size_t)processes, sizeof *j->processes);
    j->ready = rl_malloc_array((size_t)processes, sizeof *j->ready);
    if (j->args.grid_columns > 0)
        j->above = malloc((size_t)j->args.grid_columns);
    return j->ring_pixels && j->held && j->discard && j->deaths && j->redo && j->workers && j->processes &&
                   j->ready && (j->args.grid_columns == 0 || j->above)
               ? 0
               : -1;
}

static void free_jobs(jobs *j)
{
    int i;
    for (i = 0; j->held && i < j->ring_rows; i++) {
        free(j->held[i].top);
        free(j->held[i].bottom);
    }
    free(j->held);
    free(j->ring_pixels);
    free(j->discard);
    free(j->deaths);
    free(j->redo);
    free(j->workers);
    free(j->processes);
    free(j->ready);
    free(j->above);
    free(j);
}

static void describe_start_failure(rl_error *err, int started, int wanted)
{
    const char *why = errno ? strerror(errno) : "this build's platform layer cannot start processes";
    if (started == 0)
        rl_error_set(err, srcloc_file("raylab"), "cannot start worker processes (%s)", why);
    else
        rl_error_set(err, srcloc_file("raylab"), "started %d of %d worker processes (%s)", started, wanted, why);
}

static void start_processes(jobs *j, int processes, rl_error *err)
{
    int i, crash_rows = -1, crash = read_test_hook("RAYLAB_TEST_CRASH_WORKER", &crash_rows);
    for (i = 0; i < processes; i++) {
        platform_worker *p;
        j->args.number = i;
        j->args.crash_after = crash == -1 || crash == i ? crash_rows : -1;
        errno = 0;
        p = platform_worker_start(worker_main, &j->args, j->processes, j->live);
        if (!p) {
            describe_start_failure(err, i, processes);
            return;
        }
        j->workers[i].process = p;
        j->workers[i].number = i;
        j->workers[i].block = -1;
        j->workers[i].rows_received = 0;
        j->workers[i].killed = 0;
        j->processes[j->live++] = p;
    }
}

jobs *jobs_start(render_ctx *ctx, unsigned char *row, int width, int first_row, int row_end, int block_rows,
                 int processes, double pixel_interval, rl_error *err)
{
    jobs *j = calloc(1, sizeof *j);
    err->message[0] = '\0';
    if (!j) {
        rl_error_set(err, srcloc_file("raylab"), "out of memory for the worker processes");
        return NULL;
    }
    j->args.ctx = ctx;
    j->args.row = row;
    j->args.grid_columns = render_grid_columns(ctx);
    j->args.width = width;
    j->args.first_row = first_row;
    j->args.row_end = row_end;
    j->args.block_rows = block_rows > 0 ? block_rows : choose_block_rows(row_end - first_row, processes);
    j->args.pixel_interval = pixel_interval >= 0.0 ? pixel_interval : JOBS_LIVENESS_SECONDS;
    j->pixels_wanted = pixel_interval >= 0.0;
    j->block_count = (int)(((long)row_end - first_row + j->args.block_rows - 1) / j->args.block_rows);
    j->next_row = first_row;
    if (processes > j->block_count)
        processes = j->block_count;
    if (processes < 2 || allocate_window(j, processes) != 0) {
        if (processes >= 2)
            rl_error_set(err, srcloc_file("raylab"), "out of memory for the rows of %d processes", processes);
        free_jobs(j);
        return NULL;
    }
    start_processes(j, processes, err);
    j->started = j->live;
    if (j->live == 0) {
        free_jobs(j);
        return NULL;
    }
    j->kill_number = read_test_hook("RAYLAB_TEST_KILL_WORKER", &j->kill_after_rows);
    return j;
}

int jobs_process_count(const jobs *j) { return j->started; }

void jobs_stats(const jobs *j, render_stats *out, render_stats *traced_again)
{
    *out = j->stats;
    *traced_again = j->traced_again;
}

/* The next block to deal: one whose worker died first, then the next in
 * order, as long as it is within the window of rows the parent holds. */
static int next_block_to_deal(jobs *j)
{
    int i, lowest = 0;
    if (j->redo_count > 0) {
        int b;
        for (i = 1; i < j->redo_count; i++)
            if (j->redo[i] < j->redo[lowest])
                lowest = i;
        b = j->redo[lowest];
        j->redo[lowest] = j->redo[--j->redo_count];
        return b;
    }
    if (j->next_block < j->block_count && j->next_block < block_of_row(j, j->next_row) + j->window_blocks)
        return j->next_block++;
    return -1;
}

/* Gives each idle worker a block. A worker that cannot be written to has
 * died: its block is dealt again when its stream ends. */
static void deal_blocks(jobs *j)
{
    int i;
    for (i = 0; i < j->live; i++) {
        worker_slot *w = &j->workers[i];
        if (w->block >= 0 || w->killed)
            continue;
        w->block = next_block_to_deal(j);
        if (w->block < 0)
            return;
        (void)platform_link_write(platform_worker_link(w->process), &w->block, sizeof w->block);
        if (j->kill_after_rows == 0)
            apply_test_hook(j, w);
    }
}

static void describe_rows(char *buffer, size_t size, int first, int end)
{
    if (end - first == 1)
        snprintf(buffer, size, "row %d", first);
    else
        snprintf(buffer, size, "rows %d to %d", first, end - 1);
}

/* Worker i's stream has ended: reap it and deal its block again, unless a
 * worker died on that block before or no worker is left. */
static int worker_ended(jobs *j, int i, rl_error *err)
{
    worker_slot w = j->workers[i];
    char how[128], rows[64];
    platform_worker_reap(w.process, how, sizeof how);
    j->workers[i] = j->workers[--j->live];
    j->processes[i] = j->processes[j->live];
    if (w.block >= 0) {
        describe_rows(rows, sizeof rows, block_first_row(j, w.block), block_end_row(j, w.block));
        if (++j->deaths[w.block] >= 2) {
            rl_error_set(err, srcloc_file("raylab"),
                         "%s are lost: worker process %d %s rendering them, as had the one before it", rows,
                         w.number, how);
            return -1;
        }
        j->redo[j->redo_count++] = w.block;
        if (j->live > 0)
            fprintf(stderr, "raylab: warning: worker process %d %s rendering %s; dealing them again\n", w.number,
                    how, rows);
    } else if (j->next_row < j->args.row_end) {
        fprintf(stderr, "raylab: warning: worker process %d %s\n", w.number, how);
    }
    if (j->live == 0 && j->next_row < j->args.row_end) {
        describe_rows(rows, sizeof rows, j->next_row, j->args.row_end);
        rl_error_set(err, srcloc_file("raylab"), "%s are lost: every worker process has ended (the last %s)", rows,
                     how);
        return -1;
    }
    return 0;
}

/* A worker's error (out of memory while tracing a row) ends the render as
 * it would in one process. */
static int worker_failed(const worker_slot *w, const row_message *m, char *text, rl_error *err)
{
    int length = m->y < 0 ? 0 : m->y >= JOBS_ERROR_MAX ? JOBS_ERROR_MAX - 1 : m->y;
    if (platform_link_read(platform_worker_link(w->process), text, (size_t)length) != 0)
        length = 0;
    text[length] = '\0';
    rl_error_set(err, srcloc_file("raylab"), "%s", length ? text : "a worker process failed");
    return -1;
}

static int unexpected(worker_slot *w, rl_error *err)
{
    platform_worker_kill(w->process);
    rl_error_set(err, srcloc_file("raylab"), "worker process %d sent a message the parent did not expect",
                 w->number);
    return -1;
}

/* Reads the grid-line parts of a row message into h (or, for a row handed
 * on already, into nothing). 0, 1 when the stream ended, -1 when out of
 * memory. */
static int receive_lines(jobs *j, platform_link *link, const row_message *m, held_row *h)
{
    size_t top_bytes = (size_t)m->top_count * sizeof *h->top;
    if (h && m->top_count > 0 && !h->top && !(h->top = rl_malloc_array((size_t)j->args.grid_columns, sizeof *h->top)))
        return -1;
    if (h && m->bottom_bytes > 0 && !h->bottom && !(h->bottom = malloc((size_t)j->args.grid_columns)))
        return -1;
    if (h) {
        h->top_count = m->top_count;
        h->has_bottom = m->bottom_bytes > 0;
        if ((top_bytes > 0 && platform_link_read(link, h->top, top_bytes) != 0) ||
            (m->bottom_bytes > 0 && platform_link_read(link, h->bottom, (size_t)m->bottom_bytes) != 0))
            return 1;
        return 0;
    }
    /* dropped: read through the scratch row, a part at a time */
    while (top_bytes > 0) {
        size_t part = top_bytes < row_bytes(j) ? top_bytes : row_bytes(j);
        if (platform_link_read(link, j->discard, part) != 0)
            return 1;
        top_bytes -= part;
    }
    return m->bottom_bytes > 0 && platform_link_read(link, j->discard, (size_t)m->bottom_bytes) != 0 ? 1 : 0;
}

/* Reads one message from worker i. 0, or -1 with err when the render
 * cannot go on. */
static int receive(jobs *j, int i, rl_error *err)
{
    worker_slot *w = &j->workers[i];
    platform_link *link = platform_worker_link(w->process);
    held_row *h = NULL;
    row_message m;
    int status;
    if (platform_link_read(link, &m, sizeof m) != 0)
        return worker_ended(j, i, err);
    if (m.kind == MESSAGE_ERROR)
        return worker_failed(w, &m, (char *)j->discard, err);
    if (m.kind == MESSAGE_PIXELS) {
        /* only the row the progress line waits for */
        if (j->pixels && j->pixels_wanted && m.y == j->next_row && m.top_count > 0 && m.top_count <= j->args.width)
            j->pixels(j->pixels_user, m.y, (int)m.top_count - 1);
        return 0;
    }
    if (m.kind != MESSAGE_ROW || w->block < 0 || m.y < block_first_row(j, w->block) ||
        m.y >= block_end_row(j, w->block) || m.top_count < 0 || m.top_count > j->args.grid_columns ||
        (m.bottom_bytes != 0 && m.bottom_bytes != j->args.grid_columns))
        return unexpected(w, err);
    /* A row handed on already (its block is being rendered again) is read
     * and dropped: its place in the ring may hold a later row now. */
    if (m.y >= j->next_row)
        h = held_row_of(j, m.y);
    if (platform_link_read(link, h ? pixels_of(j, m.y) : j->discard, row_bytes(j)) != 0)
        return worker_ended(j, i, err);
    status = receive_lines(j, link, &m, h);
    if (status > 0)
        return worker_ended(j, i, err);
    if (status < 0) {
        rl_error_set(err, srcloc_file("raylab"), "out of memory for the rows of the worker processes");
        return -1;
    }
    if (h) {
        h->stats = m.stats;
        h->ready = 1;
    }
    if (m.y == block_end_row(j, w->block) - 1)
        w->block = -1;
    w->rows_received++;
    apply_test_hook(j, w);
    return 0;
}

/* Row y's counts as one process rendering in turn counts them: less the
 * samples of its top grid line that the row above traced too. */
static void one_process_counts(jobs *j, int y, const held_row *h, render_stats *counts)
{
    *counts = h->stats;
    if (h->top_count > 0 && j->above_known && y > j->args.first_row) {
        render_stats shared;
        render_shared_line_counts(h->top, h->top_count, j->above, &shared);
        render_stats_difference(counts, counts, &shared);
        render_stats_add(&j->traced_again, &shared);
    }
}

/* Hands the rows that are next in order to the sink; stops at an
 * interrupt (the rows handed on are the output's). */
static int hand_on_rows(jobs *j, jobs_row_sink sink, void *user, rl_error *err)
{
    while (j->next_row < j->args.row_end && held_row_of(j, j->next_row)->ready) {
        held_row *h = held_row_of(j, j->next_row);
        render_stats counts;
        if (platform_interrupt_count())
            return 0;
        if (sink(user, j->next_row, pixels_of(j, j->next_row), err) != 0)
            return -1;
        one_process_counts(j, j->next_row, h, &counts);
        render_stats_add(&j->stats, &counts);
        j->above_known = h->has_bottom;
        if (h->has_bottom) {
            unsigned char *swap = j->above;
            j->above = h->bottom;
            h->bottom = swap;
        }
        h->ready = 0;
        h->top_count = 0;
        h->has_bottom = 0;
        j->next_row++;
    }
    return 0;
}

int jobs_run(jobs *j, jobs_row_sink sink, jobs_pixel_sink pixels, void *user, void *pixels_user, rl_error *err)
{
    j->pixels = pixels;
    j->pixels_user = pixels_user;
    deal_blocks(j);
    while (j->next_row < j->args.row_end && !platform_interrupt_count()) {
        int i, ready = platform_workers_wait(j->processes, j->live, JOBS_WAIT_MS, j->ready);
        if (ready < 0) {
            rl_error_set(err, srcloc_file("raylab"), "cannot wait for the worker processes");
            return -1;
        }
        /* From the last: a worker that ended is replaced by the last one,
         * which has had its turn. */
        for (i = j->live - 1; ready > 0 && i >= 0; i--)
            if (j->ready[i] && receive(j, i, err) != 0)
                return -1;
        if (hand_on_rows(j, sink, user, err) != 0)
            return -1;
        deal_blocks(j);
    }
    return 0;
}

void jobs_end(jobs *j)
{
    char how[128];
    int i;
    if (!j)
        return;
    /* Idle workers exit when their stream ends; busy ones (an interrupt, an
     * error) are stopped at once: nothing they would send is wanted. */
    for (i = 0; i < j->live; i++) {
        platform_worker_hang_up(j->workers[i].process);
        if (j->workers[i].block >= 0)
            platform_worker_kill(j->workers[i].process);
    }
    for (i = 0; i < j->live; i++)
        platform_worker_reap(j->workers[i].process, how, sizeof how);
    free_jobs(j);
}

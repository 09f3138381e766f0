/* The program (3.2): read the command line and the scene, render the rows
 * into the output and the display, stop cleanly on ctrl-c. */
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "geom/world.h"
#include "platform/platform.h"
#include "platform/process.h"
#include "raylab/display.h"
#include "raylab/options.h"
#include "raylab/parser.h"
#include "util/grow.h"

/* ctrl-c (3.2), SIGTERM and SIGHUP are the platform layer's
 * (platform/platform.h): the first asks the render to stop after the
 * current row, the second exits at once and any earlier image stays as it
 * was (docs/output.md). */

/* ---- the job: what to render where ---- */

typedef struct job {
    const options *opts;
    scene *scene;
    render_settings settings;
    image_format format;
    int display_mode;
    int row_begin, row_end; /* picture rows to render, end exclusive */
    int processes, block_rows; /* -j, and --block-rows (0 when not given) */
} job;

static void print_warning(void *user, srcloc loc, const char *message)
{
    rl_diagnostics_print_to_stderr(user, loc, message);
}

static void apply_overrides(job *j)
{
    const options *o = j->opts;
    render_settings *rs = &j->settings;
    render_settings_from_globals(rs, &j->scene->globals);
    if (o->has_width)
        rs->width = o->width;
    if (o->has_height)
        rs->height = o->height;
    if (o->has_recdepth)
        rs->recdepth = o->recdepth;
    if (o->has_aa_level)
        rs->aa_level = o->aa_level;
    if (o->has_aa_threshold)
        rs->aa_threshold = o->aa_threshold;
    if (o->has_aa_jitter)
        rs->aa_jitter = o->aa_jitter;
    if (o->has_quickscan)
        rs->quickscan = o->quickscan;
    if (o->has_weight_cutoff)
        rs->weight_cutoff = o->weight_cutoff;
    if (o->has_gamma)
        rs->srgb = o->srgb;
    scene_set_image_maps_srgb(j->scene, rs->srgb);
    j->display_mode = o->has_display ? o->display : j->scene->globals.display;
}

/* -f, then the scene's `format`, then the output's extension, then iff. */
static image_format choose_format(const job *j)
{
    image_format f;
    if (j->opts->has_format)
        return j->opts->format;
    if (j->scene->globals.given & GIVEN_FORMAT)
        return j->scene->globals.format;
    if (j->opts->output && image_format_from_extension(j->opts->output, &f) == 0)
        return f;
    return IMAGE_FORMAT_IFF;
}

/* The output's name says one format and another is written: a warning
 * naming both; -f, then the scene's `format`, still decides. */
static void warn_format_disagreement(const job *j)
{
    const char *output = j->opts->output;
    char message[400];
    image_format named;
    if (j->format == IMAGE_FORMAT_NONE || !output || strcmp(output, "-") == 0 ||
        image_format_from_extension(output, &named) != 0 || named == j->format)
        return;
    if (j->opts->has_format) {
        snprintf(message, sizeof message, "the name says %s, but -f%s writes %s (-f decides)",
                 image_format_name(named), image_format_name(j->format), image_format_name(j->format));
        rl_diagnostics_print_to_stderr(NULL, srcloc_file(output), message);
    } else {
        snprintf(message, sizeof message, "`format %s` writes %s, but the output %s says %s (-f decides)",
                 image_format_name(j->format), image_format_name(j->format), output, image_format_name(named));
        rl_diagnostics_print_to_stderr(NULL, j->scene->globals.format_loc, message);
    }
}

/* Never the input (docs/output.md): a file RayLab writes must not be the
 * scene, an image map or a mesh file it reads, however spelt (the same
 * device and inode). */
static int check_not_an_input(const job *j, const char *path, rl_error *err)
{
    const scene *s = j->scene;
    int i, same;
    if (strcmp(path, "-") == 0)
        return 0;
    same = strcmp(j->opts->input, "-") == 0 ? platform_same_file_as_stdin(path)
                                              : platform_same_file(path, j->opts->input);
    if (same) {
        rl_error_set(err, srcloc_file(path), "this is the scene file%s%s: writing it would destroy the scene",
                     strcmp(j->opts->input, "-") == 0 ? " (standard input reads it)" : " ",
                     strcmp(j->opts->input, "-") == 0 ? "" : j->opts->input);
        return -1;
    }
    for (i = 0; i < s->input_file_count; i++) {
        if (platform_same_file(path, s->input_files[i])) {
            rl_error_set(err, srcloc_file(path), "this is the %s %s, which the scene reads: writing it would destroy it",
                         s->input_file_kinds[i], s->input_files[i]);
            return -1;
        }
    }
    return 0;
}

/* --stats=FILE is checked like the output, before any work. */
static int check_stats_file(job *j, rl_error *err, int *status)
{
    const char *stats = j->opts->stats_file, *output = j->format == IMAGE_FORMAT_NONE ? NULL : j->opts->output;
    *status = EXIT_RAYLAB_USAGE;
    if (!stats)
        return 0;
    if (output && (strcmp(stats, output) == 0 || platform_same_file(stats, output))) {
        rl_error_set(err, srcloc_file(output_name(stats)), "--stats and -o name the same file");
        return -1;
    }
    if (check_not_an_input(j, stats, err) != 0)
        return -1;
    return output_destination_check(stats, "the statistics file", 0, err, status);
}

static int check_output(job *j, rl_error *err, int *status)
{
    long max_side;
    int height = j->row_end - j->row_begin;
    const char *output = j->opts->output ? j->opts->output : "raylab";
    *status = EXIT_RAYLAB_USAGE;
    if (j->format == IMAGE_FORMAT_NONE)
        return check_stats_file(j, err, status);
    if (!j->opts->output && !j->opts->check) { /* --check needs no output */
        rl_error_set(err, srcloc_file("raylab"), "no output file: give -o<file>, or -fnone to render without one");
        return -1;
    }
    if (j->opts->output && check_not_an_input(j, j->opts->output, err) != 0)
        return -1;
    *status = EXIT_RAYLAB_ERROR;
    if (!image_format_available(j->format)) {
        rl_error_set(err, srcloc_file(output_name(output)),
                     "%s output is not available in this build: rebuild RayLab with libpng-dev installed",
                     image_format_name(j->format));
        return -1;
    }
    max_side = image_format_max_dimension(j->format);
    if (j->settings.width > max_side || height > max_side) {
        rl_error_set(err, srcloc_file(output_name(output)),
                     "a %d x %d picture is too large for %s, which stores at most %ld pixels a side",
                     j->settings.width, height, image_format_name(j->format), max_side);
        return -1;
    }
    if (j->opts->output) {
        if (output_destination_check(j->opts->output, "the output", j->opts->resume, err, status) != 0)
            return -1;
        warn_format_disagreement(j);
    }
    return check_stats_file(j, err, status);
}

static int job_setup(job *j, rl_error *err, int *status)
{
    apply_overrides(j);
    j->format = choose_format(j);
    j->processes = j->opts->has_jobs ? j->opts->jobs : platform_processor_count();
    j->block_rows = j->opts->block_rows; /* 0: jobs.c chooses */
    j->row_begin = 0;
    j->row_end = j->settings.height;
    if (j->opts->has_rows) {
        if (j->opts->row_end > j->settings.height) {
            rl_error_set(err, srcloc_file("raylab"), "--rows=%d:%d goes past the picture's %d rows",
                         j->opts->row_begin, j->opts->row_end, j->settings.height);
            *status = EXIT_RAYLAB_USAGE;
            return -1;
        }
        j->row_begin = j->opts->row_begin;
        j->row_end = j->opts->row_end;
    }
    if (check_output(j, err, status) != 0)
        return -1;
    if (j->display_mode != 0 && !display_find(j->display_mode)) {
        char why[256], warning[320];
        display_unavailable_message(j->display_mode, why, sizeof why);
        if (j->opts->has_display) {
            rl_error_set(err, srcloc_file("raylab"), "%s", why);
            *status = EXIT_RAYLAB_USAGE;
            return -1;
        }
        /* A scene's Globals asking for a display this build lacks is a
         * warning, as when the display cannot open (open_display). */
        snprintf(warning, sizeof warning, "%s; rendering without the display", why);
        rl_diagnostics_print_to_stderr(NULL, j->scene->globals.display_loc, warning);
        j->display_mode = 0;
    }
    return 0;
}

/* ---- the render loop ---- */

typedef struct run_state {
    job *job;
    render_ctx *ctx;
    output_file out;
    int has_output;
    display *display;
    unsigned char *row;
    int first_row; /* the first row this process renders (after a resume) */
    int rows_done; /* rows in the output so far */
    progress progress;
    jobs *jobs;        /* the worker processes, when there are */
    int processes;     /* the tracer processes that rendered */
    render_stats stats; /* their counts, summed */
    render_stats traced_again; /* what workers traced twice */
} run_state;

/* A display asked for with -d that cannot open is an error; one a scene's
 * Globals ask for is a warning, since a preview is not worth losing a
 * render over (the scene may come from a machine with a screen). */
static int open_display(run_state *st, rl_error *err)
{
    job *j = st->job;
    if (j->display_mode == 0)
        return 0;
    st->display = display_open(display_find(j->display_mode), j->settings.width, j->row_end - j->row_begin,
                               j->opts->input, err);
    if (st->display)
        return 0;
    if (j->opts->has_display)
        return -1;
    fprintf(stderr, "raylab: warning: %s; rendering without the display\n", err->message);
    return 0;
}

/* A row of the earlier file that is cut short: a warning, and -c goes on
 * from the last whole row. */
static void warn_truncated(const rl_error *err)
{
    char message[RL_MESSAGE_MAX + 64];
    snprintf(message, sizeof message, "%s; -c continues from there", err->message);
    rl_diagnostics_print_to_stderr(NULL, err->loc, message);
}

/* -c: copies the rows an interrupted render left in the output, reading
 * every one of them, so that a damaged file is never taken for a whole one. */
static int resume_rows(run_state *st, rl_error *err, int *complete)
{
    job *j = st->job;
    const char *target = j->opts->output;
    image_reader *reader;
    int rows, width, total = j->row_end - j->row_begin, y, truncated = 0;
    *complete = 0;
    if (!platform_path_exists(target)) {
        fprintf(stderr, "raylab: %s does not exist yet: rendering it whole\n", target);
        return 0;
    }
    reader = image_reader_open_partial(target, j->format, err);
    if (!reader)
        return -1;
    width = image_reader_width(reader);
    rows = image_reader_height(reader);
    if (width != j->settings.width || rows > total) {
        rl_error_set(err, srcloc_file(target), "cannot continue: it is %d x %d but this render is %d x %d", width, rows,
                     j->settings.width, total);
        image_reader_close(reader);
        return -1;
    }
    for (y = 0; y < rows && !truncated; y++) {
        if (image_reader_read_row(reader, st->row, err) != 0) {
            if (!image_reader_truncated(reader)) {
                image_reader_close(reader);
                return -1;
            }
            warn_truncated(err);
            truncated = 1;
            rows = y;
        } else if (output_write_row(&st->out, st->row, err) != 0) {
            image_reader_close(reader);
            return -1;
        }
    }
    image_reader_close(reader);
    *complete = rows == total;
    st->rows_done = rows;
    st->first_row = rows;
    return 0;
}

/* The test hook (--interrupt-after=N[:SIGNAL]): the signal comes after
 * this run's Nth row, as if sent during the next one. */
static void interrupt_hook(const run_state *st, int y)
{
    const options *o = st->job->opts;
    if (o->interrupt_after > 0 && y + 1 - (st->job->row_begin + st->first_row) == o->interrupt_after)
        platform_raise((platform_signal)o->interrupt_signal);
}

/* A finished row, in order: to the output, the display and the progress
 * line (the one place rows go, from this process or from workers). */
static int deliver_row(void *user, int y, const unsigned char *rgb, rl_error *err)
{
    run_state *st = user;
    if (st->has_output && output_write_row(&st->out, rgb, err) != 0)
        return -1;
    display_show_row(st->display, y - st->job->row_begin, rgb);
    st->rows_done++;
    progress_update(&st->progress, st->rows_done);
    interrupt_hook(st, y);
    return 0;
}

/* -j1: every row in this process, in turn. */
static int render_rows(run_state *st, rl_error *err)
{
    job *j = st->job;
    int y;
    for (y = j->row_begin + st->rows_done; y < j->row_end; y++) {
        if (platform_interrupt_count())
            break;
        if (render_row(st->ctx, y, st->row, err) != 0 || deliver_row(st, y, st->row, err) != 0)
            return -1;
    }
    return 0;
}

/* -j<n>: the workers start before the display opens, so that none shares
 * its connection; with the progress line on, they report the pixels of
 * their rows as often as it is redrawn. A platform that cannot start them
 * renders here. */
static void start_workers(run_state *st, int progress_on)
{
    job *j = st->job;
    rl_error why;
    if (j->processes < 2)
        return;
    st->jobs = jobs_start(st->ctx, st->row, j->settings.width, j->row_begin + st->first_row, j->row_end,
                          j->block_rows, j->processes, progress_on ? progress_redraw_interval() : -1.0, &why);
    if (why.message[0])
        fprintf(stderr, "raylab: warning: %s; rendering with %s\n", why.message,
                st->jobs ? "those" : "this process alone");
    if (st->jobs)
        st->processes = jobs_process_count(st->jobs);
}

static int render_all_rows(run_state *st, rl_error *err)
{
    int status;
    if (!st->jobs) {
        status = render_rows(st, err);
        render_ctx_stats(st->ctx, &st->stats);
        return status;
    }
    status = jobs_run(st->jobs, deliver_row, progress_pixel, st, &st->progress, err);
    jobs_stats(st->jobs, &st->stats, &st->traced_again);
    jobs_end(st->jobs);
    st->jobs = NULL;
    return status;
}

/* --stats=FILE, through a temporary file like the image (or directly to
 * a stream). */
static int write_stats_file(const char *path, const run_summary *summary, const render_stats *stats)
{
    output_destination d;
    rl_error err;
    if (output_destination_open(&d, path, &err) != 0) {
        rl_error_print(&err, stderr);
        return -1;
    }
    if (stats_write_json(d.file, summary, stats) != 0 || output_destination_commit(&d, &err) != 0) {
        if (d.file) {
            rl_error_set(&err, srcloc_file(output_name(path)), "cannot write the statistics");
            output_destination_discard(&d);
        }
        rl_error_print(&err, stderr);
        return -1;
    }
    return 0;
}

/* Statistics to stderr and --stats=FILE; -1 when the file could not be
 * written (the picture is kept either way). */
static int report(run_state *st, double started, double cpu_started)
{
    job *j = st->job;
    run_summary summary;
    int on_terminal = platform_stderr_is_terminal();
    summary.width = j->settings.width;
    summary.height = j->settings.height;
    summary.rows_total = j->row_end - j->row_begin;
    summary.rows_done = st->rows_done;
    summary.rows_kept = st->first_row;
    summary.seconds = platform_seconds() - started;
    summary.cpu_seconds = platform_cpu_seconds() + platform_workers_cpu_seconds() - cpu_started;
    summary.interrupted = platform_interrupt_count() != 0;
    summary.processes = st->processes;
    summary.rays_traced_again = st->traced_again.camera_rays + st->traced_again.shadow_rays +
                                st->traced_again.reflected_rays + st->traced_again.refracted_rays;
    if (j->opts->print_stats || (on_terminal && j->opts->progress != 0))
        stats_print(stderr, &summary, &st->stats);
    if (j->opts->stats_file)
        return write_stats_file(j->opts->stats_file, &summary, &st->stats);
    return 0;
}

static void say_interrupted(const run_state *st, int stream, int total)
{
    const char *name = output_name(st->job->opts->output), *signal_name = platform_interrupt_name();
    if (!stream)
        fprintf(stderr, "raylab: interrupted: kept %d of %d rows in %s (%s; run again with -c to finish it)\n",
                st->rows_done, total, name, signal_name);
    else if (st->job->format == IMAGE_FORMAT_TGA || st->job->format == IMAGE_FORMAT_PPM)
        fprintf(stderr, "raylab: interrupted: sent %d of %d rows to %s (%s; the header sent said %d)\n",
                st->rows_done, total, name, signal_name, total);
    else
        fprintf(stderr, "raylab: interrupted: sent %d of %d rows to %s, as a complete %d-row image (%s)\n",
                st->rows_done, total, name, st->rows_done, signal_name);
}

static int finish_output(run_state *st, rl_error *err)
{
    job *j = st->job;
    int total = j->row_end - j->row_begin, stream = output_is_stream(&st->out);
    if (!st->has_output)
        return platform_interrupt_count() ? platform_interrupt_status() : EXIT_RAYLAB_OK;
    if (st->rows_done == 0) {
        output_discard(&st->out);
        fprintf(stderr, "raylab: interrupted before the first row was finished; %s %s (%s)\n",
                output_name(j->opts->output), stream ? "got no rows" : "was not written", platform_interrupt_name());
        return platform_interrupt_status();
    }
    if (output_commit(&st->out, st->rows_done, err) != 0) {
        rl_error_print(err, stderr);
        return EXIT_RAYLAB_ERROR;
    }
    if (st->rows_done < total) {
        say_interrupted(st, stream, total);
        return platform_interrupt_status();
    }
    return EXIT_RAYLAB_OK;
}

static int run_job(job *j, rl_error *err)
{
    run_state st;
    int status = EXIT_RAYLAB_ERROR, complete = 0;
    double started = platform_seconds(), cpu_started = platform_cpu_seconds() + platform_workers_cpu_seconds();
    int progress_on = j->opts->progress > 0 || (j->opts->progress < 0 && platform_stderr_is_terminal());
    memset(&st, 0, sizeof st);
    st.job = j;
    st.processes = 1;
    st.row = rl_malloc_array((size_t)j->settings.width, 3);
    st.ctx = st.row ? render_ctx_new(j->scene, &j->settings, err) : NULL;
    if (!st.ctx) {
        if (!st.row)
            rl_error_set(err, srcloc_file("raylab"), "out of memory");
        rl_error_print(err, stderr);
        free(st.row);
        return EXIT_RAYLAB_ERROR;
    }
    if (j->format != IMAGE_FORMAT_NONE) {
        if (output_open(&st.out, j->opts->output, j->format, j->settings.width, j->row_end - j->row_begin,
                        err) != 0)
            goto failed;
        st.has_output = 1;
        image_writer_set_srgb(st.out.writer, j->settings.srgb);
        if (j->opts->resume && resume_rows(&st, err, &complete) != 0)
            goto failed;
        if (complete) {
            output_discard(&st.out);
            fprintf(stderr, "raylab: %s is already complete\n", j->opts->output);
            status = report(&st, started, cpu_started) == 0 ? EXIT_RAYLAB_OK : EXIT_RAYLAB_ERROR;
            goto done;
        }
    }
    start_workers(&st, progress_on);
    if (open_display(&st, err) != 0)
        goto failed;
    progress_start(&st.progress, progress_on, j->row_end - j->row_begin, st.rows_done, j->settings.width);
    if (st.progress.enabled)
        render_ctx_set_pixel_hook(st.ctx, progress_pixel, &st.progress);
    /* The first signal's notice starts a line of its own. */
    platform_interrupt_set_notice(st.progress.enabled ? 2 : 1);
    if (render_all_rows(&st, err) != 0)
        goto failed;
    /* Everything shown is on the screen before the image is in place. */
    display_sync(st.display);
    progress_finish(&st.progress);
    status = finish_output(&st, err);
    if (report(&st, started, cpu_started) != 0 && status == EXIT_RAYLAB_OK)
        status = EXIT_RAYLAB_ERROR;
    if (st.display) {
        if (j->opts->display_wait && !platform_interrupt_count() && platform_stderr_is_terminal())
            fprintf(stderr, "raylab: done; press a key in the window (or close it) to exit\n");
        display_finish(st.display, j->opts->display_wait && !platform_interrupt_count());
        display_close(st.display);
    }
    goto done;
failed:
    jobs_end(st.jobs);
    progress_finish(&st.progress);
    rl_error_print(err, stderr);
    if (st.has_output)
        output_discard(&st.out);
    display_close(st.display);
done:
    render_ctx_free(st.ctx);
    free(st.row);
    return status;
}

/* --check: everything a render does before its first ray (the scene, its
 * image maps, the hierarchy, the render's memory, the output's checks)
 * and nothing after; silent when all is well (docs/output.md). */
static int check_job(job *j, rl_error *err)
{
    render_ctx *ctx = render_ctx_new(j->scene, &j->settings, err);
    if (!ctx) {
        rl_error_print(err, stderr);
        return EXIT_RAYLAB_ERROR;
    }
    render_ctx_free(ctx);
    return EXIT_RAYLAB_OK;
}

int raylab_main(int argc, char **argv)
{
    options opts;
    char message[1024];
    rl_diagnostics diag;
    rl_error err;
    job j;
    int status;
    if (options_parse(&opts, argc, argv, message, sizeof message) != 0) {
        fprintf(stderr, "raylab: error: %s\n", message);
        return EXIT_RAYLAB_USAGE;
    }
    if (opts.help) {
        options_print_help(stdout);
        return EXIT_RAYLAB_OK;
    }
    if (opts.version) {
        printf("raylab %s (a reimplementation of RayLab 1.1)\n", RAYLAB_VERSION);
        return EXIT_RAYLAB_OK;
    }
    if (opts.list_displays) {
        display_list(stdout);
        return EXIT_RAYLAB_OK;
    }
    memset(&diag, 0, sizeof diag);
    diag.warning = print_warning;
    memset(&j, 0, sizeof j);
    j.opts = &opts;
    if (scene_parse_file(opts.input, &j.scene, &diag, &err) != 0) {
        rl_error_print(&err, stderr);
        return EXIT_RAYLAB_ERROR;
    }
    status = EXIT_RAYLAB_ERROR;
    if (job_setup(&j, &err, &status) != 0 || (status = EXIT_RAYLAB_ERROR, scene_prepare(j.scene, &diag, &err)) != 0) {
        rl_error_print(&err, stderr);
        scene_free(j.scene);
        return status;
    }
    platform_interrupt_install();
    status = j.opts->check ? check_job(&j, &err) : run_job(&j, &err);
    scene_free(j.scene);
    return status;
}

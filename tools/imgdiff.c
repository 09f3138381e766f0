/* rl-imgdiff A B [--max-level N] [--max-fraction F] [--max-cluster C]
 *            [--diff OUT]: compares two images of any format RayLab reads,
 * row by row, and prints one line: the size, the largest channel
 * difference, how many pixels differ by more than N levels in some channel
 * (and what fraction of all pixels that is), the largest cluster of such
 * pixels (8-connected), and the PSNR over all channels.
 *
 * Exit 0 when the sizes match, that fraction is at most F and no cluster
 * has more than C pixels; 1 when not; 2 on errors. The defaults, N = 1,
 * F = 0.001 and C = 4 (docs/images.md): a level of rounding anywhere, and a
 * few isolated pixels in a thousand that may go either way at an edge, but
 * never a blob, which is an object however small.
 *
 * --diff OUT writes |A - B| * 8 per channel (clamped at 255), so that
 * small differences show, even when within tolerance; its format is OUT's
 * extension's, else PPM. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imgtools_common.h"

#define DIFF_GAIN 8

typedef struct diff_options {
    const char *a, *b, *diff_path;
    int max_level;
    double max_fraction;
    long max_cluster;
} diff_options;

typedef struct diff_totals {
    int largest;
    unsigned long long pixels_over; /* pixels whose largest difference exceeds max_level */
    unsigned long long squared_sum;
} diff_totals;

/* The largest 8-connected cluster of differing pixels, found row by row
 * with a union-find over the labels of two rows (connected-component
 * labelling in one pass, Rosenfeld and Pfaltz 1966). After each row the
 * labels still reachable from it are renumbered from 0, so memory is a few
 * words per column whatever the height. */
typedef struct cluster_finder {
    long width;
    long *above, *here;          /* label of each pixel of the previous / current row, -1 when equal */
    long *parent, *remap;        /* union-find over this row's labels; renumbering */
    unsigned long long *size, *kept_size;
    long labels;                 /* labels in use: those of the row above, then new ones */
    unsigned long long largest;  /* the largest cluster so far (a cluster only grows) */
} cluster_finder;

static int cluster_finder_init(cluster_finder *c, long width)
{
    size_t n = (size_t)width + 2;
    long x;
    memset(c, 0, sizeof *c);
    c->width = width;
    c->above = malloc(n * sizeof *c->above);
    c->here = malloc(n * sizeof *c->here);
    c->parent = malloc(n * sizeof *c->parent);
    c->remap = malloc(n * sizeof *c->remap);
    c->size = malloc(n * sizeof *c->size);
    c->kept_size = malloc(n * sizeof *c->kept_size);
    if (!c->above || !c->here || !c->parent || !c->remap || !c->size || !c->kept_size)
        return -1;
    for (x = 0; x < width; x++)
        c->above[x] = -1;
    return 0;
}

static void cluster_finder_free(cluster_finder *c)
{
    free(c->above);
    free(c->here);
    free(c->parent);
    free(c->remap);
    free(c->size);
    free(c->kept_size);
}

static long cluster_root(cluster_finder *c, long label)
{
    while (c->parent[label] != label) {
        c->parent[label] = c->parent[c->parent[label]];
        label = c->parent[label];
    }
    return label;
}

/* Merges the clusters of labels a (a root) and b; returns the new root. */
static long cluster_join(cluster_finder *c, long a, long b)
{
    b = cluster_root(c, b);
    if (a == b)
        return a;
    if (b < a) {
        long t = a;
        a = b;
        b = t;
    }
    c->parent[b] = a;
    c->size[a] += c->size[b];
    if (c->size[a] > c->largest)
        c->largest = c->size[a];
    return a;
}

/* One differing pixel at column x of the current row. */
static void cluster_add(cluster_finder *c, long x)
{
    long neighbours[4], root = -1;
    int i;
    neighbours[0] = x > 0 ? c->here[x - 1] : -1;
    neighbours[1] = x > 0 ? c->above[x - 1] : -1;
    neighbours[2] = c->above[x];
    neighbours[3] = x + 1 < c->width ? c->above[x + 1] : -1;
    for (i = 0; i < 4; i++) {
        if (neighbours[i] < 0)
            continue;
        root = root < 0 ? cluster_root(c, neighbours[i]) : cluster_join(c, root, neighbours[i]);
    }
    if (root < 0) {
        root = c->labels++;
        c->parent[root] = root;
        c->size[root] = 0;
    }
    c->here[x] = root;
    if (++c->size[root] > c->largest)
        c->largest = c->size[root];
}

/* The current row becomes the row above, its labels renumbered 0, 1, ... */
static void cluster_next_row(cluster_finder *c)
{
    long x, i, kept = 0;
    for (i = 0; i < c->labels; i++)
        c->remap[i] = -1;
    for (x = 0; x < c->width; x++) {
        long root;
        if (c->here[x] < 0) {
            c->above[x] = -1;
            continue;
        }
        root = cluster_root(c, c->here[x]);
        if (c->remap[root] < 0) {
            c->remap[root] = kept;
            c->kept_size[kept++] = c->size[root];
        }
        c->above[x] = c->remap[root];
    }
    for (i = 0; i < kept; i++) {
        c->parent[i] = i;
        c->size[i] = c->kept_size[i];
    }
    c->labels = kept;
}

static int usage(void)
{
    fprintf(stderr, "usage: rl-imgdiff A B [--max-level N] [--max-fraction F] [--max-cluster C] [--diff OUT]\n"
                    "  N: channel levels a pixel may differ by (default 1)\n"
                    "  F: fraction of pixels that may differ by more (default 0.001)\n"
                    "  C: pixels the largest 8-connected cluster of those may have (default 4)\n"
                    "  OUT: an image of |A - B| x %d\n",
            DIFF_GAIN);
    return 2;
}

static int parse_long(const char *text, long low, long high, long *value)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < low || v > high)
        return -1;
    *value = v;
    return 0;
}

static int parse_int(const char *text, int low, int high, int *value)
{
    long v;
    if (parse_long(text, low, high, &v) != 0)
        return -1;
    *value = (int)v;
    return 0;
}

static int parse_fraction(const char *text, double *value)
{
    char *end;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || !(v >= 0.0 && v <= 1.0))
        return -1;
    *value = v;
    return 0;
}

static int parse_options(int argc, char **argv, diff_options *o)
{
    int i, files = 0;
    o->a = o->b = o->diff_path = NULL;
    o->max_level = 1;
    o->max_fraction = 0.001;
    o->max_cluster = 4;
    for (i = 1; i < argc; i++) {
        const char *arg = argv[i], *value = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(arg, "--max-level") == 0 && value && parse_int(value, 0, 255, &o->max_level) == 0)
            i++;
        else if (strcmp(arg, "--max-fraction") == 0 && value && parse_fraction(value, &o->max_fraction) == 0)
            i++;
        else if (strcmp(arg, "--max-cluster") == 0 && value &&
                 parse_long(value, 0, LONG_MAX, &o->max_cluster) == 0)
            i++;
        else if (strcmp(arg, "--diff") == 0 && value)
            o->diff_path = argv[++i];
        else if (arg[0] == '-' && arg[1] != '\0')
            return -1;
        else if (files == 0 && ++files)
            o->a = arg;
        else if (files == 1 && ++files)
            o->b = arg;
        else
            return -1;
    }
    return files == 2 ? 0 : -1;
}

/* One row pair: updates the totals and, when wanted, the picture of the
 * differences. */
static void compare_row(const unsigned char *a, const unsigned char *b, int width, int max_level,
                        diff_totals *totals, cluster_finder *clusters, unsigned char *picture)
{
    int x, c;
    for (x = 0; x < width; x++) {
        int worst = 0;
        for (c = 0; c < 3; c++) {
            int d = abs((int)a[3 * x + c] - (int)b[3 * x + c]);
            totals->squared_sum += (unsigned long long)(d * d);
            if (d > worst)
                worst = d;
            if (picture)
                picture[3 * x + c] = (unsigned char)(d * DIFF_GAIN > 255 ? 255 : d * DIFF_GAIN);
        }
        if (worst > totals->largest)
            totals->largest = worst;
        clusters->here[x] = -1;
        if (worst > max_level) {
            totals->pixels_over++;
            cluster_add(clusters, x);
        }
    }
    cluster_next_row(clusters);
}

typedef struct diff_run {
    image_reader *a, *b;
    image_writer *picture;
    tool_output out;
    unsigned char *row_a, *row_b, *row_diff;
    cluster_finder clusters;
} diff_run;

static int compare_rows(diff_run *run, const diff_options *o, diff_totals *totals, rl_error *err)
{
    int y, width = image_reader_width(run->a), height = image_reader_height(run->a);
    for (y = 0; y < height; y++) {
        if (image_reader_read_row(run->a, run->row_a, err) != 0 || image_reader_read_row(run->b, run->row_b, err) != 0)
            return -1;
        compare_row(run->row_a, run->row_b, width, o->max_level, totals, &run->clusters,
                    run->picture ? run->row_diff : NULL);
        if (run->picture && image_writer_write_row(run->picture, run->row_diff, err) != 0)
            return -1;
    }
    return 0;
}

static int start_picture(diff_run *run, const char *path, rl_error *err)
{
    image_format format;
    if (tool_output_format(path, NULL, IMAGE_FORMAT_PPM, &format, err) != 0 ||
        tool_output_open(&run->out, path, err) != 0)
        return -1;
    run->picture = image_writer_begin_named(format, image_sink_file(run->out.file), image_reader_width(run->a),
                                            image_reader_height(run->a), path, err);
    if (!run->picture) {
        tool_output_discard(&run->out);
        return -1;
    }
    return 0;
}

static int finish_picture(diff_run *run, int status, rl_error *err)
{
    if (!run->picture)
        return status;
    if (status == 0)
        status = image_writer_end(run->picture, image_reader_height(run->a), err);
    else
        image_writer_abort(run->picture);
    run->picture = NULL;
    if (status != 0) {
        tool_output_discard(&run->out);
        return -1;
    }
    return tool_output_commit(&run->out, err);
}

static void print_result(const diff_run *run, const diff_options *o, const diff_totals *t, int within)
{
    double pixels = (double)image_reader_width(run->a) * image_reader_height(run->a);
    double mse = (double)t->squared_sum / (pixels * 3);
    char psnr[32];
    if (t->squared_sum == 0)
        snprintf(psnr, sizeof psnr, "inf");
    else
        snprintf(psnr, sizeof psnr, "%.2f", 10.0 * log10(255.0 * 255.0 / mse));
    printf("%dx%d: largest difference %d, %llu pixels (%.4f%%) differ by more than %d, largest cluster %llu, "
           "PSNR %s dB: %s\n",
           image_reader_width(run->a), image_reader_height(run->a), t->largest, t->pixels_over,
           100.0 * (double)t->pixels_over / pixels, o->max_level, run->clusters.largest, psnr,
           within ? "within tolerance" : "DIFFERENT");
}

static int sizes_match(const diff_run *run, const diff_options *o)
{
    if (image_reader_width(run->a) == image_reader_width(run->b) &&
        image_reader_height(run->a) == image_reader_height(run->b))
        return 1;
    printf("%s is %dx%d but %s is %dx%d: DIFFERENT sizes\n", o->a, image_reader_width(run->a),
           image_reader_height(run->a), o->b, image_reader_width(run->b), image_reader_height(run->b));
    return 0;
}

/* Returns the exit status. */
static int diff(const diff_options *o, rl_error *err)
{
    diff_run run;
    diff_totals totals = {0, 0, 0};
    size_t row_bytes;
    int status = -1, within = 0;
    memset(&run, 0, sizeof run);
    run.a = image_reader_open_file(o->a, IMAGE_FORMAT_AUTO, err);
    run.b = run.a ? image_reader_open_file(o->b, IMAGE_FORMAT_AUTO, err) : NULL;
    if (run.b && !sizes_match(&run, o)) {
        status = 1;
        goto done;
    }
    if (!run.b)
        goto done;
    row_bytes = (size_t)image_reader_width(run.a) * 3;
    run.row_a = malloc(row_bytes);
    run.row_b = malloc(row_bytes);
    run.row_diff = malloc(row_bytes);
    if (!run.row_a || !run.row_b || !run.row_diff ||
        cluster_finder_init(&run.clusters, image_reader_width(run.a)) != 0) {
        rl_error_set(err, srcloc_file(o->a), "out of memory for a row");
        goto done;
    }
    if (o->diff_path && start_picture(&run, o->diff_path, err) != 0)
        goto done;
    status = finish_picture(&run, compare_rows(&run, o, &totals, err), err);
    if (status == 0) {
        within = (double)totals.pixels_over <=
                     o->max_fraction * (double)image_reader_width(run.a) * image_reader_height(run.a) &&
                 run.clusters.largest <= (unsigned long long)o->max_cluster;
        print_result(&run, o, &totals, within);
        status = within ? 0 : 1;
    }
done:
    image_reader_close(run.a);
    image_reader_close(run.b);
    free(run.row_a);
    free(run.row_b);
    free(run.row_diff);
    cluster_finder_free(&run.clusters);
    return status < 0 ? 2 : status;
}

int main(int argc, char **argv)
{
    diff_options options;
    rl_error err;
    int status;
    if (parse_options(argc, argv, &options) != 0)
        return usage();
    status = diff(&options, &err);
    if (status == 2)
        rl_error_print(&err, stderr);
    return status;
}

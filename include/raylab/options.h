/* The command line of 3.2: each flag with its argument attached (-w320),
 * in any order, overriding the scene's Globals; plus our additions (-c,
 * --rows, --stats, --progress, --check, --help, --version, "-" for the
 * standard streams, -j). */
#ifndef RAYLAB_OPTIONS_H
#define RAYLAB_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

#include "raylab/image.h"

/* Exit statuses. */
enum {
    EXIT_RAYLAB_OK = 0,
    EXIT_RAYLAB_ERROR = 1,       /* the scene, an image, the render */
    EXIT_RAYLAB_USAGE = 2,       /* the command line */
    EXIT_RAYLAB_HANGUP = 129,      /* SIGHUP (128 + 1), as SIGINT */
    EXIT_RAYLAB_INTERRUPTED = 130, /* ctrl-c: the rows finished were kept */
    EXIT_RAYLAB_TERMINATED = 143   /* SIGTERM (128 + 15), as SIGINT */
};

typedef struct options {
    const char *input;  /* -i */
    const char *output; /* -o */
    int has_format;
    image_format format; /* -f */
    int has_width, width;         /* -w */
    int has_height, height;       /* -h */
    int has_display, display;     /* -d */
    int has_recdepth, recdepth;   /* -r */
    int has_aa_level, aa_level;   /* -ar */
    int has_aa_threshold;
    double aa_threshold;          /* -at */
    int has_aa_jitter;
    double aa_jitter;             /* -aj */
    int has_quickscan, quickscan; /* -q (1) or -t (0) */
    int list_displays;            /* -l */
    int help, version;            /* --help, --version */
    int check;                    /* --check: read and prepare the scene, write nothing */
    int resume;                   /* -c: continue an interrupted render */
    int has_rows, row_begin, row_end; /* --rows=A:B, rows A to B-1 */
    const char *stats_file;       /* --stats=FILE (JSON) */
    int print_stats;              /* --stats: print statistics to stderr */
    int progress;                 /* -1 on a terminal, 0 --quiet, 1 --progress */
    int display_wait;             /* 0 with --no-wait */
    int interrupt_after;          /* --interrupt-after=N[:SIGNAL]: a signal after N rows (a test hook) */
    int interrupt_signal;         /* its signal: 0 INT (the default), 1 TERM, 2 HUP, 3 KILL */
    int has_weight_cutoff;
    double weight_cutoff;         /* --weight-cutoff=W (benchmarks; docs/shading.md) */
    int has_gamma, srgb;          /* --gamma=srgb (1) or --gamma=linear (0) */
    int has_jobs, jobs;           /* -j<n>, --jobs=<n>: tracer processes */
    int block_rows;               /* --block-rows=K (benchmarks; docs/output.md), 0 for the default */
} options;

/* Returns 0, or -1 with a one-line message (no "error:" prefix). */
int options_parse(options *o, int argc, char **argv, char *message, size_t size);
void options_print_help(FILE *out);

#endif

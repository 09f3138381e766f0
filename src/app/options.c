/* Command-line flags (3.2). Every flag appears at most once; a value is
 * attached to its flag with no space between. */
#include "raylab/options.h"

#include <stdarg.h>
#include <string.h>

#include "parse/lexer.h"

/* The same limits as the Globals keywords (docs/limits.md). */
#define SIDE_MAX 1000000L
#define RECDEPTH_MAX 100000000L
/* Tracer processes for -j: more than any machine we know has cores, and
 * few enough that the parent's two pipes a worker fit any file limit. */
#define JOBS_MAX 256

static int fail(char *message, size_t size, const char *format, ...) RL_PRINTF(3, 4);

static int fail(char *message, size_t size, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(message, size, format, args);
    va_end(args);
    return -1;
}

static token word_token(const char *text)
{
    token t;
    t.kind = TOKEN_WORD;
    t.text = text;
    t.length = strlen(text);
    t.loc = srcloc_file("command line");
    return t;
}

static int integer_value(const char *flag, const char *text, long lo, long hi, int *out, char *message,
                         size_t size)
{
    token t = word_token(text);
    const char *why;
    long v;
    if (token_integer(&t, &v, &why) != 0)
        return fail(message, size, "%s takes a whole number, not '%s' (%s)", flag, text, why);
    if (v < lo || v > hi)
        return fail(message, size, "%s must be between %ld and %ld, not %ld", flag, lo, hi, v);
    *out = (int)v;
    return 0;
}

static int number_value(const char *flag, const char *text, double lo, double hi, double *out, char *message,
                        size_t size)
{
    token t = word_token(text);
    const char *why;
    double v;
    if (token_number(&t, &v, &why) != 0)
        return fail(message, size, "%s takes a number, not '%s' (%s)", flag, text, why);
    if (v < lo || v > hi)
        return fail(message, size, "%s must be between %g and %g, not %g", flag, lo, hi, v);
    *out = v;
    return 0;
}

static int rows_value(options *o, const char *text, char *message, size_t size)
{
    const char *colon = strchr(text, ':');
    char first[32];
    size_t n;
    if (!colon || (n = (size_t)(colon - text)) == 0 || n >= sizeof first)
        return fail(message, size, "--rows takes A:B (render rows A to B-1), not '%s'", text);
    memcpy(first, text, n);
    first[n] = '\0';
    if (integer_value("--rows", first, 0, SIDE_MAX, &o->row_begin, message, size) != 0 ||
        integer_value("--rows", colon + 1, 1, SIDE_MAX, &o->row_end, message, size) != 0)
        return -1;
    if (o->row_end <= o->row_begin)
        return fail(message, size, "--rows=%d:%d is empty: B must be greater than A", o->row_begin, o->row_end);
    o->has_rows = 1;
    return 0;
}

/* One flag that takes a value: its name, where "given" is kept, what
 * the value is and an example of it (for "needs a value" messages). */
typedef struct value_flag {
    const char *name;
    int kind;
    const char *what, *example;
} value_flag;

enum { F_INPUT, F_OUTPUT, F_FORMAT, F_WIDTH, F_HEIGHT, F_DISPLAY, F_RECDEPTH, F_AA_LEVEL, F_AA_THRESHOLD, F_AA_JITTER,
       F_JOBS };

/* Longest names first, so "-ar" is not read as "-a" + "r". */
static const value_flag value_flags[] = {
    {"-ar", F_AA_LEVEL, "the anti-aliasing level", "-ar2"},
    {"-at", F_AA_THRESHOLD, "the anti-aliasing threshold", "-at0.1"},
    {"-aj", F_AA_JITTER, "the anti-aliasing jitter", "-aj0.5"},
    {"-i", F_INPUT, "the scene file", "-iscene.rl (or -i- for standard input)"},
    {"-o", F_OUTPUT, "the output file", "-oout.tga (or -o- for standard output)"},
    {"-f", F_FORMAT, "the format", "-ftga"},
    {"-w", F_WIDTH, "the picture width", "-w320"},
    {"-h", F_HEIGHT, "the picture height", "-h240"},
    {"-d", F_DISPLAY, "the display mode", "-d1"},
    {"-r", F_RECDEPTH, "the recursion depth", "-r5"},
    {"-j", F_JOBS, "the number of tracer processes", "-j4"},
};

/* -h alone, or -help, is most likely a wish for help. */
static const char *help_hint(const value_flag *f) { return f->kind == F_HEIGHT ? "; for help, use --help" : ""; }

static int *given_flag(options *o, int kind, int *has_input, int *has_output)
{
    switch (kind) {
    case F_INPUT:
        return has_input;
    case F_OUTPUT:
        return has_output;
    case F_FORMAT:
        return &o->has_format;
    case F_WIDTH:
        return &o->has_width;
    case F_HEIGHT:
        return &o->has_height;
    case F_DISPLAY:
        return &o->has_display;
    case F_RECDEPTH:
        return &o->has_recdepth;
    case F_AA_LEVEL:
        return &o->has_aa_level;
    case F_AA_THRESHOLD:
        return &o->has_aa_threshold;
    case F_JOBS:
        return &o->has_jobs;
    default:
        return &o->has_aa_jitter;
    }
}

static int set_value(options *o, int kind, const char *flag, const char *value, char *message, size_t size)
{
    switch (kind) {
    case F_INPUT:
        o->input = value;
        return 0;
    case F_OUTPUT:
        o->output = value;
        return 0;
    case F_FORMAT:
        if (image_format_from_name(value, &o->format) != 0)
            return fail(message, size, "unknown format '%s' for -f: expected iff, tga, ppm, png or none", value);
        return 0;
    case F_WIDTH:
        return integer_value(flag, value, 1, SIDE_MAX, &o->width, message, size);
    case F_HEIGHT:
        return integer_value(flag, value, 1, SIDE_MAX, &o->height, message, size);
    case F_DISPLAY:
        return integer_value(flag, value, 0, 1000, &o->display, message, size);
    case F_RECDEPTH:
        return integer_value(flag, value, 1, RECDEPTH_MAX, &o->recdepth, message, size);
    case F_AA_LEVEL:
        return integer_value(flag, value, 0, 4, &o->aa_level, message, size);
    case F_AA_THRESHOLD:
        return number_value(flag, value, 0.0, 3.0, &o->aa_threshold, message, size);
    case F_JOBS:
        return integer_value(flag, value, 1, JOBS_MAX, &o->jobs, message, size);
    default:
        return number_value(flag, value, 0.0, 1.0, &o->aa_jitter, message, size);
    }
}

static int value_argument(options *o, const char *arg, const char *next, int *has_input, int *has_output,
                          char *message, size_t size)
{
    size_t i;
    for (i = 0; i < sizeof value_flags / sizeof value_flags[0]; i++) {
        const value_flag *f = &value_flags[i];
        size_t n = strlen(f->name);
        int *given;
        if (strncmp(arg, f->name, n) != 0)
            continue;
        if (f->kind == F_HEIGHT && strcmp(arg, "-help") == 0)
            return fail(message, size, "unknown flag '-help': use --help");
        given = given_flag(o, f->kind, has_input, has_output);
        if (*given)
            return fail(message, size, "%s is given more than once", f->name);
        if (arg[n] == '\0') {
            if (next && next[0] != '-')
                return fail(message, size, "%s needs its value attached with no space, e.g. %s%s (3.2)%s", f->name,
                            f->name, next, help_hint(f));
            return fail(message, size, "%s needs %s attached, e.g. %s%s", f->name, f->what, f->example,
                        help_hint(f));
        }
        *given = 1;
        return set_value(o, f->kind, f->name, arg + n, message, size);
    }
    return 1; /* not a value flag */
}

/* --interrupt-after=N or N:SIGNAL, SIGNAL one of INT TERM HUP KILL (the
 * test hook: that signal after N rows; docs/testing.md). */
static int interrupt_value(options *o, const char *text, char *message, size_t size)
{
    static const char *const names[] = {"INT", "TERM", "HUP", "KILL"};
    const char *colon = strchr(text, ':');
    char count[32];
    size_t n = colon ? (size_t)(colon - text) : strlen(text);
    int i;
    if (n == 0 || n >= sizeof count)
        return fail(message, size, "--interrupt-after takes N or N:SIGNAL, not '%s'", text);
    memcpy(count, text, n);
    count[n] = '\0';
    if (integer_value("--interrupt-after", count, 0, SIDE_MAX, &o->interrupt_after, message, size) != 0)
        return -1;
    o->interrupt_signal = 0;
    if (!colon)
        return 0;
    for (i = 0; i < 4; i++)
        if (strcmp(colon + 1, names[i]) == 0) {
            o->interrupt_signal = i;
            return 0;
        }
    return fail(message, size, "--interrupt-after: unknown signal '%s' (INT, TERM, HUP or KILL)", colon + 1);
}

/* Sets *seen, refusing a flag given before (docs/limits.md: every flag at
 * most once). */
static int once(int *seen, const char *flag, char *message, size_t size)
{
    if (*seen)
        return fail(message, size, "%s is given more than once", flag);
    *seen = 1;
    return 0;
}

static int switch_argument(options *o, const char *arg, char *message, size_t size)
{
    if (strcmp(arg, "-q") == 0 || strcmp(arg, "-t") == 0) {
        if (o->has_quickscan)
            return fail(message, size, "-q and -t may be given once, and not both");
        o->has_quickscan = 1;
        o->quickscan = arg[1] == 'q';
    } else if (strcmp(arg, "-l") == 0) {
        return once(&o->list_displays, "-l", message, size);
    } else if (strcmp(arg, "-c") == 0) {
        return once(&o->resume, "-c", message, size);
    } else if (strcmp(arg, "--help") == 0) {
        return once(&o->help, "--help", message, size);
    } else if (strcmp(arg, "--check") == 0) {
        return once(&o->check, "--check", message, size);
    } else if (strcmp(arg, "--version") == 0) {
        return once(&o->version, "--version", message, size);
    } else if (strncmp(arg, "--rows=", 7) == 0) {
        if (o->has_rows)
            return fail(message, size, "--rows is given more than once");
        return rows_value(o, arg + 7, message, size);
    } else if (strncmp(arg, "--stats=", 8) == 0) {
        if (o->stats_file || arg[8] == '\0')
            return fail(message, size, arg[8] ? "--stats=FILE is given more than once" : "--stats= needs a file name, e.g. --stats=render.json");
        o->stats_file = arg + 8;
    } else if (strncmp(arg, "--gamma=", 8) == 0) {
        if (o->has_gamma)
            return fail(message, size, "--gamma is given more than once");
        if (strcmp(arg + 8, "srgb") != 0 && strcmp(arg + 8, "linear") != 0)
            return fail(message, size, "--gamma takes srgb or linear, not '%s'", arg + 8);
        o->has_gamma = 1;
        o->srgb = arg[8] == 's';
    } else if (strcmp(arg, "--stats") == 0) {
        return once(&o->print_stats, "--stats", message, size);
    } else if (strcmp(arg, "--progress") == 0 || strcmp(arg, "--quiet") == 0) {
        if (o->progress >= 0)
            return fail(message, size, "--progress and --quiet may be given once, and not both");
        o->progress = arg[2] == 'p';
    } else if (strcmp(arg, "--no-wait") == 0) {
        if (o->display_wait == 0)
            return fail(message, size, "--no-wait is given more than once");
        o->display_wait = 0;
    } else if (strncmp(arg, "--interrupt-after=", 18) == 0) {
        if (o->interrupt_after > 0)
            return fail(message, size, "--interrupt-after is given more than once");
        return interrupt_value(o, arg + 18, message, size);
    } else if (strncmp(arg, "--jobs=", 7) == 0) {
        if (o->has_jobs)
            return fail(message, size, "-j and --jobs may be given once, and not both");
        o->has_jobs = 1;
        return integer_value("--jobs", arg + 7, 1, JOBS_MAX, &o->jobs, message, size);
    } else if (strncmp(arg, "--block-rows=", 13) == 0) {
        if (o->block_rows > 0)
            return fail(message, size, "--block-rows is given more than once");
        return integer_value("--block-rows", arg + 13, 1, SIDE_MAX, &o->block_rows, message, size);
    } else if (strncmp(arg, "--weight-cutoff=", 16) == 0) {
        if (once(&o->has_weight_cutoff, "--weight-cutoff", message, size) != 0)
            return -1;
        return number_value("--weight-cutoff", arg + 16, 0.0, 1.0, &o->weight_cutoff, message, size);
    } else if (strcmp(arg, "--rows") == 0 || strcmp(arg, "--interrupt-after") == 0 ||
               strcmp(arg, "--weight-cutoff") == 0 || strcmp(arg, "--jobs") == 0 || strcmp(arg, "--block-rows") == 0) {
        return fail(message, size, "%s needs a value after '=', e.g. %s", arg,
                    arg[2] == 'r'   ? "--rows=0:120"
                    : arg[2] == 'i' ? "--interrupt-after=10"
                    : arg[2] == 'j' ? "--jobs=4"
                    : arg[2] == 'b' ? "--block-rows=16"
                                    : "--weight-cutoff=0.01");
    } else if (arg[1] == 'q' || arg[1] == 't' || arg[1] == 'l' || arg[1] == 'c') {
        return fail(message, size, "-%c takes no value: '%s'", arg[1], arg);
    } else {
        return fail(message, size, "unknown flag '%s' (raylab --help lists the flags)", arg);
    }
    return 0;
}

int options_parse(options *o, int argc, char **argv, char *message, size_t size)
{
    int i, has_input = 0, has_output = 0;
    memset(o, 0, sizeof *o);
    o->progress = -1;
    o->display_wait = 1;
    for (i = 1; i < argc; i++) {
        const char *arg = argv[i];
        int status;
        if (arg[0] != '-' || arg[1] == '\0')
            return fail(message, size, "unexpected argument '%s' (flags take their value attached: -iscene.rl)", arg);
        status = value_argument(o, arg, i + 1 < argc ? argv[i + 1] : NULL, &has_input, &has_output, message, size);
        if (status < 0)
            return -1;
        if (status > 0 && switch_argument(o, arg, message, size) != 0)
            return -1;
    }
    if (o->help || o->version || o->list_displays)
        return 0;
    if (!o->input)
        return fail(message, size, "no scene given: -i<scene file> is required (raylab --help)");
    if (o->resume && !o->output)
        return fail(message, size, "-c continues an interrupted render into its output: give -o<file>");
    if (o->check && o->resume)
        return fail(message, size, "--check writes nothing, so it cannot continue a render (-c)");
    return 0;
}

void options_print_help(FILE *out)
{
    fputs("usage: raylab -i<scene.rl> [-o<image>] [flags]\n"
          "Renders a RayLab scene. A flag's value is attached to it (-w320, not -w 320).\n"
          "\n"
          "  -i<file>     the scene to render (required); -i- reads it from standard input\n"
          "  -o<file>     the output image (required unless the format is none); -o- writes\n"
          "               to standard output; a device, FIFO or socket is written directly\n"
          "  -f<format>   iff (24-bit compressed ILBM, the default), tga, ppm, png or none;\n"
          "               without -f or `format`, the output's extension chooses\n"
          "  -w<width>    picture width in pixels (default 200)\n"
          "  -h<height>   picture height in pixels (default 150)\n"
          "  -d<mode>     live display mode (0 = none; -l lists them)\n"
          "  -r<depth>    recursion depth for reflection and refraction (default 10)\n"
          "  -ar<level>   anti-aliasing level 0..4 (default 0)\n"
          "  -at<value>   anti-aliasing threshold 0..3 (default 0.3)\n"
          "  -aj<value>   anti-aliasing jitter 0..1 (default 0.05)\n"
          "  -q           quick-scan preview\n"
          "  -t           full trace (the default)\n"
          "  -l           list the display modes and exit\n"
          "  -c           continue an interrupted render into the same output\n"
          "  -j<n>        render with n tracer processes (--jobs=<n>; default: one a processor);\n"
          "               the picture and its statistics are the same for every n\n"
          "  --rows=A:B   render only rows A to B-1 into a strip image (rl-join joins strips)\n"
          "  --gamma=srgb write sRGB-encoded values and read image maps as sRGB;\n"
          "               --gamma=linear (the default) writes the values as they are\n"
          "  --stats      print statistics at the end; --stats=FILE writes them as JSON\n"
          "  --progress   show progress even when stderr is not a terminal; --quiet: never\n"
          "  --no-wait    do not wait for a key at the end when a display is open\n"
          "  --check      read and prepare the scene (image maps too), report every warning\n"
          "               and error as a render would, write nothing; exit 0 or 1\n"
          "  --help       this text;  --version  the version\n"
          "\n"
          "ctrl-c (or SIGTERM, SIGHUP) stops after the current row and keeps the rows finished\n"
          "so far (exit status 130, 143, 129); a second one stops at once.\n",
          out);
}

/* rl-bench-mesh: where the time of loading a mesh file goes
 * (docs/performance.md, "Meshes from files").
 *
 * Reads one STL, OBJ or PLY file into a trianglelist as the scene's `stl`,
 * `obj` or `ply` does, prepares it as the renderer does (drop degenerate and
 * unused vertices, vertex normals with --smooth, the hierarchy), and
 * reports the CPU time of each step, the file's megabytes per CPU second,
 * and trianglelist_memory per triangle (raylab's own peak memory is for
 * /usr/bin/time: this tool holds more, as it builds the hierarchy twice).
 * The hierarchy's share of prepare is measured by building it again over
 * the prepared triangles' boxes with the trianglelist's own options (a copy
 * of mesh_bvh_options in src/geom/trianglelist.c: keep the two alike). Times
 * are CPU seconds (CLOCK_PROCESS_CPUTIME_ID), so that a busy machine
 * distorts them less; the best of --repeat runs is shown.
 *
 * Usage: rl-bench-mesh [--smooth] [--repeat N] stl|obj|ply FILE
 * Not a test: timings depend on the machine. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "geom/bvh.h"
#include "geom/mesh_reader.h"
#include "geom/trianglelist.h"

static const bvh_build_options bench_bvh_options = {8, 2.0, 1.0, BVH_LINEAR_ITEM_COUNT};

static double cpu_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

typedef struct bench_run {
    double read, prepare, hierarchy;
    long triangles, vertices;
    size_t memory;
} bench_run;

/* The hierarchy again, over the boxes of the prepared triangles. */
static double time_hierarchy(const object *list)
{
    long i, count = trianglelist_kept_count(list);
    bbox *boxes = malloc((size_t)count * sizeof *boxes);
    double start;
    bvh tree;
    if (!boxes)
        return -1.0;
    start = cpu_seconds();
    for (i = 0; i < count; i++) {
        vec3 c[3];
        int k;
        trianglelist_corners(list, i, c);
        boxes[i] = bbox_empty();
        for (k = 0; k < 3; k++)
            boxes[i] = bbox_add_point(boxes[i], c[k]);
    }
    if (bvh_build(&tree, boxes, (int)count, &bench_bvh_options) != 0) {
        free(boxes);
        return -1.0;
    }
    free(boxes);
    bvh_free(&tree);
    return cpu_seconds() - start;
}

static int run_once(mesh_format format, const char *path, int smooth, bench_run *out)
{
    rl_diagnostics diag = {NULL, NULL, 0};
    rl_error err;
    object *list = trianglelist_new();
    double start;
    int status;
    if (!list)
        return -1;
    trianglelist_set_smooth(list, smooth);
    start = cpu_seconds();
    status = mesh_read_file(list, path, format, srcloc_file(path), &diag, &err, &out->triangles);
    out->read = cpu_seconds() - start;
    if (status == 0) {
        start = cpu_seconds();
        status = object_prepare(list, &diag, &err) < 0 ? -1 : 0;
        out->prepare = cpu_seconds() - start;
    }
    if (status != 0)
        rl_error_print(&err, stderr);
    else {
        out->triangles = trianglelist_kept_count(list);
        out->vertices = trianglelist_vertex_count(list);
        out->memory = trianglelist_memory(list);
        out->hierarchy = time_hierarchy(list);
    }
    list->ops->destroy(list);
    return status;
}

static int format_named(const char *name, mesh_format *format)
{
    int f;
    for (f = 0; f < MESH_FORMAT_COUNT; f++)
        if (strcmp(name, mesh_format_keyword((mesh_format)f)) == 0) {
            *format = (mesh_format)f;
            return 0;
        }
    return -1;
}

static double file_megabytes(const char *path)
{
    FILE *f = fopen(path, "rb");
    long size = -1;
    if (f && fseek(f, 0, SEEK_END) == 0)
        size = ftell(f);
    if (f)
        fclose(f);
    return size < 0 ? 0.0 : (double)size / 1e6;
}

int main(int argc, char **argv)
{
    int i, smooth = 0, repeat = 3;
    mesh_format format;
    bench_run best = {0}, run;
    double mb;
    for (i = 1; i < argc - 2; i++) {
        if (strcmp(argv[i], "--smooth") == 0)
            smooth = 1;
        else if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc - 2)
            repeat = atoi(argv[++i]);
        else
            break;
    }
    if (i != argc - 2 || repeat < 1 || format_named(argv[i], &format) != 0) {
        fprintf(stderr, "usage: rl-bench-mesh [--smooth] [--repeat N] stl|obj|ply FILE\n");
        return 2;
    }
    for (i = 0; i < repeat; i++) {
        if (run_once(format, argv[argc - 1], smooth, &run) != 0)
            return 1;
        if (i == 0 || run.read + run.prepare < best.read + best.prepare)
            best = run;
    }
    mb = file_megabytes(argv[argc - 1]);
    printf("%s%s: %.1f MB, %ld triangles, %ld vertices (best of %d, CPU)\n", argv[argc - 1], smooth ? " (smooth)" : "",
           mb, best.triangles, best.vertices, repeat);
    printf("  read and share vertices  %.3f s  (%.0f MB/s)\n", best.read, mb / best.read);
    printf("  prepare                  %.3f s  (of which the hierarchy, built again: %.3f s)\n", best.prepare,
           best.hierarchy);
    printf("  load and prepare         %.3f s  (%.0f MB of file per CPU second)\n", best.read + best.prepare,
           mb / (best.read + best.prepare));
    printf("  memory                   %.2f bytes per triangle (trianglelist_memory %zu)\n",
           (double)best.memory / (double)best.triangles, best.memory);
    return 0;
}

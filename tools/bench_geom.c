/* rl-bench-geom: the geometry benchmark of docs/performance.md ("Geometry").
 *
 * Builds clouds of 10, 1000 and 100000 spheres (positions from a hash) and a
 * height field of 1000000 triangles in one trianglelist (added through
 * trianglelist_add), and reports for each: the time to prepare the world
 * (object prepare, which builds a trianglelist's own hierarchy, and the
 * top-level hierarchy), the peak resident memory of the process that built
 * and traced it (getrusage ru_maxrss; each scene runs in its own child
 * process), trianglelist_memory per triangle, and primary rays per second
 * through a 640x480 camera grid with and without the hierarchy. Times are
 * CPU seconds of the process (CLOCK_PROCESS_CPUTIME_ID), so that a busy
 * machine does not distort them; the wall time is shown beside them.
 *
 * Without the hierarchy the rays are traced in a spread-out order until
 * all are done or the time budget (--budget, default 30 s) runs out; the
 * rate of the subset is then reported and marked as extrapolated (the
 * budget is CPU time too). For the
 * trianglelist "without the hierarchy" means every triangle tested in turn
 * (the brute force the mesh's own hierarchy replaces).
 *
 * Usage: rl-bench-geom [--budget SECONDS] [--scene NAME]
 * NAME: spheres10, spheres1000, spheres100000, mesh1000000. Not a test:
 * timings depend on the machine. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "geom/sphere.h"
#include "geom/triangle.h"
#include "geom/trianglelist.h"
#include "geom/world.h"

#define IMAGE_WIDTH 640
#define IMAGE_HEIGHT 480
#define PIXELS (IMAGE_WIDTH * IMAGE_HEIGHT)
/* Visits the pixels in a spread-out order: 104729 is prime, hence coprime
 * with 640 * 480 = 2^12 3 5^2, so i * STRIDE mod PIXELS is a permutation. */
#define PIXEL_STRIDE 104729L

/* Timings are the process's CPU time: on a shared machine the wall clock
 * measures the neighbours as much as the code. */
static double seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

static double wall_seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

static long peak_resident_kib(void)
{
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss; /* kilobytes on Linux */
}

/* splitmix64 (Steele, Lea and Flood 2014) as a hash of an index. */
static uint64_t mix64(uint64_t x)
{
    x += UINT64_C(0x9e3779b97f4a7c15);
    x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
    return x ^ (x >> 31);
}

static double hashed_unit(uint64_t i) { return (double)(mix64(i) >> 11) * 0x1p-53; }

/* ---- the camera -------------------------------------------------------- */

typedef struct pinhole {
    vec3 eye, forward, right, up;
} pinhole;

static pinhole pinhole_looking_at(vec3 eye, vec3 target)
{
    pinhole p;
    p.eye = eye;
    p.forward = vec3_normalize(vec3_sub(target, eye));
    p.right = vec3_normalize(vec3_cross(p.forward, vec3_make(0, 0, 1)));
    p.up = vec3_cross(p.right, p.forward);
    return p;
}

/* A 4:3 image, 62 degrees across. */
static ray pinhole_ray(const pinhole *p, long pixel)
{
    double x = (2.0 * ((double)(pixel % IMAGE_WIDTH) + 0.5) / IMAGE_WIDTH - 1.0) * 0.6;
    double y = (1.0 - 2.0 * ((double)(pixel / IMAGE_WIDTH) + 0.5) / IMAGE_HEIGHT) * 0.45;
    ray r;
    r.origin = p->eye;
    r.direction = vec3_add(p->forward, vec3_add(vec3_scale(p->right, x), vec3_scale(p->up, y)));
    return r;
}

/* ---- the scenes ---------------------------------------------------------- */

typedef struct bench_scene {
    scene *s;
    pinhole camera;
    object *mesh; /* the trianglelist, or NULL */
} bench_scene;

static int own(scene *s, object *o)
{
    if (!o || scene_own_object(s, o) != 0 || scene_add_top_level(s, o) != 0)
        return -1;
    return 0;
}

/* Spheres of radius 0.5 to 1 in a cube, about one per 27 unit cubes, seen
 * from in front so that the cloud fills the picture. */
static int make_sphere_cloud(bench_scene *b, long count)
{
    double half = 1.5 * cbrt((double)count);
    long i;
    b->s = scene_new("spheres.rl");
    if (!b->s)
        return -1;
    for (i = 0; i < count; i++) {
        vec3 c = vec3_make(half * (2.0 * hashed_unit(4 * (uint64_t)i) - 1.0),
                           half * (2.0 * hashed_unit(4 * (uint64_t)i + 1) - 1.0),
                           half * (2.0 * hashed_unit(4 * (uint64_t)i + 2) - 1.0));
        if (own(b->s, sphere_new(c, 0.5 + 0.5 * hashed_unit(4 * (uint64_t)i + 3))) != 0)
            return -1;
    }
    b->camera = pinhole_looking_at(vec3_make(0, -3.0 * half - 2.0, 0), vec3_make(0, 0, 0));
    b->mesh = NULL;
    return 0;
}

static double terrain_height(long i, long j)
{
    /* Rolling hills plus a little hashed roughness. */
    return 12.0 * sin(i / 37.0) * cos(j / 23.0) + 0.7 * hashed_unit((uint64_t)(i * 100003 + j));
}

/* A 1000 x 500 height field: 1000000 triangles sharing 501501 vertices. */
static int make_terrain(bench_scene *b)
{
    const long nx = 1000, ny = 500;
    long i, j;
    b->s = scene_new("terrain.rl");
    b->mesh = trianglelist_new();
    if (!b->s || own(b->s, b->mesh) != 0)
        return -1;
    for (i = 0; i < nx; i++)
        for (j = 0; j < ny; j++) {
            vec3 p00 = vec3_make(i, j, terrain_height(i, j)), p10 = vec3_make(i + 1, j, terrain_height(i + 1, j));
            vec3 p01 = vec3_make(i, j + 1, terrain_height(i, j + 1));
            vec3 p11 = vec3_make(i + 1, j + 1, terrain_height(i + 1, j + 1));
            if (trianglelist_add(b->mesh, p00, p10, p11) != 0 || trianglelist_add(b->mesh, p00, p11, p01) != 0)
                return -1;
        }
    b->camera = pinhole_looking_at(vec3_make(500, -250, 250), vec3_make(500, 250, 0));
    return 0;
}

/* ---- tracing --------------------------------------------------------------- */

typedef struct trace_result {
    long rays, hits;
    double seconds, wall_seconds;
    unsigned long long tests;
} trace_result;

static unsigned long long total_tests(const geom_ctx *ctx)
{
    unsigned long long sum = 0;
    int k;
    for (k = 0; k < SHAPE_KIND_COUNT; k++)
        sum += ctx->tests[k];
    return sum;
}

/* Every triangle of the list in turn: the baseline its hierarchy beats. */
static int mesh_brute_force(const object *mesh, const ray *r)
{
    long i, count = trianglelist_kept_count(mesh);
    double nearest = INFINITY;
    int found = 0;
    for (i = 0; i < count; i++) {
        vec3 c[3];
        double t, u, v;
        trianglelist_corners(mesh, i, c);
        if (triangle_hit_watertight(c[0], c[1], c[2], r, 0.0, nearest, &t, &u, &v)) {
            nearest = t;
            found = 1;
        }
    }
    return found;
}

static int trace_one(const bench_scene *b, int brute_mesh, const ray *r, geom_ctx *ctx)
{
    hit h;
    if (brute_mesh)
        return mesh_brute_force(b->mesh, r);
    return scene_intersect(b->s, r, 0.0, INFINITY, &h, ctx);
}

/* Traces pixels in the spread-out order until all are done or the budget
 * is spent (checked every 64 rays). */
static trace_result trace_pixels(const bench_scene *b, int brute_mesh, double budget)
{
    trace_result out;
    geom_ctx ctx;
    double start = seconds_now(), wall_start = wall_seconds_now();
    long i;
    geom_ctx_init(&ctx);
    memset(&out, 0, sizeof out);
    for (i = 0; i < PIXELS; i++) {
        ray r = pinhole_ray(&b->camera, (i * PIXEL_STRIDE) % PIXELS);
        out.hits += trace_one(b, brute_mesh, &r, &ctx);
        out.rays++;
        if (i % 64 == 63 && seconds_now() - start > budget)
            break;
    }
    out.seconds = seconds_now() - start;
    out.wall_seconds = wall_seconds_now() - wall_start;
    /* The brute force tests every triangle of the list for every ray. */
    out.tests = brute_mesh ? (unsigned long long)out.rays * (unsigned long long)trianglelist_kept_count(b->mesh)
                           : total_tests(&ctx);
    geom_ctx_free(&ctx);
    return out;
}

static void print_trace(const char *name, const char *mode, const trace_result *t)
{
    double rate = t->rays / t->seconds;
    printf("%-14s %-13s %9.0f rays/s  %5.1f%% hit  %9.2f %s tests/ray  %s\n", name, mode, rate,
           100.0 * t->hits / t->rays, (double)t->tests / t->rays, strcmp(mode, "brute force") == 0 ? "triangle" : "object",
           t->rays < PIXELS ? "(extrapolated from a subset)" : "(all 307200 rays)");
    printf("%-14s %-13s %ld of %d rays in %.2f s CPU (%.2f s wall)%s", name, mode, t->rays, PIXELS, t->seconds,
           t->wall_seconds, t->rays < PIXELS ? "; all would take about " : "\n");
    if (t->rays < PIXELS)
        printf("%.0f s CPU\n", PIXELS / rate);
}

/* ---- one scene, in its own process ------------------------------------------ */

static int prepare_scene(bench_scene *b, int use_hierarchy, const char *name)
{
    world_options options;
    rl_error err;
    world_stats stats;
    double start = seconds_now(), wall_start = wall_seconds_now();
    options.use_hierarchy = use_hierarchy;
    if (scene_prepare_with_options(b->s, &options, NULL, &err) != 0) {
        fprintf(stderr, "rl-bench-geom: %s: %s\n", name, err.message);
        return -1;
    }
    scene_world_stats(b->s, &stats);
    if (use_hierarchy)
        printf("%-14s build         %8.3f s CPU (%.3f s wall: objects' prepare %.3f s, top-level hierarchy %.3f s; "
               "%d nodes, depth %d)\n",
               name, seconds_now() - start, wall_seconds_now() - wall_start, stats.prepare_seconds, stats.build_seconds,
               stats.nodes, stats.depth);
    return 0;
}

static int run_scene(const char *name, double budget)
{
    bench_scene b;
    trace_result with, without;
    int made;
    double start = seconds_now();
    memset(&b, 0, sizeof b);
    if (strcmp(name, "mesh1000000") == 0)
        made = make_terrain(&b);
    else
        made = make_sphere_cloud(&b, atol(name + strlen("spheres")));
    if (made != 0) {
        fprintf(stderr, "rl-bench-geom: %s: out of memory building the scene\n", name);
        return 1;
    }
    printf("%-14s scene         %8.3f s CPU to add %d objects%s\n", name, seconds_now() - start, b.s->object_count,
           b.mesh ? " (one trianglelist)" : "");
    if (prepare_scene(&b, 1, name) != 0)
        return 1;
    if (b.mesh)
        printf("%-14s memory        %8.1f bytes per triangle (trianglelist_memory %zu for %ld triangles, %ld "
               "vertices, %ld nodes)\n",
               name, (double)trianglelist_memory(b.mesh) / trianglelist_kept_count(b.mesh),
               trianglelist_memory(b.mesh), trianglelist_kept_count(b.mesh), trianglelist_vertex_count(b.mesh),
               trianglelist_node_count(b.mesh));
    with = trace_pixels(&b, 0, 1e30);
    print_trace(name, "hierarchy", &with);
    if (!b.mesh && prepare_scene(&b, 0, name) != 0)
        return 1;
    without = trace_pixels(&b, b.mesh != NULL, budget);
    print_trace(name, b.mesh ? "brute force" : "no hierarchy", &without);
    printf("%-14s speed-up      %8.1fx\n", name, (with.rays / with.seconds) / (without.rays / without.seconds));
    printf("%-14s peak memory   %8.1f MiB resident (ru_maxrss of this scene's process)\n", name,
           peak_resident_kib() / 1024.0);
    scene_free(b.s);
    return 0;
}

static const char *const scene_names[] = {"spheres10", "spheres1000", "spheres100000", "mesh1000000"};

int main(int argc, char **argv)
{
    double budget = 30.0;
    const char *only = NULL;
    int i, failed = 0;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--budget") == 0 && i + 1 < argc)
            budget = atof(argv[++i]);
        else if (strcmp(argv[i], "--scene") == 0 && i + 1 < argc)
            only = argv[++i];
        else {
            fprintf(stderr, "usage: rl-bench-geom [--budget SECONDS] [--scene NAME]\n");
            return 2;
        }
    }
    printf("rl-bench-geom: %dx%d primary rays per scene, no-hierarchy budget %.0f s\n", IMAGE_WIDTH, IMAGE_HEIGHT,
           budget);
    fflush(stdout);
    for (i = 0; i < (int)(sizeof scene_names / sizeof scene_names[0]); i++) {
        pid_t child;
        int status = 0;
        if (only && strcmp(only, scene_names[i]) != 0)
            continue;
        child = fork();
        if (child == 0) {
            int code = run_scene(scene_names[i], budget);
            fflush(stdout);
            _exit(code);
        }
        if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            failed = 1;
    }
    return failed;
}

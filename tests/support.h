/* Helpers shared by the unit tests. */
#ifndef RAYLAB_TESTS_SUPPORT_H
#define RAYLAB_TESTS_SUPPORT_H

#include <check.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "geom/shape.h"
#include "raylab/color.h"
#include "raylab/error.h"
#include "raylab/vec3.h"

/* Absolute path of a file in the source tree ("scenes/demo1.rl"). The
 * result lives until the next call with the same slot (0..3). */
const char *source_path(const char *relative);
/* A fresh temporary directory under the build tree, removed by the caller
 * with remove_tree. */
char *make_temp_dir(void);
void remove_tree(const char *path);
/* Reads a whole file; NULL when it cannot. *size receives the length. */
unsigned char *read_whole_file(const char *path, size_t *size);
int write_whole_file(const char *path, const void *data, size_t size);

/* How many random trials a property test makes: `full` natively; under an
 * emulator, where every instruction costs ten or more times as much, full /
 * RAYLAB_TEST_TRIAL_DIVISOR (the build's, or the environment variable of
 * that name when it is set), rounded up, and never fewer than `least` (or
 * `full`, when that is smaller). Tests that count outcomes scale their
 * bounds with the result. docs/testing.md, "Speed". */
long test_trials(long full, long least);

/* Deterministic pseudo-random draws for tests: the n-th draw of a seed is
 * a hash of both (SplitMix64's finaliser), so every case is reproducible on
 * its own; no rand(). */
static inline uint64_t mix64(uint64_t x)
{
    x += UINT64_C(0x9e3779b97f4a7c15);
    x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
    return x ^ (x >> 31);
}

typedef struct draw {
    uint64_t seed, n;
} draw;

static inline double next_unit(draw *d) { return (double)(mix64(mix64(d->seed) ^ d->n++) >> 11) * 0x1p-53; }
static inline double next_range(draw *d, double lo, double hi) { return lo + (hi - lo) * next_unit(d); }

static inline vec3 next_in_cube(draw *d, double half)
{
    double x = next_range(d, -half, half), y = next_range(d, -half, half);
    return vec3_make(x, y, next_range(d, -half, half));
}

/* Light through the world as black, clear (all of it) or tinted: the
 * counts by which shadow tests show they are strong enough. */
static inline void tally_light(rgb a, int *black, int *clear, int *tinted)
{
    if (rgb_is_black(a))
        ++*black;
    else if (a.r == 1.0 && a.g == 1.0 && a.b == 1.0)
        ++*clear;
    else
        ++*tinted;
}

/* The same hit, to the bit: object, t, part, surface coordinates, side. */
static inline int same_hit(const hit *a, const hit *b)
{
    return a->t == b->t && a->object == b->object && a->part == b->part && a->u == b->u && a->v == b->v &&
           a->flipped == b->flipped;
}

/* Warnings captured for assertions: the last one, where, and how many. */
typedef struct captured {
    char message[RL_MESSAGE_MAX];
    srcloc loc;
    int count;
} captured;

static inline void capture_warning(void *user, srcloc loc, const char *message)
{
    captured *c = user;
    snprintf(c->message, sizeof c->message, "%s", message);
    c->loc = loc;
    c->count++;
}

#define ck_assert_vec3_near(v, ex, ey, ez, tol)                                                           \
    do {                                                                                                   \
        vec3 v_ = (v);                                                                                     \
        ck_assert_msg(fabs(v_.x - (ex)) <= (tol) && fabs(v_.y - (ey)) <= (tol) && fabs(v_.z - (ez)) <= (tol), \
                      "%s = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", #v, v_.x, v_.y, v_.z,    \
                      (double)(ex), (double)(ey), (double)(ez));                                           \
    } while (0)

#endif

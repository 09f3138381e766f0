/* Helpers shared by the unit tests. */
#ifndef RAYLAB_TESTS_SUPPORT_H
#define RAYLAB_TESTS_SUPPORT_H

#include <check.h>
#include <stddef.h>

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

#define ck_assert_vec3_near(v, ex, ey, ez, tol)                                                           \
    do {                                                                                                   \
        vec3 v_ = (v);                                                                                     \
        ck_assert_msg(fabs(v_.x - (ex)) <= (tol) && fabs(v_.y - (ey)) <= (tol) && fabs(v_.z - (ez)) <= (tol), \
                      "%s = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", #v, v_.x, v_.y, v_.z,    \
                      (double)(ex), (double)(ey), (double)(ez));                                           \
    } while (0)

#endif

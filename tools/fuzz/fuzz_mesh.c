/* libFuzzer harness for the mesh readers (built by tools/fuzz.cmake with
 * -DRAYLAB_FUZZ=ON and clang). Every input is read as STL, OBJ and PLY
 * into a fresh trianglelist; a failure must say why, a success must have
 * added the triangles it counts, and is prepared smooth (vertex normals,
 * the hierarchy) and hit by a few rays.
 *
 *   build-fuzz/tools/rl-fuzz-mesh -max_total_time=60 -dict=tools/fuzz/mesh.dict CORPUS_DIR
 *
 * A crash found here becomes a case in tests/corpus/meshes.txt. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "geom/mesh_reader.h"
#include "geom/trianglelist.h"

static void trace_a_few(object *list)
{
    static const double directions[4][3] = {{0, 0, -1}, {1, 0.5, 0.25}, {-0.3, 1, 0}, {0.1, -0.2, 1}};
    geom_ctx ctx;
    int i;
    geom_ctx_init(&ctx);
    for (i = 0; i < 4; i++) {
        bbox b = object_bounds(list);
        ray r;
        hit h;
        r.direction = vec3_make(directions[i][0], directions[i][1], directions[i][2]);
        r.origin = vec3_sub(vec3_scale(vec3_add(b.lo, b.hi), 0.5), vec3_scale(r.direction, 10.0));
        if (!isfinite(r.origin.x) || !isfinite(r.origin.y) || !isfinite(r.origin.z))
            continue;
        if (object_intersect(list, &r, 0.0, INFINITY, &h, &ctx)) {
            vec3 n = hit_normal(&h, hit_point(&h, &r));
            if (!(fabs(vec3_length(n) - 1.0) < 1e-6))
                abort(); /* every normal, smooth or flat, is a unit vector */
        }
    }
    geom_ctx_free(&ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int format;
    for (format = 0; format < MESH_FORMAT_COUNT; format++) {
        object *list = trianglelist_new();
        rl_error err;
        long added = 0;
        if (!list)
            return 0;
        err.message[0] = '\0';
        if (mesh_read_memory(list, data, size, "fuzz", (mesh_format)format, NULL, &err, &added) != 0) {
            if (err.message[0] == '\0')
                abort(); /* a failure must say why */
        } else {
            if (added <= 0 || trianglelist_count(list) != added)
                abort();
            trianglelist_set_smooth(list, 1);
            if (list->ops->prepare(list, NULL, &err) == 0)
                trace_a_few(list);
        }
        list->ops->destroy(list);
    }
    return 0;
}

/* libFuzzer harness for the tokenizer, the parser and the geometry it
 * builds (built by tools/fuzz.cmake with -DRAYLAB_FUZZ=ON and clang). Every
 * input is parsed as a scene; one that parses is prepared and rendered at
 * 4 x 3 pixels, with its costly settings capped so that each run stays
 * short (recursion depth 4, anti-aliasing level 2, softness 2).
 *
 *   build-fuzz/tools/rl-fuzz-scene -max_total_time=60 -dict=tools/fuzz/scene.dict CORPUS_DIR
 *
 * A crash found here becomes a case in tests/corpus/. */
#include <stdint.h>
#include <stdlib.h>

#include "geom/world.h"
#include "raylab/parser.h"
#include "raylab/render.h"

static void render_tiny(scene *s)
{
    render_settings rs;
    render_ctx *ctx;
    rl_error err;
    unsigned char row[4 * 3];
    int i, y;
    for (i = 0; i < s->light_count; i++)
        if (s->lights[i].softness > 2)
            s->lights[i].softness = 2;
    render_settings_from_globals(&rs, &s->globals);
    rs.width = 4;
    rs.height = 3;
    if (rs.recdepth > 4)
        rs.recdepth = 4;
    if (rs.aa_level > 2)
        rs.aa_level = 2;
    ctx = render_ctx_new(s, &rs, &err);
    if (!ctx)
        return;
    for (y = 0; y < rs.height; y++)
        if (render_row(ctx, y, row, &err) != 0)
            break;
    render_ctx_free(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    scene *s = NULL;
    rl_error err;
    if (scene_parse_text("fuzz.rl", (const char *)data, size, &s, NULL, &err) != 0)
        return 0;
    if (scene_prepare(s, NULL, &err) == 0)
        render_tiny(s);
    scene_free(s);
    return 0;
}

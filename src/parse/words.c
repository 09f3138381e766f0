/* The words of the scene language, gathered from the keyword tables of the
 * parser's parts and from the registries whose names keywords take
 * (patterns, image formats), for the editor syntax files that
 * tools/editors/generate.py writes (docs/editors.md). */
#include "parse/parser_internal.h"

#include <string.h>

#include "raylab/image.h"
#include "raylab/texture.h"

void parse_visit_words(scene_word_visitor visit, void *user, const char *const *words, scene_word_kind kind)
{
    int i;
    for (i = 0; words[i]; i++) {
        const char *w = words[i];
        size_t n = strlen(w);
        visit(user, n > 1 && w[n - 1] == ':' ? SCENE_WORD_SECTION : kind, w);
    }
}

void scene_language_words(scene_word_visitor visit, void *user)
{
    int i;
    visit(user, SCENE_WORD_END, ":end");
    parse_scene_words(visit, user);
    parse_object_words(visit, user);
    parse_texture_words(visit, user);
    /* 4.4.3: pattern names; 4.12.3: format names (and none) */
    for (i = 0; i < PATTERN_COUNT; i++)
        visit(user, SCENE_WORD_VALUE, pattern_name((pattern_kind)i));
    for (i = 0; i <= IMAGE_FORMAT_NONE; i++)
        visit(user, SCENE_WORD_VALUE, image_format_name((image_format)i));
}

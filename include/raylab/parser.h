/* Reading scene files (chapter 4): a hand-written tokenizer and a
 * recursive-descent parser that build the scene graph. The first error stops
 * the parse and is reported with its file:line:column. */
#ifndef RAYLAB_PARSER_H
#define RAYLAB_PARSER_H

#include <stddef.h>

#include "raylab/error.h"
#include "raylab/scene.h"

/* Sections nest at most this deep (a Csg inside a Csg ...), so no input can
 * exhaust the C stack. */
#define PARSER_MAX_NESTING 256

/* The largest scene file read (bytes). */
#define PARSER_MAX_FILE_SIZE (1L << 30)

/* How messages name the scene read from standard input (path "-"). */
#define PARSER_STDIN_NAME "<stdin>"

/* Parses a whole scene; path "-" reads standard input. On success returns 0 and *out owns the scene; on
 * failure returns -1, fills err, and *out is NULL. Warnings go to diag
 * (which may be NULL). */
int scene_parse_file(const char *path, scene **out, rl_diagnostics *diag, rl_error *err);
int scene_parse_text(const char *name, const char *text, size_t size, scene **out, rl_diagnostics *diag,
                     rl_error *err);

/* The words of the language, straight from the parser's keyword tables, for
 * the editor syntax files (tools/editors/, docs/editors.md): section
 * openers ("sphere:"), ":end", the keywords inside sections ("radius") and
 * the named values keywords take ("checker", "planar", "srgb"). All lower
 * case; a word may be given more than once, and under more than one kind. */
typedef enum scene_word_kind {
    SCENE_WORD_SECTION,
    SCENE_WORD_END,
    SCENE_WORD_KEYWORD,
    SCENE_WORD_VALUE
} scene_word_kind;

typedef void (*scene_word_visitor)(void *user, scene_word_kind kind, const char *word);

void scene_language_words(scene_word_visitor visit, void *user);

#endif

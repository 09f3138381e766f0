/* rl-keywords: prints the words of the scene language from the parser's own
 * keyword tables (scene_language_words), one a line as "KIND WORD", KIND
 * being section, end, keyword or value. tools/editors/generate.py makes the
 * editor syntax files from this list (docs/editors.md). */
#include <stdio.h>

#include "raylab/parser.h"

static void print_word(void *user, scene_word_kind kind, const char *word)
{
    static const char *const kinds[] = {"section", "end", "keyword", "value"};
    fprintf((FILE *)user, "%s %s\n", kinds[kind], word);
}

int main(int argc, char **argv)
{
    (void)argv;
    if (argc != 1) {
        fprintf(stderr, "usage: rl-keywords (prints the scene language's words)\n");
        return 2;
    }
    scene_language_words(print_word, stdout);
    return fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
}

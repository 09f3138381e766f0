/* The temporary file's name, shared by both platform implementations:
 * "dir/name.tga" becomes "dir/.name.tga.raylab-<suffix>", in the target's
 * own directory so that the final rename stays within one file system.
 * When that name would pass the folder's limit on a name's length, the
 * target's name is cut to fit, so a 250-character output still gets its
 * temporary file (docs/output.md). The rule is the same for creating a
 * name and for recognising one a killed run left. */
#ifndef RAYLAB_PLATFORM_TEMP_NAME_H
#define RAYLAB_PLATFORM_TEMP_NAME_H

#include <stdlib.h>
#include <string.h>

#define TEMP_NAME_SUFFIX_LENGTH 6
#define TEMP_NAME_MARKER ".raylab-"

static const char temp_name_letters[] = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";

/* The temporary name for target with this suffix, its last component at
 * most name_limit bytes when the suffix is suffix_room bytes (malloc'd). */
static inline char *temp_name_template(const char *target, const char *suffix, size_t name_limit, size_t suffix_room)
{
    static const char marker[] = TEMP_NAME_MARKER;
    const char *slash = strrchr(target, '/');
    size_t dir_length = slash ? (size_t)(slash - target) + 1 : 0;
    size_t base_length = strlen(target) - dir_length, suffix_length = strlen(suffix);
    size_t overhead = 1 + (sizeof marker - 1) + suffix_room;
    char *name, *p;
    if (name_limit > overhead && base_length > name_limit - overhead)
        base_length = name_limit - overhead;
    name = malloc(dir_length + base_length + overhead + suffix_length + 1);
    if (!name)
        return NULL;
    p = name;
    memcpy(p, target, dir_length);
    p += dir_length;
    *p++ = '.';
    memcpy(p, target + dir_length, base_length);
    p += base_length;
    memcpy(p, marker, sizeof marker - 1);
    p += sizeof marker - 1;
    memcpy(p, suffix, suffix_length + 1);
    return name;
}

/* Six of temp_name_letters from a number (a seed, or a count: 1 gives
 * "000001"). */
static inline void temp_name_make_suffix(unsigned long number, char *suffix)
{
    int i;
    for (i = TEMP_NAME_SUFFIX_LENGTH - 1; i >= 0; i--) {
        suffix[i] = temp_name_letters[number % (sizeof temp_name_letters - 1)];
        number /= sizeof temp_name_letters - 1;
    }
    suffix[TEMP_NAME_SUFFIX_LENGTH] = '\0';
}

/* 1 when text is exactly a suffix temp_name_make_suffix (or mkstemp) makes. */
static inline int temp_name_is_suffix(const char *text)
{
    int i;
    for (i = 0; i < TEMP_NAME_SUFFIX_LENGTH; i++)
        if (!text[i] || !strchr(temp_name_letters, text[i]))
            return 0;
    return text[TEMP_NAME_SUFFIX_LENGTH] == '\0';
}

#endif

/* The temporary file's name, shared by both platform implementations:
 * "dir/name.tga" becomes "dir/.name.tga.raylab-<suffix>", in the target's
 * own directory so that the final rename stays within one file system. */
#ifndef RAYLAB_PLATFORM_TEMP_NAME_H
#define RAYLAB_PLATFORM_TEMP_NAME_H

#include <stdlib.h>
#include <string.h>

static char *temp_name_template(const char *target, const char *suffix)
{
    static const char marker[] = ".raylab-";
    const char *slash = strrchr(target, '/');
    size_t dir_length = slash ? (size_t)(slash - target) + 1 : 0;
    size_t target_length = strlen(target), suffix_length = strlen(suffix);
    char *name = malloc(target_length + suffix_length + sizeof marker + 1);
    char *p = name;
    if (!name)
        return NULL;
    memcpy(p, target, dir_length);
    p += dir_length;
    *p++ = '.';
    memcpy(p, target + dir_length, target_length - dir_length);
    p += target_length - dir_length;
    memcpy(p, marker, sizeof marker - 1);
    p += sizeof marker - 1;
    memcpy(p, suffix, suffix_length + 1);
    return name;
}

#endif

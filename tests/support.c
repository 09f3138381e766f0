#include "support.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef RAYLAB_TEST_TRIAL_DIVISOR
#define RAYLAB_TEST_TRIAL_DIVISOR 1
#endif

long test_trials(long full, long least)
{
    const char *text = getenv("RAYLAB_TEST_TRIAL_DIVISOR");
    long divisor = RAYLAB_TEST_TRIAL_DIVISOR, scaled;
    if (text && *text) {
        char *end;
        long v = strtol(text, &end, 10);
        if (*end == '\0' && v >= 1)
            divisor = v;
    }
    scaled = (full + divisor - 1) / divisor;
    if (least > full)
        least = full;
    return scaled < least ? least : scaled;
}

const char *source_path(const char *relative)
{
    static char slots[4][4096];
    static int next;
    char *slot = slots[next++ % 4];
    snprintf(slot, sizeof slots[0], "%s/%s", RAYLAB_SOURCE_DIR, relative);
    return slot;
}

char *make_temp_dir(void)
{
    char templ[4096];
    char *made;
    snprintf(templ, sizeof templ, "%s/tests/tmp-XXXXXX", RAYLAB_BUILD_DIR);
    made = mkdtemp(templ);
    if (!made)
        return NULL;
    made = malloc(strlen(templ) + 1);
    if (made)
        strcpy(made, templ);
    return made;
}

void remove_tree(const char *path)
{
    DIR *dir = opendir(path);
    struct dirent *entry;
    char child[4096];
    struct stat st;
    if (!dir) {
        remove(path);
        return;
    }
    while ((entry = readdir(dir)) != NULL) {
        if (strcmp(entry->d_name, ".") == 0 || strcmp(entry->d_name, "..") == 0)
            continue;
        snprintf(child, sizeof child, "%s/%s", path, entry->d_name);
        if (lstat(child, &st) == 0 && S_ISDIR(st.st_mode))
            remove_tree(child);
        else
            remove(child);
    }
    closedir(dir);
    rmdir(path);
}

unsigned char *read_whole_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    unsigned char *data = NULL;
    size_t used = 0, capacity = 0, n;
    if (!f)
        return NULL;
    for (;;) {
        if (used == capacity) {
            unsigned char *grown = realloc(data, capacity ? capacity * 2 : 65536);
            if (!grown) {
                free(data);
                fclose(f);
                return NULL;
            }
            data = grown;
            capacity = capacity ? capacity * 2 : 65536;
        }
        n = fread(data + used, 1, capacity - used, f);
        used += n;
        if (n == 0)
            break;
    }
    fclose(f);
    *size = used;
    return data;
}

int write_whole_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f)
        return -1;
    ok = fwrite(data, 1, size, f) == size;
    ok = (fclose(f) == 0) && ok;
    return ok ? 0 : -1;
}

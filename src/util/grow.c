#include "util/grow.h"

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void *rl_grow_array(void *items, int *capacity, int needed, size_t element_size)
{
    size_t new_capacity;
    void *grown;
    if (needed <= *capacity)
        return items;
    if (needed < 0 || element_size == 0)
        return NULL;
    new_capacity = *capacity > 0 ? (size_t)*capacity : 8;
    while (new_capacity < (size_t)needed)
        new_capacity *= 2;
    if (new_capacity > (size_t)INT_MAX)
        new_capacity = (size_t)INT_MAX;
    if (new_capacity < (size_t)needed || new_capacity > SIZE_MAX / element_size)
        return NULL;
    grown = realloc(items, new_capacity * element_size);
    if (!grown)
        return NULL;
    *capacity = (int)new_capacity;
    return grown;
}

void *rl_malloc_array(size_t count, size_t element_size)
{
    if (count == 0)
        count = 1;
    if (element_size == 0 || count > SIZE_MAX / element_size)
        return NULL;
    return malloc(count * element_size);
}

void *rl_realloc_array(void *items, size_t count, size_t element_size)
{
    if (count == 0)
        count = 1;
    if (element_size == 0 || count > SIZE_MAX / element_size)
        return NULL;
    return realloc(items, count * element_size);
}

char *rl_strdup(const char *text)
{
    size_t n = strlen(text) + 1;
    char *copy = malloc(n);
    if (copy)
        memcpy(copy, text, n);
    return copy;
}

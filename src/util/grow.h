/* Growable arrays without fixed tables: memory follows what the scene holds. */
#ifndef RAYLAB_UTIL_GROW_H
#define RAYLAB_UTIL_GROW_H

#include <stddef.h>

/* Returns items reallocated to hold at least `needed` elements (doubling), or
 * NULL on overflow or allocation failure, in which case `items` is untouched.
 * *capacity is updated on success. */
void *rl_grow_array(void *items, int *capacity, int needed, size_t element_size);

/* strdup is POSIX, not C99. */
char *rl_strdup(const char *text);

#endif

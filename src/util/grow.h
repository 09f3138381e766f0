/* Growable arrays without fixed tables: memory follows what the scene holds. */
#ifndef RAYLAB_UTIL_GROW_H
#define RAYLAB_UTIL_GROW_H

#include <stddef.h>

/* Returns items reallocated to hold at least `needed` elements (doubling), or
 * NULL on overflow or allocation failure, in which case `items` is untouched.
 * *capacity is updated on success. */
void *rl_grow_array(void *items, int *capacity, int needed, size_t element_size);

/* malloc and realloc of count elements; NULL when count * element_size
 * does not fit in a size_t (which may be 32 bits) or memory runs out. A
 * count of 0 allocates one element, so NULL always means failure. */
void *rl_malloc_array(size_t count, size_t element_size);
void *rl_realloc_array(void *items, size_t count, size_t element_size);

/* strdup is POSIX, not C99. */
char *rl_strdup(const char *text);

#endif

/* 4.4.2 colormaps: colours at ascending positions 0..1, looked up by linear
 * interpolation. No fixed number of entries (RayLab 1.1 allowed ten). */
#include <stdlib.h>
#include <string.h>

#include "raylab/texture.h"
#include "util/fp.h"
#include "util/grow.h"

/* The last entry whose position is <= index, or -1 when index lies before
 * the first entry. Binary search: maps may be long. Entries at equal
 * positions make a hard step; the later one wins at the step itself, so
 * each interval is [position_i, position_i+1). */
static int entry_at_or_below(const colormap *map, double index)
{
    int lo = 0, hi = map->count - 1, found = -1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        if (map->entries[mid].position <= index) {
            found = mid;
            lo = mid + 1;
        } else {
            hi = mid - 1;
        }
    }
    return found;
}

rgb colormap_lookup(const colormap *map, double index)
{
    const colormap_entry *below, *above;
    int i;
    if (!map || map->count <= 0)
        return rgb_make(0.0, 0.0, 0.0);
    /* Clamp to 0..1; a NaN index becomes 0. */
    index = fp_min(fp_max(index, 0.0), 1.0);
    i = entry_at_or_below(map, index);
    if (i < 0)
        return map->entries[0].color;
    if (i == map->count - 1)
        return map->entries[i].color;
    below = &map->entries[i];
    above = &map->entries[i + 1];
    /* above->position > index >= below->position, so the span is > 0. */
    return rgb_mix(below->color, above->color,
                   (index - below->position) / (above->position - below->position));
}

int colormap_set(colormap *map, const colormap_entry *entries, int count)
{
    colormap_entry *copy = NULL;
    if (count < 0)
        return -1;
    if (count > 0 && count == map->count && map->entries) {
        /* as many as before (a colour replacing a colour): in place */
        memmove(map->entries, entries, (size_t)count * sizeof *copy);
        return 0;
    }
    if (count > 0) {
        if ((size_t)count > (size_t)-1 / sizeof *copy)
            return -1;
        copy = rl_malloc_array((size_t)count, sizeof *copy);
        if (!copy)
            return -1;
        memcpy(copy, entries, (size_t)count * sizeof *copy);
    }
    free(map->entries);
    map->entries = copy;
    map->count = count;
    return 0;
}

int colormap_set_single(colormap *map, rgb color)
{
    colormap_entry two[2];
    two[0].position = 0.0;
    two[0].color = color;
    two[1].position = 1.0;
    two[1].color = rgb_make(0.0, 0.0, 0.0);
    return colormap_set(map, two, 2);
}

int colormap_copy(colormap *dst, const colormap *src)
{
    dst->entries = NULL;
    dst->count = 0;
    return colormap_set(dst, src->entries, src->count);
}

void colormap_free(colormap *map)
{
    free(map->entries);
    map->entries = NULL;
    map->count = 0;
}

/* The light buffer of a point light (light_buffer.h; docs/geometry.md,
 * "Shadow rays: the light buffer").
 *
 * Directions from the light are cut into the six faces of a cube: a
 * direction w belongs to the face of its largest component (axis a, its
 * sign s) at u = w[b] / |w[a]|, v = w[c] / |w[a]| (b, c the next axes),
 * both in [-1, 1]. Of each face only the window [u_lo, u_hi] x [v_lo,
 * v_hi] where some box is seen is cut into resolution x resolution cells;
 * a direction outside it meets no box, and a face where none is seen has
 * no cells.
 *
 * Why a cell holds everything a shadow ray can meet. A ray from origin o to
 * the light L is cast as the double ray o + t d, t in [0, |L - o|]; the
 * hierarchy tests the objects whose leaf box that ray meets, and a hit on
 * an object lies in its box. Along the whole ray, the double ray stays
 * within about |L - o| 1e-15 plus an ulp of |o| of the exact segment from
 * o to L (d and |L - o| are a few roundings from exact; the slab tests are
 * widened by 2 gamma(3)), and every point of that exact segment is seen
 * from L in exactly the direction o - L. Each box is widened by a margin
 * m = 1e-9 S, S the largest coordinate of the light and of every box, and
 * rays longer than 1e5 S are not answered (the caller walks the hierarchy):
 * then the deviation, at most about 1e-10 S, stays well inside m, so a box
 * the ray meets, widened by m, contains a point of the exact segment, and
 * the box's cells contain the direction o - L. A ray to a point T of a soft
 * light's disc, |T - L| <= r, is at every point o + s (T - o) within s r
 * <= r of the point o + s (L - o) of the segment to L, so boxes widened by
 * r + m and the cell of o - L hold everything it meets. The cells of a box are
 * bounded by the ratios at its corners, widened by 1e-9 in u and v for
 * their roundings; a box that straddles a face's plane covers the face,
 * and one that comes within 2 m of the light covers every cell. */
#include "geom/light_buffer.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>

#include "util/fp.h"
#include "util/grow.h"

#define FACES 6
#define MARGIN_OF_SCALE 1e-9 /* m = 1e-9 S */
#define REACH_OF_SCALE 1e5   /* rays up to 1e5 S long */
#define CELL_WIDENING 1e-9   /* in u and v */
#define MIN_RESOLUTION 64
#define MAX_RESOLUTION 256
/* A cell list may hold an item many times over the cells; when the lists
 * would pass this many entries per item plus ENTRIES_PER_CELL a cell, the
 * cells are made coarser, so that memory grows with the scene, never
 * beyond. */
#define ENTRIES_PER_ITEM 32
#define ENTRIES_PER_CELL 4

/* The part of a face where boxes are seen: cell column x = (u - u_lo) *
 * u_scale, x in [0, R), and the rows alike in v. */
typedef struct face_window {
    double u_lo, v_lo, u_span, v_span; /* the spans at least 2e-9: the ratios' widening */
    double u_scale, v_scale;           /* R / span */
    double u_offset, v_offset;         /* -u_lo u_scale, -v_lo v_scale */
    long first;                        /* the face's first cell, or -1 when no box is seen in it */
} face_window;

struct light_buffer {
    vec3 light;
    int resolution;
    double reach;     /* the longest ray answered */
    face_window windows[FACES];
    uint32_t *starts; /* (faces with a window) R^2 + 1: cell k holds items[starts[k] .. starts[k + 1]) */
    uint32_t *items;
};

/* A box as seen from the light: relative to it, widened. */
typedef struct relative_box {
    double lo[3], hi[3];
    int near_light; /* the light is within m of the widened box: every cell */
} relative_box;

/* The cells one box covers on one face: columns i0..i1, rows j0..j1. */
typedef struct cell_range {
    int i0, i1, j0, j1;
} cell_range;

/* The cell of position x = (u + 1) R / 2 along a face's edge. */
static int cell_at(double x, int resolution)
{
    if (!(x > 0.0))
        return 0;
    if (x >= resolution)
        return resolution - 1;
    return (int)x;
}

/* The ratios u0..u1, v0..v1 (widened) in which one box is seen on one face. */
typedef struct ratio_box {
    double u0, u1, v0, v1;
} ratio_box;

/* The box relative to the light, widened by `widening` (the disc's radius
 * and the margin); near the light when that comes within the margin. */
static relative_box relative_to_light(bbox box, vec3 light, double widening, double margin)
{
    relative_box r;
    double lo[3], hi[3], at[3];
    int axis, inside = 1;
    lo[0] = box.lo.x, lo[1] = box.lo.y, lo[2] = box.lo.z;
    hi[0] = box.hi.x, hi[1] = box.hi.y, hi[2] = box.hi.z;
    at[0] = light.x, at[1] = light.y, at[2] = light.z;
    for (axis = 0; axis < 3; axis++) {
        r.lo[axis] = (lo[axis] - at[axis]) - widening;
        r.hi[axis] = (hi[axis] - at[axis]) + widening;
        inside = inside && r.lo[axis] - margin <= 0.0 && r.hi[axis] + margin >= 0.0;
    }
    r.near_light = inside;
    return r;
}

/* The range of w[b] / A over the box, A = s w[a] in [a0, a1], a0 > 0. */
static void ratio_range(double b0, double b1, double a0, double a1, double *low, double *high)
{
    double p = b0 / a0, q = b0 / a1, r = b1 / a0, t = b1 / a1;
    *low = (p < q ? p : q) - CELL_WIDENING;
    *high = (r > t ? r : t) + CELL_WIDENING;
}

/* Where on face f (axis f / 2, negative when f is odd) the box may be
 * seen, within [-1, 1] x [-1, 1]; 0 when nowhere. */
static int face_ratios(const relative_box *box, int face, ratio_box *out)
{
    static const unsigned char next_axes[3][2] = {{1, 2}, {2, 0}, {0, 1}};
    unsigned a = (unsigned)face >> 1, negative = (unsigned)face & 1u, b = next_axes[a][0], c = next_axes[a][1];
    double a0 = negative ? -box->hi[a] : box->lo[a], a1 = negative ? -box->lo[a] : box->hi[a];
    double u0, u1, v0, v1;
    if (box->near_light || !(a0 > 0.0)) {
        if (!box->near_light && !(a1 > 0.0))
            return 0; /* wholly on the other side of the light */
        out->u0 = out->v0 = -1.0;
        out->u1 = out->v1 = 1.0;
        return 1;
    }
    ratio_range(box->lo[b], box->hi[b], a0, a1, &u0, &u1);
    if (u1 < -1.0 || u0 > 1.0)
        return 0; /* seen only in other faces */
    ratio_range(box->lo[c], box->hi[c], a0, a1, &v0, &v1);
    if (v1 < -1.0 || v0 > 1.0)
        return 0;
    out->u0 = fp_max(u0, -1.0), out->u1 = fp_min(u1, 1.0);
    out->v0 = fp_max(v0, -1.0), out->v1 = fp_min(v1, 1.0);
    return 1;
}

/* Where every item is seen, found once (its ratios on each face where it
 * is seen), and its cells at the resolution being tried, kept for the
 * count and the fill: item n covers the ranges first[n] .. first[n + 1] - 1
 * (at most FACES). A range fits in bytes, the resolution being at most
 * 256. */
#if MAX_RESOLUTION > 256
#error "an item's cells are kept in bytes: at most 256 a face edge"
#endif
typedef struct item_cells {
    ratio_box seen;
    unsigned char face, i0, i1, j0, j1;
} item_cells;

typedef struct cell_lists {
    item_cells *ranges; /* grown as items are seen: most are seen in one face */
    int capacity;       /* of ranges */
    size_t *first;      /* count + 1 */
} cell_lists;

/* Where each item is seen, and the windows: each face's ratios of every
 * box seen in it, united. 0, or -1 when memory runs out. */
static int find_windows(light_buffer *lb, const relative_box *boxes, const unsigned char *casts, int count,
                        cell_lists *cells)
{
    ratio_box seen[FACES];
    size_t used = 0;
    int n, face;
    for (face = 0; face < FACES; face++) {
        seen[face].u0 = seen[face].v0 = INFINITY;
        seen[face].u1 = seen[face].v1 = -INFINITY;
    }
    for (n = 0; n < count; n++) {
        cells->first[n] = used;
        for (face = 0; face < FACES && casts[n]; face++) {
            item_cells *c;
            const ratio_box *r;
            if (used + 1 > (size_t)cells->capacity) {
                item_cells *grown = used + 1 > (size_t)INT_MAX ? NULL
                                    : rl_grow_array(cells->ranges, &cells->capacity, (int)used + 1, sizeof *grown);
                if (!grown)
                    return -1;
                cells->ranges = grown;
            }
            c = &cells->ranges[used];
            r = &c->seen;
            if (!face_ratios(&boxes[n], face, &c->seen))
                continue;
            c->face = (unsigned char)face;
            used++;
            seen[face].u0 = fp_min(seen[face].u0, r->u0), seen[face].u1 = fp_max(seen[face].u1, r->u1);
            seen[face].v0 = fp_min(seen[face].v0, r->v0), seen[face].v1 = fp_max(seen[face].v1, r->v1);
        }
    }
    cells->first[count] = used;
    for (face = 0; face < FACES; face++) {
        face_window *w = &lb->windows[face];
        int seen_here = seen[face].u0 <= seen[face].u1;
        w->first = seen_here ? 0 : -1;
        w->u_lo = seen_here ? seen[face].u0 : 0.0;
        w->v_lo = seen_here ? seen[face].v0 : 0.0;
        w->u_span = seen_here ? seen[face].u1 - seen[face].u0 : 0.0;
        w->v_span = seen_here ? seen[face].v1 - seen[face].v0 : 0.0;
    }
    return 0;
}

/* The windows' cells at this resolution: the first cell of each face that
 * has a window, and the scales to cells. Returns the number of cells. */
static size_t place_windows(light_buffer *lb, int resolution)
{
    size_t cells = 0;
    int face;
    lb->resolution = resolution;
    for (face = 0; face < FACES; face++) {
        face_window *w = &lb->windows[face];
        if (w->first < 0)
            continue;
        w->first = (long)cells;
        w->u_scale = resolution / w->u_span;
        w->v_scale = resolution / w->v_span;
        w->u_offset = -w->u_lo * w->u_scale;
        w->v_offset = -w->v_lo * w->v_scale;
        cells += (size_t)resolution * (size_t)resolution;
    }
    return cells;
}

/* The cells of one box on one face. */
static cell_range cells_of(const face_window *w, const ratio_box *r, int resolution)
{
    cell_range c;
    c.i0 = cell_at((r->u0 - w->u_lo) * w->u_scale, resolution);
    c.i1 = cell_at((r->u1 - w->u_lo) * w->u_scale, resolution);
    c.j0 = cell_at((r->v0 - w->v_lo) * w->v_scale, resolution);
    c.j1 = cell_at((r->v1 - w->v_lo) * w->v_scale, resolution);
    return c;
}

static size_t cell_index(const light_buffer *lb, int face, int i, int j)
{
    return (size_t)lb->windows[face].first + (size_t)j * (size_t)lb->resolution + (size_t)i;
}

/* Finds the items' cells at this resolution and returns the entries the
 * lists would hold; stops past limit (the cells are then incomplete). */
static size_t find_cells(const light_buffer *lb, int count, size_t limit, cell_lists *cells)
{
    size_t total = 0, used, end = cells->first[count];
    for (used = 0; used < end && total <= limit; used++) {
        item_cells *c = &cells->ranges[used];
        cell_range r = cells_of(&lb->windows[c->face], &c->seen, lb->resolution);
        total += (size_t)(r.i1 - r.i0 + 1) * (size_t)(r.j1 - r.j0 + 1);
        c->i0 = (unsigned char)r.i0, c->i1 = (unsigned char)r.i1;
        c->j0 = (unsigned char)r.j0, c->j1 = (unsigned char)r.j1;
    }
    return total;
}

/* Counting pass (touched given: starts[k] += entries, and each row that
 * gets any marked in touched[face R + j]) or filling pass (touched NULL:
 * starts[k] holds the end of cell k; each item, last first, goes into the
 * place before it, so that starts[k] ends as the start of cell k and every
 * cell is in the order given). */
static void place_items(light_buffer *lb, const cell_lists *cells, int count, const uint32_t *order,
                        unsigned char *touched)
{
    int m, n, i, j, resolution = lb->resolution;
    size_t c;
    for (m = 0; m < count; m++) {
        int at = touched ? m : count - 1 - m;
        n = order ? (int)order[at] : at;
        for (c = cells->first[n]; c < cells->first[n + 1]; c++) {
            const item_cells *r = &cells->ranges[c];
            for (j = r->j0; j <= r->j1; j++) {
                size_t first = cell_index(lb, r->face, 0, j);
                uint32_t *row = lb->starts + first;
                if (touched) {
                    touched[first / (size_t)resolution] = 1;
                    for (i = r->i0; i <= r->i1; i++)
                        row[i]++;
                } else {
                    for (i = r->i0; i <= r->i1; i++)
                        lb->items[--row[i]] = (uint32_t)n;
                }
            }
        }
    }
}

/* starts[k] += starts[k - 1] over the cells: the one pass over all of
 * them, where most rows hold nothing (each of their cells ends where the
 * rows before end). */
static void sum_starts(uint32_t *starts, const unsigned char *touched, size_t cells, int resolution)
{
    size_t width = (size_t)resolution, rows = cells / width, row, k;
    uint32_t sum = 0;
    for (row = 0; row < rows; row++) {
        uint32_t *cell = starts + row * width;
        if (!touched[row]) {
            for (k = 0; k < width; k++)
                cell[k] = sum;
            continue;
        }
        for (k = 0; k < width; k++)
            cell[k] = sum += cell[k];
    }
}

/* The largest coordinate of the light and of every box: the scale of the
 * margins. 0 when something is not finite. */
static double scene_scale(vec3 light, const bbox *boxes, int count)
{
    double scale = vec3_max_abs(light);
    int n;
    for (n = 0; n < count; n++) {
        scale = fp_max(fp_max(vec3_max_abs(boxes[n].lo), vec3_max_abs(boxes[n].hi)), scale);
    }
    return isfinite(scale) ? scale : 0.0;
}

/* Twice the square root of the objects, within the bounds: finer cells
 * take fewer instructions a ray but touch more memory, and past about 300
 * objects cost more CPU time than they save (docs/performance.md). */
static int first_resolution(int count)
{
    double r = 2.0 * ceil(sqrt((double)count));
    return r > MAX_RESOLUTION ? MAX_RESOLUTION : r < MIN_RESOLUTION ? MIN_RESOLUTION : (int)r;
}

static int fill_cells(light_buffer *lb, const relative_box *boxes, const unsigned char *casts, int count,
                      const uint32_t *order)
{
    size_t cells, total, limit = (size_t)ENTRIES_PER_ITEM * (size_t)count;
    cell_lists lists;
    unsigned char *touched = NULL;
    int status = -1, resolution;
    lists.ranges = NULL;
    lists.capacity = 0;
    lists.first = rl_malloc_array((size_t)count + 1, sizeof *lists.first);
    if (!lists.first || find_windows(lb, boxes, casts, count, &lists) != 0)
        goto done;
    for (resolution = first_resolution(count);; resolution /= 2) {
        cells = place_windows(lb, resolution);
        total = find_cells(lb, count, limit + ENTRIES_PER_CELL * cells, &lists);
        if (total <= limit + ENTRIES_PER_CELL * cells || resolution == 1)
            break;
    }
    if (total > UINT32_MAX)
        goto done;
    lb->starts = calloc(cells + 1, sizeof *lb->starts);
    lb->items = rl_malloc_array(total > 0 ? total : 1, sizeof *lb->items);
    touched = calloc(cells / (size_t)lb->resolution + 1, 1);
    if (!lb->starts || !lb->items || !touched)
        goto done;
    place_items(lb, &lists, count, order, touched);
    sum_starts(lb->starts, touched, cells, lb->resolution); /* the end of each cell */
    lb->starts[cells] = (uint32_t)total;
    place_items(lb, &lists, count, order, NULL);
    status = 0;
done:
    free(lists.ranges);
    free(lists.first);
    free(touched);
    return status;
}

light_buffer *light_buffer_build(vec3 light, double radius, const bbox *boxes, const unsigned char *casts, int count,
                                 const uint32_t *order)
{
    double scale = scene_scale(light, boxes, count), widening;
    light_buffer *lb;
    relative_box *relative;
    int n;
    /* the margins must be normal numbers and the reach finite */
    if (count <= 0 || !(scale > 1e-290 && scale < 1e300) || !(radius >= 0.0 && radius < 1e300))
        return NULL;
    widening = radius + MARGIN_OF_SCALE * scale;
    lb = calloc(1, sizeof *lb);
    relative = rl_malloc_array((size_t)count, sizeof *relative);
    if (!lb || !relative) {
        free(lb);
        free(relative);
        return NULL;
    }
    lb->light = light;
    lb->reach = REACH_OF_SCALE * scale;
    for (n = 0; n < count; n++)
        relative[n] = relative_to_light(boxes[n], light, widening, MARGIN_OF_SCALE * scale);
    if (fill_cells(lb, relative, casts, count, order) != 0) {
        light_buffer_free(lb);
        lb = NULL;
    }
    free(relative);
    return lb;
}

void light_buffer_free(light_buffer *lb)
{
    if (!lb)
        return;
    free(lb->starts);
    free(lb->items);
    free(lb);
}

/* The cell of direction w from the light. Inline into both lookups: the
 * call cost each shadow and camera ray about 15 instructions
 * (docs/performance.md, "The fifth round"). */
static inline const uint32_t *items_in_direction(const light_buffer *lb, vec3 w, uint32_t *count)
{
    double x = fabs(w.x), y = fabs(w.y), z = fabs(w.z), along, u, v, inverse;
    const face_window *window;
    int face, resolution = lb->resolution;
    size_t k;
    if (x >= y && x >= z) {
        face = w.x < 0.0, along = x, u = w.y, v = w.z;
    } else if (y >= z) {
        face = 2 + (w.y < 0.0), along = y, u = w.z, v = w.x;
    } else {
        face = 4 + (w.z < 0.0), along = z, u = w.x, v = w.y;
    }
    if (!(along > 0.0))
        return NULL; /* the origin is the light, or not a number */
    window = &lb->windows[face];
    /* cells_of's (u / along - u_lo) R / span with one division: a few ulps
     * of R apart, far inside the ratios' widening of 1e-9, which is at
     * least 1e-9 R / 2 cells (a span is at most 2) */
    inverse = 1.0 / along;
    x = u * inverse * window->u_scale + window->u_offset;
    y = v * inverse * window->v_scale + window->v_offset;
    if (isnan(x) || isnan(y))
        return NULL;
    if (window->first < 0 || !(x >= 0.0 && x < resolution && y >= 0.0 && y < resolution)) {
        *count = 0; /* outside the window: no box is seen there */
        return lb->items;
    }
    k = cell_index(lb, face, (int)x, (int)y);
    *count = lb->starts[k + 1] - lb->starts[k];
    return lb->items + lb->starts[k];
}

const uint32_t *light_buffer_items(const light_buffer *lb, vec3 origin, double distance, uint32_t *count)
{
    if (!(distance <= lb->reach))
        return NULL;
    return items_in_direction(lb, vec3_sub(origin, lb->light), count);
}

/* A ray from the light's location itself: every point of the exact ray
 * is seen in its direction, and a hit on a box lies within the scale S of
 * the boxes, where the double ray is within an ulp or so of the exact one:
 * no reach to check. */
const uint32_t *light_buffer_items_along(const light_buffer *lb, vec3 direction, uint32_t *count)
{
    return items_in_direction(lb, direction, count);
}

int light_buffer_resolution(const light_buffer *lb) { return lb->resolution; }

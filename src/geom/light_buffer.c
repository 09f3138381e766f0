/* The light buffer of a point light (light_buffer.h; docs/geometry.md,
 * "Shadow rays: the light buffer").
 *
 * Directions from the light are cut into the six faces of a cube, each
 * face into resolution x resolution cells: a direction w belongs to the
 * face of its largest component (axis a, its sign s) at u = w[b] / |w[a]|,
 * v = w[c] / |w[a]| (b, c the next axes), both in [-1, 1].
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

struct light_buffer {
    vec3 light;
    int resolution;
    double reach;     /* the longest ray answered */
    uint32_t *starts; /* FACES R^2 + 1: cell k holds items[starts[k] .. starts[k + 1]) */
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

static int cell_of(double u, int resolution) { return cell_at((u + 1.0) * 0.5 * resolution, resolution); }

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

/* Which cells of face f (axis f / 2, negative when f is odd) the box may be
 * seen in; 0 when none. */
static int face_range(const relative_box *box, int face, int resolution, cell_range *out)
{
    static const unsigned char next_axes[3][2] = {{1, 2}, {2, 0}, {0, 1}};
    unsigned a = (unsigned)face >> 1, negative = (unsigned)face & 1u, b = next_axes[a][0], c = next_axes[a][1];
    double a0 = negative ? -box->hi[a] : box->lo[a], a1 = negative ? -box->lo[a] : box->hi[a];
    double u0, u1, v0, v1;
    if (box->near_light || !(a0 > 0.0)) {
        if (!box->near_light && !(a1 > 0.0))
            return 0; /* wholly on the other side of the light */
        out->i0 = out->j0 = 0;
        out->i1 = out->j1 = resolution - 1;
        return 1;
    }
    ratio_range(box->lo[b], box->hi[b], a0, a1, &u0, &u1);
    if (u1 < -1.0 || u0 > 1.0)
        return 0; /* seen only in other faces */
    ratio_range(box->lo[c], box->hi[c], a0, a1, &v0, &v1);
    if (v1 < -1.0 || v0 > 1.0)
        return 0;
    out->i0 = cell_of(u0, resolution);
    out->i1 = cell_of(u1, resolution);
    out->j0 = cell_of(v0, resolution);
    out->j1 = cell_of(v1, resolution);
    return 1;
}

static size_t cell_index(int face, int i, int j, int resolution)
{
    return ((size_t)face * (size_t)resolution + (size_t)j) * (size_t)resolution + (size_t)i;
}

/* The cells of every item, found once for the count and the fill: item n
 * covers the ranges first[n] .. first[n + 1] - 1 (at most FACES). A range
 * fits in bytes, the resolution being at most 256. */
#if MAX_RESOLUTION > 256
#error "an item's cells are kept in bytes: at most 256 a face edge"
#endif
typedef struct item_cells {
    unsigned char face, i0, i1, j0, j1;
} item_cells;

typedef struct cell_lists {
    item_cells *ranges; /* FACES count */
    size_t *first;      /* count + 1 */
} cell_lists;

/* Finds the items' cells at this resolution and returns the entries the
 * lists would hold; stops past limit (the lists are then incomplete). */
static size_t find_cells(const relative_box *boxes, const unsigned char *casts, int count, int resolution,
                         size_t limit, cell_lists *cells)
{
    size_t total = 0, used = 0;
    int n, face;
    for (n = 0; n < count && total <= limit; n++) {
        cells->first[n] = used;
        if (!casts[n])
            continue;
        for (face = 0; face < FACES; face++) {
            cell_range r;
            item_cells *c = &cells->ranges[used];
            if (!face_range(&boxes[n], face, resolution, &r))
                continue;
            total += (size_t)(r.i1 - r.i0 + 1) * (size_t)(r.j1 - r.j0 + 1);
            c->face = (unsigned char)face;
            c->i0 = (unsigned char)r.i0, c->i1 = (unsigned char)r.i1;
            c->j0 = (unsigned char)r.j0, c->j1 = (unsigned char)r.j1;
            used++;
        }
    }
    cells->first[n] = used;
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
                uint32_t *row = lb->starts + cell_index(r->face, 0, j, resolution);
                if (touched) {
                    touched[(size_t)r->face * (size_t)resolution + (size_t)j] = 1;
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
static void sum_starts(uint32_t *starts, const unsigned char *touched, int resolution)
{
    size_t rows = (size_t)FACES * (size_t)resolution, row, k, width = (size_t)resolution;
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
    int status = -1;
    lists.ranges = rl_malloc_array((size_t)count, FACES * sizeof *lists.ranges);
    lists.first = rl_malloc_array((size_t)count + 1, sizeof *lists.first);
    if (!lists.ranges || !lists.first)
        goto done;
    for (;;) {
        cells = (size_t)FACES * (size_t)lb->resolution * (size_t)lb->resolution;
        total = find_cells(boxes, casts, count, lb->resolution, limit + ENTRIES_PER_CELL * cells, &lists);
        if (total <= limit + ENTRIES_PER_CELL * cells || lb->resolution == 1)
            break;
        lb->resolution /= 2;
    }
    if (total > UINT32_MAX)
        goto done;
    lb->starts = calloc(cells + 1, sizeof *lb->starts);
    lb->items = rl_malloc_array(total > 0 ? total : 1, sizeof *lb->items);
    touched = calloc((size_t)FACES * (size_t)lb->resolution, 1);
    if (!lb->starts || !lb->items || !touched)
        goto done;
    place_items(lb, &lists, count, order, touched);
    sum_starts(lb->starts, touched, lb->resolution); /* the end of each cell */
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
    lb->resolution = first_resolution(count);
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

/* The cell of direction w from the light. */
static const uint32_t *items_in_direction(const light_buffer *lb, vec3 w, uint32_t *count)
{
    double x = fabs(w.x), y = fabs(w.y), z = fabs(w.z), along, u, v, half, step;
    int face;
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
    /* cell_of's (u / along + 1) R / 2 with one division: a few ulps of R
     * apart, far inside the cells' widening of 1e-9 */
    half = 0.5 * lb->resolution;
    step = half / along;
    u = u * step + half;
    v = v * step + half;
    if (isnan(u) || isnan(v))
        return NULL;
    k = cell_index(face, cell_at(u, lb->resolution), cell_at(v, lb->resolution), lb->resolution);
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

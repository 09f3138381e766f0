/* Orthonormal frames for the shapes built around an axis or a normal: the
 * cylinder and cone (4.2.8-4.2.9) are intersected in a canonical frame where
 * the axis runs along +z from 0 to the height, and the disc (4.2.7) uses the
 * two vectors spanning its plane for its bounds.
 *
 * When the axis runs along a coordinate axis the frame is a signed
 * permutation, so that converting to and from it is exact and the caps keep
 * their exact coordinates (an untransformed cylinder from z = 0 to z = 2 has
 * its end cap at z == 2.0). */
#ifndef RAYLAB_GEOM_AXIS_FRAME_H
#define RAYLAB_GEOM_AXIS_FRAME_H

#include <math.h>

#include "geom/shape.h"
#include "raylab/vec3.h"

/* hit.part of a cylinder or cone. */
enum axis_shape_part {
    AXIS_SHAPE_SIDE,
    AXIS_SHAPE_START_CAP, /* the disc at start, normal -u */
    AXIS_SHAPE_END_CAP    /* the disc at end, normal +u */
};

typedef struct axis_frame {
    vec3 e1, e2, u;   /* orthonormal, right-handed: e1 x e2 = u; u along the axis */
    double height;    /* |end - start| */
    int aligned_axis; /* 0, 1 or 2 when u is +-x, +-y or +-z exactly; -1 otherwise */
} axis_frame;

/* Two unit vectors completing the unit vector n to a right-handed
 * orthonormal basis, without branches on the direction: Duff, Burgess,
 * Christensen, Hery, Kensler, Liani and Villemin, "Building an Orthonormal
 * Basis, Revisited" (JCGT 2017). Exact for the six axis directions. */
static inline void orthonormal_basis(vec3 n, vec3 *b1, vec3 *b2)
{
    double sign = copysign(1.0, n.z);
    double a = -1.0 / (sign + n.z);
    double b = n.x * n.y * a;
    *b1 = vec3_make(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    *b2 = vec3_make(b, sign + n.y * n.y * a, -n.y);
}

/* The coordinate axis a unit vector runs along, or -1. */
static inline int axis_of_unit_vector(vec3 n)
{
    if (n.y == 0.0 && n.z == 0.0 && fabs(n.x) == 1.0)
        return 0;
    if (n.x == 0.0 && n.z == 0.0 && fabs(n.y) == 1.0)
        return 1;
    if (n.x == 0.0 && n.y == 0.0 && fabs(n.z) == 1.0)
        return 2;
    return -1;
}

/* v with one coordinate replaced (snapping a point onto a face). */
static inline vec3 vec3_with(vec3 v, int axis, double value)
{
    if (axis == 0)
        v.x = value;
    else if (axis == 1)
        v.y = value;
    else
        v.z = value;
    return v;
}

/* The frame of the axis from start to end. Returns 0, or 1 when the axis has
 * no length (or is not finite): the shape is degenerate. */
static inline int axis_frame_make(vec3 start, vec3 end, axis_frame *f)
{
    vec3 axis = vec3_sub(end, start);
    double length = vec3_length(axis);
    if (!(length > 0.0) || !isfinite(length))
        return 1;
    f->u = vec3_normalize(axis);
    f->aligned_axis = axis_of_unit_vector(f->u);
    /* Along a coordinate axis the length is that coordinate's difference,
     * exactly as computed, so that start + height reaches end. */
    f->height = f->aligned_axis >= 0 ? fabs(vec3_get(axis, f->aligned_axis)) : length;
    orthonormal_basis(f->u, &f->e1, &f->e2);
    return 0;
}

/* A direction in canonical coordinates (x along e1, y along e2, z along u). */
static inline vec3 axis_frame_vector(const axis_frame *f, vec3 v)
{
    return vec3_make(vec3_dot(f->e1, v), vec3_dot(f->e2, v), vec3_dot(f->u, v));
}

/* A point in canonical coordinates: start at the origin. */
static inline vec3 axis_frame_point(const axis_frame *f, vec3 start, vec3 p)
{
    return axis_frame_vector(f, vec3_sub(p, start));
}

/* A canonical point moved radially to the given distance from the axis
 * (unchanged when it lies on the axis). */
static inline vec3 axis_frame_at_radius(vec3 q, double radius)
{
    double radial = hypot(q.x, q.y);
    if (radial > 0.0) {
        q.x *= radius / radial;
        q.y *= radius / radial;
    }
    return q;
}

/* Back from canonical coordinates to the shape's own space. */
static inline vec3 axis_frame_to_object(const axis_frame *f, vec3 start, vec3 q)
{
    vec3 v = vec3_add(vec3_add(vec3_scale(f->e1, q.x), vec3_scale(f->e2, q.y)), vec3_scale(f->u, q.z));
    return vec3_add(start, v);
}

/* Half extents, along the world axes, of a disc of the given radius spanned
 * by the object-space vectors e1 and e2 and carried by the linear part of
 * to_world: an ellipse spanned by L e1 r and L e2 r reaches
 * r * sqrt((L e1)_i^2 + (L e2)_i^2) along axis i. */
static inline vec3 disc_half_extents(const double (*m)[4], vec3 e1, vec3 e2, double radius)
{
    double h[3];
    int i;
    for (i = 0; i < 3; i++) {
        double a = m[i][0] * e1.x + m[i][1] * e1.y + m[i][2] * e1.z;
        double b = m[i][0] * e2.x + m[i][1] * e2.y + m[i][2] * e2.z;
        h[i] = radius * sqrt(a * a + b * b);
    }
    return vec3_make(h[0], h[1], h[2]);
}

/* The part of the line o + t d (canonical coordinates) between the two
 * cap planes z = 0 and z = height: 0 when it runs beside them. A line
 * parallel to the caps gets the whole line, with part -1 at both ends. */
static inline int axis_frame_slab(double origin_z, double direction_z, double height, chord *out)
{
    double t_start, t_end;
    if (direction_z == 0.0) {
        if (origin_z < 0.0 || origin_z > height)
            return 0;
        out->t_in = -INFINITY;
        out->t_out = INFINITY;
        out->part_in = out->part_out = -1;
        return 1;
    }
    t_start = (0.0 - origin_z) / direction_z;
    t_end = (height - origin_z) / direction_z;
    out->t_in = fmin(t_start, t_end);
    out->t_out = fmax(t_start, t_end);
    out->part_in = direction_z > 0.0 ? AXIS_SHAPE_START_CAP : AXIS_SHAPE_END_CAP;
    out->part_out = direction_z > 0.0 ? AXIS_SHAPE_END_CAP : AXIS_SHAPE_START_CAP;
    return 1;
}

/* The overlap of the slab between the caps and a piece of the line inside
 * the side's surface: the shape's chord. On equal t the cap names the part
 * (a ray through the rim). 0 when they do not overlap or the overlap is
 * not bounded (a zero direction). */
static inline int axis_frame_overlap(const chord *caps, const chord *side, chord *out)
{
    *out = *caps;
    if (side->t_in > out->t_in) {
        out->t_in = side->t_in;
        out->part_in = side->part_in;
    }
    if (side->t_out < out->t_out) {
        out->t_out = side->t_out;
        out->part_out = side->part_out;
    }
    return out->t_in <= out->t_out && isfinite(out->t_in) && isfinite(out->t_out);
}

#endif

#include "raylab/affine.h"

#include <math.h>
#include <string.h>

static const affine identity_map = {{{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}}};

affine affine_identity(void) { return identity_map; }

affine affine_scaling(vec3 f)
{
    affine a = affine_identity();
    a.m[0][0] = f.x;
    a.m[1][1] = f.y;
    a.m[2][2] = f.z;
    return a;
}

affine affine_translation(vec3 t)
{
    affine a = affine_identity();
    a.m[0][3] = t.x;
    a.m[1][3] = t.y;
    a.m[2][3] = t.z;
    return a;
}

/* Sine and cosine of an angle in degrees, exact at multiples of 90 so that a
 * box rotated by 90 degrees keeps its faces at exact coordinates. */
static void sin_cos_degrees(double degrees, double *s, double *c)
{
    double reduced = fmod(degrees, 360.0);
    if (reduced < 0.0)
        reduced += 360.0;
    if (reduced == 0.0) {
        *s = 0.0, *c = 1.0;
    } else if (reduced == 90.0) {
        *s = 1.0, *c = 0.0;
    } else if (reduced == 180.0) {
        *s = 0.0, *c = -1.0;
    } else if (reduced == 270.0) {
        *s = -1.0, *c = 0.0;
    } else {
        double radians = reduced * (RL_PI / 180.0);
        *s = sin(radians);
        *c = cos(radians);
    }
}

static affine rotation_about(int axis, double degrees)
{
    affine a = affine_identity();
    double s, c;
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    sin_cos_degrees(degrees, &s, &c);
    /* Right-hand rule: about x, y turns towards z; about y, z towards x;
     * about z, x towards y. */
    a.m[i][i] = c;
    a.m[i][j] = -s;
    a.m[j][i] = s;
    a.m[j][j] = c;
    return a;
}

affine affine_rotation_degrees(vec3 degrees)
{
    affine rx = rotation_about(0, degrees.x);
    affine ry = rotation_about(1, degrees.y);
    affine rz = rotation_about(2, degrees.z);
    affine yx = affine_compose(&ry, &rx);
    return affine_compose(&rz, &yx);
}

affine affine_compose(const affine *outer, const affine *inner)
{
    affine r;
    int i, j;
    /* Every object's maps start as the identity: its product with itself
     * is itself, bit for bit (sums of 1 * 1 and of +0 products). */
    if (affine_is_identity(outer) && affine_is_identity(inner))
        return identity_map;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++) {
            double sum = outer->m[i][0] * inner->m[0][j] + outer->m[i][1] * inner->m[1][j] +
                         outer->m[i][2] * inner->m[2][j];
            if (j == 3)
                sum += outer->m[i][3];
            r.m[i][j] = sum;
        }
    }
    return r;
}

int affine_is_identity(const affine *a) { return memcmp(identity_map.m, a->m, sizeof identity_map.m) == 0; }

xform xform_identity(void)
{
    xform x;
    x.to_world = affine_identity();
    x.to_local = x.to_world;
    x.is_identity = 1;
    return x;
}

static xform xform_pair(affine to_world, affine to_local)
{
    xform x;
    x.to_world = to_world;
    x.to_local = to_local;
    x.is_identity = affine_is_identity(&to_world);
    return x;
}

xform xform_scale(vec3 f)
{
    return xform_pair(affine_scaling(f), affine_scaling(vec3_make(1.0 / f.x, 1.0 / f.y, 1.0 / f.z)));
}

xform xform_move(vec3 t) { return xform_pair(affine_translation(t), affine_translation(vec3_neg(t))); }

xform xform_rotate(vec3 degrees)
{
    affine r = affine_rotation_degrees(degrees);
    affine t = affine_identity();
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            t.m[i][j] = r.m[j][i];
    return xform_pair(r, t);
}

void xform_then(xform *current, const xform *outer)
{
    if (outer->is_identity)
        return;
    if (current->is_identity) {
        *current = *outer;
        return;
    }
    current->to_world = affine_compose(&outer->to_world, &current->to_world);
    current->to_local = affine_compose(&current->to_local, &outer->to_local);
    current->is_identity = affine_is_identity(&current->to_world);
}

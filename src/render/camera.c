/* 4.11: the camera looks from its location at its viewpoint, with z up. The
 * image plane is aspect.x wide and aspect.y high at distance aspect.z from
 * the eye; a larger z zooms in. */
#include "render/render_internal.h"

void camera_frame_init(camera_frame *frame, const camera *c, int width, int height)
{
    vec3 forward = vec3_normalize(vec3_sub(c->viewpoint, c->location));
    vec3 world_up = vec3_make(0.0, 0.0, 1.0);
    vec3 right = vec3_cross(forward, world_up);
    vec3 up;
    if (vec3_max_abs(right) == 0.0) {
        /* Looking straight down (or up) along z, "up" is undefined: we use
         * +y as the top of the picture, so that looking down x points right
         * and y up, like a map (docs/language.md, Camera). */
        right = vec3_cross(forward, vec3_make(0.0, 1.0, 0.0));
    }
    right = vec3_normalize(right);
    up = vec3_cross(right, forward);
    frame->eye = c->location;
    frame->forward = vec3_scale(forward, c->aspect.z);
    frame->right = vec3_scale(right, c->aspect.x);
    frame->up = vec3_scale(up, c->aspect.y);
    frame->width = width;
    frame->height = height;
}

vec3 camera_direction(const camera_frame *frame, double x, double y)
{
    double u = x / frame->width - 0.5;
    double v = 0.5 - y / frame->height;
    vec3 d = vec3_add(frame->forward, vec3_add(vec3_scale(frame->right, u), vec3_scale(frame->up, v)));
    return vec3_normalize(d);
}

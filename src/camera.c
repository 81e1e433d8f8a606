/* camera.c: ConstructRayThroughPixel, exactly the lecture's P1/P2/P/V.
 * Lesson 02: the ray through a pixel. */
#include "camera.h"

#include <math.h>

#define RS_PI 3.14159265358979323846

bool rs_camera_setup(rs_camera *cam)
{
    if (!(rs_length(cam->towards) > 0.0) || !(rs_length(cam->up) > 0.0)) return false;
    cam->towards = rs_normalize(cam->towards);
    cam->up = rs_normalize(cam->up);
    rs_vec3 side = rs_cross(cam->towards, cam->up);
    /* Parallel (or nearly): the image would have no defined "right". */
    if (!(rs_length(side) > 1e-9)) return false;
    cam->right = rs_normalize(side);
    cam->up_ = rs_cross(cam->right, cam->towards);
    cam->tan_theta = tan(cam->half_angle * (RS_PI / 180.0));
    return true;
}

rs_ray rs_camera_ray_at(const rs_camera *cam, int W, int H, double x, double y, rs_trace *tr)
{
    const rs_vec3 P0 = cam->eye;
    const double d = cam->distance;
    const double tan_theta = cam->tan_theta;
    /* Vertical half-angle from the aspect ratio: tan Φ = tan Θ · H / W. */
    const double tan_phi = tan_theta * (double)H / (double)W;
    /* Height of this row on the view plane: v = d · tan Φ · (1 − 2y/H). */
    const double v = d * tan_phi * (1.0 - (2.0 * y) / (double)H);
    const rs_vec3 centre = rs_add(P0, rs_scale(cam->towards, d));
    const rs_vec3 across = rs_scale(cam->right, d * tan_theta);
    const rs_vec3 lift = rs_scale(cam->up_, v);
    /* P1 = P0 + d·towards − d·tanΘ·right + v·up';  P2 = ... + d·tanΘ·right + v·up' */
    const rs_vec3 P1 = rs_add(rs_sub(centre, across), lift);
    const rs_vec3 P2 = rs_add(rs_add(centre, across), lift);
    /* P = P1 + (x/W)·(P2 − P1), then V = (P − P0)/|P − P0| */
    const rs_vec3 P = rs_add(P1, rs_scale(rs_sub(P2, P1), x / (double)W));
    const rs_vec3 V = rs_normalize(rs_sub(P, P0));
    if (RS_TRACING(tr)) {
        rs_step *s = rs_trace_step(tr, "camera.ray");
        rs_step_int(s, "i", (long)floor(x));
        rs_step_int(s, "j", (long)floor(y));
        rs_step_num(s, "x", x);
        rs_step_num(s, "y", y);
        rs_step_int(s, "W", W);
        rs_step_int(s, "H", H);
        rs_step_vec(s, "P0", P0);
        rs_step_vec(s, "towards", cam->towards);
        rs_step_vec(s, "up", cam->up);
        rs_step_vec(s, "right", cam->right);
        rs_step_vec(s, "up_prime", cam->up_);
        rs_step_num(s, "d", d);
        rs_step_num(s, "theta", cam->half_angle);
        rs_step_num(s, "tan_theta", tan_theta);
        rs_step_num(s, "tan_phi", tan_phi);
        rs_step_num(s, "v", v);
        rs_step_vec(s, "P1", P1);
        rs_step_vec(s, "P2", P2);
        rs_step_vec(s, "P", P);
        rs_step_vec(s, "V", V);
    }
    rs_ray ray = {P0, V};
    return ray;
}

rs_ray rs_camera_ray(const rs_camera *cam, int W, int H, int i, int j, rs_trace *tr)
{
    return rs_camera_ray_at(cam, W, H, (double)i + 0.5, (double)j + 0.5, tr);
}

/* camera.h: the ray through a pixel.
 * Lesson: "Constructing a ray through a pixel": P1, P2, P and V. */
#ifndef RS_CAMERA_H
#define RS_CAMERA_H

#include <stdbool.h>
#include "trace.h"
#include "vec3.h"
#include "shapes/shape.h"

/* The lecture's camera; towards is unit, right and up_ are derived (DESIGN.md). */
typedef struct rs_camera {
    rs_vec3 eye;          /* P0 */
    rs_vec3 towards;      /* unit viewing direction */
    rs_vec3 up;           /* as given (normalised) */
    rs_vec3 right;        /* normalize(towards × up) */
    rs_vec3 up_;          /* up' = right × towards */
    double half_angle;    /* Θ in degrees, horizontal, in (0, 90) */
    double distance;      /* d, > 0 */
    double tan_theta;     /* tan Θ, by rs_camera_setup: once per image, not per ray */
} rs_camera;

/* The ray from the eye through image point (x, y) of a W×H image, where x runs
 * from 0 at the left edge to W at the right and y from 0 at the top to H at the
 * bottom; the centre of pixel (i, j) is (i + 0.5, j + 0.5).
 * lecture: ConstructRayThroughPixel. */
rs_ray rs_camera_ray_at(const rs_camera *cam, int W, int H, double x, double y, rs_trace *tr);

/* The ray through the centre of pixel (i, j): the lecture's formula exactly. */
rs_ray rs_camera_ray(const rs_camera *cam, int W, int H, int i, int j, rs_trace *tr);

/* Derives right and up' from towards and up; false when they are parallel or zero. */
bool rs_camera_setup(rs_camera *cam);

#endif

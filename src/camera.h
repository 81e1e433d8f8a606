/* camera.h: the ray through a pixel.
 * Lesson: "Constructing a ray through a pixel": P1, P2, P and V. */
#ifndef RS_CAMERA_H
#define RS_CAMERA_H

#include "scene.h"
#include "trace.h"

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

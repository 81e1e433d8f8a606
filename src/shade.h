/* shade.h: GetColor, the local illumination at a hit.
 * Lesson 09: ambient + Lambert diffuse + Phong specular, with shadow rays. */
#ifndef RS_SHADE_H
#define RS_SHADE_H

#include "accel/accel.h"

/* What GetColor found at a hit: the point, the normal facing the ray, the colour. */
typedef struct rs_shading {
    rs_vec3 P;       /* hit point P0 + tV (zero on a miss) */
    rs_vec3 N;       /* unit normal, turned toward the ray (zero on a miss) */
    rs_vec3 color;   /* linear RGB, not clamped; the background on a miss */
} rs_shading;

/* The colour seen along `ray` given its closest hit; the background when
 * hit->prim < 0. Casts one shadow ray per light that faces the surface, through
 * the same accelerator. lecture: GetColor. */
rs_shading rs_shade(const rs_scene *scene, const rs_accel *accel, const rs_methods *m, const rs_ray *ray,
                 const rs_hit *hit, rs_stats *stats, rs_trace *tr);

#endif

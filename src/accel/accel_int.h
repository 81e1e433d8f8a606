/* accel_int.h: what the accelerators share internally.
 * Lesson 08: every structure ends in the same closest-hit bookkeeping. */
#ifndef RS_ACCEL_INT_H
#define RS_ACCEL_INT_H

#include "accel.h"

struct rs_accel {
    rs_accel_kind kind;
    const rs_scene *scene;
};

/* Tests primitive k and keeps it in *hit when it is closer than min_t (hit->t):
 * the lecture's "if (t < min_t) { min_t = t; min_primitive = k; }". Records one
 * `scene.closest` step with the decision. Returns true when it was accepted. */
bool rs_accel_try_prim(const rs_scene *scene, int k, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr);

bool rs_list_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr);

#endif

/* accel_int.h: what the accelerators share internally.
 * Lesson 08: every structure ends in the same closest-hit bookkeeping. */
#ifndef RS_ACCEL_INT_H
#define RS_ACCEL_INT_H

#include "accel.h"

struct rs_accel {
    rs_accel_kind kind;
    const rs_scene *scene;
};

/* Records one `scene.closest` step: candidate k's t and the decision on it. */
RS_COLD void rs_accel_record_candidate(rs_trace *tr, int k, int object, bool line_hits, double t, bool accepted,
                                       const char *reason, double min_t);

/* Tests primitive k and keeps it in *hit when it is closer than min_t (hit->t):
 * the lecture's "if (t < min_t) { min_t = t; min_primitive = k; }". Records one
 * `scene.closest` step with the decision. Returns true when it was accepted.
 * An RS_TWIN body: accelerators inline it into their traced and untraced loops. */
RS_TWIN bool rs_accel_try_prim(const rs_scene *scene, int k, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    rs_isect is;
    const int object = scene->prim_object[k];
    if (stats != NULL) stats->prim_tests++;
    const bool line_hits = rs_prim_intersect(scene, k, ray, m, object, &is, tr);
    /* The lecture's "if (t < min_t) { min_t = t; ... }", with t > ε for "in front".
     * Equal t keeps the earlier primitive: ties resolve by index everywhere. */
    const bool accepted = line_hits && is.t > RS_T_EPS && is.t < hit->t;
    if (RS_TRACING(tr)) {
        const char *reason = !line_hits ? "miss" : !(is.t > RS_T_EPS) ? "behind" : accepted ? "hit" : "farther";
        rs_accel_record_candidate(tr, k, object, line_hits, is.t, accepted, reason, accepted ? is.t : hit->t);
    }
    if (accepted) {
        hit->t = is.t;
        hit->prim = k;
        hit->object = object;
        hit->is = is;
    }
    return accepted;
}


bool rs_list_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr);

#endif

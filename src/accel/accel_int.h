/* accel_int.h: what the accelerators share internally.
 * Lesson 08: every structure ends in the same closest-hit bookkeeping. */
#ifndef RS_ACCEL_INT_H
#define RS_ACCEL_INT_H

#include "accel.h"

#include <float.h>
#include <math.h>

typedef struct rs_bounds_accel rs_bounds_accel;
typedef struct rs_bvh rs_bvh;

struct rs_accel {
    rs_accel_kind kind;
    const rs_scene *scene;
    double build_ms;          /* time spent building */
    rs_bounds_accel *bounds;  /* kind == RS_ACCEL_BOUNDS */
    rs_bvh *bvh;              /* kind == RS_ACCEL_BVH */
};

/* The interval [t_in, t_out] of the ray inside the box [lo, hi], clipped to
 * t >= 0; false when it misses. Conservative: the exit is widened by 2γ₃ (the
 * rounding bound of the slab arithmetic, as in pbrt), and callers pad their boxes,
 * so a primitive the ray hits is never culled. Zero and negative-zero direction
 * components are handled: inv = 1/V is ±∞ and a NaN from 0·∞ leaves the interval
 * as it was. */
#define RS_GAMMA3 ((3.0 * (DBL_EPSILON * 0.5)) / (1.0 - (3.0 * (DBL_EPSILON * 0.5))))
static inline bool rs_ray_box(rs_vec3 P0, rs_vec3 inv, rs_vec3 lo, rs_vec3 hi, double *t_in, double *t_out)
{
    double t0 = 0.0, t1 = INFINITY;
    const double o[3] = {P0.x, P0.y, P0.z}, iv[3] = {inv.x, inv.y, inv.z};
    const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    for (int a = 0; a < 3; a++) {
        double tn = (l[a] - o[a]) * iv[a];
        double tf = (h[a] - o[a]) * iv[a];
        if (tn > tf) { const double tmp = tn; tn = tf; tf = tmp; }
        tf *= 1.0 + (2.0 * RS_GAMMA3);
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        if (t0 > t1) return false;
    }
    *t_in = t0;
    *t_out = t1;
    return true;
}

/* A box entered at t_in can still hold the closest hit when t_in ≤ min_t (equal t
 * must be searched: ties go to the lower primitive index). The margin absorbs the
 * rounding of t_in. */
static inline bool rs_beyond_min_t(double t_in, double min_t) { return t_in > min_t * (1.0 + 1e-12); }

/* Pads a box outward, relative to its size and position, so that rounding of the
 * slab test never culls a primitive lying on its faces. */
static inline void rs_pad_box(rs_vec3 *lo, rs_vec3 *hi)
{
    const rs_vec3 ext = rs_sub(*hi, *lo);
    const double scale = fmax(fmax(fmax(fabs(lo->x), fabs(hi->x)), fmax(fabs(lo->y), fabs(hi->y))),
                              fmax(fmax(fabs(lo->z), fabs(hi->z)), fmax(ext.x, fmax(ext.y, ext.z))));
    const double pad = 1e-9 * scale;
    *lo = rs_sub(*lo, rs_v3(pad, pad, pad));
    *hi = rs_add(*hi, rs_v3(pad, pad, pad));
}

static inline rs_vec3 rs_inverse_dir(rs_vec3 V) { return rs_v3(1.0 / V.x, 1.0 / V.y, 1.0 / V.z); }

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
     * At equal t the lower primitive index wins, whatever order an accelerator
     * visits them in, so every accelerator returns the hit of brute force. */
    const bool accepted = line_hits && is.t > RS_T_EPS &&
                          (is.t < hit->t || (is.t == hit->t && hit->prim >= 0 && k < hit->prim));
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

/* bounds.c: one volume per object, sorted front to back, early termination. */
rs_bounds_accel *rs_bounds_build(const rs_scene *scene, rs_error *err);
void rs_bounds_destroy(rs_bounds_accel *b);
bool rs_bounds_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                         rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_bounds_describe(const rs_bounds_accel *b, rs_step *out);

/* bvh.c: binned-SAH bounding volume hierarchy. */
rs_bvh *rs_bvh_build(const rs_scene *scene, rs_error *err);
void rs_bvh_destroy(rs_bvh *bvh);
bool rs_bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_bvh_describe(const rs_bvh *bvh, rs_step *out);
size_t rs_bvh_memory(const rs_bvh *bvh);

#endif

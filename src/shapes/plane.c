/* plane.c: ray–plane intersection, P·N + d = 0.
 * Lesson 05: t = −(P0·N + d) / (V·N). */
#include "shape.h"

#include <math.h>

RS_TWIN bool plane_intersect(const rs_plane *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    const rs_vec3 P0 = ray->P0, V = ray->V, N = p->N;
    const double VdotN = rs_dot(V, N);
    const double P0dotN = rs_dot(P0, N);
    /* A ray parallel to the plane never meets it (or lies in it: no single point). */
    const bool parallel = VdotN == 0.0;
    const double t = parallel ? NAN : -(P0dotN + p->d) / VdotN;
    if (RS_TRACING(tr)) {
        rs_step *st = rs_trace_step(tr, "plane");
        rs_step_int(st, "object", id);
        rs_step_vec(st, "N", N);
        rs_step_num(st, "d", p->d);
        rs_step_vec(st, "P0", P0);
        rs_step_vec(st, "V", V);
        rs_step_num(st, "P0dotN", P0dotN);
        rs_step_num(st, "VdotN", VdotN);
        if (parallel) rs_step_null(st, "t");
        else rs_step_num(st, "t", t);
        rs_step_bool(st, "hit", !parallel && t > RS_T_EPS);
        if (parallel)
            rs_step_note(st, "plane.parallel",
                         "V·N = 0: the ray is parallel to the plane; the formula would divide by zero, "
                         "so the test reports a miss.");
        rs_note_direction(st, ray);
    }
    if (parallel) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

static RS_COLD bool traced(const rs_plane *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return plane_intersect(p, ray, id, out, tr);
}

bool rs_plane_intersect(const rs_plane *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(p, ray, id, out, tr);
    return plane_intersect(p, ray, id, out, NULL);
}

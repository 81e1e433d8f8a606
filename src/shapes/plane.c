/* plane.c: ray–plane intersection, P·N + d = 0.
 * Lesson 05: t = −(P0·N + d) / (V·N). */
#include "shape.h"
#include "kind.h"
#include "../range.h"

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

/* ---- the kind: {"type": "plane", "normal": N, "d": d} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    char num[32];
    rs_shape s = {.type = RS_SHAPE_PLANE};
    /* P·N + d = 0 with N unit: divide N and d by |N|, the same plane. */
    rs_plane *pl = &s.u.plane;
    double len = 1.0, d = 0.0;
    if (!rs_json_direction_field(ld, o, "normal", &pl->N, &len)) return false;
    /* d is bounded once divided by |normal| (below), like the normal itself. */
    const rs_json *dv = rs_json_member(o, "d");
    if (dv == NULL) return rs_json_fail_at(ld, "d", "missing required field");
    size_t at = rs_json_path_key(ld, "d");
    if (!rs_json_number_within(ld, dv, INFINITY, &d)) return false;
    rs_json_path_pop(ld, at);
    pl->d = d / len;
    if (!(fabs(pl->d) <= RS_MAX_COORD))
        return rs_json_fail_at(ld, "d", "d / |normal| = %s is beyond raystep's working range (|x| <= 1e30)",
                               rs_json_fmt_num(num, pl->d));
    return rs_scene_add_shape(ld, scene, &s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_plane_intersect(&s->u.plane, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)P;
    (void)is;
    return s->u.plane.N;
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_plane *pl = &rs_scene_shape(scene, k)->u.plane;
    rs_step_vec(o, "normal", pl->N);
    rs_step_num(o, "d", pl->d);
}

/* A plane is unbounded: no bounds (rs_shape_bounds gives ±inf). */
static const char *const keys[] = {"type", "name", "material", "normal", "d"};
const rs_shape_kind rs_kind_plane = {"plane", RS_SHAPE_PLANE, keys, RS_COUNT(keys), load, intersect, normal, NULL, describe};

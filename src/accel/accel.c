/* accel.c: building, dispatch and the closest-hit bookkeeping shared by all.
 * Lesson 08: the closest hit, min_t. */
#include "accel_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const kind_names[RS_ACCEL_COUNT] = {
    [RS_ACCEL_LIST] = "list",     [RS_ACCEL_BOUNDS] = "bounds", [RS_ACCEL_BVH] = "bvh",
    [RS_ACCEL_GRID] = "grid",     [RS_ACCEL_OCTREE] = "octree", [RS_ACCEL_BSP] = "bsp",
};

const char *rs_accel_kind_name(rs_accel_kind kind)
{
    return (kind >= 0 && kind < RS_ACCEL_COUNT) ? kind_names[kind] : "unknown";
}

bool rs_accel_kind_parse(const char *name, rs_accel_kind *kind)
{
    for (int k = 0; k < RS_ACCEL_COUNT; k++) {
        if (strcmp(name, kind_names[k]) == 0) {
            *kind = (rs_accel_kind)k;
            return true;
        }
    }
    return false;
}

rs_accel *rs_accel_build(const rs_scene *scene, rs_accel_kind kind, rs_error *err)
{
    if (kind != RS_ACCEL_LIST) {
        rs_error_set(err, 2, NULL, NULL, "--accel %s is not implemented yet (available: list)",
                     rs_accel_kind_name(kind));
        return NULL;
    }
    rs_accel *accel = calloc(1, sizeof *accel);
    if (accel == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory building the accelerator");
        return NULL;
    }
    accel->kind = kind;
    accel->scene = scene;
    return accel;
}

void rs_accel_destroy(rs_accel *accel) { free(accel); }
rs_accel_kind rs_accel_get_kind(const rs_accel *accel) { return accel->kind; }

void rs_accel_record_candidate(rs_trace *tr, int k, int object, bool line_hits, double t, bool accepted,
                               const char *reason, double min_t)
{
    rs_step *s = rs_trace_step(tr, "scene.closest");
    rs_step_int(s, "object", object);
    rs_step_int(s, "prim", k);
    if (line_hits) rs_step_num(s, "t", t);
    else rs_step_null(s, "t");
    rs_step_bool(s, "accepted", accepted);
    rs_step_str(s, "reason", reason);
    rs_step_num(s, "min_t", min_t);
    if (line_hits && !accepted && fabs(t) <= RS_T_EPS)
        rs_step_note(s, "ray.self_hit",
                     "t = %.3g ≈ 0 is rejected (t ≤ ε = %g): a ray leaving a surface must not "
                     "hit that same surface at its own origin.", t, RS_T_EPS);
}

static RS_COLD bool traced_intersect(const rs_accel *accel, const rs_ray *ray, double t_max, const rs_methods *m,
                                     const char *purpose, rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    rs_step *s = rs_trace_open(tr, "scene.intersect");
    rs_step_str(s, "purpose", purpose);
    rs_step_str(s, "accel", rs_accel_kind_name(accel->kind));
    rs_step_vec(s, "P0", ray->P0);
    rs_step_vec(s, "V", ray->V);
    rs_step_num(s, "t_min", RS_T_EPS);
    rs_step_num(s, "t_max", t_max);
    const bool found = rs_list_intersect(accel, ray, m, hit, stats, tr);
    rs_trace_close(tr);
    if (found) {
        rs_step_int(s, "object", hit->object);
        rs_step_int(s, "prim", hit->prim);
        rs_step_num(s, "t", hit->t);
    } else {
        rs_step_null(s, "object");
        rs_step_null(s, "prim");
        rs_step_null(s, "t");
    }
    return found;
}

bool rs_accel_intersect(const rs_accel *accel, const rs_ray *ray, double t_max, const rs_methods *m,
                        const char *purpose, rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    hit->t = t_max;
    hit->prim = -1;
    hit->object = -1;
    memset(&hit->is, 0, sizeof hit->is);
    if (stats != NULL) stats->rays++;
    if (RS_TRACING(tr)) return traced_intersect(accel, ray, t_max, m, purpose, hit, stats, tr);
    return rs_list_intersect(accel, ray, m, hit, stats, tr);
}

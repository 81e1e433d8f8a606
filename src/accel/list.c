/* list.c: brute force: test every primitive, keep the nearest.
 * Lesson 08: FindIntersection over the whole scene, "min_t". */
#include "accel_int.h"

RS_TWIN bool list_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                            rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    for (int k = 0; k < scene->n_prims; k++) rs_accel_try_prim(scene, k, ray, m, hit, stats, tr);
    return hit->prim >= 0;
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                           rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    return list_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_list_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return list_intersect(accel, ray, m, hit, stats, NULL);
}

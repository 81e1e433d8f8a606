/* accel.c: building, dispatch and the closest-hit bookkeeping shared by all.
 * Lesson 08: the closest hit, min_t. */
#include "accel_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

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

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ((double)ts.tv_sec * 1e3) + ((double)ts.tv_nsec * 1e-6);
}

rs_accel *rs_accel_build(const rs_scene *scene, rs_accel_kind kind, rs_error *err)
{
    return rs_accel_build_with(scene, kind, NULL, err);
}

rs_accel *rs_accel_build_with(const rs_scene *scene, rs_accel_kind kind, const rs_accel_options *opt,
                              rs_error *err)
{
    static const rs_accel_options defaults;
    if (opt == NULL) opt = &defaults;
    if (kind < 0 || kind >= RS_ACCEL_COUNT) {
        rs_error_set(err, 2, NULL, NULL, "unknown accelerator %d", (int)kind);
        return NULL;
    }
    rs_accel *accel = calloc(1, sizeof *accel);
    if (accel == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory building the accelerator");
        return NULL;
    }
    accel->kind = kind;
    accel->scene = scene;
    /* A cell structure's walk places the ray's points with a rounding of a few ulps
     * of the origin's coordinates; its cells are padded by 10^-9 of the scene's scale
     * (rs_accel_pad_of) against that rounding, which holds while the origin lies
     * within 2^16 scales (a factor 280 to spare). From farther out (a camera 10^60
     * cells away) the walk cannot tell its cells apart: such a ray is searched as
     * list does, which is the hit to return. */
    const bool cells = kind == RS_ACCEL_GRID || kind == RS_ACCEL_OCTREE || kind == RS_ACCEL_BSP;
    const double scale = cells ? rs_accel_scene_scale(scene) : 0.0;
    accel->reach = scale > 0.0 ? ldexp(scale, 16) : INFINITY;
    const double start = now_ms();
    bool ok = true;
    switch (kind) {
    case RS_ACCEL_LIST: break;
    case RS_ACCEL_BOUNDS: ok = (accel->bounds = rs_bounds_build(scene, err)) != NULL; break;
    case RS_ACCEL_BVH: ok = (accel->bvh = rs_bvh_build(scene, err)) != NULL; break;
    case RS_ACCEL_GRID: ok = (accel->grid = rs_grid_build(scene, opt->grid_res, scale, err)) != NULL; break;
    case RS_ACCEL_OCTREE:
        ok = (accel->octree = rs_octree_build(scene, opt->octree_max_depth, opt->octree_leaf_prims,
                                              opt->octree_fork_min, scale, err)) != NULL;
        break;
    case RS_ACCEL_BSP: ok = (accel->bsp = rs_bsp_build(scene, opt->bsp_planes, scale, err)) != NULL; break;
    case RS_ACCEL_COUNT: break;
    }
    accel->build_ms = now_ms() - start;
    if (!ok) {
        rs_accel_destroy(accel);
        return NULL;
    }
    return accel;
}

void rs_accel_destroy(rs_accel *accel)
{
    if (accel == NULL) return;
    switch (accel->kind) {
    case RS_ACCEL_BOUNDS: rs_bounds_destroy(accel->bounds); break;
    case RS_ACCEL_BVH: rs_bvh_destroy(accel->bvh); break;
    case RS_ACCEL_GRID: rs_grid_destroy(accel->grid); break;
    case RS_ACCEL_OCTREE: rs_octree_destroy(accel->octree); break;
    case RS_ACCEL_BSP: rs_bsp_destroy(accel->bsp); break;
    case RS_ACCEL_LIST: case RS_ACCEL_COUNT: break;
    }
    free(accel);
}

double rs_accel_build_ms(const rs_accel *accel) { return accel->build_ms; }

size_t rs_accel_memory(const rs_accel *accel)
{
    switch (accel->kind) {
    case RS_ACCEL_BVH: return rs_bvh_memory(accel->bvh);
    case RS_ACCEL_GRID: return rs_grid_memory(accel->grid);
    case RS_ACCEL_OCTREE: return rs_octree_memory(accel->octree);
    case RS_ACCEL_BSP: return rs_bsp_memory(accel->bsp);
    default: return 0;   /* list and bounds hold nothing worth counting */
    }
}

void rs_accel_describe(const rs_accel *accel, rs_step *out)
{
    /* No build time here: traces must be the same on every run. */
    rs_step_str(out, "kind", rs_accel_kind_name(accel->kind));
    switch (accel->kind) {
    case RS_ACCEL_BOUNDS: rs_bounds_describe(accel->bounds, out); break;
    case RS_ACCEL_BVH: rs_bvh_describe(accel->bvh, out); break;
    case RS_ACCEL_GRID: rs_grid_describe(accel->grid, out); break;
    case RS_ACCEL_OCTREE: rs_octree_describe(accel->octree, out); break;
    case RS_ACCEL_BSP: rs_bsp_describe(accel->bsp, out); break;
    case RS_ACCEL_LIST: case RS_ACCEL_COUNT: break;
    }
}

/* The structure's own search (the closest-hit loop over what it selects); list's for
 * a ray from beyond the structure's reach (rs_accel_build_with). */
RS_TWIN bool search(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *stats,
                    rs_trace *tr)
{
    const double far = fmax(fabs(ray->P0.x), fmax(fabs(ray->P0.y), fabs(ray->P0.z)));
    if (!(far <= accel->reach)) return rs_list_intersect(accel, ray, m, hit, stats, tr);
    switch (accel->kind) {
    case RS_ACCEL_BOUNDS: return rs_bounds_intersect(accel, ray, m, hit, stats, tr);
    case RS_ACCEL_BVH: return rs_bvh_intersect(accel, ray, m, hit, stats, tr);
    case RS_ACCEL_GRID: return rs_grid_intersect(accel, ray, m, hit, stats, tr);
    case RS_ACCEL_BSP: return rs_bsp_intersect(accel, ray, m, hit, stats, tr);
    case RS_ACCEL_OCTREE: return rs_octree_intersect(accel, ray, m, hit, stats, tr);
    default: return rs_list_intersect(accel, ray, m, hit, stats, tr);
    }
}

rs_accel_kind rs_accel_get_kind(const rs_accel *accel) { return accel->kind; }

int rs_accel_locate(const rs_accel *accel, rs_vec3 P, rs_step *cell, rs_trace *tr, rs_error *err)
{
    switch (accel->kind) {
    case RS_ACCEL_GRID: return rs_grid_locate(accel->grid, P, cell, tr);
    case RS_ACCEL_OCTREE: return rs_octree_locate(accel->octree, P, cell, tr);
    case RS_ACCEL_BSP: return rs_bsp_locate(accel->bsp, P, cell, tr);
    default:
        rs_error_set(err, 2, NULL, NULL, "locate needs --accel bsp, octree or grid (cells), not %s",
                     rs_accel_kind_name(accel->kind));
        return -2;
    }
}

double rs_accel_scene_scale(const rs_scene *scene)
{
    rs_vec3 lo = rs_v3(INFINITY, INFINITY, INFINITY), hi = rs_neg(lo);
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 a, b;
        rs_prim_bounds(scene, k, &a, &b);
        if (!rs_vfinite(a) || !rs_vfinite(b)) continue;
        lo = rs_vmin(lo, a);
        hi = rs_vmax(hi, b);
    }
    if (!rs_vfinite(lo)) return 0.0;
    const rs_vec3 ext = rs_sub(hi, lo);
    return fmax(fmax(fmax(fabs(lo.x), fabs(hi.x)), fmax(fabs(lo.y), fabs(hi.y))),
                fmax(fmax(fabs(lo.z), fabs(hi.z)), fmax(ext.x, fmax(ext.y, ext.z))));
}


bool rs_accel_padded_bounds(const rs_scene *scene, int k, double pad, rs_vec3 *lo, rs_vec3 *hi)
{
    rs_prim_bounds(scene, k, lo, hi);
    if (!rs_vfinite(*lo) || !rs_vfinite(*hi)) return false;
    rs_pad_box(lo, hi);
    *lo = rs_sub(*lo, rs_v3(pad, pad, pad));
    *hi = rs_add(*hi, rs_v3(pad, pad, pad));
    return true;
}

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
    if (line_hits && !accepted && fabs(t) <= RS_T_EPS) {
        /* The values the text quotes, so the viewer writes it in the page's language. */
        rs_step *note = rs_step_note(s, "ray.self_hit",
                                     "t = %.3g ≈ 0 is rejected (t ≤ ε = %g): a ray leaving a surface must not "
                                     "hit that same surface at its own origin.", t, RS_T_EPS);
        rs_note_str(note, "case", "rejected");
        rs_note_num(note, "t", t);
        rs_note_num(note, "epsilon", RS_T_EPS);
    }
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
    const bool found = search(accel, ray, m, hit, stats, tr);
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
    return search(accel, ray, m, hit, stats, NULL);
}

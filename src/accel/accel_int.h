/* accel_int.h: what the accelerators share internally.
 * Lesson 08: every structure ends in the same closest-hit bookkeeping. */
#ifndef RS_ACCEL_INT_H
#define RS_ACCEL_INT_H

#include "accel.h"

#include <float.h>
#include <math.h>

typedef struct rs_bounds_accel rs_bounds_accel;
typedef struct rs_bvh rs_bvh;
typedef struct rs_grid rs_grid;
typedef struct rs_octree rs_octree;
typedef struct rs_bsp rs_bsp;
typedef struct rs_cell_ref rs_cell_ref;   /* cell_search.h */

/* A tagged union: `kind` says which member of the union is live (none for list),
 * and accel.c switches on it once per operation. */
struct rs_accel {
    rs_accel_kind kind;
    const rs_scene *scene;
    double build_ms;          /* time spent building */
    double reach;             /* grid, octree, BSP: a ray whose origin lies farther out (any coordinate) is
                                 searched as list does (see search in accel.c); ∞ for the others */
    union {
        rs_bounds_accel *bounds;  /* kind == RS_ACCEL_BOUNDS */
        rs_bvh *bvh;              /* kind == RS_ACCEL_BVH */
        rs_grid *grid;            /* kind == RS_ACCEL_GRID */
        rs_octree *octree;        /* kind == RS_ACCEL_OCTREE */
        rs_bsp *bsp;              /* kind == RS_ACCEL_BSP */
    };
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

/* floor(x) clamped to [first, last] (0 ≤ first ≤ last), for every x: clamped as a
 * double first, so that an x beyond the range of long (a ray's origin far outside the
 * structure, ∞) or NaN (clamped to first) is never converted; inside, truncation is
 * floor (x > first ≥ 0). No call to floor (not inlined without SSE4.1). */
static inline long rs_floor_clamp(double x, long first, long last)
{
    if (!(x > (double)first)) return first;
    if (x >= (double)last) return last;
    return (long)x;
}

static inline rs_vec3 rs_inverse_dir(rs_vec3 V) { return rs_v3(1.0 / V.x, 1.0 / V.y, 1.0 / V.z); }

/* P inside the closed box [lo, hi] (a point on a face is inside). */
static inline bool rs_box_contains(rs_vec3 lo, rs_vec3 hi, rs_vec3 P)
{
    return P.x >= lo.x && P.y >= lo.y && P.z >= lo.z && P.x <= hi.x && P.y <= hi.y && P.z <= hi.z;
}

/* Adds one ray's counters (kept on the stack while it is cast) to *stats, if any. */
static inline void rs_stats_add(rs_stats *stats, const rs_stats *ray)
{
    if (stats == NULL) return;
    stats->node_visits += ray->node_visits;
    stats->prim_tests += ray->prim_tests;
}

/* Records one `scene.closest` step: candidate k's t and the decision on it. */
RS_COLD void rs_accel_record_candidate(rs_trace *tr, int k, int object, bool line_hits, double t, bool accepted,
                                       const char *reason, double min_t);

/* Tests primitive k and keeps it in *hit when it is closer than min_t (hit->t):
 * the lecture's "if (t < min_t) { min_t = t; min_primitive = k; }". Records one
 * `scene.closest` step with the decision. Returns true when it was accepted.
 * An RS_TWIN body: accelerators inline it into their traced and untraced loops. */
/* The lecture's "if (t < min_t) { min_t = t; ... }", with t > ε for "in front".
 * At equal t the lower primitive index wins, whatever order an accelerator visits
 * them in, so every accelerator returns the hit of brute force. */
static inline bool rs_accel_closer(double t, int k, const rs_hit *hit)
{
    return t > RS_T_EPS && (t < hit->t || (t == hit->t && hit->prim >= 0 && k < hit->prim));
}

RS_TWIN bool rs_accel_try_prim(const rs_scene *scene, int k, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    rs_isect is;
    if (stats != NULL) stats->prim_tests++;
    if (!RS_TRACING(tr)) {
        /* A triangle whose plane is crossed behind the origin or beyond min_t cannot
         * be accepted, inside or not: its t is the one the test computes (the same
         * rs_triangle_plane_t), so skipping the inside test changes no decision.
         * The trace keeps every test whole. */
        const rs_prim p = scene->prims[k];
        if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
            const rs_tri *t3 = &scene->tris[rs_prim_index(p)];
            double VdotN, P0dotN, t;
            if (!rs_triangle_plane_t(t3->N, t3->d, ray, &VdotN, &P0dotN, &t) || !rs_accel_closer(t, k, hit))
                return false;
        }
    }
    const int object = scene->prim_object[k];
    const bool line_hits = rs_prim_intersect(scene, k, ray, m, object, &is, tr);
    const bool accepted = line_hits && rs_accel_closer(is.t, k, hit);
    if (RS_TRACING(tr)) {
        /* Rejected as in front of P0 but within ε of it, or behind the eye (t < 0). */
        const char *reason = !line_hits ? "miss" : is.t < 0.0 ? "behind" : !(is.t > RS_T_EPS) ? "self_hit"
                           : accepted ? "hit" : "farther";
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

/* bvh_build.c (build, destroy) and bvh.c (the rest): binned-SAH bounding volume
 * hierarchy. */
rs_bvh *rs_bvh_build(const rs_scene *scene, rs_error *err);
void rs_bvh_destroy(rs_bvh *bvh);
bool rs_bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_bvh_describe(const rs_bvh *bvh, rs_step *out);
size_t rs_bvh_memory(const rs_bvh *bvh);

/* A primitive's box for the cell-based structures (grid, octree, BSP): its bounds
 * padded both relative to themselves (rs_pad_box) and by `pad`, an absolute margin
 * from the scene's size. A primitive touching a cell boundary, or lying within
 * rounding of it, is then listed on both sides, so that the rounding of a walk's
 * cell boundaries never loses it. False for an unbounded primitive (a plane). */
bool rs_accel_padded_bounds(const rs_scene *scene, int k, double pad, rs_vec3 *lo, rs_vec3 *hi);

/* The largest coordinate or extent of the box of the scene's bounded primitives (0
 * when there are none, ∞ when the extent overflows): one pass over them, made once
 * per build (rs_accel_build_with) and handed to the cell structures' builders. */
double rs_accel_scene_scale(const rs_scene *scene);
/* The absolute margin for rs_accel_padded_bounds: 1e-9 of that scale (0 when there
 * are no bounded primitives, or the scale is not finite). */
static inline double rs_accel_pad_of(double scale) { return scale < INFINITY ? 1e-9 * scale : 0.0; }

/* Whether the cell structures (grid, octree, BSP) can cut the scene into cells: the
 * largest coordinate or extent of its bounded primitives' box lies within
 * [2^−limit, 2^limit] (or there are none). There, cell sizes, their inverses, lattice
 * coordinates and float splits stay finite and normal; outside (a box from −1e308 to
 * 1e308, whose extent overflows; a sphere of radius 5e-324, whose cells underflow)
 * they list every primitive as unbounded: tested for every ray, as list does. */
static inline bool rs_accel_cells_tame(double scale, int limit)
{
    return scale == 0.0 || (scale >= ldexp(1.0, -limit) && scale <= ldexp(1.0, limit));
}
#define RS_CELLS_LIMIT 400        /* grid and octree: doubles */
#define RS_CELLS_LIMIT_FLOAT 120  /* BSP: its bounds and splits are floats (below 2^128) */

/* grid_build.c (build, destroy) and grid.c (the rest): a uniform grid walked by
 * 3D-DDA. res: cells per axis, or all 0 for the
 * heuristic. NULL with err (status 2) when res asks for too many cells or
 * references, (status 1) when out of memory. */
rs_grid *rs_grid_build(const rs_scene *scene, const int res[3], double scale, rs_error *err);
void rs_grid_destroy(rs_grid *g);
bool rs_grid_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_grid_describe(const rs_grid *g, rs_step *out);
size_t rs_grid_memory(const rs_grid *g);
/* Cells per axis; false when the grid holds no bounded primitive (and so no cells). */
bool rs_grid_resolution(const rs_grid *g, int n[3]);
/* The box of cell (i, j, k), with the very boundaries the walk computes:
 * lo = min + i·size, hi = lo + size. */
void rs_grid_cell_box(const rs_grid *g, int i, int j, int k, rs_vec3 *lo, rs_vec3 *hi);
/* The primitives listed in cell (i, j, k): *count of them from the returned array. */
const rs_cell_ref *rs_grid_cell_prims(const rs_grid *g, int i, int j, int k, int *count);

/* bsp_build.c (build, destroy) and bsp.c (the rest): a BSP tree
 * (RayTreeIntersect), split planes from `planes`. NULL with err
 * (status 1) when out of memory. */
rs_bsp *rs_bsp_build(const rs_scene *scene, rs_bsp_planes planes, double scale, rs_error *err);
void rs_bsp_destroy(rs_bsp *t);
bool rs_bsp_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_bsp_describe(const rs_bsp *t, rs_step *out);
size_t rs_bsp_memory(const rs_bsp *t);

/* octree_build.c (build, destroy) and octree.c (the rest): an octree walked leaf
 * to neighbouring leaf. max_depth 0 and leaf_prims
 * 0 ask for the defaults (10 and 8). NULL with err (status 2) for values out of
 * range, (status 1) when out of memory. */
rs_octree *rs_octree_build(const rs_scene *scene, int max_depth, int leaf_prims, int fork_min, double scale,
                            rs_error *err);
void rs_octree_destroy(rs_octree *o);
bool rs_octree_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                         rs_hit *hit, rs_stats *stats, rs_trace *tr);
void rs_octree_describe(const rs_octree *o, rs_step *out);
size_t rs_octree_memory(const rs_octree *o);

/* Point location: the node or cell holding P (−1 when P is outside the structure),
 * one step per node descended (bsp.locate, octree.locate, grid.locate); `cell`
 * receives the result (inside, node or index, prims). */
int rs_bsp_locate(const rs_bsp *t, rs_vec3 P, rs_step *cell, rs_trace *tr);
int rs_octree_locate(const rs_octree *o, rs_vec3 P, rs_step *cell, rs_trace *tr);
int rs_grid_locate(const rs_grid *g, rs_vec3 P, rs_step *cell, rs_trace *tr);

/* The 3D-DDA walk (Amanatides & Woo), one cell per call:
 *     rs_grid_walk w; rs_grid_cell c;
 *     if (rs_grid_walk_begin(&w, grid, ray, tr)) while (rs_grid_walk_next(&w, &c, tr)) { ... }
 * The cells come in the order the ray crosses them, from the one holding the entry
 * point (P0 itself when it starts inside). */
typedef struct rs_grid_walk {
    const rs_grid *grid;
    rs_vec3 P0, V;
    int ijk[3];         /* the next cell to report */
    int step[3];        /* +1, −1, or 0 when V's component is ±0 (that axis is never crossed) */
    int last[3];        /* the last cell along each axis in the step's direction (ijk itself for step 0) */
    long index;         /* ijk's cell index i + nx·(j + ny·k), kept by adding stride */
    long stride[3];     /* the index's change for one step along each axis: step·(1, nx, nx·ny) */
    double tMax[3];     /* t where the ray crosses the next cell boundary along each axis (∞ for step 0) */
    double tDelta[3];   /* t between two boundaries along each axis: size / |V| (∞ for step 0) */
    double t;           /* where the next cell is entered */
    double t_end;       /* where the ray leaves the grid's box (conservative) */
    bool done;
} rs_grid_walk;

typedef struct rs_grid_cell {
    int ijk[3];         /* i j k */
    long index;         /* i + nx·(j + ny·k) */
    double t_entry, t_exit;
    double tMax[3];     /* the three crossings compared to choose the next axis */
    int next_axis;      /* 0, 1, 2: the axis crossed into the next cell; −1: the ray leaves the grid */
    rs_step *step;      /* traced: the open grid.cell step (the caller closes it); NULL otherwise */
} rs_grid_cell;

/* Starts the walk: false when the ray misses the grid (or it has no cells). Traced,
 * it records the `grid.setup` step. */
bool rs_grid_walk_begin(rs_grid_walk *w, const rs_grid *g, const rs_ray *ray, rs_trace *tr);
/* The next cell along the ray, or false after the last one. Traced, it opens a
 * `grid.cell` step left open in cell->step for the caller's primitive tests. */
bool rs_grid_walk_next(rs_grid_walk *w, rs_grid_cell *cell, rs_trace *tr);

#endif

/* grid.c: the uniform grid's walk, cell by cell along the ray (3D-DDA), its point
 * location, its description and its trace records (the builder is grid_build.c).
 * Lesson 16: "fast and incremental: test only the primitives in the cells the ray
 * crosses, in order; a hit counts only inside the current cell" (Amanatides & Woo,
 * "A fast voxel traversal algorithm for ray tracing", 1987).
 *
 * Choices, stated (the resolution and the cells' lists: grid_build.c):
 *  - The walk: per axis, the cell index moves by a precomputed stride (no multiply per
 *    cell), and a bitmap with one bit per cell says which list anything: an empty
 *    cell costs the DDA step and one bit, and its offsets are never read.
 *  - Search (cell_search.h): a cell's primitives, less those the mailbox has seen, go
 *    four at a time through the float edge test of tri4.h (rs_tri4_leaf_pre, with each
 *    triangle's ray-free part computed once at build and stored in the cells' order);
 *    untraced, only nonempty cells make that call, and the walk's loop stays small.
 *  - Planes (unbounded) are kept apart and tested for every ray, before the walk.
 *  - Mailbox (mailbox.h): the RS_MAILBOX_SLOTS most recent primitive ids on the
 *    stack of each ray; a collision only evicts an id: that primitive may then be
 *    tested twice, which costs a test but never changes the hit.
 *  - Exactness: every hit found is real and kept as min_t, wherever it lies; the walk
 *    stops after the cell whose exit is at or beyond min_t (with the tie margin of
 *    rs_beyond_min_t): a hit then "counts" only once the walk has reached the cell
 *    holding it, and any nearer one would lie in a cell already searched. */
#include "grid_int.h"

#include <stdlib.h>

size_t rs_grid_memory(const rs_grid *g)
{
    return sizeof *g + ((size_t)(g->n_cells > 0 ? g->n_cells + 1 : 0) * sizeof *g->cell_start) +
           ((size_t)(g->n_cells + 63) / 64 * sizeof *g->occupied) +
           ((size_t)g->n_refs * sizeof *g->refs) + ((size_t)g->n_unbounded * sizeof *g->unbounded) +
           ((size_t)g->n_pre * sizeof *g->pre);
}

bool rs_grid_resolution(const rs_grid *g, int n[3])
{
    for (int a = 0; a < 3; a++) n[a] = g->n_cells > 0 ? g->n[a] : 0;
    return g->n_cells > 0;
}

void rs_grid_cell_box(const rs_grid *g, int i, int j, int k, rs_vec3 *lo, rs_vec3 *hi)
{
    *lo = rs_v3(g->lo.x + (i * g->size.x), g->lo.y + (j * g->size.y), g->lo.z + (k * g->size.z));
    *hi = rs_v3(g->lo.x + ((i + 1) * g->size.x), g->lo.y + ((j + 1) * g->size.y), g->lo.z + ((k + 1) * g->size.z));
}

const rs_cell_ref *rs_grid_cell_prims(const rs_grid *g, int i, int j, int k, int *count)
{
    if (g->n_cells == 0 || i < 0 || j < 0 || k < 0 || i >= g->n[0] || j >= g->n[1] || k >= g->n[2]) {
        *count = 0;
        return NULL;
    }
    const long c = i + ((long)g->n[0] * (j + ((long)g->n[1] * k)));
    *count = (int)(g->cell_start[c + 1] - g->cell_start[c]);
    return g->refs + g->cell_start[c];
}

void rs_grid_describe(const rs_grid *g, rs_step *out)
{
    const long res[3] = {g->n_cells > 0 ? g->n[0] : 0, g->n_cells > 0 ? g->n[1] : 0, g->n_cells > 0 ? g->n[2] : 0};
    rs_step_ints(out, "resolution", res, 3);
    rs_step_str(out, "resolution_from", g->from_heuristic ? "heuristic" : "--grid-res");
    rs_step_num(out, "lambda", GRID_LAMBDA);
    if (g->n_cells > 0) {
        rs_step_vec(out, "min", g->lo);
        rs_step_vec(out, "max", g->hi);
        rs_step_vec(out, "cell_size", g->size);
    }
    rs_step_int(out, "cells", g->n_cells);
    rs_step_int(out, "nonempty_cells", g->nonempty);
    rs_step_int(out, "references", g->n_refs);
    rs_step_num(out, "references_per_prim", g->n_bounded > 0 ? (double)g->n_refs / g->n_bounded : 0.0);
    rs_step_int(out, "max_prims_in_cell", g->max_in_cell);
    rs_step_int(out, "mailbox_slots", RS_MAILBOX_SLOTS);
    rs_step_int(out, "unbounded", g->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_grid_memory(g));
}

/* ---- the walk ---- */

static const char *const axis_names[3] = {"x", "y", "z"};

static RS_COLD void record_setup(rs_trace *tr, const rs_grid *g, const rs_ray *ray, bool entered, double t_in,
                                 double t_out, rs_vec3 P, const rs_grid_walk *w)
{
    rs_step *s = rs_trace_step(tr, "grid.setup");
    rs_step_vec(s, "min", g->lo);
    rs_step_vec(s, "max", g->hi);
    const long res[3] = {g->n[0], g->n[1], g->n[2]};
    rs_step_ints(s, "resolution", res, 3);
    rs_step_vec(s, "cell_size", g->size);
    rs_step_vec(s, "P0", ray->P0);
    rs_step_vec(s, "V", ray->V);
    rs_step_bool(s, "hit", entered);
    if (!entered) return;
    rs_step_num(s, "t_entry", t_in);
    rs_step_num(s, "t_exit", t_out);
    rs_step_vec(s, "P", P);
    const long cell[3] = {w->ijk[0], w->ijk[1], w->ijk[2]}, step[3] = {w->step[0], w->step[1], w->step[2]};
    rs_step_ints(s, "cell", cell, 3);
    rs_step_ints(s, "step", step, 3);
    rs_step_nums(s, "tMax", w->tMax, 3);
    rs_step_nums(s, "tDelta", w->tDelta, 3);
}

/* Axis a of the walk's start (a constant once inlined: the walk's state can then live
 * in registers). A zero component, +0 or −0 alike, never crosses a boundary of its
 * axis: no 0·∞ is ever formed. */
RS_TWIN void walk_axis(rs_grid_walk *w, const rs_grid *g, double o, double v, double iv, double p, int a)
{
    const double base = rs_grid_axis_of(g->lo, a), size = rs_grid_axis_of(g->size, a);
    const int i = (int)rs_floor_clamp((p - base) * rs_grid_axis_of(g->inv_size, a), 0, g->n[a] - 1);
    w->ijk[a] = i;
    if (v > 0.0) {
        w->step[a] = 1;
        w->last[a] = g->n[a] - 1;
        w->tMax[a] = (base + ((i + 1) * size) - o) * iv;
        w->tDelta[a] = size * iv;
    } else if (v < 0.0) {
        w->step[a] = -1;
        w->last[a] = 0;
        w->tMax[a] = (base + (i * size) - o) * iv;
        w->tDelta[a] = -size * iv;
    } else {
        w->step[a] = 0;
        w->last[a] = i;
        w->tMax[a] = INFINITY;
        w->tDelta[a] = INFINITY;
    }
}

/* Lecture: the entry cell, and per axis the first boundary crossing tMax and the
 * spacing tDelta between crossings. */
RS_TWIN bool walk_begin(rs_grid_walk *w, const rs_grid *g, const rs_ray *ray, rs_vec3 inv, rs_trace *tr)
{
    double t_in = 0.0, t_out = 0.0;
    const bool entered = g->n_cells > 0 && rs_ray_box(ray->P0, inv, g->lo, g->hi, &t_in, &t_out);
    w->grid = g;
    w->P0 = ray->P0;
    w->V = ray->V;
    w->done = !entered;
    rs_vec3 P = ray->P0;
    if (entered) {
        /* The entry point (P0 itself from inside), its cell clamped into the grid:
         * rounding may put P a hair outside. */
        P = t_in > 0.0 ? rs_ray_at(ray->P0, ray->V, t_in) : ray->P0;
        walk_axis(w, g, ray->P0.x, ray->V.x, inv.x, P.x, 0);
        walk_axis(w, g, ray->P0.y, ray->V.y, inv.y, P.y, 1);
        walk_axis(w, g, ray->P0.z, ray->V.z, inv.z, P.z, 2);
        const long nx = g->n[0], nxy = (long)g->n[0] * g->n[1];
        w->index = w->ijk[0] + (nx * w->ijk[1]) + (nxy * w->ijk[2]);
        w->stride[0] = w->step[0];
        w->stride[1] = w->step[1] * nx;
        w->stride[2] = w->step[2] * nxy;
        w->t = t_in;
        w->t_end = t_out;
    }
    if (RS_TRACING(tr)) record_setup(tr, g, ray, entered, t_in, t_out, P, w);
    return entered;
}

static RS_COLD rs_step *record_cell(rs_trace *tr, const rs_grid_cell *c, const double tDelta[3])
{
    rs_step *s = rs_trace_open(tr, "grid.cell");
    const long ijk[3] = {c->ijk[0], c->ijk[1], c->ijk[2]};
    rs_step_ints(s, "cell", ijk, 3);
    rs_step_int(s, "index", c->index);
    rs_step_num(s, "t_entry", c->t_entry);
    rs_step_num(s, "t_exit", c->t_exit);
    rs_step_nums(s, "tMax", c->tMax, 3);
    rs_step_nums(s, "tDelta", tDelta, 3);
    rs_step_str(s, "next_axis", c->next_axis >= 0 ? axis_names[c->next_axis] : NULL);
    return s;
}

/* The step across the boundary of axis a (a constant once inlined, so that the walk
 * keeps its state in registers): the walk leaves the grid when this is the last cell
 * along the axis (every cell is, along an axis never crossed), or when the next cell
 * would be entered only after the ray has left the grid's box (a ray grazing a face
 * or a corner). The cell index moves by the axis's stride, without a multiplication. */
RS_TWIN void walk_cross(rs_grid_walk *w, rs_grid_cell *c, int a)
{
    const double crossing = w->tMax[a];
    if (w->ijk[a] == w->last[a] || crossing > w->t_end) {
        c->next_axis = -1;
        c->t_exit = w->t_end > c->t_entry ? w->t_end : c->t_entry;
        w->done = true;
        return;
    }
    c->next_axis = a;
    c->t_exit = crossing > c->t_entry ? crossing : c->t_entry;
    w->ijk[a] += w->step[a];
    w->index += w->stride[a];
    w->tMax[a] += w->tDelta[a];
    w->t = c->t_exit;
}

/* Lecture (Amanatides & Woo): the next axis is the one whose boundary is crossed
 * first, min(tMax); step the cell index along it and add tDelta to its tMax. Ties
 * go to the lowest axis (x, then y, then z): the ray passes through an edge or a
 * corner and the cells beside it are visited with an empty interval. */
RS_TWIN bool walk_next(rs_grid_walk *w, rs_grid_cell *c, rs_trace *tr)
{
    if (w->done) return false;
    c->ijk[0] = w->ijk[0];
    c->ijk[1] = w->ijk[1];
    c->ijk[2] = w->ijk[2];
    c->index = w->index;
    c->t_entry = w->t;
    /* The three crossings compared, for the trace (the cell's tMax). */
    if (RS_TRACING(tr)) {
        c->tMax[0] = w->tMax[0];
        c->tMax[1] = w->tMax[1];
        c->tMax[2] = w->tMax[2];
    }
    if (w->tMax[0] <= w->tMax[1] && w->tMax[0] <= w->tMax[2]) walk_cross(w, c, 0);
    else if (w->tMax[1] <= w->tMax[2]) walk_cross(w, c, 1);
    else walk_cross(w, c, 2);
    c->step = NULL;
    if (RS_TRACING(tr)) c->step = record_cell(tr, c, w->tDelta);
    return true;
}

bool rs_grid_walk_begin(rs_grid_walk *w, const rs_grid *g, const rs_ray *ray, rs_trace *tr)
{
    return walk_begin(w, g, ray, rs_inverse_dir(ray->V), tr);
}

bool rs_grid_walk_next(rs_grid_walk *w, rs_grid_cell *cell, rs_trace *tr) { return walk_next(w, cell, tr); }

int rs_grid_locate(const rs_grid *g, rs_vec3 P, rs_step *cell, rs_trace *tr)
{
    if (g->n_cells == 0 || !rs_box_contains(g->lo, g->hi, P)) {
        rs_step_bool(cell, "inside", false);
        return -1;
    }
    /* Lecture: the cell is floor((P − min) / cell size) on each axis. */
    long ijk[3];
    for (int a = 0; a < 3; a++) {
        const double f = floor((rs_vget(P, a) - rs_grid_axis_of(g->lo, a)) * rs_grid_axis_of(g->inv_size, a));
        ijk[a] = f < 0.0 ? 0 : f > g->n[a] - 1 ? g->n[a] - 1 : (long)f;
    }
    const long c = ijk[0] + ((long)g->n[0] * (ijk[1] + ((long)g->n[1] * ijk[2])));
    rs_vec3 lo, hi;
    rs_grid_cell_box(g, (int)ijk[0], (int)ijk[1], (int)ijk[2], &lo, &hi);
    rs_step *s = rs_trace_step(tr, "grid.locate");
    rs_step_vec(s, "P", P);
    rs_step_vec(s, "grid_min", g->lo);
    rs_step_vec(s, "cell_size", g->size);
    rs_step_ints(s, "cell", ijk, 3);
    rs_step_int(s, "index", c);
    rs_step_vec(s, "min", lo);
    rs_step_vec(s, "max", hi);
    rs_step_ints(s, "prims", NULL, 0);
    for (uint32_t r = g->cell_start[c]; r < g->cell_start[c + 1]; r++) rs_step_push_int(s, "prims", g->refs[r].prim);
    rs_step_bool(cell, "inside", true);
    rs_step_int(cell, "index", c);
    rs_step_ints(cell, "cell", ijk, 3);
    rs_step_ints(cell, "prims", NULL, 0);
    for (uint32_t r = g->cell_start[c]; r < g->cell_start[c + 1]; r++) rs_step_push_int(cell, "prims", g->refs[r].prim);
    return (int)c;
}

/* ---- the search ---- */

/* One cell's part of the closest-hit loop: its primitives, less those the mailbox has
 * seen, through the four-triangle test. An empty cell (its bit clear in `occupied`)
 * lists nothing, and cell_start is not read. */
RS_TWIN void search_cell(const rs_grid *g, const rs_scene *scene, const rs_grid_cell *c, int32_t *mailbox,
                         rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *count,
                         rs_trace *tr)
{
    uint32_t first = 0, last = 0;
    if (g->occupied[c->index >> 6] & (1ull << (c->index & 63))) {
        first = g->cell_start[c->index];
        last = g->cell_start[c->index + 1];
    }
    if (RS_TRACING(tr)) rs_record_cell_prims(c->step, g->refs + first, last - first);
    rs_cell_search(scene, g->refs + first, last - first, g->pre, mailbox, c->step, q, ray, m, hit, count, tr);
}

/* Untraced, the search of a cell is a call of its own: the walk's loop stays small
 * enough to keep its state in registers, and most cells are empty. */
static __attribute__((noinline)) void search_cell_untraced(const rs_grid *g, const rs_scene *scene,
                                                           const rs_grid_cell *c, int32_t *mailbox, rs_tri4_ray *q,
                                                           const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                                                           rs_stats *count)
{
    search_cell(g, scene, c, mailbox, q, ray, m, hit, count, NULL);
}

RS_TWIN bool grid_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                            rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_grid *g = accel->grid;
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    rs_grid_walk w;
    const bool entered = walk_begin(&w, g, ray, inv, tr);
    /* Planes first: a floor found early ends the walk sooner. */
    for (int k = 0; k < g->n_unbounded; k++) rs_accel_try_prim(scene, g->unbounded[k], ray, m, hit, stats, tr);
    if (!entered) return hit->prim >= 0;
    rs_tri4_ray q;
    rs_tri4_begin(&q, ray, m, rs_tame_ray(ray));
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    int32_t mailbox[RS_MAILBOX_SLOTS];
    rs_mailbox_clear(mailbox, RS_MAILBOX_SLOTS);
    rs_grid_cell c;
    while (walk_next(&w, &c, tr)) {
        count.node_visits++;
        if (RS_TRACING(tr)) search_cell(g, scene, &c, mailbox, &q, ray, m, hit, &count, tr);
        else if (g->occupied[c.index >> 6] & (1ull << (c.index & 63)))
            search_cell_untraced(g, scene, &c, mailbox, &q, ray, m, hit, &count);
        /* The next cell is entered at t_exit: past min_t, it cannot hold a nearer hit. */
        const bool stop = rs_beyond_min_t(c.t_exit, hit->t);
        if (RS_TRACING(tr)) rs_record_cell_end(tr, c.step, hit, stop, c.next_axis < 0);
        if (stop) break;
    }
    rs_tri4_end(scene, &q, ray, hit);
    rs_stats_add(stats, &count);
    return hit->prim >= 0;
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    return grid_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_grid_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                       rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return grid_intersect(accel, ray, m, hit, stats, NULL);
}

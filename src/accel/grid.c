/* grid.c: a uniform grid: the scene's box cut into equal cells, each listing the
 * primitives that overlap it, walked cell by cell along the ray (3D-DDA).
 * Lesson 16: "fast and incremental: test only the primitives in the cells the ray
 * crosses, in order; a hit counts only inside the current cell" (Amanatides & Woo,
 * "A fast voxel traversal algorithm for ray tracing", 1987).
 *
 * Choices, stated:
 *  - Resolution: cells ≈ λ·N with λ = GRID_LAMBDA = 4 and N the bounded primitives,
 *    each axis in proportion to the box's extent (n_a = e_a·k with k chosen so that
 *    the product is λ·N), every axis at least 1 cell; an axis that would get less
 *    than one cell (a flat scene) gets exactly one and the others share λ·N. Capped at
 *    GRID_AUTO_MAX_CELLS cells, and shrunk while the references exceed
 *    max(GRID_REFS_PER_PRIM·N, 2^20), so memory stays bounded. `--grid-res NX,NY,NZ`
 *    replaces it (at most GRID_MAX_CELLS cells and GRID_MAX_REFS references). λ = 4 is
 *    measured, not guessed: with the walk below, λ = 4, 6, 8 and 12 ran within a few
 *    per cent of each other on the bunny, ogre and igea meshes (finer cells: fewer
 *    tests but more cells walked), and 4 takes the least memory.
 *  - Indexing: a primitive is listed in every cell its padded bounding box overlaps
 *    (rs_accel_padded_bounds), except that a triangle whose box spans two cells or more
 *    on two axes is listed only in the cells it meets grown by the scene margin `pad`
 *    (the separating-axis test of tribox.h, safe from rounding); within one row of
 *    cells it crosses them all but perhaps for a sliver of its padding: no test.
 *    Exactness needs only that every cell a hit point can be attributed to within the
 *    walk's rounding lists the primitive, the premise of the padded boxes, whose margin
 *    pad (10^-9 of the scene) stands for that rounding: a triangle is still listed in
 *    every cell it misses by less than pad, as it was in every cell its padded box, a
 *    larger region, touched.
 *  - The walk: per axis, the cell index moves by a precomputed stride (no multiply per
 *    cell), and a bitmap with one bit per cell says which list anything: an empty
 *    cell costs the DDA step and one bit, and its offsets are never read.
 *  - Search (cell_search.h): a cell's primitives, less those the mailbox has seen, go
 *    four at a time through the float edge test of tri4.h (rs_tri4_leaf_pre, with each
 *    triangle's ray-free part computed once at build and stored in the cells' order);
 *    untraced, only nonempty cells make that call, and the walk's loop stays small.
 *  - Planes (unbounded) are kept apart and tested for every ray, before the walk.
 *  - Mailbox: a direct-mapped table of the RS_MAILBOX_SLOTS most recent primitive ids
 *    on the stack of each ray (slot = id mod RS_MAILBOX_SLOTS), so the per-ray path never
 *    allocates and threads share nothing. A collision only evicts an id: that
 *    primitive may then be tested twice, which costs a test but never changes the
 *    hit (the same t is not accepted twice).
 *  - Exactness: every hit found is real and kept as min_t, wherever it lies; the walk
 *    stops after the cell whose exit is at or beyond min_t (with the tie margin of
 *    rs_beyond_min_t): a hit then "counts" only once the walk has reached the cell
 *    holding it, and any nearer one would lie in a cell already searched. */
#include "accel_int.h"
#include "cell_search.h"
#include "tri4.h"
#include "tribox.h"

#include <stdlib.h>
#include <string.h>

#define GRID_LAMBDA 4.0                 /* cells per primitive, the heuristic's λ */
#define GRID_AUTO_MAX_CELLS (1L << 22)  /* the heuristic never goes beyond 4 Mcells */
#define GRID_MAX_CELLS (1L << 24)       /* nor --grid-res beyond 16 Mcells (64 MB of offsets) */
#define GRID_MAX_REFS (1L << 26)        /* nor 64 M references (256 MB) */
#define GRID_REFS_PER_PRIM 32           /* the heuristic's reference budget per primitive */
#define GRID_MAX_AXIS 65536

struct rs_grid {
    rs_vec3 lo, hi;          /* the grid's box: the padded bounds of the bounded primitives */
    int n[3];                /* cells along x, y, z */
    rs_vec3 size;            /* one cell: (hi − lo) / n */
    rs_vec3 inv_size;        /* n / (hi − lo) */
    long n_cells;            /* nx·ny·nz, 0 when no primitive is bounded */
    uint64_t *occupied;      /* one bit per cell, set when it lists a primitive: the walk reads
                                cell_start only for those */
    uint32_t *cell_start;    /* n_cells + 1 offsets: cell c lists refs[cell_start[c] .. cell_start[c + 1]) */
    rs_cell_ref *refs;       /* primitives, cell after cell, ascending within a cell, each with its record in pre */
    rs_edges_pre *pre;       /* per triangle of the scene: its ray-free part of the edge test */
    int n_pre;
    long n_refs;
    int32_t *unbounded;      /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
    bool from_heuristic;     /* false when --grid-res chose the resolution */
    long nonempty;           /* cells listing at least one primitive */
    int max_in_cell;
};

static double axis_of(rs_vec3 v, int a) { return rs_vget(v, a); }

/* The heuristic resolution for a box of extent e holding n_prims primitives. */
static void heuristic_resolution(rs_vec3 ext, int n_prims, int n[3])
{
    const double e[3] = {ext.x, ext.y, ext.z};
    const double target = fmax(1.0, GRID_LAMBDA * n_prims);
    bool active[3] = {e[0] > 0.0, e[1] > 0.0, e[2] > 0.0};
    double k = 0.0;
    for (int pass = 0; pass < 3; pass++) {
        double product = 1.0;
        int dims = 0;
        for (int a = 0; a < 3; a++) {
            if (!active[a]) continue;
            product *= e[a];
            dims++;
        }
        if (dims == 0) break;
        /* cells = Π (e_a·k) over the active axes = λ·N */
        k = pow(target / product, 1.0 / dims);
        bool changed = false;
        for (int a = 0; a < 3; a++) {
            if (active[a] && e[a] * k < 1.0) {
                active[a] = false;
                changed = true;
            }
        }
        if (!changed) break;
    }
    for (int a = 0; a < 3; a++) {
        const double c = active[a] ? floor((e[a] * k) + 0.5) : 1.0;
        n[a] = !(c >= 1.0) ? 1 : c > GRID_MAX_AXIS ? GRID_MAX_AXIS : (int)c;   /* NaN: 1 */
    }
    while ((long)n[0] * n[1] * n[2] > GRID_AUTO_MAX_CELLS)
        for (int a = 0; a < 3; a++) n[a] = n[a] > 1 ? (int)(n[a] * 0.9) : 1;
}

/* The cells [c0, c1] (inclusive, per axis) that the box [lo, hi] overlaps. */
static void cell_range(const rs_grid *g, rs_vec3 lo, rs_vec3 hi, int c0[3], int c1[3])
{
    for (int a = 0; a < 3; a++) {
        const double base = axis_of(g->lo, a), inv = axis_of(g->inv_size, a);
        c0[a] = (int)rs_floor_clamp((axis_of(lo, a) - base) * inv, 0, g->n[a] - 1);
        c1[a] = (int)rs_floor_clamp((axis_of(hi, a) - base) * inv, 0, g->n[a] - 1);
    }
}

static void set_resolution(rs_grid *g, const int n[3])
{
    for (int a = 0; a < 3; a++) g->n[a] = n[a];
    const rs_vec3 ext = rs_sub(g->hi, g->lo);
    g->size = rs_v3(ext.x / n[0], ext.y / n[1], ext.z / n[2]);
    g->inv_size = rs_v3(n[0] / ext.x, n[1] / ext.y, n[2] / ext.z);
    g->n_cells = (long)n[0] * n[1] * n[2];
}

/* Σ over the primitives of the cells each overlaps: the references the grid will hold. */
static long count_refs(const rs_grid *g, const rs_vec3 *plo, const rs_vec3 *phi, int n)
{
    long total = 0;
    for (int p = 0; p < n; p++) {
        int c0[3], c1[3];
        cell_range(g, plo[p], phi[p], c0, c1);
        total += (long)(c1[0] - c0[0] + 1) * (c1[1] - c0[1] + 1) * (c1[2] - c0[2] + 1);
        if (total > GRID_MAX_REFS) return total;
    }
    return total;
}

/* Lists primitive k, whose padded box is [plo, phi], in the cells it touches: the
 * cells of its box, less, for a triangle, those it surely misses even grown by pad
 * (rs_tribox_meets). Appends the pairs from n on; returns the new count. */
static long list_prim(const rs_grid *g, const rs_scene *scene, int k, rs_vec3 plo, rs_vec3 phi, double pad,
                      uint32_t *pair_cell, int32_t *pair_prim, long n)
{
    int c0[3], c1[3];
    cell_range(g, plo, phi, c0, c1);
    const long nx = g->n[0], nxy = (long)g->n[0] * g->n[1];
    /* Within one row of cells (one cell across on two axes) a triangle, which is
     * connected and spans its box, crosses every cell but perhaps the two end ones:
     * not worth a test. */
    const int wide = (c1[0] > c0[0]) + (c1[1] > c0[1]) + (c1[2] > c0[2]);
    const rs_prim prim = scene->prims[k];
    const bool test = wide >= 2 && rs_prim_kind(prim) == RS_SHAPE_TRIANGLE;
    rs_tribox tb;
    if (test) {
        const rs_tri *t = &scene->tris[rs_prim_index(prim)];
        rs_tribox_init(&tb, scene->vertices[t->v[0]], scene->vertices[t->v[1]], scene->vertices[t->v[2]]);
    }
    for (int z = c0[2]; z <= c1[2]; z++)
        for (int y = c0[1]; y <= c1[1]; y++)
            for (int x = c0[0]; x <= c1[0]; x++) {
                if (test) {
                    rs_vec3 lo, hi;
                    double c[3], h[3];
                    rs_grid_cell_box(g, x, y, z, &lo, &hi);
                    rs_tribox_box(lo, hi, pad, c, h);
                    if (!rs_tribox_meets(&tb, c, h)) continue;
                }
                pair_cell[n] = (uint32_t)(x + (nx * y) + (nxy * z));
                pair_prim[n] = k;
                n++;
            }
    return n;
}

rs_grid *rs_grid_build(const rs_scene *scene, const int res[3], double scale, rs_error *err)
{
    const bool override = res != NULL && (res[0] > 0 || res[1] > 0 || res[2] > 0);
    if (override) {
        for (int a = 0; a < 3; a++) {
            if (res[a] < 1 || res[a] > GRID_MAX_AXIS) {
                rs_error_set(err, 2, NULL, NULL, "--grid-res wants three whole numbers from 1 to %d, got %d,%d,%d",
                             GRID_MAX_AXIS, res[0], res[1], res[2]);
                return NULL;
            }
        }
        if ((long)res[0] * res[1] * res[2] > GRID_MAX_CELLS) {
            rs_error_set(err, 2, NULL, NULL, "--grid-res %d,%d,%d is %ld cells, more than the %ld allowed", res[0],
                         res[1], res[2], (long)res[0] * res[1] * res[2], GRID_MAX_CELLS);
            return NULL;
        }
    }
    rs_grid *g = calloc(1, sizeof *g);
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    rs_vec3 *plo = malloc(np * sizeof *plo), *phi = malloc(np * sizeof *phi);
    int32_t *index = malloc(np * sizeof *index);
    if (g != NULL) g->unbounded = malloc(np * sizeof *g->unbounded);
    if (g == NULL || plo == NULL || phi == NULL || index == NULL || g->unbounded == NULL) goto oom;
    g->from_heuristic = !override;

    /* Each primitive's padded box (planes apart). */
    const double pad = rs_accel_pad_of(scale);
    const bool tame = rs_accel_cells_tame(scale, RS_CELLS_LIMIT);   /* else no cells: every primitive for every ray */
    for (int k = 0; k < scene->n_prims; k++) {
        if (tame && rs_accel_padded_bounds(scene, k, pad, &plo[g->n_bounded], &phi[g->n_bounded])) {
            index[g->n_bounded++] = k;
        } else {
            g->unbounded[g->n_unbounded++] = k;
        }
    }
    g->pre = malloc((size_t)(scene->n_tris > 0 ? scene->n_tris : 1) * sizeof *g->pre);
    if (g->pre == NULL) goto oom;
    for (int t = 0; t < scene->n_tris; t++) rs_edges_pre_of(scene, &scene->tris[t], &g->pre[t]);
    g->n_pre = scene->n_tris;
    if (g->n_bounded == 0) goto done;
    g->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    g->hi = rs_neg(g->lo);
    for (int p = 0; p < g->n_bounded; p++) {
        g->lo = rs_vmin(g->lo, plo[p]);
        g->hi = rs_vmax(g->hi, phi[p]);
    }
    rs_pad_box(&g->lo, &g->hi);

    int n[3];
    if (override) {
        memcpy(n, res, sizeof n);
        set_resolution(g, n);
        g->n_refs = count_refs(g, plo, phi, g->n_bounded);
        if (g->n_refs > GRID_MAX_REFS) {
            rs_error_set(err, 2, NULL, NULL, "--grid-res %d,%d,%d lists the primitives more than %ld times: too fine",
                         res[0], res[1], res[2], GRID_MAX_REFS);
            goto fail;
        }
    } else {
        heuristic_resolution(rs_sub(g->hi, g->lo), g->n_bounded, n);
        const long budget = (long)g->n_bounded * GRID_REFS_PER_PRIM > (1L << 20)
                                ? (long)g->n_bounded * GRID_REFS_PER_PRIM : (1L << 20);
        for (;;) {
            set_resolution(g, n);
            g->n_refs = count_refs(g, plo, phi, g->n_bounded);
            if ((g->n_refs <= budget && g->n_refs <= GRID_MAX_REFS) || g->n_cells == 1) break;
            for (int a = 0; a < 3; a++) n[a] = n[a] > 1 ? (int)(n[a] * 0.8) : 1;
        }
    }

    /* The (cell, primitive) pairs, primitive after primitive, then a counting sort
     * by cell: stable, so each cell lists its primitives in ascending order. */
    uint32_t *pair_cell = malloc((size_t)(g->n_refs > 0 ? g->n_refs : 1) * sizeof *pair_cell);
    int32_t *pair_prim = malloc((size_t)(g->n_refs > 0 ? g->n_refs : 1) * sizeof *pair_prim);
    g->cell_start = calloc((size_t)g->n_cells + 1, sizeof *g->cell_start);
    g->occupied = calloc((size_t)(g->n_cells + 63) / 64, sizeof *g->occupied);
    if (pair_cell == NULL || pair_prim == NULL || g->cell_start == NULL || g->occupied == NULL) {
        free(pair_cell);
        free(pair_prim);
        goto oom;
    }
    long n_pairs = 0;
    for (int p = 0; p < g->n_bounded; p++) n_pairs = list_prim(g, scene, index[p], plo[p], phi[p], pad, pair_cell, pair_prim, n_pairs);
    g->n_refs = n_pairs;
    g->refs = malloc((size_t)(n_pairs > 0 ? n_pairs : 1) * sizeof *g->refs);
    if (g->refs == NULL) {
        free(pair_cell);
        free(pair_prim);
        goto oom;
    }
    for (long r = 0; r < n_pairs; r++) g->cell_start[pair_cell[r] + 1]++;
    for (long c = 0; c < g->n_cells; c++) {
        const uint32_t count = g->cell_start[c + 1];
        if (count > 0) {
            g->nonempty++;
            g->occupied[c >> 6] |= 1ull << (c & 63);
        }
        if ((int)count > g->max_in_cell) g->max_in_cell = (int)count;
        g->cell_start[c + 1] += g->cell_start[c];
    }
    /* cell_start[c] is the fill position of cell c while filling, then c + 1's start:
     * shifted back by one at the end. */
    for (long r = 0; r < n_pairs; r++) g->refs[g->cell_start[pair_cell[r]]++].prim = pair_prim[r];
    memmove(g->cell_start + 1, g->cell_start, (size_t)g->n_cells * sizeof *g->cell_start);
    g->cell_start[0] = 0;
    for (long r = 0; r < n_pairs; r++) g->refs[r].tri = rs_tri_of_tame(scene, g->refs[r].prim);
    free(pair_cell);
    free(pair_prim);
    if (!rs_cell_refs_renumber(&g->pre, scene->n_tris, g->refs, n_pairs, &g->n_pre)) goto oom;
done:
    free(plo);
    free(phi);
    free(index);
    return g;
oom:
    rs_error_set(err, 1, NULL, NULL, "out of memory building the grid");
fail:
    free(plo);
    free(phi);
    free(index);
    rs_grid_destroy(g);
    return NULL;
}

void rs_grid_destroy(rs_grid *g)
{
    if (g == NULL) return;
    free(g->occupied);
    free(g->cell_start);
    free(g->refs);
    free(g->pre);
    free(g->unbounded);
    free(g);
}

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
    const double base = axis_of(g->lo, a), size = axis_of(g->size, a);
    const int i = (int)rs_floor_clamp((p - base) * axis_of(g->inv_size, a), 0, g->n[a] - 1);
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
        const double f = floor((rs_vget(P, a) - axis_of(g->lo, a)) * axis_of(g->inv_size, a));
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
    rs_mailbox_clear(mailbox);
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

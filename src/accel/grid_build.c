/* grid_build.c: building the uniform grid: its resolution, and each cell's list of
 * the primitives that overlap it (the layout is in grid_int.h, the walk in grid.c).
 * Lesson 16: "the scene's box cut into equal cells".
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
 *    larger region, touched. */
#include "grid_int.h"
#include "tribox.h"

#include <stdlib.h>
#include <string.h>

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
        const double base = rs_grid_axis_of(g->lo, a), inv = rs_grid_axis_of(g->inv_size, a);
        c0[a] = (int)rs_floor_clamp((rs_grid_axis_of(lo, a) - base) * inv, 0, g->n[a] - 1);
        c1[a] = (int)rs_floor_clamp((rs_grid_axis_of(hi, a) - base) * inv, 0, g->n[a] - 1);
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


/* `--grid-res` within bounds: each axis from 1 to GRID_MAX_AXIS, at most GRID_MAX_CELLS cells. */
static bool check_res(const int res[3], rs_error *err)
{
    for (int a = 0; a < 3; a++) {
        if (res[a] < 1 || res[a] > GRID_MAX_AXIS) {
            rs_error_set(err, 2, NULL, NULL, "--grid-res wants three whole numbers from 1 to %d, got %d,%d,%d",
                         GRID_MAX_AXIS, res[0], res[1], res[2]);
            return false;
        }
    }
    if ((long)res[0] * res[1] * res[2] > GRID_MAX_CELLS) {
        rs_error_set(err, 2, NULL, NULL, "--grid-res %d,%d,%d is %ld cells, more than the %ld allowed", res[0],
                     res[1], res[2], (long)res[0] * res[1] * res[2], GRID_MAX_CELLS);
        return false;
    }
    return true;
}

/* Each primitive's padded box, bounded ones into plo/phi/index, planes (and, in an
 * untame scene, everything) into g->unbounded; then every triangle's edge record.
 * False when out of memory. */
static bool sort_prims(rs_grid *g, const rs_scene *scene, double scale, rs_vec3 *plo, rs_vec3 *phi,
                       int32_t *index)
{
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
    if (g->pre == NULL) return false;
    for (int t = 0; t < scene->n_tris; t++) rs_edges_pre_of(scene, &scene->tris[t], &g->pre[t]);
    g->n_pre = scene->n_tris;
    return true;
}

/* The grid's box: the union of the bounded primitives' padded boxes, padded again. */
static void set_box(rs_grid *g, const rs_vec3 *plo, const rs_vec3 *phi)
{
    g->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    g->hi = rs_neg(g->lo);
    for (int p = 0; p < g->n_bounded; p++) {
        g->lo = rs_vmin(g->lo, plo[p]);
        g->hi = rs_vmax(g->hi, phi[p]);
    }
    rs_pad_box(&g->lo, &g->hi);
}

/* The resolution: `--grid-res` as given (a usage error when it lists too many
 * references), or the heuristic's, shrunk by 0.8 per axis until the references fit
 * the budget. Sets g->n_refs to the count for that resolution. */
static bool choose_resolution(rs_grid *g, const int res[3], bool override, const rs_vec3 *plo,
                              const rs_vec3 *phi, rs_error *err)
{
    int n[3];
    if (override) {
        memcpy(n, res, sizeof n);
        set_resolution(g, n);
        g->n_refs = count_refs(g, plo, phi, g->n_bounded);
        if (g->n_refs > GRID_MAX_REFS) {
            rs_error_set(err, 2, NULL, NULL, "--grid-res %d,%d,%d lists the primitives more than %ld times: too fine",
                         res[0], res[1], res[2], GRID_MAX_REFS);
            return false;
        }
        return true;
    }
    heuristic_resolution(rs_sub(g->hi, g->lo), g->n_bounded, n);
    const long budget = (long)g->n_bounded * GRID_REFS_PER_PRIM > (1L << 20)
                            ? (long)g->n_bounded * GRID_REFS_PER_PRIM : (1L << 20);
    for (;;) {
        set_resolution(g, n);
        g->n_refs = count_refs(g, plo, phi, g->n_bounded);
        if ((g->n_refs <= budget && g->n_refs <= GRID_MAX_REFS) || g->n_cells == 1) break;
        for (int a = 0; a < 3; a++) n[a] = n[a] > 1 ? (int)(n[a] * 0.8) : 1;
    }
    return true;
}

/* A counting sort of the (cell, primitive) pairs by cell into g->refs: stable, so
 * each cell lists its primitives in ascending order. Fills cell_start, the occupied
 * bits and the counts the description reports. */
static void sort_pairs(rs_grid *g, const rs_scene *scene, const uint32_t *pair_cell, const int32_t *pair_prim,
                       long n_pairs)
{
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
}

/* The cells' lists: the (cell, primitive) pairs, primitive after primitive, then
 * sorted by cell. False when out of memory. */
static bool fill_cells(rs_grid *g, const rs_scene *scene, const int32_t *index, const rs_vec3 *plo,
                       const rs_vec3 *phi, double pad)
{
    uint32_t *pair_cell = malloc((size_t)(g->n_refs > 0 ? g->n_refs : 1) * sizeof *pair_cell);
    int32_t *pair_prim = malloc((size_t)(g->n_refs > 0 ? g->n_refs : 1) * sizeof *pair_prim);
    g->cell_start = calloc((size_t)g->n_cells + 1, sizeof *g->cell_start);
    g->occupied = calloc((size_t)(g->n_cells + 63) / 64, sizeof *g->occupied);
    bool ok = pair_cell != NULL && pair_prim != NULL && g->cell_start != NULL && g->occupied != NULL;
    if (ok) {
        long n_pairs = 0;
        for (int p = 0; p < g->n_bounded; p++)
            n_pairs = list_prim(g, scene, index[p], plo[p], phi[p], pad, pair_cell, pair_prim, n_pairs);
        g->n_refs = n_pairs;
        g->refs = malloc((size_t)(n_pairs > 0 ? n_pairs : 1) * sizeof *g->refs);
        ok = g->refs != NULL;
        if (ok) sort_pairs(g, scene, pair_cell, pair_prim, n_pairs);
    }
    free(pair_cell);
    free(pair_prim);
    return ok;
}

rs_grid *rs_grid_build(const rs_scene *scene, const int res[3], double scale, rs_error *err)
{
    const bool override = res != NULL && (res[0] > 0 || res[1] > 0 || res[2] > 0);
    if (override && !check_res(res, err)) return NULL;
    rs_grid *g = calloc(1, sizeof *g);
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    rs_vec3 *plo = malloc(np * sizeof *plo), *phi = malloc(np * sizeof *phi);
    int32_t *index = malloc(np * sizeof *index);
    if (g != NULL) g->unbounded = malloc(np * sizeof *g->unbounded);
    bool oom = g == NULL || plo == NULL || phi == NULL || index == NULL || g->unbounded == NULL;
    bool ok = !oom;
    if (ok) {
        g->from_heuristic = !override;
        oom = !sort_prims(g, scene, scale, plo, phi, index);
        ok = !oom;
    }
    if (ok && g->n_bounded > 0) {
        set_box(g, plo, phi);
        ok = choose_resolution(g, res, override, plo, phi, err);
        if (ok) {
            oom = !fill_cells(g, scene, index, plo, phi, rs_accel_pad_of(scale)) ||
                  !rs_cell_refs_renumber(&g->pre, scene->n_tris, g->refs, g->n_refs, &g->n_pre);
            ok = !oom;
        }
    }
    free(plo);
    free(phi);
    free(index);
    if (ok) return g;
    if (oom) rs_error_set(err, 1, NULL, NULL, "out of memory building the grid");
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

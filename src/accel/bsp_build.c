/* bsp_build.c: building the BSP tree (the layout is in bsp_int.h, the traversal in
 * bsp.c).
 * Lesson 18: space cut again and again by planes; a leaf is a convex cell.
 *
 * Builders (--bsp-planes):
 *  - axis (the default): a kd-tree by the surface area heuristic. A plane's cost is
 *    C_trav + A_L/A·leaf(n_L) + A_R/A·leaf(n_R), a leaf of n > 0 primitives costing
 *    C_leaf + C_isect·n and an empty one nothing (so cutting off empty space pays).
 *    The candidates come from one list per axis of the cell's box ends ("events"),
 *    sorted once at the root and kept sorted as the lists are split (Wald & Havran,
 *    "On building fast kd-trees for ray tracing", 2006; without clipping): in a cell
 *    of at most BSP_EXACT_MAX primitives a sweep scores the best plane between every
 *    two consecutive events (exact SAH, see choose_axis_plane), in a larger one the
 *    planes between BSP_BINS equal bins, counted exactly on the sorted lists. A plane
 *    must take something from each side (a primitive, or all of them); the cell stays
 *    a leaf when no plane beats leaf(n), or at the depth limit 3 + log2(N). Splits are
 *    floats, and the builder's bounds are rounded outward to float, so that the
 *    comparisons sorting primitives to sides are exact. The children's lists are
 *    made by one stable pass, the negative ones over the cell's own; a large root's
 *    two sides are built on two threads (the tree is the same either way).
 *  - auto: the classic auto-partition: candidate planes are those of the cell's own
 *    triangles and polygons (up to BSP_AUTO_CANDIDATES, evenly spread), each scored
 *    on up to BSP_AUTO_SAMPLE of its primitives by 3·(on both sides) + |n_neg − n_pos|
 *    and kept only when each side gets at most BSP_AUTO_KEEP of the cell (or, in a
 *    small cell, when it separates at least one primitive); a cell with
 *    no such candidate (or no polygon at all) falls back to the axis SAH plane, over
 *    the box of the cell it was cut from. Its planes cut less per level: its depth
 *    limit is 8 + 1.3·log2(N).
 *  In both, a primitive is not split: it is listed on every side its padded bounds
 *  (rs_accel_padded_bounds; for general planes, its padded vertices) reach.
 *  Unbounded primitives (planes) are tested for every ray, before the tree. */
#include "bsp_int.h"
#include "fork.h"
#include "tri4.h"

#include <stdlib.h>
#include <string.h>

/* One end of a primitive's box on one axis: the lists of a cell hold, per axis, both
 * ends of every box in the cell, sorted by x (Wald & Havran 2006: sorted once, at the
 * root, and kept sorted as the lists are split). */
typedef struct bsp_event {
    float x;                /* the box's lo or hi on the list's axis */
    uint32_t code;          /* slot << 1, and 1 for the start (lo), 0 for the end (hi) */
} bsp_event;

enum { SIDE_NEG = 1, SIDE_POS = 2, SIDE_BOTH = 3 };   /* bits: on the negative side, on the positive side */

typedef struct builder {
    const rs_scene *scene;
    rs_bsp *bsp;
    float (*slo)[3], (*shi)[3]; /* per bounded primitive ("slot"): its padded bounds, rounded outward to float */
    int32_t *prim_of;       /* slot → primitive */
    uint8_t *side;          /* per slot of the cell being split: SIDE_NEG, SIDE_BOTH, SIDE_POS */
    int32_t *slots;         /* the slots of the cell being split */
    bsp_event *events;      /* the arena: a cell of n boxes has its 3 lists of 2n events at [at, at + 6n),
                             * everything above them free */
    long cap_events;
    double pad;
    long cap_nodes, cap_slots, cap_general;
    int max_depth;
    bool oom, full;
} builder;

/* p grown to hold `need` items of `size` bytes (capacity *cap), or NULL when out of
 * memory (p is then left as it was). */
static void *grow(builder *b, void *p, long *cap, long need, size_t size)
{
    if (need <= *cap) return p;
    const long c = need > 2 * *cap ? need : 2 * *cap;
    void *q = realloc(p, (size_t)c * size);
    if (q == NULL) {
        b->oom = true;
        return NULL;
    }
    *cap = c;
    return q;
}

/* x rounded to float toward −∞ and toward +∞; a zero comes out +0, so that equal
 * bounds sort as equal (the sides are read from each box's start coming first). */
static float float_down(double x)
{
    const float f = (float)x;
    return ((double)f > x ? nextafterf(f, -INFINITY) : f) + 0.0f;
}

static float float_up(double x)
{
    const float f = (float)x;
    return ((double)f < x ? nextafterf(f, INFINITY) : f) + 0.0f;
}

/* The float next to the finite f, above or below. */
static inline float float_step(float f, bool up)
{
    if (f == 0.0f) return up ? 0x1p-149f : -0x1p-149f;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    u = ((f > 0.0f) == up) ? u + 1 : u - 1;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* A float's bits as an unsigned integer in the same order. */
static inline uint32_t float_key(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return (u & 0x80000000u) ? ~u : u | 0x80000000u;
}

/* Sorts e[0..n) by x: a radix sort, four passes of 8 bits (tmp: room for n). */
static void sort_events(bsp_event *e, bsp_event *tmp, long n)
{
    bsp_event *from = e, *to = tmp;
    for (int shift = 0; shift < 32; shift += 8) {
        long start[257] = {0};
        for (long k = 0; k < n; k++) start[((float_key(from[k].x) >> shift) & 255u) + 1]++;
        for (int q = 0; q < 256; q++) start[q + 1] += start[q];
        for (long k = 0; k < n; k++) to[start[(float_key(from[k].x) >> shift) & 255u]++] = from[k];
        bsp_event *swap = from;
        from = to;
        to = swap;
    }
    /* Four passes: the result is back in e. */
}

static double area(const float lo[3], const float hi[3])
{
    const double ex = (double)hi[0] - lo[0], ey = (double)hi[1] - lo[1], ez = (double)hi[2] - lo[2];
    return 2.0 * ((ex * ey) + (ey * ez) + (ez * ex));
}

/* Two new nodes side by side; the first's index, or −1 when out of memory or room. */
static long new_pair(builder *b)
{
    rs_bsp *t = b->bsp;
    if (t->n_nodes + 2L > BSP_MAX_NODES) {
        b->full = true;
        return -1;
    }
    bsp_node *grown = grow(b, t->nodes, &b->cap_nodes, t->n_nodes + 2L, sizeof *grown);
    if (grown == NULL) return -1;
    t->nodes = grown;
    const long first = t->n_nodes;
    t->n_nodes += 2;
    return first;
}

/* The cell's slots, from the starts in its first list, into b->slots. */
static void gather_slots(builder *b, long at, long n)
{
    const bsp_event *E = b->events + at;
    long m = 0;
    for (long k = 0; k < 2 * n; k++)
        if (E[k].code & 1u) b->slots[m++] = (int32_t)(E[k].code >> 1);
}

/* A cell's estimated cost as a leaf of n primitives: visiting it, then the tests. An
 * empty leaf costs nothing beyond the step to it. */
static inline double leaf_cost(long n) { return (double)(n > 0) * (BSP_COST_LEAF + (BSP_COST_INTERSECT * (double)n)); }

static int compare_prims(const void *a, const void *b)
{
    const int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

/* Node ni becomes a leaf holding the cell's n boxes (their lists at `at`). */
static double make_leaf(builder *b, long ni, long at, long n, int depth)
{
    rs_bsp *t = b->bsp;
    gather_slots(b, at, n);
    if (t->n_refs + n > b->cap_slots) {
        long cap = b->cap_slots;
        int32_t *prims = grow(b, t->prims, &cap, t->n_refs + n, sizeof *prims);
        if (prims == NULL) return 0.0;
        t->prims = prims;
        int32_t *tri_of = grow(b, t->tri_of, &b->cap_slots, t->n_refs + n, sizeof *tri_of);
        if (tri_of == NULL) return 0.0;
        t->tri_of = tri_of;
    }
    /* In index order: the order of the trace's "prims", and of memory. Sorted in
     * n log n: a leaf can hold most of the scene (a fan of triangles sharing a vertex,
     * which no plane separates), where sorting by insertion took n². */
    int32_t *out = t->prims + t->n_refs;
    for (long k = 0; k < n; k++) out[k] = b->prim_of[b->slots[k]];
    qsort(out, (size_t)n, sizeof *out, compare_prims);
    for (long k = 0; k < n; k++) t->tri_of[t->n_refs + k] = rs_tri_of_tame(b->scene, out[k]);
    t->nodes[ni].u.index = (uint32_t)t->n_refs;
    t->nodes[ni].bits = ((uint32_t)n << 3) | BSP_OTHER;
    t->n_refs += n;
    t->n_leaves++;
    t->n_empty += n == 0;
    if (n > t->max_leaf) t->max_leaf = (int)n;
    if (depth > t->depth) t->depth = depth;
    return leaf_cost(n);
}

/* The best axis-aligned plane by SAH over the cell [lo, hi] of n boxes; false when no
 * plane beats leaving the cell a leaf. A box goes to the negative side when it starts
 * at or before the plane, to the positive one when it ends at or after it.
 *
 * cost = C_trav + A_L/A·leaf_cost(n_left) + A_R/A·leaf_cost(n_right). The sweep: between
 * two consecutive event values g0 < g1 of an axis, every plane g0 < x < g1 leaves the
 * same n_left (boxes starting at or before g0) and n_right (ending after g0), and the
 * cost is linear in x (a side's area is 2·e_b·e_c + 2·(its length along x)·(e_b + e_c));
 * so the best plane of the gap is the float just above g0 (the left side dearer), just
 * below g1 (the right side dearer), or, when the cost is flat, halfway. The gaps are
 * clipped to the cell; the first and last cut off empty space. A plane must take
 * something from each side, a primitive or all of them (empty space): one leaving
 * every primitive on one side and some on the other too only repeats them. The cost
 * is taken at the gap's ends (the float next to them differs by one unit in the last
 * place); only a new best is placed. */
static bool choose_axis_plane(builder *b, long at, long n, const float lo[3], const float hi[3], int *axis,
                              float *split)
{
    const double A = area(lo, hi);
    double best = leaf_cost(n);
    bool found = false;
    if (!(A > 0.0) || !(A < INFINITY)) return false;
    for (int a = 0; a < 3; a++) {
        if (!(hi[a] > lo[a])) continue;
        const bsp_event *E = b->events + at + (2 * n * a);
        const int ia = (a + 1) % 3, ib = (a + 2) % 3;
        const double eb = (double)hi[ia] - lo[ia], ec = (double)hi[ib] - lo[ib];
        const double capA = (2.0 * eb * ec) / A, sideA = (2.0 * (eb + ec)) / A;
        const float base = lo[a], top = hi[a];
        if (n > BSP_EXACT_MAX) {
            /* Binned: the planes between BSP_BINS equal bins, counted exactly by walking
             * the sorted list once: at the plane x, n_left = starts ≤ x, n_right = n − ends < x. */
            const float w = (top - base) / BSP_BINS;
            long k = 0, starts = 0, ends = 0;
            for (int i = 1; i < BSP_BINS; i++) {
                const float x = base + ((float)i * w);
                if (!(x > base && x < top)) continue;
                while (k < 2 * n && E[k].x < x) {
                    const long start = (long)(E[k].code & 1u);
                    starts += start;
                    ends += 1 - start;
                    k++;
                }
                long at_x = 0;
                for (long j = k; j < 2 * n && E[j].x == x; j++) at_x += (long)(E[j].code & 1u);
                const long n_left = starts + at_x, n_right = n - ends;
                if (!(n_left == 0 || n_right == 0 || (n_left < n && n_right < n))) continue;
                const double pl = capA + ((x - base) * sideA), pr = capA + (((double)top - x) * sideA);
                const double c = BSP_COST_TRAVERSE + (pl * leaf_cost(n_left)) + (pr * leaf_cost(n_right));
                if (c < best) {
                    best = c;
                    *axis = a;
                    *split = x;
                    found = true;
                }
            }
            continue;
        }
        long n_left = 0, n_right = n;
        double fl = 0.0, fr = leaf_cost(n);   /* leaf_cost(n_left), leaf_cost(n_right) */
        float g0 = base;
        for (long k = 0;; k++) {
            /* The gap (g0, g1) within the cell; empty when g1 = g0 (events at one place). */
            const float g1 = k < 2 * n ? E[k].x : INFINITY;
            const float x1 = g1 < top ? g1 : top;
            const double c0 = (fl * ((double)g0 - base)) + (fr * ((double)top - g0));
            const double c1 = (fl * ((double)x1 - base)) + (fr * ((double)top - x1));
            const double c = BSP_COST_TRAVERSE + (capA * (fl + fr)) + (sideA * (c0 < c1 ? c0 : c1));
            if (__builtin_expect((c < best) & (x1 > g0), 0) &&
                (n_left == 0 || n_right == 0 || (n_left < n && n_right < n))) {
                const float xf = n_left > n_right ? float_step(g0, true)
                                 : n_left < n_right ? float_step(x1, false) : g0 + ((x1 - g0) * 0.5f);
                if (xf > g0 && xf < x1) {
                    best = c;
                    *axis = a;
                    *split = xf;
                    found = true;
                }
            }
            if (g1 >= top) break;
            g0 = g1 > g0 ? g1 : g0;   /* events below the cell leave it at base */
            const long start = (long)(E[k].code & 1u);
            n_left += start;
            n_right -= 1 - start;
            fl = leaf_cost(n_left);
            fr = leaf_cost(n_right);
        }
    }
    return found;
}

/* Where slot s lies about the plane P·N + d = 0: its points' smallest and largest
 * P·N + d (triangles and polygons: their vertices; others: their box). */
static void plane_range(const builder *b, int32_t s, rs_vec3 N, double d, double *smin, double *smax)
{
    const rs_scene *scene = b->scene;
    const rs_prim p = scene->prims[b->prim_of[s]];
    double lo = INFINITY, hi = -INFINITY;
    if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
        const rs_tri *t = &scene->tris[rs_prim_index(p)];
        for (int c = 0; c < 3; c++) {
            const double v = rs_dot(scene->vertices[t->v[c]], N) + d;
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
    } else if (rs_prim_kind(p) == RS_SHAPE_POLYGON) {
        const rs_polygon *poly = &scene->shapes[rs_prim_index(p)].u.polygon;
        for (int c = 0; c < poly->n; c++) {
            const double v = rs_dot(poly->T[c], N) + d;
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
    } else {
        const float *a = b->slo[s], *c = b->shi[s];
        for (int q = 0; q < 8; q++) {
            const rs_vec3 P = rs_v3((q & 1) ? c[0] : a[0], (q & 2) ? c[1] : a[1], (q & 4) ? c[2] : a[2]);
            const double v = rs_dot(P, N) + d;
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
    }
    *smin = lo;
    *smax = hi;
}

/* The plane of a triangle or polygon primitive; false for other kinds. */
static bool prim_plane(const rs_scene *scene, int k, rs_vec3 *N, double *d)
{
    const rs_prim p = scene->prims[k];
    if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
        *N = scene->tris[rs_prim_index(p)].N;
        *d = scene->tris[rs_prim_index(p)].d;
        return true;
    }
    if (rs_prim_kind(p) == RS_SHAPE_POLYGON) {
        *N = scene->shapes[rs_prim_index(p)].u.polygon.N;
        *d = scene->shapes[rs_prim_index(p)].u.polygon.d;
        return true;
    }
    return false;
}

/* Auto-partition: the best of the cell's own triangle and polygon planes (its slots
 * in b->slots). */
static bool choose_prim_plane(const builder *b, long n, rs_vec3 *N, double *d)
{
    const int32_t *slots = b->slots;
    long n_cand = 0;
    for (long k = 0; k < n; k++) {
        const rs_shape_type kind = rs_prim_kind(b->scene->prims[b->prim_of[slots[k]]]);
        n_cand += kind == RS_SHAPE_TRIANGLE || kind == RS_SHAPE_POLYGON;
    }
    if (n_cand == 0) return false;
    const long tries = n_cand < BSP_AUTO_CANDIDATES ? n_cand : BSP_AUTO_CANDIDATES;
    double best = INFINITY;
    long seen = 0, next_try = 0, tried = 0;
    for (long k = 0; k < n && tried < tries; k++) {
        rs_vec3 cN;
        double cd;
        if (!prim_plane(b->scene, b->prim_of[slots[k]], &cN, &cd)) continue;
        /* Candidates evenly spread over the cell's polygons: the j-th is number j·n_cand/tries. */
        if (seen++ != next_try) continue;
        tried++;
        next_try = (tried * n_cand) / tries;
        /* Scored on at most BSP_AUTO_SAMPLE of the cell's primitives, evenly spread. */
        const long stride = n > BSP_AUTO_SAMPLE ? n / BSP_AUTO_SAMPLE : 1;
        long n_neg = 0, n_pos = 0, n_both = 0, m = 0;
        for (long q = 0; q < n; q += stride, m++) {
            double smin, smax;
            plane_range(b, slots[q], cN, cd, &smin, &smax);
            const bool neg = smin <= b->pad, pos = smax >= -b->pad;
            n_neg += neg;
            n_pos += pos;
            n_both += neg && pos;
        }
        /* Separating little (a side keeping more than BSP_AUTO_KEEP of a large cell, or
         * all of a small one) is not worth a node. */
        const double keep = m < BSP_AUTO_SMALL ? (double)(m - 1) : BSP_AUTO_KEEP * (double)m;
        if ((double)n_neg > keep || (double)n_pos > keep) continue;
        const double score = (3.0 * (double)n_both) + (double)labs(n_neg - n_pos);
        if (score < best) {
            best = score;
            *N = cN;
            *d = cd;
        }
    }
    return best < INFINITY;
}

static double build_node(builder *b, long ni, long at, long n, const float lo[3], const float hi[3], int depth);

/* The root's positive side, built as a tree of its own on a second thread while the
 * first builds the negative side, then appended to it (merge_job): its node 0 becomes
 * the root's positive child. The same is done without a thread when none can start,
 * so the tree does not depend on it. */
typedef struct bsp_job {
    builder b;              /* its own arena, sides and slots; shares the scene, boxes and limits */
    rs_bsp part;            /* the tree it builds */
    long n;
    float lo[3], hi[3];
    int depth;
    double cost;
} bsp_job;

static void *run_job(void *arg)
{
    bsp_job *j = arg;
    j->cost = build_node(&j->b, 0, 0, j->n, j->lo, j->hi, j->depth);
    return NULL;
}

/* Sets up job j over the n boxes whose lists are at `at` in b's arena; false when out of memory. */
static bool start_job(builder *b, bsp_job *j, long at, long n, const float lo[3], const float hi[3], int depth)
{
    memset(j, 0, sizeof *j);
    j->b = *b;
    j->b.bsp = &j->part;
    j->part.planes = b->bsp->planes;
    j->n = n;
    memcpy(j->lo, lo, sizeof j->lo);
    memcpy(j->hi, hi, sizeof j->hi);
    j->depth = depth;
    const size_t np = (size_t)(b->scene->n_prims > 0 ? b->scene->n_prims : 1);
    j->b.side = malloc(np);
    j->b.slots = malloc(np * sizeof *j->b.slots);
    j->b.cap_events = 12 * n + 1;
    j->b.events = malloc((size_t)j->b.cap_events * sizeof *j->b.events);
    j->b.cap_nodes = (2 * n) + 1;
    j->b.cap_slots = 2 * n;
    j->b.cap_general = 0;
    j->part.nodes = malloc((size_t)j->b.cap_nodes * sizeof *j->part.nodes);
    j->part.prims = malloc((size_t)j->b.cap_slots * sizeof *j->part.prims);
    j->part.tri_of = malloc((size_t)j->b.cap_slots * sizeof *j->part.tri_of);
    if (j->b.side == NULL || j->b.slots == NULL || j->b.events == NULL || j->part.nodes == NULL ||
        j->part.prims == NULL || j->part.tri_of == NULL)
        return false;
    memcpy(j->b.events, b->events + at, (size_t)(6 * n) * sizeof *b->events);
    j->part.n_nodes = 1;
    return true;
}

static void free_job(bsp_job *j)
{
    free(j->b.side);
    free(j->b.slots);
    free(j->b.events);
    free(j->part.nodes);
    free(j->part.prims);
    free(j->part.tri_of);
    free(j->part.general);
}

/* Appends job j's tree to b's: its node 0 goes to `child`, its node k ≥ 1 to
 * n_nodes + k − 1, its leaves' slots and its planes after b's. */
static void merge_job(builder *b, long child, const bsp_job *j)
{
    rs_bsp *t = b->bsp;
    const rs_bsp *p = &j->part;
    const long base = t->n_nodes - 1, refs = t->n_refs, planes = t->n_general;
    if (t->n_nodes + p->n_nodes > BSP_MAX_NODES) {
        b->oom = true;   /* cannot happen below BSP_MAX_REFS; refused rather than wrapped */
        return;
    }
    bsp_node *nodes = grow(b, t->nodes, &b->cap_nodes, t->n_nodes + p->n_nodes - 1, sizeof *nodes);
    if (nodes == NULL) return;
    t->nodes = nodes;
    long cap = b->cap_slots;
    int32_t *prims = grow(b, t->prims, &cap, t->n_refs + p->n_refs, sizeof *prims);
    if (prims == NULL) return;
    t->prims = prims;
    int32_t *tri_of = grow(b, t->tri_of, &b->cap_slots, t->n_refs + p->n_refs, sizeof *tri_of);
    if (tri_of == NULL) return;
    t->tri_of = tri_of;
    bsp_plane *general = grow(b, t->general, &b->cap_general, t->n_general + (long)p->n_general, sizeof *general);
    if (p->n_general > 0 && general == NULL) return;
    if (general != NULL) t->general = general;
    for (long k = 0; k < p->n_nodes; k++) {
        bsp_node node = p->nodes[k];
        if (bsp_node_is_leaf(&node)) {
            node.u.index += (uint32_t)refs;
        } else if ((node.bits & 3u) == BSP_OTHER) {
            node.u.index += (uint32_t)planes;
            node.bits = ((uint32_t)(base + (node.bits >> 3)) << 3) | (node.bits & 7u);
        } else {
            node.bits = ((uint32_t)(base + (node.bits >> 2)) << 2) | (node.bits & 3u);
        }
        t->nodes[k == 0 ? child : base + k] = node;
    }
    memcpy(t->prims + refs, p->prims, (size_t)p->n_refs * sizeof *t->prims);
    memcpy(t->tri_of + refs, p->tri_of, (size_t)p->n_refs * sizeof *t->tri_of);
    if (p->n_general > 0) memcpy(t->general + planes, p->general, (size_t)p->n_general * sizeof *t->general);
    t->n_nodes += p->n_nodes - 1;
    t->n_refs += p->n_refs;
    t->n_general += p->n_general;
    t->n_leaves += p->n_leaves;
    t->n_empty += p->n_empty;
    if (p->depth > t->depth) t->depth = p->depth;
    if (p->max_leaf > t->max_leaf) t->max_leaf = p->max_leaf;
}

/* Which side of the general plane (N, d) each of the cell's n boxes reaches
 * (b->slots, gathered), widened by the scene's pad; touching counts as both. */
static void sides_of_general(builder *b, long n, rs_vec3 N, double d, long *n_neg, long *n_pos)
{
    for (long k = 0; k < n; k++) {
        const int32_t s = b->slots[k];
        double smin, smax;
        plane_range(b, s, N, d, &smin, &smax);
        const bool neg = smin - b->pad <= 0.0, pos = smax + b->pad >= 0.0;
        b->side[s] = (uint8_t)((neg ? SIDE_NEG : 0) | (pos ? SIDE_POS : 0));
        *n_neg += neg;
        *n_pos += pos;
    }
}

/* Which side of the axis plane P[axis] = split each box reaches, from the split
 * axis's own list, where each box's start comes before its end (the sorts and splits
 * are stable): the start says whether it reaches the negative side, the end the
 * positive one. Touching counts as both. */
static void sides_of_axis(builder *b, long at, long n, int axis, float split, long *n_neg, long *n_pos)
{
    const bsp_event *E = b->events + at + (2 * n * axis);
    for (long k = 0; k < 2 * n; k++) {
        const uint32_t slot = E[k].code >> 1, start = E[k].code & 1u;
        const uint32_t neg = start & (E[k].x <= split), pos = (start ^ 1u) & (E[k].x >= split);
        const uint8_t was = start ? 0 : b->side[slot];
        b->side[slot] = (uint8_t)(was | neg | (pos << 1));
        *n_neg += neg;
        *n_pos += pos;
    }
}

/* Node ni becomes interior over children first, first + 1: a general plane (N, d),
 * stored in the side array, or an axis plane. False when out of memory. */
static bool set_interior(builder *b, long ni, long first, bool general, rs_vec3 N, double d, int axis, float split)
{
    bsp_node *node = &b->bsp->nodes[ni];
    if (general) {
        bsp_plane *planes = grow(b, b->bsp->general, &b->cap_general, b->bsp->n_general + 1L, sizeof *planes);
        if (planes == NULL) return false;
        b->bsp->general = planes;
        planes[b->bsp->n_general] = (bsp_plane){N, d};
        node->u.index = (uint32_t)b->bsp->n_general++;
        node->bits = ((uint32_t)first << 3) | BSP_GENERAL | BSP_OTHER;
    } else {
        node->u.split = split;
        node->bits = ((uint32_t)first << 2) | (uint32_t)axis;
    }
    return true;
}

/* The children's lists, in order still: the negative ones written over the cell's
 * own at `at` as they are read (a write never passes the read), the positive ones
 * above them at pos_at. Every event is written to both and kept where it belongs, so
 * a list may be written one past its end: into events already read, or into the next
 * list before it is written, or, for the last, into one spare event. False when out
 * of memory. */
static bool split_lists(builder *b, long at, long n, long n_neg, long n_pos, long pos_at)
{
    const long neg_at = at;
    bsp_event *grown = grow(b, b->events, &b->cap_events, pos_at + (6 * n_pos) + 1, sizeof *grown);
    if (grown == NULL) return false;
    b->events = grown;
    for (int a = 0; a < 3; a++) {
        const bsp_event *from = b->events + at + (2 * n * a);
        bsp_event *neg = b->events + neg_at + (2 * n_neg * a);
        bsp_event *restrict pos = b->events + pos_at + (2 * n_pos * a);
        for (long k = 0; k < 2 * n; k++) {
            /* One 8-byte word per copy, not two 4-byte fields. */
            uint64_t w;
            memcpy(&w, &from[k], sizeof w);
            const uint8_t s = b->side[from[k].code >> 1];
            memcpy(neg, &w, sizeof w);
            neg += s & SIDE_NEG;
            memcpy(pos, &w, sizeof w);
            pos += s >> 1;
        }
    }
    return true;
}

/* A large root's two sides: the positive one on a second thread (fork.h), merged
 * after the negative one. Sets *cn and *cp to their costs; false when out of memory. */
static bool build_sides_on_two_threads(builder *b, long first, long neg_at, long n_neg, const float neg_lo[3],
                                       const float neg_hi[3], long pos_at, long n_pos, const float pos_lo[3],
                                       const float pos_hi[3], int depth, double *cn, double *cp)
{
    bsp_job *j = malloc(sizeof *j);
    if (j == NULL || !start_job(b, j, pos_at, n_pos, pos_lo, pos_hi, depth + 1)) {
        if (j != NULL) free_job(j);
        free(j);
        b->oom = true;
        return false;
    }
    rs_fork f;
    rs_fork_start(&f, run_job, j);
    *cn = build_node(b, first, neg_at, n_neg, neg_lo, neg_hi, depth + 1);
    rs_fork_join(&f);
    *cp = j->cost;
    b->oom = b->oom || j->b.oom;
    b->full = b->full || j->b.full;
    if (!b->oom) merge_job(b, first + 1, j);
    free_job(j);
    free(j);
    return true;
}

/* Builds node ni over the n boxes whose lists are at arena offset `at`, in the cell
 * [lo, hi] (for auto planes, a box around the cell). Returns the subtree's SAH cost,
 * relative to the cell's area. */
static double build_node(builder *b, long ni, long at, long n, const float lo[3], const float hi[3], int depth)
{
    if (n <= 1 || depth >= b->max_depth || b->full) return make_leaf(b, ni, at, n, depth);
    rs_vec3 N = rs_v3(0, 0, 0);
    double d = 0.0;
    float split = 0.0f;
    int axis = -1;
    bool general = false;
    if (b->bsp->planes == RS_BSP_AUTO) {
        gather_slots(b, at, n);
        general = choose_prim_plane(b, n, &N, &d);
    }
    if (!general && !choose_axis_plane(b, at, n, lo, hi, &axis, &split)) return make_leaf(b, ni, at, n, depth);
    long n_neg = 0, n_pos = 0;
    if (general) sides_of_general(b, n, N, d, &n_neg, &n_pos);
    else sides_of_axis(b, at, n, axis, split, &n_neg, &n_pos);
    const bool too_many = b->bsp->n_refs + n_neg + n_pos > BSP_MAX_REFS;
    if ((n_neg == n && n_pos == n) || too_many) {
        b->full = b->full || too_many;
        return make_leaf(b, ni, at, n, depth);
    }
    const long first = new_pair(b);
    if (first < 0) return b->full ? make_leaf(b, ni, at, n, depth) : 0.0;
    if (!set_interior(b, ni, first, general, N, d, axis, split)) return 0.0;
    const long neg_at = at, pos_at = at + (6 * n);
    if (!split_lists(b, at, n, n_neg, n_pos, pos_at)) return 0.0;
    /* The children's cells: split at the plane for an axis plane; for a general
     * plane, the cell's own box around each (the SAH below then still sees, and cuts
     * off, the empty space the ray would cross). */
    float neg_lo[3], neg_hi[3], pos_lo[3], pos_hi[3];
    memcpy(neg_lo, lo, sizeof neg_lo);
    memcpy(neg_hi, hi, sizeof neg_hi);
    memcpy(pos_lo, lo, sizeof pos_lo);
    memcpy(pos_hi, hi, sizeof pos_hi);
    if (!general) {
        neg_hi[axis] = split;
        pos_lo[axis] = split;
    }
    double cp, cn;
    if (depth == 0 && n_pos >= BSP_FORK_MIN && n_neg >= BSP_FORK_MIN) {
        if (!build_sides_on_two_threads(b, first, neg_at, n_neg, neg_lo, neg_hi, pos_at, n_pos, pos_lo, pos_hi,
                                        depth, &cn, &cp))
            return 0.0;
    } else {
        /* The positive lists lie on top of the arena: they go first, then the negative
         * ones, whose children may then reuse the space above them. */
        cp = build_node(b, first + 1, pos_at, n_pos, pos_lo, pos_hi, depth + 1);
        cn = build_node(b, first, neg_at, n_neg, neg_lo, neg_hi, depth + 1);
    }
    const double A = area(lo, hi);
    if (general || !(A > 0.0)) return BSP_COST_TRAVERSE + ((cn + cp) * 0.5);
    return BSP_COST_TRAVERSE + ((area(neg_lo, neg_hi) / A) * cn) + ((area(pos_lo, pos_hi) / A) * cp);
}

/* The build's own arrays (the tree keeps none of them). */
static void free_builder(builder *b)
{
    free(b->slo);
    free(b->shi);
    free(b->prim_of);
    free(b->side);
    free(b->slots);
    free(b->events);
}

rs_bsp *rs_bsp_build(const rs_scene *scene, rs_bsp_planes planes, double scale, rs_error *err)
{
    rs_bsp *t = calloc(1, sizeof *t);
    builder b;
    memset(&b, 0, sizeof b);
    b.scene = scene;
    b.bsp = t;
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    b.slo = malloc(np * sizeof *b.slo);
    b.shi = malloc(np * sizeof *b.shi);
    b.prim_of = malloc(np * sizeof *b.prim_of);
    b.side = malloc(np);
    b.slots = malloc(np * sizeof *b.slots);
    b.cap_events = 12L * (long)np;
    b.events = malloc((size_t)b.cap_events * sizeof *b.events);
    if (t != NULL) t->unbounded = malloc(np * sizeof *t->unbounded);
    if (t == NULL || b.slo == NULL || b.shi == NULL || b.prim_of == NULL || b.side == NULL || b.slots == NULL ||
        b.events == NULL || t->unbounded == NULL)
        goto oom;
    t->planes = planes;
    b.pad = rs_accel_pad_of(scale);
    const bool tame = rs_accel_cells_tame(scale, RS_CELLS_LIMIT_FLOAT);   /* else no cells: every primitive for every ray */
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    t->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    t->hi = rs_neg(t->lo);
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 a, c;
        if (!tame || !rs_accel_padded_bounds(scene, k, b.pad, &a, &c)) {
            t->unbounded[t->n_unbounded++] = k;
            continue;
        }
        const int s = t->n_bounded++;
        b.slo[s][0] = float_down(a.x);
        b.slo[s][1] = float_down(a.y);
        b.slo[s][2] = float_down(a.z);
        b.shi[s][0] = float_up(c.x);
        b.shi[s][1] = float_up(c.y);
        b.shi[s][2] = float_up(c.z);
        b.prim_of[s] = k;
        t->lo = rs_vmin(t->lo, a);
        t->hi = rs_vmax(t->hi, c);
        for (int q = 0; q < 3; q++) {
            lo[q] = fminf(lo[q], b.slo[s][q]);
            hi[q] = fmaxf(hi[q], b.shi[s][q]);
        }
    }
    if (t->n_bounded > 0) {
        const long n = t->n_bounded;
        rs_pad_box(&t->lo, &t->hi);
        /* The root's lists, sorted (the space above them serves the sort). */
        for (int a = 0; a < 3; a++) {
            bsp_event *E = b.events + (2 * n * a);
            for (long s = 0; s < n; s++) {
                E[2 * s] = (bsp_event){b.slo[s][a], ((uint32_t)s << 1) | 1u};
                E[(2 * s) + 1] = (bsp_event){b.shi[s][a], (uint32_t)s << 1};
            }
            sort_events(E, b.events + (6 * n), 2 * n);
        }
        /* Auto's own planes cut less per level: it gets the deeper limit. */
        b.max_depth = (int)(planes == RS_BSP_AUTO ? 8 + (1.3 * log2((double)n)) : 3 + log2((double)n));
        if (b.max_depth > BSP_MAX_DEPTH) b.max_depth = BSP_MAX_DEPTH;
        b.cap_nodes = (2L * n) + 1;
        b.cap_slots = 2L * n;
        t->nodes = malloc((size_t)b.cap_nodes * sizeof *t->nodes);
        t->prims = malloc((size_t)b.cap_slots * sizeof *t->prims);
        t->tri_of = malloc((size_t)b.cap_slots * sizeof *t->tri_of);
        if (t->nodes == NULL || t->prims == NULL || t->tri_of == NULL) goto oom;
        t->n_nodes = 1;
        t->sah_cost = build_node(&b, 0, 0, n, lo, hi, 0);
        if (b.oom) goto oom;
    } else {
        t->lo = t->hi = rs_v3(0, 0, 0);
    }
    free_builder(&b);
    return t;
oom:
    free_builder(&b);
    rs_bsp_destroy(t);
    rs_error_set(err, 1, NULL, NULL, "out of memory building the BSP tree");
    return NULL;
}

void rs_bsp_destroy(rs_bsp *t)
{
    if (t == NULL) return;
    free(t->nodes);
    free(t->general);
    free(t->prims);
    free(t->tri_of);
    free(t->unbounded);
    free(t);
}

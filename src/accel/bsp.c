/* bsp.c: a binary space partitioning tree: space cut again and again by planes
 * (N, d), each cell a convex polyhedron; a ray visits the side holding its origin
 * first, then the other side, and stops as soon as a hit is known in front of the
 * plane. Lesson 18: RayTreeIntersect(ray, node, min, max):
 *
 *     if node is a leaf: return the closest hit among its primitives (in [min, max])
 *     dist = distance along the ray to node's plane
 *     near_child = the side holding the ray's origin, far_child the other
 *     if dist > max or dist < 0:  return RayTreeIntersect(ray, near_child, min, max)
 *     if dist < min:              return RayTreeIntersect(ray, far_child, min, max)
 *     hit = RayTreeIntersect(ray, near_child, min, dist); if hit, return it
 *     return RayTreeIntersect(ray, far_child, dist, max)
 *
 * Written as a loop over a fixed stack of pending far sides (the per-ray path never
 * allocates). Planes are stored as general planes P·N + d = 0, unit N; the child on
 * the negative side (P·N + d < 0) comes first.
 *
 * Builders (--bsp-planes):
 *  - axis (the default): a kd-tree. Candidate planes on each axis are scored by the
 *    surface area heuristic, cost = C_trav + C_isect·(A_L/A·n_L + A_R/A·n_R) with
 *    C_trav = 1, C_isect = 2 (a plane cutting off an empty side costs BSP_EMPTY_BONUS
 *    less): the planes between 32 equal bins (16 below 256 primitives), or, for at
 *    most 16 primitives, every plane halfway between two consecutive bounds (exact
 *    SAH). The cell stays a leaf when no plane beats C_isect·n, or at the depth limit
 *    8 + 1.3·log2(N).
 *  - auto: the classic auto-partition: candidate planes are those of the cell's own
 *    triangles and polygons (up to BSP_AUTO_CANDIDATES, evenly spread), each scored
 *    on up to BSP_AUTO_SAMPLE of its primitives by 3·(on both sides) + |n_neg − n_pos|
 *    and kept only when each side gets at most BSP_AUTO_KEEP of the cell (or, in a
 *    small cell, when it separates at least one primitive); a cell with
 *    no such candidate (or no polygon at all) falls back to the axis SAH plane.
 *  In both, a primitive is not split: it is listed on every side its padded bounds
 *  (rs_accel_padded_bounds; for triangles and polygons, their padded vertices)
 *  reach. Unbounded primitives (planes) are tested for every ray, before the tree.
 *
 * Exactness: every hit found is real and kept as min_t; a pending far side is
 * searched unless it is entered beyond min_t (rs_beyond_min_t, the tie margin), so a
 * leaf's hit counts only once no unsearched cell in front of it remains. */
#include "accel_int.h"

#include <stdlib.h>
#include <string.h>

#define BSP_BINS 32
#define BSP_FEW 256           /* cells with fewer primitives get half the bins */
#define BSP_EXACT_MAX 16     /* cells with at most this many primitives get the exact SAH */
#define BSP_MAX_DEPTH 60
#define BSP_STACK (BSP_MAX_DEPTH + 2)
#define BSP_COST_TRAVERSE 1.0
#define BSP_COST_INTERSECT 2.0
#define BSP_EMPTY_BONUS 0.2     /* a plane cutting off empty space costs this much less */
#define BSP_MAX_REFS (1L << 26)
#define BSP_AUTO_CANDIDATES 8
#define BSP_AUTO_KEEP 0.75      /* auto: a plane must leave each side at most this share of the cell */
#define BSP_AUTO_SAMPLE 256
#define BSP_AUTO_SMALL 16       /* auto: below this many, a plane need only separate one primitive */     /* auto: candidates are scored on this many of the cell's primitives */
#define BSP_LEAF (-2)

typedef struct bsp_node {
    rs_vec3 N;          /* interior: the plane P·N + d = 0, unit N */
    double d;
    int32_t axis;       /* interior: 0, 1, 2 when N is that axis, −1 for another plane; BSP_LEAF for a leaf */
    uint32_t first;     /* interior: the negative child (the positive one is first + 1); leaf: first slot in prims */
    uint32_t count;     /* leaf: how many primitives */
} bsp_node;

struct rs_bsp {
    bsp_node *nodes;
    int n_nodes, n_leaves, n_empty, depth, max_leaf;
    int n_general;          /* interior nodes split by a primitive's own plane (auto) */
    int32_t *prims;         /* primitive indices, leaf by leaf */
    long n_refs;
    int32_t *unbounded;     /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
    rs_vec3 lo, hi;         /* the root cell: the bounded primitives' padded box */
    rs_bsp_planes planes;
    double sah_cost;        /* axis: the tree's estimated cost, per ray entering the root */
};

typedef struct builder {
    const rs_scene *scene;
    rs_bsp *bsp;
    double (*plo)[3], (*phi)[3]; /* per bounded primitive ("slot"): padded bounds */
    double *scratch;        /* 2·BSP_EXACT_MAX values for the exact SAH */
    int32_t *arena;         /* the children's slot lists, stacked as the recursion goes down */
    long arena_top, arena_cap;
    int32_t *index;         /* slot → primitive */
    double pad;
    int cap_nodes;
    long cap_refs;
    int max_depth;
    bool oom, full;
} builder;

static double area(rs_vec3 lo, rs_vec3 hi)
{
    const rs_vec3 e = rs_sub(hi, lo);
    return 2.0 * ((e.x * e.y) + (e.y * e.z) + (e.z * e.x));
}

static rs_vec3 vset(rs_vec3 v, int axis, double x)
{
    if (axis == 0) v.x = x;
    else if (axis == 1) v.y = x;
    else v.z = x;
    return v;
}

static int new_nodes(builder *b, int n)
{
    rs_bsp *t = b->bsp;
    if (t->n_nodes + n > b->cap_nodes) {
        const int cap = (b->cap_nodes * 2) + n;
        bsp_node *grown = realloc(t->nodes, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return -1;
        }
        t->nodes = grown;
        b->cap_nodes = cap;
    }
    const int first = t->n_nodes;
    t->n_nodes += n;
    return first;
}

static void make_leaf(builder *b, int ni, const int32_t *items, int n, int depth)
{
    rs_bsp *t = b->bsp;
    bsp_node *node = &t->nodes[ni];
    memset(node, 0, sizeof *node);
    node->axis = BSP_LEAF;
    node->first = (uint32_t)t->n_refs;
    node->count = 0;
    if (t->n_refs + n > b->cap_refs) {
        long cap = (b->cap_refs * 2) + n;
        int32_t *grown = realloc(t->prims, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return;
        }
        t->prims = grown;
        b->cap_refs = cap;
    }
    for (int k = 0; k < n; k++) t->prims[t->n_refs++] = b->index[items[k]];
    node->count = (uint32_t)n;
    t->n_leaves++;
    t->n_empty += n == 0;
    if (n > t->max_leaf) t->max_leaf = n;
    if (depth > t->depth) t->depth = depth;
}

/* The SAH cost of the plane x on axis a of the cell [lo, hi] with n_left and
 * n_right primitives on its sides. */
static double sah_cost(rs_vec3 lo, rs_vec3 hi, double A, int a, double x, int n_left, int n_right)
{
    /* A side's area is linear in x: 2·e_b·e_c + 2·(its length along a)·(e_b + e_c). */
    const rs_vec3 e = rs_sub(hi, lo);
    const double eb = rs_vget(e, (a + 1) % 3), ec = rs_vget(e, (a + 2) % 3);
    const double cap = 2.0 * eb * ec, side = 2.0 * (eb + ec);
    const double pl = (cap + ((x - rs_vget(lo, a)) * side)) / A, pr = (cap + ((rs_vget(hi, a) - x) * side)) / A;
    const double bonus = (n_left == 0 || n_right == 0) ? 1.0 - BSP_EMPTY_BONUS : 1.0;
    return BSP_COST_TRAVERSE + (BSP_COST_INTERSECT * bonus * ((pl * n_left) + (pr * n_right)));
}

/* Insertion sort: the lists are short (at most BSP_EXACT_MAX). */
static void sort_values(double *v, int n)
{
    for (int i = 1; i < n; i++) {
        const double x = v[i];
        int j = i;
        while (j > 0 && v[j - 1] > x) {
            v[j] = v[j - 1];
            j--;
        }
        v[j] = x;
    }
}

/* The best axis-aligned plane by SAH over the cell [lo, hi]; false when no plane
 * beats leaving the cell a leaf. Small cells try every primitive's bounds as a
 * plane (exact SAH); large ones the BSP_BINS − 1 planes between equal bins. A
 * primitive goes left when its padded box starts at or before the plane, right
 * when it ends at or after it. */
static bool choose_axis_plane(builder *b, const int32_t *items, int n, rs_vec3 lo, rs_vec3 hi, int *axis,
                              double *split, double *cost)
{
    const double A = area(lo, hi);
    double best = BSP_COST_INTERSECT * n;
    bool found = false;
    if (!(A > 0.0)) return false;
    for (int a = 0; a < 3; a++) {
        const double base = rs_vget(lo, a), top = rs_vget(hi, a), ext = top - base;
        if (!(ext > 0.0)) continue;
        if (n <= BSP_EXACT_MAX) {
            double *los = b->scratch, *his = b->scratch + n;
            for (int k = 0; k < n; k++) {
                los[k] = b->plo[items[k]][a];
                his[k] = b->phi[items[k]][a];
            }
            sort_values(los, n);
            sort_values(his, n);
            /* Candidates halfway between consecutive distinct bounds (a plane right
             * on a bound would put every primitive sharing that vertex on both
             * sides): after the value x0, n_left counts los ≤ x0, n_right his > x0. */
            int i = 0, j = 0;
            while (i < n || j < n) {
                const double x0 = (j >= n || (i < n && los[i] <= his[j])) ? los[i] : his[j];
                while (i < n && los[i] <= x0) i++;
                while (j < n && his[j] <= x0) j++;
                if (i >= n && j >= n) break;
                const double next = (j >= n || (i < n && los[i] <= his[j])) ? los[i] : his[j];
                const double x = 0.5 * (x0 + next);
                if (x > base && x < top) {
                    const double c = sah_cost(lo, hi, A, a, x, i, n - j);
                    if (c < best) {
                        best = c;
                        *axis = a;
                        *split = x;
                        *cost = c;
                        found = true;
                    }
                }
            }
            continue;
        }
        int starts[BSP_BINS] = {0}, ends[BSP_BINS] = {0};
        const int bins = n < BSP_FEW ? BSP_BINS / 2 : BSP_BINS;
        const double scale = bins / ext;
        for (int k = 0; k < n; k++) {
            double f0 = floor((b->plo[items[k]][a] - base) * scale);
            double f1 = floor((b->phi[items[k]][a] - base) * scale);
            f0 = f0 < 0.0 ? 0.0 : f0 > bins - 1 ? bins - 1 : f0;
            f1 = f1 < 0.0 ? 0.0 : f1 > bins - 1 ? bins - 1 : f1;
            starts[(int)f0]++;
            ends[(int)f1]++;
        }
        int n_left = 0, ended = 0;
        for (int i = 1; i < bins; i++) {
            /* The plane between bins i − 1 and i. */
            n_left += starts[i - 1];
            ended += ends[i - 1];
            const double x = base + (i * (ext / bins));
            const double c = sah_cost(lo, hi, A, a, x, n_left, n - ended);
            if (c < best) {
                best = c;
                *axis = a;
                *split = x;
                *cost = c;
                found = true;
            }
        }
    }
    return found;
}

/* Where primitive `slot` lies about the plane P·N + d = 0: its points' smallest and
 * largest P·N + d (triangles and polygons: their vertices; others: their padded box). */
static void plane_range(const builder *b, int slot, rs_vec3 N, double d, double *smin, double *smax)
{
    const rs_scene *scene = b->scene;
    const int k = b->index[slot];
    const rs_prim p = scene->prims[k];
    double lo = INFINITY, hi = -INFINITY;
    if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
        const rs_tri *t = &scene->tris[rs_prim_index(p)];
        for (int c = 0; c < 3; c++) {
            const double s = rs_dot(scene->vertices[t->v[c]], N) + d;
            lo = fmin(lo, s);
            hi = fmax(hi, s);
        }
    } else if (rs_prim_kind(p) == RS_SHAPE_POLYGON) {
        const rs_polygon *poly = &scene->shapes[rs_prim_index(p)].u.polygon;
        for (int c = 0; c < poly->n; c++) {
            const double s = rs_dot(poly->T[c], N) + d;
            lo = fmin(lo, s);
            hi = fmax(hi, s);
        }
    } else {
        const rs_vec3 a = rs_v3(b->plo[slot][0], b->plo[slot][1], b->plo[slot][2]);
        const rs_vec3 c = rs_v3(b->phi[slot][0], b->phi[slot][1], b->phi[slot][2]);
        for (int q = 0; q < 8; q++) {
            const rs_vec3 P = rs_v3((q & 1) ? c.x : a.x, (q & 2) ? c.y : a.y, (q & 4) ? c.z : a.z);
            const double s = rs_dot(P, N) + d;
            lo = fmin(lo, s);
            hi = fmax(hi, s);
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

/* Auto-partition: the best of the cell's own triangle and polygon planes. */
static bool choose_prim_plane(const builder *b, const int32_t *items, int n, rs_vec3 *N, double *d)
{
    int n_cand = 0;
    for (int k = 0; k < n; k++) n_cand += prim_plane(b->scene, b->index[items[k]], N, d);
    if (n_cand == 0) return false;
    const int tries = n_cand < BSP_AUTO_CANDIDATES ? n_cand : BSP_AUTO_CANDIDATES;
    double best = INFINITY;
    int seen = 0, next_try = 0, tried = 0;
    for (int k = 0; k < n && tried < tries; k++) {
        rs_vec3 cN;
        double cd;
        if (!prim_plane(b->scene, b->index[items[k]], &cN, &cd)) continue;
        /* Candidates evenly spread over the cell's polygons: the j-th is number j·n_cand/tries. */
        if (seen++ != next_try) continue;
        tried++;
        next_try = (int)(((long)tried * n_cand) / tries);
        /* Scored on at most BSP_AUTO_SAMPLE of the cell's primitives, evenly spread. */
        const int stride = n > BSP_AUTO_SAMPLE ? n / BSP_AUTO_SAMPLE : 1;
        int n_neg = 0, n_pos = 0, n_both = 0, m = 0;
        for (int q = 0; q < n; q += stride, m++) {
            double smin, smax;
            plane_range(b, items[q], cN, cd, &smin, &smax);
            const bool neg = smin <= b->pad, pos = smax >= -b->pad;
            n_neg += neg;
            n_pos += pos;
            n_both += neg && pos;
        }
        /* Separating little (a side keeping more than BSP_AUTO_KEEP of a large cell, or
         * all of a small one) is not worth a node. */
        const double keep = m < BSP_AUTO_SMALL ? m - 1 : BSP_AUTO_KEEP * m;
        if (n_neg > keep || n_pos > keep) continue;
        const double score = (3.0 * n_both) + abs(n_neg - n_pos);
        if (score < best) {
            best = score;
            *N = cN;
            *d = cd;
        }
    }
    return best < INFINITY;
}

/* Room for `count` more slots on the arena; its offset, or −1 when out of memory. */
static long arena_push(builder *b, long count)
{
    if (b->arena_top + count > b->arena_cap) {
        const long cap = (b->arena_cap * 2) + count;
        int32_t *grown = realloc(b->arena, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return -1;
        }
        b->arena = grown;
        b->arena_cap = cap;
    }
    const long at = b->arena_top;
    b->arena_top += count;
    return at;
}

/* Builds node ni over the n slots at arena offset `at`, in the cell [lo, hi] (for
 * auto planes, the box around the cell). Returns the subtree's SAH cost, relative
 * to the cell's area. */
static double build_node(builder *b, int ni, long at, int n, rs_vec3 lo, rs_vec3 hi, int depth)
{
    const double leaf_cost = BSP_COST_INTERSECT * n;
    if (n <= 1 || depth >= b->max_depth || b->full) {
        make_leaf(b, ni, b->arena + at, n, depth);
        return leaf_cost;
    }
    rs_vec3 N = rs_v3(0, 0, 0);
    double d = 0.0, split = 0.0, cost = 0.0;
    int axis = -1;
    bool general = false;
    if (b->bsp->planes == RS_BSP_AUTO) general = choose_prim_plane(b, b->arena + at, n, &N, &d);
    if (!general) {
        if (!choose_axis_plane(b, b->arena + at, n, lo, hi, &axis, &split, &cost)) {
            make_leaf(b, ni, b->arena + at, n, depth);
            return leaf_cost;
        }
        N = rs_v3(axis == 0, axis == 1, axis == 2);
        d = -split;
    }
    /* The children's lists, stacked above this node's: negative side, then positive. */
    const long neg_at = arena_push(b, 2L * n);
    if (neg_at < 0) return 0.0;
    const long pos_at = neg_at + n;
    int n_neg = 0, n_pos = 0;
    for (int k = 0; k < n; k++) {
        const int32_t slot = b->arena[at + k];
        double smin, smax;
        if (general) {
            plane_range(b, slot, N, d, &smin, &smax);
            smin -= b->pad;
            smax += b->pad;
        } else {
            smin = b->plo[slot][axis] - split;
            smax = b->phi[slot][axis] - split;
        }
        /* Touching the plane counts as both sides. */
        if (smin <= 0.0) b->arena[neg_at + n_neg++] = slot;
        if (smax >= 0.0) b->arena[pos_at + n_pos++] = slot;
    }
    const bool too_many = b->bsp->n_refs + n_neg + n_pos > BSP_MAX_REFS;
    if ((n_neg == n && n_pos == n) || too_many) {
        b->full = b->full || too_many;
        b->arena_top = neg_at;
        make_leaf(b, ni, b->arena + at, n, depth);
        return leaf_cost;
    }
    const int first = new_nodes(b, 2);
    if (first < 0) return 0.0;
    bsp_node *node = &b->bsp->nodes[ni];
    node->N = N;
    node->d = d;
    node->axis = general ? -1 : axis;
    node->first = (uint32_t)first;
    node->count = 0;
    b->bsp->n_general += general;
    rs_vec3 neg_hi = hi, pos_lo = lo;
    if (!general) {
        neg_hi = vset(hi, axis, split);
        pos_lo = vset(lo, axis, split);
    }
    const double A = area(lo, hi);
    const double cn = build_node(b, first, neg_at, n_neg, lo, neg_hi, depth + 1);
    const double cp = build_node(b, first + 1, pos_at, n_pos, pos_lo, hi, depth + 1);
    b->arena_top = neg_at;
    if (general || !(A > 0.0)) return BSP_COST_TRAVERSE + ((cn + cp) * 0.5);
    return BSP_COST_TRAVERSE + ((area(lo, neg_hi) / A) * cn) + ((area(pos_lo, hi) / A) * cp);
}

rs_bsp *rs_bsp_build(const rs_scene *scene, rs_bsp_planes planes, rs_error *err)
{
    rs_bsp *t = calloc(1, sizeof *t);
    builder b;
    memset(&b, 0, sizeof b);
    b.scene = scene;
    b.bsp = t;
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    b.plo = malloc(np * sizeof *b.plo);
    b.phi = malloc(np * sizeof *b.phi);
    b.index = malloc(np * sizeof *b.index);
    b.scratch = malloc(2 * BSP_EXACT_MAX * sizeof *b.scratch);
    b.arena_cap = 4L * (long)np;
    b.arena = malloc((size_t)b.arena_cap * sizeof *b.arena);
    if (t != NULL) t->unbounded = malloc(np * sizeof *t->unbounded);
    if (t == NULL || b.plo == NULL || b.phi == NULL || b.index == NULL || b.scratch == NULL || b.arena == NULL ||
        t->unbounded == NULL)
        goto oom;
    t->planes = planes;
    b.pad = rs_accel_scene_pad(scene);
    t->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    t->hi = rs_neg(t->lo);
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 a, c;
        if (!rs_accel_padded_bounds(scene, k, b.pad, &a, &c)) {
            t->unbounded[t->n_unbounded++] = k;
            continue;
        }
        const int slot = t->n_bounded++;
        b.plo[slot][0] = a.x; b.plo[slot][1] = a.y; b.plo[slot][2] = a.z;
        b.phi[slot][0] = c.x; b.phi[slot][1] = c.y; b.phi[slot][2] = c.z;
        b.index[slot] = k;
        b.arena[slot] = slot;
        t->lo = rs_vmin(t->lo, a);
        t->hi = rs_vmax(t->hi, c);
    }
    b.arena_top = t->n_bounded;
    if (t->n_bounded > 0) {
        rs_pad_box(&t->lo, &t->hi);
        b.max_depth = (int)(8 + (1.3 * log2((double)t->n_bounded)));
        if (b.max_depth > BSP_MAX_DEPTH) b.max_depth = BSP_MAX_DEPTH;
        b.cap_nodes = (2 * t->n_bounded) + 1;
        b.cap_refs = 2L * t->n_bounded;
        t->nodes = malloc((size_t)b.cap_nodes * sizeof *t->nodes);
        t->prims = malloc((size_t)b.cap_refs * sizeof *t->prims);
        if (t->nodes == NULL || t->prims == NULL) goto oom;
        new_nodes(&b, 1);
        t->sah_cost = build_node(&b, 0, 0, t->n_bounded, t->lo, t->hi, 0);
        if (b.oom) goto oom;
    } else {
        t->lo = t->hi = rs_v3(0, 0, 0);
    }
    free(b.plo);
    free(b.phi);
    free(b.index);
    free(b.scratch);
    free(b.arena);
    return t;
oom:
    free(b.plo);
    free(b.phi);
    free(b.index);
    free(b.scratch);
    free(b.arena);
    rs_bsp_destroy(t);
    rs_error_set(err, 1, NULL, NULL, "out of memory building the BSP tree");
    return NULL;
}

void rs_bsp_destroy(rs_bsp *t)
{
    if (t == NULL) return;
    free(t->nodes);
    free(t->prims);
    free(t->unbounded);
    free(t);
}

size_t rs_bsp_memory(const rs_bsp *t)
{
    return sizeof *t + ((size_t)t->n_nodes * sizeof *t->nodes) + ((size_t)t->n_refs * sizeof *t->prims) +
           ((size_t)t->n_unbounded * sizeof *t->unbounded);
}

void rs_bsp_describe(const rs_bsp *t, rs_step *out)
{
    rs_step_str(out, "planes", t->planes == RS_BSP_AUTO ? "auto" : "axis");
    rs_step_int(out, "nodes", t->n_nodes);
    rs_step_int(out, "leaves", t->n_leaves);
    rs_step_int(out, "empty_leaves", t->n_empty);
    rs_step_int(out, "depth", t->depth);
    rs_step_int(out, "primitive_planes", t->n_general);
    rs_step_int(out, "references", t->n_refs);
    rs_step_num(out, "references_per_prim", t->n_bounded > 0 ? (double)t->n_refs / t->n_bounded : 0.0);
    rs_step_int(out, "max_prims_in_leaf", t->max_leaf);
    if (t->planes == RS_BSP_AXIS) rs_step_num(out, "sah_cost", t->sah_cost);
    rs_step_int(out, "unbounded", t->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_bsp_memory(t));
}

/* ---- RayTreeIntersect ---- */

typedef struct bsp_entry {
    uint32_t node;
    int depth;
    double min, max;    /* the lecture's interval of t inside the node's cell */
} bsp_entry;

static const char *const decisions[3] = {"near", "far", "both"};

static RS_COLD void record_root_miss(rs_trace *tr, const rs_bsp *t)
{
    rs_step *s = rs_trace_step(tr, "bsp.node");
    rs_step_int(s, "node", 0);
    rs_step_int(s, "depth", 0);
    rs_step_vec(s, "cell_min", t->lo);
    rs_step_vec(s, "cell_max", t->hi);
    rs_step_bool(s, "hit", false);
}

static RS_COLD void record_pruned(rs_trace *tr, const bsp_entry *e, double min_t)
{
    rs_step *s = rs_trace_step(tr, "bsp.node");
    rs_step_int(s, "node", e->node);
    rs_step_int(s, "depth", e->depth);
    rs_step_num(s, "min", e->min);
    rs_step_num(s, "max", e->max);
    rs_step_num(s, "min_t", min_t);
    rs_step_bool(s, "pruned", true);
}

static RS_COLD void record_split(rs_trace *tr, const bsp_node *node, const bsp_entry *e, double P0dotN, double VdotN,
                                 double dist, uint32_t near, uint32_t far, int decision)
{
    rs_step *s = rs_trace_step(tr, "bsp.node");
    rs_step_int(s, "node", e->node);
    rs_step_int(s, "depth", e->depth);
    rs_step_bool(s, "leaf", false);
    rs_step_vec(s, "N", node->N);
    rs_step_num(s, "d", node->d);
    rs_step_num(s, "min", e->min);
    rs_step_num(s, "max", e->max);
    rs_step_num(s, "P0dotN", P0dotN);   /* P0·N + d: the side of the origin */
    rs_step_num(s, "VdotN", VdotN);
    rs_step_num(s, "dist", dist);
    rs_step_int(s, "near_child", near);
    rs_step_int(s, "far_child", far);
    rs_step_str(s, "near_side", near == node->first ? "negative" : "positive");
    rs_step_str(s, "decision", decisions[decision]);
}

static RS_COLD rs_step *record_leaf(rs_trace *tr, const rs_bsp *t, const bsp_node *node, const bsp_entry *e,
                                    double min_t)
{
    rs_step *s = rs_trace_open(tr, "bsp.node");
    rs_step_int(s, "node", e->node);
    rs_step_int(s, "depth", e->depth);
    rs_step_bool(s, "leaf", true);
    rs_step_num(s, "min", e->min);
    rs_step_num(s, "max", e->max);
    rs_step_ints(s, "prims", NULL, 0);
    for (uint32_t k = 0; k < node->count; k++) rs_step_push_int(s, "prims", t->prims[node->first + k]);
    rs_step_num(s, "min_t_before", min_t);
    return s;
}

static RS_COLD void record_leaf_end(rs_trace *tr, rs_step *s, const bsp_entry *e, const rs_hit *hit)
{
    if (hit->prim >= 0) rs_step_int(s, "closest", hit->prim);
    else rs_step_null(s, "closest");
    rs_step_num(s, "min_t", hit->t);
    /* The closest hit so far lies before this cell's far end: no later cell can beat it. */
    rs_step_bool(s, "hit_in_cell", hit->prim >= 0 && rs_beyond_min_t(e->max, hit->t));
    rs_trace_close(tr);
}

RS_TWIN bool bsp_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bsp *t = accel->bsp;
    for (int k = 0; k < t->n_unbounded; k++) rs_accel_try_prim(scene, t->unbounded[k], ray, m, hit, stats, tr);
    if (t->n_nodes == 0) return hit->prim >= 0;
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    const double o[3] = {ray->P0.x, ray->P0.y, ray->P0.z}, v[3] = {ray->V.x, ray->V.y, ray->V.z};
    bsp_entry stack[BSP_STACK];
    int top = 0;
    double t_in, t_out;
    if (!rs_ray_box(ray->P0, inv, t->lo, t->hi, &t_in, &t_out)) {
        if (RS_TRACING(tr)) record_root_miss(tr, t);
        return hit->prim >= 0;
    }
    stack[top].node = 0;
    stack[top].depth = 0;
    stack[top].min = t_in;
    stack[top].max = t_out;
    top++;
    while (top > 0) {
        bsp_entry e = stack[--top];
        /* A far side waits its turn; entered beyond min_t it cannot hold a nearer hit. */
        if (rs_beyond_min_t(e.min, hit->t)) {
            if (RS_TRACING(tr)) record_pruned(tr, &e, hit->t);
            continue;
        }
        const bsp_node *node = &t->nodes[e.node];
        while (node->axis != BSP_LEAF) {
            if (stats != NULL) stats->node_visits++;
            /* dist = −(P0·N + d) / (V·N): lecture, ray–plane, along the ray to the split plane. */
            double P0dotN, VdotN;
            if (node->axis >= 0) {
                P0dotN = o[node->axis] + node->d;
                VdotN = v[node->axis];
            } else {
                P0dotN = rs_dot(ray->P0, node->N) + node->d;
                VdotN = rs_dot(ray->V, node->N);
            }
            const double dist = -P0dotN / VdotN;
            /* near_child holds the origin; from on the plane, the side the ray heads into. */
            const bool origin_negative = P0dotN < 0.0 || (P0dotN == 0.0 && VdotN < 0.0);
            const uint32_t near = origin_negative ? node->first : node->first + 1;
            const uint32_t far = origin_negative ? node->first + 1 : node->first;
            /* dist ≤ 0: the plane is behind; dist > max: beyond the cell; NaN (in the
             * plane) and ±∞ (parallel) go to the near side alone as well. */
            const int decision = (!(dist > 0.0) || dist > e.max) ? 0 : dist < e.min ? 1 : 2;
            if (RS_TRACING(tr)) record_split(tr, node, &e, P0dotN, VdotN, dist, near, far, decision);
            e.depth++;
            if (decision == 0) {
                e.node = near;
            } else if (decision == 1) {
                e.node = far;
            } else {
                stack[top].node = far;
                stack[top].depth = e.depth;
                stack[top].min = dist;
                stack[top].max = e.max;
                top++;
                e.node = near;
                e.max = dist;
            }
            node = &t->nodes[e.node];
        }
        if (stats != NULL) stats->node_visits++;
        rs_step *s = NULL;
        if (RS_TRACING(tr)) s = record_leaf(tr, t, node, &e, hit->t);
        for (uint32_t k = 0; k < node->count; k++) rs_accel_try_prim(scene, t->prims[node->first + k], ray, m, hit, stats, tr);
        if (RS_TRACING(tr)) record_leaf_end(tr, s, &e, hit);
    }
    return hit->prim >= 0;
}

int rs_bsp_locate(const rs_bsp *t, rs_vec3 P, rs_step *cell, rs_trace *tr)
{
    if (t->n_nodes == 0 || P.x < t->lo.x || P.y < t->lo.y || P.z < t->lo.z || P.x > t->hi.x || P.y > t->hi.y ||
        P.z > t->hi.z) {
        rs_step_bool(cell, "inside", false);
        return -1;
    }
    uint32_t node = 0;
    int depth = 0;
    while (t->nodes[node].axis != BSP_LEAF) {
        const bsp_node *n = &t->nodes[node];
        /* Lecture: which side of the plane? The sign of P·N + d; on the plane, both
         * cells hold P and the negative one is taken. */
        const double side = rs_dot(P, n->N) + n->d;
        const uint32_t child = side <= 0.0 ? n->first : n->first + 1;
        rs_step *s = rs_trace_step(tr, "bsp.locate");
        rs_step_int(s, "node", node);
        rs_step_int(s, "depth", depth);
        rs_step_vec(s, "N", n->N);
        rs_step_num(s, "d", n->d);
        rs_step_vec(s, "P", P);
        rs_step_num(s, "PdotN", side);   /* P·N + d */
        rs_step_str(s, "side", side < 0.0 ? "negative" : side > 0.0 ? "positive" : "on_plane");
        rs_step_int(s, "child", child);
        node = child;
        depth++;
    }
    const bsp_node *leaf = &t->nodes[node];
    rs_step *s = rs_trace_step(tr, "bsp.locate");
    rs_step_int(s, "node", node);
    rs_step_int(s, "depth", depth);
    rs_step_vec(s, "P", P);
    rs_step_bool(s, "leaf", true);
    rs_step_ints(s, "prims", NULL, 0);
    for (uint32_t k = 0; k < leaf->count; k++) rs_step_push_int(s, "prims", t->prims[leaf->first + k]);
    rs_step_bool(cell, "inside", true);
    rs_step_int(cell, "node", node);
    rs_step_int(cell, "depth", depth);
    rs_step_ints(cell, "prims", NULL, 0);
    for (uint32_t k = 0; k < leaf->count; k++) rs_step_push_int(cell, "prims", t->prims[leaf->first + k]);
    return (int)node;
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    return bsp_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_bsp_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return bsp_intersect(accel, ray, m, hit, stats, NULL);
}

/* bvh.c: a bounding volume hierarchy over primitives, built with binned SAH, four
 * children per node.
 * Lesson 15: boxes inside boxes; a ray visits the nearer child first and skips any
 * node it enters beyond min_t.
 *
 * Layout. Each node holds the boxes of its (up to) four children side by side in
 * float (structure of arrays), so that one ray is tested against all four at once
 * with SSE; a child is another node or a leaf, a run of slots in bvh->prims. The
 * tree is built top-down: a node's range is split in two by binned SAH, then the
 * child with the largest surface is split again, until four children or none worth
 * splitting (the binary SAH tree, collapsed as it is built).
 *
 * Node ids, as the trace names them: an interior node is its index in nodes (the
 * root is 0); a leaf is n_nodes + its first slot in prims (unique, and stored
 * nowhere).
 *
 * Exact: the hit is always list's, bit for bit. Boxes are conservative: primitive
 * bounds are rounded outward to float, and every child box is padded as rs_pad_box
 * pads and rounded outward again. The float slab test (box4) rounds the ray's
 * origin away from each plane and scales 1/V by 1 ∓ 8u, so its t_in is below the
 * exact one and its t_out above. In a leaf, edges4 settles most triangles four at
 * a time in float with a proven error bound (sure miss, sure inside); only the
 * doubtful ones run the lecture's test, and a sure inside still takes its t from
 * the test's own plane step. Rays or scenes outside the ranges those bounds need
 * (rs_tame_point, rs_tame_dir) take the double slab test and the lecture's test only.
 * The trace runs the same traversal and records each node it reaches. */
#include "accel_int.h"
#include "tri4.h"
#include "v4.h"

#include <stdlib.h>
#include <string.h>

#define BVH_WIDTH 4
#define BVH_BINS 16
#define BVH_MAX_DEPTH 48      /* deeper subtrees become leaves: the traversal stack is fixed */
#define BVH_STACK ((3 * BVH_MAX_DEPTH) + 8)
#define BVH_LEAF_MIN 2        /* ranges of this many primitives or fewer are always leaves */
#define BVH_LEAF_MAX 8        /* SAH may stop splitting at this many primitives or fewer */
#define BVH_COST_TRAVERSE 1.0
#define BVH_COST_INTERSECT 1.5
#define BVH_EMPTY UINT32_MAX  /* child of an unused slot (its box is empty: lo = +inf, hi = -inf) */

/* 128 bytes, two cache lines. */
typedef struct bvh_node {
    _Alignas(16) float box[6][BVH_WIDTH];   /* rows lo.x lo.y lo.z hi.x hi.y hi.z, one lane per child */
    uint32_t child[BVH_WIDTH]; /* interior child: its index in nodes; leaf: its first slot in prims; BVH_EMPTY */
    uint32_t count[BVH_WIDTH]; /* leaf: its number of primitives (> 0); interior child or empty slot: 0 */
} bvh_node;

struct rs_bvh {
    bvh_node *nodes;
    int n_nodes, n_leaves, depth;
    bvh_node top;           /* slot 0: the root's box and reference; the other slots empty */
    bool tame;              /* the root box lies within ±RS_TAME: the float slab test applies */
    int32_t *prims;         /* primitive indices, leaf by leaf */
    int32_t *tri_of;        /* per slot of prims: the triangle's index in scene->tris, or −1 (also for a
                               triangle out of edges4's range: rs_tri_of_tame) */
    int n_prims;
    int32_t *unbounded;     /* primitives without bounds (planes): tested for every ray */
    int n_unbounded;
    double sah_cost;        /* the tree's SAH cost, relative to the root's area */
};

/* ---------------------------------------------------------------- build */


/* A primitive as the builder sees it: bounds rounded outward from double. The
 * centroid is lo + hi, twice the centre: the same order, one operation less. */
typedef struct build_prim {
    _Alignas(16) float lo[4];   /* x, y, z; lo[3] unused */
    float hi[3];
    int32_t index;              /* the primitive */
} build_prim;

/* A range of build prims under construction: its bounds and its centroids' bounds. */
typedef struct range {
    _Alignas(16) float lo[4];
    float hi[4], clo[4], chi[4];
    int begin, end;
    bool leaf;              /* already known to stay a leaf */
} range;

typedef struct builder {
    rs_bvh *bvh;
    build_prim *bp;
    int cap_nodes;
    bool oom;
} builder;


/* x rounded to float toward −∞ (down) or +∞ (up): the next float when rounding to
 * nearest went the wrong way, by stepping its bit pattern. */
static inline float step_float(float f, bool toward_up)
{
    if (f == 0.0f) return toward_up ? 0x1p-149f : -0x1p-149f;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    u = ((f > 0.0f) == toward_up) ? u + 1 : u - 1;   /* away from zero, or toward it */
    memcpy(&f, &u, sizeof f);
    return f;
}

static inline float down(double x)
{
    const float f = (float)x;
    return __builtin_expect((double)f > x, 0) ? step_float(f, false) : f;
}

static inline float up(double x)
{
    const float f = (float)x;
    return __builtin_expect((double)f < x, 0) ? step_float(f, true) : f;
}

static inline v4 prim_lo(const build_prim *p) { return v4_load(p->lo); }
static inline v4 prim_hi(const build_prim *p) { return v4_load(p->lo + 4); }   /* hi[3] and index: lane 3 unused */

/* Surface area 2(ex·ey + ey·ez + ez·ex) of the box [lo, hi] (lanes x, y, z). */
static inline float area4(v4 lo, v4 hi)
{
    _Alignas(16) float e[4];
    v4_store(e, v4_sub(hi, lo));
    return 2.0f * ((e[0] * e[1]) + (e[1] * e[2]) + (e[2] * e[0]));
}

static inline float range_area(const range *r) { return area4(v4_load(r->lo), v4_load(r->hi)); }

/* Bounds and centroid bounds of bp[begin, end), by one pass. */
static void measure(const build_prim *bp, range *r)
{
    v4 lo = v4_set1(INFINITY), hi = v4_set1(-INFINITY), clo = lo, chi = hi;
    for (int k = r->begin; k < r->end; k++) {
        const v4 plo = prim_lo(&bp[k]), phi = prim_hi(&bp[k]), c = v4_add(plo, phi);
        lo = v4_min(lo, plo);
        hi = v4_max(hi, phi);
        clo = v4_min(clo, c);
        chi = v4_max(chi, c);
    }
    v4_store(r->lo, lo);
    v4_store(r->hi, hi);
    v4_store(r->clo, clo);
    v4_store(r->chi, chi);
}

/* The bin of each axis for prim p: ⌊(c − cmin)·scale⌋, clamped to the bins. The
 * binning and the partition both use this one computation, so they agree. */
static inline void bins_of(const build_prim *p, v4 cmin, v4 scale, v4 last, int32_t *bin)
{
    const v4 c = v4_add(prim_lo(p), prim_hi(p));
    const v4 f = v4_min(v4_max(v4_mul(v4_sub(c, cmin), scale), v4_set1(0.0f)), last);
    v4_trunc(f, bin);
}

/* Splits r in two by binned SAH: for each axis, BVH_BINS bins over the centroids'
 * extent, one pass for all three axes; the best of the BVH_BINS − 1 planes between
 * bins (the first found on a tie). The halves' bounds come from the bins, their
 * centroid bounds from the partition. Returns false when r should stay a leaf. */
static bool split(builder *b, const range *r, range *left, range *right)
{
    build_prim *bp = b->bp;
    const int n = r->end - r->begin;
    if (n <= BVH_LEAF_MIN) return false;
    const double leaf_cost = BVH_COST_INTERSECT * n * range_area(r);
    /* Small ranges get as many bins as primitives (at least 4): as good, and faster. */
    const int n_bins = n < BVH_BINS ? (n < 4 ? 4 : n) : BVH_BINS;
    _Alignas(16) float scale_f[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    bool live[3], any = false;
    for (int a = 0; a < 3; a++) {
        const float ext = r->chi[a] - r->clo[a];
        live[a] = ext > 0.0f;
        any = any || live[a];
        scale_f[a] = live[a] ? (float)n_bins / ext : 0.0f;
    }
    const v4 cmin = v4_load(r->clo), scale = v4_load(scale_f), last = v4_set1((float)(n_bins - 1));
    int best_axis = -1, best_split = 0;
    double best_cost = INFINITY;
    v4 best_llo = cmin, best_lhi = cmin, best_rlo = cmin, best_rhi = cmin;
    if (any) {
        int count[3][BVH_BINS];
        v4 blo[3][BVH_BINS], bhi[3][BVH_BINS];
        memset(count, 0, sizeof count);
        for (int a = 0; a < 3; a++)
            for (int i = 0; i < n_bins; i++) {
                blo[a][i] = v4_set1(INFINITY);
                bhi[a][i] = v4_set1(-INFINITY);
            }
        for (int k = r->begin; k < r->end; k++) {
            _Alignas(16) int32_t bin[4];
            bins_of(&bp[k], cmin, scale, last, bin);
            const v4 plo = prim_lo(&bp[k]), phi = prim_hi(&bp[k]);
            for (int a = 0; a < 3; a++) {
                count[a][bin[a]]++;
                blo[a][bin[a]] = v4_min(blo[a][bin[a]], plo);
                bhi[a][bin[a]] = v4_max(bhi[a][bin[a]], phi);
            }
        }
        for (int a = 0; a < 3; a++) {
            if (!live[a]) continue;
            /* Sweep from the right for each suffix's box and count, then from the left. */
            v4 rlo[BVH_BINS], rhi[BVH_BINS];
            float right_area[BVH_BINS];
            int right_count[BVH_BINS];
            v4 lo = v4_set1(INFINITY), hi = v4_set1(-INFINITY);
            int rc = 0;
            for (int i = n_bins - 1; i > 0; i--) {
                rc += count[a][i];
                lo = v4_min(lo, blo[a][i]);
                hi = v4_max(hi, bhi[a][i]);
                rlo[i] = lo;
                rhi[i] = hi;
                right_count[i] = rc;
                right_area[i] = rc > 0 ? area4(lo, hi) : 0.0f;
            }
            lo = v4_set1(INFINITY);
            hi = v4_set1(-INFINITY);
            int lc = 0;
            for (int i = 0; i < n_bins - 1; i++) {
                lc += count[a][i];
                lo = v4_min(lo, blo[a][i]);
                hi = v4_max(hi, bhi[a][i]);
                if (lc == 0 || right_count[i + 1] == 0) continue;
                const double cost = ((double)lc * area4(lo, hi)) + ((double)right_count[i + 1] * right_area[i + 1]);
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = i;
                    best_llo = lo;
                    best_lhi = hi;
                    best_rlo = rlo[i + 1];
                    best_rhi = rhi[i + 1];
                }
            }
        }
    }
    int mid;
    if (best_axis < 0) {
        /* All centroids coincide: split by position in the list when too many. */
        if (n <= BVH_LEAF_MAX) return false;
        mid = r->begin + (n / 2);
    } else {
        const double split_cost = (BVH_COST_TRAVERSE * range_area(r)) + (BVH_COST_INTERSECT * best_cost);
        if (split_cost >= leaf_cost && n <= BVH_LEAF_MAX) return false;
        /* Partition: bins 0..best_split to the left, measuring the centroids on the way. */
        const int a = best_axis;
        v4 lclo = v4_set1(INFINITY), lchi = v4_set1(-INFINITY), rclo = lclo, rchi = lchi;
        int i = r->begin, j = r->end - 1;
        while (i <= j) {
            _Alignas(16) int32_t bin[4];
            bins_of(&bp[i], cmin, scale, last, bin);
            const v4 c = v4_add(prim_lo(&bp[i]), prim_hi(&bp[i]));
            if (bin[a] <= best_split) {
                lclo = v4_min(lclo, c);
                lchi = v4_max(lchi, c);
                i++;
            } else {
                rclo = v4_min(rclo, c);
                rchi = v4_max(rchi, c);
                const build_prim tmp = bp[i];
                bp[i] = bp[j];
                bp[j] = tmp;
                j--;
            }
        }
        mid = i;
        if (mid > r->begin && mid < r->end) {
            left->begin = r->begin;
            left->end = mid;
            right->begin = mid;
            right->end = r->end;
            v4_store(left->lo, best_llo);
            v4_store(left->hi, best_lhi);
            v4_store(left->clo, lclo);
            v4_store(left->chi, lchi);
            v4_store(right->lo, best_rlo);
            v4_store(right->hi, best_rhi);
            v4_store(right->clo, rclo);
            v4_store(right->chi, rchi);
            left->leaf = right->leaf = false;
            return true;
        }
        mid = r->begin + (n / 2);
    }
    left->begin = r->begin;
    left->end = mid;
    right->begin = mid;
    right->end = r->end;
    measure(bp, left);
    measure(bp, right);
    left->leaf = right->leaf = false;
    return true;
}

static int new_node(builder *b)
{
    rs_bvh *bvh = b->bvh;
    if (bvh->n_nodes == b->cap_nodes) {
        const int cap = (b->cap_nodes * 2) + 16;
        bvh_node *grown = aligned_alloc(64, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return -1;
        }
        if (bvh->n_nodes > 0) memcpy(grown, bvh->nodes, (size_t)bvh->n_nodes * sizeof *grown);
        free(bvh->nodes);
        bvh->nodes = grown;
        b->cap_nodes = cap;
    }
    return bvh->n_nodes++;
}

static inline double max2(double a, double b) { return a > b ? a : b; }

/* Slot s of node gets r's box, padded as rs_pad_box pads (1e-9 of the box's largest
 * coordinate or extent; fmax's NaN care is not needed here), then rounded outward. */
static void set_box(bvh_node *node, int s, const range *r)
{
    const double lo[3] = {r->lo[0], r->lo[1], r->lo[2]}, hi[3] = {r->hi[0], r->hi[1], r->hi[2]};
    double scale = 0.0;
    for (int a = 0; a < 3; a++) scale = max2(scale, max2(max2(fabs(lo[a]), fabs(hi[a])), hi[a] - lo[a]));
    const double pad = 1e-9 * scale;
    for (int a = 0; a < 3; a++) {
        node->box[a][s] = down(lo[a] - pad);
        node->box[a + 3][s] = up(hi[a] + pad);
    }
}

static void clear_slots(bvh_node *node)
{
    for (int s = 0; s < BVH_WIDTH; s++) {
        for (int a = 0; a < 3; a++) {
            node->box[a][s] = INFINITY;
            node->box[a + 3][s] = -INFINITY;
        }
        node->child[s] = BVH_EMPTY;
        node->count[s] = 0;
    }
}

/* Builds the subtree over r and stores its reference in *child, *count; returns its
 * SAH cost (unnormalised). */
static double build_subtree(builder *b, range *r, int depth, uint32_t *child, uint32_t *count)
{
    range kids[BVH_WIDTH];
    int n_kids = 0;
    if (!r->leaf && depth < BVH_MAX_DEPTH && split(b, r, &kids[0], &kids[1])) n_kids = 2;
    if (n_kids == 0) {
        *child = (uint32_t)r->begin;
        *count = (uint32_t)(r->end - r->begin);
        b->bvh->n_leaves++;
        if (depth > b->bvh->depth) b->bvh->depth = depth;
        return BVH_COST_INTERSECT * (r->end - r->begin) * range_area(r);
    }
    /* Collapse: split the child with the largest surface again, up to four. */
    while (n_kids < BVH_WIDTH) {
        int pick = -1;
        double pick_area = -1.0;
        for (int k = 0; k < n_kids; k++) {
            if (kids[k].leaf || kids[k].end - kids[k].begin <= BVH_LEAF_MIN) continue;
            const double a = range_area(&kids[k]);
            if (a > pick_area) {
                pick = k;
                pick_area = a;
            }
        }
        if (pick < 0) break;
        range l, rr;
        if (!split(b, &kids[pick], &l, &rr)) {
            kids[pick].leaf = true;
            continue;
        }
        for (int k = n_kids; k > pick + 1; k--) kids[k] = kids[k - 1];
        kids[pick] = l;
        kids[pick + 1] = rr;
        n_kids++;
    }
    const int ni = new_node(b);
    if (ni < 0) return 0.0;
    bvh_node *node = &b->bvh->nodes[ni];
    clear_slots(node);
    for (int k = 0; k < n_kids; k++) set_box(node, k, &kids[k]);
    *child = (uint32_t)ni;
    *count = 0;
    double cost = BVH_COST_TRAVERSE * range_area(r);
    for (int k = 0; k < n_kids; k++) {
        /* Children are numbered depth first: recursion may move nodes, so store after. */
        uint32_t c, n;
        cost += build_subtree(b, &kids[k], depth + 1, &c, &n);
        if (b->oom) return 0.0;
        b->bvh->nodes[ni].child[k] = c;
        b->bvh->nodes[ni].count[k] = n;
    }
    return cost;
}


rs_bvh *rs_bvh_build(const rs_scene *scene, rs_error *err)
{
    rs_bvh *bvh = calloc(1, sizeof *bvh);
    builder b = {bvh, NULL, 0, false};
    const size_t n = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    if (bvh != NULL) {
        b.bp = aligned_alloc(16, n * sizeof *b.bp);
        /* About one node per three leaves of two: grown by new_node when short. */
        b.cap_nodes = (int)(n / 4) + 16;
        bvh->nodes = aligned_alloc(64, (size_t)b.cap_nodes * sizeof *bvh->nodes);
        bvh->prims = malloc(n * sizeof *bvh->prims);
        bvh->tri_of = malloc(n * sizeof *bvh->tri_of);
        bvh->unbounded = malloc(n * sizeof *bvh->unbounded);
    }
    if (bvh == NULL || b.bp == NULL || bvh->prims == NULL || bvh->unbounded == NULL || bvh->nodes == NULL ||
        bvh->tri_of == NULL)
        goto oom;
    clear_slots(&bvh->top);
    int bounded = 0;
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 lo, hi;
        const rs_prim p = scene->prims[k];
        if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
            /* The triangle's box without fmin's NaN care: its corners are finite. */
            const rs_tri *t = &scene->tris[rs_prim_index(p)];
            const rs_vec3 A = scene->vertices[t->v[0]], B = scene->vertices[t->v[1]], C = scene->vertices[t->v[2]];
            lo.x = A.x < B.x ? A.x : B.x; lo.x = C.x < lo.x ? C.x : lo.x;
            lo.y = A.y < B.y ? A.y : B.y; lo.y = C.y < lo.y ? C.y : lo.y;
            lo.z = A.z < B.z ? A.z : B.z; lo.z = C.z < lo.z ? C.z : lo.z;
            hi.x = A.x > B.x ? A.x : B.x; hi.x = C.x > hi.x ? C.x : hi.x;
            hi.y = A.y > B.y ? A.y : B.y; hi.y = C.y > hi.y ? C.y : hi.y;
            hi.z = A.z > B.z ? A.z : B.z; hi.z = C.z > hi.z ? C.z : hi.z;
        } else {
            rs_prim_bounds(scene, k, &lo, &hi);
        }
        if (!rs_vfinite(lo) || !rs_vfinite(hi)) {
            bvh->unbounded[bvh->n_unbounded++] = k;
            continue;
        }
        build_prim *q = &b.bp[bounded++];
        q->lo[0] = down(lo.x); q->lo[1] = down(lo.y); q->lo[2] = down(lo.z); q->lo[3] = 0.0f;
        q->hi[0] = up(hi.x);   q->hi[1] = up(hi.y);   q->hi[2] = up(hi.z);
        q->index = k;
    }
    bvh->n_prims = bounded;
    if (bounded > 0) {
        range root;
        memset(&root, 0, sizeof root);
        root.begin = 0;
        root.end = bounded;
        measure(b.bp, &root);
        const double cost = build_subtree(&b, &root, 0, &bvh->top.child[0], &bvh->top.count[0]);
        if (b.oom) goto oom;
        set_box(&bvh->top, 0, &root);
        bvh->sah_cost = cost / range_area(&root);
        bvh->tame = true;
        for (int s = 0; s < 6; s++) bvh->tame = bvh->tame && fabsf(bvh->top.box[s][0]) <= RS_TAME;
        for (int k = 0; k < bounded; k++) {
            bvh->prims[k] = b.bp[k].index;
            bvh->tri_of[k] = rs_tri_of_tame(scene, b.bp[k].index);
        }
        /* Shrink the nodes to their number, so that the memory reported is the memory held. */
        if (bvh->n_nodes == 0) {
            free(bvh->nodes);
            bvh->nodes = NULL;
        } else if (bvh->n_nodes < b.cap_nodes) {
            bvh_node *fit = aligned_alloc(64, (size_t)bvh->n_nodes * sizeof *fit);
            if (fit != NULL) {
                memcpy(fit, bvh->nodes, (size_t)bvh->n_nodes * sizeof *fit);
                free(bvh->nodes);
                bvh->nodes = fit;
            }
        }
    }
    free(b.bp);
    return bvh;
oom:
    free(b.bp);
    rs_bvh_destroy(bvh);
    rs_error_set(err, 1, NULL, NULL, "out of memory building the BVH");
    return NULL;
}

void rs_bvh_destroy(rs_bvh *bvh)
{
    if (bvh == NULL) return;
    free(bvh->nodes);
    free(bvh->prims);
    free(bvh->tri_of);
    free(bvh->unbounded);
    free(bvh);
}

size_t rs_bvh_memory(const rs_bvh *bvh)
{
    return sizeof *bvh + ((size_t)bvh->n_nodes * sizeof *bvh->nodes) +
           ((size_t)bvh->n_prims * (sizeof *bvh->prims + sizeof *bvh->tri_of)) +
           ((size_t)bvh->n_unbounded * sizeof *bvh->unbounded);
}

void rs_bvh_describe(const rs_bvh *bvh, rs_step *out)
{
    rs_step_int(out, "nodes", bvh->n_nodes + bvh->n_leaves);
    rs_step_int(out, "leaves", bvh->n_leaves);
    rs_step_int(out, "depth", bvh->depth);
    rs_step_int(out, "width", BVH_WIDTH);
    rs_step_num(out, "sah_cost", bvh->sah_cost);
    rs_step_int(out, "unbounded", bvh->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_bvh_memory(bvh));
}

/* ------------------------------------------------------------ traversal */

/* The ray, prepared once for the slab tests: per axis the rows of the near and far
 * planes (by the sign of V, so no swaps), the origin rounded to float toward each
 * (so that (plane − o) can only shrink for the near plane and grow for the far
 * one), and 1/V scaled by 1 ∓ 8u (u = 2^-24) for each: the product then rounds
 * below the exact t_in and above the exact t_out, whatever its three roundings. */
typedef struct bvh_ray {
    ptrdiff_t near[3], far[3];   /* byte offsets in a node of the rows: a (lo) or a + 3 (hi) */
    bool wide;               /* the float test bounds this ray (else box4_double) */
    bool edges;              /* edges4 may be used on this ray */
#if RS_SSE
    __m128 o_near[3], o_far[3], inv_near[3], inv_far[3];
#else
    float o_near[3], o_far[3], inv_near[3], inv_far[3];
#endif
} bvh_ray;

/* Below (side 0) or above (side 1) x in float, without a branch: x moved by
 * 2^-22·|x| (and 2^-149) before the rounding to float, which moves it back by less. */
static inline void prepare_axis(bvh_ray *r, int a, double P0, double V)
{
    const double inv = 1.0 / V;
    const int negative = signbit(inv) ? 1 : 0;
    r->near[a] = (ptrdiff_t)sizeof(float[BVH_WIDTH]) * (a + (3 * negative));
    r->far[a] = (ptrdiff_t)sizeof(float[BVH_WIDTH]) * (a + 3 - (3 * negative));
    const double slack = (fabs(P0) * 0x1p-22) + 0x1p-149;
    const float side[2] = {(float)(P0 - slack), (float)(P0 + slack)};
    const float o_near = side[1 - negative], o_far = side[negative];
    const float inv_near = (float)(inv * (1.0 - 0x1p-21)), inv_far = (float)(inv * (1.0 + 0x1p-21));
#if RS_SSE
    r->o_near[a] = _mm_set1_ps(o_near);
    r->o_far[a] = _mm_set1_ps(o_far);
    r->inv_near[a] = _mm_set1_ps(inv_near);
    r->inv_far[a] = _mm_set1_ps(inv_far);
#else
    r->o_near[a] = o_near;
    r->o_far[a] = o_far;
    r->inv_near[a] = inv_near;
    r->inv_far[a] = inv_far;
#endif
}

static void prepare_ray(const rs_bvh *bvh, const rs_ray *ray, bvh_ray *r)
{
    /* Both float paths need a tame ray (rs_tame_point, rs_tame_dir): then every t of the
     * slab test is below 2^105 and every 1/V a normal float. */
#if RS_SSE
    /* tame_point and tame_dir, two components at a time. */
    const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
    const __m128d p01 = _mm_andnot_pd(sign, _mm_loadu_pd(&ray->P0.x)), v01 = _mm_andnot_pd(sign, _mm_loadu_pd(&ray->V.x));
    const __m128d p2v2 = _mm_andnot_pd(sign, _mm_set_pd(ray->V.z, ray->P0.z));
    const __m128d plo = _mm_set1_pd(0x1p-60), phi = _mm_set1_pd(RS_TAME), vlo = _mm_set1_pd(0x1p-64),
                  vhi = _mm_set1_pd(0x1p20);
    const __m128d okp = _mm_or_pd(_mm_cmpeq_pd(p01, zero), _mm_and_pd(_mm_cmpge_pd(p01, plo), _mm_cmplt_pd(p01, phi)));
    const __m128d okv = _mm_or_pd(_mm_cmpeq_pd(v01, zero), _mm_and_pd(_mm_cmpge_pd(v01, vlo), _mm_cmplt_pd(v01, vhi)));
    const __m128d ok2 = _mm_or_pd(_mm_cmpeq_pd(p2v2, zero), _mm_and_pd(_mm_cmpge_pd(p2v2, _mm_set_pd(0x1p-64, 0x1p-60)),
                                                                       _mm_cmplt_pd(p2v2, _mm_set_pd(0x1p20, RS_TAME))));
    const bool tame = _mm_movemask_pd(_mm_and_pd(_mm_and_pd(okp, okv), ok2)) == 3;
#else
    const bool tame = rs_tame_ray(ray);
#endif
    prepare_axis(r, 0, ray->P0.x, ray->V.x);
    prepare_axis(r, 1, ray->P0.y, ray->V.y);
    prepare_axis(r, 2, ray->P0.z, ray->V.z);
    r->wide = tame && bvh->tame;
    r->edges = tame;
}

static inline const float *row(const bvh_node *node, ptrdiff_t offset)
{
    return (const float *)(const void *)((const char *)node->box + offset);
}

/* The slab test of the ray against the four boxes of a node: bit s of the result is
 * set when the ray meets box s with t_in ≤ t_out, t_in ≥ 0 and t_in ≤ t_max; t0[s]
 * and t1[s] receive t_in and t_out, below and above the exact values. Why: with the
 * origin on the safe side of P0, (plane − o)/V is already on the safe side of the
 * exact t; the subtraction, 1/V in float and the product round by (1 + δ),
 * |δ| ≤ 1.0001u each, and (1 + 1.0001u)³·(1 − 8u) < 1 < (1 − 1.0001u)³·(1 + 8u). A
 * negative t_in only meets the clamp at 0, a negative exact t_out is a miss either
 * way, and tame rays keep every t below 2^105, so nothing overflows. A NaN from
 * 0·∞ (a ray in a slab's plane, parallel to it) leaves the interval as it was: max
 * and min return their second operand on NaN. */
static inline unsigned box4(const bvh_node *node, const bvh_ray *r, float t_max, float *t0, float *t1)
{
#if RS_SSE
    const __m128 nx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->near[0])), r->o_near[0]), r->inv_near[0]);
    const __m128 ny = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->near[1])), r->o_near[1]), r->inv_near[1]);
    const __m128 nz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->near[2])), r->o_near[2]), r->inv_near[2]);
    const __m128 fx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->far[0])), r->o_far[0]), r->inv_far[0]);
    const __m128 fy = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->far[1])), r->o_far[1]), r->inv_far[1]);
    const __m128 fz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(row(node, r->far[2])), r->o_far[2]), r->inv_far[2]);
    const __m128 tn = _mm_max_ps(nz, _mm_max_ps(ny, _mm_max_ps(nx, _mm_setzero_ps())));
    const __m128 tf = _mm_min_ps(fz, _mm_min_ps(fy, _mm_min_ps(fx, _mm_set1_ps(t_max))));
    _mm_storeu_ps(t0, tn);
    _mm_storeu_ps(t1, tf);
    return (unsigned)_mm_movemask_ps(_mm_cmple_ps(tn, tf));
#else
    unsigned mask = 0;
    for (int s = 0; s < BVH_WIDTH; s++) {
        float tn = 0.0f, tf = t_max;
        for (int a = 0; a < 3; a++) {
            const float n = (row(node, r->near[a])[s] - r->o_near[a]) * r->inv_near[a];
            const float f = (row(node, r->far[a])[s] - r->o_far[a]) * r->inv_far[a];
            tn = n > tn ? n : tn;
            tf = f < tf ? f : tf;
        }
        t0[s] = tn;
        t1[s] = tf;
        if (tn <= tf) mask |= 1u << s;
    }
    return mask;
#endif
}

/* The same test in double, for rays the float test cannot bound (the roundings of
 * (plane − P0)·(1/V), three, are covered by 1 ∓ 2^-50); the results are rounded
 * outward to float. */
static unsigned box4_double(const bvh_node *node, const rs_ray *ray, float t_max, float *t0, float *t1)
{
    const double P0[3] = {ray->P0.x, ray->P0.y, ray->P0.z};
    const double inv[3] = {1.0 / ray->V.x, 1.0 / ray->V.y, 1.0 / ray->V.z};
    unsigned mask = 0;
    for (int s = 0; s < BVH_WIDTH; s++) {
        double tn = 0.0, tf = t_max;
        for (int a = 0; a < 3; a++) {
            const bool negative = signbit(inv[a]);
            const double n = ((double)node->box[negative ? a + 3 : a][s] - P0[a]) * inv[a];
            const double f = ((double)node->box[negative ? a : a + 3][s] - P0[a]) * inv[a];
            tn = n > tn ? n : tn;
            tf = f < tf ? f : tf;
        }
        tn *= 1.0 - 0x1p-50;
        tf *= 1.0 + 0x1p-50;
        t0[s] = down(tn);
        t1[s] = up(tf);
        if (tn <= tf) mask |= 1u << s;
    }
    return mask;
}


/* Where the search stops looking: a box entered beyond min_t·(1 + 1e-12) (see
 * rs_beyond_min_t), in float above it (moved up by 2^-22 of itself first). */
static inline float prune_bound(double min_t)
{
    const double x = min_t * (1.0 + 1e-12);
    return (float)(x + ((x * 0x1p-22) + 0x1p-149));
}

typedef struct stack_entry {
    uint32_t child, count;   /* as in bvh_node */
    float t_in;              /* lower bound of the entry */
} stack_entry;

/* What the trace reports of an entry (written only when tracing). */
typedef struct trace_entry {
    long id;
    int depth;
    float t_out;
    float lo[3], hi[3];
} trace_entry;

static long node_id(const rs_bvh *bvh, uint32_t child, uint32_t count)
{
    return count > 0 ? (long)bvh->n_nodes + (long)child : (long)child;
}

static RS_COLD void fill_trace_entry(const rs_bvh *bvh, const bvh_node *parent, int s, int depth, float t_out,
                                     trace_entry *te)
{
    te->id = node_id(bvh, parent->child[s], parent->count[s]);
    te->depth = depth;
    te->t_out = t_out;
    for (int a = 0; a < 3; a++) {
        te->lo[a] = parent->box[a][s];
        te->hi[a] = parent->box[a + 3][s];
    }
}

static RS_COLD rs_step *record_node(rs_trace *tr, const stack_entry *e, const trace_entry *te, double min_t,
                                    bool pruned)
{
    rs_step *s = pruned ? rs_trace_step(tr, "bvh.node") : rs_trace_open(tr, "bvh.node");
    rs_step_int(s, "node", te->id);
    rs_step_int(s, "depth", te->depth);
    rs_step_vec(s, "min", rs_v3(te->lo[0], te->lo[1], te->lo[2]));
    rs_step_vec(s, "max", rs_v3(te->hi[0], te->hi[1], te->hi[2]));
    rs_step_num(s, "t_entry", e->t_in);
    rs_step_num(s, "t_exit", te->t_out);
    rs_step_num(s, "min_t", min_t);
    rs_step_bool(s, "pruned", pruned);
    rs_step_bool(s, "leaf", e->count > 0);
    return s;
}

static RS_COLD void record_leaf(rs_step *s, const rs_bvh *bvh, const stack_entry *e)
{
    long ids[64];
    const int n = (int)(e->count < 64 ? e->count : 64);
    for (int k = 0; k < n; k++) ids[k] = bvh->prims[e->child + (uint32_t)k];
    rs_step_ints(s, "prims", ids, n);
}

static RS_COLD void record_child(rs_step *s, long id, bool hit, double t_in, double t_out)
{
    rs_step *c = rs_step_push(s, "children");
    rs_step_int(c, "node", id);
    rs_step_bool(c, "hit", hit);
    if (hit) {
        rs_step_num(c, "t_entry", t_in);
        rs_step_num(c, "t_exit", t_out);
    } else {
        rs_step_null(c, "t_entry");
        rs_step_null(c, "t_exit");
    }
}

/* Children in visit order: those hit, nearest entry first (the lower slot on a tie);
 * returns how many were hit. */
static inline int order_children(unsigned mask, const float *t0, int *order)
{
    int n = 0;
    for (int s = 0; s < BVH_WIDTH; s++) {
        if (!(mask & (1u << s))) continue;
        int k = n++;
        while (k > 0 && t0[order[k - 1]] > t0[s]) {
            order[k] = order[k - 1];
            k--;
        }
        order[k] = s;
    }
    return n;
}

static RS_COLD void record_children(rs_step *s, const rs_bvh *bvh, const bvh_node *node, unsigned mask,
                                    const int *order, int n_hit, const float *t0, const float *t1)
{
    for (int k = 0; k < n_hit; k++)
        record_child(s, node_id(bvh, node->child[order[k]], node->count[order[k]]), true, t0[order[k]],
                     t1[order[k]]);
    for (int c = 0; c < BVH_WIDTH; c++)
        if (!(mask & (1u << c)) && node->child[c] != BVH_EMPTY)
            record_child(s, node_id(bvh, node->child[c], node->count[c]), false, 0.0, 0.0);
}

RS_TWIN bool bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bvh *bvh = accel->bvh;
    /* Unbounded primitives first: a floor found early prunes more of the tree. */
    for (int k = 0; k < bvh->n_unbounded; k++) rs_accel_try_prim(scene, bvh->unbounded[k], ray, m, hit, stats, tr);
    if (bvh->n_prims == 0) return hit->prim >= 0;
    bvh_ray r;
    prepare_ray(bvh, ray, &r);
    rs_tri4_ray q;
    rs_tri4_begin(&q, ray, m, r.edges);
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    float prune_t = prune_bound(hit->t);
    /* Untraced, a child entered beyond min_t is dropped by the box test itself; the
     * trace shows it reached, then pruned, as the lecture does. */
    float cull_t = RS_TRACING(tr) ? INFINITY : prune_t;
    stack_entry stack[BVH_STACK];
    trace_entry tstack[BVH_STACK], tcur;
    int top = 0;
    float t0[BVH_WIDTH], t1[BVH_WIDTH];
    const unsigned root = r.wide ? box4(&bvh->top, &r, cull_t, t0, t1) : box4_double(&bvh->top, ray, cull_t, t0, t1);
    if (!(root & 1u)) {
        if (RS_TRACING(tr)) {
            rs_step *s = rs_trace_step(tr, "bvh.node");
            rs_step_int(s, "node", 0);
            rs_step_bool(s, "hit", false);
        }
        return hit->prim >= 0;
    }
    /* The node reached: the root, then the nearest child of each node, then the
     * stack's top; the stack holds the farther children, nearest on top. */
    stack_entry cur = {bvh->top.child[0], bvh->top.count[0], t0[0]};
    if (RS_TRACING(tr)) fill_trace_entry(bvh, &bvh->top, 0, 0, t1[0], &tcur);
    for (;;) {
        /* Entered beyond the closest hit found so far: nothing inside can be closer. */
        const bool pruned = cur.t_in > prune_t;
        rs_step *s = NULL;
        if (RS_TRACING(tr)) s = record_node(tr, &cur, &tcur, hit->t, pruned);
        if (!pruned) {
            count.node_visits++;
            if (cur.count > 0) {
                if (RS_TRACING(tr)) record_leaf(s, bvh, &cur);
                const bool found =
                    rs_tri4_leaf(scene, &q, bvh->prims + cur.child, bvh->tri_of + cur.child, cur.count, ray, m, hit,
                                 &count, tr);
                if (found) {
                    prune_t = prune_bound(hit->t);
                    if (!RS_TRACING(tr)) cull_t = prune_t;
                }
            } else {
                const bvh_node *node = &bvh->nodes[cur.child];
                const unsigned mask = __builtin_expect(r.wide, 1) ? box4(node, &r, cull_t, t0, t1)
                                                                  : box4_double(node, ray, cull_t, t0, t1);
                if (mask != 0) {
                    int order[BVH_WIDTH];
                    int n_hit;
                    if ((mask & (mask - 1)) == 0) {
                        order[0] = __builtin_ctz(mask);
                        n_hit = 1;
                    } else if (((mask & (mask - 1)) & ((mask & (mask - 1)) - 1)) == 0) {   /* two */
                        const int a = __builtin_ctz(mask), c = 31 - __builtin_clz(mask);
                        const bool swap = t0[c] < t0[a];
                        order[0] = swap ? c : a;
                        order[1] = swap ? a : c;
                        n_hit = 2;
                    } else {
                        n_hit = order_children(mask, t0, order);
                    }
                    const int depth = RS_TRACING(tr) ? tcur.depth + 1 : 0;
                    if (RS_TRACING(tr)) record_children(s, bvh, node, mask, order, n_hit, t0, t1);
                    /* The nearer is visited first: the others pushed, farthest first. */
                    for (int k = n_hit - 1; k > 0; k--) {
                        const int c = order[k];
                        if (RS_TRACING(tr)) fill_trace_entry(bvh, node, c, depth, t1[c], &tstack[top]);
                        stack[top++] = (stack_entry){node->child[c], node->count[c], t0[c]};
                    }
                    const int c = order[0];
                    if (RS_TRACING(tr)) {
                        rs_trace_close(tr);
                        fill_trace_entry(bvh, node, c, depth, t1[c], &tcur);
                    }
                    cur = (stack_entry){node->child[c], node->count[c], t0[c]};
                    continue;
                }
                if (RS_TRACING(tr)) record_children(s, bvh, node, mask, NULL, 0, t0, t1);
            }
            if (RS_TRACING(tr)) rs_trace_close(tr);
        }
        if (top == 0) break;
        cur = stack[--top];
        if (RS_TRACING(tr)) tcur = tstack[top];
    }
    rs_tri4_end(scene, &q, ray, hit);
    rs_stats_add(stats, &count);
    return hit->prim >= 0;
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    return bvh_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                      rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return bvh_intersect(accel, ray, m, hit, stats, NULL);
}

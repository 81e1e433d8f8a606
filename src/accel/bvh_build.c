/* bvh_build.c: building the BVH top-down by binned SAH, four children per node (the
 * layout is in bvh_int.h, the traversal in bvh.c).
 * Lesson 15: boxes inside boxes, the surface area heuristic.
 *
 * A node's range is split in two by binned SAH, then the child with the largest
 * surface is split again, until four children or none worth splitting (the binary
 * SAH tree, collapsed as it is built). Boxes are conservative: primitive bounds are
 * rounded outward to float, and every child box is padded as rs_pad_box pads and
 * rounded outward again. */
#include "bvh_int.h"
#include "tri4.h"

#include <stdlib.h>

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

/* The bins of the three axes: each bin's primitive count and the box of its
 * primitives. */
typedef struct bvh_bins {
    int count[3][BVH_BINS];
    v4 blo[3][BVH_BINS], bhi[3][BVH_BINS];
} bvh_bins;

/* The cheapest plane found so far: after bin `split` of `axis` (−1: none), with the
 * boxes of the two sides. */
typedef struct bvh_plane {
    int axis, split;
    double cost;
    v4 llo, lhi, rlo, rhi;
} bvh_plane;

/* One pass over r's primitives fills the bins of all three axes. */
static void fill_bins(const build_prim *bp, const range *r, int n_bins, v4 cmin, v4 scale, v4 last,
                      bvh_bins *bins)
{
    memset(bins->count, 0, sizeof bins->count);
    for (int a = 0; a < 3; a++)
        for (int i = 0; i < n_bins; i++) {
            bins->blo[a][i] = v4_set1(INFINITY);
            bins->bhi[a][i] = v4_set1(-INFINITY);
        }
    for (int k = r->begin; k < r->end; k++) {
        _Alignas(16) int32_t bin[4];
        bins_of(&bp[k], cmin, scale, last, bin);
        const v4 plo = prim_lo(&bp[k]), phi = prim_hi(&bp[k]);
        for (int a = 0; a < 3; a++) {
            bins->count[a][bin[a]]++;
            bins->blo[a][bin[a]] = v4_min(bins->blo[a][bin[a]], plo);
            bins->bhi[a][bin[a]] = v4_max(bins->bhi[a][bin[a]], phi);
        }
    }
}

/* The SAH cost n_L·A_L + n_R·A_R of each plane between two bins of axis a; keeps in
 * *best the first that is cheaper than it. Sweeps from the right for each suffix's
 * box and count, then from the left. */
static void sweep_axis(const bvh_bins *bins, int a, int n_bins, bvh_plane *best)
{
    v4 rlo[BVH_BINS], rhi[BVH_BINS];
    float right_area[BVH_BINS];
    int right_count[BVH_BINS];
    v4 lo = v4_set1(INFINITY), hi = v4_set1(-INFINITY);
    int rc = 0;
    for (int i = n_bins - 1; i > 0; i--) {
        rc += bins->count[a][i];
        lo = v4_min(lo, bins->blo[a][i]);
        hi = v4_max(hi, bins->bhi[a][i]);
        rlo[i] = lo;
        rhi[i] = hi;
        right_count[i] = rc;
        right_area[i] = rc > 0 ? area4(lo, hi) : 0.0f;
    }
    lo = v4_set1(INFINITY);
    hi = v4_set1(-INFINITY);
    int lc = 0;
    for (int i = 0; i < n_bins - 1; i++) {
        lc += bins->count[a][i];
        lo = v4_min(lo, bins->blo[a][i]);
        hi = v4_max(hi, bins->bhi[a][i]);
        if (lc == 0 || right_count[i + 1] == 0) continue;
        const double cost = ((double)lc * area4(lo, hi)) + ((double)right_count[i + 1] * right_area[i + 1]);
        if (cost < best->cost) {
            *best = (bvh_plane){a, i, cost, lo, hi, rlo[i + 1], rhi[i + 1]};
        }
    }
}

/* Partitions r's primitives: bins 0..p->split of p->axis to the left, the rest to
 * the right, measuring the centroids of each side on the way. Returns the first
 * slot of the right side. */
static int partition(build_prim *bp, const range *r, const bvh_plane *p, v4 cmin, v4 scale, v4 last,
                     range *left, range *right)
{
    const int a = p->axis;
    v4 lclo = v4_set1(INFINITY), lchi = v4_set1(-INFINITY), rclo = lclo, rchi = lchi;
    int i = r->begin, j = r->end - 1;
    while (i <= j) {
        _Alignas(16) int32_t bin[4];
        bins_of(&bp[i], cmin, scale, last, bin);
        const v4 c = v4_add(prim_lo(&bp[i]), prim_hi(&bp[i]));
        if (bin[a] <= p->split) {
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
    v4_store(left->clo, lclo);
    v4_store(left->chi, lchi);
    v4_store(right->clo, rclo);
    v4_store(right->chi, rchi);
    return i;
}

/* The two halves [begin, mid) and [mid, end) of r, not known to be leaves. */
static void set_halves(const range *r, int mid, range *left, range *right)
{
    left->begin = r->begin;
    left->end = mid;
    right->begin = mid;
    right->end = r->end;
    left->leaf = right->leaf = false;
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
    bvh_plane best = {-1, 0, INFINITY, cmin, cmin, cmin, cmin};
    if (any) {
        bvh_bins bins;
        fill_bins(bp, r, n_bins, cmin, scale, last, &bins);
        for (int a = 0; a < 3; a++)
            if (live[a]) sweep_axis(&bins, a, n_bins, &best);
    }
    int mid;
    if (best.axis < 0) {
        /* All centroids coincide: split by position in the list when too many. */
        if (n <= BVH_LEAF_MAX) return false;
        mid = r->begin + (n / 2);
    } else {
        const double split_cost = (BVH_COST_TRAVERSE * range_area(r)) + (BVH_COST_INTERSECT * best.cost);
        if (split_cost >= leaf_cost && n <= BVH_LEAF_MAX) return false;
        mid = partition(bp, r, &best, cmin, scale, last, left, right);
        if (mid > r->begin && mid < r->end) {
            set_halves(r, mid, left, right);
            v4_store(left->lo, best.llo);
            v4_store(left->hi, best.lhi);
            v4_store(right->lo, best.rlo);
            v4_store(right->hi, best.rhi);
            return true;
        }
        mid = r->begin + (n / 2);
    }
    set_halves(r, mid, left, right);
    measure(bp, left);
    measure(bp, right);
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
        node->box[a][s] = bvh_down(lo[a] - pad);
        node->box[a + 3][s] = bvh_up(hi[a] + pad);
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
        q->lo[0] = bvh_down(lo.x); q->lo[1] = bvh_down(lo.y); q->lo[2] = bvh_down(lo.z); q->lo[3] = 0.0f;
        q->hi[0] = bvh_up(hi.x);   q->hi[1] = bvh_up(hi.y);   q->hi[2] = bvh_up(hi.z);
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

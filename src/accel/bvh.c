/* bvh.c: a bounding volume hierarchy over primitives, built with binned SAH.
 * Lesson 15: boxes inside boxes; a ray visits the nearer child first and skips any
 * node it enters beyond min_t. */
#include "accel_int.h"

#include <stdlib.h>
#include <string.h>

#define BVH_BINS 12
#define BVH_MAX_DEPTH 60      /* deeper subtrees become leaves: the traversal stack is fixed */
#define BVH_STACK (BVH_MAX_DEPTH + 2)
#define BVH_LEAF_MAX 8        /* SAH may stop splitting at this many primitives or fewer */
#define BVH_COST_TRAVERSE 1.0
#define BVH_COST_INTERSECT 1.5

/* 32 bytes: bounds in float, rounded outward from padded double bounds. */
typedef struct bvh_node {
    float lo[3];
    uint32_t first;     /* leaf: first slot in bvh->prims; interior: index of the left child (right = left + 1) */
    float hi[3];
    uint32_t count;     /* leaf: number of primitives (> 0); interior: 0 */
} bvh_node;

struct rs_bvh {
    bvh_node *nodes;
    int n_nodes, n_leaves, depth;
    int32_t *prims;         /* primitive indices, leaf by leaf */
    int n_prims;
    int32_t *unbounded;     /* primitives without bounds (planes): tested for every ray */
    int n_unbounded;
    double sah_cost;        /* the tree's SAH cost, relative to the root's area */
};

typedef struct build_prim {
    rs_vec3 lo, hi, c;      /* bounds and centroid */
    int32_t index;
} build_prim;

typedef struct builder {
    rs_bvh *bvh;
    build_prim *bp;
    int cap_nodes;
    bool oom;
} builder;

static float down(double x)
{
    float f = (float)x;
    return ((double)f > x) ? nextafterf(f, -INFINITY) : f;
}

static float up(double x)
{
    float f = (float)x;
    return ((double)f < x) ? nextafterf(f, INFINITY) : f;
}

static double area(rs_vec3 lo, rs_vec3 hi)
{
    const rs_vec3 e = rs_sub(hi, lo);
    return 2.0 * ((e.x * e.y) + (e.y * e.z) + (e.z * e.x));
}

static int new_nodes(builder *b, int n)
{
    if (b->bvh->n_nodes + n > b->cap_nodes) {
        int cap = b->cap_nodes * 2 + n;
        bvh_node *grown = realloc(b->bvh->nodes, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return -1;
        }
        b->bvh->nodes = grown;
        b->cap_nodes = cap;
    }
    const int first = b->bvh->n_nodes;
    b->bvh->n_nodes += n;
    return first;
}

static void set_bounds(bvh_node *node, rs_vec3 lo, rs_vec3 hi)
{
    rs_pad_box(&lo, &hi);
    node->lo[0] = down(lo.x); node->lo[1] = down(lo.y); node->lo[2] = down(lo.z);
    node->hi[0] = up(hi.x);   node->hi[1] = up(hi.y);   node->hi[2] = up(hi.z);
}

static void make_leaf(builder *b, int ni, int begin, int end, rs_vec3 lo, rs_vec3 hi, int depth)
{
    bvh_node *node = &b->bvh->nodes[ni];
    set_bounds(node, lo, hi);
    node->first = (uint32_t)begin;
    node->count = (uint32_t)(end - begin);
    b->bvh->n_leaves++;
    if (depth > b->bvh->depth) b->bvh->depth = depth;
}

/* Builds node ni over bp[begin, end); returns its SAH cost (unnormalised). */
static double build_node(builder *b, int ni, int begin, int end, int depth)
{
    build_prim *bp = b->bp;
    rs_vec3 lo = rs_v3(INFINITY, INFINITY, INFINITY), hi = rs_neg(lo), clo = lo, chi = hi;
    for (int k = begin; k < end; k++) {
        lo = rs_vmin(lo, bp[k].lo);
        hi = rs_vmax(hi, bp[k].hi);
        clo = rs_vmin(clo, bp[k].c);
        chi = rs_vmax(chi, bp[k].c);
    }
    const int n = end - begin;
    const double leaf_cost = BVH_COST_INTERSECT * n * area(lo, hi);
    if (n <= 2 || depth >= BVH_MAX_DEPTH) {
        make_leaf(b, ni, begin, end, lo, hi, depth);
        return leaf_cost;
    }
    /* Binned SAH: for each axis, BVH_BINS bins of the centroids' extent; the best
     * of the BVH_BINS − 1 planes between them. */
    int best_axis = -1, best_split = 0;
    double best_cost = INFINITY;
    for (int axis = 0; axis < 3; axis++) {
        const double cmin = rs_vget(clo, axis), cext = rs_vget(chi, axis) - cmin;
        if (!(cext > 0.0)) continue;
        int count[BVH_BINS] = {0};
        rs_vec3 blo[BVH_BINS], bhi[BVH_BINS];
        for (int i = 0; i < BVH_BINS; i++) {
            blo[i] = rs_v3(INFINITY, INFINITY, INFINITY);
            bhi[i] = rs_neg(blo[i]);
        }
        const double scale = BVH_BINS / cext;
        for (int k = begin; k < end; k++) {
            int i = (int)((rs_vget(bp[k].c, axis) - cmin) * scale);
            if (i >= BVH_BINS) i = BVH_BINS - 1;
            count[i]++;
            blo[i] = rs_vmin(blo[i], bp[k].lo);
            bhi[i] = rs_vmax(bhi[i], bp[k].hi);
        }
        /* Sweep from the right to get each suffix's area and count. */
        double right_area[BVH_BINS];
        int right_count[BVH_BINS];
        rs_vec3 rlo = rs_v3(INFINITY, INFINITY, INFINITY), rhi = rs_neg(rlo);
        int rc = 0;
        for (int i = BVH_BINS - 1; i > 0; i--) {
            rc += count[i];
            if (count[i] > 0) {
                rlo = rs_vmin(rlo, blo[i]);
                rhi = rs_vmax(rhi, bhi[i]);
            }
            right_count[i] = rc;
            right_area[i] = rc > 0 ? area(rlo, rhi) : 0.0;
        }
        rs_vec3 llo = rs_v3(INFINITY, INFINITY, INFINITY), lhi = rs_neg(llo);
        int lc = 0;
        for (int i = 0; i < BVH_BINS - 1; i++) {
            lc += count[i];
            if (count[i] > 0) {
                llo = rs_vmin(llo, blo[i]);
                lhi = rs_vmax(lhi, bhi[i]);
            }
            if (lc == 0 || right_count[i + 1] == 0) continue;
            const double cost = (lc * area(llo, lhi)) + (right_count[i + 1] * right_area[i + 1]);
            if (cost < best_cost) {
                best_cost = cost;
                best_axis = axis;
                best_split = i;
            }
        }
    }
    int mid;
    if (best_axis < 0) {
        /* All centroids coincide: split by position in the list when too many. */
        if (n <= BVH_LEAF_MAX) {
            make_leaf(b, ni, begin, end, lo, hi, depth);
            return leaf_cost;
        }
        mid = begin + (n / 2);
    } else {
        const double split_cost = (BVH_COST_TRAVERSE * area(lo, hi)) + (BVH_COST_INTERSECT * best_cost);
        if (split_cost >= leaf_cost && n <= BVH_LEAF_MAX) {
            make_leaf(b, ni, begin, end, lo, hi, depth);
            return leaf_cost;
        }
        /* Partition: bins 0..best_split to the left. */
        const double cmin = rs_vget(clo, best_axis), scale = BVH_BINS / (rs_vget(chi, best_axis) - cmin);
        int i = begin, j = end - 1;
        while (i <= j) {
            int bin = (int)((rs_vget(bp[i].c, best_axis) - cmin) * scale);
            if (bin >= BVH_BINS) bin = BVH_BINS - 1;
            if (bin <= best_split) {
                i++;
            } else {
                const build_prim tmp = bp[i];
                bp[i] = bp[j];
                bp[j] = tmp;
                j--;
            }
        }
        mid = i;
        if (mid == begin || mid == end) mid = begin + (n / 2);
    }
    const int left = new_nodes(b, 2);
    if (left < 0) return 0.0;
    bvh_node *node = &b->bvh->nodes[ni];
    set_bounds(node, lo, hi);
    node->first = (uint32_t)left;
    node->count = 0;
    const double cost_l = build_node(b, left, begin, mid, depth + 1);
    const double cost_r = build_node(b, left + 1, mid, end, depth + 1);
    return (BVH_COST_TRAVERSE * area(lo, hi)) + cost_l + cost_r;
}

rs_bvh *rs_bvh_build(const rs_scene *scene, rs_error *err)
{
    rs_bvh *bvh = calloc(1, sizeof *bvh);
    builder b = {bvh, NULL, 0, false};
    const size_t n = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    if (bvh != NULL) {
        b.bp = malloc(n * sizeof *b.bp);
        bvh->prims = malloc(n * sizeof *bvh->prims);
        bvh->unbounded = malloc(n * sizeof *bvh->unbounded);
    }
    if (bvh == NULL || b.bp == NULL || bvh->prims == NULL || bvh->unbounded == NULL) goto oom;
    int bounded = 0;
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 lo, hi;
        rs_prim_bounds(scene, k, &lo, &hi);
        if (!rs_vfinite(lo) || !rs_vfinite(hi)) {
            bvh->unbounded[bvh->n_unbounded++] = k;
            continue;
        }
        b.bp[bounded].lo = lo;
        b.bp[bounded].hi = hi;
        b.bp[bounded].c = rs_scale(rs_add(lo, hi), 0.5);
        b.bp[bounded].index = k;
        bounded++;
    }
    bvh->n_prims = bounded;
    if (bounded > 0) {
        b.cap_nodes = 2 * bounded;
        bvh->nodes = malloc((size_t)b.cap_nodes * sizeof *bvh->nodes);
        if (bvh->nodes == NULL) goto oom;
        new_nodes(&b, 1);
        const double cost = build_node(&b, 0, 0, bounded, 0);
        if (b.oom) goto oom;
        rs_vec3 lo = rs_v3(bvh->nodes[0].lo[0], bvh->nodes[0].lo[1], bvh->nodes[0].lo[2]);
        rs_vec3 hi = rs_v3(bvh->nodes[0].hi[0], bvh->nodes[0].hi[1], bvh->nodes[0].hi[2]);
        bvh->sah_cost = cost / area(lo, hi);
        for (int k = 0; k < bounded; k++) bvh->prims[k] = b.bp[k].index;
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
    free(bvh->unbounded);
    free(bvh);
}

size_t rs_bvh_memory(const rs_bvh *bvh)
{
    return sizeof *bvh + ((size_t)bvh->n_nodes * sizeof *bvh->nodes) + ((size_t)bvh->n_prims * sizeof *bvh->prims) +
           ((size_t)bvh->n_unbounded * sizeof *bvh->unbounded);
}

void rs_bvh_describe(const rs_bvh *bvh, rs_step *out)
{
    rs_step_int(out, "nodes", bvh->n_nodes);
    rs_step_int(out, "leaves", bvh->n_leaves);
    rs_step_int(out, "depth", bvh->depth);
    rs_step_num(out, "sah_cost", bvh->sah_cost);
    rs_step_int(out, "unbounded", bvh->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_bvh_memory(bvh));
}

static rs_vec3 node_lo(const bvh_node *n) { return rs_v3(n->lo[0], n->lo[1], n->lo[2]); }
static rs_vec3 node_hi(const bvh_node *n) { return rs_v3(n->hi[0], n->hi[1], n->hi[2]); }

typedef struct stack_entry {
    uint32_t node;
    int depth;
    double t_in, t_out;
} stack_entry;

static RS_COLD rs_step *record_node(rs_trace *tr, const bvh_node *node, const stack_entry *e, double min_t,
                                    bool pruned)
{
    rs_step *s = pruned ? rs_trace_step(tr, "bvh.node") : rs_trace_open(tr, "bvh.node");
    rs_step_int(s, "node", e->node);
    rs_step_int(s, "depth", e->depth);
    rs_step_vec(s, "min", node_lo(node));
    rs_step_vec(s, "max", node_hi(node));
    rs_step_num(s, "t_entry", e->t_in);
    rs_step_num(s, "t_exit", e->t_out);
    rs_step_num(s, "min_t", min_t);
    rs_step_bool(s, "pruned", pruned);
    rs_step_bool(s, "leaf", node->count > 0);
    return s;
}

static RS_COLD void record_child(rs_step *s, uint32_t child, bool hit, double t_in, double t_out)
{
    rs_step *c = rs_step_push(s, "children");
    rs_step_int(c, "node", child);
    rs_step_bool(c, "hit", hit);
    if (hit) {
        rs_step_num(c, "t_entry", t_in);
        rs_step_num(c, "t_exit", t_out);
    } else {
        rs_step_null(c, "t_entry");
        rs_step_null(c, "t_exit");
    }
}

RS_TWIN bool bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bvh *bvh = accel->bvh;
    /* Unbounded primitives first: a floor found early prunes more of the tree. */
    for (int k = 0; k < bvh->n_unbounded; k++) rs_accel_try_prim(scene, bvh->unbounded[k], ray, m, hit, stats, tr);
    if (bvh->n_prims == 0) return hit->prim >= 0;
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    stack_entry stack[BVH_STACK];
    int top = 0;
    double t_in, t_out;
    if (rs_ray_box(ray->P0, inv, node_lo(&bvh->nodes[0]), node_hi(&bvh->nodes[0]), &t_in, &t_out)) {
        stack[top].node = 0;
        stack[top].depth = 0;
        stack[top].t_in = t_in;
        stack[top].t_out = t_out;
        top++;
    } else if (RS_TRACING(tr)) {
        rs_step *s = rs_trace_step(tr, "bvh.node");
        rs_step_int(s, "node", 0);
        rs_step_bool(s, "hit", false);
    }
    while (top > 0) {
        const stack_entry e = stack[--top];
        const bvh_node *node = &bvh->nodes[e.node];
        /* Entered beyond the closest hit found so far: nothing inside can be closer. */
        const bool pruned = rs_beyond_min_t(e.t_in, hit->t);
        rs_step *s = NULL;
        const bool opened = RS_TRACING(tr) && !pruned;   /* the node's step nests its tests */
        if (RS_TRACING(tr)) s = record_node(tr, node, &e, hit->t, pruned);
        if (pruned) continue;
        if (stats != NULL) stats->node_visits++;
        if (node->count > 0) {
            if (s != NULL) {
                long ids[BVH_LEAF_MAX * 4];
                int n = (int)(node->count < BVH_LEAF_MAX * 4 ? node->count : BVH_LEAF_MAX * 4);
                for (int k = 0; k < n; k++) ids[k] = bvh->prims[node->first + (uint32_t)k];
                rs_step_ints(s, "prims", ids, n);
            }
            for (uint32_t k = 0; k < node->count; k++)
                rs_accel_try_prim(scene, bvh->prims[node->first + k], ray, m, hit, stats, tr);
        } else {
            /* Both children's boxes; the nearer is visited first (pushed last). */
            const uint32_t l = node->first, r = node->first + 1;
            double tl_in, tl_out, tr_in, tr_out;
            const bool hl = rs_ray_box(ray->P0, inv, node_lo(&bvh->nodes[l]), node_hi(&bvh->nodes[l]), &tl_in, &tl_out);
            const bool hr = rs_ray_box(ray->P0, inv, node_lo(&bvh->nodes[r]), node_hi(&bvh->nodes[r]), &tr_in, &tr_out);
            const bool right_first = hr && (!hl || tr_in < tl_in);
            if (s != NULL) {
                if (right_first) {
                    record_child(s, r, hr, tr_in, tr_out);
                    record_child(s, l, hl, tl_in, tl_out);
                } else {
                    record_child(s, l, hl, tl_in, tl_out);
                    record_child(s, r, hr, tr_in, tr_out);
                }
            }
            const stack_entry el = {l, e.depth + 1, tl_in, tl_out}, er = {r, e.depth + 1, tr_in, tr_out};
            if (right_first) {
                if (hl) stack[top++] = el;
                stack[top++] = er;
            } else {
                if (hr) stack[top++] = er;
                if (hl) stack[top++] = el;
            }
        }
        if (opened) rs_trace_close(tr);
    }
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

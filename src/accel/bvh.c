/* bvh.c: the BVH's traversal, description and trace records (the builder is
 * bvh_build.c, the layout bvh_int.h): a bounding volume hierarchy, four children
 * per node.
 * Lesson 15: boxes inside boxes; a ray visits the nearer child first and skips any
 * node it enters beyond min_t.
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
#include "bvh_int.h"
#include "tri4.h"

#include <stdlib.h>
#include <string.h>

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
        t0[s] = bvh_down(tn);
        t1[s] = bvh_up(tf);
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

/* The lecture's traversal as an iterator, one leaf per call:
 *     rs_bvh_walk w; rs_bvh_leaf leaf;
 *     if (bvh_walk_begin(&w, bvh, ray, hit->t, tr)) while (bvh_walk_next(&w, hit, &count, &leaf, tr)) { ... }
 * The nodes come in the lecture's order: the root, then the nearest child hit of each
 * node reached (its other children wait on a stack, nearest on top), then the stack's
 * top; a node entered beyond min_t is pruned. The walk lives on the caller's stack. */
typedef struct rs_bvh_walk {
    const rs_bvh *bvh;
    const rs_ray *ray;
    bvh_ray r;               /* the ray prepared for the slab tests */
    double min_t;            /* the closest hit when prune_t was computed */
    float prune_t;           /* nodes entered beyond this are pruned (prune_bound(min_t)) */
    float cull_t;            /* untraced, the box test drops them itself: prune_t; traced, ∞ */
    int top;                 /* entries in stack */
    stack_entry stack[BVH_STACK];   /* the nodes still to reach: the root, then farther children, nearest on top */
    trace_entry tcur, tstack[BVH_STACK];   /* traced: what the trace reports of the node reached and of stack */
} rs_bvh_walk;

/* A leaf reached: its primitives, to test against the ray. */
typedef struct rs_bvh_leaf {
    const int32_t *prims;    /* its slots in bvh->prims */
    const int32_t *tri_of;   /* and in bvh->tri_of */
    uint32_t count;
    rs_step *step;           /* traced: the open bvh.node step (the caller closes it); NULL otherwise */
} rs_bvh_leaf;

/* Starts the walk with the closest hit so far at min_t: false when the tree holds no
 * primitive, or the ray misses the root's box (traced, recorded as the root's
 * `bvh.node` with hit false). */
RS_TWIN bool bvh_walk_begin(rs_bvh_walk *w, const rs_bvh *bvh, const rs_ray *ray, double min_t, rs_trace *tr)
{
    if (bvh->n_prims == 0) return false;
    w->bvh = bvh;
    w->ray = ray;
    prepare_ray(bvh, ray, &w->r);
    w->min_t = min_t;
    w->prune_t = prune_bound(min_t);
    /* Untraced, a child entered beyond min_t is dropped by the box test itself; the
     * trace shows it reached, then pruned, as the lecture does. */
    w->cull_t = RS_TRACING(tr) ? INFINITY : w->prune_t;
    float t0[BVH_WIDTH], t1[BVH_WIDTH];
    const unsigned root = w->r.wide ? box4(&bvh->top, &w->r, w->cull_t, t0, t1)
                                    : box4_double(&bvh->top, ray, w->cull_t, t0, t1);
    if (!(root & 1u)) {
        if (RS_TRACING(tr)) {
            rs_step *s = rs_trace_step(tr, "bvh.node");
            rs_step_int(s, "node", 0);
            rs_step_bool(s, "hit", false);
        }
        return false;
    }
    w->stack[0] = (stack_entry){bvh->top.child[0], bvh->top.count[0], t0[0]};
    if (RS_TRACING(tr)) fill_trace_entry(bvh, &bvh->top, 0, 0, t1[0], &w->tstack[0]);
    w->top = 1;
    return true;
}

/* Interior node `node`, reached: its four boxes tested, the children hit ordered
 * nearest first, the farther ones pushed and the nearest made the next node to reach
 * (*cur). False when the ray hits none of them. */
RS_TWIN bool walk_children(rs_bvh_walk *w, const bvh_node *node, stack_entry *cur, int *top, rs_step *s,
                           rs_trace *tr)
{
    const rs_bvh *bvh = w->bvh;
    float t0[BVH_WIDTH], t1[BVH_WIDTH];
    const unsigned mask = __builtin_expect(w->r.wide, 1) ? box4(node, &w->r, w->cull_t, t0, t1)
                                                         : box4_double(node, w->ray, w->cull_t, t0, t1);
    if (mask == 0) {
        if (RS_TRACING(tr)) record_children(s, bvh, node, mask, NULL, 0, t0, t1);
        return false;
    }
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
    const int depth = RS_TRACING(tr) ? w->tcur.depth + 1 : 0;
    if (RS_TRACING(tr)) record_children(s, bvh, node, mask, order, n_hit, t0, t1);
    /* The nearer is visited first: the others pushed, farthest first. */
    for (int k = n_hit - 1; k > 0; k--) {
        const int c = order[k];
        if (RS_TRACING(tr)) fill_trace_entry(bvh, node, c, depth, t1[c], &w->tstack[*top]);
        w->stack[(*top)++] = (stack_entry){node->child[c], node->count[c], t0[c]};
    }
    const int c = order[0];
    if (RS_TRACING(tr)) fill_trace_entry(bvh, node, c, depth, t1[c], &w->tcur);
    *cur = (stack_entry){node->child[c], node->count[c], t0[c]};
    return true;
}

/* The next leaf to test, or false once every node reached is done. hit is the closest
 * hit so far (a leaf just tested may have moved it nearer); count receives the nodes
 * visited. Traced, each node reached is a `bvh.node` step: interior and pruned ones
 * are recorded and closed here, the leaf's is left open in leaf->step. */
RS_TWIN bool bvh_walk_next(rs_bvh_walk *w, const rs_hit *hit, rs_stats *count, rs_bvh_leaf *leaf, rs_trace *tr)
{
    if (hit->t < w->min_t) {
        w->min_t = hit->t;
        w->prune_t = prune_bound(hit->t);
        if (!RS_TRACING(tr)) w->cull_t = w->prune_t;
    }
    /* The stack's height in a local (a register) while the walk runs, back in w at
     * the leaf. */
    int top = w->top;
    while (top > 0) {
        stack_entry cur = w->stack[--top];
        if (RS_TRACING(tr)) w->tcur = w->tstack[top];
        /* From cur down its nearest children, without the stack. */
        bool onward = true;
        while (onward) {
            /* Entered beyond the closest hit found so far: nothing inside can be closer. */
            const bool pruned = cur.t_in > w->prune_t;
            rs_step *s = NULL;
            if (RS_TRACING(tr)) s = record_node(tr, &cur, &w->tcur, hit->t, pruned);
            if (pruned) break;
            count->node_visits++;
            if (cur.count > 0) {
                if (RS_TRACING(tr)) record_leaf(s, w->bvh, &cur);
                leaf->prims = w->bvh->prims + cur.child;
                leaf->tri_of = w->bvh->tri_of + cur.child;
                leaf->count = cur.count;
                leaf->step = s;
                w->top = top;
                return true;
            }
            onward = walk_children(w, &w->bvh->nodes[cur.child], &cur, &top, s, tr);
            if (RS_TRACING(tr)) rs_trace_close(tr);
        }
    }
    w->top = 0;
    return false;
}

RS_TWIN bool bvh_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bvh *bvh = accel->bvh;
    /* Unbounded primitives first: a floor found early prunes more of the tree. */
    for (int k = 0; k < bvh->n_unbounded; k++) rs_accel_try_prim(scene, bvh->unbounded[k], ray, m, hit, stats, tr);
    rs_bvh_walk w;
    if (!bvh_walk_begin(&w, bvh, ray, hit->t, tr)) return hit->prim >= 0;
    rs_tri4_ray q;
    rs_tri4_begin(&q, ray, m, w.r.edges);
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    rs_bvh_leaf leaf;
    while (bvh_walk_next(&w, hit, &count, &leaf, tr)) {
        rs_tri4_leaf(scene, &q, leaf.prims, leaf.tri_of, leaf.count, ray, m, hit, &count, tr);
        if (RS_TRACING(tr)) rs_trace_close(tr);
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

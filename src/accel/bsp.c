/* bsp.c: the BSP tree's traversal (RayTreeIntersect), locate, description and trace
 * records (the builder is bsp_build.c, the layout bsp_int.h). A binary space
 * partitioning tree: space cut again and again by planes (N, d), each cell a
 * convex polyhedron; a ray visits the side holding its origin first, then the other
 * side, and stops as soon as a hit is known in front of the plane. Lesson 18: RayTreeIntersect(ray, node, min, max):
 *
 *     if node is a leaf: return the closest hit among its primitives (in [min, max])
 *     dist = distance along the ray to node's plane
 *     near_child = the side holding the ray's origin, far_child the other
 *     if dist > max or dist < 0:  return RayTreeIntersect(ray, near_child, min, max)
 *     if dist < min:              return RayTreeIntersect(ray, far_child, min, max)
 *     hit = RayTreeIntersect(ray, near_child, min, dist); if hit, return it
 *     return RayTreeIntersect(ray, far_child, dist, max)
 *
 * Written as an iterator (bsp_walk_next: one leaf per call, front to back) over a
 * fixed stack of pending far sides (the per-ray path never allocates). A plane is
 * P·N + d = 0; the child on the negative side (P·N + d < 0) comes first. An axis
 * plane (a kd-tree's) is stored as its axis and its split, N = e_axis and d = −split,
 * and there P0·N + d = P0[axis] − split, V·N = V[axis] and dist = −(P0·N + d)·(1/V[axis]),
 * one subtraction and one product; a general plane (auto) keeps its N and d in a side
 * array and takes the lecture's dot products.
 *
 * Builders (--bsp-planes axis, auto): see bsp_build.c.
 *
 * Exactness: the hit is list's, bit for bit. Primitives are tested by the lecture's
 * closest-hit rule (rs_accel_closer: ties to the lower index), so the order leaves
 * come in changes nothing, and a leaf may test any primitive: what must not happen
 * is that the leaf holding the winner's point P(t*) is never reached. Three facts:
 *  1. Every primitive is listed in every leaf whose cell (closed half-spaces of the
 *     exact stored planes) it touches: axis sides compare its float bounds, rounded
 *     outward, with the float split exactly; general sides take its vertices' P·N + d
 *     widened by the scene's pad, far above their rounding. So P(t*) lies in a leaf
 *     cell that lists the winner.
 *  2. Every interval [min, max] holds the exact interval of the ray inside its cell
 *     (for t > RS_T_EPS, the only t a hit can have). The root's comes from rs_ray_box
 *     (t_out widened there, t_in here by BSP_REL). At a node, dist is bounded:
 *     dist_lo ≤ the exact crossing ≤ dist_hi (axis planes: three roundings,
 *     |error| ≤ 3.01u·dist, and BSP_REL = 8u; general planes: the dot products'
 *     error bounds, γ4 of the magnitudes, carried through the division), and the
 *     decision uses only those bounds: near alone when dist_lo > max or the plane is
 *     behind, far alone when dist_hi < min, both otherwise, the near side on
 *     [min, min(max, dist_hi)] and the far side on [max(min, dist_lo), max]. When the
 *     side of the origin or of the direction is within rounding of the plane (general
 *     planes), both sides get [min, max], or only the side the ray heads into when the
 *     other holds nothing beyond RS_T_EPS. Signs of axis planes are exact: P0[axis] −
 *     split is 0 only when they are equal. A product that underflows to +0 with the
 *     origin off the plane means a crossing nearer than RS_T_EPS: the far side alone.
 *  3. A pending far side is dropped only when entered beyond min_t (rs_beyond_min_t):
 *     by 2, it then holds no point with t ≤ t* ≤ min_t.
 * So the leaf of fact 1 is reached along the path of cells holding P(t*), each with
 * t* in its interval (2), and never dropped (3). A primitive the mailbox skips was
 * tested by this very ray before, with the result it would have again (min_t only
 * falls). In the leaves, rs_tri4_leaf settles triangles four at a time with a proven
 * bound and hands the doubtful ones to the lecture's test (tri4.h); traced, every
 * test runs whole. */
#include "bsp_int.h"
#include "mailbox.h"
#include "tri4.h"

#include <stdlib.h>
#include <string.h>

size_t rs_bsp_memory(const rs_bsp *t)
{
    return sizeof *t + ((size_t)t->n_nodes * sizeof *t->nodes) + ((size_t)t->n_general * sizeof *t->general) +
           ((size_t)t->n_refs * (sizeof *t->prims + sizeof *t->tri_of)) +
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
    rs_step_int(out, "mailbox_slots", BSP_MAILBOX);
    rs_step_int(out, "bytes", (long)rs_bsp_memory(t));
}

/* ---------------------------------------------------------------- RayTreeIntersect */

typedef struct bsp_entry {
    uint32_t node;
    int depth;
    double min, max;    /* the lecture's interval of t inside the node's cell (holding the exact one) */
} bsp_entry;

enum { BSP_NEAR, BSP_FAR, BSP_BOTH };
static const char *const decisions[3] = {"near", "far", "both"};

/* One node's cut of the ray, as the decision used it. */
typedef struct bsp_cut {
    double P0dotN, VdotN;   /* P0·N + d (the side of the origin) and V·N */
    double dist;            /* −(P0·N + d) / (V·N): along the ray to the plane */
    double dist_lo, dist_hi;/* for dist > 0, bounds on the exact dist (general planes: −∞, +∞ when in doubt) */
    bool negative_near;     /* the near child is the negative one */
} bsp_cut;

/* The cut by a general plane: the lecture's dot products, and bounds on their
 * rounding: |P0·N + d − exact| ≤ ep and |V·N − exact| ≤ ev, γ4 of the magnitudes
 * summed (here 8u, which also covers the rounding of the bound itself; DBL_MIN covers
 * underflow). With p = |P0·N + d| > ep and w = |V·N| > 2·ev, the exact crossing
 * lies within err = (ep + 2·ev·(dist + ep/w))/w of p/w (as 1/(w − ev) ≤ (1 + 2·ev/w)/w
 * for ev/w ≤ ½), and BSP_REL covers the rounding of dist and err: one division. The
 * origin's side, or the direction, in doubt: both sides on [min, max] (or only the
 * side the ray heads into when the other holds nothing beyond RS_T_EPS). Returns the
 * decision. */
static inline int general_cut(const bsp_plane *pl, const rs_ray *ray, double min, double max, bsp_cut *c)
{
    const rs_vec3 N = pl->N, P0 = ray->P0, V = ray->V;
    c->P0dotN = rs_dot(P0, N) + pl->d;
    c->VdotN = rs_dot(V, N);
    const double inv = 1.0 / c->VdotN;
    c->dist = -c->P0dotN * inv;
    const double ep = (BSP_REL * (fabs(P0.x * N.x) + fabs(P0.y * N.y) + fabs(P0.z * N.z) + fabs(pl->d))) + DBL_MIN;
    const double ev = (BSP_REL * (fabs(V.x * N.x) + fabs(V.y * N.y) + fabs(V.z * N.z))) + DBL_MIN;
    const double p = fabs(c->P0dotN), w = fabs(c->VdotN);
    c->dist_lo = -INFINITY;
    c->dist_hi = INFINITY;
    if (!(p > ep)) {
        /* The origin within rounding of the plane: the ray is on the side it heads
         * into from some t on; the other side holds only t before that. */
        c->negative_near = c->VdotN < 0.0;
        if (w > ev && ((p + ep) / (w - ev)) * (1.0 + BSP_REL) <= RS_T_EPS) return BSP_NEAR;
        return BSP_BOTH;
    }
    /* The origin's side is sure. */
    c->negative_near = c->P0dotN < 0.0;
    if (w > ev && (c->P0dotN < 0.0) == (c->VdotN < 0.0)) return BSP_NEAR;   /* heading away: behind */
    if (w > 2.0 * ev) {
        const double iw = fabs(inv), err = (ep + (2.0 * ev * (c->dist + (ep * iw)))) * iw;
        c->dist_lo = (c->dist - err) * (1.0 - BSP_REL);
        c->dist_hi = (c->dist + err) * (1.0 + BSP_REL);
    } else {
        /* Nearly parallel: a crossing, if any, is no nearer than (p − ep)/(w + ev). */
        c->dist_lo = ((p - ep) / (w + ev)) * (1.0 - BSP_REL);
    }
    return c->dist_lo > max ? BSP_NEAR : c->dist_hi < min ? BSP_FAR : BSP_BOTH;
}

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

static RS_COLD void record_split(rs_trace *tr, const rs_bsp *t, const bsp_node *node, const bsp_entry *e,
                                 const bsp_cut *c, uint32_t near, uint32_t far, int decision)
{
    rs_vec3 N;
    double d;
    bsp_node_plane(t, node, &N, &d);
    rs_step *s = rs_trace_step(tr, "bsp.node");
    rs_step_int(s, "node", e->node);
    rs_step_int(s, "depth", e->depth);
    rs_step_bool(s, "leaf", false);
    rs_step_vec(s, "N", N);
    rs_step_num(s, "d", d);
    rs_step_num(s, "min", e->min);
    rs_step_num(s, "max", e->max);
    rs_step_num(s, "P0dotN_plus_d", c->P0dotN);   /* P0·N + d: the side of the origin */
    rs_step_num(s, "VdotN", c->VdotN);
    rs_step_num(s, "dist", c->dist);
    rs_step_num(s, "dist_lo", c->dist_lo);
    rs_step_num(s, "dist_hi", c->dist_hi);
    rs_step_int(s, "near_child", near);
    rs_step_int(s, "far_child", far);
    rs_step_str(s, "near_side", near == bsp_node_first(node) ? "negative" : "positive");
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
    for (uint32_t k = 0; k < node->bits >> 3; k++) rs_step_push_int(s, "prims", t->prims[node->u.index + k]);
    rs_step_ints(s, "tested", NULL, 0);
    rs_step_ints(s, "skipped", NULL, 0);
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

/* A leaf's part of the closest-hit loop: its n primitives from slot `first`, less
 * those this ray has tested already (the mailbox), to rs_tri4_leaf BSP_BATCH at a
 * time. Traced, each is recorded in s as tested or skipped. */
RS_TWIN void search_leaf(const rs_bsp *t, const rs_scene *scene, uint32_t first, uint32_t n, int32_t *mailbox,
                         rs_step *s, rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                         rs_stats *count, rs_trace *tr)
{
    const int32_t *prims = t->prims + first, *tri_of = t->tri_of + first;
    int32_t batch[BSP_BATCH], batch_tri[BSP_BATCH];
    uint32_t n_batch = 0;
    for (uint32_t k = 0; k < n; k++) {
        const bool skipped = rs_mailbox_seen(mailbox, BSP_MAILBOX, prims[k]);
        if (RS_TRACING(tr)) rs_record_mailbox(s, prims[k], skipped);
        if (skipped) continue;
        batch[n_batch] = prims[k];
        batch_tri[n_batch++] = tri_of[k];
        if (n_batch == BSP_BATCH) {
            rs_tri4_leaf(scene, q, batch, batch_tri, n_batch, ray, m, hit, count, tr);
            n_batch = 0;
        }
    }
    if (n_batch > 0) rs_tri4_leaf(scene, q, batch, batch_tri, n_batch, ray, m, hit, count, tr);
}

/* RayTreeIntersect as an iterator, one leaf per call:
 *     rs_bsp_walk w; rs_bsp_leaf leaf;
 *     if (bsp_walk_begin(&w, tree, ray, tr)) while (bsp_walk_next(&w, hit, &count, &leaf, tr)) { ... }
 * The leaves come front to back: at each node the near side (the origin's) first, the
 * far side waiting on a fixed stack of pending far sides with its interval of t; a far
 * side entered beyond min_t is pruned when its turn comes. The walk lives on the
 * caller's stack. */
typedef struct rs_bsp_walk {
    const rs_bsp *tree;
    const rs_ray *ray;
    double o[3], v[3], inv[3];   /* P0, V and 1/V by axis */
    int top;                     /* entries in stack */
    bsp_entry stack[BSP_STACK];  /* the pending far sides, the next on top */
} rs_bsp_walk;

/* A leaf reached: its primitives and the interval of t the ray spends in its cell. */
typedef struct rs_bsp_leaf {
    uint32_t first, n;   /* its n primitives from slot first of tree->prims */
    bsp_entry e;         /* traced: the node, its depth and [min, max] */
    rs_step *step;       /* traced: the open bsp.node step (the caller closes it) */
} rs_bsp_leaf;

/* Starts the walk: false when the tree has no node, or the ray misses the root's cell
 * (traced, recorded as the root's `bsp.node` with hit false). */
RS_TWIN bool bsp_walk_begin(rs_bsp_walk *w, const rs_bsp *t, const rs_ray *ray, rs_trace *tr)
{
    if (t->n_nodes == 0) return false;
    const rs_vec3 inv3 = rs_inverse_dir(ray->V);
    w->tree = t;
    w->ray = ray;
    w->o[0] = ray->P0.x;
    w->o[1] = ray->P0.y;
    w->o[2] = ray->P0.z;
    w->v[0] = ray->V.x;
    w->v[1] = ray->V.y;
    w->v[2] = ray->V.z;
    w->inv[0] = inv3.x;
    w->inv[1] = inv3.y;
    w->inv[2] = inv3.z;
    double t_in, t_out;
    if (!rs_ray_box(ray->P0, inv3, t->lo, t->hi, &t_in, &t_out)) {
        if (RS_TRACING(tr)) record_root_miss(tr, t);
        return false;
    }
    /* rs_ray_box widens t_out; t_in, three roundings, is widened here. */
    w->stack[0] = (bsp_entry){0, 0, t_in * (1.0 - BSP_REL), t_out};
    w->top = 1;
    return true;
}

/* The cut of the ray by an axis plane, and the lecture's decision on it for the
 * interval [e->min, e->max]. */
RS_TWIN int axis_cut(const rs_bsp_walk *w, const bsp_node *node, unsigned a, const bsp_entry *e, bsp_cut *c)
{
    /* dist = −(P0·N + d) / (V·N): lecture, ray–plane; with N = e_axis, d = −split. */
    const double split = node->u.split;
    c->P0dotN = w->o[a] - split;
    c->VdotN = w->v[a];
    c->dist = -c->P0dotN * w->inv[a];
    c->dist_lo = c->dist * (1.0 - BSP_REL);
    c->dist_hi = c->dist * (1.0 + BSP_REL);
    /* near_child holds the origin; from on the plane, the side the ray heads into. */
    c->negative_near = c->P0dotN < 0.0 || (c->P0dotN == 0.0 && c->VdotN < 0.0);
    /* dist ≤ 0: the plane is behind; NaN (in the plane) and −∞ (parallel) too;
     * +0 from the origin off the plane is an underflow, a crossing right at
     * the start: the far side. */
    if (!(c->dist > 0.0)) return (c->dist == 0.0 && c->P0dotN != 0.0 && !signbit(c->dist)) ? BSP_FAR : BSP_NEAR;
    return c->dist_lo > e->max ? BSP_NEAR : c->dist_hi < e->min ? BSP_FAR : BSP_BOTH;
}

/* The next leaf along the ray, or false once no far side is pending. hit is the
 * closest hit so far, for the pruning of far sides; count receives the nodes
 * visited. Traced, each split and each pruned far side is a `bsp.node` step recorded
 * here; the leaf's is left open in leaf->step. */
RS_TWIN bool bsp_walk_next(rs_bsp_walk *w, const rs_hit *hit, rs_stats *count, rs_bsp_leaf *leaf, rs_trace *tr)
{
    const rs_bsp *t = w->tree;
    /* The stack's height in a local (a register) while the walk runs, back in w at
     * the leaf. */
    int top = w->top;
    while (top > 0) {
        bsp_entry e = w->stack[--top];
        /* A far side waits its turn; entered beyond min_t it cannot hold a nearer hit. */
        if (rs_beyond_min_t(e.min, hit->t)) {
            if (RS_TRACING(tr)) record_pruned(tr, &e, hit->t);
            continue;
        }
        const bsp_node *node = &t->nodes[e.node];
        while (!bsp_node_is_leaf(node)) {
            count->node_visits++;
            const unsigned a = node->bits & 3u;
            bsp_cut c;
            int decision;
            uint32_t first;
            if (__builtin_expect(a != BSP_OTHER, 1)) {
                first = node->bits >> 2;
                decision = axis_cut(w, node, a, &e, &c);
            } else {
                first = node->bits >> 3;
                decision = general_cut(&t->general[node->u.index], w->ray, e.min, e.max, &c);
            }
            const uint32_t near = c.negative_near ? first : first + 1, far = c.negative_near ? first + 1 : first;
            if (RS_TRACING(tr)) record_split(tr, t, node, &e, &c, near, far, decision);
            e.depth++;
            if (decision == BSP_NEAR) {
                e.node = near;
            } else if (decision == BSP_FAR) {
                e.node = far;
            } else {
                bsp_entry *pending = &w->stack[top++];
                pending->node = far;
                pending->depth = e.depth;
                pending->min = c.dist_lo > e.min ? c.dist_lo : e.min;
                pending->max = e.max;
                e.node = near;
                e.max = c.dist_hi < e.max ? c.dist_hi : e.max;
            }
            node = &t->nodes[e.node];
        }
        count->node_visits++;
        leaf->first = node->u.index;
        leaf->n = node->bits >> 3;
        if (RS_TRACING(tr)) {
            leaf->e = e;
            leaf->step = record_leaf(tr, t, node, &e, hit->t);
        }
        w->top = top;
        return true;
    }
    w->top = 0;
    return false;
}

RS_TWIN bool bsp_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bsp *t = accel->bsp;
    for (int k = 0; k < t->n_unbounded; k++) rs_accel_try_prim(scene, t->unbounded[k], ray, m, hit, stats, tr);
    rs_bsp_walk w;
    if (!bsp_walk_begin(&w, t, ray, tr)) return hit->prim >= 0;
    rs_tri4_ray q;
    int32_t mailbox[BSP_MAILBOX];
    rs_mailbox_clear(mailbox, BSP_MAILBOX);
    rs_tri4_begin(&q, ray, m, rs_tame_ray(ray));
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    rs_bsp_leaf leaf;
    while (bsp_walk_next(&w, hit, &count, &leaf, tr)) {
        search_leaf(t, scene, leaf.first, leaf.n, mailbox, RS_TRACING(tr) ? leaf.step : NULL, &q, ray, m, hit, &count,
                    tr);
        if (RS_TRACING(tr)) record_leaf_end(tr, leaf.step, &leaf.e, hit);
    }
    rs_tri4_end(scene, &q, ray, hit);
    rs_stats_add(stats, &count);
    return hit->prim >= 0;
}

int rs_bsp_locate(const rs_bsp *t, rs_vec3 P, rs_step *cell, rs_trace *tr)
{
    if (t->n_nodes == 0 || !rs_box_contains(t->lo, t->hi, P)) {
        rs_step_bool(cell, "inside", false);
        return -1;
    }
    const double p[3] = {P.x, P.y, P.z};
    uint32_t node = 0;
    int depth = 0;
    while (!bsp_node_is_leaf(&t->nodes[node])) {
        const bsp_node *n = &t->nodes[node];
        rs_vec3 N;
        double d;
        bsp_node_plane(t, n, &N, &d);
        /* Lecture: which side of the plane? The sign of P·N + d (for an axis plane,
         * P[axis] − split); on the plane, both cells hold P and the negative one is taken. */
        const unsigned a = n->bits & 3u;
        const double side = a == BSP_OTHER ? rs_dot(P, N) + d : p[a] - (double)n->u.split;
        const uint32_t child = side <= 0.0 ? bsp_node_first(n) : bsp_node_first(n) + 1;
        rs_step *s = rs_trace_step(tr, "bsp.locate");
        rs_step_int(s, "node", node);
        rs_step_int(s, "depth", depth);
        rs_step_vec(s, "N", N);
        rs_step_num(s, "d", d);
        rs_step_vec(s, "P", P);
        rs_step_num(s, "PdotN_plus_d", side);   /* P·N + d: the side of P */
        rs_step_str(s, "side", side < 0.0 ? "negative" : side > 0.0 ? "positive" : "on_plane");
        rs_step_int(s, "child", child);
        node = child;
        depth++;
    }
    const bsp_node *leaf = &t->nodes[node];
    const uint32_t n_leaf = leaf->bits >> 3;
    rs_step *s = rs_trace_step(tr, "bsp.locate");
    rs_step_int(s, "node", node);
    rs_step_int(s, "depth", depth);
    rs_step_vec(s, "P", P);
    rs_step_bool(s, "leaf", true);
    rs_step_ints(s, "prims", NULL, 0);
    for (uint32_t k = 0; k < n_leaf; k++) rs_step_push_int(s, "prims", t->prims[leaf->u.index + k]);
    rs_step_bool(cell, "inside", true);
    rs_step_int(cell, "node", node);
    rs_step_int(cell, "depth", depth);
    rs_step_ints(cell, "prims", NULL, 0);
    for (uint32_t k = 0; k < n_leaf; k++) rs_step_push_int(cell, "prims", t->prims[leaf->u.index + k]);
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

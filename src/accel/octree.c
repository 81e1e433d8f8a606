/* octree.c: the octree's walk from leaf to neighbouring leaf, its point location,
 * description and trace records (the builder is octree_build.c, the layout
 * octree_int.h).
 * Lesson 17: "adaptive cells: fewer cells than a uniform grid where the scene is
 * empty, but finding the next cell along the ray costs more".
 *
 * Choices, stated (subdivision, the reference cap and indexing: octree_build.c;
 * the lattice and the nodes: octree_int.h):
 *  - Neighbour finding: the exit face of the current leaf is the one whose crossing
 *    t_exit comes first (ties to the lowest axis); the point just past it is taken on
 *    the lattice: one lattice step beyond the face along the exit axis, and the exit
 *    point P0 + t_exit·V quantized (and clamped into the current leaf) on the other two.
 *    The leaf holding that lattice point is found from the lowest common ancestor, the
 *    deepest node on the path from the root that contains the point: at once, from the
 *    highest bit in which the point and the leaf's corner differ (only the exit axis's
 *    can: on the other two the point is inside the leaf); then descend choosing
 *    octants by the point's bits. Integer steps make every step progress.
 *  - Search (cell_search.h, as the grid's): a leaf's primitives, less those the
 *    mailbox has seen, go four at a time through the float edge test of tri4.h
 *    (rs_tri4_leaf_pre, with each triangle's ray-free part computed once at build and
 *    stored in the leaves' order); untraced, only nonempty leaves make that call, and
 *    the walk's loop stays small.
 *  - Mailbox and exactness as in the grid (grid.c): a 64-slot direct-mapped table of
 *    recent primitive ids on the stack; the walk stops after the leaf whose exit is at
 *    or beyond min_t. */
#include "octree_int.h"

#include <stdlib.h>
#include <string.h>

size_t rs_octree_memory(const rs_octree *o)
{
    return sizeof *o + ((size_t)o->n_nodes * sizeof *o->nodes) +
           ((size_t)o->n_refs * sizeof *o->refs) + ((size_t)o->n_pre * sizeof *o->pre) +
           ((size_t)o->n_unbounded * sizeof *o->unbounded);
}

void rs_octree_describe(const rs_octree *o, rs_step *out)
{
    rs_step_int(out, "max_depth", o->max_depth);
    rs_step_int(out, "leaf_prims", o->leaf_prims);
    if (o->n_nodes > 0) {
        rs_step_vec(out, "min", o->lo);
        rs_step_vec(out, "max", o->hi);
    }
    rs_step_int(out, "nodes", o->n_nodes);
    rs_step_int(out, "leaves", o->n_leaves);
    rs_step_int(out, "empty_leaves", o->n_empty);
    rs_step_int(out, "depth", o->depth);
    rs_step_int(out, "references", o->n_listed);
    rs_step_num(out, "references_per_prim", o->n_bounded > 0 ? (double)o->n_listed / o->n_bounded : 0.0);
    rs_step_int(out, "max_prims_in_leaf", o->max_leaf);
    rs_step_int(out, "mailbox_slots", RS_MAILBOX_SLOTS);
    rs_step_int(out, "unbounded", o->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_octree_memory(o));
}

/* ---- the walk, leaf to neighbouring leaf ---- */

/* The lecture's neighbour finding as an iterator, one leaf per call:
 *     rs_octree_walk w; rs_octree_cell c;
 *     if (octree_walk_begin(&w, o, ray, tr)) while (octree_walk_next(&w, &c, &count, tr)) { ... }
 * The leaves come in the order the ray crosses them, from the one holding the entry
 * point (P0 itself when it starts inside), each found from the previous one's exit
 * face. The walk lives on the caller's stack. */
typedef struct rs_octree_walk {
    const rs_octree *oct;
    double P0[3], V[3], inv[3];   /* the ray, by axis */
    int ahead[3];                 /* 1 where V > 0 (the face ahead is the cell's max), else 0 */
    double face_t0[3], face_dt[3];  /* t of lattice plane 0, and t per lattice step: (min − P0)/V, ext·2^−D/V */
    double lat0[3], lat_dt[3];      /* the lattice coordinate of P0, and its change per unit t: (P0 − min)·2^D/ext, V·2^D/ext */
    long K[3];                    /* the lattice point the next leaf must hold */
    int path[OCT_MAX_DEPTH + 1];  /* node indices from the root to the current leaf */
    int32_t path_first[OCT_MAX_DEPTH + 1];   /* their first child (interior), so that a descent starts without a load */
    int depth;                    /* the current leaf's depth (path[depth] is the leaf); −1 before the first */
    int lca;                      /* the depth of the lowest common ancestor of that leaf and K */
    double t;                     /* where the next leaf is entered */
    double t_end;                 /* where the ray leaves the root (conservative) */
    int exit_axis;                /* the face the next leaf was reached through, −1 for the entry */
    long steps, max_steps;
    bool done;
} rs_octree_walk;

typedef struct rs_octree_cell {
    int node, depth;
    oct_node leaf;                /* the node itself: ~(its header slot in refs) */
    long c[3];                    /* integer coordinates at its depth */
    rs_vec3 lo, hi;               /* traced: its box */
    double t_entry, t_exit;
    int exit_axis;                /* the face the ray leaves by: 0, 1, 2 (its sign is V's); −1: leaves the octree */
    int via_axis;                 /* traced: the face of the previous leaf it came in by, −1 at the entry */
    int ancestor, ancestor_depth; /* traced: where the search for it started (the lowest common ancestor) */
    int up, down;                 /* traced: levels climbed from the previous leaf, and descended */
    long K[3];                    /* traced: the lattice point it was found by */
    rs_step *step;                /* traced: the open octree.cell step (the caller closes it) */
} rs_octree_cell;

static const char *const faces[2][3] = {{"-x", "-y", "-z"}, {"+x", "+y", "+z"}};

/* The octant x + 2y + 4z of the child holding lattice point K, below the node whose
 * children split it at bit `shift`; Ky and Kz are K's y and z pre-shifted by one and
 * two (so that the octant takes three shifts and masks). The walk's descent and
 * locate's (lecture: compare with the middle planes). */
static inline int oct_octant(long K0, long Ky, long Kz, int shift)
{
    return (int)(((K0 >> shift) & 1) | ((Ky >> shift) & 2) | ((Kz >> shift) & 4));
}

/* The box of the cell with coordinates c at depth D − shift: its first lattice planes
 * and the ones past them, as oct_boundary places them. */
static RS_COLD void cell_box(const rs_octree *o, const long c[3], int shift, rs_vec3 *lo, rs_vec3 *hi)
{
    *lo = rs_v3(oct_boundary(o, 0, c[0] << shift), oct_boundary(o, 1, c[1] << shift), oct_boundary(o, 2, c[2] << shift));
    *hi = rs_v3(oct_boundary(o, 0, (c[0] + 1) << shift), oct_boundary(o, 1, (c[1] + 1) << shift),
                oct_boundary(o, 2, (c[2] + 1) << shift));
}

static RS_COLD rs_step *record_cell(rs_trace *tr, const rs_octree_walk *w, const rs_octree_cell *c,
                                    const rs_octree *o)
{
    rs_step *s = rs_trace_open(tr, "octree.cell");
    rs_step_int(s, "node", c->node);
    rs_step_int(s, "depth", c->depth);
    const long ijk[3] = {c->c[0], c->c[1], c->c[2]};
    rs_step_ints(s, "cell", ijk, 3);
    rs_step_vec(s, "min", c->lo);
    rs_step_vec(s, "max", c->hi);
    rs_step_num(s, "t_entry", c->t_entry);
    rs_step_num(s, "t_exit", c->t_exit);
    rs_step_str(s, "exit_face", c->exit_axis >= 0 ? faces[w->V[c->exit_axis] > 0.0][c->exit_axis] : NULL);
    /* How this leaf was found: from the previous leaf's exit face (or the entry
     * point), its lattice point, climbing to the common ancestor and descending. */
    rs_step *f = rs_step_obj(s, "found");
    rs_step_str(f, "from", c->via_axis >= 0 ? "neighbour" : "entry");
    rs_step_str(f, "via_face", c->via_axis >= 0 ? faces[w->V[c->via_axis] > 0.0][c->via_axis] : NULL);
    const long K[3] = {c->K[0], c->K[1], c->K[2]};
    rs_step_ints(f, "lattice", K, 3);
    rs_step_int(f, "lattice_size", 1L << o->max_depth);
    rs_step_int(f, "ancestor", c->ancestor);
    rs_step_int(f, "ancestor_depth", c->ancestor_depth);
    rs_step_int(f, "up", c->up);
    rs_step_int(f, "down", c->down);
    return s;
}

static RS_COLD void record_miss(rs_trace *tr, const rs_octree *o)
{
    rs_step *s = rs_trace_step(tr, "octree.cell");
    rs_step_int(s, "node", 0);
    rs_step_int(s, "depth", 0);
    rs_step_vec(s, "min", o->lo);
    rs_step_vec(s, "max", o->hi);
    rs_step_bool(s, "hit", false);
}

/* Axis a of the walk's start: the per-ray constants of its lattice planes, and the
 * entry point's lattice coordinate (a constant once inlined: the walk's state can
 * then live in registers). */
RS_TWIN void walk_axis(rs_octree_walk *w, const rs_octree *o, int a, double P0, double V, double inv, double t)
{
    w->P0[a] = P0;
    w->V[a] = V;
    w->inv[a] = inv;
    w->ahead[a] = V > 0.0;
    /* Along an axis never crossed (V_a = ±0, or so small that 1/V_a overflows: it
     * would move less than rounding) every face is at t = ∞. */
    const bool moves = fabs(inv) < INFINITY;
    w->face_t0[a] = moves ? (o->axis_lo[a] - P0) * inv : INFINITY;
    w->face_dt[a] = moves ? (o->axis_ext[a] * o->unit) * inv : 0.0;
    w->lat0[a] = (P0 - o->axis_lo[a]) * o->axis_to_lattice[a];
    w->lat_dt[a] = V * o->axis_to_lattice[a];
    w->K[a] = rs_floor_clamp(w->lat0[a] + (w->lat_dt[a] * t), 0, (1L << o->max_depth) - 1);
}

/* Starts the walk: false when the octree is empty or the ray misses its root (traced,
 * recorded as the root's `octree.cell` with hit false). */
RS_TWIN bool octree_walk_begin(rs_octree_walk *w, const rs_octree *o, const rs_ray *ray, rs_trace *tr)
{
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    double t_in = 0.0, t_out = 0.0;
    if (o->n_nodes == 0 || !rs_ray_box(ray->P0, inv, o->lo, o->hi, &t_in, &t_out)) {
        if (RS_TRACING(tr) && o->n_nodes > 0) record_miss(tr, o);
        return false;
    }
    w->oct = o;
    /* The entry point (P0 itself from inside) on the lattice, clamped into the root. */
    const double t = t_in > 0.0 ? t_in : 0.0;
    walk_axis(w, o, 0, ray->P0.x, ray->V.x, inv.x, t);
    walk_axis(w, o, 1, ray->P0.y, ray->V.y, inv.y, t);
    walk_axis(w, o, 2, ray->P0.z, ray->V.z, inv.z, t);
    w->t = t_in;
    w->t_end = t_out;
    w->depth = -1;
    w->path[0] = 0;
    w->exit_axis = -1;
    w->done = false;
    w->steps = 0;
    w->max_steps = (3L << (o->max_depth + 1)) + 8;   /* more leaves than a ray can cross */
    return true;
}

/* The lattice plane of the face of axis a that the ray moves toward, for the cell with
 * coordinate ca at depth D − shift: its max boundary when V_a > 0, its min otherwise.
 * Called with a constant a, like the helpers below, so that the walk needs no loop
 * over the axes. */
RS_TWIN long face_lattice(const rs_octree_walk *w, int a, long ca, int shift) { return (ca + w->ahead[a]) << shift; }

/* The crossing of that face, from the per-ray constants of the lattice planes
 * (face_t0, face_dt): within rounding of the crossing of the boundary
 * min + ext·(lattice / 2^D), in one multiply-add; ∞ when V_a is ±0 (that axis is
 * never crossed: ∞ + lattice·0). */
RS_TWIN double face_t(const rs_octree_walk *w, int a, long face)
{
    return w->face_t0[a] + ((double)face * w->face_dt[a]);
}

/* The lattice coordinate just past that face: one step beyond a max boundary, below a
 * min one. */
RS_TWIN long lattice_past(const rs_octree_walk *w, int a, long face) { return face - 1 + w->ahead[a]; }

/* The lattice coordinate on axis a of P0 + t·V (from lat0 and lat_dt), clamped into
 * the cell whose first lattice coordinate is `first` (span steps wide): clamped as a
 * double (a minimum and a maximum, no branch), then truncated (it is ≥ 0). */
RS_TWIN long lattice_at(const rs_octree_walk *w, int a, double t, long first, double span_1)
{
    const double lo = (double)first, hi = lo + span_1;
    double x = w->lat0[a] + (w->lat_dt[a] * t);
    x = x > lo ? x : lo;   /* NaN (∞ − ∞ from an origin far outside): lo, never converted */
    x = x < hi ? x : hi;
    return (long)x;
}

/* The next leaf along the ray: found from the lowest common ancestor of the current
 * leaf and the lattice point w->K, or false once the ray has left the octree; stats
 * receives the nodes descended. Traced, it opens an `octree.cell` step left open in
 * c->step for the caller's primitive tests. */
RS_TWIN bool octree_walk_next(rs_octree_walk *w, rs_octree_cell *c, rs_stats *stats, rs_trace *tr)
{
    if (w->done || w->steps++ >= w->max_steps) return false;
    const rs_octree *o = w->oct;
    const int D = o->max_depth;
    const int from = w->depth;
    const long K0 = w->K[0], K1 = w->K[1], K2 = w->K[2];
    /* The lowest common ancestor of the previous leaf and K, found with K (w->lca: above
     * the previous leaf, whose path keeps its nodes' first children in path_first);
     * the root, loaded, for the entry point. */
    int d = from < 0 ? 0 : w->lca;
    const int ancestor_depth = d;
    int node = w->path[d];
    oct_node n = from < 0 ? o->nodes[node] : w->path_first[d];
    /* Descend by K's bits (oct_octant). */
    const long Ky = K1 << 1, Kz = K2 << 2;
    while (oct_is_interior(n)) {
        const int shift = D - d - 1;
        const int octant = oct_octant(K0, Ky, Kz, shift);
        w->path_first[d] = n;
        node = n + octant;
        n = o->nodes[node];
        w->path[++d] = node;
    }
    stats->node_visits += d - ancestor_depth;
    if (RS_TRACING(tr)) {
        c->ancestor = w->path[ancestor_depth];
        c->ancestor_depth = ancestor_depth;
        c->up = from < 0 ? 0 : from - ancestor_depth;
        c->down = d - ancestor_depth;
        c->via_axis = w->exit_axis;
    }
    w->depth = d;
    c->node = node;
    c->leaf = n;
    c->depth = d;
    const int shift = D - d;
    const long c0 = K0 >> shift, c1 = K1 >> shift, c2 = K2 >> shift;
    c->c[0] = c0;
    c->c[1] = c1;
    c->c[2] = c2;
    if (RS_TRACING(tr)) {
        c->K[0] = K0;
        c->K[1] = K1;
        c->K[2] = K2;
        cell_box(o, c->c, shift, &c->lo, &c->hi);
    }
    const double t_entry = w->t;
    c->t_entry = t_entry;
    /* The exit face: the first crossing of a face the ray moves toward, ties to the
     * lowest axis (x when t_x ≤ t_y and t_x ≤ t_z, else y when t_y ≤ t_z, else z),
     * decided from the three comparisons without a branch. */
    const long f0 = face_lattice(w, 0, c0, shift), f1 = face_lattice(w, 1, c1, shift), f2 = face_lattice(w, 2, c2, shift);
    const double t_face[3] = {face_t(w, 0, f0), face_t(w, 1, f1), face_t(w, 2, f2)};
    const bool y_x = t_face[1] < t_face[0], z_x = t_face[2] < t_face[0], z_y = t_face[2] < t_face[1];
    const bool on_x = !y_x && !z_x, on_y = y_x && !z_y;
    const int axis = on_x ? 0 : on_y ? 1 : 2;
    /* t_face[axis], the smallest: taken as the minimum, which needs no lookup. */
    const double t_12 = t_face[2] < t_face[1] ? t_face[2] : t_face[1];
    const double t_min = t_12 < t_face[0] ? t_12 : t_face[0];
    const double t_exit = t_min < t_entry ? t_entry : t_min;
    /* The lattice point just past the face (taken on each axis, then selected: no
     * lookup by the axis on the way to the next leaf). */
    const long span = 1L << shift, top = (1L << D) - 1;
    const long past0 = lattice_past(w, 0, f0), past1 = lattice_past(w, 1, f1), past2 = lattice_past(w, 2, f2);
    /* Selections by the axis through masks, all ones on the exit axis: which axis it
     * is is as good as random, a branch on it a misprediction in three. */
    const long m0 = -(long)on_x, m1 = -(long)on_y, m2 = ~(m0 | m1);
    const long next = (past0 & m0) | (past1 & m1) | (past2 & m2);
    const long ca = (c0 & m0) | (c1 & m1) | (c2 & m2);
    if (!(t_exit < INFINITY) || next < 0 || next > top || t_exit > w->t_end) {
        c->exit_axis = -1;
        c->t_exit = t_exit < w->t_end ? t_exit : (w->t_end > t_entry ? w->t_end : t_entry);
        w->done = true;
        if (RS_TRACING(tr)) c->step = record_cell(tr, w, c, o);
        return true;
    }
    c->exit_axis = axis;
    c->t_exit = t_exit;
    /* On the other two axes, the exit point P0 + t_exit·V quantized and clamped into the
     * current leaf (computed on all three, then the exit axis's replaced: no branch). */
    const double span_1 = (double)(span - 1);
    const long k0 = lattice_at(w, 0, t_exit, c0 << shift, span_1), k1 = lattice_at(w, 1, t_exit, c1 << shift, span_1),
               k2 = lattice_at(w, 2, t_exit, c2 << shift, span_1);
    /* The ancestor at depth d holds the next K when K's top d bits are its coordinates:
     * those of this leaf's corner (c shifted up to the lattice). On the two other axes
     * K was clamped into this leaf, so they agree on this leaf's top d bits: the lowest
     * common ancestor follows from the highest bit in which `next` and this leaf's
     * corner differ on the exit axis alone (the root always holds K), known before K's
     * other coordinates are. */
    const unsigned long differ = (unsigned long)(next ^ (ca << shift));
    const int high = differ == 0 ? 0 : 64 - __builtin_clzl(differ);
    w->lca = D - high < d ? D - high : d;
    w->K[0] = (next & m0) | (k0 & ~m0);
    w->K[1] = (next & m1) | (k1 & ~m1);
    w->K[2] = (next & m2) | (k2 & ~m2);
    w->exit_axis = axis;
    w->t = t_exit;
    if (RS_TRACING(tr)) c->step = record_cell(tr, w, c, o);
    return true;
}

/* One leaf's part of the closest-hit loop (cell_search.h). */
RS_TWIN void search_leaf(const rs_octree *o, const rs_scene *scene, oct_node leaf, rs_step *s, int32_t *mailbox,
                         rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *count,
                         rs_trace *tr)
{
    rs_cell_search(scene, oct_leaf_refs(o, leaf), (uint32_t)oct_leaf_count(o, leaf), o->pre, mailbox, s, q, ray, m, hit,
                   count, tr);
}

/* Untraced, the search of a leaf is a call of its own: the walk's loop stays small,
 * and empty leaves skip it. */
static __attribute__((noinline)) void search_leaf_untraced(const rs_octree *o, const rs_scene *scene,
                                                           oct_node leaf, int32_t *mailbox, rs_tri4_ray *q,
                                                           const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                                                           rs_stats *count)
{
    search_leaf(o, scene, leaf, NULL, mailbox, q, ray, m, hit, count, NULL);
}

RS_TWIN bool octree_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                              rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_octree *o = accel->octree;
    for (int k = 0; k < o->n_unbounded; k++) rs_accel_try_prim(scene, o->unbounded[k], ray, m, hit, stats, tr);
    rs_octree_walk w;
    if (!octree_walk_begin(&w, o, ray, tr)) return hit->prim >= 0;
    rs_tri4_ray q;
    rs_tri4_begin(&q, ray, m, rs_tame_ray(ray));
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    int32_t mailbox[RS_MAILBOX_SLOTS];
    rs_mailbox_clear(mailbox, RS_MAILBOX_SLOTS);
    rs_octree_cell c;   /* each field written by octree_walk_next before it is read */
    while (octree_walk_next(&w, &c, &count, tr)) {
        count.node_visits++;
        const oct_node leaf = c.leaf;
        if (RS_TRACING(tr)) {
            rs_record_cell_prims(c.step, oct_leaf_refs(o, leaf), (uint32_t)oct_leaf_count(o, leaf));
            search_leaf(o, scene, leaf, c.step, mailbox, &q, ray, m, hit, &count, tr);
        } else if (leaf != OCT_EMPTY) {
            search_leaf_untraced(o, scene, leaf, mailbox, &q, ray, m, hit, &count);
        }
        /* The next leaf is entered at t_exit: past min_t, it cannot hold a nearer hit. */
        const bool stop = rs_beyond_min_t(c.t_exit, hit->t);
        if (RS_TRACING(tr)) rs_record_cell_end(tr, c.step, hit, stop, c.exit_axis < 0);
        if (stop) break;
    }
    rs_tri4_end(scene, &q, ray, hit);
    rs_stats_add(stats, &count);
    return hit->prim >= 0;
}

int rs_octree_locate(const rs_octree *o, rs_vec3 P, rs_step *cell, rs_trace *tr)
{
    if (o->n_nodes == 0 || !rs_box_contains(o->lo, o->hi, P)) {
        rs_step_bool(cell, "inside", false);
        return -1;
    }
    const long top = (1L << o->max_depth) - 1;
    long K[3];
    for (int a = 0; a < 3; a++) {
        double f = floor((rs_vget(P, a) - rs_vget(o->lo, a)) * rs_vget(o->to_lattice, a));
        K[a] = f < 0.0 ? 0 : f > (double)top ? top : (long)f;
    }
    int node = 0, depth = 0;
    for (;;) {
        const int shift = o->max_depth - depth;
        const long c[3] = {K[0] >> shift, K[1] >> shift, K[2] >> shift};
        const bool leaf = !oct_is_interior(o->nodes[node]);
        rs_step *s = rs_trace_step(tr, "octree.locate");
        rs_step_int(s, "node", node);
        rs_step_int(s, "depth", depth);
        rs_step_ints(s, "cell", c, 3);
        rs_vec3 lo, hi;
        cell_box(o, c, shift, &lo, &hi);
        rs_step_vec(s, "min", lo);
        rs_step_vec(s, "max", hi);
        rs_step_vec(s, "P", P);
        rs_step_ints(s, "lattice", K, 3);
        rs_step_bool(s, "leaf", leaf);
        if (leaf) {
            const oct_node n = o->nodes[node];
            const oct_ref *refs = oct_leaf_refs(o, n);
            rs_step_ints(s, "prims", NULL, 0);
            for (int k = 0; k < oct_leaf_count(o, n); k++) rs_step_push_int(s, "prims", refs[k].prim);
            rs_step_bool(cell, "inside", true);
            rs_step_int(cell, "node", node);
            rs_step_int(cell, "depth", depth);
            rs_step_ints(cell, "prims", NULL, 0);
            for (int k = 0; k < oct_leaf_count(o, n); k++) rs_step_push_int(cell, "prims", refs[k].prim);
            return node;
        }
        /* The octant: the point's next bit on each axis, as the walk descends. */
        const int octant = oct_octant(K[0], K[1] << 1, K[2] << 2, shift - 1);
        rs_step_int(s, "octant", octant);
        node = o->nodes[node] + octant;
        depth++;
    }
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    return octree_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_octree_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                         rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return octree_intersect(accel, ray, m, hit, stats, NULL);
}

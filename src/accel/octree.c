/* octree.c: an octree: the scene's box cut into 8 octants, and each octant again
 * where it holds too many primitives; a ray walks from leaf to neighbouring leaf.
 * Lesson 17: "adaptive cells: fewer cells than a uniform grid where the scene is
 * empty, but finding the next cell along the ray costs more".
 *
 * Choices, stated:
 *  - Subdivision: a cell holding more than `leaf_prims` primitives (default 8) is
 *    split into its 8 octants, down to `max_depth` (default 10; the root is depth 0),
 *    unless every octant would hold all of them (nothing would be gained). A
 *    primitive goes to every octant its padded bounds touch (rs_accel_padded_bounds),
 *    as in the grid. Planes (unbounded) are tested for every ray, before the walk.
 *  - Cells are addressed on the finest lattice, 2^max_depth steps per axis: a cell at
 *    depth d with integer coordinates (i, j, k) spans lattice [i·2^(D−d), (i+1)·2^(D−d))
 *    on x, and so on; its boundaries are min + ext·(lattice / 2^D), computed the same
 *    way when building and walking.
 *  - Neighbour finding: the exit face of the current leaf is the one whose crossing
 *    t_exit comes first (ties to the lowest axis); the point just past it is taken on
 *    the lattice: one lattice step beyond the face along the exit axis, and the exit
 *    point P0 + t_exit·V quantized (and clamped into the current leaf) on the other two.
 *    The leaf holding that lattice point is found from the lowest common ancestor:
 *    climb the path from the root until a node contains the point, then descend
 *    choosing octants by the point's bits. Integer steps make every step progress.
 *  - Mailbox and exactness as in the grid (grid.c): a 64-slot direct-mapped table of
 *    recent primitive ids on the stack; the walk stops after the leaf whose exit is at
 *    or beyond min_t. */
#include "accel_int.h"

#include <stdlib.h>
#include <string.h>

#define OCT_DEFAULT_DEPTH 10
#define OCT_MAX_DEPTH 16
#define OCT_DEFAULT_LEAF 8
#define OCT_MAX_REFS (1L << 26)
#define OCT_MAILBOX 64

typedef struct oct_node {
    int32_t first;    /* interior: the first of its 8 children (octant c = x + 2y + 4z is first + c); leaf: first slot in prims */
    int32_t count;    /* leaf: how many primitives; interior: −1 */
} oct_node;

struct rs_octree {
    rs_vec3 lo, hi;         /* the root cell: the bounded primitives' padded box */
    rs_vec3 ext;            /* hi − lo */
    double unit;            /* 2^−D: one lattice step, as a fraction of the root */
    rs_vec3 to_lattice;     /* 2^D / ext, per axis */
    int max_depth;          /* D: the finest lattice has 2^D steps per axis */
    int leaf_prims;
    oct_node *nodes;
    int n_nodes, n_leaves, n_empty, depth, max_leaf;
    int32_t *prims;         /* primitive indices, leaf by leaf, ascending within a leaf */
    long n_refs;
    int32_t *unbounded;     /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
};

/* The boundary at `lattice` (0 .. 2^D) of axis a: the same expression everywhere. */
static inline double boundary(const rs_octree *o, int a, long lattice)
{
    return rs_vget(o->lo, a) + (rs_vget(o->ext, a) * ((double)lattice * o->unit));
}

typedef struct builder {
    rs_octree *oct;
    double (*plo)[3], (*phi)[3];
    int32_t *index;
    int32_t *arena;
    long arena_top, arena_cap;
    int cap_nodes;
    long cap_refs;
    bool oom, full;
} builder;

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

static int new_nodes(builder *b, int n)
{
    rs_octree *o = b->oct;
    if (o->n_nodes + n > b->cap_nodes) {
        const int cap = (b->cap_nodes * 2) + n;
        oct_node *grown = realloc(o->nodes, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return -1;
        }
        o->nodes = grown;
        b->cap_nodes = cap;
    }
    const int first = o->n_nodes;
    o->n_nodes += n;
    return first;
}

static void make_leaf(builder *b, int ni, long at, int n, int depth)
{
    rs_octree *o = b->oct;
    if (o->n_refs + n > b->cap_refs) {
        const long cap = (b->cap_refs * 2) + n;
        int32_t *grown = realloc(o->prims, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return;
        }
        o->prims = grown;
        b->cap_refs = cap;
    }
    o->nodes[ni].first = (int32_t)o->n_refs;
    o->nodes[ni].count = n;
    for (int k = 0; k < n; k++) o->prims[o->n_refs++] = b->index[b->arena[at + k]];
    o->n_leaves++;
    o->n_empty += n == 0;
    if (n > o->max_leaf) o->max_leaf = n;
    if (depth > o->depth) o->depth = depth;
}

/* Builds node ni, the cell at depth `depth` with coordinates c, over the n slots at
 * arena offset `at`. */
static void build_node(builder *b, int ni, long at, int n, int depth, const long c[3])
{
    rs_octree *o = b->oct;
    if (n <= o->leaf_prims || depth >= o->max_depth || b->full) {
        make_leaf(b, ni, at, n, depth);
        return;
    }
    /* The cell's middle planes, on the lattice. */
    const int shift = o->max_depth - depth - 1;
    double mid[3];
    for (int a = 0; a < 3; a++) mid[a] = boundary(o, a, ((2 * c[a]) + 1) << shift);
    const long lists = arena_push(b, 8L * n);
    if (lists < 0) return;
    int count[8] = {0};
    for (int k = 0; k < n; k++) {
        const int32_t slot = b->arena[at + k];
        /* Touching a middle plane counts as both sides. */
        int lo_side[3], hi_side[3];
        for (int a = 0; a < 3; a++) {
            lo_side[a] = b->plo[slot][a] <= mid[a] ? 0 : 1;
            hi_side[a] = b->phi[slot][a] >= mid[a] ? 1 : 0;
        }
        for (int z = lo_side[2]; z <= hi_side[2]; z++)
            for (int y = lo_side[1]; y <= hi_side[1]; y++)
                for (int x = lo_side[0]; x <= hi_side[0]; x++) {
                    const int octant = x + (2 * y) + (4 * z);
                    b->arena[lists + ((long)octant * n) + count[octant]++] = slot;
                }
    }
    long total = 0;
    bool progress = false;
    for (int q = 0; q < 8; q++) {
        total += count[q];
        progress = progress || count[q] < n;
    }
    if (!progress || o->n_refs + total > OCT_MAX_REFS) {
        b->full = b->full || o->n_refs + total > OCT_MAX_REFS;
        b->arena_top = lists;
        make_leaf(b, ni, at, n, depth);
        return;
    }
    const int first = new_nodes(b, 8);
    if (first < 0) return;
    o->nodes[ni].first = first;
    o->nodes[ni].count = -1;
    for (int q = 0; q < 8 && !b->oom; q++) {
        const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
        build_node(b, first + q, lists + ((long)q * n), count[q], depth + 1, cc);
    }
    b->arena_top = lists;
}

rs_octree *rs_octree_build(const rs_scene *scene, int max_depth, int leaf_prims, rs_error *err)
{
    if (max_depth == 0) max_depth = OCT_DEFAULT_DEPTH;
    if (leaf_prims == 0) leaf_prims = OCT_DEFAULT_LEAF;
    if (max_depth < 1 || max_depth > OCT_MAX_DEPTH || leaf_prims < 1 || leaf_prims > 1000000) {
        rs_error_set(err, 2, NULL, NULL, "octree depth wants 1 to %d and leaf size 1 to 1000000, got %d and %d",
                     OCT_MAX_DEPTH, max_depth, leaf_prims);
        return NULL;
    }
    rs_octree *o = calloc(1, sizeof *o);
    builder b;
    memset(&b, 0, sizeof b);
    b.oct = o;
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    b.plo = malloc(np * sizeof *b.plo);
    b.phi = malloc(np * sizeof *b.phi);
    b.index = malloc(np * sizeof *b.index);
    b.arena_cap = 9L * (long)np;
    b.arena = malloc((size_t)b.arena_cap * sizeof *b.arena);
    if (o != NULL) o->unbounded = malloc(np * sizeof *o->unbounded);
    if (o == NULL || b.plo == NULL || b.phi == NULL || b.index == NULL || b.arena == NULL || o->unbounded == NULL)
        goto oom;
    o->max_depth = max_depth;
    o->leaf_prims = leaf_prims;
    const double pad = rs_accel_scene_pad(scene);
    o->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    o->hi = rs_neg(o->lo);
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 a, c;
        if (!rs_accel_padded_bounds(scene, k, pad, &a, &c)) {
            o->unbounded[o->n_unbounded++] = k;
            continue;
        }
        const int slot = o->n_bounded++;
        b.plo[slot][0] = a.x; b.plo[slot][1] = a.y; b.plo[slot][2] = a.z;
        b.phi[slot][0] = c.x; b.phi[slot][1] = c.y; b.phi[slot][2] = c.z;
        b.index[slot] = k;
        b.arena[slot] = slot;
        o->lo = rs_vmin(o->lo, a);
        o->hi = rs_vmax(o->hi, c);
    }
    b.arena_top = o->n_bounded;
    if (o->n_bounded > 0) {
        rs_pad_box(&o->lo, &o->hi);
        o->ext = rs_sub(o->hi, o->lo);
        o->unit = ldexp(1.0, -max_depth);
        o->to_lattice = rs_v3(ldexp(1.0, max_depth) / o->ext.x, ldexp(1.0, max_depth) / o->ext.y,
                              ldexp(1.0, max_depth) / o->ext.z);
        b.cap_nodes = o->n_bounded + 9;
        b.cap_refs = 2L * o->n_bounded;
        o->nodes = malloc((size_t)b.cap_nodes * sizeof *o->nodes);
        o->prims = malloc((size_t)b.cap_refs * sizeof *o->prims);
        if (o->nodes == NULL || o->prims == NULL) goto oom;
        new_nodes(&b, 1);
        const long root[3] = {0, 0, 0};
        build_node(&b, 0, 0, o->n_bounded, 0, root);
        if (b.oom) goto oom;
    } else {
        o->lo = o->hi = o->ext = rs_v3(0, 0, 0);
    }
    free(b.plo);
    free(b.phi);
    free(b.index);
    free(b.arena);
    return o;
oom:
    free(b.plo);
    free(b.phi);
    free(b.index);
    free(b.arena);
    rs_octree_destroy(o);
    rs_error_set(err, 1, NULL, NULL, "out of memory building the octree");
    return NULL;
}

void rs_octree_destroy(rs_octree *o)
{
    if (o == NULL) return;
    free(o->nodes);
    free(o->prims);
    free(o->unbounded);
    free(o);
}

size_t rs_octree_memory(const rs_octree *o)
{
    return sizeof *o + ((size_t)o->n_nodes * sizeof *o->nodes) + ((size_t)o->n_refs * sizeof *o->prims) +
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
    rs_step_int(out, "references", o->n_refs);
    rs_step_num(out, "references_per_prim", o->n_bounded > 0 ? (double)o->n_refs / o->n_bounded : 0.0);
    rs_step_int(out, "max_prims_in_leaf", o->max_leaf);
    rs_step_int(out, "mailbox_slots", OCT_MAILBOX);
    rs_step_int(out, "unbounded", o->n_unbounded);
    rs_step_int(out, "bytes", (long)rs_octree_memory(o));
}

/* ---- the walk, leaf to neighbouring leaf ---- */

typedef struct oct_walk {
    const rs_octree *oct;
    rs_vec3 P0, V, inv;
    long K[3];                    /* the lattice point the next leaf must hold */
    int path[OCT_MAX_DEPTH + 1];  /* node indices from the root to the current leaf */
    int depth;                    /* the current leaf's depth (path[depth] is the leaf); −1 before the first */
    double t;                     /* where the next leaf is entered */
    double t_end;                 /* where the ray leaves the root (conservative) */
    int exit_axis;                /* the face the next leaf was reached through, −1 for the entry */
    long steps, max_steps;
    bool done;
} oct_walk;

typedef struct oct_cell {
    int node, depth;
    long c[3];                    /* integer coordinates at its depth */
    rs_vec3 lo, hi;
    double t_entry, t_exit;
    int exit_axis;                /* the face the ray leaves by: 0, 1, 2 (its sign is V's); −1: leaves the octree */
    int via_axis;                 /* the face of the previous leaf it came in by, −1 at the entry */
    int ancestor, ancestor_depth; /* where the search for it started (the lowest common ancestor) */
    int up, down;                 /* levels climbed from the previous leaf, and descended */
    long K[3];                    /* the lattice point it was found by */
    rs_step *step;
} oct_cell;

static const char *const faces[2][3] = {{"-x", "-y", "-z"}, {"+x", "+y", "+z"}};

RS_TWIN bool walk_begin(oct_walk *w, const rs_octree *o, const rs_ray *ray, rs_vec3 inv)
{
    double t_in = 0.0, t_out = 0.0;
    if (o->n_nodes == 0 || !rs_ray_box(ray->P0, inv, o->lo, o->hi, &t_in, &t_out)) return false;
    w->oct = o;
    w->P0 = ray->P0;
    w->V = ray->V;
    w->inv = inv;
    w->t = t_in;
    w->t_end = t_out;
    w->depth = -1;
    w->path[0] = 0;
    w->exit_axis = -1;
    w->done = false;
    w->steps = 0;
    w->max_steps = (3L << (o->max_depth + 1)) + 8;   /* more leaves than a ray can cross */
    /* The entry point (P0 itself from inside) on the lattice, clamped into the root. */
    const rs_vec3 P = t_in > 0.0 ? rs_ray_at(ray->P0, ray->V, t_in) : ray->P0;
    const long top = (1L << o->max_depth) - 1;
    for (int a = 0; a < 3; a++) {
        double f = floor((rs_vget(P, a) - rs_vget(o->lo, a)) * rs_vget(o->to_lattice, a));
        f = f < 0.0 ? 0.0 : f > (double)top ? (double)top : f;
        w->K[a] = (long)f;
    }
    return true;
}

/* The next leaf along the ray: found from the lowest common ancestor of the current
 * leaf and the lattice point w->K, or false once the ray has left the octree. */
RS_TWIN bool walk_next(oct_walk *w, oct_cell *c, rs_stats *stats)
{
    if (w->done || w->steps++ >= w->max_steps) return false;
    const rs_octree *o = w->oct;
    const int D = o->max_depth;
    /* Climb while the ancestor does not contain K (the root always does). */
    int d = w->depth < 0 ? 0 : w->depth;
    const int from = w->depth;
    while (d > 0) {
        const int shift = D - d;
        /* The ancestor at depth d holds K when K's top d bits are its coordinates:
         * those of the current leaf's at depth d. */
        bool inside = true;
        for (int a = 0; a < 3; a++) inside = inside && (w->K[a] >> shift) == (c->c[a] >> (w->depth - d));
        if (inside) break;
        d--;
    }
    c->ancestor = w->path[d];
    c->ancestor_depth = d;
    c->up = from < 0 ? 0 : from - d;
    /* Descend by K's bits. */
    int node = w->path[d];
    while (o->nodes[node].count < 0) {
        const int shift = D - d - 1;
        const int octant = (int)(((w->K[0] >> shift) & 1) | (((w->K[1] >> shift) & 1) << 1) | (((w->K[2] >> shift) & 1) << 2));
        node = o->nodes[node].first + octant;
        w->path[++d] = node;
        if (stats != NULL) stats->node_visits++;
    }
    c->down = d - c->ancestor_depth;
    w->depth = d;
    c->node = node;
    c->depth = d;
    c->via_axis = w->exit_axis;
    for (int a = 0; a < 3; a++) {
        c->K[a] = w->K[a];
        c->c[a] = w->K[a] >> (D - d);
    }
    c->lo = rs_v3(boundary(o, 0, c->c[0] << (D - d)), boundary(o, 1, c->c[1] << (D - d)), boundary(o, 2, c->c[2] << (D - d)));
    c->hi = rs_v3(boundary(o, 0, (c->c[0] + 1) << (D - d)), boundary(o, 1, (c->c[1] + 1) << (D - d)),
                  boundary(o, 2, (c->c[2] + 1) << (D - d)));
    c->t_entry = w->t;
    /* The exit face: the first crossing of a face the ray moves toward (±0 never crosses). */
    double t_face[3];
    for (int a = 0; a < 3; a++) {
        const double v = rs_vget(w->V, a);
        t_face[a] = v > 0.0 ? (rs_vget(c->hi, a) - rs_vget(w->P0, a)) * rs_vget(w->inv, a)
                  : v < 0.0 ? (rs_vget(c->lo, a) - rs_vget(w->P0, a)) * rs_vget(w->inv, a) : INFINITY;
    }
    const int axis = t_face[0] <= t_face[1] ? (t_face[0] <= t_face[2] ? 0 : 2) : (t_face[1] <= t_face[2] ? 1 : 2);
    double t_exit = t_face[axis];
    if (t_exit < c->t_entry) t_exit = c->t_entry;
    /* The lattice point just past the face. */
    const long span = 1L << (D - d), top = (1L << D) - 1;
    const double v = rs_vget(w->V, axis);
    const long next = v > 0.0 ? (c->c[axis] + 1) * span : (c->c[axis] * span) - 1;
    if (!(t_exit < INFINITY) || next < 0 || next > top || t_exit > w->t_end) {
        c->exit_axis = -1;
        c->t_exit = t_exit < w->t_end ? t_exit : (w->t_end > c->t_entry ? w->t_end : c->t_entry);
        w->done = true;
        return true;
    }
    c->exit_axis = axis;
    c->t_exit = t_exit;
    const rs_vec3 P = rs_ray_at(w->P0, w->V, t_exit);
    for (int a = 0; a < 3; a++) {
        if (a == axis) {
            w->K[a] = next;
            continue;
        }
        double f = floor((rs_vget(P, a) - rs_vget(o->lo, a)) * rs_vget(o->to_lattice, a));
        const double first = (double)(c->c[a] * span), last = (double)(((c->c[a] + 1) * span) - 1);
        f = f < first ? first : f > last ? last : f;
        w->K[a] = (long)f;
    }
    w->exit_axis = axis;
    w->t = t_exit;
    return true;
}

static RS_COLD rs_step *record_cell(rs_trace *tr, const oct_walk *w, const oct_cell *c, const rs_octree *o)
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
    rs_step_str(s, "exit_face", c->exit_axis >= 0 ? faces[rs_vget(w->V, c->exit_axis) > 0.0][c->exit_axis] : NULL);
    /* How this leaf was found: from the previous leaf's exit face (or the entry
     * point), its lattice point, climbing to the common ancestor and descending. */
    rs_step *f = rs_step_obj(s, "found");
    rs_step_str(f, "from", c->via_axis >= 0 ? "neighbour" : "entry");
    rs_step_str(f, "via_face", c->via_axis >= 0 ? faces[rs_vget(w->V, c->via_axis) > 0.0][c->via_axis] : NULL);
    const long K[3] = {c->K[0], c->K[1], c->K[2]};
    rs_step_ints(f, "lattice", K, 3);
    rs_step_int(f, "lattice_size", 1L << o->max_depth);
    rs_step_int(f, "ancestor", c->ancestor);
    rs_step_int(f, "ancestor_depth", c->ancestor_depth);
    rs_step_int(f, "up", c->up);
    rs_step_int(f, "down", c->down);
    return s;
}

static RS_COLD void record_prims(rs_step *s, const int32_t *refs, int n)
{
    rs_step_ints(s, "prims", NULL, 0);
    for (int r = 0; r < n; r++) rs_step_push_int(s, "prims", refs[r]);
    rs_step_ints(s, "tested", NULL, 0);
    rs_step_ints(s, "skipped", NULL, 0);
}

static RS_COLD void record_mailbox(rs_step *s, int32_t k, bool skipped)
{
    rs_step_push_int(s, skipped ? "skipped" : "tested", k);
}

static RS_COLD void record_cell_end(rs_trace *tr, rs_step *s, const oct_cell *c, const rs_hit *hit, bool stop)
{
    rs_step_num(s, "min_t", hit->t);
    if (hit->prim >= 0) rs_step_int(s, "closest", hit->prim);
    else rs_step_null(s, "closest");
    rs_step_bool(s, "hit_in_cell", stop && hit->prim >= 0);
    rs_step_str(s, "decision", stop ? "stop" : c->exit_axis < 0 ? "leave" : "next");
    rs_trace_close(tr);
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

RS_TWIN bool octree_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                              rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_octree *o = accel->octree;
    for (int k = 0; k < o->n_unbounded; k++) rs_accel_try_prim(scene, o->unbounded[k], ray, m, hit, stats, tr);
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    oct_walk w;
    if (!walk_begin(&w, o, ray, inv)) {
        if (RS_TRACING(tr) && o->n_nodes > 0) record_miss(tr, o);
        return hit->prim >= 0;
    }
    int32_t mailbox[OCT_MAILBOX];
    memset(mailbox, 0xff, sizeof mailbox);
    oct_cell c;
    memset(&c, 0, sizeof c);
    while (walk_next(&w, &c, stats)) {
        if (stats != NULL) stats->node_visits++;
        const oct_node *leaf = &o->nodes[c.node];
        rs_step *s = NULL;
        if (RS_TRACING(tr)) {
            s = record_cell(tr, &w, &c, o);
            record_prims(s, o->prims + leaf->first, leaf->count);
        }
        for (int r = 0; r < leaf->count; r++) {
            const int32_t k = o->prims[leaf->first + r];
            int32_t *slot = &mailbox[k & (OCT_MAILBOX - 1)];
            const bool skipped = *slot == k;
            if (RS_TRACING(tr)) record_mailbox(s, k, skipped);
            if (skipped) continue;
            *slot = k;
            rs_accel_try_prim(scene, k, ray, m, hit, stats, tr);
        }
        /* The next leaf is entered at t_exit: past min_t, it cannot hold a nearer hit. */
        const bool stop = rs_beyond_min_t(c.t_exit, hit->t);
        if (RS_TRACING(tr)) record_cell_end(tr, s, &c, hit, stop);
        if (stop) break;
    }
    return hit->prim >= 0;
}

int rs_octree_locate(const rs_octree *o, rs_vec3 P, rs_step *cell, rs_trace *tr)
{
    if (o->n_nodes == 0 || P.x < o->lo.x || P.y < o->lo.y || P.z < o->lo.z || P.x > o->hi.x || P.y > o->hi.y ||
        P.z > o->hi.z) {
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
        const bool leaf = o->nodes[node].count >= 0;
        rs_step *s = rs_trace_step(tr, "octree.locate");
        rs_step_int(s, "node", node);
        rs_step_int(s, "depth", depth);
        rs_step_ints(s, "cell", c, 3);
        rs_step_vec(s, "min", rs_v3(boundary(o, 0, c[0] << shift), boundary(o, 1, c[1] << shift), boundary(o, 2, c[2] << shift)));
        rs_step_vec(s, "max", rs_v3(boundary(o, 0, (c[0] + 1) << shift), boundary(o, 1, (c[1] + 1) << shift),
                                    boundary(o, 2, (c[2] + 1) << shift)));
        rs_step_vec(s, "P", P);
        rs_step_ints(s, "lattice", K, 3);
        rs_step_bool(s, "leaf", leaf);
        if (leaf) {
            const oct_node *n = &o->nodes[node];
            rs_step_ints(s, "prims", NULL, 0);
            for (int k = 0; k < n->count; k++) rs_step_push_int(s, "prims", o->prims[n->first + k]);
            rs_step_bool(cell, "inside", true);
            rs_step_int(cell, "node", node);
            rs_step_int(cell, "depth", depth);
            rs_step_ints(cell, "prims", NULL, 0);
            for (int k = 0; k < n->count; k++) rs_step_push_int(cell, "prims", o->prims[n->first + k]);
            return node;
        }
        /* The octant: the point's next bit on each axis (lecture: compare with the middle planes). */
        const int octant = (int)(((K[0] >> (shift - 1)) & 1) | (((K[1] >> (shift - 1)) & 1) << 1) |
                                 (((K[2] >> (shift - 1)) & 1) << 2));
        rs_step_int(s, "octant", octant);
        node = o->nodes[node].first + octant;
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

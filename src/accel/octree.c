/* octree.c: an octree: the scene's box cut into 8 octants, and each octant again
 * where it holds too many primitives; a ray walks from leaf to neighbouring leaf.
 * Lesson 17: "adaptive cells: fewer cells than a uniform grid where the scene is
 * empty, but finding the next cell along the ray costs more".
 *
 * Choices, stated:
 *  - Subdivision: a cell holding more than `leaf_prims` primitives (default 8) is
 *    split into its 8 octants, down to `max_depth` (default 10; the root is depth 0),
 *    unless every octant would hold all of them (nothing would be gained) or they
 *    would list each primitive more than 4 times on average (a flat cell's triangles lie
 *    in both halves of its thin axis at every depth: nothing is separated). Planes
 *    (unbounded) are tested for every ray, before the walk.
 *  - A cap on references: triangles sharing a vertex (a fan: an OBJ face of many
 *    vertices) are slivers that every leaf along them lists, n² references for n of
 *    them (10^3 took 584 MB). A first tree listing more than 8 references a primitive
 *    (8·8/leaf_prims for smaller leaves) beyond 65536 is abandoned as soon as it does,
 *    and built again with each path's duplication bounded: a cell splits only while
 *    the product, over the splits above and its own, of (references made)/(primitives
 *    split) stays within max(4, 65536/N). By induction each subtree then lists at most
 *    that bound over its path's product times its primitives: the tree at most
 *    max(4N, 65536) references. Scenes within the first cap get the tree the rules
 *    above make, unchanged.
 *  - Indexing: a primitive goes to every octant its padded bounds touch
 *    (rs_accel_padded_bounds), as in the grid, except that a triangle whose box reaches
 *    across two of the middle planes or more goes only to the octants it meets grown
 *    by the scene margin `pad` (the separating-axis test of tribox.h, safe from
 *    rounding). Across one middle plane only, it is tested too unless its box lies
 *    inside the cell on the other two axes (then it meets that plane inside the cell,
 *    so both halves: no test); a triangle larger than the cell may cross the plane
 *    only outside it. Exactness needs only that every leaf a hit point
 *    can be attributed to within the walk's rounding lists the primitive, the premise
 *    of the padded boxes, whose margin pad (10^-9 of the scene) stands for that
 *    rounding: a triangle is still listed in every leaf it misses by less than pad, as
 *    it was in every leaf its padded box, a larger region, touched.
 *  - Cells are addressed on the finest lattice, 2^max_depth steps per axis: a cell at
 *    depth d with integer coordinates (i, j, k) spans lattice [i·2^(D−d), (i+1)·2^(D−d))
 *    on x, and so on; its boundaries are min + ext·(lattice / 2^D), computed the same
 *    way when building and tracing. The walk takes a face's crossing from constants of
 *    the ray, (min − P0)/V + lattice·(ext·2^−D/V), within rounding of the crossing of
 *    that boundary, and the exit point's lattice coordinate likewise.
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
 *  - Nodes are one int32_t each (8 siblings in half a cache line); an empty leaf is
 *    known from its node alone, a nonempty one's count heads its primitives.
 *  - A root holding 4096 primitives or more builds its octants on two threads, in two
 *    runs of about equal counts, and joins them into the very tree (node numbers and
 *    all) that one thread builds: see build_octants_on_two_threads.
 *  - Mailbox and exactness as in the grid (grid.c): a 64-slot direct-mapped table of
 *    recent primitive ids on the stack; the walk stops after the leaf whose exit is at
 *    or beyond min_t. */
#include "accel_int.h"
#include "cell_search.h"
#include "tri4.h"
#include "tribox.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define OCT_DEFAULT_DEPTH 10
#define OCT_MAX_DEPTH 16
#define OCT_DEFAULT_LEAF 8
#define OCT_DEFAULT_FORK_MIN 4096   /* a root with this many primitives builds its octants on two threads */
#define OCT_MAX_REFS (1L << 26)
#define OCT_REFS_PER_PRIM 8         /* a first tree listing more than this many references a primitive... */
#define OCT_REFS_SLACK (1L << 16)   /* ...beyond 65536 of them (512 KB: small scenes never)... */
#define OCT_PATH_DUPLICATION 4.0    /* ...is built again with each path's duplication bounded by this */
#define OCT_SEPARATES 4             /* a split listing each primitive more often than this on average
                                       separates nothing: the cell stays a leaf */

/* A leaf's primitives are rs_cell_refs (cell_search.h), after a header slot whose
 * `prim` holds their count (and whose tri is −1). */
typedef rs_cell_ref oct_ref;

/* A node is one int32_t, so that a block of 8 siblings is half a cache line: interior,
 * the index (≥ 1) of the first of its 8 children (octant q = x + 2y + 4z is first + q);
 * leaf, ~h (negative) for its header slot h in refs. Every empty leaf is ~0 = −1: its
 * header is refs[0], whose count is 0, and the walk knows it empty without a load. */
typedef int32_t oct_node;
#define OCT_EMPTY (~(int32_t)0)

static inline bool is_interior(oct_node n) { return n > 0; }

struct rs_octree {
    rs_vec3 lo, hi;         /* the root cell: the bounded primitives' padded box */
    rs_vec3 ext;            /* hi − lo */
    double unit;            /* 2^−D: one lattice step, as a fraction of the root */
    rs_vec3 to_lattice;     /* 2^D / ext, per axis */
    double axis_lo[3], axis_ext[3], axis_to_lattice[3];   /* lo, ext and to_lattice by axis, for loops over axes */
    int max_depth;          /* D: the finest lattice has 2^D steps per axis */
    int leaf_prims;
    oct_node *nodes;
    void *node_block;       /* the finished nodes' memory: 64-byte aligned and shifted by 7 nodes, so
                               that every block of 8 siblings (first = 1 + 8k) lies in one half of a cache line */
    int n_nodes, n_leaves, n_empty, depth, max_leaf;
    oct_ref *refs;          /* the leaves' primitives, leaf by leaf, ascending within a leaf */
    rs_edges_pre *pre;      /* per triangle of the scene: its ray-free part of the edge test */
    int n_pre;
    long n_refs;            /* slots in refs, headers included */
    long n_listed;          /* references: primitives listed in leaves, over all leaves */
    int32_t *unbounded;     /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
};

/* A leaf's primitives: how many, and their slots (after the header). */
static inline int leaf_count(const rs_octree *o, oct_node n) { return o->refs[~n].prim; }
static inline const oct_ref *leaf_refs(const rs_octree *o, oct_node n) { return o->refs + ~n + 1; }

/* The boundary at `lattice` (0 .. 2^D) of axis a: the same expression everywhere. */
static inline double boundary(const rs_octree *o, int a, long lattice)
{
    return o->axis_lo[a] + (o->axis_ext[a] * ((double)lattice * o->unit));
}

typedef struct builder {
    rs_octree *oct;
    const rs_scene *scene;
    double pad;               /* the scene margin: an octant lists a triangle it misses by less */
    double (*plo)[3], (*phi)[3];
    int32_t *index;
    int32_t *tame;            /* per slot: rs_tri_of_tame of its primitive, computed once */
    int32_t *arena;
    long arena_top, arena_cap;
    int cap_nodes;
    long cap_refs;
    int fork_min;             /* a root holding this many or more builds its octants on two threads */
    long ref_cap;             /* first build: more references than this abandons it (over) */
    double dup_cap;           /* second build: a path's duplication (references over primitives) stays within
                                 this; 0 in the first */
    bool oom, full, over;
} builder;

/* The build's own arrays (the octree keeps none of them). */
static void free_builder(builder *b)
{
    free(b->plo);
    free(b->phi);
    free(b->index);
    free(b->tame);
    free(b->arena);
}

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
    if (b->over) return;   /* the first build is abandoned: nothing more is written */
    if (o->n_refs + n + 1 > b->cap_refs) {
        const long cap = (b->cap_refs * 2) + n + 1;
        oct_ref *grown = realloc(o->refs, (size_t)cap * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return;
        }
        o->refs = grown;
        b->cap_refs = cap;
    }
    if (n == 0) {
        o->nodes[ni] = OCT_EMPTY;
    } else {
        o->nodes[ni] = ~(int32_t)o->n_refs;
        o->refs[o->n_refs].prim = n;
        o->refs[o->n_refs++].tri = -1;
    }
    for (int k = 0; k < n; k++) {
        const int32_t slot = b->arena[at + k];
        o->n_listed++;
        o->refs[o->n_refs].prim = b->index[slot];
        o->refs[o->n_refs++].tri = b->tame[slot];
    }
    o->n_leaves++;
    o->n_empty += n == 0;
    b->over = b->ref_cap > 0 && o->n_listed > b->ref_cap;
    if (n > o->max_leaf) o->max_leaf = n;
    if (depth > o->depth) o->depth = depth;
}

static void build_octants_on_two_threads(builder *b, int first, long lists, int n, const int count[8],
                                         const long c[3], double dup);

/* Builds node ni, the cell at depth `depth` with coordinates c, over the n slots at
 * arena offset `at`; dup: the references its ancestors' splits made of each
 * primitive (the product of their total/n along the path, 1 at the root). */
static void build_node(builder *b, int ni, long at, int n, int depth, const long c[3], double dup)
{
    rs_octree *o = b->oct;
    if (b->over) return;
    if (n <= o->leaf_prims || depth >= o->max_depth || b->full) {
        make_leaf(b, ni, at, n, depth);
        return;
    }
    /* The cell's middle planes, on the lattice. */
    const int shift = o->max_depth - depth - 1;
    double mid[3];
    double cell_lo[3], cell_hi[3];
    for (int a = 0; a < 3; a++) {
        mid[a] = boundary(o, a, ((2 * c[a]) + 1) << shift);
        cell_lo[a] = boundary(o, a, (2 * c[a]) << shift);
        cell_hi[a] = boundary(o, a, ((2 * c[a]) + 2) << shift);
    }
    const long lists = arena_push(b, 8L * n);
    if (lists < 0) return;
    /* The octants' boxes (boundary(), as the cells' min and max everywhere), grown by
     * pad, for the triangle-box test. */
    double oc[8][3], oh[8][3];
    for (int q = 0; q < 8; q++) {
        rs_vec3 lo, hi;
        const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
        lo = rs_v3(boundary(o, 0, cc[0] << shift), boundary(o, 1, cc[1] << shift), boundary(o, 2, cc[2] << shift));
        hi = rs_v3(boundary(o, 0, (cc[0] + 1) << shift), boundary(o, 1, (cc[1] + 1) << shift),
                   boundary(o, 2, (cc[2] + 1) << shift));
        rs_tribox_box(lo, hi, b->pad, oc[q], oh[q]);
    }
    int count[8] = {0};
    for (int k = 0; k < n; k++) {
        const int32_t slot = b->arena[at + k];
        /* Touching a middle plane counts as both sides. */
        int lo_side[3], hi_side[3];
        for (int a = 0; a < 3; a++) {
            lo_side[a] = b->plo[slot][a] <= mid[a] ? 0 : 1;
            hi_side[a] = b->phi[slot][a] >= mid[a] ? 1 : 0;
        }
        /* A triangle whose box reaches across two middle planes or more goes only to
         * the octants it meets (rs_tribox_meets, the octant grown by pad). Across one
         * plane only, it meets both halves when its box lies inside the cell on the two
         * other axes (it meets that plane somewhere, and there inside the cell); a
         * triangle larger than the cell may cross the plane only outside it, so it is
         * tested too. */
        const int wide = (hi_side[0] > lo_side[0]) + (hi_side[1] > lo_side[1]) + (hi_side[2] > lo_side[2]);
        bool inside = wide == 1;   /* only asked across one plane */
        for (int a = 0; a < 3 && inside; a++) inside = b->plo[slot][a] >= cell_lo[a] && b->phi[slot][a] <= cell_hi[a];
        const int32_t tri = wide >= 2 || (wide == 1 && !inside) ? rs_tri_of(b->scene, b->index[slot]) : -1;
        rs_tribox tb;
        if (tri >= 0) {
            const rs_tri *t = &b->scene->tris[tri];
            rs_tribox_init(&tb, b->scene->vertices[t->v[0]], b->scene->vertices[t->v[1]], b->scene->vertices[t->v[2]]);
        }
        for (int z = lo_side[2]; z <= hi_side[2]; z++)
            for (int y = lo_side[1]; y <= hi_side[1]; y++)
                for (int x = lo_side[0]; x <= hi_side[0]; x++) {
                    const int octant = x + (2 * y) + (4 * z);
                    if (tri >= 0 && !rs_tribox_meets(&tb, oc[octant], oh[octant])) continue;
                    b->arena[lists + ((long)octant * n) + count[octant]++] = slot;
                }
    }
    long total = 0;
    bool progress = false;
    for (int q = 0; q < 8; q++) {
        total += count[q];
        progress = progress || count[q] < n;
    }
    /* The second build's bound: along any path the splits multiply a primitive's
     * references by at most dup_cap, so that the leaves hold at most dup_cap times the
     * primitives (each child's share of the bound is its share of the references). */
    const double child_dup = dup * ((double)total / n);
    if (b->dup_cap > 0.0 && child_dup > b->dup_cap) progress = false;
    /* Nor does a split separate when its octants list each primitive more than
     * OCT_SEPARATES times on average (more than half of them): a flat cell's
     * triangles, all in both halves of its thin axis, at every depth. */
    if (total > OCT_SEPARATES * (long)n) progress = false;
    if (!progress || o->n_refs + total > OCT_MAX_REFS) {
        b->full = b->full || o->n_refs + total > OCT_MAX_REFS;
        b->arena_top = lists;
        make_leaf(b, ni, at, n, depth);
        return;
    }
    const int first = new_nodes(b, 8);
    if (first < 0) return;
    o->nodes[ni] = first;
    if (depth == 0 && b->fork_min > 0 && n >= b->fork_min) {
        build_octants_on_two_threads(b, first, lists, n, count, c, child_dup);
    } else {
        for (int q = 0; q < 8 && !b->oom; q++) {
            const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
            build_node(b, first + q, lists + ((long)q * n), count[q], depth + 1, cc, child_dup);
        }
    }
    b->arena_top = lists;
}

/* ---- a large root's octants on two threads ----
 * The octants from `from` to 7 go to a job with its own arena, nodes and refs (a copy
 * of the octree's constants in `part`); this thread builds octants 0 .. from − 1 as
 * usual, then appends the job's nodes and refs after its own. Built one after the
 * other, the octants' subtrees take the same places: octant `from`'s first block of
 * children comes right after the last of octant from − 1's, and so do its leaves'
 * slots. So the tree, its node numbers and its refs are those of the one-thread build,
 * byte for byte (below OCT_MAX_REFS, which each part checks alone). */
typedef struct oct_job {
    builder b;
    rs_octree part;     /* its nodes: 0 .. 7 − from stand for octants from .. 7, then their subtrees */
    int from, n;        /* octant q's list is at (q − from)·n in its arena */
    int count[8];
    long c[3];          /* the root's coordinates: 0, 0, 0 */
    double dup;         /* the octants' duplication (build_node's dup) */
} oct_job;

static void *run_job(void *arg)
{
    oct_job *j = arg;
    for (int q = j->from; q < 8 && !j->b.oom; q++) {
        const long cc[3] = {(2 * j->c[0]) + (q & 1), (2 * j->c[1]) + ((q >> 1) & 1), (2 * j->c[2]) + ((q >> 2) & 1)};
        build_node(&j->b, q - j->from, (long)(q - j->from) * j->n, j->count[q], 1, cc, j->dup);
    }
    return NULL;
}

static bool start_job(const builder *b, oct_job *j, int from, long lists, int n, const int count[8], const long c[3])
{
    memset(j, 0, sizeof *j);
    const int octants = 8 - from;
    j->part = *b->oct;
    j->part.nodes = NULL;
    j->part.node_block = NULL;
    j->part.refs = NULL;
    j->part.pre = NULL;
    j->part.unbounded = NULL;
    j->part.n_nodes = j->part.n_leaves = j->part.n_empty = j->part.depth = j->part.max_leaf = 0;
    j->part.n_refs = j->part.n_listed = 0;
    j->b = *b;
    j->b.oct = &j->part;
    j->from = from;
    j->n = n;
    memcpy(j->count, count, sizeof j->count);
    memcpy(j->c, c, sizeof j->c);
    long listed = 0;
    for (int q = from; q < 8; q++) listed += count[q];
    j->b.arena_cap = 2L * octants * n;
    j->b.arena = malloc((size_t)j->b.arena_cap * sizeof *j->b.arena);
    j->b.cap_nodes = octants + (int)(listed / 2) + 8;
    j->part.nodes = malloc((size_t)j->b.cap_nodes * sizeof *j->part.nodes);
    j->b.cap_refs = (2 * listed) + 1;
    j->part.refs = malloc((size_t)j->b.cap_refs * sizeof *j->part.refs);
    if (j->b.arena == NULL || j->part.nodes == NULL || j->part.refs == NULL) return false;
    memcpy(j->b.arena, b->arena + lists + ((long)from * n), (size_t)octants * (size_t)n * sizeof *j->b.arena);
    j->b.arena_top = (long)octants * n;
    j->part.refs[0].prim = 0;   /* its own empty header, never copied: its empty leaves are OCT_EMPTY too */
    j->part.refs[0].tri = -1;
    j->part.n_refs = 1;
    return new_nodes(&j->b, octants) == 0;
}

static void free_job(oct_job *j)
{
    free(j->b.arena);
    free(j->part.nodes);
    free(j->part.refs);
}

/* Appends the job's nodes and refs to b's octree: its node L < 8 − from is octant
 * from + L (node first + from + L), the others follow b's; a node's first child and a
 * leaf's header move with them. */
static void merge_job(builder *b, int first, const oct_job *j)
{
    rs_octree *o = b->oct;
    const rs_octree *p = &j->part;
    const int octants = 8 - j->from;
    const int node_base = o->n_nodes - octants;     /* job node L ≥ octants: node_base + L */
    const long ref_base = o->n_refs - 1;            /* job slot h ≥ 1: ref_base + h */
    if (new_nodes(b, p->n_nodes - octants) < 0) return;
    if (o->n_refs + p->n_refs - 1 > b->cap_refs) {
        oct_ref *grown = realloc(o->refs, (size_t)(o->n_refs + p->n_refs - 1) * sizeof *grown);
        if (grown == NULL) {
            b->oom = true;
            return;
        }
        o->refs = grown;
        b->cap_refs = o->n_refs + p->n_refs - 1;
    }
    for (int L = 0; L < p->n_nodes; L++) {
        oct_node v = p->nodes[L];
        if (is_interior(v)) v += node_base;
        else if (v != OCT_EMPTY) v = ~(oct_node)(~v + ref_base);
        o->nodes[L < octants ? first + j->from + L : node_base + L] = v;
    }
    memcpy(o->refs + o->n_refs, p->refs + 1, (size_t)(p->n_refs - 1) * sizeof *o->refs);
    o->n_refs += p->n_refs - 1;
    o->n_listed += p->n_listed;
    o->n_leaves += p->n_leaves;
    o->n_empty += p->n_empty;
    if (p->depth > o->depth) o->depth = p->depth;
    if (p->max_leaf > o->max_leaf) o->max_leaf = p->max_leaf;
}

/* The root's octants, split in two runs of about equal counts: 0 .. from − 1 here,
 * from .. 7 on a second thread (or here after the first run, when no thread starts:
 * the same tree either way). */
static void build_octants_on_two_threads(builder *b, int first, long lists, int n, const int count[8], const long c[3],
                                         double dup)
{
    long total = 0, below = 0, best = -1;
    for (int q = 0; q < 8; q++) total += count[q];
    int from = 4;
    for (int q = 1; q < 8; q++) {
        below += count[q - 1];
        const long gap = labs((2 * below) - total);
        if (best < 0 || gap < best) {
            best = gap;
            from = q;
        }
    }
    oct_job *j = malloc(sizeof *j);
    if (j == NULL || !start_job(b, j, from, lists, n, count, c)) {
        if (j != NULL) free_job(j);
        free(j);
        b->oom = true;
        return;
    }
    j->dup = dup;
    pthread_t thread;
    const bool threaded = pthread_create(&thread, NULL, run_job, j) == 0;
    for (int q = 0; q < from && !b->oom; q++) {
        const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
        build_node(b, first + q, lists + ((long)q * n), count[q], 1, cc, dup);
    }
    if (threaded) pthread_join(thread, NULL);
    else run_job(j);
    b->oom = b->oom || j->b.oom;
    b->full = b->full || j->b.full;
    b->over = b->over || j->b.over;
    if (!b->oom && !b->over) merge_job(b, first, j);
    /* Each part was held to the cap alone: the one-thread build's test is on the sum. */
    b->over = b->over || (b->ref_cap > 0 && b->oct->n_listed > b->ref_cap);
    free_job(j);
    free(j);
}

rs_octree *rs_octree_build(const rs_scene *scene, int max_depth, int leaf_prims, int fork_min, double scale,
                            rs_error *err)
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
    b.scene = scene;
    b.fork_min = fork_min == 0 ? OCT_DEFAULT_FORK_MIN : fork_min;
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    b.plo = malloc(np * sizeof *b.plo);
    b.phi = malloc(np * sizeof *b.phi);
    b.index = malloc(np * sizeof *b.index);
    b.tame = malloc(np * sizeof *b.tame);
    b.arena_cap = 9L * (long)np;
    b.arena = malloc((size_t)b.arena_cap * sizeof *b.arena);
    if (o != NULL) o->unbounded = malloc(np * sizeof *o->unbounded);
    if (o == NULL || b.plo == NULL || b.phi == NULL || b.index == NULL || b.tame == NULL || b.arena == NULL ||
        o->unbounded == NULL)
        goto oom;
    o->max_depth = max_depth;
    o->leaf_prims = leaf_prims;
    const double pad = rs_accel_pad_of(scale);
    const bool tame = rs_accel_cells_tame(scale, RS_CELLS_LIMIT);   /* else no cells: every primitive for every ray */
    b.pad = pad;
    o->pre = malloc((size_t)(scene->n_tris > 0 ? scene->n_tris : 1) * sizeof *o->pre);
    if (o->pre == NULL) goto oom;
    for (int t = 0; t < scene->n_tris; t++) rs_edges_pre_of(scene, &scene->tris[t], &o->pre[t]);
    o->n_pre = scene->n_tris;
    o->lo = rs_v3(INFINITY, INFINITY, INFINITY);
    o->hi = rs_neg(o->lo);
    for (int k = 0; k < scene->n_prims; k++) {
        rs_vec3 a, c;
        if (!tame || !rs_accel_padded_bounds(scene, k, pad, &a, &c)) {
            o->unbounded[o->n_unbounded++] = k;
            continue;
        }
        const int slot = o->n_bounded++;
        b.plo[slot][0] = a.x; b.plo[slot][1] = a.y; b.plo[slot][2] = a.z;
        b.phi[slot][0] = c.x; b.phi[slot][1] = c.y; b.phi[slot][2] = c.z;
        b.index[slot] = k;
        b.tame[slot] = rs_tri_of_tame(scene, k);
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
        for (int a = 0; a < 3; a++) {
            o->axis_lo[a] = rs_vget(o->lo, a);
            o->axis_ext[a] = rs_vget(o->ext, a);
            o->axis_to_lattice[a] = rs_vget(o->to_lattice, a);
        }
        b.cap_nodes = o->n_bounded + 9;
        b.cap_refs = (2L * o->n_bounded) + 1;
        o->nodes = malloc((size_t)b.cap_nodes * sizeof *o->nodes);
        o->refs = malloc((size_t)b.cap_refs * sizeof *o->refs);
        if (o->nodes == NULL || o->refs == NULL) goto oom;
        o->refs[0].prim = 0;   /* the empty leaves' header */
        o->refs[0].tri = -1;
        /* The tree the rules above make, unless it lists more than OCT_REFS_PER_PRIM
         * references a primitive (fans of slivers, whose every leaf along a sliver lists
         * it, take n² of them): then it is abandoned as soon as it does, and built again
         * with every path's duplication bounded, which bounds the references by
         * OCT_PATH_DUPLICATION a primitive. Leaves smaller than the default need more
         * references: the cap grows as they shrink (8 / leaf_prims times). */
        const long finer = leaf_prims < OCT_DEFAULT_LEAF ? OCT_DEFAULT_LEAF / leaf_prims : 1;
        b.ref_cap = (OCT_REFS_PER_PRIM * finer * (long)o->n_bounded) + OCT_REFS_SLACK;
        for (int pass = 0; pass < 2; pass++) {
            o->n_nodes = o->n_leaves = o->n_empty = o->depth = o->max_leaf = 0;
            o->n_refs = 1;
            o->n_listed = 0;
            b.arena_top = o->n_bounded;
            b.full = b.over = false;
            new_nodes(&b, 1);
            const long root[3] = {0, 0, 0};
            build_node(&b, 0, 0, o->n_bounded, 0, root, 1.0);
            if (b.oom) goto oom;
            if (!b.over) break;
            b.ref_cap = 0;
            /* At most OCT_PATH_DUPLICATION·n references, or the slack's worth in a small
             * scene (which then still goes deep where its splits separate). */
            b.dup_cap = fmax(OCT_PATH_DUPLICATION, (double)OCT_REFS_SLACK / o->n_bounded);
        }
        if (!rs_cell_refs_renumber(&o->pre, scene->n_tris, o->refs, o->n_refs, &o->n_pre)) goto oom;
        const size_t bytes = (((size_t)o->n_nodes + 7) * sizeof *o->nodes + 63) & ~(size_t)63;
        o->node_block = aligned_alloc(64, bytes);
        if (o->node_block == NULL) goto oom;
        memcpy((oct_node *)o->node_block + 7, o->nodes, (size_t)o->n_nodes * sizeof *o->nodes);
        free(o->nodes);
        o->nodes = (oct_node *)o->node_block + 7;
    } else {
        o->lo = o->hi = o->ext = rs_v3(0, 0, 0);
    }
    free_builder(&b);
    return o;
oom:
    free_builder(&b);
    rs_octree_destroy(o);
    rs_error_set(err, 1, NULL, NULL, "out of memory building the octree");
    return NULL;
}

void rs_octree_destroy(rs_octree *o)
{
    if (o == NULL) return;
    if (o->node_block != NULL) free(o->node_block);
    else free(o->nodes);
    free(o->refs);
    free(o->pre);
    free(o->unbounded);
    free(o);
}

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

typedef struct oct_walk {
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
} oct_walk;

typedef struct oct_cell {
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
    rs_step *step;
} oct_cell;

static const char *const faces[2][3] = {{"-x", "-y", "-z"}, {"+x", "+y", "+z"}};

/* Axis a of the walk's start: the per-ray constants of its lattice planes, and the
 * entry point's lattice coordinate (a constant once inlined: the walk's state can
 * then live in registers). */
RS_TWIN void walk_axis(oct_walk *w, const rs_octree *o, int a, double P0, double V, double inv, double t)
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

RS_TWIN bool walk_begin(oct_walk *w, const rs_octree *o, const rs_ray *ray, rs_vec3 inv)
{
    double t_in = 0.0, t_out = 0.0;
    if (o->n_nodes == 0 || !rs_ray_box(ray->P0, inv, o->lo, o->hi, &t_in, &t_out)) return false;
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
RS_TWIN long face_lattice(const oct_walk *w, int a, long ca, int shift) { return (ca + w->ahead[a]) << shift; }

/* The crossing of that face, from the per-ray constants of the lattice planes
 * (face_t0, face_dt): within rounding of the crossing of the boundary
 * min + ext·(lattice / 2^D), in one multiply-add; ∞ when V_a is ±0 (that axis is
 * never crossed: ∞ + lattice·0). */
RS_TWIN double face_t(const oct_walk *w, int a, long face) { return w->face_t0[a] + ((double)face * w->face_dt[a]); }

/* The lattice coordinate just past that face: one step beyond a max boundary, below a
 * min one. */
RS_TWIN long lattice_past(const oct_walk *w, int a, long face) { return face - 1 + w->ahead[a]; }

/* The lattice coordinate on axis a of P0 + t·V (from lat0 and lat_dt), clamped into
 * the cell whose first lattice coordinate is `first` (span steps wide): clamped as a
 * double (a minimum and a maximum, no branch), then truncated (it is ≥ 0). */
RS_TWIN long lattice_at(const oct_walk *w, int a, double t, long first, double span_1)
{
    const double lo = (double)first, hi = lo + span_1;
    double x = w->lat0[a] + (w->lat_dt[a] * t);
    x = x > lo ? x : lo;   /* NaN (∞ − ∞ from an origin far outside): lo, never converted */
    x = x < hi ? x : hi;
    return (long)x;
}

/* The next leaf along the ray: found from the lowest common ancestor of the current
 * leaf and the lattice point w->K, or false once the ray has left the octree. */
RS_TWIN bool walk_next(oct_walk *w, oct_cell *c, rs_stats *stats, rs_trace *tr)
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
    /* Descend by K's bits (K's y and z pre-shifted by one and two: the octant
     * x + 2y + 4z takes three shifts and masks). */
    const long Ky = K1 << 1, Kz = K2 << 2;
    while (is_interior(n)) {
        const int shift = D - d - 1;
        const int octant = (int)(((K0 >> shift) & 1) | ((Ky >> shift) & 2) | ((Kz >> shift) & 4));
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
        c->lo = rs_v3(boundary(o, 0, c0 << shift), boundary(o, 1, c1 << shift), boundary(o, 2, c2 << shift));
        c->hi = rs_v3(boundary(o, 0, (c0 + 1) << shift), boundary(o, 1, (c1 + 1) << shift),
                      boundary(o, 2, (c2 + 1) << shift));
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

/* One leaf's part of the closest-hit loop (cell_search.h). */
RS_TWIN void search_leaf(const rs_octree *o, const rs_scene *scene, oct_node leaf, rs_step *s, int32_t *mailbox,
                         rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *count,
                         rs_trace *tr)
{
    rs_cell_search(scene, leaf_refs(o, leaf), (uint32_t)leaf_count(o, leaf), o->pre, mailbox, s, q, ray, m, hit,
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
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    oct_walk w;
    if (!walk_begin(&w, o, ray, inv)) {
        if (RS_TRACING(tr) && o->n_nodes > 0) record_miss(tr, o);
        return hit->prim >= 0;
    }
    rs_tri4_ray q;
    rs_tri4_begin(&q, ray, m, rs_tame_ray(ray));
    rs_stats count = {0, 0, 0};   /* this ray's counters, added to *stats at the end */
    int32_t mailbox[RS_MAILBOX_SLOTS];
    rs_mailbox_clear(mailbox);
    oct_cell c;   /* each field written by walk_next before it is read */
    while (walk_next(&w, &c, &count, tr)) {
        count.node_visits++;
        const oct_node leaf = c.leaf;
        rs_step *s = NULL;
        if (RS_TRACING(tr)) {
            s = record_cell(tr, &w, &c, o);
            rs_record_cell_prims(s, leaf_refs(o, leaf), (uint32_t)leaf_count(o, leaf));
            search_leaf(o, scene, leaf, s, mailbox, &q, ray, m, hit, &count, tr);
        } else if (leaf != OCT_EMPTY) {
            search_leaf_untraced(o, scene, leaf, mailbox, &q, ray, m, hit, &count);
        }
        /* The next leaf is entered at t_exit: past min_t, it cannot hold a nearer hit. */
        const bool stop = rs_beyond_min_t(c.t_exit, hit->t);
        if (RS_TRACING(tr)) rs_record_cell_end(tr, s, hit, stop, c.exit_axis < 0);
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
        const bool leaf = !is_interior(o->nodes[node]);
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
            const oct_node n = o->nodes[node];
            const oct_ref *refs = leaf_refs(o, n);
            rs_step_ints(s, "prims", NULL, 0);
            for (int k = 0; k < leaf_count(o, n); k++) rs_step_push_int(s, "prims", refs[k].prim);
            rs_step_bool(cell, "inside", true);
            rs_step_int(cell, "node", node);
            rs_step_int(cell, "depth", depth);
            rs_step_ints(cell, "prims", NULL, 0);
            for (int k = 0; k < leaf_count(o, n); k++) rs_step_push_int(cell, "prims", refs[k].prim);
            return node;
        }
        /* The octant: the point's next bit on each axis (lecture: compare with the middle planes). */
        const int octant = (int)(((K[0] >> (shift - 1)) & 1) | (((K[1] >> (shift - 1)) & 1) << 1) |
                                 (((K[2] >> (shift - 1)) & 1) << 2));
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

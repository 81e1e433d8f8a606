/* octree_build.c: building the octree: each cell split into its 8 octants where it
 * holds too many primitives (the layout is in octree_int.h, the walk in octree.c).
 * Lesson 17: "adaptive cells: fewer cells than a uniform grid where the scene is
 * empty".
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
 *  - A root holding 4096 primitives or more builds its octants on two threads, in two
 *    runs of about equal counts, and joins them into the very tree (node numbers and
 *    all) that one thread builds: see build_octants_on_two_threads. */
#include "octree_int.h"
#include "fork.h"
#include "tribox.h"

#include <stdlib.h>
#include <string.h>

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
        mid[a] = oct_boundary(o, a, ((2 * c[a]) + 1) << shift);
        cell_lo[a] = oct_boundary(o, a, (2 * c[a]) << shift);
        cell_hi[a] = oct_boundary(o, a, ((2 * c[a]) + 2) << shift);
    }
    const long lists = arena_push(b, 8L * n);
    if (lists < 0) return;
    /* The octants' boxes (oct_boundary(), as the cells' min and max everywhere), grown by
     * pad, for the triangle-box test. */
    double oc[8][3], oh[8][3];
    for (int q = 0; q < 8; q++) {
        rs_vec3 lo, hi;
        const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
        lo = rs_v3(oct_boundary(o, 0, cc[0] << shift), oct_boundary(o, 1, cc[1] << shift), oct_boundary(o, 2, cc[2] << shift));
        hi = rs_v3(oct_boundary(o, 0, (cc[0] + 1) << shift), oct_boundary(o, 1, (cc[1] + 1) << shift),
                   oct_boundary(o, 2, (cc[2] + 1) << shift));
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
        if (oct_is_interior(v)) v += node_base;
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
    rs_fork f;
    rs_fork_start(&f, run_job, j);
    for (int q = 0; q < from && !b->oom; q++) {
        const long cc[3] = {(2 * c[0]) + (q & 1), (2 * c[1]) + ((q >> 1) & 1), (2 * c[2]) + ((q >> 2) & 1)};
        build_node(b, first + q, lists + ((long)q * n), count[q], 1, cc, dup);
    }
    rs_fork_join(&f);
    b->oom = b->oom || j->b.oom;
    b->full = b->full || j->b.full;
    b->over = b->over || j->b.over;
    if (!b->oom && !b->over) merge_job(b, first, j);
    /* Each part was held to the cap alone: the one-thread build's test is on the sum. */
    b->over = b->over || (b->ref_cap > 0 && b->oct->n_listed > b->ref_cap);
    free_job(j);
    free(j);
}

/* The build's arrays, sized for every primitive. False when out of memory. */
static bool alloc_builder(builder *b, rs_octree *o, const rs_scene *scene, int fork_min)
{
    memset(b, 0, sizeof *b);
    b->oct = o;
    b->scene = scene;
    b->fork_min = fork_min == 0 ? OCT_DEFAULT_FORK_MIN : fork_min;
    const size_t np = (size_t)(scene->n_prims > 0 ? scene->n_prims : 1);
    b->plo = malloc(np * sizeof *b->plo);
    b->phi = malloc(np * sizeof *b->phi);
    b->index = malloc(np * sizeof *b->index);
    b->tame = malloc(np * sizeof *b->tame);
    b->arena_cap = 9L * (long)np;
    b->arena = malloc((size_t)b->arena_cap * sizeof *b->arena);
    if (o != NULL) o->unbounded = malloc(np * sizeof *o->unbounded);
    return o != NULL && b->plo != NULL && b->phi != NULL && b->index != NULL && b->tame != NULL &&
           b->arena != NULL && o->unbounded != NULL;
}

/* Every triangle's edge record; each bounded primitive's padded box into a slot of
 * the builder (planes, and in an untame scene everything, into o->unbounded); the
 * root cell, their union. False when out of memory. */
static bool gather_prims(builder *b, rs_octree *o, const rs_scene *scene, double scale)
{
    const double pad = rs_accel_pad_of(scale);
    const bool tame = rs_accel_cells_tame(scale, RS_CELLS_LIMIT);   /* else no cells: every primitive for every ray */
    b->pad = pad;
    o->pre = malloc((size_t)(scene->n_tris > 0 ? scene->n_tris : 1) * sizeof *o->pre);
    if (o->pre == NULL) return false;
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
        b->plo[slot][0] = a.x; b->plo[slot][1] = a.y; b->plo[slot][2] = a.z;
        b->phi[slot][0] = c.x; b->phi[slot][1] = c.y; b->phi[slot][2] = c.z;
        b->index[slot] = k;
        b->tame[slot] = rs_tri_of_tame(scene, k);
        b->arena[slot] = slot;
        o->lo = rs_vmin(o->lo, a);
        o->hi = rs_vmax(o->hi, c);
    }
    b->arena_top = o->n_bounded;
    return true;
}

/* The root cell padded, and the lattice's constants: 2^D steps per axis. */
static void set_lattice(rs_octree *o)
{
    rs_pad_box(&o->lo, &o->hi);
    o->ext = rs_sub(o->hi, o->lo);
    o->unit = ldexp(1.0, -o->max_depth);
    o->to_lattice = rs_v3(ldexp(1.0, o->max_depth) / o->ext.x, ldexp(1.0, o->max_depth) / o->ext.y,
                          ldexp(1.0, o->max_depth) / o->ext.z);
    for (int a = 0; a < 3; a++) {
        o->axis_lo[a] = rs_vget(o->lo, a);
        o->axis_ext[a] = rs_vget(o->ext, a);
        o->axis_to_lattice[a] = rs_vget(o->to_lattice, a);
    }
}

/* The tree the rules above make, unless it lists more than OCT_REFS_PER_PRIM
 * references a primitive (fans of slivers, whose every leaf along a sliver lists it,
 * take n² of them): then it is abandoned as soon as it does, and built again with
 * every path's duplication bounded, which bounds the references by
 * OCT_PATH_DUPLICATION a primitive. Leaves smaller than the default need more
 * references: the cap grows as they shrink (8 / leaf_prims times). False when out of
 * memory. */
static bool build_tree(builder *b, rs_octree *o)
{
    b->cap_nodes = o->n_bounded + 9;
    b->cap_refs = (2L * o->n_bounded) + 1;
    o->nodes = malloc((size_t)b->cap_nodes * sizeof *o->nodes);
    o->refs = malloc((size_t)b->cap_refs * sizeof *o->refs);
    if (o->nodes == NULL || o->refs == NULL) return false;
    o->refs[0].prim = 0;   /* the empty leaves' header */
    o->refs[0].tri = -1;
    const long finer = o->leaf_prims < OCT_DEFAULT_LEAF ? OCT_DEFAULT_LEAF / o->leaf_prims : 1;
    b->ref_cap = (OCT_REFS_PER_PRIM * finer * (long)o->n_bounded) + OCT_REFS_SLACK;
    for (int pass = 0; pass < 2; pass++) {
        o->n_nodes = o->n_leaves = o->n_empty = o->depth = o->max_leaf = 0;
        o->n_refs = 1;
        o->n_listed = 0;
        b->arena_top = o->n_bounded;
        b->full = b->over = false;
        new_nodes(b, 1);
        const long root[3] = {0, 0, 0};
        build_node(b, 0, 0, o->n_bounded, 0, root, 1.0);
        if (b->oom) return false;
        if (!b->over) break;
        b->ref_cap = 0;
        /* At most OCT_PATH_DUPLICATION·n references, or the slack's worth in a small
         * scene (which then still goes deep where its splits separate). */
        b->dup_cap = fmax(OCT_PATH_DUPLICATION, (double)OCT_REFS_SLACK / o->n_bounded);
    }
    return true;
}

/* The finished nodes moved into a 64-byte aligned block, shifted by 7 nodes so that
 * every block of 8 siblings lies in one half of a cache line. False when out of memory. */
static bool pack_nodes(rs_octree *o)
{
    const size_t bytes = (((size_t)o->n_nodes + 7) * sizeof *o->nodes + 63) & ~(size_t)63;
    o->node_block = aligned_alloc(64, bytes);
    if (o->node_block == NULL) return false;
    memcpy((oct_node *)o->node_block + 7, o->nodes, (size_t)o->n_nodes * sizeof *o->nodes);
    free(o->nodes);
    o->nodes = (oct_node *)o->node_block + 7;
    return true;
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
    bool ok = alloc_builder(&b, o, scene, fork_min);
    if (ok) {
        o->max_depth = max_depth;
        o->leaf_prims = leaf_prims;
        ok = gather_prims(&b, o, scene, scale);
    }
    if (ok && o->n_bounded > 0) {
        set_lattice(o);
        ok = build_tree(&b, o) && rs_cell_refs_renumber(&o->pre, scene->n_tris, o->refs, o->n_refs, &o->n_pre) &&
             pack_nodes(o);
    } else if (ok) {
        o->lo = o->hi = o->ext = rs_v3(0, 0, 0);
    }
    free_builder(&b);
    if (ok) return o;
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

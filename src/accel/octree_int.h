/* octree_int.h: the octree's layout, shared by its builder (octree_build.c) and its
 * walk (octree.c).
 * Lesson 17: adaptive cells, each split into 8 octants where it holds too many.
 *
 *  - Cells are addressed on the finest lattice, 2^max_depth steps per axis: a cell at
 *    depth d with integer coordinates (i, j, k) spans lattice [i·2^(D−d), (i+1)·2^(D−d))
 *    on x, and so on; its boundaries are min + ext·(lattice / 2^D), computed the same
 *    way when building and tracing. The walk takes a face's crossing from constants of
 *    the ray, (min − P0)/V + lattice·(ext·2^−D/V), within rounding of the crossing of
 *    that boundary, and the exit point's lattice coordinate likewise.
 *  - Nodes are one int32_t each (8 siblings in half a cache line); an empty leaf is
 *    known from its node alone, a nonempty one's count heads its primitives.
 */
#ifndef RS_OCTREE_INT_H
#define RS_OCTREE_INT_H

#include "accel_int.h"
#include "cell_search.h"
#include "tri4.h"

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

static inline bool oct_is_interior(oct_node n) { return n > 0; }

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
static inline int oct_leaf_count(const rs_octree *o, oct_node n) { return o->refs[~n].prim; }
static inline const oct_ref *oct_leaf_refs(const rs_octree *o, oct_node n) { return o->refs + ~n + 1; }

/* The boundary at `lattice` (0 .. 2^D) of axis a: the same expression everywhere. */
static inline double oct_boundary(const rs_octree *o, int a, long lattice)
{
    return o->axis_lo[a] + (o->axis_ext[a] * ((double)lattice * o->unit));
}


#endif

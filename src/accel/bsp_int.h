/* bsp_int.h: the BSP tree's layout, shared by its builder (bsp_build.c) and its
 * traversal (bsp.c).
 * Lesson 18: space cut again and again by planes (N, d).
 *
 *
 * Layout. A node is 8 bytes: the split (a float) or an index, and a word holding
 * the axis and the first child (the negative one; the positive one is first + 1),
 * or, for a leaf, its count of primitives; the two children of a node sit side by
 * side. A leaf's primitives are a run of prims, with tri_of alongside (the triangle
 * of each, for tri4.h's four-at-a-time edge test). A ray remembers the primitives it
 * has tested in a small table (the mailbox, as in grid.c): a primitive listed in
 * several leaves along the ray is tested once. */
#ifndef RS_BSP_INT_H
#define RS_BSP_INT_H

#include "accel_int.h"

#define BSP_BINS 32             /* cells of more than BSP_EXACT_MAX: the planes between this many equal bins */
#define BSP_EXACT_MAX 256       /* cells with at most this many primitives: every plane between two events */
#define BSP_FORK_MIN 4096       /* a root with this many primitives on each side builds them on two threads */
#define BSP_MAX_DEPTH 60
#define BSP_STACK (BSP_MAX_DEPTH + 2)
#define BSP_COST_TRAVERSE 1.0   /* SAH: a step through an interior node */
#define BSP_COST_LEAF 4.0       /* SAH: reaching a non-empty leaf (its setup) */
#define BSP_COST_INTERSECT 8.0  /* SAH: one primitive test in a leaf */
#define BSP_MAX_REFS (1L << 26)
#define BSP_MAX_NODES (1L << 28)
#define BSP_AUTO_CANDIDATES 8
#define BSP_AUTO_KEEP 0.75      /* auto: a plane must leave each side at most this share of the cell */
#define BSP_AUTO_SAMPLE 256     /* auto: candidates are scored on this many of the cell's primitives */
#define BSP_AUTO_SMALL 16       /* auto: below this many, a plane need only separate one primitive */
#define BSP_MAILBOX 32          /* the size of its mailbox (mailbox.h), a power of two: half the grid's */
#define BSP_BATCH 64            /* a leaf's untested primitives go to rs_tri4_leaf this many at a time */
#define BSP_REL 0x1p-50         /* relative bound on the rounding of a computed dist, with room to spare */

/* The low bits of bsp_node.bits. */
#define BSP_OTHER 3u            /* bits & 3: not an axis plane (a general plane or a leaf) */
#define BSP_GENERAL 4u          /* with BSP_OTHER: a general plane; without: a leaf */

/* 8 bytes. */
typedef struct bsp_node {
    union {
        float split;        /* axis plane: P[axis] = split, i.e. N = e_axis, d = −split */
        uint32_t index;     /* general plane: its entry in general; leaf: its first slot in prims */
    } u;
    uint32_t bits;          /* axis plane: first << 2 | axis; general plane: first << 3 | 7; leaf: count << 3 | 3 */
} bsp_node;

typedef struct bsp_plane {
    rs_vec3 N;              /* the plane P·N + d = 0 (N unit, up to rounding) */
    double d;
} bsp_plane;

struct rs_bsp {
    bsp_node *nodes;
    int n_nodes, n_leaves, n_empty, depth, max_leaf;
    int n_general;          /* interior nodes split by a primitive's own plane (auto) */
    bsp_plane *general;     /* their planes, by node u.index */
    int32_t *prims;         /* primitive indices, leaf by leaf */
    int32_t *tri_of;        /* per slot of prims: its triangle in scene->tris, or −1 (rs_tri_of_tame) */
    long n_refs;
    int32_t *unbounded;     /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
    rs_vec3 lo, hi;         /* the root cell: the bounded primitives' padded box */
    rs_bsp_planes planes;
    double sah_cost;        /* axis: the tree's estimated cost, per ray entering the root */
};

static inline bool bsp_node_is_leaf(const bsp_node *n) { return (n->bits & 7u) == BSP_OTHER; }
static inline uint32_t bsp_node_first(const bsp_node *n)
{
    return (n->bits & 3u) == BSP_OTHER ? n->bits >> 3 : n->bits >> 2;
}

/* The node's plane as the lecture writes it, (N, d). */
static inline void bsp_node_plane(const rs_bsp *t, const bsp_node *n, rs_vec3 *N, double *d)
{
    const unsigned a = n->bits & 3u;
    if (a == BSP_OTHER) {
        *N = t->general[n->u.index].N;
        *d = t->general[n->u.index].d;
        return;
    }
    *N = rs_v3(a == 0, a == 1, a == 2);
    *d = -(double)n->u.split;
}

#endif

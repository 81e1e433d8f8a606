/* bvh_int.h: the BVH's layout, shared by its builder (bvh_build.c) and its
 * traversal (bvh.c).
 * Lesson 15: boxes inside boxes.
 *
 * Layout. Each node holds the boxes of its (up to) four children side by side in
 * float (structure of arrays), so that one ray is tested against all four at once
 * with SSE; a child is another node or a leaf, a run of slots in bvh->prims. The
 * tree is built top-down: a node's range is split in two by binned SAH, then the
 * child with the largest surface is split again, until four children or none worth
 * splitting (the binary SAH tree, collapsed as it is built).
 *
 * Node ids, as the trace names them: an interior node is its index in nodes (the
 * root is 0); a leaf is n_nodes + its first slot in prims (unique, and stored
 * nowhere).
 */
#ifndef RS_BVH_INT_H
#define RS_BVH_INT_H

#include "accel_int.h"
#include "v4.h"

#include <string.h>

#define BVH_WIDTH 4
#define BVH_BINS 16
#define BVH_MAX_DEPTH 48      /* deeper subtrees become leaves: the traversal stack is fixed */
#define BVH_STACK ((3 * BVH_MAX_DEPTH) + 8)
#define BVH_LEAF_MIN 2        /* ranges of this many primitives or fewer are always leaves */
#define BVH_LEAF_MAX 8        /* SAH may stop splitting at this many primitives or fewer */
#define BVH_COST_TRAVERSE 1.0
#define BVH_COST_INTERSECT 1.5
#define BVH_EMPTY UINT32_MAX  /* child of an unused slot (its box is empty: lo = +inf, hi = -inf) */

/* 128 bytes, two cache lines. */
typedef struct bvh_node {
    _Alignas(16) float box[6][BVH_WIDTH];   /* rows lo.x lo.y lo.z hi.x hi.y hi.z, one lane per child */
    uint32_t child[BVH_WIDTH]; /* interior child: its index in nodes; leaf: its first slot in prims; BVH_EMPTY */
    uint32_t count[BVH_WIDTH]; /* leaf: its number of primitives (> 0); interior child or empty slot: 0 */
} bvh_node;

struct rs_bvh {
    bvh_node *nodes;
    int n_nodes, n_leaves, depth;
    bvh_node top;           /* slot 0: the root's box and reference; the other slots empty */
    bool tame;              /* the root box lies within ±RS_TAME: the float slab test applies */
    int32_t *prims;         /* primitive indices, leaf by leaf */
    int32_t *tri_of;        /* per slot of prims: the triangle's index in scene->tris, or −1 (also for a
                               triangle out of edges4's range: rs_tri_of_tame) */
    int n_prims;
    int32_t *unbounded;     /* primitives without bounds (planes): tested for every ray */
    int n_unbounded;
    double sah_cost;        /* the tree's SAH cost, relative to the root's area */
};

/* x rounded to float toward −∞ (down) or +∞ (up): the next float when rounding to
 * nearest went the wrong way, by stepping its bit pattern. */
static inline float step_float(float f, bool toward_up)
{
    if (f == 0.0f) return toward_up ? 0x1p-149f : -0x1p-149f;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    u = ((f > 0.0f) == toward_up) ? u + 1 : u - 1;   /* away from zero, or toward it */
    memcpy(&f, &u, sizeof f);
    return f;
}

static inline float bvh_down(double x)
{
    const float f = (float)x;
    return __builtin_expect((double)f > x, 0) ? step_float(f, false) : f;
}

static inline float bvh_up(double x)
{
    const float f = (float)x;
    return __builtin_expect((double)f < x, 0) ? step_float(f, true) : f;
}

#endif

/* accel.h: one interface for every acceleration structure.
 * Lesson 08 (the closest hit, brute force) and, later, bounding volumes, BVH, grid,
 * octree and BSP: all return exactly the hit of brute force. */
#ifndef RS_ACCEL_H
#define RS_ACCEL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "../scene.h"
#include "../trace.h"

typedef enum rs_accel_kind {
    RS_ACCEL_LIST,      /* brute force: every primitive, in scene order */
    RS_ACCEL_BOUNDS,
    RS_ACCEL_BVH,
    RS_ACCEL_GRID,
    RS_ACCEL_OCTREE,
    RS_ACCEL_BSP,
    RS_ACCEL_COUNT
} rs_accel_kind;

/* The closest hit along a ray. */
typedef struct rs_hit {
    double t;        /* ray parameter of the hit */
    int prim;        /* index into scene->prims, -1 when nothing was hit */
    int object;      /* index into scene->objects, -1 when nothing was hit */
    rs_isect is;     /* what the primitive's test found */
} rs_hit;

/* Counters, always on: cheap, and what the heatmaps and benchmarks report. */
typedef struct rs_stats {
    uint64_t rays;          /* rays cast (primary and shadow) */
    uint64_t prim_tests;    /* primitive intersection tests */
    uint64_t node_visits;   /* nodes, cells or volumes visited */
} rs_stats;

typedef struct rs_accel rs_accel;

/* How a BSP tree chooses its split planes. */
typedef enum rs_bsp_planes {
    RS_BSP_AXIS,        /* axis-aligned planes by SAH: a kd-tree (the default) */
    RS_BSP_AUTO         /* the planes of the scene's polygons and triangles: the classic auto-partition */
} rs_bsp_planes;

/* Build options. A zeroed struct asks for every default. */
typedef struct rs_accel_options {
    int grid_res[3];          /* grid: cells along x, y, z; all 0: the resolution heuristic (grid_build.c) */
    rs_bsp_planes bsp_planes; /* bsp: which planes split the space */
    int octree_max_depth;     /* octree: deepest level (root 0); 0: the default, 10 */
    int octree_leaf_prims;    /* octree: a cell holding at most this many is a leaf; 0: the default, 8 */
    int octree_fork_min;      /* octree: a root holding at least this many primitives builds its octants
                                 on two threads (the same tree); 0: the default, 4096; −1: never */
} rs_accel_options;

/* Builds the structure over the scene's primitives. Returns NULL and fills err
 * when the kind is unknown, the options are out of range (status 2) or memory
 * runs out (status 1). The scene must outlive it; it is read-only afterwards and
 * may be shared by threads. Free with rs_accel_destroy. */
rs_accel *rs_accel_build(const rs_scene *scene, rs_accel_kind kind, rs_error *err);
/* The same with options; opt may be NULL (every default). */
rs_accel *rs_accel_build_with(const rs_scene *scene, rs_accel_kind kind, const rs_accel_options *opt,
                              rs_error *err);
void rs_accel_destroy(rs_accel *accel);
rs_accel_kind rs_accel_get_kind(const rs_accel *accel);

/* The closest hit with RS_T_EPS < t < t_max (lecture: FindIntersection); ties at
 * equal t go to the lowest primitive index. `purpose` ("primary", "shadow") only
 * labels the trace. Returns false on a miss (hit->prim = -1). stats may be NULL. */
bool rs_accel_intersect(const rs_accel *accel, const rs_ray *ray, double t_max, const rs_methods *m,
                        const char *purpose, rs_hit *hit, rs_stats *stats, rs_trace *tr);

/* Milliseconds the build took; bytes the structure holds beyond the scene. */
double rs_accel_build_ms(const rs_accel *accel);
size_t rs_accel_memory(const rs_accel *accel);

/* Point location (lecture, BSP trees: "in which cell is the point?"): descends the
 * structure to the cell holding P, recording one step per node visited, and adds
 * the result (inside, node or cell index, its primitives) to `cell`. Returns the
 * node or cell index, −1 when P lies outside the structure; −2 with err (status 2)
 * for the kinds without cells (list, bounds, bvh). */
int rs_accel_locate(const rs_accel *accel, rs_vec3 P, rs_step *cell, rs_trace *tr, rs_error *err);

/* Adds the structure's summary (kind, node count, depth, SAH cost...) to out. */
void rs_accel_describe(const rs_accel *accel, rs_step *out);

const char *rs_accel_kind_name(rs_accel_kind kind);
/* Parses "list", "bounds", ...; false for an unknown name. */
bool rs_accel_kind_parse(const char *name, rs_accel_kind *kind);

#endif

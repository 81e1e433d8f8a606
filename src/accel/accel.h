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

/* Builds the structure over the scene's primitives. Returns NULL and fills err
 * when the kind is unknown or out of memory. The scene must outlive it; it is
 * read-only afterwards and may be shared by threads. Free with rs_accel_destroy. */
rs_accel *rs_accel_build(const rs_scene *scene, rs_accel_kind kind, rs_error *err);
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

/* Adds the structure's summary (kind, node count, depth, SAH cost...) to out. */
void rs_accel_describe(const rs_accel *accel, rs_step *out);

const char *rs_accel_kind_name(rs_accel_kind kind);
/* Parses "list", "bounds", ...; false for an unknown name. */
bool rs_accel_kind_parse(const char *name, rs_accel_kind *kind);

#endif

/* grid_int.h: the uniform grid's layout, shared by its builder (grid_build.c) and
 * its walk (grid.c).
 * Lesson 16: the scene's box cut into equal cells, each listing its primitives. */
#ifndef RS_GRID_INT_H
#define RS_GRID_INT_H

#include "accel_int.h"
#include "cell_search.h"
#include "tri4.h"

#define GRID_LAMBDA 4.0                 /* cells per primitive, the heuristic's λ */
#define GRID_AUTO_MAX_CELLS (1L << 22)  /* the heuristic never goes beyond 4 Mcells */
#define GRID_MAX_CELLS (1L << 24)       /* nor --grid-res beyond 16 Mcells (64 MB of offsets) */
#define GRID_MAX_REFS (1L << 26)        /* nor 64 M references (256 MB) */
#define GRID_REFS_PER_PRIM 32           /* the heuristic's reference budget per primitive */
#define GRID_MAX_AXIS 65536

struct rs_grid {
    rs_vec3 lo, hi;          /* the grid's box: the padded bounds of the bounded primitives */
    int n[3];                /* cells along x, y, z */
    rs_vec3 size;            /* one cell: (hi − lo) / n */
    rs_vec3 inv_size;        /* n / (hi − lo) */
    long n_cells;            /* nx·ny·nz, 0 when no primitive is bounded */
    uint64_t *occupied;      /* one bit per cell, set when it lists a primitive: the walk reads
                                cell_start only for those */
    uint32_t *cell_start;    /* n_cells + 1 offsets: cell c lists refs[cell_start[c] .. cell_start[c + 1]) */
    rs_cell_ref *refs;       /* primitives, cell after cell, ascending within a cell, each with its record in pre */
    rs_edges_pre *pre;       /* per triangle of the scene: its ray-free part of the edge test */
    int n_pre;
    long n_refs;
    int32_t *unbounded;      /* primitives without bounds (planes), tested for every ray */
    int n_unbounded;
    int n_bounded;
    bool from_heuristic;     /* false when --grid-res chose the resolution */
    long nonempty;           /* cells listing at least one primitive */
    int max_in_cell;
};

static inline double rs_grid_axis_of(rs_vec3 v, int a) { return rs_vget(v, a); }

#endif

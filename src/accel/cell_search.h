/* cell_search.h: the part of a spatial walk that is the same in the grid and the
 * octree: a cell's (or leaf's) list of primitives, less those a ray already tested in
 * an earlier cell (the mailbox), through the four-triangle test of tri4.h, and its
 * trace ("prims", "tested", "skipped", the closest hit so far and the decision).
 * Lesson 16: the cells along the ray, each searched in turn; the mailbox is
 * mailbox.h. */
#ifndef RS_CELL_SEARCH_H
#define RS_CELL_SEARCH_H

#include "accel_int.h"
#include "mailbox.h"
#include "tri4.h"

#include <string.h>

#define RS_CELL_BATCH 32      /* primitives per call of rs_tri4_leaf_pre, at most */

/* A cell's primitive, with the index of its rs_edges_pre record beside it (one load
 * for both). */
struct rs_cell_ref {
    int32_t prim;   /* index into scene->prims */
    int32_t tri;    /* its record in the accelerator's pre array, or −1: not a triangle, or
                       not within the float test's range (rs_tri_of_tame) */
};

/* Traced: a cell's list ("prims", with "tested" and "skipped" opened empty), one
 * primitive tested or skipped, and the cell's end: the closest hit so far and what the
 * walk does next: stop (the next cell is entered at or beyond min_t, so it cannot hold
 * a nearer hit), leave (the ray leaves the structure) or go on to the next cell. */
RS_COLD void rs_record_cell_prims(rs_step *s, const rs_cell_ref *refs, uint32_t n);
RS_COLD void rs_record_cell_end(rs_trace *tr, rs_step *s, const rs_hit *hit, bool stop, bool leaves);

/* One cell's part of the closest-hit loop: refs[0..n), less those the mailbox has
 * seen, in batches through rs_tri4_leaf_pre (pre: the accelerator's per-triangle
 * records). Traced, each listed primitive is recorded in s as tested or skipped. */
RS_TWIN void rs_cell_search(const rs_scene *scene, const rs_cell_ref *refs, uint32_t n, const rs_edges_pre *pre,
                            int32_t *mailbox, rs_step *s, rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m,
                            rs_hit *hit, rs_stats *count, rs_trace *tr)
{
    int32_t batch[RS_CELL_BATCH + 3], tris[RS_CELL_BATCH + 3];   /* room for rs_tri4_leaf_pre's padding */
    uint32_t kept = 0;
    for (uint32_t r = 0; r < n; r++) {
        const int32_t k = refs[r].prim;
        const bool skipped = rs_mailbox_seen(mailbox, RS_MAILBOX_SLOTS, k);
        if (RS_TRACING(tr)) rs_record_mailbox(s, k, skipped);
        /* Kept unless skipped, without a branch: which it is is as good as random. */
        batch[kept] = k;
        tris[kept] = refs[r].tri;
        kept += !skipped;
        if (kept == RS_CELL_BATCH) {
            rs_tri4_leaf_pre(scene, q, batch, tris, pre, kept, ray, m, hit, count, tr);
            kept = 0;
        }
    }
    if (kept > 0) {
        tris[kept] = tris[kept + 1] = tris[kept + 2] = -1;
        rs_tri4_leaf_pre(scene, q, batch, tris, pre, kept, ray, m, hit, count, tr);
    }
}

/* The per-triangle records reordered as the cells first list their triangles (cells
 * in the order they are stored, which neighbours them in space): the few records one
 * cell reads then lie near each other in memory, not scattered over the mesh. Each
 * ref's tri becomes its record's new index; *n_pre, how many records are kept (those
 * of triangles some cell lists). False when out of memory, with nothing changed. */
bool rs_cell_refs_renumber(rs_edges_pre **pre, int n_tris, rs_cell_ref *refs, long n_refs, int *n_pre);

#endif

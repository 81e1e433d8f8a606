/* cell_search.c: the grid's and the octree's shared recorders of a cell's search (and
 * mailbox.h's rs_record_mailbox, which the BSP tree uses too), and
 * the reordering of their per-triangle records (cell_search.h). */
#include "cell_search.h"

#include <stdlib.h>

RS_COLD void rs_record_cell_prims(rs_step *s, const rs_cell_ref *refs, uint32_t n)
{
    rs_step_ints(s, "prims", NULL, 0);
    for (uint32_t r = 0; r < n; r++) rs_step_push_int(s, "prims", refs[r].prim);
    rs_step_ints(s, "tested", NULL, 0);
    rs_step_ints(s, "skipped", NULL, 0);
}

RS_COLD void rs_record_mailbox(rs_step *s, int32_t k, bool skipped)
{
    rs_step_push_int(s, skipped ? "skipped" : "tested", k);
}

RS_COLD void rs_record_cell_end(rs_trace *tr, rs_step *s, const rs_hit *hit, bool stop, bool leaves)
{
    rs_step_num(s, "min_t", hit->t);
    if (hit->prim >= 0) rs_step_int(s, "closest", hit->prim);
    else rs_step_null(s, "closest");
    /* The closest hit so far lies in this cell (or an earlier one): nothing farther can beat it. */
    rs_step_bool(s, "hit_in_cell", stop && hit->prim >= 0);
    rs_step_str(s, "decision", stop ? "stop" : leaves ? "leave" : "next");
    rs_trace_close(tr);
}

bool rs_cell_refs_renumber(rs_edges_pre **pre, int n_tris, rs_cell_ref *refs, long n_refs, int *n_pre)
{
    const size_t size = (size_t)(n_tris > 0 ? n_tris : 1);
    int32_t *order = malloc(size * sizeof *order);
    rs_edges_pre *sorted = malloc(size * sizeof *sorted);
    if (order == NULL || sorted == NULL) {
        free(order);
        free(sorted);
        return false;
    }
    for (int t = 0; t < n_tris; t++) order[t] = -1;
    int32_t next = 0;
    for (long r = 0; r < n_refs; r++) {
        const int32_t t = refs[r].tri;
        if (t < 0) continue;
        if (order[t] < 0) {
            order[t] = next;
            sorted[next++] = (*pre)[t];
        }
        refs[r].tri = order[t];
    }
    free(order);
    free(*pre);
    *pre = sorted;
    *n_pre = next;
    return true;
}


/* mailbox.h: the mailbox shared by the grid, the octree and the BSP tree: the
 * primitives a ray has already tested, so that one listed in several cells along the
 * ray is tested once.
 * Lesson 16: "a primitive spanning several cells is tested once per ray: the mailbox
 * remembers it".
 *
 * A direct-mapped table of recent primitive ids on the ray's stack (slot = id mod
 * the table's size, a power of two): the per-ray path never allocates and threads
 * share nothing. A primitive whose slot holds its own id was tested by this ray (a
 * skip is always right); one evicted by another is tested again (never wrong, only
 * slower: the same t is not accepted twice). */
#ifndef RS_MAILBOX_H
#define RS_MAILBOX_H

#include "../trace.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#define RS_MAILBOX_SLOTS 64   /* the grid's and the octree's table (a power of two) */

/* Every one of the `slots` slots −1: no primitive. */
static inline void rs_mailbox_clear(int32_t *mailbox, int slots)
{
    memset(mailbox, 0xff, (size_t)slots * sizeof *mailbox);
}

/* Whether this ray has tested primitive k already; k's slot holds k afterwards
 * (written either way, without a branch: which it is is as good as random). */
static inline bool rs_mailbox_seen(int32_t *mailbox, int slots, int32_t k)
{
    int32_t *slot = &mailbox[k & (slots - 1)];
    const bool seen = *slot == k;
    *slot = k;
    return seen;
}

/* Traced: primitive k pushed onto the step's "skipped" or "tested" list
 * (defined in cell_search.c). */
RS_COLD void rs_record_mailbox(rs_step *s, int32_t k, bool skipped);

#endif

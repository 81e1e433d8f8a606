/* trace_diff.h: two traces of one pixel, aligned step by step (`raystep diff`).
 * Lessons 04, 07 and 15: the lecture answers one question two ways (the algebraic or the
 * geometric sphere test, edge normals or barycentric areas, brute force or a BVH); the
 * diff puts the two runs side by side: which tests both made, which one side skipped (a
 * BVH's pruned primitives, the geometric test's early exit), which numbers differ, and
 * whether both end on the same hit.
 *
 * Steps are aligned by what they test, not by their position: a primitive test (with its
 * scene.closest) by the ray it belongs to and the primitive; an accelerator's node, cell or
 * volume by its id; the camera ray, the shading and the pixel by their order. Rows follow
 * the first trace's order; the second's unmatched steps are placed before its next matched
 * step. */
#ifndef RS_TRACE_DIFF_H
#define RS_TRACE_DIFF_H

#include <stdbool.h>
#include <stdio.h>

#include <cJSON.h>

#include "error.h"

/* One side: a trace document, or one run of an `--accel all` document. */
typedef struct rs_diff_side {
    const char *label;       /* the file (and #RUN) as the user named it */
    const cJSON *doc;        /* the whole document (not owned) */
    const cJSON *steps;      /* its steps array */
    int begin, end;          /* the steps of this side: [begin, end) */
    const char *accel;       /* "list", "bvh", ... */
    bool hit;                /* whether the ray hits something */
    int object, prim;        /* the hit, when hit */
    double t;
} rs_diff_side;

/* One row: a step (unit) of each side, or of one side only (the other is -1). A unit is a
 * step, or a primitive test followed by its scene.closest. */
typedef struct rs_diff_row {
    int a, b;                /* step indices into each side's steps array, -1 for a gap */
    int a_closest, b_closest; /* the scene.closest joined to a test, or -1 */
    bool same;               /* both present and every field equal (ids aside) */
} rs_diff_row;

typedef struct rs_diff {
    rs_diff_side side[2];
    const cJSON **items[2];  /* each side's steps array, indexed (cJSON arrays are lists) */
    rs_diff_row *rows;
    int nrows;
    int matched, only_a, only_b, differing;
    bool same_hit;
} rs_diff;

/* Picks a side out of a parsed document: the document itself, or with run != NULL the run
 * of that accelerator of an `--accel all` trace. False with err (status 2) when it is not
 * a raystep trace, or has no such run. */
bool rs_diff_side_from_doc(rs_diff_side *side, const cJSON *doc, const char *run, const char *label,
                           rs_error *err);

/* Aligns two sides. False (status 1) only when memory runs out. rs_diff_free frees. */
bool rs_diff_compute(rs_diff *diff, const rs_diff_side *a, const rs_diff_side *b, rs_error *err);
void rs_diff_free(rs_diff *diff);

/* The aligned rows as text (one line per row, the differing fields under it, then counts
 * and the verdict; runs of four or more rows of one side only fold into one line unless
 * all_rows), or as a JSON document (every row). */
void rs_diff_print_text(const rs_diff *diff, bool all_rows, FILE *out);
bool rs_diff_print_json(const rs_diff *diff, FILE *out, rs_error *err);

/* `raystep diff A B [--json] [--all]`: reads two files (each FILE or FILE#RUN), prints, and
 * returns 0 when both reach the same hit, 1 when not, 2 with err on any failure (bad input,
 * a file that cannot be read, no memory: as diff(1), 1 is only ever the verdict). */
int rs_trace_diff_files(const char *spec_a, const char *spec_b, bool json, bool all_rows, FILE *out,
                        rs_error *err);

#endif

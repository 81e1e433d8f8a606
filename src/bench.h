/* bench.h: timed closest-hit passes over many rays, for comparing accelerators.
 * Lesson 19: the expected time per ray grows sublinearly with the number of primitives. */
#ifndef RS_BENCH_H
#define RS_BENCH_H

#include <stdbool.h>
#include <stdint.h>
#include "accel/accel.h"

typedef struct rs_bench_options {
    int width, height;        /* camera rays: one per pixel centre */
    const char *rays_file;    /* or rays from a file: little-endian float32 ox oy oz dx dy dz */
    const char *dump_hits;    /* write per ray float32 t (+inf on a miss), int32 primitive (-1) */
    int threads, reps;
    rs_methods methods;
} rs_bench_options;

typedef struct rs_bench_result {
    long rays;                /* rays per pass */
    double best_s, median_s;  /* of the timed passes */
    rs_stats stats;           /* counters of one pass */
} rs_bench_result;

/* Casts the rays `reps` times (closest hit only, no shading) and measures each
 * pass. False with err on a bad rays file or an I/O failure. */
bool rs_bench_run(const rs_scene *scene, const rs_accel *accel, const rs_bench_options *opt,
                  rs_bench_result *out, rs_error *err);

#endif

/* trace_pixel.h: the whole trace document of one pixel, as printed JSON text: what
 * `raystep trace` writes and what `raystep serve`'s /api/trace answers, from one
 * function, so that the two give the same bytes; and that of `raystep locate`.
 * Lesson 01 onwards: every trace in traces/ is one of these documents. */
#ifndef RS_TRACE_PIXEL_H
#define RS_TRACE_PIXEL_H

#include <stdbool.h>
#include <stdio.h>

#include "accel/accel.h"
#include "error.h"
#include "render.h"
#include "scene.h"

/* Pixel (i, j) of the image opt describes, through accel, recorded up to max_steps
 * steps; scene_name is the name the trace gives the scene. Returns the printed
 * document (no trailing newline; free it), or NULL with err: status 2 when the pixel
 * lies outside the image ("--pixel I,J is outside the WxH image"), 1 out of memory. */
char *rs_trace_pixel(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                     const char *scene_name, int i, int j, long max_steps, rs_error *err);

/* The same pixel through every accelerator (accels[k] of kind k, k < RS_ACCEL_COUNT)
 * in one document: an accel.run step per accelerator and a summary (runs, agree).
 * *agree tells whether every run's hit and colour are list's, bit for bit; each
 * disagreement is also written to warnings (when not NULL) as one line. */
char *rs_trace_pixel_all(const rs_scene *scene, rs_accel *const accels[RS_ACCEL_COUNT],
                         const rs_render_options *opt, const char *scene_name, int i, int j, long max_steps,
                         bool *agree, FILE *warnings, rs_error *err);

/* Point location (raystep locate): the descent through accel to the cell holding
 * point, as a trace document ("mode": "locate"). Returns the printed document (free
 * it), or NULL with err (status 1 out of memory, or rs_accel_locate's error). */
char *rs_trace_locate(const rs_scene *scene, const rs_accel *accel, const char *scene_name, rs_vec3 point,
                      long max_steps, rs_error *err);

#endif

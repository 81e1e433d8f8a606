/* trace_scene.h: what a trace records about its scene, for the viewer to draw.
 * Lesson: all; the viewer never reads the scene file, only the trace. */
#ifndef RS_TRACE_SCENE_H
#define RS_TRACE_SCENE_H

#include "render.h"
#include "trace.h"

/* Adds the document's first two fields, "format": "raystep-trace" and "version": 1:
 * the one place they are written. */
void rs_trace_describe_format(rs_trace *tr);

/* Adds the document header: format, version, scene (the path as given), image,
 * pixel, accel, methods, spp, epsilon, then everything rs_trace_describe_scene adds. */
void rs_trace_describe_run(rs_trace *tr, const char *scene_path, const rs_scene *scene,
                           const rs_render_options *opt, rs_accel_kind accel, int i, int j);
/* The same with the accelerator given by name ("all" for a trace of every one). */
void rs_trace_describe_run_named(rs_trace *tr, const char *scene_path, const rs_scene *scene,
                                 const rs_render_options *opt, const char *accel, int i, int j);

/* Adds "camera", "lights", "materials" and the resolved "objects" (with ids and
 * bounds) to the trace's header. */
void rs_trace_describe_scene(rs_trace *tr, const rs_scene *scene);

/* Adds the final "hit" (object, prim, t, P, N, color) or null, and "color". */
void rs_trace_describe_hit(rs_trace *tr, const rs_sample *first, rs_vec3 pixel_color);

#endif

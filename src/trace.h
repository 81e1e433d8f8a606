/* trace.h: the step recorder, and the trace format it writes.
 * Lesson: all of them; a trace is one pixel's ray told step by step.
 *
 * Format "raystep-trace", version 1 (a JSON document):
 *
 *   { "format": "raystep-trace", "version": 1,
 *     "scene": FILE, "image": [W, H], "pixel": [I, J], "accel": "list",
 *     "methods": {"sphere": ..., "triangle": ...}, "epsilon": EPS,
 *     "camera": {...}, "lights": [...], "materials": {...},
 *     "objects": [ {"id", "type", "name", "material", ...fields, "bounds": {"min","max"}} ],
 *     "truncated": false, "max_steps": N,
 *     "steps": [ {"id": 0, "parent": null, "kind": "camera.ray", ...}, ... ],
 *     "hit": {"object", "t", "P", "N", "color"} | null, "color": [r,g,b] }
 *
 * Steps appear in the order they happened; "parent" is the id of the step that
 * was open (rs_trace_open) when it was recorded, or null. Kinds and their fields,
 * always in this order (the lecture's symbols):
 *
 *   camera.ray          i j x y W H P0 towards up right up_prime d theta tan_theta tan_phi v
 *                       P1 P2 P V   (x, y: the image point, i + 0.5 and j + 0.5 for a centre)
 *   scene.intersect     purpose (primary|shadow) accel P0 V t_min t_max, and once its
 *                       candidates are done: object prim t (null on a miss)
 *                       (the lecture's FindIntersection; the candidates nest inside)
 *   sphere.algebraic    object O r P0 V a b c discriminant t0 t1 t hit
 *   sphere.geometric    object O r P0 V L t_ca L2 d2 r2 inside t_hc t0 t1 t exit hit
 *                       (exit: null, "t_ca<0" or "d2>r2", the early-out that fired)
 *   plane               object N d P0 V P0dotN VdotN t hit
 *   disc.test           object center N radius d P0 V P0dotN VdotN t P facing d2 r2 inside
 *                       hit reason (hit|outside|behind|parallel): the plane through the
 *                       centre (d = −N·C), then d2 = |P − C|² against r2 = r²; t, P and
 *                       d2 are null when parallel (src/shapes/disc.c)
 *   triangle.edges      object T P0 V plane{N d P0dotN VdotN t} P facing
 *                       edges[{V1 V2 N1 dot inside}] inside hit
 *   triangle.barycentric object T P0 V plane{...} P facing area area_alpha area_beta
 *                       alpha beta gamma inside hit  (the slide's symbols: area_alpha =
 *                       Area(T1 T2 P), area_beta = Area(T1 P T3), signed; alpha =
 *                       area_alpha / area, beta = area_beta / area, gamma = 1 − α − β, so
 *                       P = T1 + β(T2 − T1) + α(T3 − T1))
 *   scene.closest       object prim t accepted reason (hit|miss|behind|self_hit|farther) min_t
 *                       (one per candidate, right after its test; min_t after the decision;
 *                       behind: t < 0, behind the eye; self_hit: 0 ≤ t ≤ ε)
 *   shade               object prim P N flipped E material kd ks n ambient
 *                       lights[{light L NdotL facing shadow_step shadowed blocker
 *                       diffuse R RdotE specular}] color; each shadow ray's
 *                       scene.intersect nests inside, its id in shadow_step
 *   pixel               i j samples hits source (shade|background|mixed) color: always the
 *                       last step of a pixel (top level; inside its accel.run for
 *                       --accel all): the colour the pixel takes, GetColor's or the
 *                       background's (mixed: some of several samples hit)
 *
 * Accelerators (inside scene.intersect; the primitive tests nest in the cell or leaf
 * step that made them; see src/accel/):
 *   grid.setup          min max resolution cell_size P0 V hit, and when hit: t_entry
 *                       t_exit P cell step tMax tDelta (the 3D-DDA's start)
 *   grid.cell           cell index t_entry t_exit tMax tDelta next_axis (x|y|z|null),
 *                       prims tested skipped (by the mailbox), min_t closest
 *                       hit_in_cell decision (next|stop|leave); one per cell walked
 *   octree.cell         node depth cell min max t_entry t_exit exit_face,
 *                       found{from (entry|neighbour) via_face lattice lattice_size
 *                       ancestor ancestor_depth up down}, prims tested skipped min_t
 *                       closest hit_in_cell decision; one per leaf walked
 *   bsp.node            node depth; interior: leaf N d min max P0dotN_plus_d VdotN dist
 *                       dist_lo dist_hi (for dist > 0, bounds on the exact dist, which
 *                       the decision and the children's [min, max] use) near_child far_child
 *                       near_side decision (near|far|both); leaf: leaf min max prims
 *                       tested skipped (by the mailbox) min_t_before, then closest
 *                       min_t hit_in_cell; a far side popped beyond min_t: min max
 *                       min_t pruned
 *   accel.run           (trace --accel all) accel accel_info, then prim object t color
 *                       rays primitive_tests node_visits agrees: one whole pixel per
 *                       accelerator nests inside; the footer adds "runs" (one summary
 *                       each), "agree" and, on a disagreement, "errors"
 *
 * Point location (raystep locate) writes the same document with "mode": "locate" and
 * "point" in place of image, pixel, methods, spp, epsilon, hit and color, one
 * bsp.locate (node depth N d P PdotN_plus_d side child, or leaf prims), octree.locate
 * (node depth cell min max P lattice leaf octant|prims) or grid.locate (P grid_min
 * cell_size cell index min max prims) step per node, and "cell" {inside node|index
 * depth prims} after the steps.
 *
 * A step's "t" is the test's candidate: the nearest root in front of P0, else the
 * farthest behind; "hit" says whether it is in front (t > epsilon).
 *
 * Any step may carry "notes": [{"id": "...", "text": "...", "values": {...}}] for the
 * pitfalls of the lecture's pseudo-code (ids: sphere.t_ca_negative_inside,
 * triangle.back_facing, plane.parallel, ray.self_hit, ray.not_unit, among others) and for
 * the places where rounding decides (plane.edge_on: a ray along the plane;
 * triangle.beyond_corner: a point past a needle's tip; disc.on_rim: |P − C|² = r² up to
 * rounding; quadric.cancellation, sphere.cancellation: a formula written out would lose
 * its digits). "text" is the note in English; "values" (when its text quotes numbers or
 * words that vary) holds them at full precision, named, and "case" names the form of the
 * sentence when one id has several (the viewer's template is note.ID.body[.CASE]). The
 * JSON Schema of this format is
 * src/trace.schema.json; the tests validate every trace they make against it.
 *
 * Numbers are written in the shortest form that reads back to the same double;
 * infinities and NaN, which JSON lacks, are written as the strings "inf", "-inf"
 * and "nan". A trace holds at most max_steps steps; past that nothing more is
 * recorded and "truncated" is true.
 */
#ifndef RS_TRACE_H
#define RS_TRACE_H

#include <stdbool.h>
#include "error.h"
#include "vec3.h"

/* Tracing is an optional last argument `rs_trace *tr`: NULL means off, and the
 * only cost is this branch. With RS_NO_TRACE it is the constant 0, so the compiler
 * removes every recording block. */
#ifdef RS_NO_TRACE
#  define RS_TRACING(tr) ((void)(tr), 0)
#else
#  define RS_TRACING(tr) __builtin_expect((tr) != NULL, 0)
#endif

/* Recording lives in functions of its own marked RS_COLD, called from behind
 * RS_TRACING: the hot function then keeps its values in registers instead of
 * spilling them for a call it almost never makes. */
#define RS_COLD __attribute__((cold, noinline))

/* A hot function is written once as an RS_TWIN body taking `tr`, and its public
 * wrapper calls that body either with the caller's recorder or with the constant
 * NULL. The compiler folds every RS_TRACING(NULL) away in the second copy, so the
 * untraced path is the RS_NO_TRACE code, while both copies run the same source:
 * what a trace shows is what the renderer computes. */
#define RS_TWIN static inline __attribute__((always_inline))

typedef struct rs_trace rs_trace;
typedef struct rs_step rs_step;   /* one JSON object inside the trace */

#define RS_TRACE_DEFAULT_MAX_STEPS 100000

/* A new empty trace, or NULL when out of memory. Free with rs_trace_destroy. */
rs_trace *rs_trace_create(long max_steps);
void rs_trace_destroy(rs_trace *tr);

/* A new step of `kind`, child of the innermost open step; NULL once the trace is
 * full (every rs_step_* function accepts NULL and does nothing). */
rs_step *rs_trace_step(rs_trace *tr, const char *kind);
/* Like rs_trace_step, and the step becomes the parent of the following steps
 * until the matching rs_trace_close. */
rs_step *rs_trace_open(rs_trace *tr, const char *kind);
void rs_trace_close(rs_trace *tr);

/* The step's id (-1 for NULL): other steps can refer to it. */
long rs_step_id(const rs_step *s);
long rs_trace_n_steps(const rs_trace *tr);
bool rs_trace_truncated(const rs_trace *tr);

/* Document-level fields: header before "steps", footer after. */
rs_step *rs_trace_header(rs_trace *tr);
rs_step *rs_trace_footer(rs_trace *tr);

void rs_step_num(rs_step *s, const char *key, double v);
void rs_step_int(rs_step *s, const char *key, long v);
void rs_step_bool(rs_step *s, const char *key, bool v);
void rs_step_str(rs_step *s, const char *key, const char *v);
void rs_step_null(rs_step *s, const char *key);
void rs_step_vec(rs_step *s, const char *key, rs_vec3 v);
void rs_step_nums(rs_step *s, const char *key, const double *v, int n);
void rs_step_ints(rs_step *s, const char *key, const long *v, int n);
/* A nested object under key (created once, then returned again). */
rs_step *rs_step_obj(rs_step *s, const char *key);
/* Appends a new object to the array under key (creating the array). */
rs_step *rs_step_push(rs_step *s, const char *key);
/* Appends a vec3 to the array under key. */
void rs_step_push_vec(rs_step *s, const char *key, rs_vec3 v);
/* Appends a whole number to the array under key (creating the array). */
void rs_step_push_int(rs_step *s, const char *key, long v);
/* Appends {"id": id, "text": ...} to the step's "notes" and returns the note (NULL when
 * s is NULL), so that the numbers and codes its text quotes can follow under "values"
 * with rs_note_num, rs_note_int and rs_note_str: the viewer writes the note in the
 * page's language from them, with the values the code used rather than the digits the
 * English sentence kept. */
rs_step *rs_step_note(rs_step *s, const char *id, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void rs_note_num(rs_step *note, const char *key, double v);
void rs_note_int(rs_step *note, const char *key, long v);
void rs_note_str(rs_step *note, const char *key, const char *v);
bool rs_step_has_note(const rs_step *s, const char *id);

/* The whole trace as JSON text (malloc'ed, caller frees), or NULL when out of memory;
 * the trace stays as it was. */
char *rs_trace_print(const rs_trace *tr);
/* The same text, and the trace destroyed: the document is finished inside the buffer
 * its steps were written to, so a long trace is never held twice. NULL when out of
 * memory (the trace is destroyed all the same). */
char *rs_trace_finish(rs_trace *tr);

/* Formats v the way traces do: the shortest of %.15g, %.16g, %.17g that reads back
 * to v (trace_number.c). buf needs 32 bytes. */
void rs_format_double(double v, char *buf);

#endif

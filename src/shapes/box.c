/* box.c: ray–box (axis-aligned) by the lecture's front faces: intersect the three
 * faces that face the ray, keep the closest hit that lies inside its face.
 * Lesson 10: the box and its front faces.
 *
 * Step "box": object min max P0 V faces[{axis side front plane{N d} VdotN t P inside}]
 * exit t hit part. A face is the plane x_axis = min or max of the box; "front" says
 * whether it faces the ray (the lecture's three) or is a far face tried for the
 * exit; "exit" says the far faces were needed. part names the face hit ("xmin",
 * "xmax", ..., null on a miss). Notes: box.axis_parallel (a zero component of V:
 * that axis has no front face), box.origin_inside (no face faces an origin inside
 * the box: the far faces give the exit). */
#include "shape.h"
#include "kind.h"

#include <math.h>

static const char *const axis_names[3] = {"x", "y", "z"};
static const char *const part_names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

static RS_COLD rs_step *record_start(rs_trace *tr, const rs_box *b, const rs_ray *ray, long id)
{
    rs_step *st = rs_trace_step(tr, "box");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "min", b->min);
    rs_step_vec(st, "max", b->max);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    return st;
}

/* One face tried: the plane x_axis = value, as P·N + d = 0 with N the outward normal
 * (−e_axis for min, +e_axis for max), so V·N = ∓V_axis. */
static RS_COLD void record_face(rs_step *st, int axis, bool max, bool front, double value, double Va, double t,
                                rs_vec3 P, bool inside)
{
    rs_step *f = rs_step_push(st, "faces");
    rs_step_str(f, "axis", axis_names[axis]);
    rs_step_str(f, "side", max ? "max" : "min");
    rs_step_bool(f, "front", front);
    const double s = max ? 1.0 : -1.0;
    rs_step *pl = rs_step_obj(f, "plane");
    rs_step_vec(pl, "N", rs_v3(axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0));
    rs_step_num(pl, "d", -s * value);
    rs_step_num(f, "VdotN", s * Va);
    rs_step_num(f, "t", t);
    rs_step_vec(f, "P", P);
    rs_step_bool(f, "inside", inside);
}

static RS_COLD void record_end(rs_step *st, const rs_ray *ray, bool found, double t, int part, bool far,
                               double t_entry)
{
    rs_step_bool(st, "exit", far);
    if (found) rs_step_num(st, "t", t);
    else rs_step_null(st, "t");
    rs_step_bool(st, "hit", found && t > RS_T_EPS);
    rs_step_str(st, "part", found ? part_names[part] : NULL);
    for (int a = 0; a < 3; a++) {
        const double Va = rs_vget(ray->V, a);
        if (Va == 0.0)
            rs_note_str(rs_step_note(st, "box.axis_parallel",
                                     "V.%s = 0: the ray is parallel to the two %s faces, so neither faces it and "
                                     "dividing by V.%s would give ±inf; only the other axes have a front face.",
                                     axis_names[a], axis_names[a], axis_names[a]),
                        "axis", axis_names[a]);
    }
    if (far && found && t > RS_T_EPS) {
        rs_step *note = rs_step_note(st, "box.origin_inside",
                                     "The origin is inside the box (or on its surface): every front face lies behind "
                                     "it (the entry is at t = %.6g ≤ ε), so the lecture's three faces report no hit. "
                                     "raystep intersects the three far faces instead and takes the exit, t = %.6g.",
                                     t_entry, t);
        rs_note_num(note, "t_entry", t_entry);
        rs_note_num(note, "t", t);
    }
    rs_note_direction(st, ray);
    if (far) rs_note_self_hit(st, "t_entry", t_entry);
}

/* The faces of one pass: the front faces (far false) or the far ones. For each axis
 * with V_axis ≠ 0, the face met on entering is x = min when V_axis > 0 and x = max
 * when V_axis < 0; the far face is the other. Keeps the closest face whose point
 * P = P0 + tV lies inside its rectangle (the other two coordinates within the box);
 * returns its part, -1 when none. */
RS_TWIN int try_faces(const rs_box *b, const rs_ray *ray, bool far, double *t_best, rs_step *st)
{
    int part = -1;
    *t_best = INFINITY;
    for (int a = 0; a < 3; a++) {
        const double Va = rs_vget(ray->V, a);
        if (Va == 0.0) continue;                  /* this axis has no face toward the ray */
        const bool max = (Va < 0.0) != far;
        const double value = rs_vget(max ? b->max : b->min, a);
        /* The face's plane: t = −(P0·N + d)/(V·N) = (value − P0_axis)/V_axis */
        const double t = (value - rs_vget(ray->P0, a)) / Va;
        const rs_vec3 P = rs_ray_at(ray->P0, ray->V, t);
        const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
        const double p1 = rs_vget(P, a1), p2 = rs_vget(P, a2);
        const bool inside = p1 >= rs_vget(b->min, a1) && p1 <= rs_vget(b->max, a1) &&
                            p2 >= rs_vget(b->min, a2) && p2 <= rs_vget(b->max, a2);
        if (st != NULL) record_face(st, a, max, !far, value, Va, t, P, inside);
        if (inside && t < *t_best) {
            *t_best = t;
            part = (2 * a) + (max ? 1 : 0);
        }
    }
    return part;
}

RS_TWIN bool box_intersect(const rs_box *b, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    rs_step *st = NULL;
    if (RS_TRACING(tr)) st = record_start(tr, b, ray, id);
    double t_entry, t = NAN;
    int part = try_faces(b, ray, false, &t_entry, st);
    bool far = false;
    if (part >= 0) {
        t = t_entry;
        /* The entry is behind (t ≤ ε): the origin is inside the box, or the box lies
         * behind it. Either way the answer is the exit on a far face (the nearest point
         * in front, or else the farthest behind). */
        if (!(t_entry > RS_T_EPS)) {
            double t_exit;
            const int exit_part = try_faces(b, ray, true, &t_exit, st);
            far = true;
            if (exit_part >= 0) {
                t = t_exit;
                part = exit_part;
            }
        }
    }
    if (st != NULL) record_end(st, ray, part >= 0, t, part, far, t_entry);
    if (part < 0) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = part;
    return true;
}

static RS_COLD bool traced(const rs_box *b, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return box_intersect(b, ray, id, out, tr);
}

bool rs_box_intersect(const rs_box *b, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(b, ray, id, out, tr);
    return box_intersect(b, ray, id, out, NULL);
}

rs_vec3 rs_box_normal(const rs_box *b, int part)
{
    (void)b;
    /* The face's outward normal: ±e_axis, minus for the min face. */
    const int axis = part / 2;
    const double s = (part % 2) != 0 ? 1.0 : -1.0;
    return rs_v3(axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0);
}

const char *rs_box_part_name(int part)
{
    return (part >= 0 && part < 6) ? part_names[part] : "unknown";
}

/* ---- the kind: {"type": "box", "min": [..], "max": [..]} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    char num[32];
    rs_shape s = {.type = RS_SHAPE_BOX};
    rs_box *b = &s.u.box;
    if (!rs_json_vec3_field(ld, o, "min", true, rs_v3(0, 0, 0), &b->min)) return false;
    if (!rs_json_vec3_field(ld, o, "max", true, rs_v3(0, 0, 0), &b->max)) return false;
    for (int k = 0; k < 3; k++) {
        const double lo = rs_vget(b->min, k), hi = rs_vget(b->max, k);
        if (hi > lo) continue;
        char num2[32];
        size_t old = rs_json_path_key(ld, "max");
        rs_json_path_index(ld, k);
        rs_json_fail(ld, "must be greater than min[%d] = %s, got %s", k, rs_json_fmt_num(num, lo),
                     rs_json_fmt_num(num2, hi));
        rs_json_path_pop(ld, old);
        return false;
    }
    return rs_scene_add_shape(ld, scene, &s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_box_intersect(&s->u.box, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)P;
    return rs_box_normal(&s->u.box, is->part);
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    *min = s->u.box.min;
    *max = s->u.box.max;
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_box *b = &rs_scene_shape(scene, k)->u.box;
    rs_step_vec(o, "min", b->min);
    rs_step_vec(o, "max", b->max);
}

static const char *const keys[] = {"type", "name", "material", "min", "max"};
const rs_shape_kind rs_kind_box = {"box", RS_SHAPE_BOX, keys, RS_COUNT(keys), load, intersect, normal, bounds, describe};

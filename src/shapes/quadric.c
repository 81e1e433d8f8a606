/* quadric.c: what cylinder.c, cone.c and ellipsoid.c share: the frame of a cylinder or
 * cone, their trace step, the extent of a disc, and their scene fields.
 * Lesson 11: cylinder, cone and ellipsoid: "similar to the sphere".
 *
 * Step "cylinder" (and "cone", recorded here too): object base axis radius height
 * [apex k] P0 V P0_local V_local a b c discriminant t0 t1 roots[{t h within}]
 * caps[{part center N t P d2 r2 inside}] t hit part. roots are the body's (an
 * infinite surface) with their height h along the axis; caps are tested as the plane
 * through their centre, then the disc (d2 = squared distance from the centre, against
 * r2). part is "body", "base" or "top" (null on a miss). Notes: quadric.grazing,
 * quadric.beyond_height, quadric.cap_missed_by_body, quadric.a_zero. */
#include "quadric_int.h"
#include "kind.h"

#include <math.h>

static const char *const part_names[3] = {"body", "base", "top"};

const char *rs_quadric_part_name(int part)
{
    return (part >= 0 && part < 3) ? part_names[part] : "unknown";
}

void rs_quadric_setup(rs_quadric *q)
{
    /* U: the world axis after the one A is closest to (x → y → z → x), made
     * perpendicular to A. For A along z the frame is the world's (U = x, W = y); for
     * A along y it is U = z, W = x. */
    const double ax = fabs(q->A.x), ay = fabs(q->A.y), az = fabs(q->A.z);
    const rs_vec3 e = (ax >= ay && ax >= az) ? rs_v3(0, 1, 0) : (ay >= az ? rs_v3(0, 0, 1) : rs_v3(1, 0, 0));
    q->U = rs_normalize(rs_sub(e, rs_scale(q->A, rs_dot(e, q->A))));
}

static void record_cap(rs_step *st, const rs_quadric *q, const rs_cap *cap)
{
    rs_step *c = rs_step_push(st, "caps");
    const bool top = cap->part == RS_PART_TOP;
    rs_step_str(c, "part", part_names[cap->part]);
    rs_step_vec(c, "center", top ? rs_ray_at(q->B, q->A, q->h) : q->B);
    rs_step_vec(c, "N", top ? q->A : rs_neg(q->A));
    if (cap->parallel) {
        rs_step_null(c, "t");
        rs_step_null(c, "P");
        rs_step_null(c, "d2");
    } else {
        rs_step_num(c, "t", cap->t);
        rs_step_vec(c, "P", cap->P);
        rs_step_num(c, "d2", cap->d2);
    }
    rs_step_num(c, "r2", cap->r2);
    rs_step_bool(c, "inside", cap->inside);
}

static void record_notes(rs_step *st, bool cone, const rs_quadric *q, const rs_ray *ray,
                         const rs_quadric_values *v)
{
    const char *what = cone ? "cone" : "cylinder";
    if (v->a == 0.0) {
        if (cone)
            rs_note_str(rs_step_note(st, "quadric.a_zero",
                                     "a = 0: the ray is parallel to a line of the cone, so the quadratic is only "
                                     "linear (the formula's 2a is 0): its one root is t = −c/b."),
                        "case", "cone");
        else
            rs_note_str(rs_step_note(st, "quadric.a_zero",
                                     "a = V_local.x² + V_local.y² = 0: the ray runs parallel to the axis, so the "
                                     "quadratic has no roots (the formula would divide by 2a = 0); only the caps "
                                     "can be hit."),
                        "case", "cylinder");
    } else {
        rs_note_grazing(st, v->discriminant, v->b);
        if (!cone) rs_note_cancellation(st, v->a, v->b, v->c, v->discriminant);
    }
    for (int k = 0; k < v->n_roots && k < 2; k++) {
        /* Only a root a test without the height check would take: in front, and
         * nearer than the answer. */
        if (v->within[k] || !(v->t[k] > RS_T_EPS)) continue;
        if (v->found && v->t_hit > RS_T_EPS && v->t_hit <= v->t[k]) continue;
        const bool mirrored = cone && v->h[k] > q->h;
        rs_step *note = rs_step_note(st, "quadric.beyond_height",
                                     "The root t%d = %.6g meets the infinite %s at h = %.6g, outside 0 ≤ h ≤ height = "
                                     "%.6g%s: it is not on the closed %s and is rejected; a test without the height "
                                     "check would draw it.", k, v->t[k], cone ? "double cone" : "cylinder", v->h[k], q->h,
                                     mirrored ? " (above the apex, on the mirrored cone)" : "", what);
        rs_note_str(note, "case", mirrored ? "cone_mirrored" : what);
        rs_note_int(note, "root", k);
        rs_note_num(note, "t", v->t[k]);
        rs_note_num(note, "h", v->h[k]);
        rs_note_num(note, "height", q->h);
    }
    if (v->found && v->t_hit > RS_T_EPS && v->part != RS_PART_BODY) {
        double body_t = INFINITY;
        for (int k = 0; k < v->n_roots && k < 2; k++)
            if (v->within[k] && v->t[k] > RS_T_EPS && v->t[k] < body_t) body_t = v->t[k];
        rs_step *note;
        if (isinf(body_t)) {
            note = rs_step_note(st, "quadric.cap_missed_by_body",
                                "The hit is on the %s cap (t = %.6g). Testing only the body's quadratic would miss "
                                "it: no root lies within the height in front of the origin. A closed %s needs its "
                                "caps.", part_names[v->part], v->t_hit, what);
            rs_note_str(note, "case", "no_body_root");
            rs_note_str(note, "what", what);
        } else {
            note = rs_step_note(st, "quadric.cap_missed_by_body",
                                "The hit is on the %s cap (t = %.6g). Testing only the body's quadratic would miss "
                                "it and see the far side of the body at t = %.6g instead.",
                                part_names[v->part], v->t_hit, body_t);
            rs_note_str(note, "case", "far_side");
            rs_note_num(note, "body_t", body_t);
        }
        rs_note_str(note, "part", part_names[v->part]);
        rs_note_num(note, "t", v->t_hit);
    }
    rs_note_direction(st, ray);
    for (int k = 0; k < v->n_roots && k < 2; k++)
        if (v->within[k] && !(v->found && v->t[k] == v->t_hit)) rs_note_self_hit(st, k == 0 ? "t0" : "t1", v->t[k]);
    for (int k = 0; k < v->n_caps; k++)
        if (v->caps[k].inside && !(v->found && v->caps[k].t == v->t_hit))
            rs_note_self_hit(st, v->caps[k].part == RS_PART_TOP ? "t_top" : "t_base", v->caps[k].t);
}

void rs_quadric_record(rs_trace *tr, bool cone, const rs_quadric *q, const rs_ray *ray, long id,
                       const rs_quadric_values *v)
{
    rs_step *st = rs_trace_step(tr, cone ? "cone" : "cylinder");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "base", q->B);
    rs_step_vec(st, "axis", q->A);
    rs_step_num(st, "radius", q->r);
    rs_step_num(st, "height", q->h);
    if (cone) {
        rs_step_vec(st, "apex", rs_ray_at(q->B, q->A, q->h));
        rs_step_num(st, "k", v->k);
    }
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    rs_step_vec(st, "P0_local", v->P0l);
    rs_step_vec(st, "V_local", v->Vl);
    rs_step_num(st, "a", v->a);
    rs_step_num(st, "b", v->b);
    rs_step_num(st, "c", v->c);
    rs_step_num(st, "discriminant", v->discriminant);
    if (v->n_roots > 0) {
        rs_step_num(st, "t0", v->t[0]);
        rs_step_num(st, "t1", v->t[1]);
    } else {
        rs_step_null(st, "t0");
        rs_step_null(st, "t1");
    }
    rs_step_nums(st, "roots", NULL, 0);
    /* rs_step_nums made an empty array; rs_step_push appends to it. */
    for (int k = 0; k < v->n_roots && k < 2; k++) {
        rs_step *r = rs_step_push(st, "roots");
        rs_step_num(r, "t", v->t[k]);
        rs_step_num(r, "h", v->h[k]);
        rs_step_bool(r, "within", v->within[k]);
    }
    for (int k = 0; k < v->n_caps; k++) record_cap(st, q, &v->caps[k]);
    if (v->found) rs_step_num(st, "t", v->t_hit);
    else rs_step_null(st, "t");
    rs_step_bool(st, "hit", v->found && v->t_hit > RS_T_EPS);
    rs_step_str(st, "part", v->found ? part_names[v->part] : NULL);
    record_notes(st, cone, q, ray, v);
}

/* Half the extent of a disc of radius r with unit normal A along world axis i:
 * r √(1 − A_i²). */
rs_vec3 rs_disc_extent(rs_vec3 A, double r)
{
    return rs_v3(r * sqrt(fmax(0.0, 1.0 - (A.x * A.x))), r * sqrt(fmax(0.0, 1.0 - (A.y * A.y))),
                 r * sqrt(fmax(0.0, 1.0 - (A.z * A.z))));
}

/* ---- the scene's fields of a cylinder or cone ---- */

const char *const rs_quadric_keys[7] = {"type", "name", "material", "base", "axis", "radius", "height"};

bool rs_quadric_load(rs_loader *ld, const rs_json *o, rs_shape_type type, rs_scene *scene, int object)
{
    rs_shape s = {.type = type};
    rs_quadric *q = type == RS_SHAPE_CYLINDER ? &s.u.cylinder : &s.u.cone;
    if (!rs_json_vec3_field(ld, o, "base", true, rs_v3(0, 0, 0), &q->B)) return false;
    if (!rs_json_direction_field(ld, o, "axis", &q->A, NULL)) return false;
    if (!rs_json_positive_field(ld, o, "radius", &q->r)) return false;
    if (!rs_json_positive_field(ld, o, "height", &q->h)) return false;
    rs_quadric_setup(q);
    return rs_scene_add_shape(ld, scene, &s, object);
}

void rs_quadric_describe(rs_step *o, const rs_quadric *q, bool cone)
{
    rs_step_vec(o, "base", q->B);
    rs_step_vec(o, "axis", q->A);
    rs_step_num(o, "radius", q->r);
    rs_step_num(o, "height", q->h);
    /* The top disc's centre, or the cone's apex: B + h·A. */
    rs_step_vec(o, cone ? "apex" : "top", rs_ray_at(q->B, q->A, q->h));
    rs_step_vec(o, "U", q->U);
    rs_step_vec(o, "W", rs_cross(q->A, q->U));
}

/* cylinder.c: ray–cylinder (closed, capped), "similar to the sphere": the ray in the
 * cylinder's own frame, substituted into x² + y² = r², then the two caps as plane + disc.
 * Lesson 11: cylinder, cone and ellipsoid.
 *
 * Step "cylinder" (and "cone", recorded here too): object base axis radius height
 * [apex k] P0 V P0_local V_local a b c discriminant t0 t1 roots[{t h within}]
 * caps[{part center N t P d2 r2 inside}] t hit part. roots are the body's (an
 * infinite surface) with their height h along the axis; caps are tested as the plane
 * through their centre, then the disc (d2 = squared distance from the centre, against
 * r2). part is "body", "base" or "top" (null on a miss). Notes: quadric.grazing,
 * quadric.beyond_height, quadric.cap_missed_by_body, quadric.a_zero. */
#include "quadric_int.h"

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
            rs_step_note(st, "quadric.a_zero",
                         "a = 0: the ray is parallel to a line of the cone, so the quadratic is only linear "
                         "(the formula's 2a is 0): its one root is t = −c/b.");
        else
            rs_step_note(st, "quadric.a_zero",
                         "a = V_local.x² + V_local.y² = 0: the ray runs parallel to the axis, so the quadratic "
                         "has no roots (the formula would divide by 2a = 0); only the caps can be hit.");
    } else {
        rs_note_grazing(st, v->discriminant, v->b);
        if (!cone) rs_note_cancellation(st, v->a, v->b, v->c, v->discriminant);
    }
    for (int k = 0; k < v->n_roots && k < 2; k++) {
        /* Only a root a test without the height check would take: in front, and
         * nearer than the answer. */
        if (v->within[k] || !(v->t[k] > RS_T_EPS)) continue;
        if (v->found && v->t_hit > RS_T_EPS && v->t_hit <= v->t[k]) continue;
        rs_step_note(st, "quadric.beyond_height",
                     "The root t%d = %.6g meets the infinite %s at h = %.6g, outside 0 ≤ h ≤ height = %.6g%s: "
                     "it is not on the closed %s and is rejected; a test without the height check would draw it.",
                     k, v->t[k], cone ? "double cone" : "cylinder", v->h[k], q->h,
                     cone && v->h[k] > q->h ? " (above the apex, on the mirrored cone)" : "", what);
    }
    if (v->found && v->t_hit > RS_T_EPS && v->part != RS_PART_BODY) {
        double body_t = INFINITY;
        for (int k = 0; k < v->n_roots && k < 2; k++)
            if (v->within[k] && v->t[k] > RS_T_EPS && v->t[k] < body_t) body_t = v->t[k];
        if (isinf(body_t))
            rs_step_note(st, "quadric.cap_missed_by_body",
                         "The hit is on the %s cap (t = %.6g). Testing only the body's quadratic would miss it: "
                         "no root lies within the height in front of the origin. A closed %s needs its caps.",
                         part_names[v->part], v->t_hit, what);
        else
            rs_step_note(st, "quadric.cap_missed_by_body",
                         "The hit is on the %s cap (t = %.6g). Testing only the body's quadratic would miss it "
                         "and see the far side of the body at t = %.6g instead.", part_names[v->part], v->t_hit, body_t);
    }
    rs_note_direction(st, ray);
    for (int k = 0; k < v->n_roots && k < 2; k++)
        if (v->within[k] && !(v->found && v->t[k] == v->t_hit)) rs_note_self_hit(st, k == 0 ? "t0" : "t1", v->t[k]);
    for (int k = 0; k < v->n_caps; k++)
        if (v->caps[k].inside && !(v->found && v->caps[k].t == v->t_hit))
            rs_note_self_hit(st, v->caps[k].part == RS_PART_TOP ? "t (top cap)" : "t (base cap)", v->caps[k].t);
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

/* A body root: kept when its height h = P0_local.z + t V_local.z is within the body. */
RS_TWIN void body_root(rs_quadric_values *v, int k, double height, rs_nearest *best)
{
    v->h[k] = v->P0l.z + (v->t[k] * v->Vl.z);
    v->within[k] = v->h[k] >= 0.0 && v->h[k] <= height;
    if (v->within[k]) rs_nearest_add(best, v->t[k], RS_PART_BODY);
}

RS_TWIN bool cylinder_intersect(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    rs_quadric_values v;
    rs_quadric_local(q, ray, &v.P0l, &v.Vl);
    const rs_vec3 P = v.P0l, V = v.Vl;
    /* Substituting x = P.x + t V.x, y = P.y + t V.y into x² + y² = r² gives
     * a t² + b t + c = 0 with a = V.x² + V.y², b = 2 (P.x V.x + P.y V.y),
     * c = P.x² + P.y² − r² (local coordinates; z is free: the infinite cylinder). */
    v.k = NAN;
    v.a = (V.x * V.x) + (V.y * V.y);
    v.b = 2.0 * ((P.x * V.x) + (P.y * V.y));
    v.c = (P.x * P.x) + (P.y * P.y) - (q->r * q->r);
    /* b² − 4ac without its cancellation (rs_sphere_discriminant, in the plane z = 0). */
    v.discriminant = v.a > 0.0 ? rs_sphere_discriminant(rs_v3(P.x, P.y, 0.0), rs_v3(V.x, V.y, 0.0), v.a, q->r * q->r)
                               : (v.b * v.b) - (4.0 * v.a * v.c);
    v.t[0] = v.t[1] = NAN;
    v.n_roots = rs_quadratic_roots(v.a, v.b, v.c, v.discriminant, &v.t[0], &v.t[1]);
    rs_nearest best = rs_nearest_none();
    /* Keep the roots within the height: 0 ≤ h ≤ height. */
    if (v.n_roots > 0) {
        body_root(&v, 0, q->h, &best);
        body_root(&v, 1, q->h, &best);
    }
    /* The caps: the planes z = 0 and z = height, then the discs x² + y² ≤ r². */
    v.n_caps = 2;
    v.caps[0] = rs_cap_test(RS_PART_BASE, 0.0, q->r, ray, P, V);
    v.caps[1] = rs_cap_test(RS_PART_TOP, q->h, q->r, ray, P, V);
    if (v.caps[0].inside) rs_nearest_add(&best, v.caps[0].t, RS_PART_BASE);
    if (v.caps[1].inside) rs_nearest_add(&best, v.caps[1].t, RS_PART_TOP);
    /* The answer is the nearest of body and caps. */
    v.found = rs_nearest_get(&best, &v.t_hit, &v.part);
    if (RS_TRACING(tr)) rs_quadric_record(tr, false, q, ray, id, &v);
    if (!v.found) return false;
    out->t = v.t_hit;
    out->alpha = out->beta = 0.0;
    out->part = v.part;
    return true;
}

static RS_COLD bool traced(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return cylinder_intersect(q, ray, id, out, tr);
}

bool rs_cylinder_intersect(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(q, ray, id, out, tr);
    return cylinder_intersect(q, ray, id, out, NULL);
}

rs_vec3 rs_cylinder_normal(const rs_quadric *q, rs_vec3 P, int part)
{
    if (part == RS_PART_BASE) return rs_neg(q->A);
    if (part == RS_PART_TOP) return q->A;
    /* The body: radial, N = (Q − (Q·A) A) / r with Q = P − B. */
    const rs_vec3 Q = rs_sub(P, q->B);
    return rs_normalize(rs_sub(Q, rs_scale(q->A, rs_dot(Q, q->A))));
}

/* Half the extent of a disc of radius r with unit normal A along world axis i:
 * r √(1 − A_i²). */
rs_vec3 rs_disc_extent(rs_vec3 A, double r)
{
    return rs_v3(r * sqrt(fmax(0.0, 1.0 - (A.x * A.x))), r * sqrt(fmax(0.0, 1.0 - (A.y * A.y))),
                 r * sqrt(fmax(0.0, 1.0 - (A.z * A.z))));
}

void rs_cylinder_bounds(const rs_quadric *q, rs_vec3 *min, rs_vec3 *max)
{
    const rs_vec3 e = rs_disc_extent(q->A, q->r);
    const rs_vec3 top = rs_ray_at(q->B, q->A, q->h);
    *min = rs_sub(rs_vmin(q->B, top), e);
    *max = rs_add(rs_vmax(q->B, top), e);
}

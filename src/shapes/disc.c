/* disc.c: ray–disc: the plane through the centre, then the distance from the centre.
 * Lesson 11: the caps of the cylinder and cone, as a primitive of its own: the lecture's
 * ray–plane t = −(P0·N + d) / (V·N) with d = −N·C, then P = P0 + tV is on the disc
 * when |P − C|² ≤ r².
 *
 * Step "disc.test": object center N radius d P0 V P0dotN VdotN t P facing d2 r2
 * inside hit reason. t and P are null when the ray runs along the plane; d2 = |P − C|²
 * (null then too), r2 = r²; a point on the rim (d2 = r2) is on the disc, like the caps'.
 * facing: V·N < 0, the ray meets the side N points to; the disc is two-sided, like the
 * plane and the polygon, so either side is hit (the normal is turned toward the ray
 * when shading). reason: "parallel" (along the plane), "outside" (d2 > r2: past the
 * rim), "behind" (on the disc but t ≤ ε: at or behind P0) or "hit".
 * Notes: plane.parallel, plane.edge_on, disc.on_rim, ray.self_hit, ray.not_unit. */
#include "shape.h"
#include "kind.h"
#include "quadric_int.h"

#include <float.h>
#include <math.h>

/* Everything the test computed, for the trace. */
typedef struct disc_values {
    double P0dotN, VdotN;
    bool parallel;       /* the ray runs along the plane: no t */
    double t;
    rs_vec3 P;           /* P0 + t V */
    double d2, r2;       /* |P − C|² and r² */
    bool inside;         /* d2 ≤ r2 */
} disc_values;

static RS_COLD void record(rs_trace *tr, const rs_disc *c, const rs_ray *ray, long id, const disc_values *v)
{
    rs_step *st = rs_trace_step(tr, "disc.test");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "center", c->C);
    rs_step_vec(st, "N", c->N);
    rs_step_num(st, "radius", c->r);
    rs_step_num(st, "d", c->d);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    rs_step_num(st, "P0dotN", v->P0dotN);
    rs_step_num(st, "VdotN", v->VdotN);
    if (v->parallel) {
        rs_step_null(st, "t");
        rs_step_null(st, "P");
    } else {
        rs_step_num(st, "t", v->t);
        rs_step_vec(st, "P", v->P);
    }
    rs_step_bool(st, "facing", v->VdotN < 0.0);
    if (v->parallel) rs_step_null(st, "d2");
    else rs_step_num(st, "d2", v->d2);
    rs_step_num(st, "r2", v->r2);
    rs_step_bool(st, "inside", v->inside);
    const bool hit = v->inside && v->t > RS_T_EPS;
    rs_step_bool(st, "hit", hit);
    rs_step_str(st, "reason", v->parallel ? "parallel" : !v->inside ? "outside" : hit ? "hit" : "behind");
    if (v->parallel) rs_note_parallel(st, v->VdotN, ray, "disc");
    /* d2 and r2 agree to within their rounding: which side of the rim P lies on is
     * rounding's to decide. */
    if (!v->parallel && fabs(v->d2 - v->r2) <= (4.0 * DBL_EPSILON) * v->r2) {
        rs_step *note = rs_step_note(st, "disc.on_rim",
                                     "|P − C|² = %.17g and r² = %.17g agree to within their rounding: P is on the rim, "
                                     "and whether it counts as on the disc (|P − C|² ≤ r²) is decided by the last "
                                     "digits.", v->d2, v->r2);
        rs_note_num(note, "d2", v->d2);
        rs_note_num(note, "r2", v->r2);
    }
    if (v->inside) rs_note_self_hit(st, "t", v->t);
    rs_note_direction(st, ray);
}

RS_TWIN bool disc_intersect(const rs_disc *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    disc_values v;
    /* The plane through the centre (lesson 05): t = −(P0·N + d) / (V·N). A ray along
     * the plane, within the normal's rounding, sees the disc edge-on: no area. */
    v.VdotN = rs_dot(ray->V, c->N);
    v.P0dotN = rs_dot(ray->P0, c->N);
    v.parallel = rs_ray_along_plane(v.VdotN, ray);
    v.t = v.parallel ? NAN : -(v.P0dotN + c->d) / v.VdotN;
    /* Then the disc: P is on it when its squared distance from C is at most r². */
    v.P = rs_ray_at(ray->P0, ray->V, v.t);
    const rs_vec3 w = rs_sub(v.P, c->C);
    v.d2 = rs_dot(w, w);
    v.r2 = c->r * c->r;
    v.inside = !v.parallel && v.d2 <= v.r2;
    if (RS_TRACING(tr)) record(tr, c, ray, id, &v);
    if (!v.inside) return false;
    out->t = v.t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

static RS_COLD bool traced(const rs_disc *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return disc_intersect(c, ray, id, out, tr);
}

bool rs_disc_intersect(const rs_disc *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(c, ray, id, out, tr);
    return disc_intersect(c, ray, id, out, NULL);
}

void rs_disc_bounds(const rs_disc *c, rs_vec3 *min, rs_vec3 *max)
{
    /* Along world axis a the disc reaches r √(1 − N_a²) either side of C. */
    const rs_vec3 e = rs_disc_extent(c->N, c->r);
    *min = rs_sub(c->C, e);
    *max = rs_add(c->C, e);
}

/* ---- the kind: {"type": "disc", "center": C, "normal": N, "radius": r} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    rs_shape s = {.type = RS_SHAPE_DISC};
    rs_disc *c = &s.u.disc;
    if (!rs_json_vec3_field(ld, o, "center", true, rs_v3(0, 0, 0), &c->C)) return false;
    if (!rs_json_direction_field(ld, o, "normal", &c->N, NULL)) return false;
    if (!rs_json_positive_field(ld, o, "radius", &c->r)) return false;
    /* The plane P·N + d = 0 through the centre. */
    c->d = -rs_dot(c->N, c->C);
    return rs_scene_add_shape(ld, scene, &s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_disc_intersect(&s->u.disc, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)P;
    (void)is;
    return s->u.disc.N;
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    rs_disc_bounds(&s->u.disc, min, max);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_disc *c = &rs_scene_shape(scene, k)->u.disc;
    rs_step_vec(o, "center", c->C);
    rs_step_vec(o, "normal", c->N);
    rs_step_num(o, "radius", c->r);
    rs_step_num(o, "d", c->d);
}

static const char *const keys[] = {"type", "name", "material", "center", "normal", "radius"};
const rs_shape_kind rs_kind_disc = {"disc", RS_SHAPE_DISC, keys, RS_COUNT(keys), load, intersect, normal, bounds, describe};

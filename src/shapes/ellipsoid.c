/* ellipsoid.c: ray–ellipsoid, "similar to the sphere": scaled by its radii, the
 * ellipsoid is the unit sphere, and the ray in that frame gives the sphere's quadratic.
 * Lesson 11: cylinder, cone and ellipsoid.
 *
 * Step "ellipsoid": object center radii P0 V P0_local V_local a b c discriminant
 * t0 t1 t hit part, with P0_local = (P0 − C) / radii and V_local = V / radii
 * (component by component), a = V_local·V_local, b = 2 P0_local·V_local and
 * c = P0_local·P0_local − 1. t means the same in both frames. part is "body".
 * Notes: quadric.grazing. */
#include "quadric_int.h"
#include "kind.h"

#include <math.h>

static RS_COLD void record(rs_trace *tr, const rs_ellipsoid *e, const rs_ray *ray, long id, rs_vec3 P0l,
                           rs_vec3 Vl, double a, double b, double c, double discriminant, int n_roots,
                           double t0, double t1, double t)
{
    rs_step *st = rs_trace_step(tr, "ellipsoid");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "center", e->C);
    rs_step_vec(st, "radii", e->R);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    rs_step_vec(st, "P0_local", P0l);
    rs_step_vec(st, "V_local", Vl);
    rs_step_num(st, "a", a);
    rs_step_num(st, "b", b);
    rs_step_num(st, "c", c);
    rs_step_num(st, "discriminant", discriminant);
    if (n_roots > 0) {
        rs_step_num(st, "t0", t0);
        rs_step_num(st, "t1", t1);
        rs_step_num(st, "t", t);
    } else {
        rs_step_null(st, "t0");
        rs_step_null(st, "t1");
        rs_step_null(st, "t");
    }
    rs_step_bool(st, "hit", n_roots > 0 && t > RS_T_EPS);
    rs_step_str(st, "part", n_roots > 0 ? "body" : NULL);
    rs_note_grazing(st, discriminant, b);
    rs_note_cancellation(st, a, b, c, discriminant);
    rs_note_direction(st, ray);
    if (n_roots > 0 && t != t0) rs_note_self_hit(st, "t0", t0);
}

RS_TWIN bool ellipsoid_intersect(const rs_ellipsoid *e, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    /* Into the ellipsoid's frame: x/a, y/b, z/c about the centre, where
     * (x/a)² + (y/b)² + (z/c)² = 1 is the unit sphere. */
    const rs_vec3 P0l = rs_v3((ray->P0.x - e->C.x) / e->R.x, (ray->P0.y - e->C.y) / e->R.y,
                              (ray->P0.z - e->C.z) / e->R.z);
    const rs_vec3 Vl = rs_v3(ray->V.x / e->R.x, ray->V.y / e->R.y, ray->V.z / e->R.z);
    /* As for the sphere with O = 0, r = 1: a = V·V (no longer 1), b = 2 V·P0, c = P0·P0 − 1. */
    const double a = rs_dot(Vl, Vl);
    const double b = 2.0 * rs_dot(Vl, P0l);
    const double c = rs_dot(P0l, P0l) - 1.0;
    /* b² − 4ac without its cancellation (rs_sphere_discriminant). */
    const double discriminant = rs_sphere_discriminant(P0l, Vl, a, 1.0);
    double t0 = NAN, t1 = NAN;
    const int n_roots = rs_quadratic_roots(a, b, c, discriminant, &t0, &t1);
    /* The nearest root in front, else the farther one (both behind). */
    const double t = t0 > RS_T_EPS ? t0 : t1;
    if (RS_TRACING(tr)) record(tr, e, ray, id, P0l, Vl, a, b, c, discriminant, n_roots, t0, t1, t);
    if (n_roots == 0) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = RS_PART_BODY;
    return true;
}

static RS_COLD bool traced(const rs_ellipsoid *e, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return ellipsoid_intersect(e, ray, id, out, tr);
}

bool rs_ellipsoid_intersect(const rs_ellipsoid *e, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(e, ray, id, out, tr);
    return ellipsoid_intersect(e, ray, id, out, NULL);
}

rs_vec3 rs_ellipsoid_normal(const rs_ellipsoid *e, rs_vec3 P)
{
    /* The gradient of (x/a)² + (y/b)² + (z/c)² − 1: 2 ((x − C.x)/a², (y − C.y)/b², (z − C.z)/c²). */
    const rs_vec3 Q = rs_sub(P, e->C);
    return rs_normalize(rs_v3((Q.x / e->R.x) / e->R.x, (Q.y / e->R.y) / e->R.y, (Q.z / e->R.z) / e->R.z));
}

/* ---- the kind: {"type": "ellipsoid", "center": C, "radii": R} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    rs_shape s = {.type = RS_SHAPE_ELLIPSOID};
    rs_ellipsoid *e = &s.u.ellipsoid;
    if (!rs_json_vec3_field(ld, o, "center", true, rs_v3(0, 0, 0), &e->C)) return false;
    if (!rs_json_vec3_field(ld, o, "radii", true, rs_v3(0, 0, 0), &e->R)) return false;
    for (int k = 0; k < 3; k++) {
        size_t old = rs_json_path_key(ld, "radii");
        rs_json_path_index(ld, k);
        if (!rs_json_check_size(ld, rs_vget(e->R, k))) return false;
        rs_json_path_pop(ld, old);
    }
    return rs_scene_add_shape(ld, scene, &s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_ellipsoid_intersect(&s->u.ellipsoid, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)is;
    return rs_ellipsoid_normal(&s->u.ellipsoid, P);
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    *min = rs_sub(s->u.ellipsoid.C, s->u.ellipsoid.R);
    *max = rs_add(s->u.ellipsoid.C, s->u.ellipsoid.R);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_ellipsoid *e = &rs_scene_shape(scene, k)->u.ellipsoid;
    rs_step_vec(o, "center", e->C);
    rs_step_vec(o, "radii", e->R);
}

static const char *const keys[] = {"type", "name", "material", "center", "radii"};
const rs_shape_kind rs_kind_ellipsoid = {"ellipsoid", RS_SHAPE_ELLIPSOID, keys, RS_COUNT(keys), load, intersect, normal, bounds, describe};

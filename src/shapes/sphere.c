/* sphere.c: ray–sphere intersection, both of the lecture's methods.
 * Lessons 03 (algebraic) and 04 (geometric). */
#include "shape.h"
#include "kind.h"

#include <math.h>

/* Of two roots t0 <= t1: the nearest in front of the origin, else the farther one
 * (both behind). The caller's closest-hit loop rejects t <= RS_T_EPS. */
static double pick_root(double t0, double t1)
{
    if (t0 > RS_T_EPS) return t0;
    return t1;
}

static void record_roots(rs_step *st, bool found, double t0, double t1, double t)
{
    if (found) {
        rs_step_num(st, "t0", t0);
        rs_step_num(st, "t1", t1);
        rs_step_num(st, "t", t);
    } else {
        rs_step_null(st, "t0");
        rs_step_null(st, "t1");
        rs_step_null(st, "t");
    }
}

static RS_COLD void record_algebraic(rs_trace *tr, const rs_sphere *s, const rs_ray *ray, long id, double a,
                                     double b, double c, double discriminant, double t0, double t1, double t)
{
    const bool line_hits = discriminant >= 0.0;
    rs_step *st = rs_trace_step(tr, "sphere.algebraic");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "O", s->O);
    rs_step_num(st, "r", s->r);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    rs_step_num(st, "a", a);
    rs_step_num(st, "b", b);
    rs_step_num(st, "c", c);
    rs_step_num(st, "discriminant", discriminant);
    record_roots(st, line_hits, t0, t1, t);
    rs_note_cancellation(st, a, b, c, discriminant);
    rs_step_bool(st, "hit", line_hits && t > RS_T_EPS);
    rs_note_direction(st, ray);
    if (line_hits) {
        /* A root ≈ 0 that is passed over; one that is returned is flagged by scene.closest. */
        if (t != t0) rs_note_self_hit(st, "t0", t0);
    }
}

RS_TWIN bool algebraic(const rs_sphere *s, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    const rs_vec3 V = ray->V;
    const rs_vec3 P0_O = rs_sub(ray->P0, s->O);
    /* Substituting P = P0 + tV into |P − O|² − r² = 0 gives a t² + b t + c = 0 with
     * a = V·V (1 for a unit V), b = 2 V·(P0 − O), c = |P0 − O|² − r². */
    const double a = rs_dot(V, V);
    const double b = 2.0 * rs_dot(V, P0_O);
    const double c = rs_dot(P0_O, P0_O) - (s->r * s->r);
    /* b² − 4ac, computed without its cancellation (rs_sphere_discriminant). */
    const double discriminant = rs_sphere_discriminant(P0_O, V, a, s->r * s->r);
    if (!(discriminant >= 0.0)) {
        if (RS_TRACING(tr)) record_algebraic(tr, s, ray, id, a, b, c, discriminant, NAN, NAN, NAN);
        return false;
    }
    /* t = (−b ± √(b² − 4ac)) / 2a */
    const double root = sqrt(discriminant);
    const double t0 = (-b - root) / (2.0 * a);
    const double t1 = (-b + root) / (2.0 * a);
    const double t = pick_root(t0, t1);
    if (RS_TRACING(tr)) record_algebraic(tr, s, ray, id, a, b, c, discriminant, t0, t1, t);
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

/* The quantities of the geometric method, as the code computed them. */
typedef struct geometric_values {
    rs_vec3 V, L;
    double t_ca, L2, d2, r2, t_hc, t0, t1, t;
    bool inside;
    const char *exit;
} geometric_values;

static RS_COLD void record_geometric(rs_trace *tr, const rs_sphere *s, const rs_ray *ray, long id,
                                     const geometric_values *g)
{
    rs_step *st = rs_trace_step(tr, "sphere.geometric");
    rs_step_int(st, "object", id);
    rs_step_vec(st, "O", s->O);
    rs_step_num(st, "r", s->r);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", g->V);
    rs_step_vec(st, "L", g->L);
    rs_step_num(st, "t_ca", g->t_ca);
    rs_step_num(st, "L2", g->L2);
    rs_step_num(st, "d2", g->d2);
    rs_step_num(st, "r2", g->r2);
    rs_step_bool(st, "inside", g->inside);
    if (g->exit == NULL) rs_step_num(st, "t_hc", g->t_hc);
    else rs_step_null(st, "t_hc");
    record_roots(st, g->exit == NULL, g->t0, g->t1, g->t);
    rs_step_str(st, "exit", g->exit);
    rs_step_bool(st, "hit", g->exit == NULL && g->t > RS_T_EPS);
    if (fabs((g->L2 - (g->t_ca * g->t_ca)) - g->d2) > 1e-9 * g->L2) {
        rs_step *note = rs_step_note(st, "sphere.cancellation",
                                     "L·L − t_ca² computed as written gives %.6g, not d² = %.6g: L·L = %.6g and t_ca² "
                                     "agree in nearly all their digits (the eye is far from the sphere), so their "
                                     "difference is mostly rounding. raystep computes d² as |L − t_ca·V|², the squared "
                                     "length of the perpendicular from the ray to O, the same number with the digits "
                                     "that matter.", g->L2 - (g->t_ca * g->t_ca), g->d2, g->L2);
        rs_note_num(note, "as_written", g->L2 - (g->t_ca * g->t_ca));
        rs_note_num(note, "d2", g->d2);
        rs_note_num(note, "L2", g->L2);
    }
    if (g->t_ca < 0.0 && g->inside) {
        rs_step *note = rs_step_note(st, "sphere.t_ca_negative_inside",
                                     "t_ca = %.6g < 0, but the origin is inside the sphere (|L|² = %.6g < r² = %.6g): "
                                     "the lecture's early-out \"if (t_ca < 0) return 0\" would miss here; "
                                     "raystep goes on and takes the far root t1.", g->t_ca, g->L2, g->r2);
        rs_note_num(note, "t_ca", g->t_ca);
        rs_note_num(note, "L2", g->L2);
        rs_note_num(note, "r2", g->r2);
    }
    rs_note_direction(st, ray);
    if (g->exit == NULL) {
        if (g->t != g->t0) rs_note_self_hit(st, "t0", g->t0);
    }
}

RS_TWIN bool geometric(const rs_sphere *s, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    geometric_values g;
    /* The lecture's construction assumes |V| = 1; with any other length we work
     * along V/|V| and convert back at the end (t along V = t along V/|V| ÷ |V|). */
    const double len = rs_length(ray->V);
    g.V = rs_scale(ray->V, 1.0 / len);
    g.L = rs_sub(s->O, ray->P0);
    /* Closest approach of the ray to O: t_ca = L·V */
    g.t_ca = rs_dot(g.L, g.V);
    g.L2 = rs_dot(g.L, g.L);
    g.r2 = s->r * s->r;
    /* The origin is inside when |L|² < r²: then the ray always hits, whatever t_ca. */
    g.inside = g.L2 < g.r2;
    /* Squared distance from O to the ray: d² = L·L − t_ca², computed as |L − t_ca V|²
     * (the same number: L − t_ca V is the perpendicular from the ray to O), which
     * keeps its digits when the eye is far (L·L and t_ca² then agree in all of theirs). */
    const rs_vec3 perp = rs_sub(g.L, rs_scale(g.V, g.t_ca));
    g.d2 = rs_dot(perp, perp);
    g.exit = NULL;
    g.t_hc = g.t0 = g.t1 = g.t = NAN;
    if (g.t_ca < 0.0 && !g.inside) {
        g.exit = "t_ca<0";              /* sphere behind the origin */
    } else if (g.d2 > g.r2) {
        g.exit = "d2>r2";               /* the ray passes beside the sphere */
    } else {
        /* Half-chord: t_hc = √(r² − d²); the roots are t_ca ∓ t_hc */
        g.t_hc = sqrt(g.r2 - g.d2);
        g.t0 = (g.t_ca - g.t_hc) / len;
        g.t1 = (g.t_ca + g.t_hc) / len;
        g.t = pick_root(g.t0, g.t1);
    }
    if (RS_TRACING(tr)) record_geometric(tr, s, ray, id, &g);
    if (g.exit != NULL) return false;
    out->t = g.t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

static RS_COLD bool traced(const rs_sphere *s, const rs_ray *ray, rs_sphere_method method, long id,
                           rs_isect *out, rs_trace *tr)
{
    if (method == RS_SPHERE_GEOMETRIC) return geometric(s, ray, id, out, tr);
    return algebraic(s, ray, id, out, tr);
}

bool rs_sphere_intersect(const rs_sphere *s, const rs_ray *ray, rs_sphere_method method, long id,
                         rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(s, ray, method, id, out, tr);
    if (method == RS_SPHERE_GEOMETRIC) return geometric(s, ray, id, out, NULL);
    return algebraic(s, ray, id, out, NULL);
}

/* ---- the kind: {"type": "sphere", "center": O, "radius": r} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    rs_shape s = {.type = RS_SHAPE_SPHERE};
    rs_sphere *sp = &s.u.sphere;
    if (!rs_json_vec3_field(ld, o, "center", true, rs_v3(0, 0, 0), &sp->O)) return false;
    if (!rs_json_positive_field(ld, o, "radius", &sp->r)) return false;
    return rs_scene_add_shape(ld, scene, &s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    return rs_sphere_intersect(&s->u.sphere, ray, m->sphere, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)is;
    /* N = (P − O) / |P − O| */
    return rs_normalize(rs_sub(P, s->u.sphere.O));
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    const rs_vec3 r = rs_v3(s->u.sphere.r, s->u.sphere.r, s->u.sphere.r);
    *min = rs_sub(s->u.sphere.O, r);
    *max = rs_add(s->u.sphere.O, r);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_sphere *sp = &rs_scene_shape(scene, k)->u.sphere;
    rs_step_vec(o, "center", sp->O);
    rs_step_num(o, "radius", sp->r);
}

static const char *const keys[] = {"type", "name", "material", "center", "radius"};
const rs_shape_kind rs_kind_sphere = {"sphere", RS_SHAPE_SPHERE, keys, RS_COUNT(keys), load, intersect, normal, bounds, describe};

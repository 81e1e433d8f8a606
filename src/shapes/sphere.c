/* sphere.c: ray–sphere intersection, both of the lecture's methods.
 * Lessons 03 (algebraic) and 04 (geometric). */
#include "shape.h"

#include <math.h>

/* Of two roots t0 <= t1: the nearest in front of the origin, else the farther one
 * (both behind). The caller's closest-hit loop rejects t <= RS_T_EPS. */
static double pick_root(double t0, double t1)
{
    if (t0 > RS_T_EPS) return t0;
    return t1;
}

static bool algebraic(const rs_sphere *s, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    const rs_vec3 P0 = ray->P0, V = ray->V, O = s->O;
    const rs_vec3 P0_O = rs_sub(P0, O);
    /* Substituting P = P0 + tV into |P − O|² − r² = 0 gives a t² + b t + c = 0 with
     * a = V·V (1 for a unit V), b = 2 V·(P0 − O), c = |P0 − O|² − r². */
    const double a = rs_dot(V, V);
    const double b = 2.0 * rs_dot(V, P0_O);
    const double c = rs_dot(P0_O, P0_O) - (s->r * s->r);
    const double discriminant = (b * b) - (4.0 * a * c);
    const bool line_hits = discriminant >= 0.0;
    double t0 = NAN, t1 = NAN, t = NAN;
    if (line_hits) {
        /* t = (−b ± √(b² − 4ac)) / 2a */
        const double root = sqrt(discriminant);
        t0 = (-b - root) / (2.0 * a);
        t1 = (-b + root) / (2.0 * a);
        t = pick_root(t0, t1);
    }
    if (RS_TRACING(tr)) {
        rs_step *st = rs_trace_step(tr, "sphere.algebraic");
        rs_step_int(st, "object", id);
        rs_step_vec(st, "O", O);
        rs_step_num(st, "r", s->r);
        rs_step_vec(st, "P0", P0);
        rs_step_vec(st, "V", V);
        rs_step_num(st, "a", a);
        rs_step_num(st, "b", b);
        rs_step_num(st, "c", c);
        rs_step_num(st, "discriminant", discriminant);
        if (line_hits) {
            rs_step_num(st, "t0", t0);
            rs_step_num(st, "t1", t1);
            rs_step_num(st, "t", t);
        } else {
            rs_step_null(st, "t0");
            rs_step_null(st, "t1");
            rs_step_null(st, "t");
        }
        rs_step_bool(st, "hit", line_hits && t > RS_T_EPS);
        rs_note_direction(st, ray);
        if (line_hits) {
            rs_note_self_hit(st, "t0", t0);
            rs_note_self_hit(st, "t1", t1);
        }
    }
    if (!line_hits) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

static bool geometric(const rs_sphere *s, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    const rs_vec3 P0 = ray->P0, O = s->O;
    /* The lecture's construction assumes |V| = 1; with any other length we work
     * along V/|V| and convert back at the end (t along V = t along V/|V| ÷ |V|). */
    const double len = rs_length(ray->V);
    const rs_vec3 V = rs_scale(ray->V, 1.0 / len);
    const rs_vec3 L = rs_sub(O, P0);
    /* Closest approach of the ray to O: t_ca = L·V */
    const double t_ca = rs_dot(L, V);
    const double L2 = rs_dot(L, L);
    const double r2 = s->r * s->r;
    /* The origin is inside when |L|² < r²: then the ray always hits, whatever t_ca. */
    const bool inside = L2 < r2;
    /* Squared distance from O to the ray: d² = L·L − t_ca² */
    const double d2 = L2 - (t_ca * t_ca);
    const char *exit = NULL;
    double t_hc = NAN, t0 = NAN, t1 = NAN, t = NAN;
    if (t_ca < 0.0 && !inside) {
        exit = "t_ca<0";              /* sphere behind the origin */
    } else if (d2 > r2) {
        exit = "d2>r2";               /* the ray passes beside the sphere */
    } else {
        /* Half-chord: t_hc = √(r² − d²); the roots are t_ca ∓ t_hc */
        t_hc = sqrt(r2 - d2);
        t0 = (t_ca - t_hc) / len;
        t1 = (t_ca + t_hc) / len;
        t = pick_root(t0, t1);
    }
    if (RS_TRACING(tr)) {
        rs_step *st = rs_trace_step(tr, "sphere.geometric");
        rs_step_int(st, "object", id);
        rs_step_vec(st, "O", O);
        rs_step_num(st, "r", s->r);
        rs_step_vec(st, "P0", P0);
        rs_step_vec(st, "V", V);
        rs_step_vec(st, "L", L);
        rs_step_num(st, "t_ca", t_ca);
        rs_step_num(st, "L2", L2);
        rs_step_num(st, "d2", d2);
        rs_step_num(st, "r2", r2);
        rs_step_bool(st, "inside", inside);
        if (exit == NULL) {
            rs_step_num(st, "t_hc", t_hc);
            rs_step_num(st, "t0", t0);
            rs_step_num(st, "t1", t1);
            rs_step_num(st, "t", t);
        } else {
            rs_step_null(st, "t_hc");
            rs_step_null(st, "t0");
            rs_step_null(st, "t1");
            rs_step_null(st, "t");
        }
        rs_step_str(st, "exit", exit);
        rs_step_bool(st, "hit", exit == NULL && t > RS_T_EPS);
        if (t_ca < 0.0 && inside)
            rs_step_note(st, "sphere.t_ca_negative_inside",
                         "t_ca = %.6g < 0, but the origin is inside the sphere (|L|² = %.6g < r² = %.6g): "
                         "the lecture's early-out \"if (t_ca < 0) return 0\" would miss here; "
                         "raystep goes on and takes the far root t1.", t_ca, L2, r2);
        rs_note_direction(st, ray);
        if (exit == NULL) {
            rs_note_self_hit(st, "t0", t0);
            rs_note_self_hit(st, "t1", t1);
        }
    }
    if (exit != NULL) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

bool rs_sphere_intersect(const rs_sphere *s, const rs_ray *ray, rs_sphere_method method, long id,
                         rs_isect *out, rs_trace *tr)
{
    if (method == RS_SPHERE_GEOMETRIC) return geometric(s, ray, id, out, tr);
    return algebraic(s, ray, id, out, tr);
}

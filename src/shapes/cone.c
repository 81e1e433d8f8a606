/* cone.c: ray–cone (closed by its base disc), "similar to the sphere": the ray in the
 * cone's own frame, substituted into x² + y² = (k (h − z))² with k = r/h, then the
 * base as plane + disc. The apex is at B + h·A, where the radius reaches 0.
 * Lesson 11: cylinder, cone and ellipsoid. The step "cone" is recorded by
 * rs_quadric_record (quadric.c documents its fields). */
#include "quadric_int.h"
#include "kind.h"

#include <float.h>
#include <math.h>

/* A body root: kept when its height h = P0_local.z + t V_local.z is within the body,
 * and its point no farther from the axis than the base's radius (up to rounding)
 * (0 ≤ h ≤ height: below the apex, where the equation's mirrored cone begins). */
RS_TWIN void body_root(rs_quadric_values *v, int k, double height, double radius, rs_nearest *best)
{
    v->h[k] = v->P0l.z + (v->t[k] * v->Vl.z);
    /* The body lies within the radius r of its base: a root farther from the axis is
     * rounding. On a cone far flatter than wide (k = r/h of 1e20) the quadratic's
     * coefficients are all k² and h's rounding alone puts a "root" in 0 ≤ h ≤ height
     * anywhere on the base's plane (the fuzzers found one 2.4 radii out). The bound
     * allows the rounding of the point, 32ε (|P0| + |t||V|) in local coordinates. */
    const double x = v->P0l.x + (v->t[k] * v->Vl.x), y = v->P0l.y + (v->t[k] * v->Vl.y);
    const double slack = (32.0 * DBL_EPSILON) * (rs_length(v->P0l) + (fabs(v->t[k]) * rs_length(v->Vl)));
    const bool near_axis = (x * x) + (y * y) <= (radius + slack) * (radius + slack);
    v->within[k] = v->h[k] >= 0.0 && v->h[k] <= height && near_axis;
    if (v->within[k]) rs_nearest_add(best, v->t[k], RS_PART_BODY);
}

RS_TWIN bool cone_intersect(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    rs_quadric_values v;
    rs_quadric_local(q, ray, &v.P0l, &v.Vl);
    const rs_vec3 P = v.P0l, V = v.Vl;
    /* The radius at height z is k (h − z), k = r/h. Substituting the ray into
     * x² + y² − k² (h − z)² = 0, with g = h − P.z the origin's depth below the apex:
     * a = V.x² + V.y² − k² V.z², b = 2 (P.x V.x + P.y V.y + k² g V.z),
     * c = P.x² + P.y² − k² g². */
    v.k = q->r / q->h;
    const double k2 = v.k * v.k;
    const double g = q->h - P.z;
    v.a = (V.x * V.x) + (V.y * V.y) - (k2 * V.z * V.z);
    v.b = 2.0 * ((P.x * V.x) + (P.y * V.y) + (k2 * g * V.z));
    v.c = (P.x * P.x) + (P.y * P.y) - (k2 * g * g);
    v.discriminant = (v.b * v.b) - (4.0 * v.a * v.c);
    v.t[0] = v.t[1] = NAN;
    /* a = 0 when the ray is parallel to a line of the cone: one root, t = −c/b. */
    v.n_roots = rs_quadratic_roots(v.a, v.b, v.c, v.discriminant, &v.t[0], &v.t[1]);
    rs_nearest best = rs_nearest_none();
    if (v.n_roots > 0) {
        body_root(&v, 0, q->h, q->r, &best);
        body_root(&v, 1, q->h, q->r, &best);
    }
    /* The base: the plane z = 0, then the disc x² + y² ≤ r². */
    v.n_caps = 1;
    v.caps[0] = rs_cap_test(RS_PART_BASE, 0.0, q->r, ray, P, V);
    if (v.caps[0].inside) rs_nearest_add(&best, v.caps[0].t, RS_PART_BASE);
    v.found = rs_nearest_get(&best, &v.t_hit, &v.part);
    if (RS_TRACING(tr)) rs_quadric_record(tr, true, q, ray, id, &v);
    if (!v.found) return false;
    out->t = v.t_hit;
    out->alpha = out->beta = 0.0;
    out->part = v.part;
    return true;
}

static RS_COLD bool traced(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return cone_intersect(q, ray, id, out, tr);
}

bool rs_cone_intersect(const rs_quadric *q, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(q, ray, id, out, tr);
    return cone_intersect(q, ray, id, out, NULL);
}

rs_vec3 rs_cone_normal(const rs_quadric *q, rs_vec3 P, int part)
{
    if (part == RS_PART_BASE) return rs_neg(q->A);
    /* The gradient of x² + y² − k² (h − z)² is 2 (x, y, k² (h − z)) = 2ρ (R, k) on the
     * surface (ρ = k (h − z), R the unit radial direction): N = (R + k A) / √(1 + k²),
     * tilted from the radial toward the apex. At the apex itself, R is undefined: A. */
    const rs_vec3 Q = rs_sub(P, q->B);
    const rs_vec3 radial = rs_sub(Q, rs_scale(q->A, rs_dot(Q, q->A)));
    const double rho = rs_length(radial);
    if (!(rho > 0.0)) return q->A;
    return rs_normalize(rs_add(rs_scale(radial, 1.0 / rho), rs_scale(q->A, q->r / q->h)));
}

void rs_cone_bounds(const rs_quadric *q, rs_vec3 *min, rs_vec3 *max)
{
    const rs_vec3 e = rs_disc_extent(q->A, q->r);
    const rs_vec3 apex = rs_ray_at(q->B, q->A, q->h);
    *min = rs_vmin(rs_sub(q->B, e), apex);
    *max = rs_vmax(rs_add(q->B, e), apex);
}

/* ---- the kind: {"type": "cone", "base": B, "axis": A, "radius": r, "height": h} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    return rs_quadric_load(ld, o, RS_SHAPE_CONE, scene, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_cone_intersect(&s->u.cone, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    return rs_cone_normal(&s->u.cone, P, is->part);
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    rs_cone_bounds(&s->u.cone, min, max);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    rs_quadric_describe(o, &rs_scene_shape(scene, k)->u.cone, true);
}

const rs_shape_kind rs_kind_cone = {"cone", RS_SHAPE_CONE, rs_quadric_keys, 7, load, intersect, normal, bounds, describe};

/* cylinder.c: ray–cylinder (closed, capped), "similar to the sphere": the ray in the
 * cylinder's own frame, substituted into x² + y² = r², then the two caps as plane + disc.
 * Lesson 11: cylinder, cone and ellipsoid. The step "cylinder" is recorded by
 * rs_quadric_record (quadric.c documents its fields). */
#include "quadric_int.h"
#include "kind.h"

#include <math.h>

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

void rs_cylinder_bounds(const rs_quadric *q, rs_vec3 *min, rs_vec3 *max)
{
    const rs_vec3 e = rs_disc_extent(q->A, q->r);
    const rs_vec3 top = rs_ray_at(q->B, q->A, q->h);
    *min = rs_sub(rs_vmin(q->B, top), e);
    *max = rs_add(rs_vmax(q->B, top), e);
}

/* ---- the kind: {"type": "cylinder", "base": B, "axis": A, "radius": r, "height": h} ---- */

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    return rs_quadric_load(ld, o, RS_SHAPE_CYLINDER, scene, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_cylinder_intersect(&s->u.cylinder, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    return rs_cylinder_normal(&s->u.cylinder, P, is->part);
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    rs_cylinder_bounds(&s->u.cylinder, min, max);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    rs_quadric_describe(o, &rs_scene_shape(scene, k)->u.cylinder, false);
}

const rs_shape_kind rs_kind_cylinder = {"cylinder", RS_SHAPE_CYLINDER, rs_quadric_keys, 7, load, intersect, normal, bounds, describe};

/* triangle.c: ray–triangle intersection: the plane, then an inside test.
 * Lessons 06 (edge normals) and 07 (barycentric areas). */
#include "shape.h"
#include "kind.h"

#include <float.h>
#include <math.h>

bool rs_triangle_setup(rs_triangle *tri)
{
    const rs_vec3 cross = rs_cross(rs_sub(tri->T[1], tri->T[0]), rs_sub(tri->T[2], tri->T[0]));
    /* Where squaring cross's components could underflow (legs of 1e-81 give squares
     * of 1e-324) or overflow, |cross| is taken through its largest component, so that
     * a good triangle never looks collinear; elsewhere the plain length. */
    const double m = fmax(fabs(cross.x), fmax(fabs(cross.y), fabs(cross.z)));
    if (!(m > 0.0) || !isfinite(m)) return false;
    const double len = m >= 0x1p-500 && m <= 0x1p500 ? rs_length(cross) : m * rs_length(rs_scale(cross, 1.0 / m));
    if (!(len > 0.0) || !isfinite(len)) return false;
    tri->N = rs_scale(cross, 1.0 / len);
    tri->d = -rs_dot(tri->N, tri->T[0]);
    tri->area = 0.5 * len;
    return true;
}

/* Signed area of A B C, positive when counter-clockwise seen from the side N points to. */
static double signed_area(rs_vec3 A, rs_vec3 B, rs_vec3 C, rs_vec3 N)
{
    return 0.5 * rs_dot(rs_cross(rs_sub(B, A), rs_sub(C, A)), N);
}

static void record_plane(rs_step *st, const rs_triangle *tri, double P0dotN, double VdotN, double t)
{
    rs_step *pl = rs_step_obj(st, "plane");
    rs_step_vec(pl, "N", tri->N);
    rs_step_num(pl, "d", tri->d);
    rs_step_num(pl, "P0dotN", P0dotN);
    rs_step_num(pl, "VdotN", VdotN);
    if (isnan(t)) rs_step_null(pl, "t");
    else rs_step_num(pl, "t", t);
}

/* The edge-normal test: for each side T_a T_b, the plane through P0, T_a and T_b has
 * normal N1 = V2 × V1 (V1 = T_a − P0, V2 = T_b − P0); P is inside when it lies on the
 * same side of all three. The lecture's pseudo-code returns FALSE as soon as one
 * (P − P0)·N1 < 0, which only works for triangles facing the ray; raystep's
 * triangles are two-sided and accept three signs that agree. N1 is computed as
 * E × V1 (rs_edge_plane_normal), the same vector with a rounding error that stays
 * small however tiny the triangle looks from the eye. */
RS_TWIN bool inside_by_edges(const rs_triangle *tri, const rs_ray *ray, double t, rs_step *st)
{
    bool all_pos = true, all_neg = true;
    const rs_vec3 absV = rs_v3(fabs(ray->V.x), fabs(ray->V.y), fabs(ray->V.z));
    for (int k = 0; k < 3; k++) {
        const rs_vec3 Ta = tri->T[k], Tb = tri->T[(k + 1) % 3];
        rs_vec3 bound;
        const rs_vec3 c = rs_edge_plane_normal(Ta, Tb, ray->P0, &bound);
        const double len_c = rs_length(c);
        const rs_vec3 N1 = rs_normalize(c);
        /* (P − P0)·N1, computed as t (V·N1): the same number without the rounding of
         * P − P0, so that two triangles sharing an edge (whose N1 are exact opposites)
         * never both reject a ray through it. */
        const double dot = t * rs_dot(ray->V, N1);
        /* A ray through a vertex meets every edge ending there with a dot that is 0 up
         * to rounding, of either sign; if all came out alike, every triangle around the
         * vertex would reject the ray: a hole. So a dot within its rounding bound is
         * taken as 0, on the edge, inside for both triangles sharing it (their bounds
         * are equal). The bound, per component: |Δc_i| ≤ 4ε·bound_i from the
         * subtractions and the cross product, then 3ε·Σ|V_i||c_i| from the dot, with
         * room to spare; normalising and the factor t change the dot only relatively.
         * It is a band of rounding, scaled by the numbers actually involved: it never
         * exceeds a few ε of the triangle's size as seen from P0, however small.
         * tri4.h's float pre-test needs this band (times |c|/|t|) below
         * 48·2^-52·‖V‖₁(R + 2E)², R and E its bounds on |T1 − P0| and the edges: it is,
         * since B_i, |c_i| ≤ 2E(R + 2E) give 16ε·Σ|V_i|(B_i + |c_i|) ≤ 64ε‖V‖₁E(R + 2E). */
        const double slack = rs_dot(absV, rs_add(bound, rs_v3(fabs(c.x), fabs(c.y), fabs(c.z))));
        const double tol = fabs(t) * (16.0 * DBL_EPSILON) * slack / len_c;
        const bool on_edge = fabs(dot) <= tol;
        all_pos = all_pos && (dot >= 0.0 || on_edge);
        all_neg = all_neg && (dot <= 0.0 || on_edge);
        if (st != NULL) {
            rs_step *e = rs_step_push(st, "edges");
            rs_step_vec(e, "V1", rs_sub(Ta, ray->P0));
            rs_step_vec(e, "V2", rs_sub(Tb, ray->P0));
            rs_step_vec(e, "N1", N1);
            rs_step_num(e, "dot", dot);
            rs_step_bool(e, "inside", dot >= 0.0);
            rs_step_bool(e, "on_edge", on_edge);
        }
    }
    return all_pos || all_neg;
}

/* The barycentric test with the slide's symbols: α = Area(T1 T2 P) / Area(T1 T2 T3)
 * and β = Area(T1 P T3) / Area(T1 T2 T3) (signed areas), so that
 * P = T1 + β(T2 − T1) + α(T3 − T1): α is the weight of T3, β that of T2 and
 * γ = 1 − α − β that of T1. Inside when α ≥ 0, β ≥ 0, α + β ≤ 1. *w2 and *w3 get the
 * weights of T2 and T3 (β and α), the order rs_isect keeps them in. */
RS_TWIN bool inside_by_areas(const rs_triangle *tri, const rs_ray *ray, double t, rs_vec3 P, double *w2,
                             double *w3, rs_step *st)
{
    const rs_vec3 *T = tri->T;
    const double area_alpha = signed_area(T[0], T[1], P, tri->N);
    const double area_beta = signed_area(T[0], P, T[2], tri->N);
    const double alpha = area_alpha / tri->area;
    const double beta = area_beta / tri->area;
    const double gamma = 1.0 - alpha - beta;
    /* On an edge a weight is 0 up to the rounding of P (about ε·S, S the size of the
     * coordinates involved) spread over the triangle's height to that edge; within
     * that bound it counts as 0, so neighbours never both miss a ray through their
     * shared edge or vertex. α's sub-triangle stands on the edge T1 T2, β's on T1 T3. */
    const double S = rs_length(ray->P0) + (fabs(t) * rs_length(ray->V)) +
                     fmax(rs_length(T[0]), fmax(rs_length(T[1]), rs_length(T[2])));
    const double unit = (16.0 * DBL_EPSILON) * S / tri->area;
    const double tol_alpha = unit * rs_length(rs_sub(T[1], T[0]));
    const double tol_beta = unit * rs_length(rs_sub(T[2], T[0]));
    const double tol_gamma = (unit * rs_length(rs_sub(T[2], T[1]))) + tol_alpha + tol_beta;
    const bool inside = alpha >= -tol_alpha && beta >= -tol_beta && gamma >= -tol_gamma;
    *w2 = beta;
    *w3 = alpha;
    if (st != NULL) {
        rs_step_num(st, "area", tri->area);
        rs_step_num(st, "area_alpha", area_alpha);
        rs_step_num(st, "area_beta", area_beta);
        rs_step_num(st, "alpha", alpha);
        rs_step_num(st, "beta", beta);
        rs_step_num(st, "gamma", gamma);
        rs_step_num(st, "tolerance", fmax(tol_alpha, fmax(tol_beta, tol_gamma)));
    }
    return inside;
}

/* Whether P lies within the triangle's bounding box grown by the rounding P may carry.
 * Each inside test grants every edge a band of rounding; at a vertex where two edges
 * meet at a tiny angle (a needle, a mesh stretched 1e9 times) the two bands overlap far
 * beyond the vertex, by the band's width over the angle: the fuzzers found a hit seven
 * units past the tip of a triangle 6.7e8 long. A point really on the triangle, a
 * shared edge or vertex included, is within the box up to the rounding of
 * P = P0 + tV, so this check removes only those phantom hits and keeps neighbours
 * watertight. The growth bounds that rounding: about ε(|P0| + |t||V|) from the sum and
 * ε S |V| / |V·N| from t, whose plane step is ill-conditioned when the ray is
 * oblique (S the size of the coordinates involved); 32ε S (1 + |V| / |V·N|) covers both
 * with room to spare. */
static bool within_grown_box(const rs_triangle *tri, const rs_ray *ray, double t, rs_vec3 P, double VdotN)
{
    const rs_vec3 *T = tri->T;
    const double len_V = rs_length(ray->V);
    const double S = rs_length(ray->P0) + (fabs(t) * len_V) + fmax(rs_length(T[0]), fmax(rs_length(T[1]), rs_length(T[2])));
    const double grow = (32.0 * DBL_EPSILON) * S * (1.0 + (len_V / fabs(VdotN)));
    for (int a = 0; a < 3; a++) {
        const double p = rs_vget(P, a), t0 = rs_vget(T[0], a), t1 = rs_vget(T[1], a), t2 = rs_vget(T[2], a);
        if (p < fmin(t0, fmin(t1, t2)) - grow || p > fmax(t0, fmax(t1, t2)) + grow) return false;
    }
    return true;
}

RS_TWIN bool triangle_intersect(const rs_triangle *tri, const rs_ray *ray, rs_triangle_method method,
                                long id, rs_isect *out, rs_trace *tr)
{
    /* First the ray–plane intersection of the triangle's plane (lesson 05). */
    double VdotN, P0dotN, t;
    const bool parallel = !rs_triangle_plane_t(tri->N, tri->d, ray, &VdotN, &P0dotN, &t);
    rs_step *st = NULL;
    if (RS_TRACING(tr)) {
        st = rs_trace_step(tr, method == RS_TRIANGLE_EDGES ? "triangle.edges" : "triangle.barycentric");
        rs_step_int(st, "object", id);
        rs_step_push_vec(st, "T", tri->T[0]);
        rs_step_push_vec(st, "T", tri->T[1]);
        rs_step_push_vec(st, "T", tri->T[2]);
        rs_step_vec(st, "P0", ray->P0);
        rs_step_vec(st, "V", ray->V);
        record_plane(st, tri, P0dotN, VdotN, t);
    }
    if (parallel) {
        if (st != NULL) {
            rs_step_null(st, "P");
            rs_step_bool(st, "inside", false);
            rs_step_bool(st, "hit", false);
            rs_note_parallel(st, VdotN, ray, "triangle");
        }
        return false;
    }
    const rs_vec3 P = rs_ray_at(ray->P0, ray->V, t);
    /* The triangle faces the ray when the ray runs against its normal. */
    const bool facing = VdotN < 0.0;
    if (st != NULL) {
        rs_step_vec(st, "P", P);
        rs_step_bool(st, "facing", facing);
    }
    double w2 = 0.0, w3 = 0.0;   /* the weights of T2 and T3 */
    bool inside;
    if (method == RS_TRIANGLE_EDGES) {
        inside = inside_by_edges(tri, ray, t, st);
    } else {
        inside = inside_by_areas(tri, ray, t, P, &w2, &w3, st);
    }
    if (inside && !within_grown_box(tri, ray, t, P, VdotN)) {
        inside = false;
        if (st != NULL)
            rs_step_note(st, "triangle.beyond_corner",
                         "Every edge's test passes only within its band of rounding, and P lies beyond the "
                         "triangle's bounding box by more than P's own rounding: near a very sharp corner "
                         "those bands overlap far past the vertex. P is not on the triangle: a miss.");
    }
    if (st != NULL) {
        rs_step_bool(st, "inside", inside);
        rs_step_bool(st, "hit", inside && t > RS_T_EPS);
        if (method == RS_TRIANGLE_EDGES && inside && !facing && t > 0.0)
            rs_step_note(st, "triangle.back_facing",
                         "The triangle faces away from the ray (V·N > 0), so every (P − P0)·N1 is "
                         "negative: the lecture's test \"if ((P − P0)·N1 < 0) return FALSE\" would miss "
                         "this hit; raystep's triangles are two-sided and accept three equal signs.");
        rs_note_direction(st, ray);
    }
    if (!inside) return false;
    if (method == RS_TRIANGLE_EDGES) {
        /* The barycentric weights are still needed for smooth normals later. */
        rs_triangle_edges_isect(tri, ray, t, out);
        return true;
    }
    out->t = t;
    out->alpha = w2;
    out->beta = w3;
    out->part = 0;
    return true;
}

void rs_triangle_edges_isect(const rs_triangle *tri, const rs_ray *ray, double t, rs_isect *out)
{
    const rs_vec3 P = rs_ray_at(ray->P0, ray->V, t);
    const rs_vec3 *T = tri->T;
    out->t = t;
    out->alpha = signed_area(T[0], P, T[2], tri->N) / tri->area;
    out->beta = signed_area(T[0], T[1], P, tri->N) / tri->area;
    out->part = 0;
}

static RS_COLD bool traced(const rs_triangle *tri, const rs_ray *ray, rs_triangle_method method, long id,
                           rs_isect *out, rs_trace *tr)
{
    return triangle_intersect(tri, ray, method, id, out, tr);
}

bool rs_triangle_intersect(const rs_triangle *tri, const rs_ray *ray, rs_triangle_method method,
                           long id, rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(tri, ray, method, id, out, tr);
    return triangle_intersect(tri, ray, method, id, out, NULL);
}

/* ---- the kind: {"type": "triangle", "vertices": [T1, T2, T3]} ---- */

/* A triangle goes to the scene's triangle store, like a mesh's faces. */
static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    rs_vec3 T[3];
    const rs_json *vs = rs_json_member(o, "vertices");
    if (vs == NULL) return rs_json_fail_at(ld, "vertices", "missing required field");
    size_t old = rs_json_path_key(ld, "vertices");
    if (!rs_json_is_array(vs))
        return rs_json_fail(ld, "expected an array of 3 vertices, got %s", rs_json_type_name(vs));
    int n = rs_json_array_size(vs);
    if (n != 3) return rs_json_fail(ld, "expected an array of 3 vertices, got %d element%s", n, n == 1 ? "" : "s");
    if (!rs_json_vec3_items(ld, vs, T)) return false;
    if (!rs_scene_add_triangle(ld, scene, T, object)) return false;
    rs_json_path_pop(ld, old);
    return true;
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    rs_triangle tri;
    rs_scene_tri(scene, rs_prim_index(scene->prims[k]), &tri);
    for (int v = 0; v < 3; v++) rs_step_push_vec(o, "vertices", tri.T[v]);
    rs_step_vec(o, "N", tri.N);
    rs_step_num(o, "d", tri.d);
    rs_step_num(o, "area", tri.area);
}

/* Intersect, normal and bounds go through the triangle store (scene.h, prim.c). */
static const char *const keys[] = {"type", "name", "material", "vertices"};
const rs_shape_kind rs_kind_triangle = {"triangle", RS_SHAPE_TRIANGLE, keys, RS_COUNT(keys), load, NULL, NULL, NULL, describe};

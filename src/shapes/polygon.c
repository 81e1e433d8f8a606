/* polygon.c: ray–polygon: the plane, then an inside test decided at load: for a convex
 * polygon the triangle's edge-normal test, edge by edge; for a non-convex one a crossing
 * count in 2D (drop the normal's largest axis, count the edges a half-line from P crosses).
 * Lesson 12: convex and non-convex polygons.
 *
 * Step "polygon": object convex method vertices P0 V plane{N d P0dotN VdotN t} P facing,
 * then for method "edges": edges[{V1 V2 N1 dot inside}] (up to the first edge whose sign
 * disagrees: the lecture's early return), and for method "crossings": drop_axis
 * P2d edges[{A B crossed parity}] (A and B the edge's 2D endpoints, parity the count
 * so far, odd = true); then inside hit. Notes: plane.parallel, polygon.back_facing,
 * polygon.vertex_on_half_line, polygon.edges_would_fail. */
#include "polygon_int.h"
#include "kind.h"

#include <math.h>

static const char *const axis_names[3] = {"x", "y", "z"};

const char *rs_polygon_method_name(rs_polygon_method method)
{
    return method == RS_POLYGON_EDGES ? "edges" : "crossings";
}

/* ---- setup and validation ---------------------------------------------------------- */

/* Twice the signed area of the 2D triangle a b c (positive counter-clockwise). */
static double orient2d(const double a[2], const double b[2], const double c[2])
{
    return ((b[0] - a[0]) * (c[1] - a[1])) - ((b[1] - a[1]) * (c[0] - a[0]));
}

/* q on the closed segment a b, given that the three are collinear. */
static bool on_segment(const double a[2], const double b[2], const double q[2])
{
    return fmin(a[0], b[0]) <= q[0] && q[0] <= fmax(a[0], b[0]) && fmin(a[1], b[1]) <= q[1] &&
           q[1] <= fmax(a[1], b[1]);
}

/* The closed segments a b and c d cross or touch. */
static bool segments_meet(const double a[2], const double b[2], const double c[2], const double d[2])
{
    const double d1 = orient2d(c, d, a), d2 = orient2d(c, d, b);
    const double d3 = orient2d(a, b, c), d4 = orient2d(a, b, d);
    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
        return true;
    return (d1 == 0.0 && on_segment(c, d, a)) || (d2 == 0.0 && on_segment(c, d, b)) ||
           (d3 == 0.0 && on_segment(a, b, c)) || (d4 == 0.0 && on_segment(a, b, d));
}

static void project(rs_vec3 P, int drop_axis, double out[2])
{
    out[0] = rs_vget(P, (drop_axis + 1) % 3);
    out[1] = rs_vget(P, (drop_axis + 2) % 3);
}

static int largest_axis(rs_vec3 N)
{
    const double x = fabs(N.x), y = fabs(N.y), z = fabs(N.z);
    return (x >= y && x >= z) ? 0 : (y >= z ? 1 : 2);
}

/* Every pair of edges that are not neighbours must not meet; neighbours share one
 * vertex and must not fold back over each other. Edge k runs T[k] → T[k+1]. */
static bool find_self_intersection(const rs_vec3 *T, int n, int drop_axis, int *ei, int *ej)
{
    for (int i = 0; i < n; i++) {
        double a[2], b[2];
        project(T[i], drop_axis, a);
        project(T[(i + 1) % n], drop_axis, b);
        for (int j = i + 1; j < n; j++) {
            double c[2], d[2];
            project(T[j], drop_axis, c);
            project(T[(j + 1) % n], drop_axis, d);
            bool meet;
            if (j == i + 1) {
                /* a b, then b d: they fold back when d lies on the line a b, behind b. */
                meet = orient2d(a, b, d) == 0.0 && (((b[0] - a[0]) * (d[0] - b[0])) + ((b[1] - a[1]) * (d[1] - b[1]))) < 0.0;
            } else if (i == 0 && j == n - 1) {
                /* c a, then a b. */
                meet = orient2d(c, a, b) == 0.0 && (((a[0] - c[0]) * (b[0] - a[0])) + ((a[1] - c[1]) * (b[1] - a[1]))) < 0.0;
            } else {
                meet = segments_meet(a, b, c, d);
            }
            if (meet) {
                *ei = i;
                *ej = j;
                return true;
            }
        }
    }
    return false;
}

rs_polygon_check rs_polygon_setup(rs_polygon *p, const rs_vec3 *T, int n)
{
    rs_polygon_check ck = {RS_POLYGON_OK, -1, -1, 0.0, 0.0};
    p->T = T;
    p->n = n;
    p->first = 0;
    if (n < 3) {
        ck.problem = RS_POLYGON_TOO_FEW;
        return ck;
    }
    if (n > RS_POLYGON_MAX_VERTICES) {
        ck.problem = RS_POLYGON_TOO_MANY;
        return ck;
    }
    /* The polygon's size: the diagonal of its bounding box; tolerances are relative to it. */
    rs_vec3 lo = T[0], hi = T[0];
    for (int k = 1; k < n; k++) {
        lo = rs_vmin(lo, T[k]);
        hi = rs_vmax(hi, T[k]);
    }
    const double size = rs_length(rs_sub(hi, lo));
    if (!isfinite(size)) {
        ck.problem = RS_POLYGON_TOO_LARGE;
        return ck;
    }
    const double tol = 1e-9 * size;
    /* A vertex repeating the previous one makes a zero-length edge (the closing edge last). */
    for (int k = 1; k <= n; k++) {
        if (rs_length(rs_sub(T[k % n], T[k - 1])) <= tol) {
            ck.problem = RS_POLYGON_REPEATED;
            ck.i = k % n;
            ck.j = k - 1;
            return ck;
        }
    }
    /* A first normal from three well-spread vertices: T[0], the farthest from it, and
     * the one farthest from the line through both. All on one line: zero area. */
    int i1 = 0, i2 = 0;
    double best = 0.0;
    for (int k = 1; k < n; k++) {
        const double d2 = rs_length2(rs_sub(T[k], T[0]));
        if (d2 > best) {
            best = d2;
            i1 = k;
        }
    }
    const rs_vec3 e1 = rs_sub(T[i1], T[0]);
    best = 0.0;
    for (int k = 1; k < n; k++) {
        const double c2 = rs_length2(rs_cross(e1, rs_sub(T[k], T[0])));
        if (c2 > best) {
            best = c2;
            i2 = k;
        }
    }
    const rs_vec3 n3 = rs_cross(e1, rs_sub(T[i2], T[0]));
    const double n3_len = rs_length(n3);
    if (!isfinite(n3_len)) {
        ck.problem = RS_POLYGON_TOO_LARGE;
        return ck;
    }
    if (!((n3_len / size) / size > 1e-12)) {
        ck.problem = RS_POLYGON_DEGENERATE;
        return ck;
    }
    const rs_vec3 n3u = rs_scale(n3, 1.0 / n3_len);
    /* Planar: every vertex within 1e-9 × size of that plane; report the farthest. */
    for (int k = 0; k < n; k++) {
        const double dist = fabs(rs_dot(n3u, rs_sub(T[k], T[0])));
        if (dist > tol && dist > ck.distance) {
            ck.problem = RS_POLYGON_NOT_PLANAR;
            ck.i = k;
            ck.distance = dist;
            ck.tolerance = tol;
        }
    }
    if (ck.problem != RS_POLYGON_OK) return ck;
    /* Simple: no two edges meet except neighbours at their shared vertex (in 2D). */
    if (find_self_intersection(T, n, largest_axis(n3u), &ck.i, &ck.j)) {
        ck.problem = RS_POLYGON_SELF_INTERSECTING;
        return ck;
    }
    /* Newell's normal: Σ (T_k − T_0) × (T_k+1 − T_0) = 2 · area · N, its sense given by
     * the vertex order (counter-clockwise seen from where N points). */
    rs_vec3 S = rs_v3(0, 0, 0), mean = rs_v3(0, 0, 0);
    for (int k = 0; k < n; k++) {
        S = rs_add(S, rs_cross(rs_sub(T[k], T[0]), rs_sub(T[(k + 1) % n], T[0])));
        mean = rs_add(mean, T[k]);
    }
    mean = rs_scale(mean, 1.0 / n);
    const double S_len = rs_length(S);
    if (!isfinite(S_len)) {
        ck.problem = RS_POLYGON_TOO_LARGE;
        return ck;
    }
    if (!((S_len / size) / size > 1e-12)) {
        ck.problem = RS_POLYGON_DEGENERATE;
        return ck;
    }
    p->N = rs_scale(S, 1.0 / S_len);
    p->d = -rs_dot(p->N, mean);
    p->area = 0.5 * S_len;
    p->drop_axis = largest_axis(p->N);
    /* Convex when no vertex turns against N: (T_k − T_k−1) × (T_k+1 − T_k) · N ≥ 0,
     * up to rounding for vertices on a straight run. */
    p->convex = true;
    for (int k = 0; k < n && p->convex; k++) {
        const rs_vec3 a = rs_sub(T[k], T[(k + n - 1) % n]);
        const rs_vec3 b = rs_sub(T[(k + 1) % n], T[k]);
        p->convex = rs_dot(rs_cross(a, b), p->N) >= -1e-12 * rs_length(a) * rs_length(b);
    }
    return ck;
}

/* ---- the test ---------------------------------------------------------------------- */

static RS_COLD rs_step *record_start(rs_trace *tr, const rs_polygon *p, const rs_ray *ray,
                                     rs_polygon_method method, long id, double P0dotN, double VdotN, double t)
{
    rs_step *st = rs_trace_step(tr, "polygon");
    rs_step_int(st, "object", id);
    rs_step_bool(st, "convex", p->convex);
    rs_step_str(st, "method", rs_polygon_method_name(method));
    for (int k = 0; k < p->n; k++) rs_step_push_vec(st, "vertices", p->T[k]);
    rs_step_vec(st, "P0", ray->P0);
    rs_step_vec(st, "V", ray->V);
    rs_step *pl = rs_step_obj(st, "plane");
    rs_step_vec(pl, "N", p->N);
    rs_step_num(pl, "d", p->d);
    rs_step_num(pl, "P0dotN", P0dotN);
    rs_step_num(pl, "VdotN", VdotN);
    if (isnan(t)) rs_step_null(pl, "t");
    else rs_step_num(pl, "t", t);
    return st;
}

static RS_COLD void record_parallel(rs_step *st, const rs_ray *ray, double VdotN)
{
    rs_step_null(st, "P");
    rs_step_bool(st, "inside", false);
    rs_step_bool(st, "hit", false);
    rs_note_parallel(st, VdotN, ray, "polygon");
    rs_note_direction(st, ray);
}

static RS_COLD void record_point(rs_step *st, rs_polygon_method method, rs_vec3 P, bool facing, int drop_axis,
                                 const double P2d[2])
{
    rs_step_vec(st, "P", P);
    rs_step_bool(st, "facing", facing);
    if (method == RS_POLYGON_CROSSINGS) {
        rs_step_str(st, "drop_axis", axis_names[drop_axis]);
        rs_step_nums(st, "P2d", P2d, 2);
    }
}

static RS_COLD void record_edge(rs_step *st, rs_vec3 V1, rs_vec3 V2, rs_vec3 N1, double dot)
{
    rs_step *e = rs_step_push(st, "edges");
    rs_step_vec(e, "V1", V1);
    rs_step_vec(e, "V2", V2);
    rs_step_vec(e, "N1", N1);
    rs_step_num(e, "dot", dot);
    rs_step_bool(e, "inside", dot >= 0.0);
}

static RS_COLD void record_crossing(rs_step *st, const double A[2], const double B[2], bool crossed, bool parity)
{
    rs_step *e = rs_step_push(st, "edges");
    rs_step_nums(e, "A", A, 2);
    rs_step_nums(e, "B", B, 2);
    rs_step_bool(e, "crossed", crossed);
    rs_step_bool(e, "parity", parity);
}

/* The edge-normal test, as for the triangle: for each edge T_a T_b the plane through
 * P0, T_a and T_b has normal N1 = V2 × V1 (V1 = T_a − P0, V2 = T_b − P0), and P is
 * inside when it lies on the same side of every one: all (P − P0)·N1 = t (V·N1) of one
 * sign (two-sided, like raystep's triangles). Right only for convex polygons. Stops at
 * the first edge whose sign disagrees. N1 comes from rs_edge_plane_normal, well
 * conditioned however small the polygon looks from the eye. */
RS_TWIN bool inside_by_edges(const rs_polygon *p, const rs_ray *ray, double t, rs_step *st)
{
    bool all_pos = true, all_neg = true;
    for (int k = 0; k < p->n && (all_pos || all_neg); k++) {
        const rs_vec3 V1 = rs_sub(p->T[k], ray->P0);
        const rs_vec3 V2 = rs_sub(p->T[k + 1 < p->n ? k + 1 : 0], ray->P0);
        rs_vec3 unused_bound;
        const rs_vec3 N1 = rs_normalize(rs_edge_plane_normal(p->T[k], p->T[k + 1 < p->n ? k + 1 : 0], ray->P0, &unused_bound));
        const double dot = t * rs_dot(ray->V, N1);
        all_pos = all_pos && dot >= 0.0;
        all_neg = all_neg && dot <= 0.0;
        if (st != NULL) record_edge(st, V1, V2, N1, dot);
    }
    return all_pos || all_neg;
}

/* The crossing count: in 2D (u, v), the axes left after dropping N's largest, the
 * half-line from P along +u crosses edge A B when A and B lie on opposite sides of the
 * line v = P.v (one above, the other on or below: an edge through a vertex of that line
 * counts once) at a u beyond P's. P is inside when the count is odd. */
RS_TWIN bool inside_by_crossings(const rs_polygon *p, const double P2d[2], rs_step *st)
{
    const int ua = (p->drop_axis + 1) % 3, va = (p->drop_axis + 2) % 3;
    bool parity = false;
    for (int k = 0; k < p->n; k++) {
        const rs_vec3 TA = p->T[k], TB = p->T[k + 1 < p->n ? k + 1 : 0];
        const double A[2] = {rs_vget(TA, ua), rs_vget(TA, va)};
        const double B[2] = {rs_vget(TB, ua), rs_vget(TB, va)};
        const bool straddles = (A[1] > P2d[1]) != (B[1] > P2d[1]);
        /* Where the edge meets the line v = P.v: u = A.u + (P.v − A.v)(B.u − A.u)/(B.v − A.v). */
        const bool crossed = straddles && P2d[0] < A[0] + (((P2d[1] - A[1]) * (B[0] - A[0])) / (B[1] - A[1]));
        parity = parity != crossed;
        if (st != NULL) record_crossing(st, A, B, crossed, parity);
    }
    return parity;
}

static RS_COLD void record_end(rs_step *st, const rs_polygon *p, const rs_ray *ray, rs_polygon_method method,
                               bool inside, bool facing, double t, const double P2d[2])
{
    rs_step_bool(st, "inside", inside);
    rs_step_bool(st, "hit", inside && t > RS_T_EPS);
    if (method == RS_POLYGON_EDGES && inside && !facing && t > 0.0)
        rs_step_note(st, "polygon.back_facing",
                     "The polygon faces away from the ray (V·N > 0), so every (P − P0)·N1 is negative: the "
                     "lecture's test \"if ((P − P0)·N1 < 0) return FALSE\" would miss this hit; raystep's "
                     "polygons are two-sided and accept signs that all agree.");
    if (method == RS_POLYGON_CROSSINGS) {
        const int ua = (p->drop_axis + 1) % 3, va = (p->drop_axis + 2) % 3;
        for (int k = 0; k < p->n; k++) {
            if (rs_vget(p->T[k], va) == P2d[1] && rs_vget(p->T[k], ua) > P2d[0]) {
                rs_note_int(rs_step_note(st, "polygon.vertex_on_half_line",
                                         "The half-line from P passes exactly through vertices[%d]. Counting both "
                                         "edges that meet there would count it twice; an edge counts only when one "
                                         "end is above the line and the other on or below it, so the vertex counts "
                                         "once (or not at all at a tip).", k),
                            "vertex", k);
                break;
            }
        }
        /* What the convex polygons' test would have said here (not used for the answer). */
        if (!p->convex && inside_by_edges(p, ray, t, NULL) != inside) {
            rs_step *note = rs_step_note(st, "polygon.edges_would_fail",
                                         "This polygon is not convex. The edge-normal test (all (P − P0)·N1 of one "
                                         "sign) would say P is %s, but the crossing count says %s: for a non-convex "
                                         "polygon only the crossings are right.",
                                         inside ? "outside" : "inside", inside ? "inside" : "outside");
            rs_note_str(note, "edges", inside ? "outside" : "inside");
            rs_note_str(note, "crossings", inside ? "inside" : "outside");
        }
    }
    rs_note_direction(st, ray);
}

RS_TWIN bool polygon_intersect(const rs_polygon *p, const rs_ray *ray, rs_polygon_method method, long id,
                               rs_isect *out, rs_trace *tr)
{
    /* First the ray–plane intersection of the polygon's plane (lesson 05). */
    const double VdotN = rs_dot(ray->V, p->N);
    const double P0dotN = rs_dot(ray->P0, p->N);
    const bool parallel = rs_ray_along_plane(VdotN, ray);
    const double t = parallel ? NAN : -(P0dotN + p->d) / VdotN;
    rs_step *st = NULL;
    if (RS_TRACING(tr)) st = record_start(tr, p, ray, method, id, P0dotN, VdotN, t);
    if (parallel) {
        if (st != NULL) record_parallel(st, ray, VdotN);
        return false;
    }
    const rs_vec3 P = rs_ray_at(ray->P0, ray->V, t);
    const bool facing = VdotN < 0.0;
    double P2d[2] = {NAN, NAN};
    if (method == RS_POLYGON_CROSSINGS) project(P, p->drop_axis, P2d);
    if (st != NULL) record_point(st, method, P, facing, p->drop_axis, P2d);
    const bool inside = method == RS_POLYGON_EDGES ? inside_by_edges(p, ray, t, st) : inside_by_crossings(p, P2d, st);
    if (st != NULL) record_end(st, p, ray, method, inside, facing, t, P2d);
    if (!inside) return false;
    out->t = t;
    out->alpha = out->beta = 0.0;
    out->part = 0;
    return true;
}

static RS_COLD bool traced(const rs_polygon *p, const rs_ray *ray, rs_polygon_method method, long id,
                           rs_isect *out, rs_trace *tr)
{
    return polygon_intersect(p, ray, method, id, out, tr);
}

bool rs_polygon_intersect_with(const rs_polygon *p, const rs_ray *ray, rs_polygon_method method, long id,
                               rs_isect *out, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(p, ray, method, id, out, tr);
    return polygon_intersect(p, ray, method, id, out, NULL);
}

bool rs_polygon_intersect(const rs_polygon *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr)
{
    return rs_polygon_intersect_with(p, ray, p->convex ? RS_POLYGON_EDGES : RS_POLYGON_CROSSINGS, id, out, tr);
}

void rs_polygon_bounds(const rs_polygon *p, rs_vec3 *min, rs_vec3 *max)
{
    *min = *max = p->T[0];
    for (int k = 1; k < p->n; k++) {
        *min = rs_vmin(*min, p->T[k]);
        *max = rs_vmax(*max, p->T[k]);
    }
}

/* ---- the kind: {"type": "polygon", "vertices": [T1, T2, ...]} ---- */

/* A polygon's vertices go to scene->poly_vertices, checked by rs_polygon_setup: at
 * least 3, no vertex repeating the previous one, not all on one line, planar within
 * 1e-9 × its size, and no two edges meeting except neighbours at their vertex. */
static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    rs_shape shape = {.type = RS_SHAPE_POLYGON};
    rs_shape *s = &shape;
    const rs_json *vs = rs_json_member(o, "vertices");
    if (vs == NULL) return rs_json_fail_at(ld, "vertices", "missing required field");
    size_t old = rs_json_path_key(ld, "vertices");
    if (!rs_json_is_array(vs)) return rs_json_fail(ld, "expected an array of at least 3 vertices, got %s", rs_json_type_name(vs));
    const int n = rs_json_array_size(vs);
    if (n < 3) return rs_json_fail(ld, "expected an array of at least 3 vertices, got %d element%s", n, n == 1 ? "" : "s");
    if (n > RS_POLYGON_MAX_VERTICES)
        return rs_json_fail(ld, "a polygon has at most %d vertices, got %d", RS_POLYGON_MAX_VERTICES, n);
    if (scene->n_poly_vertices > (1 << 30) - n) return rs_json_fail(ld, "too many polygon vertices");
    if (!rs_json_grow(ld, (void **)&scene->poly_vertices, sizeof *scene->poly_vertices, (size_t)scene->n_poly_vertices,
              (size_t)n, &ld->cap_poly_vertices))
        return false;
    const int first = scene->n_poly_vertices;
    rs_vec3 *T = scene->poly_vertices + first;
    if (!rs_json_vec3_items(ld, vs, T)) return false;
    rs_polygon *p = &s->u.polygon;
    const rs_polygon_check ck = rs_polygon_setup(p, T, n);
    switch (ck.problem) {
    case RS_POLYGON_OK: break;
    case RS_POLYGON_TOO_FEW:
    case RS_POLYGON_TOO_MANY: return rs_json_fail(ld, "expected 3 to %d vertices, got %d", RS_POLYGON_MAX_VERTICES, n);
    case RS_POLYGON_TOO_LARGE: return rs_json_fail(ld, "polygon too large: its area or normal overflows");
    case RS_POLYGON_REPEATED:
        rs_json_path_index(ld, ck.i);
        return rs_json_fail(ld, "repeats vertices[%d] (a zero-length edge)", ck.j);
    case RS_POLYGON_DEGENERATE: return rs_json_fail(ld, "degenerate polygon (its vertices are collinear: zero area)");
    case RS_POLYGON_NOT_PLANAR:
        rs_json_path_index(ld, ck.i);
        return rs_json_fail(ld, "not planar: this vertex is %.3g off the polygon's plane (at most %.3g, 1e-9 × its size)",
                    ck.distance, ck.tolerance);
    case RS_POLYGON_SELF_INTERSECTING:
        return rs_json_fail(ld, "self-intersecting polygon: edge vertices[%d]-vertices[%d] meets edge vertices[%d]-vertices[%d]",
                    ck.i, (ck.i + 1) % n, ck.j, (ck.j + 1) % n);
    }
    p->first = first;
    scene->n_poly_vertices += n;
    rs_json_path_pop(ld, old);
    return rs_scene_add_shape(ld, scene, s, object);
}

static bool intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr)
{
    (void)m;
    return rs_polygon_intersect(&s->u.polygon, ray, id, out, tr);
}

static rs_vec3 normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    (void)P;
    (void)is;
    return s->u.polygon.N;
}

static void bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    rs_polygon_bounds(&s->u.polygon, min, max);
}

static void describe(rs_step *o, const rs_scene *scene, int k)
{
    const rs_polygon *p = &rs_scene_shape(scene, k)->u.polygon;
    for (int v = 0; v < p->n; v++) rs_step_push_vec(o, "vertices", p->T[v]);
    rs_step_vec(o, "N", p->N);
    rs_step_num(o, "d", p->d);
    rs_step_num(o, "area", p->area);
    rs_step_bool(o, "convex", p->convex);
    rs_step_str(o, "method", p->convex ? "edges" : "crossings");
}

static const char *const keys[] = {"type", "name", "material", "vertices"};
const rs_shape_kind rs_kind_polygon = {"polygon", RS_SHAPE_POLYGON, keys, RS_COUNT(keys), load, intersect, normal, bounds, describe};

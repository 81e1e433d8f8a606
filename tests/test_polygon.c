/* test_polygon.c: ray–polygon: the plane, then the edge-normal test (convex) or the
 * 2D crossing count (non-convex) (src/shapes/polygon.c); validation; the trace step.
 * Lesson 12. */
#define TRACE_DUMP_NAME "test_polygon"
#include "trace_util.h"

#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../src/fileio.h"
#include "../src/render.h"
#include "../src/scene.h"
#include "../src/shapes/polygon_int.h"
#include "../src/trace.h"
#include "../src/trace_scene.h"

/* A square, counter-clockwise seen from +z, at z = −2. */
static const rs_vec3 square[4] = {{-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}};
/* An L: the bar 0 ≤ x ≤ 2, 0 ≤ y ≤ 1 and the arm 0 ≤ x ≤ 1, 1 ≤ y ≤ 2, at z = −2; the
 * vertex (1, 1) turns the other way: not convex. */
static const rs_vec3 ell[6] = {{0, 0, -2}, {2, 0, -2}, {2, 1, -2}, {1, 1, -2}, {1, 2, -2}, {0, 2, -2}};
#define SQUARE_JSON "{\"type\": \"polygon\", \"vertices\": [[-1,-1,-2],[1,-1,-2],[1,1,-2],[-1,1,-2]]}"
#define ELL_JSON "{\"type\": \"polygon\", \"vertices\": [[0,0,-2],[2,0,-2],[2,1,-2],[1,1,-2],[1,2,-2],[0,2,-2]]}"

static rs_polygon make(const rs_vec3 *T, int n)
{
    rs_polygon p;
    const rs_polygon_check ck = rs_polygon_setup(&p, T, n);
    if (ck.problem != RS_POLYGON_OK) fail_msg("polygon refused: problem %d", ck.problem);
    return p;
}

static bool hit_with(const rs_polygon *p, rs_ray ray, rs_polygon_method m, rs_isect *is)
{
    return rs_polygon_intersect_with(p, &ray, m, 0, is, NULL);
}

/* ---- setup ------------------------------------------------------------------------- */

/* Newell's normal of the square: Σ (T_k − T_0) × (T_k+1 − T_0) = (0, 0, 8) = 2 · area · N,
 * so N = (0, 0, 1), area 4; the plane z = −2 is P·N + 2 = 0. Every turn is left: convex. */
static void square_is_convex_with_its_plane_and_area(void **state)
{
    (void)state;
    const rs_polygon p = make(square, 4);
    RS_ASSERT_VEC_NEAR(p.N, 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(p.d, 2.0, 0.0);
    RS_ASSERT_NEAR(p.area, 4.0, 0.0);
    assert_int_equal(p.drop_axis, 2);
    assert_true(p.convex);
    assert_int_equal(p.n, 4);
}

/* The L's area is 2 + 1 = 3; at (1, 1) the turn (−1, 0, 0) × (0, 1, 0) = (0, 0, −1) is
 * against N: not convex, so the crossing count will run. */
static void ell_is_not_convex(void **state)
{
    (void)state;
    const rs_polygon p = make(ell, 6);
    RS_ASSERT_VEC_NEAR(p.N, 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(p.area, 3.0, 1e-15);
    assert_false(p.convex);
}

/* A triangle, a pentagon with a straight run (a 180° vertex) and a tilted square are
 * convex; normals follow the vertex order. */
static void straight_runs_and_tilted_planes_stay_convex(void **state)
{
    (void)state;
    const rs_vec3 run[5] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    const rs_polygon p = make(run, 5);
    assert_true(p.convex);
    const rs_vec3 tilt[4] = {{0, 0, 0}, {1, 0, 1}, {1, 1, 1}, {0, 1, 0}};
    const rs_polygon q = make(tilt, 4);
    assert_true(q.convex);
    RS_ASSERT_VEC_NEAR(q.N, -sqrt(0.5), 0.0, sqrt(0.5), 1e-15);
    RS_ASSERT_NEAR(q.area, sqrt(2.0), 1e-15);
}

static rs_polygon_check check(const rs_vec3 *T, int n)
{
    rs_polygon p;
    return rs_polygon_setup(&p, T, n);
}

/* Validation: each problem found and located. */
static void setup_refuses_bad_polygons_and_says_where(void **state)
{
    (void)state;
    const rs_vec3 two[2] = {{0, 0, 0}, {1, 0, 0}};
    assert_int_equal(check(two, 2).problem, RS_POLYGON_TOO_FEW);
    const rs_vec3 line[3] = {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}};
    assert_int_equal(check(line, 3).problem, RS_POLYGON_DEGENERATE);
    const rs_vec3 repeat[4] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    rs_polygon_check ck = check(repeat, 4);
    assert_int_equal(ck.problem, RS_POLYGON_REPEATED);
    assert_int_equal(ck.i, 2);
    assert_int_equal(ck.j, 1);
    const rs_vec3 closing[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
    ck = check(closing, 4);
    assert_int_equal(ck.problem, RS_POLYGON_REPEATED);
    assert_int_equal(ck.i, 0);
    assert_int_equal(ck.j, 3);
    /* (1, 1, 0.5) lifts a corner: the plane through T0, T2, T1 has normal (0, 0.5, −1)/√1.25
     * and T3 = (0, 1, 0) lies 0.5/√1.25 off it; the tolerance is 1e-9 × |(1, 1, 0.5)| = 1.5e-9. */
    const rs_vec3 bent[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}};
    ck = check(bent, 4);
    assert_int_equal(ck.problem, RS_POLYGON_NOT_PLANAR);
    assert_int_equal(ck.i, 3);
    RS_ASSERT_NEAR(ck.distance, 0.5 / sqrt(1.25), 1e-15);
    RS_ASSERT_NEAR(ck.tolerance, 1.5e-9, 1e-24);
    /* Off by 1e-12 of its size: planar enough. */
    const rs_vec3 almost[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1e-12}, {0, 1, 0}};
    assert_int_equal(check(almost, 4).problem, RS_POLYGON_OK);
    /* The bow-tie: edge 0 (0,0)→(1,1) crosses edge 2 (1,0)→(0,1) at (½, ½). Its signed
     * area is 0, yet it is reported as self-intersecting, not degenerate. */
    const rs_vec3 bowtie[4] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
    ck = check(bowtie, 4);
    assert_int_equal(ck.problem, RS_POLYGON_SELF_INTERSECTING);
    assert_int_equal(ck.i, 0);
    assert_int_equal(ck.j, 2);
    /* A vertex touching a non-adjacent edge: (1, 0) of the edge (0, 0)→(2, 0). */
    const rs_vec3 touch[5] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 0, 0}, {0, 2, 0}};
    assert_int_equal(check(touch, 5).problem, RS_POLYGON_SELF_INTERSECTING);
    /* A spike folding back over its own edge: (0,0)→(2,0)→(1,0). */
    const rs_vec3 spike[4] = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    assert_int_equal(check(spike, 4).problem, RS_POLYGON_SELF_INTERSECTING);
    const rs_vec3 huge[3] = {{0, 0, 0}, {1e300, 0, 0}, {0, 1e300, 0}};
    assert_int_equal(check(huge, 3).problem, RS_POLYGON_TOO_LARGE);
}

/* ---- hand cases -------------------------------------------------------------------- */

/* The square's centre ray: t = −(P0·N + d)/(V·N) = −(0 + 2)/(−1) = 2, P = (0, 0, −2),
 * inside by both tests. */
static void centre_ray_hits_the_square_by_both_tests(void **state)
{
    (void)state;
    const rs_polygon p = make(square, 4);
    rs_isect is;
    assert_true(rs_polygon_intersect(&p, &(rs_ray){{0, 0, 0}, {0, 0, -1}}, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    assert_true(hit_with(&p, (rs_ray){{0, 0, 0}, {0, 0, -1}}, RS_POLYGON_CROSSINGS, &is));
    rs_shape s = {.type = RS_SHAPE_POLYGON, .u.polygon = p};
    RS_ASSERT_VEC_NEAR(rs_shape_normal(&s, rs_v3(0, 0, -2), &is), 0.0, 0.0, 1.0, 0.0);
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -1.0, -1.0, -2.0, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 1.0, 1.0, -2.0, 0.0);
    assert_string_equal(rs_shape_type_name(RS_SHAPE_POLYGON), "polygon");
}

/* The L's notch, P = (1.5, 1.5): the half-line y = 1.5, x > 1.5 crosses no edge (the
 * edge x = 1 is at x = 1 < 1.5; x = 0 too): even, outside. */
static void ray_through_the_notch_of_the_ell_misses(void **state)
{
    (void)state;
    const rs_polygon p = make(ell, 6);
    rs_isect is;
    assert_false(rs_polygon_intersect(&p, &(rs_ray){{1.5, 1.5, 0}, {0, 0, -1}}, 0, &is, NULL));
}

/* The L's arm, P = (0.5, 1.5): the half-line crosses the edge x = 1 (from (1, 1) to
 * (1, 2)) once: odd, inside. The edge test, forced, gets it wrong: the plane through the
 * eye and the edge (2, 1)→(1, 1) has P on its outer side while the others have it inside. */
static void ray_through_the_arm_hits_but_the_edge_test_would_miss(void **state)
{
    (void)state;
    const rs_polygon p = make(ell, 6);
    rs_isect is;
    assert_true(rs_polygon_intersect(&p, &(rs_ray){{0.5, 1.5, 0}, {0, 0, -1}}, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    assert_false(hit_with(&p, (rs_ray){{0.5, 1.5, 0}, {0, 0, -1}}, RS_POLYGON_EDGES, &is));
}

/* The half-line from P = (0.5, 1) runs along y = 1 through the vertices (1, 1) and
 * (2, 1): the edges (2,0)→(2,1) and (2,1)→(1,1) have no end above y = 1 and do not count;
 * (1,1)→(1,2) has one end above, one on the line: it counts once. Odd: inside. */
static void half_line_through_vertices_counts_each_crossing_once(void **state)
{
    (void)state;
    const rs_polygon p = make(ell, 6);
    rs_isect is;
    assert_true(rs_polygon_intersect(&p, &(rs_ray){{0.5, 1, 0}, {0, 0, -1}}, 0, &is, NULL));
    /* And from (−0.5, 1), outside on the left: the half-line crosses x = 0 at (0, 1)?
     * (0,2)→(0,0) straddles y = 1 (one end above), and (1,1)→(1,2) too: even, outside. */
    assert_false(rs_polygon_intersect(&p, &(rs_ray){{-0.5, 1, 0}, {0, 0, -1}}, 0, &is, NULL));
}

/* V·N = 0: the ray runs parallel to the plane. */
static void ray_parallel_to_the_plane_misses(void **state)
{
    (void)state;
    const rs_polygon p = make(square, 4);
    rs_isect is;
    assert_false(rs_polygon_intersect(&p, &(rs_ray){{-5, 0, -2}, {1, 0, 0}}, 0, &is, NULL));
}

/* The square wound clockwise faces away (N = (0, 0, −1)): every dot is negative, and the
 * two-sided test still hits. */
static void back_facing_polygon_is_hit_from_behind(void **state)
{
    (void)state;
    const rs_vec3 cw[4] = {square[3], square[2], square[1], square[0]};
    const rs_polygon p = make(cw, 4);
    RS_ASSERT_VEC_NEAR(p.N, 0.0, 0.0, -1.0, 0.0);
    assert_true(p.convex);
    rs_isect is;
    assert_true(rs_polygon_intersect(&p, &(rs_ray){{0.3, -0.2, 0}, {0, 0, -1}}, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
}

/* Behind the origin: the plane is met at t = −2, inside; the caller rejects it. */
static void polygon_behind_the_origin_reports_a_negative_t(void **state)
{
    (void)state;
    const rs_polygon p = make(square, 4);
    rs_isect is;
    assert_true(rs_polygon_intersect(&p, &(rs_ray){{0, 0, 0}, {0, 0, 1}}, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, -2.0, 0.0);
}

/* On the boundary the two tests may differ (the edge test is closed, the crossing count
 * half-open): P = (1, 0) on the square's right edge. */
static void on_an_edge_the_edge_test_is_closed(void **state)
{
    (void)state;
    const rs_polygon p = make(square, 4);
    rs_isect is;
    assert_true(hit_with(&p, (rs_ray){{1, 0, 0}, {0, 0, -1}}, RS_POLYGON_EDGES, &is));
    assert_false(hit_with(&p, (rs_ray){{1, 0, 0}, {0, 0, -1}}, RS_POLYGON_CROSSINGS, &is));
    assert_true(hit_with(&p, (rs_ray){{-1, 0, 0}, {0, 0, -1}}, RS_POLYGON_CROSSINGS, &is));
}

/* Inside a property loop: a failure names the seed and the ray. */
#define PROP(cond)                                                                                 \
    do {                                                                                           \
        if (!(cond)) fail_msg("seed %llu ray %d: %s", (unsigned long long)seed, k, #cond);         \
    } while (0)
#define PROP_NEAR(a, b, eps)                                                                       \
    do {                                                                                           \
        const double pa_ = (a), pb_ = (b);                                                         \
        if (!(fabs(pa_ - pb_) <= (eps)))                                                           \
            fail_msg("seed %llu ray %d: %s = %.17g, expected %.17g", (unsigned long long)seed, k,  \
                     #a, pa_, pb_);                                                                \
    } while (0)

/* ---- properties ---------------------------------------------------------------------- */

/* A random plane: unit normal n and two unit axes e1, e2 in it. */
static void random_frame(rs_rng *rng, rs_vec3 *n, rs_vec3 *e1, rs_vec3 *e2)
{
    *n = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
    const rs_vec3 a = fabs(n->x) < 0.6 ? rs_v3(1, 0, 0) : rs_v3(0, 1, 0);
    *e1 = rs_normalize(rs_cross(*n, a));
    *e2 = rs_cross(*n, *e1);
}

/* Distance in the plane from P to the polygon's boundary. */
static double boundary_distance(const rs_vec3 *T, int n, rs_vec3 P)
{
    double best = INFINITY;
    for (int k = 0; k < n; k++) {
        const rs_vec3 A = T[k], AB = rs_sub(T[(k + 1) % n], A);
        double u = rs_dot(rs_sub(P, A), AB) / rs_dot(AB, AB);
        u = fmin(1.0, fmax(0.0, u));
        best = fmin(best, rs_length(rs_sub(P, rs_ray_at(A, AB, u))));
    }
    return best;
}

/* Property (10⁵ rays on random convex polygons, 3 to 12 vertices on an ellipse in a
 * random plane, either winding): setup finds them convex; the edge test and the crossing
 * count agree except within 1e-9 of the boundary; a hit lies on the plane (residual
 * ≤ 1e-9 relative) and the unit normal, turned toward the ray, points against V. */
static void edge_test_and_crossings_agree_on_random_convex_polygons(void **state)
{
    (void)state;
    const uint64_t seed = 20261219;
    rs_rng rng = {seed};
    rs_vec3 T[12];
    int hits = 0, compared = 0;
    for (int k = 0; k < 100000; k++) {
        rs_vec3 n, e1, e2;
        random_frame(&rng, &n, &e1, &e2);
        const rs_vec3 C = rs_v3(rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3));
        const int nv = 3 + (int)(rs_rng_uniform(&rng) * 10.0);
        const double ra = rs_rng_range(&rng, 0.2, 3), rb = rs_rng_range(&rng, 0.2, 3);
        /* Sorted angles, with a gap below π each so that the hull is the polygon. */
        double ang[12], sum = 0.0;
        for (int v = 0; v < nv; v++) {
            ang[v] = 0.2 + rs_rng_uniform(&rng);
            sum += ang[v];
        }
        double acc = rs_rng_range(&rng, 0, 6.283185307179586);
        const bool cw = k % 2 == 1;
        for (int v = 0; v < nv; v++) {
            acc += ang[v] * (6.283185307179586 / sum);
            const double a = cw ? -acc : acc;
            T[v] = rs_add(C, rs_add(rs_scale(e1, ra * cos(a)), rs_scale(e2, rb * sin(a))));
        }
        rs_polygon p;
        const rs_polygon_check ck = rs_polygon_setup(&p, T, nv);
        if (ck.problem != RS_POLYGON_OK) fail_msg("seed %llu polygon %d refused (%d)", (unsigned long long)seed, k, ck.problem);
        if (!p.convex) fail_msg("seed %llu polygon %d: convex but found not convex", (unsigned long long)seed, k);
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        const rs_vec3 Q = rs_add(C, rs_add(rs_scale(e1, rs_rng_range(&rng, -ra, ra)), rs_scale(e2, rs_rng_range(&rng, -rb, rb))));
        const rs_vec3 V = rs_normalize(rs_sub(Q, P0));
        const rs_ray ray = {P0, V};
        rs_isect a, b;
        const bool ha = hit_with(&p, ray, RS_POLYGON_EDGES, &a);
        const bool hb = hit_with(&p, ray, RS_POLYGON_CROSSINGS, &b);
        const double size = ra + rb;
        if (ha != hb) {
            const rs_vec3 P = rs_ray_at(P0, V, rs_dot(rs_sub(Q, P0), V));
            if (boundary_distance(T, nv, P) > 1e-9 * size)
                fail_msg("seed %llu ray %d: edges %d, crossings %d", (unsigned long long)seed, k, ha, hb);
            continue;
        }
        compared++;
        if (!ha) continue;
        hits++;
        PROP(a.t == b.t);
        const rs_vec3 P = rs_ray_at(P0, V, a.t);
        const double scale = 1.0 + rs_length(C) + rs_length(P0);
        if (!(fabs(rs_dot(p.N, P) + p.d) <= 1e-9 * scale))
            fail_msg("seed %llu ray %d: plane residual %.3g", (unsigned long long)seed, k, rs_dot(p.N, P) + p.d);
        PROP_NEAR(rs_length(p.N), 1.0, 1e-15);
        PROP_NEAR(fabs(rs_dot(p.N, n)), 1.0, 1e-9);
        const rs_vec3 N = rs_dot(p.N, V) > 0.0 ? rs_neg(p.N) : p.N;
        PROP(rs_dot(N, V) <= 0.0);
    }
    assert_true(compared > 99000);
    assert_true(hits > 30000);
}

/* Property (10⁵ rays on random star-shaped polygons, 5 to 16 vertices at random radii
 * around a centre C, so mostly not convex): the crossing count agrees with the fan of
 * triangles (C, T_k, T_k+1) tested by the triangle's own edge test. */
static void crossings_agree_with_a_triangle_fan_on_random_star_polygons(void **state)
{
    (void)state;
    const uint64_t seed = 20261220;
    rs_rng rng = {seed};
    rs_vec3 T[16];
    int hits = 0, non_convex = 0;
    for (int k = 0; k < 100000; k++) {
        rs_vec3 n, e1, e2;
        random_frame(&rng, &n, &e1, &e2);
        const rs_vec3 C = rs_v3(rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3));
        const int nv = 5 + (int)(rs_rng_uniform(&rng) * 12.0);
        for (int v = 0; v < nv; v++) {
            const double a = 6.283185307179586 * (v + rs_rng_range(&rng, 0.1, 0.9)) / nv;
            const double r = rs_rng_range(&rng, 0.3, 3);
            T[v] = rs_add(C, rs_add(rs_scale(e1, r * cos(a)), rs_scale(e2, r * sin(a))));
        }
        rs_polygon p;
        const rs_polygon_check ck = rs_polygon_setup(&p, T, nv);
        if (ck.problem != RS_POLYGON_OK) fail_msg("seed %llu polygon %d refused (%d)", (unsigned long long)seed, k, ck.problem);
        non_convex += !p.convex;
        const rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        const rs_vec3 Q = rs_add(C, rs_add(rs_scale(e1, rs_rng_range(&rng, -3, 3)), rs_scale(e2, rs_rng_range(&rng, -3, 3))));
        const rs_ray ray = {P0, rs_normalize(rs_sub(Q, P0))};
        rs_isect is;
        const bool got = hit_with(&p, ray, RS_POLYGON_CROSSINGS, &is);
        bool fan = false;
        for (int v = 0; v < nv && !fan; v++) {
            rs_triangle tri = {{C, T[v], T[(v + 1) % nv]}, {0, 0, 0}, 0, 0};
            rs_isect ti;
            fan = rs_triangle_setup(&tri) && rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_EDGES, 0, &ti, NULL);
        }
        if (got != fan) {
            const double t = rs_dot(rs_sub(Q, P0), ray.V);
            if (boundary_distance(T, nv, rs_ray_at(P0, ray.V, t)) > 1e-9 * 6.0)
                fail_msg("seed %llu ray %d: crossings %d, fan %d", (unsigned long long)seed, k, got, fan);
        }
        hits += got;
    }
    assert_true(hits > 20000);
    assert_true(non_convex > 50000);
}

/* ---- trace content ----------------------------------------------------------------- */

/* The square's centre ray, edge by edge as for the triangle: edge 0 has V1 = (−1, −1, −2),
 * V2 = (1, −1, −2), V2 × V1 = (0, 4, −2), N1 = (0, 2, −1)/√5 and dot = t V·N1 = 2/√5; the
 * other three are the same by symmetry. */
static void convex_polygon_step_has_each_edges_dot(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(SQUARE_JSON, rs_v3(0, 0, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "polygon", 0);
    assert_non_null(s);
    assert_true(rs_t_true(s, "convex"));
    assert_string_equal(rs_t_str(s, "method"), "edges");
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(s, "vertices")), 4);
    cJSON *plane = cJSON_GetObjectItemCaseSensitive(s, "plane");
    RS_ASSERT_VEC_NEAR(rs_t_vec(plane, "N"), 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(plane, "d"), 2.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(plane, "VdotN"), -1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(plane, "t"), 2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P"), 0.0, 0.0, -2.0, 0.0);
    assert_true(rs_t_true(s, "facing"));
    cJSON *edges = cJSON_GetObjectItemCaseSensitive(s, "edges");
    assert_int_equal(cJSON_GetArraySize(edges), 4);
    cJSON *e0 = cJSON_GetArrayItem(edges, 0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "V1"), -1.0, -1.0, -2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "V2"), 1.0, -1.0, -2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "N1"), 0.0, 2.0 / sqrt(5.0), -1.0 / sqrt(5.0), 1e-15);
    for (int k = 0; k < 4; k++) {
        RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(edges, k), "dot"), 2.0 / sqrt(5.0), 1e-15);
        assert_true(rs_t_true(cJSON_GetArrayItem(edges, k), "inside"));
    }
    assert_null(cJSON_GetObjectItemCaseSensitive(s, "drop_axis"));   /* only the crossings have it */
    assert_true(rs_t_true(s, "inside"));
    assert_true(rs_t_true(s, "hit"));
    /* The object as resolved in the trace's header. */
    cJSON *obj = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(doc, "objects"), 0);
    assert_string_equal(rs_t_str(obj, "method"), "edges");
    RS_ASSERT_NEAR(rs_t_num(obj, "area"), 4.0, 0.0);
    cJSON_Delete(doc);
}

/* The L's arm, P2d = (0.5, 1.5) (z dropped): the edges in order, crossed only by
 * (1, 1)→(1, 2), the parity turning odd there; and the note that the edge test fails. */
static void non_convex_polygon_step_counts_crossings_edge_by_edge(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(0.5, 1.5, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "polygon", 0);
    assert_false(rs_t_true(s, "convex"));
    assert_string_equal(rs_t_str(s, "method"), "crossings");
    assert_string_equal(rs_t_str(s, "drop_axis"), "z");
    const cJSON *P2d = cJSON_GetObjectItemCaseSensitive(s, "P2d");
    RS_ASSERT_NEAR(cJSON_GetArrayItem(P2d, 0)->valuedouble, 0.5, 0.0);
    RS_ASSERT_NEAR(cJSON_GetArrayItem(P2d, 1)->valuedouble, 1.5, 0.0);
    cJSON *edges = cJSON_GetObjectItemCaseSensitive(s, "edges");
    assert_int_equal(cJSON_GetArraySize(edges), 6);
    const bool crossed[6] = {false, false, false, true, false, false};
    const bool parity[6] = {false, false, false, true, true, true};
    for (int k = 0; k < 6; k++) {
        cJSON *e = cJSON_GetArrayItem(edges, k);
        assert_int_equal(rs_t_true(e, "crossed"), crossed[k]);
        assert_int_equal(rs_t_true(e, "parity"), parity[k]);
    }
    cJSON *e3 = cJSON_GetArrayItem(edges, 3);
    RS_ASSERT_NEAR(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(e3, "A"), 0)->valuedouble, 1.0, 0.0);
    RS_ASSERT_NEAR(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(e3, "B"), 1)->valuedouble, 2.0, 0.0);
    assert_true(rs_t_true(s, "inside"));
    assert_true(rs_t_has_note(s, "polygon.edges_would_fail"));
    assert_false(rs_t_has_note(s, "polygon.vertex_on_half_line"));
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "t"), 2.0, 0.0);
    cJSON_Delete(doc);
}

/* The notch: no crossing, outside, and both tests agree (no edges_would_fail note). */
static void notch_step_is_outside_with_even_parity(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(1.5, 1.5, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "polygon", 0);
    assert_false(rs_t_true(s, "inside"));
    assert_false(rs_t_true(s, "hit"));
    assert_false(rs_t_has_note(s, "polygon.edges_would_fail"));
    assert_true(rs_t_null(doc, "hit"));
    cJSON_Delete(doc);
}

static void half_line_through_a_vertex_gets_its_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(0.5, 1, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "polygon", 0);
    assert_true(rs_t_has_note(s, "polygon.vertex_on_half_line"));
    assert_true(rs_t_true(s, "inside"));
    cJSON_Delete(doc);
}

/* Parallel: plane t and P null, the plane.parallel note. A back-facing convex polygon
 * gets the back_facing note. */
static void parallel_and_back_facing_polygons_get_their_notes(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(SQUARE_JSON, rs_v3(-5, 0, -2), rs_v3(1, 0, 0));
    cJSON *s = rs_t_nth_step(doc, "polygon", 0);
    assert_true(rs_t_null(cJSON_GetObjectItemCaseSensitive(s, "plane"), "t"));
    assert_true(rs_t_null(s, "P"));
    assert_true(rs_t_has_note(s, "plane.parallel"));
    cJSON_Delete(doc);
    doc = rs_t_trace_camera_ray("{\"type\": \"polygon\", \"vertices\": [[-1,1,-2],[1,1,-2],[1,-1,-2],[-1,-1,-2]]}",
                    rs_v3(0, 0, 0), rs_v3(0, 0, -1));
    s = rs_t_nth_step(doc, "polygon", 0);
    assert_false(rs_t_true(s, "facing"));
    assert_true(rs_t_true(s, "hit"));
    assert_true(rs_t_has_note(s, "polygon.back_facing"));
    cJSON_Delete(doc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(square_is_convex_with_its_plane_and_area),
        cmocka_unit_test(ell_is_not_convex),
        cmocka_unit_test(straight_runs_and_tilted_planes_stay_convex),
        cmocka_unit_test(setup_refuses_bad_polygons_and_says_where),
        cmocka_unit_test(centre_ray_hits_the_square_by_both_tests),
        cmocka_unit_test(ray_through_the_notch_of_the_ell_misses),
        cmocka_unit_test(ray_through_the_arm_hits_but_the_edge_test_would_miss),
        cmocka_unit_test(half_line_through_vertices_counts_each_crossing_once),
        cmocka_unit_test(ray_parallel_to_the_plane_misses),
        cmocka_unit_test(back_facing_polygon_is_hit_from_behind),
        cmocka_unit_test(polygon_behind_the_origin_reports_a_negative_t),
        cmocka_unit_test(on_an_edge_the_edge_test_is_closed),
        cmocka_unit_test(edge_test_and_crossings_agree_on_random_convex_polygons),
        cmocka_unit_test(crossings_agree_with_a_triangle_fan_on_random_star_polygons),
        cmocka_unit_test(convex_polygon_step_has_each_edges_dot),
        cmocka_unit_test(non_convex_polygon_step_counts_crossings_edge_by_edge),
        cmocka_unit_test(notch_step_is_outside_with_even_parity),
        cmocka_unit_test(half_line_through_a_vertex_gets_its_note),
        cmocka_unit_test(parallel_and_back_facing_polygons_get_their_notes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

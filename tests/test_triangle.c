/* test_triangle.c: ray–triangle, edge normals and barycentric areas (src/shapes/triangle.c). */
#include "test_util.h"

#include <float.h>
#include "../src/shapes/shape.h"
#include "../src/camera.h"

/* T1 = (0,0,−1), T2 = (1,0,−1), T3 = (0,1,−1): counter-clockwise seen from the
 * origin, so N = (0, 0, 1) faces a viewer at the origin. */
static rs_triangle front_triangle(void)
{
    rs_triangle tri = {{{0, 0, -1}, {1, 0, -1}, {0, 1, -1}}, {0, 0, 0}, 0, 0};
    assert_true(rs_triangle_setup(&tri));
    return tri;
}

static rs_ray ray_to(rs_vec3 P) { rs_ray r = {{0, 0, 0}, rs_normalize(P)}; return r; }

static void setup_gives_unit_normal_plane_and_area(void **state)
{
    (void)state;
    rs_triangle tri = front_triangle();
    RS_ASSERT_VEC_NEAR(tri.N, 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(tri.d, 1.0, 0.0);     /* z = −1: P·N + 1 = 0 */
    RS_ASSERT_NEAR(tri.area, 0.5, 0.0);
}

static void degenerate_triangles_are_refused(void **state)
{
    (void)state;
    rs_triangle line = {{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {0, 0, 0}, 0, 0};
    assert_false(rs_triangle_setup(&line));
    rs_triangle point = {{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, {0, 0, 0}, 0, 0};
    assert_false(rs_triangle_setup(&point));
}

/* Legs from 1e-150 to 1e30: the normal's length is taken through its largest
 * component, so neither underflow (legs 1e-81: squared components of 1e-324) nor a
 * large size makes a good triangle look collinear. */
static void setup_accepts_tiny_and_large_triangles(void **state)
{
    (void)state;
    for (int e = -150; e <= 30; e++) {
        const double s = pow(10.0, e);
        rs_triangle tri = {{{0, 0, 0}, {s, 0, 0}, {0, s, 0}}, {0, 0, 0}, 0, 0};
        if (!rs_triangle_setup(&tri)) fail_msg("legs 1e%d refused", e);
        RS_ASSERT_VEC_NEAR(tri.N, 0.0, 0.0, 1.0, 1e-15);
        RS_ASSERT_NEAR(tri.area / (0.5 * s * s), 1.0, 1e-15);
    }
}

/* P = (0.25, 0.25, −1): t = |P| = √1.125; α = β = 0.25 (weights of T2 and T3). */
static void interior_point_hits_with_both_tests(void **state)
{
    (void)state;
    rs_triangle tri = front_triangle();
    rs_ray ray = ray_to(rs_v3(0.25, 0.25, -1));
    rs_isect e, b;
    assert_true(rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_EDGES, 0, &e, NULL));
    assert_true(rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_BARYCENTRIC, 0, &b, NULL));
    RS_ASSERT_NEAR(e.t, sqrt(1.125), 1e-15);
    RS_ASSERT_NEAR(b.t, sqrt(1.125), 1e-15);
    RS_ASSERT_NEAR(b.alpha, 0.25, 1e-15);
    RS_ASSERT_NEAR(b.beta, 0.25, 1e-15);
    RS_ASSERT_NEAR(e.alpha, 0.25, 1e-15);
}

static void point_outside_misses_with_both_tests(void **state)
{
    (void)state;
    rs_triangle tri = front_triangle();
    rs_ray ray = ray_to(rs_v3(0.75, 0.75, -1));
    rs_isect is;
    assert_false(rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_false(rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    rs_ray below = ray_to(rs_v3(0.5, -0.01, -1));
    assert_false(rs_triangle_intersect(&tri, &below, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_false(rs_triangle_intersect(&tri, &below, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
}

/* A point exactly on the edge T1T2 (y = 0) and exactly on a vertex counts as inside. */
static void hits_on_an_edge_and_a_vertex_count(void **state)
{
    (void)state;
    rs_triangle tri = front_triangle();
    rs_isect is;
    rs_ray edge = {{0.5, 0, 0}, {0, 0, -1}};
    assert_true(rs_triangle_intersect(&tri, &edge, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_true(rs_triangle_intersect(&tri, &edge, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    RS_ASSERT_NEAR(is.beta, 0.0, 0.0);
    rs_ray vertex = {{1, 0, 0}, {0, 0, -1}};
    assert_true(rs_triangle_intersect(&tri, &vertex, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_true(rs_triangle_intersect(&tri, &vertex, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    RS_ASSERT_NEAR(is.alpha, 1.0, 0.0);
}

/* Wound the other way (T1, T3, T2), the triangle faces away from the origin: every
 * (P − P0)·N1 is negative and the lecture's one-sided test would miss; raystep's
 * triangles are two-sided. */
static void back_facing_triangle_is_hit_from_behind(void **state)
{
    (void)state;
    rs_triangle back = {{{0, 0, -1}, {0, 1, -1}, {1, 0, -1}}, {0, 0, 0}, 0, 0};
    assert_true(rs_triangle_setup(&back));
    RS_ASSERT_VEC_NEAR(back.N, 0.0, 0.0, -1.0, 0.0);
    rs_ray ray = ray_to(rs_v3(0.25, 0.25, -1));
    rs_isect is;
    assert_true(rs_triangle_intersect(&back, &ray, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_true(rs_triangle_intersect(&back, &ray, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, sqrt(1.125), 1e-15);
}

static void parallel_ray_misses_and_triangle_behind_gives_negative_t(void **state)
{
    (void)state;
    rs_triangle tri = front_triangle();
    rs_isect is;
    rs_ray along = {{-1, 0.25, -1}, {1, 0, 0}};
    assert_false(rs_triangle_intersect(&tri, &along, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_false(rs_triangle_intersect(&tri, &along, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    rs_ray away = {{0.25, 0.25, 0}, {0, 0, 1}};
    assert_true(rs_triangle_intersect(&tri, &away, RS_TRIANGLE_EDGES, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, -1.0, 0.0);
}

/* Property: the edge test and the barycentric test agree on 10⁵ random rays, except
 * within 1e-9 of an edge where rounding may decide either way. */
static void edge_and_barycentric_tests_agree_on_random_rays(void **state)
{
    (void)state;
    const uint64_t seed = 426;
    rs_rng rng = {seed};
    int compared = 0, hits = 0;
    for (int k = 0; k < 100000; k++) {
        rs_triangle tri;
        for (int v = 0; v < 3; v++)
            tri.T[v] = rs_v3(rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3));
        if (!rs_triangle_setup(&tri) || tri.area < 1e-3) continue;
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -6, 6), rs_rng_range(&rng, -6, 6), rs_rng_range(&rng, -6, 6));
        /* Aim at a random point of the triangle's plane, P = T1 + a(T2 − T1) + b(T3 − T1),
         * inside the triangle one time in eight. */
        double a = rs_rng_range(&rng, -0.5, 1.5), b = rs_rng_range(&rng, -0.5, 1.5);
        rs_vec3 target = rs_add(tri.T[0], rs_add(rs_scale(rs_sub(tri.T[1], tri.T[0]), a),
                                                 rs_scale(rs_sub(tri.T[2], tri.T[0]), b)));
        rs_ray ray = {P0, rs_normalize(rs_sub(target, P0))};
        rs_isect e, bc;
        bool he = rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_EDGES, 0, &e, NULL);
        bool hb = rs_triangle_intersect(&tri, &ray, RS_TRIANGLE_BARYCENTRIC, 0, &bc, NULL);
        double margin = fmin(fabs(a), fmin(fabs(b), fabs(1.0 - a - b)));
        if (margin < 1e-9) continue;
        if (he != hb) fail_msg("seed %llu ray %d: edges %d, barycentric %d (a=%.17g b=%.17g)",
                               (unsigned long long)seed, k, he, hb, a, b);
        if (he) {
            RS_ASSERT_NEAR(e.t, bc.t, 0.0);
            RS_ASSERT_NEAR(bc.alpha, a, 1e-6);
            RS_ASSERT_NEAR(bc.beta, b, 1e-6);
            hits++;
        }
        compared++;
    }
    assert_true(compared > 90000);
    assert_true(hits > 8000);
}

/* A triangle that looks tiny from the eye (legs 1e-20 to 1e-10 at distance 5, the
 * issue's case was 1e-15): the edge test's on-edge band must stay a rounding band.
 * Every ray of a 32×32 camera passes at least 0.02 away and misses, with both
 * tests; the ray at the centroid hits, and rays aimed a leg's length beyond each
 * side miss (the edge test at every size). Near the axis through the eye every number involved scales with the
 * legs, so these answers are decidable in double (see rs_edge_plane_normal). */
static void a_triangle_tiny_in_view_is_hit_only_where_it_is(void **state)
{
    (void)state;
    const rs_vec3 eye = rs_v3(0, 0, 5);
    rs_camera cam = {.eye = eye, .towards = {0, 0, -1}, .up = {0, 1, 0}, .half_angle = 30, .distance = 1};
    assert_true(rs_camera_setup(&cam));
    for (int e = -20; e <= -10; e++) {
        const double s = pow(10.0, e);
        rs_triangle tri = {{{0, 0, 0}, {s, 0, 0}, {0, s, 0}}, {0, 0, 0}, 0, 0};
        assert_true(rs_triangle_setup(&tri));
        for (int m = 0; m < 2; m++) {
            const rs_triangle_method method = m == 0 ? RS_TRIANGLE_EDGES : RS_TRIANGLE_BARYCENTRIC;
            rs_isect is;
            int hits = 0;
            for (int j = 0; j < 32; j++)
                for (int i = 0; i < 32; i++) {
                    rs_ray ray = rs_camera_ray(&cam, 32, 32, i, j, NULL);
                    hits += rs_triangle_intersect(&tri, &ray, method, 0, &is, NULL);
                }
            if (hits != 0) fail_msg("legs 1e%d, method %d: %d of 1024 camera rays hit", e, m, hits);
            const rs_vec3 centroid = rs_v3(s / 3, s / 3, 0);
            rs_ray at = {eye, rs_normalize(rs_sub(centroid, eye))};
            if (!rs_triangle_intersect(&tri, &at, method, 0, &is, NULL)) fail_msg("legs 1e%d, method %d: centroid missed", e, m);
            RS_ASSERT_NEAR(is.t, 5.0, 5.0 * 1e-15);
            /* The barycentric test's band is ε-relative to the coordinates of P (about
             * 1e-14 here), wider than such a triangle below legs of about 1e-12. */
            const rs_vec3 beyond[3] = {{s / 3, -s, 0}, {-s, s / 3, 0}, {s, s, 0}};
            for (int k = 0; k < 3 && (method == RS_TRIANGLE_EDGES || e >= -12); k++) {
                rs_ray ray = {eye, rs_normalize(rs_sub(beyond[k], eye))};
                if (rs_triangle_intersect(&tri, &ray, method, 0, &is, NULL))
                    fail_msg("legs 1e%d, method %d: the ray beyond side %d hits", e, m, k + 1);
            }
        }
    }
}

/* Scale invariance: the same scene scaled by 2^k (exact in binary floating point)
 * from 2^-66 to 2^66 (about 1e-20 to 1e20) gives the same answers as at scale 1,
 * with t scaled by 2^k, for both tests, on 2000 random rays per scale. */
static void answers_do_not_change_when_the_scene_is_scaled_by_powers_of_two(void **state)
{
    (void)state;
    rs_rng rng = {77};
    enum { RAYS = 2000 };
    rs_vec3 T[3], eyes[RAYS], targets[RAYS];
    for (int v = 0; v < 3; v++) T[v] = rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1));
    for (int r = 0; r < RAYS; r++) {
        eyes[r] = rs_v3(rs_rng_range(&rng, -4, 4), rs_rng_range(&rng, -4, 4), rs_rng_range(&rng, -4, 4));
        const double a = rs_rng_range(&rng, -0.3, 1.3), b = rs_rng_range(&rng, -0.3, 1.3);
        targets[r] = rs_add(T[0], rs_add(rs_scale(rs_sub(T[1], T[0]), a), rs_scale(rs_sub(T[2], T[0]), b)));
    }
    bool hit1[2][RAYS];
    double t1[2][RAYS];
    int hits = 0;
    for (int k = 0; k <= 132; k++) {
        const int e = k == 0 ? 0 : k <= 66 ? -k : k - 66;
        const double s = ldexp(1.0, e);
        rs_triangle tri = {{rs_scale(T[0], s), rs_scale(T[1], s), rs_scale(T[2], s)}, {0, 0, 0}, 0, 0};
        assert_true(rs_triangle_setup(&tri));
        for (int m = 0; m < 2; m++)
            for (int r = 0; r < RAYS; r++) {
                const rs_vec3 P0 = rs_scale(eyes[r], s);
                /* The direction from the unscaled points: unit, the same at every scale. */
                rs_ray ray = {P0, rs_normalize(rs_sub(targets[r], eyes[r]))};
                rs_isect is;
                const bool h = rs_triangle_intersect(&tri, &ray, m == 0 ? RS_TRIANGLE_EDGES : RS_TRIANGLE_BARYCENTRIC, 0,
                                                     &is, NULL);
                if (k == 0) {
                    hit1[m][r] = h;
                    t1[m][r] = is.t;
                    hits += h;
                    continue;
                }
                if (h != hit1[m][r]) fail_msg("scale 2^%d, method %d, ray %d: hit %d, at scale 1 %d", e, m, r, h, hit1[m][r]);
                if (h && is.t != t1[m][r] * s) fail_msg("scale 2^%d, ray %d: t %.17g, want %.17g", e, r, is.t, t1[m][r] * s);
            }
    }
    assert_true(hits > 400);
}

/* The fuzzers' finding 4: an eye in the triangle's plane up to rounding
 * (P0·N + d = −8e-14) looking along it (V·N = 8.5e-17, below the 4ε rounding of N):
 * every edge plane is then the triangle's own plane, t = 991.6 is a quotient of two
 * roundings, and the edge test used to accept P = (−3.125, 6.13, 2.44), far outside
 * the triangle (y from −3.55 to −0.95). The ray runs along the plane: a miss for both
 * methods. A ray just beyond the rounding band, V·N = 1e-14, meets the plane where it
 * truly does, and is judged there. */
static void a_ray_along_the_triangles_plane_misses(void **state)
{
    (void)state;
    rs_triangle tri = {{{-3.5, -2.25, 1.5}, {-2.75, -3.549038105676658, 3.375}, {-2.75, -0.9509618943233424, 3.3750000000000004}},
                       {0, 0, 0}, 0, 0};
    assert_true(rs_triangle_setup(&tri));
    rs_ray along = {{-3.125, 997.75, 2.4375}, {0, -1, 0}};
    assert_true(fabs(rs_dot(along.V, tri.N)) < 4.0 * DBL_EPSILON);
    rs_isect is;
    assert_false(rs_triangle_intersect(&tri, &along, RS_TRIANGLE_EDGES, 0, &is, NULL));
    assert_false(rs_triangle_intersect(&tri, &along, RS_TRIANGLE_BARYCENTRIC, 0, &is, NULL));
    /* Tilted off the plane by 1e-3 toward the triangle's centroid: a plain hit. */
    const rs_vec3 G = rs_scale(rs_add(tri.T[0], rs_add(tri.T[1], tri.T[2])), 1.0 / 3.0);
    rs_ray toward = {rs_add(G, rs_scale(rs_normalize(rs_add(rs_v3(0, 1, 0), rs_scale(tri.N, 1e-3))), 100.0)), {0, 0, 0}};
    toward.V = rs_normalize(rs_sub(G, toward.P0));
    assert_true(rs_triangle_intersect(&tri, &toward, RS_TRIANGLE_EDGES, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 100.0, 1e-9);
}

/* The fuzzers' finding 7: a needle 6.7e8 long and 1 wide. Each edge's rounding band
 * is a few ε of the coordinates wide, and near the needle's tip (an angle of 1.5e-9)
 * the two long edges' bands overlap for about band / angle past the vertex: list hit
 * points seven units beyond the tip. Rays aimed 1 to 1e4 units past the tip, along
 * the needle's axis, miss with both methods; a ray 1e3 units short of the tip, inside
 * the needle, hits. */
static void a_needles_tip_is_hit_only_where_the_needle_is(void **state)
{
    (void)state;
    const double L = 6.7e8;
    rs_triangle tri = {{{0, -0.5, 0}, {0, 0.5, 0}, {L, 0, 0}}, {0, 0, 0}, 0, 0};
    assert_true(rs_triangle_setup(&tri));
    const rs_vec3 eye = rs_v3(L - 3.0, 0.0, 10.0);
    rs_isect is;
    for (int m = 0; m < 2; m++) {
        const rs_triangle_method method = m == 0 ? RS_TRIANGLE_EDGES : RS_TRIANGLE_BARYCENTRIC;
        for (double past = 1.0; past <= 1e4; past *= 10.0) {
            rs_ray ray = {eye, rs_normalize(rs_sub(rs_v3(L + past, 0, 0), eye))};
            if (rs_triangle_intersect(&tri, &ray, method, 0, &is, NULL))
                fail_msg("method %d: the ray %g past the tip hits at t = %.17g", m, past, is.t);
        }
        rs_ray inside = {eye, rs_normalize(rs_sub(rs_v3(L - 1e3, 0, 0), eye))};
        assert_true(rs_triangle_intersect(&tri, &inside, method, 0, &is, NULL));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_needles_tip_is_hit_only_where_the_needle_is),
        cmocka_unit_test(a_ray_along_the_triangles_plane_misses),
        cmocka_unit_test(setup_gives_unit_normal_plane_and_area),
        cmocka_unit_test(degenerate_triangles_are_refused),
        cmocka_unit_test(setup_accepts_tiny_and_large_triangles),
        cmocka_unit_test(interior_point_hits_with_both_tests),
        cmocka_unit_test(point_outside_misses_with_both_tests),
        cmocka_unit_test(hits_on_an_edge_and_a_vertex_count),
        cmocka_unit_test(back_facing_triangle_is_hit_from_behind),
        cmocka_unit_test(parallel_ray_misses_and_triangle_behind_gives_negative_t),
        cmocka_unit_test(edge_and_barycentric_tests_agree_on_random_rays),
        cmocka_unit_test(a_triangle_tiny_in_view_is_hit_only_where_it_is),
        cmocka_unit_test(answers_do_not_change_when_the_scene_is_scaled_by_powers_of_two),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

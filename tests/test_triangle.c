/* test_triangle.c: ray–triangle, edge normals and barycentric areas (src/shapes/triangle.c). */
#include "test_util.h"
#include "../src/shapes/shape.h"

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(setup_gives_unit_normal_plane_and_area),
        cmocka_unit_test(degenerate_triangles_are_refused),
        cmocka_unit_test(interior_point_hits_with_both_tests),
        cmocka_unit_test(point_outside_misses_with_both_tests),
        cmocka_unit_test(hits_on_an_edge_and_a_vertex_count),
        cmocka_unit_test(back_facing_triangle_is_hit_from_behind),
        cmocka_unit_test(parallel_ray_misses_and_triangle_behind_gives_negative_t),
        cmocka_unit_test(edge_and_barycentric_tests_agree_on_random_rays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

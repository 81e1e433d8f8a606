/* test_plane.c: ray–plane (src/shapes/plane.c): t = −(P0·N + d)/(V·N). */
#include "test_util.h"
#include "../src/shapes/shape.h"

/* The floor y = −1: N = (0, 1, 0), d = 1 (P·N + d = 0). */
static const rs_plane floor_plane = {{0, 1, 0}, 1.0};

static void ray_down_hits_the_floor_at_t_one(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {0, -1, 0}};
    /* t = −(0 + 1)/(−1) = 1 */
    assert_true(rs_plane_intersect(&floor_plane, &ray, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 1.0, 0.0);
}

static void oblique_ray_hits_where_hand_computed(void **state)
{
    (void)state;
    rs_isect is;
    const double s = sqrt(0.5);
    rs_ray ray = {{0, 3, 0}, {s, -s, 0}};
    /* V·N = −√½, P0·N + d = 4, so t = 4/√½ = 4√2 and P = (4, −1, 0). */
    assert_true(rs_plane_intersect(&floor_plane, &ray, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 4.0 * sqrt(2.0), 1e-14);
    rs_vec3 P = rs_ray_at(ray.P0, ray.V, is.t);
    RS_ASSERT_VEC_NEAR(P, 4.0, -1.0, 0.0, 1e-14);
}

static void ray_parallel_to_the_plane_misses(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {1, 0, 0}};
    assert_false(rs_plane_intersect(&floor_plane, &ray, 0, &is, NULL));
    rs_ray inside = {{0, -1, 0}, {0, 0, 1}};   /* lying in the plane */
    assert_false(rs_plane_intersect(&floor_plane, &inside, 0, &is, NULL));
}

static void plane_behind_the_origin_gives_negative_t(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {0, 1, 0}};
    assert_true(rs_plane_intersect(&floor_plane, &ray, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, -1.0, 0.0);
}

static void ray_from_below_hits_the_back_side(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, -3, 0}, {0, 1, 0}};
    assert_true(rs_plane_intersect(&floor_plane, &ray, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    rs_shape s = {.type = RS_SHAPE_PLANE, .u.plane = floor_plane};
    RS_ASSERT_VEC_NEAR(rs_shape_normal(&s, rs_v3(0, -1, 0), &is), 0.0, 1.0, 0.0, 0.0);
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    assert_true(isinf(lo.x) && lo.x < 0 && isinf(hi.z) && hi.z > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ray_down_hits_the_floor_at_t_one),
        cmocka_unit_test(oblique_ray_hits_where_hand_computed),
        cmocka_unit_test(ray_parallel_to_the_plane_misses),
        cmocka_unit_test(plane_behind_the_origin_gives_negative_t),
        cmocka_unit_test(ray_from_below_hits_the_back_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_vec3.c: the inline vector maths of src/vec3.h. */
#include "test_util.h"
#include "../src/vec3.h"

static void dot_and_cross_follow_their_definitions(void **state)
{
    (void)state;
    const rs_vec3 a = rs_v3(1, 2, 3), b = rs_v3(4, 5, 6);
    RS_ASSERT_NEAR(rs_dot(a, b), 32.0, 0.0);
    /* (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4) = (−3, 6, −3) */
    RS_ASSERT_VEC_NEAR(rs_cross(a, b), -3.0, 6.0, -3.0, 0.0);
    /* a × b is perpendicular to both */
    RS_ASSERT_NEAR(rs_dot(rs_cross(a, b), a), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_dot(rs_cross(a, b), b), 0.0, 0.0);
}

static void cross_of_the_axes_is_right_handed(void **state)
{
    (void)state;
    RS_ASSERT_VEC_NEAR(rs_cross(rs_v3(1, 0, 0), rs_v3(0, 1, 0)), 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_cross(rs_v3(0, 1, 0), rs_v3(0, 0, 1)), 1.0, 0.0, 0.0, 0.0);
}

static void cross_is_exactly_antisymmetric(void **state)
{
    (void)state;
    /* Shared mesh edges rely on a × b == −(b × a) bit for bit. */
    rs_rng rng = {0x1234567};
    for (int k = 0; k < 10000; k++) {
        rs_vec3 a = rs_v3(rs_rng_range(&rng, -9, 9), rs_rng_range(&rng, -9, 9), rs_rng_range(&rng, -9, 9));
        rs_vec3 b = rs_v3(rs_rng_range(&rng, -9, 9), rs_rng_range(&rng, -9, 9), rs_rng_range(&rng, -9, 9));
        rs_vec3 ab = rs_cross(a, b), ba = rs_cross(b, a);
        assert_true(ab.x == -ba.x && ab.y == -ba.y && ab.z == -ba.z);
    }
}

static void normalize_gives_unit_length_and_keeps_zero(void **state)
{
    (void)state;
    RS_ASSERT_VEC_NEAR(rs_normalize(rs_v3(3, 0, 4)), 0.6, 0.0, 0.8, 2.3e-16);
    RS_ASSERT_NEAR(rs_length(rs_normalize(rs_v3(-2, 7, 1e-3))), 1.0, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_normalize(rs_v3(0, 0, 0)), 0.0, 0.0, 0.0, 0.0);
}

static void ray_at_moves_t_times_V_from_P0(void **state)
{
    (void)state;
    RS_ASSERT_VEC_NEAR(rs_ray_at(rs_v3(1, 1, 1), rs_v3(0, 0, -1), 2.5), 1.0, 1.0, -1.5, 0.0);
    RS_ASSERT_NEAR(rs_vget(rs_v3(7, 8, 9), 2), 9.0, 0.0);
    assert_false(rs_vfinite(rs_v3(0, INFINITY, 0)));
    assert_true(rs_vfinite(rs_v3(0, -0.0, 1e300)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(dot_and_cross_follow_their_definitions),
        cmocka_unit_test(cross_of_the_axes_is_right_handed),
        cmocka_unit_test(cross_is_exactly_antisymmetric),
        cmocka_unit_test(normalize_gives_unit_length_and_keeps_zero),
        cmocka_unit_test(ray_at_moves_t_times_V_from_P0),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

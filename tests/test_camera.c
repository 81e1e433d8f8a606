/* test_camera.c: ConstructRayThroughPixel (src/camera.c) on hand-computed cases. */
#include "test_util.h"
#include "../src/camera.h"

/* Eye at the origin looking down −z with y up: right = towards × up = (1, 0, 0). */
static rs_camera looking_down_minus_z(double half_angle)
{
    rs_camera cam = {0};
    cam.eye = rs_v3(0, 0, 0);
    cam.towards = rs_v3(0, 0, -1);
    cam.up = rs_v3(0, 1, 0);
    cam.half_angle = half_angle;
    cam.distance = 1.0;
    assert_true(rs_camera_setup(&cam));
    return cam;
}

static void setup_derives_right_and_up_prime(void **state)
{
    (void)state;
    rs_camera cam = looking_down_minus_z(45);
    RS_ASSERT_VEC_NEAR(cam.right, 1.0, 0.0, 0.0, 0.0);
    RS_ASSERT_VEC_NEAR(cam.up_, 0.0, 1.0, 0.0, 0.0);
    /* A tilted up is made orthogonal: up' = right × towards. */
    rs_camera tilted = {.eye = {0, 0, 0}, .towards = {0, 0, -2}, .up = {0, 1, -1}, .half_angle = 30, .distance = 1};
    assert_true(rs_camera_setup(&tilted));
    RS_ASSERT_VEC_NEAR(tilted.towards, 0.0, 0.0, -1.0, 0.0);
    RS_ASSERT_VEC_NEAR(tilted.up_, 0.0, 1.0, 0.0, 1e-15);
}

static void setup_rejects_up_parallel_to_towards(void **state)
{
    (void)state;
    rs_camera cam = {.towards = {0, 0, -1}, .up = {0, 0, 3}, .half_angle = 30, .distance = 1};
    assert_false(rs_camera_setup(&cam));
    rs_camera zero = {.towards = {0, 0, 0}, .up = {0, 1, 0}, .half_angle = 30, .distance = 1};
    assert_false(rs_camera_setup(&zero));
}

/* The lecture's 2D example: one row of 3 pixels, Θ = 45°, d = 1. Then
 * tan Θ = 1, v = 0, P1 = (−1, 0, −1), P2 = (1, 0, −1), and P for the first, middle
 * and last pixel lies at x = −2/3, 0, 2/3 on the view plane z = −1. */
static void lecture_2d_example_first_middle_and_last_pixel(void **state)
{
    (void)state;
    rs_camera cam = looking_down_minus_z(45);
    rs_trace *tr = rs_trace_create(10);
    rs_ray first = rs_camera_ray(&cam, 3, 1, 0, 0, NULL);
    rs_ray middle = rs_camera_ray(&cam, 3, 1, 1, 0, NULL);
    rs_ray last = rs_camera_ray(&cam, 3, 1, 2, 0, NULL);
    const double s13 = sqrt(13.0);
    RS_ASSERT_VEC_NEAR(first.V, -2.0 / s13, 0.0, -3.0 / s13, 1e-15);
    RS_ASSERT_VEC_NEAR(middle.V, 0.0, 0.0, -1.0, 1e-15);
    RS_ASSERT_VEC_NEAR(last.V, 2.0 / s13, 0.0, -3.0 / s13, 1e-15);
    RS_ASSERT_VEC_NEAR(first.P0, 0.0, 0.0, 0.0, 0.0);
    rs_trace_destroy(tr);
}

/* W = 4, H = 2, Θ = 45°: tan Φ = tan Θ · H / W = 0.5; row 0 has
 * v = 0.5 · (1 − 2·0.5/2) = 0.25, so P1 = (−1, 0.25, −1), P2 = (1, 0.25, −1), and
 * pixel (3, 0) is at P = P1 + (3.5/4)(P2 − P1) = (0.75, 0.25, −1). */
static void rows_move_up_prime_by_v(void **state)
{
    (void)state;
    rs_camera cam = looking_down_minus_z(45);
    rs_ray top_right = rs_camera_ray(&cam, 4, 2, 3, 0, NULL);
    const double len = sqrt((0.75 * 0.75) + (0.25 * 0.25) + 1.0);
    RS_ASSERT_VEC_NEAR(top_right.V, 0.75 / len, 0.25 / len, -1.0 / len, 1e-15);
    rs_ray bottom_left = rs_camera_ray(&cam, 4, 2, 0, 1, NULL);
    RS_ASSERT_VEC_NEAR(bottom_left.V, -0.75 / len, -0.25 / len, -1.0 / len, 1e-15);
}

static void pixel_centre_equals_ray_at_half_offsets(void **state)
{
    (void)state;
    rs_camera cam = looking_down_minus_z(30);
    rs_ray a = rs_camera_ray(&cam, 640, 480, 17, 401, NULL);
    rs_ray b = rs_camera_ray_at(&cam, 640, 480, 17.5, 401.5, NULL);
    assert_true(a.V.x == b.V.x && a.V.y == b.V.y && a.V.z == b.V.z);
    RS_ASSERT_NEAR(rs_length(a.V), 1.0, 1e-15);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(setup_derives_right_and_up_prime),
        cmocka_unit_test(setup_rejects_up_parallel_to_towards),
        cmocka_unit_test(lecture_2d_example_first_middle_and_last_pixel),
        cmocka_unit_test(rows_move_up_prime_by_v),
        cmocka_unit_test(pixel_centre_equals_ray_at_half_offsets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

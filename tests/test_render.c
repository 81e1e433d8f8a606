/* test_render.c: the Image() loop (src/render.c), sRGB conversion and PNG I/O (src/png.c). */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../src/fileio.h"
#include "../src/render.h"
#include "../src/scene.h"

static rs_scene *lesson_scene(void)
{
    rs_error err = {0};
    rs_scene *scene = rs_scene_load("lessons/01-first-image/scene.json", NULL, &err);
    if (scene == NULL) fail_msg("%s", err.msg);
    return scene;
}

static void srgb_conversion_matches_the_standard_curve(void **state)
{
    (void)state;
    assert_int_equal(rs_linear_to_srgb8(0.0), 0);
    assert_int_equal(rs_linear_to_srgb8(-1.0), 0);
    assert_int_equal(rs_linear_to_srgb8(NAN), 0);
    assert_int_equal(rs_linear_to_srgb8(1.0), 255);
    assert_int_equal(rs_linear_to_srgb8(7.0), 255);
    /* Linear 0.5 is sRGB 1.055·0.5^(1/2.4) − 0.055 = 0.7354, ·255 = 187.5 → 188. */
    assert_int_equal(rs_linear_to_srgb8(0.5), 188);
    /* Linear 0.0031308 sits on the seam: 12.92 × it = 0.04045, ·255 = 10.3 → 10. */
    assert_int_equal(rs_linear_to_srgb8(0.0031308), 10);
    /* Monotone. */
    for (int k = 1; k <= 1000; k++) assert_true(rs_linear_to_srgb8(k / 1000.0) >= rs_linear_to_srgb8((k - 1) / 1000.0));
}

static void png_round_trip_reads_back_the_same_pixels(void **state)
{
    (void)state;
    rs_image img;
    assert_true(rs_image_init(&img, 7, 5));
    for (int k = 0; k < 7 * 5 * 3; k++) img.rgb[k] = (uint8_t)((k * 37) & 0xff);
    char path[] = "/tmp/raystep-png-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    rs_error err = {0};
    assert_true(rs_png_write(path, &img, &err));
    rs_image back = {0};
    assert_true(rs_png_read(path, &back, &err));
    assert_int_equal(back.width, 7);
    assert_int_equal(back.height, 5);
    assert_memory_equal(back.rgb, img.rgb, 7 * 5 * 3);
    rs_image_free(&back);
    rs_image_free(&img);
    remove(path);
}

static void reading_a_non_png_fails_cleanly(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_image img = {0};
    assert_false(rs_png_read("lessons/01-first-image/scene.json", &img, &err));
    assert_int_equal(err.status, 1);
    assert_null(img.rgb);
    assert_false(rs_png_read("/nonexistent/x.png", &img, &err));
}

static void writing_into_a_missing_folder_fails_and_leaves_nothing(void **state)
{
    (void)state;
    rs_image img;
    assert_true(rs_image_init(&img, 2, 2));
    rs_error err = {0};
    assert_false(rs_png_write("/nonexistent-dir/x.png", &img, &err));
    assert_int_equal(err.status, 1);
    assert_true(strstr(err.msg, "cannot write") != NULL);
    rs_image_free(&img);
}

static void one_and_two_and_three_threads_give_identical_images(void **state)
{
    (void)state;
    rs_scene *scene = lesson_scene();
    rs_error err = {0};
    rs_accel *accel = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC};
    rs_image imgs[3];
    rs_stats stats[3] = {{0}};
    for (int n = 1; n <= 3; n++) {
        rs_render_options opt = {96, 72, 4, n, m, false, NULL};
        assert_true(rs_render(scene, accel, &opt, &imgs[n - 1], &stats[n - 1], &err));
    }
    assert_memory_equal(imgs[0].rgb, imgs[1].rgb, 96 * 72 * 3);
    assert_memory_equal(imgs[0].rgb, imgs[2].rgb, 96 * 72 * 3);
    /* Counters are summed per thread, so they do not depend on the thread count. */
    assert_true(stats[0].rays == stats[1].rays && stats[1].rays == stats[2].rays);
    assert_true(stats[0].prim_tests == stats[2].prim_tests);
    /* 4 samples per pixel: at least 4 primary rays each. */
    assert_true(stats[0].rays >= 96u * 72u * 4u);
    /* Brute force tests every primitive for every ray. */
    assert_true(stats[0].prim_tests == stats[0].rays * (uint64_t)scene->n_prims);
    for (int k = 0; k < 3; k++) rs_image_free(&imgs[k]);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
}

/* Both sphere methods, and both triangle tests, render the same picture (they may
 * differ only by rounding at silhouettes, never by more than a few pixels). */
static void the_lectures_methods_render_the_same_picture(void **state)
{
    (void)state;
    rs_scene *scene = lesson_scene();
    rs_error err = {0};
    rs_accel *accel = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_image a, b;
    rs_render_options oa = {160, 120, 1, 2, {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, false, NULL};
    rs_render_options ob = {160, 120, 1, 2, {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC}, false, NULL};
    assert_true(rs_render(scene, accel, &oa, &a, NULL, &err));
    assert_true(rs_render(scene, accel, &ob, &b, NULL, &err));
    int differing = 0, max_delta = 0;
    for (int k = 0; k < 160 * 120 * 3; k++) {
        int delta = abs((int)a.rgb[k] - (int)b.rgb[k]);
        differing += delta != 0;
        if (delta > max_delta) max_delta = delta;
    }
    if (differing > 6) fail_msg("%d channels differ (max %d)", differing, max_delta);
    rs_image_free(&a);
    rs_image_free(&b);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
}

/* A render that may be cancelled: with the flag down, the bytes of rs_render; with it
 * up (raystep serve's client gone), no row is rendered, it fails with status 1 and no
 * image is left to free. */
static void a_cancelled_render_stops_and_says_so(void **state)
{
    (void)state;
    rs_scene *scene = lesson_scene();
    rs_error err = {0};
    rs_accel *accel = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_render_options opt = {64, 48, 1, 2, {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, false, NULL};
    rs_image plain, watched, cancelled = {0, 0, NULL};
    rs_stats st_plain = {0}, st_cancelled = {0};
    atomic_bool cancel;
    atomic_init(&cancel, false);
    assert_true(rs_render(scene, accel, &opt, &plain, &st_plain, &err));
    assert_true(rs_render_cancellable(scene, accel, &opt, &cancel, &watched, NULL, &err));
    assert_memory_equal(plain.rgb, watched.rgb, 64 * 48 * 3);
    atomic_store(&cancel, true);
    assert_false(rs_render_cancellable(scene, accel, &opt, &cancel, &cancelled, &st_cancelled, &err));
    assert_int_equal(err.status, 1);
    assert_string_equal(err.msg, "the render was cancelled");
    assert_null(cancelled.rgb);
    assert_true(st_plain.rays >= 64u * 48u); /* a camera ray a pixel, and the shadow rays */
    assert_true(st_cancelled.rays == 0);
    rs_image_free(&plain);
    rs_image_free(&watched);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(srgb_conversion_matches_the_standard_curve),
        cmocka_unit_test(png_round_trip_reads_back_the_same_pixels),
        cmocka_unit_test(reading_a_non_png_fails_cleanly),
        cmocka_unit_test(writing_into_a_missing_folder_fails_and_leaves_nothing),
        cmocka_unit_test(one_and_two_and_three_threads_give_identical_images),
        cmocka_unit_test(the_lectures_methods_render_the_same_picture),
        cmocka_unit_test(a_cancelled_render_stops_and_says_so),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

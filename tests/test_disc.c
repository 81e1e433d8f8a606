/* test_disc.c: ray–disc (src/shapes/disc.c): the plane through the centre,
 * t = −(P0·N + d)/(V·N) with d = −N·C, then |P − C|² ≤ r²; its bounds, normal,
 * validation, trace step, and every accelerator finding the list's hit among discs. */
#define TRACE_DUMP_NAME "test_disc"
#include "accel_util.h"
#include "trace_util.h"

#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../src/accel/accel.h"
#include "../src/scene.h"

/* The disc of radius 2 centred on (1, 2, −5), facing +z: d = −N·C = 5. */
static const rs_disc flat = {{1, 2, -5}, {0, 0, 1}, 5.0, 2.0};

static void ray_through_the_inside_hits_where_hand_computed(void **state)
{
    (void)state;
    rs_isect is;
    /* P0 = (2, 2, 0), V = (0, 0, −1): P0·N + d = 5, V·N = −1, t = 5, P = (2, 2, −5),
     * |P − C|² = 1 ≤ 4. */
    const rs_ray ray = {{2, 2, 0}, {0, 0, -1}};
    assert_true(rs_disc_intersect(&flat, &ray, 0, &is, NULL));
    assert_true(is.t == 5.0);
    assert_int_equal(is.part, 0);
}

static void oblique_ray_hits_at_its_plane_crossing(void **state)
{
    (void)state;
    rs_isect is;
    /* P0 = (1, 2, 1), V = (0.6, 0, −0.8): t = −(1 + 5)/(−0.8) = 7.5, P = (5.5, 2, −5),
     * |P − C|² = 4.5² = 20.25 > 4: beyond the rim. Nearer the axis, V = (0.16, 0, −0.8)
     * (not unit): t = 7.5, P = (2.2, 2, −5), |P − C|² = 1.44: inside. */
    const rs_ray far = {{1, 2, 1}, {0.6, 0, -0.8}};
    assert_false(rs_disc_intersect(&flat, &far, 0, &is, NULL));
    const rs_ray near = {{1, 2, 1}, {0.16, 0, -0.8}};
    assert_true(rs_disc_intersect(&flat, &near, 0, &is, NULL));
    RS_ASSERT_NEAR(is.t, 7.5, 1e-14);
}

static void a_point_on_the_rim_is_on_the_disc(void **state)
{
    (void)state;
    rs_isect is;
    /* P = (3, 2, −5): |P − C|² = 4 = r² exactly; the test is ≤, like the caps'. */
    const rs_ray rim = {{3, 2, 0}, {0, 0, -1}};
    assert_true(rs_disc_intersect(&flat, &rim, 0, &is, NULL));
    assert_true(is.t == 5.0);
    /* The next double beyond the rim is off it. */
    const rs_ray beyond = {{nextafter(3.0, 4.0), 2, 0}, {0, 0, -1}};
    assert_false(rs_disc_intersect(&flat, &beyond, 0, &is, NULL));
}

static void ray_outside_the_rim_misses(void **state)
{
    (void)state;
    rs_isect is;
    const rs_ray ray = {{1, 4.5, 0}, {0, 0, -1}};   /* |P − C|² = 6.25 > 4 */
    assert_false(rs_disc_intersect(&flat, &ray, 0, &is, NULL));
}

static void ray_parallel_to_the_disc_misses_even_in_its_plane(void **state)
{
    (void)state;
    rs_isect is;
    const rs_ray above = {{1, 2, 0}, {1, 0, 0}};
    assert_false(rs_disc_intersect(&flat, &above, 0, &is, NULL));
    /* In the plane, through the centre: edge-on, no area. */
    const rs_ray in_plane = {{-5, 2, -5}, {1, 0, 0}};
    assert_false(rs_disc_intersect(&flat, &in_plane, 0, &is, NULL));
}

static void disc_behind_the_eye_gives_negative_t(void **state)
{
    (void)state;
    rs_isect is;
    /* P0 = (1, 2, −8) looking along −z: t = −(−8 + 5)/(−1) = −3; the closest-hit loop
     * rejects it ("behind"). */
    const rs_ray ray = {{1, 2, -8}, {0, 0, -1}};
    assert_true(rs_disc_intersect(&flat, &ray, 0, &is, NULL));
    assert_true(is.t == -3.0);
}

static void back_side_is_hit_and_the_normal_is_the_given_one(void **state)
{
    (void)state;
    rs_isect is;
    /* From below (z < −5) looking up: V·N = 1 > 0, t = −(−9 + 5)/1 = 4. Two-sided. */
    const rs_ray ray = {{0, 2, -9}, {0, 0, 1}};
    assert_true(rs_disc_intersect(&flat, &ray, 0, &is, NULL));
    assert_true(is.t == 4.0);
    const rs_shape s = {.type = RS_SHAPE_DISC, .u.disc = flat};
    RS_ASSERT_VEC_NEAR(rs_shape_normal(&s, rs_v3(0, 2, -5), &is), 0.0, 0.0, 1.0, 0.0);
}

static void bounds_are_the_tight_box(void **state)
{
    (void)state;
    rs_vec3 lo, hi;
    const rs_shape s = {.type = RS_SHAPE_DISC, .u.disc = flat};
    rs_shape_bounds(&s, &lo, &hi);
    /* N = z: the disc spans r along x and y, nothing along z. */
    RS_ASSERT_VEC_NEAR(lo, -1.0, 0.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 3.0, 4.0, -5.0, 0.0);
    /* Tilted, N = (0, 0.6, 0.8), r = 5: the half extents are r √(1 − N_a²) = (5, 4, 3). */
    const rs_shape t = {.type = RS_SHAPE_DISC, .u.disc = {{0, 0, 0}, {0, 0.6, 0.8}, 0.0, 5.0}};
    rs_shape_bounds(&t, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -5.0, -4.0, -3.0, 1e-14);
    RS_ASSERT_VEC_NEAR(hi, 5.0, 4.0, 3.0, 1e-14);
}

/* ---- loading -------------------------------------------------------------------------- */

#define CAM "\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}"
#define SCENE(objects) "{" CAM ", \"objects\": [" objects "]}"

static void a_disc_loads_with_a_unit_normal_and_its_plane(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(SCENE("{\"type\": \"disc\", \"center\": [0, 0, -4], \"normal\": [0, 0, 3], "
                                             "\"radius\": 1.5}"));
    assert_int_equal(scene->n_prims, 1);
    const rs_shape *s = rs_scene_shape(scene, 0);
    assert_non_null(s);
    assert_int_equal(s->type, RS_SHAPE_DISC);
    RS_ASSERT_VEC_NEAR(s->u.disc.N, 0.0, 0.0, 1.0, 0.0);
    assert_true(s->u.disc.d == 4.0);
    assert_true(s->u.disc.r == 1.5);
    assert_string_equal(rs_shape_type_name(RS_SHAPE_DISC), "disc");
    rs_scene_destroy(scene);
}

static void bad_discs_are_refused_with_their_path(void **state)
{
    (void)state;
    static const struct {
        const char *json, *message;
    } cases[] = {
        {SCENE("{\"type\": \"disc\", \"normal\": [0, 0, 1], \"radius\": 1}"),
         "bad.json: objects[0].center: missing required field"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"radius\": 1}"),
         "bad.json: objects[0].normal: missing required field"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 1]}"),
         "bad.json: objects[0].radius: missing required field"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 0], \"radius\": 1}"),
         "bad.json: objects[0].normal: must not be the zero vector"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 1], \"radius\": 0}"),
         "bad.json: objects[0].radius: must be positive, got 0"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 1], \"radius\": -2}"),
         "bad.json: objects[0].radius: must be positive, got -2"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 1], \"radius\": 1e-31}"),
         "bad.json: objects[0].radius: 1e-31 is below raystep's working range (at least 1e-30)"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 2e30, 0], \"normal\": [0, 0, 1], \"radius\": 1}"),
         "bad.json: objects[0].center[1]: 2e+30 is beyond raystep's working range (|x| <= 1e30)"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 1e999, 1], \"radius\": 1}"),
         "bad.json: objects[0].normal[1]: must be finite"},
        {SCENE("{\"type\": \"disc\", \"center\": [0, 0, 0], \"normal\": [0, 0, 1], \"radius\": \"1\"}"),
         "bad.json: objects[0].radius: expected a number, got a string"},
    };
    int failures = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        rs_error err;
        memset(&err, 0, sizeof err);
        rs_scene *scene = rs_scene_parse(cases[k].json, "bad.json", NULL, &err);
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        if (scene != NULL || err.status != 2 || strcmp(buf, cases[k].message) != 0) {
            print_error("case %zu: %s\n  got      [%d] %s\n  expected [2] %s\n", k, cases[k].json, err.status,
                        scene != NULL ? "(loaded)" : buf, cases[k].message);
            failures++;
        }
        rs_scene_destroy(scene);
    }
    assert_int_equal(failures, 0);
}

static void a_misspelt_key_gets_a_suggestion(void **state)
{
    (void)state;
    char *text = NULL;
    size_t len = 0;
    FILE *warnings = open_memstream(&text, &len);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(SCENE("{\"type\": \"disc\", \"center\": [0, 0, -4], \"normal\": [0, 0, 1], "
                                           "\"radius\": 1, \"radiu\": 2}"),
                                     "w.json", warnings, &err);
    fclose(warnings);
    assert_non_null(scene);
    assert_string_equal(text, "raystep: w.json: objects[0].radiu: warning: unknown key (did you mean \"radius\"?)\n");
    free(text);
    rs_scene_destroy(scene);
}

/* ---- the trace step --------------------------------------------------------------------- */

static void the_trace_step_holds_the_numbers_the_test_used(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray("{\"type\": \"disc\", \"center\": [1, 2, -5], \"normal\": [0, 0, 1], "
                                       "\"radius\": 2}", rs_v3(2, 2, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "disc.test", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "center"), 1.0, 2.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "N"), 0.0, 0.0, 1.0, 0.0);
    assert_true(rs_t_num(s, "radius") == 2.0);
    assert_true(rs_t_num(s, "d") == 5.0);
    assert_true(rs_t_num(s, "P0dotN") == 0.0);
    assert_true(rs_t_num(s, "VdotN") == -1.0);
    assert_true(rs_t_num(s, "t") == 5.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P"), 2.0, 2.0, -5.0, 0.0);
    assert_true(rs_t_true(s, "facing"));
    assert_true(rs_t_num(s, "d2") == 1.0);
    assert_true(rs_t_num(s, "r2") == 4.0);
    assert_true(rs_t_true(s, "inside"));
    assert_true(rs_t_true(s, "hit"));
    assert_string_equal(rs_t_str(s, "reason"), "hit");
    /* The object as resolved in the header. */
    cJSON *obj = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(doc, "objects"), 0);
    assert_string_equal(rs_t_str(obj, "type"), "disc");
    assert_true(rs_t_num(obj, "d") == 5.0);
    cJSON *hit = cJSON_GetObjectItemCaseSensitive(doc, "hit");
    assert_true(rs_t_num(hit, "t") == 5.0);
    cJSON_Delete(doc);
}

static void the_trace_says_why_a_ray_misses(void **state)
{
    (void)state;
    static const char disc[] = "{\"type\": \"disc\", \"center\": [0, 0, -5], \"normal\": [0, 0, 1], \"radius\": 1}";
    /* Past the rim. */
    cJSON *doc = rs_t_trace_camera_ray(disc, rs_v3(0, 3, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "disc.test", 0);
    assert_true(rs_t_num(s, "d2") == 9.0);
    assert_false(rs_t_true(s, "inside"));
    assert_string_equal(rs_t_str(s, "reason"), "outside");
    cJSON_Delete(doc);
    /* Parallel: no t, no P, and the plane's note. */
    doc = rs_t_trace_camera_ray(disc, rs_v3(0, 0, 0), rs_v3(1, 0, 0));
    s = rs_t_nth_step(doc, "disc.test", 0);
    assert_true(rs_t_null(s, "t"));
    assert_true(rs_t_null(s, "P"));
    assert_true(rs_t_null(s, "d2"));
    assert_string_equal(rs_t_str(s, "reason"), "parallel");
    assert_true(rs_t_has_note(s, "plane.parallel"));
    cJSON_Delete(doc);
    /* Behind the eye, seen from its back side. */
    doc = rs_t_trace_camera_ray(disc, rs_v3(0, 0, -3), rs_v3(0, 0, 1));
    s = rs_t_nth_step(doc, "disc.test", 0);
    assert_true(rs_t_num(s, "t") == -2.0);
    assert_false(rs_t_true(s, "facing"));
    assert_true(rs_t_true(s, "inside"));
    assert_false(rs_t_true(s, "hit"));
    assert_string_equal(rs_t_str(s, "reason"), "behind");
    assert_true(rs_t_null(doc, "hit"));
    cJSON_Delete(doc);
    /* On the rim: the note says rounding decides. */
    doc = rs_t_trace_camera_ray(disc, rs_v3(1, 0, 0), rs_v3(0, 0, -1));
    s = rs_t_nth_step(doc, "disc.test", 0);
    assert_true(rs_t_true(s, "hit"));
    assert_true(rs_t_has_note(s, "disc.on_rim"));
    cJSON_Delete(doc);
}

/* ---- accelerators ------------------------------------------------------------------------ */

static const rs_accel_kind kinds[] = {RS_ACCEL_BOUNDS, RS_ACCEL_BVH, RS_ACCEL_GRID, RS_ACCEL_OCTREE, RS_ACCEL_BSP};

static rs_vec3 random_unit(rs_rng *rng)
{
    for (;;) {
        const rs_vec3 v = rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1));
        const double l = rs_length(v);
        if (l > 0.1 && l <= 1.0) return rs_scale(v, 1.0 / l);
    }
}

/* Discs at random places and tilts (every fourth facing along an axis, so that some
 * boxes are flat), and rays aimed at points on them, near their rims and anywhere. */
static void accelerators_find_the_hit_of_brute_force_among_discs(void **state)
{
    (void)state;
    rs_rng rng = {20261221};
    enum { N_DISCS = 60, N_RAYS = 3000 };
    static char json[N_DISCS * 200 + 256];
    int len = snprintf(json, sizeof json, "{" CAM ", \"objects\": [");
    rs_vec3 C[N_DISCS];
    for (int k = 0; k < N_DISCS; k++) {
        C[k] = rs_v3(rs_rng_range(&rng, -10, 10), rs_rng_range(&rng, -10, 10), rs_rng_range(&rng, -10, 10));
        rs_vec3 N = random_unit(&rng);
        if (k % 4 == 0) N = k % 3 == 0 ? rs_v3(0, 0, 1) : k % 3 == 1 ? rs_v3(0, 1, 0) : rs_v3(1, 0, 0);
        len += snprintf(json + len, sizeof json - (size_t)len,
                        "%s{\"type\": \"disc\", \"center\": [%.17g, %.17g, %.17g], \"normal\": [%.17g, %.17g, %.17g], "
                        "\"radius\": %.17g}", k > 0 ? ", " : "", C[k].x, C[k].y, C[k].z, N.x, N.y, N.z,
                        rs_rng_range(&rng, 0.2, 3));
    }
    snprintf(json + len, sizeof json - (size_t)len, "]}");
    rs_scene *scene = rs_t_parse_scene(json);
    rs_error err = {0};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_accel *acc[5];
    for (int a = 0; a < 5; a++) assert_non_null(acc[a] = rs_accel_build(scene, kinds[a], &err));
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    int hits = 0;
    for (int k = 0; k < N_RAYS; k++) {
        const rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -20, 20), rs_rng_range(&rng, -20, 20), rs_rng_range(&rng, -20, 20));
        const rs_vec3 target = k % 2 == 0 ? rs_add(C[k % N_DISCS], rs_scale(random_unit(&rng), rs_rng_range(&rng, 0, 3)))
                                          : rs_v3(rs_rng_range(&rng, -10, 10), rs_rng_range(&rng, -10, 10), 0);
        const rs_ray ray = {P0, rs_normalize(rs_sub(target, P0))};
        rs_hit want;
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        hits += want.prim >= 0;
        for (int a = 0; a < 5; a++) {
            rs_hit got;
            rs_accel_intersect(acc[a], &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            rs_t_assert_same_hit(&got, &want, rs_accel_kind_name(kinds[a]), "discs", &ray, k);
        }
    }
    assert_true(hits > N_RAYS / 10);
    for (int a = 0; a < 5; a++) rs_accel_destroy(acc[a]);
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ray_through_the_inside_hits_where_hand_computed),
        cmocka_unit_test(oblique_ray_hits_at_its_plane_crossing),
        cmocka_unit_test(a_point_on_the_rim_is_on_the_disc),
        cmocka_unit_test(ray_outside_the_rim_misses),
        cmocka_unit_test(ray_parallel_to_the_disc_misses_even_in_its_plane),
        cmocka_unit_test(disc_behind_the_eye_gives_negative_t),
        cmocka_unit_test(back_side_is_hit_and_the_normal_is_the_given_one),
        cmocka_unit_test(bounds_are_the_tight_box),
        cmocka_unit_test(a_disc_loads_with_a_unit_normal_and_its_plane),
        cmocka_unit_test(bad_discs_are_refused_with_their_path),
        cmocka_unit_test(a_misspelt_key_gets_a_suggestion),
        cmocka_unit_test(the_trace_step_holds_the_numbers_the_test_used),
        cmocka_unit_test(the_trace_says_why_a_ray_misses),
        cmocka_unit_test(accelerators_find_the_hit_of_brute_force_among_discs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

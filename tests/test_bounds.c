/* test_bounds.c: bounding volumes (src/accel/bounds.c): the lecture's sorted list and break. */
#include "trace_util.h"

/* On the ray P0 = 0, V = (0, 0, −1):
 *   object 0, sphere O = (0, 0, −10), r = 1: its own bounding sphere, bv_t = 9
 *   object 1, sphere O = (0, 0, −5), r = 1:  bv_t = 4
 *   object 2, sphere O = (5, 0, −5):          missed
 *   object 3, a flat triangle at z = −20:     a box (zero volume beats any sphere), bv_t = 20
 * Sorted by bv_t: 1, 0, 3. Object 1 is searched (min_t becomes 4); then for object 0
 * min_t = 4 < bv_t = 9: break. Object 3 is never searched. */
static const char *scene_json =
    "{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"sphere\", \"center\": [0, 0, -10], \"radius\": 1},"
    "{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1},"
    "{\"type\": \"sphere\", \"center\": [5, 0, -5], \"radius\": 1},"
    "{\"type\": \"triangle\", \"vertices\": [[-1, -1, -20], [1, -1, -20], [0, 1, -20]]}]}";

static void bounds_sorts_the_volumes_hit_and_breaks_when_min_t_is_smaller(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(scene_json, "bounds.json", NULL, &err);
    assert_non_null(scene);
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray(scene, RS_ACCEL_BOUNDS, (rs_ray){{0, 0, 0}, {0, 0, -1}}, &hit);
    assert_int_equal(hit.prim, 1);
    RS_ASSERT_NEAR(hit.t, 4.0, 0.0);
    /* Every volume is tested, in object order. */
    assert_int_equal(rs_t_count(doc, "bounds.test"), 4);
    const double want_bv_t[4] = {9, 4, NAN, 20};
    const char *volumes[4] = {"sphere", "sphere", "sphere", "box"};
    for (int k = 0; k < 4; k++) {
        cJSON *s = rs_t_nth_step(doc, "bounds.test", k);
        RS_ASSERT_NEAR(rs_t_num(s, "object"), k, 0.0);
        assert_string_equal(rs_t_str(s, "volume"), volumes[k]);
        if (isnan(want_bv_t[k])) {
            assert_false(rs_t_true(s, "hit"));
        } else {
            assert_true(rs_t_true(s, "hit"));
            RS_ASSERT_NEAR(rs_t_num(s, "bv_t"), want_bv_t[k], 1e-6);
        }
    }
    /* The sorted order. */
    cJSON *sorted = rs_t_nth_step(doc, "bounds.sort", 0);
    cJSON *order = cJSON_GetObjectItemCaseSensitive(sorted, "order");
    assert_int_equal(cJSON_GetArraySize(order), 3);
    assert_int_equal(cJSON_GetArrayItem(order, 0)->valueint, 1);
    assert_int_equal(cJSON_GetArrayItem(order, 1)->valueint, 0);
    assert_int_equal(cJSON_GetArrayItem(order, 2)->valueint, 3);
    /* Search object 1, then break at object 0. */
    assert_int_equal(rs_t_count(doc, "bounds.visit"), 2);
    cJSON *v0 = rs_t_nth_step(doc, "bounds.visit", 0), *v1 = rs_t_nth_step(doc, "bounds.visit", 1);
    RS_ASSERT_NEAR(rs_t_num(v0, "object"), 1, 0.0);
    assert_string_equal(rs_t_str(v0, "decision"), "search");
    assert_string_equal(rs_t_str(v0, "min_t"), "inf");
    RS_ASSERT_NEAR(rs_t_num(v1, "object"), 0, 0.0);
    assert_string_equal(rs_t_str(v1, "decision"), "break");
    RS_ASSERT_NEAR(rs_t_num(v1, "min_t"), 4.0, 0.0);
    /* The sphere test of object 1 nests inside its visit; only one primitive was tested. */
    assert_int_equal(rs_t_count(doc, "sphere.algebraic"), 1);
    cJSON *test = rs_t_nth_step(doc, "sphere.algebraic", 0);
    RS_ASSERT_NEAR(rs_t_num(test, "parent"), rs_t_num(v0, "id"), 0.0);
    assert_int_equal(rs_t_count(doc, "triangle.edges"), 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bounds_sorts_the_volumes_hit_and_breaks_when_min_t_is_smaller),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

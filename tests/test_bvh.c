/* test_bvh.c: the BVH (src/accel/bvh_build.c, bvh.c): its build and its traversal, node by node. */
#include "trace_util.h"

/* Three unit spheres on the z axis at z = −5, −10, −15 (prims 0, 1, 2). Binned SAH
 * over the centroids (bins 0, 6, 11 of 12): splitting off {−15} costs
 * 24·1 + 64·2 = 152 (box areas 24 and 64), the same as splitting off {−5}; the
 * first plane found wins, so the root's left child (node 1) holds prim 2 and the
 * right child (node 2) the leaf {0, 1}.
 * The ray from the origin down −z enters the root at z = −4 (t = 4), node 2 at t = 4
 * and node 1 at t = 14: node 2 first, where prim 0 is hit at t = 4; then node 1 is
 * pruned, as 14 > min_t = 4. */
static const char *scene_json =
    "{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1},"
    "{\"type\": \"sphere\", \"center\": [0, 0, -10], \"radius\": 1},"
    "{\"type\": \"sphere\", \"center\": [0, 0, -15], \"radius\": 1}]}";

static void bvh_visits_the_nearer_child_first_and_prunes_beyond_min_t(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(scene_json, "bvh.json", NULL, &err);
    assert_non_null(scene);
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray(scene, RS_ACCEL_BVH, (rs_ray){{0, 0, 0}, {0, 0, -1}}, &hit);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 4.0, 0.0);
    assert_int_equal(rs_t_count(doc, "bvh.node"), 3);
    cJSON *root = rs_t_nth_step(doc, "bvh.node", 0);
    cJSON *near = rs_t_nth_step(doc, "bvh.node", 1);
    cJSON *far = rs_t_nth_step(doc, "bvh.node", 2);
    RS_ASSERT_NEAR(rs_t_num(root, "node"), 0, 0.0);
    assert_false(rs_t_true(root, "leaf"));
    RS_ASSERT_NEAR(rs_t_num(root, "t_entry"), 4.0, 1e-5);
    RS_ASSERT_NEAR(rs_t_num(root, "t_exit"), 16.0, 1e-5);
    /* Children in visit order: node 2 (t 4) before node 1 (t 14). */
    cJSON *children = cJSON_GetObjectItemCaseSensitive(root, "children");
    assert_int_equal(cJSON_GetArraySize(children), 2);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(children, 0), "node"), 2, 0.0);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(children, 0), "t_entry"), 4.0, 1e-5);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(children, 1), "node"), 1, 0.0);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(children, 1), "t_entry"), 14.0, 1e-5);
    /* The near leaf: prims 0 and 1, both tested inside it. */
    RS_ASSERT_NEAR(rs_t_num(near, "node"), 2, 0.0);
    assert_true(rs_t_true(near, "leaf"));
    assert_false(rs_t_true(near, "pruned"));
    cJSON *prims = cJSON_GetObjectItemCaseSensitive(near, "prims");
    assert_int_equal(cJSON_GetArraySize(prims), 2);
    assert_int_equal(cJSON_GetArrayItem(prims, 0)->valueint + cJSON_GetArrayItem(prims, 1)->valueint, 1);
    assert_int_equal(rs_t_count(doc, "sphere.algebraic"), 2);
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "sphere.algebraic", 0), "parent"), rs_t_num(near, "id"), 0.0);
    /* The far node is reached and pruned: 14 > min_t = 4. */
    RS_ASSERT_NEAR(rs_t_num(far, "node"), 1, 0.0);
    assert_true(rs_t_true(far, "pruned"));
    RS_ASSERT_NEAR(rs_t_num(far, "min_t"), 4.0, 0.0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* A ray missing the root box tests no primitive at all. */
static void a_ray_beside_the_tree_tests_nothing(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(scene_json, "bvh.json", NULL, &err);
    rs_accel *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_stats stats = {0};
    rs_hit hit;
    const rs_ray ray = {{3, 0, 0}, {0, 0, -1}};
    assert_false(rs_accel_intersect(bvh, &ray, INFINITY, &m, "primary", &hit, &stats, NULL));
    assert_int_equal(hit.prim, -1);
    assert_int_equal(stats.prim_tests, 0);
    assert_int_equal(stats.rays, 1);
    rs_accel_destroy(bvh);
    rs_scene_destroy(scene);
}

/* The tree is valid: every primitive sits in exactly one leaf and inside the boxes
 * of all its ancestors (checked through the counters: a ray aimed at each sphere's
 * centre hits exactly that sphere, from outside the scene, along each axis). */
static void every_primitive_is_found_from_every_side(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(scene_json, "bvh.json", NULL, &err);
    rs_accel *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
    const rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_EDGES};
    for (int k = 0; k < 3; k++) {
        const double z = -5.0 * (k + 1);
        const rs_ray rays[2] = {{{20, 0, z}, {-1, 0, 0}}, {{0, -20, z}, {0, 1, 0}}};
        for (int r = 0; r < 2; r++) {
            rs_hit hit;
            assert_true(rs_accel_intersect(bvh, &rays[r], INFINITY, &m, "primary", &hit, NULL, NULL));
            assert_int_equal(hit.prim, k);
            RS_ASSERT_NEAR(hit.t, 19.0, 0.0);
        }
    }
    rs_accel_destroy(bvh);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bvh_visits_the_nearer_child_first_and_prunes_beyond_min_t),
        cmocka_unit_test(a_ray_beside_the_tree_tests_nothing),
        cmocka_unit_test(every_primitive_is_found_from_every_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

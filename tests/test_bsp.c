/* test_bsp.c: the BSP tree (src/accel/bsp_build.c, bsp.c): the lecture's RayTreeIntersect, node by
 * node (dist and its bounds, near_child, far_child, the near/far/both decision,
 * [min, max]); the auto-partition by the scene's own planes; the mailbox; exactness
 * against brute force with planes through vertices, rays in, on and across split
 * planes, ±0 directions, a dist that underflows, every scale, both triangle methods,
 * finite t_max, and a root built on two threads. */
#define TRACE_DUMP_NAME "test_bsp"
#include "accel_util.h"

#include <stdio.h>
#include "../src/accel/accel_int.h"

/* ---- RayTreeIntersect by hand ------------------------------------------------------- */

/* Two unit spheres on the z axis: prim 0 at z = −5 (bounds z ∈ [−6, −4]), prim 1 at
 * z = −10 (z ∈ [−11, −9]). The root cell is their box, 2×2×7, area A = 64. The exact
 * SAH scores the planes between consecutive bounds, a plane costing
 * 1 + A_L/A·leaf(n_L) + A_R/A·leaf(n_R) with leaf(n) = 4 + 8n (bsp_build.c); on z, in the gap
 * (−9, −6) each side holds one sphere, the cost is flat and the plane goes halfway:
 *   z = −7.5: 1 + 36/64·12 + 36/64·12 = 14.5   ← the best, below the leaf's 4 + 8·2 = 20
 * (the gaps (−11, −9) and (−6, −4), and those on x and y, leave every sphere on one side
 * and some also on the other: no plane). So the root (node 0) is the plane
 * N = (0, 0, 1), d = 7.5; node 1 (negative side, z < −7.5) holds prim 1, node 2
 * (positive side) prim 0. Bounds are padded by ~1e-8, hence the tolerances. */
static const char *two_spheres =
    "{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1},"
    "{\"type\": \"sphere\", \"center\": [0, 0, -10], \"radius\": 1}]}";

#define EPS 1e-6

static cJSON *trace(const char *json, rs_ray ray, rs_hit *hit, rs_scene **scene_out)
{
    rs_scene *scene = rs_t_parse_scene(json);
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_BSP, NULL, ray, hit);
    *scene_out = scene;
    return doc;
}

/* From the origin down −z: the root interval is [4, 11] (z = −4 to z = −11).
 * P0·N + d = 7.5 > 0: the origin is on the positive side, near_child = 2,
 * far_child = 1; dist = −7.5 / (V·N = −1) = 7.5 lies in [4, 11]: both, near first
 * on [4, 7.5]. Prim 0 is hit at t = 4 < 7.5, inside that cell; the far side, entered
 * at 7.5 > min_t = 4, is pruned. */
static void ray_tree_intersect_visits_near_then_prunes_far_beyond_min_t(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_spheres, (rs_ray){{0, 0, 0}, {0, 0, -1}}, &hit, &scene);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 4.0, 0.0);
    assert_int_equal(rs_t_count(doc, "bsp.node"), 3);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0), *near = rs_t_nth_step(doc, "bsp.node", 1),
          *far = rs_t_nth_step(doc, "bsp.node", 2);
    RS_ASSERT_NEAR(rs_t_num(root, "node"), 0, 0);
    assert_false(rs_t_true(root, "leaf"));
    RS_ASSERT_NEAR(rs_t_at(root, "N", 2), 1.0, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "d"), 7.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "min"), 4.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "max"), 11.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "P0dotN_plus_d"), 7.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "VdotN"), -1.0, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "dist"), 7.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "near_child"), 2, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "far_child"), 1, 0);
    assert_string_equal(rs_t_str(root, "near_side"), "positive");
    assert_string_equal(rs_t_str(root, "decision"), "both");
    /* The near leaf, [min, max] = [4, dist]: prim 0, hit inside it. */
    RS_ASSERT_NEAR(rs_t_num(near, "node"), 2, 0);
    assert_true(rs_t_true(near, "leaf"));
    RS_ASSERT_NEAR(rs_t_num(near, "min"), 4.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(near, "max"), 7.5, EPS);
    assert_int_equal(rs_t_len(near, "prims"), 1);
    RS_ASSERT_NEAR(rs_t_at(near, "prims", 0), 0, 0);
    RS_ASSERT_NEAR(rs_t_num(near, "closest"), 0, 0);
    RS_ASSERT_NEAR(rs_t_num(near, "min_t"), 4.0, 0);
    assert_true(rs_t_true(near, "hit_in_cell"));
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "sphere.algebraic", 0), "parent"), rs_t_num(near, "id"), 0);
    /* The far side [7.5, 11], pruned. */
    RS_ASSERT_NEAR(rs_t_num(far, "node"), 1, 0);
    assert_true(rs_t_true(far, "pruned"));
    RS_ASSERT_NEAR(rs_t_num(far, "min"), 7.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(far, "max"), 11.0, EPS);
    assert_int_equal(rs_t_count(doc, "sphere.algebraic"), 1);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* From (0, 0, −8) up +z, inside the root: [min, max] = [0, 4] (to z = −4).
 * P0·N + d = −0.5: near_child = 1 (negative), far_child = 2; dist = 0.5 / 1 = 0.5
 * in [0, 4]: both. The near leaf [0, 0.5] holds prim 1, which the ray (going away
 * from it) misses; the far leaf [0.5, 4] holds prim 0, hit at z = −6, t = 2. */
static void ray_tree_intersect_goes_on_to_the_far_side_when_the_near_one_is_empty_of_hits(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_spheres, (rs_ray){{0, 0, -8}, {0, 0, 1}}, &hit, &scene);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 2.0, 1e-12);
    assert_int_equal(rs_t_count(doc, "bsp.node"), 3);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0), *near = rs_t_nth_step(doc, "bsp.node", 1),
          *far = rs_t_nth_step(doc, "bsp.node", 2);
    RS_ASSERT_NEAR(rs_t_num(root, "P0dotN_plus_d"), -0.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "dist"), 0.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "min"), 0.0, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "max"), 4.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "near_child"), 1, 0);
    assert_string_equal(rs_t_str(root, "near_side"), "negative");
    assert_string_equal(rs_t_str(root, "decision"), "both");
    RS_ASSERT_NEAR(rs_t_num(near, "node"), 1, 0);
    RS_ASSERT_NEAR(rs_t_num(near, "max"), 0.5, EPS);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(near, "closest")));
    assert_false(rs_t_true(near, "hit_in_cell"));
    RS_ASSERT_NEAR(rs_t_num(far, "node"), 2, 0);
    assert_false(rs_t_true(far, "pruned"));
    RS_ASSERT_NEAR(rs_t_num(far, "min"), 0.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(far, "max"), 4.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(far, "closest"), 0, 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* From (0, 0, −5), inside prim 0, along +x: parallel to the plane, V·N = 0 and
 * dist = −2.5 / 0 = −∞: the near side only (node 2), where the sphere is left at
 * t = 1. */
static void a_ray_parallel_to_the_plane_stays_on_the_near_side(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_spheres, (rs_ray){{0, 0, -5}, {1, 0, 0}}, &hit, &scene);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 1.0, 1e-12);
    assert_int_equal(rs_t_count(doc, "bsp.node"), 2);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(root, "dist")->valuestring, "-inf");
    assert_string_equal(rs_t_str(root, "decision"), "near");
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "bsp.node", 1), "node"), 2, 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* From (0, 5, −5), above the box on the positive side, with V = (0, −1, −1): the ray
 * crosses the plane z = −7.5 at dist = 2.5 but enters the root only at y = 1, t = 4
 * (z = −9): dist < min, the far side only (node 1), where prim 1 is hit at
 * t = 5 − √½ (|(0, 5 − t, 5 − t)| = 1). */
static void a_plane_crossed_before_the_cell_sends_the_ray_to_the_far_side_only(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_spheres, (rs_ray){{0, 5, -5}, {0, -1, -1}}, &hit, &scene);
    assert_int_equal(hit.prim, 1);
    RS_ASSERT_NEAR(hit.t, 5.0 - sqrt(0.5), 1e-12);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0);
    RS_ASSERT_NEAR(rs_t_num(root, "dist"), 2.5, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "min"), 4.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(root, "near_child"), 2, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "far_child"), 1, 0);
    assert_string_equal(rs_t_str(root, "decision"), "far");
    cJSON *leaf = rs_t_nth_step(doc, "bsp.node", 1);
    RS_ASSERT_NEAR(rs_t_num(leaf, "node"), 1, 0);
    RS_ASSERT_NEAR(rs_t_num(leaf, "min"), 4.0, EPS);
    assert_int_equal(rs_t_count(doc, "bsp.node"), 2);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* The ray of the first test again. The root's dist = −(P0·N + d)·(1/V·N) is 7.5 up to
 * the padding, and the decision takes it as the interval [dist_lo, dist_hi] =
 * dist·[1 − 2^-50, 1 + 2^-50], wider than the rounding of its three operations (bsp.c,
 * fact 2): the near side is searched on [min, dist_hi], the far side waits on
 * [dist_lo, max], so that each holds the exact interval of its cell. */
static void the_sides_share_the_bounds_of_dist_not_dist_itself(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_spheres, (rs_ray){{0, 0, 0}, {0, 0, -1}}, &hit, &scene);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0), *near = rs_t_nth_step(doc, "bsp.node", 1),
          *far = rs_t_nth_step(doc, "bsp.node", 2);
    const double dist = rs_t_num(root, "dist");
    RS_ASSERT_NEAR(dist, 7.5, EPS);
    assert_true(rs_t_num(root, "dist_lo") == dist * (1.0 - 0x1p-50));
    assert_true(rs_t_num(root, "dist_hi") == dist * (1.0 + 0x1p-50));
    assert_true(rs_t_num(near, "max") == rs_t_num(root, "dist_hi"));
    assert_true(rs_t_num(far, "min") == rs_t_num(root, "dist_lo"));
    assert_true(rs_t_num(root, "dist_lo") < dist && dist < rs_t_num(root, "dist_hi"));
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* Two boxes, x ∈ [−2, −1] (prim 0) and x ∈ [1, 2] (prim 1), y, z ∈ [−1, 1]. Their
 * padded bounds are symmetric, so the exact SAH's plane, halfway across the flat gap
 * (one primitive on each side), is x = 0 exactly: N = (1, 0, 0), d = 0. */
static const char *two_boxes =
    "{\"camera\": {\"eye\": [0, 0, 10], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"box\", \"min\": [-2, -1, -1], \"max\": [-1, 1, 1]},"
    "{\"type\": \"box\", \"min\": [1, -1, -1], \"max\": [2, 1, 1]}]}";

/* Pinned: from x = −2^-1074, the smallest double left of the plane, along +x with
 * V.x = 4: P0·N + d = −2^-1074 and dist = 2^-1074 · 1/4 underflows to +0. The plane
 * is ahead all the same (+0, and the origin off the plane), so the ray goes to the far
 * side, where prim 1 is hit at t = 0.25; taken as "behind", the near side alone would
 * have missed it. */
static void a_dist_that_underflows_to_zero_still_sends_the_ray_to_the_far_side(void **state)
{
    (void)state;
    rs_scene *scene;
    rs_hit hit;
    cJSON *doc = trace(two_boxes, (rs_ray){{-0x1p-1074, 0.25, 0.25}, {4, 0, 0}}, &hit, &scene);
    assert_int_equal(hit.prim, 1);
    RS_ASSERT_NEAR(hit.t, 0.25, 0);
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0);
    RS_ASSERT_NEAR(rs_t_at(root, "N", 0), 1, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "d"), 0, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "P0dotN_plus_d"), -0x1p-1074, 0);
    RS_ASSERT_NEAR(rs_t_num(root, "dist"), 0, 0);
    assert_string_equal(rs_t_str(root, "near_side"), "negative");
    assert_string_equal(rs_t_str(root, "decision"), "far");
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* From on the plane x = 0, P0·N + d = 0: the near side is the one the ray heads into,
 * alone (every t > 0 lies in it). Along +x, prim 1 at t = 1; along −x, prim 0 at
 * t = 1; lying in the plane (V.x = −0), on the positive side, hitting nothing, as brute
 * force. */
static void from_on_the_plane_the_ray_searches_the_side_it_heads_into(void **state)
{
    (void)state;
    const rs_ray rays[3] = {{{0, 0.25, 0.25}, {1, 0, 0}}, {{0, 0.25, 0.25}, {-1, 0, 0}}, {{0, 0.25, 0.25}, {-0.0, 1, 0}}};
    const int prim[3] = {1, 0, -1};
    const char *side[3] = {"positive", "negative", "positive"};
    for (int r = 0; r < 3; r++) {
        rs_scene *scene;
        rs_hit hit;
        cJSON *doc = trace(two_boxes, rays[r], &hit, &scene);
        assert_int_equal(hit.prim, prim[r]);
        if (prim[r] >= 0) RS_ASSERT_NEAR(hit.t, 1.0, 0);
        cJSON *root = rs_t_nth_step(doc, "bsp.node", 0);
        RS_ASSERT_NEAR(rs_t_num(root, "P0dotN_plus_d"), 0, 0);
        assert_string_equal(rs_t_str(root, "near_side"), side[r]);
        assert_string_equal(rs_t_str(root, "decision"), "near");
        cJSON_Delete(doc);
        rs_scene_destroy(scene);
    }
}

/* Lecture, point location: at each node the sign of P·N + d picks the side. For
 * P = (0, 0, −5): −5 + 7.5 = 2.5 > 0, the positive child, node 2, a leaf holding
 * prim 0. On the plane, P = (0, 0, −7.5): 0, both cells hold it, the negative one
 * (node 1) is taken. Outside the root: not inside. */
static void locate_descends_by_the_side_of_each_plane(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(two_spheres);
    rs_error err = {0};
    rs_accel *bsp = rs_accel_build(scene, RS_ACCEL_BSP, &err);
    rs_trace *tr = rs_trace_create(100);
    rs_step *cell = rs_step_obj(rs_trace_footer(tr), "cell");
    assert_int_equal(rs_accel_locate(bsp, rs_v3(0, 0, -5), cell, tr, &err), 2);
    assert_int_equal(rs_accel_locate(bsp, rs_v3(0, 0, -7.5), NULL, tr, &err), 1);
    assert_int_equal(rs_accel_locate(bsp, rs_v3(0, 0, 3), NULL, tr, &err), -1);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    assert_int_equal(rs_t_count(doc, "bsp.locate"), 4);
    cJSON *root = rs_t_nth_step(doc, "bsp.locate", 0), *leaf = rs_t_nth_step(doc, "bsp.locate", 1);
    RS_ASSERT_NEAR(rs_t_num(root, "PdotN_plus_d"), 2.5, EPS);
    assert_string_equal(rs_t_str(root, "side"), "positive");
    RS_ASSERT_NEAR(rs_t_num(root, "child"), 2, 0);
    assert_true(rs_t_true(leaf, "leaf"));
    RS_ASSERT_NEAR(rs_t_at(leaf, "prims", 0), 0, 0);
    cJSON *on = rs_t_nth_step(doc, "bsp.locate", 2);
    RS_ASSERT_NEAR(rs_t_num(on, "PdotN_plus_d"), 0.0, EPS);
    RS_ASSERT_NEAR(rs_t_num(on, "child"), 1, 0);
    cJSON *result = cJSON_GetObjectItemCaseSensitive(doc, "cell");
    assert_true(rs_t_true(result, "inside"));
    RS_ASSERT_NEAR(rs_t_num(result, "node"), 2, 0);
    cJSON_Delete(doc);
    rs_trace_destroy(tr);
    /* Structures without cells cannot locate. */
    rs_accel *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
    assert_int_equal(rs_accel_locate(bvh, rs_v3(0, 0, -5), NULL, NULL, &err), -2);
    assert_int_equal(err.status, 2);
    rs_accel_destroy(bvh);
    rs_accel_destroy(bsp);
    rs_scene_destroy(scene);
}

/* ---- auto-partition ------------------------------------------------------------------ */

/* Four squares, walls of a 2D "room" seen from above, and a triangle in the middle.
 * The auto-partition splits by the polygons' own planes: the root's plane is that
 * of a polygon of the scene. */
static const char *room =
    "{\"camera\": {\"eye\": [0, 0, 10], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"polygon\", \"vertices\": [[-2, -2, -1], [2, -2, -1], [2, -2, 1], [-2, -2, 1]]},"
    "{\"type\": \"polygon\", \"vertices\": [[2, -2, -1], [2, 2, -1], [2, 2, 1], [2, -2, 1]]},"
    "{\"type\": \"polygon\", \"vertices\": [[2, 2, -1], [-2, 2, -1], [-2, 2, 1], [2, 2, 1]]},"
    "{\"type\": \"polygon\", \"vertices\": [[-2, 2, -1], [-2, -2, -1], [-2, -2, 1], [-2, 2, 1]]},"
    "{\"type\": \"triangle\", \"vertices\": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]]},"
    "{\"type\": \"triangle\", \"vertices\": [[-1, 1, 0.5], [1, 1, 0.5], [0, 1.5, 0.5]]},"
    "{\"type\": \"polygon\", \"vertices\": [[-1.5, -1.5, -0.5], [1.5, -1.5, -0.5], [1.5, 1.5, -0.5], [-1.5, 1.5, -0.5]]}]}";

static void auto_partition_splits_by_the_scenes_own_planes(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(room);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AUTO, 0, 0, 0};
    rs_hit hit;
    /* Straight down through the middle: the triangle at z = 0 first (t = 10). */
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_BSP, &opt, (rs_ray){{0, 0, 10}, {0, 0, -1}}, &hit);
    assert_int_equal(hit.prim, 4);
    RS_ASSERT_NEAR(hit.t, 10.0, 1e-12);
    cJSON *info = cJSON_GetObjectItemCaseSensitive(doc, "accel_info");
    assert_string_equal(rs_t_str(info, "planes"), "auto");
    assert_true(rs_t_num(info, "primitive_planes") >= 1);
    /* The root's plane is one of the primitives' planes: |N·N_k| = 1 and d = d_k. */
    cJSON *root = rs_t_nth_step(doc, "bsp.node", 0);
    assert_false(rs_t_true(root, "leaf"));
    const rs_vec3 N = rs_v3(rs_t_at(root, "N", 0), rs_t_at(root, "N", 1), rs_t_at(root, "N", 2));
    const double d = rs_t_num(root, "d");
    bool found = false;
    for (int k = 0; k < scene->n_prims; k++) {
        const rs_shape *s = rs_scene_shape(scene, k);
        const rs_vec3 Nk = s != NULL ? s->u.polygon.N : scene->tris[rs_prim_index(scene->prims[k])].N;
        const double dk = s != NULL ? s->u.polygon.d : scene->tris[rs_prim_index(scene->prims[k])].d;
        found = found || (rs_dot(N, Nk) == 1.0 && d == dk);
    }
    assert_true(found);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* ---- exactness against brute force ----------------------------------------------------- */

/* Every ray both ways: bsp against list, and every eighth again with a finite t_max
 * (a shadow ray's query). */
static int compare_ray(const rs_accel *list, const rs_accel *bsp, const rs_methods *m, const rs_ray *ray, int k,
                       double t_max, const char *what)
{
    rs_hit want, got;
    rs_accel_intersect(list, ray, INFINITY, m, "primary", &want, NULL, NULL);
    rs_accel_intersect(bsp, ray, INFINITY, m, "primary", &got, NULL, NULL);
    rs_t_assert_same_hit(&got, &want, "bsp", what, ray, k);
    if (k % 8 == 0) {
        rs_hit want_s, got_s;
        rs_accel_intersect(list, ray, t_max, m, "shadow", &want_s, NULL, NULL);
        rs_accel_intersect(bsp, ray, t_max, m, "shadow", &got_s, NULL, NULL);
        rs_t_assert_same_hit(&got_s, &want_s, "bsp", what, ray, k);
    }
    return want.prim >= 0;
}

static void compare_with(const rs_scene *scene, rs_bsp_planes planes, rs_methods m, rs_rng *rng, int n_rays,
                         const rs_vec3 *aim, int n_aim);

static void compare(const rs_scene *scene, rs_bsp_planes planes, rs_rng *rng, int n_rays, const rs_vec3 *aim, int n_aim)
{
    compare_with(scene, planes, (rs_methods){RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC}, rng, n_rays, aim, n_aim);
}

static void compare_with(const rs_scene *scene, rs_bsp_planes planes, rs_methods m, rs_rng *rng, int n_rays,
                         const rs_vec3 *aim, int n_aim)
{
    rs_error err = {0};
    const rs_accel_options opt = {{0, 0, 0}, planes, 0, 0, 0};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_accel *bsp = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err);
    assert_non_null(bsp);
    int hits = 0;
    for (int k = 0; k < n_rays; k++) {
        rs_ray ray;
        const rs_vec3 target = aim[(int)(rs_rng_uniform(rng) * n_aim)];
        const double z0 = rs_rng_uniform(rng) < 0.5 ? -0.0 : 0.0;
        switch (k % 4) {
        case 0:   /* from far away through a vertex */
            ray.P0 = rs_v3(rs_rng_range(rng, -9, 9), rs_rng_range(rng, -9, 9), rs_rng_range(rng, -9, 9));
            ray.V = rs_normalize(rs_sub(target, ray.P0));
            break;
        case 1:   /* axis-aligned through a vertex, with ±0 components */
            ray.P0 = target;
            ray.V = rs_v3(z0, -z0, 1.0);
            if (k % 3 == 0) ray.V = rs_v3(1.0, z0, -z0);
            if (k % 3 == 1) ray.V = rs_v3(z0, -1.0, z0);
            ray.P0 = rs_sub(ray.P0, rs_scale(ray.V, 9.0));
            break;
        case 2:   /* from a vertex to another; with the edge method, to a point off them */
            ray.P0 = target;
            ray.V = rs_sub(aim[(int)(rs_rng_uniform(rng) * n_aim)], target);
            /* From a vertex along the line of an edge, the lecture's edge test sees that
             * edge's plane degenerate (V1 × V2 = 0) and may accept a t whose point lies
             * outside the triangle, outside every box: brute force's own artefact, which
             * no spatial structure repeats (see test_accel.c, grid_ray). */
            if (m.triangle == RS_TRIANGLE_EDGES)
                ray.V = rs_sub(rs_v3(rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3)), target);
            if (rs_length(ray.V) == 0.0) ray.V = rs_v3(0, 0, -1);
            break;
        default:  /* from anywhere inside, anywhere */
            ray.P0 = rs_v3(rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3));
            ray.V = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
            break;
        }
        hits += compare_ray(list, bsp, &m, &ray, k, rs_rng_range(rng, 0.5, 10), planes == RS_BSP_AUTO ? "auto" : "axis");
    }
    assert_true(hits > n_rays / 5);
    rs_accel_destroy(bsp);
    rs_accel_destroy(list);
}

/* Every vertex of the scene's triangles and polygons, to aim at. */
static int vertices_of(const rs_scene *scene, rs_vec3 *out, int cap)
{
    int n = 0;
    for (int k = 0; k < scene->n_vertices && n < cap; k++) out[n++] = scene->vertices[k];
    for (int k = 0; k < scene->n_poly_vertices && n < cap; k++) out[n++] = scene->poly_vertices[k];
    return n;
}

/* Auto planes pass through every vertex of their polygon and through vertices shared
 * with its neighbours; kd planes halfway between bounds fall on vertices when two
 * primitives share one. Rays through those vertices, in those planes, must find the
 * hit of brute force. */
static void planes_through_vertices_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(room);
    rs_vec3 aim[256];
    const int n = vertices_of(scene, aim, 256);
    rs_rng rng = {77};
    compare(scene, RS_BSP_AUTO, &rng, 20000, aim, n);
    compare(scene, RS_BSP_AXIS, &rng, 20000, aim, n);
    rs_scene_destroy(scene);
}

/* A strip of triangles sharing edges on the lattice (a staircase) and cubes touching
 * face to face: kd planes land on the shared faces and vertices. */
static void a_lattice_of_shared_faces_finds_the_hit_of_brute_force(void **state)
{
    (void)state;
    char json[16384];
    int len = snprintf(json, sizeof json, "{\"camera\": {\"eye\": [0, 0, 10], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": [");
    const char *sep = "";
    for (int i = -2; i < 2; i++) {
        for (int j = -2; j < 2; j++) {
            const int z = (i + j) % 2;
            len += snprintf(json + len, sizeof json - (size_t)len,
                            "%s{\"type\": \"triangle\", \"vertices\": [[%d, %d, %d], [%d, %d, %d], [%d, %d, %d]]}"
                            ",{\"type\": \"triangle\", \"vertices\": [[%d, %d, %d], [%d, %d, %d], [%d, %d, %d]]}",
                            sep, i, j, z, i + 1, j, z, i + 1, j + 1, z, i, j, z, i + 1, j + 1, z, i, j + 1, z);
            sep = ",";
        }
    }
    for (int k = -2; k < 2; k++)
        len += snprintf(json + len, sizeof json - (size_t)len, ",{\"type\": \"box\", \"min\": [%d, -3, -2], \"max\": [%d, -2, -1]}", k, k + 1);
    snprintf(json + len, sizeof json - (size_t)len, ",{\"type\": \"plane\", \"normal\": [0, 0, 1], \"d\": 3}]}");
    rs_scene *scene = rs_t_parse_scene(json);
    rs_vec3 aim[512];
    int n = vertices_of(scene, aim, 500);
    for (int k = -2; k <= 2; k++) aim[n++] = rs_v3(k, -2, -1);
    rs_rng rng = {78};
    compare(scene, RS_BSP_AXIS, &rng, 30000, aim, n);
    compare(scene, RS_BSP_AUTO, &rng, 30000, aim, n);
    rs_scene_destroy(scene);
}

/* The lesson scenes with polygons and a mesh, through the auto-partition (the axis
 * builder is in test_accel.c's table). */
static void auto_partition_matches_brute_force_on_the_lesson_scenes(void **state)
{
    (void)state;
    const char *scenes[] = {"lessons/12-polygons/scene.json", "lessons/13-triangle-mesh/scene.json",
                            "lessons/08-closest-hit/scene.json"};
    for (int s = 0; s < 3; s++) {
        rs_error err = {0};
        rs_scene *scene = rs_scene_load(scenes[s], NULL, &err);
        if (scene == NULL) fail_msg("%s: %s", scenes[s], err.msg);
        rs_vec3 *aim = malloc(20000 * sizeof *aim);
        int n = vertices_of(scene, aim, 20000);
        if (n == 0) aim[n++] = rs_v3(0, 0, 0);
        rs_rng rng = {79 + (uint64_t)s};
        compare(scene, RS_BSP_AUTO, &rng, 8000, aim, n);
        free(aim);
        rs_scene_destroy(scene);
    }
}

/* The planes (N, d) of the interior nodes met on the way down to random points of the
 * box [lo, hi] (rs_accel_locate, one bsp.locate step per node), at most cap. */
static int tree_planes(const rs_accel *bsp, rs_vec3 lo, rs_vec3 hi, rs_rng *rng, rs_vec3 *N, double *d, int cap)
{
    rs_trace *tr = rs_trace_create(200000);
    rs_error err = {0};
    for (int k = 0; k < 64; k++) {
        const rs_vec3 P = rs_v3(rs_rng_range(rng, lo.x, hi.x), rs_rng_range(rng, lo.y, hi.y), rs_rng_range(rng, lo.z, hi.z));
        rs_accel_locate(bsp, P, NULL, tr, &err);
    }
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    rs_trace_destroy(tr);
    int n = 0;
    const int steps = rs_t_count(doc, "bsp.locate");
    for (int k = 0; k < steps && n < cap; k++) {
        cJSON *s = rs_t_nth_step(doc, "bsp.locate", k);
        if (cJSON_GetObjectItemCaseSensitive(s, "N") == NULL) continue;
        N[n] = rs_t_vec(s, "N");
        d[n] = rs_t_num(s, "d");
        bool seen = false;
        for (int q = 0; q < n && !seen; q++) seen = rs_dot(N[q], N[n]) == 1.0 && d[q] == d[n];
        n += !seen;
    }
    cJSON_Delete(doc);
    return n;
}

/* Rays in the tree's own planes: lying in one (its coordinate exactly the split, its
 * direction ±0 across it; for a general plane, projected onto it), starting on one and
 * crossing it, or aimed through a point of it at a vertex. Axis planes with the edge
 * method, whose four-at-a-time float test (tri4.h) the leaves take; general planes
 * (auto) are triangles' own planes, and a ray lying in a triangle's plane makes the
 * lecture's edge test accept points outside it (every edge plane degenerate), so they
 * take the barycentric test. Each finds brute force's hit, bit for bit, t and weights,
 * also with a finite t_max. */
static void rays_in_and_on_the_split_planes_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    char *json = rs_t_wavy_scene(24, 1.0, NULL, true);
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    rs_error err = {0};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    for (int planes = 0; planes < 2; planes++) {
        const rs_methods m = {RS_SPHERE_ALGEBRAIC, planes ? RS_TRIANGLE_BARYCENTRIC : RS_TRIANGLE_EDGES};
        const rs_accel_options opt = {{0, 0, 0}, planes ? RS_BSP_AUTO : RS_BSP_AXIS, 0, 0, 0};
        rs_accel *bsp = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err);
        assert_non_null(bsp);
        rs_rng rng = {500 + (uint64_t)planes};
        rs_vec3 N[256];
        double d[256];
        const int n = tree_planes(bsp, rs_v3(-1, -1, -0.6), rs_v3(1, 1, 0.6), &rng, N, d, 256);
        assert_true(n >= 8);
        int hits = 0;
        for (int k = 0; k < 24000; k++) {
            const int p = (int)(rs_rng_uniform(&rng) * n);
            const int axis = N[p].x == 1.0 ? 0 : N[p].y == 1.0 ? 1 : N[p].z == 1.0 ? 2 : -1;
            const rs_vec3 T = scene->vertices[(int)(rs_rng_uniform(&rng) * scene->n_vertices)];
            rs_vec3 Q = rs_v3(rs_rng_range(&rng, -1.2, 1.2), rs_rng_range(&rng, -1.2, 1.2), rs_rng_range(&rng, -0.8, 0.8));
            rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
            /* Q onto the plane: for an axis plane exactly (Q[axis] = −d). */
            if (axis == 0) Q.x = -d[p];
            else if (axis == 1) Q.y = -d[p];
            else if (axis == 2) Q.z = -d[p];
            else Q = rs_sub(Q, rs_scale(N[p], rs_dot(Q, N[p]) + d[p]));
            rs_ray ray = {Q, V};
            switch (k % 4) {
            case 0:   /* lying in the plane, with ±0 across it */
                if (axis < 0) {
                    ray.V = rs_normalize(rs_sub(V, rs_scale(N[p], rs_dot(V, N[p]))));
                } else {
                    const double z0 = (k % 8 == 0) ? -0.0 : 0.0;
                    ray.V = rs_v3(axis == 0 ? z0 : V.x, axis == 1 ? z0 : V.y, axis == 2 ? z0 : V.z);
                }
                break;
            case 1:   /* from the plane, toward a vertex */
                ray.V = rs_sub(T, Q);
                if (rs_length(ray.V) == 0.0) ray.V = V;
                break;
            case 2:   /* from afar through the point of the plane */
                ray.P0 = rs_sub(Q, rs_scale(V, 4.0));
                break;
            default:  /* straight down onto the field through the plane's point, ±0 aside */
                ray.P0 = rs_v3(Q.x, Q.y, 2.0);
                ray.V = rs_v3((k % 8 == 3) ? -0.0 : 0.0, 0.0, -1.0);
                break;
            }
            hits += compare_ray(list, bsp, &m, &ray, k, rs_rng_range(&rng, 0.2, 3), planes ? "auto" : "axis");
        }
        assert_true(hits > 3000);
        rs_accel_destroy(bsp);
    }
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
}

/* The wavy field scaled from 1e-30 to 1e20 (beyond tri4.h's tame range at both ends,
 * where the leaves take the lecture's test alone), both builders, edge method. */
static void a_mesh_at_every_scale_finds_the_hit_of_brute_force(void **state)
{
    (void)state;
    const double scales[] = {1e-30, 1e-17, 1e-6, 1.0, 1e5, 1e12, 1e13, 1e20};
    for (size_t q = 0; q < sizeof scales / sizeof scales[0]; q++) {
        char *json = rs_t_wavy_scene(10, scales[q], NULL, true);
        rs_scene *scene = rs_t_parse_scene(json);
        free(json);
        rs_vec3 *aim = malloc((size_t)scene->n_vertices * sizeof *aim);
        const int n = vertices_of(scene, aim, scene->n_vertices);
        for (int k = 0; k < n; k++) aim[k] = rs_scale(aim[k], 1.0 / scales[q]);
        rs_rng rng = {900 + (uint64_t)q};
        /* compare_with aims from the unit box: scale the rays instead, through a scene
         * of the same shape; here the aims are the vertices themselves. */
        for (int k = 0; k < n; k++) aim[k] = scene->vertices[k];
        const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
        rs_error err = {0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        for (int planes = 0; planes < 2; planes++) {
            const rs_accel_options opt = {{0, 0, 0}, planes ? RS_BSP_AUTO : RS_BSP_AXIS, 0, 0, 0};
            rs_accel *bsp = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err);
            char what[64];
            snprintf(what, sizeof what, "%s scale %g", planes ? "auto" : "axis", scales[q]);
            for (int k = 0; k < 4000; k++) {
                const rs_vec3 T = aim[(int)(rs_rng_uniform(&rng) * n)];
                rs_ray ray;
                if (k % 3 == 0) {
                    ray.P0 = rs_v3(T.x, T.y, 2.0 * scales[q]);
                    ray.V = rs_v3((k % 6 == 0) ? -0.0 : 0.0, 0.0, -1.0);
                } else if (k % 3 == 1) {
                    ray.P0 = rs_scale(rs_v3(rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, 0.3, 3)),
                                      scales[q]);
                    ray.V = rs_normalize(rs_sub(T, ray.P0));
                } else {
                    ray.P0 = T;
                    ray.V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
                }
                compare_ray(list, bsp, &m, &ray, k, 2.0 * scales[q], what);
            }
            rs_accel_destroy(bsp);
        }
        rs_accel_destroy(list);
        free(aim);
        rs_scene_destroy(scene);
    }
}

/* More than 2·BSP_FORK_MIN triangles: the root's two sides are built on two threads
 * and merged. The tree is the same build after build, and exact. */
static void a_root_built_on_two_threads_is_the_same_tree_and_exact(void **state)
{
    (void)state;
    char *json = rs_t_wavy_scene(80, 1.0, NULL, true);
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    assert_true(scene->n_prims > 12000);
    rs_error err = {0};
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    for (int planes = 0; planes < 2; planes++) {
        const rs_accel_options opt = {{0, 0, 0}, planes ? RS_BSP_AUTO : RS_BSP_AXIS, 0, 0, 0};
        rs_accel *a = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err), *b = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err);
        assert_non_null(a);
        assert_non_null(b);
        rs_trace *tr = rs_trace_create(16);
        rs_step *da = rs_step_obj(rs_trace_header(tr), "a"), *db = rs_step_obj(rs_trace_header(tr), "b");
        rs_accel_describe(a, da);
        rs_accel_describe(b, db);
        char *text = rs_trace_print(tr);
        cJSON *doc = cJSON_Parse(text);
        free(text);
        cJSON *ia = cJSON_GetObjectItemCaseSensitive(doc, "a"), *ib = cJSON_GetObjectItemCaseSensitive(doc, "b");
        RS_ASSERT_NEAR(rs_t_num(ia, "nodes"), rs_t_num(ib, "nodes"), 0);
        RS_ASSERT_NEAR(rs_t_num(ia, "references"), rs_t_num(ib, "references"), 0);
        RS_ASSERT_NEAR(rs_t_num(ia, "depth"), rs_t_num(ib, "depth"), 0);
        cJSON_Delete(doc);
        rs_trace_destroy(tr);
        rs_rng rng = {1200 + (uint64_t)planes};
        int hits = 0;
        for (int k = 0; k < 3000; k++) {
            rs_ray ray;
            const rs_vec3 T = scene->vertices[(int)(rs_rng_uniform(&rng) * scene->n_vertices)];
            ray.P0 = rs_v3(rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, 0.3, 3));
            ray.V = rs_normalize(rs_sub(T, ray.P0));
            if (k % 5 == 0) {
                ray.P0 = rs_v3(T.x, T.y, 2.0);
                ray.V = rs_v3(0.0, -0.0, -1.0);
            }
            hits += compare_ray(list, a, &m, &ray, k, 1.5, planes ? "auto" : "axis");
            rs_hit ha, hb;
            rs_accel_intersect(a, &ray, INFINITY, &m, "primary", &ha, NULL, NULL);
            rs_accel_intersect(b, &ray, INFINITY, &m, "primary", &hb, NULL, NULL);
            rs_t_assert_same_hit(&hb, &ha, "bsp", "second build", &ray, k);
        }
        assert_true(hits > 2500);
        rs_accel_destroy(a);
        rs_accel_destroy(b);
    }
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
}

/* The mailbox, as the trace shows it: in each leaf, every primitive listed is either
 * tested or skipped, in the leaf's order; a skipped one was tested in an earlier leaf
 * of the same ray, and one is tested again only after another took its slot. */
static void the_mailbox_tests_each_primitive_once_per_ray(void **state)
{
    (void)state;
    char *json = rs_t_wavy_scene(24, 1.0, NULL, true);
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    rs_rng rng = {77};
    int skipped_total = 0;
    for (int k = 0; k < 60; k++) {
        const rs_vec3 T = scene->vertices[(int)(rs_rng_uniform(&rng) * scene->n_vertices)];
        /* Grazing rays cross many leaves holding the same triangles. */
        const rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, -2, 2), rs_rng_range(&rng, 0.05, 0.4));
        rs_hit hit;
        const rs_accel_options opt = {{0, 0, 0}, (k % 2) ? RS_BSP_AUTO : RS_BSP_AXIS, 0, 0, 0};
        cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_BSP, &opt, (rs_ray){P0, rs_normalize(rs_sub(T, P0))}, &hit);
        bool *tested = calloc((size_t)scene->n_prims, sizeof *tested);
        const int slots = (int)rs_t_num(cJSON_GetObjectItemCaseSensitive(doc, "accel_info"), "mailbox_slots");
        int in_slot[64];
        assert_true(slots > 0 && slots <= 64);
        for (int q = 0; q < slots; q++) in_slot[q] = -1;
        const int steps = rs_t_count(doc, "bsp.node");
        for (int q = 0; q < steps; q++) {
            cJSON *s = rs_t_nth_step(doc, "bsp.node", q);
            if (!rs_t_true(s, "leaf")) continue;
            const int n = rs_t_len(s, "prims"), nt = rs_t_len(s, "tested"), ns = rs_t_len(s, "skipped");
            assert_int_equal(nt + ns, n);
            int it = 0, is = 0;
            for (int r = 0; r < n; r++) {
                const int p = (int)rs_t_at(s, "prims", r);
                if (it < nt && (int)rs_t_at(s, "tested", it) == p) {
                    if (in_slot[p % slots] == p) fail_msg("ray %d: prim %d tested again, still in the mailbox", k, p);
                    tested[p] = true;
                    in_slot[p % slots] = p;
                    it++;
                } else {
                    assert_true(is < ns);
                    assert_int_equal((int)rs_t_at(s, "skipped", is), p);
                    if (!tested[p] || in_slot[p % slots] != p) fail_msg("ray %d: prim %d skipped, not in the mailbox", k, p);
                    is++;
                }
            }
            skipped_total += ns;
        }
        free(tested);
        cJSON_Delete(doc);
    }
    assert_true(skipped_total > 0);
    rs_scene_destroy(scene);
}

/* Flat triangles and faces on the lattice (test above), through the edge method's
 * float test as well. */
static void a_lattice_of_shared_faces_finds_the_hit_of_brute_force_with_the_edge_method(void **state)
{
    (void)state;
    char *json = rs_t_wavy_scene(6, 1.0, NULL, true);
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    rs_vec3 aim[512];
    const int n = vertices_of(scene, aim, 512);
    rs_rng rng = {81};
    compare_with(scene, RS_BSP_AXIS, (rs_methods){RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, &rng, 20000, aim, n);
    compare_with(scene, RS_BSP_AUTO, (rs_methods){RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, &rng, 20000, aim, n);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ray_tree_intersect_visits_near_then_prunes_far_beyond_min_t),
        cmocka_unit_test(ray_tree_intersect_goes_on_to_the_far_side_when_the_near_one_is_empty_of_hits),
        cmocka_unit_test(a_ray_parallel_to_the_plane_stays_on_the_near_side),
        cmocka_unit_test(a_plane_crossed_before_the_cell_sends_the_ray_to_the_far_side_only),
        cmocka_unit_test(locate_descends_by_the_side_of_each_plane),
        cmocka_unit_test(auto_partition_splits_by_the_scenes_own_planes),
        cmocka_unit_test(planes_through_vertices_find_the_hit_of_brute_force),
        cmocka_unit_test(a_lattice_of_shared_faces_finds_the_hit_of_brute_force),
        cmocka_unit_test(auto_partition_matches_brute_force_on_the_lesson_scenes),
        cmocka_unit_test(the_sides_share_the_bounds_of_dist_not_dist_itself),
        cmocka_unit_test(a_dist_that_underflows_to_zero_still_sends_the_ray_to_the_far_side),
        cmocka_unit_test(from_on_the_plane_the_ray_searches_the_side_it_heads_into),
        cmocka_unit_test(rays_in_and_on_the_split_planes_find_the_hit_of_brute_force),
        cmocka_unit_test(a_mesh_at_every_scale_finds_the_hit_of_brute_force),
        cmocka_unit_test(a_root_built_on_two_threads_is_the_same_tree_and_exact),
        cmocka_unit_test(the_mailbox_tests_each_primitive_once_per_ray),
        cmocka_unit_test(a_lattice_of_shared_faces_finds_the_hit_of_brute_force_with_the_edge_method),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

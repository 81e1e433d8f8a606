/* test_bsp.c: the BSP tree (src/accel/bsp.c): the lecture's RayTreeIntersect, node by
 * node (dist, near_child, far_child, the near/far/both decision, [min, max]); the
 * auto-partition by the scene's own planes; exactness against brute force with
 * planes through vertices, rays in split planes and ±0 directions. */
#define TRACE_DUMP_NAME "test_bsp"
#include "trace_util.h"

#include <stdio.h>
#include "../src/accel/accel_int.h"

/* ---- RayTreeIntersect by hand ------------------------------------------------------- */

/* Two unit spheres on the z axis: prim 0 at z = −5 (bounds z ∈ [−6, −4]), prim 1 at
 * z = −10 (z ∈ [−11, −9]). The root cell is their box, 2×2×7, area A = 64. The exact
 * SAH tries the planes halfway between consecutive bounds; on z:
 *   z = −10:  1 + 2·(16/64·1 + 56/64·2) = 5
 *   z = −7.5: 1 + 2·(36/64·1 + 36/64·1) = 3.25   ← the best, below the leaf's 2·2 = 4
 *   z = −5:   1 + 2·(56/64·2 + 16/64·1) = 5
 * (x = 0 and y = 0 cost 1 + 2·(½·2 + ½·2) = 5.) So the root (node 0) is the plane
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
    RS_ASSERT_NEAR(rs_t_num(root, "P0dotN"), 7.5, EPS);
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
    RS_ASSERT_NEAR(rs_t_num(root, "P0dotN"), -0.5, EPS);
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
    RS_ASSERT_NEAR(rs_t_num(root, "PdotN"), 2.5, EPS);
    assert_string_equal(rs_t_str(root, "side"), "positive");
    RS_ASSERT_NEAR(rs_t_num(root, "child"), 2, 0);
    assert_true(rs_t_true(leaf, "leaf"));
    RS_ASSERT_NEAR(rs_t_at(leaf, "prims", 0), 0, 0);
    cJSON *on = rs_t_nth_step(doc, "bsp.locate", 2);
    RS_ASSERT_NEAR(rs_t_num(on, "PdotN"), 0.0, EPS);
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
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AUTO, 0, 0};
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

static void compare(const rs_scene *scene, rs_bsp_planes planes, rs_rng *rng, int n_rays, const rs_vec3 *aim, int n_aim)
{
    rs_error err = {0};
    const rs_accel_options opt = {{0, 0, 0}, planes, 0, 0};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_accel *bsp = rs_accel_build_with(scene, RS_ACCEL_BSP, &opt, &err);
    assert_non_null(bsp);
    const rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC};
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
        case 2:   /* from a vertex to another */
            ray.P0 = target;
            ray.V = rs_sub(aim[(int)(rs_rng_uniform(rng) * n_aim)], target);
            if (rs_length(ray.V) == 0.0) ray.V = rs_v3(0, 0, -1);
            break;
        default:  /* from anywhere inside, anywhere */
            ray.P0 = rs_v3(rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3), rs_rng_range(rng, -3, 3));
            ray.V = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
            break;
        }
        rs_hit want, got;
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        rs_accel_intersect(bsp, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
        hits += want.prim >= 0;
        if (got.prim != want.prim || memcmp(&got.t, &want.t, sizeof got.t) != 0)
            fail_msg("bsp %s ray %d (P0 %.17g %.17g %.17g, V %.17g %.17g %.17g): bsp prim %d t %.17g, list prim %d t %.17g",
                     planes == RS_BSP_AUTO ? "auto" : "axis", k, ray.P0.x, ray.P0.y, ray.P0.z, ray.V.x, ray.V.y, ray.V.z,
                     got.prim, got.t, want.prim, want.t);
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
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

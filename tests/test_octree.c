/* test_octree.c: the octree (src/accel/octree_build.c, octree.c): its adaptive subdivision, the walk
 * from leaf to neighbouring leaf (exit face, lattice point past it, climb to the
 * common ancestor, descend), the mailbox, and exactness against brute force on rays
 * along cell boundaries, from inside, with ±0 direction components. */
#define TRACE_DUMP_NAME "test_octree"
#include "accel_util.h"

#include <stdio.h>
#include "../src/accel/accel_int.h"

/* ---- the walk, by hand ---------------------------------------------------------------- */

/* Three boxes in the root cell [0,4]³ (their union), depth at most 2, at most one
 * primitive per leaf:
 *   prim 0 [0, 0.5]³, prim 1 [3.5, 4]³, prim 2 [1.25, 1.75]×[0.25, 0.75]².
 * The root (node 0, three primitives) splits into octants 1..8 (octant x + 2y + 4z
 * is node 1 + octant); octant 0, [0,2]³, holds prims 0 and 2 and splits into nodes
 * 9..16 at depth 2 (cells 1 wide): node 9 = [0,1]³ holds prim 0, node 10 =
 * [1,2]×[0,1]² holds prim 2. Octant 7 (node 8) holds prim 1; the rest are empty.
 * The lattice has 2² = 4 steps per axis, one per unit.
 *
 * The ray P0 = (−1, 0.9, 0.9), V = (1, 0, 0) passes above prims 0 and 2 (y = 0.9):
 *   entry t = 1 at (0, 0.9, 0.9): lattice (0, 0, 0): root → node 1 → node 9 (down 2)
 *   node 9 [1, 2], exit face +x at x = 1; lattice past it (1, 0, 0): node 1 holds it
 *     (up 1), its octant 1 is node 10 (down 1)
 *   node 10 [2, 3], exit +x at x = 2; lattice (2, 0, 0) is outside node 1: climb to
 *     the root (up 2), octant 1 is node 2, a leaf at depth 1 (down 1)
 *   node 2 [3, 5], [2,4]×[0,2]², exit +x at x = 4: lattice 4 is past the root: leave. */
static const char *three_boxes =
    "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [0.5, 0.5, 0.5]},"
    "{\"type\": \"box\", \"min\": [3.5, 3.5, 3.5], \"max\": [4, 4, 4]},"
    "{\"type\": \"box\", \"min\": [1.25, 0.25, 0.25], \"max\": [1.75, 0.75, 0.75]}]}";

static void octree_walks_leaf_to_neighbour_through_the_common_ancestor(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(three_boxes);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 2, 1, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_OCTREE, &opt, (rs_ray){{-1, 0.9, 0.9}, {1, 0, 0}}, &hit);
    assert_int_equal(hit.prim, -1);
    cJSON *info = cJSON_GetObjectItemCaseSensitive(doc, "accel_info");
    RS_ASSERT_NEAR(rs_t_num(info, "nodes"), 17, 0);
    RS_ASSERT_NEAR(rs_t_num(info, "depth"), 2, 0);
    assert_int_equal(rs_t_count(doc, "octree.cell"), 3);
    const int node[3] = {9, 10, 2}, depth[3] = {2, 2, 1}, up[3] = {0, 1, 2}, down[3] = {2, 1, 1}, ancestor[3] = {0, 1, 0};
    const double t_in[3] = {1, 2, 3}, t_out[3] = {2, 3, 5}, lo_x[3] = {0, 1, 2}, hi_x[3] = {1, 2, 4};
    const char *from[3] = {"entry", "neighbour", "neighbour"}, *decision[3] = {"next", "next", "leave"};
    const double eps = 1e-7;
    for (int c = 0; c < 3; c++) {
        cJSON *s = rs_t_nth_step(doc, "octree.cell", c);
        RS_ASSERT_NEAR(rs_t_num(s, "node"), node[c], 0);
        RS_ASSERT_NEAR(rs_t_num(s, "depth"), depth[c], 0);
        RS_ASSERT_NEAR(rs_t_num(s, "t_entry"), t_in[c], eps);
        RS_ASSERT_NEAR(rs_t_num(s, "t_exit"), t_out[c], eps);
        RS_ASSERT_NEAR(rs_t_at(s, "min", 0), lo_x[c], eps);
        RS_ASSERT_NEAR(rs_t_at(s, "max", 0), hi_x[c], eps);
        assert_string_equal(rs_t_str(s, "decision"), decision[c]);
        cJSON *found = cJSON_GetObjectItemCaseSensitive(s, "found");
        assert_string_equal(rs_t_str(found, "from"), from[c]);
        RS_ASSERT_NEAR(rs_t_num(found, "up"), up[c], 0);
        RS_ASSERT_NEAR(rs_t_num(found, "down"), down[c], 0);
        RS_ASSERT_NEAR(rs_t_num(found, "ancestor"), ancestor[c], 0);
        RS_ASSERT_NEAR(rs_t_at(found, "lattice", 0), c, 0);
        RS_ASSERT_NEAR(rs_t_at(found, "lattice", 1), 0, 0);
    }
    cJSON *first = rs_t_nth_step(doc, "octree.cell", 0), *second = rs_t_nth_step(doc, "octree.cell", 1);
    assert_string_equal(rs_t_str(first, "exit_face"), "+x");
    assert_string_equal(rs_t_str(cJSON_GetObjectItemCaseSensitive(second, "found"), "via_face"), "+x");
    RS_ASSERT_NEAR(rs_t_at(first, "prims", 0), 0, 0);
    RS_ASSERT_NEAR(rs_t_at(second, "prims", 0), 2, 0);
    assert_int_equal(rs_t_len(rs_t_nth_step(doc, "octree.cell", 2), "prims"), 0);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(rs_t_nth_step(doc, "octree.cell", 2), "exit_face")));
    /* Each leaf's tests nest inside it. */
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "box", 1), "parent"), rs_t_num(second, "id"), 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* Lower by 0.3 (y = 0.6) the ray meets prim 2 at x = 1.25, t = 2.25, inside node 10
 * ([2, 3]): the walk stops there, two leaves. */
static void octree_stops_in_the_leaf_holding_the_hit(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(three_boxes);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 2, 1, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_OCTREE, &opt, (rs_ray){{-1, 0.6, 0.6}, {1, -0.0, 0}}, &hit);
    assert_int_equal(hit.prim, 2);
    RS_ASSERT_NEAR(hit.t, 2.25, 1e-12);
    assert_int_equal(rs_t_count(doc, "octree.cell"), 2);
    cJSON *second = rs_t_nth_step(doc, "octree.cell", 1);
    assert_string_equal(rs_t_str(second, "decision"), "stop");
    assert_true(rs_t_true(second, "hit_in_cell"));
    RS_ASSERT_NEAR(rs_t_num(second, "closest"), 2, 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* From inside, at (3.75, 3.75, 1) going −z with ±0 elsewhere: the walk begins in
 * the leaf holding P0 (node 1 + octant 3 = node 4, [2,4]²×[0,2], t_entry 0) and
 * leaves by −z; it never meets prim 1 above it. Up +z instead, it climbs to node 8
 * (octant 7) and hits prim 1 at z = 3.5, t = 2.5. */
static void a_ray_from_inside_starts_in_its_own_leaf(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(three_boxes);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 2, 1, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_OCTREE, &opt, (rs_ray){{3.75, 3.75, 1}, {-0.0, 0.0, -1}}, &hit);
    assert_int_equal(hit.prim, -1);
    cJSON *s = rs_t_nth_step(doc, "octree.cell", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "node"), 4, 0);
    RS_ASSERT_NEAR(rs_t_num(s, "t_entry"), 0.0, 0);
    assert_string_equal(rs_t_str(s, "decision"), "leave");
    assert_int_equal(rs_t_count(doc, "octree.cell"), 1);
    cJSON_Delete(doc);
    doc = rs_t_trace_ray_with(scene, RS_ACCEL_OCTREE, &opt, (rs_ray){{3.75, 3.75, 1}, {-0.0, 0.0, 1}}, &hit);
    assert_int_equal(hit.prim, 1);
    RS_ASSERT_NEAR(hit.t, 2.5, 1e-12);
    assert_int_equal(rs_t_count(doc, "octree.cell"), 2);
    s = rs_t_nth_step(doc, "octree.cell", 1);
    RS_ASSERT_NEAR(rs_t_num(s, "node"), 8, 0);
    assert_string_equal(rs_t_str(cJSON_GetObjectItemCaseSensitive(s, "found"), "via_face"), "+z");
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* Point location: (1.5, 0.5, 0.5) is in octant 0 of the root (node 1), then in its
 * octant 1 (x bit set): node 10, the leaf holding prim 2. */
static void locate_descends_octant_by_octant(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(three_boxes);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 2, 1, 0};
    rs_error err = {0};
    rs_accel *o = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err);
    rs_trace *tr = rs_trace_create(100);
    assert_int_equal(rs_accel_locate(o, rs_v3(1.5, 0.5, 0.5), NULL, tr, &err), 10);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    assert_int_equal(rs_t_count(doc, "octree.locate"), 3);
    const int node[3] = {0, 1, 10}, octant[2] = {0, 1};
    for (int k = 0; k < 3; k++) {
        cJSON *s = rs_t_nth_step(doc, "octree.locate", k);
        RS_ASSERT_NEAR(rs_t_num(s, "node"), node[k], 0);
        RS_ASSERT_NEAR(rs_t_num(s, "depth"), k, 0);
        if (k < 2) RS_ASSERT_NEAR(rs_t_num(s, "octant"), octant[k], 0);
    }
    cJSON *leaf = rs_t_nth_step(doc, "octree.locate", 2);
    assert_true(rs_t_true(leaf, "leaf"));
    RS_ASSERT_NEAR(rs_t_at(leaf, "prims", 0), 2, 0);
    RS_ASSERT_NEAR(rs_t_at(leaf, "min", 0), 1.0, 1e-7);
    cJSON_Delete(doc);
    rs_trace_destroy(tr);
    rs_accel_destroy(o);
    rs_scene_destroy(scene);
}

/* The leaf holding P (found by rs_accel_locate) is at `depth` and lists prim 2 when
 * `listed`, nothing otherwise. */
static void assert_leaf_lists_prim_2(rs_accel *o, rs_vec3 P, int depth, bool listed)
{
    rs_error err = {0};
    rs_trace *tr = rs_trace_create(100);
    assert_true(rs_accel_locate(o, P, NULL, tr, &err) > 0);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    cJSON *leaf = rs_t_nth_step(doc, "octree.locate", rs_t_count(doc, "octree.locate") - 1);
    assert_true(rs_t_true(leaf, "leaf"));
    RS_ASSERT_NEAR(rs_t_num(leaf, "depth"), depth, 0);
    assert_int_equal(rs_t_len(leaf, "prims"), listed ? 1 : 0);
    if (listed) RS_ASSERT_NEAR(rs_t_at(leaf, "prims", 0), 2, 0);
    cJSON_Delete(doc);
    rs_trace_destroy(tr);
}

/* Two corner boxes fix the root [0,4]³ and a triangle is prim 2; depth at most 2, one
 * primitive per leaf, so octant 0, [0,2]³, which holds box 0 and the triangle, splits
 * into cells 1 wide. */
static rs_accel *corner_boxes_and(const char *triangle, rs_scene **scene)
{
    char json[1024];
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
             "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [0.5, 0.5, 0.5]},"
             "{\"type\": \"box\", \"min\": [3.5, 3.5, 3.5], \"max\": [4, 4, 4]},"
             "{\"type\": \"triangle\", \"vertices\": %s}]}",
             triangle);
    *scene = rs_t_parse_scene(json);
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 2, 1, 0};
    rs_error err = {0};
    rs_accel *o = rs_accel_build_with(*scene, RS_ACCEL_OCTREE, &opt, &err);
    assert_non_null(o);
    return o;
}

/* A triangle goes only to the octants it meets. The triangle (0.2,0.2,0.5)
 * (1.7,0.2,0.5) (0.2,1.7,0.5) lies in octant 0 with box 0. Its long edge is
 * x + y = 1.9: the cell [1,2]×[1,2]×[0,1], whose nearest corner has x + y = 2, is
 * beyond it although the triangle's box overlaps it (tribox.h: the edge's normal
 * separates), so that leaf is empty; the cell [1,2]×[0,1]×[0,1] meets it and lists
 * it. */
static void a_triangle_goes_only_to_the_octants_it_meets(void **state)
{
    (void)state;
    rs_scene *scene = NULL;
    rs_accel *o = corner_boxes_and("[[0.2, 0.2, 0.5], [1.7, 0.2, 0.5], [0.2, 1.7, 0.5]]", &scene);
    assert_leaf_lists_prim_2(o, rs_v3(1.5, 1.5, 0.5), 2, false);
    assert_leaf_lists_prim_2(o, rs_v3(1.5, 0.5, 0.5), 2, true);
    rs_accel_destroy(o);
    rs_scene_destroy(scene);
}

/* A triangle larger than a cell may cross a middle plane only outside it. The
 * triangle (0.2,1.2,0.5) (0.5,1.2,0.5) (1.2,3,0.5) reaches past octant 0's top
 * (y = 2) and crosses x = 1, octant 0's middle plane, only above it: its edges meet
 * x = 1 at y = 2.49 and 2.64; at y = 2 it spans x 0.2..0.81. Its box crosses that
 * one middle plane only (y ≥ 1.2 > 1, z = 0.5 < 1), and meets the cell
 * [1,2]×[1,2]×[0,1], but the triangle does not: that leaf is empty, while
 * [0,1]×[1,2]×[0,1] lists it, and so does the root's octant [0,2]×[2,4]×[0,2], a
 * leaf at depth 1. */
static void a_triangle_crossing_a_middle_plane_outside_the_cell_goes_to_one_half(void **state)
{
    (void)state;
    rs_scene *scene = NULL;
    rs_accel *o = corner_boxes_and("[[0.2, 1.2, 0.5], [0.5, 1.2, 0.5], [1.2, 3, 0.5]]", &scene);
    assert_leaf_lists_prim_2(o, rs_v3(1.5, 1.5, 0.5), 2, false);
    assert_leaf_lists_prim_2(o, rs_v3(0.5, 1.5, 0.5), 2, true);
    assert_leaf_lists_prim_2(o, rs_v3(1.5, 2.5, 0.5), 1, true);
    rs_accel_destroy(o);
    rs_scene_destroy(scene);
}

/* A long box through many leaves is tested once per ray (the mailbox). */
static void a_primitive_spanning_leaves_is_tested_once_per_ray(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(
        "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
        "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [8, 0.5, 0.5]},"
        "{\"type\": \"sphere\", \"center\": [1, 7, 7], \"radius\": 1},"
        "{\"type\": \"sphere\", \"center\": [7, 7, 7], \"radius\": 1}]}");
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 3, 1, 0};
    rs_error err = {0};
    rs_accel *o = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_stats stats = {0};
    rs_hit hit;
    /* From inside the box along +x: its exit face x = 8 is the hit; every leaf along
     * y, z ∈ [0, 0.5] lists the box, and it is tested once. */
    const rs_ray ray = {{0.25, 0.25, 0.25}, {1, 0, 0}};
    assert_true(rs_accel_intersect(o, &ray, INFINITY, &m, "primary", &hit, &stats, NULL));
    assert_int_equal(hit.prim, 0);
    assert_int_equal(stats.prim_tests, 1);
    assert_true(stats.node_visits > 3);
    rs_accel_destroy(o);
    rs_scene_destroy(scene);
}

static void octree_options_out_of_range_are_usage_errors(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(three_boxes);
    rs_error err = {0};
    const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 17, 0, 0};
    assert_null(rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err));
    assert_int_equal(err.status, 2);
    assert_string_equal(err.msg, "octree depth wants 1 to 16 and leaf size 1 to 1000000, got 17 and 8");
    rs_scene_destroy(scene);
}

/* ---- exactness against brute force ------------------------------------------------------ */

/* Primitives on the integer lattice of [0,8]³ (two corner boxes fix the root), so
 * that at depth 3 every cell boundary is a lattice plane: triangles with lattice
 * vertices, unit cubes, spheres of radius ½ tangent to the lattice planes. */
static rs_scene *lattice_scene(uint64_t seed)
{
    rs_rng rng = {seed};
    char *json = malloc(1 << 16);
    int len = snprintf(json, 1 << 16, "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
                                      "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1]},"
                                      "{\"type\": \"box\", \"min\": [7, 7, 7], \"max\": [8, 8, 8]}");
    for (int k = 0; k < 60; k++) {
        int v[3][3];
        for (;;) {
            const int base[3] = {(int)(rs_rng_uniform(&rng) * 7), (int)(rs_rng_uniform(&rng) * 7), (int)(rs_rng_uniform(&rng) * 7)};
            for (int c = 0; c < 3; c++)
                for (int a = 0; a < 3; a++) v[c][a] = base[a] + (int)(rs_rng_uniform(&rng) * 2.5);
            const rs_vec3 A = rs_v3(v[0][0], v[0][1], v[0][2]), B = rs_v3(v[1][0], v[1][1], v[1][2]),
                          C = rs_v3(v[2][0], v[2][1], v[2][2]);
            if (rs_length(rs_cross(rs_sub(B, A), rs_sub(C, A))) > 0.0) break;
        }
        len += snprintf(json + len, (size_t)(1 << 16) - (size_t)len,
                        ",{\"type\": \"triangle\", \"vertices\": [[%d, %d, %d], [%d, %d, %d], [%d, %d, %d]]}", v[0][0], v[0][1],
                        v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2]);
    }
    for (int k = 0; k < 12; k++) {
        const int x = (int)(rs_rng_uniform(&rng) * 8), y = (int)(rs_rng_uniform(&rng) * 8), z = (int)(rs_rng_uniform(&rng) * 8);
        len += snprintf(json + len, (size_t)(1 << 16) - (size_t)len,
                        ",{\"type\": \"box\", \"min\": [%d, %d, %d], \"max\": [%d, %d, %d]}"
                        ",{\"type\": \"sphere\", \"center\": [%d.5, %d.5, %d], \"radius\": 0.5}",
                        x, y, z, x + 1, y + 1, z + 1, 7 - x, y, 8 - z);
    }
    snprintf(json + len, (size_t)(1 << 16) - (size_t)len, ",{\"type\": \"plane\", \"normal\": [0, 0, 1], \"d\": 1}]}");
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    return scene;
}


static rs_ray hard_ray(rs_rng *rng, int kind)
{
    const double lat[3] = {(int)(rs_rng_uniform(rng) * 9), (int)(rs_rng_uniform(rng) * 9), (int)(rs_rng_uniform(rng) * 9)};
    const double half[3] = {lat[0] + 0.5, lat[1] + 0.5, lat[2] + 0.5};
    const double sign = rs_rng_uniform(rng) < 0.5 ? -1.0 : 1.0;
    const int axis = (int)(rs_rng_uniform(rng) * 3);
    rs_ray r;
    switch (kind % 5) {
    case 0:   /* along a lattice line: edges of cells, of cubes, of triangles */
        r.P0 = rs_v3(lat[0], lat[1], lat[2]);
        r.V = rs_v3(rs_t_signed_zero(rng), rs_t_signed_zero(rng), rs_t_signed_zero(rng));
        if (axis == 0) { r.P0.x = sign > 0 ? -1 : 9; r.V.x = sign; }
        if (axis == 1) { r.P0.y = sign > 0 ? -1 : 9; r.V.y = sign; }
        if (axis == 2) { r.P0.z = sign > 0 ? -1 : 9; r.V.z = sign; }
        break;
    case 1:   /* in a lattice plane, oblique within it */
        r.P0 = rs_v3(rs_rng_range(rng, -1, 9), rs_rng_range(rng, -1, 9), rs_rng_range(rng, -1, 9));
        r.V = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
        if (axis == 0) { r.P0.x = lat[0]; r.V.x = rs_t_signed_zero(rng); }
        if (axis == 1) { r.P0.y = lat[1]; r.V.y = rs_t_signed_zero(rng); }
        if (axis == 2) { r.P0.z = lat[2]; r.V.z = rs_t_signed_zero(rng); }
        break;
    case 2:   /* through lattice points, diagonally (corners of 8 cells) */
        r.P0 = rs_v3(lat[0], lat[1], lat[2]);
        r.V = rs_v3(sign, rs_rng_uniform(rng) < 0.5 ? -1 : 1, rs_rng_uniform(rng) < 0.5 ? -1 : 1);
        r.P0 = rs_sub(r.P0, rs_scale(r.V, 10));
        break;
    case 3:   /* from inside, through a sphere's centre or anywhere */
        r.P0 = rs_v3(rs_rng_range(rng, 0, 8), rs_rng_range(rng, 0, 8), rs_rng_range(rng, 0, 8));
        r.V = rs_sub(rs_v3(half[0], half[1], lat[2]), r.P0);
        if (rs_length(r.V) == 0.0) r.V = rs_v3(0, 0, 1);
        break;
    default:  /* from outside through a lattice point */
        r.P0 = rs_v3(rs_rng_range(rng, -8, 16), rs_rng_range(rng, -8, 16), rs_rng_range(rng, -8, 16));
        r.V = rs_normalize(rs_sub(rs_v3(lat[0], lat[1], lat[2]), r.P0));
        break;
    }
    return r;
}

static void compare_with_list(int depth, int leaf, int n_rays)
{
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_BARYCENTRIC};
    for (uint64_t seed = 21; seed <= 24; seed++) {
        rs_scene *scene = lattice_scene(seed);
        rs_error err = {0};
        const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, depth, leaf, 0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *oct = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err);
        assert_non_null(oct);
        rs_rng rng = {seed * 17};
        int hits = 0;
        for (int k = 0; k < n_rays; k++) {
            const rs_ray ray = hard_ray(&rng, k);
            const double t_max = (k % 7 == 6) ? rs_rng_range(&rng, 0.5, 6) : INFINITY;
            rs_hit want, got;
            rs_accel_intersect(list, &ray, t_max, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(oct, &ray, t_max, &m, "primary", &got, NULL, NULL);
            hits += want.prim >= 0;
            char what[64];
            snprintf(what, sizeof what, "octree depth %d leaf %d seed %llu", depth, leaf, (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, "octree", what, &ray, k);
        }
        assert_true(hits > n_rays / 4);
        printf("depth %d leaf %d seed %llu: a tree %.0f deep, %.0f references\n", depth, leaf, (unsigned long long)seed,
               rs_t_describe_num(oct, "depth"), rs_t_describe_num(oct, "references"));
        /* Deep trees stay deep under the octree's cap on references (octree_build.c): 86
         * primitives may list 65536 references, where this scene's uncapped tree took
         * 44 million. */
        if (depth == 16) assert_true(rs_t_describe_num(oct, "depth") >= 12);
        rs_accel_destroy(oct);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

static void rays_along_cell_boundaries_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_with_list(3, 1, 20000);    /* cell boundaries on the lattice */
    compare_with_list(0, 0, 20000);    /* the defaults */
    compare_with_list(16, 1, 10000);   /* as deep as it goes */
    compare_with_list(1, 1, 10000);    /* one level */
    compare_with_list(5, 3, 10000);
}

static void compare_overlap_with_list(int depth, int leaf, int n_rays)
{
    for (uint64_t seed = 41; seed <= 44; seed++) {
        rs_scene *scene = rs_t_overlap_scene(seed, 8, 150);
        rs_error err = {0};
        const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, depth, leaf, 0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *oct = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err);
        assert_non_null(oct);
        rs_rng rng = {seed * 13};
        int hits = 0;
        for (int k = 0; k < n_rays; k++) {
            const rs_methods m = {RS_SPHERE_ALGEBRAIC, k % 4 == 3 ? RS_TRIANGLE_BARYCENTRIC : RS_TRIANGLE_EDGES};
            const rs_ray ray = k % 3 == 0 ? hard_ray(&rng, k / 3) : rs_t_ray_at_triangle(scene, &rng, -8, 16, 10);
            rs_hit want, got;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(oct, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            hits += want.prim >= 0;
            char what[64];
            snprintf(what, sizeof what, "octree depth %d leaf %d seed %llu", depth, leaf, (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, "octree", what, &ray, k);
        }
        assert_true(hits > n_rays / 4);
        rs_accel_destroy(oct);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

/* The trace of one ray (or, with locate, of one point's descent), as text. */
static char *traced_text(const rs_accel *accel, const rs_ray *ray, bool locate)
{
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_trace *tr = rs_trace_create(100000);
    rs_accel_describe(accel, rs_step_obj(rs_trace_header(tr), "accel_info"));
    rs_hit hit;
    rs_error err = {0};
    if (locate) rs_accel_locate(accel, ray->P0, NULL, tr, &err);
    else rs_accel_intersect(accel, ray, INFINITY, &m, "primary", &hit, NULL, tr);
    char *text = rs_trace_print(tr);
    rs_trace_destroy(tr);
    return text;
}

/* A root whose octants are built on two threads (octree_fork_min 1: any root that
 * splits) is the one-thread tree byte for byte: the same node numbers, leaves and
 * references, so every ray's trace, octree.cell by octree.cell, and every point's
 * descent are the same text. */
static void a_root_built_on_two_threads_is_the_one_thread_tree(void **state)
{
    (void)state;
    for (uint64_t seed = 61; seed <= 62; seed++) {
        rs_scene *scene = rs_t_overlap_scene(seed, 8, 150);
        rs_error err = {0};
        for (int leaf = 1; leaf <= 8; leaf += 7) {
            const rs_accel_options one = {{0, 0, 0}, RS_BSP_AXIS, 0, leaf, -1}, two = {{0, 0, 0}, RS_BSP_AXIS, 0, leaf, 1};
            rs_accel *a = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &one, &err);
            rs_accel *b = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &two, &err);
            assert_non_null(a);
            assert_non_null(b);
            rs_rng rng = {seed * 3};
            int cells = 0;
            for (int k = 0; k < 300; k++) {
                const rs_ray ray = k % 2 == 0 ? hard_ray(&rng, k / 2) : rs_t_ray_at_triangle(scene, &rng, -8, 16, 10);
                char *ta = traced_text(a, &ray, k % 10 == 9), *tb = traced_text(b, &ray, k % 10 == 9);
                if (strcmp(ta, tb) != 0) fail_msg("seed %llu leaf %d ray %d: the traces differ", (unsigned long long)seed, leaf, k);
                for (const char *at = ta; (at = strstr(at, "octree.cell")) != NULL; at++) cells++;
                free(ta);
                free(tb);
            }
            printf("seed %llu leaf %d: %d leaves walked\n", (unsigned long long)seed, leaf, cells);
            assert_true(cells > 500);   /* the rays do walk the tree */
            rs_accel_destroy(a);
            rs_accel_destroy(b);
        }
        rs_scene_destroy(scene);
    }
}

/* The exact-overlap indexing (tribox.h) and the four-triangle test with per-triangle
 * records against brute force, with the edge method (four at a time) and the
 * barycentric one: rays at triangles' vertices and edges where they touch cell
 * boundaries, along those boundaries, with ±0 components. */
static void triangles_touching_leaves_at_a_vertex_edge_or_face_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_overlap_with_list(3, 1, 12000);   /* cell boundaries on the lattice */
    compare_overlap_with_list(0, 0, 8000);    /* the defaults */
    compare_overlap_with_list(6, 2, 8000);
}

/* The edge method (the four-triangle test) on the lattice scenes, which the rays above
 * test with the barycentric one. */
static void the_edge_method_finds_the_hit_of_brute_force_too(void **state)
{
    (void)state;
    for (uint64_t seed = 21; seed <= 22; seed++) {
        rs_scene *scene = lattice_scene(seed);
        rs_error err = {0};
        const rs_accel_options opt = {{0, 0, 0}, RS_BSP_AXIS, 3, 1, 0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *oct = rs_accel_build_with(scene, RS_ACCEL_OCTREE, &opt, &err);
        const rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_EDGES};
        rs_rng rng = {seed * 19};
        for (int k = 0; k < 20000; k++) {
            const rs_ray ray = hard_ray(&rng, k);
            rs_hit want, got;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(oct, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            char what[32];
            snprintf(what, sizeof what, "seed %llu", (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, "octree", what, &ray, k);
        }
        rs_accel_destroy(oct);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(octree_walks_leaf_to_neighbour_through_the_common_ancestor),
        cmocka_unit_test(octree_stops_in_the_leaf_holding_the_hit),
        cmocka_unit_test(a_ray_from_inside_starts_in_its_own_leaf),
        cmocka_unit_test(locate_descends_octant_by_octant),
        cmocka_unit_test(a_triangle_goes_only_to_the_octants_it_meets),
        cmocka_unit_test(a_triangle_crossing_a_middle_plane_outside_the_cell_goes_to_one_half),
        cmocka_unit_test(a_primitive_spanning_leaves_is_tested_once_per_ray),
        cmocka_unit_test(octree_options_out_of_range_are_usage_errors),
        cmocka_unit_test(rays_along_cell_boundaries_find_the_hit_of_brute_force),
        cmocka_unit_test(triangles_touching_leaves_at_a_vertex_edge_or_face_find_the_hit_of_brute_force),
        cmocka_unit_test(the_edge_method_finds_the_hit_of_brute_force_too),
        cmocka_unit_test(a_root_built_on_two_threads_is_the_one_thread_tree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

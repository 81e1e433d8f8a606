/* test_grid.c: the uniform grid (src/accel/grid_build.c, grid.c): its resolution heuristic, the
 * 3D-DDA walk cell by cell, the mailbox, and exactness against brute force on the
 * cases a grid gets wrong: rays along cell boundaries, from inside the grid, with
 * ±0 direction components, at resolutions from 1×1×1 to very fine. */
#define TRACE_DUMP_NAME "test_grid"
#include "accel_util.h"

#include <stdio.h>
#include "../src/accel/accel_int.h"
#include "../src/accel/cell_search.h"

static rs_accel *build(const rs_scene *scene, int nx, int ny, int nz)
{
    rs_error err = {0};
    rs_accel_options opt = {{nx, ny, nz}, RS_BSP_AXIS, 0, 0, 0};
    rs_accel *a = rs_accel_build_with(scene, RS_ACCEL_GRID, &opt, &err);
    if (a == NULL) fail_msg("grid %d,%d,%d: %s", nx, ny, nz, err.msg);
    return a;
}

/* ---- the walk, by hand ---------------------------------------------------------------- */

/* A 4×4×1 grid over [0,4]×[0,4]×[0,1] (the union of the bounds; cells 1 wide):
 *   prim 0: box [1.5,2.5]×[1.8,1.95]×[0.2,0.8], listed in cells (1,1,0) and (2,1,0);
 *   prim 1: sphere (0.25,0.25,0.5) r 0.25, bounds [0,0.5]²×[0.25,0.75], cell (0,0,0);
 *   prim 2: sphere (3.5,3.5,0.5) r 0.5, bounds [3,4]²×[0,1], cell (3,3,0).
 * The ray P0 = (−1, 0.25, 0.5), V = (1, 0.5, 0): P(t) = (−1 + t, 0.25 + t/2, 0.5).
 * It enters the grid at x = 0: t = 1, P = (0, 0.75, 0.5), cell (0,0,0). Lecture
 * (Amanatides & Woo): tMax = (t at x = 1, t at y = 1, ∞) = (2, 1.5, ∞),
 * tDelta = (1/1, 1/0.5, ∞) = (1, 2, ∞). The walk:
 *   (0,0,0) [1, 1.5]   tMax (2, 1.5, ∞) → y; prim 1 tested: the ray passes above it (y ≥ 0.75)
 *   (0,1,0) [1.5, 2]   tMax (2, 3.5, ∞) → x; empty
 *   (1,1,0) [2, 3]     tMax (3, 3.5, ∞) → x; prim 0 tested: hit at y = 1.8, t = 3.1,
 *                       beyond this cell's exit 3: not yet the answer, walk on
 *   (2,1,0) [3, 3.5]   tMax (4, 3.5, ∞) → y; prim 0 skipped by the mailbox;
 *                       min_t = 3.1 ≤ 3.5: the hit is in this cell, stop.
 * Prim 2 is never tested. */
static const char *walk_json =
    "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
    "{\"type\": \"box\", \"min\": [1.5, 1.8, 0.2], \"max\": [2.5, 1.95, 0.8]},"
    "{\"type\": \"sphere\", \"center\": [0.25, 0.25, 0.5], \"radius\": 0.25},"
    "{\"type\": \"sphere\", \"center\": [3.5, 3.5, 0.5], \"radius\": 0.5}]}";

static void check_hand_walk(const cJSON *doc)
{
    const double eps = 1e-7;   /* the grid's box is padded by ~1e-9 */
    cJSON *setup = rs_t_nth_step(doc, "grid.setup", 0);
    assert_non_null(setup);
    assert_true(rs_t_true(setup, "hit"));
    RS_ASSERT_NEAR(rs_t_num(setup, "t_entry"), 1.0, eps);
    RS_ASSERT_NEAR(rs_t_at(setup, "P", 1), 0.75, eps);
    RS_ASSERT_NEAR(rs_t_at(setup, "resolution", 0), 4, 0);
    RS_ASSERT_NEAR(rs_t_at(setup, "cell_size", 0), 1.0, eps);
    RS_ASSERT_NEAR(rs_t_at(setup, "tMax", 0), 2.0, eps);
    RS_ASSERT_NEAR(rs_t_at(setup, "tMax", 1), 1.5, eps);
    RS_ASSERT_NEAR(rs_t_at(setup, "tDelta", 1), 2.0, eps);
    assert_int_equal(rs_t_count(doc, "grid.cell"), 4);
    const int cells[4][2] = {{0, 0}, {0, 1}, {1, 1}, {2, 1}};
    const double t_in[4] = {1, 1.5, 2, 3}, t_out[4] = {1.5, 2, 3, 3.5}, tmx[4] = {2, 2, 3, 4}, tmy[4] = {1.5, 3.5, 3.5, 3.5};
    const char *next[4] = {"y", "x", "x", "y"};
    const char *decision[4] = {"next", "next", "next", "stop"};
    const int tested[4] = {1, 0, 1, 0}, skipped[4] = {0, 0, 0, 1};
    for (int c = 0; c < 4; c++) {
        cJSON *s = rs_t_nth_step(doc, "grid.cell", c);
        RS_ASSERT_NEAR(rs_t_at(s, "cell", 0), cells[c][0], 0);
        RS_ASSERT_NEAR(rs_t_at(s, "cell", 1), cells[c][1], 0);
        RS_ASSERT_NEAR(rs_t_at(s, "cell", 2), 0, 0);
        RS_ASSERT_NEAR(rs_t_num(s, "t_entry"), t_in[c], eps);
        RS_ASSERT_NEAR(rs_t_num(s, "t_exit"), t_out[c], eps);
        RS_ASSERT_NEAR(rs_t_at(s, "tMax", 0), tmx[c], eps);
        RS_ASSERT_NEAR(rs_t_at(s, "tMax", 1), tmy[c], eps);
        assert_string_equal(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(s, "tMax"), 2)->valuestring, "inf");
        assert_string_equal(rs_t_str(s, "next_axis"), next[c]);
        assert_string_equal(rs_t_str(s, "decision"), decision[c]);
        assert_int_equal(rs_t_len(s, "tested"), tested[c]);
        assert_int_equal(rs_t_len(s, "skipped"), skipped[c]);
    }
    /* The third cell tests prim 0 (t = 3.1 > t_exit = 3: walk on), the fourth skips it. */
    cJSON *third = rs_t_nth_step(doc, "grid.cell", 2), *fourth = rs_t_nth_step(doc, "grid.cell", 3);
    RS_ASSERT_NEAR(rs_t_at(third, "tested", 0), 0, 0);
    RS_ASSERT_NEAR(rs_t_num(third, "min_t"), 3.1, 1e-12);
    assert_false(rs_t_true(third, "hit_in_cell"));
    RS_ASSERT_NEAR(rs_t_at(fourth, "skipped", 0), 0, 0);
    assert_true(rs_t_true(fourth, "hit_in_cell"));
    RS_ASSERT_NEAR(rs_t_num(fourth, "closest"), 0, 0);
    /* Tests nest inside their cell: prim 1's sphere test in the first, the box in the third. */
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "sphere.algebraic", 0), "parent"),
                   rs_t_num(rs_t_nth_step(doc, "grid.cell", 0), "id"), 0);
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "box", 0), "parent"), rs_t_num(third, "id"), 0);
    assert_int_equal(rs_t_count(doc, "sphere.algebraic"), 1);
    assert_int_equal(rs_t_count(doc, "scene.closest"), 2);
}

static void grid_walks_the_cells_the_ray_crosses_in_order_and_stops_at_the_hit(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(walk_json);
    const rs_accel_options opt = {{4, 4, 1}, RS_BSP_AXIS, 0, 0, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_GRID, &opt, (rs_ray){{-1, 0.25, 0.5}, {1, 0.5, 0}}, &hit);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 3.1, 1e-12);
    check_hand_walk(doc);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* The same ray with V.z = −0.0: 1/V.z = −∞, and the z axis must still never be
 * crossed (tMax.z = ∞, not NaN, not −∞): the same four cells. */
static void a_negative_zero_component_walks_the_same_cells(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(walk_json);
    const rs_accel_options opt = {{4, 4, 1}, RS_BSP_AXIS, 0, 0, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_GRID, &opt, (rs_ray){{-1, 0.25, 0.5}, {1, 0.5, -0.0}}, &hit);
    assert_int_equal(hit.prim, 0);
    check_hand_walk(doc);
    cJSON *setup = rs_t_nth_step(doc, "grid.setup", 0);
    assert_string_equal(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(setup, "tMax"), 2)->valuestring, "inf");
    RS_ASSERT_NEAR(rs_t_at(setup, "step", 2), 0, 0);
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* A ray starting inside cell (1,1,0), at (1.5, 1.25, 0.5), along +y: its walk begins
 * there (t_entry 0), crosses y = 2 at t = 0.75, and meets the box's face y = 1.8 at
 * t = 0.55 in the first cell. */
static void a_ray_starting_inside_begins_in_its_own_cell(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(walk_json);
    const rs_accel_options opt = {{4, 4, 1}, RS_BSP_AXIS, 0, 0, 0};
    rs_hit hit;
    cJSON *doc = rs_t_trace_ray_with(scene, RS_ACCEL_GRID, &opt, (rs_ray){{1.5, 1.25, 0.5}, {-0.0, 1, 0}}, &hit);
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 0.55, 1e-12);
    assert_int_equal(rs_t_count(doc, "grid.cell"), 1);
    cJSON *c = rs_t_nth_step(doc, "grid.cell", 0);
    RS_ASSERT_NEAR(rs_t_at(c, "cell", 0), 1, 0);
    RS_ASSERT_NEAR(rs_t_at(c, "cell", 1), 1, 0);
    RS_ASSERT_NEAR(rs_t_num(c, "t_entry"), 0.0, 0);
    RS_ASSERT_NEAR(rs_t_num(c, "t_exit"), 0.75, 1e-7);
    assert_string_equal(rs_t_str(c, "decision"), "stop");
    cJSON_Delete(doc);
    rs_scene_destroy(scene);
}

/* Point location in the 4×4×1 grid: (2.5, 1.9, 0.5) is in cell
 * floor((P − min) / 1) = (2, 1, 0), index 2 + 4·1 = 6, which lists prim 0. */
static void locate_finds_the_cell_by_floor_of_the_cell_coordinates(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(walk_json);
    rs_accel *grid = build(scene, 4, 4, 1);
    rs_error err = {0};
    rs_trace *tr = rs_trace_create(10);
    assert_int_equal(rs_accel_locate(grid, rs_v3(2.5, 1.9, 0.5), NULL, tr, &err), 6);
    assert_int_equal(rs_accel_locate(grid, rs_v3(9, 9, 9), NULL, tr, &err), -1);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    cJSON *s = rs_t_nth_step(doc, "grid.locate", 0);
    RS_ASSERT_NEAR(rs_t_at(s, "cell", 0), 2, 0);
    RS_ASSERT_NEAR(rs_t_at(s, "cell", 1), 1, 0);
    RS_ASSERT_NEAR(rs_t_at(s, "prims", 0), 0, 0);
    assert_int_equal(rs_t_len(s, "prims"), 1);
    cJSON_Delete(doc);
    rs_trace_destroy(tr);
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

/* A ray beside the grid's box tests nothing; planes are tested for every ray. */
static void planes_are_tested_for_every_ray_and_a_ray_beside_the_grid_tests_nothing_else(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(
        "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1},"
        "{\"type\": \"plane\", \"normal\": [0, 1, 0], \"d\": 3}]}");
    rs_accel *grid = build(scene, 0, 0, 0);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_stats stats = {0};
    rs_hit hit;
    const rs_ray ray = {{5, 0, 5}, {0, -1, 0}};   /* beside the sphere's box, down to the floor y = −3 */
    assert_true(rs_accel_intersect(grid, &ray, INFINITY, &m, "primary", &hit, &stats, NULL));
    assert_int_equal(hit.prim, 1);
    RS_ASSERT_NEAR(hit.t, 3.0, 1e-15);
    assert_int_equal(stats.prim_tests, 1);
    assert_int_equal(stats.node_visits, 0);
    rs_accel_destroy(grid);
    /* Only a plane: no cells at all. */
    rs_scene_destroy(scene);
    scene = rs_t_parse_scene("{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
                  "{\"type\": \"plane\", \"normal\": [0, 1, 0], \"d\": 3}]}");
    grid = build(scene, 0, 0, 0);
    int n[3];
    assert_false(rs_grid_resolution(grid->grid, n));
    assert_true(rs_accel_intersect(grid, &ray, INFINITY, &m, "primary", &hit, NULL, NULL));
    assert_int_equal(hit.prim, 0);
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

/* A primitive spanning many cells is tested once per ray: a long thin box along x
 * over a 16×1×1 grid, and a ray down its length from outside. */
static void a_primitive_spanning_cells_is_tested_once_per_ray(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(
        "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
        "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [16, 1, 1]}]}");
    rs_accel *grid = build(scene, 16, 1, 1);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    /* From inside the box, along +x: the box's exit face x = 16 is the hit (t = 15.5),
     * found in the first cell and confirmed only in the last one, [15, 16]: 16 cells
     * walked, each listing the box, and the box tested once. */
    rs_stats stats = {0};
    rs_hit hit;
    const rs_ray ray = {{0.5, 0.5, 0.5}, {1, 0, 0}};
    assert_true(rs_accel_intersect(grid, &ray, INFINITY, &m, "primary", &hit, &stats, NULL));
    assert_int_equal(hit.prim, 0);
    RS_ASSERT_NEAR(hit.t, 15.5, 1e-12);
    assert_int_equal(stats.node_visits, 16);
    assert_int_equal(stats.prim_tests, 1);
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

/* ---- the indexing ---------------------------------------------------------------------- */

/* A 4×4×1 grid over [0,4]²×[0,1] (two corner boxes fix it; cells 1 wide, to within
 * the box's padding of ~1e-8) and the triangle (0.5,0.5) (3.5,0.5) (0.5,3.5) at
 * z = 0.5, prim 2. Its box covers all 16 cells, but it lies where x ≥ 0.5, y ≥ 0.5
 * and x + y ≤ 4: cell (i, j) meets it when its nearest corner does, max(i, 0.5) +
 * max(j, 0.5) ≤ 4, that is i + j ≤ 4. The cells (3,1), (2,2) and (1,3) touch it only
 * at a corner, a point of its long edge: listed (touching is meeting, and the
 * padding's few 1e-9 stay within the margin). The three with i + j ≥ 5 are not
 * (tribox.h: the separating axis is the long edge's normal). */
static void a_triangle_is_listed_in_the_cells_it_meets_and_touches_only(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(
        "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
        "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [0.25, 0.25, 1]},"
        "{\"type\": \"box\", \"min\": [3.75, 3.75, 0], \"max\": [4, 4, 1]},"
        "{\"type\": \"triangle\", \"vertices\": [[0.5, 0.5, 0.5], [3.5, 0.5, 0.5], [0.5, 3.5, 0.5]]}]}");
    rs_accel *grid = build(scene, 4, 4, 1);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            int count = 0;
            const rs_cell_ref *prims = rs_grid_cell_prims(grid->grid, i, j, 0, &count);
            bool listed = false;
            for (int k = 0; k < count; k++) listed = listed || prims[k].prim == 2;
            if (listed != (i + j <= 4)) fail_msg("cell (%d, %d): the triangle is %slisted", i, j, listed ? "" : "not ");
        }
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

/* ---- the resolution ------------------------------------------------------------------- */

/* Lecture: cells ∝ primitives, per axis in proportion to the extent. 16 spheres of
 * radius 0.5 whose bounds make a box 8×4×2: λ·N = 4·16 = 64 cells,
 * k = ∛(64 / (8·4·2)) = 1 cell per unit, so 8×4×2. */
static void the_heuristic_gives_about_lambda_cells_per_primitive_in_proportion_to_the_extent(void **state)
{
    (void)state;
    char json[4096];
    int len = snprintf(json, sizeof json, "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": [");
    for (int k = 0; k < 16; k++) {
        const double x = 0.5 + (7.0 * (k % 8) / 7.0), y = 0.5 + (3.0 * (k / 8)), z = 0.5 + (k % 2);
        len += snprintf(json + len, sizeof json - (size_t)len, "%s{\"type\": \"sphere\", \"center\": [%.17g, %.17g, %.17g], \"radius\": 0.5}",
                        k > 0 ? "," : "", x, y, z);
    }
    snprintf(json + len, sizeof json - (size_t)len, "]}");
    rs_scene *scene = rs_t_parse_scene(json);
    rs_accel *grid = build(scene, 0, 0, 0);
    int n[3];
    assert_true(rs_grid_resolution(grid->grid, n));
    assert_int_equal(n[0], 8);
    assert_int_equal(n[1], 4);
    assert_int_equal(n[2], 2);
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

/* A flat scene (8 triangles in z = 0, over 4×2): z gets one cell and x, y share
 * λ·N = 32 cells: k = √(32 / 8) = 2 per unit, so 8×4×1. */
static void a_flat_scene_gets_one_cell_across_and_shares_the_rest(void **state)
{
    (void)state;
    char json[4096];
    int len = snprintf(json, sizeof json, "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": [");
    for (int k = 0; k < 8; k++) {
        const double x = k % 4, y = k / 4;
        len += snprintf(json + len, sizeof json - (size_t)len,
                        "%s{\"type\": \"triangle\", \"vertices\": [[%g, %g, 0], [%g, %g, 0], [%g, %g, 0]]}", k > 0 ? "," : "",
                        x, y, x + 1, y, x + 1, y + 1);
    }
    snprintf(json + len, sizeof json - (size_t)len, "]}");
    rs_scene *scene = rs_t_parse_scene(json);
    rs_accel *grid = build(scene, 0, 0, 0);
    int n[3];
    assert_true(rs_grid_resolution(grid->grid, n));
    assert_int_equal(n[0], 8);
    assert_int_equal(n[1], 4);
    assert_int_equal(n[2], 1);
    rs_accel_destroy(grid);
    rs_scene_destroy(scene);
}

static void a_too_fine_grid_res_is_a_usage_error(void **state)
{
    (void)state;
    rs_scene *scene = rs_t_parse_scene(walk_json);
    rs_error err = {0};
    const rs_accel_options opt = {{4096, 4096, 2}, RS_BSP_AXIS, 0, 0, 0};
    assert_null(rs_accel_build_with(scene, RS_ACCEL_GRID, &opt, &err));
    assert_int_equal(err.status, 2);
    assert_string_equal(err.msg, "--grid-res 4096,4096,2 is 33554432 cells, more than the 16777216 allowed");
    rs_scene_destroy(scene);
}

/* ---- exactness against brute force on lattice scenes ----------------------------------- */

/* Primitives on the integer lattice of [0,4]³: triangles with lattice vertices,
 * boxes with lattice corners, spheres centred on lattice points with radius ½
 * (tangent to the lattice planes). With a 4×4×4 grid the cell boundaries are the
 * lattice planes (to within the box's padding). */
static rs_scene *lattice_scene(uint64_t seed)
{
    rs_rng rng = {seed};
    char *json = malloc(1 << 16);
    int len = snprintf(json, 1 << 16, "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
                                      "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [0.5, 0.5, 0.5]},"
                                      "{\"type\": \"box\", \"min\": [3.5, 3.5, 3.5], \"max\": [4, 4, 4]}");
    for (int k = 0; k < 40; k++) {
        int v[3][3];
        for (;;) {
            for (int c = 0; c < 3; c++)
                for (int a = 0; a < 3; a++) v[c][a] = (int)(rs_rng_uniform(&rng) * 5);
            const rs_vec3 A = rs_v3(v[0][0], v[0][1], v[0][2]), B = rs_v3(v[1][0], v[1][1], v[1][2]),
                          C = rs_v3(v[2][0], v[2][1], v[2][2]);
            if (rs_length(rs_cross(rs_sub(B, A), rs_sub(C, A))) > 0.0) break;
        }
        len += snprintf(json + len, (size_t)(1 << 16) - (size_t)len,
                        ",{\"type\": \"triangle\", \"vertices\": [[%d, %d, %d], [%d, %d, %d], [%d, %d, %d]]}", v[0][0], v[0][1],
                        v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2]);
    }
    for (int k = 0; k < 8; k++) {
        const int x = (int)(rs_rng_uniform(&rng) * 4), y = (int)(rs_rng_uniform(&rng) * 4), z = (int)(rs_rng_uniform(&rng) * 4);
        len += snprintf(json + len, (size_t)(1 << 16) - (size_t)len,
                        ",{\"type\": \"box\", \"min\": [%d, %d, %d], \"max\": [%d, %d, %d]}"
                        ",{\"type\": \"sphere\", \"center\": [%d, %d, %d], \"radius\": 0.5}",
                        x, y, z, x + 1, y + 1 + (k % 2), z + 1, 4 - x, y, 4 - z);
    }
    snprintf(json + len, (size_t)(1 << 16) - (size_t)len, ",{\"type\": \"plane\", \"normal\": [0, 1, 0], \"d\": 1}]}");
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    return scene;
}


/* Rays a grid finds hard. `grid` gives the exact cell boundaries the walk computes. */
static rs_ray hard_ray(const rs_grid *grid, rs_rng *rng, int kind)
{
    int n[3];
    rs_grid_resolution(grid, n);
    rs_vec3 lo, hi;
    rs_grid_cell_box(grid, (int)(rs_rng_uniform(rng) * (n[0] + 1)), (int)(rs_rng_uniform(rng) * (n[1] + 1)),
                     (int)(rs_rng_uniform(rng) * (n[2] + 1)), &lo, &hi);
    const int lat[3] = {(int)(rs_rng_uniform(rng) * 5), (int)(rs_rng_uniform(rng) * 5), (int)(rs_rng_uniform(rng) * 5)};
    const double sign = rs_rng_uniform(rng) < 0.5 ? -1.0 : 1.0;
    const int axis = (int)(rs_rng_uniform(rng) * 3);
    rs_ray r;
    switch (kind % 6) {
    case 0:   /* along a lattice line (edges of cells, boxes and triangles), from outside */
        r.P0 = rs_v3(lat[0], lat[1], lat[2]);
        r.V = rs_v3(rs_t_signed_zero(rng), rs_t_signed_zero(rng), rs_t_signed_zero(rng));
        if (axis == 0) { r.P0.x = sign > 0 ? -1.0 : 5.0; r.V.x = sign; }
        if (axis == 1) { r.P0.y = sign > 0 ? -1.0 : 5.0; r.V.y = sign; }
        if (axis == 2) { r.P0.z = sign > 0 ? -1.0 : 5.0; r.V.z = sign; }
        break;
    case 1:   /* in a computed cell-boundary plane, oblique within it */
        r.P0 = rs_v3(rs_rng_range(rng, -1, 5), rs_rng_range(rng, -1, 5), rs_rng_range(rng, -1, 5));
        r.V = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
        if (axis == 0) { r.P0.x = lo.x; r.V.x = rs_t_signed_zero(rng); }
        if (axis == 1) { r.P0.y = lo.y; r.V.y = rs_t_signed_zero(rng); }
        if (axis == 2) { r.P0.z = lo.z; r.V.z = rs_t_signed_zero(rng); }
        break;
    case 2:   /* along a computed cell edge (two boundary coordinates), axis-aligned */
        r.P0 = lo;
        r.V = rs_v3(rs_t_signed_zero(rng), rs_t_signed_zero(rng), rs_t_signed_zero(rng));
        if (axis == 0) { r.P0.x = rs_rng_range(rng, -1, 5); r.V.x = sign; }
        if (axis == 1) { r.P0.y = rs_rng_range(rng, -1, 5); r.V.y = sign; }
        if (axis == 2) { r.P0.z = rs_rng_range(rng, -1, 5); r.V.z = sign; }
        break;
    case 3:   /* from inside the grid, anywhere, any direction */
        r.P0 = rs_v3(rs_rng_range(rng, 0, 4), rs_rng_range(rng, 0, 4), rs_rng_range(rng, 0, 4));
        r.V = rs_normalize(rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1)));
        break;
    case 4:   /* from a lattice point (a vertex, a corner of cells) to another */
        r.P0 = rs_v3(lat[0], lat[1], lat[2]);
        r.V = rs_sub(rs_v3((int)(rs_rng_uniform(rng) * 5), (int)(rs_rng_uniform(rng) * 5), (int)(rs_rng_uniform(rng) * 5)), r.P0);
        if (rs_length(r.V) == 0.0) r.V = rs_v3(1, 1, 1);
        break;
    default:  /* from outside through a lattice point */
        r.P0 = rs_v3(rs_rng_range(rng, -6, 10), rs_rng_range(rng, -6, 10), rs_rng_range(rng, -6, 10));
        r.V = rs_normalize(rs_sub(rs_v3(lat[0], lat[1], lat[2]), r.P0));
        break;
    }
    return r;
}

static void compare_with_list(int nx, int ny, int nz, int n_rays)
{
    const rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_EDGES};
    for (uint64_t seed = 11; seed <= 14; seed++) {
        rs_scene *scene = lattice_scene(seed);
        rs_error err = {0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *grid = build(scene, nx, ny, nz);
        rs_rng rng = {seed * 31};
        int hits = 0;
        for (int k = 0; k < n_rays; k++) {
            const rs_ray ray = hard_ray(grid->grid, &rng, k);
            const double t_max = (k % 5 == 4) ? rs_rng_range(&rng, 0.5, 4) : INFINITY;
            rs_hit want, got;
            rs_accel_intersect(list, &ray, t_max, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(grid, &ray, t_max, &m, "primary", &got, NULL, NULL);
            hits += want.prim >= 0;
            char what[64];
            snprintf(what, sizeof what, "grid %d,%d,%d seed %llu", nx, ny, nz, (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, "grid", what, &ray, k);
        }
        assert_true(hits > n_rays / 4);
        rs_accel_destroy(grid);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

static void rays_along_cell_boundaries_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_with_list(4, 4, 4, 20000);   /* boundaries on the lattice */
    compare_with_list(0, 0, 0, 20000);   /* the heuristic */
    compare_with_list(8, 8, 8, 20000);   /* boundaries on and between lattice planes */
    compare_with_list(7, 5, 3, 20000);   /* boundaries off the lattice */
}

static void a_one_cell_grid_finds_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_with_list(1, 1, 1, 10000);
}

static void a_very_fine_grid_finds_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_with_list(160, 160, 160, 4000);
    compare_with_list(1000, 1, 3, 4000);
}

static void compare_overlap_with_list(int nx, int ny, int nz, int n_rays)
{
    for (uint64_t seed = 31; seed <= 34; seed++) {
        rs_scene *scene = rs_t_overlap_scene(seed, 4, 120);
        rs_error err = {0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *grid = build(scene, nx, ny, nz);
        rs_rng rng = {seed * 7};
        int hits = 0;
        for (int k = 0; k < n_rays; k++) {
            const rs_methods m = {RS_SPHERE_GEOMETRIC, k % 4 == 3 ? RS_TRIANGLE_BARYCENTRIC : RS_TRIANGLE_EDGES};
            const rs_ray ray = k % 3 == 0 ? hard_ray(grid->grid, &rng, k / 3) : rs_t_ray_at_triangle(scene, &rng, -6, 10, 7);
            rs_hit want, got;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(grid, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            hits += want.prim >= 0;
            char what[64];
            snprintf(what, sizeof what, "grid %d,%d,%d seed %llu", nx, ny, nz, (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, "grid", what, &ray, k);
        }
        assert_true(hits > n_rays / 4);
        rs_accel_destroy(grid);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

/* The exact-overlap indexing (tribox.h) and the four-triangle test with per-triangle
 * records against brute force: rays at triangles' vertices and edges where they touch
 * cell boundaries, along those boundaries, with ±0 components, at resolutions whose
 * boundaries are the lattice planes or not. */
static void triangles_touching_cells_at_a_vertex_edge_or_face_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    compare_overlap_with_list(4, 4, 4, 12000);   /* boundaries on the lattice */
    compare_overlap_with_list(8, 8, 8, 8000);
    compare_overlap_with_list(0, 0, 0, 8000);    /* the heuristic */
    compare_overlap_with_list(7, 5, 3, 8000);    /* boundaries off the lattice */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grid_walks_the_cells_the_ray_crosses_in_order_and_stops_at_the_hit),
        cmocka_unit_test(a_negative_zero_component_walks_the_same_cells),
        cmocka_unit_test(a_ray_starting_inside_begins_in_its_own_cell),
        cmocka_unit_test(locate_finds_the_cell_by_floor_of_the_cell_coordinates),
        cmocka_unit_test(planes_are_tested_for_every_ray_and_a_ray_beside_the_grid_tests_nothing_else),
        cmocka_unit_test(a_primitive_spanning_cells_is_tested_once_per_ray),
        cmocka_unit_test(a_triangle_is_listed_in_the_cells_it_meets_and_touches_only),
        cmocka_unit_test(the_heuristic_gives_about_lambda_cells_per_primitive_in_proportion_to_the_extent),
        cmocka_unit_test(a_flat_scene_gets_one_cell_across_and_shares_the_rest),
        cmocka_unit_test(a_too_fine_grid_res_is_a_usage_error),
        cmocka_unit_test(rays_along_cell_boundaries_find_the_hit_of_brute_force),
        cmocka_unit_test(a_one_cell_grid_finds_the_hit_of_brute_force),
        cmocka_unit_test(a_very_fine_grid_finds_the_hit_of_brute_force),
        cmocka_unit_test(triangles_touching_cells_at_a_vertex_edge_or_face_find_the_hit_of_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

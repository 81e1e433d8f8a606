/* test_accel.c: every accelerator returns exactly the hit of brute force (src/accel/):
 * the same primitive and the same t, bit for bit, on seeded random scenes and rays,
 * including axis-aligned rays with ±0 components, rays through vertices and edges,
 * and rays starting inside the boxes. */
#include "accel_util.h"
#include "test_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../src/accel/accel.h"
#include "../src/render.h"
#include "../src/scene.h"

static const rs_accel_kind kinds[] = {RS_ACCEL_BOUNDS, RS_ACCEL_BVH, RS_ACCEL_GRID, RS_ACCEL_OCTREE, RS_ACCEL_BSP};
#define N_KINDS ((int)(sizeof kinds / sizeof kinds[0]))

/* A random scene as JSON: spheres, triangles (some sharing edges in strips), planes. */
static char *random_scene(rs_rng *rng, int n_spheres, int n_strips, int n_planes)
{
    size_t cap = 1 << 20, len = 0;
    char *s = malloc(cap);
    len += (size_t)snprintf(s + len, cap - len,
                            "{\"camera\": {\"eye\": [0, 0, 12], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]},"
                            " \"objects\": [");
    const char *sep = "";
    for (int k = 0; k < n_spheres; k++) {
        len += (size_t)snprintf(s + len, cap - len, "%s{\"type\": \"sphere\", \"center\": [%.17g, %.17g, %.17g], \"radius\": %.17g}",
                                sep, rs_rng_range(rng, -5, 5), rs_rng_range(rng, -5, 5), rs_rng_range(rng, -5, 5),
                                rs_rng_range(rng, 0.05, 1.5));
        sep = ",";
    }
    for (int k = 0; k < n_strips; k++) {
        /* A strip of 6 triangles on a random plane-ish sheet: neighbours share edges exactly. */
        double x0 = rs_rng_range(rng, -5, 4), y0 = rs_rng_range(rng, -5, 4), z0 = rs_rng_range(rng, -5, 5);
        double dz = rs_rng_range(rng, -0.5, 0.5), w = rs_rng_range(rng, 0.2, 1.0);
        for (int q = 0; q < 3; q++) {
            double xa = x0 + (q * w), xb = xa + w;
            len += (size_t)snprintf(s + len, cap - len,
                                    "%s{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}"
                                    ",{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}",
                                    sep, xa, y0, z0 + (q * dz), xb, y0, z0 + ((q + 1) * dz), xb, y0 + w, z0 + ((q + 1) * dz),
                                    xa, y0, z0 + (q * dz), xb, y0 + w, z0 + ((q + 1) * dz), xa, y0 + w, z0 + (q * dz));
            sep = ",";
        }
    }
    /* One of each other kind, at random places: boxes, cylinders, cones, ellipsoids,
     * a convex and a non-convex polygon. */
    for (int k = 0; k < 3; k++) {
        double x = rs_rng_range(rng, -5, 4), y = rs_rng_range(rng, -5, 4), z = rs_rng_range(rng, -5, 4);
        double ax = rs_rng_range(rng, -1, 1), ay = rs_rng_range(rng, -1, 1), az = rs_rng_range(rng, 0.2, 1);
        len += (size_t)snprintf(s + len, cap - len,
            "%s{\"type\": \"box\", \"min\": [%.17g, %.17g, %.17g], \"max\": [%.17g, %.17g, %.17g]}"
            ",{\"type\": \"cylinder\", \"base\": [%.17g, %.17g, %.17g], \"axis\": [%.17g, %.17g, %.17g], \"radius\": %.17g, \"height\": %.17g}"
            ",{\"type\": \"cone\", \"base\": [%.17g, %.17g, %.17g], \"axis\": [%.17g, %.17g, %.17g], \"radius\": %.17g, \"height\": %.17g}"
            ",{\"type\": \"ellipsoid\", \"center\": [%.17g, %.17g, %.17g], \"radii\": [%.17g, %.17g, %.17g]}"
            ",{\"type\": \"polygon\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}"
            ",{\"type\": \"polygon\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}",
            sep, x, y, z, x + 0.5 + rs_rng_uniform(rng), y + 0.5 + rs_rng_uniform(rng), z + 0.5 + rs_rng_uniform(rng),
            -x, y, z, ax, ay, az, rs_rng_range(rng, 0.2, 1), rs_rng_range(rng, 0.3, 2),
            x, -y, z, ay, az, ax, rs_rng_range(rng, 0.2, 1), rs_rng_range(rng, 0.3, 2),
            x, y, -z, rs_rng_range(rng, 0.2, 1.2), rs_rng_range(rng, 0.2, 1.2), rs_rng_range(rng, 0.2, 1.2),
            x, z, y, x + 1, z, y, x + 1.3, z + 1, y, x - 0.2, z + 0.8, y,
            z, x, y, z + 2, x, y, z + 2, x + 2, y, z + 1.5, x + 2, y, z + 1.5, x + 0.5, y, z, x + 0.5, y);
        sep = ",";
    }
    for (int k = 0; k < n_planes; k++) {
        len += (size_t)snprintf(s + len, cap - len, "%s{\"type\": \"plane\", \"normal\": [%.17g, %.17g, %.17g], \"d\": %.17g}", sep,
                                rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, 6, 9));
        sep = ",";
    }
    snprintf(s + len, cap - len, "]}");
    return s;
}

static rs_vec3 random_unit(rs_rng *rng)
{
    for (;;) {
        rs_vec3 v = rs_v3(rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1), rs_rng_range(rng, -1, 1));
        double l = rs_length(v);
        if (l > 0.1 && l <= 1.0) return rs_scale(v, 1.0 / l);
    }
}

/* A point of primitive k to aim at: a vertex, an edge midpoint, or the centre. */
static rs_vec3 aim_point(const rs_scene *scene, int k, rs_rng *rng)
{
    const rs_shape *s = rs_scene_shape(scene, k);
    if (s != NULL && s->type == RS_SHAPE_SPHERE) return s->u.sphere.O;
    if (s != NULL) {
        /* The corners and centre of its box: edges and vertices of boxes and polygons. */
        rs_vec3 lo, hi;
        rs_prim_bounds(scene, k, &lo, &hi);
        if (!rs_vfinite(lo) || !rs_vfinite(hi)) return rs_v3(0, 0, 0);
        const double u = rs_rng_uniform(rng);
        return u < 0.3 ? lo : u < 0.6 ? hi : rs_scale(rs_add(lo, hi), 0.5);
    }
    const rs_tri *t = &scene->tris[rs_prim_index(scene->prims[k])];
    const rs_vec3 A = scene->vertices[t->v[0]], B = scene->vertices[t->v[1]], C = scene->vertices[t->v[2]];
    switch ((int)(rs_rng_uniform(rng) * 4)) {
    case 0: return A;
    case 1: return B;
    case 2: return rs_scale(rs_add(A, B), 0.5);
    default: return rs_scale(rs_add(rs_add(A, B), C), 1.0 / 3.0);
    }
}

static rs_ray random_ray(const rs_scene *scene, rs_rng *rng, int kind)
{
    rs_ray r;
    r.P0 = rs_v3(rs_rng_range(rng, -7, 7), rs_rng_range(rng, -7, 7), rs_rng_range(rng, -7, 7));
    switch (kind % 4) {
    case 0: r.V = random_unit(rng); break;
    case 1: {
        /* Axis-aligned, with signed zeros in the other components. */
        const int axis = (int)(rs_rng_uniform(rng) * 3);
        const double sign = rs_rng_uniform(rng) < 0.5 ? -1.0 : 1.0;
        const double z0 = rs_rng_uniform(rng) < 0.5 ? -0.0 : 0.0, z1 = rs_rng_uniform(rng) < 0.5 ? -0.0 : 0.0;
        r.V = axis == 0 ? rs_v3(sign, z0, z1) : axis == 1 ? rs_v3(z0, sign, z1) : rs_v3(z0, z1, sign);
        break;
    }
    default: {
        /* Through a vertex, an edge or a centre of a random primitive. */
        rs_vec3 target = aim_point(scene, (int)(rs_rng_uniform(rng) * scene->n_prims), rng);
        rs_vec3 d = rs_sub(target, r.P0);
        r.V = rs_length(d) > 0 ? rs_normalize(d) : random_unit(rng);
        if (kind % 4 == 3) {
            /* And an axis-aligned ray from the target's own x, y plane. */
            r.P0 = rs_v3(target.x, target.y, 9.0);
            r.V = rs_v3(0.0, -0.0, -1.0);
        }
        break;
    }
    }
    return r;
}

static void compare_on_random_rays(uint64_t seed, int n_spheres, int n_strips, int n_planes, int n_rays,
                                   rs_methods m)
{
    rs_rng rng = {seed};
    char *json = random_scene(&rng, n_spheres, n_strips, n_planes);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "random.json", NULL, &err);
    if (scene == NULL) fail_msg("seed %llu: %s: %s", (unsigned long long)seed, err.path, err.msg);
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_accel *acc[N_KINDS];
    for (int a = 0; a < N_KINDS; a++) {
        acc[a] = rs_accel_build(scene, kinds[a], &err);
        assert_non_null(acc[a]);
    }
    int hits = 0;
    for (int k = 0; k < n_rays; k++) {
        const rs_ray ray = random_ray(scene, &rng, k);
        rs_hit want;
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        hits += want.prim >= 0;
        for (int a = 0; a < N_KINDS; a++) {
            rs_hit got;
            rs_accel_intersect(acc[a], &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            char what[32];
            snprintf(what, sizeof what, "seed %llu", (unsigned long long)seed);
            rs_t_assert_same_hit(&got, &want, rs_accel_kind_name(kinds[a]), what, &ray, k);
        }
        /* Shadow-style queries with a finite t_max must agree too. */
        if (k % 8 == 0) {
            const double t_max = rs_rng_range(&rng, 0.5, 10);
            rs_accel_intersect(list, &ray, t_max, &m, "shadow", &want, NULL, NULL);
            for (int a = 0; a < N_KINDS; a++) {
                rs_hit got;
                rs_accel_intersect(acc[a], &ray, t_max, &m, "shadow", &got, NULL, NULL);
                assert_int_equal(got.prim, want.prim);
                assert_memory_equal(&got.t, &want.t, sizeof got.t);
            }
        }
    }
    assert_true(hits > n_rays / 10);
    for (int a = 0; a < N_KINDS; a++) rs_accel_destroy(acc[a]);
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
    free(json);
}

static void accelerators_match_brute_force_on_spheres_and_triangles(void **state)
{
    (void)state;
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    for (uint64_t seed = 1; seed <= 8; seed++) compare_on_random_rays(seed * 7919, 20, 15, seed % 3, 62500, m);
}

static void accelerators_match_brute_force_with_the_other_methods(void **state)
{
    (void)state;
    const rs_methods m = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC};
    for (uint64_t seed = 1; seed <= 8; seed++) compare_on_random_rays(seed * 104729, 30, 10, 1, 62500, m);
}

/* Exactly coincident primitives (the same sphere twice, the same triangle twice):
 * the hit t is equal, and every accelerator must name the lower index as list does. */
static void ties_at_equal_t_go_to_the_lower_index_everywhere(void **state)
{
    (void)state;
    const char *json =
        "{\"camera\": {\"eye\": [0, 0, 12], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
        "{\"type\": \"sphere\", \"center\": [3, 0, 0], \"radius\": 1},"
        "{\"type\": \"triangle\", \"vertices\": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]]},"
        "{\"type\": \"sphere\", \"center\": [5, 5, 5], \"radius\": 0.5},"
        "{\"type\": \"triangle\", \"vertices\": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]]},"
        "{\"type\": \"sphere\", \"center\": [3, 0, 0], \"radius\": 1}]}";
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "ties.json", NULL, &err);
    assert_non_null(scene);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    const rs_ray rays[2] = {{{0, 0, 12}, {0, 0, -1}}, {{3, 0, 12}, {0, 0, -1}}};
    const int want[2] = {1, 0};
    for (int a = 0; a < RS_ACCEL_COUNT; a++) {
        rs_accel *acc = rs_accel_build(scene, (rs_accel_kind)a, &err);
        if (acc == NULL) continue;   /* not implemented yet */
        for (int r = 0; r < 2; r++) {
            rs_hit hit;
            assert_true(rs_accel_intersect(acc, &rays[r], INFINITY, &m, "primary", &hit, NULL, NULL));
            if (hit.prim != want[r]) fail_msg("%s: ray %d hit prim %d, want %d", rs_accel_kind_name((rs_accel_kind)a), r, hit.prim, want[r]);
        }
        rs_accel_destroy(acc);
    }
    rs_scene_destroy(scene);
}

/* Rays at the grid's vertices, edge midpoints and cell centres (where the edge
 * test's signs are exactly or nearly zero), from random origins and straight down
 * with ±0 components; plus rays whose direction has a component of 1e-30 (untame:
 * the BVH takes its double paths). */
static rs_ray grid_ray(const rs_vec3 *P, int n, double scale, rs_rng *rng, long k)
{
    const int i = (int)(rs_rng_uniform(rng) * n), j = (int)(rs_rng_uniform(rng) * n);
    const rs_vec3 a = P[(j * (n + 1)) + i], b = P[(j * (n + 1)) + i + 1], c = P[((j + 1) * (n + 1)) + i + 1];
    rs_vec3 target;
    switch (k % 5) {
    case 0: target = a; break;
    case 1: target = rs_scale(rs_add(a, b), 0.5); break;
    case 2: target = rs_scale(rs_add(a, c), 0.5); break;   /* on the diagonal both triangles share */
    case 3: target = rs_scale(rs_add(rs_add(a, b), c), 1.0 / 3.0); break;
    default: target = rs_v3(rs_rng_range(rng, -scale, scale), rs_rng_range(rng, -scale, scale), 0.0); break;
    }
    rs_ray r;
    if (k % 7 == 0) {
        r.P0 = rs_v3(target.x, target.y, 2.0 * scale);
        r.V = rs_v3((k % 14 == 0) ? -0.0 : 0.0, (k % 21 == 0) ? -0.0 : 0.0, -1.0);
    } else if (k % 11 == 0) {
        r.P0 = rs_v3(target.x, target.y, 2.0 * scale);
        r.V = rs_normalize(rs_v3(1e-30, -1e-30, -1.0));
    } else {
        r.P0 = rs_v3(rs_rng_range(rng, -2, 2) * scale, rs_rng_range(rng, -2, 2) * scale, rs_rng_range(rng, 0.3, 3) * scale);
        if (k % 13 == 0) {
            /* Starting on a vertex, toward a point off the grid lines: a ray from a vertex
             * along a grid line can lie in the plane of an edge and nearly in a triangle's
             * plane, where the lecture's edge test accepts a t whose point is outside the
             * triangle (two of its signs are 0), beyond any box (pinned: P0 = vertex
             * (−1/6, −1/3, z)·10^12 along (0.87, 0, 0.49) on the 12×12 grid). */
            r.P0 = a;
            target = rs_v3(rs_rng_range(rng, -scale, scale), rs_rng_range(rng, -scale, scale), 0.0);
        }
        const rs_vec3 d = rs_sub(target, r.P0);
        r.V = rs_length(d) > 0.0 ? rs_normalize(d) : rs_v3(0, 0, -1);
    }
    return r;
}

static void compare_on_grid(int n, double scale, int n_rays, uint64_t seed)
{
    rs_vec3 *P = malloc((size_t)(n + 1) * (n + 1) * sizeof *P);
    char *json = rs_t_wavy_scene(n, scale, P, false);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "grid.json", NULL, &err);
    if (scene == NULL) fail_msg("scale %g: %s: %s", scale, err.path, err.msg);
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err), *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
    assert_non_null(bvh);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_rng rng = {seed};
    int hits = 0;
    char what[64];
    snprintf(what, sizeof what, "grid scale %g seed %llu", scale, (unsigned long long)seed);
    for (long k = 0; k < n_rays; k++) {
        const rs_ray ray = grid_ray(P, n, scale, &rng, k);
        rs_hit want, got;
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        rs_accel_intersect(bvh, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
        rs_t_assert_same_hit(&got, &want, "bvh", what, &ray, k);
        hits += want.prim >= 0;
    }
    /* Below RS_T_EPS everything is "behind": tiny scales agree on missing. */
    if (scale >= 1e-3) assert_true(hits > n_rays / 2);
    rs_accel_destroy(bvh);
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
    free(json);
    free(P);
}

/* The BVH decides most triangle tests in float four at a time and falls back on the
 * lecture's test only in doubt (bvh.c, edges4): on a mesh of shared edges and
 * vertices, every hit is still brute force's, bit for bit, t and weights. */
static void bvh_matches_brute_force_on_a_mesh_at_its_vertices_and_edges(void **state)
{
    (void)state;
    compare_on_grid(40, 1.0, 40000, 17);
}

/* Coordinates beyond the float tests' tame range (|x| ≥ 2^40, or nonzero below
 * 2^-60) take the double paths; near its edges the float paths must still agree. */
static void bvh_matches_brute_force_at_every_scale(void **state)
{
    (void)state;
    const double scales[] = {1e-30, 1e-17, 1e-6, 1e5, 1e11, 1e12, 1e13, 1e20};
    for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) compare_on_grid(12, scales[k], 6000, 100 + k);
}

/* The shared bunny, when the meshes are at hand (rs_t_shared_mesh: RAYSTEP_MESHES):
 * camera rays and rays aimed at its vertices and edge midpoints. */
static void bvh_matches_brute_force_on_the_bunny(void **state)
{
    (void)state;
    char obj[1024], json[2048];
    rs_t_shared_mesh("stanford-bunny.obj", obj, sizeof obj);
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [-0.016, 0.11, 0.27], \"towards\": [0, -0.03, -1], \"up\": [0, 1, 0], "
             "\"half_angle\": 22}, \"image\": {\"width\": 64, \"height\": 48}, "
             "\"objects\": [{\"type\": \"mesh\", \"file\": \"%s\"}]}", obj);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "bunny.json", NULL, &err);
    if (scene == NULL) fail_msg("%s: %s", obj, err.msg);
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err), *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_rng rng = {99};
    for (long k = 0; k < 1500; k++) {
        rs_ray ray;
        if (k % 2 == 0) {
            ray.P0 = scene->camera.eye;
            const rs_tri *t = &scene->tris[(int)(rs_rng_uniform(&rng) * scene->n_tris)];
            const rs_vec3 A = scene->vertices[t->v[0]], B = scene->vertices[t->v[1]];
            ray.V = rs_normalize(rs_sub((k % 4 == 0) ? A : rs_scale(rs_add(A, B), 0.5), ray.P0));
        } else {
            ray.P0 = rs_v3(rs_rng_range(&rng, -0.3, 0.3), rs_rng_range(&rng, -0.2, 0.4), rs_rng_range(&rng, -0.3, 0.3));
            ray.V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        }
        rs_hit want, got;
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        rs_accel_intersect(bvh, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
        rs_t_assert_same_hit(&got, &want, "bvh", "bunny", &ray, k);
    }
    rs_accel_destroy(bvh);
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
}

/* Primitive k is a triangle with a vertex coordinate nonzero and below 1e-18 (far
 * below the float edge test's 2^-60 ≈ 8.7e-19). */
static bool has_a_tiny_coordinate(const rs_scene *scene, int k)
{
    const rs_prim p = scene->prims[k];
    if (rs_prim_kind(p) != RS_SHAPE_TRIANGLE) return false;
    const rs_tri *t = &scene->tris[rs_prim_index(p)];
    for (int i = 0; i < 3; i++) {
        const rs_vec3 T = scene->vertices[t->v[i]];
        const double c[3] = {T.x, T.y, T.z};
        for (int a = 0; a < 3; a++)
            if (c[a] != 0.0 && fabs(c[a]) < 1e-18) return true;
    }
    return false;
}

/* The hit is a triangle's, at a point outside it by more than rounding (barycentric
 * weights below −1e-4 or summing above 1 + 1e-4: far beyond the rounding of a
 * weight, 1e-7 here for the smallest triangles). */
static bool outside_its_triangle(const rs_scene *scene, const rs_hit *hit)
{
    if (hit->prim < 0 || rs_prim_kind(scene->prims[hit->prim]) != RS_SHAPE_TRIANGLE) return false;
    return hit->is.alpha < -1e-4 || hit->is.beta < -1e-4 || hit->is.alpha + hit->is.beta > 1 + 1e-4;
}

/* Triangles out of the float edge test's range among ordinary ones (every third of
 * the overlap scene's ordinary triangles has a coordinate of 1e-20): each accelerator
 * decides that per triangle (rs_tri_of_tame), the lecture's test whole for those and
 * four at a time for the rest, and every one finds brute force's hit, bit for bit, on
 * rays at the triangles' vertices and edges. */
static void triangles_out_of_the_float_range_among_others_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    for (uint64_t seed = 51; seed <= 53; seed++) {
        rs_scene *scene = rs_t_overlap_scene(seed, 4, 120);
        rs_error err = {0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *acc[N_KINDS];
        for (int a = 0; a < N_KINDS; a++) assert_non_null(acc[a] = rs_accel_build(scene, kinds[a], &err));
        rs_rng rng = {seed * 5};
        int hits = 0, untame = 0, artefacts = 0;
        for (int k = 0; k < 6000; k++) {
            const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
            const rs_ray ray = rs_t_ray_at_triangle(scene, &rng, -6, 10, 7);
            rs_hit want;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            /* A tiny triangle's edge test far from it (its tolerance grows with the
             * distance over the triangle's size) may accept a point outside it: brute
             * force's artefact, which a structure that culls by place cannot repeat
             * (accel_util.h, rs_t_overlap_scene). Such rays are counted, not compared. */
            if (outside_its_triangle(scene, &want)) {
                artefacts++;
                continue;
            }
            hits += want.prim >= 0;
            untame += want.prim >= 0 && has_a_tiny_coordinate(scene, want.prim);
            char what[32];
            snprintf(what, sizeof what, "seed %llu", (unsigned long long)seed);
            for (int a = 0; a < N_KINDS; a++) {
                rs_hit got;
                rs_accel_intersect(acc[a], &ray, INFINITY, &m, "primary", &got, NULL, NULL);
                rs_t_assert_same_hit(&got, &want, rs_accel_kind_name(kinds[a]), what, &ray, k);
            }
        }
        printf("seed %llu: %d hits, %d on triangles out of range, %d rays not compared\n", (unsigned long long)seed,
               hits, untame, artefacts);
        assert_true(hits > 6000 / 4);
        assert_true(untame > 20);   /* the rays do reach the triangles out of range */
        assert_true(artefacts < 6000 / 200);
        for (int a = 0; a < N_KINDS; a++) rs_accel_destroy(acc[a]);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

/* Whole images: byte-identical for every accelerator, on the lesson scenes. */
static void lesson_images_are_byte_identical_for_every_accelerator(void **state)
{
    (void)state;
    const char *scenes[] = {"lessons/01-first-image/scene.json", "lessons/08-closest-hit/scene.json",
                            "lessons/07-triangle-barycentric/scene.json", "lessons/10-box/scene.json",
                            "lessons/11-quadrics/scene.json", "lessons/12-polygons/scene.json",
                            "lessons/13-triangle-mesh/scene.json"};
    for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        rs_error err = {0};
        rs_scene *scene = rs_scene_load(scenes[s], NULL, &err);
        if (scene == NULL) fail_msg("%s: %s", scenes[s], err.msg);
        rs_render_options opt = {120, 90, 1, 2, {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_EDGES}, false, NULL};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_image want;
        assert_true(rs_render(scene, list, &opt, &want, NULL, &err));
        for (int a = 0; a < N_KINDS; a++) {
            rs_accel *acc = rs_accel_build(scene, kinds[a], &err);
            rs_image got;
            assert_true(rs_render(scene, acc, &opt, &got, NULL, &err));
            assert_memory_equal(got.rgb, want.rgb, 120 * 90 * 3);
            rs_image_free(&got);
            rs_accel_destroy(acc);
        }
        rs_image_free(&want);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

/* A real mesh, the lesson's torus (2304 triangles): bvh and bounds against list on
 * rays through its vertices and edges and at random. */
static void accelerators_match_brute_force_on_a_mesh(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *scene = rs_scene_load("lessons/13-triangle-mesh/scene.json", NULL, &err);
    if (scene == NULL) fail_msg("%s", err.msg);
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_rng rng = {2024};
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    int hits = 0;
    for (int a = 0; a < N_KINDS; a++) {
        rs_accel *acc = rs_accel_build(scene, kinds[a], &err);
        for (int k = 0; k < 6000; k++) {
            const rs_ray ray = random_ray(scene, &rng, k);
            rs_hit want, got;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            rs_accel_intersect(acc, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            rs_t_assert_same_hit(&got, &want, rs_accel_kind_name(kinds[a]), "mesh", &ray, k);
            hits += want.prim >= 0 && want.prim < scene->n_prims - 1;
        }
        rs_accel_destroy(acc);
    }
    assert_true(hits > 2000);
    rs_accel_destroy(list);
    rs_scene_destroy(scene);
}

/* Fans of 10^5 triangles sharing a vertex (issue 19: the octree took 584 MB for 10^3
 * of them, the BSP build n²): every structure stays within a bound on its references
 * and its bytes, and finds the hit of brute force. The octree and the BSP tree hold
 * less than 64 bytes a triangle more than the BVH (their own byte counts,
 * rs_accel_memory); the octree lists at most 8 references a primitive (its first
 * tree's cap, octree_build.c), the grid at most its budget of 32 (grid_build.c). */
static void fans_of_triangles_sharing_a_vertex_stay_small_and_exact(void **state)
{
    (void)state;
    const int n = 100000;
    const char *names[] = {"flat", "tilted", "around"};
    for (int kind = RS_T_FAN_FLAT; kind <= RS_T_FAN_AROUND; kind++) {
        rs_scene *scene = rs_t_fan_scene(n, kind);
        rs_error err = {0};
        rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
        rs_accel *bvh = rs_accel_build(scene, RS_ACCEL_BVH, &err);
        assert_non_null(bvh);
        const double bvh_bytes = (double)rs_accel_memory(bvh);
        const rs_accel_options axis = {{0, 0, 0}, RS_BSP_AXIS, 0, 0, 0}, autop = {{0, 0, 0}, RS_BSP_AUTO, 0, 0, 0};
        rs_accel *grid = rs_accel_build(scene, RS_ACCEL_GRID, &err);
        rs_accel *oct = rs_accel_build(scene, RS_ACCEL_OCTREE, &err);
        rs_accel *bsp = rs_accel_build_with(scene, RS_ACCEL_BSP, &axis, &err);
        rs_accel *bsp_auto = rs_accel_build_with(scene, RS_ACCEL_BSP, &autop, &err);
        rs_accel *const built[] = {grid, oct, bsp, bsp_auto};
        const char *built_names[] = {"grid", "octree", "bsp", "bsp auto"};
        for (int b = 0; b < 4; b++) {
            if (built[b] == NULL) fail_msg("%s fan: %s not built: %s", names[kind], built_names[b], err.msg);
            printf("%s fan of %d: %s %.1f bytes a triangle, %.2f references a primitive (bvh %.1f bytes)\n",
                   names[kind], n, built_names[b], (double)rs_accel_memory(built[b]) / n,
                   rs_t_describe_num(built[b], "references") / n, bvh_bytes / n);
        }
        assert_true(rs_t_describe_num(oct, "references") <= (8.0 * n) + 65536);
        assert_true(rs_t_describe_num(grid, "references") <= 32.0 * n);
        for (int b = 1; b < 4; b++)
            if (!((double)rs_accel_memory(built[b]) - bvh_bytes < 64.0 * n))
                fail_msg("%s fan: %s holds %.1f bytes a triangle more than the bvh", names[kind], built_names[b],
                         ((double)rs_accel_memory(built[b]) - bvh_bytes) / n);
        const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
        rs_rng rng = {1900 + (uint64_t)kind};
        int hits = 0;
        for (long k = 0; k < 40; k++) {
            const rs_ray ray = rs_t_ray_at_triangle(scene, &rng, -2, 2, 3);
            rs_hit want, got;
            rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
            hits += want.prim >= 0;
            rs_accel_intersect(bvh, &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            rs_t_assert_same_hit(&got, &want, "bvh", names[kind], &ray, k);
            for (int b = 0; b < 4; b++) {
                rs_accel_intersect(built[b], &ray, INFINITY, &m, "primary", &got, NULL, NULL);
                rs_t_assert_same_hit(&got, &want, built_names[b], names[kind], &ray, k);
            }
        }
        assert_true(hits > 20);   /* the rays do hit the fan */
        for (int b = 0; b < 4; b++) rs_accel_destroy(built[b]);
        rs_accel_destroy(bvh);
        rs_accel_destroy(list);
        rs_scene_destroy(scene);
    }
}

/* Every structure (bounds, bvh, grid, octree, bsp with both kinds of planes) against
 * list on `json`: camera rays from the eye in every direction of the half-space it
 * faces, and rays at the triangles' vertices and edges from a distance of their own
 * size. Returns the number of rays that hit. */
static int compare_all_with_list(const rs_scene *scene, const char *what, int n_rays, uint64_t seed)
{
    rs_error err = {0};
    rs_accel *list = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    const rs_accel_options axis = {{0, 0, 0}, RS_BSP_AXIS, 0, 0, 0}, autop = {{0, 0, 0}, RS_BSP_AUTO, 0, 0, 0};
    rs_accel *acc[6];
    const char *names[6] = {"bounds", "bvh", "grid", "octree", "bsp", "bsp auto"};
    for (int a = 0; a < 4; a++) acc[a] = rs_accel_build(scene, kinds[a], &err);
    acc[4] = rs_accel_build_with(scene, RS_ACCEL_BSP, &axis, &err);
    acc[5] = rs_accel_build_with(scene, RS_ACCEL_BSP, &autop, &err);
    for (int a = 0; a < 6; a++)
        if (acc[a] == NULL) fail_msg("%s: %s not built: %s", what, names[a], err.msg);
    rs_rng rng = {seed};
    int hits = 0;
    for (int k = 0; k < n_rays; k++) {
        rs_ray ray;
        if (k % 2 == 0 || scene->n_tris == 0) {
            ray.P0 = scene->camera.eye;
            ray.V = rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), -rs_rng_range(&rng, 0.05, 1));
            if (k % 10 == 4) ray.V = rs_v3(0.0, -0.0, -1.0);
        } else {
            const rs_tri *t = &scene->tris[(int)(rs_rng_uniform(&rng) * scene->n_tris)];
            const rs_vec3 A = scene->vertices[t->v[0]], B = scene->vertices[t->v[1]], C = scene->vertices[t->v[2]];
            const double w = rs_rng_uniform(&rng) < 0.3 ? 0.0 : rs_rng_uniform(&rng);
            const rs_vec3 target = k % 4 == 1 ? rs_add(rs_scale(A, 1 - w), rs_scale(B, w))
                                              : rs_add(rs_scale(rs_add(A, B), 0.25), rs_scale(C, 0.5));
            const double size = fmax(rs_length(rs_sub(B, A)), rs_length(rs_sub(C, A)));
            ray.V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
            ray.P0 = rs_sub(target, rs_scale(ray.V, size * rs_rng_range(&rng, 0.5, 4)));
        }
        rs_hit want;
        const rs_methods m = {k % 3 == 2 ? RS_SPHERE_GEOMETRIC : RS_SPHERE_ALGEBRAIC,
                              k % 2 == 0 ? RS_TRIANGLE_EDGES : RS_TRIANGLE_BARYCENTRIC};
        if (k % 10 == 6) ray.V = rs_neg(ray.P0);   /* at the origin, from wherever it starts */
        rs_accel_intersect(list, &ray, INFINITY, &m, "primary", &want, NULL, NULL);
        hits += want.prim >= 0;
        for (int a = 0; a < 6; a++) {
            rs_hit got;
            rs_accel_intersect(acc[a], &ray, INFINITY, &m, "primary", &got, NULL, NULL);
            rs_t_assert_same_hit(&got, &want, names[a], what, &ray, k);
        }
    }
    for (int a = 0; a < 6; a++) rs_accel_destroy(acc[a]);
    rs_accel_destroy(list);
    printf("%s: %d of %d rays hit\n", what, hits, n_rays);
    return hits;
}

/* Extents at the ends of what loads (issue 19, item 2). The issue's scenes (a box
 * from −1e308 to 1e308, whose extent overflows: the grid's resolution was NaN and its
 * image black; a sphere of radius 5e-324; a cone whose bounds reach 1e308, where the
 * grid missed half the pixels; triangles at ±1e308) are refused by the loader's
 * working range with a message (status 2), or, if one loads, compared; those at the
 * working range's ends (1e30 and 1e-30, src/range.h) must load and are compared: every
 * structure builds and walks them (without undefined behaviour, under `make asan`) and
 * finds list's hit. */
static void extents_at_the_ends_of_what_loads_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    const char *cam = "\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}";
    const char *issue[] = {
        "{\"type\": \"box\", \"min\": [-1e308, -1e308, -1e308], \"max\": [1e308, 1e308, 1e308]}",
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 5e-324}",
        "{\"type\": \"cone\", \"base\": [1e300, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1e308, \"height\": 1e300}",
        "{\"type\": \"triangle\", \"vertices\": [[-1e308, -1e308, -1], [1e308, -1e308, -1], [0, 1e308, -2]]}",
    };
    const char *edge[] = {
        "{\"type\": \"box\", \"min\": [-1e30, -1e30, -1e30], \"max\": [1e30, 1e30, 1e30]}",
        "{\"type\": \"box\", \"min\": [-1e30, -1e30, -1e30], \"max\": [1e30, 1e30, 1e30]},"
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1}",
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1e-30}",
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1e-30},"
        "{\"type\": \"sphere\", \"center\": [1e-29, 0, 0], \"radius\": 1e-30}",
        "{\"type\": \"cone\", \"base\": [1e30, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1e30, \"height\": 1e30}",
        "{\"type\": \"cone\", \"base\": [1e30, 0, 0], \"axis\": [0, 0, 1], \"radius\": 1e30, \"height\": 1e30},"
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1}",
        "{\"type\": \"triangle\", \"vertices\": [[-1e30, -1e30, -1], [1e30, -1e30, -1], [0, 1e30, -2]]},"
        "{\"type\": \"triangle\", \"vertices\": [[-1, -1, 0], [1, -1, 0], [0, 1, 1]]}",
        "{\"type\": \"triangle\", \"vertices\": [[-1e-30, -1e-30, 0], [1e-30, -1e-30, 0], [0, 1e-30, 1e-30]]},"
        "{\"type\": \"sphere\", \"center\": [0, 0, -1e-28], \"radius\": 1e-30}",
        "{\"type\": \"triangle\", \"vertices\": [[-1e30, -1e30, -1e30], [1e30, -1e30, 1e30], [0, 1e30, 0]]},"
        "{\"type\": \"triangle\", \"vertices\": [[-1e-30, -1e-30, 0], [1e-30, -1e-30, 0], [0, 1e-30, 1e-30]]},"
        "{\"type\": \"sphere\", \"center\": [0, 0, -1], \"radius\": 1e-30}",
        "{\"type\": \"ellipsoid\", \"center\": [0, 0, 0], \"radii\": [1e30, 1, 1e-30]},"
        "{\"type\": \"cylinder\", \"base\": [0, -1e30, 0], \"axis\": [0, 1, 0], \"radius\": 1e-30, \"height\": 1e30}",
    };
    /* From 1e30 away, a structure of size 1e-30: the entry point's cell coordinate,
     * computed from an origin 10^60 cells away, is far beyond a long (the conversion
     * was undefined behaviour) and its rounding far beyond the structure. */
    const char *far_cam = "\"camera\": {\"eye\": [1e30, -1e30, 1e30], \"towards\": [-1, 1, -1], \"up\": [0, 1, 0]}";
    const char *far[] = {
        "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1e-30},"
        "{\"type\": \"triangle\", \"vertices\": [[-1e-30, -1e-30, 0], [1e-30, -1e-30, 0], [0, 1e-30, 1e-30]]}",
        "{\"type\": \"box\", \"min\": [-1e-30, -1e-30, -1e-30], \"max\": [1e-30, 1e-30, 1e-30]},"
        "{\"type\": \"sphere\", \"center\": [1, 1, 1], \"radius\": 1e-30}",
    };
    const int n_issue = (int)(sizeof issue / sizeof issue[0]), n_edge = (int)(sizeof edge / sizeof edge[0]);
    const int n_far = (int)(sizeof far / sizeof far[0]);
    for (int s = 0; s < n_issue + n_edge + n_far; s++) {
        char json[1024];
        if (s < n_issue + n_edge)
            snprintf(json, sizeof json, "{%s, \"objects\": [%s]}", cam, s < n_issue ? issue[s] : edge[s - n_issue]);
        else
            snprintf(json, sizeof json, "{%s, \"objects\": [%s]}", far_cam, far[s - n_issue - n_edge]);
        rs_error err = {0};
        rs_scene *scene = rs_scene_parse(json, "extreme.json", NULL, &err);
        if (scene == NULL) {
            printf("scene %d refused: %s (%s)\n", s, err.msg, err.path);
            if (s >= n_issue) fail_msg("scene %d at the working range's ends does not load: %s", s, err.msg);
            assert_int_equal(err.status, 2);
            continue;
        }
        char what[32];
        snprintf(what, sizeof what, "extreme scene %d", s);
        compare_all_with_list(scene, what, 3000, 700 + (uint64_t)s);
        rs_scene_destroy(scene);
    }
}

/* Triangles of every size from 1e-20 to 1e20 in one scene, each ten times the last,
 * each at a distance of its own size from the origin (issue 19): every structure finds list's hit, with both
 * triangle methods, on rays at each triangle from a distance of its own size. */
static void triangles_from_1e_minus_20_to_1e20_find_the_hit_of_brute_force(void **state)
{
    (void)state;
    char json[16384];
    int len = snprintf(json, sizeof json, "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, "
                                          "\"objects\": [");
    for (int e = -20; e <= 20; e++) {
        const double s = pow(10.0, e), x = 2 * s, y = (e % 3) * s;   /* x from 2s to 3s: apart */
        len += snprintf(json + len, sizeof json - (size_t)len,
                        "%s{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], "
                        "[%.17g, %.17g, %.17g]]}", e == -20 ? "" : ",", x, y, -s, x + s, y, -s * 0.5, x, y + s, 0.0);
    }
    snprintf(json + len, sizeof json - (size_t)len, "]}");
    rs_scene *scene = rs_t_parse_scene(json);
    assert_int_equal(scene->n_tris, 41);
    assert_true(compare_all_with_list(scene, "sizes 1e-20 to 1e20", 20000, 1801) > 2000);
    rs_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(accelerators_match_brute_force_on_spheres_and_triangles),
        cmocka_unit_test(accelerators_match_brute_force_with_the_other_methods),
        cmocka_unit_test(ties_at_equal_t_go_to_the_lower_index_everywhere),
        cmocka_unit_test(accelerators_match_brute_force_on_a_mesh),
        cmocka_unit_test(triangles_out_of_the_float_range_among_others_find_the_hit_of_brute_force),
        cmocka_unit_test(bvh_matches_brute_force_on_a_mesh_at_its_vertices_and_edges),
        cmocka_unit_test(bvh_matches_brute_force_at_every_scale),
        cmocka_unit_test(bvh_matches_brute_force_on_the_bunny),
        cmocka_unit_test(lesson_images_are_byte_identical_for_every_accelerator),
        cmocka_unit_test(fans_of_triangles_sharing_a_vertex_stay_small_and_exact),
        cmocka_unit_test(extents_at_the_ends_of_what_loads_find_the_hit_of_brute_force),
        cmocka_unit_test(triangles_from_1e_minus_20_to_1e20_find_the_hit_of_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

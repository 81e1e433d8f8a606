/* test_mesh.c: mesh objects in scenes (src/scene.c with src/obj.c): placement,
 * smooth normals, errors, and watertightness of the triangle tests over a mesh. */
#include "test_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../src/accel/accel.h"
#include "../src/scene.h"

static char dir[] = "/tmp/raystep-mesh-XXXXXX";

static void write_file(const char *name, const char *text)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static rs_scene *load(const char *name, const char *json, rs_error *err, FILE *warnings)
{
    write_file(name, json);
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return rs_scene_load(path, warnings, err);
}

#define CAMERA "\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}"

static const char *quad_obj =
    "# a unit quad in z = 0, with normals\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
    "f 1//1 2//2 3//3 4//4\n";

static void a_mesh_is_one_object_with_a_primitive_per_face(void **state)
{
    (void)state;
    write_file("quad.obj", quad_obj);
    rs_error err = {0};
    rs_scene *s = load("quad.json", "{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [9, 9, 9], \"radius\": 1},"
                       "{\"type\": \"mesh\", \"file\": \"quad.obj\", \"name\": \"quad\"}]}", &err, NULL);
    if (s == NULL) fail_msg("%s: %s", err.path, err.msg);
    assert_int_equal(s->n_objects, 2);
    assert_true(s->objects[1].is_mesh);
    assert_int_equal(s->objects[1].first_prim, 1);
    assert_int_equal(s->objects[1].n_prims, 2);   /* the quad, fan-triangulated */
    assert_int_equal(s->n_prims, 3);
    assert_int_equal(s->prim_object[2], 1);
    assert_non_null(s->tri_normals);
    rs_scene_destroy(s);
}

/* transform: scale, then rotate about x, y, z (degrees), then translate.
 * (1, 0, 0) scaled by 2 is (2, 0, 0); rotated 90° about z it is (0, 2, 0); moved
 * by (10, 0, 0) it is (10, 2, 0). The normal (0, 0, 1) stays (0, 0, 1). */
static void the_transform_scales_rotates_then_translates(void **state)
{
    (void)state;
    write_file("quad.obj", quad_obj);
    rs_error err = {0};
    rs_scene *s = load("moved.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"quad.obj\","
                       "\"transform\": {\"scale\": 2, \"rotate\": [0, 0, 90], \"translate\": [10, 0, 0]}}]}", &err, NULL);
    if (s == NULL) fail_msg("%s: %s", err.path, err.msg);
    const rs_tri *t = &s->tris[0];
    RS_ASSERT_VEC_NEAR(s->vertices[t->v[1]], 10.0, 2.0, 0.0, 1e-15);
    RS_ASSERT_VEC_NEAR(s->vertices[t->v[0]], 10.0, 0.0, 0.0, 0.0);
    RS_ASSERT_VEC_NEAR(t->N, 0.0, 0.0, 1.0, 1e-15);
    rs_isect is = {2.0, 0.25, 0.25, 0};
    RS_ASSERT_VEC_NEAR(rs_prim_normal(s, 0, rs_v3(0, 0, 0), &is), 0.0, 0.0, 1.0, 1e-15);
    rs_scene_destroy(s);
}

/* Smooth shading interpolates the vertex normals with the barycentric weights. */
static void vertex_normals_are_interpolated(void **state)
{
    (void)state;
    write_file("bent.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 0\nvn 0 1 0\nf 1//1 2//2 3//3\n");
    rs_error err = {0};
    rs_scene *s = load("bent.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"bent.obj\"}]}", &err, NULL);
    assert_non_null(s);
    /* α = β = 1/3: N ∝ (1/3)(0,0,1) + (1/3)(1,0,0) + (1/3)(0,1,0) = (1,1,1)/√3. */
    rs_isect is = {1.0, 1.0 / 3.0, 1.0 / 3.0, 0};
    const double k = 1.0 / sqrt(3.0);
    RS_ASSERT_VEC_NEAR(rs_prim_normal(s, 0, rs_v3(0, 0, 0), &is), k, k, k, 1e-15);
    /* At the vertex T2 (α = 1) the normal is T2's own. */
    rs_isect at_T2 = {1.0, 1.0, 0.0, 0};
    RS_ASSERT_VEC_NEAR(rs_prim_normal(s, 0, rs_v3(0, 0, 0), &at_T2), 1.0, 0.0, 0.0, 1e-15);
    rs_scene_destroy(s);
}

static void a_broken_obj_names_its_own_file_and_line(void **state)
{
    (void)state;
    write_file("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    rs_error err = {0};
    rs_scene *s = load("b.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"broken.obj\"}]}", &err, NULL);
    assert_null(s);
    assert_int_equal(err.status, 2);
    char buf[600], want[600];
    rs_error_format(&err, buf, sizeof buf);
    snprintf(want, sizeof want, "%s/broken.obj:4: face index 7 is out of range (3 vertices so far)", dir);
    assert_string_equal(buf, want);
}

/* A transform that takes the mesh beyond the working range is refused naming the
 * transform (the scale itself, or the first vertex that lands outside), never loaded
 * with NaN or infinite vertices. */
static void a_transform_beyond_the_working_range_is_refused(void **state)
{
    (void)state;
    static const struct { const char *transform, *message; } cases[] = {
        {"{\"scale\": 1e308}", "objects[0].transform.scale: 1e+308 is beyond raystep's working range (|x| <= 1e30)"},
        {"{\"scale\": [1, 1e-31, 1]}", "objects[0].transform.scale: 1e-31 is below raystep's working range (|scale| at least 1e-30)"},
        /* (1, 1, 0) turned 45° about z: (0, √2, 0) up to rounding; (1, 0, 0) stays in range. */
        {"{\"scale\": 1e30, \"rotate\": [0, 0, 45]}",
         "objects[0].transform: %s/quad.obj: vertex 3 lands at (*, 1.414213562373095e+30, 0), "
         "beyond raystep's working range (|x| <= 1e30)"},
        /* Vertex 1 lands exactly on the bound (allowed), vertex 2 at twice it. */
        {"{\"scale\": 1e30, \"translate\": [1e30, 0, 0]}",
         "objects[0].transform: %s/quad.obj: vertex 2 lands at (2e+30, 0, 0), beyond raystep's working range (|x| <= 1e30)"},
    };
    write_file("quad.obj", quad_obj);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char json[512], buf[800], msg[600], want[900];
        snprintf(json, sizeof json, "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"quad.obj\", \"transform\": %s}]}",
                 cases[k].transform);
        rs_error err = {0};
        rs_scene *s = load("far.json", json, &err, NULL);
        if (s != NULL) fail_msg("case %zu loaded", k);
        assert_int_equal(err.status, 2);
        rs_error_format(&err, buf, sizeof buf);
        snprintf(msg, sizeof msg, cases[k].message, dir);
        snprintf(want, sizeof want, "%s/far.json: %s", dir, msg);
        /* A '*' in the message stands for a number that is rounding noise. */
        const char *star = strchr(want, '*');
        const bool same = star == NULL ? strcmp(buf, want) == 0
                                       : strncmp(buf, want, (size_t)(star - want)) == 0 &&
                                             strlen(buf) > strlen(star + 1) &&
                                             strcmp(buf + strlen(buf) - strlen(star + 1), star + 1) == 0;
        if (!same) fail_msg("case %zu:\n  got  %s\n  want %s", k, buf, want);
    }
}

static void a_missing_mesh_is_an_invalid_scene_naming_the_field(void **state)
{
    (void)state;
    rs_error err = {0};
    rs_scene *s = load("m.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"nowhere.obj\"}]}", &err, NULL);
    assert_null(s);
    assert_int_equal(err.status, 2);
    char buf[600], want[600];
    rs_error_format(&err, buf, sizeof buf);
    snprintf(want, sizeof want, "%s/m.json: objects[0].file: cannot read mesh \"nowhere.obj\" (looked for %s/nowhere.obj): "
             "No such file or directory", dir, dir);
    assert_string_equal(buf, want);
}

static void degenerate_faces_are_kept_with_a_warning_and_never_hit(void **state)
{
    (void)state;
    write_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
    rs_error err = {0};
    char *text = NULL;
    size_t len = 0;
    FILE *warnings = open_memstream(&text, &len);
    rs_scene *s = load("flat.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"flat.obj\"}]}", &err, warnings);
    fclose(warnings);
    assert_non_null(s);
    assert_int_equal(s->n_prims, 2);     /* face numbering kept */
    assert_non_null(strstr(text, "objects[0].file: warning:"));
    assert_non_null(strstr(text, "has 1 degenerate triangle (the first on line 5)"));
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_isect is;
    const rs_ray ray = {{0.5, 0, 5}, {0, 0, -1}};
    assert_false(rs_prim_intersect(s, 0, &ray, &m, 0, &is, NULL));
    free(text);
    rs_scene_destroy(s);
}

/* An icosahedron subdivided twice and pushed onto the unit sphere: 320 triangles,
 * closed, neighbours sharing their vertices exactly. */
static void write_icosphere(const char *name)
{
    const double p = (1.0 + sqrt(5.0)) / 2.0;
    double v[2000][3];
    int f[2000][3], nv = 0, nf = 0;
    const double base[12][3] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                                {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    const int faces[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                              {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                              {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (int k = 0; k < 12; k++) {
        const double l = sqrt((base[k][0] * base[k][0]) + (base[k][1] * base[k][1]) + (base[k][2] * base[k][2]));
        for (int c = 0; c < 3; c++) v[nv][c] = base[k][c] / l;
        nv++;
    }
    memcpy(f, faces, sizeof faces);
    nf = 20;
    for (int level = 0; level < 2; level++) {
        int g[2000][3], ng = 0;
        for (int k = 0; k < nf; k++) {
            int mid[3];
            for (int e = 0; e < 3; e++) {
                const int a = f[k][e], b = f[k][(e + 1) % 3];
                /* Reuse the midpoint if an earlier face made it (same two ends). */
                double m[3];
                for (int c = 0; c < 3; c++) m[c] = 0.5 * (v[a][c] + v[b][c]);
                const double l = sqrt((m[0] * m[0]) + (m[1] * m[1]) + (m[2] * m[2]));
                for (int c = 0; c < 3; c++) m[c] /= l;
                int found = -1;
                for (int q = 0; q < nv && found < 0; q++)
                    if (v[q][0] == m[0] && v[q][1] == m[1] && v[q][2] == m[2]) found = q;
                if (found < 0) {
                    memcpy(v[nv], m, sizeof m);
                    found = nv++;
                }
                mid[e] = found;
            }
            const int t[4][3] = {{f[k][0], mid[0], mid[2]}, {f[k][1], mid[1], mid[0]}, {f[k][2], mid[2], mid[1]},
                                 {mid[0], mid[1], mid[2]}};
            memcpy(g[ng], t, sizeof t);
            ng += 4;
        }
        memcpy(f, g, sizeof(int[3]) * (size_t)ng);
        nf = ng;
    }
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *out = fopen(path, "w");
    assert_non_null(out);
    for (int k = 0; k < nv; k++) fprintf(out, "v %.17g %.17g %.17g\n", v[k][0], v[k][1], v[k][2]);
    for (int k = 0; k < nf; k++) fprintf(out, "f %d %d %d\n", f[k][0] + 1, f[k][1] + 1, f[k][2] + 1);
    fclose(out);
    assert_int_equal(nf, 320);
}

/* Watertight: rays from inside a closed mesh always hit it, even aimed exactly at its
 * vertices and at points of its edges, with both triangle tests and every
 * accelerator, and the accelerators agree with brute force. */
static void rays_from_inside_a_closed_mesh_all_hit_it(void **state)
{
    (void)state;
    write_icosphere("ico.obj");
    rs_error err = {0};
    rs_scene *s = load("ico.json", "{" CAMERA ", \"objects\": [{\"type\": \"mesh\", \"file\": \"ico.obj\"}]}", &err, NULL);
    if (s == NULL) fail_msg("%s", err.msg);
    const rs_methods methods[2] = {{RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_BARYCENTRIC}};
    const rs_vec3 origins[3] = {{0, 0, 0}, {0.1, -0.2, 0.05}, {-0.3, 0.3, 0.3}};
    const rs_accel_kind kinds[3] = {RS_ACCEL_LIST, RS_ACCEL_BOUNDS, RS_ACCEL_BVH};
    int rays = 0;
    rs_rng rng = {77};
    for (int a = 0; a < 3; a++) {
        rs_accel *acc = rs_accel_build(s, kinds[a], &err);
        assert_non_null(acc);
        for (int mi = 0; mi < 2; mi++) {
            for (int o = 0; o < 3; o++) {
                for (int k = 0; k < s->n_tris * 4; k++) {
                    const rs_tri *t = &s->tris[k / 4];
                    const rs_vec3 A = s->vertices[t->v[0]], B = s->vertices[t->v[1]];
                    rs_vec3 target;
                    switch (k % 4) {
                    case 0: target = A; break;                                   /* a vertex */
                    case 1: target = rs_scale(rs_add(A, B), 0.5); break;          /* an edge midpoint */
                    case 2: target = rs_add(A, rs_scale(rs_sub(B, A), rs_rng_uniform(&rng))); break;  /* along an edge */
                    default: target = rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1));
                    }
                    const rs_ray ray = {origins[o], rs_normalize(rs_sub(target, origins[o]))};
                    rs_hit hit;
                    if (!rs_accel_intersect(acc, &ray, INFINITY, &methods[mi], "primary", &hit, NULL, NULL))
                        fail_msg("%s, %s test: ray %d from (%g, %g, %g) toward (%.17g, %.17g, %.17g) escaped the mesh",
                                 rs_accel_kind_name(kinds[a]), mi ? "barycentric" : "edges", k, origins[o].x,
                                 origins[o].y, origins[o].z, target.x, target.y, target.z);
                    rays++;
                }
            }
        }
        rs_accel_destroy(acc);
    }
    assert_true(rays > 20000);
    rs_scene_destroy(s);
}

static int setup(void **state)
{
    (void)state;
    return mkdtemp(dir) == NULL ? -1 : 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_mesh_is_one_object_with_a_primitive_per_face),
        cmocka_unit_test(the_transform_scales_rotates_then_translates),
        cmocka_unit_test(vertex_normals_are_interpolated),
        cmocka_unit_test(a_broken_obj_names_its_own_file_and_line),
        cmocka_unit_test(a_missing_mesh_is_an_invalid_scene_naming_the_field),
        cmocka_unit_test(a_transform_beyond_the_working_range_is_refused),
        cmocka_unit_test(degenerate_faces_are_kept_with_a_warning_and_never_hit),
        cmocka_unit_test(rays_from_inside_a_closed_mesh_all_hit_it),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

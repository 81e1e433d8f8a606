/* test_trace.c: trace contents (src/trace.c and every traced function) on
 * hand-computed cases: the lecture's numbers, the pitfall notes, min_t bookkeeping. */
#define TRACE_DUMP_NAME "test_trace"
#include "trace_util.h"

#include <cJSON.h>
#include <stdlib.h>
#include <string.h>
#include "../src/camera.h"
#include "../src/render.h"
#include "../src/scene.h"
#include "../src/trace.h"
#include "../src/trace_scene.h"
#include "../src/fileio.h"

/* Eye at the origin looking down −z, Θ = 45°, a 3×1 image (the lecture's 2D example). */
#define CAMERA "\"camera\": {\"eye\": [0,0,0], \"towards\": [0,0,-1], \"up\": [0,1,0], \"half_angle\": 45}"

typedef struct traced {
    rs_scene *scene;
    cJSON *doc;          /* the printed trace, parsed back */
    rs_vec3 color;       /* the pixel rendered untraced */
    rs_sample first;
} traced;

/* Traces pixel (i, j) of the scene at W×H through brute force, as `raystep trace`
 * does (rs_trace_pixel); color and first are the same pixel rendered untraced. */
static traced trace_pixel(const char *json, int W, int H, int i, int j, rs_methods m)
{
    traced r;
    r.scene = rs_t_parse_scene(json);
    rs_error err = {0};
    rs_accel *accel = rs_accel_build(r.scene, RS_ACCEL_LIST, &err);
    assert_non_null(accel);
    rs_render_options opt = {W, H, 1, 1, m, false, NULL};
    r.doc = rs_t_trace_pixel(r.scene, accel, &opt, i, j);
    r.color = rs_render_pixel(r.scene, accel, &opt, i, j, &r.first, NULL, NULL);
    rs_accel_destroy(accel);
    return r;
}

static void release(traced *r)
{
    cJSON_Delete(r->doc);
    rs_scene_destroy(r->scene);
}

static const rs_methods algebraic_edges = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
static const rs_methods geometric_barycentric = {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC};

/* Lecture 2D example, middle pixel of 3: P1 = (−1, 0, −1), P2 = (1, 0, −1), P = (0, 0, −1). */
static void camera_step_records_P1_P2_P_and_V(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": []}", 3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "camera.ray", 0);
    assert_non_null(s);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s, "parent")));
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0"), 0.0, 0.0, 0.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P1"), -1.0, 0.0, -1.0, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P2"), 1.0, 0.0, -1.0, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P"), 0.0, 0.0, -1.0, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V"), 0.0, 0.0, -1.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "d"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "theta"), 45.0, 0.0);
    /* A miss: the trace's hit is null and the colour is the background (default black). */
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(r.doc, "hit")));
    release(&r);
}

/* Sphere O = (0, 0, −5), r = 1 on the middle ray V = (0, 0, −1):
 * a = 1, b = 2V·(P0 − O) = −10, c = 24, discriminant = 4, t0 = 4, t1 = 6. */
static void algebraic_sphere_step_has_the_lecture_numbers(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "sphere.algebraic", 0);
    assert_non_null(s);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), -10.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), 24.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 4.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 4.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 6.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.0, 0.0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "hit")));
    /* Nested in the primary scene.intersect, which reports the hit. */
    cJSON *loop = rs_t_nth_step(r.doc, "scene.intersect", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "parent"), rs_t_num(loop, "id"), 0.0);
    assert_string_equal(rs_t_str(loop, "purpose"), "primary");
    RS_ASSERT_NEAR(rs_t_num(loop, "t"), 4.0, 0.0);
    cJSON *hit = cJSON_GetObjectItemCaseSensitive(r.doc, "hit");
    RS_ASSERT_NEAR(rs_t_num(hit, "t"), 4.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(hit, "P"), 0.0, 0.0, -4.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(hit, "N"), 0.0, 0.0, 1.0, 0.0);
    release(&r);
}

/* Geometric: L = (0, 0, −5), t_ca = 5, d² = 0, r² = 1, t_hc = 1, t = 4, no early exit. */
static void geometric_sphere_step_has_L_t_ca_d2_t_hc(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1}]}",
                           3, 1, 1, 0, geometric_barycentric);
    cJSON *s = rs_t_nth_step(r.doc, "sphere.geometric", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "L"), 0.0, 0.0, -5.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t_ca"), 5.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "d2"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "r2"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t_hc"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.0, 0.0);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s, "exit")));
    assert_null(rs_t_nth_step(r.doc, "sphere.algebraic", 0));
    release(&r);
}

/* The geometric early-outs: a sphere behind the eye exits on t_ca < 0; one beside
 * the ray on d² > r². */
static void geometric_sphere_step_names_its_early_exit(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,5], \"radius\": 1},"
                           "{\"type\": \"sphere\", \"center\": [3,0,-5], \"radius\": 1}]}",
                           3, 1, 1, 0, geometric_barycentric);
    cJSON *behind = rs_t_nth_step(r.doc, "sphere.geometric", 0);
    cJSON *beside = rs_t_nth_step(r.doc, "sphere.geometric", 1);
    assert_string_equal(rs_t_str(behind, "exit"), "t_ca<0");
    RS_ASSERT_NEAR(rs_t_num(behind, "t_ca"), -5.0, 0.0);
    assert_string_equal(rs_t_str(beside, "exit"), "d2>r2");
    RS_ASSERT_NEAR(rs_t_num(beside, "d2"), 9.0, 1e-12);
    assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(beside, "hit")));
    release(&r);
}

/* Eye inside a sphere of radius 10 centred at (0, 0, 2): L = (0, 0, 2), and along
 * V = (0, 0, −1) t_ca = −2 < 0 while |L|² = 4 < r² = 100. The lecture's early-out
 * would miss; the note says so. d² = 4 − 4 = 0, t_hc = 10, and the far root
 * t1 = −2 + 10 = 8 is the hit. */
static void origin_inside_sphere_gets_the_t_ca_note_and_the_far_root(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,2], \"radius\": 10}]}",
                           3, 1, 1, 0, geometric_barycentric);
    cJSON *s = rs_t_nth_step(r.doc, "sphere.geometric", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "t_ca"), -2.0, 0.0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "inside")));
    assert_true(rs_t_has_note(s, "sphere.t_ca_negative_inside"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 8.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), -12.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetObjectItemCaseSensitive(r.doc, "hit"), "t"), 8.0, 0.0);
    release(&r);
}

/* Floor y = −1 seen along the bottom-row ray of a 1×2 image... simpler: a plane
 * facing the eye, z = −2 (N = (0, 0, 1), d = 2): V·N = −1 and t = 2. */
static void plane_step_has_VdotN_and_t(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"plane\", \"normal\": [0,0,1], \"d\": 2}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "plane", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "VdotN"), -1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "P0dotN"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 2.0, 0.0);
    assert_false(rs_t_has_note(s, "plane.parallel"));
    release(&r);
}

/* The plane x = 5 is parallel to the middle ray V = (0, 0, −1): V·N = 0, a miss
 * with the parallel note. */
static void plane_parallel_to_the_ray_gets_its_note(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"plane\", \"normal\": [1,0,0], \"d\": -5}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "plane", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "VdotN"), 0.0, 0.0);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s, "t")));
    assert_true(rs_t_has_note(s, "plane.parallel"));
    cJSON *c = rs_t_nth_step(r.doc, "scene.closest", 0);
    assert_string_equal(rs_t_str(c, "reason"), "miss");
    release(&r);
}

#define TRIANGLE_FRONT "{\"type\": \"triangle\", \"vertices\": [[-1,-1,-2],[1,-1,-2],[0,1,-2]]}"
#define TRIANGLE_BACK  "{\"type\": \"triangle\", \"vertices\": [[-1,-1,-2],[0,1,-2],[1,-1,-2]]}"

/* Middle ray hits P = (0, 0, −2). For side T1T2 (y = −1): V1 = (−1, −1, −2),
 * V2 = (1, −1, −2), V2 × V1 = (0, 4, −2) → N1 = (0, 2, −1)/√5 and
 * (P − P0)·N1 = (0, 0, −2)·N1 = 2/√5. Sides T2T3 and T3T1 by the same rule give
 * N1 = (−4, −2, −2)/√24·... ; all positive for a triangle facing the eye. */
static void triangle_edges_step_has_each_sides_dot(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [" TRIANGLE_FRONT "]}", 3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "triangle.edges", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P"), 0.0, 0.0, -2.0, 0.0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "facing")));
    cJSON *edges = cJSON_GetObjectItemCaseSensitive(s, "edges");
    assert_int_equal(cJSON_GetArraySize(edges), 3);
    cJSON *e0 = cJSON_GetArrayItem(edges, 0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "V1"), -1.0, -1.0, -2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "V2"), 1.0, -1.0, -2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e0, "N1"), 0.0, 2.0 / sqrt(5.0), -1.0 / sqrt(5.0), 1e-15);
    RS_ASSERT_NEAR(rs_t_num(e0, "dot"), 2.0 / sqrt(5.0), 1e-15);
    /* Side T2T3: V1 = (1, −1, −2), V2 = (0, 1, −2): V2 × V1 = (−4, −2, −1), |·| = √21;
     * (P − P0)·N1 = 2/√21. Side T3T1 mirrors it: (4, −2, −1)/√21, dot 2/√21. */
    cJSON *e1 = cJSON_GetArrayItem(edges, 1), *e2 = cJSON_GetArrayItem(edges, 2);
    RS_ASSERT_VEC_NEAR(rs_t_vec(e1, "N1"), -4.0 / sqrt(21.0), -2.0 / sqrt(21.0), -1.0 / sqrt(21.0), 1e-15);
    RS_ASSERT_NEAR(rs_t_num(e1, "dot"), 2.0 / sqrt(21.0), 1e-15);
    RS_ASSERT_NEAR(rs_t_num(e2, "dot"), 2.0 / sqrt(21.0), 1e-15);
    for (int k = 0; k < 3; k++) assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(edges, k), "inside")));
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "inside")));
    assert_false(rs_t_has_note(s, "triangle.back_facing"));
    release(&r);
}

static void back_facing_triangle_gets_the_one_sided_note(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [" TRIANGLE_BACK "]}", 3, 1, 1, 0, algebraic_edges);
    cJSON *s = rs_t_nth_step(r.doc, "triangle.edges", 0);
    assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(s, "facing")));
    cJSON *edges = cJSON_GetObjectItemCaseSensitive(s, "edges");
    for (int k = 0; k < 3; k++) {
        assert_true(rs_t_num(cJSON_GetArrayItem(edges, k), "dot") < 0.0);
        assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(edges, k), "inside")));
    }
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "inside")));
    assert_true(rs_t_has_note(s, "triangle.back_facing"));
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetObjectItemCaseSensitive(r.doc, "hit"), "t"), 2.0, 0.0);
    release(&r);
}

/* Barycentric, with the slide's α = Area(T1 T2 P) / Area(T1 T2 T3) and
 * β = Area(T1 P T3) / Area(T1 T2 T3): T1 = (−1, −1, −2), T2 = (1, −1, −2),
 * T3 = (0, 1, −2), P = (0, 0, −2). Area = ½|(2,0,0) × (1,2,0)| = 2;
 * Area(T1 T2 P) = ½|(2,0,0) × (1,1,0)| = 1, so α = ½; Area(T1 P T3) =
 * ½|(1,1,0) × (1,2,0)| = ½, so β = ¼; and P = T1 + β(T2 − T1) + α(T3 − T1). */
static void barycentric_step_has_alpha_and_beta(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": [" TRIANGLE_FRONT "]}", 3, 1, 1, 0, geometric_barycentric);
    cJSON *s = rs_t_nth_step(r.doc, "triangle.barycentric", 0);
    assert_non_null(s);
    RS_ASSERT_NEAR(rs_t_num(s, "area"), 2.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "area_alpha"), 1.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "area_beta"), 0.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "alpha"), 0.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "beta"), 0.25, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "gamma"), 0.25, 1e-15);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(s, "inside")));
    /* The weights rebuild P the slide's way: T1 + β(T2 − T1) + α(T3 − T1). */
    const cJSON *T = cJSON_GetObjectItemCaseSensitive(s, "T");
    rs_vec3 Tv[3];
    for (int k = 0; k < 3; k++) {
        const cJSON *v = cJSON_GetArrayItem(T, k);
        Tv[k] = rs_v3(cJSON_GetArrayItem(v, 0)->valuedouble, cJSON_GetArrayItem(v, 1)->valuedouble,
                      cJSON_GetArrayItem(v, 2)->valuedouble);
    }
    const double a = rs_t_num(s, "alpha"), b = rs_t_num(s, "beta");
    const rs_vec3 rebuilt = rs_add(Tv[0], rs_add(rs_scale(rs_sub(Tv[1], Tv[0]), b), rs_scale(rs_sub(Tv[2], Tv[0]), a)));
    const rs_vec3 P = rs_t_vec(s, "P");
    RS_ASSERT_NEAR(rs_length(rs_sub(rebuilt, P)), 0.0, 1e-15);
    release(&r);
}

/* The last step of a pixel's trace is "pixel": the colour GetColor gave (source
 * "shade") or, for a ray that hits nothing, the scene's background (source
 * "background"). The colour is the document's "color", bit for bit. */
static void pixel_step_ends_the_trace_with_shade_or_background(void **state)
{
    (void)state;
    const char *scenes[2] = {
        "{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1}]}",
        "{" CAMERA ", \"background\": [0.25, 0.5, 0.75], \"objects\": [{\"type\": \"sphere\", \"center\": [5,0,-5], \"radius\": 1}]}",
    };
    const char *sources[2] = {"shade", "background"};
    for (int k = 0; k < 2; k++) {
        traced r = trace_pixel(scenes[k], 3, 1, 1, 0, algebraic_edges);
        const cJSON *steps = cJSON_GetObjectItemCaseSensitive(r.doc, "steps");
        const cJSON *last = cJSON_GetArrayItem(steps, cJSON_GetArraySize(steps) - 1);
        assert_string_equal(rs_t_str(last, "kind"), "pixel");
        assert_true(rs_t_null(last, "parent"));
        assert_int_equal(rs_t_count(r.doc, "pixel"), 1);
        assert_string_equal(rs_t_str(last, "source"), sources[k]);
        RS_ASSERT_NEAR(rs_t_num(last, "i"), 1.0, 0.0);
        RS_ASSERT_NEAR(rs_t_num(last, "j"), 0.0, 0.0);
        RS_ASSERT_NEAR(rs_t_num(last, "samples"), 1.0, 0.0);
        RS_ASSERT_NEAR(rs_t_num(last, "hits"), k == 0 ? 1.0 : 0.0, 0.0);
        const rs_vec3 c = rs_t_vec(last, "color"), doc_c = rs_t_vec(r.doc, "color");
        assert_true(c.x == doc_c.x && c.y == doc_c.y && c.z == doc_c.z);
        assert_true(c.x == r.color.x && c.y == r.color.y && c.z == r.color.z);
        if (k == 1) assert_true(c.x == 0.25 && c.y == 0.5 && c.z == 0.75);
        else assert_false(rs_t_null(r.doc, "hit"));
        release(&r);
    }
}

/* A candidate behind the eye (t < 0) is "behind"; one at the eye itself (0 ≤ t ≤ ε)
 * is the self-hit, "self_hit". The plane z = 5 lies behind the eye at the origin
 * looking down −z: t = −(P0·N + d)/(V·N) = −(0 − 5)/(−1) = −5. The plane
 * y + z = 0 holds the eye: t = −(0 + 0)/(V·N) = 0. */
static void behind_the_eye_and_self_hit_are_told_apart(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": ["
                           "{\"type\": \"plane\", \"normal\": [0,0,1], \"d\": -5},"
                           "{\"type\": \"plane\", \"normal\": [0,1,1], \"d\": 0}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *behind = rs_t_nth_step(r.doc, "scene.closest", 0), *at_eye = rs_t_nth_step(r.doc, "scene.closest", 1);
    assert_non_null(behind);
    assert_non_null(at_eye);
    RS_ASSERT_NEAR(rs_t_num(behind, "t"), -5.0, 0.0);
    assert_string_equal(rs_t_str(behind, "reason"), "behind");
    RS_ASSERT_NEAR(rs_t_num(at_eye, "t"), 0.0, 0.0);
    assert_string_equal(rs_t_str(at_eye, "reason"), "self_hit");
    assert_false(rs_t_true(behind, "accepted"));
    assert_false(rs_t_true(at_eye, "accepted"));
    release(&r);
}

/* Four objects on the middle ray, in scene order: a sphere behind the eye (miss: its
 * roots are negative, reason "behind"), a sphere at t = 9 (accepted, min_t 9), one
 * beside the ray (miss), one at t = 4 (accepted, min_t 4), and a plane at t = 20
 * (farther). min_t after each candidate: inf, 9, 9, 4, 4. */
static void closest_hit_records_each_candidate_and_min_t(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"objects\": ["
                           "{\"type\": \"sphere\", \"center\": [0,0,5], \"radius\": 1},"
                           "{\"type\": \"sphere\", \"center\": [0,0,-10], \"radius\": 1},"
                           "{\"type\": \"sphere\", \"center\": [5,0,-10], \"radius\": 1},"
                           "{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1},"
                           "{\"type\": \"plane\", \"normal\": [0,0,1], \"d\": 20}]}",
                           3, 1, 1, 0, algebraic_edges);
    const char *reasons[5] = {"behind", "hit", "miss", "hit", "farther"};
    const double min_t[5] = {INFINITY, 9, 9, 4, 4};
    cJSON *loop = rs_t_nth_step(r.doc, "scene.intersect", 0);
    for (int k = 0; k < 5; k++) {
        cJSON *c = rs_t_nth_step(r.doc, "scene.closest", k);
        assert_non_null(c);
        RS_ASSERT_NEAR(rs_t_num(c, "object"), (double)k, 0.0);
        RS_ASSERT_NEAR(rs_t_num(c, "parent"), rs_t_num(loop, "id"), 0.0);
        assert_string_equal(rs_t_str(c, "reason"), reasons[k]);
        assert_int_equal(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(c, "accepted")), strcmp(reasons[k], "hit") == 0);
        if (isinf(min_t[k])) assert_string_equal(rs_t_str(c, "min_t"), "inf");
        else RS_ASSERT_NEAR(rs_t_num(c, "min_t"), min_t[k], 0.0);
        /* Each candidate's decision directly follows its own test. */
        cJSON *test = rs_t_nth_step(r.doc, k < 4 ? "sphere.algebraic" : "plane", k < 4 ? k : 0);
        RS_ASSERT_NEAR(rs_t_num(c, "id"), rs_t_num(test, "id") + 1.0, 0.0);
    }
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(r.doc, "scene.closest", 0), "t"), -4.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(r.doc, "scene.closest", 4), "t"), 20.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetObjectItemCaseSensitive(r.doc, "hit"), "object"), 3.0, 0.0);
    release(&r);
}

/* A point light at (0, 0, 5) behind the eye lights the sphere's front; with an
 * occluder in between, the shadow ray's own closest-hit search is nested in the
 * shade step and finds it. */
static void shade_step_nests_the_shadow_ray_search(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"ambient\": [0.1, 0.1, 0.1], "
                           "\"lights\": [{\"type\": \"point\", \"position\": [0, 0, 5]},"
                           "             {\"type\": \"directional\", \"direction\": [0, 0, -1], \"color\": [0.5, 0.5, 0.5]}],"
                           "\"objects\": [{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1},"
                           "              {\"type\": \"sphere\", \"center\": [0,0,3], \"radius\": 0.5}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *shade = rs_t_nth_step(r.doc, "shade", 0);
    assert_non_null(shade);
    RS_ASSERT_VEC_NEAR(rs_t_vec(shade, "N"), 0.0, 0.0, 1.0, 0.0);
    cJSON *lights = cJSON_GetObjectItemCaseSensitive(shade, "lights");
    assert_int_equal(cJSON_GetArraySize(lights), 2);
    cJSON *l0 = cJSON_GetArrayItem(lights, 0), *l1 = cJSON_GetArrayItem(lights, 1);
    RS_ASSERT_VEC_NEAR(rs_t_vec(l0, "L"), 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(l0, "NdotL"), 1.0, 0.0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(l0, "shadowed")));
    RS_ASSERT_NEAR(rs_t_num(l0, "blocker"), 1.0, 0.0);
    /* The shadow ray for light 0 starts at P = (0, 0, −4) toward L and stops at the light (t_max = 9). */
    cJSON *shadow = rs_t_nth_step(r.doc, "scene.intersect", 1);
    RS_ASSERT_NEAR(rs_t_num(l0, "shadow_step"), rs_t_num(shadow, "id"), 0.0);
    RS_ASSERT_NEAR(rs_t_num(shadow, "parent"), rs_t_num(shade, "id"), 0.0);
    assert_string_equal(rs_t_str(shadow, "purpose"), "shadow");
    RS_ASSERT_NEAR(rs_t_num(shadow, "t_max"), 9.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(shadow, "t"), 6.5, 1e-15);
    /* The directional light shines along −z, L = (0, 0, 1): also blocked by the small sphere. */
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(l1, "shadowed")));
    /* Both lights blocked: only the ambient term, 0.1 · kd (0.8 default) = 0.08
     * (one rounding of 0.1 × 0.8). */
    RS_ASSERT_VEC_NEAR(rs_t_vec(shade, "color"), 0.08, 0.08, 0.08, 2e-17);
    RS_ASSERT_VEC_NEAR(r.color, 0.08, 0.08, 0.08, 2e-17);
    release(&r);
}

/* Unshadowed: diffuse = I_L kd (N·L) = 0.8, R = 2(N·L)N − L = (0, 0, 1), R·E = 1. */
static void shade_step_has_diffuse_and_reflected_R(void **state)
{
    (void)state;
    traced r = trace_pixel("{" CAMERA ", \"ambient\": [0, 0, 0], \"lights\": [{\"type\": \"point\", \"position\": [0, 0, 5]}],"
                           "\"materials\": {\"shiny\": {\"diffuse\": [0.5, 0.5, 0.5], \"specular\": [0.25, 0.25, 0.25], \"shininess\": 8}},"
                           "\"objects\": [{\"type\": \"sphere\", \"center\": [0,0,-5], \"radius\": 1, \"material\": \"shiny\"}]}",
                           3, 1, 1, 0, algebraic_edges);
    cJSON *shade = rs_t_nth_step(r.doc, "shade", 0);
    cJSON *l0 = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(shade, "lights"), 0);
    assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(l0, "shadowed")));
    RS_ASSERT_VEC_NEAR(rs_t_vec(l0, "diffuse"), 0.5, 0.5, 0.5, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(l0, "R"), 0.0, 0.0, 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(l0, "RdotE"), 1.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(l0, "specular"), 0.25, 0.25, 0.25, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(shade, "color"), 0.75, 0.75, 0.75, 0.0);
    assert_string_equal(rs_t_str(shade, "material"), "shiny");
    release(&r);
}

/* A shadow ray leaving a sphere's surface meets that surface again at t ≈ 0. */
static void self_hit_and_non_unit_notes_appear_where_they_happen(void **state)
{
    (void)state;
    rs_trace *tr = rs_trace_create(100);
    rs_sphere s = {{0, 0, 0}, 1};
    rs_ray from_surface = {{0, 0, 1}, {0, 0, -1}};   /* starts on the sphere, looks in */
    rs_isect is;
    assert_true(rs_sphere_intersect(&s, &from_surface, RS_SPHERE_ALGEBRAIC, 7, &is, tr));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);  /* t0 = 0 is skipped, t1 = 2 */
    rs_ray long_V = {{0, 0, 5}, {0, 0, -2}};
    assert_true(rs_sphere_intersect(&s, &long_V, RS_SPHERE_GEOMETRIC, 7, &is, tr));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    cJSON *alg = rs_t_nth_step(doc, "sphere.algebraic", 0), *geo = rs_t_nth_step(doc, "sphere.geometric", 0);
    assert_true(rs_t_has_note(alg, "ray.self_hit"));
    assert_false(rs_t_has_note(alg, "ray.not_unit"));
    assert_true(rs_t_has_note(geo, "ray.not_unit"));
    RS_ASSERT_NEAR(rs_t_num(alg, "object"), 7.0, 0.0);
    cJSON_Delete(doc);
    free(text);
    rs_trace_destroy(tr);
}

/* The note of `id` on step s, or NULL. */
static cJSON *note_of(const cJSON *s, const char *id)
{
    cJSON *note;
    cJSON_ArrayForEach(note, cJSON_GetObjectItemCaseSensitive(s, "notes")) {
        if (strcmp(rs_t_str(note, "id"), id) == 0) return note;
    }
    return NULL;
}

/* A note's value (its "values" member): the viewer writes the note from these. */
static double note_num(const cJSON *note, const char *key)
{
    return rs_t_num(cJSON_GetObjectItemCaseSensitive(note, "values"), key);
}

/* A note's values are the very numbers of its step (bit for bit, not near), and the
 * numbers its English text quotes: the viewer, which writes the note in the page's
 * language from the values, shows what the code used. The one note without values
 * (scene.closest's self-hit, recorded by src/accel/accel.c) quotes the step's t and the
 * trace's epsilon, which the viewer takes in their place. */
static void note_values_are_the_numbers_of_the_step_and_the_text(void **state)
{
    (void)state;
    char want[128];
    /* Inside a sphere of radius 10 centred 2 ahead: t_ca = −2, |L|² = 4, r² = 100. */
    traced r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"sphere\", \"center\": [0,0,2], \"radius\": 10}]}",
                           3, 1, 1, 0, geometric_barycentric);
    cJSON *s = rs_t_nth_step(r.doc, "sphere.geometric", 0);
    cJSON *note = note_of(s, "sphere.t_ca_negative_inside");
    assert_non_null(note);
    assert_true(note_num(note, "t_ca") == rs_t_num(s, "t_ca"));
    assert_true(note_num(note, "L2") == rs_t_num(s, "L2"));
    assert_true(note_num(note, "r2") == rs_t_num(s, "r2"));
    snprintf(want, sizeof want, "t_ca = %.6g < 0, but the origin is inside the sphere (|L|² = %.6g < r² = %.6g)",
             rs_t_num(s, "t_ca"), rs_t_num(s, "L2"), rs_t_num(s, "r2"));
    assert_non_null(strstr(rs_t_str(note, "text"), want));
    release(&r);

    /* Starting on the unit sphere and looking in: t0 = 0 is passed over, t1 = 2 taken. */
    rs_trace *tr = rs_trace_create(100);
    rs_sphere ball = {{0, 0, 0}, 1};
    rs_ray from_surface = {{0, 0, 1}, {0, 0, -1}};
    rs_isect is;
    assert_true(rs_sphere_intersect(&ball, &from_surface, RS_SPHERE_ALGEBRAIC, 7, &is, tr));
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    s = rs_t_nth_step(doc, "sphere.algebraic", 0);
    note = note_of(s, "ray.self_hit");
    assert_non_null(note);
    cJSON *values = cJSON_GetObjectItemCaseSensitive(note, "values");
    assert_string_equal(rs_t_str(values, "case"), "passed_over");
    assert_string_equal(rs_t_str(values, "root"), "t0");
    assert_true(note_num(note, "t") == rs_t_num(s, "t0"));
    assert_true(note_num(note, "epsilon") == RS_T_EPS);
    snprintf(want, sizeof want, "t0 = %.3g ≈ 0", rs_t_num(s, "t0"));
    assert_non_null(strstr(rs_t_str(note, "text"), want));
    cJSON_Delete(doc);
    free(text);
    rs_trace_destroy(tr);

    /* The plane y + z = 0 holds the eye: scene.closest rejects its t = 0. */
    r = trace_pixel("{" CAMERA ", \"objects\": [{\"type\": \"plane\", \"normal\": [0,1,1], \"d\": 0}]}",
                    3, 1, 1, 0, algebraic_edges);
    s = rs_t_nth_step(r.doc, "scene.closest", 0);
    note = note_of(s, "ray.self_hit");
    assert_non_null(note);
    values = cJSON_GetObjectItemCaseSensitive(note, "values");
    assert_string_equal(rs_t_str(values, "case"), "rejected");
    assert_true(note_num(note, "t") == rs_t_num(s, "t"));
    assert_true(note_num(note, "epsilon") == rs_t_num(r.doc, "epsilon"));
    snprintf(want, sizeof want, "t = %.3g ≈ 0 is rejected (t ≤ ε = %g)", rs_t_num(s, "t"), rs_t_num(r.doc, "epsilon"));
    assert_non_null(strstr(rs_t_str(note, "text"), want));
    release(&r);

    /* Inside a box: the front face z = −3 is behind at t = −1, the far face z = −5 at 1. */
    cJSON *boxed = rs_t_trace_camera_ray("{\"type\": \"box\", \"min\": [-1,-1,-5], \"max\": [1,1,-3]}",
                                         rs_v3(0, 0, -4), rs_v3(0, 0, -1));
    s = rs_t_nth_step(boxed, "box", 0);
    note = note_of(s, "box.origin_inside");
    assert_non_null(note);
    assert_true(note_num(note, "t") == rs_t_num(s, "t"));
    assert_true(note_num(note, "t_entry") == rs_t_num(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(s, "faces"), 0), "t"));
    RS_ASSERT_NEAR(note_num(note, "t_entry"), -1.0, 0.0);
    cJSON_Delete(boxed);
}

/* The traced pixel's colour is the rendered pixel's, and the hit is the same with
 * tracing off: the recorder rides along the same code path. */
static void traced_colour_equals_the_rendered_pixel(void **state)
{
    (void)state;
    rs_error err = {0};
    long size;
    char *json = rs_read_text_file("lessons/01-first-image/scene.json", 1 << 20, &size, &err);
    assert_non_null(json);
    rs_scene *scene = rs_t_parse_scene(json);
    rs_accel *accel = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    rs_render_options opt = {64, 48, 1, 2, algebraic_edges, false, NULL};
    rs_image img;
    assert_true(rs_render(scene, accel, &opt, &img, NULL, &err));
    int checked = 0;
    for (int j = 0; j < 48; j += 5) {
        for (int i = 0; i < 64; i += 7) {
            rs_trace *tr = rs_trace_create(RS_TRACE_DEFAULT_MAX_STEPS);
            rs_sample traced_sample, plain_sample;
            rs_vec3 c = rs_render_pixel(scene, accel, &opt, i, j, &traced_sample, NULL, tr);
            rs_vec3 plain = rs_render_pixel(scene, accel, &opt, i, j, &plain_sample, NULL, NULL);
            assert_true(c.x == plain.x && c.y == plain.y && c.z == plain.z);
            assert_int_equal(traced_sample.hit.prim, plain_sample.hit.prim);
            assert_true(traced_sample.hit.t == plain_sample.hit.t);
            uint8_t rgb[3];
            rs_color_to_srgb8(c, rgb);
            assert_memory_equal(rgb, img.rgb + (((size_t)j * 64 + (size_t)i) * 3), 3);
            rs_trace_destroy(tr);
            checked++;
        }
    }
    assert_true(checked > 50);
    rs_image_free(&img);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
    free(json);
}

/* A full trace stops recording and says so; nesting still balances. */
static void max_steps_truncates_the_trace(void **state)
{
    (void)state;
    rs_trace *tr = rs_trace_create(3);
    rs_step *a = rs_trace_open(tr, "scene.intersect");
    rs_step *b = rs_trace_step(tr, "plane");
    rs_step *c = rs_trace_open(tr, "shade");
    rs_step *d = rs_trace_step(tr, "plane");     /* the fourth: dropped */
    rs_trace_close(tr);
    rs_trace_close(tr);
    assert_non_null(a);
    assert_non_null(b);
    assert_non_null(c);
    assert_null(d);
    rs_step_num(d, "t", 1.0);                    /* harmless */
    assert_true(rs_trace_truncated(tr));
    assert_int_equal(rs_trace_n_steps(tr), 3);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(doc, "truncated")));
    RS_ASSERT_NEAR(rs_t_num(rs_t_nth_step(doc, "shade", 0), "parent"), 0.0, 0.0);
    cJSON_Delete(doc);
    free(text);
    rs_trace_destroy(tr);
}

/* Numbers are written in the shortest form that reads back exactly. */
static void numbers_round_trip_exactly(void **state)
{
    (void)state;
    char buf[32];
    rs_format_double(0.1, buf);
    assert_string_equal(buf, "0.1");
    rs_format_double(1.0 / 3.0, buf);
    assert_true(strtod(buf, NULL) == 1.0 / 3.0);
    rs_format_double(-0.0, buf);
    assert_string_equal(buf, "-0");
    rs_format_double(INFINITY, buf);
    assert_string_equal(buf, "\"inf\"");
    rs_rng rng = {99};
    for (int k = 0; k < 10000; k++) {
        double v = (rs_rng_uniform(&rng) - 0.5) * pow(10.0, rs_rng_range(&rng, -300, 300));
        rs_format_double(v, buf);
        if (strtod(buf, NULL) != v) fail_msg("%.17g printed as %s", v, buf);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(camera_step_records_P1_P2_P_and_V),
        cmocka_unit_test(algebraic_sphere_step_has_the_lecture_numbers),
        cmocka_unit_test(geometric_sphere_step_has_L_t_ca_d2_t_hc),
        cmocka_unit_test(geometric_sphere_step_names_its_early_exit),
        cmocka_unit_test(origin_inside_sphere_gets_the_t_ca_note_and_the_far_root),
        cmocka_unit_test(plane_step_has_VdotN_and_t),
        cmocka_unit_test(plane_parallel_to_the_ray_gets_its_note),
        cmocka_unit_test(triangle_edges_step_has_each_sides_dot),
        cmocka_unit_test(back_facing_triangle_gets_the_one_sided_note),
        cmocka_unit_test(barycentric_step_has_alpha_and_beta),
        cmocka_unit_test(pixel_step_ends_the_trace_with_shade_or_background),
        cmocka_unit_test(behind_the_eye_and_self_hit_are_told_apart),
        cmocka_unit_test(closest_hit_records_each_candidate_and_min_t),
        cmocka_unit_test(shade_step_nests_the_shadow_ray_search),
        cmocka_unit_test(shade_step_has_diffuse_and_reflected_R),
        cmocka_unit_test(self_hit_and_non_unit_notes_appear_where_they_happen),
        cmocka_unit_test(note_values_are_the_numbers_of_the_step_and_the_text),
        cmocka_unit_test(traced_colour_equals_the_rendered_pixel),
        cmocka_unit_test(max_steps_truncates_the_trace),
        cmocka_unit_test(numbers_round_trip_exactly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

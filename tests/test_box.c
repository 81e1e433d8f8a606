/* test_box.c: ray–box by the lecture's front faces (src/shapes/box.c), its trace step
 * and notes. Lesson 10. */
#define TRACE_DUMP_NAME "test_box"
#include "trace_util.h"

#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../src/fileio.h"
#include "../src/render.h"
#include "../src/scene.h"
#include "../src/trace.h"
#include "../src/trace_scene.h"

/* The box of most cases: x, y in [−1, 1], z in [−5, −3]. */
static const rs_box B = {{-1, -1, -5}, {1, 1, -3}};
#define BOX_JSON "{\"type\": \"box\", \"min\": [-1, -1, -5], \"max\": [1, 1, -3]}"

static bool hit_box(rs_ray ray, rs_isect *is)
{
    return rs_box_intersect(&B, &ray, 0, is, NULL);
}

/* ---- hand cases -------------------------------------------------------------------- */

/* Lecture, box: V = (0, 0, −1) has V.x = V.y = 0, so only z has a front face: V.z < 0
 * gives z = max.z = −3, t = (−3 − 0)/(−1) = 3, P = (0, 0, −3), inside the face. */
static void ray_down_the_axis_hits_the_front_z_face(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{0, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 3.0, 0.0);
    assert_int_equal(is.part, 5);   /* zmax */
    assert_string_equal(rs_box_part_name(is.part), "zmax");
    RS_ASSERT_VEC_NEAR(rs_box_normal(&B, is.part), 0.0, 0.0, 1.0, 0.0);
}

/* An oblique ray, V = (s, 0, −s), s = √½, from (−4, 0.5, −1). Front faces: x = min.x
 * (V.x > 0): t = (−1 + 4)/s = 3√2, P = (−1, 0.5, −4), inside; z = max.z (V.z < 0):
 * t = (−3 + 1)/(−s) = 2√2, P = (−2, 0.5, −3), x = −2 outside. The hit is x = min.x. */
static void oblique_ray_hits_the_side_face_whose_point_is_inside(void **state)
{
    (void)state;
    const double s = sqrt(0.5);
    rs_isect is;
    assert_true(hit_box((rs_ray){{-4, 0.5, -1}, {s, 0, -s}}, &is));
    RS_ASSERT_NEAR(is.t, 3.0 * sqrt(2.0), 1e-14);
    assert_string_equal(rs_box_part_name(is.part), "xmin");
    RS_ASSERT_VEC_NEAR(rs_box_normal(&B, is.part), -1.0, 0.0, 0.0, 0.0);
}

/* From (0, 3, 0) along −z: the z face's point (0, 3, −3) has y = 3 > max.y: a miss. */
static void ray_above_the_box_misses(void **state)
{
    (void)state;
    rs_isect is;
    assert_false(hit_box((rs_ray){{0, 3, 0}, {0, 0, -1}}, &is));
}

/* Grazing: the ray x = 1 runs in the plane of the face x = max.x and meets the z face
 * on its edge, P = (1, 0, −3): the rectangle is closed, so it is a hit at t = 3. */
static void ray_along_a_face_hits_its_edge(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{1, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 3.0, 0.0);
    assert_string_equal(rs_box_part_name(is.part), "zmax");
    /* A hair further out, x = 1 + 2⁻⁵⁰: outside. */
    assert_false(hit_box((rs_ray){{1.0 + ldexp(1.0, -50), 0, 0}, {0, 0, -1}}, &is));
}

/* Through a corner: V = (1, 1, −1)/√3 from (−2, −2, −2) reaches (−1, −1, −3) at
 * t = √3 on three faces at once; the first of them in axis order (x) is kept. */
static void ray_through_a_corner_hits_at_the_corner(void **state)
{
    (void)state;
    const double k = 1.0 / sqrt(3.0);
    rs_isect is;
    assert_true(hit_box((rs_ray){{-2, -2, -2}, {k, k, -k}}, &is));
    RS_ASSERT_NEAR(is.t, sqrt(3.0), 1e-14);
}

/* Origin inside, (0, 0, −4) along −z: the front face z = −3 is at t = −1 (behind).
 * The far face z = min.z = −5 gives the exit, t = (−5 + 4)/(−1) = 1. */
static void origin_inside_takes_the_exit_through_a_far_face(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{0, 0, -4}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 1.0, 0.0);
    assert_string_equal(rs_box_part_name(is.part), "zmin");
    /* The outward normal points along V: the shader turns it toward the ray. */
    RS_ASSERT_VEC_NEAR(rs_box_normal(&B, is.part), 0.0, 0.0, -1.0, 0.0);
}

/* Box behind the origin (V = +z): the entry z = −5 at t = −5 and the exit z = −3 at
 * t = −3 are both behind; the test reports the farthest, −3, for the caller to reject. */
static void box_behind_the_origin_reports_the_farthest_point_behind(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{0, 0, 0}, {0, 0, 1}}, &is));
    RS_ASSERT_NEAR(is.t, -3.0, 0.0);
    assert_false(is.t > RS_T_EPS);
}

/* V.x = −0.0 is a zero component too: no x face, no division by −0. */
static void negative_zero_component_has_no_front_face(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{0.5, 0.5, 0}, {-0.0, -0.0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 3.0, 0.0);
    assert_string_equal(rs_box_part_name(is.part), "zmax");
}

/* V = (0, 0, −2): t = (−3 − 0)/(−2) = 1.5, a parameter along V. */
static void non_unit_direction_gives_t_along_V(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_box((rs_ray){{0, 0, 0}, {0, 0, -2}}, &is));
    RS_ASSERT_NEAR(is.t, 1.5, 0.0);
}

static void bounds_are_min_and_max_and_normals_the_six_faces(void **state)
{
    (void)state;
    rs_shape s = {.type = RS_SHAPE_BOX, .u.box = B};
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -1.0, -1.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 1.0, 1.0, -3.0, 0.0);
    const double expect[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    for (int part = 0; part < 6; part++) {
        rs_isect is = {0, 0, 0, part};
        rs_vec3 N = rs_shape_normal(&s, rs_v3(0, 0, 0), &is);
        RS_ASSERT_VEC_NEAR(N, expect[part][0], expect[part][1], expect[part][2], 0.0);
    }
    assert_string_equal(rs_shape_type_name(RS_SHAPE_BOX), "box");
}

/* Inside a property loop: a failure names the seed and the ray. */
#define PROP(cond)                                                                                 \
    do {                                                                                           \
        if (!(cond)) fail_msg("seed %llu ray %d: %s", (unsigned long long)seed, k, #cond);         \
    } while (0)
#define PROP_NEAR(a, b, eps)                                                                       \
    do {                                                                                           \
        const double pa_ = (a), pb_ = (b);                                                         \
        if (!(fabs(pa_ - pb_) <= (eps)))                                                           \
            fail_msg("seed %llu ray %d: %s = %.17g, expected %.17g", (unsigned long long)seed, k,  \
                     #a, pa_, pb_);                                                                \
    } while (0)

/* ---- property ------------------------------------------------------------------------ */

/* The slab method, independent of the front faces: the ray is inside slab a for t
 * between (min_a − P0_a)/V_a and (max_a − P0_a)/V_a; it hits when the three
 * intervals overlap. *edge says the entry or exit is within rounding of two faces at
 * once (an edge or corner), where the two methods may round differently. */
static bool slab(const rs_box *b, rs_ray ray, double *t_near, double *t_far, bool *edge)
{
    double tn[3], tf[3];
    double near = -INFINITY, far = INFINITY;
    *edge = false;
    *t_near = near;
    *t_far = far;
    for (int a = 0; a < 3; a++) {
        const double Va = rs_vget(ray.V, a), p = rs_vget(ray.P0, a);
        if (Va == 0.0) {
            if (p < rs_vget(b->min, a) || p > rs_vget(b->max, a)) return false;
            tn[a] = -INFINITY;
            tf[a] = INFINITY;
            continue;
        }
        const double t1 = (rs_vget(b->min, a) - p) / Va, t2 = (rs_vget(b->max, a) - p) / Va;
        tn[a] = fmin(t1, t2);
        tf[a] = fmax(t1, t2);
        near = fmax(near, tn[a]);
        far = fmin(far, tf[a]);
    }
    const double tol = 1e-9 * (1.0 + fabs(near) + fabs(far));
    for (int a = 0; a < 3; a++)
        for (int c = a + 1; c < 3; c++)
            if ((fabs(tn[a] - near) <= tol && fabs(tn[c] - near) <= tol) ||
                (fabs(tf[a] - far) <= tol && fabs(tf[c] - far) <= tol))
                *edge = true;
    if (fabs(far - near) <= tol) *edge = true;
    *t_near = near;
    *t_far = far;
    return near <= far;
}

/* Property (10⁵ random rays): the front-face method agrees with the slab method on hit
 * or miss and on t; the hit point lies on the face it names (residual ≤ 1e-9 relative)
 * and inside its rectangle; the normal is unit and points against V from outside the
 * box, along V from inside. */
static void front_faces_agree_with_slabs_on_random_rays(void **state)
{
    (void)state;
    const uint64_t seed = 20261214;
    rs_rng rng = {seed};
    int compared = 0, hits = 0, inside = 0;
    for (int k = 0; k < 100000; k++) {
        rs_box b;
        b.min = rs_v3(rs_rng_range(&rng, -4, 4), rs_rng_range(&rng, -4, 4), rs_rng_range(&rng, -4, 4));
        b.max = rs_add(b.min, rs_v3(rs_rng_range(&rng, 0.1, 4), rs_rng_range(&rng, 0.1, 4), rs_rng_range(&rng, 0.1, 4)));
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        if (k % 8 == 0) P0 = rs_v3(rs_rng_range(&rng, b.min.x, b.max.x), rs_rng_range(&rng, b.min.y, b.max.y),
                                   rs_rng_range(&rng, b.min.z, b.max.z));
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 4 == 1) {   /* aim at a point of the box: many hits */
            rs_vec3 Q = rs_v3(rs_rng_range(&rng, b.min.x, b.max.x), rs_rng_range(&rng, b.min.y, b.max.y),
                              rs_rng_range(&rng, b.min.z, b.max.z));
            V = rs_normalize(rs_sub(Q, P0));
        }
        if (k % 50 == 3) V.y = 0.0;   /* a zero component */
        rs_ray ray = {P0, V};
        double t_near, t_far;
        bool edge;
        const bool line = slab(&b, ray, &t_near, &t_far, &edge);
        if (edge) continue;
        const bool expect = line && t_far > RS_T_EPS;
        rs_isect is;
        const bool got = rs_box_intersect(&b, &ray, 0, &is, NULL) && is.t > RS_T_EPS;
        if (got != expect)
            fail_msg("seed %llu ray %d: front faces %d, slabs %d (t_near %.17g, t_far %.17g)",
                     (unsigned long long)seed, k, got, expect, t_near, t_far);
        compared++;
        if (!got) continue;
        hits++;
        const double t = t_near > RS_T_EPS ? t_near : t_far;
        PROP_NEAR(is.t, t, 1e-9 * (1.0 + fabs(t)));
        const rs_vec3 P = rs_ray_at(P0, V, is.t);
        const int axis = is.part / 2;
        const double face = rs_vget((is.part % 2) != 0 ? b.max : b.min, axis);
        const double size = rs_length(rs_sub(b.max, b.min)) + rs_length(P0);
        if (!(fabs(rs_vget(P, axis) - face) <= 1e-9 * size))
            fail_msg("seed %llu ray %d: P off its face by %.3g", (unsigned long long)seed, k, rs_vget(P, axis) - face);
        for (int a = 0; a < 3; a++) {
            PROP(rs_vget(P, a) >= rs_vget(b.min, a) - (1e-9 * size));
            PROP(rs_vget(P, a) <= rs_vget(b.max, a) + (1e-9 * size));
        }
        const rs_vec3 N = rs_box_normal(&b, is.part);
        PROP_NEAR(rs_length(N), 1.0, 1e-15);
        const bool from_inside = t_near <= RS_T_EPS;
        inside += from_inside;
        if (from_inside ? !(rs_dot(N, V) > 0.0) : !(rs_dot(N, V) < 0.0))
            fail_msg("seed %llu ray %d: N·V = %.17g from %s", (unsigned long long)seed, k, rs_dot(N, V),
                     from_inside ? "inside" : "outside");
    }
    assert_true(compared > 99000);
    assert_true(hits > 25000);
    assert_true(inside > 5000);
}

/* ---- trace content ----------------------------------------------------------------- */

/* The oblique case through a whole trace: two front faces (V.y = 0: no y face, noted),
 * x = min.x at t = 3√2 inside, z = max.z at t = 2√2 outside; the hit is "xmin". */
static void box_step_records_each_front_face_and_the_face_hit(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(BOX_JSON, rs_v3(-4, 0.5, -1), rs_v3(1, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "box", 0);
    assert_non_null(s);
    RS_ASSERT_NEAR(rs_t_num(s, "object"), 0.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "min"), -1.0, -1.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "max"), 1.0, 1.0, -3.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0"), -4.0, 0.5, -1.0, 0.0);
    const double r = sqrt(0.5);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V"), r, 0.0, -r, 1e-15);
    cJSON *faces = cJSON_GetObjectItemCaseSensitive(s, "faces");
    assert_int_equal(cJSON_GetArraySize(faces), 2);
    cJSON *fx = cJSON_GetArrayItem(faces, 0), *fz = cJSON_GetArrayItem(faces, 1);
    assert_string_equal(rs_t_str(fx, "axis"), "x");
    assert_string_equal(rs_t_str(fx, "side"), "min");
    assert_true(rs_t_true(fx, "front"));
    /* x = −1 as P·N + d = 0: N = (−1, 0, 0), d = −1; V·N = −s. */
    cJSON *plane = cJSON_GetObjectItemCaseSensitive(fx, "plane");
    RS_ASSERT_VEC_NEAR(rs_t_vec(plane, "N"), -1.0, 0.0, 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(plane, "d"), -1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(fx, "VdotN"), -r, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(fx, "t"), 3.0 * sqrt(2.0), 1e-14);
    RS_ASSERT_VEC_NEAR(rs_t_vec(fx, "P"), -1.0, 0.5, -4.0, 1e-14);
    assert_true(rs_t_true(fx, "inside"));
    assert_string_equal(rs_t_str(fz, "axis"), "z");
    assert_string_equal(rs_t_str(fz, "side"), "max");
    RS_ASSERT_NEAR(rs_t_num(fz, "t"), 2.0 * sqrt(2.0), 1e-14);
    RS_ASSERT_VEC_NEAR(rs_t_vec(fz, "P"), -2.0, 0.5, -3.0, 1e-14);
    assert_false(rs_t_true(fz, "inside"));
    assert_false(rs_t_true(s, "exit"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 3.0 * sqrt(2.0), 1e-14);
    assert_true(rs_t_true(s, "hit"));
    assert_string_equal(rs_t_str(s, "part"), "xmin");
    assert_true(rs_t_has_note(s, "box.axis_parallel"));
    assert_false(rs_t_has_note(s, "box.origin_inside"));
    /* The trace's hit: the normal of the face x = min.x. */
    cJSON *hit = cJSON_GetObjectItemCaseSensitive(doc, "hit");
    RS_ASSERT_VEC_NEAR(rs_t_vec(hit, "N"), -1.0, 0.0, 0.0, 0.0);
    cJSON_Delete(doc);
}

/* Eye inside the box at (0, 0, −4) looking down −z: the one front face (z = −3) is
 * behind at t = −1; the far face z = −5 gives t = 1, with the origin_inside note. */
static void origin_inside_box_step_uses_the_far_faces_and_says_so(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(BOX_JSON, rs_v3(0, 0, -4), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "box", 0);
    cJSON *faces = cJSON_GetObjectItemCaseSensitive(s, "faces");
    assert_int_equal(cJSON_GetArraySize(faces), 2);
    cJSON *front = cJSON_GetArrayItem(faces, 0), *far = cJSON_GetArrayItem(faces, 1);
    assert_true(rs_t_true(front, "front"));
    assert_string_equal(rs_t_str(front, "side"), "max");
    RS_ASSERT_NEAR(rs_t_num(front, "t"), -1.0, 0.0);
    assert_true(rs_t_true(front, "inside"));
    assert_false(rs_t_true(far, "front"));
    assert_string_equal(rs_t_str(far, "side"), "min");
    RS_ASSERT_NEAR(rs_t_num(far, "t"), 1.0, 0.0);
    assert_true(rs_t_true(s, "exit"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 1.0, 0.0);
    assert_string_equal(rs_t_str(s, "part"), "zmin");
    assert_true(rs_t_has_note(s, "box.origin_inside"));
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "t"), 1.0, 0.0);
    cJSON_Delete(doc);
}

/* A miss records its faces, a null t and part, and no hit. */
static void missed_box_step_has_null_t_and_part(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(BOX_JSON, rs_v3(0, 3, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "box", 0);
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s, "t")));
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s, "part")));
    assert_false(rs_t_true(s, "hit"));
    assert_true(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(doc, "hit")));
    cJSON_Delete(doc);
}

/* Tracing changes nothing: the same hit with the recorder on and off. */
static void traced_and_untraced_box_tests_agree(void **state)
{
    (void)state;
    rs_rng rng = {7};
    rs_trace *tr = rs_trace_create(1000000);
    for (int k = 0; k < 2000; k++) {
        rs_ray ray = {{rs_rng_range(&rng, -6, 6), rs_rng_range(&rng, -6, 6), rs_rng_range(&rng, -6, 6)},
                      rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)))};
        rs_isect a = {0}, b = {0};
        const bool ha = rs_box_intersect(&B, &ray, 0, &a, NULL), hb = rs_box_intersect(&B, &ray, 0, &b, tr);
        assert_int_equal(ha, hb);
        if (ha) {
            assert_true(a.t == b.t);
            assert_int_equal(a.part, b.part);
        }
    }
    rs_trace_destroy(tr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ray_down_the_axis_hits_the_front_z_face),
        cmocka_unit_test(oblique_ray_hits_the_side_face_whose_point_is_inside),
        cmocka_unit_test(ray_above_the_box_misses),
        cmocka_unit_test(ray_along_a_face_hits_its_edge),
        cmocka_unit_test(ray_through_a_corner_hits_at_the_corner),
        cmocka_unit_test(origin_inside_takes_the_exit_through_a_far_face),
        cmocka_unit_test(box_behind_the_origin_reports_the_farthest_point_behind),
        cmocka_unit_test(negative_zero_component_has_no_front_face),
        cmocka_unit_test(non_unit_direction_gives_t_along_V),
        cmocka_unit_test(bounds_are_min_and_max_and_normals_the_six_faces),
        cmocka_unit_test(front_faces_agree_with_slabs_on_random_rays),
        cmocka_unit_test(box_step_records_each_front_face_and_the_face_hit),
        cmocka_unit_test(origin_inside_box_step_uses_the_far_faces_and_says_so),
        cmocka_unit_test(missed_box_step_has_null_t_and_part),
        cmocka_unit_test(traced_and_untraced_box_tests_agree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

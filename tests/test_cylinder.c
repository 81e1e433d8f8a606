/* test_cylinder.c: ray–cylinder, closed by two caps (src/shapes/cylinder.c), its trace
 * step and notes. Lesson 11. */
#define TRACE_DUMP_NAME "test_cylinder"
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

/* The cylinder of most cases: base centre (0, −1, −5), axis +y, r = 1, height 2, so
 * its body is x² + (z + 5)² = 1 for −1 ≤ y ≤ 1. Its frame: A = y, U = z, W = A × U = x,
 * so P_local = ((P − B)·z, (P − B)·x, (P − B)·y). */
#define CYL_JSON "{\"type\": \"cylinder\", \"base\": [0, -1, -5], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 2}"

static rs_quadric cylinder(rs_vec3 B, rs_vec3 A, double r, double h)
{
    rs_quadric q = {B, rs_normalize(A), {0, 0, 0}, r, h};
    rs_quadric_setup(&q);
    return q;
}

static bool hit_cyl(rs_ray ray, rs_isect *is)
{
    const rs_quadric C = cylinder(rs_v3(0, -1, -5), rs_v3(0, 1, 0), 1.0, 2.0);
    return rs_cylinder_intersect(&C, &ray, 0, is, NULL);
}

/* ---- hand cases -------------------------------------------------------------------- */

/* Lecture, "similar to the sphere", from the origin along −z: P0_local = (5, 0, 1),
 * V_local = (−1, 0, 0): a = 1, b = 2(5 · −1) = −10, c = 25 − 1 = 24, discriminant 4,
 * roots 4 and 6, both at h = 1 (within 0..2). t = 4, P = (0, 0, −4), N radial (0, 0, 1). */
static void ray_hits_the_body_at_the_near_root(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{0, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 4.0, 1e-15);
    assert_int_equal(is.part, RS_PART_BODY);
    const rs_quadric C = cylinder(rs_v3(0, -1, -5), rs_v3(0, 1, 0), 1.0, 2.0);
    RS_ASSERT_VEC_NEAR(rs_cylinder_normal(&C, rs_v3(0, 0, -4), is.part), 0.0, 0.0, 1.0, 1e-15);
}

/* Straight down the axis from (0, 5, −5): a = V_local.x² + V_local.y² = 0, no root.
 * The caps: P0_local.z = 6, V_local.z = −1: top (z = 2) at t = 4, base at t = 6, both
 * with d² = 0 ≤ 1. The hit is the top cap, N = +A. */
static void ray_along_the_axis_hits_the_top_cap(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{0, 5, -5}, {0, -1, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 4.0, 0.0);
    assert_int_equal(is.part, RS_PART_TOP);
    const rs_quadric C = cylinder(rs_v3(0, -1, -5), rs_v3(0, 1, 0), 1.0, 2.0);
    RS_ASSERT_VEC_NEAR(rs_cylinder_normal(&C, rs_v3(0, 1, -5), is.part), 0.0, 1.0, 0.0, 0.0);
    /* From below, the base: t = (0 − (−2))/1 = 2, N = −A. */
    assert_true(hit_cyl((rs_ray){{0, -3, -5}, {0, 1, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    assert_int_equal(is.part, RS_PART_BASE);
    RS_ASSERT_VEC_NEAR(rs_cylinder_normal(&C, rs_v3(0, -1, -5), is.part), 0.0, -1.0, 0.0, 0.0);
}

/* From (0, 2, −5) along (0.6, −0.8, 0): P0_local = (0, 0, 3), V_local = (0, 0.6, −0.8).
 * Body: a = 0.36, b = 0, c = −1, discriminant 1.44, roots ∓1.2/0.72 = ∓5/3 at h = 3 ± 4/3:
 * t1 = 5/3 at h = 5/3 is within (the far wall). Top cap: t = (2 − 3)/(−0.8) = 1.25,
 * d² = 0.75² = 0.5625 ≤ 1: the hit, nearer than the body's root. */
static void ray_entering_through_the_top_takes_the_cap_not_the_far_wall(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{0, 2, -5}, {0.6, -0.8, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 1.25, 1e-15);
    assert_int_equal(is.part, RS_PART_TOP);
}

/* Beside: from (2, 0, 0) along −z, c = 25 + 4 − 1 = 28, discriminant 100 − 112 < 0. */
static void ray_beside_the_cylinder_misses(void **state)
{
    (void)state;
    rs_isect is;
    assert_false(hit_cyl((rs_ray){{2, 0, 0}, {0, 0, -1}}, &is));
}

/* Tangent: from (1, 0, 0), c = 25, discriminant 0: the double root t = 5 at (1, 0, −5). */
static void tangent_ray_touches_the_body_once(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{1, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 5.0, 0.0);
    assert_int_equal(is.part, RS_PART_BODY);
}

/* Above the top, from (0, 1.5, 0): the infinite cylinder's roots 4 and 6 lie at
 * h = 2.5 > 2, and the caps are parallel to the ray: a miss. */
static void roots_beyond_the_height_are_rejected(void **state)
{
    (void)state;
    rs_isect is;
    assert_false(hit_cyl((rs_ray){{0, 1.5, 0}, {0, 0, -1}}, &is));
}

/* Origin inside at the centre (0, 0, −5): roots −1 and 1: t = 1 on the body, whose
 * outward normal then points along V. */
static void origin_inside_hits_the_wall_ahead(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{0, 0, -5}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 1.0, 0.0);
    const rs_quadric C = cylinder(rs_v3(0, -1, -5), rs_v3(0, 1, 0), 1.0, 2.0);
    RS_ASSERT_VEC_NEAR(rs_cylinder_normal(&C, rs_v3(0, 0, -6), RS_PART_BODY), 0.0, 0.0, -1.0, 1e-15);
}

/* Behind: from (0, 0, −10) along −z the roots are −6 and −4: the farthest behind, −4. */
static void cylinder_behind_reports_the_farthest_point_behind(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cyl((rs_ray){{0, 0, -10}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, -4.0, 1e-15);
}

/* A tilted cylinder: axis (1, 1, 0)/√2 from the origin, r = 0.5, h = 4. Its bounds are
 * the two cap discs widened by r √(1 − A_i²): 0.5 √½ along x and y, 0.5 along z. */
static void tilted_cylinder_has_disc_bounds_and_a_perpendicular_frame(void **state)
{
    (void)state;
    const rs_quadric q = cylinder(rs_v3(0, 0, 0), rs_v3(1, 1, 0), 0.5, 4.0);
    RS_ASSERT_NEAR(rs_dot(q.U, q.A), 0.0, 1e-15);
    RS_ASSERT_NEAR(rs_length(q.U), 1.0, 1e-15);
    rs_shape s = {.type = RS_SHAPE_CYLINDER, .u.cylinder = q};
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    const double e = 0.5 * sqrt(0.5), top = 4.0 * sqrt(0.5);
    RS_ASSERT_VEC_NEAR(lo, -e, -e, -0.5, 1e-15);
    RS_ASSERT_VEC_NEAR(hi, top + e, top + e, 0.5, 1e-15);
    assert_string_equal(rs_shape_type_name(RS_SHAPE_CYLINDER), "cylinder");
    assert_string_equal(rs_quadric_part_name(RS_PART_TOP), "top");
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

/* The answer by another route: the ray is inside the infinite cylinder for t in one
 * interval and between the cap planes for t in another (a slab); it hits the closed
 * cylinder where they overlap. *fragile: within rounding of a tangent or the rim. */
static bool by_intervals(const rs_quadric *q, rs_ray ray, double *t_in, double *t_out, bool *fragile)
{
    const rs_vec3 D = rs_sub(ray.P0, q->B);
    const double d_par = rs_dot(D, q->A), v_par = rs_dot(ray.V, q->A);
    const rs_vec3 Dp = rs_sub(D, rs_scale(q->A, d_par)), Vp = rs_sub(ray.V, rs_scale(q->A, v_par));
    const double a = rs_dot(Vp, Vp), b = 2.0 * rs_dot(Dp, Vp), c = rs_dot(Dp, Dp) - (q->r * q->r);
    double lo1 = -INFINITY, hi1 = INFINITY, lo2 = -INFINITY, hi2 = INFINITY;
    *fragile = false;
    if (a < 1e-12) {
        *fragile = a > 0.0;
        if (c > 0.0) return false;
    } else {
        const double disc = (b * b) - (4.0 * a * c);
        if (fabs(disc) <= 1e-7 * (b * b + 4.0 * a * fabs(c))) *fragile = true;
        if (disc < 0.0) return false;
        lo1 = (-b - sqrt(disc)) / (2.0 * a);
        hi1 = (-b + sqrt(disc)) / (2.0 * a);
    }
    if (v_par == 0.0) {
        if (d_par < 0.0 || d_par > q->h) return false;
    } else {
        lo2 = fmin(-d_par / v_par, (q->h - d_par) / v_par);
        hi2 = fmax(-d_par / v_par, (q->h - d_par) / v_par);
    }
    *t_in = fmax(lo1, lo2);
    *t_out = fmin(hi1, hi2);
    const double tol = 1e-7 * (1.0 + fabs(*t_in) + fabs(*t_out));
    if (fabs(lo1 - lo2) <= tol || fabs(hi1 - hi2) <= tol || fabs(*t_out - *t_in) <= tol) *fragile = true;
    return *t_in <= *t_out;
}

/* Property (10⁵ random rays on random cylinders): hit or miss and t agree with the
 * interval method; the hit point satisfies its part's equation (body: |radial|² = r²
 * within 1e-9 relative, 0 ≤ h ≤ height; caps: on the cap's plane, inside its disc);
 * the normal is unit and points against V from outside, along V from inside. */
static void cylinder_agrees_with_intervals_and_hits_its_surface_on_random_rays(void **state)
{
    (void)state;
    const uint64_t seed = 20261215;
    rs_rng rng = {seed};
    int compared = 0, hits = 0, caps = 0, inside = 0;
    for (int k = 0; k < 100000; k++) {
        const rs_quadric q = cylinder(
            rs_v3(rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3)),
            rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1))),
            rs_rng_range(&rng, 0.1, 2), rs_rng_range(&rng, 0.1, 4));
        const rs_vec3 W = rs_cross(q.A, q.U);
        /* A point of the solid: aim at it, or start from it. */
        const double ang = rs_rng_range(&rng, 0, 6.283185307179586), rad = q.r * sqrt(rs_rng_uniform(&rng));
        const rs_vec3 Q = rs_add(rs_add(rs_ray_at(q.B, q.A, rs_rng_range(&rng, 0, q.h)), rs_scale(q.U, rad * cos(ang))),
                                 rs_scale(W, rad * sin(ang)));
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        if (k % 8 == 0) P0 = Q;
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 4 == 1) V = rs_normalize(rs_sub(Q, P0));
        if (k % 16 == 5) V = rs_scale(q.A, rs_rng_uniform(&rng) < 0.5 ? 1.0 : -1.0);   /* along the axis */
        rs_ray ray = {P0, V};
        double t_in = 0.0, t_out = 0.0;
        bool fragile;
        const bool line = by_intervals(&q, ray, &t_in, &t_out, &fragile);
        if (fragile) continue;
        const bool expect = line && t_out > RS_T_EPS;
        rs_isect is;
        const bool got = rs_cylinder_intersect(&q, &ray, 0, &is, NULL) && is.t > RS_T_EPS;
        if (got != expect)
            fail_msg("seed %llu ray %d: cylinder %d, intervals %d", (unsigned long long)seed, k, got, expect);
        compared++;
        if (!got) continue;
        hits++;
        const double t = t_in > RS_T_EPS ? t_in : t_out;
        PROP_NEAR(is.t, t, 1e-9 * (1.0 + fabs(t)));
        const rs_vec3 P = rs_ray_at(P0, V, is.t);
        const rs_vec3 D = rs_sub(P, q.B);
        const double h = rs_dot(D, q.A);
        const double radial2 = rs_length2(rs_sub(D, rs_scale(q.A, h)));
        const double scale = 1.0 + rs_length(rs_sub(P0, q.B));
        if (is.part == RS_PART_BODY) {
            if (!(fabs(radial2 - (q.r * q.r)) <= 1e-9 * scale * scale))
                fail_msg("seed %llu ray %d: body residual %.3g", (unsigned long long)seed, k, radial2 - (q.r * q.r));
            PROP(h >= -1e-9 * scale && h <= q.h + (1e-9 * scale));
        } else {
            caps++;
            const double z = is.part == RS_PART_TOP ? q.h : 0.0;
            if (!(fabs(h - z) <= 1e-9 * scale))
                fail_msg("seed %llu ray %d: cap residual %.3g", (unsigned long long)seed, k, h - z);
            PROP(radial2 <= (q.r * q.r) + (1e-9 * scale * scale));
        }
        const rs_vec3 N = rs_cylinder_normal(&q, P, is.part);
        PROP_NEAR(rs_length(N), 1.0, 1e-14);
        const bool from_inside = t_in <= RS_T_EPS;
        inside += from_inside;
        if (from_inside ? !(rs_dot(N, V) > 0.0) : !(rs_dot(N, V) < 0.0))
            fail_msg("seed %llu ray %d: N·V = %.17g from %s", (unsigned long long)seed, k, rs_dot(N, V),
                     from_inside ? "inside" : "outside");
    }
    assert_true(compared > 95000);
    assert_true(hits > 25000);
    assert_true(caps > 3000);
    assert_true(inside > 5000);
}

/* ---- trace content ----------------------------------------------------------------- */

/* The lecture's numbers in the step: the local ray, a b c, the discriminant, both roots
 * within the height, the caps parallel to the ray (t null), the body hit. */
static void cylinder_step_has_the_local_ray_the_quadratic_and_its_roots(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CYL_JSON, rs_v3(0, 0, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "cylinder", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "base"), 0.0, -1.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "axis"), 0.0, 1.0, 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "radius"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "height"), 2.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0_local"), 5.0, 0.0, 1.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V_local"), -1.0, 0.0, 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), -10.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), 24.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 4.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 4.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 6.0, 1e-15);
    cJSON *roots = cJSON_GetObjectItemCaseSensitive(s, "roots");
    assert_int_equal(cJSON_GetArraySize(roots), 2);
    for (int k = 0; k < 2; k++) {
        RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, k), "h"), 1.0, 0.0);
        assert_true(rs_t_true(cJSON_GetArrayItem(roots, k), "within"));
    }
    cJSON *caps = cJSON_GetObjectItemCaseSensitive(s, "caps");
    assert_int_equal(cJSON_GetArraySize(caps), 2);
    assert_string_equal(rs_t_str(cJSON_GetArrayItem(caps, 0), "part"), "base");
    assert_string_equal(rs_t_str(cJSON_GetArrayItem(caps, 1), "part"), "top");
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetArrayItem(caps, 1), "center"), 0.0, 1.0, -5.0, 0.0);
    assert_true(rs_t_null(cJSON_GetArrayItem(caps, 0), "t"));
    assert_false(rs_t_true(cJSON_GetArrayItem(caps, 0), "inside"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.0, 1e-15);
    assert_true(rs_t_true(s, "hit"));
    assert_string_equal(rs_t_str(s, "part"), "body");
    assert_false(rs_t_has_note(s, "quadric.grazing"));
    assert_false(rs_t_has_note(s, "quadric.cap_missed_by_body"));
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "N"), 0.0, 0.0, 1.0, 1e-15);
    cJSON_Delete(doc);
}

/* Entering through the top: both caps traced (base t = 3.75 with d² = 2.25² outside,
 * top t = 1.25 with d² = 0.5625 inside), the body's far root 5/3 within the height,
 * and the note that a body-only test would see that far wall instead. */
static void cap_hit_gets_the_cap_missed_by_body_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CYL_JSON, rs_v3(0, 2, -5), rs_v3(0.6, -0.8, 0));
    cJSON *s = rs_t_nth_step(doc, "cylinder", 0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0_local"), 0.0, 0.0, 3.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V_local"), 0.0, 0.6, -0.8, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 0.36, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), -1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 1.44, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), -5.0 / 3.0, 1e-14);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 5.0 / 3.0, 1e-14);
    cJSON *roots = cJSON_GetObjectItemCaseSensitive(s, "roots");
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, 0), "h"), 13.0 / 3.0, 1e-14);
    assert_false(rs_t_true(cJSON_GetArrayItem(roots, 0), "within"));
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, 1), "h"), 5.0 / 3.0, 1e-14);
    assert_true(rs_t_true(cJSON_GetArrayItem(roots, 1), "within"));
    cJSON *caps = cJSON_GetObjectItemCaseSensitive(s, "caps");
    cJSON *base = cJSON_GetArrayItem(caps, 0), *top = cJSON_GetArrayItem(caps, 1);
    RS_ASSERT_NEAR(rs_t_num(base, "t"), 3.75, 1e-14);
    RS_ASSERT_NEAR(rs_t_num(base, "d2"), 2.25 * 2.25, 1e-13);
    RS_ASSERT_NEAR(rs_t_num(base, "r2"), 1.0, 0.0);
    assert_false(rs_t_true(base, "inside"));
    RS_ASSERT_NEAR(rs_t_num(top, "t"), 1.25, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_t_vec(top, "P"), 0.75, 1.0, -5.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(top, "d2"), 0.5625, 1e-15);
    assert_true(rs_t_true(top, "inside"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 1.25, 1e-15);
    assert_string_equal(rs_t_str(s, "part"), "top");
    assert_true(rs_t_has_note(s, "quadric.cap_missed_by_body"));
    assert_false(rs_t_has_note(s, "quadric.beyond_height"));   /* t0 lies behind */
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "N"), 0.0, 1.0, 0.0, 0.0);
    cJSON_Delete(doc);
}

/* Down the axis: a = 0 (noted), no roots, and the top cap no body root could give. */
static void ray_along_the_axis_gets_the_a_zero_and_cap_notes(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CYL_JSON, rs_v3(0, 5, -5), rs_v3(0, -1, 0));
    cJSON *s = rs_t_nth_step(doc, "cylinder", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 0.0, 0.0);
    assert_true(rs_t_null(s, "t0"));
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(s, "roots")), 0);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.0, 0.0);
    assert_string_equal(rs_t_str(s, "part"), "top");
    assert_true(rs_t_has_note(s, "quadric.a_zero"));
    assert_true(rs_t_has_note(s, "quadric.cap_missed_by_body"));
    cJSON_Delete(doc);
}

/* The tangent ray's discriminant is 0 next to b² = 100: quadric.grazing. */
static void tangent_ray_gets_the_grazing_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CYL_JSON, rs_v3(1, 0, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "cylinder", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 5.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 5.0, 0.0);
    assert_true(rs_t_has_note(s, "quadric.grazing"));
    assert_true(rs_t_true(s, "hit"));
    cJSON_Delete(doc);
}

/* Above the top: roots 4 and 6 at h = 2.5 (not within), noted; the pixel is empty. */
static void root_above_the_top_gets_the_beyond_height_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CYL_JSON, rs_v3(0, 1.5, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "cylinder", 0);
    cJSON *roots = cJSON_GetObjectItemCaseSensitive(s, "roots");
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, 0), "h"), 2.5, 0.0);
    assert_false(rs_t_true(cJSON_GetArrayItem(roots, 0), "within"));
    assert_true(rs_t_null(s, "t"));
    assert_true(rs_t_null(s, "part"));
    assert_true(rs_t_has_note(s, "quadric.beyond_height"));
    assert_true(rs_t_null(doc, "hit"));
    cJSON_Delete(doc);
}

/* An eye far away (10^k radii, k up to 12) across the axis: rays off the axis by 0.9
 * and 1.1 of the radius hit and miss the body; written as b² − 4ac the discriminant
 * would be rounding from about 1e8 on (the fuzzers' finding for the sphere). */
static void a_far_eye_sees_the_cylinder_exactly_where_it_is(void **state)
{
    (void)state;
    const rs_quadric q = cylinder(rs_v3(0, 0, 0), rs_v3(0, 1, 0), 1.0, 2.0);
    for (int k = 0; k <= 12; k++) {
        const double far = pow(10.0, k) + 3.0;
        for (int m = 0; m < 2; m++) {
            const double f = m == 0 ? 0.9 : 1.1;
            rs_ray ray = {{far, 1.0, f}, {-1, 0, 0}};
            rs_isect is;
            const bool h = rs_cylinder_intersect(&q, &ray, 0, &is, NULL);
            if (h != (m == 0)) fail_msg("eye %.3g away, %.1f of the radius off: hit %d", far, f, h);
            if (h) RS_ASSERT_NEAR(is.t, far - sqrt(1.0 - (f * f)), 1e-12 * far + 1e-9);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_far_eye_sees_the_cylinder_exactly_where_it_is),
        cmocka_unit_test(ray_hits_the_body_at_the_near_root),
        cmocka_unit_test(ray_along_the_axis_hits_the_top_cap),
        cmocka_unit_test(ray_entering_through_the_top_takes_the_cap_not_the_far_wall),
        cmocka_unit_test(ray_beside_the_cylinder_misses),
        cmocka_unit_test(tangent_ray_touches_the_body_once),
        cmocka_unit_test(roots_beyond_the_height_are_rejected),
        cmocka_unit_test(origin_inside_hits_the_wall_ahead),
        cmocka_unit_test(cylinder_behind_reports_the_farthest_point_behind),
        cmocka_unit_test(tilted_cylinder_has_disc_bounds_and_a_perpendicular_frame),
        cmocka_unit_test(cylinder_agrees_with_intervals_and_hits_its_surface_on_random_rays),
        cmocka_unit_test(cylinder_step_has_the_local_ray_the_quadratic_and_its_roots),
        cmocka_unit_test(cap_hit_gets_the_cap_missed_by_body_note),
        cmocka_unit_test(ray_along_the_axis_gets_the_a_zero_and_cap_notes),
        cmocka_unit_test(tangent_ray_gets_the_grazing_note),
        cmocka_unit_test(root_above_the_top_gets_the_beyond_height_note),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_cone.c: ray–cone, closed by its base (src/shapes/cone.c), its trace step and
 * notes. Lesson 11. */
#define TRACE_DUMP_NAME "test_cone"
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

/* The cone of most cases: base centre (0, −1, −5), axis +y, r = 1, height 2: the apex
 * is (0, 1, −5), k = r/h = 0.5, and the radius at height h is 0.5 (2 − h). Its frame:
 * A = y, U = z, W = x, so P_local = ((P − B)·z, (P − B)·x, (P − B)·y). */
#define CONE_JSON "{\"type\": \"cone\", \"base\": [0, -1, -5], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 2}"

static rs_quadric cone(rs_vec3 B, rs_vec3 A, double r, double h)
{
    rs_quadric q = {B, rs_normalize(A), {0, 0, 0}, r, h};
    rs_quadric_setup(&q);
    return q;
}

static const rs_quadric *K(void)
{
    static rs_quadric k;
    static bool made;
    if (!made) k = cone(rs_v3(0, -1, -5), rs_v3(0, 1, 0), 1.0, 2.0);
    made = true;
    return &k;
}

static bool hit_cone(rs_ray ray, rs_isect *is)
{
    return rs_cone_intersect(K(), &ray, 0, is, NULL);
}

/* ---- hand cases -------------------------------------------------------------------- */

/* From the origin along −z, at height h = 1 where the radius is 0.5: P0_local = (5, 0, 1),
 * V_local = (−1, 0, 0), g = h − P.z = 1: a = 1, b = 2(5 · −1) = −10, c = 25 − 0.25 · 1 =
 * 24.75, discriminant 100 − 99 = 1, roots 4.5 and 5.5. N at (0, 0, −4.5): the radial
 * (0, 0, 1) tilted toward the apex by k: (0, 0.5, 1)/√1.25. */
static void ray_hits_the_slanted_body_at_the_near_root(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 4.5, 1e-15);
    assert_int_equal(is.part, RS_PART_BODY);
    RS_ASSERT_VEC_NEAR(rs_cone_normal(K(), rs_v3(0, 0, -4.5), is.part), 0.0, 1.0 / sqrt(5.0), 2.0 / sqrt(5.0), 1e-15);
}

/* Up the axis from (0, −3, −5): the base (t = 2, d² = 0) is hit before the body, whose
 * double root (a = −0.25, b = 2, c = −4, discriminant 0) is the apex at t = 4. */
static void ray_up_the_axis_hits_the_base(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, -3, -5}, {0, 1, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    assert_int_equal(is.part, RS_PART_BASE);
    RS_ASSERT_VEC_NEAR(rs_cone_normal(K(), rs_v3(0, -1, -5), is.part), 0.0, -1.0, 0.0, 0.0);
}

/* Down the axis from (0, 3, −5): P0_local.z = 4, g = −2: a = −0.25, b = 1, c = −1,
 * discriminant 0, the double root t = 2 at h = 2: the apex, where N is the axis. */
static void ray_down_the_axis_hits_the_apex(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, 3, -5}, {0, -1, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 2.0, 0.0);
    assert_int_equal(is.part, RS_PART_BODY);
    RS_ASSERT_VEC_NEAR(rs_cone_normal(K(), rs_v3(0, 1, -5), is.part), 0.0, 1.0, 0.0, 0.0);
}

/* Parallel to a line of the cone: V_local = (1, 0, −2) from P0_local = (−1.5, 0, 2)
 * (world P0 = (0, 1, −6.5), V = (0, −2, 1)): a = 1 − 0.25 · 4 = 0, so the equation is
 * linear: g = 0, b = 2(−1.5) = −3, c = 2.25, t = −c/b = 0.75 at h = 0.5. */
static void ray_parallel_to_a_generator_has_one_root(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, 1, -6.5}, {0, -2, 1}}, &is));
    RS_ASSERT_NEAR(is.t, 0.75, 0.0);
    assert_int_equal(is.part, RS_PART_BODY);
}

/* Above the apex, from (0, 2, 0): the roots 4.5 and 5.5 are on the mirrored cone at
 * h = 3 > 2 and are rejected: a miss. */
static void the_mirrored_cone_above_the_apex_is_not_hit(void **state)
{
    (void)state;
    rs_isect is;
    assert_false(hit_cone((rs_ray){{0, 2, 0}, {0, 0, -1}}, &is));
}

/* Tangent at height 1 (radius 0.5): from (0.5, 0, 0), c = 25.25 − 0.25 = 25, discriminant 0. */
static void tangent_ray_touches_the_body_once(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0.5, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 5.0, 0.0);
    /* A little further out it misses. */
    assert_false(hit_cone((rs_ray){{0.5 + 1e-9, 0, 0}, {0, 0, -1}}, &is));
}

/* Origin inside at (0, −0.5, −5), radius 0.75 there: roots ±0.75, t = 0.75. */
static void origin_inside_hits_the_wall_ahead(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, -0.5, -5}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 0.75, 1e-15);
}

/* Behind: from (0, 0, −10) along −z, roots −5.5 and −4.5: the farthest behind, −4.5. */
static void cone_behind_reports_the_farthest_point_behind(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_cone((rs_ray){{0, 0, -10}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, -4.5, 1e-15);
}

static void bounds_hold_the_base_disc_and_the_apex(void **state)
{
    (void)state;
    rs_shape s = {.type = RS_SHAPE_CONE, .u.cone = *K()};
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -1.0, -1.0, -6.0, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 1.0, 1.0, -4.0, 0.0);
    assert_string_equal(rs_shape_type_name(RS_SHAPE_CONE), "cone");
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

/* Inside the solid cone, by at least `margin`. */
static bool inside_cone(const rs_quadric *q, rs_vec3 P, double margin)
{
    const rs_vec3 D = rs_sub(P, q->B);
    const double h = rs_dot(D, q->A);
    const double radial = rs_length(rs_sub(D, rs_scale(q->A, h)));
    return h > margin && h < q->h - margin && radial < ((q->r / q->h) * (q->h - h)) - margin;
}

/* Property (10⁵ random rays on random cones): checked by sampling 64 points along the
 * ray through the cone's bounding sphere: a sample inside the solid means a hit no
 * farther than it, and no sample before a hit from outside is inside. The hit point
 * satisfies its part's equation (body: |radial|² = (k (h − z))² within 1e-9 relative;
 * base: on its plane, inside its disc); the normal is unit and points against V from
 * outside, along V from inside. */
static void cone_hits_agree_with_samples_and_lie_on_the_surface(void **state)
{
    (void)state;
    const uint64_t seed = 20261216;
    rs_rng rng = {seed};
    int hits = 0, bases = 0, inside = 0, sampled_hits = 0;
    for (int k = 0; k < 100000; k++) {
        const rs_quadric q = cone(
            rs_v3(rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3)),
            rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1))),
            rs_rng_range(&rng, 0.1, 2), rs_rng_range(&rng, 0.1, 4));
        const rs_vec3 W = rs_cross(q.A, q.U);
        const double z = q.h * (1.0 - sqrt(rs_rng_uniform(&rng)));
        const double ang = rs_rng_range(&rng, 0, 6.283185307179586);
        const double rad = (q.r / q.h) * (q.h - z) * sqrt(rs_rng_uniform(&rng));
        const rs_vec3 Q = rs_add(rs_add(rs_ray_at(q.B, q.A, z), rs_scale(q.U, rad * cos(ang))), rs_scale(W, rad * sin(ang)));
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        if (k % 8 == 0) P0 = Q;
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 4 == 1) V = rs_normalize(rs_sub(Q, P0));
        rs_ray ray = {P0, V};
        rs_isect is;
        const bool got = rs_cone_intersect(&q, &ray, 0, &is, NULL) && is.t > RS_T_EPS;
        const double scale = 1.0 + rs_length(rs_sub(P0, q.B)) + q.h;
        const double margin = 1e-7 * scale;
        /* The samples. */
        const rs_vec3 M = rs_ray_at(q.B, q.A, 0.5 * q.h);
        const double R = sqrt((q.r * q.r) + (0.25 * q.h * q.h));
        const double tc = rs_dot(rs_sub(M, P0), V);
        double first_inside = INFINITY, last_inside = -INFINITY;
        for (int s = 0; s < 64; s++) {
            const double ts = (tc - R) + ((2.0 * R) * (s + 0.5) / 64.0);
            if (ts > RS_T_EPS && inside_cone(&q, rs_ray_at(P0, V, ts), margin)) {
                first_inside = fmin(first_inside, ts);
                last_inside = ts;
            }
        }
        /* The solid is convex: from outside, the first hit comes before every inside
         * sample; from inside, the hit is the exit, after every inside sample. */
        const bool from_inside = inside_cone(&q, P0, -margin);
        if (!isinf(first_inside)) {
            sampled_hits++;
            const bool ok = got && (from_inside ? is.t >= last_inside - margin : is.t <= first_inside + margin);
            if (!ok)
                fail_msg("seed %llu ray %d: samples inside for t in [%.17g, %.17g], the test says %s t = %.17g",
                         (unsigned long long)seed, k, first_inside, last_inside, got ? "hit at" : "miss,",
                         got ? is.t : NAN);
        }
        if (from_inside && !got) fail_msg("seed %llu ray %d: no exit from inside", (unsigned long long)seed, k);
        if (!got) continue;
        hits++;
        const rs_vec3 P = rs_ray_at(P0, V, is.t);
        const rs_vec3 D = rs_sub(P, q.B);
        const double h = rs_dot(D, q.A);
        const double radial2 = rs_length2(rs_sub(D, rs_scale(q.A, h)));
        if (is.part == RS_PART_BODY) {
            const double rho = (q.r / q.h) * (q.h - h);
            if (!(fabs(radial2 - (rho * rho)) <= 1e-9 * scale * scale))
                fail_msg("seed %llu ray %d: body residual %.3g", (unsigned long long)seed, k, radial2 - (rho * rho));
            PROP(h >= -1e-9 * scale && h <= q.h + (1e-9 * scale));
        } else {
            bases++;
            PROP(is.part == RS_PART_BASE);
            if (!(fabs(h) <= 1e-9 * scale)) fail_msg("seed %llu ray %d: base residual %.3g", (unsigned long long)seed, k, h);
            PROP(radial2 <= (q.r * q.r) + (1e-9 * scale * scale));
        }
        const rs_vec3 N = rs_cone_normal(&q, P, is.part);
        PROP_NEAR(rs_length(N), 1.0, 1e-14);
        inside += from_inside;
        /* Near the apex or grazing, the sign of N·V is rounding. */
        const bool apex = rs_length(rs_sub(P, rs_ray_at(q.B, q.A, q.h))) < 1e-6 * scale;
        if (!apex && fabs(rs_dot(N, V)) > 1e-6 && (from_inside ? !(rs_dot(N, V) > 0.0) : !(rs_dot(N, V) < 0.0)))
            fail_msg("seed %llu ray %d: N·V = %.17g from %s", (unsigned long long)seed, k, rs_dot(N, V),
                     from_inside ? "inside" : "outside");
    }
    assert_true(hits > 25000);
    assert_true(sampled_hits > 20000);
    assert_true(bases > 3000);
    assert_true(inside > 5000);
}

/* ---- trace content ----------------------------------------------------------------- */

/* The step has the apex, the slope k and the lecture's numbers for the near root. */
static void cone_step_has_the_apex_k_and_the_quadratic(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CONE_JSON, rs_v3(0, 0, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "cone", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "apex"), 0.0, 1.0, -5.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "k"), 0.5, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0_local"), 5.0, 0.0, 1.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V_local"), -1.0, 0.0, 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), -10.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), 24.75, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 4.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 5.5, 1e-15);
    cJSON *caps = cJSON_GetObjectItemCaseSensitive(s, "caps");
    assert_int_equal(cJSON_GetArraySize(caps), 1);
    assert_string_equal(rs_t_str(cJSON_GetArrayItem(caps, 0), "part"), "base");
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.5, 1e-15);
    assert_string_equal(rs_t_str(s, "part"), "body");
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "N"), 0.0, 1.0 / sqrt(5.0), 2.0 / sqrt(5.0), 1e-15);
    cJSON_Delete(doc);
}

/* Up from (0.3, −2, −5): P0_local = (0, 0.3, −1), V_local = (0, 0, 1), g = 3: a = −0.25,
 * b = 1.5, c = 0.09 − 2.25 = −2.16, discriminant 2.25 − 2.16 = 0.09, roots 2.4 (h = 1.4,
 * radius 0.3: within) and 3.6 (h = 2.6: the mirrored cone). The base: t = 1,
 * d² = 0.09 ≤ 1: the hit, which the body alone would miss (it would see t = 2.4). */
static void base_hit_gets_the_cap_missed_by_body_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CONE_JSON, rs_v3(0.3, -2, -5), rs_v3(0, 1, 0));
    cJSON *s = rs_t_nth_step(doc, "cone", 0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0_local"), 0.0, 0.3, -1.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), -0.25, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), 1.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), -2.16, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 0.09, 1e-14);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 2.4, 1e-14);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 3.6, 1e-14);
    cJSON *roots = cJSON_GetObjectItemCaseSensitive(s, "roots");
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, 0), "h"), 1.4, 1e-14);
    assert_true(rs_t_true(cJSON_GetArrayItem(roots, 0), "within"));
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(roots, 1), "h"), 2.6, 1e-14);
    assert_false(rs_t_true(cJSON_GetArrayItem(roots, 1), "within"));
    cJSON *base = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(s, "caps"), 0);
    RS_ASSERT_NEAR(rs_t_num(base, "t"), 1.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(base, "d2"), 0.09, 1e-15);
    assert_true(rs_t_true(base, "inside"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 1.0, 0.0);
    assert_string_equal(rs_t_str(s, "part"), "base");
    assert_true(rs_t_has_note(s, "quadric.cap_missed_by_body"));
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "N"), 0.0, -1.0, 0.0, 0.0);
    cJSON_Delete(doc);
}

/* Above the apex: both roots at h = 3, on the mirrored cone: the beyond-height note. */
static void root_on_the_mirrored_cone_gets_the_beyond_height_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CONE_JSON, rs_v3(0, 2, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "cone", 0);
    RS_ASSERT_NEAR(rs_t_num(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(s, "roots"), 0), "h"), 3.0, 0.0);
    assert_true(rs_t_has_note(s, "quadric.beyond_height"));
    assert_true(rs_t_null(s, "t"));
    assert_false(rs_t_true(s, "hit"));
    cJSON_Delete(doc);
}

/* Parallel to a generator: a = 0, one root (t0 = t1 = 0.75), the a_zero note. */
static void ray_parallel_to_a_generator_gets_the_a_zero_note(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CONE_JSON, rs_v3(0, 1, -6.5), rs_v3(0, -2, 1));
    cJSON *s = rs_t_nth_step(doc, "cone", 0);
    /* The camera's V is unit: (0, −2, 1)/√5, so a = 0 up to rounding and t = 0.75 √5. */
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 0.0, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 0.75 * sqrt(5.0), 1e-9);
    assert_string_equal(rs_t_str(s, "part"), "body");
    cJSON_Delete(doc);
    /* With V exactly (0, −2, 1) the step is recorded straight from the test. */
    rs_trace *tr = rs_trace_create(10);
    rs_isect is;
    const rs_ray ray = {{0, 1, -6.5}, {0, -2, 1}};
    assert_true(rs_cone_intersect(K(), &ray, 0, &is, tr));
    char *text = rs_trace_print(tr);
    cJSON *d2 = cJSON_Parse(text);
    cJSON *s2 = rs_t_nth_step(d2, "cone", 0);
    RS_ASSERT_NEAR(rs_t_num(s2, "a"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s2, "t0"), 0.75, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s2, "t1"), 0.75, 0.0);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(s2, "roots")), 1);
    assert_true(rs_t_has_note(s2, "quadric.a_zero"));
    assert_true(rs_t_has_note(s2, "ray.not_unit"));
    cJSON_Delete(d2);
    free(text);
    rs_trace_destroy(tr);
}

/* Up the axis: the base first, the apex's double root noted as grazing. */
static void ray_up_the_axis_grazes_the_apex(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(CONE_JSON, rs_v3(0, -3, -5), rs_v3(0, 1, 0));
    cJSON *s = rs_t_nth_step(doc, "cone", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 0.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 4.0, 0.0);
    assert_true(rs_t_has_note(s, "quadric.grazing"));
    assert_string_equal(rs_t_str(s, "part"), "base");
    cJSON_Delete(doc);
}

/* A cone far flatter than wide (r = 8, h = 1e-20: k = 8e20) is its base disc. Its
 * quadratic's coefficients are all k², and the rounding of a root's height used to
 * put body "hits" anywhere on the base's plane (the fuzzers' flat-cone finding: 2.4
 * radii out). Rays down onto the plane outside the disc miss; inside it they hit. */
static void a_cone_flatter_than_wide_is_hit_only_on_its_disc(void **state)
{
    (void)state;
    const rs_quadric q = cone(rs_v3(0, 0, 0), rs_v3(0, 0, 1), 8.0, 1e-20);
    rs_isect is;
    for (int k = 0; k < 200; k++) {
        const double ang = 0.0314 * k, rho = k % 2 == 0 ? 8.5 + (0.1 * k) : 7.5 * (k % 10) / 10.0;
        rs_ray ray = {{rho * cos(ang), rho * sin(ang), 1000.0}, {0, 0, -1}};
        const bool hit = rs_cone_intersect(&q, &ray, 0, &is, NULL);
        if (hit != (rho < 8.0)) fail_msg("ray %d at %.3g from the axis: hit %d", k, rho, hit);
        if (hit) RS_ASSERT_NEAR(is.t, 1000.0, 1e-9);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_cone_flatter_than_wide_is_hit_only_on_its_disc),
        cmocka_unit_test(ray_hits_the_slanted_body_at_the_near_root),
        cmocka_unit_test(ray_up_the_axis_hits_the_base),
        cmocka_unit_test(ray_down_the_axis_hits_the_apex),
        cmocka_unit_test(ray_parallel_to_a_generator_has_one_root),
        cmocka_unit_test(the_mirrored_cone_above_the_apex_is_not_hit),
        cmocka_unit_test(tangent_ray_touches_the_body_once),
        cmocka_unit_test(origin_inside_hits_the_wall_ahead),
        cmocka_unit_test(cone_behind_reports_the_farthest_point_behind),
        cmocka_unit_test(bounds_hold_the_base_disc_and_the_apex),
        cmocka_unit_test(cone_hits_agree_with_samples_and_lie_on_the_surface),
        cmocka_unit_test(cone_step_has_the_apex_k_and_the_quadratic),
        cmocka_unit_test(base_hit_gets_the_cap_missed_by_body_note),
        cmocka_unit_test(root_on_the_mirrored_cone_gets_the_beyond_height_note),
        cmocka_unit_test(ray_parallel_to_a_generator_gets_the_a_zero_note),
        cmocka_unit_test(ray_up_the_axis_grazes_the_apex),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

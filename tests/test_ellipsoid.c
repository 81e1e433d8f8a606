/* test_ellipsoid.c: ray–ellipsoid, the sphere's quadratic in the scaled frame
 * (src/shapes/ellipsoid.c), its trace step and notes. Lesson 11. */
#define TRACE_DUMP_NAME "test_ellipsoid"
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

/* The ellipsoid of most cases: centre (0, 0, −5), radii (2, 1, 0.5). */
static const rs_ellipsoid E = {{0, 0, -5}, {2, 1, 0.5}};
#define ELL_JSON "{\"type\": \"ellipsoid\", \"center\": [0, 0, -5], \"radii\": [2, 1, 0.5]}"

static bool hit_ell(rs_ray ray, rs_isect *is)
{
    return rs_ellipsoid_intersect(&E, &ray, 0, is, NULL);
}

/* ---- hand cases -------------------------------------------------------------------- */

/* From the origin along −z: P0_local = (0, 0, 5/0.5) = (0, 0, 10), V_local = (0, 0, −2):
 * a = 4, b = 2(10 · −2) = −40, c = 100 − 1 = 99, discriminant 1600 − 1584 = 16, roots
 * (40 ∓ 4)/8 = 4.5 and 5.5: z = −4.5, half a radius in front of the centre. */
static void ray_hits_at_the_near_root_like_the_sphere(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_ell((rs_ray){{0, 0, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 4.5, 1e-15);
    assert_int_equal(is.part, RS_PART_BODY);
    RS_ASSERT_VEC_NEAR(rs_ellipsoid_normal(&E, rs_v3(0, 0, -4.5)), 0.0, 0.0, 1.0, 0.0);
}

/* Along +x from (−5, 0, −5): P0_local = (−2.5, 0, 0), V_local = (0.5, 0, 0): a = 0.25,
 * b = −2.5, c = 5.25, discriminant 1, roots (2.5 ∓ 1)/0.5 = 3 and 7: x = −2. */
static void ray_along_the_long_axis_hits_its_end(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_ell((rs_ray){{-5, 0, -5}, {1, 0, 0}}, &is));
    RS_ASSERT_NEAR(is.t, 3.0, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_ellipsoid_normal(&E, rs_v3(-2, 0, -5)), -1.0, 0.0, 0.0, 0.0);
}

/* The normal is the gradient (x/a², y/b², z/c²), not P − C: at P = (√2, √½, −5) (on the
 * surface: ½ + ½ = 1) the gradient is (√2/4, √½, 0) ∝ (1, 2, 0), while P − C ∝ (2, 1, 0). */
static void normal_is_the_gradient_not_the_radius(void **state)
{
    (void)state;
    const rs_vec3 N = rs_ellipsoid_normal(&E, rs_v3(sqrt(2.0), sqrt(0.5), -5));
    RS_ASSERT_VEC_NEAR(N, 1.0 / sqrt(5.0), 2.0 / sqrt(5.0), 0.0, 1e-15);
}

/* Tangent: from (0, 1, 0) along −z, P0_local = (0, 1, 10): c = 100, discriminant 0. */
static void tangent_ray_touches_once(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_ell((rs_ray){{0, 1, 0}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 5.0, 0.0);
    assert_false(hit_ell((rs_ray){{0, 1.5, 0}, {0, 0, -1}}, &is));
}

/* Origin at the centre: a = 4, b = 0, c = −1, roots ±0.5: t = 0.5. */
static void origin_inside_hits_ahead(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_ell((rs_ray){{0, 0, -5}, {0, 0, -1}}, &is));
    RS_ASSERT_NEAR(is.t, 0.5, 0.0);
}

/* Behind (V = +z): roots −5.5 and −4.5, the farther one −4.5 is reported. */
static void ellipsoid_behind_reports_the_farthest_point_behind(void **state)
{
    (void)state;
    rs_isect is;
    assert_true(hit_ell((rs_ray){{0, 0, 0}, {0, 0, 1}}, &is));
    RS_ASSERT_NEAR(is.t, -4.5, 1e-15);
}

static void bounds_are_the_centre_plus_minus_the_radii(void **state)
{
    (void)state;
    rs_shape s = {.type = RS_SHAPE_ELLIPSOID, .u.ellipsoid = E};
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -2.0, -1.0, -5.5, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 2.0, 1.0, -4.5, 0.0);
    assert_string_equal(rs_shape_type_name(RS_SHAPE_ELLIPSOID), "ellipsoid");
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

/* Property: with equal radii the ellipsoid is a sphere, and both tests agree (10⁴ rays). */
static void round_ellipsoid_agrees_with_the_sphere(void **state)
{
    (void)state;
    const uint64_t seed = 20261217;
    rs_rng rng = {seed};
    int hits = 0;
    for (int k = 0; k < 10000; k++) {
        const double r = rs_rng_range(&rng, 0.1, 4);
        const rs_vec3 C = rs_v3(rs_rng_range(&rng, -5, 5), rs_rng_range(&rng, -5, 5), rs_rng_range(&rng, -5, 5));
        const rs_ellipsoid e = {C, {r, r, r}};
        const rs_sphere sp = {C, r};
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 3 == 0) V = rs_normalize(rs_sub(C, P0));
        const rs_vec3 L = rs_sub(C, P0);
        const double t_ca = rs_dot(L, V), d2 = rs_dot(L, L) - (t_ca * t_ca);
        if (fabs(d2 - (r * r)) <= 1e-7 * r * r) continue;
        rs_ray ray = {P0, V};
        rs_isect a, b;
        const bool he = rs_ellipsoid_intersect(&e, &ray, 0, &a, NULL) && a.t > RS_T_EPS;
        const bool hs = rs_sphere_intersect(&sp, &ray, RS_SPHERE_GEOMETRIC, 0, &b, NULL) && b.t > RS_T_EPS;
        if (he != hs) fail_msg("seed %llu ray %d: ellipsoid %d, sphere %d", (unsigned long long)seed, k, he, hs);
        if (he) {
            PROP_NEAR(a.t, b.t, 1e-9 * (1.0 + fabs(b.t)));
            hits++;
        }
    }
    assert_true(hits > 2500);
}

static double implicit(const rs_ellipsoid *e, rs_vec3 P)
{
    const rs_vec3 Q = rs_sub(P, e->C);
    const double x = Q.x / e->R.x, y = Q.y / e->R.y, z = Q.z / e->R.z;
    return (x * x) + (y * y) + (z * z) - 1.0;
}

/* Property (10⁵ random rays on random ellipsoids): the hit point satisfies
 * (x/a)² + (y/b)² + (z/c)² = 1 within 1e-9; 64 samples along the ray agree on hit or miss
 * (a sample inside means a hit before it from outside, after it from inside); the normal
 * is unit, parallel to the gradient, against V from outside and along V from inside. */
static void ellipsoid_hits_lie_on_the_surface_on_random_rays(void **state)
{
    (void)state;
    const uint64_t seed = 20261218;
    rs_rng rng = {seed};
    int hits = 0, inside = 0, sampled = 0;
    for (int k = 0; k < 100000; k++) {
        const rs_ellipsoid e = {{rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3), rs_rng_range(&rng, -3, 3)},
                                {rs_rng_range(&rng, 0.05, 3), rs_rng_range(&rng, 0.05, 3), rs_rng_range(&rng, 0.05, 3)}};
        const rs_vec3 u = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        const double s = cbrt(rs_rng_uniform(&rng));
        const rs_vec3 Q = rs_add(e.C, rs_mul(rs_scale(u, s), e.R));   /* a point of the solid */
        rs_vec3 P0 = rs_v3(rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8));
        if (k % 8 == 0) P0 = Q;
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 4 == 1) V = rs_normalize(rs_sub(Q, P0));
        rs_ray ray = {P0, V};
        rs_isect is;
        const bool got = rs_ellipsoid_intersect(&e, &ray, 0, &is, NULL) && is.t > RS_T_EPS;
        const double R = fmax(e.R.x, fmax(e.R.y, e.R.z));
        const double tc = rs_dot(rs_sub(e.C, P0), V);
        const double margin = 1e-7;
        const bool from_inside = implicit(&e, P0) < 0.0;
        double first = INFINITY, last = -INFINITY;
        for (int j = 0; j < 64; j++) {
            const double ts = (tc - R) + ((2.0 * R) * (j + 0.5) / 64.0);
            if (ts > RS_T_EPS && implicit(&e, rs_ray_at(P0, V, ts)) < -margin) {
                first = fmin(first, ts);
                last = ts;
            }
        }
        if (!isinf(first)) {
            sampled++;
            const double tol = 1e-7 * (1.0 + R);
            if (!got || (from_inside ? is.t < last - tol : is.t > first + tol))
                fail_msg("seed %llu ray %d: samples inside for t in [%.17g, %.17g], the test says %d, t = %.17g",
                         (unsigned long long)seed, k, first, last, got, is.t);
        }
        if (!got) continue;
        hits++;
        const rs_vec3 P = rs_ray_at(P0, V, is.t);
        const double scale = 1.0 + (rs_length(rs_sub(P0, e.C)) / fmin(e.R.x, fmin(e.R.y, e.R.z)));
        if (!(fabs(implicit(&e, P)) <= 1e-9 * scale))
            fail_msg("seed %llu ray %d: residual %.3g", (unsigned long long)seed, k, implicit(&e, P));
        const rs_vec3 N = rs_ellipsoid_normal(&e, P);
        PROP_NEAR(rs_length(N), 1.0, 1e-14);
        const rs_vec3 G = rs_normalize(rs_v3((P.x - e.C.x) / (e.R.x * e.R.x), (P.y - e.C.y) / (e.R.y * e.R.y),
                                             (P.z - e.C.z) / (e.R.z * e.R.z)));
        PROP_NEAR(rs_dot(N, G), 1.0, 1e-12);
        inside += from_inside;
        if (fabs(rs_dot(N, V)) > 1e-6 && (from_inside ? !(rs_dot(N, V) > 0.0) : !(rs_dot(N, V) < 0.0)))
            fail_msg("seed %llu ray %d: N·V = %.17g from %s", (unsigned long long)seed, k, rs_dot(N, V),
                     from_inside ? "inside" : "outside");
    }
    assert_true(hits > 25000);
    assert_true(sampled > 20000);
    assert_true(inside > 5000);
}

/* ---- trace content ----------------------------------------------------------------- */

static void ellipsoid_step_has_the_scaled_ray_and_the_spheres_quadratic(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(0, 0, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "ellipsoid", 0);
    assert_non_null(s);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "center"), 0.0, 0.0, -5.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "radii"), 2.0, 1.0, 0.5, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "P0_local"), 0.0, 0.0, 10.0, 0.0);
    RS_ASSERT_VEC_NEAR(rs_t_vec(s, "V_local"), 0.0, 0.0, -2.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "a"), 4.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "b"), -40.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "c"), 99.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 16.0, 0.0);
    RS_ASSERT_NEAR(rs_t_num(s, "t0"), 4.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t1"), 5.5, 1e-15);
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 4.5, 1e-15);
    assert_true(rs_t_true(s, "hit"));
    assert_string_equal(rs_t_str(s, "part"), "body");
    assert_false(rs_t_has_note(s, "quadric.grazing"));
    RS_ASSERT_VEC_NEAR(rs_t_vec(cJSON_GetObjectItemCaseSensitive(doc, "hit"), "N"), 0.0, 0.0, 1.0, 0.0);
    cJSON_Delete(doc);
}

static void tangent_ray_gets_the_grazing_note_and_a_miss_has_null_roots(void **state)
{
    (void)state;
    cJSON *doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(0, 1, 0), rs_v3(0, 0, -1));
    cJSON *s = rs_t_nth_step(doc, "ellipsoid", 0);
    RS_ASSERT_NEAR(rs_t_num(s, "discriminant"), 0.0, 0.0);
    assert_true(rs_t_has_note(s, "quadric.grazing"));
    RS_ASSERT_NEAR(rs_t_num(s, "t"), 5.0, 0.0);
    cJSON_Delete(doc);
    doc = rs_t_trace_camera_ray(ELL_JSON, rs_v3(0, 1.5, 0), rs_v3(0, 0, -1));
    s = rs_t_nth_step(doc, "ellipsoid", 0);
    assert_true(rs_t_num(s, "discriminant") < 0.0);
    assert_true(rs_t_null(s, "t0"));
    assert_true(rs_t_null(s, "t"));
    assert_true(rs_t_null(s, "part"));
    assert_false(rs_t_true(s, "hit"));
    cJSON_Delete(doc);
}

/* An eye far away along x (10^k radii, k up to 12): rays parallel to x, off the
 * centre by 0.9 and 1.1 of the radius across them, hit and miss; written as b² − 4ac
 * the discriminant would be rounding from about 1e8 on (a fuzzers' finding). */
static void a_far_eye_sees_the_ellipsoid_exactly_where_it_is(void **state)
{
    (void)state;
    for (int k = 0; k <= 12; k++) {
        const double far = pow(10.0, k) + 3.0;
        for (int side = 0; side < 2; side++) {
            /* E: centre (0, 0, −5), radii (2, 1, 0.5); across x the radii are 1 (y) and 0.5 (z). */
            const rs_vec3 off = side == 0 ? rs_v3(0, 1.0, 0) : rs_v3(0, 0, 0.5);
            for (int m = 0; m < 2; m++) {
                const double f = m == 0 ? 0.9 : 1.1;
                rs_ray ray = {rs_add(rs_v3(far, 0, -5), rs_scale(off, f)), {-1, 0, 0}};
                rs_isect is;
                const bool h = hit_ell(ray, &is);
                if (h != (m == 0)) fail_msg("eye %.3g away, %.1f of the radius off: hit %d", far, f, h);
                if (h) RS_ASSERT_NEAR(is.t, far - (2.0 * sqrt(1.0 - (f * f))), 1e-12 * far + 1e-9);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_far_eye_sees_the_ellipsoid_exactly_where_it_is),
        cmocka_unit_test(ray_hits_at_the_near_root_like_the_sphere),
        cmocka_unit_test(ray_along_the_long_axis_hits_its_end),
        cmocka_unit_test(normal_is_the_gradient_not_the_radius),
        cmocka_unit_test(tangent_ray_touches_once),
        cmocka_unit_test(origin_inside_hits_ahead),
        cmocka_unit_test(ellipsoid_behind_reports_the_farthest_point_behind),
        cmocka_unit_test(bounds_are_the_centre_plus_minus_the_radii),
        cmocka_unit_test(round_ellipsoid_agrees_with_the_sphere),
        cmocka_unit_test(ellipsoid_hits_lie_on_the_surface_on_random_rays),
        cmocka_unit_test(ellipsoid_step_has_the_scaled_ray_and_the_spheres_quadratic),
        cmocka_unit_test(tangent_ray_gets_the_grazing_note_and_a_miss_has_null_roots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_sphere.c: ray–sphere, algebraic and geometric (src/shapes/sphere.c). */
#include "test_util.h"
#include "../src/shapes/shape.h"

static const rs_sphere unit_at_minus5 = {{0, 0, -5}, 1.0};

static bool both(const rs_sphere *s, rs_ray ray, rs_sphere_method m, rs_isect *is)
{
    return rs_sphere_intersect(s, &ray, m, 0, is, NULL);
}

/* Lecture, algebraic method: a = 1, b = 2V·(P0 − O) = −10, c = |P0 − O|² − r² = 24,
 * discriminant = b² − 4c = 4, t0 = (10 − 2)/2 = 4, t1 = 6. */
static void algebraic_hits_at_the_near_root(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {0, 0, -1}};
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &is));
    RS_ASSERT_NEAR(is.t, 4.0, 0.0);
}

/* Lecture, geometric method: L = O − P0 = (0, 0, −5), t_ca = 5, d² = 25 − 25 = 0,
 * t_hc = √(1 − 0) = 1, t = t_ca − t_hc = 4. */
static void geometric_hits_at_t_ca_minus_t_hc(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {0, 0, -1}};
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &is));
    RS_ASSERT_NEAR(is.t, 4.0, 0.0);
}

/* Tangent: the ray x = 1 touches the unit sphere at (1, 0, −5): d² == r², t_hc = 0. */
static void tangent_ray_hits_once_with_both_methods(void **state)
{
    (void)state;
    rs_isect a, g;
    rs_ray ray = {{1, 0, 0}, {0, 0, -1}};
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &a));
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &g));
    RS_ASSERT_NEAR(a.t, 5.0, 0.0);
    RS_ASSERT_NEAR(g.t, 5.0, 0.0);
}

static void ray_beside_the_sphere_misses(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{2, 0, 0}, {0, 0, -1}};
    assert_false(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &is));
    assert_false(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &is));
}

/* Sphere behind the origin: geometric exits on t_ca = −5 < 0; algebraic finds both
 * roots negative (−6, −4) and reports the farther, −4, for the caller to reject. */
static void sphere_behind_the_origin_is_not_hit(void **state)
{
    (void)state;
    rs_isect is;
    rs_ray ray = {{0, 0, 0}, {0, 0, 1}};
    assert_false(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &is));
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &is));
    RS_ASSERT_NEAR(is.t, -4.0, 0.0);
    assert_false(is.t > RS_T_EPS);
}

/* Origin inside, looking away from O: t_ca = −0.5 < 0, yet |L|² = 0.25 < r² = 1,
 * so the lecture's early-out would miss. Roots −1.5 and 0.5: the hit is t1 = 0.5. */
static void origin_inside_with_negative_t_ca_still_hits(void **state)
{
    (void)state;
    rs_isect a, g;
    rs_ray ray = {{0, 0, -5.5}, {0, 0, -1}};
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &a));
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &g));
    RS_ASSERT_NEAR(a.t, 0.5, 0.0);
    RS_ASSERT_NEAR(g.t, 0.5, 0.0);
}

static void non_unit_direction_gives_t_along_V(void **state)
{
    (void)state;
    rs_isect a, g;
    rs_ray ray = {{0, 0, 0}, {0, 0, -2}};   /* a = 4: the hit at distance 4 is t = 2 */
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_ALGEBRAIC, &a));
    assert_true(both(&unit_at_minus5, ray, RS_SPHERE_GEOMETRIC, &g));
    RS_ASSERT_NEAR(a.t, 2.0, 0.0);
    RS_ASSERT_NEAR(g.t, 2.0, 0.0);
}

static void normal_is_P_minus_O_over_r(void **state)
{
    (void)state;
    rs_shape s = {.type = RS_SHAPE_SPHERE, .u.sphere = unit_at_minus5};
    rs_isect is = {0};
    RS_ASSERT_VEC_NEAR(rs_shape_normal(&s, rs_v3(0, 0, -4), &is), 0.0, 0.0, 1.0, 0.0);
    rs_vec3 lo, hi;
    rs_shape_bounds(&s, &lo, &hi);
    RS_ASSERT_VEC_NEAR(lo, -1.0, -1.0, -6.0, 0.0);
    RS_ASSERT_VEC_NEAR(hi, 1.0, 1.0, -4.0, 0.0);
}

/* Property: both methods agree on 10⁵ random rays, from outside and from inside.
 * Rays within 1e-7 (relative) of tangency are not compared: there the two formulas
 * round differently and either answer is right. */
static void both_methods_agree_on_random_rays(void **state)
{
    (void)state;
    const uint64_t seed = 20261213;
    rs_rng rng = {seed};
    int compared = 0, hits = 0, inside = 0;
    for (int k = 0; k < 100000; k++) {
        rs_sphere s = {{rs_rng_range(&rng, -5, 5), rs_rng_range(&rng, -5, 5), rs_rng_range(&rng, -5, 5)},
                       rs_rng_range(&rng, 0.1, 4)};
        rs_vec3 P0 = {rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8), rs_rng_range(&rng, -8, 8)};
        rs_vec3 V = rs_normalize(rs_v3(rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1), rs_rng_range(&rng, -1, 1)));
        if (k % 4 == 0) V = rs_normalize(rs_sub(s.O, P0));   /* aim at the centre: many hits */
        rs_vec3 L = rs_sub(s.O, P0);
        double t_ca = rs_dot(L, V), d2 = rs_dot(L, L) - (t_ca * t_ca), r2 = s.r * s.r;
        if (fabs(d2 - r2) <= 1e-7 * r2) continue;
        rs_ray ray = {P0, V};
        rs_isect a, g;
        bool ha = rs_sphere_intersect(&s, &ray, RS_SPHERE_ALGEBRAIC, 0, &a, NULL) && a.t > RS_T_EPS;
        bool hg = rs_sphere_intersect(&s, &ray, RS_SPHERE_GEOMETRIC, 0, &g, NULL) && g.t > RS_T_EPS;
        if (ha != hg) fail_msg("seed %llu ray %d: algebraic %d, geometric %d", (unsigned long long)seed, k, ha, hg);
        if (ha) {
            RS_ASSERT_NEAR(a.t, g.t, 1e-9 * (1.0 + fabs(g.t)));
            hits++;
            inside += rs_dot(L, L) < r2;
        }
        compared++;
    }
    assert_true(compared > 99000);
    assert_true(hits > 25000);
    assert_true(inside > 100);
}

/* An eye far from a small sphere (10^k radii away, k up to 12, well inside the working
 * range): a ray aimed through O + d·n (n ⟂ the line of sight) passes the centre at
 * D = d·far/√(far² + d²). Independent reasoning: it hits exactly when D < r, first at
 * t = t_ca − √(r² − D²) with t_ca = far²/√(far² + d²). Written as b² − 4ac, the
 * discriminant is rounding from about 1e8 radii on (the fuzzers' finding: a ray 4.5
 * radii off hit from 1e9 away); both methods must be right at every distance.
 * Distances within 1e-6 r of r are left out. */
static void a_far_eye_sees_the_sphere_exactly_where_it_is(void **state)
{
    (void)state;
    const rs_sphere s = {{0, 1.5, 1.25}, 1.0};
    rs_rng rng = {1234};
    int hits = 0, misses = 0;
    for (int k = 0; k <= 12; k++) {
        const double far = pow(10.0, k) + 2.0;
        for (int n = 0; n < 400; n++) {
            const double d = rs_rng_range(&rng, 0.0, 5.0);
            const double len = sqrt((far * far) + (d * d)), D = d * far / len;
            if (fabs(D - s.r) < 1e-6) continue;
            const double ang = rs_rng_range(&rng, 0.0, 6.283185307179586);
            const rs_vec3 eye = rs_add(s.O, rs_v3(far, 0, 0));
            const rs_vec3 aim = rs_add(s.O, rs_v3(0, d * cos(ang), d * sin(ang)));
            rs_ray ray = {eye, rs_normalize(rs_sub(aim, eye))};
            rs_isect ia, ig;
            const bool ha = both(&s, ray, RS_SPHERE_ALGEBRAIC, &ia), hg = both(&s, ray, RS_SPHERE_GEOMETRIC, &ig);
            if (ha != (D < s.r) || hg != (D < s.r))
                fail_msg("eye %.3g away, offset %.6g: algebraic %d, geometric %d, want %d", far, D, ha, hg, D < s.r);
            if (ha) {
                const double want = (far * far / len) - sqrt((s.r * s.r) - (D * D));
                RS_ASSERT_NEAR(ia.t, want, 1e-12 * far + 1e-9);
                RS_ASSERT_NEAR(ig.t, want, 1e-12 * far + 1e-9);
                hits++;
            } else {
                misses++;
            }
        }
    }
    assert_true(hits > 800 && misses > 3000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_far_eye_sees_the_sphere_exactly_where_it_is),
        cmocka_unit_test(algebraic_hits_at_the_near_root),
        cmocka_unit_test(geometric_hits_at_t_ca_minus_t_hc),
        cmocka_unit_test(tangent_ray_hits_once_with_both_methods),
        cmocka_unit_test(ray_beside_the_sphere_misses),
        cmocka_unit_test(sphere_behind_the_origin_is_not_hit),
        cmocka_unit_test(origin_inside_with_negative_t_ca_still_hits),
        cmocka_unit_test(non_unit_direction_gives_t_along_V),
        cmocka_unit_test(normal_is_P_minus_O_over_r),
        cmocka_unit_test(both_methods_agree_on_random_rays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

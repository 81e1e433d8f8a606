/* test_tribox.c: the triangle-box test that indexes the grid's cells and the octree's
 * octants (src/accel/tribox.h): it may keep a box the triangle misses, never drop one
 * it meets, whatever the rounding; and it drops the boxes a triangle clearly misses
 * (Akenine-Möller's separating axes: the normal and the edge cross products). */
#include "test_util.h"

#include "../src/accel/tribox.h"

static bool meets(rs_vec3 A, rs_vec3 B, rs_vec3 C, rs_vec3 lo, rs_vec3 hi, double margin)
{
    rs_tribox tb;
    double c[3], h[3];
    rs_tribox_init(&tb, A, B, C);
    rs_tribox_box(lo, hi, margin, c, h);
    return rs_tribox_meets(&tb, c, h);
}

/* The triangle (0.5,0.5) (3.5,0.5) (0.5,3.5) at z = 0.5: its long edge is x + y = 4.
 * The unit box [2.5,3.5]² lies beyond it (its nearest corner has x + y = 5), the box
 * [1,2]² inside it. Only the edge's normal (1,1,0), a cross product of z with that
 * edge, separates the first: the box axes do not (the triangle's box overlaps it). */
static void a_box_beyond_the_long_edge_is_dropped_and_one_inside_kept(void **state)
{
    (void)state;
    const rs_vec3 A = rs_v3(0.5, 0.5, 0.5), B = rs_v3(3.5, 0.5, 0.5), C = rs_v3(0.5, 3.5, 0.5);
    assert_false(meets(A, B, C, rs_v3(2.5, 2.5, 0), rs_v3(3.5, 3.5, 1), 0.0));
    assert_true(meets(A, B, C, rs_v3(1, 1, 0), rs_v3(2, 2, 1), 0.0));
}

/* The box [3,4]×[1,2] touches the triangle above only at its corner (3, 1), a point of
 * the long edge (3 + 1 = 4): touching is meeting, kept even with no margin at all. So
 * is [2,3]×[2,3] (corner (2,2) on the edge) and [1,2]×[3,4] (corner (1,3)). */
static void a_box_touching_the_triangle_at_a_corner_is_kept(void **state)
{
    (void)state;
    const rs_vec3 A = rs_v3(0.5, 0.5, 0.5), B = rs_v3(3.5, 0.5, 0.5), C = rs_v3(0.5, 3.5, 0.5);
    assert_true(meets(A, B, C, rs_v3(3, 1, 0), rs_v3(4, 2, 1), 0.0));
    assert_true(meets(A, B, C, rs_v3(2, 2, 0), rs_v3(3, 3, 1), 0.0));
    assert_true(meets(A, B, C, rs_v3(1, 3, 0), rs_v3(2, 4, 1), 0.0));
}

/* A box that misses the long edge by a gap g along its normal: moved out by
 * g·(1,1)/2 from the touching position, its corner has x + y = 4 + g. With a margin
 * m > g/2 per axis (the box grown by m reaches back over the edge) it is kept; with
 * m well below g/2 it is dropped. */
static void a_box_within_the_margin_is_kept_and_one_beyond_dropped(void **state)
{
    (void)state;
    const rs_vec3 A = rs_v3(0.5, 0.5, 0.5), B = rs_v3(3.5, 0.5, 0.5), C = rs_v3(0.5, 3.5, 0.5);
    const double g = 1e-6;
    const rs_vec3 lo = rs_v3(2 + (g / 2), 2 + (g / 2), 0), hi = rs_v3(3 + (g / 2), 3 + (g / 2), 1);
    assert_true(meets(A, B, C, lo, hi, g));
    assert_false(meets(A, B, C, lo, hi, g / 100));
}

/* A triangle lying in the face z = 1 of the box [0,1]³ meets the box (and its
 * neighbour above, [0,1]²×[1,2]); one at z = 1 + 1e-3 only the one above. The normal
 * axis z decides. */
static void a_triangle_in_a_face_meets_the_boxes_on_both_sides(void **state)
{
    (void)state;
    const rs_vec3 A = rs_v3(0.2, 0.2, 1), B = rs_v3(0.8, 0.2, 1), C = rs_v3(0.2, 0.8, 1);
    assert_true(meets(A, B, C, rs_v3(0, 0, 0), rs_v3(1, 1, 1), 0.0));
    assert_true(meets(A, B, C, rs_v3(0, 0, 1), rs_v3(1, 1, 2), 0.0));
    const rs_vec3 up = rs_v3(0, 0, 1e-3);
    assert_false(meets(rs_add(A, up), rs_add(B, up), rs_add(C, up), rs_v3(0, 0, 0), rs_v3(1, 1, 1), 0.0));
    assert_true(meets(rs_add(A, up), rs_add(B, up), rs_add(C, up), rs_v3(0, 0, 1), rs_v3(1, 1, 2), 0.0));
}

/* Far from the origin and at every scale, a triangle through a box's corner point is
 * never dropped: the margin of rounding scales with the coordinates. Random
 * triangles with one vertex at a corner of the box [c, c + s]³ (c up to 1e6, s from
 * 1e-6 to 1e3), the other two outside it; never dropped. Seed 7. */
static void a_triangle_through_a_box_corner_is_never_dropped_at_any_scale(void **state)
{
    (void)state;
    rs_rng rng = {7};
    for (int k = 0; k < 100000; k++) {
        const double c = rs_rng_range(&rng, -1e6, 1e6) * (k % 3 == 0 ? 1e-6 : 1.0);
        const double s = pow(10.0, rs_rng_range(&rng, -6, 3));
        const rs_vec3 lo = rs_v3(c, c + s, c - s), hi = rs_add(lo, rs_v3(s, s, s));
        const rs_vec3 corner = rs_v3((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
        const rs_vec3 out = rs_v3((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
        const rs_vec3 B = rs_add(corner, rs_scale(rs_v3(out.x * rs_rng_uniform(&rng), out.y, out.z * rs_rng_uniform(&rng)), s));
        const rs_vec3 C = rs_add(corner, rs_scale(rs_v3(out.x, out.y * rs_rng_uniform(&rng), out.z), s * 3));
        if (!meets(corner, B, C, lo, hi, 0.0))
            fail_msg("case %d: the triangle (%.17g %.17g %.17g) (%.17g %.17g %.17g) (%.17g %.17g %.17g) through a corner "
                     "of [%.17g %.17g %.17g]-[%.17g %.17g %.17g] was dropped", k, corner.x, corner.y, corner.z, B.x, B.y,
                     B.z, C.x, C.y, C.z, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    }
}

/* A tiny triangle (1e-9 across) inside a huge box, and a huge one (1e9) across a tiny
 * box: both meet. A tiny one just outside the face x = 1, by 1e-7, does not: its edge
 * along y gives the axis z × E = x, which separates. */
static void tiny_and_huge_triangles_meet_the_boxes_they_cross(void **state)
{
    (void)state;
    const rs_vec3 P = rs_v3(3, 4, 5);
    assert_true(meets(P, rs_add(P, rs_v3(1e-9, 0, 0)), rs_add(P, rs_v3(0, 1e-9, 0)), rs_v3(-1e3, -1e3, -1e3),
                      rs_v3(1e3, 1e3, 1e3), 0.0));
    assert_true(meets(rs_v3(-1e9, -1e9, 0.5), rs_v3(1e9, -1e9, 0.5), rs_v3(0, 1e9, 0.5), rs_v3(0, 0, 0), rs_v3(1e-6, 1e-6, 1),
                      0.0));
    const rs_vec3 Q = rs_v3(1 + 1e-7, 0.5, 0.5);
    assert_false(meets(Q, rs_add(Q, rs_v3(1e-9, 0, 0)), rs_add(Q, rs_v3(1e-9, 1e-9, 0)), rs_v3(0, 0, 0), rs_v3(1, 1, 1), 0.0));
}

/* A degenerate triangle (three points on a line) and coordinates beyond what
 * products can hold: the test keeps the box (no axis can prove it misses). */
static void degenerate_and_overflowing_triangles_keep_the_box(void **state)
{
    (void)state;
    assert_true(meets(rs_v3(0.5, 0.5, 0.5), rs_v3(0.6, 0.6, 0.6), rs_v3(0.7, 0.7, 0.7), rs_v3(0, 0, 0), rs_v3(1, 1, 1), 0.0));
    assert_true(meets(rs_v3(-1e300, 0, 0), rs_v3(1e300, 0, 0), rs_v3(0, 1e300, 0), rs_v3(0, 0, 0), rs_v3(1, 1, 1), 0.0));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_box_beyond_the_long_edge_is_dropped_and_one_inside_kept),
        cmocka_unit_test(a_box_touching_the_triangle_at_a_corner_is_kept),
        cmocka_unit_test(a_box_within_the_margin_is_kept_and_one_beyond_dropped),
        cmocka_unit_test(a_triangle_in_a_face_meets_the_boxes_on_both_sides),
        cmocka_unit_test(a_triangle_through_a_box_corner_is_never_dropped_at_any_scale),
        cmocka_unit_test(tiny_and_huge_triangles_meet_the_boxes_they_cross),
        cmocka_unit_test(degenerate_and_overflowing_triangles_keep_the_box),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

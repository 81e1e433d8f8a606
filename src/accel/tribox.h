/* tribox.h: does a triangle meet a box? The separating-axis test, made safe from
 * rounding, for listing a triangle only in the grid cells and octree octants it
 * touches (grid_build.c, octree_build.c).
 * Lessons 16 and 17: "a primitive is listed in every cell it overlaps"; the test is
 * Akenine-Möller's, "Fast 3D triangle-box overlap testing" (2001).
 *
 * A triangle and a box are disjoint exactly when some axis separates their
 * projections, and 13 axes suffice: the box's normals x, y, z, the triangle's normal,
 * and the 9 cross products of x, y, z with the triangle's edges. The callers ask only
 * about cells that the triangle's padded box overlaps, which the box's normals hardly
 * ever separate, so those three are left out: the test then keeps a cell it might
 * have dropped, never the other way. Any vector serves as an axis, so the axes as
 * computed (rounded) are as good as the exact ones; only the projections are rounded,
 * and an axis separates here only by more than a bound on that rounding:
 *
 *   with u = 2^-53, γ_n = n·u/(1 − n·u), S = max_i Σ_k |a_k||T_i,k|, C = max_k |c_k|:
 *   fl(a·T_i) is within γ_3·S of a·T_i, fl(a·c) within γ_3·‖a‖₁·C of a·c, the radius
 *   fl(Σ h_k|a_k|) within γ_3 of it, and the difference of the projections within
 *   u·(S + ‖a‖₁·C)·(1 + γ_3). A margin of 16u·(S + ‖a‖₁·C + r) exceeds the sum
 *   (about 10u of it) with room for the rounding of the margin itself, and 2^-1020
 *   covers products that fall below the normal range.
 *
 * So rs_tribox_meets is false only when the exact triangle misses the exact box
 * c ± h. NaN and infinities (overflowing products) compare false: the box is kept. */
#ifndef RS_TRIBOX_H
#define RS_TRIBOX_H

#include "accel_int.h"

#define RS_TRIBOX_AXES 10   /* the normal, then the 9 cross products */
#define RS_TRIBOX_U (8.0 * DBL_EPSILON)   /* 16u: the margin's relative part */

typedef struct rs_tribox {
    double a[RS_TRIBOX_AXES][3];    /* the axes: N = E_0 × E_1, then unit_k × E_j */
    double pmin[RS_TRIBOX_AXES];    /* the triangle's projection on each axis, as computed */
    double pmax[RS_TRIBOX_AXES];
    double a1[RS_TRIBOX_AXES];      /* ‖a‖₁ */
    double err[RS_TRIBOX_AXES];     /* the margin's part from the triangle: 16u·S + 2^-1020 */
} rs_tribox;

/* The triangle T_0 T_1 T_2's projections, once per triangle. */
static inline void rs_tribox_init(rs_tribox *tb, rs_vec3 T0, rs_vec3 T1, rs_vec3 T2)
{
    const double T[3][3] = {{T0.x, T0.y, T0.z}, {T1.x, T1.y, T1.z}, {T2.x, T2.y, T2.z}};
    double E[3][3];
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++) E[j][k] = T[(j + 1) % 3][k] - T[j][k];
    int n = 0;
    tb->a[n][0] = (E[0][1] * E[1][2]) - (E[0][2] * E[1][1]);
    tb->a[n][1] = (E[0][2] * E[1][0]) - (E[0][0] * E[1][2]);
    tb->a[n][2] = (E[0][0] * E[1][1]) - (E[0][1] * E[1][0]);
    n++;
    /* unit_k × E_j: x × E = (0, −E_z, E_y), y × E = (E_z, 0, −E_x), z × E = (−E_y, E_x, 0). */
    for (int k = 0; k < 3; k++) {
        for (int j = 0; j < 3; j++, n++) {
            const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
            tb->a[n][k] = 0.0;
            tb->a[n][k1] = -E[j][k2];
            tb->a[n][k2] = E[j][k1];
        }
    }
    for (n = 0; n < RS_TRIBOX_AXES; n++) {
        const double *a = tb->a[n];
        double lo = INFINITY, hi = -INFINITY, S = 0.0;
        for (int i = 0; i < 3; i++) {
            const double p = (a[0] * T[i][0]) + (a[1] * T[i][1]) + (a[2] * T[i][2]);
            const double s = (fabs(a[0]) * fabs(T[i][0])) + (fabs(a[1]) * fabs(T[i][1])) + (fabs(a[2]) * fabs(T[i][2]));
            lo = p < lo ? p : lo;
            hi = p > hi ? p : hi;
            S = s > S ? s : S;
        }
        tb->pmin[n] = lo;
        tb->pmax[n] = hi;
        tb->a1[n] = fabs(a[0]) + fabs(a[1]) + fabs(a[2]);
        tb->err[n] = (RS_TRIBOX_U * S) + 0x1p-1020;
    }
}

/* False only when the triangle surely misses the box of centre c and half-extents h
 * (some axis separates them by more than the test's rounding); true otherwise. */
static inline bool rs_tribox_meets(const rs_tribox *tb, const double c[3], const double h[3])
{
    const double C = fmax(fabs(c[0]), fmax(fabs(c[1]), fabs(c[2])));
    for (int n = 0; n < RS_TRIBOX_AXES; n++) {
        const double *a = tb->a[n];
        const double q = (a[0] * c[0]) + (a[1] * c[1]) + (a[2] * c[2]);
        const double r = (h[0] * fabs(a[0])) + (h[1] * fabs(a[1])) + (h[2] * fabs(a[2]));
        const double bound = r + (tb->err[n] + (RS_TRIBOX_U * ((tb->a1[n] * C) + r)));
        if ((tb->pmin[n] - q > bound) || (q - tb->pmax[n] > bound)) return false;
    }
    return true;
}

/* The centre and half-extents of a box holding [lo − margin, hi + margin] whatever
 * the rounding of c and h: h is widened by 2^-50 of itself and of |c|, more than the
 * rounding of (lo + hi)/2 and (hi − lo)/2 (2^-52 of them) can take away. */
static inline void rs_tribox_box(rs_vec3 lo, rs_vec3 hi, double margin, double c[3], double h[3])
{
    const double l[3] = {lo.x, lo.y, lo.z}, u[3] = {hi.x, hi.y, hi.z};
    for (int k = 0; k < 3; k++) {
        c[k] = 0.5 * (l[k] + u[k]);
        h[k] = (((0.5 * (u[k] - l[k])) + margin) * (1.0 + 0x1p-50)) + (0x1p-50 * fabs(c[k]));
    }
}

#endif

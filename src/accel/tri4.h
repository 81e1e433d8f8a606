/* tri4.h: the lecture's edge test, settled four triangles at a time where it can
 * be, for the accelerators' leaves and cells (bvh.c, grid.c, octree.c, bsp.c).
 * Lesson 06: the signs of V·N1 for the three edges; lesson 15: a leaf is a short
 * list, tested in one go.
 *
 * Exact: a float pass with a proven error bound (edges4 below) sorts each triangle
 * into sure miss, sure inside or doubtful; a doubtful one, and every other primitive,
 * runs the lecture's test (rs_accel_try_prim), and a sure inside takes its t from the
 * test's own plane step (rs_triangle_plane_t), so the hit is list's, bit for bit.
 * Only untraced: a trace runs every test whole.
 *
 * Two ways in: rs_tri4_leaf gathers each lane from the triangle and its vertices (the
 * BVH); rs_tri4_leaf_pre from a record per triangle that an accelerator keeps
 * (rs_edges_pre: the ray-free part, computed once), with the tameness of the
 * vertices decided per triangle (rs_tri_of_tame) rather than for the whole scene
 * (the grid and the octree, whose cells hand it more triangles per ray). */
#ifndef RS_TRI4_H
#define RS_TRI4_H

#include "accel_int.h"
#include "v4.h"

#define RS_TAME 0x1p40   /* coordinates the float tests bound safely */

/* The ranges within which the float tests' bounds hold (see edges4 and the BVH's
 * box4): a coordinate 0 or within [2^-60, 2^40), a direction component 0 or within
 * [2^-64, 2^20). */
static inline bool rs_tame_point(double x)
{
    const double a = fabs(x);
    return (a == 0.0) | ((a >= 0x1p-60) & (a < RS_TAME));
}
static inline bool rs_tame_dir(double v)
{
    const double a = fabs(v);
    return (a == 0.0) | ((a >= 0x1p-64) & (a < 0x1p20));
}

/* The edge test without its square roots, four triangles at a time in float.
 * rs_triangle_intersect's edge test (triangle.c, inside_by_edges) accepts P when
 * its three signs of t·(V·N1_k) agree, N1_k = normalize(c_k) and
 * c_k = P_{k+1} × P_k, where P_k = T_k − P0. With the edges E_k = T_{k+1} − T_k,
 * c_k = E_k × P_k, so c_0 = E_0 × P_0, c_2 = E_2 × P_0 and c_1 = E_1 × P_0 + E_1 × E_0,
 * and V·(E_k × P_0) = E_k·W with W = P_0 × V: one cross product per triangle.
 *
 * The bound. P_0, E_0 and E_1 are differences taken in double, then rounded to
 * float (relative error u = 2^-24 each, so the bound scales with the edges, not
 * with the coordinates); E_2 = −(E_0 + E_1) in float. Following each rounding,
 * the computed D_k differs from the exact V·c_k by less than
 * u·‖V‖₁·E·(55·R + 19·E), with R = max |P_0| and E = max |E_0|, |E_1| (components);
 * the double test's own c_k, N1_k and dot, scaled back by |c_k|, differ from it by
 * less than 13·2^-53·‖V‖₁·(R + 2E)²; and the test takes a dot within its rounding
 * band (tol in inside_by_edges, at most 48·2^-52·‖V‖₁·(R + 2E)² in these units) as 0.
 * B below is above all three (its second term is 2^-45, twice what the first two
 * need, so a sure sign here is beyond the band there), plus 2^-80 for the
 * few subnormals tame inputs allow (|coordinates| < 2^40, |V_i| < 2^20). So
 * D_k > B means the double test's dot is > 0 (t > 0 keeps the sign, and such a dot
 * cannot round to zero), D_k < −B that it is < 0: when two are strictly opposite
 * the test rejects, when all three agree strictly it accepts, and only otherwise
 * must it run. */
typedef struct rs_edge_lanes {
    _Alignas(16) float px[4];   /* P_0 = T_1 − P0 */
    float py[4], pz[4];
    float e0x[4], e0y[4], e0z[4];   /* E_0 = T_2 − T_1 */
    float e1x[4], e1y[4], e1z[4];   /* E_1 = T_3 − T_2 */
} rs_edge_lanes;

static inline void rs_edges_gather(const rs_scene *scene, const rs_tri *tri, const rs_ray *ray, rs_edge_lanes *L, int l)
{
    const rs_vec3 A = scene->vertices[tri->v[0]], B = scene->vertices[tri->v[1]], C = scene->vertices[tri->v[2]];
    L->px[l] = (float)(A.x - ray->P0.x);
    L->py[l] = (float)(A.y - ray->P0.y);
    L->pz[l] = (float)(A.z - ray->P0.z);
    L->e0x[l] = (float)(B.x - A.x);
    L->e0y[l] = (float)(B.y - A.y);
    L->e0z[l] = (float)(B.z - A.z);
    L->e1x[l] = (float)(C.x - B.x);
    L->e1y[l] = (float)(C.y - B.y);
    L->e1z[l] = (float)(C.z - B.z);
}

/* A triangle's part of its lane that does not depend on the ray, for an accelerator
 * to compute once (rs_edges_pre) and keep by triangle index: T_1 in double, and E_0,
 * E_1 rounded to float as rs_edges_gather rounds them, so that rs_edges_gather_pre
 * fills the very same lane from one record instead of the triangle and its three
 * vertices. */
typedef struct rs_edges_pre {
    double T1[3];   /* T_1 */
    float E0[3];    /* E_0 = T_2 − T_1 */
    float E1[3];    /* E_1 = T_3 − T_2 */
} rs_edges_pre;

static inline void rs_edges_pre_of(const rs_scene *scene, const rs_tri *tri, rs_edges_pre *p)
{
    const rs_vec3 A = scene->vertices[tri->v[0]], B = scene->vertices[tri->v[1]], C = scene->vertices[tri->v[2]];
    p->T1[0] = A.x;
    p->T1[1] = A.y;
    p->T1[2] = A.z;
    p->E0[0] = (float)(B.x - A.x);
    p->E0[1] = (float)(B.y - A.y);
    p->E0[2] = (float)(B.z - A.z);
    p->E1[0] = (float)(C.x - B.x);
    p->E1[1] = (float)(C.y - B.y);
    p->E1[2] = (float)(C.z - B.z);
}

static inline void rs_edges_gather_pre(const rs_edges_pre *p, const rs_ray *ray, rs_edge_lanes *L, int l)
{
    L->px[l] = (float)(p->T1[0] - ray->P0.x);
    L->py[l] = (float)(p->T1[1] - ray->P0.y);
    L->pz[l] = (float)(p->T1[2] - ray->P0.z);
    L->e0x[l] = p->E0[0];
    L->e0y[l] = p->E0[1];
    L->e0z[l] = p->E0[2];
    L->e1x[l] = p->E1[0];
    L->e1y[l] = p->E1[1];
    L->e1z[l] = p->E1[2];
}

/* An unused lane: all zero, so that it is never sure of anything. */
static inline void rs_edges_clear(rs_edge_lanes *L, int l)
{
    L->px[l] = L->py[l] = L->pz[l] = 0.0f;
    L->e0x[l] = L->e0y[l] = L->e0z[l] = 0.0f;
    L->e1x[l] = L->e1y[l] = L->e1z[l] = 0.0f;
}

static inline v4 rs_v4_max3(v4 a, v4 b, v4 c) { return v4_max(a, v4_max(b, c)); }

/* Lanes the double test surely rejects in *out, surely accepts in *in. */
static inline void rs_edges4(const rs_edge_lanes *L, const v4 *V, float V_l1, unsigned *out, unsigned *in)
{
    const v4 px = v4_load(L->px), py = v4_load(L->py), pz = v4_load(L->pz);
    const v4 ax = v4_load(L->e0x), ay = v4_load(L->e0y), az = v4_load(L->e0z);
    const v4 bx = v4_load(L->e1x), by = v4_load(L->e1y), bz = v4_load(L->e1z);
    const v4 cx = v4_neg(v4_add(ax, bx)), cy = v4_neg(v4_add(ay, by)), cz = v4_neg(v4_add(az, bz));
    /* W = P_0 × V */
    const v4 wx = v4_sub(v4_mul(py, V[2]), v4_mul(pz, V[1]));
    const v4 wy = v4_sub(v4_mul(pz, V[0]), v4_mul(px, V[2]));
    const v4 wz = v4_sub(v4_mul(px, V[1]), v4_mul(py, V[0]));
    /* E_1 × E_0 */
    const v4 nx = v4_sub(v4_mul(by, az), v4_mul(bz, ay));
    const v4 ny = v4_sub(v4_mul(bz, ax), v4_mul(bx, az));
    const v4 nz = v4_sub(v4_mul(bx, ay), v4_mul(by, ax));
    const v4 D0 = v4_add(v4_add(v4_mul(ax, wx), v4_mul(ay, wy)), v4_mul(az, wz));
    const v4 D2 = v4_add(v4_add(v4_mul(cx, wx), v4_mul(cy, wy)), v4_mul(cz, wz));
    const v4 D1 = v4_add(v4_add(v4_add(v4_mul(bx, wx), v4_mul(by, wy)), v4_mul(bz, wz)),
                         v4_add(v4_add(v4_mul(V[0], nx), v4_mul(V[1], ny)), v4_mul(V[2], nz)));
    const v4 R = rs_v4_max3(v4_abs(px), v4_abs(py), v4_abs(pz));
    const v4 E = v4_max(rs_v4_max3(v4_abs(ax), v4_abs(ay), v4_abs(az)), rs_v4_max3(v4_abs(bx), v4_abs(by), v4_abs(bz)));
    const v4 R2E = v4_add(R, v4_add(E, E));
    const v4 bound = v4_add(v4_mul(v4_set1(V_l1), v4_add(v4_mul(v4_set1(0x1p-18f), v4_mul(E, v4_add(R, E))),
                                                         v4_mul(v4_set1(0x1p-45f), v4_mul(R2E, R2E)))),
                            v4_set1(0x1p-80f));
    const v4 nbound = v4_neg(bound);
    const unsigned p0 = v4_gt(D0, bound), p1 = v4_gt(D1, bound), p2 = v4_gt(D2, bound);
    const unsigned n0 = v4_gt(nbound, D0), n1 = v4_gt(nbound, D1), n2 = v4_gt(nbound, D2);
    *out = (p0 | p1 | p2) & (n0 | n1 | n2);
    *in = (p0 & p1 & p2) | (n0 & n1 & n2);
}

/* One ray's part of the four-triangle test: set up once per ray (rs_tri4_begin),
 * used in every leaf (rs_tri4_leaf), finished once (rs_tri4_end). */
typedef struct rs_tri4_ray {
    bool on;          /* edges4 may be used: the edge method, a tame ray and scene (and, in the leaf, untraced) */
    bool pending;     /* the hit kept was decided by edges4: its weights are still to compute */
    float V_l1;       /* ‖V‖₁, rounded up */
    v4 V[3];          /* V's components in every lane */
} rs_tri4_ray;

static inline bool rs_tame_ray(const rs_ray *ray)
{
    return (unsigned)rs_tame_point(ray->P0.x) & rs_tame_point(ray->P0.y) & rs_tame_point(ray->P0.z) & rs_tame_dir(ray->V.x) &
           rs_tame_dir(ray->V.y) & rs_tame_dir(ray->V.z);
}

/* tame: the ray is (rs_tame_ray). A triangle out of range is kept from the float test
 * by its tri_of −1 (rs_tri_of_tame), one triangle at a time. */
static inline void rs_tri4_begin(rs_tri4_ray *q, const rs_ray *ray, const rs_methods *m, bool tame)
{
    q->on = tame && m->triangle == RS_TRIANGLE_EDGES;
    q->pending = false;
    q->V_l1 = (float)(fabs(ray->V.x) + fabs(ray->V.y) + fabs(ray->V.z)) * (1.0f + 0x1p-20f);
    q->V[0] = v4_set1((float)ray->V.x);
    q->V[1] = v4_set1((float)ray->V.y);
    q->V[2] = v4_set1((float)ray->V.z);
}

/* The triangle index of primitive k in scene->tris, or −1 when k is not a triangle. */
static inline int32_t rs_tri_of(const rs_scene *scene, int32_t k)
{
    const rs_prim p = scene->prims[k];
    return rs_prim_kind(p) == RS_SHAPE_TRIANGLE ? (int32_t)rs_prim_index(p) : -1;
}

/* The triangle index of primitive k for an accelerator's tri_of (rs_tri4_leaf_pre):
 * −1 when k is not a triangle, or when a vertex lies out of the float test's range
 * (rs_tame_point), so that such a triangle takes the lecture's test whole and the
 * others still go four at a time: tameness per triangle, not for the whole scene. */
static inline int32_t rs_tri_of_tame(const rs_scene *scene, int32_t k)
{
    const int32_t t = rs_tri_of(scene, k);
    if (t < 0) return -1;
    for (int i = 0; i < 3; i++) {
        const rs_vec3 T = scene->vertices[scene->tris[t].v[i]];
        if (!(rs_tame_point(T.x) && rs_tame_point(T.y) && rs_tame_point(T.z))) return -1;
    }
    return t;
}

/* A triangle edges4 found surely inside: its exact t (the very rs_triangle_plane_t of
 * the test) and the closest-hit rule; a hit kept so leaves its barycentric weights to
 * rs_tri4_end (q->pending). */
static inline bool rs_tri4_inside(const rs_scene *scene, rs_tri4_ray *q, int k, int32_t ti, const rs_ray *ray,
                                  rs_hit *hit)
{
    const rs_tri *t3 = &scene->tris[ti];
    double VdotN, P0dotN, t;
    if (!rs_triangle_plane_t(t3->N, t3->d, ray, &VdotN, &P0dotN, &t) || !rs_accel_closer(t, k, hit)) return false;
    hit->t = t;
    hit->prim = k;
    hit->object = scene->prim_object[k];
    q->pending = true;
    return true;
}

/* The lecture's closest-hit loop over prims[0..n), each by its exact test: traced
 * (the trace shows every test whole), or when the float test is off for this ray. */
RS_TWIN bool rs_tri4_exact(const rs_scene *scene, rs_tri4_ray *q, const int32_t *prims, uint32_t n,
                           const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    bool found = false;
    for (uint32_t k = 0; k < n; k++) found |= rs_accel_try_prim(scene, prims[k], ray, m, hit, stats, tr);
    if (found) q->pending = false;
    return found;
}

/* The closest-hit loop of the lecture over prims[0..n). tri_of[i] is prims[i]'s
 * triangle index in scene->tris, or −1 where rs_tri_of_tame says −1 (not a triangle,
 * or out of the float test's range: q's `tame` covers only the ray). With q->on, triangles go
 * four at a time through rs_edges4: a sure miss is rejected there, a sure inside
 * needs only its exact t (the very rs_triangle_plane_t of the test) and the
 * closest-hit rule, and a hit kept so leaves its barycentric weights to
 * rs_tri4_end (q->pending). Anything else takes rs_accel_try_prim. Each triangle
 * counts as one primitive test. Returns true when a closer hit was kept. */
RS_TWIN bool rs_tri4_leaf(const rs_scene *scene, rs_tri4_ray *q, const int32_t *prims, const int32_t *tri_of,
                          uint32_t n, const rs_ray *ray, const rs_methods *m, rs_hit *hit, rs_stats *stats,
                          rs_trace *tr)
{
    if (RS_TRACING(tr) || !q->on) return rs_tri4_exact(scene, q, prims, n, ray, m, hit, stats, tr);
    bool found = false;
    for (uint32_t base = 0; base < n; base += 4) {
        const uint32_t lanes = n - base < 4 ? n - base : 4;
        rs_edge_lanes L;
        int32_t ti[4];
        for (uint32_t l = 0; l < 4; l++) {
            ti[l] = l >= lanes ? -1 : tri_of[base + l];
            if (ti[l] >= 0) rs_edges_gather(scene, &scene->tris[ti[l]], ray, &L, (int)l);
            else rs_edges_clear(&L, (int)l);
        }
        unsigned out, in;
        rs_edges4(&L, q->V, q->V_l1, &out, &in);
        /* The lanes' outcomes read from the masks, the sure misses all at once (as in
         * rs_tri4_leaf_pre; issue 17: a branch per lane mispredicted): a cleared lane
         * is sure of nothing, so only a triangle's lane can be in out or in. */
        const unsigned valid = (1u << lanes) - 1;
        const unsigned missed = out & valid;
        if (stats != NULL) stats->prim_tests += (0x4332322132212110ull >> (4 * missed)) & 0xf;
        for (unsigned rest = valid & ~missed; rest != 0; rest &= rest - 1) {
            const int l = __builtin_ctz(rest);
            const int k = prims[base + (uint32_t)l];
            if (in & (1u << l)) {
                if (stats != NULL) stats->prim_tests++;
                found |= rs_tri4_inside(scene, q, k, ti[l], ray, hit);
            } else if (rs_accel_try_prim(scene, k, ray, m, hit, stats, tr)) {
                q->pending = false;
                found = true;
            }
        }
    }
    return found;
}

/* rs_tri4_leaf for an accelerator that keeps each triangle's rs_edges_pre record:
 * tri_of[i] is the index in pre of prims[i]'s record, or −1 where rs_tri_of_tame
 * says −1 (q's `tame` then needs only rs_tame_ray); the records may be in any order
 * (cell_search.h puts them in the cells' order), the triangle itself is found from
 * its primitive. A lane comes from one record, a lane without a triangle from a
 * zero record (E_0 = E_1 = 0 make every D_k of edges4 exactly 0, never beyond its
 * bound: sure of nothing, like rs_edges_clear's lane), and the lanes' outcomes are
 * read from the masks, the sure misses all at once: no branch on a lane's index or
 * kind in the common case. prims and tri_of hold n entries rounded up to a multiple
 * of 4, those past n with tri_of −1. The same tests, counts and hits as
 * rs_tri4_leaf. */
static const rs_edges_pre rs_edges_pre_none;

RS_TWIN bool rs_tri4_leaf_pre(const rs_scene *scene, rs_tri4_ray *q, const int32_t *prims, const int32_t *tri_of,
                              const rs_edges_pre *pre, uint32_t n, const rs_ray *ray, const rs_methods *m,
                              rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr) || !q->on) return rs_tri4_exact(scene, q, prims, n, ray, m, hit, stats, tr);
    bool found = false;
    for (uint32_t base = 0; base < n; base += 4) {
        const uint32_t lanes = n - base < 4 ? n - base : 4;
        rs_edge_lanes L;
        unsigned tri = 0;   /* the lanes holding a triangle */
        for (uint32_t l = 0; l < 4; l++) {
            const int32_t t = tri_of[base + l];
            rs_edges_gather_pre(t >= 0 ? &pre[t] : &rs_edges_pre_none, ray, &L, (int)l);
            tri |= (unsigned)(t >= 0) << l;
        }
        unsigned out, in;
        rs_edges4(&L, q->V, q->V_l1, &out, &in);
        const unsigned valid = (1u << lanes) - 1;
        const unsigned missed = out & tri & valid;
        /* popcount of the 4-bit mask, by a table of nibbles (no popcnt without -mpopcnt). */
        if (stats != NULL) stats->prim_tests += (0x4332322132212110ull >> (4 * missed)) & 0xf;
        for (unsigned rest = valid & ~missed; rest != 0; rest &= rest - 1) {
            const int l = __builtin_ctz(rest);
            const int k = prims[base + l];
            if ((tri & in) & (1u << l)) {
                if (stats != NULL) stats->prim_tests++;
                found |= rs_tri4_inside(scene, q, k, rs_tri_of(scene, k), ray, hit);
            } else if (rs_accel_try_prim(scene, k, ray, m, hit, stats, tr)) {
                q->pending = false;
                found = true;
            }
        }
    }
    return found;
}

/* The barycentric weights of a hit rs_tri4_leaf decided, by triangle.c's code. */
static inline void rs_tri4_end(const rs_scene *scene, const rs_tri4_ray *q, const rs_ray *ray, rs_hit *hit)
{
    if (!q->pending) return;
    rs_triangle tri;
    rs_scene_tri(scene, rs_prim_index(scene->prims[hit->prim]), &tri);
    rs_triangle_edges_isect(&tri, ray, hit->t, &hit->is);
}

#endif

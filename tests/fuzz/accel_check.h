/* accel_check.h: the property the accelerator targets check (fuzz_accel.c,
 * fuzz_extreme.c): on a loaded scene, bounds, bvh, grid, octree and bsp (axis and
 * auto) each return exactly the hit of brute force (--accel list), the same
 * primitive, t and weights bit for bit (tests/accel_util.h, rs_t_same_hit), on the
 * camera's rays and on rays aimed at the primitives, with both pairs of methods and
 * with t_max cut at list's hit (a shadow ray's query); and point location runs.
 * Issue 19: "every accelerator returns the hit of list". */
#ifndef RS_FUZZ_ACCEL_CHECK_H
#define RS_FUZZ_ACCEL_CHECK_H

#include <math.h>

#include "../../src/accel/accel.h"
#include "../../src/camera.h"
#include "../../src/scene.h"
#include "../../src/trace.h"

#define RS_FUZZ_W 8
#define RS_FUZZ_H 6
#define RS_FUZZ_AIMED 12   /* primitives aimed at, at most */

typedef struct rs_fuzz_accel {
    const char *name;
    rs_accel *accel;
} rs_fuzz_accel;

/* The hit of list (tests/accel_util.h, rs_t_same_hit): prim, t, and the weights of a hit, bit for bit. */
static inline bool rs_fuzz_same_hit(const rs_hit *got, const rs_hit *want)
{
    return got->prim == want->prim && memcmp(&got->t, &want->t, sizeof got->t) == 0 &&
           (want->prim < 0 || (memcmp(&got->is.alpha, &want->is.alpha, sizeof got->is.alpha) == 0 &&
                               memcmp(&got->is.beta, &want->is.beta, sizeof got->is.beta) == 0));
}

/* List's hit is an artefact of a test seen from far away: the ray starts more than
 * 1e6 times the primitive's size from it (where the lecture's tests lose digits: from
 * 1e9 away, d² = L·L − t_ca² of a unit sphere is all rounding), and the hit lies
 * outside the primitive's own box by more than the rounding of P0 + tV, so it cannot be
 * a point of the primitive; a structure that culls by box is right not to repeat it.
 * Nearer than that, a hit outside the box is compared like any other (a box too tight
 * is a bug), unless the ray is edge-on to a flat primitive. Found by fuzz_extreme:
 * tests/fuzz/README.md, findings 3 and 4 (open). */
static inline bool rs_fuzz_far_artefact(const rs_scene *scene, const rs_ray *ray, const rs_hit *want)
{
    if (want->prim < 0) return false;
    rs_vec3 lo, hi;
    rs_prim_bounds(scene, want->prim, &lo, &hi);
    const double P0[3] = {ray->P0.x, ray->P0.y, ray->P0.z}, V[3] = {ray->V.x, ray->V.y, ray->V.z};
    const double L[3] = {lo.x, lo.y, lo.z}, H[3] = {hi.x, hi.y, hi.z};
    double size = 0.0, dist = 0.0;
    bool outside = false;
    for (int a = 0; a < 3; a++) {
        const double step = want->t * V[a], P = P0[a] + step;
        const double tol = 1e-9 * (fabs(P0[a]) + fabs(step) + fabs(L[a]) + fabs(H[a])) + 1e-300;
        outside = outside || P < L[a] - tol || P > H[a] + tol;
        size = fmax(size, H[a] - L[a]);
        dist = fmax(dist, fabs(P0[a] - ((L[a] * 0.5) + (H[a] * 0.5))));
    }
    if (!outside) return false;
    if (isfinite(size) && dist > 1e6 * size) return true;
    /* Or the ray lies (nearly) in the plane of a triangle or polygon: edge-on, t is
     * the quotient of two roundings (finding 4, open). */
    const rs_shape_type kind = rs_prim_kind(scene->prims[want->prim]);
    if (kind != RS_SHAPE_TRIANGLE && kind != RS_SHAPE_POLYGON) return false;
    const rs_vec3 P = rs_add(ray->P0, rs_scale(ray->V, want->t));
    const rs_vec3 N = rs_prim_normal(scene, want->prim, P, &want->is);
    return fabs(rs_dot(N, ray->V)) < 1e-9 * rs_length(ray->V);
}

/* Known, not new findings: rays on which list's hit is an artefact (below), skipped
 * rather than compared. Define RS_FUZZ_STRICT to compare these rays too.
 * - The hit lies outside the primitive's box, seen from far away (rs_fuzz_far_artefact).
 * - Issue 19 item 1 (being fixed in triangle.c): the hit is a triangle's, at a point
 *   outside it by more than rounding, because the edge test's tolerance grows with the
 *   distance over the triangle's size; the same exception as test_accel.c's
 *   outside_its_triangle. */
static inline bool rs_fuzz_known_artefact(const rs_scene *scene, const rs_ray *ray, const rs_hit *want)
{
#ifdef RS_FUZZ_STRICT
    (void)scene;
    (void)ray;
    (void)want;
    return false;
#else
    if (rs_fuzz_far_artefact(scene, ray, want)) return true;
    if (want->prim < 0 || rs_prim_kind(scene->prims[want->prim]) != RS_SHAPE_TRIANGLE) return false;
    return !(want->is.alpha >= -1e-4 && want->is.beta >= -1e-4 && want->is.alpha + want->is.beta <= 1 + 1e-4);
#endif
}

static inline void rs_fuzz_fail(const char *accel, const rs_ray *ray, double t_max, const rs_methods *m,
                                const rs_hit *got, const rs_hit *want)
{
    fprintf(stderr,
            "accelerator disagrees with list: %s, ray P0 %.17g %.17g %.17g V %.17g %.17g %.17g, t_max %.17g, "
            "methods %d/%d: got prim %d t %.17g alpha %.17g beta %.17g, list prim %d t %.17g alpha %.17g beta %.17g\n",
            accel, ray->P0.x, ray->P0.y, ray->P0.z, ray->V.x, ray->V.y, ray->V.z, t_max, (int)m->sphere,
            (int)m->triangle, got->prim, got->t, got->is.alpha, got->is.beta, want->prim, want->t, want->is.alpha,
            want->is.beta);
    abort();
}

/* One ray through every accelerator, against list. */
static inline void rs_fuzz_check_ray(const rs_scene *scene, rs_fuzz_accel *acc, int n_acc, const rs_ray *ray)
{
    static const rs_methods methods[2] = {{RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES},
                                          {RS_SPHERE_GEOMETRIC, RS_TRIANGLE_BARYCENTRIC}};
    if (!(isfinite(ray->P0.x) && isfinite(ray->P0.y) && isfinite(ray->P0.z) && isfinite(ray->V.x) &&
          isfinite(ray->V.y) && isfinite(ray->V.z)) ||
        (ray->V.x == 0 && ray->V.y == 0 && ray->V.z == 0))
        return;   /* not a ray any caller casts */
    for (int m = 0; m < 2; m++) {
        rs_hit want;
        rs_accel_intersect(acc[0].accel, ray, INFINITY, &methods[m], "primary", &want, NULL, NULL);
        if (rs_fuzz_known_artefact(scene, ray, &want)) continue;
        const double t_cut = want.prim >= 0 ? want.t : INFINITY;
        rs_hit want_cut;
        rs_accel_intersect(acc[0].accel, ray, t_cut, &methods[m], "shadow", &want_cut, NULL, NULL);
        for (int a = 1; a < n_acc; a++) {
            rs_hit got;
            rs_stats st = {0};
            rs_accel_intersect(acc[a].accel, ray, INFINITY, &methods[m], "primary", &got, &st, NULL);
            if (!rs_fuzz_same_hit(&got, &want)) rs_fuzz_fail(acc[a].name, ray, INFINITY, &methods[m], &got, &want);
            if (rs_fuzz_known_artefact(scene, ray, &want_cut)) continue;
            rs_accel_intersect(acc[a].accel, ray, t_cut, &methods[m], "shadow", &got, &st, NULL);
            if (!rs_fuzz_same_hit(&got, &want_cut)) rs_fuzz_fail(acc[a].name, ray, t_cut, &methods[m], &got, &want_cut);
        }
    }
}

/* A point of primitive k to aim at: the middle of its box, when that is finite. */
static inline bool rs_fuzz_aim(const rs_scene *scene, int k, rs_vec3 *out)
{
    rs_vec3 lo, hi;
    rs_prim_bounds(scene, k, &lo, &hi);
    *out = rs_v3((lo.x * 0.5) + (hi.x * 0.5), (lo.y * 0.5) + (hi.y * 0.5), (lo.z * 0.5) + (hi.z * 0.5));
    return isfinite(out->x) && isfinite(out->y) && isfinite(out->z);
}

/* Builds every accelerator over the scene and checks the property; returns false
 * when a build is refused (with a message: allowed, e.g. out of memory). */
static inline bool rs_fuzz_check_accelerators(const rs_scene *scene)
{
    rs_accel_options axis = {{0, 0, 0}, RS_BSP_AXIS, 0, 0, -1}, autop = {{0, 0, 0}, RS_BSP_AUTO, 0, 0, -1};
    rs_fuzz_accel acc[] = {{"list", NULL},  {"bounds", NULL}, {"bvh", NULL},     {"grid", NULL},
                           {"octree", NULL}, {"bsp", NULL},   {"bsp auto", NULL}};
    const rs_accel_kind kinds[] = {RS_ACCEL_LIST, RS_ACCEL_BOUNDS, RS_ACCEL_BVH, RS_ACCEL_GRID,
                                   RS_ACCEL_OCTREE, RS_ACCEL_BSP, RS_ACCEL_BSP};
    const int n_acc = (int)(sizeof acc / sizeof acc[0]);
    bool built = true;
    for (int a = 0; a < n_acc && built; a++) {
        rs_error err = {0};
        acc[a].accel = rs_accel_build_with(scene, kinds[a], a == 6 ? &autop : &axis, &err);
        if (acc[a].accel == NULL) {
            if (err.msg[0] == '\0') abort();   /* refused without saying why */
            built = false;
        }
    }
    if (built) {
        for (int j = 0; j < RS_FUZZ_H; j++)
            for (int i = 0; i < RS_FUZZ_W; i++) {
                const rs_ray ray = rs_camera_ray(&scene->camera, RS_FUZZ_W, RS_FUZZ_H, i, j, NULL);
                rs_fuzz_check_ray(scene, acc, n_acc, &ray);
            }
        const int n_aim = scene->n_prims < RS_FUZZ_AIMED ? scene->n_prims : RS_FUZZ_AIMED;
        for (int k = 0; k < n_aim; k++) {
            rs_vec3 target;
            if (!rs_fuzz_aim(scene, k, &target)) continue;
            /* From the eye, and straight down each axis from outside (±0 in the others). */
            rs_ray ray = {scene->camera.eye, rs_sub(target, scene->camera.eye)};
            if (rs_length(ray.V) > 0) {
                ray.V = rs_normalize(ray.V);
                rs_fuzz_check_ray(scene, acc, n_acc, &ray);
            }
            const rs_ray down[3] = {{rs_v3(target.x + 1e3, target.y, target.z), rs_v3(-1, 0, -0.0)},
                                    {rs_v3(target.x, target.y + 1e3, target.z), rs_v3(0, -1, 0)},
                                    {rs_v3(target.x, target.y, target.z + 1e3), rs_v3(-0.0, 0, -1)}};
            for (int d = 0; d < 3; d++) rs_fuzz_check_ray(scene, acc, n_acc, &down[d]);
            /* Point location in the structures with cells, at the primitive's middle. */
            for (int a = 3; a < n_acc; a++) {
                rs_trace *tr = rs_trace_create(2000);
                if (tr == NULL) abort();
                rs_error err = {0};
                if (rs_accel_locate(acc[a].accel, target, rs_step_obj(rs_trace_footer(tr), "cell"), tr, &err) < -1)
                    abort();
                char *text = rs_trace_print(tr);
                free(text);
                rs_trace_destroy(tr);
            }
        }
    }
    for (int a = 0; a < n_acc; a++) rs_accel_destroy(acc[a].accel);
    return built;
}

#endif

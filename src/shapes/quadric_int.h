/* quadric_int.h: what cylinder.c, cone.c and ellipsoid.c share: the ray in the
 * primitive's own frame, the quadratic's roots, the caps and the nearest candidate.
 * Lesson 11: "similar to the sphere": substitute the ray into the surface's equation. */
#ifndef RS_QUADRIC_INT_H
#define RS_QUADRIC_INT_H

#include "shape.h"
#include "kind.h"

#include <math.h>

/* The ray in the frame (U, W = A × U, A) with its origin at the base centre B:
 * P0_local = ((P0 − B)·U, (P0 − B)·W, (P0 − B)·A) and V_local = (V·U, V·W, V·A).
 * The frame is orthonormal, so t means the same in both frames and the local z
 * of a point is its height h above the base. */
static inline void rs_quadric_local(const rs_quadric *q, const rs_ray *ray, rs_vec3 *P0l, rs_vec3 *Vl)
{
    const rs_vec3 W = rs_cross(q->A, q->U);
    const rs_vec3 D = rs_sub(ray->P0, q->B);
    *P0l = rs_v3(rs_dot(D, q->U), rs_dot(D, W), rs_dot(D, q->A));
    *Vl = rs_v3(rs_dot(ray->V, q->U), rs_dot(ray->V, W), rs_dot(ray->V, q->A));
}

/* The real roots t0 ≤ t1 of a t² + b t + c = 0, given its discriminant b² − 4ac.
 * Returns 0 (none), 1 (a = 0: the equation is linear, t0 = t1 = −c/b) or 2.
 * The roots are the lecture's (−b ∓ √(b² − 4ac)) / 2a, computed as q/a and c/q with
 * q = −(b + sign(b)√(b² − 4ac))/2, the same numbers without the cancellation of
 * −b + √(b² − 4ac) when 4ac is small next to b². */
static inline int rs_quadratic_roots(double a, double b, double c, double discriminant, double *t0, double *t1)
{
    if (a == 0.0) {
        if (b == 0.0) return 0;
        *t0 = *t1 = -c / b;
        return 1;
    }
    if (!(discriminant >= 0.0)) return 0;
    const double q = -0.5 * (b + copysign(sqrt(discriminant), b));
    double r0 = q / a;
    double r1 = q != 0.0 ? c / q : r0;
    if (r0 > r1) {
        const double swap = r0;
        r0 = r1;
        r1 = swap;
    }
    *t0 = r0;
    *t1 = r1;
    return 2;
}

/* The candidates of a test (roots and caps) reduced to the answer rs_shape_intersect
 * gives: the nearest in front (t > ε), else the farthest behind. */
typedef struct rs_nearest {
    double t_front;      /* nearest t > ε so far (inf: none) */
    int part_front;      /* its part, -1 for none */
    double t_back;       /* farthest t ≤ ε so far */
    int part_back;       /* its part, -1 for none */
} rs_nearest;

static inline rs_nearest rs_nearest_none(void)
{
    rs_nearest n = {INFINITY, -1, -INFINITY, -1};
    return n;
}

static inline void rs_nearest_add(rs_nearest *n, double t, int part)
{
    if (t > RS_T_EPS) {
        if (t < n->t_front) {
            n->t_front = t;
            n->part_front = part;
        }
    } else if (t > n->t_back) {
        n->t_back = t;
        n->part_back = part;
    }
}

/* The answer: false when there is no candidate at all. */
static inline bool rs_nearest_get(const rs_nearest *n, double *t, int *part)
{
    if (n->part_front >= 0) {
        *t = n->t_front;
        *part = n->part_front;
        return true;
    }
    *t = n->t_back;
    *part = n->part_back;
    return n->part_back >= 0;
}

/* A cap: the disc of radius r at local height z (0 for the base, h for the top). */
typedef struct rs_cap {
    int part;            /* RS_PART_BASE or RS_PART_TOP */
    bool parallel;       /* V_local.z = 0: the ray never crosses the cap's plane */
    double t;            /* where it crosses: t = (z − P0_local.z) / V_local.z */
    rs_vec3 P;           /* that point, in world coordinates */
    double d2;           /* its squared distance to the cap's centre: x² + y² (local) */
    double r2;           /* the cap's r² */
    bool inside;         /* d2 ≤ r2: the point is on the disc */
} rs_cap;

/* The cap test: plane, then disc. */
static inline rs_cap rs_cap_test(int part, double z, double r, const rs_ray *ray, rs_vec3 P0l, rs_vec3 Vl)
{
    rs_cap cap;
    cap.part = part;
    cap.r2 = r * r;
    cap.parallel = Vl.z == 0.0;
    cap.t = cap.parallel ? NAN : (z - P0l.z) / Vl.z;
    cap.P = rs_ray_at(ray->P0, ray->V, cap.t);
    const double x = P0l.x + (cap.t * Vl.x), y = P0l.y + (cap.t * Vl.y);
    cap.d2 = (x * x) + (y * y);
    cap.inside = !cap.parallel && cap.d2 <= cap.r2;
    return cap;
}

/* Everything a closed cylinder's or cone's step records, as the code computed it. */
typedef struct rs_quadric_values {
    rs_vec3 P0l, Vl;     /* the ray in the local frame */
    double k;            /* the cone's slope r/h (unused for a cylinder) */
    double a, b, c, discriminant;
    int n_roots;         /* 0, 1 (a = 0, cone) or 2 */
    double t[2];         /* the roots t0 ≤ t1 */
    double h[2];         /* their heights along the axis: P0_local.z + t V_local.z */
    bool within[2];      /* 0 ≤ h ≤ height */
    int n_caps;          /* 2 for a cylinder, 1 for a cone */
    rs_cap caps[2];
    bool found;          /* some candidate exists */
    double t_hit;        /* the answer (see rs_shape_intersect) */
    int part;            /* and its part */
} rs_quadric_values;

/* Records a "cylinder" or (cone true) "cone" step (quadric.c). */
RS_COLD void rs_quadric_record(rs_trace *tr, bool cone, const rs_quadric *q, const rs_ray *ray, long id,
                               const rs_quadric_values *v);

/* Half the extent along each world axis of a disc of radius r with unit normal A:
 * r √(1 − A_i²) (quadric.c). */
rs_vec3 rs_disc_extent(rs_vec3 A, double r);

/* The scene's cylinder or cone (type): base, axis, radius, height, read, checked and
 * added to the scene; its keys; and its resolved fields for the trace's header. */
extern const char *const rs_quadric_keys[7];
bool rs_quadric_load(rs_loader *ld, const rs_json *o, rs_shape_type type, rs_scene *scene, int object);
void rs_quadric_describe(rs_step *o, const rs_quadric *q, bool cone);

#endif

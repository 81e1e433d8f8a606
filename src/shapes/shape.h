/* shape.h: the closed set of primitives, a tag and a union, and one dispatcher.
 * Lesson: "Ray casting: FindIntersection" calls one intersection test per primitive. */
#ifndef RS_SHAPE_H
#define RS_SHAPE_H

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include "../vec3.h"
#include "../trace.h"

/* Rays start at P0 and run along V (unit length for camera and shadow rays). */
typedef struct rs_ray {
    rs_vec3 P0;   /* origin */
    rs_vec3 V;    /* direction */
} rs_ray;

/* Hits closer than this along the ray are ignored: they are the surface the ray
 * starts from, seen again through rounding (the self-hit pitfall). */
#define RS_T_EPS 1e-6

typedef enum rs_shape_type {
    RS_SHAPE_SPHERE,
    RS_SHAPE_PLANE,
    RS_SHAPE_TRIANGLE,
    RS_SHAPE_BOX,
    RS_SHAPE_CYLINDER,
    RS_SHAPE_CONE,
    RS_SHAPE_ELLIPSOID,
    RS_SHAPE_POLYGON,
    RS_SHAPE_DISC,
    RS_SHAPE_COUNT
} rs_shape_type;

typedef enum rs_sphere_method { RS_SPHERE_ALGEBRAIC, RS_SPHERE_GEOMETRIC } rs_sphere_method;
typedef enum rs_triangle_method { RS_TRIANGLE_EDGES, RS_TRIANGLE_BARYCENTRIC } rs_triangle_method;

/* Which of the lecture's methods run (and are traced). */
typedef struct rs_methods {
    rs_sphere_method sphere;
    rs_triangle_method triangle;
} rs_methods;

typedef struct rs_sphere {
    rs_vec3 O;     /* centre */
    double r;      /* radius, > 0 */
} rs_sphere;

typedef struct rs_plane {
    rs_vec3 N;     /* unit normal */
    double d;      /* P·N + d = 0 */
} rs_plane;

typedef struct rs_triangle {
    rs_vec3 T[3];  /* vertices T1, T2, T3 */
    rs_vec3 N;     /* unit normal of (T2 − T1) × (T3 − T1) */
    double d;      /* its plane: P·N + d = 0 */
    double area;   /* area of T1 T2 T3, > 0 */
} rs_triangle;

typedef struct rs_box {
    rs_vec3 min;   /* the corner with the smallest coordinates */
    rs_vec3 max;   /* the opposite corner: min < max on every axis */
} rs_box;

/* A closed cylinder or cone in its own frame (U, A × U, A): the base disc is
 * centred on B, the axis A runs up to the top at B + h·A. The cone's radius goes
 * from r at the base to 0 at its apex B + h·A. */
typedef struct rs_quadric {
    rs_vec3 B;     /* centre of the base disc */
    rs_vec3 A;     /* unit axis */
    rs_vec3 U;     /* unit, perpendicular to A: the frame's x (its y is A × U) */
    double r;      /* radius (of the base, for a cone), > 0 */
    double h;      /* height along A, > 0 */
} rs_quadric;

typedef struct rs_ellipsoid {
    rs_vec3 C;     /* centre */
    rs_vec3 R;     /* semi-axes along x, y, z (the "radii"), each > 0 */
} rs_ellipsoid;

/* Which inside test a polygon runs, decided at load from its vertices. */
typedef enum rs_polygon_method { RS_POLYGON_EDGES, RS_POLYGON_CROSSINGS } rs_polygon_method;

/* A planar polygon; its vertices live in the scene (scene->poly_vertices). */
typedef struct rs_polygon {
    const rs_vec3 *T;  /* n vertices in order (owned by the scene) */
    int n;             /* at least 3 */
    int first;         /* index of T[0] in scene->poly_vertices */
    rs_vec3 N;         /* unit normal (Newell's), counter-clockwise seen from its side */
    double d;          /* plane: P·N + d = 0 */
    double area;       /* > 0 */
    int drop_axis;     /* the axis of N's largest component, dropped to go 2D */
    bool convex;       /* every turn has the same sense: the edge test applies */
} rs_polygon;

/* A disc: the points of the plane through C, normal N, within r of C. */
typedef struct rs_disc {
    rs_vec3 C;     /* centre */
    rs_vec3 N;     /* unit normal */
    double d;      /* its plane: P·N + d = 0, d = −N·C */
    double r;      /* radius, > 0 */
} rs_disc;

/* A primitive other than a triangle (triangles live in the scene's triangle store,
 * see scene.h, so that meshes stay compact). */
typedef struct rs_shape {
    rs_shape_type type;
    union {
        rs_sphere sphere;
        rs_plane plane;
        rs_box box;
        rs_quadric cylinder;
        rs_quadric cone;
        rs_ellipsoid ellipsoid;
        rs_polygon polygon;
        rs_disc disc;
    } u;
} rs_shape;

/* What a test found besides t: enough for the normal and the texture point. */
typedef struct rs_isect {
    double t;      /* the ray parameter: nearest root in front of P0, else the last behind */
    double alpha;  /* barycentric weight of T2 (triangles) */
    double beta;   /* barycentric weight of T3 (triangles) */
    int part;      /* which face or surface was hit (0 for one-part shapes): a box's face
                      2·axis + (1 for max, 0 for min); RS_PART_BODY/BASE/TOP for
                      cylinders and cones */
} rs_isect;

/* The parts of a cylinder or cone (rs_isect.part). */
enum { RS_PART_BODY = 0, RS_PART_BASE = 1, RS_PART_TOP = 2 };

/* Intersects the ray's line with a shape. Returns false when the line misses;
 * otherwise true with out->t the nearest intersection with t > RS_T_EPS, or, when
 * there is none in front, the farthest one behind (t <= RS_T_EPS), so that the
 * closest-hit loop can say "behind the origin". `id` names the object in the trace. */
bool rs_shape_intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id,
                        rs_isect *out, rs_trace *tr);

/* The unit geometric normal at the hit point P (not yet turned toward the ray). */
rs_vec3 rs_shape_normal(const rs_shape *s, rs_vec3 P, const rs_isect *is);

/* An axis-aligned box holding the shape; a plane is unbounded (±inf). */
void rs_shape_bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max);

const char *rs_shape_type_name(rs_shape_type type);

/* One file per primitive (sphere.c, plane.c, triangle.c, box.c, cylinder.c, cone.c,
 * ellipsoid.c, polygon.c, disc.c). Each returns what rs_shape_intersect says. */
bool rs_sphere_intersect(const rs_sphere *s, const rs_ray *ray, rs_sphere_method method, long id,
                         rs_isect *out, rs_trace *tr);
bool rs_plane_intersect(const rs_plane *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_triangle_intersect(const rs_triangle *tri, const rs_ray *ray, rs_triangle_method method,
                           long id, rs_isect *out, rs_trace *tr);
/* Whether a ray runs along a plane of unit normal N, V·N = VdotN: |V·N| ≤ 4ε|V|, the
 * rounding the computed N carries (about ε in each component). Then the sign of V·N,
 * and the t where the ray would cross, are rounding: the ray lies in the plane as far
 * as the numbers can tell (the eye in a triangle's plane sees it edge-on, with no
 * area), and is taken as parallel. Beyond it V·N is the true one's sign. */
static inline bool rs_ray_along_plane(double VdotN, const rs_ray *ray)
{
    return fabs(VdotN) <= (4.0 * DBL_EPSILON) * rs_length(ray->V);
}

/* The ray–plane step of the triangle test (lesson 05): t = −(P0·N + d) / (V·N), with
 * V·N and P0·N in *VdotN and *P0dotN; false (t = NaN) when the ray is parallel,
 * V·N = 0, or runs along the plane (rs_ray_along_plane). rs_triangle_intersect
 * computes its t here, and so does the accelerators' early rejection
 * (rs_accel_try_prim), so the two are the same number bit for bit. */
static inline bool rs_triangle_plane_t(rs_vec3 N, double d, const rs_ray *ray, double *VdotN, double *P0dotN,
                                       double *t)
{
    *VdotN = rs_dot(ray->V, N);
    *P0dotN = rs_dot(ray->P0, N);
    const bool parallel = rs_ray_along_plane(*VdotN, ray);
    *t = parallel ? NAN : -(*P0dotN + d) / *VdotN;
    return !parallel;
}

/* The note for a ray rs_ray_along_plane takes as parallel: plane.parallel when
 * V·N = 0, plane.edge_on when it is only within the normal's rounding. */
void rs_note_parallel(rs_step *st, double VdotN, const rs_ray *ray, const char *what);

/* The discriminant b² − 4ac of |w + tV|² = r² (a = V·V, b = 2 V·w, c = w·w − r²),
 * computed as 4a (r² − |w − (V·w / a) V|²): the same number, since
 * |w − (V·w/a)V|² = w·w − (V·w)²/a is the squared distance from the centre to the
 * ray's line. Written as the lecture writes it, b² and 4ac agree in all their digits
 * once the eye is far from a small sphere (1e9 away, r = 1: b² ≈ 4e18, whose rounding
 * alone is ≈ 500), so their difference is noise and a ray 4.5 radii off can "hit";
 * the perpendicular vector keeps the digits that matter. w is P0 − O in the shape's
 * frame; r2 = r². */
static inline double rs_sphere_discriminant(rs_vec3 w, rs_vec3 V, double a, double r2)
{
    const rs_vec3 perp = rs_sub(w, rs_scale(V, rs_dot(V, w) / a));
    return 4.0 * a * (r2 - rs_dot(perp, perp));
}

/* Adds the note "quadric.cancellation" when b² − 4ac, computed as written, differs
 * from the discriminant the test used (rs_sphere_discriminant) by more than 1e-9 of
 * its terms: the student sees why the trace's number is not the one their calculator
 * gives from a, b and c. */
void rs_note_cancellation(rs_step *st, double a, double b, double c, double discriminant);

/* The normal c of the edge plane through P0, T_a and T_b (lesson 06: N1 = V2 × V1
 * with V1 = T_a − P0, V2 = T_b − P0), computed as E × V1 with E = T_b − T_a: the same
 * vector (V2 = V1 + E), but its rounding error is about ε|E||V1| instead of ε|V1||V2|,
 * so it stays small next to |c| when the edge looks tiny from P0 (V2 × V1 of two
 * nearly equal vectors is mostly rounding). The edge is taken from its
 * lexicographically smaller end, and c negated for the other direction, so that two
 * faces sharing an edge get exact opposites, bit for bit (no crack between them).
 * *bound receives, per component, what that component's rounding error is at most a
 * few ε of: |E_y||V_z| + |E_z||V_y| for x, and so on (V the end used). */
static inline rs_vec3 rs_edge_plane_normal(rs_vec3 Ta, rs_vec3 Tb, rs_vec3 P0, rs_vec3 *bound)
{
    const bool a_first = Ta.x < Tb.x || (Ta.x == Tb.x && (Ta.y < Tb.y || (Ta.y == Tb.y && Ta.z <= Tb.z)));
    const rs_vec3 from = a_first ? Ta : Tb, to = a_first ? Tb : Ta;
    const rs_vec3 E = rs_sub(to, from), V = rs_sub(from, P0);
    *bound = rs_v3((fabs(E.y) * fabs(V.z)) + (fabs(E.z) * fabs(V.y)), (fabs(E.z) * fabs(V.x)) + (fabs(E.x) * fabs(V.z)),
                   (fabs(E.x) * fabs(V.y)) + (fabs(E.y) * fabs(V.x)));
    const rs_vec3 c = rs_cross(E, V);
    return a_first ? c : rs_neg(c);
}

/* What rs_triangle_intersect returns (edge method) for a hit at t found inside: t
 * and the barycentric weights of P = P0 + t·V. For accelerators that decided the
 * hit themselves (see bvh.c) and need the very same numbers. */
void rs_triangle_edges_isect(const rs_triangle *tri, const rs_ray *ray, double t, rs_isect *out);

/* Fills the triangle's N, d and area from its vertices; false when degenerate. */
bool rs_triangle_setup(rs_triangle *tri);
bool rs_box_intersect(const rs_box *b, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_cylinder_intersect(const rs_quadric *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_cone_intersect(const rs_quadric *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_ellipsoid_intersect(const rs_ellipsoid *e, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_polygon_intersect(const rs_polygon *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_disc_intersect(const rs_disc *c, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);

/* Completes a cylinder or cone from B, A (unit) r and h: picks the frame's U. */
void rs_quadric_setup(rs_quadric *q);

/* Each primitive's unit outward normal at P on the part hit, and its bounds. */
rs_vec3 rs_box_normal(const rs_box *b, int part);
rs_vec3 rs_cylinder_normal(const rs_quadric *c, rs_vec3 P, int part);
rs_vec3 rs_cone_normal(const rs_quadric *c, rs_vec3 P, int part);
rs_vec3 rs_ellipsoid_normal(const rs_ellipsoid *e, rs_vec3 P);
void rs_cylinder_bounds(const rs_quadric *c, rs_vec3 *min, rs_vec3 *max);
void rs_cone_bounds(const rs_quadric *c, rs_vec3 *min, rs_vec3 *max);
void rs_polygon_bounds(const rs_polygon *p, rs_vec3 *min, rs_vec3 *max);
void rs_disc_bounds(const rs_disc *c, rs_vec3 *min, rs_vec3 *max);

/* Names of parts in traces: a box's "xmin" ... "zmax"; "body", "base", "top". */
const char *rs_box_part_name(int part);
const char *rs_quadric_part_name(int part);

/* Why a polygon's vertices are refused (rs_polygon_setup). */
typedef enum rs_polygon_problem {
    RS_POLYGON_OK,
    RS_POLYGON_TOO_FEW,          /* fewer than 3 vertices */
    RS_POLYGON_TOO_MANY,         /* more than RS_POLYGON_MAX_VERTICES */
    RS_POLYGON_TOO_LARGE,        /* its coordinates overflow the area or normal */
    RS_POLYGON_REPEATED,         /* vertex i repeats vertex i − 1 (a zero-length edge) */
    RS_POLYGON_DEGENERATE,       /* zero area: every vertex on one line */
    RS_POLYGON_NOT_PLANAR,       /* vertex i lies `distance` off the plane */
    RS_POLYGON_SELF_INTERSECTING /* edges i and j cross or touch */
} rs_polygon_problem;

#define RS_POLYGON_MAX_VERTICES 4096   /* the self-intersection check is O(n²) */

typedef struct rs_polygon_check {
    rs_polygon_problem problem;
    int i, j;            /* the vertex (i) or the two edges (i, j; edge k runs T[k] → T[k+1]) */
    double distance;     /* NOT_PLANAR: the vertex's distance from the plane */
    double tolerance;    /* NOT_PLANAR: what was allowed (1e-9 × the polygon's size) */
} rs_polygon_check;

/* Validates n vertices T and fills p's plane, area, drop axis and convexity (p->T
 * and p->n are set to T and n, p->first to 0; the scene sets first and re-points T
 * when its vertex store moves).
 * Returns the first problem found, RS_POLYGON_OK when none. */
rs_polygon_check rs_polygon_setup(rs_polygon *p, const rs_vec3 *T, int n);

/* Common trace pitfall notes on an intersection step: a direction that is not unit
 * length; a root t ≈ 0 that the test passed over (a returned t ≈ 0 is flagged by
 * the closest-hit loop when it rejects it). root names that root as the note's values
 * keep it: "t0", "t1", "t", "t_entry" (a box's), "t_top" or "t_base" (a cap's). */
void rs_note_direction(rs_step *s, const rs_ray *ray);
void rs_note_self_hit(rs_step *s, const char *root, double t);
/* A quadratic's grazing ray: discriminant ≈ 0 next to b² (quadric.grazing). */
void rs_note_grazing(rs_step *s, double discriminant, double b);

#endif

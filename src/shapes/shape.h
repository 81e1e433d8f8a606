/* shape.h: the closed set of primitives, a tag and a union, and one dispatcher.
 * Lesson: "Ray casting: FindIntersection" calls one intersection test per primitive. */
#ifndef RS_SHAPE_H
#define RS_SHAPE_H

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

/* A primitive other than a triangle (triangles live in the scene's triangle store,
 * see scene.h, so that meshes stay compact). */
typedef struct rs_shape {
    rs_shape_type type;
    union {
        rs_sphere sphere;
        rs_plane plane;
    } u;
} rs_shape;

/* What a test found besides t: enough for the normal and the texture point. */
typedef struct rs_isect {
    double t;      /* the ray parameter: nearest root in front of P0, else the last behind */
    double alpha;  /* barycentric weight of T2 (triangles) */
    double beta;   /* barycentric weight of T3 (triangles) */
    int part;      /* which face or surface was hit (0 for one-part shapes) */
} rs_isect;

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

/* One file per primitive (sphere.c, plane.c, triangle.c). */
bool rs_sphere_intersect(const rs_sphere *s, const rs_ray *ray, rs_sphere_method method, long id,
                         rs_isect *out, rs_trace *tr);
bool rs_plane_intersect(const rs_plane *p, const rs_ray *ray, long id, rs_isect *out, rs_trace *tr);
bool rs_triangle_intersect(const rs_triangle *tri, const rs_ray *ray, rs_triangle_method method,
                           long id, rs_isect *out, rs_trace *tr);
/* Fills the triangle's N, d and area from its vertices; false when degenerate. */
bool rs_triangle_setup(rs_triangle *tri);

/* Common trace pitfall notes on an intersection step: a direction that is not unit
 * length; a root t ≈ 0 that the test passed over (a returned t ≈ 0 is flagged by
 * the closest-hit loop when it rejects it). */
void rs_note_direction(rs_step *s, const rs_ray *ray);
void rs_note_self_hit(rs_step *s, const char *name, double t);

#endif

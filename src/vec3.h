/* vec3.h: inline 3-vector maths in double precision.
 * Lesson: every formula of the lecture (dot, cross, normalize) is built from these. */
#ifndef RS_VEC3_H
#define RS_VEC3_H

#include <math.h>
#include <stdbool.h>

typedef struct rs_vec3 {
    double x, y, z;
} rs_vec3;

static inline rs_vec3 rs_v3(double x, double y, double z) { rs_vec3 v = {x, y, z}; return v; }
static inline rs_vec3 rs_add(rs_vec3 a, rs_vec3 b) { return rs_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline rs_vec3 rs_sub(rs_vec3 a, rs_vec3 b) { return rs_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline rs_vec3 rs_scale(rs_vec3 a, double s) { return rs_v3(a.x * s, a.y * s, a.z * s); }
static inline rs_vec3 rs_mul(rs_vec3 a, rs_vec3 b) { return rs_v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline rs_vec3 rs_neg(rs_vec3 a) { return rs_v3(-a.x, -a.y, -a.z); }
static inline double rs_dot(rs_vec3 a, rs_vec3 b) { return (a.x * b.x) + (a.y * b.y) + (a.z * b.z); }
static inline rs_vec3 rs_cross(rs_vec3 a, rs_vec3 b)
{
    return rs_v3((a.y * b.z) - (a.z * b.y), (a.z * b.x) - (a.x * b.z), (a.x * b.y) - (a.y * b.x));
}
static inline double rs_length2(rs_vec3 a) { return rs_dot(a, a); }
static inline double rs_length(rs_vec3 a) { return sqrt(rs_dot(a, a)); }

/* Unit vector along a; a zero vector stays zero (callers validate beforehand). */
static inline rs_vec3 rs_normalize(rs_vec3 a)
{
    double len = rs_length(a);
    return len > 0.0 ? rs_scale(a, 1.0 / len) : a;
}

/* The point of the ray P0 + t·V. */
static inline rs_vec3 rs_ray_at(rs_vec3 P0, rs_vec3 V, double t) { return rs_add(P0, rs_scale(V, t)); }

static inline rs_vec3 rs_vmin(rs_vec3 a, rs_vec3 b)
{
    return rs_v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
}
static inline rs_vec3 rs_vmax(rs_vec3 a, rs_vec3 b)
{
    return rs_v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
}
static inline double rs_vget(rs_vec3 a, int axis) { return axis == 0 ? a.x : (axis == 1 ? a.y : a.z); }
static inline bool rs_vfinite(rs_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

#endif

/* v4.h: four floats side by side, with SSE when the machine has it (a plain struct
 * otherwise): the BVH's four boxes and the four-triangle edge test (tri4.h).
 * Lesson 15: one ray against four boxes, or four triangles, at once. */
#ifndef RS_V4_H
#define RS_V4_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#define RS_SSE 1
#else
#define RS_SSE 0
#endif

#if RS_SSE
typedef __m128 v4;
static inline v4 v4_load(const float *p) { return _mm_load_ps(p); }
static inline void v4_store(float *p, v4 a) { _mm_store_ps(p, a); }
static inline v4 v4_set1(float x) { return _mm_set1_ps(x); }
static inline v4 v4_min(v4 a, v4 b) { return _mm_min_ps(a, b); }
static inline v4 v4_max(v4 a, v4 b) { return _mm_max_ps(a, b); }
static inline v4 v4_add(v4 a, v4 b) { return _mm_add_ps(a, b); }
static inline v4 v4_sub(v4 a, v4 b) { return _mm_sub_ps(a, b); }
static inline v4 v4_mul(v4 a, v4 b) { return _mm_mul_ps(a, b); }
static inline void v4_trunc(v4 a, int32_t *out) { _mm_storeu_si128((__m128i *)out, _mm_cvttps_epi32(a)); }
static inline v4 v4_abs(v4 a) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), a); }
static inline v4 v4_neg(v4 a) { return _mm_xor_ps(_mm_set1_ps(-0.0f), a); }
static inline unsigned v4_gt(v4 a, v4 b) { return (unsigned)_mm_movemask_ps(_mm_cmpgt_ps(a, b)); }
#else
typedef struct v4 { float f[4]; } v4;
static inline v4 v4_load(const float *p) { v4 r; memcpy(r.f, p, sizeof r.f); return r; }
static inline void v4_store(float *p, v4 a) { memcpy(p, a.f, sizeof a.f); }
static inline v4 v4_set1(float x) { v4 r = {{x, x, x, x}}; return r; }
#define V4_MAP(name, expr) \
    static inline v4 name(v4 a, v4 b) { v4 r; for (int i = 0; i < 4; i++) r.f[i] = (expr); return r; }
V4_MAP(v4_min, a.f[i] < b.f[i] ? a.f[i] : b.f[i])
V4_MAP(v4_max, a.f[i] > b.f[i] ? a.f[i] : b.f[i])
V4_MAP(v4_add, a.f[i] + b.f[i])
V4_MAP(v4_sub, a.f[i] - b.f[i])
V4_MAP(v4_mul, a.f[i] * b.f[i])
static inline void v4_trunc(v4 a, int32_t *out) { for (int i = 0; i < 4; i++) out[i] = (int32_t)a.f[i]; }
static inline v4 v4_abs(v4 a) { for (int i = 0; i < 4; i++) a.f[i] = fabsf(a.f[i]); return a; }
static inline v4 v4_neg(v4 a) { for (int i = 0; i < 4; i++) a.f[i] = -a.f[i]; return a; }
static inline unsigned v4_gt(v4 a, v4 b)
{
    unsigned m = 0;
    for (int i = 0; i < 4; i++) m |= (a.f[i] > b.f[i] ? 1u : 0u) << i;
    return m;
}
#endif

#endif

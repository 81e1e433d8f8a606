/* test_util.h: helpers shared by the cmocka tests.
 * RS_ASSERT_NEAR compares doubles with an explicit tolerance and prints both in
 * full (cmocka 1.1's assert_float_equal casts to float). */
#ifndef RS_TEST_UTIL_H
#define RS_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#define RS_ASSERT_NEAR(a, b, eps)                                                        \
    do {                                                                                 \
        double rs_a_ = (a), rs_b_ = (b), rs_e_ = (eps);                                  \
        if (!(fabs(rs_a_ - rs_b_) <= rs_e_))                                             \
            fail_msg("%s = %.17g, expected %s = %.17g (tolerance %g)", #a, rs_a_, #b,    \
                     rs_b_, rs_e_);                                                      \
    } while (0)

#define RS_ASSERT_VEC_NEAR(v, X, Y, Z, eps)  \
    do {                                     \
        RS_ASSERT_NEAR((v).x, (X), (eps));   \
        RS_ASSERT_NEAR((v).y, (Y), (eps));   \
        RS_ASSERT_NEAR((v).z, (Z), (eps));   \
    } while (0)

/* A small deterministic generator (xorshift64*) for property tests; print the seed. */
typedef struct rs_rng { uint64_t s; } rs_rng;
static inline double rs_rng_uniform(rs_rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return (double)((r->s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}
static inline double rs_rng_range(rs_rng *r, double lo, double hi) { return lo + ((hi - lo) * rs_rng_uniform(r)); }

#endif

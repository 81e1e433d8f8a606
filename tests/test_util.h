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
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* The shared meshes (the Stanford bunny and larger) are read in place from
 * RAYSTEP_MESHES, by default ../shared/data/meshes (relative to the top folder, where
 * the tests run); they are never copied into the project. Writes NAME's path into
 * out. When the file is missing the test is skipped with a message saying where it
 * looked, so that a clone of the project alone passes; under CI (CI=true) a missing
 * mesh fails the test instead, so that the tests that need them do run there. */
static inline void rs_t_shared_mesh(const char *name, char *out, size_t size)
{
    const char *dir = getenv("RAYSTEP_MESHES") != NULL ? getenv("RAYSTEP_MESHES") : "../shared/data/meshes";
    snprintf(out, size, "%s/%s", dir, name);
    FILE *fp = fopen(out, "rb");
    if (fp != NULL) {
        fclose(fp);
        return;
    }
    const char *ci = getenv("CI");
    if (ci != NULL && strcmp(ci, "true") == 0)
        fail_msg("no meshes in %s (%s is missing): under CI the shared meshes must be there "
                 "(set RAYSTEP_MESHES to their folder)", dir, name);
    print_message("skipped: no meshes in %s (%s is missing; set RAYSTEP_MESHES to their folder)\n", dir, name);
    skip();
}

#endif

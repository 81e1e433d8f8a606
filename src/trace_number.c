/* trace_number.c: a double as traces write it: the shortest of %.15g, %.16g and %.17g
 * that reads back to the same double, worked out with integers instead of printf.
 * Lesson: all of them (every number of a trace goes through here).
 *
 * A trace of 100,000 steps holds some three million numbers; printf and strtod,
 * called up to three times each per number, took most of the time of writing it.
 * The same text comes from exact integer arithmetic: v = m·2^e, so v·10^k =
 * m·10^k / 2^s (s = −e) is held exactly in 128 bits for the numbers traces are made
 * of (0 ≤ k ≤ 22), its rounding to P digits is printf's (to nearest, ties to even),
 * and whether those digits read back to v is a comparison with half the gap to v's
 * neighbour (strtod's rounding: to nearest, ties to even). Any other number (huge,
 * tiny, subnormal) takes printf and strtod as before. tests/test_trace_number.c checks
 * both paths give the same text over millions of doubles. */
#include "trace.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__extension__ typedef unsigned __int128 u128;

/* 10^k for 0 ≤ k ≤ 22, the exponents the exact path uses. */
static u128 pow10_u128(int k)
{
    static const uint64_t p19[20] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
                                     10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL,
                                     100000000000ULL, 1000000000000ULL, 10000000000000ULL,
                                     100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
                                     100000000000000000ULL, 1000000000000000000ULL,
                                     10000000000000000000ULL};
    return k < 20 ? (u128)p19[k] : (u128)p19[19] * p19[k - 19];
}

/* printf's %.Pg layout of the P-digit integer q times 10^(X − P + 1): X is the
 * exponent of the first digit; trailing zeros go, as %g drops them. */
static void layout_g(bool negative, uint64_t q, int P, int X, char *buf)
{
    char digits[20];
    for (int k = P - 1; k >= 0; k--) {
        digits[k] = (char)('0' + (int)(q % 10));
        q /= 10;
    }
    int n = P;
    while (n > 1 && digits[n - 1] == '0') n--;
    char *out = buf;
    if (negative) *out++ = '-';
    if (X < -4 || X >= P) {
        /* d.ddde±XX: at least two digits of exponent. */
        *out++ = digits[0];
        if (n > 1) {
            *out++ = '.';
            memcpy(out, digits + 1, (size_t)(n - 1));
            out += n - 1;
        }
        *out++ = 'e';
        *out++ = X < 0 ? '-' : '+';
        int a = X < 0 ? -X : X;
        if (a >= 100) *out++ = (char)('0' + a / 100);
        *out++ = (char)('0' + (a / 10) % 10);
        *out++ = (char)('0' + a % 10);
    } else if (X >= 0) {
        for (int k = 0; k <= X; k++) *out++ = k < n ? digits[k] : '0';
        if (n > X + 1) {
            *out++ = '.';
            memcpy(out, digits + X + 1, (size_t)(n - X - 1));
            out += n - X - 1;
        }
    } else {
        *out++ = '0';
        *out++ = '.';
        for (int k = 0; k < -X - 1; k++) *out++ = '0';
        memcpy(out, digits, (size_t)n);
        out += n;
    }
    *out = '\0';
}

/* The exact path; false when v lies outside its range (the caller then uses printf). */
static bool format_exact(double v, char *buf)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    const bool negative = (bits >> 63) != 0;
    const int biased = (int)((bits >> 52) & 0x7ff);
    if (biased == 0 || biased == 0x7ff) return false;    /* zero, subnormal, inf, nan */
    const uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    const int e = biased - 1075;                          /* v = ±m·2^e */
    if (e >= 0) return false;                             /* |v| ≥ 2^52 */
    const int s = -e;
    if (s >= 127) return false;
    const u128 frac_mask = ((u128)1 << s) - 1, half = (u128)1 << (s - 1);
    /* X: the decimal exponent of |v|'s first digit, 10^X ≤ |v| < 10^(X+1). From the
     * binary exponent, 2^b ≤ |v| < 2^(b+1): X is floor(b·log10 2) or one more
     * (78913 / 2^18 is log10 2 to six digits, exact enough for |b| < 1100); the
     * exact comparison below settles which. */
    const int b = biased - 1023;
    int X = b >= 0 ? (b * 78913) >> 18 : -((-b * 78913 + (1 << 18) - 1) >> 18);
    for (int P = 15; P <= 17; P++) {
        int k = P - 1 - X;
        if (k < 0 || k > 22) return false;
        u128 N = (u128)m * pow10_u128(k);                 /* |v|·10^k = N / 2^s, exactly */
        u128 qf = N >> s;
        if (P == 15) {
            const u128 lo = pow10_u128(P - 1), hi = pow10_u128(P);
            if (qf >= hi || qf < lo) {
                X += qf >= hi ? 1 : -1;
                k = P - 1 - X;
                if (k < 0 || k > 22) return false;
                N = (u128)m * pow10_u128(k);
                qf = N >> s;
                if (qf >= hi || qf < lo) return false;
            }
        }
        /* Round to P digits as printf does: to nearest, an exact tie to even. */
        const u128 rem = N & frac_mask;
        const bool up = rem > half || (rem == half && (qf & 1) != 0);
        const u128 q = qf + (up ? 1 : 0);
        /* d / 2^s: how far the P digits are from |v|, in units of their last digit;
         * the gap to each neighbour of v is 10^k / 2^s in those units, half of that
         * below v when m is the first of its binade (the neighbour below is closer). */
        const u128 d = up ? ((u128)1 << s) - rem : rem;
        const bool below = !up && rem != 0;
        const u128 ten_k = pow10_u128(k);
        const u128 twice = below && m == (1ULL << 52) && biased > 1 ? 4 * d : 2 * d;
        /* strtod rounds a tie to the even mantissa: v's own when m is even. */
        const bool reads_back = twice < ten_k || (twice == ten_k && (m & 1) == 0);
        if (reads_back) {
            if (q == pow10_u128(P)) layout_g(negative, (uint64_t)(q / 10), P, X + 1, buf);
            else layout_g(negative, (uint64_t)q, P, X, buf);
            return true;
        }
    }
    return false;   /* 17 digits always read back; kept as a guard */
}

void rs_format_double(double v, char *buf)
{
    if (isnan(v)) { strcpy(buf, "\"nan\""); return; }
    if (isinf(v)) { strcpy(buf, v > 0 ? "\"inf\"" : "\"-inf\""); return; }
    if (v == 0) { strcpy(buf, signbit(v) ? "-0" : "0"); return; }
    if (format_exact(v, buf)) return;
    /* The definition itself, for the numbers outside the exact path's range. */
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) break;
    }
}

/* test_trace_number.c: rs_format_double (src/trace_number.c) against its definition,
 * the shortest of printf's %.15g, %.16g, %.17g that strtod reads back to the same
 * double, on millions of doubles of every kind the exact path handles and around it.
 * Lesson: all of them (every number of a trace). */
#include "test_util.h"

#include "../src/trace.h"

/* The definition, as the recorder computed it before it had an exact path. */
static void by_definition(double v, char *buf)
{
    if (isnan(v)) { strcpy(buf, "\"nan\""); return; }
    if (isinf(v)) { strcpy(buf, v > 0 ? "\"inf\"" : "\"-inf\""); return; }
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) break;
    }
}

static uint64_t xorshift(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static long checked, differing;

static void check(double v)
{
    char got[32], want[32];
    rs_format_double(v, got);
    by_definition(v, want);
    checked++;
    if (strcmp(got, want) != 0 && differing++ < 10) print_error("%a: %s, by definition %s\n", v, got, want);
}

/* v and its two neighbours. */
static void check_around(double v)
{
    check(v);
    check(nextafter(v, INFINITY));
    check(nextafter(v, -INFINITY));
}

static void fixed_cases_match_printf(void **state)
{
    (void)state;
    const double cases[] = {0.0, -0.0, 1.0, -1.0, 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, 0.5, 1e-5, 1e-4, 9.5e-5,
                            0.0001, 123456789012345.0, 999999999999999.9, 1e15, 1e16, 1e17, 4503599627370495.5,
                            4503599627370496.0, 9007199254740993.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                            0.30000000000000004, 9.999999999999999e-5, 9.9999999999999995e-8, 0.1 + 0.2,
                            1.0000000000000002, 0.99999999999999989, 99999999999999.98, 7.85, 0.433};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) check_around(cases[k]);
    char buf[32];
    rs_format_double(NAN, buf);
    assert_string_equal(buf, "\"nan\"");
    rs_format_double(-INFINITY, buf);
    assert_string_equal(buf, "\"-inf\"");
    rs_format_double(-0.0, buf);
    assert_string_equal(buf, "-0");
    rs_format_double(0.1, buf);
    assert_string_equal(buf, "0.1");
    rs_format_double(1e-5, buf);
    assert_string_equal(buf, "1e-05");
    assert_int_equal(differing, 0);
}

/* Every power of two and of ten the exact path meets, and its neighbours: the
 * binade's first mantissa (the gap below is half the gap above) and the decimal
 * exponent's boundaries are where a wrong rounding would show. */
static void powers_of_two_and_ten_match_printf(void **state)
{
    (void)state;
    for (int e = -80; e <= 60; e++) check_around(ldexp(1.0, e));
    for (int e = -30; e <= 20; e++) {
        check_around(pow(10.0, e));
        check_around(5 * pow(10.0, e));
        check_around(-9.5 * pow(10.0, e));
    }
    assert_int_equal(differing, 0);
}

/* Random bit patterns (every magnitude), random magnitudes from 1e-12 to 1e18, short
 * decimals such as a scene's coordinates (n / 10^k) and their neighbours, and ties
 * (odd multiples of a half). */
static void random_doubles_match_printf(void **state)
{
    (void)state;
    uint64_t s = 88172645463325252ULL;
    checked = differing = 0;
    for (int k = 0; k < 40000; k++) {
        uint64_t bits = xorshift(&s);
        double v;
        memcpy(&v, &bits, sizeof v);
        if (isfinite(v)) check(v);
        const double u = (double)(xorshift(&s) >> 11) / 9007199254740992.0;
        check_around((xorshift(&s) & 1 ? -1 : 1) * pow(10.0, -12 + 30 * u));
        const double n = (double)(xorshift(&s) % 1000000000000000ULL);
        check_around(n / pow(10.0, (double)(xorshift(&s) % 25)));
        check(((double)(xorshift(&s) % 100000000) + 0.5) / pow(2.0, (double)(xorshift(&s) % 60)));
    }
    assert_true(checked > 300000);
    assert_int_equal(differing, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fixed_cases_match_printf),
        cmocka_unit_test(powers_of_two_and_ten_match_printf),
        cmocka_unit_test(random_doubles_match_printf),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

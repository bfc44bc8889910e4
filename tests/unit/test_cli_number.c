/* test_cli_number.c - cli_g10 (src/cli_number.c) against glibc's
 * snprintf("%.10g") byte for byte: random bit patterns (every exponent,
 * subnormals, NaN, infinities), random magnitudes across the range the
 * fast arithmetic covers, integers, powers of ten and their neighbours,
 * exact decimal ties (which printf rounds to even) and their neighbours,
 * and the values that round up to the next power of ten or cross between
 * the f and e styles. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "cli_number.h"

static uint64_t state = 0x9e3779b97f4a7c15u;

static uint64_t next64(void) /* splitmix64 */
{
    uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static double uniform(void)
{
    return (double)(next64() >> 11) * 0x1p-53;
}

static size_t checked;

static void same(double v)
{
    char want[64], got[CLI_G10_MAX];
    int wl = snprintf(want, sizeof want, "%.10g", v);
    size_t gl = cli_g10(got, v);
    if (wl < 0 || (size_t)wl != gl || strcmp(want, got) != 0)
        fail_msg("%a: cli_g10 \"%s\", printf \"%s\"", v, got, want);
    checked++;
}

/* v and its neighbours, both signs. */
static void around(double v)
{
    double lo = v, hi = v;
    for (int i = 0; i < 3; i++) {
        same(lo);
        same(-lo);
        same(hi);
        same(-hi);
        lo = nextafter(lo, 0.0);
        hi = nextafter(hi, INFINITY);
    }
}

static void test_bit_patterns(void **state_)
{
    (void)state_;
    for (int i = 0; i < 1000000; i++) {
        uint64_t b = next64();
        double v;
        memcpy(&v, &b, sizeof v);
        same(v);
    }
    static const double special[] = {0.0, -0.0, INFINITY, -INFINITY, NAN, -NAN, DBL_MIN,
                                     DBL_MAX, DBL_TRUE_MIN, -DBL_TRUE_MIN, DBL_EPSILON};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        same(special[i]);
    for (int i = 0; i < 100000; i++) { /* subnormals */
        uint64_t b = next64() & 0x800fffffffffffffu;
        double v;
        memcpy(&v, &b, sizeof v);
        same(v);
    }
}

/* Magnitudes log-uniform over 1e-25..1e45 (the fast range and beyond its
 * ends), and the kind of values the tool prints: 1e-8..1e8. */
static void test_magnitudes(void **state_)
{
    (void)state_;
    for (int i = 0; i < 1000000; i++) {
        double v = pow(10.0, -25.0 + 70.0 * uniform());
        same(next64() & 1 ? v : -v);
    }
    for (int i = 0; i < 1000000; i++)
        same(pow(10.0, -8.0 + 16.0 * uniform()) * (next64() & 1 ? 1.0 : -1.0));
}

static void test_integers_and_decimals(void **state_)
{
    (void)state_;
    for (int i = 0; i <= 200000; i++) {
        same((double)i);
        same(-(double)i);
        same(i / 1000.0); /* 0.001 steps: short decimals */
        same(i * 0.1);
    }
    for (int i = 0; i < 200000; i++) {
        same((double)(next64() >> 11));            /* integers below 2^53 */
        same((double)(next64() >> (11 + next64() % 40)));
        same((double)(int64_t)(next64() % 100000000000u) / 100.0); /* cents */
    }
}

static void test_powers_of_ten(void **state_)
{
    (void)state_;
    for (int k = -40; k <= 60; k++) {
        char s[32];
        snprintf(s, sizeof s, "1e%d", k);
        around(strtod(s, NULL));
        snprintf(s, sizeof s, "9.9999999995e%d", k); /* rounds up a decade */
        around(strtod(s, NULL));
        snprintf(s, sizeof s, "9.999999999e%d", k);
        around(strtod(s, NULL));
        snprintf(s, sizeof s, "5e%d", k);
        around(strtod(s, NULL));
    }
    /* between the styles: exponents -5/-4 and 9/10 */
    static const double edges[] = {0.0001, 0.00009999999999, 0.000099999999995, 0.00001,
                                   1e-5 * 9.99999999949, 9999999999.0, 9999999999.5,
                                   9999999999.49999, 999999999.95, 1e10, 12345678905.0};
    for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
        around(edges[i]);
}

/* Exact ties at the tenth digit: (2N + 1) 5^j 2^(j - 1) = (N + 0.5) 10^j
 * for ten-digit N, exactly representable for j <= 7; printf rounds them to
 * even.  Their neighbours too, and ties scaled down by powers of two
 * (exact, and ties of another digit position). */
static void test_ties(void **state_)
{
    (void)state_;
    for (int i = 0; i < 10000; i++) {
        uint64_t N = 1000000000u + next64() % 9000000000u;
        double p5 = 1.0;
        for (int j = 0; j <= 7; j++) {
            double v = (double)(2 * N + 1) * p5 * ldexp(1.0, j - 1);
            around(v);
            around(ldexp(v, -(int)(next64() % 60)));
            p5 *= 5.0;
        }
    }
    around(0.5);
    around(2.5);
    around(1234567890.5);
    around(1234567891.5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bit_patterns),
        cmocka_unit_test(test_magnitudes),
        cmocka_unit_test(test_integers_and_decimals),
        cmocka_unit_test(test_powers_of_ten),
        cmocka_unit_test(test_ties),
    };
    int st = cmocka_run_group_tests(tests, NULL, NULL);
    if (st == 0 && checked < 5000000)
        fprintf(stderr, "test_cli_number: only %zu values checked\n", checked), st = 1;
    return st;
}

/* cli_number.c - "%.10g" without printf (contract in cli_number.h).
 *
 * The ten significant digits of |v| are n = round(|v| 10^k) for the k that
 * puts the product in [1e9, 1e10).  With 10^k exact in double (|k| <= 22)
 * the product or quotient is one correctly rounded IEEE operation, within
 * half an ulp: at most 2^-20 / 2 (4.8e-7) below 2^34 > 1e10.  When it is
 * within DECIDE of a rounding tie (n + 0.5) or of the ends of the
 * interval, rounding could go either way on the exact value, and glibc's
 * printf decides (exactly, ties to even), as it does for the values outside
 * 1e-13..1e31, NaN, infinities and subnormals: a few numbers in a million.
 * So every output is the one printf gives: either this arithmetic decided
 * it beyond its error, or printf wrote it.  The layout is C11 7.21.6.1 for
 * %g: style e if the exponent X < -4 or X >= 10, else style f with 9 - X
 * decimals; trailing zeros removed, and the point with them. */
#include "cli_number.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define DECIDE 1e-6 /* > 4.8e-7, the error bound above */

#if FLT_EVAL_METHOD == 0 && DBL_MANT_DIG == 53
static const double p10[23] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
};

/* The ten digits n (1e9 <= n < 1e10) and exponent x of a in [1e-13, 1e31),
 * or 0 where the arithmetic cannot decide. */
static int digits(double a, uint64_t *n, int *x)
{
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    int e2 = (int)((bits >> 52) & 0x7ff) - 1023; /* 2^e2 <= a < 2^(e2 + 1) */
    int e = (e2 * 1233) >> 12;                   /* floor(e2 log10 2), or one below */
    for (int tries = 0; tries < 3; tries++) {
        int k = 9 - e;
        if (k > 22 || k < -22)
            return 0;
        double s = k >= 0 ? a * p10[k] : a / p10[-k];
        if (s >= 1e10) {
            e++;
            continue;
        }
        if (s < 1e9) {
            e--;
            continue;
        }
        if (s - 1e9 < DECIDE || 1e10 - s < DECIDE)
            return 0;
        uint64_t fl = (uint64_t)s;
        double frac = s - (double)fl; /* exact: fl <= s < fl + 1 < 2^53 */
        if (fabs(frac - 0.5) < DECIDE)
            return 0;
        *n = fl + (frac > 0.5);
        *x = e;
        if (*n == 10000000000u) { /* 9999999999.5 and up: one more digit */
            *n = 1000000000u;
            (*x)++;
        }
        return 1;
    }
    return 0;
}
#else
static int digits(double a, uint64_t *n, int *x)
{
    (void)a, (void)n, (void)x;
    return 0; /* not IEEE double arithmetic: printf decides every number */
}
#endif

static const char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* n's ten digits, sign and exponent x laid out as %.10g.  Digits two at a
 * time from a table and copies of fixed length (inlined; a call per copy
 * was a third of the cost): they may write past the end, within
 * CLI_G10_MAX, and the length says where the number ends. */
static size_t layout(char *buf, int neg, uint64_t n, int x)
{
    char d[24]; /* the ten digits, then room for the fixed-length copies */
    uint32_t hi = (uint32_t)(n / 100000000u), lo = (uint32_t)(n % 100000000u);
    uint32_t a = lo / 10000u, b = lo % 10000u;
    memcpy(d, digit_pairs + 2 * hi, 2);
    memcpy(d + 2, digit_pairs + 2 * (a / 100u), 2);
    memcpy(d + 4, digit_pairs + 2 * (a % 100u), 2);
    memcpy(d + 6, digit_pairs + 2 * (b / 100u), 2);
    memcpy(d + 8, digit_pairs + 2 * (b % 100u), 2);
    memset(d + 10, '0', sizeof d - 10);
    int last = 9; /* the last significant digit */
    while (last > 0 && d[last] == '0')
        last--;
    char *p = buf;
    *p = '-';
    p += neg;
    if (x < -4 || x >= 10) {
        *p++ = d[0];
        if (last > 0) {
            *p = '.';
            memcpy(p + 1, d + 1, 10);
            p += 1 + last;
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100)
            *p++ = (char)('0' + ax / 100);
        memcpy(p, digit_pairs + 2 * (ax % 100), 2);
        p += 2;
    } else if (x >= 0) {
        memcpy(p, d, 10);
        p += x + 1;
        if (last > x) {
            *p = '.';
            memcpy(p + 1, d + x + 1, 10);
            p += 1 + (last - x);
        }
    } else {
        memcpy(p, "0.0000", 6);
        p += 1 - x; /* "0." and -x - 1 zeros */
        memcpy(p, d, 10);
        p += last + 1;
    }
    *p = '\0';
    return (size_t)(p - buf);
}

size_t cli_g10(char *buf, double v)
{
    uint64_t n;
    int x;
    if (v == 0.0) {
        strcpy(buf, signbit(v) ? "-0" : "0");
        return strlen(buf);
    }
    double a = fabs(v);
    if (isfinite(v) && a >= 1e-13 && a < 1e31 && digits(a, &n, &x))
        return layout(buf, signbit(v) != 0, n, x);
    int len = snprintf(buf, CLI_G10_MAX, "%.10g", v);
    return len > 0 ? (size_t)len : 0;
}

int cli_put_g10(FILE *f, double v)
{
    char buf[CLI_G10_MAX];
    size_t len = cli_g10(buf, v);
    return fwrite(buf, 1, len, f) == len ? 0 : EOF;
}

/* test_choice.c - constraints (parsing good and bad, the exact bound, the
 * relative violation, text that parses back to the same bits) and Pareto
 * marks on hand-made point sets: one point, duplicates, ties in one
 * criterion, all dominated but one, maximized criteria, candidates, NaN,
 * three criteria, and a brute-force check on a random set. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "modal/choice.h"
#include "modal/sweep.h"

/* ---- constraints ---------------------------------------------------------- */

static modal_constraint parse_ok(const char *text)
{
    modal_constraint c;
    modal_error err;
    if (modal_constraint_parse(text, &c, &err) != MODAL_OK)
        fail_msg("'%s': %s", text, err.msg);
    return c;
}

static void parse_bad(const char *text, const char *want)
{
    modal_constraint c;
    modal_error err;
    modal_error_clear(&err);
    assert_int_equal(modal_constraint_parse(text, &c, &err), MODAL_EINPUT);
    if (!strstr(err.msg, want))
        fail_msg("'%s': message '%s' lacks '%s'", text, err.msg, want);
}

static void test_constraint_parse(void **state)
{
    (void)state;
    modal_constraint c = parse_ok("seat_travel_rms_max<=0.010");
    assert_int_equal(c.crit, modal_sweep_criterion_lookup("seat_travel_rms_max"));
    assert_int_equal(c.op, MODAL_CONSTRAINT_LE);
    assert_true(c.bound == 0.01);
    c = parse_ok("f_seat_hz>=3");
    assert_int_equal(c.crit, modal_sweep_criterion_lookup("f_seat_hz"));
    assert_int_equal(c.op, MODAL_CONSTRAINT_GE);
    assert_true(c.bound == 3.0);
    c = parse_ok(" seat_sag_max <= 5e-2 "); /* blanks around the parts */
    assert_true(c.bound == 0.05 && c.op == MODAL_CONSTRAINT_LE);
    c = parse_ok("seat_pct_max>=-1.5");
    assert_true(c.bound == -1.5 && c.op == MODAL_CONSTRAINT_GE);

    parse_bad("seat_travel_rms_max<0.01", "expected CRIT<=VALUE or CRIT>=VALUE");
    parse_bad("seat_travel_rms_max=0.01", "expected CRIT<=VALUE or CRIT>=VALUE");
    parse_bad("<=0.01", "expected CRIT<=VALUE");
    parse_bad("seat_travel_rms_max<=", "expected CRIT<=VALUE");
    parse_bad("", "expected CRIT<=VALUE");
    parse_bad("seat_travel_rms_mx<=0.01", "unknown criterion 'seat_travel_rms_mx' (did you mean "
                                       "'seat_travel_rms_max'?)");
    parse_bad("head_aw_max<=abc", "bound 'abc': expected a finite number");
    parse_bad("head_aw_max<=inf", "inf and nan are not accepted");
    parse_bad("head_aw_max<=0x10", "hexadecimal");
    parse_bad("head_aw_max<=1e999", "too large");
    parse_bad("head_aw_max<=1<=2", "bound '1<=2'");
}

/* The bound itself is met; the text parses back to the same double. */
static void test_constraint_bound_and_text(void **state)
{
    (void)state;
    modal_constraint le = parse_ok("seat_travel_rms_max<=0.01");
    assert_true(modal_constraint_met(&le, 0.01));
    assert_false(modal_constraint_met(&le, nextafter(0.01, 1.0)));
    assert_true(modal_constraint_met(&le, nextafter(0.01, 0.0)));
    assert_false(modal_constraint_met(&le, NAN));
    assert_true(modal_constraint_violation(&le, 0.01) == 0.0);
    assert_close(modal_constraint_violation(&le, 0.0125), 0.25, 1e-15);
    assert_true(isinf(modal_constraint_violation(&le, NAN)));
    modal_constraint ge = parse_ok("f_seat_hz>=3");
    assert_true(modal_constraint_met(&ge, 3.0));
    assert_false(modal_constraint_met(&ge, nextafter(3.0, 0.0)));
    assert_close(modal_constraint_violation(&ge, 2.4), 0.2, 1e-15);
    assert_close(modal_constraint_margin(&le, 0.0075), -0.25, 1e-15);
    assert_close(modal_constraint_margin(&ge, 3.6), -0.2, 1e-15);
    assert_close(modal_constraint_margin(&ge, 2.4), 0.2, 1e-15);
    assert_true(modal_constraint_margin(&le, 0.01) == 0.0);
    assert_true(isnan(modal_constraint_margin(&le, NAN)));
    modal_constraint zero = parse_ok("seat_pct_max<=0");
    assert_close(modal_constraint_violation(&zero, 0.5), 0.5, 0.0); /* absolute at 0 */

    static const char *const texts[] = {"seat_travel_rms_max<=0.01", "f_seat_hz>=3",
                                        "head_aw_max<=0.1", "seat_sag_max<=0.123456789012345678"};
    for (size_t k = 0; k < sizeof texts / sizeof texts[0]; k++) {
        modal_constraint c = parse_ok(texts[k]), back;
        char buf[MODAL_CONSTRAINT_TEXT_MAX];
        modal_constraint_format(&c, buf, sizeof buf);
        back = parse_ok(buf);
        assert_true(back.crit == c.crit && back.op == c.op && back.bound == c.bound);
    }
    char buf[MODAL_CONSTRAINT_TEXT_MAX];
    assert_string_equal(modal_constraint_format(&le, buf, sizeof buf),
                        "seat_travel_rms_max<=0.01");
}

/* ---- Pareto ---------------------------------------------------------------- */

static void marks(const double *pts, size_t n, size_t dim, const int *mx,
                  const unsigned char *cand, unsigned char *mark)
{
    modal_error err;
    if (modal_pareto_mark(pts, n, dim, mx, cand, mark, &err) != MODAL_OK)
        fail_msg("%s", err.msg);
}

static void assert_marks(const unsigned char *got, const char *want)
{
    for (size_t i = 0; want[i]; i++)
        if (got[i] != (want[i] == '1'))
            fail_msg("point %zu: mark %d, want %c (all: %s)", i, got[i], want[i], want);
}

static void test_pareto_small_sets(void **state)
{
    (void)state;
    unsigned char m[8];
    /* one point is the front */
    static const double one[] = {0.5, 0.01};
    marks(one, 1, 2, NULL, NULL, m);
    assert_marks(m, "1");
    /* a trade-off curve and two dominated points */
    static const double curve[] = {1, 5,  2, 3,  3, 3.5,  4, 1,  5, 1.5};
    marks(curve, 5, 2, NULL, NULL, m);
    assert_marks(m, "11010");
    /* duplicates: both on the front, and both off it when dominated */
    static const double dup[] = {1, 2,  1, 2,  3, 3,  3, 3};
    marks(dup, 4, 2, NULL, NULL, m);
    assert_marks(m, "1100");
    /* a tie in one criterion is decided by the other */
    static const double tie[] = {1, 2,  1, 3,  0.5, 9};
    marks(tie, 3, 2, NULL, NULL, m);
    assert_marks(m, "101");
    /* all dominated by one */
    static const double all[] = {2, 2,  0, 0,  1, 3,  5, 0.5};
    marks(all, 4, 2, NULL, NULL, m);
    assert_marks(m, "0100");
    /* one criterion: every point at the minimum */
    static const double line[] = {3, 1, 2, 1};
    marks(line, 4, 1, NULL, NULL, m);
    assert_marks(m, "0101");
}

static void test_pareto_max_candidates_nan(void **state)
{
    (void)state;
    unsigned char m[8];
    /* maximize the second: (1, 5) is best in both */
    static const double pts[] = {1, 5,  2, 3,  0.5, 1,  3, 6};
    static const int mx[] = {0, 1};
    marks(pts, 4, 2, mx, NULL, m);
    assert_marks(m, "1011");
    static const int both[] = {1, 1};
    marks(pts, 4, 2, both, NULL, m);
    assert_marks(m, "0001");
    /* only candidates take part: (0.5, 1) dominates all when it does,
     * without it two are on the front */
    marks(pts, 4, 2, NULL, NULL, m);
    assert_marks(m, "0010");
    static const unsigned char cand[] = {1, 1, 0, 1};
    marks(pts, 4, 2, NULL, cand, m);
    assert_marks(m, "1100");
    /* NaN: not a candidate, and it dominates nothing */
    static const double withnan[] = {NAN, 0,  2, 3,  1, NAN};
    marks(withnan, 3, 2, NULL, NULL, m);
    assert_marks(m, "010");
    /* three criteria */
    static const double three[] = {1, 1, 9,  1, 9, 1,  9, 1, 1,  2, 2, 9,  1, 1, 9};
    marks(three, 5, 3, NULL, NULL, m);
    assert_marks(m, "11101");
    /* nothing to mark, bad sizes */
    modal_error err;
    assert_int_equal(modal_pareto_mark(NULL, 0, 2, NULL, NULL, NULL, &err), MODAL_OK);
    assert_int_equal(modal_pareto_mark(pts, 4, 0, NULL, NULL, m, &err), MODAL_EINPUT);
    assert_int_equal(modal_pareto_mark(pts, 4, 17, NULL, NULL, m, &err), MODAL_EINPUT);
}

/* Against the definition, pair by pair, on random points with many ties
 * (values on a coarse lattice) in two and three criteria. */
static void test_pareto_brute_force(void **state)
{
    (void)state;
    enum { N = 300 };
    static double pts[N * 3];
    static unsigned char m[N], cand[N];
    srand(7);
    for (size_t dim = 2; dim <= 3; dim++) {
        for (size_t i = 0; i < N * dim; i++)
            pts[i] = (double)(rand() % 12);
        for (size_t i = 0; i < N; i++)
            cand[i] = (rand() % 5) != 0;
        static const int mx[] = {0, 1, 0};
        marks(pts, N, dim, mx, cand, m);
        for (size_t q = 0; q < N; q++) {
            int dominated = 0;
            for (size_t p = 0; p < N && !dominated && cand[q]; p++) {
                if (!cand[p])
                    continue;
                int worse = 0, better = 0;
                for (size_t j = 0; j < dim; j++) {
                    double x = pts[p * dim + j], y = pts[q * dim + j];
                    if (mx[j]) {
                        x = -x;
                        y = -y;
                    }
                    worse |= x > y;
                    better |= x < y;
                }
                dominated = !worse && better;
            }
            if (m[q] != (cand[q] && !dominated))
                fail_msg("dim %zu point %zu: mark %d", dim, q, m[q]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_constraint_parse),
        cmocka_unit_test(test_constraint_bound_and_text),
        cmocka_unit_test(test_pareto_small_sets),
        cmocka_unit_test(test_pareto_max_candidates_nan),
        cmocka_unit_test(test_pareto_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

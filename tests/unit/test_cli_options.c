/* test_cli_options.c - the tool's shared option table and its parsers of
 * multi-part values (src/cli_options.c, src/cli_range.c): ranges, --vary
 * KEY=RANGE, --shard I/N, the options of comfort and sweep, checks of
 * options together.  Linked with the tool's objects. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "cli_options.h"
#include "cli_range.h"
#include "sweep_choice.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"

/* ---- ranges ------------------------------------------------------------- */

static void test_range_linear(void **state)
{
    (void)state;
    double *v = NULL;
    size_t n = 0;
    assert_int_equal(cli_range_parse("8000:30000:23", "start:stop:count", 100, &v, &n, NULL),
                     MODAL_OK);
    assert_int_equal(n, 23);
    /* ends as written; interior a + t (b - a): a few ulps of 30000 */
    assert_true(v[0] == 8000.0 && v[22] == 30000.0);
    for (size_t i = 0; i < n; i++)
        assert_close(v[i], 8000.0 + 1000.0 * (double)i, 1e-10);
    free(v);
    assert_int_equal(cli_range_parse("5:-5:3", "start:stop:count", 100, &v, &n, NULL), MODAL_OK);
    assert_int_equal(n, 3);
    assert_true(v[0] == 5.0 && v[1] == 0.0 && v[2] == -5.0);
    free(v);
    /* one value: a count of 1 when start = stop */
    assert_int_equal(cli_range_parse("20:20:1", "FROM:TO:N", 100, &v, &n, NULL), MODAL_OK);
    assert_true(n == 1 && v[0] == 20.0);
    free(v);
}

static void test_range_log_and_list(void **state)
{
    (void)state;
    double *v = NULL;
    size_t n = 0;
    assert_int_equal(cli_range_parse("log:1:100:3", "start:stop:count", 100, &v, &n, NULL),
                     MODAL_OK);
    assert_int_equal(n, 3);
    assert_true(v[0] == 1.0 && v[2] == 100.0);
    assert_rel(v[1], 10.0, 1e-14); /* exp(log 1 + (log 100)/2): ulps */
    free(v);
    assert_int_equal(cli_range_parse("1,2.5,-3e2", "start:stop:count", 100, &v, &n, NULL),
                     MODAL_OK);
    assert_int_equal(n, 3);
    assert_true(v[0] == 1.0 && v[1] == 2.5 && v[2] == -300.0);
    free(v);
    assert_int_equal(cli_range_parse("42", "start:stop:count", 100, &v, &n, NULL), MODAL_OK);
    assert_int_equal(n, 1);
    assert_true(v[0] == 42.0);
    free(v);
    /* the one number parser: subnormals are numbers */
    assert_int_equal(cli_range_parse("1e-320,1", "start:stop:count", 100, &v, &n, NULL),
                     MODAL_OK);
    assert_true(n == 2 && v[0] > 0.0 && v[0] < 1e-300);
    free(v);
}

/* Bad ranges, through --vary KEY=RANGE as a user writes them. */
static void test_range_malformed(void **state)
{
    (void)state;
    static const char *const bad[] = {
        "", "1:2", "1:2:1", "1:2:0", "1:2:x", "a:2:3", "1:2:3:4", "1:2:2.5",
        "log:-1:10:3", "log:0:10:3", "log:1:10", "1,,2", "1,2,", ",1", "nan,1",
        "inf:1:3", "1e400:1:3", "1:2:10000000", "1:2,3:4", "12abc", "0x10", "1,0x2"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char arg[64];
        snprintf(arg, sizeof arg, "seat.stiffness=%s", bad[i]);
        modal_sweep_axis ax;
        modal_error err;
        modal_error_clear(&err);
        if (cli_axis_parse(arg, &ax, &err) != MODAL_EINPUT)
            fail_msg("'%s' accepted", bad[i]);
        assert_null(ax.values);
        assert_int_equal(ax.n, 0);
        assert_non_null(strstr(err.msg, "range '"));
        assert_non_null(strstr(err.msg, "(expected start:stop:count, log:start:stop:count or a "
                                        "list a,b,c)"));
    }
    /* the count is bounded by the caller */
    double *v = (double *)&v;
    size_t n = 99;
    modal_error err;
    assert_int_equal(cli_range_parse("1:2:11", "FROM:TO:N", 10, &v, &n, &err), MODAL_EINPUT);
    assert_null(v);
    assert_non_null(strstr(err.msg, "from 2 to 10"));
    assert_non_null(strstr(err.msg, "expected FROM:TO:N"));
}

static void test_axis_parse(void **state)
{
    (void)state;
    modal_sweep_axis ax;
    modal_error err;
    assert_int_equal(cli_axis_parse("seat.2.damping=100,200", &ax, &err), MODAL_OK);
    assert_string_equal(ax.key, "seat.2.damping");
    assert_int_equal(ax.n, 2);
    modal_sweep_axis_clear(&ax);
    assert_null(ax.values);

    assert_int_equal(cli_axis_parse("seat.stifness=1:2:3", &ax, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "unknown parameter 'seat.stifness'"));
    assert_non_null(strstr(err.msg, "did you mean 'seat.stiffness'"));
    modal_sweep_axis_clear(&ax);
    assert_int_equal(cli_axis_parse("seat.stiffness", &ax, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "KEY=RANGE"));
    assert_int_equal(cli_axis_parse("=1:2:3", &ax, &err), MODAL_EINPUT);
    assert_int_equal(cli_axis_parse("seat.stiffness=1:2", &ax, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--vary seat.stiffness: range '1:2'"));
    modal_sweep_axis_clear(&ax);
}

/* ---- shards ------------------------------------------------------------- */

static void test_shard_parse(void **state)
{
    (void)state;
    size_t i = 0, n = 0;
    assert_int_equal(cli_shard_parse("2/4", &i, &n, NULL), MODAL_OK);
    assert_true(i == 2 && n == 4);
    assert_int_equal(cli_shard_parse("1/1", &i, &n, NULL), MODAL_OK);
    static const char *const bad[] = {"0/4", "5/4", "1/0", "x/4", "1-4", "1/4x", "/4",
                                      "1/", "", "-1/4", "1//4", "2", "+1/4", "1/ 4"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        modal_error err;
        if (cli_shard_parse(bad[k], &i, &n, &err) != MODAL_EINPUT)
            fail_msg("shard '%s' accepted", bad[k]);
        assert_non_null(strstr(err.msg, "--shard"));
    }
}

/* ---- the table --------------------------------------------------------- */

static int set(cli_opts *o, const char *name, const char *value, modal_error *err)
{
    int opt = cli_opts_lookup(name);
    if (opt < 0)
        fail_msg("no option %s", name);
    return cli_opts_set(o, opt, value, err);
}

static void test_sweep_options(void **state)
{
    (void)state;
    cli_opts o;
    modal_error err;
    cli_opts_init(&o, CLI_SWEEP_OPTS);
    o.weighting_none = 1;
    assert_true(o.gd0 == modal_iso8608_class_gd("C"));
    assert_int_equal(set(&o, "--road", "d", &err), MODAL_OK);
    assert_true(o.gd0 == modal_iso8608_class_gd("D"));
    assert_string_equal(o.road_class, "D");
    assert_int_equal(set(&o, "--road-gd", "1e-4", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--road and --road-gd"));
    cli_opts_init(&o, CLI_SWEEP_OPTS);
    assert_int_equal(set(&o, "--road-gd", "1e-4", &err), MODAL_OK);
    assert_true(o.gd0 == 1e-4 && o.road_class[0] == '\0');
    assert_int_equal(set(&o, "--road", "Z", &err), MODAL_EINPUT);
    assert_int_equal(set(&o, "--road", "CD", &err), MODAL_EINPUT);
    assert_int_equal(set(&o, "--speed", "-3", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--speed '-3'"));
    assert_int_equal(set(&o, "--speed", "0x10", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "hexadecimal"));
    assert_int_equal(set(&o, "--points", "1024", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--points 1024"));
    assert_int_equal(set(&o, "--points", "513", &err), MODAL_OK);
    assert_int_equal(o.points, 513);
    assert_int_equal(set(&o, "--road-case", "sideways", &err), MODAL_EINPUT);
    assert_int_equal(set(&o, "--threads", "0", &err), MODAL_EINPUT);
    assert_int_equal(set(&o, "--weighting", "none", &err), MODAL_EINPUT); /* not allowed here */
    assert_non_null(strstr(err.msg, "expected Wk, Wd, Wf, Wc, We or Wj"));
    assert_int_equal(cli_opts_check(&o, &err), MODAL_OK);
    modal_sweep_opts so;
    cli_opts_sweep(&o, &so);
    assert_int_equal(so.comfort.points, 513);
    assert_true(so.gd0 == 1e-4);
    assert_int_equal(modal_sweep_opts_check(&so, &err), MODAL_OK);
    assert_int_equal(cli_opts_lookup("--format"), CLI_OPT_FORMAT);
    assert_int_equal(cli_opts_lookup("--output"), CLI_OPT_OUTPUT);
    assert_int_equal(cli_opts_lookup("--bogus"), -1);
    cli_opts_free(&o);
}

static void test_band_rules(void **state)
{
    (void)state;
    cli_opts o;
    modal_error err;
    cli_opts_init(&o, CLI_BAND_OPTS);
    assert_int_equal(set(&o, "--fmin", "80", &err), MODAL_OK);
    assert_int_equal(set(&o, "--fmax", "0.5", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--fmin 80 / --fmax 0.5"));
    assert_int_equal(set(&o, "--fmin", "0", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--fmin must be > 0"));
    o.band_fmin_zero = 1; /* a linear grid starts at 0 Hz */
    o.band_odd_points = 0;
    assert_int_equal(cli_opts_check(&o, &err), MODAL_OK);
    assert_int_equal(set(&o, "--points", "1", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--points: expected at least 3"));
    assert_int_equal(set(&o, "--points", "0", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--points '0'"));
    assert_int_equal(set(&o, "--fmax", "inf", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--fmax 'inf': expected a finite number"));
}

static void test_speeds(void **state)
{
    (void)state;
    cli_opts o;
    modal_error err;
    cli_opts_init(&o, CLI_TAKES(CLI_OPT_SPEED) | CLI_TAKES(CLI_OPT_SPEEDS));
    assert_int_equal(set(&o, "--speeds", "5:40:8", &err), MODAL_OK);
    assert_int_equal(o.nspeeds, 8);
    assert_true(o.speeds[0] == 5.0 && o.speeds[3] == 20.0 && o.speeds[7] == 40.0);
    assert_int_equal(set(&o, "--speeds", "10,15,20", &err), MODAL_OK);
    assert_int_equal(o.nspeeds, 3);
    static const char *const bad[] = {"40:5:8", "0:40:8", "5:40:0", "5-40", "-5,10"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        modal_error_clear(&err);
        if (set(&o, "--speeds", bad[k], &err) != MODAL_EINPUT)
            fail_msg("--speeds '%s' accepted", bad[k]);
        char want[64];
        snprintf(want, sizeof want, "--speeds '%s'", bad[k]);
        assert_non_null(strstr(err.msg, want));
    }
    assert_int_equal(o.nspeeds, 3); /* unchanged by a refused value */
    assert_int_equal(set(&o, "--speed", "12", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--speed and --speeds"));
    cli_opts_free(&o);
}

static void test_criterion(void **state)
{
    (void)state;
    cli_opts o;
    modal_error err;
    int crit = -1;
    cli_opts_init(&o, CLI_SWEEP_OPTS);
    assert_int_equal(cli_opts_criterion(&o, &crit, &err), MODAL_OK);
    assert_int_equal(crit, modal_sweep_criterion_lookup("head_aw_max"));
    assert_int_equal(set(&o, "--maximize", "f_seat_hz", &err), MODAL_OK);
    assert_int_equal(cli_opts_criterion(&o, &crit, &err), MODAL_OK);
    assert_true(o.maximize && crit == modal_sweep_criterion_lookup("f_seat_hz"));
    /* --minimize with --maximize is bad input, in either order (cli_opts_check) */
    assert_int_equal(set(&o, "--minimize", "head_aw_max", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--minimize head_aw_max and --maximize f_seat_hz: give one "
                                    "goal, not both"));
    cli_opts_init(&o, CLI_SWEEP_OPTS);
    assert_int_equal(set(&o, "--minimize", "head_aw_max", &err), MODAL_OK);
    assert_int_equal(set(&o, "--maximize", "f_seat_hz", &err), MODAL_OK);
    assert_int_equal(cli_opts_check(&o, &err), MODAL_EINPUT);
    cli_opts_init(&o, CLI_SWEEP_OPTS);
    assert_int_equal(set(&o, "--minimize", "head_acc_peak", &err), MODAL_OK);
    assert_int_equal(cli_opts_criterion(&o, &crit, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--minimize head_acc_peak needs --with-step"));
    assert_int_equal(set(&o, "--minimize", "comfort", &err), MODAL_OK);
    assert_int_equal(cli_opts_criterion(&o, &crit, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--minimize 'comfort': unknown criterion"));
}

static void test_index_list(void **state)
{
    (void)state;
    size_t *v = NULL, n = 0;
    modal_error err;
    modal_error_clear(&err);
    assert_int_equal(cli_index_list_parse("1,3,5-8", 39, &v, &n, &err), MODAL_OK);
    size_t want[] = {1, 3, 5, 6, 7, 8};
    assert_int_equal(n, 6);
    for (size_t i = 0; i < n; i++)
        assert_int_equal(v[i], want[i]);
    free(v);
    assert_int_equal(cli_index_list_parse("39,2-2,2", 39, &v, &n, &err), MODAL_OK);
    assert_true(n == 3 && v[0] == 39 && v[1] == 2 && v[2] == 2); /* order as given */
    free(v);
    static const char *const bad[][2] = {
        {"", "empty list"}, {"1,,2", "'': empty item"}, {"1,", "'': empty item"},
        {"0", "'0': not a whole number >= 1"}, {"x", "'x': not a whole number"},
        {"3-1", "'3-1': expected A-B with A <= B"}, {"2-", "'2-': expected A-B with whole"},
        {"1-40", "'1-40': out of range"}, {"40", "'40': out of range"},
        {"-3", "'-3': expected A-B"}, {"1.5", "'1.5': not a whole number"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        modal_error_clear(&err);
        assert_int_equal(cli_index_list_parse(bad[i][0], 39, &v, &n, &err), MODAL_EINPUT);
        assert_null(v);
        if (!strstr(err.msg, bad[i][1]))
            fail_msg("'%s': message '%s' lacks '%s'", bad[i][0], err.msg, bad[i][1]);
        assert_non_null(strstr(err.msg, "numbers from 1 to 39"));
    }
}

/* --subject-to, --pareto, --columns and the columns a run writes. */
static void test_choice_options(void **state)
{
    (void)state;
    cli_opts o;
    modal_error err;
    cli_opts_init(&o, CLI_SWEEP_OPTS | CLI_CHOICE_OPTS | CLI_TAKES(CLI_OPT_PARETO));
    assert_int_equal(set(&o, "--subject-to", "seat_travel_rms_max<=0.01", &err), MODAL_OK);
    assert_int_equal(set(&o, "--subject-to", "f_seat_hz>=2", &err), MODAL_OK);
    assert_int_equal(o.nconstraints, 2);
    assert_int_equal(o.constraints[1].op, MODAL_CONSTRAINT_GE);
    assert_int_equal(set(&o, "--subject-to", "seat_travel_rms_max=0.01", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--subject-to: constraint 'seat_travel_rms_max=0.01': "
                                    "expected CRIT<=VALUE or CRIT>=VALUE"));
    assert_int_equal(set(&o, "--subject-to", "travel<=1", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "unknown criterion 'travel'"));
    assert_int_equal(o.nconstraints, 2);

    assert_int_equal(set(&o, "--pareto", "head_aw_max,max:seat_pct_max", &err), MODAL_OK);
    assert_int_equal(o.npareto, 2);
    assert_true(o.pareto_max[1] && !o.pareto_max[0]);
    assert_int_equal(o.pareto[1], modal_sweep_criterion_lookup("seat_pct_max"));
    assert_int_equal(set(&o, "--pareto", "head_aw_max", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "expected two or three criteria"));
    assert_int_equal(set(&o, "--pareto", "a,b,c,d", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "expected at most 3 criteria"));
    assert_int_equal(set(&o, "--pareto", "head_aw_max,max:head_aw_max", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "head_aw_max given twice"));
    assert_int_equal(set(&o, "--pareto", "head_aw_max,,seat_aw_max", &err), MODAL_EINPUT);
    assert_int_equal(set(&o, "--pareto", "head_aw_max,seat_travel", &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "unknown criterion 'seat_travel' (did you mean"));

    assert_true(modal_sweep_ncriteria() <= 64); /* --columns keeps a bit per column */
    assert_int_equal(set(&o, "--columns", "seat1_sag,wheel2_tyre_load_ratio", &err), MODAL_OK);
    assert_int_equal(set(&o, "--columns", "seat1_sag,bogus", &err), MODAL_EINPUT);

    /* the columns: today's, then the named ride columns in table order */
    assert_int_equal(set(&o, "--pareto", "head_aw_max,max:seat_pct_max", &err), MODAL_OK);
    sweep_choice ch;
    assert_int_equal(sweep_choice_init(&ch, &o, &err), MODAL_OK);
    assert_int_equal(ch.ncols, 15 + 4);
    assert_string_equal(modal_sweep_criterion_name(ch.cols[14]), "head_aw_mean");
    assert_string_equal(modal_sweep_criterion_name(ch.cols[15]), "seat_pct_max");
    assert_string_equal(modal_sweep_criterion_name(ch.cols[16]), "seat_travel_rms_max");
    assert_string_equal(modal_sweep_criterion_name(ch.cols[17]), "wheel2_tyre_load_ratio");
    assert_string_equal(modal_sweep_criterion_name(ch.cols[18]), "seat1_sag");
    assert_int_equal(ch.ride_figures, MODAL_RIDE_SEAT_PCT | MODAL_RIDE_TRAVEL | MODAL_RIDE_TYRE |
                                      MODAL_RIDE_STATIC);
    /* a criterion that is not a column of this run */
    assert_int_equal(set(&o, "--subject-to", "head_acc_peak<=5", &err), MODAL_OK);
    assert_int_equal(sweep_choice_init(&ch, &o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "--subject-to head_acc_peak needs --with-step"));
    cli_opts_free(&o);

    cli_opts_init(&o, CLI_SWEEP_OPTS | CLI_CHOICE_OPTS);
    assert_int_equal(sweep_choice_init(&ch, &o, &err), MODAL_OK);
    assert_int_equal(ch.ncols, 15);
    assert_int_equal(ch.ride_figures, 0);
    assert_int_equal(set(&o, "--columns", "all", &err), MODAL_OK);
    assert_int_equal(sweep_choice_init(&ch, &o, &err), MODAL_OK);
    assert_int_equal(ch.ncols, (size_t)modal_sweep_ncriteria() - 1); /* no step run */
    cli_opts_free(&o);
}

/* Values as written and the edge of a range. */
static void test_choice_rows(void **state)
{
    (void)state;
    assert_true(sweep_round(0.01000000000001) == 0.01);
    assert_true(sweep_round(1.0 / 3.0) == 0.3333333333);
    assert_true(isnan(sweep_round(NAN)));
    assert_int_equal(sweep_edge(1.0, 1.0, 3.0), -1);
    assert_int_equal(sweep_edge(3.0, 1.0, 3.0), 1);
    assert_int_equal(sweep_edge(2.0, 1.0, 3.0), 0);
    assert_int_equal(sweep_edge(2.0, 2.0, 2.0), 0); /* one value is no range */
    cli_opts o;
    modal_error err;
    cli_opts_init(&o, CLI_SWEEP_OPTS | CLI_CHOICE_OPTS);
    assert_int_equal(set(&o, "--subject-to", "seat_travel_rms_max<=0.01", &err), MODAL_OK);
    assert_int_equal(set(&o, "--subject-to", "f_seat_hz>=2", &err), MODAL_OK);
    sweep_choice ch;
    assert_int_equal(sweep_choice_init(&ch, &o, &err), MODAL_OK);
    sweep_tally t;
    memset(&t, 0, sizeof t);
    const char keys[1][SWEEP_KEYTEXT] = {"seat.stiffness=1"};
    const double rows[4][2] = {{0.02, 3.0}, {0.011, 1.9}, {0.0125, 2.5}, {0.01, 2.0}};
    int feasible[4];
    for (size_t r = 0; r < 4; r++)
        feasible[r] = sweep_tally_row(&t, &ch, r, rows[r], keys, 1);
    assert_true(!feasible[0] && !feasible[1] && !feasible[2] && feasible[3]); /* bound met */
    assert_int_equal(t.feasible, 1);
    assert_int_equal(t.met[0], 1);
    assert_int_equal(t.met[1], 3);
    /* row 1 misses by 10% and 5%: its largest (10%) is the smallest */
    assert_int_equal(t.closest, 1);
    assert_int_equal(t.closest_cons, 0);
    assert_close(t.closest_violation, 0.1, 1e-12);
    cli_opts_free(&o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_range_linear),
        cmocka_unit_test(test_range_log_and_list),
        cmocka_unit_test(test_range_malformed),
        cmocka_unit_test(test_axis_parse),
        cmocka_unit_test(test_shard_parse),
        cmocka_unit_test(test_sweep_options),
        cmocka_unit_test(test_band_rules),
        cmocka_unit_test(test_choice_options),
        cmocka_unit_test(test_choice_rows),
        cmocka_unit_test(test_speeds),
        cmocka_unit_test(test_criterion),
        cmocka_unit_test(test_index_list),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

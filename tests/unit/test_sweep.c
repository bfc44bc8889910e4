/* test_sweep.c - parameter sweeps: axes, shard ranges, grid order,
 * validation before work, one option against the modules it calls, the
 * worker pool (threaded == serial, in order, stoppable) and shards.  The
 * tool's parsing of --vary, --shard and the shared options is tested in
 * test_cli_options.c. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "modal/comfort.h"
#include "modal/iso8608.h"
#include "modal/ride.h"
#include "modal/sweep.h"

void openblas_set_num_threads(int num_threads);

/* ---- shards ------------------------------------------------------------- */

/* Shards tile [0, total) in order, sizes within one of each other. */
static void test_shard_ranges_tile(void **state)
{
    (void)state;
    static const size_t totals[] = {0, 1, 2, 7, 23, 100, 1000};
    for (size_t t = 0; t < sizeof totals / sizeof totals[0]; t++)
        for (size_t parts = 1; parts <= 9; parts++) {
            size_t next = 0, lo = (size_t)-1, hi = 0;
            for (size_t i = 1; i <= parts; i++) {
                size_t first, n;
                modal_sweep_shard_range(totals[t], i, parts, &first, &n);
                assert_int_equal(first, next);
                next = first + n;
                lo = n < lo ? n : lo;
                hi = n > hi ? n : hi;
            }
            assert_int_equal(next, totals[t]);
            assert_true(hi - lo <= 1);
        }
}

/* ---- grid --------------------------------------------------------------- */

static void make_list(modal_sweep_axis *ax, const char *key, size_t n, const double *v)
{
    modal_error err;
    if (modal_sweep_axis_set(ax, key, v, n, &err) != MODAL_OK)
        fail_msg("%s", err.msg);
}

/* n values from a to b, evenly (geometric: evenly in log), the ends exact. */
static void make_span(modal_sweep_axis *ax, const char *key, double a, double b, size_t n,
                      int geometric)
{
    double v[64];
    assert_true(n >= 2 && n <= 64);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / (double)(n - 1);
        v[i] = geometric ? exp(log(a) + t * (log(b) - log(a))) : a + t * (b - a);
    }
    v[0] = a;
    v[n - 1] = b;
    make_list(ax, key, n, v);
}

static void test_axis_set(void **state)
{
    (void)state;
    modal_sweep_axis ax;
    modal_error err;
    static const double v[] = {100.0, 200.0};
    make_list(&ax, "seat.2.damping", 2, v);
    assert_string_equal(ax.key, "seat.2.damping");
    assert_int_equal(ax.n, 2);
    assert_true(ax.values != v && ax.values[1] == 200.0); /* copied */
    modal_sweep_axis_clear(&ax);
    assert_null(ax.values);
    assert_int_equal(modal_sweep_axis_set(&ax, "seat.stifness", v, 2, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "unknown parameter 'seat.stifness'"));
    assert_non_null(strstr(err.msg, "did you mean 'seat.stiffness'"));
    assert_int_equal(modal_sweep_axis_set(&ax, "seat.stiffness", v, 0, &err), MODAL_EINPUT);
    assert_int_equal(modal_sweep_axis_set(&ax, "seat.stiffness", NULL, 2, &err), MODAL_EINPUT);
    assert_null(ax.values);
    modal_sweep_axis_clear(NULL);
}

static void test_grid_order(void **state)
{
    (void)state;
    modal_sweep_axis ax[2];
    make_list(&ax[0], "seat.stiffness", 3, (const double[]){1, 2, 3});
    make_list(&ax[1], "seat.damping", 2, (const double[]){10, 20});
    assert_int_equal(modal_sweep_noptions(ax, 2), 6);
    assert_int_equal(modal_sweep_noptions(ax, 1), 3);
    assert_int_equal(modal_sweep_noptions(ax, 0), 0);
    assert_int_equal(modal_sweep_noptions(ax, 3), 0);
    /* axis 0 is the outer loop */
    static const double want[6][2] = {{1, 10}, {1, 20}, {2, 10}, {2, 20}, {3, 10}, {3, 20}};
    for (size_t k = 0; k < 6; k++) {
        double v[2];
        modal_sweep_option_values(ax, 2, k, v);
        assert_true(v[0] == want[k][0] && v[1] == want[k][1]);
    }
    modal_params *p = modal_params_create();
    assert_int_equal(modal_sweep_option_apply(p, ax, 2, 3, NULL), MODAL_OK);
    assert_true(modal_params_value(p, MODAL_P_SEAT_K, 1) == 2.0);
    assert_true(modal_params_value(p, MODAL_P_SEAT_C, 4) == 20.0);
    modal_params_destroy(p);
    modal_sweep_axis_clear(&ax[0]);
    modal_sweep_axis_clear(&ax[1]);
}

static void test_validate_before_work(void **state)
{
    (void)state;
    modal_params *p = modal_params_create();
    modal_sweep_axis ax[2];
    modal_error err;
    make_span(&ax[0], "seat.stiffness", -1000, 5000, 3, 0);
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 1 (seat.stiffness=-1000)"));
    modal_sweep_axis_clear(&ax[0]);

    make_span(&ax[0], "seat.stiffness", 1000, 5000, 3, 0);
    make_list(&ax[1], "body.mass", 2, (const double[]){1500, 0});
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_OK);
    assert_int_equal(modal_sweep_validate(p, ax, 2, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 2 (seat.stiffness=1000, body.mass=0)"));
    modal_sweep_axis_clear(&ax[1]);

    make_list(&ax[1], "seat.stiffness", 2, (const double[]){1, 2});
    assert_int_equal(modal_sweep_validate(p, ax, 2, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "given twice"));
    static atomic_int stop = 1; /* as after SIGINT: the check stops */
    assert_int_equal(modal_sweep_validate(p, ax, 1, &stop, &err), MODAL_EINTERRUPTED);
    modal_sweep_axis_clear(&ax[0]);
    modal_sweep_axis_clear(&ax[1]);
    modal_params_destroy(p);
}

/* The model check: decided by the corners for keys that enter affinely,
 * option by option otherwise; either way the message names the first
 * failing option in grid order, as a check of every model would. */
static void test_validate_models(void **state)
{
    (void)state;
    modal_params *p = modal_params_create();
    modal_sweep_axis ax[2];
    modal_error err;
    modal_error_clear(&err);
    make_list(&ax[0], "wheel.tyre_stiffness", 4, (const double[]){300000, 0, 250000, 0});
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 2 (wheel.tyre_stiffness=0): the stiffness set "
                                    "leaves a free body"));
    modal_sweep_axis_clear(&ax[0]);
    /* a grid: the free body at the inner axis' lowest value, first met at option 2 */
    make_list(&ax[0], "seat.stiffness", 2, (const double[]){1000, 2000});
    make_list(&ax[1], "wheel.tyre_stiffness", 3, (const double[]){300000, 0, 200000});
    assert_int_equal(modal_sweep_validate(p, ax, 2, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 2 (seat.stiffness=1000, wheel.tyre_stiffness=0)"));
    modal_sweep_axis_clear(&ax[1]);
    /* stiffness x mass, every corner fine: every option is */
    make_span(&ax[1], "body.mass", 800, 2500, 50, 0);
    assert_int_equal(modal_sweep_validate(p, ax, 2, NULL, &err), MODAL_OK);
    modal_sweep_axis_clear(&ax[1]);
    modal_sweep_axis_clear(&ax[0]);
    /* an overflow between fine corners of a mass list is found by the values' check */
    make_list(&ax[0], "seat.mass", 3, (const double[]){90, 1e308, 80});
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 2 (seat.mass=1e+308)"));
    modal_sweep_axis_clear(&ax[0]);
    /* keys that do not enter affinely: every model is built */
    make_list(&ax[0], "seat.stiffness_cubic", 3, (const double[]){0, -1e9, 0});
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "option 2 (seat.stiffness_cubic=-1000000000): static "
                                    "equilibrium under gravity is unstable"));
    modal_sweep_axis_clear(&ax[0]);
    make_list(&ax[0], "geometry.d1", 3, (const double[]){2.0, 2.1, 2.2});
    assert_int_equal(modal_sweep_validate(p, ax, 1, NULL, &err), MODAL_OK);
    modal_sweep_axis_clear(&ax[0]);
    modal_params_destroy(p);
}

/* ---- options and criteria ------------------------------------------------ */

static void test_criteria(void **state)
{
    (void)state;
    for (int c = 0; c < modal_sweep_ncriteria(); c++)
        assert_int_equal(modal_sweep_criterion_lookup(modal_sweep_criterion_name(c)), c);
    assert_int_equal(modal_sweep_criterion_lookup("head_aw"), -1);
    assert_null(modal_sweep_criterion_name(-1));
    int h = modal_sweep_criterion_lookup("head_aw_max");
    modal_sweep_result r[4];
    memset(r, 0, sizeof r);
    r[0].head_aw_max = NAN;
    r[1].head_aw_max = 0.7;
    r[2].head_aw_max = 0.5;
    r[3].head_aw_max = 0.5;
    assert_int_equal(modal_sweep_best(r, 4, h, 0), 2); /* first of the ties, NaN skipped */
    assert_int_equal(modal_sweep_best(r, 4, h, 1), 1);
    assert_int_equal(modal_sweep_best(r, 1, h, 0), 1); /* none */
    r[2].aw_head[1] = 0.25;
    assert_true(modal_sweep_criterion_value(&r[2], modal_sweep_criterion_lookup("head2_aw")) == 0.25);
}

/* ---- one option ----------------------------------------------------------- */

static void eval_params(const modal_params *p, const modal_sweep_opts *o, modal_sweep_result *r)
{
    modal_error err;
    modal_sweep_ws *ws = modal_sweep_ws_create(o, &err);
    if (!ws)
        fail_msg("ws: %s", err.msg);
    if (modal_sweep_evaluate(p, o, ws, r, &err) != MODAL_OK)
        fail_msg("evaluate: %s", err.msg);
    modal_sweep_ws_destroy(ws);
}

/* The figures are what the modules give when called directly: the
 * frequencies bit for bit, a_w to the fast path's accuracy. */
static void test_evaluate_matches_modules(void **state)
{
    (void)state;
    modal_params *p = modal_params_create();
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    modal_sweep_result r;
    eval_params(p, &o, &r);

    modal_error err;
    modal_model *m = modal_model_create(p, &err);
    modal_modes *md = modal_modes_create(m, &err);
    assert_non_null(md);
    assert_true(r.f_bounce_hz == md->f_hz[modal_modes_first_of_group(md, MODAL_G_BOUNCE)]);
    assert_true(r.f_seat_hz == md->f_hz[modal_modes_first_of_group(md, MODAL_G_SEAT)]);
    assert_true(r.f_head_hz == md->f_hz[modal_modes_first_of_group(md, MODAL_G_HEAD)]);
    modal_comfort_opts co;
    modal_comfort_opts_default(&co);
    modal_comfort_ws *cws = modal_comfort_ws_create(m->n, 2, &co);
    int loc[2] = {modal_model_output_index(m, "seat2"), modal_model_output_index(m, "head3")};
    modal_comfort_result cr[2];
    assert_int_equal(modal_comfort_evaluate(m, md, loc, 2, modal_iso8608_class_gd("C"), 2.0,
                                            m->speed, cr, cws, &err), MODAL_OK);
    /* the sweep's fast path (test_sweep_fast.c): another algorithm, ~3e-11 */
    assert_rel(r.aw_seat[1], cr[0].aw, 1e-9);
    assert_rel(r.aw_head[2], cr[1].aw, 1e-9);
    double mx = 0.0;
    for (int a = 0; a < 4; a++)
        mx = fmax(mx, r.aw_head[a]);
    assert_true(r.head_aw_max == mx);
    assert_true(isnan(r.head_acc_peak));
    modal_comfort_ws_destroy(cws);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    modal_params_destroy(p);
}

/* An empty seat has no head figures and does not count in the maxima. */
static void test_evaluate_empty_seat_and_step(void **state)
{
    (void)state;
    modal_params *p = modal_params_create();
    modal_error err;
    assert_int_equal(modal_params_assign(p, "seat.2.occupied=false", &err), MODAL_OK);
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.with_step = 1;
    o.sim.duration = 1.0; /* keep the test fast: the peak comes early */
    modal_sweep_result r;
    eval_params(p, &o, &r);
    assert_true(isnan(r.aw_head[1]));
    assert_false(isnan(r.aw_seat[1]));
    assert_true(r.seat_aw_max == fmax(r.aw_seat[0], fmax(r.aw_seat[2], r.aw_seat[3])));
    assert_rel(r.head_aw_mean, (r.aw_head[0] + r.aw_head[2] + r.aw_head[3]) / 3.0, 1e-15);
    /* 0.3 m step at 20 m/s: the heads accelerate by metres per second squared */
    assert_true(r.head_acc_peak > 1.0 && r.head_acc_peak < 1000.0);
    modal_params_destroy(p);
}

/* Which columns the options fill: the ride columns only with their
 * figures, head_acc_peak only with the step run. */
static void test_criteria_available(void **state)
{
    (void)state;
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    int travel = modal_sweep_criterion_lookup("seat_travel_rms_max");
    int sag = modal_sweep_criterion_lookup("seat3_sag");
    int step = modal_sweep_criterion_lookup("head_acc_peak");
    assert_true(travel > step && sag > step); /* after today's columns */
    assert_int_equal(modal_sweep_criterion_figures(travel), MODAL_RIDE_TRAVEL);
    assert_int_equal(modal_sweep_criterion_figures(sag), MODAL_RIDE_STATIC);
    assert_int_equal(modal_sweep_criterion_figures(modal_sweep_criterion_lookup("head_aw_max")),
                     0);
    assert_true(modal_sweep_criterion_available(&o, 0));
    assert_false(modal_sweep_criterion_available(&o, step));
    assert_false(modal_sweep_criterion_available(&o, travel));
    o.ride_figures = MODAL_RIDE_TRAVEL;
    o.with_step = 1;
    assert_true(modal_sweep_criterion_available(&o, travel));
    assert_true(modal_sweep_criterion_available(&o, step));
    assert_false(modal_sweep_criterion_available(&o, sag));
    assert_string_equal(modal_sweep_criterion_unit(travel), "m");
    assert_string_equal(modal_sweep_criterion_unit(modal_sweep_criterion_lookup("seat1_pct")),
                        "%");
    assert_string_equal(modal_sweep_criterion_suggest("seat_travel_rms_mx"),
                        "seat_travel_rms_max");
    /* the seat of a per-seat column, from the table: every seatN_/headN_ name */
    for (int id = 0; id < modal_sweep_ncriteria(); id++) {
        const char *n = modal_sweep_criterion_name(id);
        int want = (strncmp(n, "seat", 4) == 0 || strncmp(n, "head", 4) == 0) && n[4] >= '1' &&
                           n[4] <= '4' && n[5] == '_' ? n[4] - '0' : 0;
        assert_int_equal(modal_sweep_criterion_seat(id), want);
    }
    assert_int_equal(modal_sweep_criterion_seat(modal_sweep_criterion_lookup("seat3_sag")), 3);
    assert_int_equal(modal_sweep_criterion_seat(modal_sweep_criterion_lookup("wheel2_tyre_load_ratio")), 0);
    assert_int_equal(modal_sweep_criterion_seat(-1), 0);
    static const char *const contract[] = {
        "seat1_av", "av_max", "seat4_pct", "seat_pct_max", "seat2_travel_rms",
        "seat_travel_rms_max", "wheel3_suspension_rms", "suspension_rms_max",
        "wheel1_tyre_load_ratio", "tyre_load_ratio_max", "seat1_sag", "seat_sag_max",
        "suspension_sag_max"};
    for (size_t k = 0; k < sizeof contract / sizeof contract[0]; k++)
        assert_true(modal_sweep_criterion_lookup(contract[k]) > step);
    o.ride_figures = 1u << 20;
    modal_error err;
    assert_int_equal(modal_sweep_opts_check(&o, &err), MODAL_EINPUT);
}

/* The ride columns are modal_ride_evaluate's figures, bit for bit, the
 * maxima over the occupied seats; a sweep that does not ask leaves them NaN
 * and its other columns the same bits. */
static void test_evaluate_ride_columns(void **state)
{
    (void)state;
    modal_params *p = modal_params_create();
    modal_error err;
    assert_int_equal(modal_params_assign(p, "seat.4.occupied=false", &err), MODAL_OK);
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.comfort.points = 513;
    modal_sweep_result plain, r;
    eval_params(p, &o, &plain);
    assert_true(isnan(plain.travel_rms_max) && isnan(plain.sag[0]) && isnan(plain.av_max));
    o.ride_figures = MODAL_RIDE_ALL;
    eval_params(p, &o, &r);
    assert_memory_equal(&plain.f_bounce_hz, &r.f_bounce_hz,
                        (size_t)((char *)&r.head_acc_peak - (char *)&r.f_bounce_hz));

    modal_model *m = modal_model_create(p, &err);
    modal_modes *md = modal_modes_create(m, &err);
    assert_non_null(md);
    modal_ride_opts ro;
    modal_ride_opts_default(&ro);
    ro.points = 513;
    modal_ride_ws *rws = modal_ride_ws_create(m->n, &ro);
    modal_ride_result rr;
    assert_int_equal(modal_ride_evaluate(m, md, modal_iso8608_class_gd("C"), 2.0, m->speed, &rr,
                                         rws, &err), MODAL_OK);
    /* the dynamic figures by the sweep's fast path (test_sweep_fast.c: another
     * algorithm, ~1e-12 here); the statics are the same numbers */
    double tmax = 0.0, smax = 0.0, ssmax = 0.0, lmax = 0.0;
    for (int a = 0; a < 3; a++) {
        assert_rel(r.av[a], rr.seat[a].av_total, 1e-9);
        assert_rel(r.seat_pct[a], rr.seat[a].seat_pct, 1e-9);
        assert_rel(r.travel_rms[a], rr.seat[a].travel_rms, 1e-9);
        assert_true(r.sag[a] == rr.seat[a].sag && r.sag[a] > 0.0);
        tmax = fmax(tmax, r.travel_rms[a]);
        smax = fmax(smax, r.sag[a]);
    }
    assert_true(isnan(r.av[3]) && isnan(r.travel_rms[3]) && isnan(r.sag[3])); /* empty seat */
    for (int w = 0; w < 4; w++) {
        assert_rel(r.suspension_rms[w], rr.wheel[w].suspension_rms, 1e-9);
        assert_rel(r.tyre_load_ratio[w], rr.wheel[w].tyre_load_ratio, 1e-9);
        ssmax = fmax(ssmax, rr.wheel[w].suspension_sag);
        lmax = fmax(lmax, r.tyre_load_ratio[w]);
    }
    assert_true(r.travel_rms_max == tmax && r.sag_max == smax);
    assert_true(r.suspension_sag_max == ssmax && r.tyre_load_ratio_max == lmax);
    /* the sags alone cost no response and give the same bits */
    o.ride_figures = MODAL_RIDE_STATIC;
    modal_sweep_result s;
    eval_params(p, &o, &s);
    assert_true(s.sag_max == r.sag_max && s.suspension_sag_max == r.suspension_sag_max);
    assert_true(isnan(s.travel_rms_max));
    modal_ride_ws_destroy(rws);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    modal_params_destroy(p);
}

/* ---- the pool ---------------------------------------------------------------- */

typedef struct collect {
    modal_sweep_result rows[64];
    size_t n;
    size_t stop_after; /* 0: never */
} collect;

static int collect_row(void *ctx, const modal_sweep_result *r)
{
    collect *c = ctx;
    if (c->n < 64)
        c->rows[c->n++] = *r;
    return c->stop_after && c->n >= c->stop_after;
}

static int run(const modal_sweep_axis *ax, size_t nax, size_t first, size_t count, int threads,
               collect *c, const atomic_int *stop)
{
    modal_params *p = modal_params_create();
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.comfort.points = 257; /* fewer points: the pool is under test, not the integral */
    o.nthreads = threads;
    modal_error err;
    c->n = 0;
    int st = modal_sweep_run(p, ax, nax, first, count, &o, collect_row, c, stop, &err);
    modal_params_destroy(p);
    return st;
}

static void test_threads_identical_in_order(void **state)
{
    (void)state;
    modal_sweep_axis ax[2];
    make_span(&ax[0], "seat.stiffness", 9000, 21000, 4, 0);
    make_list(&ax[1], "seat.damping", 3, (const double[]){100, 400, 800});
    static collect serial, threaded;
    assert_int_equal(run(ax, 2, 0, 12, 1, &serial, NULL), MODAL_OK);
    assert_int_equal(run(ax, 2, 0, 12, 3, &threaded, NULL), MODAL_OK);
    assert_int_equal(serial.n, 12);
    assert_int_equal(threaded.n, 12);
    for (size_t k = 0; k < 12; k++) {
        assert_int_equal(threaded.rows[k].index, k);
        /* bit for bit: each option is computed by the same code on its own data */
        assert_memory_equal(&serial.rows[k], &threaded.rows[k], sizeof serial.rows[k]);
    }
    /* the option values are really applied: a stiffer seat, a higher seat mode */
    assert_true(serial.rows[9].value[0] == 21000.0 && serial.rows[9].value[1] == 100.0);
    assert_true(serial.rows[9].f_seat_hz != serial.rows[0].f_seat_hz);
    modal_sweep_axis_clear(&ax[0]);
    modal_sweep_axis_clear(&ax[1]);
}

/* More options than the pool's window of slots (4 per thread + 4): slots are
 * reused and workers wait for the writer; rows must still come in order and
 * equal the serial ones bit for bit. */
static void test_threads_reuse_slots(void **state)
{
    (void)state;
    modal_sweep_axis ax[1];
    make_span(&ax[0], "seat.stiffness", 8000, 30000, 60, 0);
    static collect serial, threaded;
    assert_int_equal(run(ax, 1, 0, 60, 1, &serial, NULL), MODAL_OK);
    assert_int_equal(run(ax, 1, 0, 60, 2, &threaded, NULL), MODAL_OK);
    assert_int_equal(threaded.n, 60);
    for (size_t k = 0; k < 60; k++) {
        assert_int_equal(threaded.rows[k].index, k);
        assert_memory_equal(&serial.rows[k], &threaded.rows[k], sizeof serial.rows[k]);
    }
    modal_sweep_axis_clear(&ax[0]);
}

static void test_shards_union_is_full(void **state)
{
    (void)state;
    modal_sweep_axis ax;
    make_span(&ax, "seat.stiffness", 8000, 30000, 7, 1);
    static collect full, part;
    assert_int_equal(run(&ax, 1, 0, 7, 2, &full, NULL), MODAL_OK);
    size_t next = 0;
    for (size_t i = 1; i <= 3; i++) {
        size_t first, n;
        modal_sweep_shard_range(7, i, 3, &first, &n);
        assert_int_equal(run(&ax, 1, first, n, 2, &part, NULL), MODAL_OK);
        assert_int_equal(part.n, n);
        for (size_t k = 0; k < n; k++)
            assert_memory_equal(&part.rows[k], &full.rows[next + k], sizeof part.rows[k]);
        next += n;
    }
    assert_int_equal(next, 7);
    modal_sweep_axis_clear(&ax);
}

static void test_stop(void **state)
{
    (void)state;
    modal_sweep_axis ax;
    make_span(&ax, "seat.stiffness", 9000, 21000, 9, 0);
    static collect c;
    c.stop_after = 2; /* the callback asks to stop: exactly its rows were delivered */
    assert_int_equal(run(&ax, 1, 0, 9, 2, &c, NULL), MODAL_EINTERRUPTED);
    assert_int_equal(c.n, 2);
    assert_int_equal(c.rows[1].index, 1);
    c.stop_after = 0;
    static atomic_int flag = 1; /* as after SIGINT: no new option starts */
    assert_int_equal(run(&ax, 1, 0, 9, 2, &c, &flag), MODAL_EINTERRUPTED);
    assert_int_equal(c.n, 0);
    assert_int_equal(run(&ax, 1, 0, 9, 1, &c, &flag), MODAL_EINTERRUPTED);
    assert_int_equal(c.n, 0);
    assert_int_equal(run(&ax, 1, 5, 9, 2, &c, NULL), MODAL_EINPUT); /* beyond the grid */
    assert_int_equal(run(&ax, 1, 9, 0, 2, &c, NULL), MODAL_OK);      /* an empty shard */
    modal_sweep_axis_clear(&ax);
}

int main(void)
{
    openblas_set_num_threads(1);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axis_set),
        cmocka_unit_test(test_shard_ranges_tile),
        cmocka_unit_test(test_grid_order),
        cmocka_unit_test(test_validate_before_work),
        cmocka_unit_test(test_validate_models),
        cmocka_unit_test(test_criteria),
        cmocka_unit_test(test_evaluate_matches_modules),
        cmocka_unit_test(test_evaluate_empty_seat_and_step),
        cmocka_unit_test(test_criteria_available),
        cmocka_unit_test(test_evaluate_ride_columns),
        cmocka_unit_test(test_threads_identical_in_order),
        cmocka_unit_test(test_threads_reuse_slots),
        cmocka_unit_test(test_shards_union_is_full),
        cmocka_unit_test(test_stop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

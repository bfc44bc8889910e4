/* test_sweep_fast.c - the sweep's two paths (lib/sweep_eval.c): every
 * option evaluated by the fast path (fastride.c) gives the row the exact
 * path (modal_modes_create + modal_comfort_evaluate) gives, and the fast
 * path leaves to the exact one every option it cannot decide: lightly
 * damped or undamped modes (the a_w refused as unresolved), an
 * ill-conditioned stiffness, cubic springs.
 *
 * Tolerances: the frequencies come from the same dsygvd call on the same
 * matrix, so they are compared bit for bit; a_w by another algorithm
 * (condensation and small solves instead of the damped modes) agrees to
 * ~3e-11 relative (fastride.c), asserted to 1e-9. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/ride.h"
#include "modal/sweep.h"
#include "sweep_impl.h"

void openblas_set_num_threads(int num_threads);

#define AW_RTOL 1e-9

typedef struct pair {
    modal_sweep_ws *fast, *exact;
} pair;

static void pair_create(pair *w, const modal_sweep_opts *o)
{
    modal_error err;
    w->fast = modal_sweep_ws_create(o, &err);
    w->exact = modal_sweep_ws_create(o, &err);
    if (!w->fast || !w->exact)
        fail_msg("ws: %s", err.msg);
    modal_sweep_ws_set_fast(w->exact, 0);
}

static void pair_destroy(pair *w)
{
    modal_sweep_ws_destroy(w->fast);
    modal_sweep_ws_destroy(w->exact);
}

static modal_params *params_with(const char *const *sets)
{
    modal_params *p = modal_params_create();
    modal_error err;
    for (; sets && *sets; sets++)
        if (modal_params_assign(p, *sets, &err) != MODAL_OK)
            fail_msg("%s: %s", *sets, err.msg);
    return p;
}

/* Both paths' rows of p; which path the fast workspace took (1 fast). */
static int evaluate_both(const modal_params *p, const modal_sweep_opts *o, pair *w,
                         modal_sweep_result *rf, modal_sweep_result *re)
{
    modal_error err;
    size_t f0, f1;
    modal_sweep_ws_counts(w->fast, &f0, NULL);
    if (modal_sweep_evaluate(p, o, w->fast, rf, &err) != MODAL_OK)
        fail_msg("fast ws: %s", err.msg);
    if (modal_sweep_evaluate(p, o, w->exact, re, &err) != MODAL_OK)
        fail_msg("exact ws: %s", err.msg);
    modal_sweep_ws_counts(w->fast, &f1, NULL);
    return f1 > f0;
}

static void same_value(double got, double want, double rtol, const char *what, const char *car)
{
    if (isnan(want) || isnan(got)) {
        if (!(isnan(want) && isnan(got)))
            fail_msg("%s of %s: %.17g, want %.17g", what, car, got, want);
        return;
    }
    if (!(fabs(got - want) <= rtol * fabs(want)))
        fail_msg("%s of %s: %.17g, want %.17g (rtol %.1g)", what, car, got, want, rtol);
}

/* The row of the fast workspace equals the exact one: frequencies bit for
 * bit, a_w and their maxima and means to AW_RTOL, the same resolution. */
static void same_row(const modal_sweep_result *rf, const modal_sweep_result *re, const char *car)
{
    same_value(rf->f_bounce_hz, re->f_bounce_hz, 0.0, "f_bounce_hz", car);
    same_value(rf->f_seat_hz, re->f_seat_hz, 0.0, "f_seat_hz", car);
    same_value(rf->f_head_hz, re->f_head_hz, 0.0, "f_head_hz", car);
    for (int a = 0; a < MODAL_NSEATS; a++) {
        same_value(rf->aw_seat[a], re->aw_seat[a], AW_RTOL, "seat a_w", car);
        same_value(rf->aw_head[a], re->aw_head[a], AW_RTOL, "head a_w", car);
    }
    same_value(rf->seat_aw_max, re->seat_aw_max, AW_RTOL, "seat_aw_max", car);
    same_value(rf->head_aw_max, re->head_aw_max, AW_RTOL, "head_aw_max", car);
    same_value(rf->seat_aw_mean, re->seat_aw_mean, AW_RTOL, "seat_aw_mean", car);
    same_value(rf->head_aw_mean, re->head_aw_mean, AW_RTOL, "head_aw_mean", car);
    same_value(rf->head_acc_peak, re->head_acc_peak, 0.0, "head_acc_peak", car);
    if (rf->aw_unresolved != re->aw_unresolved)
        fail_msg("%s: unresolved %d, exact path %d", car, rf->aw_unresolved, re->aw_unresolved);
}

/* The ride columns: the fast path solves the responses directly, the
 * exact one sums damped modes (modal_frf_modal); they agree to ~1.2e-12
 * on the random cars below, asserted to RIDE_RTOL.  The statics are the
 * same numbers. */
#define RIDE_RTOL 1e-9

static void same_ride(const modal_sweep_result *rf, const modal_sweep_result *re,
                      const char *car)
{
    const double *f[] = {rf->av, rf->seat_pct, rf->travel_rms, rf->suspension_rms,
                         rf->tyre_load_ratio};
    const double *e[] = {re->av, re->seat_pct, re->travel_rms, re->suspension_rms,
                         re->tyre_load_ratio};
    static const char *const what[] = {"av", "seat_pct", "travel_rms", "suspension_rms",
                                       "tyre_load_ratio"};
    for (int k = 0; k < 5; k++)
        for (int a = 0; a < 4; a++)
            same_value(f[k][a], e[k][a], RIDE_RTOL, what[k], car);
    same_value(rf->av_max, re->av_max, RIDE_RTOL, "av_max", car);
    same_value(rf->seat_pct_max, re->seat_pct_max, RIDE_RTOL, "seat_pct_max", car);
    same_value(rf->travel_rms_max, re->travel_rms_max, RIDE_RTOL, "travel_rms_max", car);
    same_value(rf->suspension_rms_max, re->suspension_rms_max, RIDE_RTOL, "suspension_rms_max",
               car);
    same_value(rf->tyre_load_ratio_max, re->tyre_load_ratio_max, RIDE_RTOL,
               "tyre_load_ratio_max", car);
    for (int a = 0; a < 4; a++)
        same_value(rf->sag[a], re->sag[a], 0.0, "sag", car);
    same_value(rf->sag_max, re->sag_max, 0.0, "sag_max", car);
    same_value(rf->suspension_sag_max, re->suspension_sag_max, 0.0, "suspension_sag_max", car);
}

/* ---- the same rows -------------------------------------------------------- */

/* Cars the sweep meets: the paper's, each design key varied, asymmetric
 * (one seat, one corner), empty seats, other speeds; on both road cases and
 * with other weightings.  Every one takes the fast path. */
static void test_named_cars_equal(void **state)
{
    (void)state;
    static const char *const cars[][4] = {
        {NULL},
        {"seat.stiffness=8000", NULL},
        {"seat.stiffness=30000", "seat.damping=1500", NULL},
        {"seat.damping=100", NULL},
        {"suspension.stiffness=20000", "suspension.damping=1200", NULL},
        {"wheel.tyre_stiffness=250000", "wheel.tyre_damping=0", NULL},
        {"seat.2.stiffness=22000", NULL},            /* asymmetric: the whole model */
        {"seat.3.occupied=false", NULL},
        {"seat.1.occupied=false", "seat.4.occupied=false", NULL},
        {"occupant.cushion_damping=200", "seat.mass=40", NULL},
        {"body.mass=1800", "vehicle.speed=35", NULL},
        {"geometry.l1=0.8", NULL},                   /* left and right tracks differ */
    };
    static const int weightings[] = {MODAL_WK, MODAL_WD, -1};
    for (int rc = 0; rc < 2; rc++)
        for (size_t wg = 0; wg < sizeof weightings / sizeof weightings[0] + 2; wg++) {
            modal_sweep_opts o;
            modal_sweep_opts_default(&o);
            o.comfort.road_case = rc ? MODAL_ROAD_INDEPENDENT : MODAL_ROAD_SAME;
            o.comfort.weighting = weightings[wg % 3];
            if (wg >= 3) /* the ride columns: all, or some */
                o.ride_figures = wg == 3 ? MODAL_RIDE_ALL
                                         : MODAL_RIDE_SEAT_PCT | MODAL_RIDE_TYRE;
            pair w;
            pair_create(&w, &o);
            for (size_t c = 0; c < sizeof cars / sizeof cars[0]; c++) {
                char car[160];
                snprintf(car, sizeof car, "car %zu (%s), road case %d, weighting %d, ride %u", c,
                         cars[c][0] ? cars[c][0] : "paper", rc, o.comfort.weighting,
                         o.ride_figures);
                modal_params *p = params_with(cars[c]);
                modal_sweep_result rf, re;
                int fast = evaluate_both(p, &o, &w, &rf, &re);
                if (!fast)
                    fail_msg("%s took the exact path", car);
                same_row(&rf, &re, car);
                same_ride(&rf, &re, car);
                assert_false(rf.aw_unresolved);
                assert_true(rf.aw_seat[0] > 0.0);
                if (o.ride_figures == MODAL_RIDE_ALL)
                    assert_true(rf.suspension_rms_max > 0.0 && rf.travel_rms_max > 0.0);
                modal_params_destroy(p);
            }
            size_t nf, ne;
            modal_sweep_ws_counts(w.exact, &nf, &ne);
            assert_int_equal(nf, 0); /* the switched-off workspace never takes it */
            pair_destroy(&w);
        }
}

/* Random cars: every stiffness, damping and mass of the design varied
 * over a factor of ~4, light to heavy damping, a speed each; the rows of
 * the two paths are equal, whichever path the fast workspace takes. */
static void test_random_cars_equal(void **state)
{
    (void)state;
    static const struct { const char *key; double lo, hi; } keys[] = {
        {"seat.stiffness", 5000, 40000},      {"seat.damping", 20, 2000},
        {"suspension.stiffness", 15000, 60000}, {"suspension.damping", 200, 5000},
        {"wheel.tyre_stiffness", 150000, 500000}, {"wheel.tyre_damping", 0, 500},
        {"seat.mass", 20, 120},               {"occupant.cushion_stiffness", 8000, 40000},
        {"occupant.cushion_damping", 50, 1500}, {"vehicle.speed", 3, 50},
    };
    unsigned long long s = 12345;
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.ride_figures = MODAL_RIDE_ALL;
    pair w;
    pair_create(&w, &o);
    size_t nfast = 0;
    for (int car = 0; car < 150; car++) {
        modal_params *p = modal_params_create();
        modal_error err;
        for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            double u = (double)(s >> 11) / 9007199254740992.0;
            double v = keys[k].lo + u * (keys[k].hi - keys[k].lo);
            assert_int_equal(modal_params_set(p, keys[k].key, v, &err), MODAL_OK);
        }
        if (car % 5 == 0) /* one seat of its own: no mirror split */
            assert_int_equal(modal_params_assign(p, "seat.3.damping=90", &err), MODAL_OK);
        char name[32];
        snprintf(name, sizeof name, "random car %d", car);
        modal_sweep_result rf, re;
        nfast += (size_t)evaluate_both(p, &o, &w, &rf, &re);
        same_row(&rf, &re, name);
        same_ride(&rf, &re, name);
        modal_params_destroy(p);
    }
    assert_true(nfast >= 140); /* the design cars are damped well enough */
    pair_destroy(&w);
}

/* ---- the exact path decides what the fast one cannot --------------------- */

/* Without tyre damping the wheel hop's damping ratio is proportional to the
 * suspension damper (5e-5 at 0.5 N s/m): across the resolution limit of the
 * default grid (~50 N s/m) the fast workspace marks the same options
 * unresolved, those by the exact path, and takes the fast path well above. */
static void test_light_damping_same_refusals(void **state)
{
    (void)state;
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    pair w;
    pair_create(&w, &o);
    int unresolved = 0, resolved = 0;
    for (double c = 0.0; c <= 120.0; c += (c < 40.0 || c >= 60.0) ? 10.0 : 0.5) {
        char set[64], car[64];
        snprintf(set, sizeof set, "suspension.damping=%g", c);
        const char *sets[] = {"wheel.tyre_damping=0", set, NULL};
        modal_params *p = params_with(sets);
        modal_sweep_result rf, re;
        int fast = evaluate_both(p, &o, &w, &rf, &re);
        snprintf(car, sizeof car, "suspension damping %g", c);
        same_row(&rf, &re, car);
        if (re.aw_unresolved) {
            unresolved++;
            assert_false(fast); /* refused by the exact path's own check */
            assert_true(isnan(rf.aw_head[0]) && isfinite(rf.f_bounce_hz));
        } else
            resolved++;
        if (c >= 80.0)
            assert_true(fast);
        modal_params_destroy(p);
    }
    assert_true(unresolved >= 10 && resolved >= 10);
    /* a finer grid resolves them all */
    o.comfort.points = 100001;
    pair_destroy(&w);
    pair_create(&w, &o);
    const char *sets[] = {"wheel.tyre_damping=0", "suspension.damping=5", NULL};
    modal_params *p = params_with(sets);
    modal_sweep_result rf, re;
    assert_true(evaluate_both(p, &o, &w, &rf, &re));
    same_row(&rf, &re, "suspension damping 5 on 100001 points");
    assert_false(rf.aw_unresolved);
    modal_params_destroy(p);
    pair_destroy(&w);
}

/* An undamped wheel hop (no suspension or tyre damper) and a stiffness
 * matrix too ill-conditioned for the response: unresolved by both, through
 * the exact path.  (Such a spring also gives the fast path a damping ratio
 * below the limit, and a sweep refuses the stiffer ones before any work as
 * free bodies; the fast path's own conditioning check is the same call as
 * the exact path's, kept so that it never depends on that.) */
static void test_undamped_and_ill_conditioned(void **state)
{
    (void)state;
    static const char *const cars[][3] = {
        {"suspension.damping=0", "wheel.tyre_damping=0", NULL},
        {"suspension.stiffness=3e20", NULL},
    };
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    pair w;
    pair_create(&w, &o);
    for (size_t c = 0; c < sizeof cars / sizeof cars[0]; c++) {
        modal_params *p = params_with(cars[c]);
        modal_sweep_result rf, re;
        assert_false(evaluate_both(p, &o, &w, &rf, &re));
        same_row(&rf, &re, cars[c][0]);
        assert_true(re.aw_unresolved);
        modal_params_destroy(p);
    }
    pair_destroy(&w);
}

/* Cubic springs take the exact path; ride figures do not. */
static void test_exact_path_cases(void **state)
{
    (void)state;
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    pair w;
    pair_create(&w, &o);
    const char *cubic[] = {"suspension.stiffness_cubic=2e6", NULL};
    modal_params *p = params_with(cubic);
    modal_sweep_result rf, re;
    assert_false(evaluate_both(p, &o, &w, &rf, &re));
    same_row(&rf, &re, "cubic suspension");
    modal_params_destroy(p);
    pair_destroy(&w);

    o.ride_figures = MODAL_RIDE_ALL;
    pair_create(&w, &o);
    p = params_with(cubic);
    assert_false(evaluate_both(p, &o, &w, &rf, &re));
    same_row(&rf, &re, "cubic suspension, ride figures");
    assert_true(isfinite(rf.av_max) && rf.av_max == re.av_max);
    modal_params_destroy(p);
    p = modal_params_create();
    assert_true(evaluate_both(p, &o, &w, &rf, &re));
    same_ride(&rf, &re, "ride figures");
    modal_params_destroy(p);
    pair_destroy(&w);
}

/* The step run's peak does not depend on the path. */
static void test_step_with_fast_path(void **state)
{
    (void)state;
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.with_step = 1;
    o.sim.duration = 1.0;
    pair w;
    pair_create(&w, &o);
    modal_params *p = modal_params_create();
    modal_sweep_result rf, re;
    assert_true(evaluate_both(p, &o, &w, &rf, &re));
    same_row(&rf, &re, "paper car with the step run");
    assert_true(rf.head_acc_peak > 1.0);
    modal_params_destroy(p);
    pair_destroy(&w);
}

int main(void)
{
    openblas_set_num_threads(1);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_named_cars_equal),
        cmocka_unit_test(test_random_cars_equal),
        cmocka_unit_test(test_light_damping_same_refusals),
        cmocka_unit_test(test_undamped_and_ill_conditioned),
        cmocka_unit_test(test_exact_path_cases),
        cmocka_unit_test(test_step_with_fast_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

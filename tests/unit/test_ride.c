/* test_ride.c - the ride figures (modal/ride.h): against modal_comfort and
 * hand integrals by the direct solve, SEAT % of a rigid seat mount, the
 * total value without its rotational and floor terms, the time-domain We
 * a_w of pitch and roll against the spectral one on a random road, A(8) and
 * the caution zone at the Annex B bounds, MSDV, subsets of figures, empty
 * seats, bad options. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/outputs.h"
#include "modal/ride.h"
#include "modal/road.h"
#include "modal/sim.h"
#include "modal/tdcomfort.h"
#include "test_util.h"

#define GD_C 256e-6

static void ride(const modal_model *m, const modal_modes *md, const modal_ride_opts *o,
                 double speed, modal_ride_result *r)
{
    modal_error err;
    modal_ride_ws *ws = modal_ride_ws_create(m->n, o);
    assert_non_null(ws);
    if (modal_ride_evaluate(m, md, GD_C, 2.0, speed, r, ws, &err) != MODAL_OK)
        fail_msg("ride: %s", err.msg);
    modal_ride_ws_destroy(ws);
}

/* sqrt(int_fmin^fmax wt(f) |H_y|^2 G df) by the direct solve and the
 * trapezoidal rule on n log-spaced points (an independent quadrature). */
static double hand_rms(const modal_model *m, const modal_output *y, int road_case, double fmin,
                       double fmax, size_t n, int weighting, int accel, double speed)
{
    double *f = malloc(n * sizeof *f);
    size_t ni = modal_frf_ninputs(road_case), nf;
    double complex *H = malloc(n * ni * sizeof *H);
    modal_error err;
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, fmin, fmax, n, f, n, &nf, &err), MODAL_OK);
    modal_frf_ws *ws = modal_frf_ws_create(m->n, 1);
    double tau[MODAL_NROAD];
    modal_model_road_delays(m, speed, tau, NULL);
    modal_frf_spec spec = {NULL, 1, road_case, accel ? MODAL_ACC : MODAL_DISP, tau, y};
    assert_int_equal(modal_frf_direct(m, &spec, f, nf, H, ws, &err), MODAL_OK);
    double s = 0.0, prev = 0.0;
    for (size_t k = 0; k < nf; k++) {
        double h2 = 0.0;
        for (size_t t = 0; t < ni; t++)
            h2 += creal(H[k * ni + t]) * creal(H[k * ni + t]) +
                  cimag(H[k * ni + t]) * cimag(H[k * ni + t]);
        double w = weighting < 0 ? 1.0 : cabs(modal_weighting_eval(weighting, f[k]));
        double g = w * w * h2 * modal_iso8608_temporal(GD_C, 2.0, speed, f[k]);
        if (k > 0)
            s += 0.5 * (g + prev) * (f[k] - f[k - 1]);
        prev = g;
    }
    modal_frf_ws_destroy(ws);
    free(H);
    free(f);
    return sqrt(s);
}

static modal_output named(const modal_model *m, int family, int inst)
{
    modal_output y;
    modal_error err;
    if (modal_output_named(m, family, inst, &y, &err) != MODAL_OK)
        fail_msg("%s", err.msg);
    return y;
}

/* seat and head a_w are modal_comfort's; travel, suspension, tyre load and
 * MSDV match hand integrals; the ratio is rms over the static load. */
static void test_against_comfort_and_hand(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_result r;
    ride(m, md, &o, 20.0, &r);
    modal_comfort_opts co;
    modal_comfort_opts_default(&co);
    modal_comfort_ws *cw = modal_comfort_ws_create(m->n, 2, &co);
    int loc[2] = {modal_model_output_index(m, "seat2"), modal_model_output_index(m, "head2")};
    modal_comfort_result cr[2];
    modal_error err;
    assert_int_equal(modal_comfort_evaluate(m, md, loc, 2, GD_C, 2.0, 20.0, cr, cw, &err),
                     MODAL_OK);
    assert_rel(r.seat[1].aw_seat, cr[0].aw, 1e-10);
    assert_rel(r.seat[1].aw_head, cr[1].aw, 1e-10);
    modal_comfort_ws_destroy(cw);
    /* hand integrals: 20001 points of the trapezoidal rule in f */
    modal_output y = named(m, MODAL_OUT_SEAT_TRAVEL, 1);
    assert_rel(r.seat[0].travel_rms, hand_rms(m, &y, MODAL_ROAD_SAME, 0.5, 80.0, 20001, -1, 0, 20.0),
               1e-5);
    y = named(m, MODAL_OUT_SUSPENSION, 3);
    assert_rel(r.wheel[2].suspension_rms,
               hand_rms(m, &y, MODAL_ROAD_SAME, 0.5, 80.0, 20001, -1, 0, 20.0), 1e-5);
    y = named(m, MODAL_OUT_TYRE_FORCE, 4);
    assert_rel(r.wheel[3].tyre_load_rms,
               hand_rms(m, &y, MODAL_ROAD_SAME, 0.5, 80.0, 20001, -1, 0, 20.0), 1e-5);
    y = named(m, MODAL_OUT_FLOOR, 2);
    assert_rel(r.seat[1].aw_floor,
               hand_rms(m, &y, MODAL_ROAD_SAME, 0.5, 80.0, 20001, MODAL_WK, 1, 20.0), 1e-5);
    /* MSDV: a_w(Wf) over 0.1-0.5 Hz, times sqrt(T) */
    y = named(m, MODAL_OUT_SEAT, 1);
    double awf = hand_rms(m, &y, MODAL_ROAD_SAME, 0.1, 0.5, 4001, MODAL_WF, 1, 20.0);
    assert_rel(r.seat[0].msdv, awf * sqrt(28800.0), 1e-5);
    for (int w = 0; w < MODAL_NWHEELS; w++) {
        assert_rel(r.wheel[w].tyre_load, modal_model_tyre_load(m, w + 1), 0.0);
        assert_rel(r.wheel[w].tyre_load_ratio, r.wheel[w].tyre_load_rms / r.wheel[w].tyre_load,
                   0.0);
    }
    /* static sags as modal static gives them: the elements' compression */
    const modal_element *e = modal_model_element(m, "seat3");
    assert_rel(r.seat[2].sag, e->delta_static, 0.0);
    assert_true(r.wheel[0].suspension_sag > 0.0);
    /* the symmetric car on one profile: no roll, seat 1 = seat 4 */
    assert_true(r.seat[0].aw_rx < 1e-9 * r.seat[0].aw_ry);
    assert_rel(r.seat[0].aw_seat, r.seat[3].aw_seat, 1e-9);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* SEAT % of seat 1 with a mount of stiffness k (N/m). */
static double seat_pct_at(const char *k, double *mass, double *gravity)
{
    char set[64];
    snprintf(set, sizeof set, "seat.stiffness=%s", k);
    const char *const sets[] = {set, NULL};
    modal_model *m = test_model(sets);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_result r;
    ride(m, md, &o, 20.0, &r);
    *mass = 0.0;
    for (size_t i = 0; i < m->n; i++)
        if (m->dofs[i].instance == 1 && m->dofs[i].group >= MODAL_G_SEAT)
            *mass += m->dofs[i].mass;
    *gravity = m->gravity;
    /* the statics of so stiff a mount converge (its deflection is a
     * difference of displacements: their rounding times k) and it sags by
     * its load over k */
    const modal_element *e = modal_model_element(m, "seat1");
    assert_rel(e->delta_static, *mass * m->gravity / atof(k), 1e-3);
    for (int a = 1; a < MODAL_NSEATS; a++)
        assert_rel(r.seat[a].seat_pct, r.seat[a].aw_seat / r.seat[a].aw_floor * 100.0, 1e-15);
    double pct = r.seat[0].seat_pct;
    modal_modes_destroy(md);
    modal_model_destroy(m);
    return pct;
}

/* A rigid seat mount: the seat moves with the floor, SEAT % = 100.  A
 * mount of stiffness k moves the seat from the floor by about w^2 m_a / k,
 * m_a the apparent mass on the mount (at most a few times the seat and
 * occupant mass): below its value at the top of the band, 80 Hz with 3
 * (seat + occupant) mass, the bound (1.3 % for 1e10 N/m; observed 3e-3 %).
 * The deviation falls as 1/k, so the limit k -> infinity from 1e9 and 1e10
 * N/m, (10 S(1e10) - S(1e9)) / 9, is 100 to the rounding of the integrals.
 * (Stiffer mounts leave the model's range: at 1e12 N/m the stiffness spans
 * 1e9 and the statics call it a free body.) */
static void test_rigid_mount_seat_pct(void **st)
{
    (void)st;
    double mass, g;
    double s9 = seat_pct_at("1e9", &mass, &g), s10 = seat_pct_at("1e10", &mass, &g);
    double w = 2.0 * M_PI * 80.0, bound = w * w * 3.0 * mass / 1e10;
    assert_true(bound < 0.02);
    if (!(fabs(s10 - 100.0) <= 100.0 * bound))
        fail_msg("SEAT %% %.6f at 1e10 N/m, want 100 within %.3g %%", s10, 100.0 * bound);
    double limit = (10.0 * s10 - s9) / 9.0;
    print_message("rigid mount: SEAT %% %.7f (1e9 N/m), %.7f (1e10), limit %.9f\n", s9, s10,
                  limit);
    assert_close(limit, 100.0, 1e-4);
}

/* av_total = aw_seat with the rotational and floor factors removed (rolling
 * on independent tracks, so that roll and pitch are not zero), and each
 * factor adds its own term. */
static void test_total_value(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    o.road_case = MODAL_ROAD_INDEPENDENT;
    modal_ride_result r;
    ride(m, md, &o, 20.0, &r);
    const modal_ride_seat *s = &r.seat[1];
    assert_true(s->aw_rx > 0.01 && s->aw_ry > 0.01);
    double want = sqrt(s->aw_seat * s->aw_seat + 0.63 * 0.63 * s->aw_rx * s->aw_rx +
                       0.4 * 0.4 * s->aw_ry * s->aw_ry + 0.4 * 0.4 * s->aw_floor * s->aw_floor);
    assert_rel(s->av_total, want, 1e-14);
    o.k_rx = o.k_ry = o.k_feet = 0.0;
    ride(m, md, &o, 20.0, &r);
    for (int a = 0; a < MODAL_NSEATS; a++)
        assert_close(r.seat[a].av_total, r.seat[a].aw_seat, 0.0);
    o.k_ry = 0.4;
    ride(m, md, &o, 20.0, &r);
    assert_rel(r.seat[1].av_total, hypot(r.seat[1].aw_seat, 0.4 * r.seat[1].aw_ry), 1e-14);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* ---- time domain: We on pitch and roll against the spectral a_w ---------- */

/* Weighted r.m.s. of a channel after a start-up of `skip` samples. */
typedef struct wrec {
    modal_tdfilter *f[2];
    double s2[2];
    size_t n, skip;
} wrec;

static int wrec_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                       const double *a, size_t nout)
{
    (void)t;
    (void)x;
    (void)v;
    wrec *w = ctx;
    for (size_t i = 0; i < nout; i++) {
        double y = modal_tdfilter_step(w->f[i], a[i]);
        if (k >= w->skip)
            w->s2[i] += y * y;
    }
    w->n += k >= w->skip;
    return 0;
}

/* A 12 km ISO 8608 class C road on independent tracks at 20 m/s: the
 * spectral integral over the road's band (nmin v .. nmax v) against the
 * time-domain We-filtered r.m.s. of the simulated pitch and roll.  One
 * realization of 600 s: the mean square of a process of bandwidth B
 * scatters by ~1/sqrt(B T) (a few % here), the filter design by < 1 %:
 * 5 %, as the Welch check of test_sim.c. */
static void test_time_domain_rotations(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    double v = 20.0, T = 600.0, nmin = 0.011, nmax = 2.83;
    modal_error err;
    double fs = modal_tdfilter_min_rate(MODAL_WE, 400.0);
    assert_true(fs >= 400.0);
    modal_road *road = modal_road_create_iso8608(GD_C, 2.0, nmin, nmax, v * T + 10.0,
                                                 0.125 / nmax, 11, 1, &err);
    assert_non_null(road);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.dt = 1.0 / fs;
    so.duration = T;
    so.speed = v;
    modal_sim *s = modal_sim_create(m, &so, &err);
    assert_non_null(s);
    int out[2] = {modal_model_dof_index(m, "pitch"), modal_model_dof_index(m, "roll")};
    assert_int_equal(modal_sim_set_outputs(s, out, 2, &err), MODAL_OK);
    wrec w = {{modal_tdfilter_create(MODAL_WE, fs, &err), modal_tdfilter_create(MODAL_WE, fs,
                                                                                  &err)},
              {0.0, 0.0}, 0, (size_t)(10.0 * fs)};
    assert_non_null(w.f[0]);
    assert_int_equal(modal_sim_run(s, road, wrec_sample, &w, NULL, 0, &err), MODAL_OK);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    o.road_case = MODAL_ROAD_INDEPENDENT;
    o.fmin = nmin * v;
    o.fmax = nmax * v;
    o.points = 2049;
    o.figures = MODAL_RIDE_ROTATION;
    modal_ride_result r;
    ride(m, md, &o, v, &r);
    double td[2] = {sqrt(w.s2[0] / (double)w.n), sqrt(w.s2[1] / (double)w.n)};
    double fd[2] = {r.seat[0].aw_ry, r.seat[0].aw_rx};
    print_message("We a_w pitch: time %.5g, spectral %.5g rad/s^2; roll: %.5g, %.5g\n", td[0],
                  fd[0], td[1], fd[1]);
    for (int i = 0; i < 2; i++)
        if (!(fabs(td[i] / fd[i] - 1.0) < 0.05))
            fail_msg("%s: time-domain a_w %.5g against spectral %.5g rad/s^2", i ? "roll" : "pitch",
                     td[i], fd[i]);
    modal_tdfilter_destroy(w.f[0]);
    modal_tdfilter_destroy(w.f[1]);
    modal_sim_destroy(s);
    modal_road_destroy(road);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* ---- the formulas ------------------------------------------------------------- */

static void test_a8_and_zone(void **st)
{
    (void)st;
    assert_close(modal_ride_a8(0.6, 28800.0), 0.6, 0.0);
    assert_close(modal_ride_a8(0.6, 7200.0), 0.3, 1e-16);
    assert_close(modal_ride_a8(0.6, 4.0 * 28800.0), 1.2, 1e-15);
    /* exactly at, just below, just above each bound */
    assert_int_equal(modal_ride_hgcz(MODAL_HGCZ_LO), 1);
    assert_int_equal(modal_ride_hgcz(nextafter(MODAL_HGCZ_LO, 0.0)), 0);
    assert_int_equal(modal_ride_hgcz(nextafter(MODAL_HGCZ_LO, 1.0)), 1);
    assert_int_equal(modal_ride_hgcz(MODAL_HGCZ_HI), 1);
    assert_int_equal(modal_ride_hgcz(nextafter(MODAL_HGCZ_HI, 0.0)), 1);
    assert_int_equal(modal_ride_hgcz(nextafter(MODAL_HGCZ_HI, 2.0)), 2);
    assert_int_equal(modal_ride_hgcz(0.0), 0);
    assert_int_equal(modal_ride_hgcz(-1.0), -1);
    assert_int_equal(modal_ride_hgcz(NAN), -1);
    assert_string_equal(modal_ride_hgcz_name(1), "in the caution zone");
    assert_null(modal_ride_hgcz_name(3));
    /* a bound reached through the exposure: aw 0.86 for 8 h is in, for 8 h
     * and a little more it is above (Eq. B.1: a_w T^1/2) */
    assert_int_equal(modal_ride_hgcz(modal_ride_a8(MODAL_HGCZ_HI, 28800.0)), 1);
    assert_int_equal(modal_ride_hgcz(modal_ride_a8(MODAL_HGCZ_HI, 28801.0)), 2);
    assert_rel(modal_ride_vdv_est(0.5, 28800.0), 1.4 * 0.5 * pow(28800.0, 0.25), 1e-15);
    assert_rel(modal_ride_msdv(0.03, 3600.0), 1.8, 1e-15);
}

/* The exposure acts on A(8), VDV and MSDV only, as the formulas say. */
static void test_exposure(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_result a, b;
    ride(m, md, &o, 20.0, &a);
    o.exposure_s = 5400.0;
    ride(m, md, &o, 20.0, &b);
    assert_close(b.seat[1].aw_seat, a.seat[1].aw_seat, 0.0);
    assert_rel(b.seat[1].a8, a.seat[1].aw_seat * sqrt(5400.0 / 28800.0), 1e-15);
    assert_rel(b.seat[1].vdv_est, a.seat[1].vdv_est * pow(5400.0 / 28800.0, 0.25), 1e-14);
    assert_rel(b.seat[1].msdv, a.seat[1].msdv * sqrt(5400.0 / 28800.0), 1e-14);
    assert_int_equal(b.seat[1].hgcz, modal_ride_hgcz(b.seat[1].a8));
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* Only the figures asked for; the others are NaN, and what is computed
 * agrees with the full call (other frequencies may fall back to the direct
 * solve with another set of rows: within the 1e-6 the response holds). */
static void test_subsets_and_empty_seat(void **st)
{
    (void)st;
    static const char *const sets[] = {"seat.2.occupied=false", NULL};
    modal_model *m = test_model(sets);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_result all, sub;
    ride(m, md, &o, 25.0, &all);
    o.figures = MODAL_RIDE_TRAVEL | MODAL_RIDE_TYRE;
    ride(m, md, &o, 25.0, &sub);
    assert_rel(sub.seat[0].travel_rms, all.seat[0].travel_rms, 1e-6);
    assert_rel(sub.wheel[1].tyre_load_ratio, all.wheel[1].tyre_load_ratio, 1e-6);
    assert_true(isnan(sub.seat[0].aw_seat) && isnan(sub.seat[0].msdv));
    assert_true(isnan(sub.wheel[0].suspension_rms));
    assert_int_equal(sub.seat[0].hgcz, -1);
    /* the empty seat: no figure at all */
    assert_int_equal(all.seat[1].occupied, 0);
    assert_true(isnan(all.seat[1].aw_seat) && isnan(all.seat[1].travel_rms) &&
                isnan(all.seat[1].sag));
    assert_int_equal(all.seat[1].hgcz, -1);
    assert_true(all.seat[2].occupied && all.seat[2].aw_seat > 0.0);
    /* the empty seat makes the car asymmetric: roll on one profile */
    assert_true(all.seat[0].aw_rx > 1e-6);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* The statics alone: the same sags and static loads as a full call, every
 * response figure NaN. */
static void test_statics_alone(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_result all, sub;
    ride(m, md, &o, 20.0, &all);
    o.figures = MODAL_RIDE_STATIC;
    ride(m, md, &o, 20.0, &sub);
    for (int a = 0; a < MODAL_NSEATS; a++) {
        assert_true(sub.seat[a].sag > 0.0 && sub.seat[a].sag == all.seat[a].sag);
        assert_true(isnan(sub.seat[a].aw_seat) && isnan(sub.seat[a].travel_rms));
    }
    for (int w = 0; w < MODAL_NWHEELS; w++) {
        assert_true(sub.wheel[w].suspension_sag > 0.0 &&
                    sub.wheel[w].suspension_sag == all.wheel[w].suspension_sag);
        assert_true(sub.wheel[w].tyre_load == all.wheel[w].tyre_load);
        assert_true(isnan(sub.wheel[w].suspension_rms) && isnan(sub.wheel[w].tyre_load_ratio));
    }
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

static void test_bad_options(void **st)
{
    (void)st;
    modal_ride_opts o;
    modal_error err;
    modal_ride_opts_default(&o);
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_OK);
    o.exposure_s = 0.0;
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "exposure 0 s"));
    assert_null(modal_ride_ws_create(39, &o));
    modal_ride_opts_default(&o);
    o.points = 1024;
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "points 1024"));
    modal_ride_opts_default(&o);
    o.fmin = 90.0;
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_EINPUT);
    modal_ride_opts_default(&o);
    o.k_rx = -1.0;
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_EINPUT);
    modal_ride_opts_default(&o);
    o.figures = 0;
    assert_int_equal(modal_ride_opts_check(&o, &err), MODAL_EINPUT);
    modal_ride_opts_default(&o);
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_ride_ws *ws = modal_ride_ws_create(m->n, &o);
    modal_ride_result r;
    assert_int_equal(modal_ride_evaluate(m, md, 0.0, 2.0, 20.0, &r, ws, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "Gd(n0)"));
    assert_int_equal(modal_ride_evaluate(m, md, GD_C, 2.0, -1.0, &r, ws, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "speed"));
    modal_ride_ws_destroy(ws);
    ws = modal_ride_ws_create(10, &o); /* room for fewer DOFs */
    assert_int_equal(modal_ride_evaluate(m, md, GD_C, 2.0, 20.0, &r, ws, &err), MODAL_EINPUT);
    modal_ride_ws_destroy(ws);
    modal_ride_ws_destroy(NULL);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_comfort_and_hand),
        cmocka_unit_test(test_rigid_mount_seat_pct),
        cmocka_unit_test(test_total_value),
        cmocka_unit_test(test_time_domain_rotations),
        cmocka_unit_test(test_a8_and_zone),
        cmocka_unit_test(test_exposure),
        cmocka_unit_test(test_subsets_and_empty_seat),
        cmocka_unit_test(test_statics_alone),
        cmocka_unit_test(test_bad_options),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

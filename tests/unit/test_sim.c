/* test_sim.c - time-domain integration: analytic 1-DOF step response, the
 * paper's step run (final values, roll, step-size independence), propagator
 * agreement, and the cross-domain check against the frequency response. */
#include <complex.h>
#include <fftw3.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "modal/frf.h"
#include "modal/iso8608.h"
#include "modal/road.h"
#include "modal/sim.h"

/* ---- recording callback -------------------------------------------------- */

typedef struct rec {
    size_t cap, n, nout;
    double *t, *x, *v, *a; /* n x nout, row-major */
} rec;

static int rec_fn(void *ctx, size_t k, double t, const double *x, const double *v,
                  const double *a, size_t nout)
{
    rec *r = ctx;
    assert_int_equal(k, r->n);
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 1024;
        r->t = realloc(r->t, r->cap * sizeof(double));
        r->x = realloc(r->x, r->cap * nout * sizeof(double));
        r->v = realloc(r->v, r->cap * nout * sizeof(double));
        r->a = realloc(r->a, r->cap * nout * sizeof(double));
    }
    r->nout = nout;
    r->t[r->n] = t;
    memcpy(r->x + r->n * nout, x, nout * sizeof(double));
    memcpy(r->v + r->n * nout, v, nout * sizeof(double));
    memcpy(r->a + r->n * nout, a, nout * sizeof(double));
    r->n++;
    return 0;
}

static void rec_free(rec *r)
{
    free(r->t); free(r->x); free(r->v); free(r->a);
    memset(r, 0, sizeof *r);
}

static void run_rec(const modal_model *m, const modal_sim_opts *o, const modal_road *road,
                    const int *dof, size_t nout, rec *r)
{
    modal_error err;
    modal_error_clear(&err);
    modal_sim *s = modal_sim_create(m, o, &err);
    if (!s)
        fail_msg("sim: %s", err.msg);
    if (dof)
        assert_int_equal(modal_sim_set_outputs(s, dof, nout, &err), MODAL_OK);
    memset(r, 0, sizeof *r);
    assert_int_equal(modal_sim_run(s, road, rec_fn, r, NULL, 0, &err), MODAL_OK);
    assert_int_equal(r->n, modal_sim_nsamples(s));
    modal_sim_destroy(s);
}

/* ---- a hand-built 1-DOF model: m x'' + c x' + k x = k u + c u' ---------- */

typedef struct one_dof {
    modal_model m;
    modal_dof dof;
    double M, C, K, Kt[MODAL_NROAD], Ct[MODAL_NROAD];
} one_dof;

static void one_dof_init(one_dof *o, double mass, double c, double k)
{
    memset(o, 0, sizeof *o);
    snprintf(o->dof.name, sizeof o->dof.name, "x");
    o->dof.mass = mass;
    o->M = mass; o->C = c; o->K = k;
    o->Kt[0] = k; o->Ct[0] = c;   /* only tyre 1 (a front tyre) drives it */
    o->m.n = 1;
    o->m.dofs = &o->dof;
    o->m.M = &o->M; o->m.C = &o->C; o->m.K = &o->K;
    o->m.Kt = o->Kt; o->m.Ct = o->Ct;
    o->m.speed = 20.0;
}

/* Closed form after a step h at t0: y = x - h obeys the free equation with
 * y(t0+) = -h and y'(t0+) = c h / m (the damper's impulse). */
static void one_dof_exact(double mass, double c, double k, double h, double t, double out[3])
{
    if (t < 0.0) {
        out[0] = out[1] = out[2] = 0.0;
        return;
    }
    double sg = c / (2.0 * mass), wn2 = k / mass, wd = sqrt(wn2 - sg * sg);
    double A = -h, B = (c * h / mass + sg * A) / wd;
    double e = exp(-sg * t), cs = cos(wd * t), sn = sin(wd * t);
    double y = e * (A * cs + B * sn);
    double yd = e * ((-sg * A + wd * B) * cs + (-sg * B - wd * A) * sn);
    out[0] = h + y;
    out[1] = yd;
    out[2] = -(c * yd + k * y) / mass;
}

static void check_one_dof(double t0, int hold, int prop)
{
    double mass = 2.0, c = 3.0, k = 800.0, h = 0.3;
    one_dof o;
    one_dof_init(&o, mass, c, k);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 2.0;
    so.hold = hold;
    so.propagator = prop;
    modal_road *road = modal_road_create_step(h, t0, so.speed);
    rec r;
    run_rec(&o.m, &so, road, NULL, 0, &r);
    /* Scales: h, h wn, h wn^2 (wn = 20 rad/s).  1e-10 relative: the
     * exponential is accurate to ~1e-15 per step and 2000 steps of a
     * contracting map keep the error far below that. */
    double wn = sqrt(k / mass), scale[3] = {h, h * wn, h * wn * wn};
    for (size_t i = 0; i < r.n; i++) {
        double ex[3];
        one_dof_exact(mass, c, k, h, r.t[i] - t0, ex);
        assert_close(r.x[i], ex[0], 1e-10 * scale[0]);
        assert_close(r.v[i], ex[1], 1e-10 * scale[1]);
        assert_close(r.a[i], ex[2], 1e-10 * scale[2]);
    }
    rec_free(&r);
    modal_road_destroy(road);
}

static void test_one_dof_step(void **st)
{
    (void)st;
    check_one_dof(0.0, MODAL_HOLD_FOH, MODAL_PROP_DENSE);
    check_one_dof(0.0, MODAL_HOLD_ZOH, MODAL_PROP_DENSE);
    check_one_dof(0.0, MODAL_HOLD_FOH, MODAL_PROP_MODAL);
}

static void test_one_dof_offgrid_step(void **st)
{
    (void)st;
    /* A step between samples is split there: still exact. */
    check_one_dof(0.0123456789, MODAL_HOLD_FOH, MODAL_PROP_DENSE);
    check_one_dof(0.0123456789, MODAL_HOLD_ZOH, MODAL_PROP_MODAL);
}

static void test_one_dof_ramp(void **st)
{
    (void)st;
    /* FOH is exact for a ramp: the run must match a run at dt/8 with the ramp
     * kinks off-grid (1e-10: exactness, not convergence). */
    one_dof o;
    one_dof_init(&o, 2.0, 3.0, 800.0);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 1.0;
    modal_error err;
    modal_road *road = modal_road_create_shape(MODAL_ROAD_RAMP, 0.2, 0.377, 0.0511, 0, &err);
    assert_non_null(road);
    rec a, b;
    run_rec(&o.m, &so, road, NULL, 0, &a);
    so.dt /= 8;
    run_rec(&o.m, &so, road, NULL, 0, &b);
    for (size_t i = 0; i < a.n; i++) {
        assert_close(a.x[i], b.x[8 * i], 1e-12);
        assert_close(a.v[i], b.v[8 * i], 1e-10);
    }
    rec_free(&a);
    rec_free(&b);
    modal_road_destroy(road);
}

/* ---- nonlinear: a 1-DOF cubic tyre against a fine RK4 reference --------
 * m x'' + c (x' - u') + k d + k3 (3 ds d^2 + d^3) = 0,  d = x - u. */

typedef struct one_nl {
    one_dof o;
    modal_element e;
} one_nl;

static void one_nl_init(one_nl *o, double mass, double c, double k, double k3, double ds)
{
    one_dof_init(&o->o, mass, c, k);
    memset(&o->e, 0, sizeof o->e);
    o->e.nterm = 1;
    o->e.dof[0] = 0;
    o->e.coef[0] = 1.0;
    o->e.road = 0;
    o->e.k = k;
    o->e.k_cubic = k3;
    o->e.k_eq = k; /* here k is already the tangent stiffness at ds */
    o->e.delta_static = ds;
    o->o.m.nelem = 1;
    o->o.m.elems = &o->e;
    o->o.m.nonlinear = 1;
}

/* y = x - h after the step: y(0) = -h, y'(0) = c h / m; RK4 at dt 2e-5 (its
 * error ~ (dt w)^4 ~ 1e-13 relative) as the reference. */
static void rk4_ref(double mass, double c, double k, double k3, double ds, double h, double T,
                    double dt, double *x_at, size_t nout, double out_dt)
{
    double y = -h, v = c * h / mass;
    size_t steps = (size_t)llround(T / dt), per = (size_t)llround(out_dt / dt);
#define ACC(Y, V) (-(c * (V) + k * (Y) + k3 * (Y) * (Y) * (3.0 * ds + (Y))) / mass)
    for (size_t i = 0; i <= steps; i++) {
        if (i % per == 0 && i / per < nout)
            x_at[i / per] = y + h;
        double k1y = v, k1v = ACC(y, v);
        double k2y = v + 0.5 * dt * k1v, k2v = ACC(y + 0.5 * dt * k1y, v + 0.5 * dt * k1v);
        double k3y = v + 0.5 * dt * k2v, k3v = ACC(y + 0.5 * dt * k2y, v + 0.5 * dt * k2v);
        double k4y = v + dt * k3v, k4v = ACC(y + dt * k3y, v + dt * k3v);
        y += dt / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
        v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
#undef ACC
}

static void test_nonlinear_one_dof(void **st)
{
    (void)st;
    double mass = 2.0, c = 3.0, k = 800.0, k3 = 4e5, ds = 0.01, h = 0.05;
    one_nl o;
    one_nl_init(&o, mass, c, k, k3, ds);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 1.0;
    so.dt = 1e-2;
    so.nonlinear = 1;
    so.rtol = 1e-9;
    modal_road *road = modal_road_create_step(h, 0.0, so.speed);
    rec r;
    run_rec(&o.o.m, &so, road, NULL, 0, &r);
    double ref[101];
    rk4_ref(mass, c, k, k3, ds, h, 1.0, 2e-5, ref, 101, 1e-2);
    /* the cubic term is strong: k3 d^2 / k = 2.5 at d = h, so the
     * linearized run is far off; the adaptive run must follow the reference
     * to ~rtol times the number of steps: 1e-6 h. */
    double maxd = 0.0;
    for (size_t i = 0; i < r.n; i++)
        maxd = fmax(maxd, fabs(r.x[i] - ref[i]));
    if (getenv("SIM_DEBUG"))
        fprintf(stderr, "nl maxd %.3g\n", maxd);
    if (maxd > 1e-6 * h)
        fail_msg("nonlinear 1-DOF differs from RK4 by %.3g", maxd);
    /* and the report says how far the linearized run is */
    modal_error err;
    modal_sim *s = modal_sim_create(&o.o.m, &so, &err);
    assert_int_equal(modal_sim_run(s, road, NULL, NULL, NULL, 0, &err), MODAL_OK);
    modal_sim_nl_report rep;
    assert_int_equal(modal_sim_nl_report_get(s, &rep), MODAL_OK);
    assert_true(rep.max_diff[0] > 0.1 * h);
    if (getenv("SIM_DEBUG"))
        fprintf(stderr, "nl steps %zu rejected %zu\n", rep.accepted, rep.rejected);
    assert_true(rep.accepted > 100);
    modal_sim_destroy(s);
    /* without cubic terms the nonlinear path reproduces the linear run */
    o.e.k_cubic = 0.0;
    so.rtol = 1e-8;
    rec a, b;
    run_rec(&o.o.m, &so, road, NULL, 0, &a);
    so.nonlinear = 0;
    run_rec(&o.o.m, &so, road, NULL, 0, &b);
    for (size_t i = 0; i < a.n; i++)
        assert_close(a.x[i], b.x[i], 1e-13);
    rec_free(&a);
    rec_free(&b);
    rec_free(&r);
    modal_road_destroy(road);
}

/* A softening spring driven past its limit (k + 3 k3 d^2 < 0 beyond
 * d = 0.026 m; the step puts it at 0.1 m) diverges in finite time: bad
 * input, never samples of inf or NaN with MODAL_OK. */
static void test_nonlinear_divergence_refused(void **st)
{
    (void)st;
    one_nl o;
    one_nl_init(&o, 2.0, 3.0, 800.0, -4e5, 0.0);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 1.0;
    so.dt = 1e-2;
    so.nonlinear = 1;
    modal_road *road = modal_road_create_step(0.1, 0.0, so.speed);
    modal_error err;
    modal_error_clear(&err);
    modal_sim *s = modal_sim_create(&o.o.m, &so, &err);
    assert_non_null(s);
    assert_int_equal(modal_sim_run(s, road, NULL, NULL, NULL, 0, &err), MODAL_EINPUT);
    if (!strstr(err.msg, "nonlinear response diverges after t="))
        fail_msg("message: %s", err.msg);
    modal_sim_destroy(s);
    modal_road_destroy(road);
}

/* ---- the paper's model ---------------------------------------------------- */

static void paper_step(const modal_model *m, double dt, double T, int prop, int hold, rec *r)
{
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.dt = dt;
    so.duration = T;
    so.speed = m->speed;
    so.propagator = prop;
    so.hold = hold;
    modal_road *road = modal_road_create_step(0.3, 0.0, so.speed);
    run_rec(m, &so, road, NULL, 0, r);
    modal_road_destroy(road);
}

static void test_paper_final_values(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    rec r;
    paper_step(m, 1e-3, 25.0, MODAL_PROP_AUTO, MODAL_HOLD_FOH, &r);
    const double *xf = r.x + (r.n - 1) * m->n;
    int roll = modal_model_dof_index(m, "roll");
    assert_true(roll >= 0);
    /* Slowest decay rate ~0.9 1/s (body bounce, zeta 0.16 at 0.97 Hz): after
     * 25 s transients are below 1e-9 of the step. */
    for (size_t i = 0; i < m->n; i++) {
        double want = m->dofs[i].rotational ? 0.0 : 0.3;
        if (fabs(xf[i] - want) > 1e-8)
            fail_msg("%s final %.12g, want %g", m->dofs[i].name, xf[i], want);
    }
    /* Equal tracks: roll stays zero up to rounding of the (asymmetric
     * roundoff in the) matrix products: 1e-12 rad, 1e-10 rad/s, 1e-8 rad/s^2. */
    for (size_t k = 0; k < r.n; k++) {
        assert_true(fabs(r.x[k * m->n + (size_t)roll]) < 1e-12);
        assert_true(fabs(r.v[k * m->n + (size_t)roll]) < 1e-10);
        assert_true(fabs(r.a[k * m->n + (size_t)roll]) < 1e-8);
    }
    rec_free(&r);
    modal_model_destroy(m);
}

/* max over common samples of |a - b| relative to the peak of b, per quantity */
static void compare_runs(const rec *a, const rec *b, size_t stride, double tol, const char *what)
{
    size_t no = a->nout;
    for (int q = 0; q < 3; q++) {
        const double *va = q == 0 ? a->x : q == 1 ? a->v : a->a;
        const double *vb = q == 0 ? b->x : q == 1 ? b->v : b->a;
        for (size_t o = 0; o < no; o++) {
            double peak = 0.0, d = 0.0, gpeak = 0.0;
            for (size_t k = 0; k < a->n * no; k++) /* all outputs: rounding scale */
                gpeak = fmax(gpeak, fabs(va[k]));
            for (size_t k = 0; k < a->n; k++) {
                peak = fmax(peak, fabs(vb[k * stride * no + o]));
                d = fmax(d, fabs(va[k * no + o] - vb[k * stride * no + o]));
            }
            if (d > tol * fmax(peak, 1e-3 * gpeak))
                fail_msg("%s: quantity %d output %zu differs by %.3g (peak %.3g)", what, q, o, d,
                         peak);
        }
    }
}

static void test_paper_dt_independent(void **st)
{
    (void)st;
    /* 17 m/s puts the rear step at 0.25647 s, between samples of both runs. */
    modal_model *m = test_model((const char *const[]){"vehicle.speed=17", NULL});
    rec a, b;
    paper_step(m, 1e-3, 1.5, MODAL_PROP_DENSE, MODAL_HOLD_FOH, &a);
    paper_step(m, 5e-4, 1.5, MODAL_PROP_DENSE, MODAL_HOLD_FOH, &b);
    compare_runs(&a, &b, 2, 1e-9, "dt vs dt/2 (FOH)");
    rec_free(&a);
    rec_free(&b);
    /* ZOH: a step is piecewise constant, so ZOH is exact too. */
    paper_step(m, 1e-3, 1.5, MODAL_PROP_DENSE, MODAL_HOLD_ZOH, &a);
    paper_step(m, 5e-4, 1.5, MODAL_PROP_DENSE, MODAL_HOLD_ZOH, &b);
    compare_runs(&a, &b, 2, 1e-9, "dt vs dt/2 (ZOH)");
    rec_free(&a);
    rec_free(&b);
    /* the modal propagator (the default) must be just as exact */
    paper_step(m, 1e-3, 1.5, MODAL_PROP_MODAL, MODAL_HOLD_FOH, &a);
    paper_step(m, 5e-4, 1.5, MODAL_PROP_MODAL, MODAL_HOLD_FOH, &b);
    compare_runs(&a, &b, 2, 1e-9, "dt vs dt/2 (FOH, modal)");
    rec_free(&a);
    rec_free(&b);
    modal_model_destroy(m);
}

static void test_propagators_agree(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_error err;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.propagator = MODAL_PROP_MODAL;
    modal_sim *s = modal_sim_create(m, &so, &err);
    assert_non_null(s);
    assert_int_equal(modal_sim_propagator(s), MODAL_PROP_MODAL);
    modal_sim_destroy(s);
    rec a, b;
    paper_step(m, 1e-3, 3.0, MODAL_PROP_MODAL, MODAL_HOLD_FOH, &a);
    paper_step(m, 1e-3, 3.0, MODAL_PROP_DENSE, MODAL_HOLD_FOH, &b);
    /* The modal transform is accepted only when rcond(T) >= 1e-6, so its
     * errors are below ~1e-16/1e-6: 1e-9 of the peak is a safe bound. */
    compare_runs(&a, &b, 1, 1e-9, "modal vs dense");
    rec_free(&a);
    rec_free(&b);
    modal_model_destroy(m);
}

/* A propagator is used only when its steady state under a constant road is
 * the static response (sim_check.c); a light wheel makes the dense one, a
 * lighter one both, inaccurate: refused by name (MODAL_EINPUT), never run. */
static void test_propagator_accuracy_checked(void **st)
{
    (void)st;
    static const struct { const char *mass; int ok[3]; } cases[] = {
        /* ok for AUTO, DENSE, MODAL */
        {"wheel.mass=72", {1, 1, 1}},
        {"wheel.mass=1e-4", {1, 0, 1}},
        {"wheel.mass=1e-6", {0, 0, 0}},
    };
    static const int props[3] = {MODAL_PROP_AUTO, MODAL_PROP_DENSE, MODAL_PROP_MODAL};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        modal_model *m = test_model((const char *const[]){cases[c].mass, NULL});
        for (int p = 0; p < 3; p++) {
            modal_sim_opts so;
            modal_sim_opts_default(&so);
            so.propagator = props[p];
            so.duration = 1.0;
            modal_error err;
            modal_error_clear(&err);
            modal_sim *s = modal_sim_create(m, &so, &err);
            if (cases[c].ok[p]) {
                if (!s)
                    fail_msg("%s, propagator %d: %s", cases[c].mass, props[p], err.msg);
                if (props[p] == MODAL_PROP_AUTO)
                    assert_int_equal(modal_sim_propagator(s), MODAL_PROP_MODAL);
            } else {
                assert_null(s);
                assert_int_equal(err.status, MODAL_EINPUT);
                assert_non_null(strstr(err.msg, "accurate for this model"));
            }
            modal_sim_destroy(s);
        }
        modal_model_destroy(m);
    }
}

static void test_discretize_matches_expm(void **st)
{
    (void)st;
    /* Phi(h) Phi(h) = Phi(2h): the semigroup property of the exponential. */
    modal_model *m = test_model(NULL);
    modal_error err;
    modal_sim *s = modal_sim_create(m, NULL, &err);
    assert_non_null(s);
    size_t ns = modal_sim_nstates(s);
    double *P1 = malloc(ns * ns * sizeof(double)), *P2 = malloc(ns * ns * sizeof(double));
    double *G1 = malloc(ns * MODAL_NROAD * sizeof(double)), *G2 = malloc(ns * MODAL_NROAD * 8);
    assert_int_equal(modal_sim_discretize(s, 0.01, P1, G1, G2), MODAL_OK);
    assert_int_equal(modal_sim_discretize(s, 0.02, P2, G1, G2), MODAL_OK);
    double maxd = 0.0;
    for (size_t i = 0; i < ns; i++)
        for (size_t j = 0; j < ns; j++) {
            double sum = 0.0;
            for (size_t k = 0; k < ns; k++)
                sum += P1[k * ns + i] * P1[j * ns + k];
            maxd = fmax(maxd, fabs(sum - P2[j * ns + i]));
        }
    assert_true(maxd < 1e-11);
    free(P1); free(P2); free(G1); free(G2);
    modal_sim_destroy(s);
    modal_model_destroy(m);
}

static void test_summary_and_errors(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_error err;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.dt = 0.0;
    assert_null(modal_sim_create(m, &so, &err));
    assert_int_equal(err.status, MODAL_EINPUT);
    modal_sim_opts_default(&so);
    so.speed = -1.0;
    assert_null(modal_sim_create(m, &so, &err));
    modal_sim_opts_default(&so);
    so.duration = 5.0;
    modal_sim *s = modal_sim_create(m, &so, &err);
    assert_non_null(s);
    int head = modal_model_output_index(m, "head1");
    assert_true(head >= 0);
    assert_int_equal(modal_sim_set_outputs(s, &head, 1, &err), MODAL_OK);
    modal_road *road = modal_road_create_step(0.3, 0.0, so.speed);
    modal_sim_channel_summary sum;
    assert_int_equal(modal_sim_run(s, road, NULL, NULL, &sum, 1, &err), MODAL_OK);
    /* the summary agrees with a recorded run */
    rec r;
    memset(&r, 0, sizeof r);
    assert_int_equal(modal_sim_run(s, road, rec_fn, &r, NULL, 0, &err), MODAL_OK);
    double peak = 0.0, tpk = 0.0, last = 0.0;
    for (size_t k = 0; k < r.n; k++) {
        if (fabs(r.a[k]) > peak) {
            peak = fabs(r.a[k]);
            tpk = r.t[k];
        }
    }
    for (size_t k = 0; k < r.n; k++)
        if (fabs(r.x[k] - r.x[r.n - 1]) > 0.02 * sum.peak[0])
            last = r.t[k];
    assert_close(sum.peak[2], peak, 0.0);
    assert_close(sum.peak_time[2], tpk, 0.0);
    assert_close(sum.final[0], r.x[r.n - 1], 0.0);
    assert_close(sum.settling_time, last, 0.0);
    assert_true(sum.settling_time > 0.5 && sum.settling_time < 5.0);
    rec_free(&r);
    modal_road_destroy(road);
    modal_sim_destroy(s);
    modal_model_destroy(m);
}

/* Settling times of many channels, from the resume points of the first pass
 * (the spans of each output's last excursion run again on their own), equal
 * the last excursion beyond 2 % of the peak found in the recorded x, for
 * both linear propagators, runs long enough that the points thin out several
 * times, and a lightly damped seat that settles late. */
typedef struct xrec {
    size_t n, no, cap;
    double *x; /* n x no */
} xrec;

static int xrec_fn(void *ctx, size_t k, double t, const double *x, const double *v,
                   const double *a, size_t nout)
{
    (void)t, (void)v, (void)a;
    xrec *r = ctx;
    if (k >= r->cap || nout != r->no)
        return 1;
    memcpy(r->x + k * nout, x, nout * sizeof *x);
    r->n = k + 1;
    return 0;
}

static void check_settling(const char *const *sets, int prop, double duration)
{
    modal_model *m = test_model(sets);
    modal_error err;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = duration;
    so.propagator = prop;
    modal_sim *s = modal_sim_create(m, &so, &err);
    if (!s)
        fail_msg("%s", err.msg);
    static const char *const names[] = {"body_bounce", "pitch", "seat1", "seat2", "seat3",
                                        "seat4", "head1", "head2", "head3", "head4"};
    enum { NO = sizeof names / sizeof names[0] };
    int dof[NO];
    for (size_t i = 0; i < NO; i++)
        dof[i] = modal_model_output_index(m, names[i]);
    assert_int_equal(modal_sim_set_outputs(s, dof, NO, &err), MODAL_OK);
    modal_road *road = modal_road_create_step(0.3, 0.0, so.speed);
    modal_sim_channel_summary sum[NO];
    assert_int_equal(modal_sim_run(s, road, NULL, NULL, sum, 1, &err), MODAL_OK);
    xrec r = {0, NO, modal_sim_nsamples(s), NULL};
    r.x = malloc(r.cap * NO * sizeof *r.x);
    assert_int_equal(modal_sim_run(s, road, xrec_fn, &r, NULL, 0, &err), MODAL_OK);
    assert_int_equal(r.n, r.cap);
    for (size_t i = 0; i < NO; i++) {
        double last = 0.0, f = r.x[(r.n - 1) * NO + i];
        assert_close(sum[i].final[0], f, 0.0);
        for (size_t k = 0; k < r.n; k++)
            if (fabs(r.x[k * NO + i] - f) > 0.02 * sum[i].peak[0])
                last = (double)k * so.dt;
        if (sum[i].settling_time != last)
            fail_msg("%s: settling %.17g s, the recorded run %.17g s (%g s, propagator %d)",
                     names[i], sum[i].settling_time, last, duration, prop);
        assert_true(last > 0.5);
    }
    free(r.x);
    modal_road_destroy(road);
    modal_sim_destroy(s);
    modal_model_destroy(m);
}

static void test_settling_from_resume_points(void **st)
{
    (void)st;
    static const char *const soft[] = {"seat.damping=40", NULL};
    check_settling(NULL, MODAL_PROP_MODAL, 25.0);
    check_settling(NULL, MODAL_PROP_DENSE, 25.0);
    check_settling(NULL, MODAL_PROP_MODAL, 200.0);
    check_settling(soft, MODAL_PROP_MODAL, 60.0);
}

/* ---- cross-domain: random road, Welch PSD vs |H|^2 G -------------------- */

/* Welch PSD (Hann, 50 % overlap, one-sided, density) of x[0..n) at fs. */
static void welch(const double *x, size_t n, size_t seg, double fs, double *psd)
{
    double *buf = fftw_alloc_real(seg), *w = malloc(seg * sizeof(double));
    fftw_complex *X = fftw_alloc_complex(seg / 2 + 1);
    fftw_plan p = fftw_plan_dft_r2c_1d((int)seg, buf, X, FFTW_ESTIMATE);
    assert_non_null(p);
    double wss = 0.0;
    for (size_t i = 0; i < seg; i++) {
        w[i] = 0.5 - 0.5 * cos(2.0 * M_PI * (double)i / (double)seg);
        wss += w[i] * w[i];
    }
    memset(psd, 0, (seg / 2 + 1) * sizeof(double));
    size_t nseg = 0;
    for (size_t s0 = 0; s0 + seg <= n; s0 += seg / 2, nseg++) {
        double mean = 0.0;
        for (size_t i = 0; i < seg; i++)
            mean += x[s0 + i];
        mean /= (double)seg;
        for (size_t i = 0; i < seg; i++)
            buf[i] = (x[s0 + i] - mean) * w[i];
        fftw_execute(p);
        for (size_t k = 0; k <= seg / 2; k++)
            psd[k] += creal(X[k]) * creal(X[k]) + cimag(X[k]) * cimag(X[k]);
    }
    for (size_t k = 0; k <= seg / 2; k++)
        psd[k] *= (k == 0 || k == seg / 2 ? 1.0 : 2.0) / (fs * wss * (double)nseg);
    fftw_destroy_plan(p);
    fftw_free(buf);
    fftw_free(X);
    free(w);
}

/* road_case: MODAL_ROAD_SAME (one profile under all wheels) or
 * MODAL_ROAD_INDEPENDENT (left and right tracks; PSD |H_L|^2 G + |H_R|^2 G) */
static void cross_domain(int road_case, const char *out)
{
    modal_model *m = test_model(NULL);
    int head = modal_model_output_index(m, out);
    double v = m->speed, fs = 400.0, T = 600.0, gd0 = modal_iso8608_class_gd("C");
    modal_error err;
    int indep = road_case == MODAL_ROAD_INDEPENDENT;
    modal_road *road = modal_road_create_iso8608(gd0, 2.0, 0.011, 2.83, v * T + 10.0,
                                                 0.125 / 2.83, 7, indep, &err);
    assert_non_null(road);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.dt = 1.0 / fs;
    so.duration = T;
    so.speed = v;
    rec r;
    run_rec(m, &so, road, &head, 1, &r);
    size_t seg = 4096; /* 0.098 Hz bins, resolving the 0.2 Hz wide seat peaks */
    double *psd = malloc((seg / 2 + 1) * sizeof(double));
    size_t skip = (size_t)(5.0 * fs); /* drop the start-up transient */
    welch(r.a + skip, r.n - skip, seg, fs, psd);
    /* theory |H|^2 G on a grid 4 times finer than the bins, integrated per
     * band like the estimate (sum of bins times df) */
    modal_frf_ws *ws = modal_frf_ws_create(m->n, 1);
    modal_frf_spec spec = {&head, 1, road_case, MODAL_ACC, NULL, NULL};
    double df = fs / (double)seg;
    size_t nfine = 4 * (size_t)(21.0 / df), nin = modal_frf_ninputs(road_case);
    double *f = malloc(nfine * sizeof(double));
    double complex *H = malloc(nfine * nin * sizeof(double complex));
    for (size_t k = 0; k < nfine; k++)
        f[k] = ((double)k + 0.5) * df / 4.0;
    assert_int_equal(modal_frf_direct(m, &spec, f, nfine, H, ws, &err), MODAL_OK);
    /* Compare per 1 Hz band and over 1-20 Hz.  One road realization of 12 km
     * and ~290 Hann segments: the band ratios scatter by ~5 % (observed
     * 0.91..1.10 for this seed), window leakage across the band edges near
     * the sharp 1.2 Hz seat peaks adds a few %, the first-order hold of the
     * road at 400 Hz lowers 20 Hz power by sinc^4(0.05) = 0.97.  Tolerance
     * 20 % per band (4 standard errors) and 5 % over 1-20 Hz. */
    double tot_e = 0.0, tot_t = 0.0;
    for (double fb = 1.0; fb < 20.0; fb += 1.0) {
        double be = 0.0, bt = 0.0;
        for (size_t k = 0; k <= seg / 2; k++)
            if ((double)k * df >= fb - 0.5 * df && (double)k * df < fb + 1.0 - 0.5 * df)
                be += psd[k] * df;
        for (size_t k = 0; k < nfine; k++) {
            if (f[k] < fb - 0.5 * df || f[k] >= fb + 1.0 - 0.5 * df)
                continue;
            double G = modal_iso8608_temporal(gd0, 2.0, v, f[k]), hh = 0.0;
            for (size_t t = 0; t < nin; t++) {
                double complex h = H[k * nin + t];
                hh += creal(h) * creal(h) + cimag(h) * cimag(h);
            }
            bt += hh * G * df / 4.0;
        }
        if (getenv("SIM_DEBUG"))
            fprintf(stderr, "%s band %g %.4f\n", out, fb, be / bt);
        if (!(fabs(be / bt - 1.0) < 0.2))
            fail_msg("band %g-%g Hz: Welch %.4g vs |H|^2 G %.4g (ratio %.3f)", fb, fb + 1.0, be,
                     bt, be / bt);
        tot_e += be;
        tot_t += bt;
    }
    if (!(fabs(tot_e / tot_t - 1.0) < 0.05))
        fail_msg("1-20 Hz: Welch %.4g vs |H|^2 G %.4g", tot_e, tot_t);
    free(psd); free(f); free(H);
    modal_frf_ws_destroy(ws);
    rec_free(&r);
    modal_road_destroy(road);
    modal_model_destroy(m);
}

static void test_cross_domain_psd(void **st)
{
    (void)st;
    cross_domain(MODAL_ROAD_SAME, "head1");
}

static void test_cross_domain_psd_tracks(void **st)
{
    (void)st;
    /* independent tracks drive roll: the seat off the centre line sees it */
    cross_domain(MODAL_ROAD_INDEPENDENT, "seat2");
}

/* The CSV writer: header, row count and values round-trip to 10 digits
 * (relative 5e-10), including zeros, signs, subnormals and huge values,
 * across several chunks (4096 rows each). */
static void test_csv_writer(void **st)
{
    (void)st;
    FILE *f = tmpfile();
    assert_non_null(f);
    const char *names[2] = {"a", "b"};
    modal_sim_csv *w = modal_sim_csv_create(f, names, 2);
    assert_non_null(w);
    const double special[] = {0.0, -0.0, 1.0, -1.0, 0.1, 9.9999999995e-5, 1e-310, -4.9e-324,
                              1e300, 123456789012.0, 0.3, 2.5e-7};
    size_t nrow = 10000, ns = sizeof special / sizeof special[0];
    for (size_t k = 0; k < nrow; k++) {
        double x[2], v[2], a[2];
        for (int i = 0; i < 2; i++) {
            x[i] = k < ns ? special[k] : sin(0.37 * (double)k + i) * pow(10.0, (double)(k % 17) - 8);
            v[i] = -x[i] * 3.0;
            a[i] = x[i] * 1e5;
        }
        assert_int_equal(modal_sim_csv_sample(w, k, (double)k * 1e-3, x, v, a, 2), 0);
    }
    assert_int_equal(modal_sim_csv_finish(w), MODAL_OK);
    modal_sim_csv_destroy(w);
    rewind(f);
    char line[1024];
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "time_s,a_x,a_v,a_a,b_x,b_v,b_a\n");
    size_t k = 0;
    while (fgets(line, sizeof line, f)) {
        double val[7];
        char *p = line;
        for (int c = 0; c < 7; c++) {
            val[c] = strtod(p, &p);
            if (c < 6)
                assert_int_equal(*p++, ',');
        }
        assert_close(val[0], (double)k * 1e-3, 1e-12);
        for (int i = 0; i < 2; i++) {
            double x = k < ns ? special[k] : sin(0.37 * (double)k + i) * pow(10.0, (double)(k % 17) - 8);
            double want[3] = {x, -x * 3.0, x * 1e5};
            for (int q = 0; q < 3; q++)
                assert_close(val[1 + 3 * i + q], want[q], 5.0000001e-10 * fabs(want[q]));
        }
        k++;
    }
    assert_int_equal(k, nrow);
    fclose(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_dof_step),
        cmocka_unit_test(test_one_dof_offgrid_step),
        cmocka_unit_test(test_one_dof_ramp),
        cmocka_unit_test(test_nonlinear_one_dof),
        cmocka_unit_test(test_nonlinear_divergence_refused),
        cmocka_unit_test(test_paper_final_values),
        cmocka_unit_test(test_paper_dt_independent),
        cmocka_unit_test(test_propagators_agree),
        cmocka_unit_test(test_propagator_accuracy_checked),
        cmocka_unit_test(test_discretize_matches_expm),
        cmocka_unit_test(test_summary_and_errors),
        cmocka_unit_test(test_settling_from_resume_points),
        cmocka_unit_test(test_cross_domain_psd),
        cmocka_unit_test(test_cross_domain_psd_tracks),
        cmocka_unit_test(test_csv_writer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_frf.c - frequency response: analytic 1-DOF and four independent
 * wheels (delays, tracks), modal superposition against the direct complex
 * solve on the paper's vehicle, DC transmissibility, symmetry, grids, output
 * names and bad input. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "modal/frf.h"
#include "test_util.h"

/* ---- a hand-made model: nw independent masses, each on its own tyre ---- */

typedef struct wheels_model {
    modal_model m;
    modal_dof dofs[4];
    double M[16], K[16], C[16], Kt[4 * MODAL_NROAD], Ct[4 * MODAL_NROAD];
} wheels_model;

static const double wm[4] = {40.0, 35.0, 45.0, 30.0};      /* kg */
static const double wk[4] = {2.0e5, 1.5e5, 2.5e5, 1.8e5};  /* N/m */
static const double wc[4] = {300.0, 800.0, 150.0, 1200.0}; /* N s/m */

static void wheels_init(wheels_model *s, size_t nw, const double *delay)
{
    memset(s, 0, sizeof *s);
    s->m.n = nw;
    s->m.dofs = s->dofs;
    s->m.M = s->M;
    s->m.K = s->K;
    s->m.C = s->C;
    s->m.Kt = s->Kt;
    s->m.Ct = s->Ct;
    s->m.speed = 20.0;
    for (size_t i = 0; i < nw; i++) {
        snprintf(s->dofs[i].name, sizeof s->dofs[i].name, "wheel%zu", i + 1);
        s->dofs[i].mass = s->M[i + nw * i] = wm[i];
        s->K[i + nw * i] = wk[i];
        s->C[i + nw * i] = wc[i];
        s->Kt[i + nw * i] = wk[i]; /* tyre i on road input i */
        s->Ct[i + nw * i] = wc[i];
    }
    for (int r = 0; r < MODAL_NROAD; r++) {
        s->m.road_delay[r] = delay ? delay[r] : 0.0;
        s->m.road_side[r] = r >= 2; /* wheels 1, 2 left; 3, 4 right */
    }
}

/* (k + i w c) / (k - w^2 m + i w c) */
static double complex one_dof(size_t i, double f)
{
    double w = 2.0 * M_PI * f;
    return (wk[i] + I * w * wc[i]) / (wk[i] - w * w * wm[i] + I * w * wc[i]);
}

typedef int (*frf_fn)(const modal_model *, const modal_modes *, const modal_frf_spec *,
                      const double *, size_t, double complex *, modal_frf_ws *, modal_error *);

static int direct_fn(const modal_model *m, const modal_modes *md, const modal_frf_spec *s,
                     const double *f, size_t nf, double complex *H, modal_frf_ws *ws,
                     modal_error *err)
{
    (void)md;
    return modal_frf_direct(m, s, f, nf, H, ws, err);
}

static void run(frf_fn fn, const modal_model *m, const modal_modes *md, const modal_frf_spec *s,
                const double *f, size_t nf, double complex *H)
{
    modal_error err;
    modal_frf_ws *ws = modal_frf_ws_create(m->n, s->nout);
    assert_non_null(ws);
    if (fn(m, md, s, f, nf, H, ws, &err) != MODAL_OK)
        fail_msg("frf: %s", err.msg);
    modal_frf_ws_destroy(ws);
}

/* rounding of a well-conditioned 1-DOF: a few ulps times the resonance gain */
#define ANALYTIC_TOL 1e-11

static void test_one_dof_analytic(void **state)
{
    (void)state;
    wheels_model s;
    wheels_init(&s, 1, NULL);
    modal_modes *md = modes_of(&s.m);
    double f[] = {0.0, 0.3, 1.0, 5.0, 11.0, 11.3, 12.0, 30.0, 100.0, 1000.0};
    size_t nf = sizeof f / sizeof f[0];
    int dof = 0;
    frf_fn fns[2] = {modal_frf_modal, direct_fn};
    for (int method = 0; method < 2; method++)
        for (int deriv = 0; deriv <= 2; deriv++) {
            double complex H[10];
            modal_frf_spec spec = {&dof, 1, MODAL_ROAD_SAME, deriv, NULL, NULL};
            run(fns[method], &s.m, md, &spec, f, nf, H);
            for (size_t k = 0; k < nf; k++) {
                double complex iw = I * 2.0 * M_PI * f[k];
                double complex want = one_dof(0, f[k]) * (deriv == 0 ? 1.0 : deriv == 1 ? iw : iw * iw);
                if (!(cabs(H[k] - want) <= ANALYTIC_TOL * (cabs(want) + 1e-300)))
                    fail_msg("method %d deriv %d f %g: %g%+gi, want %g%+gi", method, deriv, f[k],
                             creal(H[k]), cimag(H[k]), creal(want), cimag(want));
            }
        }
    modal_modes_destroy(md);
}

/* Four uncoupled wheels: wheel r responds to its own tyre only, delayed by
 * exactly e^{-i w tau_r}; left inputs reach wheels 1, 2, right ones 3, 4. */
static void test_delays_and_tracks(void **state)
{
    (void)state;
    const double delay[4] = {0.0, 0.218, 0.218, 0.0};
    wheels_model s;
    wheels_init(&s, 4, delay);
    modal_modes *md = modes_of(&s.m);
    int dofs[4] = {0, 1, 2, 3};
    double f[40];
    for (size_t k = 0; k < 40; k++)
        f[k] = 0.05 * pow(1.25, (double)k);
    frf_fn fns[2] = {modal_frf_modal, direct_fn};
    for (int method = 0; method < 2; method++)
        for (int rc = MODAL_ROAD_SAME; rc <= MODAL_ROAD_INDEPENDENT; rc++) {
            size_t ni = modal_frf_ninputs(rc);
            double complex H[40 * 4 * 2];
            modal_frf_spec spec = {dofs, 4, rc, MODAL_DISP, NULL, NULL};
            run(fns[method], &s.m, md, &spec, f, 40, H);
            for (size_t k = 0; k < 40; k++)
                for (size_t r = 0; r < 4; r++)
                    for (size_t t = 0; t < ni; t++) {
                        double w = 2.0 * M_PI * f[k];
                        int on = rc == MODAL_ROAD_SAME || (size_t)s.m.road_side[r] == t;
                        double complex want = on ? one_dof(r, f[k]) * cexp(-I * w * delay[r]) : 0.0;
                        double complex got = H[(k * 4 + r) * ni + t];
                        if (!(cabs(got - want) <= ANALYTIC_TOL * (cabs(one_dof(r, f[k])))))
                            fail_msg("method %d case %d wheel %zu input %zu f %g: |err| %g", method,
                                     rc, r + 1, t, f[k], cabs(got - want));
                    }
        }
    /* another speed through spec.delay: the phase follows */
    double other[4] = {0.0, 0.5, 0.5, 0.0};
    double complex H[40 * 4];
    modal_frf_spec spec = {dofs, 4, MODAL_ROAD_SAME, MODAL_DISP, other, NULL};
    run(modal_frf_modal, &s.m, md, &spec, f, 40, H);
    for (size_t k = 0; k < 40; k++) {
        double complex want = one_dof(1, f[k]) * cexp(-I * 2.0 * M_PI * f[k] * 0.5);
        assert_true(cabs(H[k * 4 + 1] - want) <= ANALYTIC_TOL * cabs(want));
    }
    modal_modes_destroy(md);
}

/* ---- the paper's vehicle ------------------------------------------------- */

typedef struct paper {
    modal_model *m;
    modal_modes *md;
    int *all;
} paper;

static int paper_setup(void **state)
{
    paper *p = calloc(1, sizeof *p);
    p->m = test_model(NULL);
    p->md = modes_of(p->m);
    p->all = malloc(p->m->n * sizeof *p->all);
    for (size_t i = 0; i < p->m->n; i++)
        p->all[i] = (int)i;
    *state = p;
    return 0;
}

static int paper_teardown(void **state)
{
    paper *p = *state;
    modal_modes_destroy(p->md);
    modal_model_destroy(p->m);
    free(p->all);
    free(p);
    return 0;
}

/* Responses that are exactly zero: the paper's car is mirror-symmetric, so
 * the same profile under both tracks gives no roll at any frequency; and at
 * 0 Hz the car takes the rigid-body position that puts its wheels on the
 * road (heave, and roll about the other track's wheel line when one track is
 * lifted), so pitch is zero, and so are the wheels of the other track. */
static int analytic_zero(const paper *p, int rc, size_t dof, size_t input, double f)
{
    const modal_dof *d = &p->m->dofs[dof];
    int wheel = d->group == MODAL_G_FRONT_WHEEL || d->group == MODAL_G_REAR_WHEEL;
    if (rc == MODAL_ROAD_SAME && d->group == MODAL_G_ROLL)
        return 1;
    if (f != 0.0)
        return 0;
    return d->group == MODAL_G_PITCH ||
           (rc == MODAL_ROAD_INDEPENDENT && wheel &&
            (size_t)p->m->road_side[d->instance - 1] != input);
}

/* The contract: modal superposition agrees with the direct solve to
 * 1e-8 relative for every DOF, both road cases, at 0 Hz and 0.05 .. 200 Hz,
 * per DOF and frequency with no floor.  (Against a quad-precision solve
 * the direct solve is good to 2e-13 here and the modal one to 6e-10, the
 * frequencies the cancellation check hands to the direct solve included.)
 * The only exception is an analytic zero (analytic_zero), where a relative
 * error has no meaning: both methods return rounding noise of the terms that
 * cancel, which are of the size of the largest response at that frequency
 * (observed 7e-14 of it), so those are held to 1e-12 of it absolutely. */
static void check_modal_equals_direct(paper *p, const int *dofs, size_t nout, int rc,
                                      const double *f, size_t nf, double rtol,
                                      size_t *fallbacks)
{
    size_t ni = modal_frf_ninputs(rc), row = nout * ni;
    double complex *Hm = malloc(nf * row * sizeof *Hm), *Hd = malloc(nf * row * sizeof *Hd);
    modal_frf_spec spec = {dofs, nout, rc, MODAL_DISP, NULL, NULL};
    modal_frf_ws *ws = modal_frf_ws_create(p->m->n, nout);
    modal_error err;
    assert_non_null(ws);
    assert_int_equal(modal_frf_ws_set_rtol(ws, rtol, &err), MODAL_OK);
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, nf, Hm, ws, &err), MODAL_OK);
    *fallbacks = modal_frf_fallbacks(ws);
    assert_int_equal(modal_frf_direct(p->m, &spec, f, nf, Hd, ws, &err), MODAL_OK);
    double worst = 0.0;
    for (size_t k = 0; k < nf; k++) {
        double top = 0.0;
        for (size_t i = 0; i < row; i++)
            top = fmax(top, cabs(Hd[k * row + i]));
        for (size_t i = 0; i < row; i++) {
            size_t dof = (size_t)dofs[i / ni];
            double diff = cabs(Hm[k * row + i] - Hd[k * row + i]);
            int zero = analytic_zero(p, rc, dof, i % ni, f[k]);
            double e = zero ? diff / top : diff / cabs(Hd[k * row + i]);
            if (!zero)
                worst = fmax(worst, e);
            if (!(e <= (zero ? 1e-12 : rtol)))
                fail_msg("case %d, %g Hz, %s: modal %g%+gi direct %g%+gi (%s %g)", rc, f[k],
                         p->m->dofs[dof].name, creal(Hm[k * row + i]), cimag(Hm[k * row + i]),
                         creal(Hd[k * row + i]), cimag(Hd[k * row + i]),
                         zero ? "absolute, of the largest" : "relative", e);
        }
    }
    print_message("modal vs direct, case %d, %zu outputs, rtol %g: worst relative %.2e, %zu of "
                  "%zu frequencies by the direct solve\n", rc, nout, rtol, worst, *fallbacks, nf);
    modal_frf_ws_destroy(ws);
    free(Hm);
    free(Hd);
}

static void test_modal_equals_direct(void **state)
{
    paper *p = *state;
    size_t nf = 301, got, fb;
    double f[301];
    modal_error err;
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.05, 200.0, nf - 1, f + 1, nf - 1, &got,
                                    &err), MODAL_OK);
    f[0] = 0.0;
    int named[3 * MODAL_NSEATS + 3];
    const char *names[3 * MODAL_NSEATS + 3];
    size_t nnamed = modal_model_named_outputs(p->m, named, names, 3 * MODAL_NSEATS + 3);
    for (int rc = MODAL_ROAD_SAME; rc <= MODAL_ROAD_INDEPENDENT; rc++) {
        check_modal_equals_direct(p, p->all, p->m->n, rc, f, nf, MODAL_FRF_RTOL, &fb);
        /* the check must have acted at the top of the grid (the cancellation
         * grows like f^6 for the heads) and left the low band to the modes */
        assert_true(fb >= 1 && fb < nf / 2);
        check_modal_equals_direct(p, named, nnamed, rc, f, nf, MODAL_FRF_RTOL, &fb);
        assert_true(fb >= 1 && fb < nf / 2);
        /* a looser target: fewer fallbacks, and it is still held */
        size_t fb_loose;
        check_modal_equals_direct(p, named, nnamed, rc, f, nf, 1e-6, &fb_loose);
        assert_true(fb_loose < fb);
    }
    modal_frf_ws *ws = modal_frf_ws_create(p->m->n, 1);
    assert_int_equal(modal_frf_ws_set_rtol(ws, 0.0, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "rtol"));
    assert_int_equal(modal_frf_ws_set_rtol(ws, NAN, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_ws_set_rtol(NULL, 1e-6, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_fallbacks(NULL), 0);
    modal_frf_ws_destroy(ws);
}

/* An empty seat: other component sizes for the block elimination of the
 * fallback (a seat with no occupant on it).  Independent tracks only: with
 * one profile under both tracks the roll of this asymmetric car is a near
 * cancellation that the direct solve itself resolves only to 2e-8 below
 * 100 Hz and 1e-7 at 200 Hz (measured against a quad-precision solve), so
 * it cannot referee 1e-8 there. */
static void test_modal_equals_direct_empty_seat(void **state)
{
    (void)state;
    static const char *const sets[] = {"seat.2.occupied=false", NULL};
    paper p = {test_model(sets), NULL, NULL};
    p.md = modes_of(p.m);
    p.all = malloc(p.m->n * sizeof *p.all);
    for (size_t i = 0; i < p.m->n; i++)
        p.all[i] = (int)i;
    size_t nf = 101, got, fb;
    double f[101];
    modal_error err;
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.1, 200.0, nf, f, nf, &got, &err),
                     MODAL_OK);
    check_modal_equals_direct(&p, p.all, p.m->n, MODAL_ROAD_INDEPENDENT, f, nf, MODAL_FRF_RTOL,
                              &fb);
    assert_true(fb >= 1 && fb < nf / 2);
    modal_modes_destroy(p.md);
    modal_model_destroy(p.m);
    free(p.all);
}

/* Badly scaled models, whose slow modes lose their digits (a wheel of
 * 1e-6 kg, a body of 1e24 kg): the modal method must hand the frequencies
 * it cannot hold to the direct solve, so both give one answer, to 1e-6 plus
 * 1e-8 of the largest response (the floor of an output far below the
 * others).  The DC transmissibility comes from the parameters: every
 * translational DOF follows the road (1), the heavy body's seats too. */
static void test_modal_equals_direct_badly_scaled(void **state)
{
    (void)state;
    static const char *const cases[] = {"wheel.mass=1e-6", "body.mass=1e24", "wheel.mass=1e-4",
                                        "suspension.stiffness=1e9"};
    double f[41];
    for (size_t k = 0; k < 41; k++)
        f[k] = 0.5 * (double)k; /* 0-20 Hz: the slow modes */
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        modal_model *m = test_model((const char *const[]){cases[c], NULL});
        modal_modes *md = modes_of(m);
        int dof[16];
        const char *names[16];
        size_t nout = modal_model_named_outputs(m, dof, names, 16);
        double complex Hm[41 * 16], Hd[41 * 16];
        modal_frf_spec spec = {dof, nout, MODAL_ROAD_SAME, MODAL_DISP, NULL, NULL};
        run(modal_frf_modal, m, md, &spec, f, 41, Hm);
        run(direct_fn, m, md, &spec, f, 41, Hd);
        double scale = 0.0;
        for (size_t i = 0; i < 41 * nout; i++)
            scale = fmax(scale, cabs(Hd[i]));
        for (size_t k = 0; k < 41; k++)
            for (size_t o = 0; o < nout; o++) {
                double complex a = Hm[k * nout + o], b = Hd[k * nout + o];
                if (!(cabs(a - b) <= 1e-6 * cabs(b) + 1e-8 * scale))
                    fail_msg("%s: %s at %g Hz: modal %.10g, direct %.10g", cases[c], names[o],
                             f[k], cabs(a), cabs(b));
            }
        for (size_t o = 0; o < nout; o++)
            if (strncmp(names[o], "seat", 4) == 0)
                assert_close(cabs(Hm[o]), 1.0, 1e-6); /* 0 Hz */
        modal_modes_destroy(md);
        modal_model_destroy(m);
    }
}

/* At 0 Hz every translational DOF follows the road, rotations stay 0; with
 * independent tracks the two tracks' responses add up to that. */
static void test_dc_transmissibility(void **state)
{
    paper *p = *state;
    size_t n = p->m->n;
    double f0 = 0.0;
    double complex H[2 * 64];
    assert_true(n <= 64);
    frf_fn fns[2] = {modal_frf_modal, direct_fn};
    for (int method = 0; method < 2; method++)
        for (int rc = MODAL_ROAD_SAME; rc <= MODAL_ROAD_INDEPENDENT; rc++) {
            size_t ni = modal_frf_ninputs(rc);
            modal_frf_spec spec = {p->all, n, rc, MODAL_DISP, NULL, NULL};
            run(fns[method], p->m, p->md, &spec, &f0, 1, H);
            for (size_t i = 0; i < n; i++) {
                double complex h = ni == 1 ? H[i] : H[2 * i] + H[2 * i + 1];
                double want = p->m->dofs[i].rotational ? 0.0 : 1.0;
                /* static solve K x = K_t 1: rounding of cond(K) ~ 1e6 */
                if (!(cabs(h - want) <= 1e-9))
                    fail_msg("method %d case %d %s: %g%+gi, want %g", method, rc,
                             p->m->dofs[i].name, creal(h), cimag(h), want);
            }
        }
}

/* The same profile under both tracks: the roll response is zero and the
 * same-profile response is the sum of the two tracks' responses. */
static void test_symmetry_and_superposition(void **state)
{
    paper *p = *state;
    size_t n = p->m->n, nf = 64;
    double f[64];
    for (size_t k = 0; k < nf; k++)
        f[k] = 0.2 * pow(1.1, (double)k);
    double complex *Hs = malloc(nf * n * sizeof *Hs), *Hi = malloc(nf * n * 2 * sizeof *Hi);
    modal_frf_spec same = {p->all, n, MODAL_ROAD_SAME, MODAL_ACC, NULL, NULL};
    modal_frf_spec ind = {p->all, n, MODAL_ROAD_INDEPENDENT, MODAL_ACC, NULL, NULL};
    run(modal_frf_modal, p->m, p->md, &same, f, nf, Hs);
    run(modal_frf_modal, p->m, p->md, &ind, f, nf, Hi);
    int roll = modal_model_dof_index(p->m, "roll"), bounce = modal_model_dof_index(p->m, "body_bounce");
    assert_true(roll >= 0 && bounce >= 0);
    for (size_t k = 0; k < nf; k++) {
        double scale = cabs(Hs[k * n + (size_t)bounce]);
        assert_true(cabs(Hs[k * n + (size_t)roll]) <= 1e-9 * scale);
        for (size_t i = 0; i < n; i++) {
            double complex sum = Hi[(k * n + i) * 2] + Hi[(k * n + i) * 2 + 1];
            assert_true(cabs(sum - Hs[k * n + i]) <= 1e-10 * (cabs(Hs[k * n + i]) + scale));
        }
    }
    free(Hs);
    free(Hi);
}

/* ---- grids, names and bad input ----------------------------------------- */

static void test_grids(void **state)
{
    (void)state;
    double f[64];
    size_t nf;
    modal_error err;
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.1, 100.0, 4, f, 64, &nf, &err), MODAL_OK);
    assert_int_equal(nf, 4);
    assert_close(f[0], 0.1, 0.0);
    assert_rel(f[1], 1.0, 1e-14);
    assert_rel(f[2], 10.0, 1e-14);
    assert_close(f[3], 100.0, 0.0);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LIN, 0.0, 10.0, 11, f, 64, &nf, &err), MODAL_OK);
    assert_close(f[0], 0.0, 0.0);
    assert_rel(f[7], 7.0, 1e-14);
    /* one-third octaves 0.5 .. 80 Hz: 23 bands, nominal labels as ISO 266 */
    assert_int_equal(modal_frf_grid_size(MODAL_SPACING_THIRD, 0.5, 80.0, 0), 23);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_THIRD, 0.5, 80.0, 0, f, 64, &nf, &err), MODAL_OK);
    assert_int_equal(nf, 23);
    static const double nom[3] = {0.5, 6.3, 80.0};
    assert_rel(modal_frf_third_octave_nominal(f[0]), nom[0], 1e-12);
    assert_rel(modal_frf_third_octave_nominal(f[11]), nom[1], 1e-12);
    assert_rel(modal_frf_third_octave_nominal(f[22]), nom[2], 1e-12);
    assert_rel(f[11], pow(10.0, 0.8), 1e-14); /* exact centre 6.3096 */
    assert_rel(modal_frf_third_octave_nominal(3.16227766), 3.15, 1e-12);
    assert_rel(modal_frf_third_octave_nominal(1.0), 1.0, 1e-12);
    assert_rel(modal_frf_third_octave_nominal(7.0), 7.0, 1e-12); /* not a centre */
    /* bad grids */
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 10.0, 10.0, 5, f, 64, &nf, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "fmin 10 / fmax 10 Hz"));
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 20.0, 10.0, 5, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.0, 10.0, 5, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LIN, -1.0, 10.0, 5, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 1.0, 10.0, 1, f, 64, &nf, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "points 1"));
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 1.0, 10.0, 100, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_THIRD, 1.1, 1.2, 0, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, NAN, 1.2, 5, f, 64, &nf, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_spacing_lookup("third-octave"), MODAL_SPACING_THIRD);
    assert_int_equal(modal_frf_spacing_lookup("octave"), -1);
    assert_int_equal(modal_road_case_lookup("independent"), MODAL_ROAD_INDEPENDENT);
    assert_int_equal(modal_road_case_lookup("both"), -1);
    assert_string_equal(modal_road_case_name(MODAL_ROAD_SAME), "same");
    assert_int_equal(modal_frf_ninputs(7), 0);
}

static void test_output_names(void **state)
{
    paper *p = *state;
    modal_frf_output out[64];
    size_t n;
    modal_error err;
    assert_int_equal(modal_frf_parse_outputs(p->m, NULL, out, 64, &n, &err), MODAL_OK);
    static const char *const named[11] = {"seat1", "seat2", "seat3", "seat4", "head1", "head2",
                                          "head3", "head4", "body_bounce", "pitch", "roll"};
    assert_int_equal(n, 11);
    for (size_t i = 0; i < 11; i++) {
        assert_string_equal(out[i].name, named[i]);
        assert_int_equal(out[i].ref, -1);
    }
    assert_int_equal(out[5].dof, modal_model_dof_index(p->m, "p2_head"));
    assert_int_equal(modal_frf_parse_outputs(p->m, "all", out, 64, &n, &err), MODAL_OK);
    assert_int_equal(n, p->m->n);
    assert_int_equal(modal_frf_parse_outputs(p->m, "wheel2,seat_to_head3,p1_thorax", out, 64, &n,
                                             &err), MODAL_OK);
    assert_int_equal(n, 3);
    assert_int_equal(out[1].dof, modal_model_dof_index(p->m, "p3_head"));
    assert_int_equal(out[1].ref, modal_model_dof_index(p->m, "seat3"));
    assert_int_equal(modal_frf_parse_outputs(p->m, "seat1,bogus", out, 64, &n, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "'bogus'"));
    assert_int_equal(modal_frf_parse_outputs(p->m, "seat1,,roll", out, 64, &n, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_parse_outputs(p->m, "seat_to_head9", out, 64, &n, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_parse_outputs(p->m, "seat_to_head", out, 64, &n, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_parse_outputs(p->m, "all", out, 3, &n, &err), MODAL_EINPUT);
}

static void test_empty_seat_outputs(void **state)
{
    (void)state;
    static const char *const sets[] = {"seat.2.occupied=false", NULL};
    modal_model *m = test_model(sets);
    modal_frf_output out[64];
    size_t n;
    modal_error err;
    assert_int_equal(modal_frf_parse_outputs(m, NULL, out, 64, &n, &err), MODAL_OK);
    assert_int_equal(n, 10); /* no head2 */
    assert_int_equal(modal_frf_parse_outputs(m, "head2", out, 64, &n, &err), MODAL_EINPUT);
    assert_int_equal(modal_frf_parse_outputs(m, "seat_to_head2", out, 64, &n, &err), MODAL_EINPUT);
    modal_model_destroy(m);
}

static void test_bad_spec(void **state)
{
    paper *p = *state;
    modal_error err;
    double f[2] = {1.0, 2.0};
    double complex H[2 * 64];
    modal_frf_ws *ws = modal_frf_ws_create(p->m->n, 2);
    int dofs[3] = {0, 1, 2};
    modal_frf_spec spec = {dofs, 2, MODAL_ROAD_SAME, MODAL_DISP, NULL, NULL};
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, 2, H, ws, &err), MODAL_OK);
    spec.nout = 3; /* beyond the workspace */
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    spec.nout = 2;
    dofs[1] = (int)p->m->n;
    assert_int_equal(modal_frf_direct(p->m, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    dofs[1] = 1;
    spec.road_case = 5;
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    spec.road_case = MODAL_ROAD_SAME;
    spec.deriv = 3;
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    spec.deriv = MODAL_DISP;
    double bad_delay[4] = {0.0, -1.0, 0.0, 0.0};
    spec.delay = bad_delay;
    assert_int_equal(modal_frf_modal(p->m, p->md, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    spec.delay = NULL;
    f[1] = -1.0;
    assert_int_equal(modal_frf_direct(p->m, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    f[1] = 2.0;
    modal_modes *und = modal_modes_create_undamped(p->m, &err);
    assert_non_null(und);
    assert_int_equal(modal_frf_modal(p->m, und, &spec, f, 2, H, ws, &err), MODAL_EINPUT);
    modal_modes_destroy(und);
    modal_frf_ws_destroy(ws);
    modal_frf_ws_destroy(NULL);
    assert_null(modal_frf_ws_create(0, 3));
    /* a workspace for a larger model serves a smaller one */
    wheels_model s;
    wheels_init(&s, 1, NULL);
    modal_modes *md = modes_of(&s.m);
    ws = modal_frf_ws_create(p->m->n, 5);
    int d0 = 0;
    modal_frf_spec one = {&d0, 1, MODAL_ROAD_SAME, MODAL_DISP, NULL, NULL};
    assert_int_equal(modal_frf_modal(&s.m, md, &one, f, 1, H, ws, &err), MODAL_OK);
    assert_true(cabs(H[0] - one_dof(0, f[0])) <= ANALYTIC_TOL * cabs(one_dof(0, f[0])));
    modal_frf_ws_destroy(ws);
    modal_modes_destroy(md);
}

static void test_ratio(void **state)
{
    (void)state;
    /* 2 frequencies x 2 outputs x 1 input */
    double complex H[4] = {2.0, 1.0 + I, 0.0, 4.0};
    double complex R[2];
    modal_frf_ratio(H, 2, 2, 1, 1, 0, R);
    assert_true(cabs(R[0] - (0.5 + 0.5 * I)) < 1e-15);
    assert_true(isnan(creal(R[1])));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_dof_analytic),
        cmocka_unit_test(test_delays_and_tracks),
        cmocka_unit_test(test_grids),
        cmocka_unit_test(test_ratio),
        cmocka_unit_test(test_empty_seat_outputs),
        cmocka_unit_test_setup_teardown(test_modal_equals_direct, paper_setup, paper_teardown),
        cmocka_unit_test(test_modal_equals_direct_empty_seat),
        cmocka_unit_test(test_modal_equals_direct_badly_scaled),
        cmocka_unit_test_setup_teardown(test_dc_transmissibility, paper_setup, paper_teardown),
        cmocka_unit_test_setup_teardown(test_symmetry_and_superposition, paper_setup,
                                        paper_teardown),
        cmocka_unit_test_setup_teardown(test_output_names, paper_setup, paper_teardown),
        cmocka_unit_test_setup_teardown(test_bad_spec, paper_setup, paper_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

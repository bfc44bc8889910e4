/* test_outputs.c - named linear outputs (modal/outputs.h): every new output
 * against a hand-derived 2-DOF chain in closed form by both response
 * methods and in the time domain, modal against direct on the paper's
 * vehicle for every kind, names and their errors, element compression and
 * the static tyre loads. */
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "modal/frf.h"
#include "modal/outputs.h"
#include "modal/road.h"
#include "modal/sim.h"
#include "test_util.h"

/* ---- a hand-made 2-DOF chain: road -(1)- mass 1 -(2)- mass 2 ----------
 * seat form: body_bounce (m1) on tyre1, seat1 (m2) on the seat element
 *            (floor1 = body, seat_travel1 = seat - body);
 * wheel form: wheel1 (m1) on tyre1, body_bounce (m2) on suspension1
 *            (suspension1 = body - wheel). */

typedef struct chain {
    modal_model m;
    modal_dof dofs[2];
    modal_element elems[2];
    double M[4], K[4], C[4], Kt[2 * MODAL_NROAD], Ct[2 * MODAL_NROAD], q[2];
} chain;

static const double m1 = 450.0, m2 = 90.0;       /* kg */
static const double k1 = 2.0e5, c1 = 400.0;      /* tyre: N/m, N s/m */
static const double k2 = 1.5e4, c2 = 900.0;      /* seat or suspension */

static void set_elem(modal_element *e, const char *name, int nterm, const int *dof,
                     const double *coef, int road, double k, double c)
{
    memset(e, 0, sizeof *e);
    snprintf(e->name, sizeof e->name, "%s", name);
    e->nterm = nterm;
    for (int t = 0; t < nterm; t++) {
        e->dof[t] = dof[t];
        e->coef[t] = coef[t];
    }
    e->road = road;
    e->k = e->k_eq = k;
    e->c = c;
}

static void chain_init(chain *s, int wheel_form)
{
    memset(s, 0, sizeof *s);
    modal_model *m = &s->m;
    m->n = 2;
    m->nelem = 2;
    m->dofs = s->dofs;
    m->elems = s->elems;
    m->M = s->M;
    m->K = s->K;
    m->C = s->C;
    m->Kt = s->Kt;
    m->Ct = s->Ct;
    m->q_static = s->q;
    m->speed = 20.0;
    snprintf(s->dofs[0].name, MODAL_NAME_MAX, "%s", wheel_form ? "wheel1" : "body_bounce");
    snprintf(s->dofs[1].name, MODAL_NAME_MAX, "%s", wheel_form ? "body_bounce" : "seat1");
    s->dofs[0].mass = m1;
    s->dofs[1].mass = m2;
    int d0[1] = {0}, d01[2] = {0, 1};
    double one[1] = {1.0}, lower_upper[2] = {1.0, -1.0}; /* delta = lower - upper */
    set_elem(&s->elems[0], "tyre1", 1, d0, one, 0, k1, c1);
    set_elem(&s->elems[1], wheel_form ? "suspension1" : "seat1", 2, d01, lower_upper, -1, k2, c2);
    /* M, K = sum k g g^T, C likewise, typed out for two DOFs */
    s->M[0] = m1;
    s->M[3] = m2;
    s->K[0] = k1 + k2, s->K[1] = s->K[2] = -k2, s->K[3] = k2;
    s->C[0] = c1 + c2, s->C[1] = s->C[2] = -c2, s->C[3] = c2;
    s->Kt[0] = k1; /* tyre 1 on road input 0, column-major n x NROAD */
    s->Ct[0] = c1;
}

/* x1, x2 per unit road displacement: Cramer's rule on the 2 x 2 dynamic
 * stiffness. */
static void chain_response(double f, double complex *x1, double complex *x2)
{
    double w = 2.0 * M_PI * f;
    double complex z11 = k1 + k2 - w * w * m1 + I * w * (c1 + c2), z12 = -(k2 + I * w * c2);
    double complex z22 = k2 - w * w * m2 + I * w * c2, f1 = k1 + I * w * c1;
    double complex det = z11 * z22 - z12 * z12;
    *x1 = f1 * z22 / det;
    *x2 = -z12 * f1 / det;
}

typedef double complex (*closed_fn)(double f);

static double complex floor_cf(double f)
{
    double complex x1, x2;
    chain_response(f, &x1, &x2);
    return x1;
}

static double complex travel_cf(double f) /* upper minus lower: seat - body */
{
    double complex x1, x2;
    chain_response(f, &x1, &x2);
    return x2 - x1;
}

static double complex tyre_cf(double f) /* k1 (x1 - u) + c1 (x1' - u'), u = 1 */
{
    double complex x1, x2;
    chain_response(f, &x1, &x2);
    return (k1 + I * 2.0 * M_PI * f * c1) * (x1 - 1.0);
}

/* The named output of the chain against its closed form, by both methods,
 * as displacement, velocity and acceleration. */
static void check_chain_output(chain *s, int family, closed_fn want, const char *what)
{
    modal_output y;
    modal_error err;
    if (modal_output_named(&s->m, family, 1, &y, &err) != MODAL_OK)
        fail_msg("%s: %s", what, err.msg);
    modal_modes *md = modes_of(&s->m);
    double f[] = {0.05, 0.3, 1.0, 2.2, 3.0, 5.5, 9.7, 30.0, 100.0};
    size_t nf = sizeof f / sizeof f[0];
    modal_frf_ws *ws = modal_frf_ws_create(2, 1);
    for (int method = 0; method < 2; method++)
        for (int deriv = MODAL_DISP; deriv <= MODAL_ACC; deriv++) {
            double complex H[9];
            modal_frf_spec spec = {NULL, 1, MODAL_ROAD_SAME, deriv, NULL, &y};
            int st = method ? modal_frf_direct(&s->m, &spec, f, nf, H, ws, &err)
                            : modal_frf_modal(&s->m, md, &spec, f, nf, H, ws, &err);
            if (st != MODAL_OK)
                fail_msg("%s: %s", what, err.msg);
            for (size_t k = 0; k < nf; k++) {
                double complex iw = I * 2.0 * M_PI * f[k];
                double complex w = want(f[k]) * (deriv == 0 ? 1.0 : deriv == 1 ? iw : iw * iw);
                /* a few ulps of the terms that cancel in a relative output */
                if (!(cabs(H[k] - w) <= 1e-10 * cabs(w)))
                    fail_msg("%s method %d deriv %d at %g Hz: %g%+gi, closed form %g%+gi", what,
                             method, deriv, f[k], creal(H[k]), cimag(H[k]), creal(w), cimag(w));
            }
        }
    modal_frf_ws_destroy(ws);
    modal_modes_destroy(md);
}

static void test_chain_closed_form(void **st)
{
    (void)st;
    chain s;
    chain_init(&s, 0);
    check_chain_output(&s, MODAL_OUT_FLOOR, floor_cf, "floor1");
    check_chain_output(&s, MODAL_OUT_SEAT_TRAVEL, travel_cf, "seat_travel1");
    check_chain_output(&s, MODAL_OUT_TYRE_FORCE, tyre_cf, "tyre_force1");
    chain_init(&s, 1);
    check_chain_output(&s, MODAL_OUT_SUSPENSION, travel_cf, "suspension1");
    check_chain_output(&s, MODAL_OUT_TYRE_FORCE, tyre_cf, "tyre_force1 (wheel form)");
}

/* The rows as the elements give them: floor = body, travel = seat - body,
 * the tyre force k_eq (x - u) + c (x' - u'). */
static void test_chain_rows(void **st)
{
    (void)st;
    chain s;
    chain_init(&s, 0);
    modal_output y;
    modal_error err;
    double q[2] = {0.3, -0.2}, qd[2] = {1.5, 0.5}, u[MODAL_NROAD] = {0.1}, ud[MODAL_NROAD] = {2.0};
    assert_int_equal(modal_output_named(&s.m, MODAL_OUT_FLOOR, 1, &y, &err), MODAL_OK);
    assert_int_equal(y.kind, MODAL_OUTPUT_POINT);
    assert_close(modal_output_eval(&y, q, qd, u, ud), 0.3, 0.0);
    assert_int_equal(modal_output_named(&s.m, MODAL_OUT_SEAT_TRAVEL, 1, &y, &err), MODAL_OK);
    assert_int_equal(y.kind, MODAL_OUTPUT_RELATIVE);
    assert_string_equal(modal_output_unit(&y), "m");
    assert_close(modal_output_eval(&y, q, qd, u, ud), -0.5, 1e-15);
    assert_int_equal(modal_output_named(&s.m, MODAL_OUT_TYRE_FORCE, 1, &y, &err), MODAL_OK);
    assert_int_equal(y.kind, MODAL_OUTPUT_FORCE);
    assert_string_equal(modal_output_unit(&y), "N");
    assert_close(modal_output_eval(&y, q, qd, u, ud), k1 * (0.3 - 0.1) + c1 * (1.5 - 2.0), 1e-9);
    /* the chain has no suspension element and no head */
    assert_int_equal(modal_output_named(&s.m, MODAL_OUT_SUSPENSION, 1, &y, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "suspension1"));
}

/* Rounding differs between a combined row and the combination of DOF rows
 * (an acceleration is a sum of large terms that cancel): 1e-10 of the
 * largest |body| + |seat| value so far. */
static int check_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                        const double *a, size_t nout)
{
    double *peak = ctx;
    (void)k;
    (void)nout;
    const double *q[3] = {x, v, a};
    for (int j = 0; j < 3; j++) {
        peak[j] = fmax(peak[j], fabs(q[j][0]) + fabs(q[j][1]));
        double tol = 1e-10 * peak[j];
        if (!(fabs(q[j][2] - q[j][0]) <= tol) || !(fabs(q[j][3] - (q[j][1] - q[j][0])) <= tol))
            fail_msg("t %g, quantity %d: floor %g body %g, travel %g seat - body %g", t, j,
                     q[j][2], q[j][0], q[j][3], q[j][1] - q[j][0]);
    }
    return 0;
}

/* In the time domain: a floor or travel row is the same combination of the
 * DOFs' x, v and a; the tyre force's value is k1 (x1 - u) + c1 (v1 - u')
 * with the road and the velocity just after the step (u = h, u' = 0). */
static void test_chain_time_domain(void **st)
{
    (void)st;
    chain s;
    chain_init(&s, 0);
    modal_output rows[5];
    modal_error err;
    modal_output_of_dof(&s.m, 0, &rows[0], &err);
    modal_output_of_dof(&s.m, 1, &rows[1], &err);
    modal_output_named(&s.m, MODAL_OUT_FLOOR, 1, &rows[2], &err);
    modal_output_named(&s.m, MODAL_OUT_SEAT_TRAVEL, 1, &rows[3], &err);
    modal_output_named(&s.m, MODAL_OUT_TYRE_FORCE, 1, &rows[4], &err);
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 40.0; /* the lightly damped body mode (zeta 0.02) settles */
    double h = 0.05;
    modal_road *road = modal_road_create_step(h, 0.0, so.speed);
    modal_sim *sim = modal_sim_create(&s.m, &so, &err);
    assert_non_null(sim);
    assert_int_equal(modal_sim_set_output_rows(sim, rows, 5, &err), MODAL_OK);
    modal_sim_channel_summary sum[5];
    assert_int_equal(modal_sim_run(sim, road, NULL, NULL, sum, 0, &err), MODAL_OK);
    /* settled at the step: the floor at h, the travel and the force at 0 */
    assert_close(sum[2].final[0], h, 1e-4 * h);
    assert_close(sum[3].final[0], 0.0, 1e-4 * h);
    assert_close(sum[4].final[0], 0.0, 1e-4 * k1 * h);
    /* the first instant: the tyre is compressed by the step, and its damper's
     * impulse has given the mass v = c1 h / m1 (MODEL-NOTES.md): the force
     * is -k1 h + c1 (c1 h / m1) */
    assert_rel(sum[4].peak[0], k1 * h - c1 * c1 * h / m1, 1e-9);
    assert_close(sum[4].peak_time[0], 0.0, 0.0);
    /* v and a of a force are not given */
    assert_close(sum[4].peak[1], 0.0, 0.0);
    assert_close(sum[4].peak[2], 0.0, 0.0);
    /* floor = body and travel = seat - body in x, v and a at every sample */
    double peak[3] = {0.0, 0.0, 0.0};
    assert_int_equal(modal_sim_run(sim, road, check_sample, peak, NULL, 0, &err), MODAL_OK);
    modal_sim_destroy(sim);
    modal_road_destroy(road);
}

/* ---- the paper's vehicle: every kind, modal against direct ---------------- */

static void test_paper_modal_equals_direct(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_output y[16];
    size_t ny = 0;
    modal_error err;
    static const int fam[4] = {MODAL_OUT_FLOOR, MODAL_OUT_SEAT_TRAVEL, MODAL_OUT_SUSPENSION,
                               MODAL_OUT_TYRE_FORCE};
    for (int k = 0; k < 4; k++)
        for (int i = 1; i <= 4; i++)
            if (modal_output_named(m, fam[k], i, &y[ny++], &err) != MODAL_OK)
                fail_msg("%s", err.msg);
    size_t nf = 241, got;
    double f[241];
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.05, 200.0, nf, f, nf, &got, &err),
                     MODAL_OK);
    modal_frf_ws *ws = modal_frf_ws_create(m->n, ny);
    for (int rc = MODAL_ROAD_SAME; rc <= MODAL_ROAD_INDEPENDENT; rc++) {
        size_t ni = modal_frf_ninputs(rc), row = ny * ni;
        double complex *Hm = malloc(nf * row * sizeof *Hm), *Hd = malloc(nf * row * sizeof *Hd);
        modal_frf_spec spec = {NULL, ny, rc, MODAL_DISP, NULL, y};
        assert_int_equal(modal_frf_modal(m, md, &spec, f, nf, Hm, ws, &err), MODAL_OK);
        size_t fb = modal_frf_fallbacks(ws);
        assert_int_equal(modal_frf_direct(m, &spec, f, nf, Hd, ws, &err), MODAL_OK);
        double worst = 0.0;
        for (size_t k = 0; k < nf; k++)
            for (size_t i = 0; i < row; i++) {
                double e = cabs(Hm[k * row + i] - Hd[k * row + i]) / cabs(Hd[k * row + i]);
                worst = fmax(worst, e);
                if (!(e <= MODAL_FRF_RTOL))
                    fail_msg("case %d, %g Hz, %s: relative %g", rc, f[k], y[i / ni].name, e);
            }
        print_message("new outputs, case %d: worst relative %.2e, %zu of %zu by the direct "
                      "solve\n", rc, worst, fb, nf);
        free(Hm);
        free(Hd);
    }
    modal_frf_ws_destroy(ws);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* A DOF given as a row gives the bits of the DOF given by index. */
static void test_dof_rows_same_bits(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    modal_error err;
    int dofs[3] = {modal_model_output_index(m, "head2"), modal_model_dof_index(m, "pitch"),
                   modal_model_dof_index(m, "wheel3")};
    modal_output y[3];
    for (int i = 0; i < 3; i++)
        assert_int_equal(modal_output_of_dof(m, dofs[i], &y[i], &err), MODAL_OK);
    double f[64];
    size_t nf;
    modal_frf_grid(MODAL_SPACING_LOG, 0.1, 200.0, 64, f, 64, &nf, &err);
    double complex Ha[64 * 3 * 2], Hb[64 * 3 * 2];
    modal_frf_ws *ws = modal_frf_ws_create(m->n, 3);
    for (int method = 0; method < 2; method++) {
        modal_frf_spec a = {dofs, 3, MODAL_ROAD_INDEPENDENT, MODAL_ACC, NULL, NULL};
        modal_frf_spec b = {NULL, 3, MODAL_ROAD_INDEPENDENT, MODAL_ACC, NULL, y};
        if (method) {
            modal_frf_direct(m, &a, f, nf, Ha, ws, &err);
            modal_frf_direct(m, &b, f, nf, Hb, ws, &err);
        } else {
            modal_frf_modal(m, md, &a, f, nf, Ha, ws, &err);
            modal_frf_modal(m, md, &b, f, nf, Hb, ws, &err);
        }
        assert_memory_equal(Ha, Hb, sizeof Ha);
    }
    modal_frf_ws_destroy(ws);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* ---- names, compression, static loads ------------------------------------------ */

/* Watched rows: the run with the last rows watched gives the same x, v, a
 * of the other rows and the same x of the watched ones, sample by sample, as
 * the run with every row in full (to rounding: the output product has fewer
 * rows), the same summaries and settling times of the others, and rejects
 * watching every row. */
typedef struct watch_rec {
    size_t nsamp, nx, nva;
    double *x, *va; /* nsamp x nx, nsamp x 2 nva */
} watch_rec;

static int record_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                         const double *a, size_t nout)
{
    (void)t;
    watch_rec *w = ctx;
    if (k >= w->nsamp || nout != w->nva)
        return 1;
    memcpy(w->x + k * w->nx, x, w->nx * sizeof *x);
    memcpy(w->va + k * 2 * w->nva, v, w->nva * sizeof *v);
    memcpy(w->va + k * 2 * w->nva + w->nva, a, w->nva * sizeof *a);
    return 0;
}

static void test_watched_rows(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    modal_error err;
    modal_output rows[7];
    size_t nr = 0;
    static const char *const dofs[] = {"seat2", "head2", "pitch"};
    for (int i = 0; i < 3; i++)
        if (modal_output_of_dof(m, modal_model_output_index(m, dofs[i]), &rows[nr++], &err))
            fail_msg("%s: %s", dofs[i], err.msg);
    static const int fam[4] = {MODAL_OUT_SEAT_TRAVEL, MODAL_OUT_TYRE_FORCE, /* watched: */
                               MODAL_OUT_TYRE_FORCE, MODAL_OUT_FLOOR};
    static const int inst[4] = {2, 1, 3, 2};
    for (int i = 0; i < 4; i++)
        if (modal_output_named(m, fam[i], inst[i], &rows[nr++], &err) != MODAL_OK)
            fail_msg("%s", err.msg);
    size_t nw = 3, nu = nr - nw;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.duration = 3.0;
    modal_road *road = modal_road_create_step(0.1, 0.0, so.speed);
    modal_sim *full = modal_sim_create(m, &so, &err), *part = modal_sim_create(m, &so, &err);
    assert_non_null(full);
    assert_non_null(part);
    if (modal_sim_set_output_rows(full, rows, nr, &err) != MODAL_OK)
        fail_msg("%s", err.msg);
    assert_int_equal(modal_sim_set_output_rows_watched(part, rows, nr, nr, &err), MODAL_EINPUT);
    assert_int_equal(modal_sim_set_output_rows_watched(part, rows, nr, nw, &err), MODAL_OK);
    assert_int_equal(modal_sim_nout(part), nr);
    size_t ns = modal_sim_nsamples(full);
    watch_rec a = {ns, nr, nr, malloc(ns * nr * sizeof(double)), malloc(ns * 2 * nr * sizeof(double))};
    watch_rec b = {ns, nr, nu, malloc(ns * nr * sizeof(double)), malloc(ns * 2 * nu * sizeof(double))};
    modal_sim_channel_summary sa[7], sb[7];
    assert_int_equal(modal_sim_run(full, road, record_sample, &a, sa, 1, &err), MODAL_OK);
    assert_int_equal(modal_sim_run(part, road, record_sample, &b, sb, 1, &err), MODAL_OK);
    for (size_t k = 0; k < ns; k++) {
        for (size_t i = 0; i < nr; i++) {
            double xa = a.x[k * nr + i], xb = b.x[k * nr + i];
            if (!(fabs(xa - xb) <= 1e-12 * (1.0 + fabs(sa[i].peak[0]))))
                fail_msg("sample %zu row %zu: x %.17g against %.17g", k, i, xb, xa);
        }
        for (size_t i = 0; i < nu; i++)
            for (int q = 0; q < 2; q++) {
                double va = a.va[k * 2 * nr + q * nr + i], vb = b.va[k * 2 * nu + q * nu + i];
                if (!(fabs(va - vb) <= 1e-12 * (1.0 + fabs(sa[i].peak[1 + q]))))
                    fail_msg("sample %zu row %zu: %c %.17g against %.17g", k, i, "va"[q], vb, va);
            }
    }
    for (size_t i = 0; i < nu; i++) {
        for (int q = 0; q < 3; q++) {
            assert_rel(sb[i].peak[q], sa[i].peak[q], 1e-12);
            assert_close(sb[i].peak_time[q], sa[i].peak_time[q], 0.0);
        }
        assert_close(sb[i].settling_time, sa[i].settling_time, 0.0);
    }
    free(a.x); free(a.va); free(b.x); free(b.va);
    modal_sim_destroy(full);
    modal_sim_destroy(part);
    modal_road_destroy(road);
    modal_model_destroy(m);
}

static void test_names(void **st)
{
    (void)st;
    static const char *const sets[] = {"seat.3.occupied=false", NULL};
    modal_model *m = test_model(sets);
    modal_output y;
    modal_error err;
    assert_int_equal(modal_output_lookup(m, "p1_thorax", &y, &err), MODAL_OK);
    assert_int_equal(y.kind, MODAL_OUTPUT_DOF);
    assert_int_equal(y.dof, modal_model_dof_index(m, "p1_thorax"));
    assert_int_equal(modal_output_lookup(m, "head2", &y, &err), MODAL_OK);
    assert_int_equal(y.dof, modal_model_dof_index(m, "p2_head"));
    assert_string_equal(y.name, "head2");
    assert_int_equal(modal_output_lookup(m, "pitch", &y, &err), MODAL_OK);
    assert_true(y.rotational);
    assert_string_equal(modal_output_unit(&y), "rad");
    assert_int_equal(modal_output_lookup(m, "floor4", &y, &err), MODAL_OK);
    assert_int_equal(y.kind, MODAL_OUTPUT_POINT);
    assert_int_equal(y.nterm, 3); /* bounce, pitch and roll: the seat element's arms */
    assert_int_equal(modal_output_lookup(m, "suspension2", &y, &err), MODAL_OK);
    assert_int_equal(y.nterm, 4);
    assert_int_equal(modal_output_lookup(m, "tyre_force3", &y, &err), MODAL_OK);
    assert_int_equal(y.road, 2);
    /* errors name the entry and the closest valid name, in the library's terms */
    assert_int_equal(modal_output_lookup(m, "seat_travl1", &y, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "'seat_travl1'"));
    assert_non_null(strstr(err.msg, "did you mean 'seat_travel1'"));
    assert_int_equal(modal_output_lookup(m, "floor5", &y, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "floor"));
    assert_int_equal(modal_output_lookup(m, "head3", &y, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "seat 3 is empty"));
    assert_int_equal(modal_output_lookup(m, "tyre_force", &y, &err), MODAL_EINPUT);
    assert_null(strstr(err.msg, "--"));
    /* the frf list takes every name, and seat_to_headN */
    modal_frf_output out[8];
    size_t n;
    assert_int_equal(modal_frf_parse_outputs(m, "floor1,tyre_force2,seat_to_head1", out, 8, &n,
                                             &err), MODAL_OK);
    assert_int_equal(n, 3);
    assert_int_equal(out[0].dof, -1);
    assert_true(out[2].ratio);
    assert_int_equal(modal_frf_parse_outputs(m, "floor1,bogus", out, 8, &n, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "'bogus'"));
    modal_model_destroy(m);
}

/* Compression positive for every element; the tyres carry the car: their
 * static loads add up to its weight. */
static void test_compression_and_loads(void **st)
{
    (void)st;
    modal_model *m = test_model(NULL);
    double weight = 0.0, loads = 0.0;
    for (size_t i = 0; i < m->n; i++)
        weight += m->dofs[i].rotational ? 0.0 : m->dofs[i].mass * m->gravity;
    for (int w = 1; w <= MODAL_NWHEELS; w++) {
        double load = modal_model_tyre_load(m, w);
        assert_true(load > 0.0);
        loads += load;
    }
    assert_rel(loads, weight, 1e-10);
    static const char *const squeezed[] = {"tyre1", "suspension3", "seat2", "p4_cushion"};
    for (size_t k = 0; k < sizeof squeezed / sizeof squeezed[0]; k++) {
        const modal_element *e = modal_model_element(m, squeezed[k]);
        assert_non_null(e);
        double c = modal_element_compression(e, e->delta_static);
        if (!(c > 0.0))
            fail_msg("%s: compression %g, want > 0", squeezed[k], c);
        assert_close(fabs(c), fabs(e->delta_static), 0.0);
    }
    assert_null(modal_model_element(m, "tyre9"));
    assert_true(isnan(modal_model_tyre_load(m, 9)));
    modal_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_closed_form),
        cmocka_unit_test(test_chain_rows),
        cmocka_unit_test(test_chain_time_domain),
        cmocka_unit_test(test_paper_modal_equals_direct),
        cmocka_unit_test(test_dof_rows_same_bits),
        cmocka_unit_test(test_watched_rows),
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_compression_and_loads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

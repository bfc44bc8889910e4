/* sim_nonlinear.c - the nonlinear (cubic spring) stepper of modal_sim
 * (contract in modal/sim.h).
 *
 * z' = A z + B u + B_N r(z, u), r_e = k3_e (3 delta_s,e d^2 + d^3) with
 * d = g_e^T q - u_road(e) the dynamic deflection of cubic element e (its
 * linear part k_eq d is in A).  Over a step h the input u and the remainder r
 * are both taken linear in time (Van Loan block exponential with the joint
 * input [u; r], so the linear part stays exact):
 *   Euler (order 1):      z_E = Phi z + Gu(u0, u1) + G1r r(z, u0)
 *   trapezoid (order 2):  z_T = Phi z + Gu(u0, u1) + (G1r - G2r/h) r0 + (G2r/h) r(z_E, u1)
 * (ETD2RK, Cox & Matthews 2002, J. Comput. Phys. 176: second order, exact
 * for r = 0).  Error control by step doubling: one step of h against two of
 * h/2, local error of the latter ~ |z_h/2,h/2 - z_h| / 3 (order 2, local
 * order 3); the two half steps are kept.  Steps are dyadic fractions dt/2^k
 * of the sample step (or of a segment cut at a road event), halved when
 * err > rtol max(|z|_inf, 1e-3), doubled when err < rtol/8 and aligned, so
 * the Van Loan matrices are cached per h. */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_impl.h"

/* The per-element tables and scratch vectors for me cubic elements (sizes
 * + 1 so that me = 0 still allocates).  The output block and the
 * exponential's workspace are sized for the joint input by sim.c. */
static int nl_alloc(modal_sim *s, size_t me)
{
    size_t ns = s->ns, nu = NR + me, T = MODAL_ELEM_MAXTERMS;
    s->nl_dof = calloc(me * T + 1, sizeof(int));
    s->nl_coef = calloc(me * T + 1, sizeof(double));
    s->nl_nterm = calloc(me + 1, sizeof(int));
    s->nl_road = calloc(me + 1, sizeof(int));
    s->nl_kc = calloc(me + 1, sizeof(double));
    s->nl_ds = calloc(me + 1, sizeof(double));
    s->Bx = calloc(ns * nu, sizeof(double));
    s->rn = calloc(me + 1, sizeof(double));
    s->rE = calloc(me + 1, sizeof(double));
    s->zE = calloc(ns, sizeof(double));
    s->zT = calloc(ns, sizeof(double));
    s->zl = calloc(ns, sizeof(double));
    s->ux = calloc(2 * nu, sizeof(double));
    s->z1 = calloc(ns, sizeof(double));
    s->zh = calloc(ns, sizeof(double));
    if (!s->nl_dof || !s->nl_coef || !s->nl_nterm || !s->nl_road || !s->nl_kc || !s->nl_ds ||
        !s->Bx || !s->rn || !s->rE || !s->zE || !s->zT || !s->zl || !s->ux || !s->z1 ||
        !s->zh)
        return MODAL_ENOMEM;
    return MODAL_OK;
}

/* Copy the cubic elements of m into the tables; G (n x mnl) <- -g_e, the
 * force pattern of each remainder on the DOFs. */
static void nl_collect(modal_sim *s, const modal_model *m, double *G)
{
    size_t n = s->n, T = MODAL_ELEM_MAXTERMS, j = 0;
    for (size_t k = 0; k < m->nelem; k++) {
        const modal_element *e = &m->elems[k];
        if (e->k_cubic == 0.0)
            continue;
        s->nl_nterm[j] = e->nterm;
        s->nl_road[j] = e->road;
        s->nl_kc[j] = e->k_cubic;
        s->nl_ds[j] = e->delta_static;
        for (int t = 0; t < e->nterm; t++) {
            s->nl_dof[j * T + (size_t)t] = e->dof[t];
            s->nl_coef[j * T + (size_t)t] = e->coef[t];
            G[j * n + (size_t)e->dof[t]] -= e->coef[t]; /* force -g r on the DOFs */
        }
        j++;
    }
}

size_t modal_sim_nl_count(const modal_model *m)
{
    size_t me = 0;
    for (size_t k = 0; k < m->nelem; k++)
        me += m->elems[k].k_cubic != 0.0;
    return me;
}

int modal_sim_nl_init(modal_sim *s, const modal_model *m, modal_error *err)
{
    size_t n = s->n, ns = s->ns, me = s->mnl;
    int st = nl_alloc(s, me);
    double *G = calloc(n * (me + 1), sizeof(double)), *Mc = malloc(n * n * sizeof(double));
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    if (st != MODAL_OK || !G || !Mc || !ipiv) {
        st = modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto cleanup;
    }
    nl_collect(s, m, G);
    memcpy(Mc, m->M, n * n * sizeof(double));
    if (me > 0) { /* B_N = [0; M^-1 G] */
        lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)me, Mc,
                                        (lapack_int)n, ipiv, G, (lapack_int)n);
        if (info != 0) {
            st = modal_error_lapack(err, "dgesv", (int)info);
            goto cleanup;
        }
    }
    memcpy(s->Bx, s->B, ns * NR * sizeof(double));
    for (size_t e = 0; e < me; e++)
        memcpy(s->Bx + (NR + e) * ns + n, G + e * n, n * sizeof(double));
cleanup:
    free(G);
    free(Mc);
    free(ipiv);
    return st;
}

/* Remainders r[0..mnl) for state z and road u. */
static void nl_forces(const modal_sim *s, const double *z, const double *u, double *r)
{
    size_t T = MODAL_ELEM_MAXTERMS;
    for (size_t e = 0; e < s->mnl; e++) {
        double d = 0.0;
        for (int t = 0; t < s->nl_nterm[e]; t++)
            d += s->nl_coef[e * T + (size_t)t] * z[s->nl_dof[e * T + (size_t)t]];
        if (s->nl_road[e] >= 0)
            d -= u[s->nl_road[e]];
        r[e] = s->nl_kc[e] * d * d * (3.0 * s->nl_ds[e] + d);
    }
}

/* The Van Loan matrices for step h: from the cache, else computed into its
 * oldest slot. */
static struct nl_cache *nl_matrices(modal_sim *s, double h, int *st)
{
    for (int i = 0; i < NL_CACHE; i++)
        if (s->cache[i].Phi && s->cache[i].h == h)
            return &s->cache[i];
    struct nl_cache *c = &s->cache[s->cache_next];
    s->cache_next = (s->cache_next + 1) % NL_CACHE;
    size_t ns = s->ns, nu = NR + s->mnl;
    if (!c->Phi) {
        c->Phi = malloc(ns * ns * sizeof(double));
        c->G1 = malloc(ns * nu * sizeof(double));
        c->G2 = malloc(ns * nu * sizeof(double));
        if (!c->Phi || !c->G1 || !c->G2) {
            *st = MODAL_ENOMEM;
            return NULL;
        }
    }
    c->h = h;
    *st = modal_expm_vanloan(s->A, ns, s->Bx, nu, h, c->Phi, c->G1, c->G2, s->ew);
    if (*st != MODAL_OK) {
        c->h = NAN;
        return NULL;
    }
    return c;
}

/* One ETD2RK step of length h from (t, z) into s->zT. */
static void nl_trial(modal_sim *s, const modal_road *road, double t, double h,
                     const double *z, int *st)
{
    size_t ns = s->ns, nu = NR + s->mnl;
    struct nl_cache *c = nl_matrices(s, h, st);
    if (!c)
        return;
    double *u0 = s->ux, *x = s->ux + nu; /* x: joint input coefficients */
    modal_sim_input_eval(&s->in, road, t, 0, u0, NULL);
    modal_sim_input_eval(&s->in, road, t + h, 1, x, NULL); /* u1 into x[0..NR) for now */
    double u1[NR];
    memcpy(u1, x, sizeof u1);
    if (s->hold == MODAL_HOLD_ZOH)
        memcpy(u1, u0, sizeof u1);
    nl_forces(s, z, u0, s->rn);
    /* base = Phi z + (G1u - G2u/h) u0 + (G2u/h) u1 */
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, (int)ns, 1.0, c->Phi, (int)ns, z, 1, 0.0,
                s->zE, 1);
    for (size_t r = 0; r < NR; r++)
        for (size_t i = 0; i < ns; i++) {
            double g2 = c->G2[r * ns + i] / h;
            s->zE[i] += (c->G1[r * ns + i] - g2) * u0[r] + g2 * u1[r];
        }
    memcpy(s->zT, s->zE, ns * sizeof(double));
    if (s->mnl == 0)
        return;
    const double *G1r = c->G1 + NR * ns, *G2r = c->G2 + NR * ns;
    int m = (int)s->mnl;
    /* Euler: r constant */
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, m, 1.0, G1r, (int)ns, s->rn, 1, 1.0,
                s->zE, 1);
    nl_forces(s, s->zE, u1, s->rE);
    /* trapezoid: (G1r - G2r/h) rn + (G2r/h) rE = G1r rn + (G2r/h)(rE - rn) */
    for (size_t e = 0; e < s->mnl; e++)
        s->rE[e] -= s->rn[e];
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, m, 1.0, G1r, (int)ns, s->rn, 1, 1.0,
                s->zT, 1);
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, m, 1.0 / h, G2r, (int)ns, s->rE, 1, 1.0,
                s->zT, 1);
}

/* Step doubling: z1 = one step h, zT = two steps h/2; returns the scaled
 * error estimate of zT (<= 1: accept). */
static double nl_double_step(modal_sim *s, const modal_road *road, double t, double h,
                             const double *z, int *st)
{
    size_t ns = s->ns;
    nl_trial(s, road, t, h, z, st);
    if (*st != MODAL_OK)
        return INFINITY;
    if (s->mnl == 0) /* linear: exact in one step */
        return 0.0;
    memcpy(s->z1, s->zT, ns * sizeof(double));
    nl_trial(s, road, t, 0.5 * h, z, st);
    if (*st != MODAL_OK)
        return INFINITY;
    memcpy(s->zh, s->zT, ns * sizeof(double));
    nl_trial(s, road, t + 0.5 * h, 0.5 * h, s->zh, st);
    if (*st != MODAL_OK)
        return INFINITY;
    double d = 0.0, zmax = 1e-3;
    for (size_t i = 0; i < ns; i++) {
        d = fmax(d, fabs(s->zT[i] - s->z1[i]));
        zmax = fmax(zmax, fabs(s->zT[i]));
    }
    return d / 3.0 / (s->opts.rtol * zmax);
}

/* fmax in the error estimate passes NaN over: look at the state itself. */
static int finite_state(const double *z, size_t ns)
{
    for (size_t i = 0; i < ns; i++)
        if (!isfinite(z[i]))
            return 0;
    return 1;
}

/* Integrate z over [a, b] (no road event inside) with dyadic steps; a state
 * that overflows is MODAL_EINPUT (the cubic springs make it diverge). */
static int nl_segment(modal_sim *s, const modal_road *road, double a, double b, double *z,
                      int *level)
{
    size_t ns = s->ns;
    long long j = 0, nsub = 1LL << *level;
    while (j < nsub) {
        double h = (b - a) / (double)nsub, t = a + (b - a) * (double)j / (double)nsub;
        int st = MODAL_OK;
        double e = nl_double_step(s, road, t, h, z, &st);
        if (st != MODAL_OK)
            return st;
        if (!finite_state(s->zT, ns) || isnan(e) || isinf(e))
            return MODAL_EINPUT; /* the state overflowed: the response diverges */
        if (!(e <= 1.0) && *level < 30) {
            s->rep.rejected++;
            (*level)++;
            j *= 2;
            nsub *= 2;
            continue;
        }
        memcpy(z, s->zT, ns * sizeof(double));
        s->rep.accepted++;
        j++;
        if (e < 0.125 && *level > 0 && j % 2 == 0) {
            (*level)--;
            j /= 2;
            nsub /= 2;
        }
    }
    return MODAL_OK;
}

/* z (state at t) -> t + dt; *level is the dyadic substep level, carried on. */
static int nl_step(modal_sim *s, const modal_road *road, double t, double *z, int *level)
{
    double t1 = t + s->dt, ev[16];
    int ne = modal_sim_input_events(&s->in, road, t, t1, ev, 16), lv = 0;
    if (ne == 0)
        return nl_segment(s, road, t, t1, z, level);
    double a = t;
    for (int i = 0; i <= ne; i++) { /* segments around events: their own levels */
        double b = i < ne ? ev[i] : t1;
        lv = *level;
        int st = nl_segment(s, road, a, b, z, &lv);
        if (st != MODAL_OK)
            return st;
        a = b;
    }
    *level = lv;
    return MODAL_OK;
}

/* Record the output differences of z (remainders r) to the linearized run
 * s->zl, per sample: the output rows (state coordinates: the nonlinear
 * stepper propagates densely) applied to the state difference and to r;
 * the road input is the same in both runs.  Forces are left out. */
static void nl_compare(modal_sim *s, double t, const double *z, const double *r)
{
    size_t ns = s->ns, no = sim_nsum(s), ny = sim_ny(s);
    const double *C = s->Cout;
    for (size_t i = 0; i < no; i++) { /* the watched outputs are not reported */
        if (s->out_force[i]) /* another unit: the report compares motions */
            continue;
        double d[3];
        for (int k = 0; k < 3; k++) {
            size_t row = sim_row(s, k, i);
            double x = 0.0;
            for (size_t j = 0; j < ns; j++)
                x += C[j * ny + row] * (z[j] - s->zl[j]);
            for (size_t e = 0; e < s->mnl; e++)
                x += C[(ns + 2 * NR + e) * ny + row] * r[e];
            d[k] = x;
        }
        for (int k = 0; k < 3; k++)
            if (fabs(d[k]) > s->rep.max_diff[k]) {
                s->rep.max_diff[k] = fabs(d[k]);
                s->rep.max_diff_time[k] = t;
                s->rep.max_diff_out[k] = (int)i;
            }
    }
}

/* ---- the stepper ---- */

static void nl_begin(modal_sim *s)
{
    memset(s->zl, 0, s->ns * sizeof(double));
    memset(&s->rep, 0, sizeof s->rep);
    s->nl_level = 0;
}

static void nl_sample(modal_sim *s, const modal_road *road, double t, double *col)
{
    size_t ns = s->ns;
    modal_sim_input_eval(&s->in, road, t, 0, col + ns, col + ns + NR);
    nl_forces(s, col, col + ns, col + ns + 2 * NR);
    nl_compare(s, t, col, col + ns + 2 * NR);
}

/* The nonlinear step, and the linearized run alongside (for the report). */
static int nl_advance(modal_sim *s, const modal_road *road, double t, double *z,
                      const double *up)
{
    int st = nl_step(s, road, t, z, &s->nl_level);
    return st == MODAL_OK ? modal_sim_linear_advance(s, road, t, s->zl, up) : st;
}

const sim_stepper modal_sim_stepper_nonlinear = {
    nl_begin, nl_sample, nl_advance, modal_sim_dense_step, NULL, 0};

int modal_sim_nl_report_get(const modal_sim *s, modal_sim_nl_report *rep)
{
    if (!s || !s->opts.nonlinear)
        return MODAL_EINPUT;
    *rep = s->rep;
    return MODAL_OK;
}

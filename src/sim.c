/* sim.c - time-domain runs by exact exponential integration (contract in
 * modal_sim.h). */
#include "modal_sim.h"

#include <cblas.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal_expm.h"

#define NR MODAL_NROAD
#define BLOCK 256 /* samples per output dgemm */

struct modal_sim {
    modal_sim_opts opts;
    size_t n, ns, nsamp, nout;
    double dt;
    int hold, prop;
    double delay[NR];
    int side[NR];
    double *A, *B, *P;          /* state matrices (ns x ns, ns x NR, n x NR) */
    double *F;                  /* [Phi, G1 - G2/h, G2/h] for h = dt, ns x (ns + 2 NR) */
    double *Phi_h, *G1_h, *G2_h;/* scratch for split steps */
    int *out_dof;
    double *Cout;               /* 3 nout x (ns + 2 NR + mnl): [z; u; u'; r] -> [x; v; a] */
    double *Xb, *Yb, *tb;       /* output blocks */
    double *z, *zin, *zout;
    modal_expm_work *ew;
    /* modal propagator: z = T xi with T the real eigenvector basis of A */
    double *T, *Tinv;           /* ns x ns */
    double *Em;                 /* ns x 2: per coordinate, its 1x1 or 2x2 block row */
    int *pair;                  /* ns: 0 real, 1 first of a pair, 2 second */
    double *Gm;                 /* ns x 2 NR: T^-1 [G1 - G2/h, G2/h] */
    double rcond;               /* reciprocal condition number of T */
    /* nonlinear runs: cubic remainders r_e of the nl elements */
    size_t mnl;                 /* number of cubic elements */
    int *nl_dof;                /* mnl x MODAL_ELEM_MAXTERMS */
    double *nl_coef;            /* mnl x MODAL_ELEM_MAXTERMS */
    int *nl_nterm, *nl_road;
    double *nl_kc, *nl_ds;
    double *Bx;                 /* ns x (NR + mnl): [B, B_N], B_N = [0; -M^-1 g_e] */
    struct nl_cache { double h; double *Phi, *G1, *G2; } cache[8];
    int cache_next;
    double *rn, *rE, *zE, *zT, *zl, *ux, *z1, *zh; /* scratch */
    modal_sim_nl_report rep;
};

static int nl_init(modal_sim *s, const modal_model *m, modal_error *err);

/* Reciprocal 1-norm condition number above which AUTO takes the modal
 * propagator: its transform adds errors of order eps / rcond. */
#define MODAL_RCOND_MIN 1e-6

/* Real eigenvector basis: for a pair l = s +- i w, v = a + i b, the columns
 * [a b] satisfy A [a b] = [a b] [s w; -w s], so that over a step h the modal
 * coordinates rotate by e^{sh} [cos wh  sin wh; -sin wh  cos wh]. */
static int modal_init(modal_sim *s, modal_error *err)
{
    size_t ns = s->ns;
    int ni = (int)ns, st = MODAL_OK;
    double *Ac = malloc(ns * ns * sizeof(double));
    double *wr = malloc(ns * sizeof(double)), *wi = malloc(ns * sizeof(double));
    double *LU = malloc(ns * ns * sizeof(double));
    lapack_int *ipiv = malloc(ns * sizeof *ipiv);
    s->T = malloc(ns * ns * sizeof(double));
    s->Tinv = malloc(ns * ns * sizeof(double));
    s->Em = malloc(ns * 2 * sizeof(double));
    s->pair = malloc(ns * sizeof(int));
    s->Gm = malloc(ns * 2 * NR * sizeof(double));
    if (!Ac || !wr || !wi || !LU || !ipiv || !s->T || !s->Tinv || !s->Em || !s->pair || !s->Gm) {
        st = modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto cleanup;
    }
    memcpy(Ac, s->A, ns * ns * sizeof(double));
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', ni, Ac, ni, wr, wi, NULL, 1,
                                    s->T, ni);
    if (info != 0) {
        st = modal_error_lapack(err, "dgeev", (int)info);
        goto cleanup;
    }
    memcpy(LU, s->T, ns * ns * sizeof(double));
    double anorm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', ni, ni, LU, ni);
    info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, ni, ni, LU, ni, ipiv);
    s->rcond = 0.0;
    if (info == 0)
        info = LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', ni, LU, ni, anorm, &s->rcond);
    if (info != 0 || !(s->rcond >= MODAL_RCOND_MIN)) {
        st = modal_error_set(err, MODAL_ESINGULAR,
                             "sim: eigenvectors of the state matrix are ill-conditioned "
                             "(rcond %.3g): modal propagator not safe", s->rcond);
        goto cleanup;
    }
    /* T^-1 by solving T X = I */
    memset(s->Tinv, 0, ns * ns * sizeof(double));
    for (size_t i = 0; i < ns; i++)
        s->Tinv[i * ns + i] = 1.0;
    info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', ni, ni, LU, ni, ipiv, s->Tinv, ni);
    if (info != 0) {
        st = modal_error_lapack(err, "dgetrs", (int)info);
        goto cleanup;
    }
    double h = s->dt;
    for (size_t j = 0; j < ns; j++) {
        double e = exp(wr[j] * h);
        if (wi[j] == 0.0) {
            s->pair[j] = 0;
            s->Em[2 * j] = e;
            s->Em[2 * j + 1] = 0.0;
        } else {
            double w = fabs(wi[j]);
            /* row j: e (c xi_j + sn xi_j+1); row j+1: e (-sn xi_j + c xi_j+1) */
            s->pair[j] = 1;
            s->pair[j + 1] = 2;
            s->Em[2 * j] = e * cos(w * h);
            s->Em[2 * j + 1] = e * sin(w * h);
            s->Em[2 * (j + 1)] = -e * sin(w * h);
            s->Em[2 * (j + 1) + 1] = e * cos(w * h);
            if (wi[j] < 0.0) /* LAPACK puts +w first; keep the formula general */
                s->Em[2 * j + 1] = -s->Em[2 * j + 1], s->Em[2 * (j + 1)] = -s->Em[2 * (j + 1)];
            j++;
        }
    }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, 2 * NR, ni, 1.0, s->Tinv, ni,
                s->F + ns * ns, ni, 0.0, s->Gm, ni);
cleanup:
    free(Ac); free(wr); free(wi); free(LU); free(ipiv);
    return st;
}

/* xi <- exp(Lambda h) xi + Gm [u+; u-] */
static void modal_step(modal_sim *s, double *xi, const double *up, const double *um)
{
    size_t ns = s->ns;
    double *y = s->zout, uu[2 * NR];
    memcpy(uu, up, NR * sizeof(double));
    memcpy(uu + NR, um, NR * sizeof(double));
    for (size_t j = 0; j < ns; j++) {
        if (s->pair[j] == 0) {
            y[j] = s->Em[2 * j] * xi[j];
        } else {
            y[j] = s->Em[2 * j] * xi[j] + s->Em[2 * j + 1] * xi[j + 1];
            y[j + 1] = s->Em[2 * j + 2] * xi[j] + s->Em[2 * j + 3] * xi[j + 1];
            j++;
        }
    }
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, 2 * NR, 1.0, s->Gm, (int)ns, uu, 1, 1.0,
                y, 1);
    memcpy(xi, y, ns * sizeof(double));
}

/* z = T xi or xi = T^-1 z, in place (through zout) */
static void modal_transform(modal_sim *s, double *v, int to_state)
{
    int ni = (int)s->ns;
    cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1.0, to_state ? s->T : s->Tinv, ni, v, 1,
                0.0, s->zout, 1);
    memcpy(v, s->zout, s->ns * sizeof(double));
}

void modal_sim_opts_default(modal_sim_opts *o)
{
    o->dt = 1e-3;
    o->duration = 25.0;
    o->speed = 20.0;
    o->hold = MODAL_HOLD_FOH;
    o->propagator = MODAL_PROP_AUTO;
    o->nonlinear = 0;
    o->rtol = 1e-8;
}

void modal_sim_destroy(modal_sim *s)
{
    if (!s)
        return;
    free(s->A); free(s->B); free(s->P); free(s->F);
    free(s->Phi_h); free(s->G1_h); free(s->G2_h);
    free(s->out_dof); free(s->Cout); free(s->Xb); free(s->Yb); free(s->tb);
    free(s->zin); free(s->zout);
    free(s->z);
    free(s->nl_dof); free(s->nl_coef); free(s->nl_nterm); free(s->nl_road);
    free(s->nl_kc); free(s->nl_ds); free(s->Bx);
    free(s->rn); free(s->rE); free(s->zE); free(s->zT); free(s->zl); free(s->ux);
    free(s->z1); free(s->zh);
    for (int i = 0; i < 8; i++) {
        free(s->cache[i].Phi); free(s->cache[i].G1); free(s->cache[i].G2);
    }
    free(s->T); free(s->Tinv); free(s->Em); free(s->pair); free(s->Gm);
    modal_expm_work_destroy(s->ew);
    free(s);
}

static int check_opts(const modal_sim_opts *o, modal_error *err)
{
    if (!(o->dt > 0.0) || !isfinite(o->dt))
        return modal_error_set(err, MODAL_EINPUT, "time step dt=%g: must be > 0", o->dt);
    if (!(o->duration > 0.0) || !isfinite(o->duration))
        return modal_error_set(err, MODAL_EINPUT, "duration=%g: must be > 0", o->duration);
    if (!(o->speed > 0.0) || !isfinite(o->speed))
        return modal_error_set(err, MODAL_EINPUT, "speed=%g: must be > 0 m/s", o->speed);
    if (o->duration / o->dt > 1e10)
        return modal_error_set(err, MODAL_EINPUT, "duration/dt = %g samples: too many",
                               o->duration / o->dt);
    return MODAL_OK;
}

/* A, B, P from M, C, K, Kt, Ct: one dgesv for M^-1 [K C Kt Ct]. */
static int build_state(modal_sim *s, const modal_model *m, modal_error *err)
{
    size_t n = s->n, ns = s->ns, nc = 2 * n + 2 * NR;
    double *Mc = malloc(n * n * sizeof(double));
    double *X = malloc(n * nc * sizeof(double));
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    int st = MODAL_OK;
    if (!Mc || !X || !ipiv) {
        st = modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto cleanup;
    }
    memcpy(Mc, m->M, n * n * sizeof(double));
    memcpy(X, m->K, n * n * sizeof(double));
    memcpy(X + n * n, m->C, n * n * sizeof(double));
    memcpy(X + 2 * n * n, m->Kt, n * NR * sizeof(double));
    memcpy(X + 2 * n * n + n * NR, m->Ct, n * NR * sizeof(double));
    lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)nc, Mc,
                                    (lapack_int)n, ipiv, X, (lapack_int)n);
    if (info != 0) {
        st = info > 0 ? modal_error_set(err, MODAL_ESINGULAR, "sim: mass matrix is singular")
                      : modal_error_lapack(err, "dgesv", (int)info);
        goto cleanup;
    }
    const double *MiK = X, *MiC = X + n * n, *MiKt = X + 2 * n * n, *P = MiKt + n * NR;
    memset(s->A, 0, ns * ns * sizeof(double));
    for (size_t j = 0; j < n; j++) {
        s->A[(n + j) * ns + j] = 1.0;
        for (size_t i = 0; i < n; i++) {
            s->A[j * ns + n + i] = -MiK[j * n + i];
            s->A[(n + j) * ns + n + i] = -MiC[j * n + i];
        }
    }
    memcpy(s->P, P, n * NR * sizeof(double));
    /* B = [P; MiKt - MiC P] */
    for (size_t r = 0; r < NR; r++)
        memcpy(s->B + r * ns, P + r * n, n * sizeof(double));
    for (size_t r = 0; r < NR; r++)
        memcpy(s->B + r * ns + n, MiKt + r * n, n * sizeof(double));
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, NR, (int)n, -1.0, MiC,
                (int)n, P, (int)n, 1.0, s->B + n, (int)ns);
cleanup:
    free(Mc);
    free(X);
    free(ipiv);
    return st;
}

int modal_sim_discretize(const modal_sim *s, double h, double *Phi, double *G1, double *G2)
{
    return modal_expm_vanloan(s->A, s->ns, s->B, NR, h, Phi, G1, G2, s->ew);
}

/* Dense one-step map F = [Phi, G1 - G2/h, G2/h] for the sample step. */
static int build_dense(modal_sim *s, modal_error *err)
{
    size_t ns = s->ns;
    double h = s->dt;
    int st = modal_sim_discretize(s, h, s->Phi_h, s->G1_h, s->G2_h);
    if (st != MODAL_OK)
        return modal_error_set(err, st, "sim: matrix exponential failed (%s)",
                               modal_strerror(st));
    memcpy(s->F, s->Phi_h, ns * ns * sizeof(double));
    for (size_t k = 0; k < ns * NR; k++) {
        double g2 = s->G2_h[k] / h;
        if (s->hold == MODAL_HOLD_ZOH) {
            s->F[ns * ns + k] = s->G1_h[k];
            s->F[ns * ns + ns * NR + k] = 0.0;
        } else {
            s->F[ns * ns + k] = s->G1_h[k] - g2;
            s->F[ns * ns + ns * NR + k] = g2;
        }
    }
    return MODAL_OK;
}

modal_sim *modal_sim_create(const modal_model *m, const modal_sim_opts *opts,
                            modal_error *err)
{
    modal_sim_opts def;
    if (!opts) {
        modal_sim_opts_default(&def);
        opts = &def;
    }
    if (!m || m->n == 0) {
        modal_error_set(err, MODAL_EINPUT, "sim: empty model");
        return NULL;
    }
    if (check_opts(opts, err) != MODAL_OK)
        return NULL;
    modal_sim *s = calloc(1, sizeof *s);
    if (!s) {
        modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        return NULL;
    }
    s->opts = *opts;
    s->n = m->n;
    s->ns = 2 * m->n;
    s->dt = opts->dt;
    s->hold = opts->hold;
    s->nsamp = (size_t)llround(opts->duration / opts->dt) + 1;
    for (int r = 0; r < NR; r++) {
        /* the model's delays are for its own speed: delay ~ 1/v */
        s->delay[r] = m->road_delay[r] * (m->speed > 0.0 ? m->speed / opts->speed : 0.0);
        s->side[r] = m->road_side[r];
    }
    size_t ns = s->ns, nx = ns + 2 * NR;
    s->A = malloc(ns * ns * sizeof(double));
    s->B = malloc(ns * NR * sizeof(double));
    s->P = malloc(s->n * NR * sizeof(double));
    s->F = malloc(ns * nx * sizeof(double));
    s->Phi_h = malloc(ns * ns * sizeof(double));
    s->G1_h = malloc(ns * NR * sizeof(double));
    s->G2_h = malloc(ns * NR * sizeof(double));
    s->Xb = malloc(nx * BLOCK * sizeof(double));
    s->tb = malloc(BLOCK * sizeof(double));
    s->zin = malloc(nx * sizeof(double));
    s->zout = malloc(nx * sizeof(double));
    s->z = malloc(nx * sizeof(double));
    s->ew = modal_expm_work_create(ns + 2 * NR);
    if (!s->A || !s->B || !s->P || !s->F || !s->Phi_h || !s->G1_h || !s->G2_h || !s->Xb ||
        !s->tb || !s->zin || !s->zout || !s->z || !s->ew) {
        modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto fail;
    }
    if (build_state(s, m, err) != MODAL_OK || build_dense(s, err) != MODAL_OK)
        goto fail;
    s->prop = MODAL_PROP_DENSE;
    if (opts->propagator != MODAL_PROP_DENSE && !opts->nonlinear) {
        int st = modal_init(s, err);
        if (st == MODAL_OK)
            s->prop = MODAL_PROP_MODAL;
        else if (opts->propagator == MODAL_PROP_MODAL)
            goto fail;
        modal_error_clear(err);
    }
    if (opts->nonlinear && nl_init(s, m, err) != MODAL_OK)
        goto fail;
    int *all = malloc(s->n * sizeof(int));
    if (!all) {
        modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto fail;
    }
    for (size_t i = 0; i < s->n; i++)
        all[i] = (int)i;
    int st = modal_sim_set_outputs(s, all, s->n, err);
    free(all);
    if (st != MODAL_OK)
        goto fail;
    return s;
fail:
    modal_sim_destroy(s);
    return NULL;
}

int modal_sim_set_outputs(modal_sim *s, const int *dof, size_t nout, modal_error *err)
{
    if (nout == 0)
        return modal_error_set(err, MODAL_EINPUT, "sim: no outputs");
    for (size_t i = 0; i < nout; i++)
        if (dof[i] < 0 || (size_t)dof[i] >= s->n)
            return modal_error_set(err, MODAL_EINPUT, "sim: output DOF %d out of range", dof[i]);
    size_t n = s->n, ns = s->ns, nx = ns + 2 * NR + s->mnl, ny = 3 * nout;
    int *d = malloc(nout * sizeof(int));
    double *C = calloc(ny * nx, sizeof(double));
    double *Y = malloc(ny * BLOCK * sizeof(double));
    if (!d || !C || !Y) {
        free(d); free(C); free(Y);
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    }
    memcpy(d, dof, nout * sizeof(int));
    for (size_t i = 0; i < nout; i++) {
        size_t q = (size_t)dof[i];
        size_t rx = i, rv = nout + i, ra = 2 * nout + i;
        C[q * ny + rx] = 1.0;                   /* x = q */
        C[(n + q) * ny + rv] = 1.0;             /* v = w + P u */
        for (size_t j = 0; j < ns; j++)         /* a = A_lower z + B_w u + P u' */
            C[j * ny + ra] = s->A[j * ns + n + q];
        for (size_t r = 0; r < NR; r++) {
            C[(ns + r) * ny + rv] = s->P[r * n + q];
            C[(ns + r) * ny + ra] = s->B[r * ns + n + q];
            C[(ns + NR + r) * ny + ra] = s->P[r * n + q];
        }
        for (size_t e = 0; e < s->mnl; e++) /* nonlinear remainders */
            C[(ns + 2 * NR + e) * ny + ra] = s->Bx[(NR + e) * ns + n + q];
    }
    if (s->prop == MODAL_PROP_MODAL) {
        /* z columns of C times T: outputs straight from modal coordinates */
        double *Cz = malloc(ny * ns * sizeof(double));
        if (!Cz) {
            free(d); free(C); free(Y);
            return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        }
        memcpy(Cz, C, ny * ns * sizeof(double));
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)ny, (int)ns, (int)ns, 1.0, Cz,
                    (int)ny, s->T, (int)ns, 0.0, C, (int)ny);
        free(Cz);
    }
    free(s->out_dof); free(s->Cout); free(s->Yb);
    s->out_dof = d;
    s->Cout = C;
    s->Yb = Y;
    s->nout = nout;
    return MODAL_OK;
}

size_t modal_sim_nout(const modal_sim *s) { return s->nout; }
size_t modal_sim_nsamples(const modal_sim *s) { return s->nsamp; }
size_t modal_sim_nstates(const modal_sim *s) { return s->ns; }
int modal_sim_propagator(const modal_sim *s) { return s->prop; }

/* ---- road input -------------------------------------------------------- */

/* Time tolerance for "an event is at this instant": far below any step, far
 * above the rounding of t and s. */
static double time_eps(const modal_sim *s, double t)
{
    return 1e-9 * s->dt + 16.0 * DBL_EPSILON * (fabs(t) + 1.0);
}

/* Road input of every tyre at time t: right limits (left = 0) or left limits
 * (left = 1); du = d/dt (right-sided).  An event within time_eps of t is
 * taken to be exactly at t. */
static void modal_sim_input(const modal_sim *s, const modal_road *road, double t, int left,
                     double *u, double *du)
{
    double v = s->opts.speed;
    double tol = v * time_eps(s, t);
    for (int r = 0; r < NR; r++) {
        double sd = v * (t - s->delay[r]), se;
        int tr = s->side[r];
        if (modal_road_next_event(road, tr, sd - tol, &se) && fabs(se - sd) <= tol)
            sd = se;
        double h, dh;
        modal_road_eval(road, tr, sd, &h, &dh);
        if (left)
            h = modal_road_eval_left(road, tr, sd);
        u[r] = h;
        if (du)
            du[r] = dh * v;
    }
}

/* Road events strictly inside (t0, t1), sorted, merged within time_eps. */
static int modal_sim_events(const modal_sim *s, const modal_road *road, double t0, double t1,
                     double *ev, int cap)
{
    double v = s->opts.speed;
    int ne = 0;
    for (int r = 0; r < NR; r++) {
        double sd = v * (t0 + time_eps(s, t0) - s->delay[r]), se;
        while (ne < cap && modal_road_next_event(road, s->side[r], sd, &se)) {
            double te = se / v + s->delay[r];
            if (te >= t1 - time_eps(s, t1))
                break;
            if (te > t0 + time_eps(s, t0))
                ev[ne++] = te;
            sd = se;
        }
    }
    for (int i = 1; i < ne; i++) /* insertion sort: a handful of events */
        for (int j = i; j > 0 && ev[j] < ev[j - 1]; j--) {
            double x = ev[j]; ev[j] = ev[j - 1]; ev[j - 1] = x;
        }
    int m = 0;
    for (int i = 0; i < ne; i++)
        if (m == 0 || ev[i] - ev[m - 1] > time_eps(s, ev[i]))
            ev[m++] = ev[i];
    return m;
}

/* z <- exact solution after [a, b] with u linear between u(a+) and u(b-). */
static int advance_sub(modal_sim *s, const modal_road *road, double a, double b, double *z)
{
    size_t ns = s->ns;
    double h = b - a, ua[NR], ub[NR];
    int st = modal_sim_discretize(s, h, s->Phi_h, s->G1_h, s->G2_h);
    if (st != MODAL_OK)
        return st;
    modal_sim_input(s, road, a, 0, ua, NULL);
    modal_sim_input(s, road, b, 1, ub, NULL);
    if (s->hold == MODAL_HOLD_ZOH)
        memcpy(ub, ua, sizeof ua);
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, (int)ns, 1.0, s->Phi_h, (int)ns, z, 1,
                0.0, s->zout, 1);
    for (int r = 0; r < NR; r++)
        for (size_t i = 0; i < ns; i++) {
            double g2 = s->G2_h[r * ns + i] / h;
            s->zout[i] += (s->G1_h[r * ns + i] - g2) * ua[r] + g2 * ub[r];
        }
    memcpy(z, s->zout, ns * sizeof(double));
    return MODAL_OK;
}

/* z (state at t) -> state at t + dt, with u(t+) in up. */
static int advance(modal_sim *s, const modal_road *road, double t, double *z, const double *up)
{
    size_t ns = s->ns;
    double t1 = t + s->dt, ev[16];
    int ne = modal_sim_events(s, road, t, t1, ev, 16);
    if (ne == 0) {
        double um[NR];
        modal_sim_input(s, road, t1, 1, um, NULL);
        if (s->prop == MODAL_PROP_MODAL) {
            modal_step(s, z, up, um);
            return MODAL_OK;
        }
        memcpy(s->zin, z, ns * sizeof(double));
        memcpy(s->zin + ns, up, NR * sizeof(double));
        memcpy(s->zin + ns + NR, um, NR * sizeof(double));
        cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, (int)(ns + 2 * NR), 1.0, s->F,
                    (int)ns, s->zin, 1, 0.0, z, 1);
        return MODAL_OK;
    }
    if (s->prop == MODAL_PROP_MODAL)
        modal_transform(s, z, 1);
    double a = t;
    for (int i = 0; i <= ne; i++) {
        double b = i < ne ? ev[i] : t1;
        int st = advance_sub(s, road, a, b, z);
        if (st != MODAL_OK)
            return st;
        a = b;
    }
    if (s->prop == MODAL_PROP_MODAL)
        modal_transform(s, z, 0);
    return MODAL_OK;
}

/* ---- nonlinear runs ------------------------------------------------------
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

static int nl_init(modal_sim *s, const modal_model *m, modal_error *err)
{
    size_t n = s->n, ns = s->ns, me = 0;
    for (size_t k = 0; k < m->nelem; k++)
        me += m->elems[k].k_cubic != 0.0;
    s->mnl = me;
    size_t nu = NR + me, nx = ns + 2 * NR + me, T = MODAL_ELEM_MAXTERMS;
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
    double *G = calloc(n * (me + 1), sizeof(double)), *Mc = malloc(n * n * sizeof(double));
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    free(s->Xb);
    s->Xb = malloc(nx * BLOCK * sizeof(double));
    int st = MODAL_OK;
    if (!s->nl_dof || !s->nl_coef || !s->nl_nterm || !s->nl_road || !s->nl_kc || !s->nl_ds ||
        !s->Bx || !s->rn || !s->rE || !s->zE || !s->zT || !s->zl || !s->ux || !s->z1 || !s->zh || !G || !Mc ||
        !ipiv || !s->Xb) {
        st = modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto cleanup;
    }
    size_t j = 0;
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
    memcpy(Mc, m->M, n * n * sizeof(double));
    if (me > 0) {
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
    modal_expm_work_destroy(s->ew);
    s->ew = modal_expm_work_create(ns + 2 * nu);
    if (!s->ew)
        st = modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
cleanup:
    free(G);
    free(Mc);
    free(ipiv);
    return st;
}

/* remainders r_e for state z and road u */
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

static struct nl_cache *nl_matrices(modal_sim *s, double h, int *st)
{
    for (int i = 0; i < 8; i++)
        if (s->cache[i].Phi && s->cache[i].h == h)
            return &s->cache[i];
    struct nl_cache *c = &s->cache[s->cache_next];
    s->cache_next = (s->cache_next + 1) % 8;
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
    modal_sim_input(s, road, t, 0, u0, NULL);
    modal_sim_input(s, road, t + h, 1, x, NULL); /* u1 into x[0..NR) for now */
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
    (void)st;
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

/* Integrate z over [a, b] (no road event inside) with dyadic steps. */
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

static int nl_advance(modal_sim *s, const modal_road *road, double t, double *z, int *level)
{
    double t1 = t + s->dt, ev[16];
    int ne = modal_sim_events(s, road, t, t1, ev, 16), lv = 0;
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

/* differences nonlinear - linear at the outputs, per sample */
static void nl_compare(modal_sim *s, double t, const double *z, const double *r)
{
    size_t n = s->n, ns = s->ns;
    for (size_t i = 0; i < s->nout; i++) {
        size_t q = (size_t)s->out_dof[i];
        double d[3] = {z[q] - s->zl[q], z[n + q] - s->zl[n + q], 0.0};
        for (size_t j = 0; j < ns; j++)
            d[2] += s->A[j * ns + n + q] * (z[j] - s->zl[j]);
        for (size_t e = 0; e < s->mnl; e++)
            d[2] += s->Bx[(NR + e) * ns + n + q] * r[e];
        for (int k = 0; k < 3; k++)
            if (fabs(d[k]) > s->rep.max_diff[k]) {
                s->rep.max_diff[k] = fabs(d[k]);
                s->rep.max_diff_time[k] = t;
                s->rep.max_diff_out[k] = (int)i;
            }
    }
}

int modal_sim_nl_report_get(const modal_sim *s, modal_sim_nl_report *rep)
{
    if (!s || !s->opts.nonlinear)
        return MODAL_EINPUT;
    *rep = s->rep;
    return MODAL_OK;
}

/* ---- outputs ----------------------------------------------------------- */

static void summary_reset(modal_sim_channel_summary *sum, size_t nout)
{
    for (size_t i = 0; i < nout; i++) {
        for (int q = 0; q < 3; q++) {
            sum[i].peak[q] = 0.0;
            sum[i].peak_time[q] = 0.0;
            sum[i].final[q] = 0.0;
        }
        sum[i].settling_time = 0.0;
    }
}

typedef struct run_ctx {
    modal_sim_sample_fn fn;
    void *ctx;
    modal_sim_channel_summary *sum;
    const double *band;   /* settling pass: band per output, else NULL */
    size_t k0;            /* sample index of the block's first column */
} run_ctx;

/* Y = Cout [z; u; u'] for the nb buffered samples, then summaries and fn. */
static int flush(modal_sim *s, size_t nb, run_ctx *rc)
{
    if (nb == 0)
        return 0;
    size_t nx = s->ns + 2 * NR + s->mnl, ny = 3 * s->nout, no = s->nout;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)ny, (int)nb, (int)nx, 1.0,
                s->Cout, (int)ny, s->Xb, (int)nx, 0.0, s->Yb, (int)ny);
    for (size_t j = 0; j < nb; j++) {
        const double *y = s->Yb + j * ny;
        double t = s->tb[j];
        if (rc->sum && !rc->band) {
            for (size_t i = 0; i < no; i++)
                for (int q = 0; q < 3; q++) {
                    double a = fabs(y[q * no + i]);
                    if (a > rc->sum[i].peak[q]) {
                        rc->sum[i].peak[q] = a;
                        rc->sum[i].peak_time[q] = t;
                    }
                    rc->sum[i].final[q] = y[q * no + i];
                }
        } else if (rc->band) {
            for (size_t i = 0; i < no; i++)
                if (fabs(y[i] - rc->sum[i].final[0]) > rc->band[i])
                    rc->sum[i].settling_time = t;
        }
        if (rc->fn) {
            int r = rc->fn(rc->ctx, rc->k0 + j, t, y, y + no, y + 2 * no, no);
            if (r != 0)
                return r;
        }
    }
    rc->k0 += nb;
    return 0;
}

static int run_pass(modal_sim *s, const modal_road *road, run_ctx *rc, modal_error *err)
{
    size_t ns = s->ns, nx = ns + 2 * NR + s->mnl, nb = 0;
    double *z = s->z;
    memset(z, 0, ns * sizeof(double));
    rc->k0 = 0;
    int nl = s->opts.nonlinear, level = 0;
    if (nl) {
        memset(s->zl, 0, ns * sizeof(double));
        memset(&s->rep, 0, sizeof s->rep);
    }
    for (size_t k = 0; k < s->nsamp; k++) {
        double t = (double)k * s->dt;
        double *col = s->Xb + nb * nx;
        modal_sim_input(s, road, t, 0, col + ns, col + ns + NR);
        memcpy(col, z, ns * sizeof(double));
        if (nl) {
            nl_forces(s, z, col + ns, col + ns + 2 * NR);
            nl_compare(s, t, z, col + ns + 2 * NR);
        }
        s->tb[nb++] = t;
        if (nb == BLOCK || k + 1 == s->nsamp) {
            int r = flush(s, nb, rc);
            nb = 0;
            if (r != 0)
                return r;
        }
        if (k + 1 == s->nsamp)
            break;
        int st = nl ? nl_advance(s, road, t, z, &level) : advance(s, road, t, z, col + ns);
        if (st == MODAL_OK && nl)
            st = advance(s, road, t, s->zl, col + ns); /* the linearized run alongside */
        if (st != MODAL_OK)
            return modal_error_set(err, st, "sim: step at t=%g s failed (%s)", t,
                                   modal_strerror(st));
    }
    return MODAL_OK;
}

int modal_sim_run(modal_sim *s, const modal_road *road, modal_sim_sample_fn fn, void *ctx,
                  modal_sim_channel_summary *sum, int settling, modal_error *err)
{
    if (!s || !road)
        return modal_error_set(err, MODAL_EINPUT, "sim: no road");
    if (sum)
        summary_reset(sum, s->nout);
    run_ctx rc = {fn, ctx, sum, NULL, 0};
    int st = run_pass(s, road, &rc, err);
    if (st != 0 || !sum || !settling)
        return st;
    double *band = malloc(s->nout * sizeof(double));
    if (!band)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    for (size_t i = 0; i < s->nout; i++)
        band[i] = 0.02 * sum[i].peak[0];
    run_ctx rc2 = {NULL, NULL, sum, band, 0};
    st = run_pass(s, road, &rc2, err);
    free(band);
    return st;
}

/* ---- fast CSV writer --------------------------------------------------- */

/* Rows are buffered in chunks of CSV_CHUNK samples.  A full chunk is split:
 * a helper thread (one per writer, woken by a condition variable) formats
 * its first CSV_SPLIT part while the caller formats the rest and goes on
 * simulating into the other value buffer; the chunk is written, in order,
 * when the next one is full or at the end.  The caller's share is smaller
 * because it also runs the simulation.  Small chunks keep the buffers in
 * cache (and page faults few). */
#define CSV_CHUNK 1024
#define CSV_SPLIT 0.7

typedef struct fmt_job {
    const double *vals; /* rows of (t, x..., v..., a...) */
    size_t nrow, ncol, nout;
    char *text;
    size_t len;
} fmt_job;

struct modal_sim_csv {
    FILE *f;
    size_t nout, ncol, nrow;
    double *vals[2];    /* CSV_CHUNK rows each: one filling, one being formatted */
    int cur;            /* the buffer being filled */
    char *text[2];      /* helper's and caller's text of the pending chunk */
    fmt_job job[2];
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int has_thread;     /* the helper runs (else the caller formats everything) */
    int job_ready;      /* helper: job[0] to format */
    int job_done;       /* helper finished job[0] */
    int quit;
    int pending;        /* a chunk is formatted or being formatted */
    int failed;
};
typedef struct modal_sim_csv csv_writer;

static const char digits2[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Powers of ten 10^-330 .. 10^330, filled once (pow is accurate to an ulp,
 * plenty for 10 digits). */
#define P10_OFF 330
static double p10[2 * P10_OFF + 1];

static pthread_once_t p10_once = PTHREAD_ONCE_INIT;

static void p10_fill(void)
{
    for (int k = -P10_OFF; k <= P10_OFF; k++)
        p10[k + P10_OFF] = pow(10.0, k);
}

/* 10 significant digits: -1.234567891e-03, 3.000000000e-01 (0 as "0").
 * (snprintf("%.9e") is 10x slower; the CSV of the paper's run has 850 000
 * numbers.)  Exponent from frexp, digits from a two-digit table. */
static char *fmt_sci(char *p, double x)
{
    if (x == 0.0) {
        *p++ = '0';
        return p;
    }
    if (!isfinite(x)) {
        const char *s = isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
        size_t n = strlen(s);
        memcpy(p, s, n);
        return p + n;
    }
    if (x < 0) {
        *p++ = '-';
        x = -x;
    }
    int eoff = 0;
    if (x < 1e-290) { /* keep 10^(9-e) below the overflow threshold */
        x *= 1e300;
        eoff = -300;
    }
    int e2;
    frexp(x, &e2);
    /* floor(log10 x) or one less: 78913 / 2^18 ~ log10(2); >> floors negatives too */
    int e = ((e2 - 1) * 78913) >> 18;
    e += x >= p10[e + 1 + P10_OFF]; /* branch-free; 10^309.. are inf: false */
    double scaled = x * p10[9 - e + P10_OFF];
    uint64_t m = (uint64_t)(scaled + 0.5);
    if (m >= 10000000000ULL) {
        m = (m + 5) / 10;
        e++;
    } else if (m < 1000000000ULL) {
        m = (uint64_t)(scaled * 10.0 + 0.5);
        e--;
    }
    e += eoff;
    char d[10];
    uint32_t hi = (uint32_t)(m / 100000000u), lo = (uint32_t)(m % 100000000u);
    memcpy(d, digits2 + 2 * hi, 2);
    for (int i = 8; i >= 2; i -= 2) {
        uint32_t r = lo % 100u;
        lo /= 100u;
        memcpy(d + i, digits2 + 2 * r, 2);
    }
    *p++ = d[0]; /* all 10 digits: stripping zeros costs 20 % (mispredicted) */
    *p++ = '.';
    memcpy(p, d + 1, 9);
    p += 9;
    *p++ = 'e';
    if (e < 0) {
        *p++ = '-';
        e = -e;
    } else {
        *p++ = '+';
    }
    if (e >= 100) {
        *p++ = (char)('0' + e / 100);
        e %= 100;
    }
    *p++ = digits2[2 * e];
    *p++ = digits2[2 * e + 1];
    return p;
}

/* Time t >= 0 with up to 9 decimals, trailing zeros dropped: 0.218, 25. */
static char *fmt_time(char *p, double t)
{
    uint64_t ns = (uint64_t)llround(t * 1e9), ip = ns / 1000000000ULL;
    unsigned frac = (unsigned)(ns % 1000000000ULL);
    char d[24];
    int n = 0;
    do {
        d[n++] = (char)('0' + ip % 10);
        ip /= 10;
    } while (ip);
    while (n)
        *p++ = d[--n];
    if (frac) {
        *p++ = '.';
        char f[9];
        for (int i = 8; i >= 0; i--) {
            f[i] = (char)('0' + frac % 10);
            frac /= 10;
        }
        int last = 8;
        while (f[last] == '0')
            last--;
        memcpy(p, f, (size_t)last + 1);
        p += last + 1;
    }
    return p;
}

static void *fmt_rows(void *arg)
{
    fmt_job *j = arg;
    char *p = j->text;
    for (size_t r = 0; r < j->nrow; r++) {
        const double *row = j->vals + r * j->ncol;
        const double *x = row + 1, *v = x + j->nout, *a = v + j->nout;
        p = fmt_time(p, row[0]);
        for (size_t i = 0; i < j->nout; i++) {
            *p++ = ',';
            p = fmt_sci(p, x[i]);
            *p++ = ',';
            p = fmt_sci(p, v[i]);
            *p++ = ',';
            p = fmt_sci(p, a[i]);
        }
        *p++ = '\n';
    }
    j->len = (size_t)(p - j->text);
    return NULL;
}

static void *csv_helper(void *arg)
{
    csv_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (!w->job_ready && !w->quit)
            pthread_cond_wait(&w->cv, &w->mu);
        if (w->quit)
            break;
        w->job_ready = 0;
        pthread_mutex_unlock(&w->mu);
        fmt_rows(&w->job[0]);
        pthread_mutex_lock(&w->mu);
        w->job_done = 1;
        pthread_cond_broadcast(&w->cv);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

/* Longest text of one number (-1.234567891e-308) plus comma, generously. */
#define CSV_MAXFIELD 24

modal_sim_csv *modal_sim_csv_create(FILE *f, const char *const *names, size_t nout)
{
    if (!f || nout == 0)
        return NULL;
    pthread_once(&p10_once, p10_fill);
    csv_writer *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->f = f;
    w->nout = nout;
    w->ncol = 1 + 3 * nout;
    w->vals[0] = malloc(CSV_CHUNK * w->ncol * sizeof(double));
    w->vals[1] = malloc(CSV_CHUNK * w->ncol * sizeof(double));
    size_t rowlen = w->ncol * CSV_MAXFIELD + 2;
    w->text[0] = malloc((size_t)(CSV_SPLIT * CSV_CHUNK + 2) * rowlen);
    w->text[1] = malloc((size_t)((1.0 - CSV_SPLIT) * CSV_CHUNK + 2) * rowlen);
    if (!w->vals[0] || !w->vals[1] || !w->text[0] || !w->text[1]) {
        modal_sim_csv_destroy(w);
        return NULL;
    }
    if (pthread_mutex_init(&w->mu, NULL) == 0) {
        if (pthread_cond_init(&w->cv, NULL) == 0) {
            w->has_thread = pthread_create(&w->th, NULL, csv_helper, w) == 0;
            if (!w->has_thread)
                pthread_cond_destroy(&w->cv);
        }
        if (!w->has_thread)
            pthread_mutex_destroy(&w->mu);
    }
    if (names) {
        if (fputs("time_s", f) == EOF)
            w->failed = 1;
        for (size_t i = 0; i < nout; i++)
            if (fprintf(f, ",%s_x,%s_v,%s_a", names[i], names[i], names[i]) < 0)
                w->failed = 1;
        if (fputc('\n', f) == EOF)
            w->failed = 1;
    }
    return w;
}

void modal_sim_csv_destroy(modal_sim_csv *w)
{
    if (!w)
        return;
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        w->quit = 1;
        pthread_cond_broadcast(&w->cv);
        pthread_mutex_unlock(&w->mu);
        pthread_join(w->th, NULL);
        pthread_cond_destroy(&w->cv);
        pthread_mutex_destroy(&w->mu);
    }
    free(w->vals[0]);
    free(w->vals[1]);
    free(w->text[0]);
    free(w->text[1]);
    free(w);
}

/* Wait for the pending chunk and write it. */
static void csv_drain(csv_writer *w)
{
    if (!w->pending)
        return;
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        while (!w->job_done)
            pthread_cond_wait(&w->cv, &w->mu);
        pthread_mutex_unlock(&w->mu);
    }
    for (int k = 0; k < 2; k++)
        if (w->job[k].len && fwrite(w->job[k].text, 1, w->job[k].len, w->f) != w->job[k].len)
            w->failed = 1;
    w->pending = 0;
}

/* Hand the filled buffer over: helper formats the first part, the caller
 * the rest; the next rows go to the other buffer. */
static void csv_dispatch(csv_writer *w, int wait)
{
    csv_drain(w);
    if (w->nrow == 0)
        return;
    const double *v = w->vals[w->cur];
    size_t h = (size_t)(CSV_SPLIT * (double)w->nrow);
    w->job[0] = (fmt_job){v, h, w->ncol, w->nout, w->text[0], 0};
    w->job[1] = (fmt_job){v + h * w->ncol, w->nrow - h, w->ncol, w->nout, w->text[1], 0};
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        w->job_done = 0;
        w->job_ready = 1;
        pthread_cond_broadcast(&w->cv);
        pthread_mutex_unlock(&w->mu);
    } else {
        fmt_rows(&w->job[0]);
    }
    fmt_rows(&w->job[1]);
    w->pending = 1;
    w->cur ^= 1;
    w->nrow = 0;
    if (wait)
        csv_drain(w);
}

static void csv_flush(csv_writer *w) { csv_dispatch(w, 1); }

int modal_sim_csv_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                         const double *a, size_t nout)
{
    (void)k;
    csv_writer *w = ctx;
    if (nout != w->nout)
        return 1;
    double *row = w->vals[w->cur] + w->nrow * w->ncol;
    row[0] = t;
    memcpy(row + 1, x, nout * sizeof(double));
    memcpy(row + 1 + nout, v, nout * sizeof(double));
    memcpy(row + 1 + 2 * nout, a, nout * sizeof(double));
    if (++w->nrow == CSV_CHUNK)
        csv_dispatch(w, 0);
    return w->failed;
}

int modal_sim_csv_finish(modal_sim_csv *w)
{
    csv_flush(w);
    if (fflush(w->f) != 0)
        w->failed = 1;
    return w->failed ? MODAL_EIO : MODAL_OK;
}

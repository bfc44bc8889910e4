/* sim.c - time-domain runs by exact exponential integration (contract in
 * modal/sim.h): create/destroy, the state matrices and their discretization,
 * the choice of propagator and stepper, and the output matrices.  The other
 * files of the simulation are listed in sim_impl.h. */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal/expm.h"
#include "sim_impl.h"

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
    free(s->Cout); free(s->out_force); free(s->Xb); free(s->Yb); free(s->tb);
    free(s->zin); free(s->zout);
    free(s->z);
    free(s->nl_dof); free(s->nl_coef); free(s->nl_nterm); free(s->nl_road);
    free(s->nl_kc); free(s->nl_ds); free(s->Bx);
    free(s->rn); free(s->rE); free(s->zE); free(s->zT); free(s->zl); free(s->ux);
    free(s->z1); free(s->zh);
    for (int i = 0; i < NL_CACHE; i++) {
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

/* The sizes and road geometry of s from m and opts. */
static int sim_setup(modal_sim *s, const modal_model *m, const modal_sim_opts *opts,
                     modal_error *err)
{
    s->opts = *opts;
    s->n = m->n;
    s->ns = 2 * m->n;
    s->dt = opts->dt;
    s->hold = opts->hold;
    s->nsamp = (size_t)llround(opts->duration / opts->dt) + 1;
    s->mnl = opts->nonlinear ? modal_sim_nl_count(m) : 0;
    s->in.speed = opts->speed;
    s->in.dt = opts->dt;
    for (int r = 0; r < NR; r++)
        s->in.side[r] = m->road_side[r];
    return modal_model_road_delays(m, opts->speed, s->in.delay, err);
}

/* The matrices and workspaces, each sized once: the output block and the
 * exponential's workspace for the joint input [u; r] of a nonlinear run. */
static int sim_alloc(modal_sim *s)
{
    size_t ns = s->ns, nx = ns + 2 * NR, nb = nx + s->mnl;
    s->A = malloc(ns * ns * sizeof(double));
    s->B = malloc(ns * NR * sizeof(double));
    s->P = malloc(s->n * NR * sizeof(double));
    s->F = malloc(ns * nx * sizeof(double));
    s->Phi_h = malloc(ns * ns * sizeof(double));
    s->G1_h = malloc(ns * NR * sizeof(double));
    s->G2_h = malloc(ns * NR * sizeof(double));
    s->Xb = malloc(nb * BLOCK * sizeof(double));
    s->tb = malloc(BLOCK * sizeof(double));
    s->zin = malloc(nx * sizeof(double));
    s->zout = malloc(nx * sizeof(double));
    s->z = malloc(nx * sizeof(double));
    s->ew = modal_expm_work_create(ns + 2 * (NR + s->mnl));
    if (!s->A || !s->B || !s->P || !s->F || !s->Phi_h || !s->G1_h || !s->G2_h || !s->Xb ||
        !s->tb || !s->zin || !s->zout || !s->z || !s->ew)
        return MODAL_ENOMEM;
    return MODAL_OK;
}

/* A propagator is trusted when the fixed point of its map under a constant
 * road is within PROP_RTOL of the static response (sim_check.c): both are
 * exact in exact arithmetic.  The paper's vehicle gives ~1e-13 (dense) and
 * ~1e-12 (modal); a wheel of 1e-4 kg 1.2e-5 and 3.3e-6 (its dense run's peak
 * is then off by 1e-4, the modal one's by 1e-6), of 1e-5 kg 3e-4 and 5e-4
 * (peaks off by 1 % and 0.06 %).  The summaries print 5 digits: two trusted
 * propagators agree in their final values to about 2 PROP_RTOL. */
#define PROP_RTOL 1e-5

static void error_text(double e, double rcond, char *buf, size_t cap)
{
    if (isfinite(e))
        snprintf(buf, cap, "%.2g", e);
    else
        snprintf(buf, cap, "no basis: its eigenvectors' rcond is %.2g", rcond);
}

/* MODAL_EINPUT: the propagator asked for (or, for AUTO, each) is not
 * accurate; the message says by how much, and what is. */
static int refuse(modal_error *err, int want, int dense_ok, int modal_ok, double e_dense,
                  double e_modal, double rcond)
{
    char d[96], md[96];
    error_text(e_dense, rcond, d, sizeof d);
    error_text(e_modal, rcond, md, sizeof md);
    if ((want == MODAL_PROP_MODAL && dense_ok) || (want == MODAL_PROP_DENSE && modal_ok)) {
        int modal = want == MODAL_PROP_MODAL; /* the other one is accurate */
        const char *name = modal ? "modal" : "dense", *other = modal ? "dense" : "modal";
        return modal_error_set(err, MODAL_EINPUT, "sim: the %s propagator is inaccurate for "
                               "this model (the steady state of its map under a constant road "
                               "is off the static response by %s, relative, where %g is "
                               "needed; the %s one's by %s): use the %s propagator", name,
                               modal ? md : d, PROP_RTOL, other, modal ? d : md, other);
    }
    return modal_error_set(err, MODAL_EINPUT, "sim: neither propagator is accurate for this "
                           "model: the steady state of their maps under a constant road is off "
                           "the static response by %s (dense) and %s (modal), relative, where "
                           "%g is needed; its time scales span more than double precision "
                           "resolves at this step (check for very light masses or very stiff "
                           "springs)", d, md, PROP_RTOL);
}

/* The stepper: nonlinear (always the dense propagator), else MODAL unless
 * asked for DENSE or (AUTO) the modal one is not accurate (its eigenvector
 * basis ill-conditioned, or its steady state off: sim_check.c), DENSE
 * then if it is accurate.  A propagator asked for by name, or (AUTO) both,
 * that is not accurate is refused (MODAL_EINPUT): never two answers. */
static int choose_stepper(modal_sim *s, const modal_model *m, modal_error *err)
{
    s->prop = MODAL_PROP_DENSE;
    s->stepper = &modal_sim_stepper_dense;
    int want = s->opts.nonlinear ? MODAL_PROP_DENSE : s->opts.propagator;
    int free_body = !m->static_solved; /* no static response to check against */
    double e_dense = 0.0, e_modal = INFINITY;
    if (!free_body && modal_sim_steady_error(s, m, MODAL_PROP_DENSE, &e_dense) == MODAL_ENOMEM)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    int dense_ok = free_body || e_dense <= PROP_RTOL, modal_ok = 0;
    if (want != MODAL_PROP_DENSE || !dense_ok) { /* the modal one, or what to advise */
        int st = modal_sim_modal_init(s, err);
        if (st == MODAL_ENOMEM)
            return st;
        if (st == MODAL_OK && !free_body &&
            modal_sim_steady_error(s, m, MODAL_PROP_MODAL, &e_modal) == MODAL_ENOMEM)
            return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        modal_ok = st == MODAL_OK && (free_body || e_modal <= PROP_RTOL);
    }
    modal_error_clear(err);
    if ((want == MODAL_PROP_MODAL && !modal_ok) || (want != MODAL_PROP_MODAL && !dense_ok &&
                                                    (want == MODAL_PROP_DENSE || !modal_ok)))
        return refuse(err, want, dense_ok, modal_ok, e_dense, e_modal, s->rcond);
    if (s->opts.nonlinear) {
        s->stepper = &modal_sim_stepper_nonlinear;
        return modal_sim_nl_init(s, m, err);
    }
    if (want != MODAL_PROP_DENSE && modal_ok) {
        s->prop = MODAL_PROP_MODAL;
        s->stepper = &modal_sim_stepper_modal;
    }
    return MODAL_OK;
}

/* Every DOF as an output. */
static int default_outputs(modal_sim *s, modal_error *err)
{
    int *all = malloc(s->n * sizeof(int));
    if (!all)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    for (size_t i = 0; i < s->n; i++)
        all[i] = (int)i;
    int st = modal_sim_set_outputs(s, all, s->n, err);
    free(all);
    return st;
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
    if (sim_setup(s, m, opts, err) != MODAL_OK)
        goto fail;
    if (sim_alloc(s) != MODAL_OK) {
        modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
        goto fail;
    }
    if (build_state(s, m, err) != MODAL_OK || build_dense(s, err) != MODAL_OK)
        goto fail;
    if (choose_stepper(s, m, err) != MODAL_OK)
        goto fail;
    if (default_outputs(s, err) != MODAL_OK)
        goto fail;
    return s;
fail:
    modal_sim_destroy(s);
    return NULL;
}

/* No row (a watched output's v and a). */
#define NO_ROW ((size_t)-1)

/* Rows rx, rv, ra (x, v, a; rv and ra may be NO_ROW) of DOF q in C (ny x nx,
 * column-major) over [z; u; u'; r]. */
static void output_rows(const modal_sim *s, double *C, size_t ny, size_t rx, size_t rv,
                        size_t ra, size_t q)
{
    size_t n = s->n, ns = s->ns;
    C[q * ny + rx] = 1.0;                   /* x = q */
    if (rv == NO_ROW)
        return;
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

enum { ROW_X = 0, ROW_V = 1, ROW_A = 2 };

/* C row `row` += c times the x, v or a row of DOF q (as output_rows). */
static void add_dof_row(const modal_sim *s, double *C, size_t ny, size_t row, size_t q,
                        int which, double c)
{
    size_t n = s->n, ns = s->ns;
    if (which == ROW_X) {
        C[q * ny + row] += c;
        return;
    }
    if (which == ROW_V) {
        C[(n + q) * ny + row] += c;
        for (size_t r = 0; r < NR; r++)
            C[(ns + r) * ny + row] += c * s->P[r * n + q];
        return;
    }
    for (size_t j = 0; j < ns; j++)
        C[j * ny + row] += c * s->A[j * ns + n + q];
    for (size_t r = 0; r < NR; r++) {
        C[(ns + r) * ny + row] += c * s->B[r * ns + n + q];
        C[(ns + NR + r) * ny + row] += c * s->P[r * n + q];
    }
    for (size_t e = 0; e < s->mnl; e++)
        C[(ns + 2 * NR + e) * ny + row] += c * s->Bx[(NR + e) * ns + n + q];
}

static int unit_row(const modal_output *y)
{
    return y->nterm == 1 && y->cq[0] == 1.0 && y->cv[0] == 0.0 && y->road < 0;
}

/* Rows rx, rv, ra of output row y: x its value; v and a its derivatives
 * unless it has velocity or road terms (a force), which would need u'', or
 * they are NO_ROW. */
static void combined_rows(const modal_sim *s, double *C, size_t ny, size_t rx, size_t rv,
                          size_t ra, const modal_output *y)
{
    size_t ns = s->ns;
    int derivs = y->road < 0 && rv != NO_ROW;
    for (int t = 0; t < y->nterm; t++) {
        size_t q = (size_t)y->term_dof[t];
        derivs &= y->cv[t] == 0.0;
        add_dof_row(s, C, ny, rx, q, ROW_X, y->cq[t]);
        if (y->cv[t] != 0.0)
            add_dof_row(s, C, ny, rx, q, ROW_V, y->cv[t]);
    }
    if (y->road >= 0) {
        C[(ns + (size_t)y->road) * ny + rx] += y->du;
        C[(ns + NR + (size_t)y->road) * ny + rx] += y->dv;
    }
    for (int t = 0; derivs && t < y->nterm; t++) {
        add_dof_row(s, C, ny, rv, (size_t)y->term_dof[t], ROW_V, y->cq[t]);
        add_dof_row(s, C, ny, ra, (size_t)y->term_dof[t], ROW_A, y->cq[t]);
    }
}

/* The output matrix for DOFs (dof) or rows (rows, if not NULL), the last
 * nwatch of them watched. */
static int set_rows(modal_sim *s, const int *dof, const modal_output *rows, size_t nout,
                    size_t nwatch, modal_error *err)
{
    if (nout == 0 || nwatch >= nout)
        return modal_error_set(err, MODAL_EINPUT, nout == 0 ? "sim: no outputs"
                                                            : "sim: every output watched");
    for (size_t i = 0; i < nout; i++) {
        if (rows) {
            int st = modal_output_check(&rows[i], s->n, err);
            if (st != MODAL_OK)
                return st;
        } else if (dof[i] < 0 || (size_t)dof[i] >= s->n) {
            return modal_error_set(err, MODAL_EINPUT, "sim: output DOF %d out of range", dof[i]);
        }
    }
    size_t nx = s->ns + 2 * NR + s->mnl, nsum = nout - nwatch, ny = nout + 2 * nsum;
    double *C = calloc(ny * nx, sizeof(double));
    double *Y = malloc(ny * BLOCK * sizeof(double));
    unsigned char *force = calloc(nout, 1);
    if (!C || !Y || !force)
        goto nomem;
    for (size_t i = 0; i < nout; i++) { /* the layout of sim_row */
        size_t rv = i < nsum ? nout + i : NO_ROW, ra = i < nsum ? nout + nsum + i : NO_ROW;
        force[i] = rows && rows[i].kind == MODAL_OUTPUT_FORCE;
        if (!rows)
            output_rows(s, C, ny, i, rv, ra, (size_t)dof[i]);
        else if (unit_row(&rows[i])) /* a DOF: the same bits as by index */
            output_rows(s, C, ny, i, rv, ra, (size_t)rows[i].term_dof[0]);
        else
            combined_rows(s, C, ny, i, rv, ra, &rows[i]);
    }
    if (s->prop == MODAL_PROP_MODAL && modal_sim_modal_outputs(s, C, ny) != MODAL_OK)
        goto nomem;
    free(s->Cout); free(s->Yb); free(s->out_force);
    s->Cout = C;
    s->Yb = Y;
    s->out_force = force;
    s->nout = nout;
    s->nwatch = nwatch;
    return MODAL_OK;
nomem:
    free(C); free(Y); free(force);
    return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
}

int modal_sim_set_outputs(modal_sim *s, const int *dof, size_t nout, modal_error *err)
{
    if (!dof && nout > 0)
        return modal_error_set(err, MODAL_EINPUT, "sim: no outputs");
    return set_rows(s, dof, NULL, nout, 0, err);
}

int modal_sim_set_output_rows(modal_sim *s, const modal_output *rows, size_t nout,
                              modal_error *err)
{
    return modal_sim_set_output_rows_watched(s, rows, nout, 0, err);
}

int modal_sim_set_output_rows_watched(modal_sim *s, const modal_output *rows, size_t nout,
                                      size_t nwatch, modal_error *err)
{
    if (!rows && nout > 0)
        return modal_error_set(err, MODAL_EINPUT, "sim: no outputs");
    return set_rows(s, NULL, rows, nout, nwatch, err);
}

int modal_sim_state_space(const modal_sim *s, const int *dof, size_t nout, double *A,
                          double *B, double *C, double *D, double *E, modal_error *err)
{
    if (nout == 0)
        return modal_error_set(err, MODAL_EINPUT, "sim: no outputs");
    for (size_t i = 0; i < nout; i++)
        if (dof[i] < 0 || (size_t)dof[i] >= s->n)
            return modal_error_set(err, MODAL_EINPUT, "sim: output DOF %d out of range", dof[i]);
    size_t ns = s->ns, nx = ns + 2 * NR + s->mnl, ny = 3 * nout;
    double *R = calloc(ny * nx, sizeof(double)); /* the output rows in state coordinates */
    if (!R)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    for (size_t i = 0; i < nout; i++)
        output_rows(s, R, ny, i, nout + i, 2 * nout + i, (size_t)dof[i]);
    memcpy(A, s->A, ns * ns * sizeof(double));
    memcpy(B, s->B, ns * NR * sizeof(double));
    /* rows x of all outputs, v of all, a of all -> x, v, a of each output */
    for (size_t i = 0; i < nout; i++)
        for (size_t k = 0; k < 3; k++) {
            size_t from = k * nout + i, to = 3 * i + k;
            for (size_t j = 0; j < ns; j++)
                C[j * ny + to] = R[j * ny + from];
            for (size_t r = 0; r < NR; r++) {
                D[r * ny + to] = R[(ns + r) * ny + from];
                E[r * ny + to] = R[(ns + NR + r) * ny + from];
            }
        }
    free(R);
    return MODAL_OK;
}

size_t modal_sim_nout(const modal_sim *s) { return s->nout; }
size_t modal_sim_nsamples(const modal_sim *s) { return s->nsamp; }
size_t modal_sim_nstates(const modal_sim *s) { return s->ns; }
int modal_sim_propagator(const modal_sim *s) { return s->prop; }


/* frf.c - the workspace of the frequency response, the checks every call
 * makes, ratios of responses (contract in modal/frf.h; the methods are in
 * frf_modal.c and frf_direct.c, see frf_impl.h). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frf_impl.h"

#define UNIT_ROUNDOFF (DBL_EPSILON / 2.0)

/* ---- workspace ------------------------------------------------------- */

modal_frf_ws *modal_frf_ws_create(size_t n, size_t nout)
{
    if (n == 0 || nout == 0)
        return NULL;
    modal_frf_ws *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    size_t ns = 2 * n, nb = 2 * FRF_BLOCK, nsp = (ns + LANES - 1) / LANES * LANES;
    ws->n = n;
    ws->nout = nout;
    ws->rtol = MODAL_FRF_RTOL;
    ws->ns = ns;
    ws->nsp = nsp;
    ws->Mc = malloc(n * n * sizeof *ws->Mc);
    ws->F = malloc(n * 2 * MODAL_NROAD * sizeof *ws->F);
    ws->G0 = malloc(ns * MAX_COLS * sizeof *ws->G0);
    ws->G1 = malloc(ns * MAX_COLS * sizeof *ws->G1);
    ws->gr = malloc(2 * nsp * MAX_COLS * sizeof *ws->gr);
    ws->gi = malloc(2 * nsp * MAX_COLS * sizeof *ws->gi);
    ws->lr = malloc(nsp * sizeof *ws->lr);
    ws->li = malloc(nsp * sizeof *ws->li);
    ws->kap = malloc(nsp * sizeof *ws->kap);
    ws->ar = malloc(nsp * sizeof *ws->ar);
    ws->ai = malloc(nsp * sizeof *ws->ai);
    ws->pr = malloc(nsp * sizeof *ws->pr);
    ws->pi = malloc(nsp * sizeof *ws->pi);
    ws->Vq = malloc(nout * ns * sizeof *ws->Vq);
    ws->vqa = malloc(nout * ns * sizeof *ws->vqa);
    ws->ya = malloc(ns * nb * sizeof *ws->ya);
    ws->xa = malloc(nout * nb * sizeof *ws->xa);
    ws->Y = malloc(ns * nb * sizeof *ws->Y);
    ws->X = malloc(nout * nb * sizeof *ws->X);
    ws->Z = malloc(n * n * sizeof *ws->Z);
    ws->R = malloc(n * 2 * sizeof *ws->R);
    ws->ipiv = malloc(n * sizeof *ws->ipiv);
    ws->perm = malloc(n * sizeof *ws->perm);
    ws->cstart = malloc((n + 1) * sizeof *ws->cstart);
    ws->Zb = malloc(n * n * sizeof *ws->Zb);
    ws->Rb = malloc(n * (n + 2) * sizeof *ws->Rb);
    ws->Xs = malloc(n * n * sizeof *ws->Xs);
    ws->ys = malloc(n * 2 * sizeof *ws->ys);
    ws->Sb = malloc(n * n * sizeof *ws->Sb);
    ws->rows = malloc(nout * sizeof *ws->rows);
    if (!ws->rows || !ws->Mc || !ws->F || !ws->G0 || !ws->G1 || !ws->gr || !ws->gi || !ws->lr ||
        !ws->li || !ws->kap ||
        !ws->ar || !ws->ai || !ws->pr || !ws->pi || !ws->Vq || !ws->vqa || !ws->ya || !ws->xa ||
        !ws->Y || !ws->X || !ws->Z || !ws->R || !ws->ipiv || !ws->perm || !ws->cstart ||
        !ws->Zb || !ws->Rb || !ws->Xs || !ws->ys || !ws->Sb) {
        modal_frf_ws_destroy(ws);
        return NULL;
    }
    return ws;
}

int modal_frf_ws_set_rtol(modal_frf_ws *ws, double rtol, modal_error *err)
{
    if (!ws)
        return modal_error_set(err, MODAL_EINPUT, "frf: missing workspace");
    if (!isfinite(rtol) || !(rtol > 0.0))
        return modal_error_set(err, MODAL_EINPUT, "frf: rtol must be finite and > 0, got %g",
                               rtol);
    ws->rtol = rtol;
    return MODAL_OK;
}

void modal_frf_ws_destroy(modal_frf_ws *ws)
{
    if (!ws)
        return;
    free(ws->Mc);
    free(ws->F);
    free(ws->G0);
    free(ws->G1);
    free(ws->gr);
    free(ws->gi);
    free(ws->lr);
    free(ws->li);
    free(ws->kap);
    free(ws->ar);
    free(ws->ai);
    free(ws->pr);
    free(ws->pi);
    free(ws->Vq);
    free(ws->vqa);
    free(ws->ya);
    free(ws->xa);
    free(ws->Y);
    free(ws->X);
    free(ws->Z);
    free(ws->R);
    free(ws->ipiv);
    free(ws->perm);
    free(ws->cstart);
    free(ws->Zb);
    free(ws->Rb);
    free(ws->Xs);
    free(ws->ys);
    free(ws->Sb);
    free(ws->rows);
    free(ws);
}

/* ---- shared checks ------------------------------------------------------ */

int modal_frf_check_spec(const modal_model *m, const modal_frf_spec *spec, const double *f_hz,
                         size_t nf, const double complex *H, const modal_frf_ws *ws,
                         modal_error *err)
{
    if (!m || !spec || !ws || (nf > 0 && (!f_hz || !H)))
        return modal_error_set(err, MODAL_EINPUT, "frf: missing argument");
    if (m->n == 0 || m->n > ws->n)
        return modal_error_set(err, MODAL_EINPUT, "frf: model has %zu DOFs, workspace room for %zu",
                               m->n, ws->n);
    if (spec->nout == 0 || (!spec->out_dof && !spec->out) || spec->nout > ws->nout)
        return modal_error_set(err, MODAL_EINPUT, "frf: %zu outputs, workspace room for %zu",
                               spec->nout, ws->nout);
    for (size_t o = 0; o < spec->nout; o++) {
        if (spec->out) {
            int st = modal_output_check(&spec->out[o], m->n, err);
            if (st != MODAL_OK)
                return st;
        } else if (spec->out_dof[o] < 0 || (size_t)spec->out_dof[o] >= m->n) {
            return modal_error_set(err, MODAL_EINPUT, "frf: output DOF %d out of range 0..%zu",
                                   spec->out_dof[o], m->n - 1);
        }
    }
    if (modal_frf_ninputs(spec->road_case) == 0)
        return modal_error_set(err, MODAL_EINPUT, "frf: unknown road case %d", spec->road_case);
    if (spec->deriv < MODAL_DISP || spec->deriv > MODAL_ACC)
        return modal_error_set(err, MODAL_EINPUT, "frf: deriv must be 0, 1 or 2, got %d",
                               spec->deriv);
    const double *tau = spec->delay ? spec->delay : m->road_delay;
    for (int r = 0; r < MODAL_NROAD; r++)
        if (!isfinite(tau[r]) || tau[r] < 0.0)
            return modal_error_set(err, MODAL_EINPUT, "frf: wheel %d delay %g s must be >= 0",
                                   r + 1, tau[r]);
    for (size_t k = 0; k < nf; k++)
        if (!isfinite(f_hz[k]) || f_hz[k] < 0.0)
            return modal_error_set(err, MODAL_EINPUT, "frf: frequency %g Hz must be finite, >= 0",
                                   f_hz[k]);
    return MODAL_OK;
}

#define CHECK_STACK_N 40 /* 39 DOFs: wheels, body, seats, occupants */

int modal_frf_check_conditioning(const modal_model *m, double rtol, modal_error *err)
{
    size_t n = m->n;
    /* the models of modal_model_create fit on the stack, so that a sweep
     * checks every option without touching the heap (hence the _work calls) */
    double Sbuf[CHECK_STACK_N * CHECK_STACK_N] = {0}, dbuf[4 * CHECK_STACK_N] = {0};
    lapack_int ibuf[CHECK_STACK_N] = {0};
    int heap = n > CHECK_STACK_N;
    double *S = heap ? malloc(n * n * sizeof *S) : Sbuf;
    double *d = heap ? malloc(4 * n * sizeof *d) : dbuf; /* scaling, then LAPACK work */
    lapack_int *iw = heap ? malloc(n * sizeof *iw) : ibuf;
    int st = MODAL_OK;
    if (!S || !d || !iw) {
        st = modal_error_set(err, MODAL_ENOMEM, "frf: out of memory");
        goto cleanup;
    }
    for (size_t i = 0; i < n; i++)
        d[i] = m->K[i + n * i] > 0.0 ? 1.0 / sqrt(m->K[i + n * i]) : 1.0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            S[i + n * j] = d[i] * m->K[i + n * j] * d[j];
    lapack_int ln = (lapack_int)n;
    double anorm = LAPACKE_dlansy_work(LAPACK_COL_MAJOR, '1', 'L', ln, S, ln, d + n);
    double rcond = 0.0;
    if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', ln, S, ln) == 0 &&
        LAPACKE_dpocon_work(LAPACK_COL_MAJOR, 'L', ln, S, ln, anorm, &rcond, d + n, iw) == 0 &&
        UNIT_ROUNDOFF / rcond > rtol) /* not definite (a free body): the solves say so */
        st = modal_error_set(err, MODAL_EINPUT, "frf: the stiffness matrix is too ill-conditioned "
                             "for a response to %.0e (condition number %.2g after scaling: "
                             "its stiffnesses span too many orders of magnitude for double "
                             "precision, a very stiff spring beside soft ones)", rtol, 1.0 / rcond);
cleanup:
    if (heap) {
        free(S);
        free(d);
        free(iw);
    }
    return st;
}

void modal_frf_make_cols(const modal_model *m, const modal_frf_spec *spec, frf_cols *cols)
{
    const double *tau = spec->delay ? spec->delay : m->road_delay;
    cols->nc = 0;
    cols->ninp = modal_frf_ninputs(spec->road_case);
    for (int r = 0; r < MODAL_NROAD; r++) {
        int t = spec->road_case == MODAL_ROAD_SAME ? 0 : (m->road_side[r] ? 1 : 0);
        size_t c = 0;
        while (c < cols->nc && !(cols->input[c] == t && cols->tau[c] == tau[r]))
            c++;
        if (c == cols->nc) {
            cols->input[c] = t;
            cols->tau[c] = tau[r];
            cols->nc++;
        }
        cols->col_of_wheel[r] = (int)c;
    }
}

const modal_output *modal_frf_rows(const modal_frf_spec *spec, modal_frf_ws *ws)
{
    if (spec->out)
        return spec->out;
    for (size_t o = 0; o < spec->nout; o++) {
        modal_output *y = &ws->rows[o];
        memset(y, 0, sizeof *y);
        y->kind = MODAL_OUTPUT_DOF;
        y->dof = y->term_dof[0] = spec->out_dof[o];
        y->nterm = 1;
        y->cq[0] = 1.0;
        y->road = -1;
    }
    return ws->rows;
}

const double *modal_frf_delays(const modal_model *m, const modal_frf_spec *spec)
{
    return spec->delay ? spec->delay : m->road_delay;
}

double complex modal_frf_road_term(const modal_output *y, const frf_cols *cols,
                                   const double *tau, double w, size_t t)
{
    if (y->road < 0 || (size_t)cols->input[cols->col_of_wheel[y->road]] != t)
        return 0.0;
    return (y->du + I * w * y->dv) * cexp(-I * w * tau[y->road]);
}

/* The first term sets the value, so a unit row gives its DOF's bits. */
void modal_frf_rows_apply(const modal_model *m, const modal_frf_spec *spec,
                          const modal_output *rows, const frf_cols *cols, double w,
                          const double complex *X, double complex *Hk)
{
    size_t n = m->n, ninp = cols->ninp;
    const double *tau = modal_frf_delays(m, spec);
    double complex d = modal_frf_deriv_factor(spec->deriv, w);
    for (size_t o = 0; o < spec->nout; o++) {
        const modal_output *y = &rows[o];
        for (size_t t = 0; t < ninp; t++) {
            double complex x = 0.0;
            for (int k = 0; k < y->nterm; k++) {
                double complex xq = X[(size_t)y->term_dof[k] + n * t];
                /* real times complex: componentwise (C11 G.5.1), exact for 1 */
                double complex v = y->cq[k] * xq;
                if (y->cv[k] != 0.0)
                    v += (I * w * y->cv[k]) * xq;
                x = k == 0 ? v : x + v;
            }
            if (y->road >= 0)
                x += modal_frf_road_term(y, cols, tau, w, t);
            Hk[o * ninp + t] = d * x;
        }
    }
}

size_t modal_frf_fallbacks(const modal_frf_ws *ws)
{
    return ws ? ws->nfallback : 0;
}

void modal_frf_ratio(const double complex *H, size_t nf, size_t nout, size_t ninputs, size_t oa,
                     size_t ob, double complex *R)
{
    for (size_t k = 0; k < nf; k++)
        for (size_t t = 0; t < ninputs; t++) {
            double complex a = H[(k * nout + oa) * ninputs + t];
            double complex b = H[(k * nout + ob) * ninputs + t];
            R[k * ninputs + t] = b == 0.0 ? NAN : a / b;
        }
}


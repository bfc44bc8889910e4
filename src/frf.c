/* frf.c - frequency response to road input by modal superposition over the
 * damped complex modes and by a direct complex solve (contract in
 * modal_frf.h).
 *
 * Modal form.  With x = [q; q'] the state equation is
 *     x' = A x + [0; M^-1 (K_t u + C_t u')],   A = V diag(l) V^-1,
 * so for a harmonic road u_r = e^{-i w tau_r} U_t (wheel r on input t)
 *     q(w) = sum_j V_qj / (i w - l_j) * sum_c (G0_jc + i w G1_jc) e^{-i w tau_c} U_t
 * where c runs over the (input, delay) groups of wheels and
 *     G0 = V^-1[:, n:2n] M^-1 K_t P_c,   G1 = V^-1[:, n:2n] M^-1 C_t P_c.
 * G0, G1 are computed once per call (O(n^2)); each frequency then costs one
 * complex reciprocal per mode, and the sum over modes for all
 * outputs is one cblas_zgemm per block of frequencies.  The delay enters
 * exactly as the phase factor; nothing is approximated.
 */
#include "modal_frf.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559
#define FRF_BLOCK 64      /* frequencies per zgemm */
#define MAX_COLS MODAL_NROAD /* (input, delay) groups: at most one per wheel */
#define LANES 4           /* mode loops run in fixed blocks of 4 so that they vectorize */

struct modal_frf_ws {
    size_t n, nout, ns;      /* capacity: DOFs, outputs, states 2n */
    size_t nsp;              /* ns rounded up to LANES: stride of the split arrays */
    size_t nsc;              /* states of the current call rounded up to LANES */
    double *Mc;              /* n x n copy of M (Cholesky factor) */
    double *F;               /* n x 2 NROAD: M^-1 [K_t C_t] */
    double complex *G0, *G1; /* ns x MAX_COLS mode-input projections */
    double *gr, *gi;         /* the same split: [G0 | G1] re and im, 2 ns MAX_COLS */
    double *lr, *li;         /* ns eigenvalues, re and im */
    double *ar, *ai;         /* ns accumulators of one modal coordinate */
    double *pr, *pi;         /* ns, 1 / (i w - l_j) */
    double complex *Vq;      /* nout x ns rows of V for the outputs */
    double complex *Y;       /* ns x (FRF_BLOCK * 2) modal coordinates */
    double complex *X;       /* nout x (FRF_BLOCK * 2) responses */
    double complex *Z;       /* n x n dynamic stiffness (direct) */
    double complex *R;       /* n x 2 right-hand sides (direct) */
    lapack_int *ipiv;        /* n */
};

/* The (input, delay) groups of the four wheels. */
typedef struct frf_cols {
    size_t nc, ninp;
    int input[MAX_COLS];     /* input of group c */
    double tau[MAX_COLS];    /* delay of group c (s) */
    int col_of_wheel[MODAL_NROAD];
} frf_cols;

/* ---- names and grids ------------------------------------------------- */

int modal_road_case_lookup(const char *name)
{
    if (!name)
        return -1;
    if (strcmp(name, "same") == 0)
        return MODAL_ROAD_SAME;
    if (strcmp(name, "independent") == 0)
        return MODAL_ROAD_INDEPENDENT;
    return -1;
}

const char *modal_road_case_name(int road_case)
{
    switch (road_case) {
    case MODAL_ROAD_SAME: return "same";
    case MODAL_ROAD_INDEPENDENT: return "independent";
    default: return NULL;
    }
}

size_t modal_frf_ninputs(int road_case)
{
    switch (road_case) {
    case MODAL_ROAD_SAME: return 1;
    case MODAL_ROAD_INDEPENDENT: return 2;
    default: return 0;
    }
}

int modal_frf_spacing_lookup(const char *name)
{
    if (!name)
        return -1;
    if (strcmp(name, "log") == 0)
        return MODAL_SPACING_LOG;
    if (strcmp(name, "lin") == 0)
        return MODAL_SPACING_LIN;
    if (strcmp(name, "third-octave") == 0)
        return MODAL_SPACING_THIRD;
    return -1;
}

/* Band numbers x of the third-octave centres 10^(x/10) in [fmin, fmax]; a
 * band whose nominal value is an endpoint (6.3 for 6.30957) is inside. */
static void third_octave_range(double fmin, double fmax, long *x0, long *x1)
{
    const double slack = 0.05; /* in tenths of a decade, ~1.2 % in f */
    *x0 = (long)ceil(10.0 * log10(fmin) - slack);
    *x1 = (long)floor(10.0 * log10(fmax) + slack);
}

static int grid_args_ok(int spacing, double fmin, double fmax, size_t points)
{
    if (!isfinite(fmin) || !isfinite(fmax) || fmin < 0.0 || fmin >= fmax)
        return 0;
    if (spacing == MODAL_SPACING_LIN)
        return points >= 2;
    if (fmin <= 0.0)
        return 0;
    if (spacing == MODAL_SPACING_LOG)
        return points >= 2;
    return spacing == MODAL_SPACING_THIRD;
}

size_t modal_frf_grid_size(int spacing, double fmin, double fmax, size_t points)
{
    if (!grid_args_ok(spacing, fmin, fmax, points))
        return 0;
    if (spacing != MODAL_SPACING_THIRD)
        return points;
    long x0, x1;
    third_octave_range(fmin, fmax, &x0, &x1);
    return x1 >= x0 ? (size_t)(x1 - x0 + 1) : 0;
}

int modal_frf_grid(int spacing, double fmin, double fmax, size_t points, double *f_hz,
                   size_t cap, size_t *nf, modal_error *err)
{
    if (nf)
        *nf = 0;
    if (spacing < MODAL_SPACING_LOG || spacing > MODAL_SPACING_THIRD)
        return modal_error_set(err, MODAL_EINPUT, "--spacing: unknown spacing %d", spacing);
    if (!isfinite(fmin) || !isfinite(fmax) || fmin < 0.0)
        return modal_error_set(err, MODAL_EINPUT, "--fmin/--fmax: expected finite frequencies >= 0 Hz");
    if (fmin >= fmax)
        return modal_error_set(err, MODAL_EINPUT, "--fmin %g must be below --fmax %g", fmin, fmax);
    if (spacing != MODAL_SPACING_LIN && fmin <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "--fmin must be > 0 Hz for %s spacing",
                               spacing == MODAL_SPACING_LOG ? "log" : "third-octave");
    if (spacing != MODAL_SPACING_THIRD && points < 2)
        return modal_error_set(err, MODAL_EINPUT, "--points: expected at least 2, got %zu", points);
    size_t count = modal_frf_grid_size(spacing, fmin, fmax, points);
    if (count == 0)
        return modal_error_set(err, MODAL_EINPUT,
                               "--fmin %g / --fmax %g: no one-third-octave band centre inside", fmin,
                               fmax);
    if (!f_hz || cap < count)
        return modal_error_set(err, MODAL_EINPUT, "frequency grid needs %zu points, room for %zu",
                               count, cap);
    if (spacing == MODAL_SPACING_THIRD) {
        long x0, x1;
        third_octave_range(fmin, fmax, &x0, &x1);
        for (long x = x0; x <= x1; x++)
            f_hz[x - x0] = pow(10.0, (double)x / 10.0);
    } else {
        double ratio = fmax / fmin, step = (fmax - fmin) / (double)(count - 1);
        for (size_t k = 0; k < count; k++) {
            double t = (double)k / (double)(count - 1);
            f_hz[k] = spacing == MODAL_SPACING_LOG ? fmin * pow(ratio, t) : fmin + step * (double)k;
        }
        f_hz[0] = fmin;
        f_hz[count - 1] = fmax;
    }
    if (nf)
        *nf = count;
    return MODAL_OK;
}

double modal_frf_third_octave_nominal(double f_hz)
{
    /* ISO 266 R10 preferred numbers, one per band of a decade. */
    static const double r10[10] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
    if (!(f_hz > 0.0) || !isfinite(f_hz))
        return f_hz;
    double xb = 10.0 * log10(f_hz);
    long x = lround(xb);
    if (fabs(xb - (double)x) > 0.01)
        return f_hz;
    long m = ((x % 10) + 10) % 10, decade = (x - m) / 10;
    return r10[m] * pow(10.0, (double)decade);
}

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
    ws->ar = malloc(nsp * sizeof *ws->ar);
    ws->ai = malloc(nsp * sizeof *ws->ai);
    ws->pr = malloc(nsp * sizeof *ws->pr);
    ws->pi = malloc(nsp * sizeof *ws->pi);
    ws->Vq = malloc(nout * ns * sizeof *ws->Vq);
    ws->Y = malloc(ns * nb * sizeof *ws->Y);
    ws->X = malloc(nout * nb * sizeof *ws->X);
    ws->Z = malloc(n * n * sizeof *ws->Z);
    ws->R = malloc(n * 2 * sizeof *ws->R);
    ws->ipiv = malloc(n * sizeof *ws->ipiv);
    if (!ws->Mc || !ws->F || !ws->G0 || !ws->G1 || !ws->gr || !ws->gi || !ws->lr || !ws->li ||
        !ws->ar || !ws->ai || !ws->pr || !ws->pi || !ws->Vq || !ws->Y || !ws->X || !ws->Z ||
        !ws->R || !ws->ipiv) {
        modal_frf_ws_destroy(ws);
        return NULL;
    }
    return ws;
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
    free(ws->ar);
    free(ws->ai);
    free(ws->pr);
    free(ws->pi);
    free(ws->Vq);
    free(ws->Y);
    free(ws->X);
    free(ws->Z);
    free(ws->R);
    free(ws->ipiv);
    free(ws);
}

/* ---- shared checks ------------------------------------------------------ */

static int check_spec(const modal_model *m, const modal_frf_spec *spec, const double *f_hz,
                      size_t nf, const double complex *H, const modal_frf_ws *ws,
                      modal_error *err)
{
    if (!m || !spec || !ws || (nf > 0 && (!f_hz || !H)))
        return modal_error_set(err, MODAL_EINPUT, "frf: missing argument");
    if (m->n == 0 || m->n > ws->n)
        return modal_error_set(err, MODAL_EINPUT, "frf: model has %zu DOFs, workspace room for %zu",
                               m->n, ws->n);
    if (spec->nout == 0 || !spec->out_dof || spec->nout > ws->nout)
        return modal_error_set(err, MODAL_EINPUT, "frf: %zu outputs, workspace room for %zu",
                               spec->nout, ws->nout);
    for (size_t o = 0; o < spec->nout; o++)
        if (spec->out_dof[o] < 0 || (size_t)spec->out_dof[o] >= m->n)
            return modal_error_set(err, MODAL_EINPUT, "frf: output DOF %d out of range 0..%zu",
                                   spec->out_dof[o], m->n - 1);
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

/* Group wheels by (input, delay): wheels on one input with equal delay share
 * a phase factor. */
static void make_cols(const modal_model *m, const modal_frf_spec *spec, frf_cols *cols)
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

/* (i w)^deriv */
static double complex deriv_factor(int deriv, double w)
{
    switch (deriv) {
    case MODAL_VEL: return I * w;
    case MODAL_ACC: return -w * w;
    default: return 1.0;
    }
}

/* ---- modal superposition ---------------------------------------------- */

/* F = M^-1 [K_t C_t] by Cholesky. */
static int mass_solve(const modal_model *m, modal_frf_ws *ws, modal_error *err)
{
    size_t n = m->n;
    memcpy(ws->Mc, m->M, n * n * sizeof *ws->Mc);
    memcpy(ws->F, m->Kt, n * MODAL_NROAD * sizeof *ws->F);
    memcpy(ws->F + n * MODAL_NROAD, m->Ct, n * MODAL_NROAD * sizeof *ws->F);
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', (lapack_int)n, 2 * MODAL_NROAD, ws->Mc,
                                    (lapack_int)n, ws->F, (lapack_int)n);
    if (info > 0)
        return modal_error_set(err, MODAL_ESINGULAR,
                               "frf: mass matrix is not positive definite (a zero mass?)");
    if (info < 0)
        return modal_error_lapack(err, "LAPACKE_dposv (mass matrix)", (int)info);
    return MODAL_OK;
}

/* G0, G1 (ns x nc) and the output rows Vq of V. */
static void project_modes(const modal_model *m, const modal_modes *md, const modal_frf_spec *spec,
                          const frf_cols *cols, modal_frf_ws *ws)
{
    size_t n = m->n, ns = 2 * n, nout = spec->nout;
    memset(ws->G0, 0, ns * MAX_COLS * sizeof *ws->G0);
    memset(ws->G1, 0, ns * MAX_COLS * sizeof *ws->G1);
    for (int r = 0; r < MODAL_NROAD; r++) {
        const double *fk = ws->F + n * (size_t)r, *fc = ws->F + n * (size_t)(MODAL_NROAD + r);
        double complex *g0 = ws->G0 + ns * (size_t)cols->col_of_wheel[r];
        double complex *g1 = ws->G1 + ns * (size_t)cols->col_of_wheel[r];
        for (size_t i = 0; i < n; i++) {
            if (fk[i] == 0.0 && fc[i] == 0.0)
                continue; /* a tyre acts on its wheel only: skip the zeros */
            const double complex *vcol = md->Vinv + ns * (n + i);
            for (size_t j = 0; j < ns; j++) {
                g0[j] += vcol[j] * fk[i];
                g1[j] += vcol[j] * fc[i];
            }
        }
    }
    for (size_t j = 0; j < ns; j++)
        for (size_t o = 0; o < nout; o++)
            ws->Vq[o + nout * j] = md->V[(size_t)spec->out_dof[o] + ns * j];
    /* Split real/imaginary copies for the per-frequency loop, padded to
     * nsp with modes of zero input (pole -1, never singular): plain real
     * arithmetic in fixed blocks vectorizes and avoids the NaN checks of C
     * complex products. */
    size_t nsp = ws->nsp;
    ws->nsc = (ns + LANES - 1) / LANES * LANES;
    memset(ws->gr, 0, 2 * nsp * MAX_COLS * sizeof *ws->gr);
    memset(ws->gi, 0, 2 * nsp * MAX_COLS * sizeof *ws->gi);
    for (size_t c = 0; c < cols->nc; c++)
        for (size_t j = 0; j < ns; j++) {
            ws->gr[nsp * c + j] = creal(ws->G0[ns * c + j]);
            ws->gi[nsp * c + j] = cimag(ws->G0[ns * c + j]);
            ws->gr[nsp * (MAX_COLS + c) + j] = creal(ws->G1[ns * c + j]);
            ws->gi[nsp * (MAX_COLS + c) + j] = cimag(ws->G1[ns * c + j]);
        }
    for (size_t j = 0; j < ws->nsc; j++) {
        ws->lr[j] = j < ns ? creal(md->lambda[j]) : -1.0;
        ws->li[j] = j < ns ? cimag(md->lambda[j]) : 0.0;
    }
}

/* p_j = 1 / (i w - l_j) for the padded modes; MODAL_ESINGULAR if a pole
 * lies on i w (an undamped mode hit exactly). */
static int reciprocals(const modal_frf_ws *ws, double w, double *restrict pr,
                       double *restrict pi)
{
    const double *restrict lr = ws->lr, *restrict li = ws->li;
    int hit = 0;
    for (size_t j0 = 0; j0 < ws->nsc; j0 += LANES)
        for (size_t j = j0; j < j0 + LANES; j++) {
            double dr = -lr[j], di = w - li[j], d2 = dr * dr + di * di;
            hit |= d2 == 0.0;
            double inv = 1.0 / d2;
            pr[j] = dr * inv;
            pi[j] = -di * inv;
        }
    return hit ? MODAL_ESINGULAR : MODAL_OK;
}

/* a += (g0 + g1 h) e for group c:  the input projection at one frequency. */
static void accumulate(const modal_frf_ws *ws, size_t c, double er, double ei, double hr,
                       double hi, double *restrict ar, double *restrict ai)
{
    size_t nsp = ws->nsp;
    const double *restrict g0r = ws->gr + nsp * c, *restrict g0i = ws->gi + nsp * c;
    const double *restrict g1r = ws->gr + nsp * (MAX_COLS + c);
    const double *restrict g1i = ws->gi + nsp * (MAX_COLS + c);
    for (size_t j0 = 0; j0 < ws->nsc; j0 += LANES)
        for (size_t j = j0; j < j0 + LANES; j++) {
            ar[j] += g0r[j] * er - g0i[j] * ei + g1r[j] * hr - g1i[j] * hi;
            ai[j] += g0r[j] * ei + g0i[j] * er + g1r[j] * hi + g1i[j] * hr;
        }
}

/* Modal coordinates for nb frequencies into Y (ns x nb*ninp):
 *     y_j = sum_c (G0_jc + i w G1_jc) e^{-i w tau_c} / (i w - l_j). */
static int modal_coords(const frf_cols *cols, const double *f_hz, size_t nb, modal_frf_ws *ws,
                        size_t ns, modal_error *err)
{
    size_t ninp = cols->ninp;
    double *ar = ws->ar, *ai = ws->ai, *pr = ws->pr, *pi = ws->pi;
    for (size_t k = 0; k < nb; k++) {
        double w = TWO_PI * f_hz[k];
        if (reciprocals(ws, w, pr, pi) != MODAL_OK) /* shared by the inputs */
            return modal_error_set(err, MODAL_ESINGULAR,
                                   "frf: %g Hz is an undamped natural frequency", f_hz[k]);
        for (size_t t = 0; t < ninp; t++) {
            memset(ar, 0, ws->nsc * sizeof *ar);
            memset(ai, 0, ws->nsc * sizeof *ai);
            for (size_t c = 0; c < cols->nc; c++) {
                if ((size_t)cols->input[c] != t)
                    continue;
                /* e = e^{-i w tau}; h = i w e */
                double er = cos(w * cols->tau[c]), ei = -sin(w * cols->tau[c]);
                accumulate(ws, c, er, ei, -w * ei, w * er, ar, ai);
            }
            double *y = (double *)(ws->Y + ns * (k * ninp + t)); /* C11 6.2.5p13: re, im */
            for (size_t j = 0; j < ns; j++) {
                y[2 * j] = ar[j] * pr[j] - ai[j] * pi[j];
                y[2 * j + 1] = ar[j] * pi[j] + ai[j] * pr[j];
            }
        }
    }
    return MODAL_OK;
}

int modal_frf_modal(const modal_model *m, const modal_modes *md, const modal_frf_spec *spec,
                    const double *f_hz, size_t nf, double complex *H, modal_frf_ws *ws,
                    modal_error *err)
{
    int st = check_spec(m, spec, f_hz, nf, H, ws, err);
    if (st != MODAL_OK)
        return st;
    if (!md || !md->lambda || !md->V || !md->Vinv || md->ns != 2 * m->n)
        return modal_error_set(err, MODAL_EINPUT,
                               "frf: modes lack the damped decomposition of this model");
    st = mass_solve(m, ws, err);
    if (st != MODAL_OK)
        return st;
    frf_cols cols;
    make_cols(m, spec, &cols);
    project_modes(m, md, spec, &cols, ws);

    size_t ns = 2 * m->n, nout = spec->nout, ninp = cols.ninp;
    const double complex one = 1.0, zero = 0.0;
    for (size_t k0 = 0; k0 < nf; k0 += FRF_BLOCK) {
        size_t nb = nf - k0 < FRF_BLOCK ? nf - k0 : FRF_BLOCK;
        st = modal_coords(&cols, f_hz + k0, nb, ws, ns, err);
        if (st != MODAL_OK)
            return st;
        /* X = Vq Y: outputs x (frequency, input) */
        cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)nout, (int)(nb * ninp),
                    (int)ns, &one, ws->Vq, (int)nout, ws->Y, (int)ns, &zero, ws->X, (int)nout);
        for (size_t k = 0; k < nb; k++) {
            double complex d = deriv_factor(spec->deriv, TWO_PI * f_hz[k0 + k]);
            for (size_t o = 0; o < nout; o++)
                for (size_t t = 0; t < ninp; t++)
                    H[((k0 + k) * nout + o) * ninp + t] = d * ws->X[o + nout * (k * ninp + t)];
        }
    }
    return MODAL_OK;
}

/* ---- direct solve ------------------------------------------------------ */

int modal_frf_direct(const modal_model *m, const modal_frf_spec *spec, const double *f_hz,
                     size_t nf, double complex *H, modal_frf_ws *ws, modal_error *err)
{
    int st = check_spec(m, spec, f_hz, nf, H, ws, err);
    if (st != MODAL_OK)
        return st;
    frf_cols cols;
    make_cols(m, spec, &cols);
    const double *tau = spec->delay ? spec->delay : m->road_delay;
    size_t n = m->n, nout = spec->nout, ninp = cols.ninp;

    for (size_t k = 0; k < nf; k++) {
        double w = TWO_PI * f_hz[k];
        for (size_t i = 0; i < n * n; i++)
            ws->Z[i] = (m->K[i] - w * w * m->M[i]) + I * (w * m->C[i]);
        memset(ws->R, 0, n * ninp * sizeof *ws->R);
        for (int r = 0; r < MODAL_NROAD; r++) {
            double complex e = cexp(-I * w * tau[r]);
            double complex *rhs = ws->R + n * (size_t)cols.input[cols.col_of_wheel[r]];
            for (size_t i = 0; i < n; i++)
                rhs[i] += (m->Kt[i + n * (size_t)r] + I * w * m->Ct[i + n * (size_t)r]) * e;
        }
        lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)ninp, ws->Z,
                                        (lapack_int)n, ws->ipiv, ws->R, (lapack_int)n);
        if (info > 0)
            return modal_error_set(err, MODAL_ESINGULAR,
                                   "frf: dynamic stiffness singular at %g Hz", f_hz[k]);
        if (info < 0)
            return modal_error_lapack(err, "LAPACKE_zgesv", (int)info);
        double complex d = deriv_factor(spec->deriv, w);
        for (size_t o = 0; o < nout; o++)
            for (size_t t = 0; t < ninp; t++)
                H[(k * nout + o) * ninp + t] = d * ws->R[(size_t)spec->out_dof[o] + n * t];
    }
    return MODAL_OK;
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

/* ---- named outputs ------------------------------------------------------- */

static int add_output(modal_frf_output *out, size_t cap, size_t *n, const char *name, int dof,
                      int ref, modal_error *err)
{
    if (*n >= cap)
        return modal_error_set(err, MODAL_EINPUT, "--outputs: more than %zu outputs", cap);
    snprintf(out[*n].name, sizeof out[*n].name, "%s", name);
    out[*n].dof = dof;
    out[*n].ref = ref;
    (*n)++;
    return MODAL_OK;
}

/* One entry of the list: a DOF name, an alias, or seat_to_headN. */
static int resolve_one(const modal_model *m, const char *name, modal_frf_output *out, size_t cap,
                       size_t *n, modal_error *err)
{
    static const char s2h[] = "seat_to_head";
    if (strncmp(name, s2h, sizeof s2h - 1) == 0) {
        const char *num = name + sizeof s2h - 1;
        char seat[MODAL_FRF_NAME_MAX], head[MODAL_FRF_NAME_MAX];
        snprintf(seat, sizeof seat, "seat%s", num);
        snprintf(head, sizeof head, "head%s", num);
        int a = modal_model_output_index(m, head), b = modal_model_output_index(m, seat);
        if (a >= 0 && b >= 0 && num[0])
            return add_output(out, cap, n, name, a, b, err);
    } else {
        int d = modal_model_output_index(m, name);
        if (d >= 0)
            return add_output(out, cap, n, name, d, -1, err);
    }
    return modal_error_set(err, MODAL_EINPUT,
                           "--outputs: unknown output '%s' (expected a DOF name such as seat1, "
                           "head2, body_bounce, pitch, roll, p1_thorax, seat_to_head1, or all)",
                           name);
}

int modal_frf_parse_outputs(const modal_model *m, const char *list, modal_frf_output *out,
                            size_t cap, size_t *nout, modal_error *err)
{
    size_t n = 0;
    int st = MODAL_OK;
    *nout = 0;
    if (!m || !out)
        return modal_error_set(err, MODAL_EINPUT, "--outputs: missing argument");
    if (!list || !list[0]) {
        int dof[3 * MODAL_NSEATS + 3];
        const char *names[3 * MODAL_NSEATS + 3];
        size_t k = modal_model_named_outputs(m, dof, names, sizeof dof / sizeof dof[0]);
        for (size_t i = 0; i < k && st == MODAL_OK; i++)
            st = add_output(out, cap, &n, names[i], dof[i], -1, err);
    } else if (strcmp(list, "all") == 0) {
        for (size_t i = 0; i < m->n && st == MODAL_OK; i++)
            st = add_output(out, cap, &n, m->dofs[i].name, (int)i, -1, err);
    } else {
        const char *p = list;
        while (st == MODAL_OK) {
            const char *e = strchr(p, ',');
            size_t len = e ? (size_t)(e - p) : strlen(p);
            char name[MODAL_FRF_NAME_MAX];
            if (len == 0 || len >= sizeof name)
                return modal_error_set(err, MODAL_EINPUT,
                                       "--outputs '%s': empty or overlong name in the list", list);
            memcpy(name, p, len);
            name[len] = '\0';
            st = resolve_one(m, name, out, cap, &n, err);
            if (!e)
                break;
            p = e + 1;
        }
    }
    if (st == MODAL_OK)
        *nout = n;
    return st;
}

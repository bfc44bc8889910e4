/* fastride.c - the per-option evaluation of a sweep's fast path
 * (lib/sweep_eval.c decides when it applies); contract in fastride_impl.h.
 *
 * What it does, per option (model m built as today):
 * 1. Mirror split.  The candidate map pairs corner a with 5 - a (the DOF
 *    table's instance numbers: wheels, seats, occupant parts); body DOFs map
 *    to themselves with the sign their couplings show (roll -1).  The car is
 *    split only if M, K, C, K_t, C_t are mirror images exactly (entries that
 *    are their own image with sign -1, pitch-roll, must vanish to 1e-14 of
 *    their diagonal: assembly rounding) and mirrored tyres have the same
 *    delay and opposite tracks.  Otherwise the whole model is used.  Halves:
 *    q = T y with columns e_i + s_i e_Pi (symmetric: 20 DOFs) and
 *    e_i - s_i e_Pi (antisymmetric: 19); T^T M T stays diagonal.  One profile
 *    excites the symmetric half only; independent tracks L, R excite the
 *    halves with (L + R)/2 and (L - R)/2, uncorrelated, PSD G/2 each.
 * 2. Frequencies: LAPACKE_dsygvd on each half (or on the whole model), the
 *    vectors mapped back (phi = T y), merged by w^2, clustered and labelled by
 *    modal_modes_energy as modal_modes_create_undamped does, so the lowest
 *    bounce, seat and head modes are the modes the whole problem labels.
 * 3. Response without the damped eigensolution: each system is body
 *    (bounce, pitch, roll) + nodes coupled to it (wheels, seats) + leaves
 *    below one node (occupants).  A leaf is condensed onto its seat by its
 *    own damped modes with the seat clamped (2 x 7 states, LAPACKE_dgeev,
 *    zgetrf/zgetrs on the coupling only):
 *        rho(s) = C^T M^-1 C + sum_j r_j / (s - l_j),  T_o(s) = sum_j t_oj / (s - l_j),
 *    tabulated on the grid and kept while the leaf's matrices are bit-equal
 *    (a seat or suspension sweep builds one table for the whole sweep).
 *    Nodes are scalars, Z_a = k + i w c - w^2 m - sum rho; the body matrix
 *    S = Z_SS - sum z z^T / Z_a is 2 x 2 (symmetric half), 1 x 1 (roll) or
 *    3 x 3 (whole model), solved for 64 frequencies at a time as one
 *    LAPACKE_zgtsv system (3 x 3: one coordinate eliminated first where
 *    partial pivoting would take it first at every frequency of the block,
 *    else LAPACKE_zgbsv); back-substitution gives every output row.
 * 4. Integrals on the grid of modal_comfort_evaluate (1025-point Simpson in
 *    ln f), weights quad G(f) w^(2d) |W|^2 tabulated per road and per
 *    (derivative, weighting); channels equal up to sign (seat1, seat4 on a
 *    half) are computed once.  Any output row (DOF, floor, seat travel,
 *    suspension, tyre force with its road term) costs one pass over the grid.
 *
 * Accuracy (tests/unit/test_fastride.c; 3000 random cars here: seat,
 * suspension, tyre stiffness and damping, light damping, seat and occupant
 * masses, cushion, empty seats, one seat different, unequal tracks, 3-50 m/s,
 * both road cases): a_w and r.m.s. within 3e-11 of modal_comfort_evaluate;
 * the frequencies: the same modes always, within 5e-12 on the halves (2 of
 * 18000 values differ in the 10th digit of %.10g), bit for bit with
 * MODAL_FASTRIDE_FULLMODES or on an asymmetric car (the same dsygvd call);
 * floor, seat travel, suspension, tyre force, pitch, roll within 1e-8 of
 * the dense direct solve (asserted; measured ~1e-12).
 *
 * Cost per option, instructions (callgrind, steady state; the option
 * benchmark timing one evaluation) and median wall time on the shared 2-core VM, one thread,
 * parameters set + model built (0.63 M, 29 us) included:
 *   today, modal_sweep_evaluate                          37.5 M   2.7-4.8 ms
 *     of it dsygvd 39 + labels 1.7 M, dgeev 78 + V^-1 + matching 24.9 M,
 *     modal FRF and integral 10.3 M
 *   prototype, frequencies + seat/head a_w (symmetric)    3.5 M   0.24 ms
 *     of it split + dsygvd 20 + 19 + labels 1.2 M, response 1.7 M
 *   + floor, roll, pitch, seat travel, suspension, tyre    4.3 M   0.31 ms
 *   independent tracks (both halves excited)               4.4 M   0.35 ms
 *   frequencies by dsygvd 39 (bit-equal, FULLMODES)        4.4 M   0.36 ms
 *   asymmetric car (seat.2.stiffness), whole model         6.7 M   0.49 ms
 *   occupant varied (its table rebuilt every option)       4.8 M   0.34 ms
 * No allocation per call (valgrind: the same 119 allocations for 1 and 20
 * evaluations); about 1.6 MB per workspace, allocated at create.
 *
 * In the sweep (sweep_eval.c: FULLMODES, then the damping ratios of the
 * damped modes by modal_fastride_min_damping, which decide whether the
 * grid resolves every mode): 8.1 M instructions per option of a seat sweep
 * (callgrind, 100 -> 1000 options of a one-thread sweep): this
 * evaluation 3.75 M, the damped eigenvalues of the halves (dgeev without
 * vectors, 40 and 38 states) 3.6 M, the model 0.57 M.  For the damping a
 * bound without eigenvalues was tried and is not used: Gershgorin discs of
 * the quadratic problem in the undamped modal basis (lambda^2 + lambda
 * Phi^T C Phi + Omega^2) give a lower bound (c_kk - sum_j |c_kj|) / 2 w_k
 * on the damping ratio near mode k, negative for 20 of the paper car's 39
 * modes (its occupants' damping is far from proportional), so it would
 * send every option to dgeev anyway.
 *
 * Measured and not taken:
 *   - dgeev on the symmetric half only (40 states) through the existing
 *     modal path (modal_fastride_half_model + modal_modes_create +
 *     modal_comfort_evaluate): 11.0 M, 3.4x better than today, 3x worse
 *     than skipping the damped eigensolution.
 *   - occupant tables by LAPACKE_zgesv per frequency instead of the
 *     occupant's modes: 15.5 M against 4.8 M when the occupant varies
 *     (kept for a defective occupant, V^-1 condition < 1e-12).
 *   - 3 x 3 body blocks always by zgbsv (per-column BLAS calls): 10.8 M
 *     against 6.7 M with the first elimination; same numbers to 1e-11.
 *   - fewer frequencies: against a 32769-point reference, 1025-point
 *     Simpson errs by <= 1.2e-8, but by 5e-7 on a car with light seat,
 *     cushion and suspension damping; 513-point Simpson by up to 2e-4 and
 *     Gauss-Legendre 64 x 8 (512 points) by up to 9e-5 there (768 points:
 *     9e-7).  A coarser grid cannot hold 1e-6 of modal comfort's values
 *     for every car and would save at most half of the 1.7 M.
 *   - Woodbury updates of a base response for seat or damper changes: not
 *     built.  The response is 1.7 M of 3.5 M; an update still pays a small
 *     solve and the outputs per frequency (estimated ~0.5 M with the
 *     batched LAPACK solve), needs a base per sweep, a second code path and
 *     a guard for large updates, and leaves the frequencies (1.2 M) as
 *     they are: about a third off at best.
 *   - dsyevd on the mass-scaled K instead of dsygvd: 20 % less on the
 *     halves' modes, other rounding than modal_modes; -O3 instead of the
 *     build's -O2 (the block loops vectorize): 25 % less wall time per
 *     evaluation; neither is used.
 *
 * Design for the sweep (what a worker allocates once, what it calls):
 *   worker start:  ws = modal_fastride_ws_create(&opts.comfort, err)
 *                  (grid, Simpson weights, |W|^2, LAPACK work, tables);
 *                  one more on the 0.1-0.5 Hz Wf grid for MSDV if asked.
 *   per option:    p = base + option values; m = modal_model_create(p);
 *                  channels: seatN, headN a_w (Wk) as today, plus floorN
 *                  (Wk), roll, pitch (We), seat_travelN, suspensionN,
 *                  tyre_forceN (r.m.s.) only when the criteria ask for them
 *                  (rows from modal/outputs.h map 1:1 to modal_fastride_row);
 *                  modal_fastride_evaluate(ws, m, ch, nch, gd0, w, v, &res);
 *                  the criteria from res (SEAT %, total value, tyre load
 *                  ratio are ratios and sums of these).
 *   worker end:    modal_fastride_ws_destroy(ws).
 * The model build (0.63 M: DOF names by snprintf, the Newton statics,
 * calloc'd matrices) is now a fifth of an option and modal_sweep_validate
 * builds every model once more before the run; both are next in line.
 */
#include "fastride_impl.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/modes.h"
#include "modes_impl.h"

#define TWO_PI 6.283185307179586476925286766559
#define MAXN (MODAL_NWHEELS + 3 + MODAL_NSEATS * 8) /* DOFs of the full model */
#define MAXS 3                 /* separator (body) coordinates */
#define MAXNODE (MODAL_NWHEELS + MODAL_NSEATS) /* wheels and seats */
#define MAXLEAF (2 * MODAL_NSEATS) /* components below the nodes, per system */
#define LEAFN 8                /* DOFs of one such component (an occupant: 7) */
#define LEAFKEY (2 * LEAFN * LEAFN + 3 * LEAFN)
#define NCACHE 6               /* occupant tables kept per worker */
#define FB 64                  /* frequencies per block (loops of fixed length vectorize) */
#define MAXEXC 2               /* excitations of one system (left and right track) */
#define NSYS 3                 /* 0 symmetric half, 1 antisymmetric half, 2 whole model */
#define NPOOL 160              /* FB-long scratch arrays of one block */
#define CLUSTER_RTOL 1e-6      /* as modes.c: repeated frequency */
#define RIGID_RTOL 1e-9        /* as modes.c: rigid-body mode */
#define LEAF_RCOND 1e-12       /* as modes_damped.c: eigenvectors numerically defective */
#define MIRROR_ZERO 1e-14      /* a self-mirrored entry of odd sign is zero to this,
                                  relative to its diagonal: assembly rounding */

/* ---- data ---------------------------------------------------------------- */

/* A linear system on coordinates y: the mirror-symmetric or -antisymmetric
 * half of a model (q = T y) or the model itself (T = I).  M is diagonal. */
typedef struct fr_system {
    size_t n;
    double m[MAXN];
    double K[MAXN * MAXN], C[MAXN * MAXN];          /* n x n, leading dimension n */
    double Kt[MAXN * MODAL_NROAD], Ct[MAXN * MODAL_NROAD]; /* T^T K_t, T^T C_t */
    int group[MAXN];
    int coord[MAXN];  /* model DOF i -> coordinate, -1 where the system has none */
    double coef[MAXN];/* q_i = coef[i] y[coord[i]] */
    int bdof[MAXN][2];/* coordinate p: T e_p = sum_t bcoef[p][t] e_{bdof[p][t]} */
    double bcoef[MAXN][2];
    int nb[MAXN];
} fr_system;

/* A node: a coordinate outside the body coupled to it (a wheel, a seat). */
typedef struct fr_node {
    int p;
    double k, c, mass;                 /* diagonal of K, C, M */
    double kS[MAXS], cS[MAXS];         /* coupling to the body coordinates */
    double kt[MODAL_NROAD], ct[MODAL_NROAD]; /* road forces */
} fr_node;

/* A leaf: a connected component below one node (an occupant). */
typedef struct fr_leafplan {
    int node;
    size_t n;
    int p[LEAFN];    /* its coordinates */
    int entry;       /* cache entry in this evaluation */
} fr_leafplan;

/* The system as body + nodes + leaves, the order of the elimination. */
typedef struct fr_plan {
    size_t nS;
    int S[MAXS];
    size_t nnode;
    fr_node node[MAXNODE];
    size_t nleaf;
    fr_leafplan leaf[MAXLEAF];
    int role[MAXN];  /* 0 body, 1 node, 2 leaf */
    int idx[MAXN];   /* index among the body coordinates / nodes / leaves */
    int local[MAXN]; /* index inside its leaf */
} fr_plan;

/* A leaf's response functions on the grid (the occupant's dynamic stiffness
 * condensed onto its seat), kept while the leaf's matrices do not change:
 *     rho(s) = z^T Z_LL^-1 z,   T(s) = -Z_LL^-1 z,   z = K_La + s C_La,
 * from the leaf's own damped modes (2n states) as partial fractions
 *     rho(s) = C_La^T M^-1 C_La + sum_j r_j / (s - l_j),
 *     T_o(s) = sum_j t_oj / (s - l_j),
 * or, if its eigenvectors are defective, by a direct solve per frequency. */
typedef struct fr_leaf {
    int valid;
    unsigned long used;
    size_t n, nkey;
    double key[LEAFKEY];
    int direct;
    size_t np;
    double lr[2 * LEAFN], li[2 * LEAFN];   /* poles */
    double rr[2 * LEAFN], ri[2 * LEAFN];   /* residues of rho */
    double tr[LEAFN][2 * LEAFN], ti[LEAFN][2 * LEAFN]; /* residues of T_o */
    double rho_inf;
    unsigned have;  /* bit 0: rho tabulated; bit 1 + o: T_o */
    double *tab;    /* column c (0: rho, 1 + o: T_o): re at 2c nfp, im at (2c + 1) nfp */
} fr_leaf;

/* One excitation: a system under a road pattern; output PSDs add with factor. */
typedef struct fr_exc {
    int sys;
    double gain[MODAL_NROAD]; /* u_r = gain_r e^{-s tau_r} U */
    double factor;
} fr_exc;

struct modal_fastride_ws {
    modal_comfort_opts o;
    int method;
    size_t nf, nfp;               /* grid points, padded to a multiple of FB */
    double *f, *w, *quad;         /* Hz, rad/s, Simpson weights in ln f times f (0: pad) */
    double *pw[3];                /* w^(2 deriv) */
    double *w2[MODAL_NWEIGHTINGS];/* |W|^2, filled on first use */
    int w2_ok[MODAL_NWEIGHTINGS];
    double road_gd0, road_wav, road_v;
    int road_ok;
    double *road;                 /* quad G(f) */
    double *wt[3][MODAL_NWEIGHTINGS + 1]; /* quad G w^(2d) |W|^2 per (deriv, weighting + 1) */
    int wt_ok[3][MODAL_NWEIGHTINGS + 1];
    double tau[MODAL_NROAD];
    int tau_ok;
    double *er[MODAL_NROAD], *ei[MODAL_NROAD]; /* e^{-i w tau_r} */
    fr_system sys[NSYS];
    fr_plan plan[NSYS];
    fr_leaf leaf[NCACHE];
    unsigned long clock;
    /* undamped modes */
    double *A, *B, *eval[NSYS], *evec[NSYS], *phi, *energy;
    double f_hz[MAXN];
    int cluster[MAXN], group[MAXN], order_sys[MAXN], order_col[MAXN];
    double *lwork;
    lapack_int *liwork, nlwork, nliwork;
    /* leaf modes */
    double *la, *lwr, *lwi, *lvr, *lrw;
    double complex *lv, *llu, *lrhs, *lzw;
    lapack_int *lipiv;
    /* one block of frequencies */
    double *pool;
    double complex *gd, *gdl, *gdu, *gb, *gab;
    lapack_int *gipiv;
    double acc[MODAL_FASTRIDE_MAXCH], accu[MODAL_FASTRIDE_MAXCH];
    /* damped eigenvalues of the last evaluation's systems (resolution check) */
    int last_split, last_ok;
    double *da, *dwr, *dwi;
};

/* ---- workspace ------------------------------------------------------------- */

/* The grid of modal_comfort_evaluate (comfort.c): log-spaced, Simpson in
 * ln f, exact end points; padded with weight 0 to whole blocks. */
static void make_grid(modal_fastride_ws *ws)
{
    size_t nf = ws->nf;
    double x0 = log(ws->o.fmin), h = (log(ws->o.fmax) - x0) / (double)(nf - 1);
    for (size_t k = 0; k < ws->nfp; k++) {
        size_t kk = k < nf ? k : nf - 1;
        double f = kk == 0 ? ws->o.fmin : kk == nf - 1 ? ws->o.fmax : exp(x0 + h * (double)kk);
        double s = (k == 0 || k == nf - 1) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        ws->f[k] = f;
        ws->w[k] = TWO_PI * f;
        ws->quad[k] = k < nf ? s * h / 3.0 * exp(x0 + h * (double)k) : 0.0;
        ws->pw[0][k] = 1.0;
        ws->pw[1][k] = ws->w[k] * ws->w[k];
        ws->pw[2][k] = ws->pw[1][k] * ws->pw[1][k];
    }
}

/* LAPACK work sizes for every call of an evaluation, once. */
static int lapack_sizes(modal_fastride_ws *ws)
{
    double wq = 0.0, d = 0.0;
    lapack_int iq = 0, n = MAXN, ns = 2 * LEAFN;
    if (LAPACKE_dsygvd_work(LAPACK_COL_MAJOR, 1, 'V', 'L', n, &d, n, &d, n, &d, &wq, -1, &iq,
                            -1) != 0)
        return MODAL_EINTERNAL;
    ws->nlwork = (lapack_int)wq;
    ws->nliwork = iq;
    if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', ns, &d, ns, &d, &d, NULL, 1, &d, ns, &wq,
                           -1) != 0)
        return MODAL_EINTERNAL;
    if ((lapack_int)wq > ws->nlwork)
        ws->nlwork = (lapack_int)wq;
    lapack_int nd = 2 * MAXN;
    if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', nd, &d, nd, &d, &d, NULL, 1, NULL, 1, &wq,
                           -1) != 0)
        return MODAL_EINTERNAL;
    if ((lapack_int)wq > ws->nlwork)
        ws->nlwork = (lapack_int)wq;
    return MODAL_OK;
}

static int alloc_ws(modal_fastride_ws *ws)
{
    size_t nfp = ws->nfp, nn = MAXN * MAXN, ns = 2 * LEAFN;
    int ok = 1;
#define GRAB(p, count) ok &= ((p) = calloc((count), sizeof *(p))) != NULL
    GRAB(ws->f, nfp);
    GRAB(ws->w, nfp);
    GRAB(ws->quad, nfp);
    GRAB(ws->road, nfp);
    for (int d = 0; d < 3; d++) {
        GRAB(ws->pw[d], nfp);
        for (int g = 0; g <= MODAL_NWEIGHTINGS; g++)
            GRAB(ws->wt[d][g], nfp);
    }
    for (int g = 0; g < MODAL_NWEIGHTINGS; g++)
        GRAB(ws->w2[g], nfp);
    for (int r = 0; r < MODAL_NROAD; r++) {
        GRAB(ws->er[r], nfp);
        GRAB(ws->ei[r], nfp);
    }
    for (int c = 0; c < NCACHE; c++)
        GRAB(ws->leaf[c].tab, 2 * (1 + LEAFN) * nfp);
    GRAB(ws->A, nn);
    GRAB(ws->B, nn);
    for (int h = 0; h < NSYS; h++) {
        GRAB(ws->eval[h], MAXN);
        GRAB(ws->evec[h], nn);
    }
    GRAB(ws->phi, nn);
    GRAB(ws->energy, MAXN * MODAL_NGROUPS);
    GRAB(ws->lwork, (size_t)ws->nlwork);
    GRAB(ws->liwork, (size_t)ws->nliwork);
    GRAB(ws->la, ns * ns);
    GRAB(ws->lwr, ns);
    GRAB(ws->lwi, ns);
    GRAB(ws->lvr, ns * ns);
    GRAB(ws->lrw, 2 * ns);
    GRAB(ws->lv, ns * ns);
    GRAB(ws->llu, ns * ns);
    GRAB(ws->lrhs, ns * 2);
    GRAB(ws->lzw, 2 * ns);
    GRAB(ws->lipiv, ns);
    GRAB(ws->pool, (size_t)NPOOL * FB);
    GRAB(ws->gd, MAXS * FB);
    GRAB(ws->gdl, MAXS * FB);
    GRAB(ws->gdu, MAXS * FB);
    GRAB(ws->gb, MAXS * FB * MAXEXC);
    GRAB(ws->gab, 7 * MAXS * FB);
    GRAB(ws->gipiv, MAXS * FB);
    GRAB(ws->da, 4 * nn);
    GRAB(ws->dwr, 2 * MAXN);
    GRAB(ws->dwi, 2 * MAXN);
#undef GRAB
    return ok ? MODAL_OK : MODAL_ENOMEM;
}

modal_fastride_ws *modal_fastride_ws_create(const modal_comfort_opts *o, modal_error *err)
{
    if (modal_comfort_opts_check(o, err) != MODAL_OK)
        return NULL;
    modal_fastride_ws *ws = calloc(1, sizeof *ws);
    if (!ws) {
        modal_error_set(err, MODAL_ENOMEM, "out of memory for the fast evaluation");
        return NULL;
    }
    ws->o = *o;
    ws->nf = o->points;
    ws->nfp = (o->points + FB - 1) / FB * FB;
    if (lapack_sizes(ws) != MODAL_OK || alloc_ws(ws) != MODAL_OK) {
        modal_fastride_ws_destroy(ws);
        modal_error_set(err, MODAL_ENOMEM, "out of memory for the fast evaluation");
        return NULL;
    }
    make_grid(ws);
    return ws;
}

void modal_fastride_ws_destroy(modal_fastride_ws *ws)
{
    if (!ws)
        return;
    free(ws->f);
    free(ws->w);
    free(ws->quad);
    free(ws->road);
    for (int d = 0; d < 3; d++) {
        free(ws->pw[d]);
        for (int g = 0; g <= MODAL_NWEIGHTINGS; g++)
            free(ws->wt[d][g]);
    }
    for (int g = 0; g < MODAL_NWEIGHTINGS; g++)
        free(ws->w2[g]);
    for (int r = 0; r < MODAL_NROAD; r++) {
        free(ws->er[r]);
        free(ws->ei[r]);
    }
    for (int c = 0; c < NCACHE; c++)
        free(ws->leaf[c].tab);
    free(ws->A);
    free(ws->B);
    for (int h = 0; h < NSYS; h++) {
        free(ws->eval[h]);
        free(ws->evec[h]);
    }
    free(ws->phi);
    free(ws->energy);
    free(ws->lwork);
    free(ws->liwork);
    free(ws->la);
    free(ws->lwr);
    free(ws->lwi);
    free(ws->lvr);
    free(ws->lrw);
    free(ws->lv);
    free(ws->llu);
    free(ws->lrhs);
    free(ws->lzw);
    free(ws->lipiv);
    free(ws->pool);
    free(ws->gd);
    free(ws->gdl);
    free(ws->gdu);
    free(ws->gb);
    free(ws->gab);
    free(ws->gipiv);
    free(ws->da);
    free(ws->dwr);
    free(ws->dwi);
    free(ws);
}

void modal_fastride_set_method(modal_fastride_ws *ws, int method)
{
    if (!ws)
        return;
    ws->method = method & (MODAL_FASTRIDE_NOSPLIT | MODAL_FASTRIDE_FULLMODES |
                           MODAL_FASTRIDE_LEAF_DIRECT | MODAL_FASTRIDE_BAND);
    for (int c = 0; c < NCACHE; c++)
        ws->leaf[c].valid = 0;
}

/* ---- the mirror split -------------------------------------------------------- */

/* The mirror image of DOF i by the corner numbering of the model's DOF table
 * (MODEL-NOTES.md: 1 front left, 2 rear left, 3 rear right, 4 front right,
 * so corner a <-> 5 - a); body DOFs (instance 0) are their own image. */
static int mirror_candidate(const modal_model *m, size_t i)
{
    const modal_dof *d = &m->dofs[i];
    if (d->instance == 0)
        return (int)i;
    for (size_t j = 0; j < m->n; j++)
        if (m->dofs[j].group == d->group && m->dofs[j].instance == MODAL_NSEATS + 1 - d->instance)
            return (int)j;
    return -1;
}

/* Sign of a body DOF under the mirror, from the first element coupling it
 * to a mirrored pair (K or C entry): +1 for bounce and pitch, -1 for roll on
 * a symmetric car.  0 if the pair's entries are not equal up to sign. */
static int body_sign(const modal_model *m, const int *P, size_t b)
{
    size_t n = m->n;
    for (int pass = 0; pass < 2; pass++) {
        const double *A = pass ? m->C : m->K;
        for (size_t i = 0; i < n; i++) {
            double x = A[i + n * b], y = A[(size_t)P[i] + n * b];
            if ((size_t)P[i] == i || x == 0.0)
                continue;
            return y == x ? 1 : y == -x ? -1 : 0;
        }
    }
    return 1;
}

/* Is A mirror-symmetric: A[Pi, Pj] == s_i s_j A[i, j] exactly, where
 * (Pi, Pj) differs from (i, j); an entry that is its own image with sign
 * -1 (pitch-roll) must vanish to the rounding of its assembly. */
static int mirrored(const double *A, size_t n, const int *P, const double *s)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double a = A[i + n * j], b = A[(size_t)P[i] + n * (size_t)P[j]], ss = s[i] * s[j];
            if ((size_t)P[i] == i && (size_t)P[j] == j && ss < 0.0) {
                double scale = sqrt(fabs(A[i + n * i] * A[j + n * j]));
                if (fabs(a) > MIRROR_ZERO * scale)
                    return 0;
            } else if (b != ss * a)
                return 0;
        }
    return 1;
}

/* The road input under the mirror image of tyre r: equal forces, same
 * distance behind the front axle, other track.  -1 if none. */
static int mirror_road(const modal_model *m, const int *P, const double *s, int r)
{
    size_t n = m->n;
    for (int q = 0; q < MODAL_NROAD; q++) {
        if (m->road_offset[q] != m->road_offset[r] || m->road_side[q] == m->road_side[r])
            continue;
        int ok = 1;
        for (size_t i = 0; i < n && ok; i++) {
            size_t pi = (size_t)P[i];
            ok = m->Kt[pi + n * (size_t)q] == s[i] * m->Kt[i + n * (size_t)r] &&
                 m->Ct[pi + n * (size_t)q] == s[i] * m->Ct[i + n * (size_t)r];
        }
        if (ok)
            return q;
    }
    return -1;
}

/* The mirror map P, signs s (q mirrored: q'_{P i} = s_i q_i); 1 if the model
 * is mirror-symmetric in every matrix and road input, else 0. */
static int mirror_map(const modal_model *m, int *P, double *s)
{
    size_t n = m->n;
    for (size_t i = 0; i < n; i++) {
        P[i] = mirror_candidate(m, i);
        s[i] = 1.0;
        if (P[i] < 0)
            return 0;
    }
    for (size_t i = 0; i < n; i++)
        if ((size_t)P[P[i]] != i)
            return 0;
    for (size_t i = 0; i < n; i++)
        if ((size_t)P[i] == i) {
            int sg = body_sign(m, P, i);
            if (sg == 0)
                return 0;
            s[i] = sg;
        }
    if (!mirrored(m->M, n, P, s) || !mirrored(m->K, n, P, s) || !mirrored(m->C, n, P, s))
        return 0;
    for (int r = 0; r < MODAL_NROAD; r++)
        if (mirror_road(m, P, s, r) < 0)
            return 0;
    return 1;
}

/* y^T A_sys from the basis: sum over the (at most two) DOFs of each coordinate. */
static double project(const double *A, size_t n, const fr_system *h, size_t p, size_t q)
{
    double v = 0.0;
    for (int a = 0; a < h->nb[p]; a++)
        for (int b = 0; b < h->nb[q]; b++)
            v += h->bcoef[p][a] * h->bcoef[q][b] *
                 A[(size_t)h->bdof[p][a] + n * (size_t)h->bdof[q][b]];
    return v;
}

static void project_system(const modal_model *m, fr_system *h)
{
    size_t n = m->n, nh = h->n;
    for (size_t q = 0; q < nh; q++) {
        for (size_t p = 0; p < nh; p++) {
            h->K[p + nh * q] = project(m->K, n, h, p, q);
            h->C[p + nh * q] = project(m->C, n, h, p, q);
        }
        h->m[q] = project(m->M, n, h, q, q);
        h->group[q] = m->dofs[h->bdof[q][0]].group;
    }
    for (int r = 0; r < MODAL_NROAD; r++)
        for (size_t p = 0; p < nh; p++) {
            double kt = 0.0, ct = 0.0;
            for (int a = 0; a < h->nb[p]; a++) {
                kt += h->bcoef[p][a] * m->Kt[(size_t)h->bdof[p][a] + n * (size_t)r];
                ct += h->bcoef[p][a] * m->Ct[(size_t)h->bdof[p][a] + n * (size_t)r];
            }
            h->Kt[p + nh * (size_t)r] = kt;
            h->Ct[p + nh * (size_t)r] = ct;
        }
}

static void add_coord(fr_system *h, int i, double ci, int j, double cj)
{
    size_t p = h->n++;
    h->nb[p] = 1;
    h->bdof[p][0] = i;
    h->bcoef[p][0] = ci;
    h->coord[i] = (int)p;
    h->coef[i] = ci;
    if (j >= 0 && j != i) {
        h->nb[p] = 2;
        h->bdof[p][1] = j;
        h->bcoef[p][1] = cj;
        h->coord[j] = (int)p;
        h->coef[j] = cj;
    }
}

/* The halves: symmetric coordinates e_i + s_i e_{Pi} (and e_i for body DOFs
 * of sign +1), antisymmetric e_i - s_i e_{Pi} (body DOFs of sign -1). */
static void make_halves(const modal_model *m, const int *P, const double *s, fr_system *hs,
                        fr_system *ha)
{
    hs->n = ha->n = 0;
    for (size_t i = 0; i < m->n; i++)
        hs->coord[i] = ha->coord[i] = -1;
    for (size_t i = 0; i < m->n; i++) {
        int j = P[i];
        if ((size_t)j < i)
            continue;
        if ((size_t)j == i)
            add_coord(s[i] > 0.0 ? hs : ha, (int)i, 1.0, -1, 0.0);
        else {
            add_coord(hs, (int)i, 1.0, j, s[i]);
            add_coord(ha, (int)i, 1.0, j, -s[i]);
        }
    }
    project_system(m, hs);
    project_system(m, ha);
}

static void make_whole(const modal_model *m, fr_system *h)
{
    h->n = 0;
    for (size_t i = 0; i < m->n; i++)
        add_coord(h, (int)i, 1.0, -1, 0.0);
    project_system(m, h);
}

/* ---- undamped modes ---------------------------------------------------------- */

/* K y = w^2 M y of system h by LAPACKE_dsygvd (as modes.c does for the whole
 * model): eigenvalues and M-orthonormal vectors into eval[h], evec[h]. */
static int system_modes(modal_fastride_ws *ws, int h, modal_error *err)
{
    const fr_system *s = &ws->sys[h];
    lapack_int n = (lapack_int)s->n;
    memcpy(ws->evec[h], s->K, s->n * s->n * sizeof *s->K);
    memset(ws->B, 0, s->n * s->n * sizeof *ws->B);
    for (size_t i = 0; i < s->n; i++)
        ws->B[i + s->n * i] = s->m[i];
    lapack_int info = LAPACKE_dsygvd_work(LAPACK_COL_MAJOR, 1, 'V', 'L', n, ws->evec[h], n, ws->B,
                                          n, ws->eval[h], ws->lwork, ws->nlwork, ws->liwork,
                                          ws->nliwork);
    if (info > n)
        return modal_error_set(err, MODAL_EINPUT, "the mass matrix is not positive definite "
                               "(leading minor %d): every mass and inertia must be > 0",
                               (int)(info - n));
    if (info != 0)
        return modal_error_lapack(err, "LAPACKE_dsygvd", (int)info);
    return MODAL_OK;
}

/* Merge the systems' modes by ascending w^2, map their vectors to the
 * model's DOFs (phi = T y) and label them with modal_modes_energy, as
 * modal_modes_create_undamped does for the whole model. */
static void merge_modes(modal_fastride_ws *ws, const modal_model *m, const int *sys, int nsys)
{
    size_t n = m->n, cnt = 0, next[NSYS] = {0};
    double scale = modal_matrix_norm(m->K, n) / modal_matrix_norm(m->M, n);
    for (; cnt < n; cnt++) {
        int best = -1;
        for (int t = 0; t < nsys; t++)
            if (next[t] < ws->sys[sys[t]].n &&
                (best < 0 || ws->eval[sys[t]][next[t]] < ws->eval[sys[best]][next[best]]))
                best = t;
        int h = sys[best];
        size_t col = next[best]++, nh = ws->sys[h].n;
        double w2 = ws->eval[h][col];
        ws->f_hz[cnt] = w2 <= RIGID_RTOL * scale ? 0.0 : sqrt(w2) / TWO_PI;
        for (size_t i = 0; i < n; i++) {
            int p = ws->sys[h].coord[i];
            ws->phi[i + n * cnt] = p < 0 ? 0.0 : ws->sys[h].coef[i] * ws->evec[h][(size_t)p + nh * col];
        }
    }
    int id = 0;
    for (size_t k = 0; k < n; k++) { /* clusters: the rule of modes.c */
        if (k > 0 && fabs(ws->f_hz[k] - ws->f_hz[k - 1]) > CLUSTER_RTOL * fmax(ws->f_hz[k], 1e-300))
            id++;
        ws->cluster[k] = id;
    }
    modal_modes_energy(m, ws->phi, ws->cluster, n, ws->energy, ws->group);
}

static double first_of_group(const modal_fastride_ws *ws, size_t n, int group)
{
    for (size_t k = 0; k < n; k++)
        if (ws->group[k] == group && ws->f_hz[k] > 0.0)
            return ws->f_hz[k];
    return NAN;
}

/* ---- body, nodes and leaves ------------------------------------------------- */

static int is_body(int group)
{
    return group == MODAL_G_BOUNCE || group == MODAL_G_PITCH || group == MODAL_G_ROLL;
}

static int coupled(const fr_system *h, size_t p, size_t q)
{
    return h->K[p + h->n * q] != 0.0 || h->C[p + h->n * q] != 0.0;
}

static void add_node(const fr_system *h, fr_plan *pl, size_t p)
{
    size_t n = h->n;
    fr_node *a = &pl->node[pl->nnode];
    a->p = (int)p;
    a->k = h->K[p + n * p];
    a->c = h->C[p + n * p];
    a->mass = h->m[p];
    for (size_t i = 0; i < pl->nS; i++) {
        a->kS[i] = h->K[p + n * (size_t)pl->S[i]];
        a->cS[i] = h->C[p + n * (size_t)pl->S[i]];
    }
    for (int r = 0; r < MODAL_NROAD; r++) {
        a->kt[r] = h->Kt[p + n * (size_t)r];
        a->ct[r] = h->Ct[p + n * (size_t)r];
    }
    pl->role[p] = 1;
    pl->idx[p] = (int)pl->nnode++;
}

/* The component of leaf coordinate p0 (breadth first over the coupling
 * graph without body and nodes) and the one node it hangs from. */
static int add_leaf(const fr_system *h, fr_plan *pl, size_t p0)
{
    size_t n = h->n;
    fr_leafplan *lf = &pl->leaf[pl->nleaf];
    lf->n = 0;
    lf->node = -1;
    pl->idx[p0] = (int)pl->nleaf;
    lf->p[lf->n++] = (int)p0;
    for (size_t head = 0; head < lf->n; head++) {
        size_t p = (size_t)lf->p[head];
        for (size_t q = 0; q < n; q++) {
            if (q == p || !coupled(h, p, q))
                continue;
            if (pl->role[q] == 1) {
                if (lf->node >= 0 && lf->node != pl->idx[q])
                    return 0; /* hangs from two nodes */
                lf->node = pl->idx[q];
            } else if (pl->role[q] == 2 && pl->idx[q] < 0) {
                if (lf->n == LEAFN)
                    return 0;
                pl->idx[q] = (int)pl->nleaf;
                pl->local[q] = (int)lf->n;
                lf->p[lf->n++] = (int)q;
            }
        }
    }
    for (size_t t = 0; t < lf->n; t++)
        for (int r = 0; r < MODAL_NROAD; r++) {
            size_t p = (size_t)lf->p[t];
            if (h->Kt[p + n * (size_t)r] != 0.0 || h->Ct[p + n * (size_t)r] != 0.0)
                return 0; /* the road acts on nodes only */
        }
    pl->local[p0] = 0;
    pl->nleaf++;
    return lf->node >= 0;
}

/* Body coordinates (bounce, pitch, roll), the nodes coupled to them, the
 * components below the nodes; 0 if the system is not of that shape. */
static int make_plan(const fr_system *h, fr_plan *pl)
{
    size_t n = h->n;
    pl->nS = pl->nnode = pl->nleaf = 0;
    for (size_t p = 0; p < n; p++) {
        pl->role[p] = 2;
        pl->idx[p] = -1;
        pl->local[p] = 0;
        if (is_body(h->group[p])) {
            if (pl->nS == MAXS)
                return 0;
            pl->role[p] = 0;
            pl->idx[p] = (int)pl->nS;
            pl->S[pl->nS++] = (int)p;
        }
    }
    for (size_t p = 0; p < n; p++) {
        if (pl->role[p] == 0)
            continue;
        for (size_t i = 0; i < pl->nS; i++)
            if (coupled(h, p, (size_t)pl->S[i])) {
                if (pl->nnode == MAXNODE)
                    return 0;
                add_node(h, pl, p);
                break;
            }
    }
    for (size_t a = 0; a < pl->nnode; a++)
        for (size_t b = 0; b < a; b++)
            if (coupled(h, (size_t)pl->node[a].p, (size_t)pl->node[b].p))
                return 0;
    for (size_t p = 0; p < n; p++)
        if (pl->role[p] == 2 && pl->idx[p] < 0 && (pl->nleaf == MAXLEAF || !add_leaf(h, pl, p)))
            return 0;
    return 1;
}

/* ---- leaf tables ------------------------------------------------------------- */

/* The leaf's matrices and its coupling to its node, the cache key:
 * m (n), K_LL (n x n), C_LL (n x n), K_La (n), C_La (n). */
static size_t leaf_key(const fr_system *h, const fr_plan *pl, const fr_leafplan *lf, double *key)
{
    size_t n = lf->n, hn = h->n, a = (size_t)pl->node[lf->node].p, t = 0;
    for (size_t i = 0; i < n; i++)
        key[t++] = h->m[lf->p[i]];
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            key[t++] = h->K[(size_t)lf->p[i] + hn * (size_t)lf->p[j]];
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            key[t++] = h->C[(size_t)lf->p[i] + hn * (size_t)lf->p[j]];
    for (size_t i = 0; i < n; i++)
        key[t++] = h->K[(size_t)lf->p[i] + hn * a];
    for (size_t i = 0; i < n; i++)
        key[t++] = h->C[(size_t)lf->p[i] + hn * a];
    return t;
}

/* Damped modes of the leaf clamped at its node (state matrix 2n x 2n by
 * LAPACKE_dgeev), V^-1 applied to the coupling by zgetrf/zgetrs, and the
 * residues of rho and T.  Marks the leaf direct if V is defective. */
static int leaf_modes(modal_fastride_ws *ws, fr_leaf *L, modal_error *err)
{
    size_t n = L->n, ns = 2 * n;
    const double *m = L->key, *K = m + n, *C = K + n * n, *kc = C + n * n, *cc = kc + n;
    memset(ws->la, 0, ns * ns * sizeof *ws->la);
    for (size_t j = 0; j < n; j++) {
        ws->la[j + ns * (n + j)] = 1.0;
        for (size_t i = 0; i < n; i++) {
            ws->la[n + i + ns * j] = -K[i + n * j] / m[i];
            ws->la[n + i + ns * (n + j)] = -C[i + n * j] / m[i];
        }
    }
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)ns, ws->la,
                                         (lapack_int)ns, ws->lwr, ws->lwi, NULL, 1, ws->lvr,
                                         (lapack_int)ns, ws->lwork, ws->nlwork);
    if (info != 0)
        return modal_error_lapack(err, "LAPACKE_dgeev (occupant modes)", (int)info);
    L->np = ns;
    double complex *poles = ws->lzw; /* scratch until zgecon */
    modal_modes_unpack_vectors(ns, ws->lwr, ws->lwi, ws->lvr, poles, ws->lv);
    for (size_t j = 0; j < ns; j++) {
        L->lr[j] = creal(poles[j]);
        L->li[j] = cimag(poles[j]);
    }
    memcpy(ws->llu, ws->lv, ns * ns * sizeof *ws->llu);
    double anorm = LAPACKE_zlange_work(LAPACK_COL_MAJOR, '1', (lapack_int)ns, (lapack_int)ns,
                                       ws->lv, (lapack_int)ns, ws->lrw);
    double rcond = 0.0;
    info = LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, (lapack_int)ns, (lapack_int)ns, ws->llu,
                               (lapack_int)ns, ws->lipiv);
    if (info == 0)
        info = LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', (lapack_int)ns, ws->llu, (lapack_int)ns,
                                   anorm, &rcond, ws->lzw, ws->lrw);
    L->direct = info != 0 || rcond < LEAF_RCOND || (ws->method & MODAL_FASTRIDE_LEAF_DIRECT);
    if (L->direct)
        return MODAL_OK;
    double complex *g0 = ws->lrhs, *g1 = ws->lrhs + ns;
    for (size_t i = 0; i < n; i++) {
        g0[i] = g1[i] = 0.0;
        g0[n + i] = kc[i] / m[i];
        g1[n + i] = cc[i] / m[i];
    }
    info = LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)ns, 2, ws->llu, (lapack_int)ns,
                               ws->lipiv, ws->lrhs, (lapack_int)ns);
    if (info != 0)
        return modal_error_lapack(err, "LAPACKE_zgetrs (occupant modes)", (int)info);
    L->rho_inf = 0.0;
    for (size_t i = 0; i < n; i++)
        L->rho_inf += cc[i] * cc[i] / m[i];
    for (size_t j = 0; j < ns; j++) {
        double complex lam = L->lr[j] + I * L->li[j], hj = g0[j] + lam * g1[j], r = 0.0;
        for (size_t o = 0; o < n; o++) {
            double complex t = -ws->lv[o + ns * j] * hj;
            L->tr[o][j] = creal(t);
            L->ti[o][j] = cimag(t);
            r -= (kc[o] + lam * cc[o]) * t;
        }
        L->rr[j] = creal(r);
        L->ri[j] = cimag(r);
    }
    return MODAL_OK;
}

/* Column c of a modal leaf on the grid: sum_j res_j / (i w - l_j) (+ c0). */
static void leaf_column(const modal_fastride_ws *ws, const fr_leaf *L, const double *resr,
                        const double *resi, double c0, double *restrict re, double *restrict im)
{
    const double *restrict w = ws->w;
    for (size_t k = 0; k < ws->nfp; k++) {
        re[k] = c0;
        im[k] = 0.0;
    }
    for (size_t j = 0; j < L->np; j++) {
        double lr = L->lr[j], li = L->li[j], ar = resr[j], ai = resi[j];
        for (size_t k = 0; k < ws->nfp; k++) {
            double dr = -lr, di = w[k] - li, inv = 1.0 / (dr * dr + di * di);
            double pr = dr * inv, pi = -di * inv;
            re[k] += ar * pr - ai * pi;
            im[k] += ar * pi + ai * pr;
        }
    }
}

/* Every column of a defective leaf by LAPACKE_zgesv per frequency:
 * T = -Z_LL^-1 z, rho = -z^T T. */
static int leaf_direct(modal_fastride_ws *ws, fr_leaf *L, modal_error *err)
{
    size_t n = L->n, nfp = ws->nfp;
    const double *m = L->key, *K = m + n, *C = K + n * n, *kc = C + n * n, *cc = kc + n;
    double complex *Z = ws->lv, *b = ws->lrhs;
    for (size_t k = 0; k < nfp; k++) {
        double w = ws->w[k];
        for (size_t j = 0; j < n; j++) {
            for (size_t i = 0; i < n; i++)
                Z[i + n * j] = K[i + n * j] + I * w * C[i + n * j];
            Z[j + n * j] -= w * w * m[j];
            b[j] = -(kc[j] + I * w * cc[j]);
        }
        lapack_int info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, (lapack_int)n, 1, Z, (lapack_int)n,
                                             ws->lipiv, b, (lapack_int)n);
        if (info != 0)
            return modal_error_set(err, MODAL_ESINGULAR, "occupant clamped at its seat: "
                                   "dynamic stiffness singular at %g Hz", ws->f[k]);
        double complex rho = 0.0;
        for (size_t o = 0; o < n; o++) {
            rho -= (kc[o] + I * w * cc[o]) * b[o];
            L->tab[2 * (1 + o) * nfp + k] = creal(b[o]);
            L->tab[(2 * (1 + o) + 1) * nfp + k] = cimag(b[o]);
        }
        L->tab[k] = creal(rho);
        L->tab[nfp + k] = cimag(rho);
    }
    L->have = ~0u;
    return MODAL_OK;
}

/* Make sure column c (0: rho, 1 + o: T_o) of leaf L is tabulated. */
static int leaf_need(modal_fastride_ws *ws, fr_leaf *L, size_t c, modal_error *err)
{
    if (L->have & (1u << c))
        return MODAL_OK;
    if (L->direct)
        return leaf_direct(ws, L, err);
    double *re = L->tab + 2 * c * ws->nfp, *im = re + ws->nfp;
    if (c == 0)
        leaf_column(ws, L, L->rr, L->ri, L->rho_inf, re, im);
    else
        leaf_column(ws, L, L->tr[c - 1], L->ti[c - 1], 0.0, re, im);
    L->have |= 1u << c;
    return MODAL_OK;
}

/* The cache entry of leaf lf (found by its matrices, or built in the
 * least recently used entry); *built counts the misses. */
static int leaf_find(modal_fastride_ws *ws, const fr_system *h, fr_plan *pl, fr_leafplan *lf,
                     int *built, modal_error *err)
{
    double key[LEAFKEY];
    size_t nkey = leaf_key(h, pl, lf, key);
    int lru = 0;
    for (int c = 0; c < NCACHE; c++) {
        fr_leaf *L = &ws->leaf[c];
        if (L->valid && L->nkey == nkey && memcmp(L->key, key, nkey * sizeof *key) == 0) {
            L->used = ws->clock;
            lf->entry = c;
            return MODAL_OK;
        }
        if (!L->valid || L->used < ws->leaf[lru].used)
            lru = c;
    }
    fr_leaf *L = &ws->leaf[lru];
    if (L->valid && L->used == ws->clock)
        return modal_error_set(err, MODAL_EINTERNAL, "fast evaluation: occupant table cache full");
    L->valid = 0;
    L->n = lf->n;
    L->nkey = nkey;
    memcpy(L->key, key, nkey * sizeof *key);
    L->have = 0;
    int st = leaf_modes(ws, L, err);
    if (st != MODAL_OK)
        return st;
    L->valid = 1;
    L->used = ws->clock;
    lf->entry = lru;
    (*built)++;
    return MODAL_OK;
}

/* ---- road, weights ------------------------------------------------------------ */

static void road_tables(modal_fastride_ws *ws, const double *tau, double gd0, double wav,
                        double v)
{
    if (!ws->tau_ok || memcmp(tau, ws->tau, sizeof ws->tau) != 0) {
        for (int r = 0; r < MODAL_NROAD; r++)
            for (size_t k = 0; k < ws->nfp; k++) {
                ws->er[r][k] = cos(ws->w[k] * tau[r]);
                ws->ei[r][k] = -sin(ws->w[k] * tau[r]);
            }
        memcpy(ws->tau, tau, sizeof ws->tau);
        ws->tau_ok = 1;
    }
    if (ws->road_ok && ws->road_gd0 == gd0 && ws->road_wav == wav && ws->road_v == v)
        return;
    for (size_t k = 0; k < ws->nfp; k++)
        ws->road[k] = ws->quad[k] * modal_iso8608_temporal(gd0, wav, v, ws->f[k]);
    memset(ws->wt_ok, 0, sizeof ws->wt_ok);
    ws->road_gd0 = gd0;
    ws->road_wav = wav;
    ws->road_v = v;
    ws->road_ok = 1;
}

/* quad G(f) w^(2 deriv) |W(f)|^2 (weighting -1: none), made on first use. */
static const double *weights(modal_fastride_ws *ws, int deriv, int weighting)
{
    double *wt = ws->wt[deriv][weighting + 1];
    if (ws->wt_ok[deriv][weighting + 1])
        return wt;
    if (weighting >= 0 && !ws->w2_ok[weighting]) {
        for (size_t k = 0; k < ws->nfp; k++) {
            double complex h = modal_weighting_eval(weighting, ws->f[k]);
            ws->w2[weighting][k] = creal(h) * creal(h) + cimag(h) * cimag(h);
        }
        ws->w2_ok[weighting] = 1;
    }
    for (size_t k = 0; k < ws->nfp; k++)
        wt[k] = ws->road[k] * ws->pw[deriv][k] * (weighting >= 0 ? ws->w2[weighting][k] : 1.0);
    ws->wt_ok[deriv][weighting + 1] = 1;
    return wt;
}

/* ---- the response of one system on one block ------------------------------------ */

/* A channel in a system's coordinates. */
typedef struct fr_term {
    int role, idx, local;
    double cq, cv;
} fr_term;

typedef struct fr_chan {
    int nterm;
    fr_term t[MODAL_FASTRIDE_MAXTERMS];
    int road;
    double du, dv;
    const double *wt, *wtu;
} fr_chan;

static void resolve_channel(const fr_system *h, const fr_plan *pl,
                            const modal_fastride_channel *c, fr_chan *rc)
{
    rc->nterm = 0;
    for (int t = 0; t < c->row.nterm; t++) {
        int p = h->coord[c->row.dof[t]];
        if (p < 0)
            continue;
        double a = h->coef[c->row.dof[t]];
        int u = 0;
        while (u < rc->nterm && !(rc->t[u].role == pl->role[p] && rc->t[u].idx == pl->idx[p] &&
                                  rc->t[u].local == pl->local[p]))
            u++;
        if (u == rc->nterm) {
            rc->t[u] = (fr_term){pl->role[p], pl->idx[p], pl->local[p], 0.0, 0.0};
            rc->nterm++;
        }
        rc->t[u].cq += a * c->row.cq[t];
        rc->t[u].cv += a * c->row.cv[t];
    }
    rc->road = c->row.road;
    rc->du = c->row.du;
    rc->dv = c->row.dv;
}

/* The scratch arrays of one block, FB doubles each. */
typedef struct fr_block {
    double *zr[MAXNODE], *zi[MAXNODE];          /* 1 / Z_a */
    double *ur[MAXNODE][MAXS], *ui[MAXNODE][MAXS]; /* z_Sa / Z_a */
    double *gr[MAXEXC][MAXNODE], *gi[MAXEXC][MAXNODE]; /* f_a / Z_a, then q_a */
    double *qr[MAXEXC][MAXS], *qi[MAXEXC][MAXS];  /* body right-hand side, then q_S */
    double *sr[MAXS * MAXS], *si[MAXS * MAXS];    /* condensed body matrix */
    double *yr, *yi;
} fr_block;

static void block_arrays(modal_fastride_ws *ws, size_t nnode, size_t nS, size_t nexc,
                         fr_block *b)
{
    double *p = ws->pool;
#define TAKE(x) ((x) = p, p += FB)
    for (size_t a = 0; a < nnode; a++) {
        TAKE(b->zr[a]);
        TAKE(b->zi[a]);
        for (size_t i = 0; i < nS; i++) {
            TAKE(b->ur[a][i]);
            TAKE(b->ui[a][i]);
        }
        for (size_t e = 0; e < nexc; e++) {
            TAKE(b->gr[e][a]);
            TAKE(b->gi[e][a]);
        }
    }
    for (size_t e = 0; e < nexc; e++)
        for (size_t i = 0; i < nS; i++) {
            TAKE(b->qr[e][i]);
            TAKE(b->qi[e][i]);
        }
    for (size_t i = 0; i < nS * nS; i++) {
        TAKE(b->sr[i]);
        TAKE(b->si[i]);
    }
    TAKE(b->yr);
    TAKE(b->yi);
#undef TAKE
}

/* Node impedances Z_a = k + i w c - w^2 m - sum rho_leaf, their inverses,
 * u = z_Sa / Z_a and the condensed body matrix S = Z_SS - sum u z_aS^T. */
static void block_matrix(const modal_fastride_ws *ws, const fr_system *h, const fr_plan *pl,
                         size_t k0, fr_block *b)
{
    const double *w = ws->w + k0;
    size_t nS = pl->nS, hn = h->n;
    for (size_t j = 0; j < nS; j++)
        for (size_t i = 0; i <= j; i++) {
            size_t pi = (size_t)pl->S[i], pj = (size_t)pl->S[j];
            double kk = h->K[pi + hn * pj], cc = h->C[pi + hn * pj], mm = i == j ? h->m[pi] : 0.0;
            for (size_t k = 0; k < FB; k++) {
                b->sr[i + nS * j][k] = kk - w[k] * w[k] * mm;
                b->si[i + nS * j][k] = w[k] * cc;
            }
        }
    for (size_t a = 0; a < pl->nnode; a++) {
        const fr_node *nd = &pl->node[a];
        double *restrict zr = b->zr[a], *restrict zi = b->zi[a];
        for (size_t k = 0; k < FB; k++) {
            zr[k] = nd->k - w[k] * w[k] * nd->mass;
            zi[k] = w[k] * nd->c;
        }
        for (size_t l = 0; l < pl->nleaf; l++) {
            if (pl->leaf[l].node != (int)a)
                continue;
            const double *rr = ws->leaf[pl->leaf[l].entry].tab + k0;
            const double *ri = rr + ws->nfp;
            for (size_t k = 0; k < FB; k++) {
                zr[k] -= rr[k];
                zi[k] -= ri[k];
            }
        }
        for (size_t k = 0; k < FB; k++) {
            double inv = 1.0 / (zr[k] * zr[k] + zi[k] * zi[k]);
            zr[k] *= inv;
            zi[k] *= -inv;
        }
        for (size_t i = 0; i < nS; i++) {
            double *restrict ur = b->ur[a][i], *restrict ui = b->ui[a][i];
            for (size_t k = 0; k < FB; k++) {
                double cr = nd->kS[i], ci = w[k] * nd->cS[i];
                ur[k] = cr * zr[k] - ci * zi[k];
                ui[k] = cr * zi[k] + ci * zr[k];
            }
        }
        for (size_t j = 0; j < nS; j++)
            for (size_t i = 0; i <= j; i++) { /* upper triangle: S is symmetric */
                double *restrict sr = b->sr[i + nS * j], *restrict si = b->si[i + nS * j];
                const double *restrict ur = b->ur[a][i], *restrict ui = b->ui[a][i];
                for (size_t k = 0; k < FB; k++) {
                    double cr = nd->kS[j], ci = w[k] * nd->cS[j];
                    sr[k] -= ur[k] * cr - ui[k] * ci;
                    si[k] -= ur[k] * ci + ui[k] * cr;
                }
            }
    }
}

/* Road forces of excitation e: g_a = f_a / Z_a, body right-hand side
 * b_S = f_S - sum_a z_Sa g_a. */
static void block_rhs(const modal_fastride_ws *ws, const fr_system *h, const fr_plan *pl,
                      const fr_exc *ex, size_t e, size_t k0, fr_block *b)
{
    const double *w = ws->w + k0;
    size_t nS = pl->nS, hn = h->n;
    for (size_t i = 0; i < nS; i++) {
        double *restrict qr = b->qr[e][i], *restrict qi = b->qi[e][i];
        size_t p = (size_t)pl->S[i];
        for (size_t k = 0; k < FB; k++)
            qr[k] = qi[k] = 0.0;
        for (int r = 0; r < MODAL_NROAD; r++) {
            double kt = ex->gain[r] * h->Kt[p + hn * (size_t)r];
            double ct = ex->gain[r] * h->Ct[p + hn * (size_t)r];
            const double *er = ws->er[r] + k0, *ei = ws->ei[r] + k0;
            for (size_t k = 0; k < FB && (kt != 0.0 || ct != 0.0); k++) {
                qr[k] += kt * er[k] - w[k] * ct * ei[k];
                qi[k] += kt * ei[k] + w[k] * ct * er[k];
            }
        }
    }
    for (size_t a = 0; a < pl->nnode; a++) {
        const fr_node *nd = &pl->node[a];
        double *restrict gr = b->gr[e][a], *restrict gi = b->gi[e][a];
        for (size_t k = 0; k < FB; k++)
            gr[k] = gi[k] = 0.0;
        for (int r = 0; r < MODAL_NROAD; r++) {
            double kt = ex->gain[r] * nd->kt[r], ct = ex->gain[r] * nd->ct[r];
            if (kt == 0.0 && ct == 0.0)
                continue;
            const double *er = ws->er[r] + k0, *ei = ws->ei[r] + k0;
            for (size_t k = 0; k < FB; k++) {
                gr[k] += kt * er[k] - w[k] * ct * ei[k];
                gi[k] += kt * ei[k] + w[k] * ct * er[k];
            }
        }
        const double *restrict zr = b->zr[a], *restrict zi = b->zi[a];
        for (size_t k = 0; k < FB; k++) {
            double fr = gr[k], fi = gi[k];
            gr[k] = fr * zr[k] - fi * zi[k];
            gi[k] = fr * zi[k] + fi * zr[k];
        }
        for (size_t i = 0; i < nS; i++) {
            double *restrict qr = b->qr[e][i], *restrict qi = b->qi[e][i];
            for (size_t k = 0; k < FB; k++) {
                double cr = nd->kS[i], ci = w[k] * nd->cS[i];
                qr[k] -= cr * gr[k] - ci * gi[k];
                qi[k] -= cr * gi[k] + ci * gr[k];
            }
        }
    }
}

/* Index of S_ij in the block's arrays: S is symmetric, only i <= j is kept. */
static size_t upper(size_t i, size_t j, size_t nS)
{
    return i <= j ? i + nS * j : j + nS * i;
}

/* x_i = b_i / S_ii for body coordinate i (nS = 1, or the pivot below). */
static int solve_scalar(fr_block *b, size_t nS, size_t nexc, size_t i)
{
    int singular = 0;
    const double *restrict sr = b->sr[upper(i, i, nS)], *restrict si = b->si[upper(i, i, nS)];
    for (size_t e = 0; e < nexc; e++) {
        double *restrict qr = b->qr[e][i], *restrict qi = b->qi[e][i];
        for (size_t k = 0; k < FB; k++) {
            double d = sr[k] * sr[k] + si[k] * si[k], inv = 1.0 / d, xr = qr[k], xi = qi[k];
            singular |= d == 0.0;
            qr[k] = (xr * sr[k] + xi * si[k]) * inv;
            qi[k] = (xi * sr[k] - xr * si[k]) * inv;
        }
    }
    return singular;
}

/* The 2 x 2 blocks of coordinates (i, j) of every frequency as one
 * tridiagonal system, LAPACKE_zgtsv: the zeros between the blocks keep its
 * pivoting inside each block. */
static int solve_pair(modal_fastride_ws *ws, fr_block *b, size_t nS, size_t nexc, size_t i,
                      size_t j)
{
    lapack_int N = 2 * FB;
    size_t ii = upper(i, i, nS), jj = upper(j, j, nS), ij = upper(i, j, nS);
    for (size_t k = 0; k < FB; k++) {
        ws->gd[2 * k] = b->sr[ii][k] + I * b->si[ii][k];
        ws->gd[2 * k + 1] = b->sr[jj][k] + I * b->si[jj][k];
        ws->gdu[2 * k] = ws->gdl[2 * k] = b->sr[ij][k] + I * b->si[ij][k];
        ws->gdu[2 * k + 1] = ws->gdl[2 * k + 1] = 0.0;
        for (size_t e = 0; e < nexc; e++) {
            ws->gb[2 * k + (size_t)N * e] = b->qr[e][i][k] + I * b->qi[e][i][k];
            ws->gb[2 * k + 1 + (size_t)N * e] = b->qr[e][j][k] + I * b->qi[e][j][k];
        }
    }
    lapack_int info = LAPACKE_zgtsv_work(LAPACK_COL_MAJOR, N, (lapack_int)nexc, ws->gdl, ws->gd,
                                         ws->gdu, ws->gb, N);
    for (size_t e = 0; e < nexc && info == 0; e++)
        for (size_t k = 0; k < FB; k++) {
            double complex x = ws->gb[2 * k + (size_t)N * e], y = ws->gb[2 * k + 1 + (size_t)N * e];
            b->qr[e][i][k] = creal(x);
            b->qi[e][i][k] = cimag(x);
            b->qr[e][j][k] = creal(y);
            b->qi[e][j][k] = cimag(y);
        }
    return (int)info;
}

/* 3 x 3 blocks as one band system (kl = ku = 2), LAPACKE_zgbsv. */
static int solve_band(modal_fastride_ws *ws, fr_block *b, size_t nexc)
{
    const size_t ld = 7; /* 2 kl + ku + 1 */
    lapack_int N = 3 * FB;
    memset(ws->gab, 0, ld * (size_t)N * sizeof *ws->gab);
    for (size_t k = 0; k < FB; k++) {
        for (size_t j = 0; j < 3; j++)
            for (size_t i = 0; i < 3; i++) {
                size_t u = upper(i, j, 3);
                ws->gab[4 + i - j + ld * (3 * k + j)] = b->sr[u][k] + I * b->si[u][k];
            }
        for (size_t e = 0; e < nexc; e++)
            for (size_t i = 0; i < 3; i++)
                ws->gb[3 * k + i + (size_t)N * e] = b->qr[e][i][k] + I * b->qi[e][i][k];
    }
    lapack_int info = LAPACKE_zgbsv_work(LAPACK_COL_MAJOR, N, 2, 2, (lapack_int)nexc, ws->gab,
                                         (lapack_int)ld, ws->gipiv, ws->gb, N);
    for (size_t e = 0; e < nexc && info == 0; e++)
        for (size_t i = 0; i < 3; i++)
            for (size_t k = 0; k < FB; k++) {
                double complex x = ws->gb[3 * k + i + (size_t)N * e];
                b->qr[e][i][k] = creal(x);
                b->qi[e][i][k] = cimag(x);
            }
    return (int)info;
}

/* Would partial pivoting keep S_pp as the first pivot at every frequency
 * of the block (|S_pp| >= |S_qp| for every q)? */
static int pivot_holds(const fr_block *b, size_t nS, size_t p)
{
    const double *pr = b->sr[upper(p, p, nS)], *pi = b->si[upper(p, p, nS)];
    for (size_t q = 0; q < nS; q++) {
        if (q == p)
            continue;
        const double *qr = b->sr[upper(p, q, nS)], *qi = b->si[upper(p, q, nS)];
        for (size_t k = 0; k < FB; k++)
            if (pr[k] * pr[k] + pi[k] * pi[k] < qr[k] * qr[k] + qi[k] * qi[k])
                return 0;
    }
    return 1;
}

/* Eliminate body coordinate p first (the step partial pivoting takes when
 * pivot_holds): S_jq -= S_jp S_pq / S_pp, b_j -= S_jp b_p / S_pp. */
static void eliminate_first(fr_block *b, size_t nS, size_t nexc, size_t p)
{
    const double *restrict pr = b->sr[upper(p, p, nS)], *restrict pi = b->si[upper(p, p, nS)];
    for (size_t j = 0; j < nS; j++) {
        if (j == p)
            continue;
        const double *restrict ar = b->sr[upper(j, p, nS)], *restrict ai = b->si[upper(j, p, nS)];
        double lr[FB], li[FB]; /* S_jp / S_pp */
        for (size_t k = 0; k < FB; k++) {
            double inv = 1.0 / (pr[k] * pr[k] + pi[k] * pi[k]);
            lr[k] = (ar[k] * pr[k] + ai[k] * pi[k]) * inv;
            li[k] = (ai[k] * pr[k] - ar[k] * pi[k]) * inv;
        }
        for (size_t q = j; q < nS; q++) {
            if (q == p)
                continue;
            double *restrict sr = b->sr[upper(j, q, nS)], *restrict si = b->si[upper(j, q, nS)];
            const double *restrict cr = b->sr[upper(p, q, nS)], *restrict ci = b->si[upper(p, q, nS)];
            for (size_t k = 0; k < FB; k++) {
                sr[k] -= lr[k] * cr[k] - li[k] * ci[k];
                si[k] -= lr[k] * ci[k] + li[k] * cr[k];
            }
        }
        for (size_t e = 0; e < nexc; e++) {
            double *restrict xr = b->qr[e][j], *restrict xi = b->qi[e][j];
            const double *restrict yr = b->qr[e][p], *restrict yi = b->qi[e][p];
            for (size_t k = 0; k < FB; k++) {
                xr[k] -= lr[k] * yr[k] - li[k] * yi[k];
                xi[k] -= lr[k] * yi[k] + li[k] * yr[k];
            }
        }
    }
}

/* x_p = (b_p - sum_{j != p} S_pj x_j) / S_pp after the others are solved. */
static int back_first(fr_block *b, size_t nS, size_t nexc, size_t p)
{
    for (size_t e = 0; e < nexc; e++)
        for (size_t j = 0; j < nS; j++) {
            if (j == p)
                continue;
            const double *restrict cr = b->sr[upper(p, j, nS)], *restrict ci = b->si[upper(p, j, nS)];
            const double *restrict yr = b->qr[e][j], *restrict yi = b->qi[e][j];
            double *restrict xr = b->qr[e][p], *restrict xi = b->qi[e][p];
            for (size_t k = 0; k < FB; k++) {
                xr[k] -= cr[k] * yr[k] - ci[k] * yi[k];
                xi[k] -= cr[k] * yi[k] + ci[k] * yr[k];
            }
        }
    return solve_scalar(b, nS, nexc, p);
}

/* S q = b for every frequency of the block and every excitation at once,
 * with LAPACK's pivoting: 1 x 1 by division, 2 x 2 as one tridiagonal
 * system (zgtsv); 3 x 3 by eliminating first a coordinate partial pivoting
 * would take first at every frequency of the block (the 2 x 2 rest by
 * zgtsv), else as one band system (zgbsv). */
static int block_solve(modal_fastride_ws *ws, size_t nS, size_t nexc, fr_block *b, double f0,
                       modal_error *err)
{
    int info = 0;
    if (nS == 1)
        info = solve_scalar(b, nS, nexc, 0);
    else if (nS == 2)
        info = solve_pair(ws, b, nS, nexc, 0, 1);
    else if (nS == 3) {
        size_t p = (ws->method & MODAL_FASTRIDE_BAND) ? 0 : 3;
        while (p-- > 0 && !pivot_holds(b, nS, p))
            ;
        if (p < 3) {
            eliminate_first(b, nS, nexc, p);
            info = solve_pair(ws, b, nS, nexc, p == 0 ? 1 : 0, p == 2 ? 1 : 2);
            if (info == 0)
                info = back_first(b, nS, nexc, p);
        } else
            info = solve_band(ws, b, nexc);
    }
    if (info != 0)
        return modal_error_set(err, info > 0 ? MODAL_ESINGULAR : MODAL_EINTERNAL,
                               "fast evaluation: body dynamic stiffness singular near %g Hz "
                               "(LAPACK info %d)", f0, info);
    return MODAL_OK;
}

/* q_a = g_a - sum_i u_ai q_i. */
static void block_back(const fr_plan *pl, size_t e, fr_block *b)
{
    for (size_t a = 0; a < pl->nnode; a++) {
        double *restrict gr = b->gr[e][a], *restrict gi = b->gi[e][a];
        for (size_t i = 0; i < pl->nS; i++) {
            const double *restrict ur = b->ur[a][i], *restrict ui = b->ui[a][i];
            const double *restrict qr = b->qr[e][i], *restrict qi = b->qi[e][i];
            for (size_t k = 0; k < FB; k++) {
                gr[k] -= ur[k] * qr[k] - ui[k] * qi[k];
                gi[k] -= ur[k] * qi[k] + ui[k] * qr[k];
            }
        }
    }
}

/* y of one channel on the block, and its weighted sums into acc, accu. */
static void block_channel(const modal_fastride_ws *ws, const fr_plan *pl, const fr_exc *ex,
                          size_t e, const fr_chan *c, size_t k0, fr_block *b, double *acc,
                          double *accu)
{
    const double *w = ws->w + k0;
    double *restrict yr = b->yr, *restrict yi = b->yi;
    for (size_t k = 0; k < FB; k++)
        yr[k] = yi[k] = 0.0;
    if (c->road >= 0 && ex->gain[c->road] != 0.0) {
        double du = ex->gain[c->road] * c->du, dv = ex->gain[c->road] * c->dv;
        const double *er = ws->er[c->road] + k0, *ei = ws->ei[c->road] + k0;
        for (size_t k = 0; k < FB; k++) {
            yr[k] = du * er[k] - w[k] * dv * ei[k];
            yi[k] = du * ei[k] + w[k] * dv * er[k];
        }
    }
    for (int t = 0; t < c->nterm; t++) {
        const fr_term *tm = &c->t[t];
        const double *qr, *qi, *tr = NULL, *ti = NULL;
        if (tm->role == 0) {
            qr = b->qr[e][tm->idx];
            qi = b->qi[e][tm->idx];
        } else if (tm->role == 1) {
            qr = b->gr[e][tm->idx];
            qi = b->gi[e][tm->idx];
        } else {
            const fr_leafplan *lf = &pl->leaf[tm->idx];
            const fr_leaf *L = &ws->leaf[lf->entry];
            qr = b->gr[e][lf->node];
            qi = b->gi[e][lf->node];
            tr = L->tab + 2 * (size_t)(1 + tm->local) * ws->nfp + k0;
            ti = tr + ws->nfp;
        }
        for (size_t k = 0; k < FB; k++) {
            double xr = qr[k], xi = qi[k];
            if (tr) {
                double a = tr[k] * xr - ti[k] * xi;
                xi = tr[k] * xi + ti[k] * xr;
                xr = a;
            }
            double cr = tm->cq, ci = w[k] * tm->cv;
            yr[k] += cr * xr - ci * xi;
            yi[k] += cr * xi + ci * xr;
        }
    }
    const double *restrict wt = c->wt + k0, *restrict wu = c->wtu + k0;
    double s = 0.0, su = 0.0;
    for (size_t k = 0; k < FB; k++) {
        double h2 = yr[k] * yr[k] + yi[k] * yi[k];
        s += wt[k] * h2;
        su += wu[k] * h2;
    }
    *acc += ex->factor * s;
    *accu += ex->factor * su;
}

/* Channels c, d give the same |y|: equal terms up to one common sign (seat1
 * and seat4 on a half). */
static int same_channel(const fr_chan *c, const fr_chan *d)
{
    if (c->nterm != d->nterm || c->road != d->road || c->wt != d->wt || c->wtu != d->wtu)
        return 0;
    for (double sg = 1.0; sg >= -1.0; sg -= 2.0) {
        int eq = c->road < 0 || (c->du == sg * d->du && c->dv == sg * d->dv);
        for (int t = 0; eq && t < c->nterm; t++)
            eq = c->t[t].role == d->t[t].role && c->t[t].idx == d->t[t].idx &&
                 c->t[t].local == d->t[t].local && c->t[t].cq == sg * d->t[t].cq &&
                 c->t[t].cv == sg * d->t[t].cv;
        if (eq)
            return 1;
    }
    return 0;
}

/* Every channel of the excitations of system h, summed over the grid. */
static int system_response(modal_fastride_ws *ws, int hsys, const fr_exc *ex, size_t nexc,
                           const modal_fastride_channel *ch, size_t nch, int *built,
                           modal_error *err)
{
    const fr_system *h = &ws->sys[hsys];
    fr_plan *pl = &ws->plan[hsys];
    if (!make_plan(h, pl))
        return modal_error_set(err, MODAL_EINPUT, "fast evaluation: the model is not a body "
                               "with wheels, seats and occupants attached");
    fr_chan rc[MODAL_FASTRIDE_MAXCH];
    size_t rep[MODAL_FASTRIDE_MAXCH];
    double acc[MODAL_FASTRIDE_MAXCH] = {0}, accu[MODAL_FASTRIDE_MAXCH] = {0};
    for (size_t c = 0; c < nch; c++) {
        resolve_channel(h, pl, &ch[c], &rc[c]);
        rc[c].wt = weights(ws, ch[c].deriv, ch[c].weighting);
        rc[c].wtu = weights(ws, ch[c].deriv, -1);
        for (rep[c] = 0; rep[c] < c && !same_channel(&rc[c], &rc[rep[c]]); rep[c]++)
            ;
    }
    for (size_t l = 0; l < pl->nleaf; l++) {
        int st = leaf_find(ws, h, pl, &pl->leaf[l], built, err);
        if (st == MODAL_OK)
            st = leaf_need(ws, &ws->leaf[pl->leaf[l].entry], 0, err);
        if (st != MODAL_OK)
            return st;
    }
    for (size_t c = 0; c < nch; c++)
        for (int t = 0; t < rc[c].nterm; t++)
            if (rc[c].t[t].role == 2) {
                int st = leaf_need(ws, &ws->leaf[pl->leaf[rc[c].t[t].idx].entry],
                                   1 + (size_t)rc[c].t[t].local, err);
                if (st != MODAL_OK)
                    return st;
            }
    fr_block b;
    block_arrays(ws, pl->nnode, pl->nS, nexc, &b);
    for (size_t k0 = 0; k0 < ws->nfp; k0 += FB) {
        block_matrix(ws, h, pl, k0, &b);
        for (size_t e = 0; e < nexc; e++)
            block_rhs(ws, h, pl, &ex[e], e, k0, &b);
        int st = block_solve(ws, pl->nS, nexc, &b, ws->f[k0], err);
        if (st != MODAL_OK)
            return st;
        for (size_t e = 0; e < nexc; e++) {
            block_back(pl, e, &b);
            for (size_t c = 0; c < nch; c++)
                if (rep[c] == c && rc[c].nterm + (rc[c].road >= 0) > 0)
                    block_channel(ws, pl, &ex[e], e, &rc[c], k0, &b, &acc[c], &accu[c]);
        }
    }
    for (size_t c = 0; c < nch; c++) {
        ws->acc[c] += acc[rep[c]];
        ws->accu[c] += accu[rep[c]];
    }
    return MODAL_OK;
}

/* ---- evaluation ----------------------------------------------------------------- */

static int check_call(const modal_fastride_ws *ws, const modal_model *m,
                      const modal_fastride_channel *ch, size_t nch, double gd0, double wav,
                      double v, const modal_fastride_result *res, modal_error *err)
{
    if (!ws || !m || !res || (nch > 0 && !ch))
        return modal_error_set(err, MODAL_EINPUT, "fast evaluation: missing argument");
    if (m->n == 0 || m->n > MAXN || nch > MODAL_FASTRIDE_MAXCH)
        return modal_error_set(err, MODAL_EINPUT, "fast evaluation: %zu DOFs / %zu channels, "
                               "room for %d / %d", m->n, nch, MAXN, MODAL_FASTRIDE_MAXCH);
    if (!isfinite(gd0) || gd0 <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "road Gd(n0) %g m^3: expected a finite "
                               "number > 0", gd0);
    if (!isfinite(wav))
        return modal_error_set(err, MODAL_EINPUT, "road waviness %g: expected a finite number",
                               wav);
    if (!isfinite(v) || v <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "speed %g m/s: expected a finite speed > 0", v);
    for (size_t c = 0; c < nch; c++) {
        const modal_fastride_row *r = &ch[c].row;
        int ok = r->nterm >= 0 && r->nterm <= MODAL_FASTRIDE_MAXTERMS && r->road >= -1 &&
                 r->road < MODAL_NROAD && ch[c].deriv >= MODAL_DISP && ch[c].deriv <= MODAL_ACC &&
                 (ch[c].weighting == -1 || modal_weighting_get(ch[c].weighting));
        for (int t = 0; ok && t < r->nterm; t++)
            ok = r->dof[t] >= 0 && (size_t)r->dof[t] < m->n;
        if (!ok)
            return modal_error_set(err, MODAL_EINPUT, "fast evaluation: channel %zu is not a "
                                   "valid output of this %zu-DOF model", c, m->n);
    }
    for (size_t j = 0; j < m->n; j++)
        for (size_t i = 0; i < m->n; i++)
            if (i != j && m->M[i + m->n * j] != 0.0)
                return modal_error_set(err, MODAL_EINPUT, "fast evaluation: the mass matrix "
                                       "is not diagonal");
    return MODAL_OK;
}

/* The excitations of the road case: on a mirror-symmetric model the same
 * profile excites the symmetric half only; independent tracks L, R excite
 * the symmetric half with (L + R)/2 and the antisymmetric with (L - R)/2,
 * uncorrelated with PSD G/2 each.  On the whole model: one input or two. */
static size_t excitations(const modal_model *m, int split, int road_case, fr_exc *ex)
{
    size_t nexc = 0;
    for (int t = 0; t < 2; t++) {
        if (t == 1 && road_case == MODAL_ROAD_SAME)
            break;
        fr_exc *x = &ex[nexc++];
        x->sys = split ? t : 2;
        x->factor = (split && road_case == MODAL_ROAD_INDEPENDENT) ? 0.5 : 1.0;
        for (int r = 0; r < MODAL_NROAD; r++) {
            double side = m->road_side[r] ? -1.0 : 1.0;
            if (split)
                x->gain[r] = t == 0 ? 1.0 : side;
            else if (road_case == MODAL_ROAD_SAME)
                x->gain[r] = 1.0;
            else
                x->gain[r] = (m->road_side[r] == t) ? 1.0 : 0.0;
        }
    }
    return nexc;
}

int modal_fastride_evaluate(modal_fastride_ws *ws, const modal_model *m,
                            const modal_fastride_channel *ch, size_t nch, double gd0,
                            double waviness, double speed, modal_fastride_result *res,
                            modal_error *err)
{
    int st = check_call(ws, m, ch, nch, gd0, waviness, speed, res, err);
    if (st != MODAL_OK)
        return st;
    double tau[MODAL_NROAD];
    if ((st = modal_model_road_delays(m, speed, tau, err)) != MODAL_OK)
        return st;
    ws->clock++;
    ws->last_ok = 0;
    res->f_bounce_hz = res->f_seat_hz = res->f_head_hz = NAN;
    res->leaves_built = 0;
    int P[MAXN] = {0}, sys[2], nsys;
    double sgn[MAXN] = {0};
    res->split = !(ws->method & MODAL_FASTRIDE_NOSPLIT) && mirror_map(m, P, sgn);
    if (res->split)
        make_halves(m, P, sgn, &ws->sys[0], &ws->sys[1]);
    if (!res->split || (ws->method & MODAL_FASTRIDE_FULLMODES))
        make_whole(m, &ws->sys[2]);
    if (res->split && !(ws->method & MODAL_FASTRIDE_FULLMODES)) {
        sys[0] = 0;
        sys[1] = 1;
        nsys = 2;
    } else {
        sys[0] = 2;
        nsys = 1;
    }
    for (int t = 0; t < nsys; t++)
        if ((st = system_modes(ws, sys[t], err)) != MODAL_OK)
            return st;
    ws->last_split = res->split;
    ws->last_ok = 1;
    merge_modes(ws, m, sys, nsys);
    res->f_bounce_hz = first_of_group(ws, m->n, MODAL_G_BOUNCE);
    res->f_seat_hz = first_of_group(ws, m->n, MODAL_G_SEAT);
    res->f_head_hz = first_of_group(ws, m->n, MODAL_G_HEAD);
    if (nch == 0)
        return MODAL_OK;
    road_tables(ws, tau, gd0, waviness, speed);
    fr_exc ex[2];
    size_t nexc = excitations(m, res->split, ws->o.road_case, ex);
    memset(ws->acc, 0, sizeof ws->acc);
    memset(ws->accu, 0, sizeof ws->accu);
    if (res->split) { /* one excitation per half */
        for (size_t e = 0; e < nexc && st == MODAL_OK; e++)
            st = system_response(ws, ex[e].sys, &ex[e], 1, ch, nch, &res->leaves_built, err);
    } else
        st = system_response(ws, 2, ex, nexc, ch, nch, &res->leaves_built, err);
    if (st != MODAL_OK)
        return st;
    for (size_t c = 0; c < nch; c++) {
        res->value[c] = sqrt(ws->acc[c]);
        res->rms[c] = sqrt(ws->accu[c]);
    }
    return MODAL_OK;
}

/* ---- damping of the damped modes --------------------------------------------------- */

/* The state matrix [0 I; -M^-1 K  -M^-1 C] of system h (M diagonal) and
 * its eigenvalues by LAPACKE_dgeev without vectors (what modes_damped.c
 * computes with vectors); the smallest -Re l / |l| of the complex ones
 * into *zmin. */
static int system_damping(modal_fastride_ws *ws, int h, double *zmin, modal_error *err)
{
    const fr_system *s = &ws->sys[h];
    size_t n = s->n, ns = 2 * n;
    double *A = ws->da;
    memset(A, 0, ns * ns * sizeof *A);
    for (size_t j = 0; j < n; j++) {
        A[j + ns * (n + j)] = 1.0;
        for (size_t i = 0; i < n; i++) {
            A[(n + i) + ns * j] = -s->K[i + n * j] / s->m[i];
            A[(n + i) + ns * (n + j)] = -s->C[i + n * j] / s->m[i];
        }
    }
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)ns, A,
                                         (lapack_int)ns, ws->dwr, ws->dwi, NULL, 1, NULL, 1,
                                         ws->lwork, ws->nlwork);
    if (info != 0)
        return modal_error_lapack(err, "LAPACKE_dgeev (damped eigenvalues)", (int)info);
    for (size_t j = 0; j < ns; j++)
        if (ws->dwi[j] > 0.0) {
            double z = -ws->dwr[j] / hypot(ws->dwr[j], ws->dwi[j]);
            *zmin = z < *zmin ? z : *zmin;
        }
    return MODAL_OK;
}

int modal_fastride_min_damping(modal_fastride_ws *ws, double *zeta_min, modal_error *err)
{
    if (!ws || !zeta_min)
        return modal_error_set(err, MODAL_EINPUT, "fast evaluation: missing argument");
    if (!ws->last_ok)
        return modal_error_set(err, MODAL_EINPUT, "fast evaluation: no model evaluated");
    *zeta_min = INFINITY;
    int st = MODAL_OK;
    if (ws->last_split)
        for (int h = 0; h < 2 && st == MODAL_OK; h++)
            st = system_damping(ws, h, zeta_min, err);
    else
        st = system_damping(ws, 2, zeta_min, err);
    return st;
}

/* ---- rows -------------------------------------------------------------------------- */

void modal_fastride_row_dof(int dof, modal_fastride_row *row)
{
    memset(row, 0, sizeof *row);
    row->nterm = 1;
    row->dof[0] = dof;
    row->cq[0] = 1.0;
    row->road = -1;
}

static void set_channel(modal_fastride_channel *c, int deriv, int weighting)
{
    c->deriv = deriv;
    c->weighting = weighting;
}

size_t modal_fastride_sweep_channels(const modal_model *m, modal_fastride_channel *ch)
{
    size_t n = 0;
    for (int k = 0; k < 2 * MODAL_NSEATS; k++) {
        char name[16];
        snprintf(name, sizeof name, "%s%d", k < MODAL_NSEATS ? "seat" : "head",
                 k % MODAL_NSEATS + 1);
        int d = modal_model_output_index(m, name);
        if (d < 0)
            continue;
        modal_fastride_row_dof(d, &ch[n].row);
        set_channel(&ch[n++], MODAL_ACC, MODAL_WK);
    }
    return n;
}

size_t modal_fastride_ride_channels(const modal_model *m, modal_fastride_channel *ch)
{
    static const struct { int family, deriv, weighting; } kinds[] = {
        {MODAL_FASTRIDE_FLOOR, MODAL_ACC, MODAL_WK},
        {MODAL_FASTRIDE_SEAT_TRAVEL, MODAL_DISP, -1},
        {MODAL_FASTRIDE_SUSPENSION, MODAL_DISP, -1},
        {MODAL_FASTRIDE_TYRE_FORCE, MODAL_DISP, -1},
    };
    static const char *const rot[] = {"roll", "pitch"};
    size_t n = 0;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        for (int a = 1; a <= MODAL_NSEATS; a++)
            if (modal_fastride_row_named(m, kinds[k].family, a, &ch[n].row) == MODAL_OK)
                set_channel(&ch[n++], kinds[k].deriv, kinds[k].weighting);
    for (int k = 0; k < 2; k++) {
        int d = modal_model_dof_index(m, rot[k]);
        if (d < 0)
            continue;
        modal_fastride_row_dof(d, &ch[n].row);
        set_channel(&ch[n++], MODAL_ACC, MODAL_WE);
    }
    return n;
}

static const modal_element *find_element(const modal_model *m, const char *prefix, int inst)
{
    char name[MODAL_NAME_MAX];
    snprintf(name, sizeof name, "%s%d", prefix, inst);
    for (size_t k = 0; k < m->nelem; k++)
        if (strcmp(m->elems[k].name, name) == 0)
            return &m->elems[k];
    return NULL;
}

int modal_fastride_row_named(const modal_model *m, int family, int instance,
                             modal_fastride_row *row)
{
    static const char *const elem[] = {"seat", "seat", "suspension", "tyre"};
    if (family < 0 || family > MODAL_FASTRIDE_TYRE_FORCE)
        return MODAL_EINPUT;
    const modal_element *e = find_element(m, elem[family], instance);
    if (!e)
        return MODAL_EINPUT;
    memset(row, 0, sizeof *row);
    row->road = -1;
    for (int t = 0; t < e->nterm; t++) {
        int body = is_body(m->dofs[e->dof[t]].group);
        double c = e->coef[t];
        switch (family) {
        case MODAL_FASTRIDE_FLOOR: /* delta = body point - seat: the body terms */
            if (!body)
                continue;
            break;
        case MODAL_FASTRIDE_SEAT_TRAVEL: /* seat - floor = -delta */
        case MODAL_FASTRIDE_SUSPENSION:  /* body corner - wheel = -delta */
            c = -c;
            break;
        default: /* tyre force k (x_w - u) + c (x_w' - u') */
            break;
        }
        row->dof[row->nterm] = e->dof[t];
        row->cq[row->nterm] = family == MODAL_FASTRIDE_TYRE_FORCE ? e->k_eq * c : c;
        row->cv[row->nterm] = family == MODAL_FASTRIDE_TYRE_FORCE ? e->c * c : 0.0;
        row->nterm++;
    }
    if (family == MODAL_FASTRIDE_TYRE_FORCE) {
        row->road = e->road;
        row->du = -e->k_eq;
        row->dv = -e->c;
    }
    return MODAL_OK;
}

/* ---- a half as a model (for measurements and cross-checks) ------------------------ */

modal_model *modal_fastride_half_model(const modal_model *m, int half, int *coord,
                                       modal_error *err)
{
    int P[MAXN] = {0};
    double sgn[MAXN] = {0};
    if (!m || m->n > MAXN || (half != 0 && half != 1))
        return modal_error_set(err, MODAL_EINPUT, "half model: bad argument"), NULL;
    if (!mirror_map(m, P, sgn))
        return modal_error_set(err, MODAL_EINPUT, "half model: the model is not "
                               "mirror-symmetric"), NULL;
    fr_system *hs = malloc(2 * sizeof *hs);
    modal_model *h = calloc(1, sizeof *h);
    if (!hs || !h)
        goto nomem;
    make_halves(m, P, sgn, &hs[0], &hs[1]);
    const fr_system *s = &hs[half];
    size_t n = s->n;
    *h = *m;
    h->n = n;
    h->nelem = 0;
    h->elems = NULL;
    h->dofs = calloc(n, sizeof *h->dofs);
    h->M = calloc(n * n, sizeof *h->M);
    h->K = calloc(n * n, sizeof *h->K);
    h->C = calloc(n * n, sizeof *h->C);
    h->Kt = calloc(n * MODAL_NROAD, sizeof *h->Kt);
    h->Ct = calloc(n * MODAL_NROAD, sizeof *h->Ct);
    h->q_static = calloc(n, sizeof *h->q_static);
    if (!h->dofs || !h->M || !h->K || !h->C || !h->Kt || !h->Ct || !h->q_static)
        goto nomem;
    for (size_t p = 0; p < n; p++) {
        h->dofs[p] = m->dofs[s->bdof[p][0]];
        h->dofs[p].mass = s->m[p];
        h->M[p + n * p] = s->m[p];
        for (int r = 0; r < MODAL_NROAD; r++) { /* antisymmetric input: L = +1, R = -1 */
            double g = (half == 1 && m->road_side[r]) ? -1.0 : 1.0;
            h->Kt[p + n * (size_t)r] = g * s->Kt[p + n * (size_t)r];
            h->Ct[p + n * (size_t)r] = g * s->Ct[p + n * (size_t)r];
        }
    }
    memcpy(h->K, s->K, n * n * sizeof *h->K);
    memcpy(h->C, s->C, n * n * sizeof *h->C);
    for (size_t i = 0; i < m->n; i++)
        coord[i] = s->coord[i];
    free(hs);
    return h;
nomem:
    free(hs);
    modal_model_destroy(h); /* every pointer is NULL or its own */
    modal_error_set(err, MODAL_ENOMEM, "out of memory for the half model");
    return NULL;
}

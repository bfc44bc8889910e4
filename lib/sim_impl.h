/* sim_impl.h - private to the time-domain simulation: the modal_sim
 * structure and what its files share.  The public contract is modal/sim.h;
 * nothing here is part of it.
 *
 *   sim.c            create/destroy: state matrices, the dense one-step map,
 *                    the propagator and stepper, output matrices
 *   sim_input.c      the road as the tyres see it, road events (sim_input.h)
 *   sim_linear.c     the linear steppers (dense, modal)
 *   sim_modal.c      the modal (eigenvector) propagator
 *   sim_check.c      the accuracy check of a propagator (steady state)
 *   sim_nonlinear.c  the nonlinear stepper (cubic springs, ETD2RK)
 *   sim_run.c        the run loop, output blocks, the settling pass
 *   sim_summary.c    peaks, final values, settling extent
 *
 * The stepper is chosen once by modal_sim_create, as SUNDIALS attaches its
 * linear solver: the run loop calls it through s->stepper only. */
#ifndef MODAL_SIM_IMPL_H
#define MODAL_SIM_IMPL_H

#include <stddef.h>
#include "modal/expm.h"
#include "modal/sim.h"
#include "sim_input.h"

#define NR MODAL_NROAD
#define BLOCK 256    /* samples per output dgemm */
#define NL_CACHE 8   /* Van Loan matrices kept for the nonlinear step sizes */

/* Van Loan matrices of the nonlinear system for one step h. */
struct nl_cache { double h; double *Phi, *G1, *G2; };

/* What a linear run carries from step to step (the same steps as
 * modal_sim_linear_advance, with fewer road queries): per tyre a lower bound
 * of the time of its next event after the current step (no event search
 * before it: modal_road_next_event is monotonic), and the input u(t1+),
 * u'(t1+) at the end of the last step, which is the next sample's. */
struct lin_cache {
    double te[NR];
    double tn, un[NR], dun[NR];
    int have;
};

typedef struct sim_stepper sim_stepper;

struct modal_sim {
    modal_sim_opts opts;
    size_t n, ns, nsamp, nout;
    size_t nwatch;              /* the last nwatch outputs: x alone, no summaries */
    double dt;
    int hold, prop;
    modal_sim_input in;         /* speed, delays and tracks of the tyres */
    const sim_stepper *stepper; /* set once by modal_sim_create */
    double *A, *B, *P;          /* state matrices (ns x ns, ns x NR, n x NR) */
    double *F;                  /* [Phi, G1 - G2/h, G2/h] for h = dt, ns x (ns + 2 NR) */
    double *Phi_h, *G1_h, *G2_h;/* scratch for split steps */
    double *Cout;               /* sim_ny x (ns + 2 NR + mnl): [z; u; u'; r] -> [x; v; a],
                                   rows as sim_row */
    unsigned char *out_force;   /* nout: 1 for a force output (not in the nonlinear report) */
    double *Xb, *Yb, *tb;       /* output blocks; Xb holds (ns + 2 NR + mnl) x BLOCK */
    double *z, *zin, *zout;
    modal_expm_work *ew;        /* for blocks up to ns + 2 (NR + mnl) */
    struct lin_cache lc;        /* per run */
    /* modal propagator: z = T xi with T the real eigenvector basis of A */
    double *T, *Tinv;           /* ns x ns */
    double *Em;                 /* ns x 2: per coordinate, its 1x1 or 2x2 block row */
    int *pair;                  /* ns: 0 real, 1 first of a pair, 2 second */
    double *Gm;                 /* ns x 2 NR: T^-1 [G1 - G2/h, G2/h] */
    double rcond;               /* reciprocal condition number of T */
    /* nonlinear runs: cubic remainders r_e of the nl elements */
    size_t mnl;                 /* number of cubic elements (0 unless opts.nonlinear) */
    int *nl_dof;                /* mnl x MODAL_ELEM_MAXTERMS */
    double *nl_coef;            /* mnl x MODAL_ELEM_MAXTERMS */
    int *nl_nterm, *nl_road;
    double *nl_kc, *nl_ds;
    double *Bx;                 /* ns x (NR + mnl): [B, B_N], B_N = [0; -M^-1 g_e] */
    struct nl_cache cache[NL_CACHE];
    int cache_next;
    int nl_level;               /* dyadic substep level, carried from step to step */
    double *rn, *rE, *zE, *zT, *zl, *ux, *z1, *zh; /* scratch */
    modal_sim_nl_report rep;
};

/* The output matrix's rows: x of all nout outputs, then v and a of the
 * first sim_nsum (the summarized ones; the watched outputs after them have
 * x alone).  The sample callback gets x (nout values: the watched after the
 * rest), v and a (sim_nsum values). */
static inline size_t sim_nsum(const modal_sim *s) { return s->nout - s->nwatch; }
static inline size_t sim_ny(const modal_sim *s) { return s->nout + 2 * sim_nsum(s); }
static inline size_t sim_row(const modal_sim *s, int k, size_t i)
{
    return k == 0 ? i : s->nout + (size_t)(k - 1) * sim_nsum(s) + i;
}

/* ---- the steppers ---- */

struct sim_stepper {
    /* Reset the per-run state before a pass from rest. */
    void (*begin)(modal_sim *s);
    /* Complete the column [z; u(t+); u'(t+); r] of the sample at t, whose z
     * part is already filled. */
    void (*sample)(modal_sim *s, const modal_road *road, double t, double *col);
    /* z (the state at t) -> t + dt; up = u(t+), the sample's input. */
    int (*advance)(modal_sim *s, const modal_road *road, double t, double *z, const double *up);
    /* The propagator: z <- one step without road events from [z; u+; u-]
     * (z in its own coordinates), and the change to and from the state
     * coordinates (NULL: z is the state). */
    void (*plain)(modal_sim *s, double *z, const double *up, const double *um);
    void (*transform)(modal_sim *s, double *z, int to_state);
    /* 1 if a pass can resume at a sample from its z and s->lc alone (the
     * linear steppers): the settling pass then reruns only the spans it
     * needs, from points the first pass kept (sim_run.c). */
    int resumable;
};

extern const sim_stepper modal_sim_stepper_dense;     /* sim_linear.c */
extern const sim_stepper modal_sim_stepper_modal;     /* sim_linear.c */
extern const sim_stepper modal_sim_stepper_nonlinear; /* sim_nonlinear.c */

/* ---- sim_linear.c ---- */

/* z <- [Phi, G1 - G2/h, G2/h] [z; u+; u-]: the dense propagator's step. */
void modal_sim_dense_step(modal_sim *s, double *z, const double *up, const double *um);
/* The linear step z at t -> t + dt, split at road events, without the
 * cache (the stepper's own propagator); the nonlinear stepper runs the
 * linearized system with it. */
int modal_sim_linear_advance(modal_sim *s, const modal_road *road, double t, double *z,
                             const double *up);

/* ---- sim_check.c ---- */

/* The accuracy of propagator prop (DENSE, or MODAL once its basis is made)
 * for model m: *error = the largest relative error in q of the map's fixed
 * point under a constant unit road input, against the static response
 * K^-1 K_t u.  MODAL_OK; MODAL_ESINGULAR if K is singular (a free body: no
 * static response, *error = INFINITY) or the map has no fixed point;
 * MODAL_ENOMEM. */
int modal_sim_steady_error(const modal_sim *s, const modal_model *m, int prop, double *error);

/* ---- sim_modal.c: the modal (eigenvector) propagator ---- */

/* T, T^-1, the per-step rotations Em and Gm = T^-1 [G1 - G2/h, G2/h] (needs
 * s->A and s->F).  MODAL_ESINGULAR if T is ill-conditioned. */
int modal_sim_modal_init(modal_sim *s, modal_error *err);
/* xi <- exp(Lambda dt) xi + Gm [u+; u-] */
void modal_sim_modal_step(modal_sim *s, double *xi, const double *up, const double *um);
/* z = T xi (to_state = 1) or xi = T^-1 z (0), in place. */
void modal_sim_modal_transform(modal_sim *s, double *v, int to_state);
/* C (ny x ns, column-major) <- C T: outputs straight from modal coordinates. */
int modal_sim_modal_outputs(const modal_sim *s, double *C, size_t ny);

/* ---- sim_nonlinear.c ---- */

/* Number of cubic elements of m. */
size_t modal_sim_nl_count(const modal_model *m);
/* The cubic elements of m, B_N and the nonlinear workspaces (after the
 * state matrices are built; s->mnl already counted). */
int modal_sim_nl_init(modal_sim *s, const modal_model *m, modal_error *err);

/* ---- sim_summary.c: peaks, final values, settling ---- */

void modal_sim_summary_reset(modal_sim_channel_summary *sum, size_t nout);
/* Peaks and final values of the sample x, v, a (no outputs each) at t. */
void modal_sim_summary_update(modal_sim_channel_summary *sum, const double *x, const double *v,
                              const double *a, size_t no, double t);

/* The range of x of every output over consecutive spans of samples, in at
 * most XR_CAP spans (pairs are merged, doubling the span, when full): after
 * the first pass it tells how far the settling pass has to go. */
#define XR_CAP 256
typedef struct modal_sim_xranges {
    size_t span, len, fill; /* samples per entry, entries, samples in the last */
    size_t no, nsamp;       /* outputs, samples of the run */
    double *lo, *hi;        /* XR_CAP x no */
} modal_sim_xranges;

int modal_sim_xranges_init(modal_sim_xranges *xr, size_t no, size_t nsamp);
void modal_sim_xranges_free(modal_sim_xranges *xr);
void modal_sim_xranges_add(modal_sim_xranges *xr, const double *x);
/* The settling band of every output: 2 % of its peak |x|, infinite for a
 * channel that carries rounding noise only. */
void modal_sim_settle_band(const modal_sim_channel_summary *sum, size_t no, double *band);
/* Samples [0, k) hold every |x - final| > band: k. */
size_t modal_sim_xranges_extent(const modal_sim_xranges *xr,
                                const modal_sim_channel_summary *sum, const double *band);
/* The same for output i alone: the end of the last span with an x beyond its
 * band (0 if none); its span begins xr->span samples earlier (or at 0). */
size_t modal_sim_xranges_last(const modal_sim_xranges *xr, const modal_sim_channel_summary *sum,
                              const double *band, size_t i);

#endif

/* modal/sim.h - time-domain runs by exact state-space exponential integration.
 *
 * State (doc/model.md, "Equations of motion and the road"): z = [q; w],
 * w = q' - P u, P = M^-1 C_t, which removes u' from the state equation (the
 * tyre damper's impulse at a road step is then a jump of q' = w + P u,
 * carried exactly):
 *     z' = A z + B u,   A = [ 0  I ; -M^-1 K  -M^-1 C ],
 *                       B = [ P ; M^-1 (K_t - C P) ].
 * Outputs:  x = q,  v = w + P u,
 *           a = q'' = -M^-1 (K q + C v - K_t u) + P u'
 *             =  -M^-1 K q - M^-1 C w + M^-1 (K_t - C P) u + P u'.
 * At a road step the reported v and a are the one-sided values just AFTER
 * the step (u, u' right limits); the Dirac in a is not reported.
 *
 * Discretization over a step h with the input linear in between (first-order
 * hold, exact for piecewise-linear roads; zero-order hold takes u constant):
 *     z(t+h) = Phi z(t) + (G1 - G2/h) u(t+) + (G2/h) u(t+h-),
 * Phi = e^{Ah}, G1 = int_0^h e^{As} ds B, G2 = int_0^h (h-s) e^{As} ds B, all
 * from one block exponential (Van Loan 1978, modal/expm.h).  Breakpoints of
 * the road (steps, kinks; modal_road_next_event) that fall between samples
 * split the step there, so step, ramp and pothole runs are exact for any dt.
 * Sampled roads (random, measured) are resampled at the time step.
 *
 * Propagators: DENSE applies [Phi, G0, G1h] to [z; u+; u-] (dgemv) per step;
 * MODAL uses A = V diag(lambda) V^-1 (LAPACKE_dgeev, V^-1 by dgesv) and
 * propagates modal coordinates by e^{lambda h} (O(2n) per step).  AUTO takes
 * MODAL when V is well conditioned, DENSE otherwise.  Outputs are formed in
 * blocks of samples with one dgemm.  Between road events a step needs the
 * road only at its end (the next sample's input; events are looked up once
 * per event, not per step).  Memory: O(n^2 + blocks), independent of the
 * run length (output is streamed through a callback).
 *
 * Nonlinear runs (opts.nonlinear = 1): every element with k_cubic != 0 adds
 * the force remainder r = B (3 delta_s d^2 + d^3) (d its dynamic deflection,
 * including the road for a tyre) to the linear system, whose part A z + B u
 * stays exact.  Integrated by ETD2RK (Cox & Matthews 2002: the remainder
 * linear in time over the step, through the same Van Loan exponential with
 * the joint input [u; r]) with step-doubling error control on dyadic
 * substeps dt/2^k (local error <= rtol max(|z|_inf, 1e-3)).  The linearized
 * run is propagated alongside and the largest differences are kept
 * (modal_sim_nl_report_get).  Always the DENSE propagator.
 *
 * Cost (the paper's run, 25 001 samples, 78 states, 11 outputs): create
 * ~2.4 ms (dgeev + one 86 x 86 exponential), run ~7.5 ms with the modal
 * propagator (3 ms of it the 33 x 86 output dgemm), ~20 ms dense; settling
 * times add a partial second run over a few spans of samples (~0.5 ms, see
 * modal_sim_run).
 */
#ifndef MODAL_SIM_H
#define MODAL_SIM_H

#include <stddef.h>
#include <stdio.h>
#include "modal/model.h"
#include "modal/outputs.h"
#include "modal/road.h"
#include "modal/status.h"

enum modal_hold { MODAL_HOLD_FOH = 0, MODAL_HOLD_ZOH = 1 };
enum modal_prop { MODAL_PROP_AUTO = 0, MODAL_PROP_DENSE = 1, MODAL_PROP_MODAL = 2 };

typedef struct modal_sim_opts {
    double dt;        /* output/sample step (s), > 0; default 1e-3 */
    double duration;  /* run length (s), > 0; samples t_k = k dt, k = 0..round(T/dt) */
    double speed;     /* m/s, > 0; the road delays are (d1+d2)/speed */
    int hold;         /* enum modal_hold (default FOH) */
    int propagator;   /* enum modal_prop (default AUTO) */
    int nonlinear;    /* 1: integrate the cubic springs (model->nonlinear) */
    double rtol;      /* nonlinear local error tolerance (default 1e-8) */
} modal_sim_opts;

/* The defaults: the paper's run (dt 1 ms, 25 s, 20 m/s, FOH, AUTO). */
void modal_sim_opts_default(modal_sim_opts *o);

/* Called once per sample, in time order: x, v, a of the nout outputs
 * (units m, m/s, m/s^2 or rad, rad/s, rad/s^2).  Return 0 to go on, nonzero
 * to stop the run (modal_sim_run then returns that value). */
typedef int (*modal_sim_sample_fn)(void *ctx, size_t k, double t, const double *x,
                                   const double *v, const double *a, size_t nout);

/* Summary of one output channel over a run. */
typedef struct modal_sim_channel_summary {
    double peak[3];       /* max |x|, |v|, |a| */
    double peak_time[3];  /* when (s) */
    double final[3];      /* values at the last sample */
    double settling_time; /* last t with |x - x_final| > 2 % of peak |x|
                             (0 if never; needs settling = 1 in modal_sim_run) */
} modal_sim_channel_summary;

typedef struct modal_sim modal_sim; /* opaque: discretization + workspaces */

/* Discretize the model for opts (copies what it needs from m; m may be freed
 * afterwards).  MODAL_EINPUT for bad opts (non-positive dt, duration, speed),
 * MODAL_ESINGULAR for a singular M. */
modal_sim *modal_sim_create(const modal_model *m, const modal_sim_opts *opts,
                            modal_error *err);
void modal_sim_destroy(modal_sim *s); /* NULL is a no-op */

/* Choose the output DOFs (indices into model->dofs; default: every DOF).
 * Copies dof[0..nout). */
int modal_sim_set_outputs(modal_sim *s, const int *dof, size_t nout, modal_error *err);

/* Choose the outputs as rows (modal/outputs.h; copied into the output
 * matrix): x is the row's value; v and a are its first and second time
 * derivatives for rows without velocity or road terms (DOFs, floorN,
 * seat_travelN, suspensionN); a force (tyre_forceN) gives its value in x
 * and 0 in v and a (they would need u'').  A DOF row gives the same bits
 * as modal_sim_set_outputs.  MODAL_EINPUT for a bad row. */
int modal_sim_set_output_rows(modal_sim *s, const modal_output *rows, size_t nout,
                              modal_error *err);

/* The same, the last nwatch rows (0 <= nwatch < nout) only watched: their
 * value is formed, after the other outputs' x, and nothing else (no v or a,
 * no summary, no settling time, not in the nonlinear report).  The sample
 * function then gets x with nout values (the watched last), v and a with
 * nout - nwatch, and nout - nwatch as its count; summaries are nout - nwatch.
 * `modal step` watches the tyre forces for lift-off this way: their v and a
 * were a sixth of its output rows. */
int modal_sim_set_output_rows_watched(modal_sim *s, const modal_output *rows, size_t nout,
                                      size_t nwatch, modal_error *err);
size_t modal_sim_nout(const modal_sim *s); /* outputs, the watched ones included */

/* The continuous-time linear model the run integrates, for other tools
 * (MATLAB/Octave ss and lsim, scipy.signal.StateSpace):
 *     z' = A z + B u,    y = C z + D u + E u'
 * z = [q; w] (ns = 2n states, modal_sim_nstates): q the DOF displacements
 * from static equilibrium (m, rad), w = q' - P u with P = M^-1 C_t, which
 * keeps u' out of the state equation (the tyre dampers' impulse at a road
 * step is a jump of q' = w + P u); u the MODAL_NROAD road displacements under
 * the tyres (u[r] under tyre r + 1, each seeing the road when it gets there:
 * the rear tyres (d1+d2)/v after the front ones); y, for output i of dof[i],
 * rows 3i, 3i+1, 3i+2: its x = q, v = q' = w + P u and a = q''.  E (the u'
 * term of a, P's row) is zero but for the acceleration of a DOF a tyre
 * damper acts on (a wheel): there y = C z + D u alone is q'' - E u', which
 * differs from q'' while the road's slope changes under that tyre (a Dirac
 * at a step, which modal_sim_run does not report either; the slope itself
 * on a ramp).  Cubic springs linearised at the statics.  A: ns x ns, B:
 * ns x MODAL_NROAD, C: 3 nout x ns, D and E: 3 nout x MODAL_NROAD, all
 * column-major.  MODAL_EINPUT for a DOF out of range, MODAL_ENOMEM. */
int modal_sim_state_space(const modal_sim *s, const int *dof, size_t nout, double *A,
                          double *B, double *C, double *D, double *E, modal_error *err);
size_t modal_sim_nsamples(const modal_sim *s);       /* round(T/dt) + 1 */
int modal_sim_propagator(const modal_sim *s);        /* DENSE or MODAL in use */

/* Run from rest (z = 0) over `road`.  fn may be NULL (summary only); sum may
 * be NULL or an array of nout summaries (nout - nwatch with watched rows).
 * With settling = 1 (and sum) the settling times against the final value
 * and peak are found by running again (the run is deterministic; fn is
 * called in the first pass only) over the stretches of samples whose x
 * range, recorded in the first pass in at most 256 stretches per output,
 * holds each output's last excursion beyond the band: a linear run resumes
 * there from one of 64 states the first pass kept (for the paper's step
 * 1 800 samples), a nonlinear one runs from rest up to the last of them
 * (for a step: the first few seconds); otherwise settling_time is 0.  Reuses the
 * workspaces: call it as often as wanted.  Returns MODAL_OK, a negative
 * status (MODAL_EINPUT if a nonlinear run diverges: its state overflows),
 * or fn's nonzero return value. */
int modal_sim_run(modal_sim *s, const modal_road *road, modal_sim_sample_fn fn, void *ctx,
                  modal_sim_channel_summary *sum, int settling, modal_error *err);

/* After a nonlinear run: max over samples and outputs (motions: force
 * outputs are left out) of |x_nl - x_lin| per quantity (x, v, a), when and
 * where, and the number of accepted and rejected (double) steps.
 * MODAL_EINPUT if the sim is not nonlinear. */
typedef struct modal_sim_nl_report {
    double max_diff[3];
    double max_diff_time[3];
    int max_diff_out[3];      /* output index of the maximum */
    size_t accepted, rejected;
} modal_sim_nl_report;
int modal_sim_nl_report_get(const modal_sim *s, modal_sim_nl_report *rep);

/* The discrete matrices for a step h (for tests): Phi (ns x ns), G1, G2
 * (ns x MODAL_NROAD), ns = 2n, column-major. */
int modal_sim_discretize(const modal_sim *s, double h, double *Phi, double *G1, double *G2);
size_t modal_sim_nstates(const modal_sim *s);

/* Fast CSV output of the samples: modal_sim_csv_create, modal_sim_csv_sample
 * (a modal_sim_sample_fn), modal_sim_csv_finish, modal_sim_csv_destroy. */
#include "modal/sim_csv.h"

#endif

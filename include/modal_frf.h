/* modal_frf.h - frequency response of every DOF to road input.
 *
 * Equation of motion (modal_model.h):  M q'' + C q' + K q = K_t u + C_t u'.
 * Road inputs are tracks: the wheels of a track see the same profile, each
 * wheel r delayed by tau_r (model->road_delay, (d1+d2)/v on the rear wheels),
 * applied exactly as the factor e^{-i w tau_r}.  Two road cases:
 *   MODAL_ROAD_SAME         one profile under all four wheels (the paper's
 *                           run): 1 input.
 *   MODAL_ROAD_INDEPENDENT  uncorrelated left and right tracks: 2 inputs,
 *                           input 0 = left (road_side 0: wheels 1, 2),
 *                           input 1 = right (wheels 3, 4).  Output PSD of
 *                           such a road is |H_L|^2 G + |H_R|^2 G.
 * H is the complex response of DOF q_o per unit road displacement of the
 * input (m/m, rad/m): the transmissibility.  deriv 1 / 2 multiply by i w /
 * -w^2 (response velocity / acceleration per unit road displacement).
 * Output acceleration per road acceleration equals H of deriv 0.
 *
 * Two methods, same contract:
 *   modal_frf_modal   superposition over the damped complex modes of
 *                     modal_modes (A = V diag(l) V^-1, x = [q; q']):
 *                       H(w) = V_q (i w - l)^-1 V^-1 [0; M^-1 (K_t + i w C_t)] D(w) P
 *                     with D(w) = diag(e^{-i w tau_r}) and P the wheel-to-
 *                     input map.  The mode-input projections of K_t and C_t
 *                     are precomputed per call (wheels with equal delay are
 *                     summed), then each frequency costs one complex reciprocal
 *                     per mode and a product (nout x 2n) x (2n x
 *                     frequencies) done by cblas_zgemm in blocks.  Exact for
 *                     any delay (no Pade), no transfer-function polynomials.
 *   modal_frf_direct  the reference: per frequency, LAPACKE_zgesv of
 *                       (K - w^2 M + i w C) X = (K_t + i w C_t) D(w) P.
 *                     O(n^3) per frequency.
 * Both accept f = 0 (lin grids).  The modal method needs modes created with
 * modal_modes_create (damped part present) from the same model.
 *
 * Workspaces are sized once (DOFs n, outputs nout) and reused: the
 * evaluation functions never allocate.  A workspace made for (n, nout)
 * serves any model with at most n DOFs and any call with at most nout outputs.
 * The functions keep no state outside the workspace: one workspace per
 * thread makes them safe to run in parallel.
 */
#ifndef MODAL_FRF_H
#define MODAL_FRF_H

#include <complex.h>
#include <stddef.h>
#include "modal_model.h"
#include "modal_modes.h"
#include "modal_status.h"

enum modal_road_case { MODAL_ROAD_SAME = 0, MODAL_ROAD_INDEPENDENT = 1 };

/* "same" / "independent" -> case, or -1.  Names for reports. */
int modal_road_case_lookup(const char *name);
const char *modal_road_case_name(int road_case);

/* Number of inputs of a road case: 1 (same), 2 (independent), 0 if invalid. */
size_t modal_frf_ninputs(int road_case);

enum modal_deriv { MODAL_DISP = 0, MODAL_VEL = 1, MODAL_ACC = 2 };

/* What to compute. */
typedef struct modal_frf_spec {
    const int *out_dof;   /* nout DOF indices (0..n-1), e.g. from
                             modal_model_output_index / _named_outputs */
    size_t nout;
    int road_case;        /* enum modal_road_case */
    int deriv;            /* enum modal_deriv */
    const double *delay;  /* MODAL_NROAD wheel delays (s), >= 0, or NULL for
                             model->road_delay (use it for another speed:
                             tau_r(v) = road_delay[r] * model->speed / v) */
} modal_frf_spec;

/* ---- frequency grids ------------------------------------------------- */

enum modal_spacing { MODAL_SPACING_LOG = 0, MODAL_SPACING_LIN = 1, MODAL_SPACING_THIRD = 2 };

/* "log" / "lin" / "third-octave" -> spacing, or -1. */
int modal_frf_spacing_lookup(const char *name);

/* Number of frequencies of a grid: `points` for log/lin; for third-octave
 * the number of one-third-octave centre frequencies 10^(x/10) Hz (IEC 61260
 * base-10 exact mid-band frequencies, band number x integer) inside
 * [fmin, fmax] (points ignored).  Returns 0 for invalid arguments. */
size_t modal_frf_grid_size(int spacing, double fmin, double fmax, size_t points);

/* Fill f_hz (capacity cap) with the grid, ascending, endpoints included for
 * log/lin.  Checks: finite, 0 <= fmin < fmax (fmin > 0 for log and
 * third-octave), points >= 2 for log/lin, at least one third-octave band.
 * Writes the count to *nf.  MODAL_EINPUT (message names the option
 * --fmin/--fmax/--points) on bad input or too small cap. */
int modal_frf_grid(int spacing, double fmin, double fmax, size_t points,
                   double *f_hz, size_t cap, size_t *nf, modal_error *err);

/* Nominal (preferred, rounded) label of an exact third-octave centre
 * frequency, e.g. 6.30957 -> 6.3 (ISO 266); returns f itself if it is not
 * near a band centre. */
double modal_frf_third_octave_nominal(double f_hz);

/* ---- workspace and evaluation ----------------------------------------- */

typedef struct modal_frf_ws modal_frf_ws; /* opaque */

/* Workspace for models with up to n DOFs and calls with up to nout outputs.
 * NULL if out of memory or n == 0 or nout == 0. */
modal_frf_ws *modal_frf_ws_create(size_t n, size_t nout);
void modal_frf_ws_destroy(modal_frf_ws *ws); /* NULL is a no-op */

/* Complex response at nf frequencies f_hz (Hz, >= 0) into
 *     H[(k * nout + o) * ninputs + t]     k frequency, o output, t input
 * (so for MODAL_ROAD_SAME simply H[k * nout + o]).
 * Returns MODAL_OK; MODAL_EINPUT (message) for a bad spec (DOF out of range,
 * unknown road case or deriv, negative delay, negative or non-finite
 * frequency, sizes beyond the workspace), MODAL_EINPUT if md has no damped
 * decomposition, MODAL_ESINGULAR if M is not positive definite or a mode
 * pole lies on the frequency (undamped mode hit exactly), MODAL_ELAPACK. */
int modal_frf_modal(const modal_model *m, const modal_modes *md, const modal_frf_spec *spec,
                    const double *f_hz, size_t nf, double complex *H, modal_frf_ws *ws,
                    modal_error *err);

/* Same contract by the direct complex solve (md not needed);
 * MODAL_ESINGULAR if the dynamic stiffness is singular at some frequency. */
int modal_frf_direct(const modal_model *m, const modal_frf_spec *spec, const double *f_hz,
                     size_t nf, double complex *H, modal_frf_ws *ws, modal_error *err);

/* ---- named outputs ------------------------------------------------------- */

#define MODAL_FRF_NAME_MAX 48

/* One requested output: the response of DOF `dof` per unit road input, or
 * with ref >= 0 the ratio of two responses, dof over ref (seat_to_headN:
 * head over seat, the seat-to-head transmissibility). */
typedef struct modal_frf_output {
    char name[MODAL_FRF_NAME_MAX];
    int dof;
    int ref;                     /* -1, or the DOF in the denominator */
} modal_frf_output;

/* Resolve a comma-separated list of output names: any DOF name, the aliases
 * seatN / headN (modal_model_output_index), seat_to_headN; "all" alone gives
 * every DOF in model order; NULL or "" gives the named outputs
 * (modal_model_named_outputs: seat1..4, head1..4, body_bounce, pitch, roll).
 * Writes up to cap outputs and their count to *nout.  MODAL_EINPUT with a
 * message "--outputs: unknown output 'x' (...)" naming the bad entry, an
 * empty entry or a head/seat of an empty seat; also if cap is too small. */
int modal_frf_parse_outputs(const modal_model *m, const char *list, modal_frf_output *out,
                            size_t cap, size_t *nout, modal_error *err);

/* Seat-to-head (or any a-over-b) transmissibility from two output columns of
 * H (same layout): R[k * ninputs + t] = H[.. oa ..] / H[.. ob ..] per input.
 * A zero denominator gives NaN. */
void modal_frf_ratio(const double complex *H, size_t nf, size_t nout, size_t ninputs,
                     size_t oa, size_t ob, double complex *R);

#endif

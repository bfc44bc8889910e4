/* fastride_impl.h - private: the per-option evaluation of a sweep's fast
 * path (sweep_eval.c): the lowest bounce, seat and head frequencies and any
 * set of spectral figures (a_w, r.m.s.) of linear outputs on an ISO 8608
 * road, to the accuracy of modal_comfort_evaluate at a fraction of its
 * cost, and the damping ratios of the damped modes from eigenvalues alone.
 * The design, the measurements and what did not help are in the comment at
 * the top of fastride.c.
 *
 * One workspace per worker thread, allocated once (no allocation per call):
 *     ws = modal_fastride_ws_create(&comfort_opts, err);
 *     per option:  m = modal_model_create(p, err);
 *                  modal_fastride_evaluate(ws, m, ch, nch, gd0, w, v, &res, err);
 *     modal_fastride_ws_destroy(ws);
 */
#ifndef MODAL_FASTRIDE_IMPL_H
#define MODAL_FASTRIDE_IMPL_H

#include <stddef.h>

#include "modal/comfort.h"
#include "modal/model.h"
#include "modal/status.h"

#define MODAL_FASTRIDE_MAXCH 48                 /* channels of one call */
#define MODAL_FASTRIDE_MAXTERMS MODAL_ELEM_MAXTERMS

/* A linear output of the state and the road, the fields of modal_output
 * (modal/outputs.h on the ride branch) that define one:
 *     y = sum_t cq[t] q[dof[t]] + cv[t] q'[dof[t]] + du u_road + dv u_road'. */
typedef struct modal_fastride_row {
    int nterm;
    int dof[MODAL_FASTRIDE_MAXTERMS];
    double cq[MODAL_FASTRIDE_MAXTERMS], cv[MODAL_FASTRIDE_MAXTERMS];
    int road; /* tyre 0..MODAL_NROAD-1 of the road term, -1: none */
    double du, dv;
} modal_fastride_row;

/* One figure: value = sqrt(int |W(f)|^2 |(i w)^deriv Y(f)|^2 G(f) df) over
 * the comfort band (Y per metre of road, summed over the road case's
 * uncorrelated inputs), and rms the same without W. */
typedef struct modal_fastride_channel {
    modal_fastride_row row;
    int deriv;     /* enum modal_deriv: 2 for an acceleration */
    int weighting; /* enum modal_weighting, or -1 for none */
} modal_fastride_channel;

/* How to evaluate: flags, 0 (AUTO) is the design; the others are for
 * measurements and tests, and FULLMODES for bitwise-equal frequencies. */
enum modal_fastride_method {
    MODAL_FASTRIDE_AUTO = 0,        /* mirror halves when the model is symmetric */
    MODAL_FASTRIDE_NOSPLIT = 1,     /* the whole model even when it is symmetric */
    MODAL_FASTRIDE_FULLMODES = 2,   /* undamped modes of the whole model (dsygvd 39: the
                                       frequencies bit for bit as modal_modes gives them) */
    MODAL_FASTRIDE_LEAF_DIRECT = 4, /* occupant tables by a direct solve per frequency */
    MODAL_FASTRIDE_BAND = 8         /* 3 x 3 body blocks always by the band solve */
};

typedef struct modal_fastride_result {
    double f_bounce_hz, f_seat_hz, f_head_hz; /* as modal_modes_first_of_group */
    double value[MODAL_FASTRIDE_MAXCH];       /* weighted (value = rms without W) */
    double rms[MODAL_FASTRIDE_MAXCH];         /* unweighted */
    int split;          /* 1: solved on the mirror halves */
    int leaves_built;   /* occupant tables built by this call (cache misses) */
} modal_fastride_result;

typedef struct modal_fastride_ws modal_fastride_ws;

/* Workspace for models of up to 39 DOFs on the grid of `o` (band, points,
 * road case; o->weighting is not used: each channel names its own).  NULL
 * (reason in err) on bad options or out of memory. */
modal_fastride_ws *modal_fastride_ws_create(const modal_comfort_opts *o, modal_error *err);
void modal_fastride_ws_destroy(modal_fastride_ws *ws); /* NULL is a no-op */

/* Flags of enum modal_fastride_method (default MODAL_FASTRIDE_AUTO); the
 * occupant tables are dropped. */
void modal_fastride_set_method(modal_fastride_ws *ws, int method);

/* Frequencies and the nch channels of model m on the road (gd0 m^3,
 * waviness) at speed v (m/s, > 0).  No allocation.  MODAL_EINPUT (message)
 * for bad arguments or a model whose coupling graph is not body + attached
 * components (every model modal_model_create builds is); LAPACK failures as
 * MODAL_EINTERNAL / MODAL_ESINGULAR. */
int modal_fastride_evaluate(modal_fastride_ws *ws, const modal_model *m,
                            const modal_fastride_channel *ch, size_t nch, double gd0,
                            double waviness, double speed, modal_fastride_result *res,
                            modal_error *err);

/* The smallest damping ratio -Re l / |l| over the complex eigenvalues l of
 * the damped state matrix of the model of the last successful
 * modal_fastride_evaluate on ws (its mirror halves when it was split: the
 * same eigenvalues to rounding), +INFINITY if none is complex.  These are
 * the damping ratios modal_modes_create gives its underdamped modes (the
 * overdamped ones have ratios > 1), from eigenvalues only (LAPACKE_dgeev
 * without vectors), so that a caller can tell, without the damped
 * eigensolution, that modal_comfort_check_modes cannot refuse the model.
 * No allocation.  MODAL_EINPUT if nothing was evaluated; LAPACK failure as
 * MODAL_EINTERNAL. */
int modal_fastride_min_damping(modal_fastride_ws *ws, double *zeta_min, modal_error *err);

/* ---- rows of the named outputs (until modal/outputs.h is merged) ---- */

/* The row of DOF `dof`. */
void modal_fastride_row_dof(int dof, modal_fastride_row *row);

/* The channels of today's sweep into ch (room for 2 MODAL_NSEATS): Wk
 * accelerations of seat1..seat4, then the heads of the occupied seats.
 * Returns the count. */
size_t modal_fastride_sweep_channels(const modal_model *m, modal_fastride_channel *ch);

/* The ride figures of the model's elements into ch (room for 18): floor1..4
 * (Wk accelerations), seat_travel1..4, suspension1..4, tyre_force1..4
 * (r.m.s.), then roll and pitch (We accelerations).  Returns the count. */
size_t modal_fastride_ride_channels(const modal_model *m, modal_fastride_channel *ch);

/* Rows from the model's own elements, as modal/outputs.h defines them:
 * family 0 floorN (body at seat N's mount), 1 seat_travelN (seat - floor),
 * 2 suspensionN (body corner - wheel N), 3 tyre_forceN (k_t (x_w - u) +
 * c_t (x_w' - u')).  MODAL_EINPUT if the model lacks the element. */
enum { MODAL_FASTRIDE_FLOOR = 0, MODAL_FASTRIDE_SEAT_TRAVEL, MODAL_FASTRIDE_SUSPENSION,
       MODAL_FASTRIDE_TYRE_FORCE };
int modal_fastride_row_named(const modal_model *m, int family, int instance,
                             modal_fastride_row *row);

/* ---- for measurements and cross-checks ---- */

/* The symmetric (half 0) or antisymmetric (half 1) half of a
 * mirror-symmetric model as a model of its own, so that modal_modes_create
 * and modal_comfort_evaluate run on it: its road inputs are the left and
 * right tracks in phase (half 0) or in opposition (half 1, right track
 * negated), under MODAL_ROAD_SAME.  coord[i] (m->n entries) gets the half's
 * DOF carrying model DOF i (-1: none).  NULL (err) if m is not symmetric. */
modal_model *modal_fastride_half_model(const modal_model *m, int half, int *coord,
                                       modal_error *err);

#endif

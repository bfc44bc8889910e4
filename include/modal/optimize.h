/* modal/optimize.h - a continuous optimum within bounds under inequality
 * constraints: numbers in, numbers out.
 *
 * The problem: minimize f(x) over lo <= x <= hi (n variables) subject to
 * g_i(x) <= 0 (m constraints), f and every g_i from ONE evaluation by the
 * caller's callback (in a design study: one option's figures; the callback
 * may also record the evaluation).  Scale the g_i alike (e.g. relative to
 * their bounds, as modal_constraint_violation does): the method weighs
 * them against each other.
 *
 * The method (derivative-free, bound-constrained, nonlinear inequality
 * constraints): NLopt's COBYLA (M. J. D. Powell, "A direct search
 * optimization method that models the objective and constraint functions
 * by linear interpolation", 1994), the variables scaled to the unit box
 * (u = (x - lo) / (hi - lo)) and f divided by |f| at the start, started
 * from the best point of a coarse grid over the box:
 *   levels per variable   3 (the bounds and the midpoint) for n <= 3,
 *                         2 (the bounds) for 4 <= n <= 6, 1 (the centre)
 *                         for n > 6, unless opts.levels says otherwise;
 *   the start             the feasible grid point of lowest f, else the
 *                         one whose largest g_i is smallest;
 *   the first step        half the grid spacing: 0.25 of the box for 3
 *                         levels, 0.5 for 2 (0.25 from the centre).
 * Three levels find the side of a monotone criterion (the optimum on a
 * bound) and the basin of one interior minimum for the price of 3^n
 * evaluations; the local method refines from there.  A problem with
 * several separated minima needs more levels.
 * The result is the best feasible point of ALL evaluations (grid and
 * COBYLA; "feasible": every g_i <= 0 exactly), or, if none was feasible,
 * the evaluation whose largest g_i is smallest, with feasible = 0.
 */
#ifndef MODAL_OPTIMIZE_H
#define MODAL_OPTIMIZE_H

#include <stdatomic.h>
#include <stddef.h>
#include "modal/status.h"

#define MODAL_OPTIMIZE_MAXVARS 16
#define MODAL_OPTIMIZE_MAXCONS 16

/* One evaluation at x (n values, within the bounds): f and g[0..m).
 * Return MODAL_OK, or a status (with err) that stops the optimization.
 * A NaN f or g is an error of the problem (MODAL_EINPUT). */
typedef int (*modal_optimize_fn)(void *ctx, const double *x, double *f, double *g,
                                 modal_error *err);

typedef struct modal_optimize_problem {
    size_t n;                /* variables, 1..MODAL_OPTIMIZE_MAXVARS */
    const double *lo, *hi;   /* bounds, finite, lo[j] < hi[j] */
    size_t m;                /* constraints, 0..MODAL_OPTIMIZE_MAXCONS */
    modal_optimize_fn eval;
    void *ctx;
} modal_optimize_problem;

typedef struct modal_optimize_opts {
    double rtol;             /* relative change of f that ends the search; default 1e-4 */
    size_t max_evals;        /* evaluations in all, grid included (more than the
                                grid: MODAL_EINPUT otherwise); default 200 */
    size_t levels;           /* grid points per variable (1..9); 0 (default): by n, above */
    double active_tol;       /* g_i >= -active_tol: the constraint is active; default 1e-3 */
    double bound_tol;        /* within bound_tol of the box's side: on the bound; 1e-4 */
    const atomic_int *stop;  /* nonzero (e.g. from a signal handler): stop after the
                                current evaluation; NULL: never */
} modal_optimize_opts;

void modal_optimize_opts_default(modal_optimize_opts *o);

/* Why the search ended. */
enum modal_optimize_stop {
    MODAL_OPTIMIZE_CONVERGED = 0,   /* the relative tolerance on f (or on x) was met */
    MODAL_OPTIMIZE_MAX_EVALS = 1,   /* max_evals used */
    MODAL_OPTIMIZE_INTERRUPTED = 2, /* opts.stop */
    MODAL_OPTIMIZE_ROUNDOFF = 3     /* no progress in rounding */
};

typedef struct modal_optimize_result {
    double x[MODAL_OPTIMIZE_MAXVARS];   /* the point (above) */
    double f;
    double g[MODAL_OPTIMIZE_MAXCONS];
    int feasible;                       /* 1: every g_i <= 0 */
    int on_bound[MODAL_OPTIMIZE_MAXVARS]; /* -1 at lo, +1 at hi, 0 inside */
    int active[MODAL_OPTIMIZE_MAXCONS]; /* 1: -active_tol <= g_i <= 0 */
    size_t evals, grid_evals;           /* evaluations in all and of the grid */
    size_t levels;                      /* grid points per variable used */
    int stop;                           /* enum modal_optimize_stop */
    int nlopt_result;                   /* NLopt's code (0 without a COBYLA run) */
    char nlopt_text[32];                /* its name, e.g. "FTOL_REACHED" */
} modal_optimize_result;

/* "converged: the relative change of the criterion fell below the tolerance",
 * ...; NULL for an unknown code. */
const char *modal_optimize_stop_text(int stop);

/* Run the search.  MODAL_OK (res filled, feasible or not);
 * MODAL_EINTERRUPTED when opts.stop stopped it (res holds the best so far,
 * res->evals > 0, or none yet: res->evals = 0); MODAL_EINPUT for a bad
 * problem or options (message), or the status of a failed evaluation (res
 * holds the best before it); MODAL_ENOMEM, MODAL_EINTERNAL (NLopt). */
int modal_optimize_run(const modal_optimize_problem *p, const modal_optimize_opts *o,
                       modal_optimize_result *res, modal_error *err);

#endif

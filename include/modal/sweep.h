/* modal/sweep.h - parameter sweeps: evaluate many design options.
 *
 * An option is the base parameter set with one or two parameters ("axes")
 * set to values from their lists.  Options are numbered in grid order: with
 * two axes, option k has value i0 = k / n1 of axis 0 and i1 = k % n1 of axis
 * 1 (axis 0 is the outer loop).  Every option is evaluated
 * independently:
 *   - model (modal_model_create) and modes (modal_modes_create);
 *   - the lowest body-bounce, seat and head mode (modal_modes_first_of_group
 *     with MODAL_G_BOUNCE, MODAL_G_SEAT, MODAL_G_HEAD): undamped frequency;
 *   - ISO 2631-1 a_w at every seat and head (modal_comfort_evaluate) on the
 *     road (gd0, waviness) at the speed given, or at the option's own
 *     vehicle.speed when none is given;
 *   - optionally the paper's step run (modal_sim_run, a step of step_height
 *     at t = 0 on the front wheels, one wheelbase later on the rear): peak
 *     |acceleration| over the heads;
 *   - optionally the ride figures of modal/ride.h on the same road (one
 *     modal_ride_evaluate call for the figures asked in ride_figures, on
 *     the comfort band and grid, ISO 2631-1 weightings whatever the
 *     comfort weighting): total value, SEAT %, seat travel, suspension
 *     travel, tyre load ratio and the static sags.
 * These are the definitions; a linear model whose damped modes are all
 * resolved by the grid is computed without its damped eigensolution (the
 * mirror halves of a left/right-symmetric car, the occupants condensed onto
 * their seats, small solves per frequency: lib/fastride.c), which gives the
 * frequencies bit for bit and a_w and the ride figures within 1e-9
 * relative of the definitions (~3e-11 measured); any other option (cubic
 * springs, a mode lighter damped than the grid resolves, an ill-conditioned
 * stiffness) is computed as defined above.
 * Which columns an evaluation fills depends on the options
 * (modal_sweep_criterion_available): the mode frequencies and a_w always,
 * head_acc_peak with the step run, a ride column when its figures are
 * asked, so that a sweep pays only for what it reports.
 *
 * modal_sweep_run spreads options over a pool of POSIX threads (each worker
 * owns its workspaces and reuses them; a worker takes the next option under
 * a mutex, at most 4 x threads + 4 options ahead of the last row delivered)
 * and hands finished rows to a callback in option order, from the calling
 * thread.  The workers block asynchronous signals (SIGINT, SIGTERM, ...), so
 * a signal to the process runs the caller's handler in the calling thread;
 * a stop flag set there ends the run after the options in progress.  The
 * numbers do not depend on the number of threads: every option is computed by the same code on its
 * own data (OpenBLAS must run single-threaded inside the workers:
 * openblas_set_num_threads(1), as the command line does).
 *
 * Shards: option range [first, first + count) of the full grid; shard i of N
 * (1-based) is the i-th of N contiguous, nearly equal blocks, so the shards'
 * rows, concatenated in shard order, are the full sweep's rows.
 */
#ifndef MODAL_SWEEP_H
#define MODAL_SWEEP_H

#include <signal.h>
#include <stdatomic.h>
#include <stddef.h>
#include "modal/comfort.h"
#include "modal/params.h"
#include "modal/ride.h"
#include "modal/sim.h"
#include "modal/status.h"

#define MODAL_SWEEP_MAXAXES 2
#define MODAL_SWEEP_KEY_MAX 64
#define MODAL_SWEEP_MAXVALUES 1000000 /* per axis, and options in a grid */

/* One varied parameter. */
typedef struct modal_sweep_axis {
    char key[MODAL_SWEEP_KEY_MAX]; /* "seat.stiffness", "seat.2.stiffness" */
    double *values;                /* n values (malloc'd) */
    size_t n;
} modal_sweep_axis;

/* ---- axes and shards --------------------------------------------------- */

/* Make ax vary parameter `key` over values[0..n) (copied; 1 <= n <=
 * MODAL_SWEEP_MAXVALUES).  The key must be a parameter name
 * (modal_param_lookup; the message suggests the nearest name otherwise);
 * the values are checked by modal_sweep_validate.  Free with
 * modal_sweep_axis_clear.  MODAL_EINPUT, MODAL_ENOMEM. */
int modal_sweep_axis_set(modal_sweep_axis *ax, const char *key, const double *values, size_t n,
                         modal_error *err);
void modal_sweep_axis_clear(modal_sweep_axis *ax); /* frees values; NULL-safe */

/* Options of shard index/count (1-based) of a sweep of `total` options:
 * [*first, *first + *n).  Shards may be empty when count > total. */
void modal_sweep_shard_range(size_t total, size_t index, size_t count, size_t *first,
                             size_t *n);

/* ---- the grid --------------------------------------------------------- */

/* Number of options (product of the axes' lengths); 0 if naxes is 0 or
 * more than MODAL_SWEEP_MAXAXES, or the product exceeds MODAL_SWEEP_MAXVALUES. */
size_t modal_sweep_noptions(const modal_sweep_axis *axes, size_t naxes);

/* The values of option k (grid order above) into vals[0..naxes). */
void modal_sweep_option_values(const modal_sweep_axis *axes, size_t naxes, size_t k,
                               double *vals);

/* Set option k's values into p (a copy of the base set). */
int modal_sweep_option_apply(modal_params *p, const modal_sweep_axis *axes, size_t naxes,
                             size_t k, modal_error *err);

/* Check before any work that every option is a valid parameter set
 * (modal_params_set + modal_params_validate of each), that its model builds
 * (statics solved: no unstable cubic spring, no free body, no overflow) and
 * that no key is varied twice, so that a sweep cannot fail half-way.  The
 * message names the first failing option's values.  The values of every
 * option are checked (~0.4 us each); the models only at the corners of the
 * grid when that decides for every option (every key a linear stiffness,
 * damping, mass, inertia, gravity or speed and the corner models linear:
 * the matrices are affine in the values, see sweep.c), else option by
 * option (~35 us each).  `stop` (may be NULL) is polled before each option,
 * as by modal_sweep_run.  MODAL_EINPUT, MODAL_ENOMEM, MODAL_EINTERRUPTED. */
int modal_sweep_validate(const modal_params *base, const modal_sweep_axis *axes,
                         size_t naxes, const atomic_int *stop, modal_error *err);

/* ---- evaluation -------------------------------------------------------- */

typedef struct modal_sweep_opts {
    double gd0;          /* road displacement PSD at n0 = 0.1 c/m (m^3); default class C */
    double waviness;     /* default 2 */
    double speed;        /* m/s; 0 (default): each option's vehicle.speed */
    modal_comfort_opts comfort; /* band, grid, road case, weighting */
    int with_step;       /* 1: also the step run (default 0) */
    double step_height;  /* m, default 0.3 */
    modal_sim_opts sim;  /* dt, duration, hold, propagator (speed is overwritten) */
    int nthreads;        /* workers; <= 0: the number of online processors */
    char road_class[4];  /* "C" when gd0 is a class value, "" if custom (reports) */
    unsigned ride_figures; /* MODAL_RIDE_* bits of the ride columns to compute
                              (modal_sweep_criterion_figures); default 0: none */
} modal_sweep_opts;

void modal_sweep_opts_default(modal_sweep_opts *o);

/* The road as text for reports: "ISO 8608 class C" or "Gd(n0) = 2.56e-04 m^3, w = 2". */
void modal_sweep_road_describe(const modal_sweep_opts *o, char *buf, size_t cap);

/* Check gd0 > 0, finite waviness, speed >= 0, the comfort options, ride
 * figures among MODAL_RIDE_ALL, and with the step run dt, duration > 0 and
 * a finite step height.  MODAL_EINPUT. */
int modal_sweep_opts_check(const modal_sweep_opts *o, modal_error *err);

/* One option's figures.  NaN where there is nothing (no such mode, empty
 * seat, step run or ride figure not asked).  Maxima are over the occupied
 * seats, or the four wheels. */
typedef struct modal_sweep_result {
    size_t index;                       /* option number in the full grid */
    double value[MODAL_SWEEP_MAXAXES];  /* the varied values */
    double f_bounce_hz, f_seat_hz, f_head_hz;
    double aw_seat[MODAL_NSEATS];       /* m/s^2 */
    double aw_head[MODAL_NSEATS];
    double seat_aw_max, head_aw_max;    /* over occupied seats */
    double seat_aw_mean, head_aw_mean;
    double head_acc_peak;               /* max |a| of the heads in the step run */
    int aw_unresolved;                  /* 1: a mode inside the band is not resolved by
                                           the grid (modal_comfort_check_modes): the
                                           a_w fields are NaN, the rest is computed */
    /* the ride figures (modal/ride.h), when asked */
    double av[MODAL_NSEATS], av_max;    /* vibration total value, m/s^2 */
    double seat_pct[MODAL_NSEATS], seat_pct_max;     /* SEAT %, % */
    double travel_rms[MODAL_NSEATS], travel_rms_max; /* seat travel r.m.s., m */
    double suspension_rms[MODAL_NWHEELS], suspension_rms_max; /* m */
    double tyre_load_ratio[MODAL_NWHEELS], tyre_load_ratio_max; /* 1 */
    double sag[MODAL_NSEATS], sag_max;  /* static compression of the seat mount, m */
    double suspension_sag_max;          /* static compression of the suspension, m */
} modal_sweep_result;

/* Criteria ("best", constraints, Pareto axes) are the result columns by
 * name, ids 0..ncriteria-1 in this order: "f_bounce_hz", "f_seat_hz",
 * "f_head_hz", "seat1_aw".."seat4_aw", "head1_aw".."head4_aw",
 * "seat_aw_max", "head_aw_max", "seat_aw_mean", "head_aw_mean",
 * "head_acc_peak" (the step run), then the ride columns: "seat1_av"..
 * "seat4_av", "av_max", "seat1_pct".., "seat_pct_max",
 * "seat1_travel_rms".., "seat_travel_rms_max", "wheel1_suspension_rms"..,
 * "suspension_rms_max", "wheel1_tyre_load_ratio"..,
 * "tyre_load_ratio_max", "seat1_sag".., "seat_sag_max",
 * "suspension_sag_max".  lookup returns the id or -1. */
int modal_sweep_criterion_lookup(const char *name);
const char *modal_sweep_criterion_name(int id);  /* NULL if out of range */
const char *modal_sweep_criterion_unit(int id);  /* "Hz", "m/s^2", "%", "m", "1"; NULL */
int modal_sweep_criterion_seat(int id); /* the seat 1..4 of a per-seat column; 0: none */
int modal_sweep_ncriteria(void);
double modal_sweep_criterion_value(const modal_sweep_result *r, int id); /* NaN if bad id */

/* The MODAL_RIDE_* figures column `id` needs (0: not a ride column). */
unsigned modal_sweep_criterion_figures(int id);

/* 1 if an evaluation with options o fills column id: the mode and a_w
 * columns always, head_acc_peak with the step run, a ride column when
 * o->ride_figures holds its figures; else 0. */
int modal_sweep_criterion_available(const modal_sweep_opts *o, int id);

/* The name closest to `name` among the criteria (for "did you mean"): a
 * near miss (modal_near_miss), else the first that `name` begins (3
 * characters or more); NULL if neither. */
const char *modal_sweep_criterion_suggest(const char *name);

/* Index in rows[0..n) of the smallest (maximize = 0) or largest value of a
 * criterion, ignoring NaN; the first of equal values.  n if none. */
size_t modal_sweep_best(const modal_sweep_result *rows, size_t n, int criterion,
                        int maximize);

/* A worker's workspace (comfort tables and buffers for models of up to
 * 39 DOFs, the step road).  NULL on bad options or out of memory. */
typedef struct modal_sweep_ws modal_sweep_ws;
modal_sweep_ws *modal_sweep_ws_create(const modal_sweep_opts *o, modal_error *err);
void modal_sweep_ws_destroy(modal_sweep_ws *ws); /* NULL is a no-op */

/* Evaluate one parameter set (used by the pool, by `modal compare` and by
 * the benchmark).  res->index and res->value are left as they are. */
int modal_sweep_evaluate(const modal_params *p, const modal_sweep_opts *o,
                         modal_sweep_ws *ws, modal_sweep_result *res, modal_error *err);

/* Called from the thread that called modal_sweep_run, once per finished
 * option, in option order.  Return 0 to go on, nonzero to stop. */
typedef int (*modal_sweep_row_fn)(void *ctx, const modal_sweep_result *row);

/* Evaluate options [first, first + count) of the grid (validate first:
 * modal_sweep_validate).  `stop` (may be NULL) is polled by the workers: a
 * nonzero value (set from a signal handler) stops them after their current
 * option.  Rows finished before a stop are still delivered, in order.
 * Returns MODAL_OK; MODAL_EINTERRUPTED if stopped by *stop or by the
 * callback; the first failing option's error otherwise (rows before it are
 * delivered).  Memory is bounded by the number of threads, not by count. */
int modal_sweep_run(const modal_params *base, const modal_sweep_axis *axes, size_t naxes,
                    size_t first, size_t count, const modal_sweep_opts *o,
                    modal_sweep_row_fn fn, void *ctx, const atomic_int *stop,
                    modal_error *err);

#endif

/* sweep_choice.h - how `modal sweep`, its merge (`--merge`) and `modal
 * optimize` choose among options: the result columns a run writes, and the
 * marks that depend on the constraints or on other rows (feasible, Pareto,
 * the best, the closest option when none is feasible, a best on the edge of
 * the swept range), with their messages written one way for all three.
 *
 * Rows are compared as written: a figure is rounded to the CSV's 10
 * significant digits (sweep_round) before it is checked against a
 * constraint or another row, so that a reader of the CSV can check every
 * mark and a merge of shards, which has only their CSV, marks the same
 * rows.  The best among the feasible rows is by the exact value (the first
 * of equal values), as without constraints.
 */
#ifndef MODAL_SWEEP_CHOICE_H
#define MODAL_SWEEP_CHOICE_H

#include <stddef.h>
#include <stdio.h>

#include "cli_options.h"
#include "modal/choice.h"
#include "modal/params.h"
#include "modal/sweep.h"

#define SWEEP_MAXCOLS 64
#define SWEEP_MAXKEYS 16      /* varied keys named in messages (optimize: its limit) */
#define SWEEP_KEYTEXT 96      /* "key=value" or a value as written ("%.10g") */

typedef struct sweep_choice {
    int crit, maximize;       /* the best: --minimize / --maximize */
    modal_constraint cons[CLI_MAX_CONSTRAINTS];
    size_t ncons;
    int pareto[CLI_MAX_PARETO], pareto_max[CLI_MAX_PARETO];
    size_t npareto;
    int cols[SWEEP_MAXCOLS];  /* result columns written, in id order */
    size_t ncols;
    unsigned ride_figures;    /* MODAL_RIDE_* bits the columns need */
} sweep_choice;

/* From the parsed options: the criterion, constraints and Pareto axes, and
 * the columns: today's (the mode and a_w columns, head_acc_peak with the
 * step run) and every ride column named by the criterion, a constraint, a
 * Pareto axis or --columns.  A named criterion must be a column of this
 * run (head_acc_peak needs the step run).  MODAL_OK or MODAL_EINPUT. */
int sweep_choice_init(sweep_choice *ch, const cli_opts *o, modal_error *err);

/* A named criterion (--minimize/--maximize, --subject-to, --pareto) of an
 * empty seat (seatN_..., headN_... with seat.N.occupied false in p) has no
 * value in any option: bad input.  0, or 2 with a message naming the option,
 * the criterion and the seat. */
int sweep_choice_check_seats(const sweep_choice *ch, const modal_params *p);

/* The CSV of sweep rows, one way for the sweep and the optimizer's rows:
 * the units line, then the header: the keys, the columns, feasible (with
 * constraints), pareto (with Pareto axes; mark -1 leaves it empty: a
 * shard).  Numbers "%.10g", empty for NaN. */
void sweep_csv_header(FILE *f, const sweep_choice *ch, const char *const *keys, size_t nkeys);
void sweep_csv_row(FILE *f, const sweep_choice *ch, const double *keyvals, size_t nkeys,
                   const modal_sweep_result *r, int feasible, int mark);

/* The value as the CSV writes it ("%.10g" read back); NaN stays NaN. */
double sweep_round(double v);

/* The values of the constraint criteria of a row, rounded, into cv. */
void sweep_constraint_values(const sweep_choice *ch, const modal_sweep_result *r, double *cv);

/* Whether rounded values cv meet every constraint. */
int sweep_feasible(const sweep_choice *ch, const double *cv);

/* What the rows said about the constraints: how many met each one and
 * all of them, and the infeasible option whose largest relative violation
 * is smallest (the first of equal ones), with the constraint it misses
 * most. */
typedef struct sweep_tally {
    size_t rows, feasible;
    size_t met[CLI_MAX_CONSTRAINTS];
    int have_closest;
    size_t closest;           /* 0-based option */
    size_t closest_cons;      /* the constraint it misses most */
    double closest_violation, closest_value;
    size_t nkeys;
    char closest_keys[SWEEP_MAXKEYS][SWEEP_KEYTEXT];
} sweep_tally;

/* Count a row (option, rounded constraint values cv, its keys' values as
 * written); returns 1 if it is feasible. */
int sweep_tally_row(sweep_tally *t, const sweep_choice *ch, size_t option, const double *cv,
                    const char (*keys)[SWEEP_KEYTEXT], size_t nkeys);

/* The Pareto axes of the rows (rounded) and their feasibility, kept until
 * every row is in. */
typedef struct sweep_front {
    double *pts;
    unsigned char *cand, *mark;
    size_t n, cap, dim;
} sweep_front;

int sweep_front_add(sweep_front *f, const sweep_choice *ch, const double *v, int feasible);
/* Mark the front (f->mark[i]); MODAL_OK or MODAL_ENOMEM. */
int sweep_front_mark(sweep_front *f, const sweep_choice *ch, modal_error *err);
void sweep_front_free(sweep_front *f);

/* The best option as the messages name it. */
typedef struct sweep_best {
    int have;
    size_t option;            /* 0-based */
    double value;             /* exact */
    size_t nkeys;
    const char *key[SWEEP_MAXKEYS];
    char keytext[SWEEP_MAXKEYS][SWEEP_KEYTEXT];
    int edge[SWEEP_MAXKEYS];  /* -1: the lowest value swept, +1: the highest, 0 */
} sweep_best;

/* -1 if v is the lowest of lo..hi, +1 the highest, 0 inside or lo = hi. */
int sweep_edge(double v, double lo, double hi);

/* "lowest" / "highest" / NULL for an edge value. */
const char *sweep_edge_name(int edge);

/* The best line (or the no-feasible report) with `prefix` ("modal: ",
 * "(interrupted) ", ""), as `modal sweep` and its merge print it:
 *   best (lowest head_aw_max): option 3: k=v, head_aw_max = 0.4958
 *   best feasible (lowest head_aw_max; 7 of 23 options meet seat_travel_rms_max<=0.01): ...
 * then, for a best on the edge, "  (seat.stiffness at the lowest value
 * swept: the optimum may lie outside the range)"; with no feasible option
 * "no feasible option: ..." naming each constraint's count and the
 * closest option. */
void sweep_choice_report(FILE *f, const char *prefix, const sweep_choice *ch,
                         const sweep_best *b, const sweep_tally *t);

/* The road, speed and band of sweep options as one line for reports:
 * "road: ISO 8608 class C, same profile on both tracks; speed: 20 m/s; ISO
 * 2631-1 Wk, 0.5-80 Hz" (own_speed: the text when each option has its own). */
void sweep_describe_run(const modal_sweep_opts *o, const char *own_speed, char *buf,
                        size_t cap);

/* The constraints as text, "a<=1, b>=2", into buf. */
void sweep_constraints_text(const sweep_choice *ch, char *buf, size_t cap);

/* The Pareto axes as --pareto takes them, "head_aw_max,max:seat_pct_max". */
void sweep_pareto_text(const sweep_choice *ch, char *buf, size_t cap);

#endif

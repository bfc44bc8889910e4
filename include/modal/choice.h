/* modal/choice.h - choosing among evaluated design options: constraints on
 * the criteria of a sweep (modal/sweep.h), feasibility, and Pareto marking.
 *
 * A constraint bounds one criterion, in the criterion's own unit
 * (modal_sweep_criterion_unit):
 *     CRIT<=VALUE     e.g. seat_travel_rms_max<=0.010   (m)
 *     CRIT>=VALUE     e.g. f_seat_hz>=3
 * An option is feasible when it meets every constraint.  The bound itself
 * is met (value <= VALUE, value >= VALUE); a missing value (NaN: an empty
 * seat's column, no such mode) meets nothing.  How far an option misses a
 * constraint is its relative violation |value - VALUE| / |VALUE| (|value -
 * VALUE| for VALUE = 0), 0 when met.
 *
 * Pareto marking: among the candidates (the feasible options), an option
 * dominates another when it is at least as good in every criterion and
 * better in at least one (every criterion minimized unless marked
 * maximized).  The front is the candidates no candidate dominates.  So:
 *   - duplicates (equal in every criterion) do not dominate each other: all
 *     of them are on the front or none is;
 *   - a tie in one criterion is decided by the others (equal head a_w,
 *     less travel: the one with less travel dominates);
 *   - one candidate alone is the front;
 *   - an option with a NaN criterion is no candidate (it cannot be
 *     compared).
 * Equality is of the numbers given: a caller that wants ties as printed
 * rounds first (modal sweep rounds to the 10 digits it writes).
 */
#ifndef MODAL_CHOICE_H
#define MODAL_CHOICE_H

#include <stddef.h>
#include "modal/status.h"

#define MODAL_CONSTRAINT_TEXT_MAX 96 /* a constraint as text, NUL included */

enum modal_constraint_op { MODAL_CONSTRAINT_LE = 0, MODAL_CONSTRAINT_GE = 1 };

typedef struct modal_constraint {
    int crit;     /* criterion id (modal_sweep_criterion_lookup) */
    int op;       /* enum modal_constraint_op */
    double bound; /* finite, in the criterion's unit */
} modal_constraint;

/* Parse "CRIT<=VALUE" or "CRIT>=VALUE" (blanks around CRIT and VALUE are
 * ignored; VALUE as modal/parse.h reads numbers).  MODAL_EINPUT with a message in these terms:
 *   constraint 'x': expected CRIT<=VALUE or CRIT>=VALUE, e.g. ...
 *   constraint 'x': unknown criterion 'y' (did you mean 'z'?)
 *   constraint 'x': bound 'v': expected a finite number (why) */
int modal_constraint_parse(const char *text, modal_constraint *c, modal_error *err);

/* The constraint as it parses back to the same bits ("seat_travel_rms_max<=0.01"),
 * into buf (cap >= MODAL_CONSTRAINT_TEXT_MAX always suffices); returns buf. */
const char *modal_constraint_format(const modal_constraint *c, char *buf, size_t cap);

/* 1 if value meets c (the bound included), 0 otherwise (also for NaN). */
int modal_constraint_met(const modal_constraint *c, double value);

/* The signed relative distance from the bound, <= 0 when met: (value -
 * VALUE) / |VALUE| for <=, (VALUE - value) / |VALUE| for >= (not divided
 * for VALUE = 0); NaN for NaN.  An optimizer's constraint function. */
double modal_constraint_margin(const modal_constraint *c, double value);

/* The relative violation (above): max(0, margin), INFINITY for NaN. */
double modal_constraint_violation(const modal_constraint *c, double value);

/* Pareto marks of n points of dim criteria (1 <= dim <= 16), row-major
 * pts[i * dim + j]; maximize[j] nonzero: criterion j is maximized (NULL:
 * all minimized); candidate[i] nonzero: point i takes part (NULL: all).
 * mark[i] = 1 for the front, 0 for the rest (non-candidates included).
 * Sorts an index of the candidates, then checks each against the front
 * found so far (a dominating point comes first in lexicographic order):
 * O(n log n + n F) for a front of F points, n + 1 indices of memory.
 * MODAL_EINPUT (bad sizes), MODAL_ENOMEM. */
int modal_pareto_mark(const double *pts, size_t n, size_t dim, const int *maximize,
                      const unsigned char *candidate, unsigned char *mark, modal_error *err);

#endif

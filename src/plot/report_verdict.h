/* report_verdict.h - the verdict of `modal report`: the figures that decide
 * (seat and head a_w from comfort.csv, the ride figures of ride.csv) against
 * targets, for this design and optionally a baseline design.
 *
 * Every target is an upper bound: a figure passes if it is at most its
 * target.  The defaults and why (report_targets[].why) are in the report
 * and in `modal report --help`. */
#ifndef MODAL_REPORT_VERDICT_H
#define MODAL_REPORT_VERDICT_H

#include <stddef.h>

#include "modal/params.h"
#include "report_doc.h"

enum {
    REPORT_T_SEAT_AW,
    REPORT_T_HEAD_AW,
    REPORT_T_AV_TOTAL,
    REPORT_T_SEAT_PCT,
    REPORT_T_SEAT_TRAVEL,
    REPORT_T_TYRE_LOAD,
    REPORT_NTARGETS
};

typedef struct report_target_def {
    const char *name;     /* --target NAME=VALUE */
    const char *figure;   /* as the verdict table names it */
    const char *unit;     /* "m/s^2", "%", "m", "1" */
    const char *wheel;    /* "wheel" for a per-wheel figure, else "seat" */
    double def;           /* the default target */
    const char *why;      /* why that default */
} report_target_def;

extern const report_target_def report_targets[REPORT_NTARGETS];

/* The targets in use: the defaults, then the --target options. */
typedef struct report_targets_set {
    double value[REPORT_NTARGETS];
    int given[REPORT_NTARGETS]; /* 1: from --target */
} report_targets_set;

void report_targets_init(report_targets_set *t);
/* Apply "NAME=VALUE" (the argument of --target): 0, or 2 after a message
 * naming --target, what is wrong and the valid names. */
int report_targets_assign(report_targets_set *t, const char *arg);
/* "seat_aw, head_aw, ..." into buf. */
void report_target_names(char *buf, size_t size);

/* The figures of one design at locations 1..4 (NaN: none, e.g. an empty
 * seat: the seat figures are kept only for a seat with an occupant, whose
 * head comfort.csv lists), with the Annex C label of each seat. */
typedef struct report_figures {
    double value[REPORT_NTARGETS][MODAL_NSEATS + 1];
    char label[MODAL_NSEATS + 1][96];
} report_figures;

/* From comfort.csv and ride.csv (paths).  0 or an exit status after a
 * message. */
int report_figures_read(const char *comfort_csv, const char *ride_csv, report_figures *f);

/* The verdict: a sentence naming the worst case (and, with a baseline, the
 * largest change; base_name names the baseline), then the table, a row per
 * figure and seat or wheel (with a baseline: baseline, this design, change
 * in %).  base may be NULL. */
void report_verdict_text(doc *d, const report_targets_set *t, const report_figures *f,
                         const report_figures *base, const char *base_name);
void report_verdict_table(doc *d, const report_targets_set *t, const report_figures *f,
                          const report_figures *base);
/* The table of the targets: which are defaults, and why. */
void report_targets_explain(doc *d, const report_targets_set *t);

#endif

/* cli_range.h - the one range parser of the `modal` tool (sweep --vary,
 * comfort --speeds, plot --speeds) and the other multi-part option values
 * (--vary KEY=RANGE, --shard I/N).
 *
 * A range is
 *   START:STOP:COUNT       COUNT values evenly from START to STOP (ends as
 *                          written); COUNT from 2, or 1 when START = STOP
 *   log:START:STOP:COUNT   geometric from START to STOP (both > 0)
 *   A,B,C                  the values listed (one value alone is a list)
 * Every number as modal/parse.h reads it.  Messages (in a modal_error, for
 * the caller to print after its own prefix) say what is wrong and what was
 * expected, writing the three fields as the option's usage does (`form`,
 * e.g. "start:stop:count" or "FROM:TO:N").
 */
#ifndef MODAL_CLI_RANGE_H
#define MODAL_CLI_RANGE_H

#include <stddef.h>
#include "modal/status.h"
#include "modal/sweep.h"

/* The values of range `spec`, at most max of them, into *values (malloc'd,
 * the caller frees) and *n.  MODAL_OK, MODAL_EINPUT with a message
 * "WHY (expected FORM, log:FORM or a list a,b,c)", MODAL_ENOMEM. */
int cli_range_parse(const char *spec, const char *form, size_t max, double **values, size_t *n,
                    modal_error *err);

/* A list of indices "1,3,5-8" (items separated by commas, each N or A-B with
 * A <= B, every index from 1 to max) into *idx (malloc'd, the caller frees;
 * in the order given, duplicates kept) and *n.  MODAL_OK, MODAL_EINPUT with
 * a message "'ITEM': WHY (a list such as 1,3,5-8 of numbers from 1 to MAX)",
 * MODAL_ENOMEM. */
int cli_index_list_parse(const char *spec, size_t max, size_t **idx, size_t *n,
                         modal_error *err);

/* "KEY=RANGE" of --vary into ax: KEY a parameter name (modal_param_lookup;
 * the message suggests the nearest name otherwise), at most
 * MODAL_SWEEP_MAXVALUES values.  Messages "--vary 'ARG': ..." and
 * "--vary KEY: range 'SPEC': ...".  Free with modal_sweep_axis_clear. */
int cli_axis_parse(const char *arg, modal_sweep_axis *ax, modal_error *err);

/* "KEY=START:STOP" of `modal optimize --vary`: the parameter name into key
 * (MODAL_SWEEP_KEY_MAX bytes) and the bounds, START < STOP ("bounds
 * reversed" otherwise). */
int cli_bounds_parse(const char *arg, char *key, double *lo, double *hi, modal_error *err);

/* "I/N" of --shard (1 <= I <= N <= MODAL_SWEEP_MAXVALUES). */
int cli_shard_parse(const char *spec, size_t *index, size_t *count, modal_error *err);

#endif

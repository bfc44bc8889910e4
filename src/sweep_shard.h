/* sweep_shard.h - what a shard file of `modal sweep --shard I/N --format csv`
 * carries to identify itself, and `modal sweep --merge` that puts the shards
 * back together.
 *
 * A shard CSV is the sweep's CSV (its units line and header) between two
 * comment lines:
 *
 *   # modal sweep shard 2/4: options 51-100 of 200; sweep 3f9a0c5e11d2b7a4; minimize head_aw_max; modal 0.1.0
 *   # units: seat.stiffness=N/m, seat.damping=N s/m, f_bounce_hz=Hz, ...
 *   seat.stiffness,seat.damping,f_bounce_hz,...        (the usual header)
 *   ...                                                (the shard's rows)
 *   # end of modal sweep shard 2/4: 50 rows; best option 57, head_aw_max = 0.49580249999996123
 *
 * With constraints and Pareto axes the first line names them after the
 * criterion, "...; minimize head_aw_max; subject to seat_travel_rms_max<=0.01,
 * seat_sag_max<=0.05; pareto head_aw_max,seat_travel_rms_max; modal 0.2.0",
 * the rows carry their feasible column, and the pareto column is left empty
 * (it needs every row: the merge fills it in).  An empty shard (N > options)
 * says "options none of T" and "0 rows; best: none".  The sweep id is the
 * 64-bit FNV-1a hash of everything that defines the rows and their marks
 * (see sweep_shard_id).  The end line holds the shard's best (feasible)
 * option with its value to 17 digits, so that the merged best is the one
 * the single-machine sweep finds even where the CSV's 10 digits tie; an
 * interrupted run says "N rows, interrupted".  The line formats are written
 * and read here only.  The merge reads a shard with or without the units
 * line and writes the first shard's.
 */
#ifndef MODAL_SWEEP_SHARD_H
#define MODAL_SWEEP_SHARD_H

#include <stdint.h>
#include <stdio.h>
#include "modal/params.h"
#include "modal/sweep.h"
#include "sweep_choice.h"

/* One shard's identity (its first line). */
typedef struct sweep_shard {
    size_t index, count;     /* I/N, 1 <= I <= N */
    size_t first, n, total;  /* options [first, first + n) of total (0-based) */
    uint64_t id;             /* sweep_shard_id */
    sweep_choice choice;     /* criterion, constraints, Pareto axes (not the columns) */
    char version[32];        /* modal_version() of the writer */
} sweep_shard;

/* The end line: rows written, stopped early or not, and the best option. */
typedef struct sweep_shard_end {
    size_t rows;
    int interrupted;
    int have_best;
    size_t best;             /* 0-based option number in the full grid */
    double value;            /* its criterion value, exact */
} sweep_shard_end;

/* FNV-1a 64 of what defines the rows: the modal version, the base parameter
 * set as modal_params_write writes it (every value exactly, and which per-seat
 * or per-wheel values are overrides), the axes (keys and every value's bits),
 * the evaluation options (road, speed, band, points, weighting, road case,
 * the ride figures computed, and with the step run its height, dt, duration
 * and integrator) and the marks' definitions (constraints and Pareto axes,
 * when given).  Not the thread count or the criterion: they do not change
 * the rows.  0 or 1 (out of memory). */
int sweep_shard_id(const modal_params *base, const modal_sweep_axis *axes, size_t naxes,
                   const modal_sweep_opts *o, const sweep_choice *ch, uint64_t *id);

/* Fill sh for the --shard spec "I/N" of this sweep: range, id, criterion,
 * constraints and Pareto axes.  0, or an exit code after a message. */
int sweep_shard_init(sweep_shard *sh, size_t index, size_t count, const modal_params *base,
                     const modal_sweep_axis *axes, size_t naxes, const modal_sweep_opts *o,
                     const sweep_choice *ch);

void sweep_shard_write_head(FILE *f, const sweep_shard *sh);
void sweep_shard_write_end(FILE *f, const sweep_shard *sh, const sweep_shard_end *end);

/* Read the lines back (without or with their newline).  0 on success; -1 if
 * the line is not of that form. */
int sweep_shard_parse_head(const char *line, sweep_shard *sh);
int sweep_shard_parse_end(const char *line, const sweep_shard *sh, sweep_shard_end *end);
int sweep_shard_is_end(const char *line); /* 1 if it starts like an end line */

/* `modal sweep --merge FILE... [-o OUT] [--minimize CRIT | --maximize CRIT]`
 * (argv as for cmd_sweep).  Exit status 0, 1 or 2. */
int sweep_merge_requested(int argc, char **argv);
int cmd_sweep_merge(int argc, char **argv);

#endif

/* sweep_json.h - the JSON of evaluated options, shared by `modal sweep`
 * (one object per row) and `modal compare` (one per design), on cli_json.h:
 * the result columns (criterion ids of modal/sweep.h), null with a
 * reason where an option has no value, and their units. */
#ifndef MODAL_SWEEP_JSON_H
#define MODAL_SWEEP_JSON_H

#include "cli_json.h"
#include "modal/sweep.h"

/* obj[name] = value of every criterion cols[0..ncols) (criterion ids of
 * modal/sweep.h; cols NULL: the ids 0..ncols-1).  0 or -1 (out of memory). */
int sweep_json_criteria(json_t *obj, const modal_sweep_result *r, const int *cols, size_t ncols);

/* units of the criteria cols[0..ncols) (NULL: 0..ncols-1) and of the road
 * ("gd0_m3", "waviness", "speed") in doc. */
int sweep_json_units(json_t *doc, const int *cols, size_t ncols);

/* The unit of a varied parameter (a key of modal/params.h) from the schema;
 * "1" for a flag. */
const char *sweep_key_unit(const char *key);

/* The units line of a sweep or compare CSV (cli_units.h): the varied keys'
 * units from the parameter schema (keys[0..nkeys)), then the criteria
 * cols[0..ncols) (NULL: 0..ncols-1).  0 or -1 (out of memory). */
int sweep_csv_units(FILE *f, const char *const *keys, size_t nkeys, const int *cols,
                    size_t ncols);

#endif

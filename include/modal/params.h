/* modal/params.h - the parameter set of the vehicle-seat-occupant model.
 *
 * A parameter is named "section.key" (e.g. "seat.stiffness").  Sections
 * [vehicle], [body] and [geometry] hold single values.  [wheel] and
 * [suspension] hold one value per wheel (1..4), [seat] and [occupant] one
 * value per seat (1..4): the group value applies to every instance unless an
 * instance section ([wheel.3], [seat.2], [occupant.4]) overrides it.  The
 * same names are used in INI files, in assignments "name=value"
 * ("seat.2.stiffness=12000" sets seat 2 only), in sweeps and in reports.
 * Values are numbers as modal/parse.h reads them (decimal, finite), or
 * true/false for the occupied flags.
 *
 * Files are parsed with inih.  All values are SI (kg, m, s, N, rad).
 * Defaults are the paper's Tables 1 and 2 (Tuncdamar 2021; Abbas 2010).
 */
#ifndef MODAL_PARAMS_H
#define MODAL_PARAMS_H

#include <stdio.h>
#include "modal/status.h"

#define MODAL_NWHEELS 4
#define MODAL_NSEATS 4

/* Where a parameter lives. */
enum modal_param_scope {
    MODAL_SCOPE_GLOBAL = 0, /* one value */
    MODAL_SCOPE_WHEEL = 1,  /* one value per wheel 1..4 */
    MODAL_SCOPE_SEAT = 2    /* one value per seat 1..4 */
};

/* What values are valid. */
enum modal_param_kind {
    MODAL_KIND_POSITIVE = 0, /* finite, > 0 (masses, inertias, speed) */
    MODAL_KIND_NONNEG = 1,   /* finite, >= 0 (stiffness, damping, lengths) */
    MODAL_KIND_REAL = 2,     /* finite, any sign (cubic coefficients) */
    MODAL_KIND_BOOL = 3      /* true/false/yes/no/1/0, stored as 1.0/0.0 */
};

/* Parameter identifiers; the order is the order of `modal defaults`. */
enum modal_param_id {
    MODAL_P_SPEED = 0, MODAL_P_GRAVITY,
    MODAL_P_BODY_MASS, MODAL_P_BODY_PITCH_INERTIA, MODAL_P_BODY_ROLL_INERTIA,
    MODAL_P_D1, MODAL_P_D2, MODAL_P_L1, MODAL_P_L2,
    MODAL_P_WHEEL_MASS, MODAL_P_TYRE_K, MODAL_P_TYRE_K3, MODAL_P_TYRE_C,
    MODAL_P_SUSP_K, MODAL_P_SUSP_K3, MODAL_P_SUSP_C,
    MODAL_P_SEAT_MASS, MODAL_P_SEAT_K, MODAL_P_SEAT_K3, MODAL_P_SEAT_C,
    MODAL_P_SEAT_LATERAL, MODAL_P_SEAT_LONGITUDINAL, MODAL_P_SEAT_OCCUPIED,
    /* occupant body-part masses, in DOF order pelvis..head */
    MODAL_P_PELVIS_MASS, MODAL_P_ABDOMEN_MASS, MODAL_P_DIAPHRAGM_MASS,
    MODAL_P_THORAX_MASS, MODAL_P_TORSO_MASS, MODAL_P_BACK_MASS, MODAL_P_HEAD_MASS,
    /* occupant elements ab1..ab8, each stiffness, cubic stiffness, damping */
    MODAL_P_AB1_K, MODAL_P_AB1_K3, MODAL_P_AB1_C,
    MODAL_P_AB2_K, MODAL_P_AB2_K3, MODAL_P_AB2_C,
    MODAL_P_AB3_K, MODAL_P_AB3_K3, MODAL_P_AB3_C,
    MODAL_P_AB4_K, MODAL_P_AB4_K3, MODAL_P_AB4_C,
    MODAL_P_AB5_K, MODAL_P_AB5_K3, MODAL_P_AB5_C,
    MODAL_P_AB6_K, MODAL_P_AB6_K3, MODAL_P_AB6_C,
    MODAL_P_AB7_K, MODAL_P_AB7_K3, MODAL_P_AB7_C,
    MODAL_P_AB8_K, MODAL_P_AB8_K3, MODAL_P_AB8_C,
    MODAL_NPARAMS
};

/* The ids of seat.lateral_offset and seat.longitudinal_offset before they
 * were named by meaning (deprecated). */
#define MODAL_P_SEAT_X MODAL_P_SEAT_LATERAL
#define MODAL_P_SEAT_Y MODAL_P_SEAT_LONGITUDINAL

typedef struct modal_param_def {
    int id;              /* enum modal_param_id */
    const char *section; /* "seat" */
    const char *key;     /* "stiffness" */
    const char *unit;    /* "N/m" */
    const char *symbol;  /* the paper's symbol, "k_as" */
    const char *doc;     /* one-line description */
    double def;          /* default (paper) value */
    int scope;           /* enum modal_param_scope */
    int kind;            /* enum modal_param_kind */
} modal_param_def;

/* The schema: MODAL_NPARAMS definitions, indexed by id. */
const modal_param_def *modal_param_def_get(int id);

/* Look up "section.key" or "section.N.key".  Returns the id or -1; on
 * success *instance is 0 for the group value or 1..4 for an instance.
 * Deprecated names (modal_param_renamed) are found too. */
int modal_param_lookup(const char *name, int *instance);

/* Keys renamed by meaning: seat.x is now seat.lateral_offset and seat.y
 * seat.longitudinal_offset (the paper's s_x is lateral, its s_y
 * longitudinal, against the x-forward axes of ISO 8855).  The old names are
 * still read in files, assignments and modal_params_set, and each use adds
 * a note to the parameter set (modal_params_note).  If `name` ("seat.x",
 * "seat.2.y") is an old name, write its new name ("seat.lateral_offset",
 * "seat.2.longitudinal_offset") to buf and return 1; else return 0. */
int modal_param_renamed(const char *name, char *buf, size_t size);

/* The valid name closest to `name` (edit distance), for "did you mean";
 * NULL if none is a near miss (modal_near_miss).  The result lives in
 * thread-local storage until the next call. */
const char *modal_param_suggest(const char *name);

/* 1 if a candidate at edit distance `distance` from `word` is a typo of it
 * (0 < distance <= max(2, a third of its length)), not another word: the
 * one rule of every "did you mean". */
int modal_near_miss(const char *word, size_t distance);

/* "did you mean 'NEAR'?" into buf, or "no name is close" for NULL; buf. */
const char *modal_did_you_mean(char *buf, size_t cap, const char *near);

/* The candidate closest to `word` by edit distance (Levenshtein: insertions,
 * deletions, substitutions; the first of equal distances), for "did you
 * mean" messages of any kind; its distance into *distance (may be NULL).
 * NULL if n is 0.  Words are compared up to 95 characters. */
const char *modal_closest(const char *word, const char *const *candidates, size_t n,
                          size_t *distance);

typedef struct modal_params modal_params; /* opaque */

/* A parameter set holding the paper's values; NULL if out of memory. */
modal_params *modal_params_create(void);
modal_params *modal_params_clone(const modal_params *p);
void modal_params_destroy(modal_params *p); /* NULL is a no-op */

/* Read an INI file over the current values.  Errors (MODAL_EINPUT, also for
 * a missing or unreadable file) name the file, line and key.  Refused, each
 * with its line: a key given twice for the same section ("seat.stiffness
 * given twice: line 12 and line 30"; [seat] and [seat.2] are different
 * sections), a NUL byte anywhere in a line, and a line other than a comment
 * longer than inih's line limit (197 characters on Debian's libinih; a
 * trailing ';' comment does not count).  Comment lines may be of any length. */
int modal_params_load_file(modal_params *p, const char *path, modal_error *err);

/* Same from an open stream (not closed); `name` is used in messages.
 * load_file is this on fopen(path). */
int modal_params_load_stream(modal_params *p, FILE *f, const char *name, modal_error *err);

/* Same from a NUL-terminated text. */
int modal_params_load_string(modal_params *p, const char *text, const char *name,
                             modal_error *err);

/* Apply the assignment "section[.N].key=value" (white space around the value
 * ignored).  Messages begin with `origin`, the caller's name for where the
 * assignment came from (e.g. the option that carried it), or with
 * "assignment 'section.key=value'" for modal_params_assign and a NULL
 * origin; the same text names the value in later messages of
 * modal_params_validate.  MODAL_EINPUT for a malformed assignment, an
 * unknown name or a value that is not a number. */
int modal_params_assign(modal_params *p, const char *assignment, modal_error *err);
int modal_params_assign_from(modal_params *p, const char *assignment, const char *origin,
                             modal_error *err);

/* Set or get a value by name ("seat.stiffness", "seat.2.stiffness").
 * Setting a group value leaves instance overrides in place. */
int modal_params_set(modal_params *p, const char *name, double value, modal_error *err);
int modal_params_get(const modal_params *p, const char *name, double *value,
                     modal_error *err);

/* Effective value of parameter `id` for instance 1..4 (0 for global ones):
 * the instance override if given, else the group value. */
double modal_params_value(const modal_params *p, int id, int instance);

/* Check every value against its kind; message names the key and, where the
 * value came from a file, the file and line. */
int modal_params_validate(const modal_params *p, modal_error *err);

/* Notes about how the values were given that are not errors: one for each
 * use of a deprecated name, e.g.
 *   "old.ini:40: [seat] x is deprecated: it is now lateral_offset"
 *   "assignment 'seat.y=1': seat.y is deprecated: it is now seat.longitudinal_offset"
 * (the file and line, or the assignment's origin).  The library does not
 * print them; a program shows them as it sees fit.  modal_params_note
 * returns the i-th (0-based) note, NULL past the last; at most
 * MODAL_PARAMS_MAXNOTES are kept, modal_params_nnotes counts them all.
 * modal_params_clear_notes forgets them (clones copy them). */
#define MODAL_PARAMS_MAXNOTES 16
size_t modal_params_nnotes(const modal_params *p);
const char *modal_params_note(const modal_params *p, size_t i);
void modal_params_clear_notes(modal_params *p);

/* Name of the last file loaded ("defaults" if none), for titles. */
const char *modal_params_source(const modal_params *p);

/* Write a complete commented INI file of the current values; overrides are
 * written as instance sections. */
int modal_params_write(const modal_params *p, FILE *out);

#endif

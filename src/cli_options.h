/* cli_options.h - the options several `modal` commands take, in one table,
 * each parsed one way with one message style:
 *     modal: error: --speed '-3': must be > 0 m/s
 * (the option as written, its value quoted, what was expected).  A command
 * declares which of them it takes (cli_opts_init with CLI_TAKES bits) and
 * its own defaults; cli_parse (cli.h) offers every argument to the command's
 * own options first, then to this table.
 *
 *   -o, --output FILE       output file (all commands)
 *   --set K=V               parameter override, repeatable (all commands)
 *   --format text|csv|json  output format (all commands)
 *   --road A..H             ISO 8608 road class (comfort, sweep, compare,
 *                           plot, report)
 *   --road-gd G, --road-w W custom road: Gd(n0) in m^3 > 0, waviness
 *   --road-case same|independent
 *   --fmin F, --fmax F      band in Hz; --points N grid points (comfort,
 *                           frf, sweep, compare), checked together by
 *                           cli_opts_check with the command's band rule
 *   --weighting W           ISO 2631-1 weighting Wk..Wj (and none where the
 *                           command allows it)
 *   --speed V               m/s > 0 (every analysis command)
 *   --speeds RANGE          speeds > 0, ascending, as a range (cli_range.h)
 *   --outputs LIST          output names, resolved by the command's model
 *   --shard I/N             part I of N of a sweep
 *   --minimize / --maximize CRIT, --threads N, --with-step,
 *   --step-height H, --step-duration T   (sweep, compare, optimize)
 *   --subject-to 'CRIT<=V', repeatable; --pareto C1,C2[,C3];
 *   --columns LIST          (sweep, optimize, plot)
 *   --dt DT, --duration T   time step and run length in s (step, run, sweep,
 *                           compare, plot, report)
 *   --force                 go beyond the size limits (step, run, frf; cli.h)
 */
#ifndef MODAL_CLI_OPTIONS_H
#define MODAL_CLI_OPTIONS_H

#include <stddef.h>
#include <stdint.h>
#include "modal/choice.h"
#include "modal/comfort.h"
#include "modal/status.h"
#include "modal/sweep.h"

enum cli_opt {
    CLI_OPT_OUTPUT = 0, CLI_OPT_SET, CLI_OPT_FORMAT,
    CLI_OPT_ROAD, CLI_OPT_ROAD_GD, CLI_OPT_ROAD_W, CLI_OPT_ROAD_CASE,
    CLI_OPT_FMIN, CLI_OPT_FMAX, CLI_OPT_POINTS, CLI_OPT_WEIGHTING,
    CLI_OPT_SPEED, CLI_OPT_SPEEDS, CLI_OPT_OUTPUTS, CLI_OPT_SHARD,
    CLI_OPT_MINIMIZE, CLI_OPT_MAXIMIZE, CLI_OPT_THREADS, CLI_OPT_WITH_STEP,
    CLI_OPT_STEP_HEIGHT, CLI_OPT_STEP_DURATION, CLI_OPT_DT, CLI_OPT_DURATION,
    CLI_OPT_FORCE, CLI_OPT_SUBJECT_TO, CLI_OPT_PARETO, CLI_OPT_COLUMNS,
    CLI_NOPTS
};

#define CLI_TAKES(opt) (1u << (opt))
#define CLI_COMMON_OPTS (CLI_TAKES(CLI_OPT_OUTPUT) | CLI_TAKES(CLI_OPT_SET) | \
                         CLI_TAKES(CLI_OPT_FORMAT))
#define CLI_ROAD_OPTS (CLI_TAKES(CLI_OPT_ROAD) | CLI_TAKES(CLI_OPT_ROAD_GD) | \
                       CLI_TAKES(CLI_OPT_ROAD_W) | CLI_TAKES(CLI_OPT_ROAD_CASE))
#define CLI_BAND_OPTS (CLI_TAKES(CLI_OPT_FMIN) | CLI_TAKES(CLI_OPT_FMAX) | \
                       CLI_TAKES(CLI_OPT_POINTS))
#define CLI_SWEEP_OPTS (CLI_ROAD_OPTS | CLI_BAND_OPTS | CLI_TAKES(CLI_OPT_WEIGHTING) | \
                        CLI_TAKES(CLI_OPT_SPEED) | CLI_TAKES(CLI_OPT_MINIMIZE) | \
                        CLI_TAKES(CLI_OPT_MAXIMIZE) | CLI_TAKES(CLI_OPT_THREADS) | \
                        CLI_TAKES(CLI_OPT_WITH_STEP) | CLI_TAKES(CLI_OPT_STEP_HEIGHT) | \
                        CLI_TAKES(CLI_OPT_STEP_DURATION) | CLI_TAKES(CLI_OPT_DT))

#define CLI_CHOICE_OPTS (CLI_TAKES(CLI_OPT_SUBJECT_TO) | CLI_TAKES(CLI_OPT_COLUMNS))

enum cli_format { CLI_TEXT = 0, CLI_CSV = 1, CLI_JSON = 2 };

/* The size limits of the tool (README "What the tool guarantees"): a
 * frequency grid has at most CLI_POINTS_MAX points (--points; memory grows
 * with it), --speeds at most CLI_SPEEDS_MAX speeds; a time-domain run at
 * most CLI_SAMPLES_MAX samples and an output file an estimated
 * CLI_OUTPUT_MAX bytes unless --force (cli_size_check, cli.h). */
#define CLI_POINTS_MAX 1000001
#define CLI_SPEEDS_MAX 100000
#define CLI_SAMPLES_MAX 1e8
#define CLI_OUTPUT_MAX 1e9
#define CLI_MAX_CONSTRAINTS 16
#define CLI_MAX_PARETO 3

/* The values of the shared options.  The command sets `takes`, the rules
 * and its defaults (after cli_opts_init) before parsing. */
typedef struct cli_opts {
    unsigned takes;          /* CLI_TAKES bits of the options the command takes */
    unsigned given;          /* CLI_TAKES bits of the options given */
    const char *text[CLI_NOPTS]; /* the value of each option as given (the last) */
    /* rules */
    int weighting_none;      /* 1: --weighting none (no weighting) is allowed */
    int band_fmin_zero;      /* 1: fmin = 0 is allowed (a linear grid) */
    size_t band_min_points;  /* fewest grid points (0: --points is not used) */
    int band_odd_points;     /* 1: the grid needs an odd number of points */
    const char *road_why;    /* expectation in a bad --road message */
    const char *speeds_form; /* how a --speeds range is written in messages */
    int speeds_alone;        /* 1: --speed and --speeds exclude each other */
    /* values */
    const char *output;      /* -o FILE, NULL for stdout */
    const char **sets;       /* --set arguments in order (malloc'd array) */
    int nsets;
    int format;              /* enum cli_format */
    char road_class[2];      /* "C", upper case, "" after --road-gd */
    double gd0, waviness;    /* m^3 at n0 = 0.1 cycles/m; waviness */
    int road_case;           /* enum modal_road_case */
    double fmin, fmax;       /* Hz */
    size_t points;
    int weighting;           /* enum modal_weighting, -1 for none */
    double speed;            /* m/s (0: not given) */
    double *speeds;          /* --speeds values, nspeeds of them (malloc'd) */
    size_t nspeeds;
    const char *outputs;     /* --outputs LIST, NULL if not given */
    size_t shard_index, shard_count; /* 1-based part of a sweep, 0/0 if none */
    const char *criterion;   /* --minimize / --maximize CRIT, NULL if neither */
    int maximize;
    int threads;             /* 0: every core */
    int with_step;
    double step_height, step_duration, dt, duration; /* m, s, s, s */
    int force;               /* --force: beyond the size limits */
    modal_constraint constraints[CLI_MAX_CONSTRAINTS]; /* --subject-to, in order */
    size_t nconstraints;
    int pareto[CLI_MAX_PARETO];       /* --pareto criteria (ids) */
    int pareto_max[CLI_MAX_PARETO];   /* 1: written max:CRIT */
    size_t npareto;
    uint64_t columns;        /* --columns: bit id for criterion id */
} cli_opts;

/* Defaults: class C road (waviness 2, same profile on both tracks), Wk,
 * the comfort band 0.5-80 Hz with 1025 points (odd), the paper's step run
 * (0.3 m, 25 s, dt 1 ms); rules: no `none` weighting, fmin > 0, an odd
 * number of at least 3 points, --speed or --speeds. */
void cli_opts_init(cli_opts *o, unsigned takes);
void cli_opts_free(cli_opts *o); /* the --set and --speeds arrays */

/* 1 if option `opt` was given. */
int cli_opts_given(const cli_opts *o, int opt);

/* The table entry of an option name ("--road-gd"), or -1. */
int cli_opts_lookup(const char *name);

/* The name of table entry opt ("--output"), its second spelling with
 * alias = 1 ("-o"; NULL if none). */
const char *cli_opts_name(int opt, int alias);

/* Set option `opt` from the text `value` (NULL for a flag): MODAL_OK, or
 * MODAL_EINPUT with a message naming the option and value. */
int cli_opts_set(cli_opts *o, int opt, const char *value, modal_error *err);

/* If argv[*i] is a shared option the command takes ("--opt V", "--opt=V",
 * or a flag), take it and its value, advance *i past them and return 1;
 * 0 if it is none of them; -2 after printing a message. */
int cli_opts_arg(cli_opts *o, int argc, char **argv, int *i);

/* The checks of options together, after parsing: one road (class or
 * Gd(n0)), one of --speed and --speeds, the band by the command's rule.
 * MODAL_OK or MODAL_EINPUT with the message. */
int cli_opts_check(const cli_opts *o, modal_error *err);

/* The --minimize/--maximize criterion (head_aw_max if neither) as an id of
 * modal_sweep_criterion_lookup; head_acc_peak needs --with-step.  MODAL_OK or
 * MODAL_EINPUT.  (--minimize with --maximize is refused when parsed.) */
int cli_opts_criterion(const cli_opts *o, int *crit, modal_error *err);

/* The library's option structures from the parsed options. */
void cli_opts_comfort(const cli_opts *o, modal_comfort_opts *c);
void cli_opts_sweep(const cli_opts *o, modal_sweep_opts *s);

/* ---- one value, one way (also for command-specific options) ---- */

/* A finite number: "OPT 'TEXT': expected a finite number[ (why)]". */
int cli_value_number(const char *opt, const char *text, double *out, modal_error *err);
/* A finite number > 0: "... must be > 0 UNIT" (unit may be ""). */
int cli_value_positive(const char *opt, const char *text, const char *unit, double *out,
                       modal_error *err);
/* An integer from lo to hi: "... expected an integer from LO to HI". */
int cli_value_count(const char *opt, const char *text, size_t lo, size_t hi, size_t *out,
                    modal_error *err);
/* One of n names: "... expected a, b or c"; *out the index. */
int cli_value_choice(const char *opt, const char *text, const char *const *names, int n,
                     int *out, modal_error *err);

#endif

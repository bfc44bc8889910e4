/* plot_job.h - a `modal plot` or `modal report` job: its options and
 * directory, and what every picture kind (plot_<kind>.c) does with them: run
 * one of this binary's commands into DIR/x.csv, read it back, draw a gnuplot
 * script into DIR/x.png, list every file written.  Functions print their own
 * "modal: error: ..." messages and return an exit status (cli_plot.h). */
#ifndef MODAL_PLOT_JOB_H
#define MODAL_PLOT_JOB_H

#include <stddef.h>

#include "cli.h"
#include "cli_plot.h"
#include "plot_csv.h"

#define PLOT_DEFAULT_ROAD "C"
#define PLOT_DEFAULT_SPEEDS "5:40:8"
#define PLOT_DEFAULT_VARY "seat.stiffness=5000:45000:17"

typedef struct cli_plot_job {
    cli_common common;        /* parameter file, --set list, -o DIR, shared options */
    const char *dir;          /* output directory */
    char exe[4096];           /* this binary */
    char scripts[4096];       /* gnuplot script directory */
    const char *road;         /* --road CLASS for comfort (NULL: the command's default) */
    const char *speed;        /* --speed V (NULL: vehicle.speed) */
    const char *speeds;       /* --speeds A:B:N for a_w against speed */
    const char *run_road;     /* --run-road SPEC: `modal run --road SPEC` instead of step */
    const char *vary[2];      /* --vary for the sweep */
    int nvary;
    const char *data;         /* --data FILE: plot this CSV instead of running a command */
    const char *duration;     /* --duration T of the step run */
    const char *tmax;         /* --tmax T for the time plots */
    double tmax_value;        /* its value (s) */
    double speed_value;       /* the speed used (m/s) */
    int have_modes;           /* DIR/modes.csv is written (once per job) */
    int db, phase;            /* --db, --phase: frf in dB, with the unwrapped phase */
    int decimate;             /* the time series cut to what the pictures show
                               * (plot_step: `modal report`) */
    int step_full;            /* plot_step drew step_full.png (the zoomed step.png
                               * leaves part of the run out) */
    char stdin_copy[64];      /* "-" (standard input): the commands run read this copy */
} cli_plot_job;

/* A job in two halves, with plot_job_guard between them: parse
 * `[params.ini] -o DIR [options]` (argv[0] is the kind or command name;
 * `extra` sees every argument first: plot_option, or a wrapper of it), then
 * find gnuplot, this binary and the scripts and create DIR.  Each returns 0
 * or an exit code; cli_plot_job_free must be called after plot_job_parse. */
void cli_plot_job_free(cli_plot_job *job);
int plot_job_parse(cli_plot_job *job, int argc, char **argv, const char *usage,
                   cli_extra_fn extra, void *ctx);
int plot_job_setup(cli_plot_job *job);
/* The options of plot and report besides the shared ones: a cli_extra_fn
 * with the job as ctx. */
int plot_option(void *ctx, int argc, char **argv, int *i);

/* A parameter file "-" is standard input, which the commands a job runs
 * cannot read again: plot_stdin_copy writes its text once to a temporary
 * file (removed by cli_plot_job_free) that plot_command_args passes instead.
 * 0 or an exit code after a message. */
int plot_stdin_copy(cli_plot_job *job);

/* Start a command line for this binary: "modal CMD [FILE] --set ...
 * [--set vehicle.speed=V]" with the job's overrides, for the parameter file
 * `file` (NULL: none); plot_base_args for the job's own parameter file. */
void plot_command_args(const cli_plot_job *job, cli_argv *a, const char *cmd, const char *file);
void plot_base_args(const cli_plot_job *job, cli_argv *a, const char *cmd);

/* The title line of every picture: "params.ini: WHAT", then the road class
 * and the speed where they matter (flags), then the --set overrides. */
enum { CLI_TITLE_ROAD = 1, CLI_TITLE_SPEED = 2 };
void plot_title(const cli_plot_job *job, const char *what, int flags, char *buf, size_t size);

/* The check that no file the job writes into DIR is one of its inputs (the
 * parameter file, --data, the designs: cli_guard.h), before any work:
 * every file of the picture kinds `kinds` (cmd_plot.h; the CSV of a kind is
 * not written with --data), then the NULL-terminated `extra` names.  0 or
 * exit status 2 after the message. */
int plot_job_guard(const cli_plot_job *job, int kinds, const char *const *extra);
/* The same for the files of `modal plot compare` with n designs in dir. */
int plot_guard_compare(const char *dir, size_t n);

/* DIR/name into buf. */
void plot_path(const cli_plot_job *job, const char *name, char *buf, size_t size);
/* List a file written (stdout) unless quiet. */
void plot_wrote(const char *path, int quiet);
/* Run `a` with "-o DIR/csv" appended; frees a. */
int plot_run_to(const cli_plot_job *job, cli_argv *a, const char *csv, int quiet);
/* Draw <script> into DIR/<png>; frees v. */
int plot_draw(const cli_plot_job *job, const char *script, cli_gpvars *v, const char *png,
              int quiet);
/* The CSV to plot: --data FILE, or DIR/<name> written by `a` (freed). */
int plot_data_csv(const cli_plot_job *job, cli_argv *a, const char *name, char *path,
                  size_t size, int quiet);
/* DIR/modes.csv from `modal modes --energy`, once per job. */
int plot_modes_csv(cli_plot_job *job, int quiet);

/* Space-separated list of N in 1..4 for which column <prefix>N<suffix> exists. */
void plot_present(const cli_csv *t, const char *prefix, const char *suffix, char *buf,
                  size_t size);
/* 0 if t has every column of the NULL-terminated cols, else 2 after a message. */
int plot_need_columns(const char *path, const cli_csv *t, const char *const *cols);

/* Symmetric occupants (seats 1 and 4, 2 and 3 of a car symmetric left to
 * right) give the same curves, which drawn twice hide each other: they are
 * drawn once, labelled "seats 1 and 4 (identical)".  Identity is decided
 * from the numbers: two curves are the same if at every point they differ
 * by at most PLOT_SAME_RTOL of the larger value plus PLOT_SAME_FLOOR of the
 * curves' largest value (the rounding a run carries: the paper's mirror
 * seats differ by 1e-11 of the peak in the last printed digits).  plot_same: columns ca and cb of
 * t (every row; rows with a text field are skipped); plot_same_values: two
 * arrays. */
#define PLOT_SAME_RTOL 1e-6
#define PLOT_SAME_FLOOR 1e-9
int plot_same(const cli_csv *t, int ca, int cb);
int plot_same_values(const double *a, const double *b, size_t n);

/* The positions 1..4 (of `present`, a list "1 2 3 4" as plot_present makes)
 * grouped by identity of their columns <prefix>N<suffix> for every suffix of
 * `suffixes` (NULL-terminated): group[N] = the first position of N's group
 * (group[N] = N for a representative; 0 if N is not present). */
void plot_groups(const cli_csv *t, const char *present, const char *prefix,
                 const char *const *suffixes, int group[MODAL_NSEATS + 1]);

/* The representatives in `order` ("1 4 2 3" for the seat map), and for each
 * a label "<one> N" or "<many> N and M (identical)" (e.g. "seat", "seats"),
 * as gnuplot word lists: reps "1 2", labels "\"seats 1 and 4 (identical)\"
 * \"seats 2 and 3 (identical)\"". */
void plot_group_lists(const int group[MODAL_NSEATS + 1], const char *order, const char *one,
                      const char *many, char *reps, size_t rsize, char *labels, size_t lsize);
/* header='name name ...': lets a script find columns once (common.gp). */
void plot_header_var(cli_gpvars *v, const cli_csv *t);

#endif

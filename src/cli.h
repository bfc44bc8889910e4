/* cli.h - the command-line layer shared by every `modal` command.
 *
 * Only this layer parses arguments, prints, and chooses exit codes:
 * 0 success, 1 internal failure, 2 bad input (MODAL_EINPUT).
 * Each command lives in src/cmd_<name>.c and is listed in src/main.c.
 */
#ifndef MODAL_CLI_H
#define MODAL_CLI_H

#include <stdio.h>
#include "modal/model.h"
#include "modal/modes.h"
#include "modal/params.h"
#include "modal/status.h"

#include "cli_error.h"
#include "cli_options.h"
#include "cli_units.h"
#include "modal/version.h"

/* What every command has: its parameter file, the parameters (with the --set
 * overrides) and the shared options (cli_options.h: -o, --set, --format and
 * those the command takes). */
typedef struct cli_common {
    const char *param_path;  /* positional parameter file (NULL: defaults) */
    modal_params *params;    /* loaded parameters + --set overrides */
    cli_opts opts;
} cli_common;

typedef int (*cli_command_fn)(int argc, char **argv);

/* Start a command: creates c->params from defaults and copies the shared
 * options with their defaults and rules (NULL: only -o, --set, --format).
 * Returns 0 or an exit code. */
int cli_common_init(cli_common *c, const cli_opts *opts);
void cli_common_free(cli_common *c);

/* If argv[*i] is one of the nnames options `names` ("--opt V" or "--opt=V"),
 * set *which to its index and *value to V, advance *i past both and return 1;
 * return 0 if it is none of them; -2 after a message if V is missing. */
int cli_option_value(int argc, char **argv, int *i, const char *const *names, size_t nnames,
                     size_t *which, const char **value);

/* Print "unknown option 'ARG'" with "(did you mean '--fmin'?)" when an
 * option of the command is a near miss by edit distance: the options its
 * usage text spells and the shared options it takes.  Returns 2. */
int cli_unknown_option(const char *arg, const char *usage, unsigned takes);

/* Take a positional parameter file; a second one is an error (-2). */
int cli_common_positional(cli_common *c, const char *arg);

/* Parse a command's arguments (argv[0] is the command name): `extra` (may be
 * NULL) for command-specific ones first — it returns 1 if it consumed
 * argv[*i] (advancing *i past it and its value), 0 if it does not know it,
 * -2 after printing an error — then the shared options `opts` (as for
 * cli_common_init), then one positional parameter file.  Finally checks the
 * shared options together (cli_opts_check), loads and validates the
 * parameters.  Returns 0 or an exit code. */
typedef int (*cli_extra_fn)(void *ctx, int argc, char **argv, int *i);
int cli_parse(cli_common *c, int argc, char **argv, const char *usage, const cli_opts *opts,
              cli_extra_fn extra, void *ctx); /* --help/-h prints usage on stdout, returns CLI_DONE */

/* A command's status for "finished early, successfully" (--help): it stops
 * like an error, modal_main turns it into exit status 0. */
#define CLI_DONE (-1)

/* Load c->param_path (if any) then apply the --set overrides in order and
 * validate.  Returns 0 or an exit code after printing the error. */
int cli_common_load(cli_common *c);

/* Build model (and optionally modes) from c->params; print errors. */
int cli_build(cli_common *c, modal_model **model, modal_modes **modes);

/* What cli_build_modes computes: the modes a command reports need neither V^-1
 * (CLI_MODES_REPORT) nor, for the undamped shapes, the state matrix. */
typedef enum { CLI_MODES_FULL, CLI_MODES_REPORT, CLI_MODES_UNDAMPED } cli_modes_kind;
int cli_build_modes(cli_common *c, modal_model **model, modal_modes **modes,
                    cli_modes_kind kind);

/* "-" as a parameter file reads the parameters from standard input, once
 * per process (at most CLI_STDIN_MAX bytes); messages name it CLI_STDIN_NAME
 * ("<stdin>:3: unknown key ...").  cli_stdin_text returns the text (NULL
 * with err set if it cannot be read); cli_is_stdin(path) is 1 for "-". */
#define CLI_STDIN_NAME "<stdin>"
#define CLI_STDIN_MAX (64 << 20)
const char *cli_stdin_text(modal_error *err);
/* All of f (up to max bytes) in a malloc'd, NUL-terminated buffer, its
 * length in *len; NULL with *why CLI_SLURP_TOO_BIG, _READ (errno set) or
 * _NOMEM. */
enum { CLI_SLURP_OK = 0, CLI_SLURP_TOO_BIG, CLI_SLURP_READ, CLI_SLURP_NOMEM };
char *cli_slurp(FILE *f, size_t max, size_t *len, int *why);
/* The text of standard input in a new temporary file (in $TMPDIR or /tmp),
 * for a command run as a child process, whose standard input is not ours:
 * its path into path (the caller unlinks it).  0 or an exit code. */
int cli_stdin_copy(char *path, size_t size);
int cli_is_stdin(const char *path);

/* Load the parameter file `path` (NULL: the defaults' values stay; "-":
 * standard input) into p,
 * then the --set overrides of opts in order, then validate.  MODAL_OK or the
 * library's status with err (an override's messages name its --set). */
int cli_load_params(modal_params *p, const char *path, const cli_opts *opts, modal_error *err);

/* Print the parameter set's notes (deprecated names used) as warnings and
 * clear them.  cli_load_params does this after a successful load. */
void cli_params_warnings(modal_params *p);

/* Output file that appears only when complete: writes go to a temporary file
 * beside `path` which cli_output_commit renames over it; cli_output_abort
 * removes it, and so does a signal (cli_signal.h) until the commit.  path
 * NULL means stdout (commit flushes, abort does nothing); a device or FIFO
 * (-o /dev/null) is written in place. */
typedef struct cli_output {
    FILE *f;
    char *path;
    char *tmp;
    int fd;   /* of the temporary file */
    int slot; /* its entry in the signal handler's registry (with tmp) */
} cli_output;
int cli_output_open(cli_output *o, const char *path);   /* 0 or exit code */
int cli_output_commit(cli_output *o);                   /* 0 or exit code */
void cli_output_abort(cli_output *o);
/* A writer of o's stream failed with errno e (0: not known): the message
 * naming the file (or standard output) and why, the output aborted;
 * returns exit status 1. */
int cli_output_failed(cli_output *o, int e);

/* Refuse `what` (e.g. "the CSV") of an estimated `bytes` above
 * CLI_OUTPUT_MAX, or a run of `samples` above CLI_SAMPLES_MAX (0: not a
 * run), unless --force was given: MODAL_OK, or MODAL_EINPUT with a message
 * saying the estimate, how it was made (`how`, e.g. "25001 samples x 34
 * columns") and the way out (`fix`, e.g. "a larger --dt"). */
int cli_size_check(const cli_opts *o, const char *what, double bytes, double samples,
                   const char *how, const char *fix, modal_error *err);

/* Print the progress bar on stderr if it is a terminal (at most ten times a
 * second, and when done reaches total): the bar, percent, done/total, the
 * rate since the bar started (done <= 1 starts one) and the time left:
 *     sweep [#########                     ]  31% 310/1000  245/s  3 s left */
void cli_progress(const char *what, size_t done, size_t total);
/* The line itself, for `elapsed` seconds since the start. */
void cli_progress_format(char *buf, size_t size, const char *what, size_t done, size_t total,
                         double elapsed);

#endif

/* main.c - `modal` command dispatch, --help, --version (main is in modal.c). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_guard.h"
#include "cli_signal.h"
#include "cmds.h"

typedef struct command {
    const char *name;
    cli_command_fn fn;
    const char *usage;
    const char *summary;
} command;

#define CMD(n, s) { #n, cmd_##n, cmd_##n##_usage, s }
static const command commands[] = {
    CMD(modes, "natural frequencies, damping and energy shares of every mode (default)"),
    CMD(static, "static equilibrium under gravity: sag of every DOF and element"),
    CMD(matrices, "write M, C, K (and road input matrices) as Matrix Market or CSV"),
    CMD(shapes, "write mode shapes per named DOF"),
    CMD(defaults, "print a complete, commented parameter file"),
    CMD(frf, "frequency response road -> seats, heads, body"),
    CMD(comfort, "ISO 2631-1 comfort on an ISO 8608 road"),
    CMD(ride, "the ride picture of one road: comfort, health, sickness, travel, tyre load"),
    CMD(step, "the paper's step run in the time domain"),
    CMD(run, "time-domain run over a bump, pothole, random or measured road"),
    CMD(plot, "render pictures with gnuplot (frf, modes, step, comfort, sweep, all)"),
    CMD(report, "write a comfort report (Markdown + HTML + PNG)"),
    CMD(sweep, "vary one or two parameters: every option's figures, constraints, Pareto front"),
    CMD(optimize, "the continuous optimum of a criterion under constraints (NLopt)"),
    CMD(compare, "compare whole designs (parameter files) side by side"),
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static const command *find_command(const char *name)
{
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (strcmp(commands[i].name, name) == 0)
            return &commands[i];
    return NULL;
}

static void print_help(FILE *f)
{
    fprintf(f,
            "usage: modal [COMMAND] [params.ini] [options]\n"
            "\n"
            "Ride analysis of the 39-DOF vehicle-seat-occupant model (Tuncdamar 2021).\n"
            "`modal params.ini` is `modal modes params.ini`; a parameter file `-` is read\n"
            "from standard input (`modal defaults | modal frf -`).\n"
            "\n"
            "commands:\n");
    for (size_t i = 0; i < NCOMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(f,
            "\n"
            "options every command takes:\n"
            "  --set SECTION[.N].KEY=VALUE  override a parameter (repeatable)\n"
            "  --format text|csv|json       output format (where offered)\n"
            "  -o, --output FILE            write to FILE (atomically) instead of stdout\n"
            "\n"
            "outputs (frf, comfort, ride, step, run): DOF names; seatN, the seat frame mass\n"
            "below the cushion (the model has no seat-pad point: every seat measure is taken\n"
            "there); headN; floorN, the body at seat N's mount; seat_travelN = seatN - floorN;\n"
            "suspensionN = body corner - wheelN; tyre_forceN = k_t (x_w - u) + c_t (x_w' - u'),\n"
            "positive when the tyre unloads\n"
            "Units: a CSV file begins with a comment line '# units: NAME=UNIT, ...' (the unit\n"
            "of every column that holds a quantity; notes follow as '# note: ...'), then\n"
            "its header; text tables put the units in their headings.\n"
            "Values at the noise floor (|value| <= 1e-8 of the largest of their kind: roll of\n"
            "a symmetric car on one profile, pitch at 0 Hz) are written as 0, with a note\n"
            "(tables, summaries, responses, shapes; the samples of a step/run time series\n"
            "are written as computed).\n"
            "JSON: every document begins with \"modal_version\", \"command\" and \"units\"\n"
            "(the unit of every quantity, by name); a value that is not a finite number is\n"
            "null, with \"<name>_null_reason\" beside it saying why.\n"
            "\n"
            "  modal help COMMAND    options of one command\n"
            "  modal --version\n"
            "\n"
            "exit status: 0 success, 1 internal failure, 2 bad input\n");
}

/* "unknown command 'swep' (did you mean 'sweep'?)": a near miss is a typo
 * (edit distance up to a third of the word, at least 2), else no guess. */
static int unknown_command(const char *prefix, const char *name)
{
    const char *names[NCOMMANDS];
    for (size_t i = 0; i < NCOMMANDS; i++)
        names[i] = commands[i].name;
    size_t d = 0;
    const char *near = modal_closest(name, names, NCOMMANDS, &d);
    if (near && modal_near_miss(name, d))
        return cli_usage_error("%sunknown command '%s' (did you mean '%s'? see modal --help)",
                               prefix, name, near);
    return cli_usage_error("%sunknown command '%s' (see modal --help)", prefix, name);
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        print_help(stderr);
        return 2;
    }
    const char *first = argv[1];
    if (strcmp(first, "--help") == 0 || strcmp(first, "-h") == 0) {
        print_help(stdout);
        return 0;
    }
    if (strcmp(first, "--version") == 0) {
        printf("modal %s\n", MODAL_VERSION);
        return 0;
    }
    if (strcmp(first, "help") == 0) {
        if (argc < 3) {
            print_help(stdout);
            return 0;
        }
        const command *c = find_command(argv[2]);
        if (!c)
            return unknown_command("help: ", argv[2]);
        fputs(c->usage, stdout);
        return 0;
    }
    const command *c = find_command(first);
    if (c)
        return c->fn(argc - 1, argv + 1);
    if (first[0] == '-')
        return cli_usage_error("unknown option '%s' before the command (see modal --help)", first);
    if (strchr(first, '.') || strchr(first, '/'))
        return cmd_modes(argc, argv); /* modal params.ini: argv[0] acts as the name */
    return unknown_command("", first);
}

int modal_main(int argc, char **argv)
{
    cli_signals_install();
    int rc = dispatch(argc, argv);
    cli_inputs_clear();
    cli_signals_restore();
    return rc == CLI_DONE ? 0 : rc;
}

int modal_main_exit(int argc, char **argv)
{
    cli_signals_install();
    int rc = dispatch(argc, argv);
    /* The command has finished and its output is complete: a signal from
     * here on stays pending and dies with the process (the handlers are
     * not restored, the signals never unblocked), so the status it returned
     * stands.  Restoring the default actions instead let a signal during
     * exit (a sanitized build's leak check takes a while) kill a finished
     * sweep with 128 + the signal and no "interrupted" line. */
    sigset_t old;
    cli_signals_block(&old);
    cli_inputs_clear();
    return rc == CLI_DONE ? 0 : rc;
}

/* cmd_plot.c - `modal plot WHAT params.ini -o DIR`: write the CSV files the
 * pictures need (by running this binary's own commands) and draw them with
 * the gnuplot scripts in plots/; one file per picture kind (plot_kinds.h,
 * plot_modes.h), the job in plot_job.h. */
#include "cmd_plot.h"

#include <string.h>

#include "cmds.h"
#include "plot_kinds.h"
#include "plot_modes.h"

const char cmd_plot_usage[] =
    "usage: modal plot WHAT [params.ini] -o DIR [options]\n"
    "\n"
    "Write the CSV files a picture needs and draw it with gnuplot (pngcairo,\n"
    "headless: no DISPLAY needed).  WHAT is one of\n"
    "  frf      frf.png: transmissibility road -> seat and road -> head per\n"
    "           occupant, panels as the seat map (front row above the rear row),\n"
    "           log-log over the whole band, body bounce and seat resonances\n"
    "           marked, ISO 2631-1 Wk on the right axis (frf.csv, modes.csv, wk.csv)\n"
    "  modes    modes.png: every mode's frequency coloured by group, damping\n"
    "           ratios; energy.png: energy shares of the body, seat and head\n"
    "           modes (modes.csv, energy.csv)\n"
    "  step     step.png: position, velocity, acceleration of body, seats and\n"
    "           heads in the paper's step run, until every channel has settled;\n"
    "           step_full.png: the whole run; road.png: the road input\n"
    "           (step.csv, road.csv)\n"
    "  comfort  comfort.png: a_w per seat and head against the ISO 2631-1\n"
    "           comfort bands; comfort_speed.png: a_w against speed\n"
    "           (comfort.csv, comfort_speed.csv)\n"
    "  sweep    sweep.png: a_w and mode frequencies against a swept\n"
    "           parameter, the infeasible options shaded and the best marked; two\n"
    "           keys: the map of the criterion with the constraint boundary;\n"
    "           with --pareto also sweep_pareto.png, the front of the first two\n"
    "           criteria (sweep.csv, sweep_map.dat, sweep_front.csv)\n"
    "  all      all of the above\n"
    "  compare  `modal plot compare a.ini b.ini [c.ini ...] -o DIR`: whole designs\n"
    "           side by side: compare_frf.png, transmissibility road -> head of\n"
    "           every occupant, one curve per design; compare_comfort.png, a_w\n"
    "           per seat and head, one bar colour per design, ISO 2631-1 Annex C\n"
    "           band limits marked (compare_<k>_frf.csv, compare_<k>_comfort.csv\n"
    "           for design k = 1, 2, ...); --set, --road, --speed apply to all\n"
    "\n"
    "options:\n"
    "  -o DIR             output directory (created if missing; required)\n"
    "  --set K=V          override a parameter (repeatable; passed to every command)\n"
    "  --road CLASS       ISO 8608 road class for comfort (A..H; default C)\n"
    "  --speed V          vehicle speed, m/s (default vehicle.speed)\n"
    "  --speeds A:B:N     speeds of comfort_speed.png (default 5:40:8)\n"
    "  --run-road SPEC    draw `modal run --road SPEC` instead of the step run\n"
    "  --vary K=RANGE     swept parameter(s) for sweep.png (up to 2; default\n"
    "                     seat.stiffness=5000:45000:17)\n"
    "  --minimize CRIT, --maximize CRIT, --subject-to 'CRIT<=V', --pareto C1,C2\n"
    "                     the sweep's criterion, constraints and Pareto axes (as in\n"
    "                     modal sweep)\n"
    "  --duration T       simulated time of the step run, s (default 25)\n"
    "  --tmax T           end of the time axis of step.png and road.png, s\n"
    "  --data FILE        plot this CSV (as written by the command) instead of\n"
    "                     running the command; not with WHAT = all\n"
    "  --db               frf.png in dB (20 log10 of the transmissibility)\n"
    "  --phase            frf.png with the unwrapped phase under each panel\n"
    "\n"
    "Occupants whose curves are the same (seats 1 and 4, 2 and 3 of a car\n"
    "symmetric left to right; decided from the numbers) are drawn once, labelled\n"
    "\"seats 1 and 4 (identical)\", in frf.png, step.png, comfort_speed.png and\n"
    "sweep.png.\n"
    "\n"
    "The scripts are looked for in $MODAL_PLOTS, <dir of modal>/../plots,\n"
    "<dir of modal>/plots and " MODAL_DATADIR "/plots.  Every file written is listed\n"
    "on stdout.  Exit status: 0 ok, 1 a command or gnuplot failed (its message is\n"
    "shown), 2 bad input or gnuplot not installed.\n";

int cmd_plot_make(cli_plot_job *job, int kinds, int quiet)
{
    static const struct {
        int kind;
        int (*fn)(cli_plot_job *, int);
    } steps[] = {
        { CLI_PLOT_MODES, plot_modes },     { CLI_PLOT_FRF, plot_frf },
        { CLI_PLOT_COMFORT, plot_comfort }, { CLI_PLOT_STEP, plot_step },
        { CLI_PLOT_SWEEP, plot_sweep },
    };
    for (size_t k = 0; k < sizeof steps / sizeof steps[0]; k++) {
        if (!(kinds & steps[k].kind))
            continue;
        int rc = steps[k].fn(job, quiet);
        if (rc != 0)
            return rc;
    }
    return 0;
}

static int kind_of(const char *what)
{
    static const struct {
        const char *name;
        int kind;
    } kinds[] = {
        { "frf", CLI_PLOT_FRF },         { "modes", CLI_PLOT_MODES }, { "step", CLI_PLOT_STEP },
        { "comfort", CLI_PLOT_COMFORT }, { "sweep", CLI_PLOT_SWEEP }, { "all", CLI_PLOT_ALL },
    };
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        if (strcmp(what, kinds[k].name) == 0)
            return kinds[k].kind;
    return 0;
}

int cmd_plot(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        fputs(cmd_plot_usage, stdout);
        return 0;
    }
    if (argc < 2)
        return cli_usage_error("plot: what to plot? expected frf, modes, step, comfort, sweep, "
                               "all or compare (see modal help plot)");
    if (strcmp(argv[1], "compare") == 0)
        return plot_compare(argc - 1, argv + 1, cmd_plot_usage);
    int kind = kind_of(argv[1]);
    if (!kind)
        return cli_usage_error("plot: unknown picture '%s': expected frf, modes, step, comfort, "
                               "sweep, all or compare", argv[1]);
    cli_plot_job job;
    int rc = plot_job_parse(&job, argc - 1, argv + 1, cmd_plot_usage, plot_option, &job);
    if (rc == 0 && job.data && kind == CLI_PLOT_ALL)
        rc = cli_usage_error("--data FILE: give one picture kind, not 'all'");
    if (rc == 0)
        rc = plot_job_guard(&job, kind, NULL);
    if (rc == 0)
        rc = plot_job_setup(&job);
    if (rc == 0)
        rc = cmd_plot_make(&job, kind, 0);
    cli_plot_job_free(&job);
    return rc;
}

/* cmd_report.c - `modal report params.ini -o DIR`: one self-contained comfort
 * report, report.md and report.html with the PNG pictures beside them
 * (referenced relatively; the HTML has its style inline and loads nothing from
 * the network).  The pictures and their CSV files come from `modal plot`
 * (cmd_plot_make); the tables are read back from those CSV files and from
 * the time-domain run's JSON summary (report_data.h), so the report shows
 * what the commands wrote.  The verdict (report_verdict.h) judges the
 * figures against targets, and against a baseline design; the sections
 * (report_sections.h) are written by report_doc.h as Markdown and HTML. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli_guard.h"
#include "cmd_plot.h"
#include "cmds.h"
#include "report_sections.h"

const char cmd_report_usage[] =
    "usage: modal report [params.ini] -o DIR [options]\n"
    "\n"
    "Write a comfort report for one vehicle: DIR/report.md and DIR/report.html\n"
    "(self-contained: inline style, no network, an A4 print style with a page per\n"
    "section) with the PNG pictures and CSV files beside them.  In order:\n"
    "  Summary    the verdict: for every occupied seat the seat a_w with its ISO\n"
    "             2631-1 Annex C label, the head a_w, the total value a_v, SEAT %,\n"
    "             the r.m.s. seat travel, and the tyre-load ratio of every wheel,\n"
    "             each against its target (pass/fail), the worst case named;\n"
    "             with --baseline the same side by side with the change in %\n"
    "  Pictures   transmissibility, comfort bands and a_w against speed, the\n"
    "             time response (step run, or the --run-road run), modes, sweep\n"
    "  Details    comfort and ride tables, the time-domain run (step: peaks and\n"
    "             settling; --run-road: a_w, MTVV, VDV, crest factor, MSDV), the\n"
    "             body, seat and head modes, notes (values at the noise floor\n"
    "             are shown as 0, said once)\n"
    "  Appendix   the parameters used and every mode\n"
    "The time series behind the time-response pictures is decimated (per time\n"
    "bucket of about a pixel, the smallest and largest value of every channel):\n"
    "the report folder holds step.csv at picture resolution, not the whole run.\n"
    "\n"
    "options:\n"
    "  -o DIR            output directory (created if missing; required)\n"
    "  --target NAME=V   a target (upper bound) of the verdict (repeatable):\n"
    "                      seat_aw          seat a_w, m/s^2 (default 0.5)\n"
    "                      head_aw          head a_w, m/s^2 (default 0.63)\n"
    "                      av_total         total value a_v, m/s^2 (default 0.8)\n"
    "                      seat_pct         SEAT %, % (default 100)\n"
    "                      seat_travel      r.m.s. seat travel, m (default 0.02)\n"
    "                      tyre_load_ratio  r.m.s. dynamic / static tyre load\n"
    "                                       (default 1/3)\n"
    "  --baseline FILE   compare with the design of FILE (as it is: --speed\n"
    "                    applies to it, --set does not)\n"
    "  --set K=V         override a parameter (repeatable)\n"
    "  --road CLASS      ISO 8608 road class (A..H; default C)\n"
    "  --speed V         vehicle speed, m/s (default vehicle.speed)\n"
    "  --speeds A:B:N    speeds of the a_w-against-speed picture (default 5:40:8)\n"
    "  --run-road SPEC   time-domain run over SPEC instead of the paper's step\n"
    "  --duration T      simulated time of the step run, s (default 25)\n"
    "  --tmax T          end of the time axis of the step pictures, s\n"
    "  --vary K=RANGE    also a sweep picture (up to two)\n"
    "Needs gnuplot (apt-get install gnuplot-nox).  Exit status: 0 ok, 1 a\n"
    "command or gnuplot failed, 2 bad input or gnuplot not installed.\n";

/* --target and --baseline, then the options of `modal plot`. */
static int report_option(void *ctx, int argc, char **argv, int *i)
{
    report_ctx *r = ctx;
    static const char *const names[] = {"--target", "--baseline"};
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 2, &k, &v);
    if (rc == 0)
        return plot_option(&r->job, argc, argv, i);
    if (rc < 0)
        return rc;
    if (k == 0)
        return report_targets_assign(&r->targets, v) == 0 ? 1 : -2;
    r->baseline = v;
    return 1;
}

/* The baseline file must load and validate before any work. */
static int check_baseline(const report_ctx *r)
{
    if (!r->baseline)
        return 0;
    if (cli_is_stdin(r->baseline))
        return cli_usage_error("--baseline '-': standard input is read once, for the design; "
                               "give the baseline as a file");
    modal_error err;
    modal_error_clear(&err);
    modal_params *p = modal_params_create();
    if (!p)
        return cli_fail(&err, MODAL_ENOMEM);
    int rc = 0;
    if (modal_params_load_file(p, r->baseline, &err) != MODAL_OK ||
        modal_params_validate(p, &err) != MODAL_OK) {
        cli_error_prefix(&err, "--baseline: ");
        rc = cli_fail(&err, err.status);
    }
    modal_params_destroy(p);
    if (rc == 0 && cli_input_add(r->baseline, "the --baseline file") != 0)
        rc = 1;
    return rc;
}

/* DIR/csv from `modal CMD --road R --format csv` for the design (file NULL)
 * or for the baseline file (without the --set overrides). */
static int design_csv(const report_ctx *r, const char *cmd, const char *file, const char *csv)
{
    cli_argv a = {0};
    if (!file) {
        plot_base_args(&r->job, &a, cmd);
    } else {
        cli_argv_push(&a, "modal");
        cli_argv_push(&a, cmd);
        cli_argv_push(&a, file);
        if (r->job.speed) {
            cli_argv_push(&a, "--set");
            cli_argv_pushf(&a, "vehicle.speed=%s", r->job.speed);
        }
    }
    cli_argv_push(&a, "--road");
    cli_argv_push(&a, r->job.road ? r->job.road : PLOT_DEFAULT_ROAD);
    cli_argv_push(&a, "--format");
    cli_argv_push(&a, "csv");
    return plot_run_to(&r->job, &a, csv, 1);
}

/* The time-domain run's summary (`modal step|run --summary --format
 * json`, with the time-domain comfort of a run over a road). */
static int run_summary(report_ctx *r)
{
    const cli_plot_job *job = &r->job;
    char path[4200];
    cli_argv a = {0};
    plot_base_args(job, &a, job->run_road ? "run" : "step");
    if (job->run_road) {
        cli_argv_push(&a, "--road");
        cli_argv_push(&a, job->run_road);
        cli_argv_push(&a, "--comfort");
    }
    if (job->duration) {
        cli_argv_push(&a, "--duration");
        cli_argv_push(&a, job->duration);
    }
    cli_argv_push(&a, "--summary");
    cli_argv_push(&a, "--format");
    cli_argv_push(&a, "json");
    plot_path(job, "step_summary.json", path, sizeof path);
    cli_argv_push(&a, "-o"); /* written atomically by the command itself */
    cli_argv_push(&a, path);
    int rc = cli_plot_run(job->exe, &a, NULL);
    cli_argv_free(&a);
    return rc == 0 ? report_step_read(path, &r->run) : rc;
}

/* Every number the report shows, from the commands, before any of it is
 * written. */
static int collect(report_ctx *r)
{
    char c[4200], t[4200];
    r->job.decimate = 1; /* the folder keeps what the pictures show */
    int rc = cmd_plot_make(&r->job, CLI_PLOT_MODES | CLI_PLOT_FRF | CLI_PLOT_COMFORT |
                                        CLI_PLOT_STEP | (r->job.nvary ? CLI_PLOT_SWEEP : 0),
                           1);
    if (rc == 0)
        rc = run_summary(r);
    if (rc == 0)
        rc = design_csv(r, "ride", NULL, "ride.csv");
    if (rc == 0) {
        plot_path(&r->job, "comfort.csv", c, sizeof c);
        plot_path(&r->job, "ride.csv", t, sizeof t);
        rc = report_figures_read(c, t, &r->fig);
    }
    if (rc == 0 && r->baseline) {
        if ((rc = design_csv(r, "comfort", r->baseline, "baseline_comfort.csv")) == 0 &&
            (rc = design_csv(r, "ride", r->baseline, "baseline_ride.csv")) == 0) {
            plot_path(&r->job, "baseline_comfort.csv", c, sizeof c);
            plot_path(&r->job, "baseline_ride.csv", t, sizeof t);
            rc = report_figures_read(c, t, &r->base_fig);
        }
    }
    return rc;
}

static void write_head(doc *d, const report_ctx *r)
{
    char title[1024], line[1536], run[512];
    snprintf(title, sizeof title, "Ride comfort report: %s", report_design_name(r));
    doc_begin(d, title);
    doc_heading(d, 1, title);
    time_t now = time(NULL);
    char when[64] = "";
    struct tm tmv;
    if (gmtime_r(&now, &tmv))
        strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", &tmv);
    report_run_title(r, run, sizeof run);
    snprintf(line, sizeof line,
             "modal %s, %s.  Road: ISO 8608 class %s; speed %g m/s; time-domain run: %s.  "
             "39-DOF vehicle-seat-occupant model of Tuncdamar (2021) with the occupant model "
             "of Abbas (2010).",
             MODAL_VERSION, when, r->job.road ? r->job.road : PLOT_DEFAULT_ROAD,
             r->job.speed_value, r->job.run_road ? run + strlen("Run over ") : "the paper's "
                                                                              "0.3 m step");
    doc_para(d, line);
    fputs("<nav>Contents: <a href=\"#summary\">summary and verdict</a> | "
          "<a href=\"#pictures\">pictures</a> | "
          "<a href=\"#details\">details</a> | "
          "<a href=\"#appendix\">appendix: parameters and every mode</a></nav>\n", d->html);
}

static int write_report(report_ctx *r, doc *d)
{
    write_head(d, r);
    int rc = report_section_summary(d, r);
    if (rc == 0) {
        report_section_pictures(d, r);
        rc = report_section_details(d, r);
    }
    if (rc == 0)
        rc = report_section_appendix(d, r);
    doc_end(d);
    return rc;
}

static int write_files(report_ctx *r)
{
    char md_path[4200], html_path[4200];
    cli_output md = {0}, html = {0};
    plot_path(&r->job, "report.md", md_path, sizeof md_path);
    plot_path(&r->job, "report.html", html_path, sizeof html_path);
    int rc = cli_output_open(&md, md_path);
    if (rc == 0 && (rc = cli_output_open(&html, html_path)) != 0)
        cli_output_abort(&md);
    if (rc != 0)
        return rc;
    doc d = {md.f, html.f};
    rc = write_report(r, &d);
    if (rc == 0 && (rc = cli_output_commit(&md)) == 0 && (rc = cli_output_commit(&html)) == 0) {
        printf("%s\n%s\n", md_path, html_path);
        return 0;
    }
    cli_output_abort(&md);
    cli_output_abort(&html);
    return rc;
}

int cmd_report(int argc, char **argv)
{
    static const char *const own[] = {"step_summary.json", "report.md", "report.html",
                                      "ride.csv", "baseline_comfort.csv", "baseline_ride.csv",
                                      NULL};
    report_ctx *r = calloc(1, sizeof *r);
    if (!r) {
        fprintf(stderr, "modal: error: out of memory\n");
        return 1;
    }
    report_targets_init(&r->targets);
    int rc = plot_job_parse(&r->job, argc, argv, cmd_report_usage, report_option, r);
    int kinds = CLI_PLOT_MODES | CLI_PLOT_FRF | CLI_PLOT_COMFORT | CLI_PLOT_STEP;
    if (rc == 0 && r->job.nvary)
        kinds |= CLI_PLOT_SWEEP;
    if (rc == 0 && r->job.data)
        rc = cli_usage_error("report: --data is for `modal plot`; the report makes its own data");
    if (rc == 0)
        rc = check_baseline(r);
    if (rc == 0)
        rc = plot_job_guard(&r->job, kinds, own);
    if (rc == 0)
        rc = plot_job_setup(&r->job);
    if (rc == 0)
        rc = collect(r);
    if (rc == 0)
        rc = write_files(r);
    report_step_free(&r->run);
    cli_notes_free(&r->notes);
    cli_plot_job_free(&r->job);
    free(r);
    return rc;
}

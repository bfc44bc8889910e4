/* plot_job.c - the options of `modal plot` and `modal report`, and what every
 * picture kind does with them (contract in plot_job.h). */
#include "plot_job.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_guard.h"
#include "cli_range.h"
#include "modal/road.h"
#include "cmd_plot.h"

/* --run-road, --vary, --data, --tmax: what plot and report pass on to the
 * commands they run or to the pictures; the rest is shared (plot_options). */
int plot_option(void *ctx, int argc, char **argv, int *i)
{
    cli_plot_job *job = ctx;
    static const char *const names[] = { "--run-road", "--vary", "--data", "--tmax" };
    if (strcmp(argv[*i], "--db") == 0 || strcmp(argv[*i], "--phase") == 0) {
        *(argv[*i][2] == 'd' ? &job->db : &job->phase) = 1;
        (*i)++;
        return 1;
    }
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, sizeof names / sizeof names[0], &k, &v);
    if (rc <= 0)
        return rc;
    modal_error err;
    modal_error_clear(&err);
    switch (k) {
    case 0: job->run_road = v; break;
    case 1:
        if (job->nvary == 2) {
            cli_usage_error("--vary '%s': at most two --vary options", v);
            return -2;
        }
        job->vary[job->nvary++] = v;
        break;
    case 2: job->data = v; break;
    default:
        if (cli_value_positive("--tmax", v, "s", &job->tmax_value, &err) != MODAL_OK) {
            cli_fail(&err, MODAL_EINPUT);
            return -2;
        }
        job->tmax = v;
        break;
    }
    return 1;
}

static void plot_options(cli_opts *o)
{
    /* the choice options go to the sweep (sweep.png, sweep_pareto.png) */
    cli_opts_init(o, CLI_TAKES(CLI_OPT_ROAD) | CLI_TAKES(CLI_OPT_SPEED) |
                         CLI_TAKES(CLI_OPT_SPEEDS) | CLI_TAKES(CLI_OPT_DURATION) |
                         CLI_TAKES(CLI_OPT_SUBJECT_TO) | CLI_TAKES(CLI_OPT_PARETO) |
                         CLI_TAKES(CLI_OPT_MINIMIZE) | CLI_TAKES(CLI_OPT_MAXIMIZE));
    o->road_why = "expected an ISO 8608 road class A..H";
    o->speeds_alone = 0; /* --speed for the pictures, --speeds for a_w against speed */
}

int plot_job_parse(cli_plot_job *job, int argc, char **argv, const char *usage,
                   cli_extra_fn extra, void *ctx)
{
    memset(job, 0, sizeof *job);
    cli_opts opts;
    plot_options(&opts);
    int rc = cli_parse(&job->common, argc, argv, usage, &opts, extra, ctx);
    if (rc != 0)
        return rc;
    if (cli_is_stdin(job->common.param_path) && (rc = plot_stdin_copy(job)) != 0)
        return rc;
    const cli_opts *o = &job->common.opts;
    job->dir = o->output;
    job->road = o->text[CLI_OPT_ROAD];
    job->speed = o->text[CLI_OPT_SPEED];
    job->speeds = o->text[CLI_OPT_SPEEDS];
    job->duration = o->text[CLI_OPT_DURATION];
    if (!job->dir || !*job->dir)
        return cli_usage_error("%s: -o DIR is required (the directory for the pictures and "
                               "their CSV files)", argv[0]);
    if (cli_input_add(job->data, "the --data file") != 0)
        return 1;
    modal_error err;
    modal_error_clear(&err);
    if (job->speed) {
        char set[128];
        snprintf(set, sizeof set, "vehicle.speed=%s", job->speed);
        if (modal_params_assign_from(job->common.params, set, "--speed", &err) != MODAL_OK)
            return cli_fail(&err, err.status);
    }
    if (modal_params_get(job->common.params, "vehicle.speed", &job->speed_value, &err) !=
        MODAL_OK)
        return cli_fail(&err, err.status);
    return 0;
}

/* --vary and --run-road are checked here, before DIR holds anything: the
 * commands a job runs would refuse them too, but only after the pictures
 * before them were written. */
static int check_inputs(const cli_plot_job *job)
{
    modal_error err;
    modal_error_clear(&err);
    for (int k = 0; k < job->nvary; k++) {
        modal_sweep_axis ax;
        int st = cli_axis_parse(job->vary[k], &ax, &err);
        modal_sweep_axis_clear(&ax);
        if (st != MODAL_OK) /* the message names --vary */
            return cli_fail(&err, st);
    }
    if (job->run_road) {
        double v = job->common.opts.speed > 0.0 ? job->common.opts.speed : 20.0;
        modal_road *r = modal_road_parse(job->run_road, v, 1000.0, &err);
        if (!r) {
            cli_error_prefix(&err, "--run-road: ");
            return cli_fail(&err, err.status ? err.status : MODAL_EINPUT);
        }
        modal_road_destroy(r);
    }
    return 0;
}

int plot_job_setup(cli_plot_job *job)
{
    int rc;
    if ((rc = check_inputs(job)) != 0 ||
        (rc = cli_plot_have_gnuplot()) != 0 ||
        (rc = cli_plot_self(job->exe, sizeof job->exe)) != 0 ||
        (rc = cli_plot_scripts(job->exe, job->scripts, sizeof job->scripts)) != 0)
        return rc;
    return cli_plot_mkdir(job->dir);
}

void cli_plot_job_free(cli_plot_job *job)
{
    if (job->stdin_copy[0])
        unlink(job->stdin_copy);
    job->stdin_copy[0] = '\0';
    cli_common_free(&job->common);
}

int plot_stdin_copy(cli_plot_job *job)
{
    if (job->stdin_copy[0])
        return 0;
    return cli_stdin_copy(job->stdin_copy, sizeof job->stdin_copy);
}

/* What each kind writes into DIR (the kinds' files: plot_kinds.h,
 * plot_modes.h); `data` marks the CSV that --data replaces. */
static const struct plot_file {
    int kind;
    const char *name;
    int data;
} plot_files[] = {
    {CLI_PLOT_MODES, "modes.csv", 1},   {CLI_PLOT_MODES, "modes.png", 0},
    {CLI_PLOT_MODES, "energy.csv", 0},  {CLI_PLOT_MODES, "energy.png", 0},
    {CLI_PLOT_FRF, "modes.csv", 0},     {CLI_PLOT_FRF, "frf.csv", 1},
    {CLI_PLOT_FRF, "wk.csv", 0},        {CLI_PLOT_FRF, "frf.png", 0},
    {CLI_PLOT_STEP, "step.csv", 1},     {CLI_PLOT_STEP, "step.png", 0},
    {CLI_PLOT_STEP, "step_full.png", 0},
    {CLI_PLOT_STEP, "road.csv", 0},     {CLI_PLOT_STEP, "road.png", 0},
    {CLI_PLOT_COMFORT, "comfort.csv", 1}, {CLI_PLOT_COMFORT, "comfort.png", 0},
    {CLI_PLOT_COMFORT, "comfort_speed.csv", 0}, {CLI_PLOT_COMFORT, "comfort_speed.png", 0},
    {CLI_PLOT_SWEEP, "sweep.csv", 1},   {CLI_PLOT_SWEEP, "sweep.png", 0},
    {CLI_PLOT_SWEEP, "sweep_map.dat", 0}, {CLI_PLOT_SWEEP, "sweep_front.csv", 0},
    {CLI_PLOT_SWEEP, "sweep_pareto.png", 0},
};

static int guard_name(const char *dir, const char *name)
{
    char path[4200], label[8600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    snprintf(label, sizeof label, "-o '%s': '%s'", dir, path);
    return cli_output_guard(path, label);
}

int plot_job_guard(const cli_plot_job *job, int kinds, const char *const *extra)
{
    int rc = 0;
    for (size_t k = 0; rc == 0 && k < sizeof plot_files / sizeof plot_files[0]; k++)
        if ((kinds & plot_files[k].kind) && !(plot_files[k].data && job->data))
            rc = guard_name(job->dir, plot_files[k].name);
    for (; rc == 0 && extra && *extra; extra++)
        rc = guard_name(job->dir, *extra);
    return rc;
}

int plot_guard_compare(const char *dir, size_t n)
{
    static const char *const pictures[] = {"compare_frf.png", "compare_comfort.png"};
    int rc = 0;
    for (size_t k = 0; rc == 0 && k < 2; k++)
        rc = guard_name(dir, pictures[k]);
    for (size_t d = 1; rc == 0 && d <= n; d++) {
        char name[64];
        snprintf(name, sizeof name, "compare_%zu_frf.csv", d);
        rc = guard_name(dir, name);
        snprintf(name, sizeof name, "compare_%zu_comfort.csv", d);
        if (rc == 0)
            rc = guard_name(dir, name);
    }
    return rc;
}

void plot_path(const cli_plot_job *job, const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", job->dir, name);
}

void plot_wrote(const char *path, int quiet)
{
    if (!quiet)
        printf("%s\n", path);
}

void plot_command_args(const cli_plot_job *job, cli_argv *a, const char *cmd, const char *file)
{
    cli_argv_push(a, "modal");
    cli_argv_push(a, cmd);
    if (file)
        cli_argv_push(a, cli_is_stdin(file) && job->stdin_copy[0] ? job->stdin_copy : file);
    for (int k = 0; k < job->common.opts.nsets; k++) {
        cli_argv_push(a, "--set");
        cli_argv_push(a, job->common.opts.sets[k]);
    }
    if (job->speed) {
        cli_argv_push(a, "--set");
        cli_argv_pushf(a, "vehicle.speed=%s", job->speed);
    }
}

void plot_base_args(const cli_plot_job *job, cli_argv *a, const char *cmd)
{
    plot_command_args(job, a, cmd, job->common.param_path);
}

int plot_run_to(const cli_plot_job *job, cli_argv *a, const char *csv, int quiet)
{
    char path[4200];
    plot_path(job, csv, path, sizeof path);
    int rc = guard_name(job->dir, csv); /* the child knows only its own inputs */
    if (rc != 0) {
        cli_argv_free(a);
        return rc;
    }
    cli_argv_push(a, "-o");
    cli_argv_push(a, path);
    rc = cli_plot_run(job->exe, a, NULL);
    cli_argv_free(a);
    if (rc == 0)
        plot_wrote(path, quiet);
    return rc;
}

int plot_draw(const cli_plot_job *job, const char *script, cli_gpvars *v, const char *png,
              int quiet)
{
    char path[4200];
    plot_path(job, png, path, sizeof path);
    int rc = cli_plot_gnuplot(job->scripts, script, v, path);
    cli_gpvars_free(v);
    if (rc == 0)
        plot_wrote(path, quiet);
    return rc;
}

void plot_title(const cli_plot_job *job, const char *what, int flags, char *buf,
                size_t size)
{
    const char *src = !job->common.param_path ? "defaults"
                      : cli_is_stdin(job->common.param_path) ? CLI_STDIN_NAME
                                                             : job->common.param_path;
    size_t n = (size_t)snprintf(buf, size, "%s: %s", src, what);
    if (n < size && (flags & CLI_TITLE_ROAD))
        n += (size_t)snprintf(buf + n, size - n, ", ISO 8608 road class %s",
                              job->road ? job->road : PLOT_DEFAULT_ROAD);
    if (n < size && (flags & CLI_TITLE_SPEED))
        n += (size_t)snprintf(buf + n, size - n, ", %g m/s", job->speed_value);
    for (int k = 0; k < job->common.opts.nsets && n < size; k++)
        n += (size_t)snprintf(buf + n, size - n, "%s%s", k ? ", " : " (", job->common.opts.sets[k]);
    if (job->common.opts.nsets > 0 && n < size)
        snprintf(buf + n, size - n, ")");
}

int plot_data_csv(const cli_plot_job *job, cli_argv *a, const char *name, char *path,
                  size_t size, int quiet)
{
    if (job->data) {
        cli_argv_free(a);
        snprintf(path, size, "%s", job->data);
        return 0;
    }
    plot_path(job, name, path, size);
    return plot_run_to(job, a, name, quiet);
}

void plot_present(const cli_csv *t, const char *prefix, const char *suffix, char *buf,
                  size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int k = 1; k <= MODAL_NSEATS; k++) {
        char col[64];
        snprintf(col, sizeof col, "%s%d%s", prefix, k, suffix);
        if (cli_csv_col(t, col) >= 0 && n < size)
            n += (size_t)snprintf(buf + n, size - n, "%s%d", n ? " " : "", k);
    }
}

int plot_need_columns(const char *path, const cli_csv *t, const char *const *cols)
{
    for (; *cols; cols++)
        if (cli_csv_col(t, *cols) < 0)
            return cli_usage_error("'%s' has no column '%s': not a CSV of the expected kind",
                                   path, *cols);
    return 0;
}

int plot_same_values(const double *a, const double *b, size_t n)
{
    double big = 0.0;
    for (size_t i = 0; i < n; i++)
        big = fmax(big, fmax(fabs(a[i]), fabs(b[i])));
    for (size_t i = 0; i < n; i++) {
        double d = fabs(a[i] - b[i]), m = fmax(fabs(a[i]), fabs(b[i]));
        if (isnan(a[i]) != isnan(b[i]))
            return 0;
        if (isnan(a[i]))
            continue; /* missing in both */
        if (!(d <= PLOT_SAME_RTOL * m + PLOT_SAME_FLOOR * big))
            return 0;
    }
    return 1;
}

int plot_same(const cli_csv *t, int ca, int cb)
{
    if (ca < 0 || cb < 0)
        return 0;
    double *a = malloc((t->nrow ? t->nrow : 1) * 2 * sizeof *a), *b = a + t->nrow;
    if (!a)
        return 0;
    size_t n = 0;
    for (size_t r = 0; r < t->nrow; r++) {
        a[n] = cli_csv_num(t, r, ca);
        b[n] = cli_csv_num(t, r, cb);
        n += !(isnan(a[n]) && isnan(b[n]));
    }
    int same = plot_same_values(a, b, n);
    free(a);
    return same;
}

void plot_groups(const cli_csv *t, const char *present, const char *prefix,
                 const char *const *suffixes, int group[MODAL_NSEATS + 1])
{
    for (int k = 0; k <= MODAL_NSEATS; k++)
        group[k] = 0;
    for (int k = 1; k <= MODAL_NSEATS; k++) {
        char mark[4];
        snprintf(mark, sizeof mark, "%d", k);
        if (!strstr(present, mark))
            continue;
        group[k] = k;
        for (int j = 1; j < k && group[k] == k; j++) {
            if (group[j] != j)
                continue;
            int same = 1;
            for (const char *const *s = suffixes; *s && same; s++) {
                char ca[64], cb[64];
                snprintf(ca, sizeof ca, "%s%d%s", prefix, j, *s);
                snprintf(cb, sizeof cb, "%s%d%s", prefix, k, *s);
                same = plot_same(t, cli_csv_col(t, ca), cli_csv_col(t, cb));
            }
            if (same)
                group[k] = j;
        }
    }
}

void plot_group_lists(const int group[MODAL_NSEATS + 1], const char *order, const char *one,
                      const char *many, char *reps, size_t rsize, char *labels, size_t lsize)
{
    size_t nr = 0, nl = 0;
    reps[0] = labels[0] = '\0';
    for (const char *p = order; *p; p++) {
        int k = *p - '0';
        if (k < 1 || k > MODAL_NSEATS || group[k] != k)
            continue;
        int members[MODAL_NSEATS], nm = 0;
        for (const char *q = order; *q; q++) /* in the order given */
            if (*q - '0' >= 1 && *q - '0' <= MODAL_NSEATS && group[*q - '0'] == k)
                members[nm++] = *q - '0';
        char text[96];
        size_t n = (size_t)snprintf(text, sizeof text, "%s", nm > 1 ? many : one);
        for (int i = 0; i < nm && n < sizeof text; i++)
            n += (size_t)snprintf(text + n, sizeof text - n, "%s%d",
                                  i == 0 ? " " : (i + 1 == nm ? " and " : ", "), members[i]);
        if (nm > 1 && n < sizeof text)
            snprintf(text + n, sizeof text - n, " (identical)");
        if (nr < rsize)
            nr += (size_t)snprintf(reps + nr, rsize - nr, "%s%d", nr ? " " : "", k);
        if (nl < lsize)
            nl += (size_t)snprintf(labels + nl, lsize - nl, "%s\"%s\"", nl ? " " : "", text);
    }
}

void plot_header_var(cli_gpvars *v, const cli_csv *t)
{
    size_t len = 1;
    for (size_t k = 0; k < t->ncol; k++)
        len += strlen(t->head[k]) + 1;
    char *h = malloc(len);
    if (!h)
        return; /* the scripts fall back to names */
    h[0] = '\0';
    for (size_t k = 0; k < t->ncol; k++) {
        if (k)
            strcat(h, " ");
        strcat(h, t->head[k]);
    }
    cli_gpvars_str(v, "header", h);
    free(h);
}

int plot_modes_csv(cli_plot_job *job, int quiet)
{
    if (job->have_modes)
        return 0;
    cli_argv a = { 0 };
    plot_base_args(job, &a, "modes");
    cli_argv_push(&a, "--format");
    cli_argv_push(&a, "csv");
    cli_argv_push(&a, "--energy");
    int rc = plot_run_to(job, &a, "modes.csv", quiet);
    job->have_modes = (rc == 0);
    return rc;
}


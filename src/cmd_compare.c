/* cmd_compare.c - `modal compare`: whole designs (parameter files) side by
 * side: mode frequencies and a_w per location, the best marked. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_guard.h"
#include "cli_number.h"
#include "cli_plot.h"
#include "plot_job.h"
#include "cmds.h"
#include "sweep_json.h"
#include "modal/iso2631.h"
#include "modal/sweep.h"

const char cmd_compare_usage[] =
    "usage: modal compare a.ini b.ini [c.ini ...] [--road A..H | --road-gd G [--road-w W]]\n"
    "                     [--speed V] [--road-case same|independent] [--weighting W]\n"
    "                     [--fmin F] [--fmax F] [--points N] [--with-step]\n"
    "                     [--minimize CRIT | --maximize CRIT] [--format text|csv|json]\n"
    "                     [-o FILE] [--set K=V]... [--plot DIR]\n"
    "\n"
    "Evaluate every design as `modal sweep` evaluates an option: the lowest body-bounce,\n"
    "seat and head mode (undamped, Hz), the ISO 2631-1 a_w at every seat and head (m/s^2)\n"
    "on the road at the speed given (default: each design's vehicle.speed), and with\n"
    "--with-step the peak head acceleration of the paper's step run.  --set applies to\n"
    "every design.  The text table has one column per design; '*' marks the lowest a_w\n"
    "(and step peak) of each row.  The best design (default --minimize head_aw_max) is\n"
    "named below the table, and is the `best` column (1/0) of the CSV.\n"
    "\n"
    "CSV header: design,f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw,...,head4_aw,\n"
    "seat_aw_max,head_aw_max,seat_aw_mean,head_aw_mean(,head_acc_peak),best\n"
    "\n"
    "--plot DIR also draws the designs side by side, as `modal plot compare` does\n"
    "(DIR/compare_frf.png, DIR/compare_comfort.png and their CSV files), with the\n"
    "same --set, --road and --speed; the other road and comfort options cannot be\n"
    "drawn and are refused with --plot.\n";

typedef struct compare_cli {
    cli_common c;
    const char **files;
    size_t nfiles;
    modal_sweep_opts o;      /* from the shared options, after parsing */
    int crit;
    int ncols;
    modal_params **params;
    modal_sweep_result *res;
    const char *plot_dir; /* --plot DIR (NULL: no figures) */
} compare_cli;

/* ---- arguments --------------------------------------------------------------- */

static int add_file(compare_cli *s, const char *path)
{
    if (path[0] == '-' && path[1] != '\0')
        return cli_unknown_option(path, cmd_compare_usage, s->c.opts.takes);
    const char **f = realloc(s->files, (s->nfiles + 1) * sizeof *f);
    if (!f)
        return cli_usage_error("out of memory");
    s->files = f;
    s->files[s->nfiles++] = path;
    return 0;
}

/* A design as the outputs name it: its path, "<stdin>" for "-" (as every
 * other command names standard input). */
static const char *design_name(const compare_cli *s, size_t d)
{
    return cli_is_stdin(s->files[d]) ? "<stdin>" : s->files[d];
}

/* --plot DIR at argv[*i]: 1 consumed, 0 not it, -2 error; the rest is
 * shared (cli_options.h). */
static int compare_option(compare_cli *s, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    if (strcmp(a, "--plot") != 0 && strncmp(a, "--plot=", 7) != 0)
        return 0;
    const char *v = a[6] == '=' ? a + 7 : (*i + 1 < argc ? argv[++*i] : NULL);
    if (!v || !*v) {
        cli_usage_error("--plot needs a value (the directory for the figures)");
        return -2;
    }
    s->plot_dir = v;
    (*i)++;
    return 1;
}

static int parse_args(compare_cli *s, int argc, char **argv)
{
    for (int i = 1; i < argc;) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(cmd_compare_usage, stdout);
            return -1;
        }
        int rc = compare_option(s, argc, argv, &i);
        if (rc == 0)
            rc = cli_opts_arg(&s->c.opts, argc, argv, &i);
        if (rc < 0)
            return 2;
        if (rc > 0)
            continue;
        if (add_file(s, argv[i]) != 0)
            return 2;
        i++;
    }
    if (s->nfiles < 2)
        return cli_usage_error("compare: give two or more parameter files (got %zu)",
                               s->nfiles);
    modal_error err;
    modal_error_clear(&err);
    if (cli_opts_check(&s->c.opts, &err) != MODAL_OK)
        return cli_fail(&err, MODAL_EINPUT);
    cli_opts_sweep(&s->c.opts, &s->o);
    return 0;
}

/* Every design loaded (with the --set overrides) and valid before any work. */
static int load_designs(compare_cli *s)
{
    s->params = calloc(s->nfiles, sizeof *s->params);
    s->res = calloc(s->nfiles, sizeof *s->res);
    if (!s->params || !s->res)
        return cli_usage_error("out of memory");
    modal_error err;
    modal_error_clear(&err);
    for (size_t d = 0; d < s->nfiles; d++) {
        s->params[d] = modal_params_create();
        if (!s->params[d])
            return cli_usage_error("out of memory");
        int st = cli_load_params(s->params[d], s->files[d], &s->c.opts, &err);
        if (st != MODAL_OK)
            return cli_fail(&err, st);
        if (cli_input_add(s->files[d], "a design file") != 0)
            return 1;
    }
    int rc = cli_output_guard(s->c.opts.output, NULL);
    if (rc != 0)
        return rc;
    int st = modal_sweep_opts_check(&s->o, &err);
    if (st == MODAL_OK)
        st = cli_opts_criterion(&s->c.opts, &s->crit, &err);
    if (st != MODAL_OK)
        return cli_fail(&err, st);
    /* today's columns: the leading ones the options compute (no ride figures) */
    for (s->ncols = 0; s->ncols < modal_sweep_ncriteria() &&
                       modal_sweep_criterion_available(&s->o, s->ncols);)
        s->ncols++;
    return 0;
}

static int evaluate(compare_cli *s)
{
    modal_error err;
    modal_error_clear(&err);
    modal_sweep_ws *ws = modal_sweep_ws_create(&s->o, &err);
    int st = ws ? MODAL_OK : (err.status ? err.status : MODAL_ENOMEM);
    for (size_t d = 0; d < s->nfiles && st == MODAL_OK; d++) {
        s->res[d].index = d;
        st = modal_sweep_evaluate(s->params[d], &s->o, ws, &s->res[d], &err);
        if (st == MODAL_OK && s->res[d].aw_unresolved)
            fprintf(stderr, "modal: warning: %s: a_w cannot be computed (a mode inside the band "
                            "that the grid cannot resolve: undamped, or too lightly damped for "
                            "--points %zu; or stiffnesses too far apart for double precision): "
                            "its a_w are left empty; `modal comfort %s` (with the same --set) "
                            "says why\n", design_name(s, d), s->o.comfort.points, design_name(s, d));
        if (st != MODAL_OK) {
            char msg[MODAL_ERROR_MSG_MAX];
            snprintf(msg, sizeof msg, "%s", err.msg);
            modal_error_set(&err, st, "%s: %s", design_name(s, d), msg);
        }
        cli_progress("compare", d + 1, s->nfiles);
    }
    modal_sweep_ws_destroy(ws);
    return st == MODAL_OK ? 0 : cli_fail(&err, st);
}

/* ---- writers -------------------------------------------------------------------- */

/* Rows where lower is better (a_w, the step's peak), marked with '*'. */
static int lower_is_better(int col)
{
    const char *n = modal_sweep_criterion_name(col);
    return strstr(n, "_aw") != NULL || strcmp(n, "head_acc_peak") == 0;
}

/* Index of the lowest value of column col over the designs, or nfiles. */
static size_t lowest(const compare_cli *s, int col)
{
    return modal_sweep_best(s->res, s->nfiles, col, 0);
}

static int col_width(const compare_cli *s, size_t d)
{
    size_t n = strlen(design_name(s, d));
    return n > 12 ? (int)n : 12;
}

static void write_text(FILE *f, const compare_cli *s, size_t best)
{
    char road[96];
    modal_sweep_road_describe(&s->o, road, sizeof road);
    const modal_weighting_def *wd = modal_weighting_get(s->o.comfort.weighting);
    fprintf(f, "modal compare: %zu designs\nroad: %s, %s; speed: ", s->nfiles, road,
            s->o.comfort.road_case == 0 ? "same profile on both tracks" : "independent tracks");
    if (s->o.speed > 0.0)
        fprintf(f, "%g m/s", s->o.speed);
    else
        fputs("each design's vehicle.speed", f);
    fprintf(f, "; ISO 2631-1 %s, %g-%g Hz\nmodes: lowest undamped frequency (Hz); a_w in m/s^2; "
               "* lowest of the row\n\n%-16s", wd ? wd->name : "unweighted",
            s->o.comfort.fmin, s->o.comfort.fmax, "");
    for (size_t d = 0; d < s->nfiles; d++)
        fprintf(f, "  %*s", col_width(s, d) + 1, design_name(s, d));
    fputc('\n', f);
    for (int c = 0; c < s->ncols; c++) {
        size_t lo = lower_is_better(c) ? lowest(s, c) : s->nfiles;
        fprintf(f, "%-16s", modal_sweep_criterion_name(c));
        for (size_t d = 0; d < s->nfiles; d++) {
            double v = modal_sweep_criterion_value(&s->res[d], c);
            if (isnan(v))
                fprintf(f, "  %*s ", col_width(s, d), "-");
            else
                fprintf(f, "  %*.4f%c", col_width(s, d), v, d == lo ? '*' : ' ');
        }
        fputc('\n', f);
    }
    const char *cname = modal_sweep_criterion_name(s->crit);
    if (best < s->nfiles)
        fprintf(f, "\nbest (%s %s): %s (%s = %.6g)\n", s->c.opts.maximize ? "highest" : "lowest", cname,
                design_name(s, best), cname, modal_sweep_criterion_value(&s->res[best], s->crit));
    else
        fprintf(f, "\nbest: no design has a value of %s\n", cname);
}

static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void write_csv(FILE *f, const compare_cli *s, size_t best)
{
    sweep_csv_units(f, NULL, 0, NULL, (size_t)s->ncols); /* a fixed set of short names */
    fputs("design", f);
    for (int c = 0; c < s->ncols; c++)
        fprintf(f, ",%s", modal_sweep_criterion_name(c));
    fputs(",best\n", f);
    for (size_t d = 0; d < s->nfiles; d++) {
        csv_field(f, design_name(s, d));
        for (int c = 0; c < s->ncols; c++) {
            double v = modal_sweep_criterion_value(&s->res[d], c);
            fputc(',', f);
            if (!isnan(v))
                cli_put_g10(f, v);
        }
        fprintf(f, ",%d\n", d == best);
    }
}

static int write_json(FILE *f, const compare_cli *s, size_t best)
{
    char road[96];
    modal_sweep_road_describe(&s->o, road, sizeof road);
    json_t *doc = cli_json_doc("compare"), *list = json_array();
    int bad = !doc || !list || sweep_json_units(doc, NULL, (size_t)s->ncols);
    bad |= cli_json_set_str(doc, "road", road);
    bad |= cli_json_set_num(doc, "gd0_m3", s->o.gd0, NULL);
    bad |= cli_json_set_num(doc, "waviness", s->o.waviness, NULL);
    bad |= cli_json_set_num(doc, "speed", s->o.speed > 0.0 ? s->o.speed : NAN,
                            "each design's vehicle.speed");
    for (size_t d = 0; !bad && d < s->nfiles; d++) {
        json_t *j = json_object();
        bad |= cli_json_set_str(j, "design", design_name(s, d));
        bad |= sweep_json_criteria(j, &s->res[d], NULL, (size_t)s->ncols);
        bad |= json_array_append_new(list, j);
    }
    bad |= cli_json_set_new(doc, "designs", list);
    bad |= cli_json_set_str(doc, "criterion", modal_sweep_criterion_name(s->crit));
    bad |= cli_json_set_str(doc, "goal", s->c.opts.maximize ? "maximize" : "minimize");
    bad |= cli_json_set_str(doc, "best", best < s->nfiles ? design_name(s, best) : NULL);
    return cli_json_emit(f, doc, bad);
}

/* ---- figures (--plot DIR): `modal plot compare` run as a child ------------------ */

/* Before any work: the options must be ones `modal plot compare` draws. */
static int check_plot(const compare_cli *s)
{
    if (!s->plot_dir)
        return 0;
    cli_opts d;
    cli_opts_init(&d, 0);
    const cli_opts *c = &s->c.opts;
    if (cli_opts_given(c, CLI_OPT_ROAD_GD) || c->waviness != d.waviness || c->fmin != d.fmin ||
        c->fmax != d.fmax || c->points != d.points || c->road_case != d.road_case ||
        c->weighting != d.weighting)
        return cli_usage_error("--plot %s: the figures are drawn for an ISO 8608 road class "
                               "(--road) with the default comfort options: drop --road-gd, "
                               "--road-w, --road-case, --weighting, --fmin, --fmax, --points",
                               s->plot_dir);
    int rc = plot_guard_compare(s->plot_dir, s->nfiles);
    return rc != 0 ? rc : cli_plot_have_gnuplot();
}

static int plot_figures(const compare_cli *s)
{
    char exe[4096];
    int rc = cli_plot_self(exe, sizeof exe);
    if (rc != 0)
        return rc;
    cli_argv a = { 0 };
    cli_argv_push(&a, "modal");
    cli_argv_push(&a, "plot");
    cli_argv_push(&a, "compare");
    char copy[256] = "";
    for (size_t d = 0; d < s->nfiles && rc == 0; d++) {
        if (cli_is_stdin(s->files[d]) && !copy[0])
            rc = cli_stdin_copy(copy, sizeof copy);
        cli_argv_push(&a, cli_is_stdin(s->files[d]) ? copy : s->files[d]);
    }
    for (int k = 0; k < s->c.opts.nsets; k++) {
        cli_argv_push(&a, "--set");
        cli_argv_push(&a, s->c.opts.sets[k]);
    }
    if (cli_opts_given(&s->c.opts, CLI_OPT_ROAD)) {
        cli_argv_push(&a, "--road");
        cli_argv_push(&a, s->o.road_class);
    }
    if (s->o.speed > 0.0) {
        cli_argv_push(&a, "--speed");
        cli_argv_pushf(&a, "%.17g", s->o.speed);
    }
    cli_argv_push(&a, "-o");
    cli_argv_push(&a, s->plot_dir);
    /* its list of files would mix with the table on stdout */
    if (rc == 0)
        rc = cli_plot_run(exe, &a, "/dev/null");
    cli_argv_free(&a);
    if (copy[0])
        unlink(copy);
    return rc;
}

static int write_output(compare_cli *s)
{
    size_t best = modal_sweep_best(s->res, s->nfiles, s->crit, s->c.opts.maximize);
    cli_output out;
    int rc = cli_output_open(&out, s->c.opts.output);
    if (rc != 0)
        return rc;
    if (s->c.opts.format == CLI_CSV)
        write_csv(out.f, s, best);
    else if (s->c.opts.format == CLI_JSON)
        rc = write_json(out.f, s, best);
    else
        write_text(out.f, s, best);
    if (rc != 0) {
        cli_output_abort(&out);
        return rc;
    }
    return cli_output_commit(&out);
}

int cmd_compare(int argc, char **argv)
{
    compare_cli s;
    memset(&s, 0, sizeof s);
    cli_opts opts;
    cli_opts_init(&opts, CLI_SWEEP_OPTS);
    opts.weighting_none = 1;
    int rc = cli_common_init(&s.c, &opts);
    if (rc == 0)
        rc = parse_args(&s, argc, argv);
    if (rc == 0)
        rc = load_designs(&s);
    if (rc == 0)
        rc = check_plot(&s);
    if (rc == 0)
        rc = evaluate(&s);
    if (rc == 0)
        rc = write_output(&s);
    if (rc == 0 && s.plot_dir)
        rc = plot_figures(&s);
    for (size_t d = 0; s.params && d < s.nfiles; d++)
        modal_params_destroy(s.params[d]);
    free(s.params);
    free(s.res);
    free(s.files);
    cli_common_free(&s.c);
    return rc < 0 ? 0 : rc;
}

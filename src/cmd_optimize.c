/* cmd_optimize.c - `modal optimize`: the continuous optimum of a sweep
 * criterion over the varied keys within their bounds, under constraints on
 * the other criteria (modal/optimize.h drives NLopt; every evaluation is
 * one sweep option, modal_sweep_evaluate). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_json.h"
#include "cli_guard.h"
#include "cli_signal.h"
#include "cli_range.h"
#include "cmds.h"
#include "modal/iso2631.h"
#include "modal/optimize.h"
#include "modal/sweep.h"
#include "sweep_choice.h"
#include "sweep_json.h"

const char cmd_optimize_usage[] =
    "usage: modal optimize params.ini --vary KEY=START:STOP [--vary KEY=START:STOP]...\n"
    "                      [--minimize CRIT | --maximize CRIT] [--subject-to 'CRIT<=V']...\n"
    "                      [--tolerance R] [--max-evals N] [--history FILE]\n"
    "                      [--road A..H | --road-gd G [--road-w W]] [--speed V]\n"
    "                      [--road-case same|independent] [--weighting W] [--fmin F]\n"
    "                      [--fmax F] [--points N] [--with-step [--step-height H]\n"
    "                      [--step-duration T] [--dt H]] [--columns LIST]\n"
    "                      [--format text|csv|json] [-o FILE] [--set K=V]...\n"
    "\n"
    "The continuous optimum of a criterion of `modal sweep` (default --minimize\n"
    "head_aw_max) over the varied keys within their bounds, subject to constraints on\n"
    "the other criteria, e.g.\n"
    "  modal optimize params.ini --vary seat.stiffness=8000:40000 \\\n"
    "      --vary seat.damping=100:1500 --subject-to 'seat_travel_rms_max<=0.010'\n"
    "Every evaluation is one sweep option (the same figures as `modal sweep`).  The\n"
    "search starts from the best feasible point of a coarse grid over the bounds (3\n"
    "values per key for up to 3 keys: both bounds and the midpoint; 2 for 4-6 keys;\n"
    "the centre for more), then runs NLopt's COBYLA (derivative-free, bounds and\n"
    "nonlinear inequality constraints) with the keys scaled to the unit box; the\n"
    "answer is the best feasible point of all evaluations.\n"
    "\n"
    "  --vary KEY=START:STOP  a parameter and its bounds (START < STOP); any number\n"
    "                     of keys (up to 16)\n"
    "  --minimize CRIT, --maximize CRIT, --subject-to 'CRIT<=V' | 'CRIT>=V'\n"
    "                     as in `modal sweep` (units as the column; repeatable)\n"
    "  --tolerance R      relative change of the criterion that ends the search\n"
    "                     (default 1e-4)\n"
    "  --max-evals N      evaluations in all, the start grid included (default 200)\n"
    "  --history FILE     every evaluation as sweep rows (CSV, the same columns)\n"
    "  --columns LIST     more sweep columns in the output (names, or all)\n"
    "  road, speed, band and step options as in `modal sweep`\n"
    "\n"
    "Output: the optimum's keys (and whether one lies on a bound: the optimum may then\n"
    "lie beyond it), every criterion, which constraints are active, the evaluations\n"
    "used and NLopt's stop reason; --format csv: one row, the keys and every sweep\n"
    "column (the sweep's names); --format json.  No feasible point within the bounds:\n"
    "exit status 2, naming the closest.  Ctrl-C (SIGINT, SIGTERM, SIGHUP) stops after\n"
    "the running evaluation and reports the best feasible point so far (exit status\n"
    "128 + the signal).\n";

#define MAXKEYS MODAL_OPTIMIZE_MAXVARS

typedef struct opt_cli {
    char key[MAXKEYS][MODAL_SWEEP_KEY_MAX];
    const char *keyp[MAXKEYS];
    double lo[MAXKEYS], hi[MAXKEYS];
    size_t nkeys;
    modal_optimize_opts oo;
    const char *history;
    /* after parsing */
    cli_common *c;
    modal_sweep_opts so;
    sweep_choice ch;
    modal_params *work;      /* the base set; each evaluation sets the keys */
    modal_sweep_ws *ws;
    FILE *hist;              /* --history rows */
} opt_cli;

/* ---- options --------------------------------------------------------------------- */

static int add_key(opt_cli *s, const char *v)
{
    modal_error err;
    modal_error_clear(&err);
    if (s->nkeys == MAXKEYS) {
        cli_usage_error("--vary %s: at most %d keys", v, MAXKEYS);
        return -2;
    }
    size_t k = s->nkeys;
    if (cli_bounds_parse(v, s->key[k], &s->lo[k], &s->hi[k], &err) != MODAL_OK) {
        cli_fail(&err, err.status);
        return -2;
    }
    for (size_t j = 0; j < k; j++)
        if (strcmp(s->key[j], s->key[k]) == 0) {
            cli_usage_error("--vary %s: given twice (each --vary bounds another parameter)",
                            s->key[k]);
            return -2;
        }
    s->keyp[k] = s->key[k];
    s->nkeys++;
    return 1;
}

static int optimize_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--vary", "--tolerance", "--max-evals", "--history"};
    opt_cli *s = ctx;
    size_t k = 0, n = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 4, &k, &v);
    if (rc <= 0)
        return rc;
    modal_error err;
    modal_error_clear(&err);
    int st = MODAL_OK;
    switch (k) {
    case 0:
        return add_key(s, v);
    case 1:
        st = cli_value_positive("--tolerance", v, "", &s->oo.rtol, &err);
        if (st == MODAL_OK && !(s->oo.rtol < 0.5))
            st = modal_error_set(&err, MODAL_EINPUT, "--tolerance '%s': expected a relative "
                                 "tolerance below 0.5, e.g. 1e-4", v);
        break;
    case 2:
        st = cli_value_count("--max-evals", v, 2, 1000000, &n, &err);
        s->oo.max_evals = n;
        break;
    default:
        s->history = v;
    }
    if (st != MODAL_OK) {
        cli_fail(&err, st);
        return -2;
    }
    return 1;
}

/* ---- one evaluation ----------------------------------------------------------------- */

/* The optimizer's numbers of a result: f (minimized), g (<= 0 when met). */
static void objective_of(const opt_cli *s, const modal_sweep_result *r, double *f, double *g)
{
    double v = modal_sweep_criterion_value(r, s->ch.crit);
    *f = s->ch.maximize ? -v : v;
    for (size_t k = 0; k < s->ch.ncons; k++)
        g[k] = modal_constraint_margin(&s->ch.cons[k],
                                       modal_sweep_criterion_value(r, s->ch.cons[k].crit));
}

static int feasible_of(const opt_cli *s, const modal_sweep_result *r)
{
    for (size_t k = 0; k < s->ch.ncons; k++)
        if (!modal_constraint_met(&s->ch.cons[k],
                                  modal_sweep_criterion_value(r, s->ch.cons[k].crit)))
            return 0;
    return 1;
}

/* The figures at x: the keys set into the base parameters, one sweep option. */
static int evaluate_at(opt_cli *s, const double *x, modal_sweep_result *r, modal_error *err)
{
    int st = MODAL_OK;
    for (size_t k = 0; k < s->nkeys && st == MODAL_OK; k++)
        st = modal_params_set(s->work, s->key[k], x[k], err);
    if (st == MODAL_OK)
        st = modal_params_validate(s->work, err);
    if (st == MODAL_OK)
        st = modal_sweep_evaluate(s->work, &s->so, s->ws, r, err);
    if (st != MODAL_OK) {
        char msg[MODAL_ERROR_MSG_MAX], at[512];
        size_t n = 0;
        for (size_t k = 0; k < s->nkeys && n < sizeof at; k++)
            n += (size_t)snprintf(at + n, sizeof at - n, "%s%s=%.10g", k ? ", " : "",
                                  s->key[k], x[k]);
        snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
        modal_error_set(err, st, "at %s: %s", at, msg);
    }
    return st;
}

static int on_eval(void *ctx, const double *x, double *f, double *g, modal_error *err)
{
    opt_cli *s = ctx;
    modal_sweep_result r;
    int st = evaluate_at(s, x, &r, err);
    if (st != MODAL_OK)
        return st;
    objective_of(s, &r, f, g);
    if (isnan(*f))
        return modal_error_set(err, MODAL_EINPUT, "%s has no value (an empty seat?)",
                               modal_sweep_criterion_name(s->ch.crit));
    if (s->hist) {
        sweep_csv_row(s->hist, &s->ch, x, s->nkeys, &r, feasible_of(s, &r), -1);
        fflush(s->hist);
    }
    return MODAL_OK;
}

/* ---- the report ----------------------------------------------------------------------- */

static const char *key_unit(const char *key)
{
    int id = modal_param_lookup(key, NULL);
    const modal_param_def *d = id >= 0 ? modal_param_def_get(id) : NULL;
    return d && d->unit ? d->unit : "";
}

static const char *bound_text(int on)
{
    return on < 0 ? "at the lower bound" : on > 0 ? "at the upper bound" : NULL;
}

static void describe_run(const opt_cli *s, char *buf, size_t cap)
{
    sweep_describe_run(&s->so, "vehicle.speed", buf, cap);
}

static void write_text(FILE *f, const opt_cli *s, const modal_optimize_result *res,
                       const modal_sweep_result *r, int interrupted)
{
    char run[256], cons[1024];
    describe_run(s, run, sizeof run);
    sweep_constraints_text(&s->ch, cons, sizeof cons);
    fprintf(f, "modal optimize: %s, %zu key%s\n%s\n%s %s%s%s\n", modal_params_source(s->c->params),
            s->nkeys, s->nkeys == 1 ? "" : "s", run, s->ch.maximize ? "maximize" : "minimize",
            modal_sweep_criterion_name(s->ch.crit), s->ch.ncons ? " subject to " : "", cons);
    fprintf(f, "search: %zu-level start grid over the bounds (%zu evaluations), then NLopt "
               "COBYLA on the unit box, relative tolerance %g\n",
            res->levels, res->grid_evals, s->oo.rtol);
    fprintf(f, "stop: %s", modal_optimize_stop_text(res->stop));
    if (res->nlopt_result)
        fprintf(f, " (NLopt %s)", res->nlopt_text);
    fprintf(f, "; %zu evaluations in all\n\n", res->evals);
    fprintf(f, "%s:\n", interrupted ? "best feasible point so far" : "optimum");
    for (size_t k = 0; k < s->nkeys; k++) {
        fprintf(f, "  %-24s %14.6g %-7s in [%g, %g]", s->key[k], res->x[k], key_unit(s->key[k]),
                s->lo[k], s->hi[k]);
        if (res->on_bound[k])
            fprintf(f, "  %s: the optimum may lie beyond it", bound_text(res->on_bound[k]));
        fputc('\n', f);
    }
    if (s->ch.ncons) {
        fputs("\nconstraints:\n", f);
        for (size_t k = 0; k < s->ch.ncons; k++) {
            char c[MODAL_CONSTRAINT_TEXT_MAX];
            double v = modal_sweep_criterion_value(r, s->ch.cons[k].crit);
            fprintf(f, "  %-36s %14.6g  %s\n",
                    modal_constraint_format(&s->ch.cons[k], c, sizeof c), v,
                    res->active[k] ? "active (at its bound)" : "inactive");
        }
    }
    fputs("\ncriteria:\n", f);
    for (size_t c = 0; c < s->ch.ncols; c++) {
        int id = s->ch.cols[c];
        double v = modal_sweep_criterion_value(r, id);
        fprintf(f, "  %-24s ", modal_sweep_criterion_name(id));
        if (isnan(v))
            fprintf(f, "%14s", "-");
        else
            fprintf(f, "%14.6g", v);
        if (id == s->ch.crit)
            fprintf(f, " %-6s (%s)\n", modal_sweep_criterion_unit(id),
                    s->ch.maximize ? "maximized" : "minimized");
        else
            fprintf(f, " %s\n", modal_sweep_criterion_unit(id));
    }
}

static void write_csv(FILE *f, const opt_cli *s, const modal_optimize_result *res,
                      const modal_sweep_result *r)
{
    sweep_csv_header(f, &s->ch, s->keyp, s->nkeys);
    sweep_csv_row(f, &s->ch, res->x, s->nkeys, r, res->feasible, -1);
}

static json_t *json_keys(const opt_cli *s, const modal_optimize_result *res)
{
    json_t *a = json_array();
    int bad = !a;
    for (size_t k = 0; a && k < s->nkeys; k++) {
        json_t *o = json_object();
        int b = !o;
        b |= cli_json_set_str(o, "key", s->key[k]);
        b |= cli_json_set_num(o, "value", res->x[k], NULL);
        b |= cli_json_set_str(o, "unit", key_unit(s->key[k]));
        b |= cli_json_set_num(o, "lower", s->lo[k], NULL);
        b |= cli_json_set_num(o, "upper", s->hi[k], NULL);
        b |= cli_json_set_str(o, "on_bound", res->on_bound[k] ? (res->on_bound[k] < 0 ? "lower"
                                                                                    : "upper")
                                                              : NULL);
        if (!res->on_bound[k])
            b |= cli_json_set_str(o, "on_bound_null_reason", "inside the bounds");
        bad |= json_array_append_new(a, cli_json_done(o, b));
    }
    return cli_json_done(a, bad);
}

static json_t *json_constraints(const opt_cli *s, const modal_optimize_result *res,
                                const modal_sweep_result *r)
{
    json_t *a = json_array();
    int bad = !a;
    for (size_t k = 0; a && k < s->ch.ncons; k++) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        json_t *o = json_object();
        int b = !o;
        b |= cli_json_set_str(o, "constraint", modal_constraint_format(&s->ch.cons[k], c, sizeof c));
        b |= cli_json_set_num(o, "value", modal_sweep_criterion_value(r, s->ch.cons[k].crit),
                              "no value at the optimum");
        b |= cli_json_set_bool(o, "active", res->active[k]);
        bad |= json_array_append_new(a, cli_json_done(o, b));
    }
    return cli_json_done(a, bad);
}

static json_t *json_search(const opt_cli *s, const modal_optimize_result *res)
{
    json_t *o = json_object();
    int bad = !o;
    bad |= cli_json_set_str(o, "method", "NLopt COBYLA on the unit box");
    bad |= cli_json_set_int(o, "grid_levels", (long long)res->levels);
    bad |= cli_json_set_int(o, "grid_evaluations", (long long)res->grid_evals);
    bad |= cli_json_set_int(o, "evaluations", (long long)res->evals);
    bad |= cli_json_set_num(o, "tolerance", s->oo.rtol, NULL);
    bad |= cli_json_set_str(o, "stop", modal_optimize_stop_text(res->stop));
    bad |= cli_json_set_str(o, "nlopt_result", res->nlopt_result ? res->nlopt_text : NULL);
    return cli_json_done(o, bad);
}

static int write_json(FILE *f, const opt_cli *s, const modal_optimize_result *res,
                      const modal_sweep_result *r, int interrupted)
{
    char run[256];
    describe_run(s, run, sizeof run);
    json_t *doc = cli_json_doc("optimize"), *crit = json_object();
    int bad = !doc || !crit;
    bad |= sweep_json_units(doc, s->ch.cols, s->ch.ncols);
    bad |= sweep_json_criteria(crit, r, s->ch.cols, s->ch.ncols);
    bad |= cli_json_set_str(doc, "source", modal_params_source(s->c->params));
    bad |= cli_json_set_str(doc, "conditions", run);
    bad |= cli_json_set_str(doc, "criterion", modal_sweep_criterion_name(s->ch.crit));
    bad |= cli_json_set_str(doc, "goal", s->ch.maximize ? "maximize" : "minimize");
    bad |= cli_json_set_new(doc, "keys", json_keys(s, res));
    bad |= cli_json_set_bool(doc, "feasible", res->feasible);
    bad |= cli_json_set_new(doc, "constraints", json_constraints(s, res, r));
    bad |= cli_json_set_new(doc, "criteria", crit);
    bad |= cli_json_set_new(doc, "search", json_search(s, res));
    bad |= cli_json_set_bool(doc, "complete", !interrupted);
    return cli_json_emit(f, doc, bad);
}

/* ---- the command ---------------------------------------------------------------------- */

/* Every key at each of its bounds (the others at the base values) is a valid
 * design, before any work. */
static int check_bounds(opt_cli *s, modal_error *err)
{
    for (size_t k = 0; k < s->nkeys; k++) {
        modal_sweep_axis ax;
        double v[2] = {s->lo[k], s->hi[k]};
        int st = modal_sweep_axis_set(&ax, s->key[k], v, 2, err);
        if (st == MODAL_OK)
            st = modal_sweep_validate(s->c->params, &ax, 1, NULL, err);
        modal_sweep_axis_clear(&ax);
        if (st != MODAL_OK) {
            cli_error_prefix(err, "--vary bounds: ");
            return st;
        }
    }
    return MODAL_OK;
}

/* --history is an output too: never an input, never the -o file (the report
 * would replace the rows). */
static int check_history(const char *history, const char *output)
{
    char label[4200];
    snprintf(label, sizeof label, "--history '%s'", history);
    if (cli_output_guard(history, label) != 0)
        return 2;
    struct stat a, b;
    if (output && (strcmp(history, output) == 0 ||
                   (stat(history, &a) == 0 && stat(output, &b) == 0 && a.st_dev == b.st_dev &&
                    a.st_ino == b.st_ino)))
        return cli_usage_error("--history '%s' and -o '%s' are the same file: give two files",
                               history, output);
    return 0;
}

static int setup(opt_cli *s, cli_common *c)
{
    modal_error err;
    modal_error_clear(&err);
    s->c = c;
    if (s->nkeys == 0)
        return cli_usage_error("optimize: give at least one --vary KEY=START:STOP, e.g. "
                               "--vary seat.stiffness=8000:40000");
    cli_opts_sweep(&c->opts, &s->so);
    s->so.nthreads = 1;
    int st = sweep_choice_init(&s->ch, &c->opts, &err);
    s->so.ride_figures = s->ch.ride_figures;
    if (st == MODAL_OK)
        st = modal_sweep_opts_check(&s->so, &err);
    if (st == MODAL_OK)
        st = check_bounds(s, &err);
    if (st == MODAL_OK && sweep_choice_check_seats(&s->ch, c->params) != 0)
        return 2;
    if (st == MODAL_OK && s->history && check_history(s->history, c->opts.output) != 0)
        return 2;
    if (st == MODAL_OK && !(s->work = modal_params_clone(c->params)))
        st = modal_error_set(&err, MODAL_ENOMEM, "out of memory");
    if (st == MODAL_OK && !(s->ws = modal_sweep_ws_create(&s->so, &err)))
        st = err.status ? err.status : MODAL_ENOMEM;
    return st == MODAL_OK ? 0 : cli_fail(&err, st);
}

/* No feasible point: bad input (the constraints cannot be met within the
 * bounds), naming the least infeasible evaluation. */
static int no_feasible(const opt_cli *s, const modal_optimize_result *res)
{
    size_t worst = 0;
    for (size_t k = 1; k < s->ch.ncons; k++)
        if (res->g[k] > res->g[worst])
            worst = k;
    char c[MODAL_CONSTRAINT_TEXT_MAX], at[512];
    size_t n = 0;
    for (size_t k = 0; k < s->nkeys && n < sizeof at; k++)
        n += (size_t)snprintf(at + n, sizeof at - n, "%s%s=%.6g", k ? ", " : "", s->key[k],
                              res->x[k]);
    return cli_usage_error("optimize: no point within the bounds meets every constraint "
                           "(%zu evaluations); closest: %s misses %s by %.3g%%", res->evals, at,
                           modal_constraint_format(&s->ch.cons[worst], c, sizeof c),
                           100.0 * res->g[worst]);
}

static int write_result(opt_cli *s, const modal_optimize_result *res, int interrupted)
{
    modal_sweep_result r;
    modal_error err;
    modal_error_clear(&err);
    int st = evaluate_at(s, res->x, &r, &err); /* the same figures again, for the report */
    if (st != MODAL_OK)
        return cli_fail(&err, st);
    cli_output out;
    int rc = cli_output_open(&out, s->c->opts.output);
    if (rc != 0)
        return rc;
    if (s->c->opts.format == CLI_CSV) {
        write_csv(out.f, s, res, &r);
        for (size_t k = 0; k < s->nkeys; k++) /* the row has no room for it: say it here */
            if (res->on_bound[k])
                fprintf(stderr, "modal: optimize: %s = %.10g is %s: the optimum may lie "
                                "beyond it\n", s->key[k], res->x[k], bound_text(res->on_bound[k]));
    }
    else if (s->c->opts.format == CLI_JSON)
        rc = write_json(out.f, s, res, &r, interrupted);
    else
        write_text(out.f, s, res, &r, interrupted);
    if (rc != 0) {
        cli_output_abort(&out);
        return rc;
    }
    return cli_output_commit(&out);
}

static int run(opt_cli *s)
{
    cli_output hist = {0};
    int rc = s->history ? cli_output_open(&hist, s->history) : 0;
    if (rc != 0)
        return rc;
    s->hist = hist.f;
    if (s->hist)
        sweep_csv_header(s->hist, &s->ch, s->keyp, s->nkeys);
    s->oo.stop = cli_signal_flag(); /* deferred signals (cmd_optimize): the best so far */
    modal_optimize_problem p = {s->nkeys, s->lo, s->hi, s->ch.ncons, on_eval, s};
    modal_optimize_result res;
    modal_error err;
    modal_error_clear(&err);
    int st = modal_optimize_run(&p, &s->oo, &res, &err);
    if (st != MODAL_OK && st != MODAL_EINTERRUPTED) {
        if (s->hist)
            cli_output_abort(&hist);
        return cli_fail(&err, st);
    }
    rc = s->hist ? cli_output_commit(&hist) : 0;
    if (rc == 0 && res.evals > 0 && res.feasible)
        rc = write_result(s, &res, st == MODAL_EINTERRUPTED);
    else if (rc == 0 && st != MODAL_EINTERRUPTED)
        rc = no_feasible(s, &res);
    if (st == MODAL_EINTERRUPTED) {
        fprintf(stderr, "modal: optimize interrupted after %zu evaluations%s\n", res.evals,
                res.evals > 0 && res.feasible ? ": the best feasible point so far"
                                              : " before any feasible point");
        rc = rc ? rc : cli_signal_exit_code();
    }
    return rc;
}

int cmd_optimize(int argc, char **argv)
{
    cli_signals_defer(1); /* a signal stops the search: the best feasible point so far */
    cli_common c;
    cli_opts opts;
    opt_cli s;
    memset(&s, 0, sizeof s);
    modal_optimize_opts_default(&s.oo);
    /* the sweep's options but --threads: one search runs its evaluations in turn */
    cli_opts_init(&opts, (CLI_SWEEP_OPTS & ~CLI_TAKES(CLI_OPT_THREADS)) | CLI_CHOICE_OPTS);
    opts.weighting_none = 1;
    int rc = cli_parse(&c, argc, argv, cmd_optimize_usage, &opts, optimize_option, &s);
    if (rc == 0)
        rc = setup(&s, &c);
    if (rc == 0)
        rc = run(&s);
    modal_sweep_ws_destroy(s.ws);
    modal_params_destroy(s.work);
    cli_common_free(&c);
    return rc;
}

/* cmd_sweep.c - `modal sweep`: vary one or two parameters, evaluate modes and
 * comfort of every option on a worker pool, stream the rows in order. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_range.h"
#include "cli_signal.h"
#include "cmds.h"
#include "modal/iso2631.h"
#include "modal/sweep.h"
#include "sweep_choice.h"
#include "sweep_json.h"
#include "sweep_shard.h"

const char cmd_sweep_usage[] =
    "usage: modal sweep params.ini --vary KEY=RANGE [--vary KEY=RANGE]\n"
    "                   [--road A..H | --road-gd G [--road-w W]] [--speed V]\n"
    "                   [--road-case same|independent] [--weighting W] [--fmin F]\n"
    "                   [--fmax F] [--points N] [--with-step [--step-height H]\n"
    "                   [--step-duration T] [--dt H]] [--minimize CRIT | --maximize CRIT]\n"
    "                   [--subject-to 'CRIT<=V']... [--pareto C1,C2[,C3]] [--columns LIST]\n"
    "                   [--threads N] [--shard I/N] [--format text|csv|json] [-o FILE]\n"
    "                   [--set K=V]...\n"
    "       modal sweep --merge FILE... [-o OUT] [--minimize CRIT | --maximize CRIT]\n"
    "\n"
    "Evaluate every option of a parameter sweep: the lowest body-bounce, seat and head\n"
    "mode (undamped frequency), the ISO 2631-1 a_w at every seat and head on the road\n"
    "(as `modal comfort`), with --with-step the peak head acceleration of the\n"
    "paper's step run, and the ride figures (as `modal ride`) that a criterion, a\n"
    "constraint, a Pareto axis or --columns names.  Rows are written in option order\n"
    "as they finish.\n"
    "\n"
    "  --vary KEY=RANGE   any parameter (seat.stiffness, seat.2.damping, ...);\n"
    "                     RANGE is START:STOP:COUNT (linear, ends included),\n"
    "                     log:START:STOP:COUNT (geometric) or a list A,B,C.  Two\n"
    "                     --vary give a grid (the first is the outer loop).\n"
    "                     Every option is checked before any work starts.\n"
    "  --speed V          m/s for every option (default: each option's vehicle.speed)\n"
    "  --road, --road-gd, --road-w, --road-case, --weighting, --fmin, --fmax, --points\n"
    "                     as in `modal comfort` (default class C, Wk, 0.5-80 Hz)\n"
    "  --with-step        also the step run (0.3 m, 25 s at 1 ms by default)\n"
    "  --minimize CRIT    mark the best option (default: --minimize head_aw_max);\n"
    "                     CRIT is any result column: f_bounce_hz, f_seat_hz, f_head_hz,\n"
    "                     seatN_aw, headN_aw, seat_aw_max, head_aw_max, seat_aw_mean,\n"
    "                     head_aw_mean, head_acc_peak (needs --with-step), and the ride\n"
    "                     columns seatN_av, av_max (total value, m/s^2), seatN_pct,\n"
    "                     seat_pct_max (SEAT %), seatN_travel_rms, seat_travel_rms_max\n"
    "                     (m), wheelN_suspension_rms, suspension_rms_max (m),\n"
    "                     wheelN_tyre_load_ratio, tyre_load_ratio_max, seatN_sag,\n"
    "                     seat_sag_max, suspension_sag_max (static sag, m)\n"
    "  --maximize CRIT    the best is the highest (not with --minimize)\n"
    "  --subject-to 'CRIT<=V' | 'CRIT>=V'   a constraint, in the column's unit\n"
    "                     (repeatable): a feasible column (1/0); the best is the best\n"
    "                     feasible option; none feasible is said, with the closest\n"
    "                     option and the constraint it misses most\n"
    "  --pareto C1,C2[,C3]  a pareto column (1/0): the feasible options no other\n"
    "                     feasible option beats in every criterion (all minimized;\n"
    "                     max:CRIT to maximize one); duplicates are all on the front\n"
    "                     or all off it; the rows are written when every row is in\n"
    "  --columns LIST     more result columns (names, comma-separated, or all)\n"
    "  --threads N        worker threads (default: every core)\n"
    "  --shard I/N        evaluate only the I-th of N equal parts (1 <= I <= N); with\n"
    "                     --format csv the file starts and ends with a comment line\n"
    "                     that identifies the shard (a shard leaves pareto empty)\n"
    "  --merge FILE...    put shard CSVs together into the full sweep's CSV (see\n"
    "                     modal sweep --merge --help)\n"
    "\n"
    "CSV: the varied keys, then f_bounce_hz,f_seat_hz,f_head_hz,seat1_aw,...,seat4_aw,\n"
    "head1_aw,...,head4_aw,seat_aw_max,head_aw_max,seat_aw_mean,head_aw_mean\n"
    "(,head_acc_peak with --with-step), the ride columns asked (in the order above),\n"
    "feasible and pareto; frequencies in Hz, a_w in m/s^2, empty where there is\n"
    "nothing (an empty seat).  Constraints and Pareto marks compare the values as\n"
    "written (10 digits).  The best option goes to stderr for CSV, into the output\n"
    "for text and JSON; a best on the edge of the swept range is flagged (the\n"
    "optimum may lie outside).  A progress bar (percent, rate, time left) is shown\n"
    "on stderr when it is a terminal.  Ctrl-C (SIGINT), SIGTERM or SIGHUP stops after\n"
    "the running options and leaves a valid output of the finished rows (exit status\n"
    "130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).\n";

typedef struct sweep_cli {
    modal_sweep_axis axes[MODAL_SWEEP_MAXAXES];
    size_t naxes;
    modal_sweep_opts o;      /* from the shared options, after parsing */
    const char *shard;       /* --shard I/N as given, or NULL */
} sweep_cli;

/* ---- options ------------------------------------------------------------- */

/* --vary KEY=RANGE, up to MODAL_SWEEP_MAXAXES times; the rest is shared. */
static int sweep_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--vary"};
    sweep_cli *s = ctx;
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 1, &k, &v);
    if (rc <= 0)
        return rc;
    if (s->naxes == MODAL_SWEEP_MAXAXES) {
        cli_usage_error("--vary %s: at most %d --vary options", v, MODAL_SWEEP_MAXAXES);
        return -2;
    }
    modal_error err;
    modal_error_clear(&err);
    if (cli_axis_parse(v, &s->axes[s->naxes], &err) != MODAL_OK) {
        modal_sweep_axis_clear(&s->axes[s->naxes]);
        cli_fail(&err, err.status);
        return -2;
    }
    s->naxes++;
    return 1;
}

static void sweep_options(cli_opts *o)
{
    cli_opts_init(o, CLI_SWEEP_OPTS | CLI_TAKES(CLI_OPT_SHARD) | CLI_CHOICE_OPTS |
                         CLI_TAKES(CLI_OPT_PARETO));
    o->weighting_none = 1;
}

/* ---- the rows -------------------------------------------------------------- */

typedef struct writer {
    FILE *f;
    int format;
    const sweep_cli *s;
    sweep_choice ch;          /* criterion, constraints, Pareto axes, columns */
    size_t done, total;
    int progress;
    modal_sweep_result best;
    int have_best;
    sweep_tally tally;
    size_t rows;              /* rows written (JSON separators) */
    sweep_shard shard;        /* with --shard: what the CSV's comment lines say */
    sweep_front front;        /* with --pareto: the axes of every row */
    FILE *spool;              /* with --pareto (no shard): the rows until the marks are known */
    int spool_failed;
    size_t first;             /* the first option of this run */
    int write_failed;         /* errno of a row that could not be written: the sweep stops */
    size_t unresolved;        /* rows whose a_w are left empty (aw_unresolved) */
    size_t first_unresolved;  /* the first of them (option index) */
    int failed;               /* out of memory for a JSON row */
} writer;

static void csv_header(writer *w)
{
    const char *keys[MODAL_SWEEP_MAXAXES];
    for (size_t a = 0; a < w->s->naxes; a++)
        keys[a] = w->s->axes[a].key;
    sweep_csv_header(w->f, &w->ch, keys, w->s->naxes);
}

/* mark: the Pareto mark, -1 where it is not known (a shard: the merge marks). */
static void csv_row(writer *w, const modal_sweep_result *r, int feasible, int mark)
{
    sweep_csv_row(w->f, &w->ch, r->value, w->s->naxes, r, feasible, mark);
}

/* The text table shows the summary columns and the asked ride columns; CSV
 * and JSON have every one. */
static const char *const text_cols[] = {"f_bounce_hz", "f_seat_hz", "f_head_hz", "seat_aw_max",
                                        "head_aw_max", "head_acc_peak"};

static int text_ncols(const writer *w)
{
    return w->s->o.with_step ? 6 : 5;
}

static int key_width(const char *key)
{
    size_t n = strlen(key);
    return n > 12 ? (int)n : 12;
}

static int col_width(int id)
{
    size_t n = strlen(modal_sweep_criterion_name(id)) + 2;
    return n > 13 ? (int)n : 13;
}

static void text_row(writer *w, const modal_sweep_result *r, int feasible, int mark)
{
    for (size_t a = 0; a < w->s->naxes; a++)
        fprintf(w->f, "%*.6g  ", key_width(w->s->axes[a].key), r->value[a]);
    for (int c = 0; c < text_ncols(w); c++) {
        double v = modal_sweep_criterion_value(r, modal_sweep_criterion_lookup(text_cols[c]));
        if (isnan(v))
            fprintf(w->f, "%13s", "-");
        else
            fprintf(w->f, "%13.4f", v);
    }
    for (size_t c = 0; c < w->ch.ncols; c++) {
        int id = w->ch.cols[c];
        double v = modal_sweep_criterion_value(r, id);
        if (!modal_sweep_criterion_figures(id))
            continue;
        if (isnan(v))
            fprintf(w->f, "%*s", col_width(id), "-");
        else
            fprintf(w->f, "%*.4g", col_width(id), v);
    }
    if (w->ch.ncons)
        fprintf(w->f, "%10s", feasible ? "yes" : "no");
    if (w->ch.npareto)
        fprintf(w->f, "%8s", mark < 0 ? "-" : mark ? "yes" : "no");
    fputc('\n', w->f);
}

/* One row (or the best option) as an object; mark -1: no Pareto mark yet
 * (a shard: null). */
static json_t *json_values(const writer *w, const modal_sweep_result *r, int feasible, int mark)
{
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_int(j, "option", (long long)r->index + 1);
    for (size_t a = 0; a < w->s->naxes; a++)
        bad |= cli_json_set_num(j, w->s->axes[a].key, r->value[a], NULL);
    bad |= sweep_json_criteria(j, r, w->ch.cols, w->ch.ncols);
    if (w->ch.ncons)
        bad |= cli_json_set_bool(j, "feasible", feasible);
    if (w->ch.npareto)
        bad |= cli_json_set_new(j, "pareto", mark < 0 ? json_null() : json_boolean(mark));
    return cli_json_done(j, bad);
}

/* Write one row; a row the file cannot take stops the sweep (write_failed). */
static void emit_row(writer *w, const modal_sweep_result *r, int feasible, int mark)
{
    if (w->format == CLI_CSV) {
        csv_row(w, r, feasible, mark);
    } else if (w->format == CLI_JSON) {
        json_t *j = json_values(w, r, feasible, mark);
        w->failed |= !j || cli_json_stream_item(w->f, j, w->rows) != 0;
        json_decref(j);
    } else {
        text_row(w, r, feasible, mark);
    }
    if ((fflush(w->f) != 0 || ferror(w->f)) && !w->write_failed)
        w->write_failed = errno ? errno : EIO;
    w->rows++;
}

static void track_best(writer *w, const modal_sweep_result *r)
{
    double v = modal_sweep_criterion_value(r, w->ch.crit);
    double bv = modal_sweep_criterion_value(&w->best, w->ch.crit);
    if (!isnan(v) && (!w->have_best || (w->ch.maximize ? v > bv : v < bv))) {
        w->best = *r;
        w->have_best = 1;
    }
}

/* "key=value" of each varied key of r, as the CSV writes them. */
static void key_texts(const writer *w, const modal_sweep_result *r,
                      char (*keys)[SWEEP_KEYTEXT])
{
    for (size_t a = 0; a < w->s->naxes; a++)
        snprintf(keys[a], SWEEP_KEYTEXT, "%s=%.10g", w->s->axes[a].key, r->value[a]);
}

/* The row's marks: feasible (and the tally), the best among the feasible,
 * the Pareto axes kept for the end. */
static int mark_row(writer *w, const modal_sweep_result *r)
{
    double cv[CLI_MAX_CONSTRAINTS];
    char keys[MODAL_SWEEP_MAXAXES][SWEEP_KEYTEXT];
    sweep_constraint_values(&w->ch, r, cv);
    key_texts(w, r, keys);
    int feasible = sweep_tally_row(&w->tally, &w->ch, r->index, cv,
                                   (const char (*)[SWEEP_KEYTEXT])keys, w->s->naxes);
    if (feasible)
        track_best(w, r);
    if (w->ch.npareto) {
        double pv[CLI_MAX_PARETO];
        for (size_t k = 0; k < w->ch.npareto; k++)
            pv[k] = modal_sweep_criterion_value(r, w->ch.pareto[k]);
        if (sweep_front_add(&w->front, &w->ch, pv, feasible) != MODAL_OK)
            w->spool_failed = 1;
    }
    return feasible;
}

static int on_row(void *ctx, const modal_sweep_result *r)
{
    writer *w = ctx;
    int feasible = mark_row(w, r);
    if (w->spool) {
        if (fwrite(r, sizeof *r, 1, w->spool) != 1)
            w->spool_failed = 1;
    } else {
        emit_row(w, r, feasible, -1);
    }
    if (r->aw_unresolved && w->unresolved++ == 0)
        w->first_unresolved = r->index;
    if (w->progress)
        cli_progress("sweep", ++w->done, w->total);
    return cli_signal_caught() != 0 || w->spool_failed || w->write_failed;
}

/* With --pareto: the marks over every row, then the rows in order. */
static int flush_spool(writer *w)
{
    if (!w->spool)
        return 0;
    modal_error err;
    modal_error_clear(&err);
    int st = w->spool_failed ? MODAL_EIO : sweep_front_mark(&w->front, &w->ch, &err);
    if (st == MODAL_OK && fflush(w->spool) == 0 && fseek(w->spool, 0, SEEK_SET) == 0) {
        modal_sweep_result r;
        for (size_t i = 0; i < w->front.n; i++) {
            if (fread(&r, sizeof r, 1, w->spool) != 1) {
                st = MODAL_EIO;
                break;
            }
            emit_row(w, &r, w->front.cand[i], w->front.mark[i]);
        }
    } else if (st == MODAL_OK) {
        st = MODAL_EIO;
    }
    if (st == MODAL_EIO)
        modal_error_set(&err, MODAL_EIO, "cannot keep the rows in a temporary file until their "
                        "Pareto marks are known (TMPDIR full?)");
    return st == MODAL_OK ? 0 : cli_fail(&err, st);
}

/* ---- header and footer -------------------------------------------------------- */

static void describe_run(const sweep_cli *s, char *buf, size_t cap)
{
    sweep_describe_run(&s->o, "each option's vehicle.speed", buf, cap);
}

static void text_header(writer *w, const char *src, size_t first)
{
    char run[256];
    describe_run(w->s, run, sizeof run);
    fprintf(w->f, "modal sweep: %s, %zu option%s", src, w->total, w->total == 1 ? "" : "s");
    if (w->s->shard)
        fprintf(w->f, " (shard %s: options %zu-%zu)", w->s->shard, first + 1, first + w->total);
    fprintf(w->f, "\n%s\nmodes: lowest undamped frequency (Hz); a_w: m/s^2 (max over "
                  "seats/heads)%s\n",
            run, w->s->o.with_step ? "; head_acc_peak: m/s^2 in the step run" : "");
    if (w->ch.ride_figures)
        fputs("ride figures (modal ride, ISO 2631-1 Wk/We): av m/s^2, pct %, travel and sag "
              "m, tyre_load_ratio 1\n", w->f);
    if (w->ch.ncons) {
        char cons[1024];
        sweep_constraints_text(&w->ch, cons, sizeof cons);
        fprintf(w->f, "subject to %s (values as written, 10 digits)\n", cons);
    }
    if (w->ch.npareto) {
        char axes[256];
        sweep_pareto_text(&w->ch, axes, sizeof axes);
        fprintf(w->f, "pareto: the %soptions no other %soption beats in every one of %s\n",
                w->ch.ncons ? "feasible " : "", w->ch.ncons ? "feasible " : "", axes);
    }
    fputc('\n', w->f);
    for (size_t a = 0; a < w->s->naxes; a++)
        fprintf(w->f, "%*s  ", key_width(w->s->axes[a].key), w->s->axes[a].key);
    for (int c = 0; c < text_ncols(w); c++)
        fprintf(w->f, "%13s", text_cols[c]);
    for (size_t c = 0; c < w->ch.ncols; c++)
        if (modal_sweep_criterion_figures(w->ch.cols[c]))
            fprintf(w->f, "%*s", col_width(w->ch.cols[c]),
                    modal_sweep_criterion_name(w->ch.cols[c]));
    if (w->ch.ncons)
        fprintf(w->f, "%10s", "feasible");
    if (w->ch.npareto)
        fprintf(w->f, "%8s", "pareto");
    fputc('\n', w->f);
    char unit[64];
    for (size_t a = 0; a < w->s->naxes; a++) { /* the units under the names */
        snprintf(unit, sizeof unit, "(%s)", sweep_key_unit(w->s->axes[a].key));
        fprintf(w->f, "%*s  ", key_width(w->s->axes[a].key), unit);
    }
    for (int c = 0; c < text_ncols(w); c++) {
        snprintf(unit, sizeof unit, "(%s)",
                 modal_sweep_criterion_unit(modal_sweep_criterion_lookup(text_cols[c])));
        fprintf(w->f, "%13s", unit);
    }
    for (size_t c = 0; c < w->ch.ncols; c++)
        if (modal_sweep_criterion_figures(w->ch.cols[c])) {
            snprintf(unit, sizeof unit, "(%s)", modal_sweep_criterion_unit(w->ch.cols[c]));
            fprintf(w->f, "%*s", col_width(w->ch.cols[c]), unit);
        }
    fputc('\n', w->f);
}

/* The varied keys' units from the parameter schema; the columns'. */
static int json_units(json_t *doc, const writer *w)
{
    int bad = sweep_json_units(doc, w->ch.cols, w->ch.ncols);
    for (size_t a = 0; a < w->s->naxes; a++)
        bad |= cli_json_unit(doc, w->s->axes[a].key, sweep_key_unit(w->s->axes[a].key));
    return bad;
}

static int json_header(writer *w, const char *src, size_t first)
{
    char run[256];
    describe_run(w->s, run, sizeof run);
    json_t *doc = cli_json_doc("sweep"), *varied = json_array();
    int bad = !doc || !varied || json_units(doc, w);
    bad |= cli_json_set_str(doc, "source", src);
    bad |= cli_json_set_str(doc, "conditions", run);
    bad |= cli_json_set_num(doc, "gd0_m3", w->s->o.gd0, NULL);
    bad |= cli_json_set_num(doc, "waviness", w->s->o.waviness, NULL);
    bad |= cli_json_set_num(doc, "speed", w->s->o.speed > 0.0 ? w->s->o.speed : NAN,
                            "each option's vehicle.speed");
    for (size_t a = 0; a < w->s->naxes; a++)
        bad |= json_array_append_new(varied, cli_json_string(w->s->axes[a].key));
    bad |= cli_json_set_new(doc, "varied", varied);
    bad |= cli_json_set_int(doc, "first_option", (long long)first + 1);
    bad |= cli_json_set_int(doc, "options", (long long)w->total);
    bad = bad || cli_json_stream_begin(w->f, doc, "rows") != 0;
    json_decref(doc);
    return bad;
}

/* The best for the messages: its keys' values and where they lie in the
 * swept range. */
static void best_of(const writer *w, sweep_best *b)
{
    memset(b, 0, sizeof *b);
    b->have = w->have_best;
    b->option = w->best.index;
    b->value = modal_sweep_criterion_value(&w->best, w->ch.crit);
    b->nkeys = w->s->naxes;
    for (size_t a = 0; a < w->s->naxes; a++) {
        const modal_sweep_axis *ax = &w->s->axes[a];
        double lo = ax->values[0], hi = ax->values[0];
        for (size_t k = 1; k < ax->n; k++) {
            lo = fmin(lo, ax->values[k]);
            hi = fmax(hi, ax->values[k]);
        }
        b->key[a] = ax->key;
        snprintf(b->keytext[a], SWEEP_KEYTEXT, "%.10g", w->best.value[a]);
        b->edge[a] = sweep_edge(w->best.value[a], lo, hi);
    }
}

/* The choice in the JSON tail: constraints, the feasible count, the Pareto
 * axes, a best on the edge of the range, the closest option when none is
 * feasible. */
static int json_choice(json_t *tail, const writer *w, const sweep_best *b)
{
    int bad = 0;
    if (w->ch.ncons) {
        json_t *cons = json_array();
        bad |= !cons;
        for (size_t k = 0; cons && k < w->ch.ncons; k++) {
            char c[MODAL_CONSTRAINT_TEXT_MAX];
            bad |= json_array_append_new(
                cons, cli_json_string(modal_constraint_format(&w->ch.cons[k], c, sizeof c)));
        }
        bad |= cli_json_set_new(tail, "constraints", cons);
        bad |= cli_json_set_int(tail, "feasible_options", (long long)w->tally.feasible);
    }
    if (w->ch.npareto) {
        char axes[256];
        sweep_pareto_text(&w->ch, axes, sizeof axes);
        bad |= cli_json_set_str(tail, "pareto", axes);
    }
    json_t *edge = json_object();
    bad |= !edge;
    for (size_t a = 0; edge && b->have && a < b->nkeys; a++)
        if (b->edge[a])
            bad |= cli_json_set_str(edge, b->key[a], sweep_edge_name(b->edge[a]));
    bad |= cli_json_set_new(tail, "best_edge", edge);
    if (w->ch.ncons && w->tally.have_closest && !w->tally.feasible) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        json_t *cl = json_object();
        bad |= !cl;
        bad |= cli_json_set_int(cl, "option", (long long)w->tally.closest + 1);
        bad |= cli_json_set_str(cl, "misses", modal_constraint_format(
                                                  &w->ch.cons[w->tally.closest_cons], c, sizeof c));
        bad |= cli_json_set_num(cl, "value", w->tally.closest_value, NULL);
        bad |= cli_json_set_num(cl, "relative_violation", w->tally.closest_violation, NULL);
        bad |= cli_json_set_new(tail, "closest", cli_json_done(cl, 0));
    }
    return bad;
}

static int json_footer(writer *w, const sweep_best *b, int stopped)
{
    json_t *tail = json_object();
    int bad = !tail;
    int mark = w->front.mark && w->have_best ? w->front.mark[w->best.index - w->first] : -1;
    bad |= cli_json_set_str(tail, "criterion", modal_sweep_criterion_name(w->ch.crit));
    bad |= cli_json_set_str(tail, "goal", w->ch.maximize ? "maximize" : "minimize");
    bad |= cli_json_set_new(tail, "best",
                            w->have_best ? json_values(w, &w->best, 1, mark) : json_null());
    bad |= json_choice(tail, w, b);
    bad |= cli_json_set_bool(tail, "complete", !stopped);
    bad = bad || cli_json_stream_end(w->f, tail, w->rows) != 0;
    json_decref(tail);
    return bad;
}

static void footer(writer *w, int stopped)
{
    sweep_best b;
    best_of(w, &b);
    if (w->format == CLI_JSON) {
        w->failed |= json_footer(w, &b, stopped);
    } else if (w->format == CLI_TEXT) {
        fputc('\n', w->f);
        sweep_choice_report(w->f, stopped ? "(interrupted) " : "", &w->ch, &b, &w->tally);
    } else {
        if (w->s->shard) {
            sweep_shard_end end = {w->rows, stopped, w->have_best, w->best.index,
                                   modal_sweep_criterion_value(&w->best, w->ch.crit)};
            sweep_shard_write_end(w->f, &w->shard, &end);
        }
    }
    fflush(w->f);
}

/* The best line of a CSV run goes to stderr, once the rows are safe. */
static void best_stderr(const writer *w, int stopped)
{
    sweep_best b;
    if (stopped && w->rows == 0) /* stopped before any row: nothing to name */
        return;
    best_of(w, &b);
    /* interrupted: the best of the options written, as the text footer says */
    sweep_choice_report(stderr, stopped ? "modal: (interrupted) " : "modal: ", &w->ch, &b,
                        &w->tally);
}

/* ---- the command --------------------------------------------------------------- */

static int check_setup(sweep_cli *s, const cli_common *c, writer *w, size_t *first,
                       size_t *count)
{
    modal_error err;
    modal_error_clear(&err);
    if (s->naxes == 0)
        return cli_usage_error("sweep: give at least one --vary KEY=RANGE, "
                               "e.g. --vary seat.stiffness=8000:30000:23");
    cli_opts_sweep(&c->opts, &s->o);
    int st = sweep_choice_init(&w->ch, &c->opts, &err);
    s->o.ride_figures = w->ch.ride_figures;
    if (st == MODAL_OK)
        st = modal_sweep_opts_check(&s->o, &err);
    if (st != MODAL_OK)
        return cli_fail(&err, st);
    int rc = sweep_choice_check_seats(&w->ch, c->params);
    if (rc != 0)
        return rc;
    size_t total = modal_sweep_noptions(s->axes, s->naxes);
    *first = 0;
    *count = total;
    if (cli_opts_given(&c->opts, CLI_OPT_SHARD)) {
        s->shard = c->opts.text[CLI_OPT_SHARD];
        rc = sweep_shard_init(&w->shard, c->opts.shard_index, c->opts.shard_count,
                                  c->params, s->axes, s->naxes, &s->o, &w->ch);
        if (rc != 0)
            return rc;
        *first = w->shard.first;
        *count = w->shard.n;
    }
    return 0;
}

/* Progress only when stderr is a terminal and the rows don't go to it too. */
static int want_progress(const cli_common *c)
{
    if (!isatty(STDERR_FILENO))
        return 0;
    const char *out = c->opts.output;
    return out && strcmp(out, "-") != 0 ? 1 : !isatty(STDOUT_FILENO);
}

/* Write the rows of options [first, first + count); `checked` is the status
 * of the check of every option: MODAL_EINTERRUPTED (a SIGINT during the check)
 * leaves a valid file without rows. */
static int run_sweep(cli_common *c, sweep_cli *s, writer *w, size_t first, size_t count,
                     int checked)
{
    cli_output out;
    int rc = cli_output_open(&out, c->opts.output);
    if (rc != 0)
        return rc;
    const char *src = modal_params_source(c->params);
    w->f = out.f;
    w->total = count;
    w->first = first;
    w->progress = want_progress(c);
    if (w->ch.npareto && !s->shard && !(w->spool = tmpfile())) {
        cli_output_abort(&out);
        return cli_usage_error("cannot create a temporary file for the rows until their "
                               "Pareto marks are known: %s", strerror(errno));
    }
    if (w->format == CLI_CSV && s->shard)
        sweep_shard_write_head(w->f, &w->shard);
    if (w->format == CLI_CSV)
        csv_header(w);
    else if (w->format == CLI_JSON)
        w->failed |= json_header(w, src, first);
    else
        text_header(w, src, first);
    modal_error err;
    modal_error_clear(&err);
    int st = checked;
    if (st == MODAL_OK)
        st = modal_sweep_run(c->params, s->axes, s->naxes, first, count, &s->o, on_row, w,
                             cli_signal_flag(), &err);
    if (w->progress && w->done < w->total)
        fputc('\n', stderr);
    if (w->write_failed)
        return cli_output_failed(&out, w->write_failed);
    if (st != MODAL_OK && st != MODAL_EINTERRUPTED) {
        cli_output_abort(&out);
        return cli_fail(&err, st);
    }
    if ((rc = flush_spool(w)) != 0) {
        cli_output_abort(&out);
        return rc;
    }
    footer(w, st == MODAL_EINTERRUPTED);
    if (w->write_failed)
        return cli_output_failed(&out, w->write_failed);
    if (w->failed) { /* a JSON row or frame ran out of memory */
        cli_output_abort(&out);
        return cli_fail(NULL, MODAL_ENOMEM);
    }
    rc = cli_output_commit(&out);
    if (rc == 0 && w->format == CLI_CSV) /* only once the rows are safe */
        best_stderr(w, st == MODAL_EINTERRUPTED);
    if (rc == 0 && w->unresolved)
        fprintf(stderr, "modal: warning: %zu option%s (the first: option %zu): a_w cannot be "
                        "computed (a mode inside the band that the grid cannot resolve: "
                        "undamped, or too lightly damped for --points %zu; or stiffnesses too "
                        "far apart for double precision): %s a_w are left empty; `modal "
                        "comfort` with %s parameters says why\n",
                w->unresolved, w->unresolved == 1 ? "" : "s", w->first_unresolved + 1,
                s->o.comfort.points, w->unresolved == 1 ? "its" : "their",
                w->unresolved == 1 ? "its" : "their");
    if (rc == 0 && st == MODAL_EINTERRUPTED) {
        fprintf(stderr, "modal: sweep interrupted%s: %zu of %zu options written (%s)\n",
                checked == MODAL_OK ? "" : " while checking the options", w->rows, w->total,
                cli_signal_name(cli_signal_caught()));
        rc = cli_signal_exit_code();
    }
    return rc;
}

/* A signal stops the sweep from its start on (deferred, cli_signal.h): the
 * rows written so far, or with a signal before or during the (long) check
 * of the options a file without rows, make a valid output. */
static int check_and_run(cli_common *c, sweep_cli *s, writer *w, size_t first, size_t count)
{
    modal_error err;
    modal_error_clear(&err);
    int st = modal_sweep_validate(c->params, s->axes, s->naxes, cli_signal_flag(), &err);
    if (st == MODAL_OK || st == MODAL_EINTERRUPTED)
        return run_sweep(c, s, w, first, count, st);
    cli_error_prefix(&err, "--vary ");
    return cli_fail(&err, st);
}

int cmd_sweep(int argc, char **argv)
{
    if (sweep_merge_requested(argc, argv))
        return cmd_sweep_merge(argc, argv);
    cli_signals_defer(1);
    cli_common c;
    cli_opts opts;
    sweep_cli s;
    memset(&s, 0, sizeof s);
    writer w;
    memset(&w, 0, sizeof w);
    w.s = &s;
    size_t first = 0, count = 0;
    sweep_options(&opts);
    int rc = cli_parse(&c, argc, argv, cmd_sweep_usage, &opts, sweep_option, &s);
    if (rc == 0)
        rc = check_setup(&s, &c, &w, &first, &count);
    w.format = c.opts.format;
    if (rc == 0)
        rc = check_and_run(&c, &s, &w, first, count);
    for (size_t a = 0; a < s.naxes; a++)
        modal_sweep_axis_clear(&s.axes[a]);
    if (w.spool)
        fclose(w.spool);
    sweep_front_free(&w.front);
    cli_common_free(&c);
    return rc;
}

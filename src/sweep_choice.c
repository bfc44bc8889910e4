/* sweep_choice.c - the columns and the choice marks of sweep rows (contract
 * in sweep_choice.h). */
#include "sweep_choice.h"

#include "cli_error.h"
#include "cli_number.h"
#include "sweep_json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal/iso2631.h"

/* ---- columns ------------------------------------------------------------ */

/* A criterion the run must compute: head_acc_peak only with the step run. */
static int need(const cli_opts *o, int id, const char *what, uint64_t *named, modal_error *err)
{
    if (strcmp(modal_sweep_criterion_name(id), "head_acc_peak") == 0 && !o->with_step)
        return modal_error_set(err, MODAL_EINPUT, "%s head_acc_peak needs --with-step", what);
    *named |= UINT64_C(1) << id;
    return MODAL_OK;
}

int sweep_choice_init(sweep_choice *ch, const cli_opts *o, modal_error *err)
{
    memset(ch, 0, sizeof *ch);
    int st = cli_opts_criterion(o, &ch->crit, err);
    if (st != MODAL_OK)
        return st;
    ch->maximize = o->maximize;
    uint64_t named = o->columns;
    st = need(o, ch->crit, o->maximize ? "--maximize" : "--minimize", &named, err);
    ch->ncons = o->nconstraints;
    for (size_t k = 0; st == MODAL_OK && k < o->nconstraints; k++) {
        ch->cons[k] = o->constraints[k];
        st = need(o, ch->cons[k].crit, "--subject-to", &named, err);
    }
    ch->npareto = o->npareto;
    for (size_t k = 0; st == MODAL_OK && k < o->npareto; k++) {
        ch->pareto[k] = o->pareto[k];
        ch->pareto_max[k] = o->pareto_max[k];
        st = need(o, ch->pareto[k], "--pareto", &named, err);
    }
    if (st != MODAL_OK)
        return st;
    int nc = modal_sweep_ncriteria();
    for (int id = 0; id < nc; id++)
        if (named & (UINT64_C(1) << id))
            ch->ride_figures |= modal_sweep_criterion_figures(id);
    /* today's columns always; a ride column when named; --columns all adds
     * head_acc_peak only with the step run */
    modal_sweep_opts so;
    modal_sweep_opts_default(&so);
    so.with_step = o->with_step;
    so.ride_figures = ch->ride_figures;
    for (int id = 0; id < nc && ch->ncols < SWEEP_MAXCOLS; id++)
        if (modal_sweep_criterion_available(&so, id) &&
            (modal_sweep_criterion_figures(id) == 0 || (named & (UINT64_C(1) << id))))
            ch->cols[ch->ncols++] = id;
    return MODAL_OK;
}

/* ---- one row ----------------------------------------------------------------- */

void sweep_csv_header(FILE *f, const sweep_choice *ch, const char *const *keys, size_t nkeys)
{
    sweep_csv_units(f, keys, nkeys, ch->cols, ch->ncols); /* the '# units:' line (cli_units.h) */
    for (size_t a = 0; a < nkeys; a++)
        fprintf(f, "%s,", keys[a]);
    for (size_t c = 0; c < ch->ncols; c++)
        fprintf(f, "%s%s", c ? "," : "", modal_sweep_criterion_name(ch->cols[c]));
    fputs(ch->ncons ? ",feasible" : "", f);
    fputs(ch->npareto ? ",pareto\n" : "\n", f);
}

void sweep_csv_row(FILE *f, const sweep_choice *ch, const double *keyvals, size_t nkeys,
                   const modal_sweep_result *r, int feasible, int mark)
{
    for (size_t a = 0; a < nkeys; a++) {
        cli_put_g10(f, keyvals[a]);
        fputc(',', f);
    }
    for (size_t c = 0; c < ch->ncols; c++) {
        double v = modal_sweep_criterion_value(r, ch->cols[c]);
        fputs(c ? "," : "", f);
        if (!isnan(v))
            cli_put_g10(f, v);
    }
    if (ch->ncons)
        fprintf(f, ",%d", feasible);
    if (ch->npareto) {
        fputc(',', f);
        if (mark >= 0)
            fprintf(f, "%d", mark);
    }
    fputc('\n', f);
}

double sweep_round(double v)
{
    if (!isfinite(v))
        return v;
    char buf[CLI_G10_MAX];
    cli_g10(buf, v);
    return strtod(buf, NULL);
}

void sweep_constraint_values(const sweep_choice *ch, const modal_sweep_result *r, double *cv)
{
    for (size_t k = 0; k < ch->ncons; k++)
        cv[k] = sweep_round(modal_sweep_criterion_value(r, ch->cons[k].crit));
}

int sweep_feasible(const sweep_choice *ch, const double *cv)
{
    for (size_t k = 0; k < ch->ncons; k++)
        if (!modal_constraint_met(&ch->cons[k], cv[k]))
            return 0;
    return 1;
}

int sweep_tally_row(sweep_tally *t, const sweep_choice *ch, size_t option, const double *cv,
                    const char (*keys)[SWEEP_KEYTEXT], size_t nkeys)
{
    double worst = 0.0;
    size_t which = 0;
    for (size_t k = 0; k < ch->ncons; k++) {
        double v = modal_constraint_violation(&ch->cons[k], cv[k]);
        t->met[k] += v == 0.0;
        if (v > worst) {
            worst = v;
            which = k;
        }
    }
    t->rows++;
    if (worst == 0.0) {
        t->feasible++;
        return 1;
    }
    if (!t->have_closest || worst < t->closest_violation) {
        t->have_closest = 1;
        t->closest = option;
        t->closest_cons = which;
        t->closest_violation = worst;
        t->closest_value = cv[which];
        t->nkeys = nkeys < SWEEP_MAXKEYS ? nkeys : SWEEP_MAXKEYS;
        for (size_t a = 0; a < t->nkeys; a++)
            snprintf(t->closest_keys[a], SWEEP_KEYTEXT, "%s", keys[a]);
    }
    return 0;
}

/* ---- the front --------------------------------------------------------------- */

int sweep_front_add(sweep_front *f, const sweep_choice *ch, const double *v, int feasible)
{
    f->dim = ch->npareto;
    if (f->n == f->cap) {
        size_t cap = f->cap ? 2 * f->cap : 1024;
        double *p = realloc(f->pts, cap * f->dim * sizeof *p);
        if (p)
            f->pts = p;
        unsigned char *c = p ? realloc(f->cand, cap) : NULL;
        if (!c)
            return MODAL_ENOMEM;
        f->cand = c;
        f->cap = cap;
    }
    for (size_t j = 0; j < f->dim; j++)
        f->pts[f->n * f->dim + j] = sweep_round(v[j]);
    f->cand[f->n++] = (unsigned char)(feasible != 0);
    return MODAL_OK;
}

int sweep_front_mark(sweep_front *f, const sweep_choice *ch, modal_error *err)
{
    free(f->mark);
    f->mark = malloc(f->n ? f->n : 1);
    if (!f->mark)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory for the Pareto marks");
    return modal_pareto_mark(f->pts, f->n, ch->npareto, ch->pareto_max, f->cand, f->mark, err);
}

void sweep_front_free(sweep_front *f)
{
    free(f->pts);
    free(f->cand);
    free(f->mark);
    memset(f, 0, sizeof *f);
}

/* ---- messages ---------------------------------------------------------------- */

int sweep_edge(double v, double lo, double hi)
{
    if (!(lo < hi))
        return 0;
    return v <= lo ? -1 : v >= hi ? 1 : 0;
}

const char *sweep_edge_name(int edge)
{
    return edge < 0 ? "lowest" : edge > 0 ? "highest" : NULL;
}

void sweep_describe_run(const modal_sweep_opts *o, const char *own_speed, char *buf,
                        size_t cap)
{
    char road[96], speed[48];
    modal_sweep_road_describe(o, road, sizeof road);
    if (o->speed > 0.0)
        snprintf(speed, sizeof speed, "%g m/s", o->speed);
    else
        snprintf(speed, sizeof speed, "%s", own_speed);
    const modal_weighting_def *wd = modal_weighting_get(o->comfort.weighting);
    snprintf(buf, cap, "road: %s, %s; speed: %s; ISO 2631-1 %s, %g-%g Hz", road,
             o->comfort.road_case == 0 ? "same profile on both tracks" : "independent tracks",
             speed, wd ? wd->name : "unweighted", o->comfort.fmin, o->comfort.fmax);
}

void sweep_constraints_text(const sweep_choice *ch, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < ch->ncons && n < cap; k++) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        n += (size_t)snprintf(buf + n, cap - n, "%s%s", k ? ", " : "",
                              modal_constraint_format(&ch->cons[k], c, sizeof c));
    }
}

void sweep_pareto_text(const sweep_choice *ch, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < ch->npareto && n < cap; k++)
        n += (size_t)snprintf(buf + n, cap - n, "%s%s%s", k ? "," : "",
                              ch->pareto_max[k] ? "max:" : "",
                              modal_sweep_criterion_name(ch->pareto[k]));
}

static void edge_note(FILE *f, const sweep_best *b)
{
    int any = 0;
    for (size_t a = 0; a < b->nkeys; a++) {
        if (!b->edge[a])
            continue;
        fprintf(f, "%s%s at the %s value swept", any ? ", " : " (", b->key[a],
                sweep_edge_name(b->edge[a]));
        any = 1;
    }
    if (any)
        fputs(": the optimum may lie outside the range)", f);
}

static void no_feasible(FILE *f, const char *prefix, const sweep_choice *ch,
                        const sweep_tally *t)
{
    fprintf(f, "%sno feasible option: none of the %zu option%s meets every constraint (", prefix,
            t->rows, t->rows == 1 ? "" : "s");
    for (size_t k = 0; k < ch->ncons; k++) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        fprintf(f, "%s%s: met by %zu", k ? "; " : "",
                modal_constraint_format(&ch->cons[k], c, sizeof c), t->met[k]);
    }
    fputc(')', f);
    if (t->have_closest) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        const modal_constraint *k = &ch->cons[t->closest_cons];
        fprintf(f, "; closest: option %zu (", t->closest + 1);
        for (size_t a = 0; a < t->nkeys; a++)
            fprintf(f, "%s%s", a ? ", " : "", t->closest_keys[a]);
        fprintf(f, ") misses %s by %.3g%% (%s = %.6g)", modal_constraint_format(k, c, sizeof c),
                100.0 * t->closest_violation, modal_sweep_criterion_name(k->crit),
                t->closest_value);
    }
    fputc('\n', f);
}

static int empty_seat(const modal_params *p, int seat)
{
    char key[32];
    double v = 1.0;
    snprintf(key, sizeof key, "seat.%d.occupied", seat);
    return modal_params_get(p, key, &v, NULL) == MODAL_OK && v == 0.0;
}

static int refuse_empty(const char *opt, int id, int seat)
{
    return cli_usage_error("%s %s: seat %d is empty (seat.%d.occupied = false): no option "
                           "has a value of it", opt, modal_sweep_criterion_name(id), seat, seat);
}

int sweep_choice_check_seats(const sweep_choice *ch, const modal_params *p)
{
    int seat = modal_sweep_criterion_seat(ch->crit);
    if (seat && empty_seat(p, seat))
        return refuse_empty(ch->maximize ? "--maximize" : "--minimize", ch->crit, seat);
    for (size_t k = 0; k < ch->ncons; k++)
        if ((seat = modal_sweep_criterion_seat(ch->cons[k].crit)) != 0 && empty_seat(p, seat))
            return refuse_empty("--subject-to", ch->cons[k].crit, seat);
    for (size_t k = 0; k < ch->npareto; k++)
        if ((seat = modal_sweep_criterion_seat(ch->pareto[k])) != 0 && empty_seat(p, seat))
            return refuse_empty("--pareto", ch->pareto[k], seat);
    return 0;
}

void sweep_choice_report(FILE *f, const char *prefix, const sweep_choice *ch,
                         const sweep_best *b, const sweep_tally *t)
{
    const char *cname = modal_sweep_criterion_name(ch->crit);
    if (ch->ncons > 0 && t->feasible == 0) {
        no_feasible(f, prefix, ch, t);
        return;
    }
    if (!b->have) {
        fprintf(f, "%sbest: no %soption has a value of %s\n", prefix,
                ch->ncons ? "feasible " : "", cname);
        return;
    }
    fprintf(f, "%sbest%s (%s %s", prefix, ch->ncons ? " feasible" : "",
            ch->maximize ? "highest" : "lowest", cname);
    if (ch->ncons) {
        char cons[1024];
        sweep_constraints_text(ch, cons, sizeof cons);
        fprintf(f, "; %zu of %zu option%s meet%s %s", t->feasible, t->rows,
                t->rows == 1 ? "" : "s", t->feasible == 1 ? "s" : "", cons);
    }
    fprintf(f, "): option %zu:", b->option + 1);
    for (size_t a = 0; a < b->nkeys; a++)
        fprintf(f, " %s=%s", b->key[a], b->keytext[a]);
    fprintf(f, ", %s = %.6g", cname, b->value);
    edge_note(f, b);
    fputc('\n', f);
}

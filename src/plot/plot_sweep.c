/* plot_sweep.c - sweep.png: a_w (or the criterion) and mode frequencies
 * against the swept parameter, the infeasible part shaded and the best
 * feasible option marked; with two keys the filled map of the criterion with
 * the constraint boundary; with --pareto, sweep_pareto.png: the front of two
 * criteria (DIR/sweep.csv from `modal sweep`) (contract in plot_kinds.h). */
#include "plot_kinds.h"
#include "sweep_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_choice.h"

/* What the picture marks, found in the CSV. */
typedef struct marks {
    int nkeys;
    int crit;                      /* criterion column */
    const char *crit_name;
    int maximize;
    int feasible, pareto;          /* the mark columns, -1 if absent */
    size_t ncons;
    int cons[CLI_MAX_CONSTRAINTS]; /* constrained columns */
    const modal_constraint *con;   /* the constraints (the job's options) */
    size_t best;                   /* row of the best feasible option, nrow if none */
} marks;

/* The a_w columns (<location>_aw) and mode frequency columns (f_*) of a sweep. */
static void sweep_columns(const cli_csv *t, int nkeys, char *aw, char *freq, size_t size)
{
    size_t na = 0, nf = 0;
    aw[0] = freq[0] = '\0';
    for (size_t k = (size_t)nkeys; k < t->ncol; k++) {
        const char *h = t->head[k];
        size_t len = strlen(h);
        if (len > 3 && strcmp(h + len - 3, "_aw") == 0 && na < size)
            na += (size_t)snprintf(aw + na, size - na, "%s%s", na ? " " : "", h);
        else if (strncmp(h, "f_", 2) == 0 && nf < size)
            nf += (size_t)snprintf(freq + nf, size - nf, "%s%s", nf ? " " : "", h);
    }
}

/* The values of the second key of a two-key sweep in row order (the first
 * key is the outer loop: they repeat), and the count. */
static size_t inner_values(const cli_csv *t, char *buf, size_t size)
{
    size_t ny = 0, n = 0;
    buf[0] = '\0';
    while (ny < t->nrow && !strcmp(cli_csv_get(t, ny, 0), cli_csv_get(t, 0, 0))) {
        if (n < size)
            n += (size_t)snprintf(buf + n, size - n, "%s%s", ny ? " " : "",
                                  cli_csv_get(t, ny, 1));
        ny++;
    }
    return ny;
}

/* ---- the sweep to draw ------------------------------------------------------------ */

/* `modal sweep` with the job's keys, road, criterion, constraints and axes. */
static void sweep_args(const cli_plot_job *job, cli_argv *a)
{
    const cli_opts *o = &job->common.opts;
    plot_base_args(job, a, "sweep");
    int nkeys = job->nvary ? job->nvary : 1;
    for (int k = 0; k < nkeys; k++) {
        cli_argv_push(a, "--vary");
        cli_argv_push(a, job->nvary ? job->vary[k] : PLOT_DEFAULT_VARY);
    }
    cli_argv_push(a, "--road");
    cli_argv_push(a, job->road ? job->road : PLOT_DEFAULT_ROAD);
    if (o->criterion) {
        cli_argv_push(a, o->maximize ? "--maximize" : "--minimize");
        cli_argv_push(a, o->criterion);
    }
    for (size_t k = 0; k < o->nconstraints; k++) {
        char c[MODAL_CONSTRAINT_TEXT_MAX];
        cli_argv_push(a, "--subject-to");
        cli_argv_push(a, modal_constraint_format(&o->constraints[k], c, sizeof c));
    }
    if (o->npareto) {
        sweep_choice ch;
        memset(&ch, 0, sizeof ch);
        memcpy(ch.pareto, o->pareto, sizeof ch.pareto);
        memcpy(ch.pareto_max, o->pareto_max, sizeof ch.pareto_max);
        ch.npareto = o->npareto;
        char axes[256];
        sweep_pareto_text(&ch, axes, sizeof axes);
        cli_argv_push(a, "--pareto");
        cli_argv_push(a, axes);
    }
    cli_argv_push(a, "--format");
    cli_argv_push(a, "csv");
}

static int row_feasible(const cli_csv *t, const marks *m, size_t r)
{
    return m->feasible < 0 || cli_csv_num(t, r, m->feasible) == 1.0;
}

/* The columns the marks need and the best feasible row (the first of the
 * best values, as the sweep chooses it from its digits). */
static int find_marks(const cli_plot_job *job, const char *csv, const cli_csv *t, marks *m)
{
    const cli_opts *o = &job->common.opts;
    memset(m, 0, sizeof *m);
    m->nkeys = job->nvary ? job->nvary : 1;
    m->crit_name = o->criterion ? o->criterion : "head_aw_max";
    m->maximize = o->maximize;
    m->crit = cli_csv_col(t, m->crit_name);
    m->feasible = cli_csv_col(t, "feasible");
    m->pareto = cli_csv_col(t, "pareto");
    m->con = o->constraints;
    for (size_t k = 0; k < o->nconstraints; k++) {
        const char *name = modal_sweep_criterion_name(o->constraints[k].crit);
        if ((m->cons[m->ncons++] = cli_csv_col(t, name)) < 0)
            return cli_usage_error("'%s' has no column %s for --subject-to", csv, name);
    }
    if (m->crit < 0)
        return cli_usage_error("'%s' has no column %s: not a CSV of `modal sweep` with that "
                               "criterion", csv, m->crit_name);
    m->best = t->nrow;
    for (size_t r = 0; r < t->nrow; r++) {
        double v = cli_csv_num(t, r, m->crit), b = NAN;
        if (m->best < t->nrow)
            b = cli_csv_num(t, m->best, m->crit);
        if (!isnan(v) && row_feasible(t, m, r) &&
            (m->best == t->nrow || (m->maximize ? v > b : v < b)))
            m->best = r;
    }
    return 0;
}

/* The largest relative margin of a row's constraints (<= 0: feasible);
 * without the constraints, from the feasible column (-0.5 or 0.5). */
static double row_margin(const cli_csv *t, const marks *m, size_t r)
{
    if (m->ncons == 0)
        return row_feasible(t, m, r) ? -0.5 : 0.5;
    double w = -INFINITY;
    for (size_t k = 0; k < m->ncons; k++)
        w = fmax(w, modal_constraint_margin(&m->con[k], cli_csv_num(t, r, m->cons[k])));
    return w;
}

/* One key: the x ranges of the infeasible rows, "a b a b ...", each row
 * spanning half way to its neighbours. */
static void infeasible_spans(const cli_csv *t, const marks *m, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t r = 0; r < t->nrow; r++) {
        if (row_feasible(t, m, r))
            continue;
        double x = cli_csv_num(t, r, 0);
        double xp = r > 0 ? cli_csv_num(t, r - 1, 0) : NAN;
        double xn = r + 1 < t->nrow ? cli_csv_num(t, r + 1, 0) : NAN;
        double a = !isnan(xp) ? 0.5 * (x + xp) : !isnan(xn) ? x - 0.5 * (xn - x) : x;
        double b = !isnan(xn) ? 0.5 * (x + xn) : !isnan(xp) ? x + 0.5 * (x - xp) : x;
        if (n < size)
            n += (size_t)snprintf(buf + n, size - n, "%s%.10g %.10g", n ? " " : "", a, b);
    }
}

/* The cell of value i of the sorted distinct values v[0..n): half way to
 * its neighbours (the ends as far out as in). */
static void cell(const double *v, size_t n, size_t i, double *lo, double *hi)
{
    double left = i > 0 ? v[i] - v[i - 1] : n > 1 ? v[1] - v[0] : 1.0;
    double right = i + 1 < n ? v[i + 1] - v[i] : left;
    *lo = v[i] - 0.5 * (i > 0 ? left : right);
    *hi = v[i] + 0.5 * right;
}

/* Index of x in the sorted distinct values (they are few: a linear search). */
static size_t index_of(const double *v, size_t n, double x)
{
    size_t i = 0;
    while (i + 1 < n && v[i] != x)
        i++;
    return i;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The sorted distinct values of column c into v (t->nrow room); their count. */
static size_t distinct(const cli_csv *t, int c, double *v)
{
    size_t n = 0;
    for (size_t r = 0; r < t->nrow; r++)
        v[n++] = cli_csv_num(t, r, c);
    qsort(v, n, sizeof *v, cmp_double);
    size_t m = 0;
    for (size_t k = 0; k < n; k++)
        if (m == 0 || v[k] != v[m - 1])
            v[m++] = v[k];
    return m;
}

/* Two keys: "x y xlo xhi ylo yhi criterion margin" per option (whitespace,
 * no header: gnuplot's contour table reads the same way), each option's
 * cell half way to its neighbours, a blank line after each value of the
 * first key (the scans of the grid). */
static int write_map(const cli_plot_job *job, const cli_csv *t, const marks *m, char *path,
                     size_t size, int quiet)
{
    double *xs = malloc(2 * (t->nrow + 1) * sizeof *xs), *ys = xs ? xs + t->nrow + 1 : NULL;
    if (!xs)
        return cli_usage_error("out of memory");
    size_t nx = distinct(t, 0, xs), ny = distinct(t, 1, ys);
    plot_path(job, "sweep_map.dat", path, size);
    FILE *f = fopen(path, "w");
    if (!f) {
        free(xs);
        return cli_usage_error("cannot write '%s'", path);
    }
    for (size_t r = 0; r < t->nrow; r++) {
        double x = cli_csv_num(t, r, 0), y = cli_csv_num(t, r, 1), x0, x1, y0, y1;
        cell(xs, nx, index_of(xs, nx, x), &x0, &x1);
        cell(ys, ny, index_of(ys, ny, y), &y0, &y1);
        if (r > 0 && strcmp(cli_csv_get(t, r, 0), cli_csv_get(t, r - 1, 0)) != 0)
            fputc('\n', f);
        fprintf(f, "%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.6g\n", x, y, x0, x1, y0, y1,
                cli_csv_num(t, r, m->crit), row_margin(t, m, r));
    }
    free(xs);
    if (fclose(f) != 0)
        return cli_usage_error("cannot write '%s'", path);
    plot_wrote(path, quiet);
    return 0;
}

/* ---- sweep.png ------------------------------------------------------------------ */

static void set_best(cli_gpvars *v, const cli_csv *t, const marks *m)
{
    if (m->best >= t->nrow)
        return;
    cli_gpvars_num(v, "best_x", cli_csv_num(t, m->best, 0));
    if (m->nkeys == 2)
        cli_gpvars_num(v, "best_y", cli_csv_num(t, m->best, 1));
    cli_gpvars_num(v, "best_v", cli_csv_num(t, m->best, m->crit));
    cli_gpvars_str(v, "best_name", m->crit_name);
    /* on the edge of a swept key, as the sweep's own outputs flag it */
    int edge = 0;
    for (int k = 0; k < m->nkeys && k < 2; k++) {
        double x = cli_csv_num(t, m->best, k), lo = x, hi = x;
        for (size_t r = 0; r < t->nrow; r++) {
            double y = cli_csv_num(t, r, k);
            lo = y < lo ? y : lo;
            hi = y > hi ? y : hi;
        }
        edge |= lo < hi && (x == lo || x == hi);
    }
    if (edge)
        cli_gpvars_str(v, "best_edge", " (edge of the range: the optimum may lie beyond)");
}

/* The constrained columns and their bounds for the middle panel. */
static void set_constraints(cli_gpvars *v, const cli_csv *t, const marks *m)
{
    char cols[1024] = "", bounds[512] = "";
    size_t nc = 0, nb = 0;
    for (size_t k = 0; k < m->ncons; k++) {
        nc += (size_t)snprintf(cols + nc, sizeof cols - nc, "%s%s", k ? " " : "",
                               t->head[m->cons[k]]);
        nb += (size_t)snprintf(bounds + nb, sizeof bounds - nb, "%s%.10g", k ? " " : "",
                               m->con[k].bound);
    }
    if (m->ncons) {
        cli_gpvars_str(v, "conscols", cols);
        cli_gpvars_str(v, "consbounds", bounds);
    }
}

/* 1 if the values of column c in rows first, first + step, ... are a
 * geometric range (a log: sweep): positive, with one ratio (not 1). */
static int geometric(const cli_csv *t, int c, size_t first, size_t step, size_t n)
{
    if (n < 3)
        return 0;
    double r0 = cli_csv_num(t, first + step, c) / cli_csv_num(t, first, c);
    for (size_t i = 1; i < n; i++) {
        double a = cli_csv_num(t, first + (i - 1) * step, c), b = cli_csv_num(t, first + i * step, c);
        if (!(a > 0) || !(b > 0) || fabs(b / a - r0) > 1e-6 * r0)
            return 0;
    }
    return fabs(r0 - 1) > 0.01;
}

/* One-key sweeps: the a_w columns grouped by identical values (seats 1 and 4
 * of a symmetric car are drawn once), the representatives and their labels
 * ("quoted" words: "seats 1 and 4 (identical)"). */
static void aw_groups(const cli_csv *t, char *reps, size_t rsize, char *labels, size_t lsize)
{
    static const char *const suffix[] = {"_aw", NULL};
    static const char *const parts[2][3] = {{"seat", "seat", "seats"}, {"head", "head", "heads"}};
    char present[16];
    size_t nr = 0, nl = 0;
    reps[0] = labels[0] = '\0';
    for (int p = 0; p < 2; p++) {
        int group[MODAL_NSEATS + 1];
        char r[32], l[512];
        plot_present(t, parts[p][0], "_aw", present, sizeof present);
        plot_groups(t, present, parts[p][0], suffix, group);
        plot_group_lists(group, "1234", parts[p][1], parts[p][2], r, sizeof r, l, sizeof l);
        for (const char *c = r; *c; c++)
            if (*c != ' ' && nr < rsize)
                nr += (size_t)snprintf(reps + nr, rsize - nr, "%s%s%c_aw", nr ? " " : "",
                                       parts[p][0], *c);
        if (l[0] && nl < lsize)
            nl += (size_t)snprintf(labels + nl, lsize - nl, "%s%s", nl ? " " : "", l);
    }
}

static int draw_sweep(cli_plot_job *job, const char *csv, const cli_csv *t, const marks *m,
                      int quiet)
{
    char title[1024], aw[2048], freq[2048], yvalues[2048], shade[4096], map[4200];
    sweep_columns(t, m->nkeys, aw, freq, sizeof aw);
    if (!aw[0] || (size_t)m->nkeys >= t->ncol || t->nrow == 0)
        return cli_usage_error("'%s' has no <location>_aw columns: not a CSV of `modal sweep`",
                               csv);
    double top = 0; /* a round top for the a_w axis */
    for (size_t r = 0; r < t->nrow; r++)
        for (size_t k = (size_t)m->nkeys; k < t->ncol; k++) {
            double x = cli_csv_num(t, r, (int)k);
            if (strstr(t->head[k], "_aw") && x > top)
                top = x;
        }
    plot_title(job, "sweep", CLI_TITLE_ROAD | CLI_TITLE_SPEED, title, sizeof title);
    cli_gpvars v = { 0 };
    cli_gpvars_str(&v, "datafile", csv);
    cli_gpvars_str(&v, "titletext", title);
    cli_gpvars_str(&v, "xcol", t->head[0]);
    cli_gpvars_str(&v, "xunit", sweep_key_unit(t->head[0]));
    char scratch[8];
    size_t ny = m->nkeys == 2 ? inner_values(t, scratch, sizeof scratch) : 1;
    size_t nx = t->nrow / (ny ? ny : 1);
    cli_gpvars_num(&v, "xlog", geometric(t, 0, 0, ny, nx));
    if (m->nkeys == 2) {
        cli_gpvars_str(&v, "ycol", t->head[1]);
        cli_gpvars_str(&v, "yunit", sweep_key_unit(t->head[1]));
        cli_gpvars_num(&v, "ylog", geometric(t, 1, 0, 1, ny));
        inner_values(t, yvalues, sizeof yvalues);
        cli_gpvars_str(&v, "yvalues", yvalues);
        int rc = write_map(job, t, m, map, sizeof map, quiet);
        if (rc != 0) {
            cli_gpvars_free(&v);
            return rc;
        }
        cli_gpvars_str(&v, "mapfile", map);
        cli_gpvars_num(&v, "have_boundary", m->feasible >= 0);
    } else {
        infeasible_spans(t, m, shade, sizeof shade);
        if (shade[0])
            cli_gpvars_str(&v, "shade", shade);
    }
    if (m->nkeys == 1) { /* identical occupants once, with a legend that says so */
        char reps[2048], labels[4096];
        aw_groups(t, reps, sizeof reps, labels, sizeof labels);
        cli_gpvars_str(&v, "awcols", reps[0] ? reps : aw);
        if (reps[0])
            cli_gpvars_str(&v, "awlabels", labels);
    } else {
        cli_gpvars_str(&v, "awcols", aw);
    }
    cli_gpvars_str(&v, "fcols", freq);
    cli_gpvars_str(&v, "critcol", m->crit_name);
    cli_gpvars_str(&v, "critgoal", m->maximize ? "highest" : "lowest");
    set_constraints(&v, t, m);
    if (top > 0)
        cli_gpvars_num(&v, "ymax", 0.1 * ceil(11 * top));
    set_best(&v, t, m);
    return plot_draw(job, "sweep.gp", &v, "sweep.png", quiet);
}

/* ---- sweep_pareto.png ---------------------------------------------------------------- */

/* The front's points sorted by the first axis (to join them). */
typedef struct fpoint {
    double x, y;
} fpoint;

static int by_x(const void *a, const void *b)
{
    const fpoint *p = a, *q = b;
    if (p->x != q->x)
        return p->x < q->x ? -1 : 1;
    return (p->y > q->y) - (p->y < q->y);
}

static int write_front(const cli_plot_job *job, const cli_csv *t, const marks *m, int cx,
                       int cy, char *path, size_t size, int quiet)
{
    fpoint *pts = malloc((t->nrow + 1) * sizeof *pts);
    if (!pts)
        return cli_usage_error("out of memory");
    size_t n = 0;
    for (size_t r = 0; r < t->nrow; r++)
        if (cli_csv_num(t, r, m->pareto) == 1.0)
            pts[n++] = (fpoint){cli_csv_num(t, r, cx), cli_csv_num(t, r, cy)};
    qsort(pts, n, sizeof *pts, by_x);
    plot_path(job, "sweep_front.csv", path, size);
    FILE *f = fopen(path, "w");
    int rc = f ? 0 : cli_usage_error("cannot write '%s'", path);
    if (f) {
        fputs("x,y\n", f); /* the front of sweep.csv, by its first criterion */
        for (size_t k = 0; k < n; k++)
            fprintf(f, "%.10g,%.10g\n", pts[k].x, pts[k].y);
        if (fclose(f) != 0)
            rc = cli_usage_error("cannot write '%s'", path);
        else
            plot_wrote(path, quiet);
    }
    free(pts);
    return rc;
}

static int draw_pareto(cli_plot_job *job, const char *csv, const cli_csv *t, const marks *m,
                       int quiet)
{
    const cli_opts *o = &job->common.opts;
    const char *xn = modal_sweep_criterion_name(o->pareto[0]);
    const char *yn = modal_sweep_criterion_name(o->pareto[1]);
    int cx = cli_csv_col(t, xn), cy = cli_csv_col(t, yn);
    if (cx < 0 || cy < 0 || m->pareto < 0)
        return cli_usage_error("'%s' has no columns %s, %s and pareto: not a CSV of `modal "
                               "sweep --pareto`", csv, xn, yn);
    char front[4200], title[1024];
    int rc = write_front(job, t, m, cx, cy, front, sizeof front, quiet);
    if (rc != 0)
        return rc;
    plot_title(job, "Pareto front", CLI_TITLE_ROAD | CLI_TITLE_SPEED, title, sizeof title);
    cli_gpvars v = { 0 };
    cli_gpvars_str(&v, "datafile", csv);
    cli_gpvars_str(&v, "frontfile", front);
    cli_gpvars_str(&v, "titletext", title);
    cli_gpvars_str(&v, "xcol", xn);
    cli_gpvars_str(&v, "ycol", yn);
    cli_gpvars_str(&v, "xunit", modal_sweep_criterion_unit(o->pareto[0]));
    cli_gpvars_str(&v, "yunit", modal_sweep_criterion_unit(o->pareto[1]));
    cli_gpvars_num(&v, "xmaxim", o->pareto_max[0]);
    cli_gpvars_num(&v, "ymaxim", o->pareto_max[1]);
    cli_gpvars_num(&v, "have_feasible", m->feasible >= 0);
    if (m->best < t->nrow) {
        cli_gpvars_num(&v, "best_px", cli_csv_num(t, m->best, cx));
        cli_gpvars_num(&v, "best_py", cli_csv_num(t, m->best, cy));
        cli_gpvars_str(&v, "best_name", m->crit_name);
    }
    return plot_draw(job, "sweep_pareto.gp", &v, "sweep_pareto.png", quiet);
}

int plot_sweep(cli_plot_job *job, int quiet)
{
    char csv[4200];
    cli_argv a = { 0 };
    sweep_args(job, &a);
    int rc = plot_data_csv(job, &a, "sweep.csv", csv, sizeof csv, quiet);
    if (rc != 0)
        return rc;
    cli_csv t;
    if ((rc = cli_csv_read(csv, &t)) != 0)
        return rc;
    marks m;
    rc = find_marks(job, csv, &t, &m);
    if (rc == 0)
        rc = draw_sweep(job, csv, &t, &m, quiet);
    if (rc == 0 && job->common.opts.npareto)
        rc = draw_pareto(job, csv, &t, &m, quiet);
    cli_csv_free(&t);
    return rc;
}

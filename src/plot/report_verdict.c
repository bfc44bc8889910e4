/* report_verdict.c - the figures that decide, against targets (contract in
 * report_verdict.h). */
#include "report_verdict.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "plot_csv.h"

const report_target_def report_targets[REPORT_NTARGETS] = {
    [REPORT_T_SEAT_AW] = {"seat_aw", "seat a_w", "m/s^2", "seat", 0.5,
                          "the lower bound of \"fairly uncomfortable\" in ISO 2631-1 Annex C "
                          "(its bands overlap: \"a little uncomfortable\" runs 0.315-0.63): "
                          "below it a seat is at worst a little uncomfortable"},
    [REPORT_T_HEAD_AW] = {"head_aw", "head a_w", "m/s^2", "seat", 0.63,
                          "the upper bound of \"a little uncomfortable\": Annex C labels the "
                          "seat, and the occupant's own body makes the head move more than "
                          "the seat, so the head is held to the band's upper end"},
    [REPORT_T_AV_TOTAL] = {"av_total", "total value a_v", "m/s^2", "seat", 0.8,
                           "the lower bound of \"uncomfortable\" in Annex C, which the "
                           "standard states for the vibration total value (8.2)"},
    [REPORT_T_SEAT_PCT] = {"seat_pct", "SEAT %", "%", "seat", 100,
                           "above 100 % the seat amplifies the vibration of the floor "
                           "(ISO 10326-1) instead of isolating it"},
    [REPORT_T_SEAT_TRAVEL] = {"seat_travel", "seat travel r.m.s.", "m", "seat", 0.02,
                              "three times it (60 mm) stays within the stroke of a typical "
                              "suspension seat (about +-75 mm)"},
    [REPORT_T_TYRE_LOAD] = {"tyre_load_ratio", "tyre-load ratio", "1", "wheel", 1.0 / 3.0,
                            "r.m.s. dynamic over static tyre load: at 1/3 the load's "
                            "three-sigma swing reaches the static load, so a Gaussian load "
                            "lifts the tyre off the road 0.13 % of the time (at 1, 16 %)"},
};

void report_targets_init(report_targets_set *t)
{
    for (int k = 0; k < REPORT_NTARGETS; k++) {
        t->value[k] = report_targets[k].def;
        t->given[k] = 0;
    }
}

void report_target_names(char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int k = 0; k < REPORT_NTARGETS && n < size; k++)
        n += (size_t)snprintf(buf + n, size - n, "%s%s", k ? ", " : "", report_targets[k].name);
}

int report_targets_assign(report_targets_set *t, const char *arg)
{
    char names[256];
    report_target_names(names, sizeof names);
    const char *eq = strchr(arg, '=');
    if (!eq)
        return cli_usage_error("--target '%s': expected NAME=VALUE, NAME one of %s", arg, names);
    size_t len = (size_t)(eq - arg);
    int k = 0;
    while (k < REPORT_NTARGETS &&
           !(strlen(report_targets[k].name) == len && !strncmp(report_targets[k].name, arg, len)))
        k++;
    if (k == REPORT_NTARGETS)
        return cli_usage_error("--target '%s': unknown target '%.*s' (expected one of %s)", arg,
                               (int)len, arg, names);
    char *end = NULL;
    errno = 0;
    double v = strtod(eq + 1, &end);
    if (eq[1] == '\0' || *end != '\0' || errno == ERANGE || !isfinite(v) || !(v > 0))
        return cli_usage_error("--target '%s': '%s' is not a positive number (%s is in %s; "
                               "targets: %s)",
                               arg, eq + 1, report_targets[k].name, report_targets[k].unit, names);
    t->value[k] = v;
    t->given[k] = 1;
    return 0;
}

/* ------------------------------------------------------------ figures */

static int location_index(const char *loc, const char *kind)
{
    size_t n = strlen(kind);
    if (strncmp(loc, kind, n) != 0 || loc[n] < '1' || loc[n] > '0' + MODAL_NSEATS ||
        loc[n + 1] != '\0')
        return 0;
    return loc[n] - '0';
}

static void read_comfort(const cli_csv *c, report_figures *f)
{
    int cl = cli_csv_col(c, "location"), ca = cli_csv_col(c, "aw_rms");
    int cc = cli_csv_col(c, "comfort");
    for (size_t r = 0; r < c->nrow; r++) {
        const char *loc = cli_csv_get(c, r, cl);
        int s = location_index(loc, "seat"), h = location_index(loc, "head");
        if (s) {
            f->value[REPORT_T_SEAT_AW][s] = cli_csv_num(c, r, ca);
            snprintf(f->label[s], sizeof f->label[s], "%s", cli_csv_get(c, r, cc));
        }
        if (h)
            f->value[REPORT_T_HEAD_AW][h] = cli_csv_num(c, r, ca);
    }
}

static void read_ride(const cli_csv *t, report_figures *f)
{
    static const struct {
        const char *quantity, *kind;
        int target;
    } map[] = {
        {"av_total", "seat", REPORT_T_AV_TOTAL},
        {"seat_pct", "seat", REPORT_T_SEAT_PCT},
        {"seat_travel_rms", "seat", REPORT_T_SEAT_TRAVEL},
        {"tyre_load_ratio", "wheel", REPORT_T_TYRE_LOAD},
    };
    int cq = cli_csv_col(t, "quantity"), cl = cli_csv_col(t, "location");
    int cv = cli_csv_col(t, "value");
    for (size_t r = 0; r < t->nrow; r++)
        for (size_t k = 0; k < sizeof map / sizeof map[0]; k++) {
            int i = location_index(cli_csv_get(t, r, cl), map[k].kind);
            if (i && !strcmp(cli_csv_get(t, r, cq), map[k].quantity))
                f->value[map[k].target][i] = cli_csv_num(t, r, cv);
        }
}

int report_figures_read(const char *comfort_csv, const char *ride_csv, report_figures *f)
{
    memset(f, 0, sizeof *f);
    for (int k = 0; k < REPORT_NTARGETS; k++)
        for (int i = 0; i <= MODAL_NSEATS; i++)
            f->value[k][i] = NAN;
    cli_csv c, t;
    int rc = cli_csv_read(comfort_csv, &c);
    if (rc != 0)
        return rc;
    if ((rc = cli_csv_read(ride_csv, &t)) == 0) {
        read_comfort(&c, f);
        read_ride(&t, f);
        cli_csv_free(&t);
        /* the verdict is for occupants: an empty seat (comfort.csv lists
         * the head of every occupant) still moves, but nobody feels it */
        for (int i = 1; i <= MODAL_NSEATS; i++)
            for (int k = 0; k < REPORT_NTARGETS && isnan(f->value[REPORT_T_HEAD_AW][i]); k++)
                if (strcmp(report_targets[k].wheel, "wheel") != 0)
                    f->value[k][i] = NAN;
    }
    cli_csv_free(&c);
    return rc;
}

/* ------------------------------------------------------------ verdict */

#define LE "\u2264" /* at most */

static void num(char *buf, size_t size, double x, const char *unit)
{
    if (isnan(x))
        snprintf(buf, size, "-");
    else if (!strcmp(unit, "%"))
        snprintf(buf, size, "%.3g %%", x);
    else if (!strcmp(unit, "1"))
        snprintf(buf, size, "%.3g", x);
    else
        snprintf(buf, size, "%.3g %s", x, unit);
}

static void change(char *buf, size_t size, double now, double base)
{
    if (isnan(now) || isnan(base) || base == 0)
        snprintf(buf, size, "-");
    else
        snprintf(buf, size, "%+.1f %%", 100 * (now - base) / base);
}

/* The figure of this design closest to failing (largest value/target). */
typedef struct worst_case {
    int k, i, nfail, nfig;
    double ratio;
} worst_case;

static worst_case find_worst(const report_targets_set *t, const report_figures *f)
{
    worst_case w = {-1, 0, 0, 0, -1};
    for (int k = 0; k < REPORT_NTARGETS; k++)
        for (int i = 1; i <= MODAL_NSEATS; i++) {
            double v = f->value[k][i];
            if (isnan(v))
                continue;
            w.nfig++;
            w.nfail += v > t->value[k];
            if (v / t->value[k] > w.ratio) {
                w.ratio = v / t->value[k];
                w.k = k;
                w.i = i;
            }
        }
    return w;
}

static void verdict_sentence(doc *d, const report_targets_set *t, const report_figures *f)
{
    worst_case w = find_worst(t, f);
    char text[1024], v[48], g[48];
    if (w.k < 0) {
        doc_para_class(d, "verdict", "Verdict: no figure to judge (no occupied seat).");
        return;
    }
    const report_target_def *def = &report_targets[w.k];
    num(v, sizeof v, f->value[w.k][w.i], def->unit);
    num(g, sizeof g, t->value[w.k], def->unit);
    size_t n;
    if (w.nfail)
        n = (size_t)snprintf(text, sizeof text,
                             "Verdict: %d of %d figures miss their targets.  The worst case is "
                             "the %s at %s %d: %s against at most %s (%.0f %% over)",
                             w.nfail, w.nfig, def->figure, def->wheel, w.i, v, g,
                             100 * (w.ratio - 1));
    else
        n = (size_t)snprintf(text, sizeof text,
                             "Verdict: all %d figures meet their targets.  The closest to its "
                             "target is the %s at %s %d: %s against at most %s (%.0f %% below)",
                             w.nfig, def->figure, def->wheel, w.i, v, g, 100 * (1 - w.ratio));
    if (w.k == REPORT_T_SEAT_AW && f->label[w.i][0] && n < sizeof text)
        n += (size_t)snprintf(text + n, sizeof text - n, "; ISO 2631-1 Annex C: %s",
                              f->label[w.i]);
    if (n < sizeof text)
        snprintf(text + n, sizeof text - n, ".");
    doc_para_class(d, "verdict", text);
}

/* With a baseline: the largest relative change, and whether it is better. */
static void change_sentence(doc *d, const report_targets_set *t, const report_figures *f,
                            const report_figures *b, const char *base_name)
{
    int bk = -1, bi = 0;
    double best = 0;
    for (int k = 0; k < REPORT_NTARGETS; k++)
        for (int i = 1; i <= MODAL_NSEATS; i++) {
            double x = f->value[k][i], y = b->value[k][i];
            if (isnan(x) || isnan(y) || y == 0)
                continue;
            if (bk < 0 || fabs(x - y) / y > best) {
                best = fabs(x - y) / y;
                bk = k;
                bi = i;
            }
        }
    char text[1024], c[32];
    if (bk < 0) {
        snprintf(text, sizeof text, "Against the baseline %s: no figure to compare.", base_name);
    } else {
        worst_case wb = find_worst(t, b);
        int better = 0, worse = 0;
        for (int k = 0; k < REPORT_NTARGETS; k++)
            for (int i = 1; i <= MODAL_NSEATS; i++) {
                better += f->value[k][i] < b->value[k][i];
                worse += f->value[k][i] > b->value[k][i];
            }
        change(c, sizeof c, f->value[bk][bi], b->value[bk][bi]);
        snprintf(text, sizeof text,
                 "Against the baseline %s (which misses %d of its %d targets): %d figures "
                 "better, %d worse (lower is better for every figure); the largest change is "
                 "the %s at %s %d: %s (%s).",
                 base_name, wb.nfail, wb.nfig, better, worse, report_targets[bk].figure,
                 report_targets[bk].wheel, bi, c,
                 f->value[bk][bi] < b->value[bk][bi] ? "better" : "worse");
    }
    doc_para(d, text);
}

static const char *pass_fail(double v, double target)
{
    return isnan(v) ? "-" : v <= target ? "pass" : "fail";
}

void report_verdict_text(doc *d, const report_targets_set *t, const report_figures *f,
                         const report_figures *base, const char *base_name)
{
    verdict_sentence(d, t, f);
    if (base)
        change_sentence(d, t, f, base, base_name);
}

void report_verdict_table(doc *d, const report_targets_set *t, const report_figures *f,
                          const report_figures *base)
{
    static const char *const head1[] = {"figure", "at", "target", "value", "result",
                                        "ISO 2631-1 Annex C"};
    static const char *const head2[] = {"figure", "at", "target", "baseline", "this design",
                                        "change", "baseline result", "result"};
    const char *align = base ? "llrrrrvv" : "llrrvl";
    doc_table_head(d, base ? head2 : head1, align);
    for (int k = 0; k < REPORT_NTARGETS; k++) {
        const report_target_def *def = &report_targets[k];
        for (int i = 1; i <= MODAL_NSEATS; i++) {
            double v = f->value[k][i], b = base ? base->value[k][i] : NAN;
            if (isnan(v) && isnan(b))
                continue;
            char at[32], g[48], vs[48], bs[48], cs[32];
            snprintf(at, sizeof at, "%s %d", def->wheel, i);
            snprintf(g, sizeof g, LE " ");
            num(g + strlen(g), sizeof g - strlen(g), t->value[k], def->unit);
            num(vs, sizeof vs, v, def->unit);
            if (base) {
                num(bs, sizeof bs, b, def->unit);
                change(cs, sizeof cs, v, b);
                const char *cells[] = {def->figure, at, g, bs, vs, cs,
                                       pass_fail(b, t->value[k]), pass_fail(v, t->value[k])};
                doc_table_row(d, cells, align);
            } else {
                const char *cells[] = {def->figure, at, g, vs, pass_fail(v, t->value[k]),
                                       k == REPORT_T_SEAT_AW ? f->label[i] : ""};
                doc_table_row(d, cells, align);
            }
        }
    }
    doc_table_end(d);
}

void report_targets_explain(doc *d, const report_targets_set *t)
{
    doc_para(d, "Every target is an upper bound; --target NAME=VALUE sets one.");
    static const char *const head[] = {"NAME", "figure", "target", "source", "why this default"};
    doc_table_head(d, head, "llrll");
    for (int k = 0; k < REPORT_NTARGETS; k++) {
        char g[48];
        num(g, sizeof g, t->value[k], report_targets[k].unit);
        const char *cells[] = {report_targets[k].name, report_targets[k].figure, g,
                               t->given[k] ? "given" : "default", report_targets[k].why};
        doc_table_row(d, cells, "llrll");
    }
    doc_table_end(d);
}

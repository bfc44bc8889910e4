/* plot_step.c - step.png (position, velocity, acceleration of body, seats
 * and heads in a time-domain run, DIR/step.csv from `modal step` or `modal
 * run`) and road.png (the road input at each tyre, DIR/road.csv) (contract in
 * plot_kinds.h). */
#include "plot_kinds.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/road.h"

typedef struct road_time {
    double t;
    int jump; /* 1: write the left and the right limit */
} road_time;

static int by_time(const void *a, const void *b)
{
    double x = ((const road_time *)a)->t, y = ((const road_time *)b)->t;
    return (x > y) - (x < y);
}

static void road_row(FILE *f, const modal_model *m, const modal_road *road, double v,
                     const double *tau, double t, int left)
{
    fprintf(f, "%.9g", t);
    for (int r = 0; r < MODAL_NROAD; r++) {
        double s = v * (t - tau[r]), h, slope;
        if (left)
            h = modal_road_eval_left(road, m->road_side[r], s);
        else
            modal_road_eval(road, m->road_side[r], s, &h, &slope);
        fprintf(f, ",%.9g", h);
    }
    fputc('\n', f);
}

/* road.csv: the height each tyre sees, time_s,road1..road4 (m), from the
 * same road the run used: a uniform grid plus both limits at every
 * breakpoint of the road (modal_road_next_event), so steps stay sharp. */
static int write_road(const cli_plot_job *job, double duration, double *t_last,
                      double *delay, int quiet)
{
    enum { NGRID = 2000, MAXEV = 4000 };
    char path[4200];
    plot_path(job, "road.csv", path, sizeof path);
    modal_error err;
    modal_error_clear(&err);
    modal_road *road = NULL;
    road_time *times = NULL;
    cli_output o = { 0 };
    int rc = 0;
    modal_model *m = modal_model_create(job->common.params, &err);
    if (!m)
        return cli_fail(&err, err.status);
    double v = job->speed_value, length = v * duration + m->wheelbase, tau[MODAL_NROAD];
    if (modal_model_road_delays(m, v, tau, &err) != MODAL_OK) {
        rc = cli_fail(&err, err.status);
        goto cleanup;
    }
    road = job->run_road ? modal_road_parse(job->run_road, v, length, &err)
                         : modal_road_create_step(0.3, 0.0, v);
    times = malloc((NGRID + 1 + MAXEV) * sizeof *times);
    if (!road || !times) {
        rc = cli_fail(&err, err.status ? err.status : MODAL_ENOMEM);
        goto cleanup;
    }
    size_t n = 0;
    *t_last = -1;
    *delay = tau[1] > tau[0] ? tau[1] : tau[0];
    for (size_t k = 0; k <= NGRID; k++)
        times[n++] = (road_time){ duration * (double)k / NGRID, 0 };
    for (int r = 0; r < MODAL_NROAD; r++) {
        double s = -1.0, se; /* the road is level before 0: start just before it */
        while (n < NGRID + 1 + MAXEV && modal_road_next_event(road, m->road_side[r], s, &se)) {
            double te = se / v + tau[r];
            if (te > duration || se <= s)
                break;
            times[n++] = (road_time){ te, 1 };
            *t_last = te > *t_last ? te : *t_last;
            s = se;
        }
    }
    qsort(times, n, sizeof *times, by_time);
    if ((rc = cli_output_open(&o, path)) != 0)
        goto cleanup;
    cli_units u = {0};
    cli_units_add(&u, "s", "time_s");
    for (int r = 1; r <= MODAL_NROAD; r++)
        cli_units_add(&u, "m", "road%d", r);
    cli_units_write(o.f, &u);
    fprintf(o.f, "time_s,road1,road2,road3,road4\n");
    for (size_t k = 0; k < n; k++) {
        if (times[k].jump)
            road_row(o.f, m, road, v, tau, times[k].t, 1);
        road_row(o.f, m, road, v, tau, times[k].t, 0);
    }
    rc = cli_output_commit(&o);
    if (rc == 0)
        plot_wrote(path, quiet);
cleanup:
    free(times);
    modal_road_destroy(road);
    modal_model_destroy(m);
    return rc;
}

/* The time by which every position channel (x columns, but for a channel
 * that does not move) has settled: the last time |x - x_final| exceeds 2 %
 * of its peak |x| (the summary's rule), -1 if the run never settles (a
 * random road). */
static double settled_by(const cli_csv *t)
{
    int ct = cli_csv_col(t, "time_s");
    double last = 0.0;
    for (size_t c = 0; c < t->ncol; c++) {
        size_t len = strlen(t->head[c]);
        if (len < 3 || strcmp(t->head[c] + len - 2, "_x") != 0 || t->nrow == 0)
            continue;
        double fin = cli_csv_num(t, t->nrow - 1, (int)c), peak = 0.0;
        for (size_t r = 0; r < t->nrow; r++)
            peak = fmax(peak, fabs(cli_csv_num(t, r, (int)c)));
        if (!(peak > 0.0))
            continue;
        for (size_t r = t->nrow; r-- > 0;)
            if (fabs(cli_csv_num(t, r, (int)c) - fin) > 0.02 * peak) {
                last = fmax(last, cli_csv_num(t, r, ct));
                break;
            }
    }
    return last;
}

/* A round end of the time axis at or after t: a round number times a power
 * of ten (1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8). */
static double round_up(double t)
{
    double p = pow(10, floor(log10(t)));
    static const double steps[] = {1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10};
    for (size_t k = 0; k < sizeof steps / sizeof steps[0]; k++)
        if (steps[k] * p >= t * (1 - 1e-12))
            return steps[k] * p;
    return 10 * p;
}

/* Decimation for `modal report` (job->decimate): the pictures are drawn
 * from PLOT_STEP_BUCKETS time buckets per panel width (a panel of
 * step.png is about 370 pixels wide: a bucket is about a pixel), each
 * written as two rows holding every column's smallest and largest value in
 * the order they occur (5 digits, a tenth of a pixel), so peaks survive
 * and move by at most one bucket in time.
 * Buckets are zoom/N wide up to `zoom` (the axis of step.png) and
 * duration/N beyond it (step_full.png). */
#define PLOT_STEP_BUCKETS 300

static void bucket_rows(FILE *f, const cli_csv *t, int ct, size_t r0, size_t r1)
{
    for (int pass = 0; pass < 2; pass++) {
        fprintf(f, "%.9g", cli_csv_num(t, pass ? r1 - 1 : r0, ct));
        for (size_t c = 0; c < t->ncol; c++) {
            if ((int)c == ct)
                continue;
            size_t lo = r0, hi = r0;
            for (size_t r = r0; r < r1; r++) {
                double x = cli_csv_num(t, r, (int)c);
                if (x < cli_csv_num(t, lo, (int)c))
                    lo = r;
                if (x > cli_csv_num(t, hi, (int)c))
                    hi = r;
            }
            size_t first = lo < hi ? lo : hi, second = lo < hi ? hi : lo;
            fprintf(f, ",%.5g", cli_csv_num(t, pass ? second : first, (int)c));
        }
        fputc('\n', f);
        if (r1 - r0 == 1)
            break;
    }
}

/* Rewrite path (the CSV read into t, time in column ct) decimated; its
 * comment lines (units) are kept and a note says what was done. */
static int decimate_csv(const char *path, const cli_csv *t, int ct, double zoom,
                        double duration)
{
    char line[8192];
    cli_output o = {0};
    FILE *in = fopen(path, "r");
    if (!in)
        return cli_usage_error("cannot read '%s'", path);
    int rc = cli_output_open(&o, path);
    if (rc != 0) {
        fclose(in);
        return rc;
    }
    while (fgets(line, sizeof line, in) && line[0] == '#')
        fputs(line, o.f);
    fclose(in);
    fprintf(o.f, "# note: decimated for the pictures from %zu samples: per time bucket "
                 "(%d per picture width) the smallest and largest value of every column, "
                 "in the order they occur; the full run is what the command writes\n",
            t->nrow, PLOT_STEP_BUCKETS);
    for (size_t c = 0; c < t->ncol; c++)
        fprintf(o.f, "%s%s", c ? "," : "", t->head[c]);
    fputc('\n', o.f);
    double w1 = (zoom > 0 ? zoom : duration) / PLOT_STEP_BUCKETS;
    double w2 = duration / PLOT_STEP_BUCKETS;
    size_t r0 = 0;
    while (r0 < t->nrow) {
        double t0 = cli_csv_num(t, r0, ct);
        double w = zoom > 0 && t0 < zoom ? w1 : w2, end = t0 + w;
        if (zoom > 0 && t0 < zoom && end > zoom)
            end = zoom;
        size_t r1 = r0 + 1;
        while (r1 < t->nrow && cli_csv_num(t, r1, ct) < end)
            r1++;
        bucket_rows(o.f, t, ct, r0, r1);
        r0 = r1;
    }
    return cli_output_commit(&o);
}

/* Seats and heads grouped by identity of their x, v and a: the
 * representatives and their legend entries for step.gp. */
static void step_groups(cli_gpvars *v, const cli_csv *t, const char *present, const char *part,
                        const char *name, const char *names)
{
    static const char *const xva[] = {"_x", "_v", "_a", NULL};
    int group[MODAL_NSEATS + 1];
    char reps[32], labels[512], var[32];
    plot_groups(t, present, part, xva, group);
    plot_group_lists(group, "1234", name, names, reps, sizeof reps, labels, sizeof labels);
    snprintf(var, sizeof var, "%ss", part);
    cli_gpvars_str(v, var, reps);
    snprintf(var, sizeof var, "%s_labels", part);
    cli_gpvars_str(v, var, labels);
}

int plot_step(cli_plot_job *job, int quiet)
{
    char csv[4200], title[1024], seats[64], heads[64], what[512];
    cli_argv a = { 0 };
    if (job->run_road) {
        plot_base_args(job, &a, "run");
        cli_argv_push(&a, "--road");
        cli_argv_push(&a, job->run_road);
        snprintf(what, sizeof what, "run over %s", job->run_road);
    } else {
        plot_base_args(job, &a, "step");
        snprintf(what, sizeof what, "step run (0.3 m step)");
    }
    cli_argv_push(&a, "--quiet");
    if (job->duration) {
        cli_argv_push(&a, "--duration");
        cli_argv_push(&a, job->duration);
    }
    int rc = plot_data_csv(job, &a, "step.csv", csv, sizeof csv, quiet);
    if (rc != 0)
        return rc;
    cli_csv t;
    if ((rc = cli_csv_read(csv, &t)) != 0)
        return rc;
    plot_present(&t, "seat", "_x", seats, sizeof seats);
    plot_present(&t, "head", "_x", heads, sizeof heads);
    static const char *const cols[] = { "time_s", "body_bounce_x", "pitch_x", "roll_x", NULL };
    if ((rc = plot_need_columns(csv, &t, cols)) != 0)
        goto cleanup;
    double duration = t.nrow ? cli_csv_num(&t, t.nrow - 1, cli_csv_col(&t, "time_s")) : 0;
    plot_title(job, what, CLI_TITLE_SPEED, title, sizeof title);
    /* the time axis: --tmax, or where the motion happens (every channel
     * settled, and a margin), the whole run in step_full.png */
    double settle = job->run_road ? -1 : settled_by(&t), zoom = 0;
    if (!job->tmax && settle > 0 && duration > 0 && round_up(1.25 * settle + 0.5) < duration)
        zoom = round_up(1.25 * settle + 0.5);
    if (job->decimate && !job->data && duration > 0 &&
        (rc = decimate_csv(csv, &t, cli_csv_col(&t, "time_s"), job->tmax ? job->tmax_value : zoom,
                           duration)) != 0)
        goto cleanup;
    for (int full = 0; full <= (zoom > 0); full++) {
        cli_gpvars v = { 0 };
        cli_gpvars_str(&v, "datafile", csv);
        char t2[1100];
        snprintf(t2, sizeof t2, "%s%s", title,
                 zoom > 0 && !full ? "; until every channel has settled (the whole run: step_full.png)"
                                   : "");
        cli_gpvars_str(&v, "titletext", t2);
        step_groups(&v, &t, seats, "seat", "seat", "seats");
        step_groups(&v, &t, heads, "head", "head", "heads");
        plot_header_var(&v, &t);
        if (job->tmax)
            cli_gpvars_num(&v, "tmax", job->tmax_value);
        else if (zoom > 0 && !full)
            cli_gpvars_num(&v, "tmax", zoom);
        if ((rc = plot_draw(job, "step.gp", &v, full ? "step_full.png" : "step.png", quiet)) != 0)
            goto cleanup;
        job->step_full |= full;
    }
    if (job->data)
        goto cleanup;
    if (!(duration > 0)) {
        rc = cli_usage_error("'%s' has no time samples", csv);
        goto cleanup;
    }
    double t_last = -1, delay = 0;
    if ((rc = write_road(job, duration, &t_last, &delay, quiet)) != 0)
        goto cleanup;
    char road[4200];
    plot_path(job, "road.csv", road, sizeof road);
    snprintf(what, sizeof what, "road input at the tyres%s%s", job->run_road ? ": " : "",
             job->run_road ? job->run_road : " (0.3 m step)");
    plot_title(job, what, CLI_TITLE_SPEED, title, sizeof title);
    cli_gpvars r = { 0 };
    cli_gpvars_str(&r, "datafile", road);
    cli_gpvars_str(&r, "titletext", title);
    if (job->tmax)
        cli_gpvars_num(&r, "tmax", job->tmax_value);
    else if (t_last >= 0) /* a shaped road: show its features, not the whole run */
        cli_gpvars_num(&r, "tmax", fmin(duration, fmax(1.0, 2.0 * t_last + 0.5)));
    cli_gpvars_num(&r, "delay", delay);
    rc = plot_draw(job, "road.gp", &r, "road.png", quiet);
cleanup:
    cli_csv_free(&t);
    return rc;
}


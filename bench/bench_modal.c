/* bench_modal.c - times modal's standard workload in-process.
 *
 *   bench_modal [params.ini] [--repeat N] [--step-csv PATH] [--frf-csv PATH]
 *               [--json PATH] [--sweep N] [--no-sweep]
 *
 * The standard workload (the same as bench/scipy_modal.py):
 *   model    modal_model_create (elements, statics, M, C, K)
 *   modes    modal_modes_create: undamped (dsygvd) and damped (dgeev, V^-1)
 *   frf      modal_frf_modal at 2000 log-spaced frequencies 0.1-100 Hz for
 *            the 11 named outputs (rear delay exact, e^{-i w tau})
 *   comfort  modal_comfort_evaluate: a_w at every seat and head, ISO 8608
 *            class C at 20 m/s, Wk, 0.5-80 Hz
 *   ride     modal_ride_evaluate: every ride figure on the same road (26
 *            output rows on the comfort grid, the seats on the Wf grid);
 *            not in the SciPy side: its target is < 2x comfort
 *   step     the paper's run: 0.3 m step, 25 s at 1 ms, 11 channels x
 *            (x, v, a) written to CSV by modal_sim_csv, as `modal step` does
 *            (10 significant digits; SciPy's numpy.savetxt writes "%.9g")
 * Each part is run --repeat times (workspaces created inside the timed
 * region, as a command does) and the median is reported.  Then peak RSS
 * (getrusage), and the seat-stiffness sweep (modal_sweep_run, N options of
 * seat.stiffness 8000..30000 N/m; median of 3 runs) on one and on two worker
 * threads, checking that both give identical rows; the same sweep with a
 * ride column asked (seat_travel_rms_max, one more modal_ride_evaluate per
 * option); and the optimization of two keys (modal_optimize_run: seat
 * stiffness 8000..40000 N/m and damping 100..1500 N s/m, minimize
 * head_aw_max subject to seat_travel_rms_max <= 0.010 m, every evaluation a
 * sweep option; median of 5 runs).  Everything is printed as one JSON object.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bench_util.h"
#include "modal/choice.h"
#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso8608.h"
#include "modal/model.h"
#include "modal/optimize.h"
#include "modal/modes.h"
#include "modal/params.h"
#include "modal/ride.h"
#include "modal/road.h"
#include "modal/sim.h"
#include "modal/sweep.h"

void openblas_set_num_threads(int num_threads);

#define NFREQ 2000
#define NOUT_MAX 11
#define MAX_REPEAT 1000

static const char *const step_channels[] = {"body_bounce", "pitch", "roll", "seat1", "seat2",
                                            "seat3", "seat4", "head1", "head2", "head3",
                                            "head4"};
#define NSTEP_CH (sizeof step_channels / sizeof step_channels[0])

typedef struct bench {
    const char *param_path;
    int repeat;
    const char *step_csv, *frf_csv, *json;
    int sweep_n;
    modal_params *params;
    /* results of the last run of each part */
    modal_model *model;
    modal_modes *modes;
    size_t nout;
    int out_dof[NOUT_MAX];
    const char *out_name[NOUT_MAX];
    double freq[NFREQ];
    double complex H[NFREQ * NOUT_MAX];
    size_t nloc;
    int loc_dof[2 * MODAL_NSEATS];
    const char *loc_name[2 * MODAL_NSEATS];
    modal_comfort_result comfort[2 * MODAL_NSEATS];
    modal_ride_result ride;
    size_t nch;
    int ch_dof[NSTEP_CH];
    const char *ch_name[NSTEP_CH];
    modal_sim_channel_summary summary[NSTEP_CH];
    size_t nsamples;
    /* medians, seconds */
    double t_model, t_modes, t_frf, t_comfort, t_ride, t_step, t_step_nocsv;
    long rss_kb;
    double t_sweep1, t_sweep2, t_sweep_ride;
    int sweep_identical;
    double t_optimize;
    modal_optimize_result opt;
} bench;

static int fail(const char *what, const modal_error *err)
{
    fprintf(stderr, "bench_modal: %s: %s\n", what, err && err->msg[0] ? err->msg : "failed");
    return 1;
}

/* ---- the parts ----------------------------------------------------------- */

static int part_model(bench *b, modal_error *err)
{
    modal_model_destroy(b->model);
    b->model = modal_model_create(b->params, err);
    return b->model ? 0 : fail("model", err);
}

static int part_modes(bench *b, modal_error *err)
{
    modal_modes_destroy(b->modes);
    b->modes = modal_modes_create(b->model, err);
    return b->modes ? 0 : fail("modes", err);
}

static int part_frf(bench *b, modal_error *err)
{
    size_t nf = 0;
    modal_frf_ws *ws = modal_frf_ws_create(b->model->n, b->nout);
    int st = ws ? modal_frf_grid(MODAL_SPACING_LOG, 0.1, 100.0, NFREQ, b->freq, NFREQ, &nf, err)
                : MODAL_ENOMEM;
    modal_frf_spec spec = {b->out_dof, b->nout, MODAL_ROAD_SAME, MODAL_DISP, NULL, NULL};
    if (st == MODAL_OK)
        st = modal_frf_modal(b->model, b->modes, &spec, b->freq, nf, b->H, ws, err);
    modal_frf_ws_destroy(ws);
    return st == MODAL_OK ? 0 : fail("frf", err);
}

static int part_comfort(bench *b, modal_error *err)
{
    modal_comfort_opts o;
    modal_comfort_opts_default(&o);
    modal_comfort_ws *ws = modal_comfort_ws_create(b->model->n, b->nloc, &o);
    int st = ws ? modal_comfort_evaluate(b->model, b->modes, b->loc_dof, b->nloc,
                                         modal_iso8608_class_gd("C"), 2.0, 20.0, b->comfort,
                                         ws, err)
                : MODAL_ENOMEM;
    modal_comfort_ws_destroy(ws);
    return st == MODAL_OK ? 0 : fail("comfort", err);
}

/* Every ride figure on the comfort road, as `modal ride` computes them. */
static int part_ride(bench *b, modal_error *err)
{
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    modal_ride_ws *ws = modal_ride_ws_create(b->model->n, &o);
    int st = ws ? modal_ride_evaluate(b->model, b->modes, modal_iso8608_class_gd("C"), 2.0, 20.0,
                                      &b->ride, ws, err)
                : MODAL_ENOMEM;
    modal_ride_ws_destroy(ws);
    return st == MODAL_OK ? 0 : fail("ride", err);
}

/* The step run written as `modal step` writes it (modal_sim_csv). */
static int part_step(bench *b, modal_error *err)
{
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.speed = 20.0;
    FILE *f = fopen(b->step_csv, "w");
    if (!f) {
        fprintf(stderr, "bench_modal: cannot write %s\n", b->step_csv);
        return 1;
    }
    modal_sim_csv *csv = modal_sim_csv_create(f, b->ch_name, b->nch);
    modal_road *road = csv ? modal_road_create_step(0.3, 0.0, 20.0) : NULL;
    modal_sim *s = road ? modal_sim_create(b->model, &so, err) : NULL;
    int st = s ? modal_sim_set_outputs(s, b->ch_dof, b->nch, err) : MODAL_ENOMEM;
    if (st == MODAL_OK)
        st = modal_sim_run(s, road, modal_sim_csv_sample, csv, b->summary, 0, err);
    if (st == MODAL_OK)
        st = modal_sim_csv_finish(csv);
    if (st == MODAL_OK)
        b->nsamples = modal_sim_nsamples(s);
    modal_sim_destroy(s);
    modal_road_destroy(road);
    modal_sim_csv_destroy(csv);
    if (fclose(f) != 0 && st == MODAL_OK)
        st = MODAL_EIO;
    return st == MODAL_OK ? 0 : fail("step", err);
}

/* The step run alone, no output: how much of part_step is the CSV. */
static int part_step_nocsv(bench *b, modal_error *err)
{
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.speed = 20.0;
    modal_road *road = modal_road_create_step(0.3, 0.0, 20.0);
    modal_sim *s = road ? modal_sim_create(b->model, &so, err) : NULL;
    int st = s ? modal_sim_set_outputs(s, b->ch_dof, b->nch, err) : MODAL_ENOMEM;
    if (st == MODAL_OK)
        st = modal_sim_run(s, road, NULL, NULL, b->summary, 0, err);
    modal_sim_destroy(s);
    modal_road_destroy(road);
    return st == MODAL_OK ? 0 : fail("step", err);
}

typedef int (*part_fn)(bench *b, modal_error *err);

static int timed(bench *b, part_fn fn, double *median_s)
{
    double t[MAX_REPEAT];
    for (int r = 0; r < b->repeat; r++) {
        modal_error err;
        modal_error_clear(&err);
        /* `modal step -o` writes a new file (temporary + rename); truncating the
         * previous run's 13.7 MB inside the timed region would cost ~4 ms that
         * the command never pays */
        if (fn == part_step)
            remove(b->step_csv);
        double t0 = now();
        if (fn(b, &err) != 0)
            return 1;
        t[r] = now() - t0;
    }
    *median_s = median(t, b->repeat);
    return 0;
}

/* ---- the sweep -------------------------------------------------------------- */

typedef struct rows {
    modal_sweep_result *r;
    size_t n;
} rows;

static int keep_row(void *ctx, const modal_sweep_result *row)
{
    rows *rs = ctx;
    rs->r[rs->n++] = *row;
    return 0;
}

#define SWEEP_REPEAT 3

/* The sweep SWEEP_REPEAT times on `threads` workers: median seconds. */
static int sweep_timed(bench *b, const modal_sweep_axis *ax, int threads, unsigned ride,
                       rows *out, double *seconds)
{
    modal_sweep_opts o;
    modal_sweep_opts_default(&o);
    o.nthreads = threads;
    o.ride_figures = ride;
    double t[SWEEP_REPEAT];
    for (int r = 0; r < SWEEP_REPEAT; r++) {
        modal_error err;
        modal_error_clear(&err);
        out->n = 0;
        double t0 = now();
        int st = modal_sweep_run(b->params, ax, 1, 0, ax->n, &o, keep_row, out, NULL, &err);
        t[r] = now() - t0;
        if (st != MODAL_OK)
            return fail("sweep", &err);
    }
    *seconds = median(t, SWEEP_REPEAT);
    return 0;
}

/* Bitwise comparison of the figures (NaN-safe). */
static int rows_identical(const rows *a, const rows *b)
{
    if (a->n != b->n)
        return 0;
    for (size_t i = 0; i < a->n; i++)
        if (memcmp(&a->r[i], &b->r[i], sizeof a->r[i]) != 0)
            return 0;
    return 1;
}

static int part_sweep(bench *b)
{
    modal_sweep_axis ax;
    modal_error err;
    double *k = malloc((size_t)b->sweep_n * sizeof *k); /* seat.stiffness=8000:30000:n */
    if (!k)
        return 1;
    for (int i = 0; i < b->sweep_n; i++)
        k[i] = 8000.0 + (double)i / (double)(b->sweep_n - 1) * 22000.0;
    int st = modal_sweep_axis_set(&ax, "seat.stiffness", k, (size_t)b->sweep_n, &err);
    free(k);
    if (st != MODAL_OK)
        return fail("sweep", &err);
    rows r1 = {calloc(ax.n, sizeof *r1.r), 0}, r2 = {calloc(ax.n, sizeof *r2.r), 0};
    int rc = (r1.r && r2.r) ? 0 : 1;
    if (rc == 0)
        rc = sweep_timed(b, &ax, 1, 0, &r1, &b->t_sweep1);
    if (rc == 0)
        rc = sweep_timed(b, &ax, 2, 0, &r2, &b->t_sweep2);
    if (rc == 0)
        b->sweep_identical = rows_identical(&r1, &r2);
    if (rc == 0) /* what a constraint on the seat travel adds */
        rc = sweep_timed(b, &ax, 2, MODAL_RIDE_TRAVEL, &r2, &b->t_sweep_ride);
    free(r1.r);
    free(r2.r);
    modal_sweep_axis_clear(&ax);
    return rc;
}

/* ---- the optimization of two keys ------------------------------------------------ */

typedef struct study {
    modal_params *p;
    modal_sweep_opts o;
    modal_sweep_ws *ws;
    modal_constraint limit;
    modal_sweep_result r;
} study;

static int study_eval(void *ctx, const double *x, double *f, double *g, modal_error *err)
{
    study *s = ctx;
    int st = modal_params_set(s->p, "seat.stiffness", x[0], err);
    if (st == MODAL_OK)
        st = modal_params_set(s->p, "seat.damping", x[1], err);
    if (st == MODAL_OK)
        st = modal_sweep_evaluate(s->p, &s->o, s->ws, &s->r, err);
    *f = s->r.head_aw_max;
    g[0] = modal_constraint_margin(&s->limit, s->r.travel_rms_max);
    return st;
}

#define OPT_REPEAT 5

/* The seat study, workspace and parameters created inside the
 * timed region as `modal optimize` does. */
static int part_optimize(bench *b)
{
    static const double lo[] = {8000.0, 100.0}, hi[] = {40000.0, 1500.0};
    double t[OPT_REPEAT];
    modal_error err;
    modal_error_clear(&err);
    for (int k = 0; k < OPT_REPEAT; k++) {
        double t0 = now();
        study s;
        memset(&s, 0, sizeof s);
        modal_sweep_opts_default(&s.o);
        s.o.ride_figures = MODAL_RIDE_TRAVEL;
        s.p = modal_params_clone(b->params);
        s.ws = modal_sweep_ws_create(&s.o, &err);
        int st = s.p && s.ws ? modal_constraint_parse("seat_travel_rms_max<=0.010", &s.limit, &err)
                             : MODAL_ENOMEM;
        modal_optimize_problem pr = {2, lo, hi, 1, study_eval, &s};
        modal_optimize_opts oo;
        modal_optimize_opts_default(&oo);
        if (st == MODAL_OK)
            st = modal_optimize_run(&pr, &oo, &b->opt, &err);
        modal_sweep_ws_destroy(s.ws);
        modal_params_destroy(s.p);
        t[k] = now() - t0;
        if (st != MODAL_OK || !b->opt.feasible)
            return fail("optimize", &err);
    }
    b->t_optimize = median(t, OPT_REPEAT);
    return 0;
}

/* ---- set-up and report ---------------------------------------------------------- */

static int setup(bench *b)
{
    modal_error err;
    modal_error_clear(&err);
    b->params = modal_params_create();
    if (!b->params)
        return 1;
    if (b->param_path && modal_params_load_file(b->params, b->param_path, &err) != MODAL_OK)
        return fail(b->param_path, &err);
    if (part_model(b, &err) != 0)
        return 1;
    b->nout = modal_model_named_outputs(b->model, b->out_dof, b->out_name, NOUT_MAX);
    b->nloc = 0;
    for (size_t o = 0; o < b->nout; o++)
        if (strncmp(b->out_name[o], "seat", 4) == 0 || strncmp(b->out_name[o], "head", 4) == 0) {
            b->loc_dof[b->nloc] = b->out_dof[o];
            b->loc_name[b->nloc++] = b->out_name[o];
        }
    b->nch = 0;
    for (size_t c = 0; c < NSTEP_CH; c++) {
        int d = modal_model_output_index(b->model, step_channels[c]);
        if (d >= 0) {
            b->ch_dof[b->nch] = d;
            b->ch_name[b->nch++] = step_channels[c];
        }
    }
    return 0;
}

static void json_num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

static void report_frf(FILE *f, const bench *b)
{
    fprintf(f, " \"frf\": {\"points\": %d, \"fmin\": %.17g, \"fmax\": %.17g, \"outputs\": {",
            NFREQ, b->freq[0], b->freq[NFREQ - 1]);
    for (size_t o = 0; o < b->nout; o++) {
        size_t kp = 0;
        for (size_t k = 1; k < NFREQ; k++)
            if (cabs(b->H[k * b->nout + o]) > cabs(b->H[kp * b->nout + o]))
                kp = k;
        fprintf(f, "%s\n  \"%s\": {\"peak_hz\": %.17g, \"peak_mag\": %.17g}", o ? "," : "",
                b->out_name[o], b->freq[kp], cabs(b->H[kp * b->nout + o]));
    }
    fputs("}},\n", f);
}

static void report_step(FILE *f, const bench *b)
{
    fprintf(f, " \"step\": {\"samples\": %zu, \"channels\": {", b->nsamples);
    static const char kinds[] = "xva";
    for (size_t c = 0; c < b->nch; c++) {
        fprintf(f, "%s\n  \"%s\": {", c ? "," : "", b->ch_name[c]);
        for (int q = 0; q < 3; q++) {
            fprintf(f, "%s\"%c\": {\"final\": ", q ? ", " : "", kinds[q]);
            json_num(f, b->summary[c].final[q]);
            fputs(", \"peak_abs\": ", f);
            json_num(f, b->summary[c].peak[q]);
            fputs(", \"peak_time\": ", f);
            json_num(f, b->summary[c].peak_time[q]);
            fputc('}', f);
        }
        fputc('}', f);
    }
    fputs("}},\n", f);
}

static void report(FILE *f, const bench *b)
{
    const modal_modes *md = b->modes;
    fprintf(f, "{\n \"implementation\": \"modal (C11, LAPACKE/OpenBLAS)\",\n \"ndof\": %zu,\n",
            b->model->n);
    fputs(" \"modes_hz\": [", f);
    for (size_t k = 0; k < md->n; k++)
        fprintf(f, "%s%.17g", k ? ", " : "", md->f_hz[k]);
    fputs("],\n \"damped_eigenvalues\": [", f);
    for (size_t k = 0; k < md->ns; k++)
        fprintf(f, "%s[%.17g, %.17g]", k ? ", " : "", creal(md->lambda[k]), cimag(md->lambda[k]));
    fputs("],\n", f);
    report_frf(f, b);
    fputs(" \"comfort\": {\"road\": \"C\", \"speed\": 20.0, \"aw\": {", f);
    for (size_t l = 0; l < b->nloc; l++)
        fprintf(f, "%s\"%s\": %.17g", l ? ", " : "", b->loc_name[l], b->comfort[l].aw);
    fputs("}, \"rms\": {", f);
    for (size_t l = 0; l < b->nloc; l++)
        fprintf(f, "%s\"%s\": %.17g", l ? ", " : "", b->loc_name[l], b->comfort[l].rms);
    fputs("}},\n", f);
    report_step(f, b);
    fprintf(f, " \"seconds\": {\"model\": %.9g, \"modes\": %.9g, \"frf\": %.9g, "
               "\"comfort\": %.9g, \"step\": %.9g, \"total\": %.9g},\n",
            b->t_model, b->t_modes, b->t_frf, b->t_comfort, b->t_step,
            b->t_model + b->t_modes + b->t_frf + b->t_comfort + b->t_step);
    fprintf(f, " \"seconds_step_split\": {\"step_sim\": %.9g, \"step_csv\": %.9g},\n",
            b->t_step_nocsv, b->t_step - b->t_step_nocsv);
    fprintf(f, " \"ride\": {\"seconds\": %.9g, \"seat2_aw\": %.17g, \"seat2_pct\": %.17g, "
               "\"wheel1_tyre_load_ratio\": %.17g},\n", b->t_ride, b->ride.seat[1].aw_seat,
            b->ride.seat[1].seat_pct, b->ride.wheel[0].tyre_load_ratio);
    fprintf(f, " \"repeat\": %d,\n \"peak_rss_kb\": %ld", b->repeat, b->rss_kb);
    if (b->sweep_n > 0)
        fprintf(f, ",\n \"sweep\": {\"options\": %d, \"key\": \"seat.stiffness\", "
                   "\"seconds_1_thread\": %.9g, \"seconds_2_threads\": %.9g, "
                   "\"identical\": %s}",
                b->sweep_n, b->t_sweep1, b->t_sweep2, b->sweep_identical ? "true" : "false");
    if (b->sweep_n > 0)
        fprintf(f, ",\n \"sweep_ride\": {\"options\": %d, \"column\": \"seat_travel_rms_max\", "
                   "\"seconds_2_threads\": %.9g}", b->sweep_n, b->t_sweep_ride);
    fprintf(f, ",\n \"optimize\": {\"keys\": [\"seat.stiffness\", \"seat.damping\"], "
               "\"seconds\": %.9g, \"evaluations\": %zu, \"x\": [%.10g, %.10g], "
               "\"head_aw_max\": %.10g}", b->t_optimize, b->opt.evals, b->opt.x[0], b->opt.x[1],
            b->opt.f);
    fputs("\n}\n", f);
}

static int write_frf_csv(const bench *b)
{
    FILE *f = fopen(b->frf_csv, "w");
    if (!f)
        return 1;
    fputs("frequency_hz", f);
    for (size_t o = 0; o < b->nout; o++)
        fprintf(f, ",%s_re,%s_im", b->out_name[o], b->out_name[o]);
    fputc('\n', f);
    for (size_t k = 0; k < NFREQ; k++) {
        fprintf(f, "%.17g", b->freq[k]);
        for (size_t o = 0; o < b->nout; o++)
            fprintf(f, ",%.17g,%.17g", creal(b->H[k * b->nout + o]), cimag(b->H[k * b->nout + o]));
        fputc('\n', f);
    }
    return fclose(f) != 0;
}

/* ---- main ------------------------------------------------------------------------ */

static int parse_args(bench *b, int argc, char **argv)
{
    b->repeat = 15;
    b->sweep_n = 1000;
    b->step_csv = "/tmp/bench_modal_step.csv";
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--no-sweep") == 0)
            b->sweep_n = 0;
        else if (v && strcmp(a, "--repeat") == 0)
            b->repeat = atoi(argv[++i]);
        else if (v && strcmp(a, "--sweep") == 0)
            b->sweep_n = atoi(argv[++i]);
        else if (v && strcmp(a, "--step-csv") == 0)
            b->step_csv = argv[++i];
        else if (v && strcmp(a, "--frf-csv") == 0)
            b->frf_csv = argv[++i];
        else if (v && strcmp(a, "--json") == 0)
            b->json = argv[++i];
        else if (a[0] != '-' && !b->param_path)
            b->param_path = a;
        else {
            fprintf(stderr, "usage: bench_modal [params.ini] [--repeat N] [--step-csv PATH] "
                            "[--frf-csv PATH] [--json PATH] [--sweep N | --no-sweep]\n");
            return 2;
        }
    }
    if (b->repeat < 1 || b->repeat > MAX_REPEAT || b->sweep_n < 0 || b->sweep_n == 1) {
        fprintf(stderr, "bench_modal: --repeat 1..%d, --sweep 0 or >= 2\n", MAX_REPEAT);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static bench b; /* large: H */
    openblas_set_num_threads(1);
    int rc = parse_args(&b, argc, argv);
    if (rc == 0)
        rc = setup(&b);
    if (rc == 0)
        rc = timed(&b, part_model, &b.t_model);
    if (rc == 0)
        rc = timed(&b, part_modes, &b.t_modes);
    if (rc == 0)
        rc = timed(&b, part_frf, &b.t_frf);
    if (rc == 0)
        rc = timed(&b, part_comfort, &b.t_comfort);
    if (rc == 0)
        rc = timed(&b, part_ride, &b.t_ride);
    if (rc == 0)
        rc = timed(&b, part_step_nocsv, &b.t_step_nocsv);
    if (rc == 0)
        rc = timed(&b, part_step, &b.t_step);
    if (rc == 0) {
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        b.rss_kb = ru.ru_maxrss; /* the standard workload only: before the sweep */
    }
    if (rc == 0 && b.frf_csv && write_frf_csv(&b) != 0)
        rc = 1;
    if (rc == 0 && b.sweep_n > 0)
        rc = part_sweep(&b);
    if (rc == 0)
        rc = part_optimize(&b);
    if (rc == 0) {
        report(stdout, &b);
        FILE *f = b.json ? fopen(b.json, "w") : NULL;
        if (f) {
            report(f, &b);
            rc = fclose(f) != 0;
        } else if (b.json) {
            rc = 1;
        }
    }
    modal_modes_destroy(b.modes);
    modal_model_destroy(b.model);
    modal_params_destroy(b.params);
    return rc;
}

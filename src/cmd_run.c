/* cmd_run.c - `modal step` (the paper's run) and `modal run` (any road):
 * time-domain runs streamed as CSV, with a summary of peaks, settling times
 * and final values.  Both commands share one option set. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_guard.h"
#include "cli_json.h"
#include "cli_notes.h"
#include "cmds.h"
#include "modal/frf.h"
#include "modal/road.h"
#include "modal/sim.h"
#include "modal/tdcomfort.h"
#include "modal/iso2631.h"
#include "modal/noise.h"

#define COMMON_USAGE \
    "  --speed V          vehicle speed (m/s; default vehicle.speed of the file, 20)\n" \
    "  --duration T       simulated time (s, default 25)\n" \
    "  --dt DT            sample step (s, default 0.001); results do not depend on it\n" \
    "                     for steps, ramps and potholes (exact integration)\n" \
    "  --channels SET     default: body_bounce,pitch,roll,seat1..4,head1..4 (occupied\n" \
    "                     seats); all: every DOF; or a comma list of output names:\n" \
    "                     DOF names, seatN, headN, floorN (body at seat N's mount),\n" \
    "                     seat_travelN (seatN - floorN), suspensionN (body corner -\n" \
    "                     wheelN), tyre_forceN (k_t (x_w - u) + c_t (x_w' - u'), N,\n" \
    "                     positive when the tyre unloads: its value only)\n" \
    "  --hold foh|zoh     input hold between samples (default foh: exact for\n" \
    "                     piecewise-linear roads)\n" \
    "  --propagator auto|dense|modal   state propagator (default auto: modal if\n" \
    "                     its eigenvector basis is well conditioned)\n" \
    "  --comfort          ISO 2631-1 time-domain comfort of every motion channel:\n" \
    "                     weighted r.m.s. a_w, MTVV, VDV, crest factor, the motion\n" \
    "                     sickness dose MSDV (Wf) of vertical channels, and the\n" \
    "                     standard's advice (6.2.1, 6.3.3: MTVV/a_w > 1.5 asks for\n" \
    "                     MTVV or VDV beside a_w); roll and pitch are weighted with\n" \
    "                     We (rad/s^2); the simulation step is refined internally if\n" \
    "                     1/dt is too low for the weighting filters\n" \
    "  --weighting W      of the vertical channels: Wk (default), Wd, Wf, Wc, We, Wj\n" \
    "  --nonlinear        integrate the cubic springs (*_stiffness_cubic) exactly in\n" \
    "                     their linear part, the cubic remainder by an adaptive\n" \
    "                     exponential integrator (ETD2RK, step-doubling control),\n" \
    "                     and report the largest difference to the linearized run\n" \
    "  --rtol R           local error tolerance of --nonlinear (default 1e-8)\n" \
    "  --summary          print the summary on stdout (text, or --format json)\n" \
    "                     instead of the CSV\n" \
    "  --quiet            no summary on stderr\n" \
    "  --force            run beyond 1e8 samples or write a CSV beyond 1 GB (refused\n" \
    "                     otherwise, with the estimate)\n" \
    "  -o FILE            write the CSV to FILE (atomically)\n" \
    "CSV header: time_s then <name>_x,<name>_v,<name>_a per channel (m, m/s, m/s^2;\n" \
    "rad for pitch and roll), <name> alone for a force (N).  At a road step v and a\n" \
    "are the values just after it.\n" \
    "Summary (stderr): peak |x|, |v|, |a| and their times, settling time (last\n" \
    "time |x - x_final| > 2 % of peak |x|), final values, and tyre lift-off: the\n" \
    "first time and wheel where the dynamic tyre force exceeds the static tyre load\n" \
    "(the linear model then pulls on the tyre, which a real one cannot; JSON field\n" \
    "tyre_liftoff, null when none).\n"

const char cmd_step_usage[] =
    "usage: modal step [params.ini] [--height H] [--time T0] [options]\n"
    "\n"
    "The paper's run: a step of H (default 0.3 m) on both front wheels at T0\n"
    "(default 0 s) and on both rear wheels (d1+d2)/v later, from rest.\n"
    "\n" COMMON_USAGE;

const char cmd_run_usage[] =
    "usage: modal run [params.ini] --road SPEC [options]\n"
    "\n"
    "A time-domain run over a road; SPEC is KIND[:key=value,...]:\n"
    "  step:height=0.3,time=0             jump of height (m) at time (s)\n"
    "  ramp:height=0.3,length=5,time=0    linear rise over length (m)\n"
    "  bump:height=0.1,length=1,time=0    half-cosine bump\n"
    "  pothole:height=0.1,length=1,time=0 sharp-edged dip of depth height\n"
    "     (shapes also take side=both|left|right)\n"
    "  iso8608:class=C,seed=1,tracks=same|independent,nmin=0.011,nmax=2.83,w=2\n"
    "                                     random road of an ISO 8608 class\n"
    "  profile:file=PATH                  measured CSV distance,elevation[,right]\n"
    "                                     (m), resampled to time at the speed\n"
    "Random and measured tracks start at elevation 0 (shifted); a profile is held\n"
    "at its last elevation past its end.\n"
    "Times are when the front wheels reach the feature; rear wheels follow\n"
    "(d1+d2)/v later.\n"
    "\n" COMMON_USAGE;

/* The options of `modal step` and `modal run` besides the shared --speed,
 * --dt, --duration and --weighting (cli_options.h). */
typedef struct run_opts {
    int is_step;
    double height, t0;
    const char *road;
    const char *channels;
    int hold, prop, summary_stdout, quiet, comfort, nonlinear;
    double rtol;
    /* after parsing, from the shared options */
    double speed, duration, dt;
    int weighting;
} run_opts;

static int run_flag(run_opts *o, const char *a)
{
    static const char *const flags[] = {"--summary", "--quiet", "--comfort", "--nonlinear"};
    int *dst[] = {&o->summary_stdout, &o->quiet, &o->comfort, &o->nonlinear};
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++)
        if (strcmp(a, flags[k]) == 0) {
            *dst[k] = 1;
            return 1;
        }
    return 0;
}

/* One valued option k of `names` (below) with its text v. */
static int run_value(run_opts *o, const char *opt, size_t k, const char *v, modal_error *err)
{
    static const char *const holds[] = {"foh", "zoh"};
    static const char *const props[] = {"auto", "dense", "modal"};
    switch (k) {
    case 0: return cli_value_number(opt, v, &o->height, err);
    case 1:
        if (cli_value_number(opt, v, &o->t0, err) != MODAL_OK)
            return MODAL_EINPUT;
        return o->t0 < 0.0 ? modal_error_set(err, MODAL_EINPUT, "%s '%s': must be >= 0 s", opt, v)
                           : MODAL_OK;
    case 2: o->road = v; return MODAL_OK;
    case 3: o->channels = v; return MODAL_OK;
    case 4: return cli_value_choice(opt, v, holds, 2, &o->hold, err);
    case 5: return cli_value_choice(opt, v, props, 3, &o->prop, err);
    default:
        if (cli_value_number(opt, v, &o->rtol, err) != MODAL_OK)
            return MODAL_EINPUT;
        return o->rtol > 0.0 && o->rtol < 1.0
                   ? MODAL_OK
                   : modal_error_set(err, MODAL_EINPUT, "%s '%s': expected 0 < R < 1", opt, v);
    }
}

static int run_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--height", "--time", "--road", "--channels", "--hold",
                                        "--propagator", "--rtol"};
    run_opts *o = ctx;
    if (run_flag(o, argv[*i])) {
        (*i)++;
        return 1;
    }
    size_t k = 0;
    const char *v = NULL;
    const char *a = argv[*i];
    /* --height and --time are the step's, --road the run's */
    int mine = o->is_step ? strncmp(a, "--road", 6) != 0
                          : strncmp(a, "--height", 8) != 0 && strncmp(a, "--time", 6) != 0;
    int rc = mine ? cli_option_value(argc, argv, i, names, sizeof names / sizeof names[0], &k, &v)
                  : 0;
    if (rc <= 0)
        return rc;
    modal_error err;
    modal_error_clear(&err);
    if (run_value(o, names[k], k, v, &err) != MODAL_OK) {
        cli_fail(&err, MODAL_EINPUT);
        return -2;
    }
    return 1;
}

/* ---- channels ---------------------------------------------------------- */

/* The user's channels (rows 0..n-1) and after them the tyre forces watched
 * for lift-off (rows n..ntotal-1, not written). */
typedef struct channels {
    size_t n, ntotal;
    modal_output *rows;
    const char **name;          /* n, into rows[].name */
    unsigned char *value_only;  /* n: a force has no v, a */
    int watch_wheel[MODAL_NWHEELS];
    double load[MODAL_NWHEELS]; /* static tyre load of each watched wheel, N */
} channels;

static int add_channel(channels *ch, const modal_output *y)
{
    ch->rows[ch->n] = *y;
    ch->value_only[ch->n] = y->kind == MODAL_OUTPUT_FORCE;
    ch->n++;
    return 0;
}

/* The default channels: body first, then seats and heads (named_outputs
 * puts the body last). */
static int default_channels(const modal_model *m, channels *ch)
{
    int d[16];
    const char *nm[16];
    size_t k = modal_model_named_outputs(m, d, nm, 16);
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < k; i++) {
            int body = strcmp(nm[i], "body_bounce") == 0 || strcmp(nm[i], "pitch") == 0 ||
                       strcmp(nm[i], "roll") == 0;
            modal_output y;
            if ((pass == 0) != body)
                continue;
            if (modal_output_lookup(m, nm[i], &y, NULL) != MODAL_OK)
                return cli_fail(NULL, MODAL_EINTERNAL);
            add_channel(ch, &y);
        }
    return 0;
}

/* A --channels list: every output name (modal/outputs.h), no ratios. */
static int listed_channels(const modal_model *m, const char *spec, size_t cap, channels *ch)
{
    modal_frf_output *list = malloc(cap * sizeof *list);
    size_t k = 0;
    modal_error err;
    modal_error_clear(&err);
    if (!list)
        return cli_fail(NULL, MODAL_ENOMEM);
    int st = spec[0] ? modal_frf_parse_outputs(m, spec, list, cap, &k, &err)
                     : modal_error_set(&err, MODAL_EINPUT, "empty list");
    for (size_t i = 0; st == MODAL_OK && i < k; i++) {
        if (list[i].ratio)
            st = modal_error_set(&err, MODAL_EINPUT, "'%s' is a ratio of two responses, not "
                                 "a time-domain channel", list[i].name);
        else
            add_channel(ch, &list[i].y);
    }
    free(list);
    if (st != MODAL_OK) {
        cli_error_prefix(&err, "--channels: ");
        return cli_fail(&err, st);
    }
    return 0;
}

/* The tyre force of every wheel that carries a static load, after the
 * channels: lift-off is the first time one exceeds its load. */
static void watch_tyres(const modal_model *m, channels *ch)
{
    ch->ntotal = ch->n;
    for (int w = 1; w <= MODAL_NWHEELS; w++) {
        double load = modal_model_tyre_load(m, w);
        modal_output y;
        if (!(load > 0.0) || modal_output_named(m, MODAL_OUT_TYRE_FORCE, w, &y, NULL) != MODAL_OK)
            continue;
        size_t j = ch->ntotal - ch->n;
        ch->watch_wheel[j] = w;
        ch->load[j] = load;
        ch->rows[ch->ntotal++] = y;
    }
}

static int pick_channels(const modal_model *m, const char *spec, channels *ch)
{
    size_t cap = m->n + 16 + MODAL_NWHEELS;
    for (const char *p = spec; p && *p; p++)
        cap += *p == ',';
    ch->rows = malloc(cap * sizeof *ch->rows);
    ch->name = malloc(cap * sizeof *ch->name);
    ch->value_only = calloc(cap, 1);
    if (!ch->rows || !ch->name || !ch->value_only)
        return cli_fail(NULL, MODAL_ENOMEM);
    int rc = 0;
    if (!spec || strcmp(spec, "default") == 0) {
        rc = default_channels(m, ch);
    } else if (strcmp(spec, "all") == 0) {
        for (size_t i = 0; i < m->n; i++) {
            modal_output y;
            modal_output_of_dof(m, (int)i, &y, NULL);
            add_channel(ch, &y);
        }
    } else {
        rc = listed_channels(m, spec, cap - MODAL_NWHEELS, ch);
    }
    if (rc != 0)
        return rc;
    for (size_t i = 0; i < ch->n; i++)
        ch->name[i] = ch->rows[i].name;
    watch_tyres(m, ch);
    return 0;
}

static void channels_free(channels *ch)
{
    free(ch->rows);
    free(ch->name);
    free(ch->value_only);
}

/* ---- fast CSV, comfort, lift-off --------------------------------------- */

/* The first sample where a watched tyre force exceeds the static load. */
typedef struct liftoff {
    int wheel;               /* 0: none so far */
    double time, force, load;
} liftoff;

/* A channel's time-domain comfort once the run is over: r (its weighting)
 * and rf (Wf, for the MSDV) where ok, okf; noise: a_w at the noise floor. */
typedef struct td_result {
    modal_tdcomfort_result r, rf;
    int ok, okf, noise;
} td_result;

/* Bytes of one CSV field as modal_sim_csv writes it: "-1.234567891e-01,". */
#define CSV_FIELD_BYTES 17.0

/* Every simulated sample is checked to be finite (an input that overflows
 * the run stops it: nothing non-finite is written or summarised) and goes to
 * the comfort accumulators and the lift-off watch; every stride-th one (the
 * user's dt when the run was refined for the filters) to the CSV, its
 * channels only. */
typedef struct sink {
    modal_sim_csv *csv;
    size_t stride;
    modal_tdcomfort **tdc;  /* per channel, NULL where none */
    modal_tdcomfort **msdv; /* per channel: Wf for the motion sickness dose, or NULL */
    struct td_result *td;   /* per channel, after the run (comfort_collect) */
    const channels *ch;
    liftoff lift;
    int overflow;           /* 1: a sample was not finite (at t_overflow) */
    double t_overflow;
} sink;

#define SINK_OVERFLOW 2 /* the sink's stop for a non-finite sample (1: a write failed) */

static int sink_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                       const double *a, size_t nout)
{
    sink *sk = ctx;
    const channels *ch = sk->ch;
    for (size_t i = 0; i < nout; i++)
        if (!isfinite(x[i]) || !isfinite(v[i]) || !isfinite(a[i])) {
            sk->overflow = 1;
            sk->t_overflow = t;
            return SINK_OVERFLOW;
        }
    for (size_t i = 0; sk->tdc && i < ch->n; i++) {
        if (sk->tdc[i])
            modal_tdcomfort_add(sk->tdc[i], a[i]);
        if (sk->msdv[i])
            modal_tdcomfort_add(sk->msdv[i], a[i]);
    }
    for (size_t j = 0; !sk->lift.wheel && j < ch->ntotal - ch->n; j++)
        if (x[ch->n + j] > ch->load[j])
            sk->lift = (liftoff){ch->watch_wheel[j], t, x[ch->n + j], ch->load[j]};
    if (sk->csv && k % sk->stride == 0)
        return modal_sim_csv_sample(sk->csv, k / sk->stride, t, x, v, a, ch->n);
    return 0;
}

/* The units line of the CSV: time_s, then x, v, a of every channel. */
static int csv_units(FILE *f, const channels *ch)
{
    static const char q[3] = {'x', 'v', 'a'};
    cli_units u = {0};
    cli_units_add(&u, "s", "time_s");
    for (size_t i = 0; i < ch->n; i++) {
        if (ch->value_only[i]) { /* a force: one column, its value */
            cli_units_add(&u, cli_unit_output(&ch->rows[i], 0, 0), "%s", ch->name[i]);
            continue;
        }
        for (int k = 0; k < 3; k++)
            cli_units_add(&u, cli_unit_output(&ch->rows[i], k, 0), "%s_%c", ch->name[i], q[k]);
    }
    return cli_units_write(f, &u) == 0 ? 0 : cli_fail(NULL, MODAL_ENOMEM);
}

/* ---- summary ----------------------------------------------------------- */

static const char *const wheel_position[4] = {"front left", "rear left", "rear right",
                                              "front right"};
/* The noise floor (modal/noise.h): a channel's peak or final value of x, v
 * or a below 1e-8 of the largest peak of that quantity among the channels
 * (rotations and translations through the body's arm) is written as 0, the
 * peak's time as none.  One note lists what changed (`all`: every value, for JSON; `shown`:
 * the peaks and the final x the text table shows). */
static void summary_noise(const modal_model *m, const channels *ch,
                          modal_sim_channel_summary *sum, cli_notes *all, cli_notes *shown)
{
    static const char *const q[3] = {"x", "v", "a"};
    double big[2][3] = {{0}}, scale[2][3], arm = modal_noise_arm(m);
    for (size_t i = 0; i < ch->n; i++)
        for (int k = 0; k < 3; k++) {
            double *s = &big[ch->rows[i].rotational][k];
            *s = fmax(*s, sum[i].peak[k]);
        }
    for (int k = 0; k < 3; k++)
        modal_noise_scales(big[0][k], big[1][k], arm, &scale[0][k], &scale[1][k]);
    char list[6][1024] = {{0}}; /* peak x, v, a; final x, v, a: the channels */
    for (size_t i = 0; i < ch->n; i++) {
        int rot = ch->rows[i].rotational;
        modal_sim_channel_summary *c = &sum[i];
        for (int k = 0; k < 3; k++) {
            double *v[2] = {&c->peak[k], &c->final[k]};
            for (int j = 0; j < 2; j++) {
                if (!modal_noise_below(*v[j], scale[rot][k]))
                    continue;
                char *l = list[3 * j + k];
                if (*v[j] != 0.0 && strlen(l) + strlen(ch->name[i]) + 3 < sizeof list[0])
                    sprintf(l + strlen(l), "%s%s", l[0] ? ", " : "", ch->name[i]);
                *v[j] = 0.0;
                if (j == 0)
                    c->peak_time[k] = NAN;
            }
        }
    }
    for (int pass = 0; pass < 2; pass++) {
        char what[sizeof list + 128] = "";
        for (int e = 0; e < 6; e++) {
            if (!list[e][0] || (pass == 1 && e > 3))
                continue;
            size_t n = strlen(what);
            snprintf(what + n, sizeof what - n, "%s%s %s of %s", n ? "; " : "",
                     e < 3 ? "peak" : "final", q[e % 3], list[e]);
        }
        if (what[0])
            cli_notes_noise(pass ? shown : all, what,
                            "the largest peak of the same quantity among the channels (a "
                            "rotation times the body's arm)");
    }
}

static void summary_text(FILE *f, const char *what, const run_opts *o, const modal_sim *s,
                         const channels *ch, const modal_sim_channel_summary *sum,
                         const liftoff *lift)
{
    size_t ns = modal_sim_nsamples(s), nw = (size_t)llround(o->duration / o->dt) + 1;
    fprintf(f, "modal %s: %s, %.6g m/s, %.6g s, dt %.6g s, %zu samples", o->is_step ? "step" : "run",
            what, o->speed, o->duration, o->dt, nw);
    if (ns != nw)
        fprintf(f, " (simulated at dt %.6g s for the weighting filters)", o->dt * (double)(nw - 1) / (double)(ns - 1));
    fprintf(f, ", %s propagator\n", modal_sim_propagator(s) == MODAL_PROP_MODAL ? "modal" : "dense");
    fprintf(f, "%-14s %12s %8s %12s %8s %12s %8s %9s %12s\n", "channel", "peak |x|", "at s",
            "peak |v|", "at s", "peak |a|", "at s", "settle s", "final x");
    int rot = 0, force = 0;
    for (size_t i = 0; i < ch->n; i++) {
        const modal_sim_channel_summary *c = &sum[i];
        char at[3][16];
        for (int k = 0; k < 3; k++)
            snprintf(at[k], sizeof at[k], isnan(c->peak_time[k]) ? "-" : "%.3f", c->peak_time[k]);
        if (ch->value_only[i])
            fprintf(f, "%-14s %12.5g %8s %12s %8s %12s %8s %9.3f %12.5g\n", ch->name[i],
                    c->peak[0], at[0], "-", "-", "-", "-", c->settling_time, c->final[0]);
        else
            fprintf(f, "%-14s %12.5g %8s %12.5g %8s %12.5g %8s %9.3f %12.5g\n", ch->name[i],
                    c->peak[0], at[0], c->peak[1], at[1], c->peak[2], at[2], c->settling_time,
                    c->final[0]);
        rot |= ch->rows[i].rotational;
        force |= ch->value_only[i];
    }
    fprintf(f, "units: m, m/s, m/s^2%s%s\n", rot ? " (pitch, roll: rad, rad/s, rad/s^2)" : "",
            force ? "; forces N (the value only)" : "");
    if (ch->ntotal == ch->n)
        fprintf(f, "tyre lift-off: not watched (no static tyre load)\n");
    else if (lift->wheel)
        fprintf(f, "tyre lift-off: wheel %d (%s) at %.4g s: the dynamic tyre force %.5g N "
                   "exceeds the static load %.5g N; from there on the linear model pulls on the "
                   "tyre, which a real one cannot\n", lift->wheel, wheel_position[lift->wheel - 1],
                lift->time, lift->force, lift->load);
    else
        fprintf(f, "tyre lift-off: none (the dynamic tyre force stays below the static load "
                   "on every wheel)\n");
}

static void nl_text(FILE *f, const modal_sim *s, const channels *ch)
{
    modal_sim_nl_report r;
    if (modal_sim_nl_report_get(s, &r) != MODAL_OK)
        return;
    fprintf(f, "nonlinear run: %zu steps accepted, %zu rejected; largest difference to the "
               "linearized run:\n", r.accepted, r.rejected);
    static const char *const q[3] = {"x", "v", "a"};
    for (int k = 0; k < 3; k++)
        fprintf(f, "  |%s_nl - %s_lin| max %.5g at %.4f s (%s)\n", q[k], q[k], r.max_diff[k],
                r.max_diff_time[k], ch->rows[r.max_diff_out[k]].name);
}

/* The weighting of channel i: We for roll and pitch (rad/s^2), the run's
 * for vertical motions, none for relative displacements and forces. */
static int channel_weighting(const run_opts *o, const channels *ch, size_t i)
{
    const modal_output *y = &ch->rows[i];
    if (y->kind == MODAL_OUTPUT_RELATIVE || y->kind == MODAL_OUTPUT_FORCE)
        return -1;
    return y->rotational ? MODAL_WE : o->weighting;
}

/* The channels' comfort results into sk->td, with the noise floor
 * (modal/noise.h): a channel whose a_w is below 1e-8 of the largest a_w of
 * the channels (rotations and translations through the body's arm: the roll
 * of a car symmetric left to right on one profile) gets a_w, MTVV, VDV and
 * its peak as 0, no crest factor, ratios or advice; one note names them.
 * 0, or 1 out of memory. */
static int comfort_collect(const modal_model *m, const channels *ch, sink *sk, cli_notes *all,
                           cli_notes *shown)
{
    if (!sk->tdc)
        return 0;
    td_result *td = calloc(ch->n, sizeof *td);
    if (!td)
        return 1;
    sk->td = td;
    double big[2] = {0, 0}, scale[2];
    for (size_t i = 0; i < ch->n; i++) {
        td[i].ok = sk->tdc[i] && modal_tdcomfort_result_get(sk->tdc[i], &td[i].r) == MODAL_OK;
        td[i].okf = sk->msdv[i] && modal_tdcomfort_result_get(sk->msdv[i], &td[i].rf) == MODAL_OK;
        if (td[i].ok)
            big[ch->rows[i].rotational] = fmax(big[ch->rows[i].rotational], td[i].r.aw);
    }
    modal_noise_scales(big[0], big[1], modal_noise_arm(m), &scale[0], &scale[1]);
    char list[1024] = "";
    for (size_t i = 0; i < ch->n; i++) {
        modal_tdcomfort_result *r = &td[i].r;
        if (!td[i].ok || r->aw == 0.0 || !modal_noise_below(r->aw, scale[ch->rows[i].rotational]))
            continue;
        td[i].noise = 1;
        r->aw = r->mtvv = r->vdv = r->peak = r->msdv = 0.0;
        r->crest = r->mtvv_ratio = r->vdv_ratio = r->mtvv_time = NAN;
        r->flags = 0;
        size_t n = strlen(list);
        if (n + strlen(ch->name[i]) + 3 < sizeof list)
            snprintf(list + n, sizeof list - n, "%s%s", n ? ", " : "", ch->name[i]);
    }
    if (list[0]) {
        char what[sizeof list + 64];
        snprintf(what, sizeof what, "comfort a_w, MTVV and VDV of %s", list);
        cli_notes_noise(all, what, "the largest a_w of the channels (a rotation times the "
                                   "body's arm)");
        cli_notes_noise(shown, what, "the largest a_w of the channels (a rotation times the "
                                     "body's arm)");
    }
    return 0;
}

/* A ratio of the comfort table: "-" where there is none (a_w 0). */
static void ratio_cell(char *buf, size_t cap, double v)
{
    snprintf(buf, cap, isfinite(v) ? "%.3g" : "-", v);
}

static void comfort_text(FILE *f, const run_opts *o, double fs, const channels *ch,
                         const sink *sk)
{
    fprintf(f, "ISO 2631-1 time-domain comfort, weighting %s (roll, pitch: We), filters at %g Hz:\n",
            modal_weighting_get(o->weighting)->name, fs);
    fprintf(f, "%-14s %2s %10s %10s %10s %10s %8s %9s %9s  %s\n", "channel", "W", "a_w",
            "MTVV", "VDV", "MSDV (Wf)", "crest", "MTVV/a_w", "VDV ratio",
            "advice (ISO 2631-1 6.2.1, 6.3.3)");
    int rot = 0;
    for (size_t i = 0; i < ch->n; i++) {
        const td_result *t = &sk->td[i];
        if (!t->ok)
            continue;
        char adv[160], msdv[32] = "-", crest[16], mr[16], vr[16];
        if (t->noise)
            snprintf(adv, sizeof adv, "at the noise floor (see the note)");
        else
            modal_tdcomfort_advice(&t->r, adv, sizeof adv);
        if (t->okf)
            snprintf(msdv, sizeof msdv, "%.4g", t->rf.msdv);
        ratio_cell(crest, sizeof crest, t->r.crest);
        ratio_cell(mr, sizeof mr, t->r.mtvv_ratio);
        ratio_cell(vr, sizeof vr, t->r.vdv_ratio);
        fprintf(f, "%-14s %2s %10.4g %10.4g %10.4g %10s %8s %9s %9s  %s\n", ch->name[i],
                modal_weighting_get(channel_weighting(o, ch, i))->name, t->r.aw, t->r.mtvv,
                t->r.vdv, msdv, crest, mr, vr, adv);
        rot |= ch->rows[i].rotational;
    }
    fprintf(f, "units: a_w, MTVV m/s^2, VDV m/s^1.75, MSDV m/s^1.5%s\n",
            rot ? " (roll, pitch: rad/s^2, rad/s^1.75)" : "");
}

static json_t *tdcomfort_json(const run_opts *o, const channels *ch, const sink *sk, size_t i)
{
    const modal_tdcomfort_result *r = &sk->td[i].r;
    const char *none = sk->td[i].noise ? "a_w is at the noise floor (see notes)" : "a_w is 0";
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_str(j, "weighting", modal_weighting_get(channel_weighting(o, ch, i))->name);
    bad |= cli_json_set_str(j, "unit", ch->rows[i].rotational ? "rad/s^2" : "m/s^2");
    bad |= cli_json_set_num(j, "aw", r->aw, NULL);
    bad |= cli_json_set_num(j, "mtvv", r->mtvv, NULL);
    bad |= cli_json_set_num(j, "mtvv_time", r->mtvv_time, none);
    bad |= cli_json_set_num(j, "vdv", r->vdv, NULL);
    bad |= cli_json_set_num(j, "crest_factor", r->crest, none);
    bad |= cli_json_set_num(j, "mtvv_ratio", r->mtvv_ratio, none);
    bad |= cli_json_set_num(j, "vdv_ratio", r->vdv_ratio, none);
    bad |= cli_json_set_bool(j, "basic_method_adequate", !r->flags);
    if (sk->td[i].okf)
        bad |= cli_json_set_num(j, "msdv_wf", sk->td[i].rf.msdv, NULL);
    return cli_json_done(j, bad);
}

static json_t *channel_json(const run_opts *o, const channels *ch, size_t i,
                            const modal_sim_channel_summary *sum, const sink *sk)
{
    static const char *const q[3][3] = {{"peak_x", "peak_x_time", "final_x"},
                                        {"peak_v", "peak_v_time", "final_v"},
                                        {"peak_a", "peak_a_time", "final_a"}};
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_str(j, "name", ch->name[i]);
    for (int k = 0; k < (ch->value_only[i] ? 1 : 3); k++) { /* a force: its value only */
        bad |= cli_json_set_num(j, q[k][0], sum[i].peak[k], NULL);
        bad |= cli_json_set_num(j, q[k][1], sum[i].peak_time[k],
                                "the peak is at the noise floor (see notes)");
        bad |= cli_json_set_num(j, q[k][2], sum[i].final[k], NULL);
    }
    bad |= cli_json_set_num(j, "settling_time", sum[i].settling_time, NULL);
    if (sk->td && sk->td[i].ok)
        bad |= cli_json_set_new(j, "comfort", tdcomfort_json(o, ch, sk, i));
    return cli_json_done(j, bad);
}

/* The units of the summary: times in s, motions by channel. */
static int summary_units(json_t *doc, const channels *ch, const sink *sk)
{
    static const char *const units[][2] = {
        {"speed", "m/s"}, {"duration", "s"}, {"dt", "s"}, {"simulation_dt", "s"},
        {"peak_x_time", "s"}, {"peak_v_time", "s"}, {"peak_a_time", "s"},
        {"settling_time", "s"}};
    static const char *const tdc_units[][2] = {
        {"aw", "m/s^2"}, {"mtvv", "m/s^2"}, {"mtvv_time", "s"}, {"vdv", "m/s^1.75"},
        {"crest_factor", "1"}, {"mtvv_ratio", "1"}, {"vdv_ratio", "1"}, {"msdv_wf", "m/s^1.5"},
        {"time", "s"}, {"dynamic_force", "N"}, {"static_load", "N"}};
    static const char *const q[3][2] = {{"peak_x", "final_x"}, {"peak_v", "final_v"},
                                        {"peak_a", "final_a"}};
    int bad = cli_json_units(doc, units, sizeof units / sizeof units[0]);
    bad |= cli_json_units(doc, tdc_units, sizeof tdc_units / sizeof tdc_units[0]);
    (void)sk;
    for (size_t i = 0; i < ch->n; i++)
        for (int k = 0; k < (ch->value_only[i] ? 1 : 3); k++) {
            const char *u = cli_unit_output(&ch->rows[i], k, 0);
            bad |= cli_json_unit_of(doc, q[k][0], ch->name[i], u);
            bad |= cli_json_unit_of(doc, q[k][1], ch->name[i], u);
        }
    return bad;
}

/* The first tyre lift-off (null when none) */
static json_t *liftoff_json(const liftoff *lift)
{
    if (!lift->wheel)
        return json_null();
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_int(j, "wheel", lift->wheel);
    bad |= cli_json_set_num(j, "time", lift->time, NULL);
    bad |= cli_json_set_num(j, "dynamic_force", lift->force, NULL);
    bad |= cli_json_set_num(j, "static_load", lift->load, NULL);
    return cli_json_done(j, bad);
}

static int summary_json(FILE *f, const char *what, const run_opts *o, const modal_sim *s,
                        const channels *ch, const modal_sim_channel_summary *sum,
                        const sink *sk, const cli_notes *nt)
{
    size_t ns = modal_sim_nsamples(s), nw = (size_t)llround(o->duration / o->dt) + 1;
    json_t *doc = cli_json_doc(o->is_step ? "step" : "run"), *list = json_array();
    int bad = !doc || !list || summary_units(doc, ch, sk);
    bad |= cli_json_set_str(doc, "road", what);
    bad |= cli_json_set_num(doc, "speed", o->speed, NULL);
    bad |= cli_json_set_num(doc, "duration", o->duration, NULL);
    bad |= cli_json_set_num(doc, "dt", o->dt, NULL);
    bad |= cli_json_set_int(doc, "samples", (long long)nw);
    bad |= cli_json_set_num(doc, "simulation_dt", o->dt * (double)(nw - 1) / (double)(ns - 1),
                            NULL);
    bad |= cli_json_set_str(doc, "propagator",
                            modal_sim_propagator(s) == MODAL_PROP_MODAL ? "modal" : "dense");
    for (size_t i = 0; !bad && i < ch->n; i++)
        bad |= json_array_append_new(list, channel_json(o, ch, i, sum, sk));
    bad |= cli_json_set_new(doc, "channels", list);
    bad |= cli_json_set_new(doc, "tyre_liftoff", liftoff_json(&sk->lift));
    bad |= cli_notes_json(doc, nt);
    return cli_json_emit(f, doc, bad);
}

/* ---- the command --------------------------------------------------------- */

static int make_road(const run_opts *o, const modal_model *m, modal_road **road, char *what,
                     size_t wsize)
{
    modal_error err;
    modal_error_clear(&err);
    if (o->is_step) {
        *road = modal_road_create_step(o->height, o->t0, o->speed);
        snprintf(what, wsize, "%.6g m step at %.6g s", o->height, o->t0);
        if (!*road)
            return cli_usage_error("bad step (height %g, time %g)", o->height, o->t0);
        return 0;
    }
    if (!o->road)
        return cli_usage_error("run: --road SPEC is required (see modal help run)");
    double length = o->speed * o->duration + m->wheelbase + 1.0;
    *road = modal_road_parse(o->road, o->speed, length, &err);
    if (!*road) {
        cli_error_prefix(&err, "--road: ");
        return cli_fail(&err, err.status ? err.status : MODAL_EINPUT);
    }
    snprintf(what, wsize, "road %s", o->road);
    if (modal_road_length(*road) < length - 1.0)
        fprintf(stderr, "modal: warning: the profile covers %.6g m but the run drives %.6g m "
                        "(front to rear wheels): it is held at its last elevation beyond\n",
                modal_road_length(*road), length - 1.0);
    return 0;
}

/* The lowest rate fs 2^k at which every weighting the run needs is
 * designed within 1 % (0 if none). */
static double comfort_rate(const run_opts *o, const channels *ch, double fs)
{
    double need = modal_tdfilter_min_rate(o->weighting, fs);
    double wf = modal_tdfilter_min_rate(MODAL_WF, fs);
    need = need > 0.0 && wf > 0.0 ? fmax(need, wf) : 0.0;
    for (size_t i = 0; i < ch->n && need > 0.0; i++)
        if (ch->rows[i].rotational) {
            double we = modal_tdfilter_min_rate(MODAL_WE, fs);
            need = we > 0.0 ? fmax(need, we) : 0.0;
            break;
        }
    return need;
}

static modal_tdcomfort *new_accumulator(int w, double fs, int *rc)
{
    modal_error err;
    modal_error_clear(&err);
    modal_tdcomfort *c = modal_tdcomfort_create(w, fs, &err);
    if (!c)
        *rc = cli_fail(&err, err.status ? err.status : MODAL_ENOMEM);
    return c;
}

/* Comfort accumulators: vertical motions with the run's weighting and Wf
 * (the motion sickness dose), roll and pitch with We; none for relative
 * displacements and forces.  *stride is how many simulation steps make one
 * output step (filters need >= their rate). */
static int make_comfort(const run_opts *o, const channels *ch, sink *sk, size_t *stride,
                        double *fs)
{
    *stride = 1;
    *fs = 1.0 / o->dt;
    if (!o->comfort)
        return 0;
    double need = comfort_rate(o, ch, *fs);
    if (need <= 0.0)
        return cli_usage_error("--comfort: no sample rate up to 1024/dt fits weighting %s",
                               modal_weighting_get(o->weighting)->name);
    *stride = (size_t)llround(need / *fs);
    *fs = need;
    sk->tdc = calloc(ch->n, sizeof *sk->tdc);
    sk->msdv = calloc(ch->n, sizeof *sk->msdv);
    if (!sk->tdc || !sk->msdv)
        return cli_fail(NULL, MODAL_ENOMEM);
    int rc = 0;
    for (size_t i = 0; i < ch->n && rc == 0; i++) {
        int w = channel_weighting(o, ch, i);
        if (w < 0)
            continue;
        sk->tdc[i] = new_accumulator(w, *fs, &rc);
        if (rc == 0 && !ch->rows[i].rotational)
            sk->msdv[i] = new_accumulator(MODAL_WF, *fs, &rc);
    }
    return rc;
}

static void comfort_free(modal_tdcomfort **tdc, size_t n)
{
    if (!tdc)
        return;
    for (size_t i = 0; i < n; i++)
        modal_tdcomfort_destroy(tdc[i]);
    free(tdc);
}

/* The run's samples and its CSV within the limits (cli_size_check), before
 * the road is made (a random road grows with the duration too). */
static int check_size(const run_opts *o, const cli_opts *co, const channels *ch, size_t stride)
{
    double rows = floor(o->duration / o->dt + 0.5) + 1.0, cols = 1.0 + 3.0 * (double)ch->n;
    double samples = (rows - 1.0) * (double)stride + 1.0;
    double bytes = o->summary_stdout ? 0.0 : rows * cols * CSV_FIELD_BYTES;
    char how[96];
    snprintf(how, sizeof how, "%.4g samples x %.0f columns", rows, cols);
    if (samples != rows)
        snprintf(how + strlen(how), sizeof how - strlen(how), ", %.4g simulated", samples);
    modal_error err;
    modal_error_clear(&err);
    if (cli_size_check(co, "the CSV", bytes, samples, how, "a larger --dt, a shorter --duration "
                       "or fewer --channels", &err) != MODAL_OK)
        return cli_fail(&err, MODAL_EINPUT);
    return 0;
}

/* A measured profile is an input: -o may not name it. */
static int guard_profile(const run_opts *o, const char *output)
{
    char path[4096];
    if (o->is_step || !modal_road_spec_file(o->road, path, sizeof path))
        return 0;
    int rc = cli_input_add(path, "the profile CSV of --road");
    return rc != 0 ? rc : cli_output_guard(output, NULL);
}

/* The shared options into o; speed defaults to vehicle.speed. */
static void run_shared(run_opts *o, const cli_opts *co, const modal_model *m)
{
    o->speed = co->speed > 0.0 ? co->speed : m->speed;
    o->duration = co->duration;
    o->dt = co->dt;
    o->weighting = co->weighting;
    if (cli_opts_given(co, CLI_OPT_WEIGHTING))
        o->comfort = 1;
}

static int run_command(int argc, char **argv, int is_step, const char *usage)
{
    cli_common c;
    cli_opts opts;
    cli_opts_init(&opts, CLI_TAKES(CLI_OPT_SPEED) | CLI_TAKES(CLI_OPT_DT) |
                             CLI_TAKES(CLI_OPT_DURATION) | CLI_TAKES(CLI_OPT_WEIGHTING) |
                             CLI_TAKES(CLI_OPT_FORCE));
    run_opts o = {.is_step = is_step, .height = 0.3, .rtol = 1e-8};
    modal_model *m = NULL;
    modal_road *road = NULL;
    modal_sim *s = NULL;
    modal_sim_channel_summary *sum = NULL;
    channels ch = {0};
    cli_notes notes = {0}, notes_shown = {0};
    cli_output out = {0};
    int opened = 0;
    size_t stride = 1;
    double fs = 0.0;
    sink sk = {0};
    sk.stride = 1;
    char what[256];
    modal_error err;
    modal_error_clear(&err);
    int rc = cli_parse(&c, argc, argv, usage, &opts, run_option, &o);
    if (rc == 0)
        rc = guard_profile(&o, c.opts.output);
    if (rc == 0)
        rc = cli_build(&c, &m, NULL);
    if (rc != 0)
        goto cleanup;
    run_shared(&o, &c.opts, m);
    if ((rc = pick_channels(m, o.channels, &ch)) != 0 ||
        (rc = make_comfort(&o, &ch, &sk, &stride, &fs)) != 0 ||
        (rc = check_size(&o, &c.opts, &ch, stride)) != 0 ||
        (rc = make_road(&o, m, &road, what, sizeof what)) != 0)
        goto cleanup;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.dt = o.dt / (double)stride;
    so.duration = o.duration;
    so.speed = o.speed;
    so.hold = o.hold;
    so.propagator = o.prop;
    so.nonlinear = o.nonlinear;
    so.rtol = o.rtol;
    if (o.nonlinear && !m->nonlinear)
        fprintf(stderr, "modal: warning: --nonlinear: no cubic spring in the parameters "
                        "(*_stiffness_cubic all 0): the run is linear\n");
    s = modal_sim_create(m, &so, &err);
    sum = calloc(ch.ntotal, sizeof *sum);
    if (!s || !sum ||
        modal_sim_set_output_rows_watched(s, ch.rows, ch.ntotal, ch.ntotal - ch.n, &err) !=
            MODAL_OK) {
        rc = cli_fail(&err, err.status ? err.status : MODAL_ENOMEM);
        goto cleanup;
    }
    if ((rc = cli_output_open(&out, c.opts.output)) != 0)
        goto cleanup;
    opened = 1;
    sk.stride = stride;
    sk.ch = &ch;
    if (!o.summary_stdout) {
        if ((rc = csv_units(out.f, &ch)) != 0)
            goto cleanup;
        sk.csv = modal_sim_csv_create_values(out.f, ch.name, ch.n, ch.value_only);
        if (!sk.csv) {
            rc = cli_fail(NULL, MODAL_ENOMEM);
            goto cleanup;
        }
    }
    int settle = o.summary_stdout || !o.quiet;
    int st = modal_sim_run(s, road, sink_sample, &sk, sum, settle, &err);
    if (sk.overflow) {
        rc = cli_usage_error("%s: the response is not finite from t = %.6g s on: the input "
                             "overflows the simulation; expected road heights the model can "
                             "carry", what, sk.t_overflow);
        goto cleanup;
    }
    if (st > 0 || (sk.csv && modal_sim_csv_finish(sk.csv) != MODAL_OK && st == 0)) {
        if (sk.csv)
            modal_sim_csv_finish(sk.csv); /* every write done: its errno is final */
        rc = cli_output_failed(&out, modal_sim_csv_errno(sk.csv)); /* name the file */
        opened = 0;
        goto cleanup;
    }
    if (st != 0) {
        rc = cli_fail(&err, st);
        goto cleanup;
    }
    summary_noise(m, &ch, sum, &notes, &notes_shown);
    if (comfort_collect(m, &ch, &sk, &notes, &notes_shown) != 0) {
        rc = cli_fail(NULL, MODAL_ENOMEM);
        goto cleanup;
    }
    if (o.summary_stdout) {
        if (c.opts.format == CLI_JSON) {
            if ((rc = summary_json(out.f, what, &o, s, &ch, sum, &sk, &notes)) != 0)
                goto cleanup;
        } else {
            summary_text(out.f, what, &o, s, &ch, sum, &sk.lift);
            cli_notes_text(out.f, &notes_shown);
            if (sk.tdc)
                comfort_text(out.f, &o, fs, &ch, &sk);
            nl_text(out.f, s, &ch);
        }
    }
    rc = cli_output_commit(&out);
    opened = 0;
    if (rc == 0 && !o.quiet && !o.summary_stdout) {
        summary_text(stderr, what, &o, s, &ch, sum, &sk.lift);
        cli_notes_text(stderr, &notes_shown);
        if (sk.tdc)
            comfort_text(stderr, &o, fs, &ch, &sk);
        nl_text(stderr, s, &ch);
    }
cleanup:
    if (opened)
        cli_output_abort(&out);
    modal_sim_csv_destroy(sk.csv);
    free(sum);
    comfort_free(sk.tdc, ch.n);
    comfort_free(sk.msdv, ch.n);
    free(sk.td);
    channels_free(&ch);
    cli_notes_free(&notes);
    cli_notes_free(&notes_shown);
    modal_sim_destroy(s);
    modal_road_destroy(road);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}

int cmd_step(int argc, char **argv) { return run_command(argc, argv, 1, cmd_step_usage); }

int cmd_run(int argc, char **argv) { return run_command(argc, argv, 0, cmd_run_usage); }

/* sweep.c - parameter sweeps: axes, shards, the grid of options and its
 * check, sweep options and criteria (contract in modal/sweep.h; one option
 * is evaluated in sweep_eval.c, options run on a thread pool in
 * sweep_pool.c). */
#include "modal/sweep.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/iso8608.h"
#include "modal/model.h"
#include "suggest_impl.h"

/* ---- axes, shards and the grid ---------------------------------------- */

int modal_sweep_axis_set(modal_sweep_axis *ax, const char *key, const double *values, size_t n,
                         modal_error *err)
{
    memset(ax, 0, sizeof *ax);
    if (!key || strlen(key) >= sizeof ax->key)
        return modal_error_set(err, MODAL_EINPUT, "sweep axis: parameter name missing or longer "
                               "than %zu characters", sizeof ax->key - 1);
    char hint[128];
    if (modal_param_lookup(key, NULL) < 0)
        return modal_error_set(err, MODAL_EINPUT, "unknown parameter '%s' (%s)", key,
                               modal_did_you_mean(hint, sizeof hint, modal_param_suggest(key)));
    if (!values || n == 0 || n > MODAL_SWEEP_MAXVALUES)
        return modal_error_set(err, MODAL_EINPUT, "sweep axis %s: %zu values, expected 1 to %d",
                               key, n, MODAL_SWEEP_MAXVALUES);
    ax->values = malloc(n * sizeof *ax->values);
    if (!ax->values)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory for the values of %s", key);
    memcpy(ax->values, values, n * sizeof *ax->values);
    snprintf(ax->key, sizeof ax->key, "%s", key);
    ax->n = n;
    return MODAL_OK;
}

void modal_sweep_axis_clear(modal_sweep_axis *ax)
{
    if (!ax)
        return;
    free(ax->values);
    ax->values = NULL;
    ax->n = 0;
}

void modal_sweep_shard_range(size_t total, size_t index, size_t count, size_t *first, size_t *n)
{
    if (count == 0 || index < 1 || index > count) {
        *first = 0;
        *n = 0;
        return;
    }
    size_t a = (size_t)((uint64_t)total * (index - 1) / count);
    size_t b = (size_t)((uint64_t)total * index / count);
    *first = a;
    *n = b - a;
}

size_t modal_sweep_noptions(const modal_sweep_axis *axes, size_t naxes)
{
    if (!axes || naxes == 0 || naxes > MODAL_SWEEP_MAXAXES)
        return 0;
    size_t total = 1;
    for (size_t a = 0; a < naxes; a++) {
        if (axes[a].n == 0 || axes[a].n > MODAL_SWEEP_MAXVALUES)
            return 0;
        total *= axes[a].n;
        if (total > MODAL_SWEEP_MAXVALUES)
            return 0;
    }
    return total;
}

void modal_sweep_option_values(const modal_sweep_axis *axes, size_t naxes, size_t k,
                               double *vals)
{
    /* the last axis varies fastest */
    for (size_t a = naxes; a-- > 0;) {
        vals[a] = axes[a].values[k % axes[a].n];
        k /= axes[a].n;
    }
}

int modal_sweep_option_apply(modal_params *p, const modal_sweep_axis *axes, size_t naxes,
                             size_t k, modal_error *err)
{
    double vals[MODAL_SWEEP_MAXAXES];
    modal_sweep_option_values(axes, naxes, k, vals);
    for (size_t a = 0; a < naxes; a++) {
        int st = modal_params_set(p, axes[a].key, vals[a], err);
        if (st != MODAL_OK)
            return st;
    }
    return MODAL_OK;
}

/* "seat.stiffness=1000, seat.damping=50" for messages. */
static void describe_option(char *buf, size_t cap, const modal_sweep_axis *axes,
                            size_t naxes, size_t k)
{
    double vals[MODAL_SWEEP_MAXAXES];
    modal_sweep_option_values(axes, naxes, k, vals);
    size_t used = 0;
    buf[0] = '\0';
    for (size_t a = 0; a < naxes && used < cap; a++) {
        int w = snprintf(buf + used, cap - used, "%s%s=%.10g", a ? ", " : "", axes[a].key,
                         vals[a]);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

/* A parameter whose value enters the model affinely with its structure
 * fixed: K, C, M and the gravity load are affine in it, K = K0 + v G with G
 * positive semidefinite for a stiffness (linear springs and dampers, masses,
 * inertias, gravity, speed).  Not the geometry (arms enter squared), the
 * cubic coefficients (nonlinear statics; the only signed parameters) or
 * occupancy (the structure). */
static int enters_affinely(const char *key)
{
    int id = modal_param_lookup(key, NULL);
    const modal_param_def *d = modal_param_def_get(id);
    if (!d)
        return 0;
    switch (id) {
    case MODAL_P_D1: case MODAL_P_D2: case MODAL_P_L1: case MODAL_P_L2:
    case MODAL_P_SEAT_X: case MODAL_P_SEAT_Y: case MODAL_P_SEAT_OCCUPIED:
        return 0;
    default:
        return d->kind != MODAL_KIND_REAL;
    }
}

/* Does the model of option k build, with statics (no free body)?  p is
 * scratch; e gets the reason. */
static int option_model(modal_params *p, const modal_sweep_axis *axes, size_t naxes, size_t k,
                        int *nonlinear, modal_error *e)
{
    int st = modal_sweep_option_apply(p, axes, naxes, k, e);
    if (st != MODAL_OK)
        return st;
    modal_model *m = modal_model_create(p, e);
    st = m ? MODAL_OK : (e->status ? e->status : MODAL_EINTERNAL);
    if (m && !m->static_solved) /* a floating design must not be "best" */
        st = modal_error_set(e, MODAL_EINPUT, "the stiffness set leaves a free body "
                             "(a rigid-body mode); a sweep compares supported designs");
    if (m && nonlinear)
        *nonlinear = m->nonlinear;
    modal_model_destroy(m);
    return st;
}

static int option_failed(int st, const modal_sweep_axis *axes, size_t naxes, size_t k,
                         const modal_error *e, modal_error *err)
{
    char what[256];
    describe_option(what, sizeof what, axes, naxes, k);
    return modal_error_set(err, st, "option %zu (%s): %s", k + 1, what, e->msg);
}

static int stopped(const atomic_int *stop, size_t k, size_t total, modal_error *err)
{
    if (!stop || !atomic_load(stop))
        return 0;
    modal_error_set(err, MODAL_EINTERRUPTED, "sweep check stopped after %zu of %zu options", k,
                    total);
    return 1;
}

/* The corner options of the grid: the lowest and highest value of every
 * axis.  Returns their number (2^naxes). */
static size_t corners(const modal_sweep_axis *axes, size_t naxes, size_t *k)
{
    size_t lo[MODAL_SWEEP_MAXAXES], hi[MODAL_SWEEP_MAXAXES];
    for (size_t a = 0; a < naxes; a++) {
        lo[a] = hi[a] = 0;
        for (size_t i = 1; i < axes[a].n; i++) {
            if (axes[a].values[i] < axes[a].values[lo[a]])
                lo[a] = i;
            if (axes[a].values[i] > axes[a].values[hi[a]])
                hi[a] = i;
        }
    }
    size_t nc = (size_t)1 << naxes;
    for (size_t c = 0; c < nc; c++) {
        k[c] = 0;
        for (size_t a = 0; a < naxes; a++) /* the last axis varies fastest */
            k[c] = k[c] * axes[a].n + ((c >> a) & 1 ? hi[a] : lo[a]);
    }
    return nc;
}

/* The model check by the corners alone, where that is exact: 1 if every
 * axis enters affinely and the corner models are linear and build.  Then
 * every option's does: K, the load and the matrices' entries are affine on
 * the box of the corners, the Cholesky pivots of K (Schur complements) are
 * concave and the largest diagonal entry convex there, so the free-body test
 * (pivot^2 > tol max K_ii, statics.c) and finite entries hold on the whole
 * box if they hold at its corners, and linear statics then always solve. */
static int corners_suffice(modal_params *p, const modal_sweep_axis *axes, size_t naxes)
{
    for (size_t a = 0; a < naxes; a++)
        if (!enters_affinely(axes[a].key))
            return 0;
    size_t k[1 << MODAL_SWEEP_MAXAXES];
    size_t nc = corners(axes, naxes, k);
    modal_error e;
    for (size_t c = 0; c < nc; c++) {
        int nonlinear = 1;
        modal_error_clear(&e);
        if (option_model(p, axes, naxes, k[c], &nonlinear, &e) != MODAL_OK || nonlinear)
            return 0; /* the option-by-option check finds (and names) the first failure */
    }
    return 1;
}

int modal_sweep_validate(const modal_params *base, const modal_sweep_axis *axes,
                         size_t naxes, const atomic_int *stop, modal_error *err)
{
    size_t total = modal_sweep_noptions(axes, naxes);
    if (total == 0)
        return modal_error_set(err, MODAL_EINPUT,
                               "sweep grid: expected one or two axes (varied parameters) with "
                               "at most %d options in all", MODAL_SWEEP_MAXVALUES);
    if (naxes == 2 && strcmp(axes[0].key, axes[1].key) == 0)
        return modal_error_set(err, MODAL_EINPUT, "sweep grid: parameter %s given twice (each "
                               "axis varies another parameter)", axes[0].key);
    modal_params *p = modal_params_clone(base);
    if (!p)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    modal_error e;
    modal_error_clear(&e);
    int st = MODAL_OK;
    /* every option's values (~0.4 us each), then the models (~35 us each)
     * unless the corners decide for all */
    for (size_t k = 0; k < total && st == MODAL_OK; k++) {
        if (stopped(stop, k, total, err)) {
            st = MODAL_EINTERRUPTED;
            break;
        }
        st = modal_sweep_option_apply(p, axes, naxes, k, &e);
        if (st == MODAL_OK)
            st = modal_params_validate(p, &e);
        if (st != MODAL_OK)
            option_failed(st, axes, naxes, k, &e, err);
    }
    int all = st == MODAL_OK && !corners_suffice(p, axes, naxes);
    for (size_t k = 0; all && k < total && st == MODAL_OK; k++) {
        if (stopped(stop, k, total, err)) {
            st = MODAL_EINTERRUPTED;
            break;
        }
        st = option_model(p, axes, naxes, k, NULL, &e);
        if (st != MODAL_OK)
            option_failed(st, axes, naxes, k, &e, err);
    }
    modal_params_destroy(p);
    return st;
}

/* ---- options and criteria ---------------------------------------------- */

void modal_sweep_opts_default(modal_sweep_opts *o)
{
    memset(o, 0, sizeof *o);
    o->gd0 = modal_iso8608_class_gd("C");
    o->waviness = 2.0;
    o->speed = 0.0;
    modal_comfort_opts_default(&o->comfort);
    o->with_step = 0;
    o->step_height = 0.3;
    modal_sim_opts_default(&o->sim);
    o->nthreads = 0;
    snprintf(o->road_class, sizeof o->road_class, "C");
}

void modal_sweep_road_describe(const modal_sweep_opts *o, char *buf, size_t cap)
{
    if (o->road_class[0] && o->waviness == 2.0)
        snprintf(buf, cap, "ISO 8608 class %s", o->road_class);
    else
        snprintf(buf, cap, "Gd(n0) = %.4g m^3, w = %g", o->gd0, o->waviness);
}

int modal_sweep_opts_check(const modal_sweep_opts *o, modal_error *err)
{
    if (!(o->gd0 > 0.0) || !isfinite(o->gd0))
        return modal_error_set(err, MODAL_EINPUT, "road Gd(n0) %g m^3: expected a finite "
                               "number > 0", o->gd0);
    if (!isfinite(o->waviness))
        return modal_error_set(err, MODAL_EINPUT, "road waviness %g: expected a finite number",
                               o->waviness);
    if (!(o->speed >= 0.0) || !isfinite(o->speed))
        return modal_error_set(err, MODAL_EINPUT, "sweep speed %g m/s: expected a finite "
                               "speed > 0, or 0 for each option's vehicle.speed", o->speed);
    int st = modal_comfort_opts_check(&o->comfort, err);
    if (st != MODAL_OK)
        return st;
    if (o->ride_figures & ~(unsigned)MODAL_RIDE_ALL)
        return modal_error_set(err, MODAL_EINPUT, "sweep ride figures 0x%x: expected "
                               "MODAL_RIDE_* bits", o->ride_figures);
    if (o->with_step && (!(o->sim.dt > 0.0) || !(o->sim.duration > 0.0) ||
                         !isfinite(o->sim.dt) || !isfinite(o->sim.duration) ||
                         !isfinite(o->step_height)))
        return modal_error_set(err, MODAL_EINPUT,
                               "step run: dt and duration must be > 0 and the height finite");
    return MODAL_OK;
}

typedef struct crit_def {
    const char *name;
    size_t offset;
    const char *unit;
    unsigned figures; /* MODAL_RIDE_* bits it needs; 0: not a ride column */
    int seat;         /* the seat (1..4) it belongs to, 0: none */
} crit_def;

/* Column order of the CSV and JSON writers: today's columns first, the ride
 * columns (computed only when asked) after head_acc_peak. */
#define CRIT(name, field, unit) { name, offsetof(modal_sweep_result, field), unit, 0, 0 }
#define SEATCRIT(name, field, unit, a) \
    { name, offsetof(modal_sweep_result, field), unit, 0, a }
#define RIDE(name, field, unit, fig) { name, offsetof(modal_sweep_result, field), unit, fig, 0 }
#define RIDEA(name, field, unit, fig, a) \
    { name, offsetof(modal_sweep_result, field), unit, fig, a }
/* per seat (seats 1): seat a; per wheel (seats 0): no seat */
#define RIDE4(pre, post, field, unit, fig, seats) \
    RIDEA(pre "1" post, field[0], unit, fig, (seats) * 1), \
    RIDEA(pre "2" post, field[1], unit, fig, (seats) * 2), \
    RIDEA(pre "3" post, field[2], unit, fig, (seats) * 3), \
    RIDEA(pre "4" post, field[3], unit, fig, (seats) * 4)
static const crit_def criteria[] = {
    CRIT("f_bounce_hz", f_bounce_hz, "Hz"), CRIT("f_seat_hz", f_seat_hz, "Hz"),
    CRIT("f_head_hz", f_head_hz, "Hz"),
    SEATCRIT("seat1_aw", aw_seat[0], "m/s^2", 1), SEATCRIT("seat2_aw", aw_seat[1], "m/s^2", 2),
    SEATCRIT("seat3_aw", aw_seat[2], "m/s^2", 3), SEATCRIT("seat4_aw", aw_seat[3], "m/s^2", 4),
    SEATCRIT("head1_aw", aw_head[0], "m/s^2", 1), SEATCRIT("head2_aw", aw_head[1], "m/s^2", 2),
    SEATCRIT("head3_aw", aw_head[2], "m/s^2", 3), SEATCRIT("head4_aw", aw_head[3], "m/s^2", 4),
    CRIT("seat_aw_max", seat_aw_max, "m/s^2"), CRIT("head_aw_max", head_aw_max, "m/s^2"),
    CRIT("seat_aw_mean", seat_aw_mean, "m/s^2"), CRIT("head_aw_mean", head_aw_mean, "m/s^2"),
    CRIT("head_acc_peak", head_acc_peak, "m/s^2"),
    RIDE4("seat", "_av", av, "m/s^2", MODAL_RIDE_TOTAL, 1),
    RIDE("av_max", av_max, "m/s^2", MODAL_RIDE_TOTAL),
    RIDE4("seat", "_pct", seat_pct, "%", MODAL_RIDE_SEAT_PCT, 1),
    RIDE("seat_pct_max", seat_pct_max, "%", MODAL_RIDE_SEAT_PCT),
    RIDE4("seat", "_travel_rms", travel_rms, "m", MODAL_RIDE_TRAVEL, 1),
    RIDE("seat_travel_rms_max", travel_rms_max, "m", MODAL_RIDE_TRAVEL),
    RIDE4("wheel", "_suspension_rms", suspension_rms, "m", MODAL_RIDE_SUSPENSION, 0),
    RIDE("suspension_rms_max", suspension_rms_max, "m", MODAL_RIDE_SUSPENSION),
    RIDE4("wheel", "_tyre_load_ratio", tyre_load_ratio, "1", MODAL_RIDE_TYRE, 0),
    RIDE("tyre_load_ratio_max", tyre_load_ratio_max, "1", MODAL_RIDE_TYRE),
    RIDE4("seat", "_sag", sag, "m", MODAL_RIDE_STATIC, 1),
    RIDE("seat_sag_max", sag_max, "m", MODAL_RIDE_STATIC),
    RIDE("suspension_sag_max", suspension_sag_max, "m", MODAL_RIDE_STATIC),
};
#define NCRITERIA ((int)(sizeof criteria / sizeof criteria[0]))

int modal_sweep_criterion_seat(int id)
{
    return id >= 0 && id < NCRITERIA ? criteria[id].seat : 0;
}

int modal_sweep_ncriteria(void)
{
    return NCRITERIA;
}

int modal_sweep_criterion_lookup(const char *name)
{
    for (int i = 0; name && i < NCRITERIA; i++)
        if (strcmp(criteria[i].name, name) == 0)
            return i;
    return -1;
}

const char *modal_sweep_criterion_name(int id)
{
    return (id >= 0 && id < NCRITERIA) ? criteria[id].name : NULL;
}

const char *modal_sweep_criterion_unit(int id)
{
    return (id >= 0 && id < NCRITERIA) ? criteria[id].unit : NULL;
}

double modal_sweep_criterion_value(const modal_sweep_result *r, int id)
{
    if (id < 0 || id >= NCRITERIA)
        return NAN;
    double v;
    memcpy(&v, (const char *)r + criteria[id].offset, sizeof v);
    return v;
}

unsigned modal_sweep_criterion_figures(int id)
{
    return (id >= 0 && id < NCRITERIA) ? criteria[id].figures : 0u;
}

int modal_sweep_criterion_available(const modal_sweep_opts *o, int id)
{
    if (id < 0 || id >= NCRITERIA || !o)
        return 0;
    if (strcmp(criteria[id].name, "head_acc_peak") == 0)
        return o->with_step != 0;
    unsigned need = criteria[id].figures;
    return (o->ride_figures & need) == need;
}

const char *modal_sweep_criterion_suggest(const char *name)
{
    size_t best = (size_t)-1;
    const char *near = criteria[0].name;
    for (int i = 0; name && i < NCRITERIA; i++) {
        size_t d = modal_edit_distance(name, criteria[i].name);
        if (d < best) {
            best = d;
            near = criteria[i].name;
        }
    }
    if (name && modal_near_miss(name, best))
        return near;
    for (int i = 0; name && strlen(name) >= 3 && i < NCRITERIA; i++) /* a name cut short */
        if (strncmp(criteria[i].name, name, strlen(name)) == 0)
            return criteria[i].name;
    return NULL;
}

size_t modal_sweep_best(const modal_sweep_result *rows, size_t n, int criterion,
                        int maximize)
{
    size_t best = n;
    double bv = 0.0;
    for (size_t i = 0; i < n; i++) {
        double v = modal_sweep_criterion_value(&rows[i], criterion);
        if (isnan(v))
            continue;
        if (best == n || (maximize ? v > bv : v < bv)) {
            best = i;
            bv = v;
        }
    }
    return best;
}


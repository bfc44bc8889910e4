/* sweep_eval.c - one sweep option evaluated: model, modes, a_w at every seat
 * and head, optionally the step run and the ride figures (contract in
 * modal/sweep.h).  modal_sweep_evaluate is the one place that computes an
 * option.
 *
 * Two paths give the same row.  The fast one (fastride.c: undamped modes
 * by the same dsygvd call as modal_modes_create, the responses without the
 * damped eigensolution) gives the frequencies bit for bit, a_w to ~3e-11
 * and the ride columns to ~1e-12 relative; it is taken for a linear model
 * that passes what modal_comfort_check_modes checks, decided without the
 * damped modes: the stiffness conditioning (the same call) and the damping
 * of every damped mode, from the eigenvalues of the state matrix alone
 * (LAPACKE_dgeev without vectors on the mirror halves), at least the
 * grid's resolution limit (with a margin for rounding).  Any other option,
 * or one whose fast evaluation fails or gives a non-finite value, takes the
 * exact path (modal_modes_create, modal_comfort_evaluate,
 * modal_ride_evaluate), which then decides, refuses or marks it unresolved
 * as before. */
#include "modal/sweep.h"
#include "sweep_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/model.h"
#include "modal/outputs.h"
#include "modal/modes.h"
#include "modal/ride.h"
#include "modal/road.h"
#include "fastride_impl.h"
#include "ride_impl.h"
#include "spectral_impl.h"

/* Largest model: wheels, body (3), seats, 7 parts per occupant. */
#define MAX_DOFS (MODAL_NWHEELS + 3 + MODAL_NSEATS * 8)
#define MAX_LOCS (2 * MODAL_NSEATS)

struct modal_sweep_ws {
    modal_comfort_ws *comfort;
    modal_comfort_result cres[MAX_LOCS];
    modal_ride_ws *ride;       /* only when ride figures are asked */
    modal_ride_opts ropts;
    modal_ride_result rres;
    modal_fastride_ws *fast;
    modal_fastride_result fres;
    int use_fast;              /* 0: every option by the exact path (tests) */
    double zeta_safe;          /* damping ratio every damped mode must reach */
    size_t nfast, nexact;      /* options evaluated by each path */
};

/* Fallback margin over the resolution limit of comfort.c (zeta >= h, the
 * log step): the halves' eigenvalues differ from the whole model's by
 * rounding (~1e-12 in zeta here), far inside 0.1 % of h ~ 5e-3. */
#define ZETA_MARGIN 1.001

/* The ride figures on the sweep's band, grid and road case. */
static void ride_opts(const modal_sweep_opts *o, modal_ride_opts *r)
{
    modal_ride_opts_default(r);
    r->fmin = o->comfort.fmin;
    r->fmax = o->comfort.fmax;
    r->points = o->comfort.points;
    r->road_case = o->comfort.road_case;
    r->figures = o->ride_figures;
}

modal_sweep_ws *modal_sweep_ws_create(const modal_sweep_opts *o, modal_error *err)
{
    if (modal_sweep_opts_check(o, err) != MODAL_OK)
        return NULL;
    modal_sweep_ws *ws = calloc(1, sizeof *ws);
    if (ws)
        ws->comfort = modal_comfort_ws_create(MAX_DOFS, MAX_LOCS, &o->comfort);
    if (ws && o->ride_figures) {
        ride_opts(o, &ws->ropts);
        ws->ride = modal_ride_ws_create(MAX_DOFS, &ws->ropts);
    }
    if (ws) {
        ws->fast = modal_fastride_ws_create(&o->comfort, NULL);
        if (ws->fast) /* frequencies bit for bit as modal_modes_create gives them */
            modal_fastride_set_method(ws->fast, MODAL_FASTRIDE_FULLMODES);
        ws->use_fast = 1;
        ws->zeta_safe = ZETA_MARGIN * log(o->comfort.fmax / o->comfort.fmin) /
                        (double)(o->comfort.points - 1);
    }
    if (!ws || !ws->comfort || (o->ride_figures && !ws->ride) || !ws->fast) {
        modal_sweep_ws_destroy(ws);
        modal_error_set(err, MODAL_ENOMEM, "out of memory for the sweep workspace");
        return NULL;
    }
    return ws;
}

void modal_sweep_ws_destroy(modal_sweep_ws *ws)
{
    if (!ws)
        return;
    modal_comfort_ws_destroy(ws->comfort);
    modal_ride_ws_destroy(ws->ride);
    modal_fastride_ws_destroy(ws->fast);
    free(ws);
}

void modal_sweep_ws_set_fast(modal_sweep_ws *ws, int on)
{
    if (ws)
        ws->use_fast = on && ws->fast;
}

void modal_sweep_ws_counts(const modal_sweep_ws *ws, size_t *nfast, size_t *nexact)
{
    if (nfast)
        *nfast = ws ? ws->nfast : 0;
    if (nexact)
        *nexact = ws ? ws->nexact : 0;
}

/* The lowest mode the group dominates, as in the summary of `modal modes`.
 * Where two modes veer (e.g. seat and body bounce near seat.stiffness 14000 N/m
 * on the paper's car) they mix and swap their dominant group, so the column
 * jumps between mode families there; any single-mode label does (the mode of
 * largest share and a share threshold were tried: both jump elsewhere). */
static double mode_frequency(const modal_modes *md, int group)
{
    int k = modal_modes_first_of_group(md, group);
    return k >= 0 ? md->f_hz[k] : NAN;
}

static void clear_result(modal_sweep_result *r)
{
    size_t index = r->index; /* the caller's */
    double value[MODAL_SWEEP_MAXAXES];
    memcpy(value, r->value, sizeof value);
    memset(r, 0, sizeof *r); /* padding too: rows are compared bit for bit */
    r->index = index;
    memcpy(r->value, value, sizeof value);
    r->f_bounce_hz = r->f_seat_hz = r->f_head_hz = NAN;
    for (int a = 0; a < MODAL_NSEATS; a++)
        r->aw_seat[a] = r->aw_head[a] = NAN;
    r->seat_aw_max = r->head_aw_max = r->seat_aw_mean = r->head_aw_mean = NAN;
    r->head_acc_peak = NAN;
    r->aw_unresolved = 0;
    for (int a = 0; a < MODAL_NSEATS; a++)
        r->av[a] = r->seat_pct[a] = r->travel_rms[a] = r->sag[a] = NAN;
    for (int w = 0; w < MODAL_NWHEELS; w++)
        r->suspension_rms[w] = r->tyre_load_ratio[w] = NAN;
    r->av_max = r->seat_pct_max = r->travel_rms_max = r->sag_max = NAN;
    r->suspension_rms_max = r->tyre_load_ratio_max = r->suspension_sag_max = NAN;
}

/* Max and mean of the finite entries of v[0..n). */
static void max_mean(const double *v, size_t n, double *mx, double *mean)
{
    size_t cnt = 0;
    double s = 0.0, m = NAN;
    for (size_t i = 0; i < n; i++) {
        if (isnan(v[i]))
            continue;
        m = (cnt == 0 || v[i] > m) ? v[i] : m;
        s += v[i];
        cnt++;
    }
    *mx = m;
    *mean = cnt ? s / (double)cnt : NAN;
}

/* The DOFs whose a_w a row reports (every seat, the heads of the occupied
 * seats) into loc, with their slot: 0..3 seat a, 4..7 head a. */
static size_t comfort_locations(const modal_model *m, int *loc, int *slot)
{
    size_t nloc = 0;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        char name[16];
        snprintf(name, sizeof name, "seat%d", a + 1);
        int d = modal_model_output_index(m, name);
        if (d >= 0) {
            loc[nloc] = d;
            slot[nloc++] = a;
        }
        snprintf(name, sizeof name, "head%d", a + 1);
        d = m->occupied[a] ? modal_model_output_index(m, name) : -1;
        if (d >= 0) {
            loc[nloc] = d;
            slot[nloc++] = MODAL_NSEATS + a;
        }
    }
    return nloc;
}

/* a_w into the row's seat and head fields, with their maxima and means. */
static void store_aw(const modal_model *m, const int *slot, const double *aw, size_t nloc,
                     modal_sweep_result *r)
{
    double occupied_seat[MODAL_NSEATS];
    for (size_t i = 0; i < nloc; i++) {
        if (slot[i] < MODAL_NSEATS)
            r->aw_seat[slot[i]] = aw[i];
        else
            r->aw_head[slot[i] - MODAL_NSEATS] = aw[i];
    }
    for (int a = 0; a < MODAL_NSEATS; a++)
        occupied_seat[a] = m->occupied[a] ? r->aw_seat[a] : NAN;
    max_mean(occupied_seat, MODAL_NSEATS, &r->seat_aw_max, &r->seat_aw_mean);
    max_mean(r->aw_head, MODAL_NSEATS, &r->head_aw_max, &r->head_aw_mean);
}

static int comfort_figures(const modal_model *m, const modal_modes *md,
                           const modal_sweep_opts *o, double v, modal_sweep_ws *ws,
                           modal_sweep_result *r, modal_error *err)
{
    int loc[MAX_LOCS], slot[MAX_LOCS];
    size_t nloc = comfort_locations(m, loc, slot);
    modal_error note;
    if (modal_comfort_check_modes(m, md, ws->comfort, &note) != MODAL_OK) {
        r->aw_unresolved = 1; /* the option's row keeps its modes; a_w stays NaN */
        return MODAL_OK;
    }
    int st = modal_comfort_evaluate(m, md, loc, nloc, o->gd0, o->waviness, v, ws->cres, ws->comfort,
                                    err);
    if (st != MODAL_OK)
        return st;
    double aw[MAX_LOCS];
    for (size_t i = 0; i < nloc; i++)
        aw[i] = ws->cres[i].aw;
    store_aw(m, slot, aw, nloc, r);
    return MODAL_OK;
}

/* The ride columns from a ride result; maxima over the occupied seats (the
 * ride result leaves empty seats NaN) and the wheels. */
static void ride_columns(const modal_ride_result *rr, modal_sweep_result *r)
{
    double ssag[MODAL_NWHEELS], mean;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        r->av[a] = rr->seat[a].av_total;
        r->seat_pct[a] = rr->seat[a].seat_pct;
        r->travel_rms[a] = rr->seat[a].travel_rms;
        r->sag[a] = rr->seat[a].sag;
    }
    for (int w = 0; w < MODAL_NWHEELS; w++) {
        r->suspension_rms[w] = rr->wheel[w].suspension_rms;
        r->tyre_load_ratio[w] = rr->wheel[w].tyre_load_ratio;
        ssag[w] = rr->wheel[w].suspension_sag;
    }
    max_mean(r->av, MODAL_NSEATS, &r->av_max, &mean);
    max_mean(r->seat_pct, MODAL_NSEATS, &r->seat_pct_max, &mean);
    max_mean(r->travel_rms, MODAL_NSEATS, &r->travel_rms_max, &mean);
    max_mean(r->sag, MODAL_NSEATS, &r->sag_max, &mean);
    max_mean(r->suspension_rms, MODAL_NWHEELS, &r->suspension_rms_max, &mean);
    max_mean(r->tyre_load_ratio, MODAL_NWHEELS, &r->tyre_load_ratio_max, &mean);
    max_mean(ssag, MODAL_NWHEELS, &r->suspension_sag_max, &mean);
}

/* The ride rows behind the sweep's ride columns, as modal_ride_evaluate
 * builds them (ride.c): av_total needs the seat, floor and rotations, SEAT %
 * the seat and floor; then seat travel, suspension and tyre force.  The
 * other figures of modal/ride.h are in no column (RIDE_HEAD: no entry, so
 * no figure needs it). */
static const struct {
    int family;      /* modal/outputs.h family, -1: the body DOF `dof` */
    const char *dof;
    int per_wheel;   /* 1: wheels 1..4, 0: occupied seats (or the body once) */
    unsigned needed_by;
    int deriv, weighting;
} ride_rows[NRIDE_ROWS] = {
    [RIDE_SEAT] = {MODAL_OUT_SEAT, NULL, 0, MODAL_RIDE_TOTAL | MODAL_RIDE_SEAT_PCT, MODAL_ACC,
                   MODAL_WK},
    [RIDE_FLOOR] = {MODAL_OUT_FLOOR, NULL, 0, MODAL_RIDE_TOTAL | MODAL_RIDE_SEAT_PCT, MODAL_ACC,
                    MODAL_WK},
    [RIDE_ROLL] = {-1, "roll", 0, MODAL_RIDE_TOTAL, MODAL_ACC, MODAL_WE},
    [RIDE_PITCH] = {-1, "pitch", 0, MODAL_RIDE_TOTAL, MODAL_ACC, MODAL_WE},
    [RIDE_TRAVEL] = {MODAL_OUT_SEAT_TRAVEL, NULL, 0, MODAL_RIDE_TRAVEL, MODAL_DISP, -1},
    [RIDE_SUSPENSION] = {MODAL_OUT_SUSPENSION, NULL, 1, MODAL_RIDE_SUSPENSION, MODAL_DISP, -1},
    [RIDE_TYRE] = {MODAL_OUT_TYRE_FORCE, NULL, 1, MODAL_RIDE_TYRE, MODAL_DISP, -1},
};

static void set_row(const modal_output *y, int deriv, int weighting, modal_fastride_channel *c)
{
    memset(c, 0, sizeof *c);
    c->row.nterm = y->nterm;
    for (int t = 0; t < y->nterm; t++) {
        c->row.dof[t] = y->term_dof[t];
        c->row.cq[t] = y->cq[t];
        c->row.cv[t] = y->cv[t];
    }
    c->row.road = y->road;
    c->row.du = y->du;
    c->row.dv = y->dv;
    c->deriv = deriv;
    c->weighting = weighting;
}

/* The ride channels of `figures` into ch, with their row kind and seat or
 * wheel (1-based; 0: the body); (size_t)-1 if a row is missing. */
static size_t ride_channels(const modal_model *m, unsigned figures, modal_fastride_channel *ch,
                            int *kind, int *inst)
{
    size_t n = 0;
    for (int k = 0; k < NRIDE_ROWS; k++) {
        if (!(figures & ride_rows[k].needed_by))
            continue;
        int count = ride_rows[k].family < 0 ? 1 : ride_rows[k].per_wheel ? MODAL_NWHEELS
                                                                           : MODAL_NSEATS;
        for (int i = 1; i <= count; i++) {
            modal_output y;
            if (ride_rows[k].family >= 0 && !ride_rows[k].per_wheel && !m->occupied[i - 1])
                continue;
            int st = ride_rows[k].family < 0
                         ? modal_output_lookup(m, ride_rows[k].dof, &y, NULL)
                         : modal_output_named(m, ride_rows[k].family, i, &y, NULL);
            if (st != MODAL_OK || n == MODAL_FASTRIDE_MAXCH - 2 * MODAL_NSEATS)
                return (size_t)-1;
            set_row(&y, ride_rows[k].deriv, ride_rows[k].weighting, &ch[n]);
            kind[n] = k;
            inst[n++] = ride_rows[k].family < 0 ? 0 : i;
        }
    }
    return n;
}


/* The frequencies, a_w and ride figures by the fast path; 1 if it gave
 * them, 0 if the option must take the exact path (see the top of this
 * file). */
static int fast_figures(const modal_model *m, const modal_sweep_opts *o, double v,
                        modal_sweep_ws *ws, modal_sweep_result *r)
{
    int loc[MAX_LOCS], slot[MAX_LOCS], kind[MODAL_FASTRIDE_MAXCH], inst[MODAL_FASTRIDE_MAXCH];
    modal_fastride_channel ch[MODAL_FASTRIDE_MAXCH];
    modal_fastride_result *fr = &ws->fres;
    double zmin = 0.0;
    size_t nloc = comfort_locations(m, loc, slot), nride = 0;
    if (!ws->use_fast || m->nonlinear || nloc == 0)
        return 0;
    for (size_t i = 0; i < nloc; i++) {
        modal_fastride_row_dof(loc[i], &ch[i].row);
        ch[i].deriv = MODAL_ACC;
        ch[i].weighting = o->comfort.weighting;
    }
    if (o->ride_figures &&
        (nride = ride_channels(m, o->ride_figures, ch + nloc, kind, inst)) == (size_t)-1)
        return 0;
    if (modal_fastride_evaluate(ws->fast, m, ch, nloc + nride, o->gd0, o->waviness, v, fr,
                                NULL) != MODAL_OK ||
        modal_fastride_min_damping(ws->fast, &zmin, NULL) != MODAL_OK || !(zmin >= ws->zeta_safe) ||
        modal_frf_check_conditioning(m, MODAL_COMFORT_RTOL, NULL) != MODAL_OK)
        return 0;
    for (size_t i = 0; i < nloc + nride; i++)
        if (!isfinite(fr->value[i]))
            return 0;
    r->f_bounce_hz = fr->f_bounce_hz;
    r->f_seat_hz = fr->f_seat_hz;
    r->f_head_hz = fr->f_head_hz;
    store_aw(m, slot, fr->value, nloc, r);
    if (o->ride_figures) {
        modal_ride_result *rr = &ws->rres;
        modal_ride_result_clear(rr, m, v, ws->ropts.exposure_s);
        for (size_t i = 0; i < nride; i++)
            modal_ride_result_store(rr, kind[i], inst[i], fr->value[nloc + i]);
        modal_ride_result_derive(m, &ws->ropts, rr);
        ride_columns(rr, r);
    }
    return 1;
}

/* The asked ride figures from one modal_ride_evaluate (the exact path). */
static int ride_figures(const modal_model *m, const modal_modes *md, const modal_sweep_opts *o,
                        double v, modal_sweep_ws *ws, modal_sweep_result *r, modal_error *err)
{
    int st = modal_ride_evaluate(m, md, o->gd0, o->waviness, v, &ws->rres, ws->ride, err);
    if (st == MODAL_OK)
        ride_columns(&ws->rres, r);
    return st;
}

/* Peak |a| over the heads in the paper's step run. */
static int step_figures(const modal_model *m, const modal_sweep_opts *o, double v,
                        modal_sweep_result *r, modal_error *err)
{
    int heads[MODAL_NSEATS];
    size_t nh = 0;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        char name[16];
        snprintf(name, sizeof name, "head%d", a + 1);
        int d = m->occupied[a] ? modal_model_output_index(m, name) : -1;
        if (d >= 0)
            heads[nh++] = d;
    }
    if (nh == 0)
        return MODAL_OK;
    modal_sim_opts so = o->sim;
    so.speed = v;
    modal_sim_channel_summary sum[MODAL_NSEATS];
    modal_road *road = modal_road_create_step(o->step_height, 0.0, v);
    modal_sim *s = road ? modal_sim_create(m, &so, err) : NULL;
    int st = road ? (s ? MODAL_OK : (err ? err->status : MODAL_EINTERNAL))
                  : modal_error_set(err, MODAL_ENOMEM, "out of memory for the step road");
    if (st == MODAL_OK)
        st = modal_sim_set_outputs(s, heads, nh, err);
    if (st == MODAL_OK)
        st = modal_sim_run(s, road, NULL, NULL, sum, 0, err);
    if (st == MODAL_OK) {
        r->head_acc_peak = 0.0;
        for (size_t i = 0; i < nh; i++)
            r->head_acc_peak = fmax(r->head_acc_peak, sum[i].peak[2]);
    }
    modal_sim_destroy(s);
    modal_road_destroy(road);
    return st;
}

int modal_sweep_evaluate(const modal_params *p, const modal_sweep_opts *o,
                         modal_sweep_ws *ws, modal_sweep_result *res, modal_error *err)
{
    modal_error local;
    modal_error *e = err ? err : &local;
    modal_error_clear(e);
    clear_result(res);
    double v = o->speed > 0.0 ? o->speed : modal_params_value(p, MODAL_P_SPEED, 0);
    modal_modes *md = NULL;
    int st = MODAL_OK;
    modal_model *m = modal_model_create(p, e);
    if (!m) {
        st = e->status != MODAL_OK ? e->status : MODAL_EINTERNAL;
        goto cleanup;
    }
    if (fast_figures(m, o, v, ws, res)) {
        ws->nfast++;
    } else {
        ws->nexact++;
        clear_result(res); /* nothing of a fast attempt stays */
        if (!(md = modal_modes_create(m, e))) {
            st = e->status != MODAL_OK ? e->status : MODAL_EINTERNAL;
            goto cleanup;
        }
        res->f_bounce_hz = mode_frequency(md, MODAL_G_BOUNCE);
        res->f_seat_hz = mode_frequency(md, MODAL_G_SEAT);
        res->f_head_hz = mode_frequency(md, MODAL_G_HEAD);
        st = comfort_figures(m, md, o, v, ws, res, e);
        if (st == MODAL_OK && o->ride_figures)
            st = ride_figures(m, md, o, v, ws, res, e);
    }
    if (st == MODAL_OK && o->with_step)
        st = step_figures(m, o, v, res, e);
cleanup:
    modal_modes_destroy(md);
    modal_model_destroy(m);
    return st;
}


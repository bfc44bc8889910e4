/* ride.c - the ride figures of ISO 2631-1 on an ISO 8608 road (contract in
 * modal/ride.h): the output rows a call needs in one modal frequency
 * response on the comfort grid, one on the Wf grid for motion sickness,
 * then one spectral integral per row. */
#include "modal/ride.h"
#include "ride_impl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/outputs.h"
#include "spectral_impl.h"
#include "suggest_impl.h"

#define TWO_PI 6.283185307179586476925286766559


#define MAX_ROWS (4 * MODAL_NSEATS + 2 * MODAL_NWHEELS + 2)

/* Per use: its output family (-1: a body DOF), the figures that need it,
 * its weighting (-1: an unweighted r.m.s. of a displacement or force). */
static const struct use_def {
    int family;
    const char *dof;
    unsigned needed_by;
    int weighting;
} uses[NRIDE_ROWS] = {
    [RIDE_SEAT] = {MODAL_OUT_SEAT, NULL,
                  MODAL_RIDE_SEAT | MODAL_RIDE_TOTAL | MODAL_RIDE_SEAT_PCT, MODAL_WK},
    [RIDE_HEAD] = {MODAL_OUT_HEAD, NULL, MODAL_RIDE_HEAD, MODAL_WK},
    [RIDE_FLOOR] = {MODAL_OUT_FLOOR, NULL,
                   MODAL_RIDE_FLOOR | MODAL_RIDE_TOTAL | MODAL_RIDE_SEAT_PCT, MODAL_WK},
    [RIDE_ROLL] = {-1, "roll", MODAL_RIDE_ROTATION | MODAL_RIDE_TOTAL, MODAL_WE},
    [RIDE_PITCH] = {-1, "pitch", MODAL_RIDE_ROTATION | MODAL_RIDE_TOTAL, MODAL_WE},
    [RIDE_TRAVEL] = {MODAL_OUT_SEAT_TRAVEL, NULL, MODAL_RIDE_TRAVEL, -1},
    [RIDE_SUSPENSION] = {MODAL_OUT_SUSPENSION, NULL, MODAL_RIDE_SUSPENSION, -1},
    [RIDE_TYRE] = {MODAL_OUT_TYRE_FORCE, NULL, MODAL_RIDE_TYRE, -1},
};

struct modal_ride_ws {
    modal_ride_opts o;
    size_t n, nf, nfm;
    double *buf;               /* one block for the tables below */
    double *f, *quad, *road;   /* comfort grid */
    double *wk, *we;           /* |W|^2 (2 pi f)^4 of Wk, We: acceleration from displacement */
    double *fm, *quadm, *roadm, *wf; /* the Wf grid over 0.1-0.5 Hz */
    double complex *H, *Hm;    /* nf x MAX_ROWS x 2, nfm x MODAL_NSEATS x 2 */
    modal_output rows[MAX_ROWS];
    int use[MAX_ROWS], inst[MAX_ROWS];
    modal_frf_ws *frf;
};

void modal_ride_opts_default(modal_ride_opts *o)
{
    o->fmin = 0.5;
    o->fmax = 80.0;
    o->points = 1025;
    o->road_case = MODAL_ROAD_SAME;
    o->exposure_s = MODAL_RIDE_T8;
    o->msdv_points = 65;
    o->k_rx = 0.63;
    o->k_ry = 0.4;
    o->k_feet = 0.4;
    o->figures = MODAL_RIDE_ALL;
}

int modal_ride_opts_check(const modal_ride_opts *o, modal_error *err)
{
    if (!o)
        return modal_error_set(err, MODAL_EINPUT, "ride: missing options");
    /* the band, its grid and the road case are the comfort integral's */
    modal_comfort_opts band = {o->fmin, o->fmax, o->points, o->road_case, -1};
    int st = modal_comfort_opts_check(&band, err);
    if (st != MODAL_OK)
        return st;
    if (o->msdv_points < 3 || o->msdv_points % 2 == 0)
        return modal_error_set(err, MODAL_EINPUT, "ride msdv points %zu: expected an odd number "
                               ">= 3 (Simpson's rule)", o->msdv_points);
    if (!isfinite(o->exposure_s) || !(o->exposure_s > 0.0))
        return modal_error_set(err, MODAL_EINPUT, "exposure %g s: expected a finite duration "
                               "> 0", o->exposure_s);
    if (!(o->k_rx >= 0.0) || !(o->k_ry >= 0.0) || !(o->k_feet >= 0.0) || !isfinite(o->k_rx) ||
        !isfinite(o->k_ry) || !isfinite(o->k_feet))
        return modal_error_set(err, MODAL_EINPUT, "ride multiplying factors k_rx %g, k_ry %g, "
                               "k_feet %g: expected finite numbers >= 0", o->k_rx, o->k_ry,
                               o->k_feet);
    if (o->figures == 0 || (o->figures & ~(unsigned)MODAL_RIDE_ALL))
        return modal_error_set(err, MODAL_EINPUT, "ride figures 0x%x: expected a nonempty set "
                               "of MODAL_RIDE_* bits", o->figures);
    return MODAL_OK;
}

/* |W|^2 times (2 pi f)^4 on a grid: the weighted acceleration PSD from the
 * displacement response. */
static void acc_weight(int weighting, const double *f, size_t nf, double *out)
{
    modal_spectral_weight2(weighting, f, nf, out);
    for (size_t k = 0; k < nf; k++) {
        double w2 = (TWO_PI * f[k]) * (TWO_PI * f[k]);
        out[k] *= w2 * w2;
    }
}

modal_ride_ws *modal_ride_ws_create(size_t n, const modal_ride_opts *o)
{
    if (n == 0 || modal_ride_opts_check(o, NULL) != MODAL_OK)
        return NULL;
    modal_ride_ws *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->o = *o;
    ws->n = n;
    size_t nf = ws->nf = o->points, nfm = ws->nfm = o->msdv_points;
    ws->buf = malloc((5 * nf + 4 * nfm) * sizeof *ws->buf);
    ws->H = malloc(nf * MAX_ROWS * 2 * sizeof *ws->H);
    ws->Hm = malloc(nfm * MODAL_NSEATS * 2 * sizeof *ws->Hm);
    ws->frf = modal_frf_ws_create(n, MAX_ROWS);
    if (ws->buf) {
        double **tab[] = {&ws->f, &ws->quad, &ws->road, &ws->wk, &ws->we};
        double **tabm[] = {&ws->fm, &ws->quadm, &ws->roadm, &ws->wf};
        for (size_t i = 0; i < 5; i++)
            *tab[i] = ws->buf + i * nf;
        for (size_t i = 0; i < 4; i++)
            *tabm[i] = ws->buf + 5 * nf + i * nfm;
    }
    if (!ws->buf || !ws->H || !ws->Hm || !ws->frf ||
        /* integrals reported to 4 digits: 1e-6 as modal_comfort (modal/frf.h) */
        modal_frf_ws_set_rtol(ws->frf, 1e-6, NULL) != MODAL_OK) {
        modal_ride_ws_destroy(ws);
        return NULL;
    }
    modal_spectral_grid(o->fmin, o->fmax, nf, -1, ws->f, ws->quad, NULL);
    acc_weight(MODAL_WK, ws->f, nf, ws->wk);
    acc_weight(MODAL_WE, ws->f, nf, ws->we);
    modal_spectral_grid(MODAL_MSDV_FMIN, MODAL_MSDV_FMAX, nfm, -1, ws->fm, ws->quadm, NULL);
    acc_weight(MODAL_WF, ws->fm, nfm, ws->wf);
    return ws;
}

void modal_ride_ws_destroy(modal_ride_ws *ws)
{
    if (!ws)
        return;
    free(ws->buf);
    free(ws->H);
    free(ws->Hm);
    modal_frf_ws_destroy(ws->frf);
    free(ws);
}

/* ---- the quantities by name ------------------------------------------------ */

static const struct quantity {
    const char *name;
    unsigned figures;
} quantities[MODAL_RIDE_NQUANTITIES] = {
    {"aw_z", MODAL_RIDE_SEAT | MODAL_RIDE_HEAD | MODAL_RIDE_FLOOR},
    {"aw_rx", MODAL_RIDE_ROTATION},
    {"aw_ry", MODAL_RIDE_ROTATION},
    {"av_total", MODAL_RIDE_TOTAL},
    {"seat_pct", MODAL_RIDE_SEAT_PCT},
    {"a8", MODAL_RIDE_SEAT},
    {"hgcz", MODAL_RIDE_SEAT},
    {"vdv_est", MODAL_RIDE_SEAT},
    {"msdv", MODAL_RIDE_MSDV},
    {"seat_travel_rms", MODAL_RIDE_TRAVEL},
    {"suspension_rms", MODAL_RIDE_SUSPENSION},
    {"tyre_load_rms", MODAL_RIDE_TYRE},
    {"tyre_load_ratio", MODAL_RIDE_TYRE},
};

const char *modal_ride_quantity_name(int i)
{
    return i >= 0 && i < MODAL_RIDE_NQUANTITIES ? quantities[i].name : NULL;
}

int modal_ride_quantity_lookup(const char *name, unsigned *figures, modal_error *err)
{
    size_t best = (size_t)-1;
    const char *near = quantities[0].name;
    for (int i = 0; name && i < MODAL_RIDE_NQUANTITIES; i++) {
        if (strcmp(name, quantities[i].name) == 0) {
            if (figures)
                *figures = quantities[i].figures;
            return MODAL_OK;
        }
        size_t d = modal_edit_distance(name, quantities[i].name);
        if (d < best) {
            best = d;
            near = quantities[i].name;
        }
    }
    return modal_error_set(err, MODAL_EINPUT, "quantity '%s': unknown (did you mean '%s'? "
                           "expected aw_z, aw_rx, aw_ry, av_total, seat_pct, a8, hgcz, vdv_est, "
                           "msdv, seat_travel_rms, suspension_rms, tyre_load_rms, "
                           "tyre_load_ratio)", name ? name : "", near);
}

/* ---- the formulas -------------------------------------------------------- */

double modal_ride_a8(double aw, double exposure_s)
{
    return aw * sqrt(exposure_s / MODAL_RIDE_T8);
}

int modal_ride_hgcz(double a8)
{
    if (!isfinite(a8) || a8 < 0.0)
        return -1;
    return a8 < MODAL_HGCZ_LO ? 0 : a8 <= MODAL_HGCZ_HI ? 1 : 2;
}

const char *modal_ride_hgcz_name(int zone)
{
    static const char *const names[3] = {"below the caution zone", "in the caution zone",
                                         "above the caution zone"};
    return zone >= 0 && zone <= 2 ? names[zone] : NULL;
}

double modal_ride_vdv_est(double aw, double exposure_s)
{
    return 1.4 * aw * pow(exposure_s, 0.25);
}

double modal_ride_msdv(double aw_wf, double exposure_s)
{
    return aw_wf * sqrt(exposure_s);
}

/* ---- evaluation ------------------------------------------------------------ */

static void clear_result(modal_ride_result *r, const modal_model *m, double speed, double T)
{
    r->speed = speed;
    r->exposure_s = T;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        modal_ride_seat *s = &r->seat[a];
        s->occupied = m->occupied[a];
        s->aw_seat = s->aw_head = s->aw_floor = s->aw_rx = s->aw_ry = NAN;
        s->av_total = s->seat_pct = s->a8 = s->vdv_est = s->msdv = s->travel_rms = NAN;
        s->sag = NAN;
        s->hgcz = -1;
    }
    for (int w = 0; w < MODAL_NWHEELS; w++) {
        modal_ride_wheel *h = &r->wheel[w];
        h->suspension_rms = h->tyre_load_rms = h->tyre_load = h->tyre_load_ratio = NAN;
        h->suspension_sag = NAN;
    }
}

/* Append the row of use u for seat or wheel inst (0 for the body). */
static int add_row(const modal_model *m, modal_ride_ws *ws, size_t *nrow, int u, int inst,
                   modal_error *err)
{
    modal_output *y = &ws->rows[*nrow];
    int st = uses[u].family >= 0 ? modal_output_named(m, uses[u].family, inst, y, err)
                                 : modal_output_lookup(m, uses[u].dof, y, err);
    if (st != MODAL_OK)
        return st;
    ws->use[*nrow] = u;
    ws->inst[*nrow] = inst;
    (*nrow)++;
    return MODAL_OK;
}

/* The rows the figures need: per occupied seat, the body's rotations once,
 * per wheel. */
static int build_rows(const modal_model *m, modal_ride_ws *ws, size_t *nrow, modal_error *err)
{
    unsigned want = ws->o.figures;
    int st = MODAL_OK;
    *nrow = 0;
    for (int u = 0; u < NRIDE_ROWS && st == MODAL_OK; u++) {
        if (!(want & uses[u].needed_by))
            continue;
        if (u == RIDE_ROLL || u == RIDE_PITCH)
            st = add_row(m, ws, nrow, u, 0, err);
        else if (u == RIDE_SUSPENSION || u == RIDE_TYRE)
            for (int w = 1; w <= MODAL_NWHEELS && st == MODAL_OK; w++)
                st = add_row(m, ws, nrow, u, w, err);
        else
            for (int a = 1; a <= MODAL_NSEATS && st == MODAL_OK; a++)
                if (m->occupied[a - 1])
                    st = add_row(m, ws, nrow, u, a, err);
    }
    return st;
}

/* sqrt(sum_k quad_k wt_k |H_k|^2 G_k) of row o (wt NULL: 1). */
static double rms_of(const double complex *H, size_t nf, size_t nrow, size_t o, size_t ninp,
                     const double *quad, const double *wt, const double *road)
{
    double s = 0.0;
    for (size_t k = 0; k < nf; k++)
        s += quad[k] * (wt ? wt[k] : 1.0) * modal_spectral_h2(H, k, nrow, o, ninp) * road[k];
    return sqrt(s);
}

/* contract in ride_impl.h; the sweep's fast path stores its integrals the same way */
void modal_ride_result_store(modal_ride_result *r, int use, int inst, double value)
{
    modal_ride_seat *s = inst > 0 ? &r->seat[inst - 1] : NULL;
    modal_ride_wheel *w = inst > 0 ? &r->wheel[inst - 1] : NULL;
    switch (use) {
    case RIDE_SEAT: s->aw_seat = value; break;
    case RIDE_HEAD: s->aw_head = value; break;
    case RIDE_FLOOR: s->aw_floor = value; break;
    case RIDE_TRAVEL: s->travel_rms = value; break;
    case RIDE_SUSPENSION: w->suspension_rms = value; break;
    case RIDE_TYRE: w->tyre_load_rms = value; break;
    default: /* the body's rotations: the same at every seat */
        for (int a = 0; a < MODAL_NSEATS; a++)
            if (r->seat[a].occupied) {
                if (use == RIDE_ROLL)
                    r->seat[a].aw_rx = value;
                else
                    r->seat[a].aw_ry = value;
            }
    }
}

/* One response on the comfort grid for every row, one integral each. */
static int comfort_band(const modal_model *m, const modal_modes *md, const double *tau,
                        double gd0, double waviness, double speed, modal_ride_result *r,
                        modal_ride_ws *ws, modal_error *err)
{
    size_t nrow = 0, nf = ws->nf, ninp = modal_frf_ninputs(ws->o.road_case);
    int st = build_rows(m, ws, &nrow, err);
    if (st != MODAL_OK || nrow == 0)
        return st;
    modal_frf_spec spec = {NULL, nrow, ws->o.road_case, MODAL_DISP, tau, ws->rows};
    st = modal_frf_modal(m, md, &spec, ws->f, nf, ws->H, ws->frf, err);
    if (st != MODAL_OK)
        return st;
    for (size_t k = 0; k < nf; k++)
        ws->road[k] = modal_iso8608_temporal(gd0, waviness, speed, ws->f[k]);
    for (size_t o = 0; o < nrow; o++) {
        int w = uses[ws->use[o]].weighting;
        const double *wt = w == MODAL_WK ? ws->wk : w == MODAL_WE ? ws->we : NULL;
        double v = rms_of(ws->H, nf, nrow, o, ninp, ws->quad, wt, ws->road);
        modal_ride_result_store(r, ws->use[o], ws->inst[o], v);
    }
    return MODAL_OK;
}

/* a_w(Wf) of every occupied seat over 0.1-0.5 Hz, then the MSDV. */
static int msdv_band(const modal_model *m, const modal_modes *md, const double *tau,
                     double gd0, double waviness, double speed, modal_ride_result *r,
                     modal_ride_ws *ws, modal_error *err)
{
    modal_output rows[MODAL_NSEATS];
    int seat[MODAL_NSEATS];
    size_t nrow = 0, nf = ws->nfm, ninp = modal_frf_ninputs(ws->o.road_case);
    for (int a = 1; a <= MODAL_NSEATS; a++) {
        if (!m->occupied[a - 1])
            continue;
        int st = modal_output_named(m, MODAL_OUT_SEAT, a, &rows[nrow], err);
        if (st != MODAL_OK)
            return st;
        seat[nrow++] = a;
    }
    if (nrow == 0)
        return MODAL_OK;
    modal_frf_spec spec = {NULL, nrow, ws->o.road_case, MODAL_DISP, tau, rows};
    int st = modal_frf_modal(m, md, &spec, ws->fm, nf, ws->Hm, ws->frf, err);
    if (st != MODAL_OK)
        return st;
    for (size_t k = 0; k < nf; k++)
        ws->roadm[k] = modal_iso8608_temporal(gd0, waviness, speed, ws->fm[k]);
    for (size_t o = 0; o < nrow; o++)
        r->seat[seat[o] - 1].msdv =
            modal_ride_msdv(rms_of(ws->Hm, nf, nrow, o, ninp, ws->quadm, ws->wf, ws->roadm),
                            ws->o.exposure_s);
    return MODAL_OK;
}

/* The figures that follow from the integrals and the statics. */
static void derived(const modal_model *m, const modal_ride_opts *o, modal_ride_result *r)
{
    unsigned want = o->figures;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        modal_ride_seat *s = &r->seat[a];
        if (!s->occupied)
            continue;
        if (want & MODAL_RIDE_SEAT) {
            s->a8 = modal_ride_a8(s->aw_seat, o->exposure_s);
            s->hgcz = modal_ride_hgcz(s->a8);
            s->vdv_est = modal_ride_vdv_est(s->aw_seat, o->exposure_s);
        }
        if (want & MODAL_RIDE_SEAT_PCT)
            s->seat_pct = 100.0 * s->aw_seat / s->aw_floor;
        if (want & MODAL_RIDE_TOTAL)
            s->av_total = sqrt(s->aw_seat * s->aw_seat + o->k_rx * o->k_rx * s->aw_rx * s->aw_rx +
                               o->k_ry * o->k_ry * s->aw_ry * s->aw_ry +
                               o->k_feet * o->k_feet * s->aw_floor * s->aw_floor);
        char name[MODAL_NAME_MAX];
        snprintf(name, sizeof name, "seat%d", a + 1);
        const modal_element *e = modal_model_element(m, name);
        if (e && m->static_solved)
            s->sag = modal_element_compression(e, e->delta_static);
    }
    for (int w = 0; w < MODAL_NWHEELS; w++) {
        modal_ride_wheel *h = &r->wheel[w];
        h->tyre_load = modal_model_tyre_load(m, w + 1);
        if (want & MODAL_RIDE_TYRE)
            h->tyre_load_ratio = h->tyre_load_rms / h->tyre_load;
        char name[MODAL_NAME_MAX];
        snprintf(name, sizeof name, "suspension%d", w + 1);
        const modal_element *e = modal_model_element(m, name);
        if (e && m->static_solved)
            h->suspension_sag = modal_element_compression(e, e->delta_static);
    }
}

void modal_ride_result_clear(modal_ride_result *r, const modal_model *m, double speed,
                             double exposure_s)
{
    clear_result(r, m, speed, exposure_s);
}

void modal_ride_result_derive(const modal_model *m, const modal_ride_opts *o,
                              modal_ride_result *r)
{
    derived(m, o, r);
}

int modal_ride_evaluate(const modal_model *m, const modal_modes *md, double gd0,
                        double waviness, double speed, modal_ride_result *res,
                        modal_ride_ws *ws, modal_error *err)
{
    if (!m || !ws || !res)
        return modal_error_set(err, MODAL_EINPUT, "ride: missing argument");
    if (m->n > ws->n)
        return modal_error_set(err, MODAL_EINPUT, "ride: %zu DOFs, workspace room for %zu",
                               m->n, ws->n);
    if (!isfinite(gd0) || gd0 <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "road Gd(n0) %g m^3: expected a finite "
                               "number > 0", gd0);
    if (!isfinite(waviness))
        return modal_error_set(err, MODAL_EINPUT, "road waviness %g: expected a finite number",
                               waviness);
    double tau[MODAL_NROAD];
    int st = modal_model_road_delays(m, speed, tau, err);
    if (st != MODAL_OK)
        return st;
    clear_result(res, m, speed, ws->o.exposure_s);
    st = comfort_band(m, md, tau, gd0, waviness, speed, res, ws, err);
    if (st == MODAL_OK && (ws->o.figures & MODAL_RIDE_MSDV))
        st = msdv_band(m, md, tau, gd0, waviness, speed, res, ws, err);
    if (st == MODAL_OK)
        derived(m, &ws->o, res);
    return st;
}

/* comfort.c - ISO 2631-1 weighted RMS acceleration on ISO 8608 roads by the
 * spectral integral, and the Annex C comfort labels (contract in
 * modal/comfort.h). */
#include "modal/comfort.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "spectral_impl.h"

/* ---- Annex C labels ---------------------------------------------------- */

static const struct {
    const char *name;
    double lo, hi; /* m/s^2; the first excludes hi, the last excludes lo */
} bands[MODAL_NCOMFORT] = {
    {"not uncomfortable", 0.0, 0.315},
    {"a little uncomfortable", 0.315, 0.63},
    {"fairly uncomfortable", 0.5, 1.0},
    {"uncomfortable", 0.8, 1.6},
    {"very uncomfortable", 1.25, 2.5},
    {"extremely uncomfortable", 2.0, INFINITY},
};

const char *modal_comfort_band_name(int band)
{
    if (band < 0 || band >= MODAL_NCOMFORT)
        return NULL;
    return bands[band].name;
}

int modal_comfort_band_limits(int band, double *lo, double *hi)
{
    if (band < 0 || band >= MODAL_NCOMFORT)
        return MODAL_EINPUT;
    if (lo)
        *lo = bands[band].lo;
    if (hi)
        *hi = bands[band].hi;
    return MODAL_OK;
}

/* "less than 0.315", "0.315 to 0.63", ..., "greater than 2" (C.2.3). */
static int in_band(int b, double aw)
{
    if (b == MODAL_COMFORT_NOT)
        return aw < bands[b].hi;
    if (b == MODAL_COMFORT_EXTREMELY)
        return aw > bands[b].lo;
    return aw >= bands[b].lo && aw <= bands[b].hi;
}

void modal_comfort_bands(double aw, int *lo, int *hi)
{
    int first = -1, last = -1;
    if (isfinite(aw) && aw >= 0.0)
        for (int b = 0; b < MODAL_NCOMFORT; b++)
            if (in_band(b, aw)) {
                if (first < 0)
                    first = b;
                last = b;
            }
    if (lo)
        *lo = first;
    if (hi)
        *hi = last;
}

const char *modal_comfort_label(double aw, char *buf, size_t cap)
{
    if (!buf || cap == 0)
        return buf;
    int lo, hi;
    modal_comfort_bands(aw, &lo, &hi);
    if (lo < 0)
        snprintf(buf, cap, "?");
    else if (lo == hi)
        snprintf(buf, cap, "%s", bands[lo].name);
    else
        snprintf(buf, cap, "%s / %s", bands[lo].name, bands[hi].name);
    return buf;
}

/* ---- options and workspace ---------------------------------------------- */

void modal_comfort_opts_default(modal_comfort_opts *o)
{
    o->fmin = 0.5;
    o->fmax = 80.0;
    o->points = 1025;
    o->road_case = MODAL_ROAD_SAME;
    o->weighting = MODAL_WK;
}

int modal_comfort_opts_check(const modal_comfort_opts *o, modal_error *err)
{
    if (!o)
        return modal_error_set(err, MODAL_EINPUT, "comfort: missing options");
    if (!isfinite(o->fmin) || !isfinite(o->fmax) || o->fmin <= 0.0 || o->fmin >= o->fmax)
        return modal_error_set(err, MODAL_EINPUT,
                               "comfort band fmin %g / fmax %g Hz: expected 0 < fmin < fmax",
                               o->fmin, o->fmax);
    if (o->points < 3 || o->points % 2 == 0)
        return modal_error_set(err, MODAL_EINPUT,
                               "comfort grid points %zu: expected an odd number >= 3 "
                               "(Simpson's rule)",
                               o->points);
    if (modal_frf_ninputs(o->road_case) == 0)
        return modal_error_set(err, MODAL_EINPUT, "comfort: unknown road case %d", o->road_case);
    if (o->weighting != -1 && !modal_weighting_get(o->weighting))
        return modal_error_set(err, MODAL_EINPUT, "comfort: unknown weighting %d", o->weighting);
    return MODAL_OK;
}

#define COMFORT_RTOL MODAL_COMFORT_RTOL

struct modal_comfort_ws {
    modal_comfort_opts o;
    size_t n, nloc, nf;
    double *f;         /* nf log-spaced frequencies */
    double *quad;      /* Simpson weights in ln f, times f (so sum quad g = int g df) */
    double *w2;        /* |W(f)|^2 */
    double *road;      /* road PSD at the last speed */
    double complex *H; /* nf x nloc x 2 acceleration responses */
    double *psd, *psdw;/* nloc x nf acceleration PSDs of the last evaluation */
    size_t last_nloc;  /* locations of the last evaluation, 0 before */
    modal_frf_ws *frf;
};

modal_comfort_ws *modal_comfort_ws_create(size_t n, size_t nloc, const modal_comfort_opts *o)
{
    if (n == 0 || nloc == 0 || modal_comfort_opts_check(o, NULL) != MODAL_OK)
        return NULL;
    modal_comfort_ws *ws = calloc(1, sizeof *ws);
    if (!ws)
        return NULL;
    ws->o = *o;
    ws->n = n;
    ws->nloc = nloc;
    ws->nf = o->points;
    size_t nf = ws->nf;
    ws->f = malloc(nf * sizeof *ws->f);
    ws->quad = malloc(nf * sizeof *ws->quad);
    ws->w2 = malloc(nf * sizeof *ws->w2);
    ws->road = malloc(nf * sizeof *ws->road);
    ws->H = malloc(nf * nloc * 2 * sizeof *ws->H);
    ws->psd = malloc(nf * nloc * sizeof *ws->psd);
    ws->psdw = malloc(nf * nloc * sizeof *ws->psdw);
    ws->frf = modal_frf_ws_create(n, nloc);
    if (!ws->f || !ws->quad || !ws->w2 || !ws->road || !ws->H || !ws->psd || !ws->psdw ||
        !ws->frf) {
        modal_comfort_ws_destroy(ws);
        return NULL;
    }
    if (modal_frf_ws_set_rtol(ws->frf, COMFORT_RTOL, NULL) != MODAL_OK) {
        modal_comfort_ws_destroy(ws);
        return NULL;
    }
    modal_spectral_grid(o->fmin, o->fmax, ws->nf, o->weighting, ws->f, ws->quad, ws->w2);
    return ws;
}

void modal_comfort_ws_destroy(modal_comfort_ws *ws)
{
    if (!ws)
        return;
    free(ws->f);
    free(ws->quad);
    free(ws->w2);
    free(ws->road);
    free(ws->H);
    free(ws->psd);
    free(ws->psdw);
    modal_frf_ws_destroy(ws->frf);
    free(ws);
}

/* ---- evaluation --------------------------------------------------------- */

static int check_eval(const modal_model *m, size_t nloc, double gd0, double waviness,
                      double speed, const modal_comfort_result *res, const modal_comfort_ws *ws,
                      modal_error *err)
{
    if (!m || !ws || !res || nloc == 0)
        return modal_error_set(err, MODAL_EINPUT, "comfort: missing argument");
    if (nloc > ws->nloc || m->n > ws->n)
        return modal_error_set(err, MODAL_EINPUT,
                               "comfort: %zu locations / %zu DOFs, workspace room for %zu / %zu",
                               nloc, m->n, ws->nloc, ws->n);
    if (!isfinite(gd0) || gd0 <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "road Gd(n0) %g m^3: expected a finite "
                               "number > 0", gd0);
    if (!isfinite(waviness))
        return modal_error_set(err, MODAL_EINPUT, "road waviness %g: expected a finite number",
                               waviness);
    if (!isfinite(speed) || speed <= 0.0)
        return modal_error_set(err, MODAL_EINPUT, "speed %g m/s: expected a finite speed > 0",
                               speed);
    return MODAL_OK;
}

/* Below this damping ratio a mode is undamped to rounding: dgeev's
 * eigenvalues carry an error of order eps ||A||, which puts |Re l| / |l| of
 * an undamped mode near 1e-15 for this model, never near 1e-10. */
#define ZETA_UNDAMPED 1e-10

/* Every mode inside the band must be resolved by the grid: its resonance,
 * of half-power width 2 zeta f (a mode of damping ratio zeta), at least two
 * log steps h f wide (h = ln(fmax/fmin)/(points-1)); then a_w is within
 * ~2e-4 of its limit (one step: ~1 %, measured on a wheel hop of zeta 5e-5).
 * A narrower one makes a_w depend on the grid (the Simpson sum samples a
 * peak of height ~1/zeta^2 at arbitrary points of it), and an undamped one
 * (zeta = 0) makes the integral diverge. */
int modal_comfort_check_modes(const modal_model *m, const modal_modes *md,
                              const modal_comfort_ws *ws, modal_error *err)
{
    if (!m || !md || !ws)
        return modal_error_set(err, MODAL_EINPUT, "comfort: missing argument");
    int st = modal_frf_check_conditioning(m, COMFORT_RTOL, err);
    if (st != MODAL_OK)
        return st;
    double h = log(ws->o.fmax / ws->o.fmin) / (double)(ws->nf - 1);
    for (size_t k = 0; k < md->n; k++) {
        double f = md->f_hz[k], z = md->zeta ? fabs(md->zeta[k]) : NAN;
        if (isnan(z) || (md->overdamped && md->overdamped[k]) || f < ws->o.fmin ||
            f > ws->o.fmax || z >= h)
            continue;
        if (z < ZETA_UNDAMPED)
            return modal_error_set(err, MODAL_EINPUT, "comfort: mode %zu at %.4g Hz is undamped "
                                   "(damping ratio %.2g) inside the band %g-%g Hz: a_w is "
                                   "unbounded there; give the parts it moves damping",
                                   k + 1, f, z, ws->o.fmin, ws->o.fmax);
        return modal_error_set(err, MODAL_EINPUT, "comfort: mode %zu at %.4g Hz has damping ratio "
                               "%.3g: its resonance (%.3g Hz wide) is narrower than two grid steps "
                               "there (a step is %.3g Hz with %zu points over %g-%g Hz), so a_w "
                               "would depend on the grid; expected at least %.0f points, or more "
                               "damping", k + 1, f, z, 2.0 * z * f, h * f, ws->nf, ws->o.fmin,
                               ws->o.fmax, 2.0 * ceil(log(ws->o.fmax / ws->o.fmin) / (2.0 * z)) + 1.0);
    }
    return MODAL_OK;
}

/* The evaluation for DOFs (loc_dof) or output rows (rows, if not NULL). */
static int evaluate(const modal_model *m, const modal_modes *md, const int *loc_dof,
                    const modal_output *rows, size_t nloc, double gd0, double waviness,
                    double speed, modal_comfort_result *res, modal_comfort_ws *ws,
                    modal_error *err)
{
    int st = md ? modal_comfort_check_modes(m, md, ws, err) : MODAL_OK;
    if (st != MODAL_OK)
        return st;
    double tau[MODAL_NROAD];
    st = modal_model_road_delays(m, speed, tau, err);
    if (st != MODAL_OK)
        return st;
    modal_frf_spec spec = {loc_dof, nloc, ws->o.road_case, MODAL_ACC, tau, rows};
    ws->last_nloc = 0;
    st = modal_frf_modal(m, md, &spec, ws->f, ws->nf, ws->H, ws->frf, err);
    if (st != MODAL_OK)
        return st;

    size_t nf = ws->nf, ninp = modal_frf_ninputs(ws->o.road_case);
    for (size_t k = 0; k < nf; k++)
        ws->road[k] = modal_iso8608_temporal(gd0, waviness, speed, ws->f[k]);
    for (size_t l = 0; l < nloc; l++) {
        double *psd = ws->psd + nf * l, *psdw = ws->psdw + nf * l;
        double s = 0.0, sw = 0.0, peak = -1.0;
        res[l].dof = rows ? rows[l].dof : loc_dof[l];
        res[l].f_peak = ws->f[0];
        for (size_t k = 0; k < nf; k++) {
            psd[k] = modal_spectral_h2(ws->H, k, nloc, l, ninp) * ws->road[k];
            psdw[k] = ws->w2[k] * psd[k];
            s += ws->quad[k] * psd[k];
            sw += ws->quad[k] * psdw[k];
            if (psdw[k] > peak) {
                peak = psdw[k];
                res[l].f_peak = ws->f[k];
            }
        }
        res[l].rms = sqrt(s);
        res[l].aw = sqrt(sw);
        if (!isfinite(res[l].rms) || !isfinite(res[l].aw))
            return modal_error_set(err, MODAL_EINPUT, "comfort: the acceleration at %s is not "
                                   "finite (the r.m.s. integral overflows): the road PSD "
                                   "Gd(n0) = %g m^3, waviness %g at %g m/s is too large for it",
                                   rows ? rows[l].name : m->dofs[loc_dof[l]].name, gd0,
                                   waviness, speed);
        modal_comfort_bands(res[l].aw, &res[l].band_lo, &res[l].band_hi);
    }
    ws->last_nloc = nloc;
    return MODAL_OK;
}

int modal_comfort_evaluate(const modal_model *m, const modal_modes *md, const int *loc_dof,
                           size_t nloc, double gd0, double waviness, double speed,
                           modal_comfort_result *res, modal_comfort_ws *ws, modal_error *err)
{
    int st = check_eval(m, nloc, gd0, waviness, speed, res, ws, err);
    if (st == MODAL_OK && !loc_dof)
        st = modal_error_set(err, MODAL_EINPUT, "comfort: missing argument");
    return st == MODAL_OK ? evaluate(m, md, loc_dof, NULL, nloc, gd0, waviness, speed, res, ws,
                                     err)
                          : st;
}

int modal_comfort_evaluate_outputs(const modal_model *m, const modal_modes *md,
                                   const modal_output *loc, size_t nloc, double gd0,
                                   double waviness, double speed, modal_comfort_result *res,
                                   modal_comfort_ws *ws, modal_error *err)
{
    int st = check_eval(m, nloc, gd0, waviness, speed, res, ws, err);
    if (st == MODAL_OK && !loc)
        st = modal_error_set(err, MODAL_EINPUT, "comfort: missing argument");
    return st == MODAL_OK ? evaluate(m, md, NULL, loc, nloc, gd0, waviness, speed, res, ws, err)
                          : st;
}

size_t modal_comfort_spectra(const modal_comfort_ws *ws, size_t loc, const double **f,
                             const double **psd, const double **psd_weighted)
{
    if (!ws || loc >= ws->last_nloc)
        return 0;
    if (f)
        *f = ws->f;
    if (psd)
        *psd = ws->psd + ws->nf * loc;
    if (psd_weighted)
        *psd_weighted = ws->psdw + ws->nf * loc;
    return ws->nf;
}

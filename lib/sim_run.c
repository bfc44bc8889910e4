/* sim_run.c - the run loop of modal_sim (contract in modal/sim.h): samples
 * from rest, the stepper in between (s->stepper, chosen at create time),
 * outputs formed in blocks of BLOCK samples by one dgemm, and the settling
 * pass. */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_impl.h"

typedef struct run_ctx {
    modal_sim_sample_fn fn;
    void *ctx;
    modal_sim_channel_summary *sum;
    const double *band;   /* settling pass: band per output, else NULL */
    modal_sim_xranges *xr;/* first pass of a settling run, else NULL */
    size_t nlim;          /* samples to run */
    size_t k0;            /* sample index of the block's first column */
} run_ctx;

/* Y = Cout [z; u; u'; r] for the nb buffered samples, then summaries and fn. */
static int flush(modal_sim *s, size_t nb, run_ctx *rc)
{
    if (nb == 0)
        return 0;
    size_t nx = s->ns + 2 * NR + s->mnl, ny = sim_ny(s), no = sim_nsum(s);
    size_t v0 = sim_row(s, 1, 0), a0 = sim_row(s, 2, 0);
    /* the settling pass looks at x alone: its v and a rows are not formed */
    size_t rows = rc->band && !rc->fn ? no : ny;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)rows, (int)nb, (int)nx, 1.0,
                s->Cout, (int)ny, s->Xb, (int)nx, 0.0, s->Yb, (int)ny);
    for (size_t j = 0; j < nb; j++) {
        const double *y = s->Yb + j * ny;
        double t = s->tb[j];
        if (rc->sum && !rc->band) {
            modal_sim_summary_update(rc->sum, y, y + v0, y + a0, no, t);
            if (rc->xr)
                modal_sim_xranges_add(rc->xr, y);
        } else if (rc->band) {
            for (size_t i = 0; i < no; i++)
                if (fabs(y[i] - rc->sum[i].final[0]) > rc->band[i])
                    rc->sum[i].settling_time = t;
        }
        if (rc->fn) {
            int r = rc->fn(rc->ctx, rc->k0 + j, t, y, y + v0, y + a0, no);
            if (r != 0)
                return r;
        }
    }
    rc->k0 += nb;
    return 0;
}

static int run_pass(modal_sim *s, const modal_road *road, run_ctx *rc, modal_error *err)
{
    size_t ns = s->ns, nx = ns + 2 * NR + s->mnl, nb = 0;
    const sim_stepper *step = s->stepper;
    double *z = s->z;
    memset(z, 0, ns * sizeof(double));
    rc->k0 = 0;
    step->begin(s);
    for (size_t k = 0; k < rc->nlim; k++) {
        double t = (double)k * s->dt;
        double *col = s->Xb + nb * nx; /* [z; u; u'; r] of sample k */
        memcpy(col, z, ns * sizeof(double));
        step->sample(s, road, t, col);
        s->tb[nb++] = t;
        if (nb == BLOCK || k + 1 == rc->nlim) {
            int r = flush(s, nb, rc);
            nb = 0;
            if (r != 0)
                return r;
        }
        if (k + 1 == rc->nlim)
            break;
        int st = step->advance(s, road, t, z, col + ns);
        if (st == MODAL_EINPUT && s->opts.nonlinear) /* the only bad input a step finds */
            return modal_error_set(err, st, "sim: the nonlinear response diverges after t=%g s "
                                   "(its state overflows): a softening cubic spring (negative "
                                   "*_stiffness_cubic) driven past its limit, or cubic "
                                   "coefficients too large for this input", t);
        if (st != MODAL_OK)
            return modal_error_set(err, st, "sim: step at t=%g s failed (%s)", t,
                                   modal_strerror(st));
    }
    return MODAL_OK;
}

/* Settling times: a second run over the samples that can hold the last
 * excursion beyond the band (the x ranges of the first pass tell which). */
static int settle_pass(modal_sim *s, const modal_road *road, modal_sim_channel_summary *sum,
                       const modal_sim_xranges *xr, modal_error *err)
{
    double *band = malloc(sim_nsum(s) * sizeof(double));
    if (!band)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    modal_sim_settle_band(sum, sim_nsum(s), band);
    run_ctx rc2 = {NULL, NULL, sum, band, NULL, modal_sim_xranges_extent(xr, sum, band), 0};
    int st = rc2.nlim > 0 ? run_pass(s, road, &rc2, err) : MODAL_OK;
    free(band);
    return st;
}

int modal_sim_run(modal_sim *s, const modal_road *road, modal_sim_sample_fn fn, void *ctx,
                  modal_sim_channel_summary *sum, int settling, modal_error *err)
{
    if (!s || !road)
        return modal_error_set(err, MODAL_EINPUT, "sim: no road");
    if (sum)
        modal_sim_summary_reset(sum, sim_nsum(s));
    settling = settling && sum;
    modal_sim_xranges xr = {0};
    if (settling && modal_sim_xranges_init(&xr, sim_nsum(s), s->nsamp) != MODAL_OK)
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    run_ctx rc = {fn, ctx, sum, NULL, settling ? &xr : NULL, s->nsamp, 0};
    int st = run_pass(s, road, &rc, err);
    if (st == 0 && settling) {
        modal_sim_nl_report rep = s->rep; /* of the whole run, not the settling pass */
        st = settle_pass(s, road, sum, &xr, err);
        s->rep = rep;
    }
    modal_sim_xranges_free(&xr);
    return st;
}

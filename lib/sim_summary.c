/* sim_summary.c - per-channel summaries of a run (contract in modal/sim.h):
 * peaks and final values, and the x ranges of the first pass that bound how
 * far the settling pass has to run (sim_run.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_impl.h"

void modal_sim_summary_reset(modal_sim_channel_summary *sum, size_t nout)
{
    for (size_t i = 0; i < nout; i++) {
        for (int q = 0; q < 3; q++) {
            sum[i].peak[q] = 0.0;
            sum[i].peak_time[q] = 0.0;
            sum[i].final[q] = 0.0;
        }
        sum[i].settling_time = 0.0;
    }
}

void modal_sim_summary_update(modal_sim_channel_summary *sum, const double *x, const double *v,
                              const double *a, size_t no, double t)
{
    const double *y[3] = {x, v, a};
    for (size_t i = 0; i < no; i++)
        for (int q = 0; q < 3; q++) {
            double m = fabs(y[q][i]);
            if (m > sum[i].peak[q]) {
                sum[i].peak[q] = m;
                sum[i].peak_time[q] = t;
            }
            sum[i].final[q] = y[q][i];
        }
}

int modal_sim_xranges_init(modal_sim_xranges *xr, size_t no, size_t nsamp)
{
    memset(xr, 0, sizeof *xr);
    xr->span = 1;
    xr->no = no;
    xr->nsamp = nsamp;
    xr->lo = malloc(XR_CAP * no * sizeof(double));
    xr->hi = malloc(XR_CAP * no * sizeof(double));
    if (!xr->lo || !xr->hi) {
        modal_sim_xranges_free(xr);
        return MODAL_ENOMEM;
    }
    return MODAL_OK;
}

void modal_sim_xranges_free(modal_sim_xranges *xr)
{
    free(xr->lo);
    free(xr->hi);
    xr->lo = xr->hi = NULL;
}

static void xr_merge(modal_sim_xranges *xr)
{
    size_t no = xr->no;
    for (size_t e = 0; e < xr->len / 2; e++)
        for (size_t i = 0; i < no; i++) {
            xr->lo[e * no + i] = fmin(xr->lo[2 * e * no + i], xr->lo[(2 * e + 1) * no + i]);
            xr->hi[e * no + i] = fmax(xr->hi[2 * e * no + i], xr->hi[(2 * e + 1) * no + i]);
        }
    xr->len /= 2;
    xr->span *= 2;
}

void modal_sim_xranges_add(modal_sim_xranges *xr, const double *x)
{
    size_t no = xr->no;
    if (xr->len == 0 || xr->fill == xr->span) {
        if (xr->len == XR_CAP)
            xr_merge(xr);
        memcpy(xr->lo + xr->len * no, x, no * sizeof(double));
        memcpy(xr->hi + xr->len * no, x, no * sizeof(double));
        xr->len++;
        xr->fill = 1;
        return;
    }
    double *lo = xr->lo + (xr->len - 1) * no, *hi = xr->hi + (xr->len - 1) * no;
    for (size_t i = 0; i < no; i++) { /* fmin/fmax are calls, a tenth of a step run */
        double v = x[i];
        lo[i] = v < lo[i] || isnan(lo[i]) ? v : lo[i];
        hi[i] = v > hi[i] || isnan(hi[i]) ? v : hi[i];
    }
    xr->fill++;
}

void modal_sim_settle_band(const modal_sim_channel_summary *sum, size_t no, double *band)
{
    double largest = 0.0;
    for (size_t i = 0; i < no; i++)
        largest = fmax(largest, sum[i].peak[0]);
    /* a channel that only carries rounding noise (roll on equal tracks) is
     * settled from the start: its "peak" says nothing about the motion */
    for (size_t i = 0; i < no; i++)
        band[i] = sum[i].peak[0] <= 1e-9 * largest ? INFINITY : 0.02 * sum[i].peak[0];
}

/* Span e holds an x of output i beyond its band.  Rounding is monotonic:
 * the largest |x - final| of a span is at its lowest or highest x. */
static int span_beyond(const modal_sim_xranges *xr, const modal_sim_channel_summary *sum,
                       const double *band, size_t e, size_t i)
{
    double f = sum[i].final[0];
    size_t no = xr->no;
    return fabs(xr->lo[e * no + i] - f) > band[i] || fabs(xr->hi[e * no + i] - f) > band[i];
}

size_t modal_sim_xranges_last(const modal_sim_xranges *xr, const modal_sim_channel_summary *sum,
                              const double *band, size_t i)
{
    for (size_t e = xr->len; e-- > 0;)
        if (span_beyond(xr, sum, band, e, i))
            return (e + 1) * xr->span < xr->nsamp ? (e + 1) * xr->span : xr->nsamp;
    return 0;
}

size_t modal_sim_xranges_extent(const modal_sim_xranges *xr,
                                const modal_sim_channel_summary *sum, const double *band)
{
    size_t k = 0;
    for (size_t i = 0; i < xr->no; i++) {
        size_t end = modal_sim_xranges_last(xr, sum, band, i);
        k = end > k ? end : k;
    }
    return k;
}

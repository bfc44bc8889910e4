/* sim_run.c - the run loop of modal_sim (contract in modal/sim.h): samples
 * from rest, the stepper in between (s->stepper, chosen at create time),
 * outputs formed in blocks of BLOCK samples by one dgemm, and the settling
 * pass: a second run over the spans of samples that can hold each output's
 * last excursion beyond its band, from points of the first pass where a
 * linear stepper can resume (else from rest). */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_impl.h"

/* Points of the first pass a linear stepper can resume at: z and s->lc at
 * samples 0, every, 2 every, ... (at most RESUME_CAP: when full, every other
 * point goes and `every` doubles). */
#define RESUME_CAP 64
typedef struct resume_points {
    size_t every, len, ns;
    double *z;            /* RESUME_CAP x ns */
    struct lin_cache *lc; /* RESUME_CAP */
} resume_points;

static int resume_init(resume_points *rp, size_t ns)
{
    rp->every = 1;
    rp->len = 0;
    rp->ns = ns;
    rp->z = malloc(RESUME_CAP * ns * sizeof *rp->z);
    rp->lc = malloc(RESUME_CAP * sizeof *rp->lc);
    return rp->z && rp->lc ? MODAL_OK : MODAL_ENOMEM;
}

static void resume_free(resume_points *rp)
{
    free(rp->z);
    free(rp->lc);
}

/* Keep the point of sample k (the state before its column is formed). */
static void resume_keep(resume_points *rp, const modal_sim *s, size_t k)
{
    if (k % rp->every)
        return;
    if (rp->len == RESUME_CAP) {
        for (size_t j = 1; j < RESUME_CAP / 2; j++) {
            memcpy(rp->z + j * rp->ns, rp->z + 2 * j * rp->ns, rp->ns * sizeof *rp->z);
            rp->lc[j] = rp->lc[2 * j];
        }
        rp->len = RESUME_CAP / 2;
        rp->every *= 2;
        if (k % rp->every)
            return;
    }
    memcpy(rp->z + rp->len * rp->ns, s->z, rp->ns * sizeof *rp->z);
    rp->lc[rp->len++] = s->lc;
}

/* The last kept sample at or before k. */
static size_t resume_before(const resume_points *rp, size_t k)
{
    size_t j = k / rp->every;
    return (j < rp->len ? j : rp->len - 1) * rp->every;
}

typedef struct run_ctx {
    modal_sim_sample_fn fn;
    void *ctx;
    modal_sim_channel_summary *sum;
    const double *band;   /* settling pass: band per output, else NULL */
    modal_sim_xranges *xr;/* first pass of a settling run, else NULL */
    resume_points *keep;  /* first pass: the points to keep, or NULL */
    const resume_points *from; /* settling pass: resume at kstart from these */
    size_t kstart, nlim;  /* samples [kstart, nlim) to run */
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
    if (rc->from && rc->kstart > 0) {
        size_t j = rc->kstart / rc->from->every;
        memcpy(z, rc->from->z + j * ns, ns * sizeof(double));
        s->lc = rc->from->lc[j];
    } else {
        memset(z, 0, ns * sizeof(double));
        step->begin(s);
    }
    rc->k0 = rc->kstart;
    for (size_t k = rc->kstart; k < rc->nlim; k++) {
        if (rc->keep)
            resume_keep(rc->keep, s, k);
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

/* One span or a run of them: [start, end) of output i's last span beyond
 * its band. */
typedef struct span_run { size_t start, end; } span_run;

static int cmp_span(const void *a, const void *b)
{
    const span_run *x = a, *y = b;
    return (x->start > y->start) - (x->start < y->start);
}

/* The settling pass over [kstart, nlim). */
static int settle_run(modal_sim *s, const modal_road *road, modal_sim_channel_summary *sum,
                      const double *band, const resume_points *from, size_t kstart,
                      size_t nlim, modal_error *err)
{
    run_ctx rc = {NULL, NULL, sum, band, NULL, NULL, from, kstart, nlim, 0};
    return nlim > kstart ? run_pass(s, road, &rc, err) : MODAL_OK;
}

/* Settling times: a second run over the samples that can hold the last
 * excursion beyond the band (the x ranges of the first pass tell which):
 * from rest up to the last such span of any output, or, with resume points,
 * over each output's last span alone, in order, runs that overlap joined
 * (the paper's step: 1 800 samples instead of 4 400). */
static int settle_pass(modal_sim *s, const modal_road *road, modal_sim_channel_summary *sum,
                       const modal_sim_xranges *xr, const resume_points *from,
                       modal_error *err)
{
    size_t no = sim_nsum(s);
    double *band = malloc(no * sizeof(double));
    span_run *runs = malloc(no * sizeof *runs);
    if (!band || !runs) {
        free(band);
        free(runs);
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    }
    modal_sim_settle_band(sum, no, band);
    int st = MODAL_OK;
    if (!from) {
        st = settle_run(s, road, sum, band, NULL, 0, modal_sim_xranges_extent(xr, sum, band), err);
    } else {
        size_t nr = 0;
        for (size_t i = 0; i < no; i++) {
            size_t end = modal_sim_xranges_last(xr, sum, band, i);
            if (end > 0)
                runs[nr++] = (span_run){(end - 1) / xr->span * xr->span, end};
        }
        qsort(runs, nr, sizeof *runs, cmp_span);
        size_t a = 0, b = 0; /* the run being joined: [a, b) */
        for (size_t r = 0; r < nr && st == MODAL_OK; r++) {
            size_t ra = resume_before(from, runs[r].start);
            if (b > 0 && ra <= b) { /* overlaps or touches: one run */
                b = runs[r].end > b ? runs[r].end : b;
                continue;
            }
            st = settle_run(s, road, sum, band, from, a, b, err);
            a = ra;
            b = runs[r].end;
        }
        if (st == MODAL_OK)
            st = settle_run(s, road, sum, band, from, a, b, err);
    }
    free(band);
    free(runs);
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
    resume_points rp = {0};
    int resume = settling && s->stepper->resumable;
    if ((settling && modal_sim_xranges_init(&xr, sim_nsum(s), s->nsamp) != MODAL_OK) ||
        (resume && resume_init(&rp, s->ns) != MODAL_OK)) {
        modal_sim_xranges_free(&xr);
        resume_free(&rp);
        return modal_error_set(err, MODAL_ENOMEM, "sim: out of memory");
    }
    run_ctx rc = {fn, ctx, sum, NULL, settling ? &xr : NULL, resume ? &rp : NULL, NULL,
                  0, s->nsamp, 0};
    int st = run_pass(s, road, &rc, err);
    if (st == 0 && settling) {
        modal_sim_nl_report rep = s->rep; /* of the whole run, not the settling pass */
        st = settle_pass(s, road, sum, &xr, resume ? &rp : NULL, err);
        s->rep = rep;
    }
    modal_sim_xranges_free(&xr);
    resume_free(&rp);
    return st;
}

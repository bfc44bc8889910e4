/* sim_csv.c - the fast CSV writer of run samples (contract in
 * modal_sim_csv.h). */
#include "modal_sim_csv.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Rows are buffered in chunks of CSV_CHUNK samples.  A full chunk is split:
 * a helper thread (one per writer, woken by a condition variable) formats
 * its first CSV_SPLIT part while the caller formats the rest and goes on
 * simulating into the other value buffer; the chunk is written, in order,
 * when the next one is full or at the end.  The caller's share is smaller
 * because it also runs the simulation.  Small chunks keep the buffers in
 * cache (and page faults few). */
#define CSV_CHUNK 1024
#define CSV_SPLIT 0.7

typedef struct fmt_job {
    const double *vals; /* rows of (t, x..., v..., a...) */
    size_t nrow, ncol, nout;
    char *text;
    size_t len;
} fmt_job;

struct modal_sim_csv {
    FILE *f;
    size_t nout, ncol, nrow;
    double *vals[2];    /* CSV_CHUNK rows each: one filling, one being formatted */
    int cur;            /* the buffer being filled */
    char *text[2];      /* helper's and caller's text of the pending chunk */
    fmt_job job[2];
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int has_thread;     /* the helper runs (else the caller formats everything) */
    int job_ready;      /* helper: job[0] to format */
    int job_done;       /* helper finished job[0] */
    int quit;
    int pending;        /* a chunk is formatted or being formatted */
    int failed;
};
typedef struct modal_sim_csv csv_writer;

static const char digits2[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Powers of ten 10^-330 .. 10^330, filled once (pow is accurate to an ulp,
 * plenty for 10 digits). */
#define P10_OFF 330
static double p10[2 * P10_OFF + 1];

static pthread_once_t p10_once = PTHREAD_ONCE_INIT;

static void p10_fill(void)
{
    for (int k = -P10_OFF; k <= P10_OFF; k++)
        p10[k + P10_OFF] = pow(10.0, k);
}

/* The 10 digits of m (10^9 <= m < 10^10) as d.ddddddddd. */
static char *put_mantissa(char *p, uint64_t m)
{
    char d[10];
    uint32_t hi = (uint32_t)(m / 100000000u), lo = (uint32_t)(m % 100000000u);
    memcpy(d, digits2 + 2 * hi, 2);
    for (int i = 8; i >= 2; i -= 2) {
        uint32_t r = lo % 100u;
        lo /= 100u;
        memcpy(d + i, digits2 + 2 * r, 2);
    }
    *p++ = d[0]; /* all 10 digits: stripping zeros costs 20 % (mispredicted) */
    *p++ = '.';
    memcpy(p, d + 1, 9);
    return p + 9;
}

/* e-03, e+00, e-308: sign and at least two digits. */
static char *put_exponent(char *p, int e)
{
    *p++ = 'e';
    if (e < 0) {
        *p++ = '-';
        e = -e;
    } else {
        *p++ = '+';
    }
    if (e >= 100) {
        *p++ = (char)('0' + e / 100);
        e %= 100;
    }
    *p++ = digits2[2 * e];
    *p++ = digits2[2 * e + 1];
    return p;
}

/* 10 significant digits: -1.234567891e-03, 3.000000000e-01 (0 as "0").
 * (snprintf("%.9e") is 10x slower; the CSV of the paper's run has 850 000
 * numbers.)  Exponent from frexp, digits from a two-digit table. */
static char *fmt_sci(char *p, double x)
{
    if (x == 0.0) {
        *p++ = '0';
        return p;
    }
    if (!isfinite(x)) {
        const char *s = isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
        size_t n = strlen(s);
        memcpy(p, s, n);
        return p + n;
    }
    if (x < 0) {
        *p++ = '-';
        x = -x;
    }
    int eoff = 0;
    if (x < 1e-290) { /* keep 10^(9-e) below the overflow threshold */
        x *= 1e300;
        eoff = -300;
    }
    int e2;
    frexp(x, &e2);
    /* floor(log10 x) or one less: 78913 / 2^18 ~ log10(2); >> floors negatives too */
    int e = ((e2 - 1) * 78913) >> 18;
    e += x >= p10[e + 1 + P10_OFF]; /* branch-free; 10^309.. are inf: false */
    double scaled = x * p10[9 - e + P10_OFF];
    uint64_t m = (uint64_t)(scaled + 0.5);
    if (m >= 10000000000ULL) {
        m = (m + 5) / 10;
        e++;
    } else if (m < 1000000000ULL) {
        m = (uint64_t)(scaled * 10.0 + 0.5);
        e--;
    }
    e += eoff;
    p = put_mantissa(p, m);
    return put_exponent(p, e);
}

/* Time t >= 0 with up to 9 decimals, trailing zeros dropped: 0.218, 25. */
static char *fmt_time(char *p, double t)
{
    uint64_t ns = (uint64_t)llround(t * 1e9), ip = ns / 1000000000ULL;
    unsigned frac = (unsigned)(ns % 1000000000ULL);
    char d[24];
    int n = 0;
    do {
        d[n++] = (char)('0' + ip % 10);
        ip /= 10;
    } while (ip);
    while (n)
        *p++ = d[--n];
    if (frac) {
        *p++ = '.';
        char f[9];
        for (int i = 8; i >= 0; i--) {
            f[i] = (char)('0' + frac % 10);
            frac /= 10;
        }
        int last = 8;
        while (f[last] == '0')
            last--;
        memcpy(p, f, (size_t)last + 1);
        p += last + 1;
    }
    return p;
}

static void *fmt_rows(void *arg)
{
    fmt_job *j = arg;
    char *p = j->text;
    for (size_t r = 0; r < j->nrow; r++) {
        const double *row = j->vals + r * j->ncol;
        const double *x = row + 1, *v = x + j->nout, *a = v + j->nout;
        p = fmt_time(p, row[0]);
        for (size_t i = 0; i < j->nout; i++) {
            *p++ = ',';
            p = fmt_sci(p, x[i]);
            *p++ = ',';
            p = fmt_sci(p, v[i]);
            *p++ = ',';
            p = fmt_sci(p, a[i]);
        }
        *p++ = '\n';
    }
    j->len = (size_t)(p - j->text);
    return NULL;
}

static void *csv_helper(void *arg)
{
    csv_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (!w->job_ready && !w->quit)
            pthread_cond_wait(&w->cv, &w->mu);
        if (w->quit)
            break;
        w->job_ready = 0;
        pthread_mutex_unlock(&w->mu);
        fmt_rows(&w->job[0]);
        pthread_mutex_lock(&w->mu);
        w->job_done = 1;
        pthread_cond_broadcast(&w->cv);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

/* Start the helper thread; without one (any pthread call failing) the
 * caller formats every chunk itself. */
static void csv_start_helper(csv_writer *w)
{
    if (pthread_mutex_init(&w->mu, NULL) != 0)
        return;
    if (pthread_cond_init(&w->cv, NULL) == 0) {
        w->has_thread = pthread_create(&w->th, NULL, csv_helper, w) == 0;
        if (!w->has_thread)
            pthread_cond_destroy(&w->cv);
    }
    if (!w->has_thread)
        pthread_mutex_destroy(&w->mu);
}

static void csv_header(csv_writer *w, const char *const *names)
{
    FILE *f = w->f;
    if (fputs("time_s", f) == EOF)
        w->failed = 1;
    for (size_t i = 0; i < w->nout; i++)
        if (fprintf(f, ",%s_x,%s_v,%s_a", names[i], names[i], names[i]) < 0)
            w->failed = 1;
    if (fputc('\n', f) == EOF)
        w->failed = 1;
}

/* Longest text of one number (-1.234567891e-308) plus comma, generously. */
#define CSV_MAXFIELD 24

modal_sim_csv *modal_sim_csv_create(FILE *f, const char *const *names, size_t nout)
{
    if (!f || nout == 0)
        return NULL;
    pthread_once(&p10_once, p10_fill);
    csv_writer *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->f = f;
    w->nout = nout;
    w->ncol = 1 + 3 * nout;
    w->vals[0] = malloc(CSV_CHUNK * w->ncol * sizeof(double));
    w->vals[1] = malloc(CSV_CHUNK * w->ncol * sizeof(double));
    size_t rowlen = w->ncol * CSV_MAXFIELD + 2;
    w->text[0] = malloc((size_t)(CSV_SPLIT * CSV_CHUNK + 2) * rowlen);
    w->text[1] = malloc((size_t)((1.0 - CSV_SPLIT) * CSV_CHUNK + 2) * rowlen);
    if (!w->vals[0] || !w->vals[1] || !w->text[0] || !w->text[1]) {
        modal_sim_csv_destroy(w);
        return NULL;
    }
    csv_start_helper(w);
    if (names)
        csv_header(w, names);
    return w;
}

void modal_sim_csv_destroy(modal_sim_csv *w)
{
    if (!w)
        return;
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        w->quit = 1;
        pthread_cond_broadcast(&w->cv);
        pthread_mutex_unlock(&w->mu);
        pthread_join(w->th, NULL);
        pthread_cond_destroy(&w->cv);
        pthread_mutex_destroy(&w->mu);
    }
    free(w->vals[0]);
    free(w->vals[1]);
    free(w->text[0]);
    free(w->text[1]);
    free(w);
}

/* Wait for the pending chunk and write it. */
static void csv_drain(csv_writer *w)
{
    if (!w->pending)
        return;
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        while (!w->job_done)
            pthread_cond_wait(&w->cv, &w->mu);
        pthread_mutex_unlock(&w->mu);
    }
    for (int k = 0; k < 2; k++)
        if (w->job[k].len && fwrite(w->job[k].text, 1, w->job[k].len, w->f) != w->job[k].len)
            w->failed = 1;
    w->pending = 0;
}

/* Hand the filled buffer over: helper formats the first part, the caller
 * the rest; the next rows go to the other buffer. */
static void csv_dispatch(csv_writer *w, int wait)
{
    csv_drain(w);
    if (w->nrow == 0)
        return;
    const double *v = w->vals[w->cur];
    size_t h = (size_t)(CSV_SPLIT * (double)w->nrow);
    w->job[0] = (fmt_job){v, h, w->ncol, w->nout, w->text[0], 0};
    w->job[1] = (fmt_job){v + h * w->ncol, w->nrow - h, w->ncol, w->nout, w->text[1], 0};
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        w->job_done = 0;
        w->job_ready = 1;
        pthread_cond_broadcast(&w->cv);
        pthread_mutex_unlock(&w->mu);
    } else {
        fmt_rows(&w->job[0]);
    }
    fmt_rows(&w->job[1]);
    w->pending = 1;
    w->cur ^= 1;
    w->nrow = 0;
    if (wait)
        csv_drain(w);
}

static void csv_flush(csv_writer *w) { csv_dispatch(w, 1); }

int modal_sim_csv_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                         const double *a, size_t nout)
{
    (void)k;
    csv_writer *w = ctx;
    if (nout != w->nout)
        return 1;
    double *row = w->vals[w->cur] + w->nrow * w->ncol;
    row[0] = t;
    memcpy(row + 1, x, nout * sizeof(double));
    memcpy(row + 1 + nout, v, nout * sizeof(double));
    memcpy(row + 1 + 2 * nout, a, nout * sizeof(double));
    if (++w->nrow == CSV_CHUNK)
        csv_dispatch(w, 0);
    return w->failed;
}

int modal_sim_csv_finish(modal_sim_csv *w)
{
    csv_flush(w);
    if (fflush(w->f) != 0)
        w->failed = 1;
    return w->failed ? MODAL_EIO : MODAL_OK;
}

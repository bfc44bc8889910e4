/* sim_csv.c - the fast CSV writer of run samples (contract in
 * modal/sim_csv.h). */
#include "modal/sim_csv.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "thread_impl.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

/* Rows are buffered in chunks of CSV_CHUNK samples, in a ring of CSV_SLOTS
 * slots.  A helper thread (one per writer) formats the filled chunks and
 * writes them, in order: the write() into the page cache costs about as
 * much as the formatting, so both go off the simulating thread.  When the
 * helper falls behind (CSV_BEHIND chunks not yet written) the caller
 * formats the chunk it has just filled itself, which balances the two
 * threads whatever the simulation costs.  Small chunks keep the buffers in
 * cache (and page faults few). */
#define CSV_CHUNK 256
#define CSV_SLOTS 4
#define CSV_BEHIND 2

enum { SLOT_FREE, SLOT_FILLED, SLOT_BUSY, SLOT_DONE }; /* BUSY: being formatted */

typedef struct csv_slot {
    double *vals; /* rows of (t, x..., v..., a...) */
    size_t nrow;
    char *text;
    size_t len;
    int state;    /* under mu with a helper */
} csv_slot;

struct modal_sim_csv {
    FILE *f;
    size_t nout, ncol;  /* ncol: 1 + 3 nout values, rounded up to even (the row stride) */
    unsigned char *value_only; /* nout: 1 writes x alone (a force), else x, v, a */
    csv_slot slot[CSV_SLOTS];
    size_t nfill;       /* chunks handed over; the caller fills chunk nfill */
    size_t nwritten;    /* chunks written (under mu) */
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int has_thread;     /* the helper runs (else the caller does everything) */
    int quit;
    int failed;         /* errno of the first failed write, 0 if none (under mu) */
    int failed_seen;    /* the caller's copy */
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

/* The exponent texts e-330 .. e+330, filled once with p10. */
typedef struct exp_text {
    char s[6];
    unsigned char len;
} exp_text;
static exp_text exps[2 * P10_OFF + 1];

static void tables_fill(void)
{
    p10_fill();
    for (int e = -P10_OFF; e <= P10_OFF; e++) {
        char b[8];
        char *q = put_exponent(b, e);
        exp_text *t = &exps[e + P10_OFF];
        memset(t->s, 0, sizeof t->s);
        memcpy(t->s, b, (size_t)(q - b));
        t->len = (unsigned char)(q - b);
    }
}

/* 10 significant digits: -1.234567891e-03, 3.000000000e-01 (0 as "0").
 * (snprintf("%.9e") is 10x slower; the CSV of the paper's run has 850 000
 * numbers.)  Exponent from the bits, digits from a two-digit table, the
 * exponent's text from a table: ~9 ns a number. */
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
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    *p = '-';
    p += bits >> 63;
    x = fabs(x);
    int eoff = 0;
    if (x < 1e-290) { /* keep 10^(9-e) below the overflow threshold */
        x *= 1e300;
        eoff = -300;
        memcpy(&bits, &x, sizeof bits);
    }
    int e2 = (int)((bits >> 52) & 0x7ff) - 1022; /* frexp's exponent (x is normal) */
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
    /* d.ddddddddd, all 10 digits (stripping zeros costs 20 %: mispredicted) */
    uint32_t hi = (uint32_t)(m / 100000000u), lo = (uint32_t)(m % 100000000u);
    uint32_t a = lo / 10000u, b = lo % 10000u;
    p[0] = digits2[2 * hi];
    p[1] = '.';
    p[2] = digits2[2 * hi + 1];
    memcpy(p + 3, digits2 + 2 * (a / 100u), 2);
    memcpy(p + 5, digits2 + 2 * (a % 100u), 2);
    memcpy(p + 7, digits2 + 2 * (b / 100u), 2);
    memcpy(p + 9, digits2 + 2 * (b % 100u), 2);
    const exp_text *t = &exps[e + P10_OFF];
    memcpy(p + 11, t->s, sizeof t->s);
    return p + 11 + t->len;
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

/* Format the rows of a chunk into its text. */
static void fmt_chunk(csv_slot *c, size_t ncol, size_t nout, const unsigned char *value_only)
{
    char *p = c->text;
    for (size_t r = 0; r < c->nrow; r++) {
        const double *row = c->vals + r * ncol;
        const double *x = row + 1, *v = x + nout, *a = v + nout;
        p = fmt_time(p, row[0]);
        for (size_t i = 0; i < nout; i++) {
            *p++ = ',';
            p = fmt_sci(p, x[i]);
            if (value_only[i])
                continue;
            *p++ = ',';
            p = fmt_sci(p, v[i]);
            *p++ = ',';
            p = fmt_sci(p, a[i]);
        }
        *p++ = '\n';
    }
    c->len = (size_t)(p - c->text);
}

/* 0, or the errno of a failed write (EIO if it set none). */
static int write_chunk(csv_writer *w, const csv_slot *c)
{
    if (!c->len || fwrite(c->text, 1, c->len, w->f) == c->len)
        return 0;
    return errno ? errno : EIO;
}

/* The helper: chunks in order; format the filled ones, write the
 * formatted ones (its own or the caller's). */
static void *csv_helper(void *arg)
{
    csv_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        csv_slot *c = &w->slot[w->nwritten % CSV_SLOTS];
        while (!w->quit && c->state != SLOT_FILLED && c->state != SLOT_DONE)
            pthread_cond_wait(&w->cv, &w->mu);
        if (w->quit)
            break;
        if (c->state == SLOT_FILLED) {
            c->state = SLOT_BUSY;
            pthread_mutex_unlock(&w->mu);
            fmt_chunk(c, w->ncol, w->nout, w->value_only);
            pthread_mutex_lock(&w->mu);
        }
        pthread_mutex_unlock(&w->mu);
        int bad = write_chunk(w, c);
        pthread_mutex_lock(&w->mu);
        if (!w->failed)
            w->failed = bad;
        c->state = SLOT_FREE;
        w->nwritten++;
        pthread_cond_broadcast(&w->cv);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

/* Start the helper thread; without one (any pthread call failing) the
 * caller formats and writes every chunk itself. */
static void csv_start_helper(csv_writer *w)
{
    if (pthread_mutex_init(&w->mu, NULL) != 0)
        return;
    if (pthread_cond_init(&w->cv, NULL) == 0) {
        w->has_thread = modal_thread_create_beside(&w->th, csv_helper, w) == 0;
        if (!w->has_thread)
            pthread_cond_destroy(&w->cv);
    }
    if (!w->has_thread)
        pthread_mutex_destroy(&w->mu);
}

static void csv_header(csv_writer *w, const char *const *names)
{
    FILE *f = w->f;
    int bad = fputs("time_s", f) == EOF;
    for (size_t i = 0; i < w->nout; i++)
        bad |= (w->value_only[i] ? fprintf(f, ",%s", names[i])
                                 : fprintf(f, ",%s_x,%s_v,%s_a", names[i], names[i], names[i])) < 0;
    bad |= fputc('\n', f) == EOF;
    if (bad)
        w->failed = errno ? errno : EIO;
    w->failed_seen = w->failed;
}

/* Longest text of one number (-1.234567891e-308) plus comma, generously. */
#define CSV_MAXFIELD 24

modal_sim_csv *modal_sim_csv_create(FILE *f, const char *const *names, size_t nout)
{
    return modal_sim_csv_create_values(f, names, nout, NULL);
}

modal_sim_csv *modal_sim_csv_create_values(FILE *f, const char *const *names, size_t nout,
                                           const unsigned char *value_only)
{
    if (!f || nout == 0)
        return NULL;
    pthread_once(&p10_once, tables_fill);
    csv_writer *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->f = f;
    w->nout = nout;
    w->value_only = calloc(nout, 1);
    if (!w->value_only) {
        free(w);
        return NULL;
    }
    if (value_only)
        memcpy(w->value_only, value_only, nout);
    w->ncol = (1 + 3 * nout + 1) & ~(size_t)1;
    size_t rowlen = w->ncol * CSV_MAXFIELD + 2;
    for (int k = 0; k < CSV_SLOTS; k++) {
        w->slot[k].vals = malloc(CSV_CHUNK * w->ncol * sizeof(double));
        w->slot[k].text = malloc(CSV_CHUNK * rowlen);
        if (!w->slot[k].vals || !w->slot[k].text) {
            modal_sim_csv_destroy(w);
            return NULL;
        }
    }
    if (names)
        csv_header(w, names);
    csv_start_helper(w);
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
    for (int k = 0; k < CSV_SLOTS; k++) {
        free(w->slot[k].vals);
        free(w->slot[k].text);
    }
    free(w->value_only);
    free(w);
}

/* The rows go to the helper's core.  Streaming stores keep them out of this
 * core's cache, so that refilling a slot the helper has read needs no
 * ownership request to the other core: `modal step` spent 2-3 ms of its 25 s
 * run on those.  A whole row at a time (rows start 16-byte aligned): a line
 * written partly by ordinary stores would be fetched after all.  Without a
 * helper, or for rows longer than STREAM_MAX, ordinary stores. */
#define STREAM_MAX 128

static void put_row(double *row, size_t ncol, double t, const double *x, const double *v,
                    const double *a, size_t nout, int streamed)
{
#ifdef __SSE2__
    if (streamed && ncol <= STREAM_MAX) {
        double tmp[STREAM_MAX];
        tmp[0] = t;
        memcpy(tmp + 1, x, nout * sizeof *tmp);
        memcpy(tmp + 1 + nout, v, nout * sizeof *tmp);
        memcpy(tmp + 1 + 2 * nout, a, nout * sizeof *tmp);
        if (ncol > 1 + 3 * nout)
            tmp[ncol - 1] = 0.0; /* the pad to an even stride */
        for (size_t i = 0; i < ncol; i += 2)
            _mm_stream_pd(row + i, _mm_loadu_pd(tmp + i));
        return;
    }
#else
    (void)streamed;
#endif
    row[0] = t;
    memcpy(row + 1, x, nout * sizeof *row);
    memcpy(row + 1 + nout, v, nout * sizeof *row);
    memcpy(row + 1 + 2 * nout, a, nout * sizeof *row);
}

/* Streamed rows are ordered before the slot changes hands. */
static void stream_fence(void)
{
#ifdef __SSE2__
    _mm_sfence();
#endif
}

/* Hand the filled chunk over (formatting it here if the helper is behind,
 * or `self`) and wait until the next slot is free. */
static void csv_submit(csv_writer *w, int self)
{
    csv_slot *c = &w->slot[w->nfill % CSV_SLOTS];
    stream_fence();
    if (!w->has_thread) {
        fmt_chunk(c, w->ncol, w->nout, w->value_only);
        if (!w->failed)
            w->failed = write_chunk(w, c);
        w->failed_seen = w->failed;
        c->nrow = 0;
        return;
    }
    pthread_mutex_lock(&w->mu);
    if (self || w->nfill - w->nwritten >= CSV_BEHIND) {
        c->state = SLOT_BUSY;
        pthread_mutex_unlock(&w->mu);
        fmt_chunk(c, w->ncol, w->nout, w->value_only);
        pthread_mutex_lock(&w->mu);
        c->state = SLOT_DONE;
    } else {
        c->state = SLOT_FILLED;
    }
    pthread_cond_broadcast(&w->cv);
    w->nfill++;
    csv_slot *next = &w->slot[w->nfill % CSV_SLOTS];
    while (next->state != SLOT_FREE)
        pthread_cond_wait(&w->cv, &w->mu);
    next->nrow = 0;
    w->failed_seen = w->failed;
    pthread_mutex_unlock(&w->mu);
}

int modal_sim_csv_sample(void *ctx, size_t k, double t, const double *x, const double *v,
                         const double *a, size_t nout)
{
    (void)k;
    csv_writer *w = ctx;
    if (nout != w->nout)
        return 1;
    csv_slot *c = &w->slot[w->nfill % CSV_SLOTS];
    double *row = c->vals + c->nrow * w->ncol;
    put_row(row, w->ncol, t, x, v, a, nout, w->has_thread);
    if (++c->nrow == CSV_CHUNK)
        csv_submit(w, 0);
    return w->failed_seen != 0;
}

/* The last (partial) chunk, then wait until the helper wrote everything. */
int modal_sim_csv_finish(modal_sim_csv *w)
{
    if (w->slot[w->nfill % CSV_SLOTS].nrow > 0)
        csv_submit(w, 1);
    if (w->has_thread) {
        pthread_mutex_lock(&w->mu);
        while (w->nwritten != w->nfill)
            pthread_cond_wait(&w->cv, &w->mu);
        w->failed_seen = w->failed;
        pthread_mutex_unlock(&w->mu);
    }
    if (fflush(w->f) != 0 && !w->failed_seen)
        w->failed_seen = errno ? errno : EIO;
    return w->failed_seen ? MODAL_EIO : MODAL_OK;
}

int modal_sim_csv_errno(const modal_sim_csv *w)
{
    return w ? w->failed_seen : 0;
}

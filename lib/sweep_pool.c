/* sweep_pool.c - options of a sweep on a pool of POSIX threads, rows handed
 * to the caller in option order (contract in modal/sweep.h). */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "modal/sweep.h"

#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "thread_impl.h"

enum { SLOT_EMPTY = 0, SLOT_DONE = 1, SLOT_FAILED = 2 };

typedef struct pool {
    const modal_params *base;
    const modal_sweep_axis *axes;
    size_t naxes;
    const modal_sweep_opts *opts;
    const atomic_int *stop;
    size_t end;              /* one past the last option */
    size_t window;           /* rows in flight at most */
    pthread_mutex_t mu;
    pthread_cond_t done_cv;  /* a slot was filled or a worker left */
    pthread_cond_t space_cv; /* a slot was emptied or quit was set */
    size_t next;             /* next option to take */
    size_t emitted;          /* options handed to the callback */
    size_t ready;            /* options before this one are all evaluated */
    size_t wake_at;          /* the collector sleeps until ready reaches this */
    size_t running;          /* workers still in their loop */
    int quit;
    modal_sweep_result *slot; /* window slots, option k in slot k % window */
    int *state;
    int *status;
    modal_error *errs;
} pool;

typedef struct worker {
    pool *pl;
    modal_sweep_ws *ws;
    modal_params *params;    /* the base set; each option overwrites the axes */
    pthread_t tid;
    int started;
} worker;

static int stop_requested(const pool *pl)
{
    return pl->stop && atomic_load(pl->stop);
}

/* One option into r; the same code for one thread or many. */
static int eval_option(const pool *pl, modal_params *params, modal_sweep_ws *ws, size_t k,
                       modal_sweep_result *r, modal_error *err)
{
    int st = modal_sweep_option_apply(params, pl->axes, pl->naxes, k, err);
    if (st == MODAL_OK)
        st = modal_sweep_evaluate(params, pl->opts, ws, r, err);
    r->index = k;
    modal_sweep_option_values(pl->axes, pl->naxes, k, r->value);
    for (size_t a = pl->naxes; a < MODAL_SWEEP_MAXAXES; a++)
        r->value[a] = NAN;
    return st;
}

static void *worker_main(void *arg)
{
    worker *w = arg;
    pool *pl = w->pl;
    for (;;) {
        pthread_mutex_lock(&pl->mu);
        while (!pl->quit && pl->next < pl->end && pl->next >= pl->emitted + pl->window &&
               !stop_requested(pl))
            pthread_cond_wait(&pl->space_cv, &pl->mu);
        if (pl->quit || pl->next >= pl->end || stop_requested(pl)) {
            pthread_mutex_unlock(&pl->mu);
            break;
        }
        size_t k = pl->next++;
        pthread_mutex_unlock(&pl->mu);

        size_t s = k % pl->window;
        modal_sweep_result r;
        modal_error e;
        modal_error_clear(&e);
        int st = eval_option(pl, w->params, w->ws, k, &r, &e);

        pthread_mutex_lock(&pl->mu);
        pl->slot[s] = r;
        pl->status[s] = st;
        pl->errs[s] = e;
        pl->state[s] = st == MODAL_OK ? SLOT_DONE : SLOT_FAILED;
        while (pl->ready < pl->end && pl->state[pl->ready % pl->window] != SLOT_EMPTY)
            pl->ready++;
        /* wake the collector for a batch of rows, not for each one: on this
         * kind of machine a sleep and wake-up per row cost 8 % of the CPU */
        if (pl->ready >= pl->wake_at || st != MODAL_OK)
            pthread_cond_broadcast(&pl->done_cv);
        pthread_mutex_unlock(&pl->mu);
    }
    pthread_mutex_lock(&pl->mu);
    pl->running--;
    pthread_cond_broadcast(&pl->done_cv);
    pthread_mutex_unlock(&pl->mu);
    return NULL;
}

/* Deliver rows in order until done, a failure, a stop, or the callback says stop. */
static int pool_collect(pool *pl, size_t first, modal_sweep_row_fn fn, void *ctx,
                        modal_error *err)
{
    for (size_t k = first; k < pl->end; k++) {
        size_t s = k % pl->window;
        pthread_mutex_lock(&pl->mu);
        if (pl->state[s] == SLOT_EMPTY) {
            size_t batch = pl->window / 2;
            pl->wake_at = pl->end - k > batch ? k + batch : pl->end;
        }
        while (pl->state[s] == SLOT_EMPTY && pl->running > 0)
            pthread_cond_wait(&pl->done_cv, &pl->mu);
        int state = pl->state[s];
        modal_sweep_result r = pl->slot[s];
        int st = pl->status[s];
        if (state == SLOT_FAILED && err)
            *err = pl->errs[s];
        pl->state[s] = SLOT_EMPTY;
        pl->emitted = k + 1;
        pthread_cond_broadcast(&pl->space_cv);
        pthread_mutex_unlock(&pl->mu);
        if (state == SLOT_EMPTY)
            return modal_error_set(err, MODAL_EINTERRUPTED, "sweep interrupted");
        if (state == SLOT_FAILED)
            return st;
        if (fn && fn(ctx, &r) != 0)
            return modal_error_set(err, MODAL_EINTERRUPTED, "sweep stopped");
    }
    return MODAL_OK;
}

static void pool_free(pool *pl)
{
    free(pl->slot);
    free(pl->state);
    free(pl->status);
    free(pl->errs);
}

static int pool_alloc(pool *pl, size_t nthreads)
{
    pl->window = 16 * nthreads + 32; /* room for a batch while a batch is collected */
    pl->slot = calloc(pl->window, sizeof *pl->slot);
    pl->state = calloc(pl->window, sizeof *pl->state);
    pl->status = calloc(pl->window, sizeof *pl->status);
    pl->errs = calloc(pl->window, sizeof *pl->errs);
    return (pl->slot && pl->state && pl->status && pl->errs) ? MODAL_OK : MODAL_ENOMEM;
}

/* Workers' own workspaces and parameter copies. */
static int workers_create(worker *w, size_t nw, pool *pl, modal_error *err)
{
    for (size_t i = 0; i < nw; i++) {
        w[i].pl = pl;
        w[i].ws = modal_sweep_ws_create(pl->opts, err);
        if (!w[i].ws)
            return err && err->status != MODAL_OK ? err->status : MODAL_ENOMEM;
        w[i].params = modal_params_clone(pl->base);
        if (!w[i].params)
            return modal_error_set(err, MODAL_ENOMEM, "out of memory for the sweep");
    }
    return MODAL_OK;
}

static void workers_destroy(worker *w, size_t nw)
{
    for (size_t i = 0; w && i < nw; i++) {
        modal_sweep_ws_destroy(w[i].ws);
        modal_params_destroy(w[i].params);
    }
    free(w);
}

/* The serial path: the caller's thread evaluates and delivers in turn. */
static int run_serial(pool *pl, worker *w, size_t first, modal_sweep_row_fn fn, void *ctx,
                      modal_error *err)
{
    for (size_t k = first; k < pl->end; k++) {
        if (stop_requested(pl))
            return modal_error_set(err, MODAL_EINTERRUPTED, "sweep interrupted");
        modal_sweep_result r;
        int st = eval_option(pl, w->params, w->ws, k, &r, err);
        if (st != MODAL_OK)
            return st;
        if (fn && fn(ctx, &r) != 0)
            return modal_error_set(err, MODAL_EINTERRUPTED, "sweep stopped");
    }
    return MODAL_OK;
}

static size_t thread_count(const modal_sweep_opts *o, size_t count)
{
    long n = o->nthreads;
    cpu_set_t set; /* the cores this process may use (taskset, Slurm cpusets) */
    if (n <= 0 && sched_getaffinity(0, sizeof set, &set) == 0)
        n = CPU_COUNT(&set);
    if (n <= 0)
        n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    if (n > 64)
        n = 64;
    return (size_t)n < count ? (size_t)n : (count ? count : 1);
}

static int run_threads(pool *pl, worker *w, size_t nw, size_t first, modal_sweep_row_fn fn,
                       void *ctx, modal_error *err)
{
    int st = MODAL_OK;
    pthread_mutex_init(&pl->mu, NULL);
    pthread_cond_init(&pl->done_cv, NULL);
    pthread_cond_init(&pl->space_cv, NULL);
    for (size_t i = 0; i < nw; i++) {
        pthread_mutex_lock(&pl->mu);
        pl->running++;
        pthread_mutex_unlock(&pl->mu);
        if (modal_thread_create(&w[i].tid, worker_main, &w[i]) != 0) { /* signals blocked */
            pthread_mutex_lock(&pl->mu);
            pl->running--;
            pthread_mutex_unlock(&pl->mu);
            break;
        }
        w[i].started = 1;
    }
    if (!w[0].started)
        st = modal_error_set(err, MODAL_EINTERNAL, "could not start a worker thread");
    else
        st = pool_collect(pl, first, fn, ctx, err);
    pthread_mutex_lock(&pl->mu);
    pl->quit = 1;
    pthread_cond_broadcast(&pl->space_cv);
    pthread_mutex_unlock(&pl->mu);
    for (size_t i = 0; i < nw; i++)
        if (w[i].started)
            pthread_join(w[i].tid, NULL);
    pthread_cond_destroy(&pl->space_cv);
    pthread_cond_destroy(&pl->done_cv);
    pthread_mutex_destroy(&pl->mu);
    return st;
}

int modal_sweep_run(const modal_params *base, const modal_sweep_axis *axes, size_t naxes,
                    size_t first, size_t count, const modal_sweep_opts *o,
                    modal_sweep_row_fn fn, void *ctx, const atomic_int *stop,
                    modal_error *err)
{
    size_t total = modal_sweep_noptions(axes, naxes);
    if (!base || !o || total == 0 || first > total || count > total - first)
        return modal_error_set(err, MODAL_EINPUT, "sweep: bad option range");
    if (count == 0)
        return MODAL_OK;
    pool pl;
    memset(&pl, 0, sizeof pl);
    pl.base = base;
    pl.axes = axes;
    pl.naxes = naxes;
    pl.opts = o;
    pl.stop = stop;
    pl.end = first + count;
    pl.next = first;
    pl.emitted = first;
    pl.ready = first;
    size_t nw = thread_count(o, count);
    worker *w = calloc(nw, sizeof *w);
    int st = w ? pool_alloc(&pl, nw) : MODAL_ENOMEM;
    if (st != MODAL_OK)
        st = modal_error_set(err, st, "out of memory for the sweep");
    else
        st = workers_create(w, nw, &pl, err);
    if (st == MODAL_OK)
        st = nw == 1 ? run_serial(&pl, w, first, fn, ctx, err)
                     : run_threads(&pl, w, nw, first, fn, ctx, err);
    workers_destroy(w, nw);
    pool_free(&pl);
    return st;
}

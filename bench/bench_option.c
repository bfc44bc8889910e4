/* bench_option.c - the cost of one sweep option: the exact path
 * (modal_sweep_evaluate with the fast path switched off, sweep_impl.h)
 * against lib/fastride.c, which the sweep now takes where it applies, part by
 * part, the alternatives that were measured and not taken, and whole sweeps
 * on one and two threads.  `make bench-option`.
 *
 *   bench_option [params.ini] [--options N] [--grid N] [--repeat R] [--no-today]
 *                [--only LINE]
 *
 * Every time is the median over the options of a sweep of one key (N values,
 * default 300) after one warm-up option; the sweeps are timed --repeat times
 * (median).  Wall clock (CLOCK_MONOTONIC), one OpenBLAS thread per worker.
 * For instruction counts run one line under callgrind, counting inside the
 * timed function only (divide by options + 1, the warm-up):
 *   valgrind --tool=callgrind --toggle-collect=time_variant \
 *       build/bench/bench_option --options 20 --only 7
 * The numbers of the prototype are checked against the exact path on the way
 * (a_w relative difference, frequencies printed as %.10g): the program exits
 * 1 if they differ by more than 1e-6.
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fastride_impl.h"
#include "sweep_impl.h"
#include "bench_util.h"
#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/model.h"
#include "modal/modes.h"
#include "modal/params.h"
#include "modal/sweep.h"

void openblas_set_num_threads(int num_threads);

#define MAXCH MODAL_FASTRIDE_MAXCH
#define GD0 256e-6
#define WAV 2.0
#define SPEED 20.0

typedef struct cfg {
    const char *params_path;
    int options, grid, repeat, today;
    int only;        /* >= 0: that line of the table only (for callgrind) */
    modal_params *base;
} cfg;

static void die(const char *what, const modal_error *err)
{
    fprintf(stderr, "bench_option: %s: %s\n", what, err && err->msg[0] ? err->msg : "failed");
    exit(1);
}

/* ---- channels ----------------------------------------------------------- */

/* Today's figures and the ride figures of issue 10. */
static size_t ride_channels(const modal_model *m, modal_fastride_channel *ch)
{
    size_t n = modal_fastride_sweep_channels(m, ch);
    return n + modal_fastride_ride_channels(m, ch + n);
}

/* ---- one option, part by part ------------------------------------------------ */

typedef struct variant {
    const char *name;
    const char *key;     /* swept key */
    double lo, hi;
    int road_case;
    int method;          /* fastride flags, or -1: another path (see what) */
    int what;            /* 0 sweep channels, 1 ride channels, 2 none (frequencies only),
                            3 model only, 4 today's modal_sweep_evaluate, 5 sym-half
                            modal path, 6 modal_modes_create_undamped, 7 modal_modes_create,
                            8 modal_comfort_evaluate */
} variant;

static double key_value(const variant *v, int i, int n)
{
    return v->lo + (v->hi - v->lo) * (double)i / (double)(n > 1 ? n - 1 : 1);
}

/* The sym-half alternative through the existing modal path: the half as a
 * model, modal_modes_create (dsygvd 20 + dgeev 40 + V^-1) and
 * modal_comfort_evaluate on it. */
static void half_modal(const modal_model *m, modal_comfort_ws *cw, modal_error *err)
{
    int coord[39], loc[2 * MODAL_NSEATS];
    modal_model *h = modal_fastride_half_model(m, 0, coord, err);
    if (!h)
        die("half model", err);
    size_t nl = 0;
    for (int a = 1; a <= 2; a++) { /* seat1, seat2, head1, head2 carry all four */
        char name[16];
        snprintf(name, sizeof name, "seat%d", a);
        loc[nl++] = coord[modal_model_output_index(m, name)];
        snprintf(name, sizeof name, "head%d", a);
        loc[nl++] = coord[modal_model_output_index(m, name)];
    }
    modal_modes *md = modal_modes_create(h, err);
    modal_comfort_result cr[4];
    if (!md || modal_comfort_evaluate(h, md, loc, nl, GD0, WAV, SPEED, cr, cw, err) != MODAL_OK)
        die("half modal path", err);
    modal_modes_destroy(md);
    modal_model_destroy(h);
}

/* Not inlined: callgrind counts inside it (--toggle-collect=time_variant). */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static double time_variant(const cfg *c, const variant *v)
{
    modal_error err;
    modal_comfort_opts co;
    modal_comfort_opts_default(&co);
    co.road_case = v->road_case;
    modal_fastride_ws *ws = modal_fastride_ws_create(&co, &err);
    modal_comfort_ws *cw = modal_comfort_ws_create(39, 2 * MODAL_NSEATS, &co);
    modal_sweep_opts so;
    modal_sweep_opts_default(&so);
    so.speed = SPEED;
    so.comfort = co;
    modal_sweep_ws *sw = modal_sweep_ws_create(&so, &err);
    modal_sweep_ws_set_fast(sw, 0); /* the exact path, as before the fast one */
    modal_params *p = modal_params_clone(c->base);
    double *t = malloc((size_t)c->options * sizeof *t);
    if (!ws || !cw || !sw || !p || !t)
        die("workspaces", &err);
    if (v->method >= 0)
        modal_fastride_set_method(ws, v->method);
    for (int i = -1; i < c->options; i++) { /* i = -1: warm-up */
        if (modal_params_set(p, v->key, key_value(v, i < 0 ? 0 : i, c->options), &err))
            die(v->key, &err);
        double t0 = now(), t1 = t0;
        if (v->what == 4) {
            modal_sweep_result r;
            if (modal_sweep_evaluate(p, &so, sw, &r, &err) != MODAL_OK)
                die("modal_sweep_evaluate", &err);
        } else {
            modal_model *m = modal_model_create(p, &err);
            if (!m)
                die("model", &err);
            modal_fastride_channel ch[MAXCH];
            size_t nch = v->what == 0 ? modal_fastride_sweep_channels(m, ch) : v->what == 1 ? ride_channels(m, ch) : 0;
            modal_fastride_result r;
            modal_modes *md = NULL;
            int loc[2 * MODAL_NSEATS];
            modal_comfort_result cr[2 * MODAL_NSEATS];
            switch (v->what) {
            case 0: case 1: case 2:
                if (modal_fastride_evaluate(ws, m, ch, nch, GD0, WAV, SPEED, &r, &err) != MODAL_OK)
                    die("fastride", &err);
                break;
            case 5:
                half_modal(m, cw, &err);
                break;
            case 6:
                md = modal_modes_create_undamped(m, &err);
                break;
            case 7: case 8:
                md = modal_modes_create(m, &err);
                if (v->what == 8) {
                    nch = modal_fastride_sweep_channels(m, ch);
                    for (size_t l = 0; l < nch; l++)
                        loc[l] = ch[l].row.dof[0];
                    t0 = now(); /* the integral alone */
                    if (modal_comfort_evaluate(m, md, loc, nch, GD0, WAV, SPEED, cr, cw, &err))
                        die("comfort", &err);
                }
                break;
            default:
                break;
            }
            t1 = now();
            modal_modes_destroy(md);
            modal_model_destroy(m);
        }
        if (i >= 0)
            t[i] = (v->what == 4 ? now() : t1) - t0;
    }
    double med = median(t, c->options);
    free(t);
    modal_params_destroy(p);
    modal_sweep_ws_destroy(sw);
    modal_comfort_ws_destroy(cw);
    modal_fastride_ws_destroy(ws);
    return med;
}

/* ---- agreement with the exact path --------------------------------------------- */

static int agreement(const cfg *c, const char *key, double lo, double hi, int road_case)
{
    modal_error err;
    modal_sweep_opts so;
    modal_sweep_opts_default(&so);
    so.speed = SPEED;
    so.comfort.road_case = road_case;
    modal_sweep_ws *sw = modal_sweep_ws_create(&so, &err);
    modal_sweep_ws_set_fast(sw, 0); /* the exact path, as before the fast one */
    modal_fastride_ws *ws = modal_fastride_ws_create(&so.comfort, &err);
    modal_params *p = modal_params_clone(c->base);
    if (!sw || !ws || !p)
        die("workspaces", &err);
    double worst = 0.0;
    int fdiff = 0, n = c->options, split = 0;
    for (int i = 0; i < n; i++) {
        variant v = {"", key, lo, hi, road_case, 0, 0};
        modal_params_set(p, key, key_value(&v, i, n), &err);
        modal_sweep_result r;
        if (modal_sweep_evaluate(p, &so, sw, &r, &err) != MODAL_OK)
            die("modal_sweep_evaluate", &err);
        modal_model *m = modal_model_create(p, &err);
        modal_fastride_channel ch[MAXCH];
        size_t nch = modal_fastride_sweep_channels(m, ch);
        modal_fastride_result f;
        if (modal_fastride_evaluate(ws, m, ch, nch, so.gd0, so.waviness, SPEED, &f, &err))
            die("fastride", &err);
        split += f.split;
        for (size_t l = 0; l < nch; l++) {
            int d = ch[l].row.dof[0];
            double want = NAN;
            for (int a = 0; a < MODAL_NSEATS; a++) {
                char name[16];
                snprintf(name, sizeof name, "seat%d", a + 1);
                if (modal_model_output_index(m, name) == d)
                    want = r.aw_seat[a];
                snprintf(name, sizeof name, "head%d", a + 1);
                if (modal_model_output_index(m, name) == d)
                    want = r.aw_head[a];
            }
            worst = fmax(worst, fabs(f.value[l] / want - 1.0));
        }
        double fw[3] = {r.f_bounce_hz, r.f_seat_hz, r.f_head_hz};
        double fg[3] = {f.f_bounce_hz, f.f_seat_hz, f.f_head_hz};
        for (int k = 0; k < 3; k++) {
            char a[40], b[40];
            snprintf(a, sizeof a, "%.10g", fw[k]);
            snprintf(b, sizeof b, "%.10g", fg[k]);
            fdiff += strcmp(a, b) != 0;
        }
        modal_model_destroy(m);
    }
    printf("  %-22s %-9s %4d options (%3d on halves): a_w max rel. difference %.1e, "
           "frequencies differing in %%.10g: %d of %d\n", key,
           road_case ? "indep." : "same", n, split, worst, fdiff, 3 * n);
    modal_params_destroy(p);
    modal_fastride_ws_destroy(ws);
    modal_sweep_ws_destroy(sw);
    return worst <= 1e-6 ? 0 : 1;
}

/* ---- whole sweeps on threads ------------------------------------------------------- */

#define NOUT (2 * MODAL_NSEATS + 3) /* a_w of seats and heads, frequencies */

typedef struct job {
    const cfg *c;
    const char *key[2];
    double lo[2], hi[2];
    int n[2];        /* values per key (n[1] = 1: one key) */
    int first, count;/* options of this worker */
    double *out;     /* NOUT per option of the whole sweep */
} job;

static void *worker(void *arg)
{
    job *j = arg;
    modal_error err;
    modal_comfort_opts co;
    modal_comfort_opts_default(&co);
    modal_fastride_ws *ws = modal_fastride_ws_create(&co, &err);
    modal_params *p = modal_params_clone(j->c->base);
    if (!ws || !p)
        die("worker", &err);
    for (int k = j->first; k < j->first + j->count; k++) {
        int i0 = k / j->n[1], i1 = k % j->n[1];
        for (int a = 0; a < 2 && j->key[a]; a++) {
            int i = a ? i1 : i0, n = j->n[a];
            modal_params_set(p, j->key[a], j->lo[a] + (j->hi[a] - j->lo[a]) * i / (n > 1 ? n - 1 : 1),
                             &err);
        }
        modal_model *m = modal_model_create(p, &err);
        modal_fastride_channel ch[MAXCH];
        size_t nch = m ? modal_fastride_sweep_channels(m, ch) : 0;
        modal_fastride_result r;
        if (!m || modal_fastride_evaluate(ws, m, ch, nch, GD0, WAV, SPEED, &r, &err))
            die("sweep option", &err);
        double *o = j->out + (size_t)k * NOUT;
        for (size_t l = 0; l < NOUT; l++)
            o[l] = l < nch ? r.value[l] : NAN;
        o[NOUT - 3] = r.f_bounce_hz;
        o[NOUT - 2] = r.f_seat_hz;
        o[NOUT - 1] = r.f_head_hz;
        modal_model_destroy(m);
    }
    modal_params_destroy(p);
    modal_fastride_ws_destroy(ws);
    return NULL;
}

static double sweep_time(const cfg *c, const job *proto, int threads, double *out)
{
    double *t = malloc((size_t)c->repeat * sizeof *t);
    int total = proto->n[0] * proto->n[1];
    for (int r = 0; r < c->repeat; r++) {
        job j[2];
        pthread_t th[2];
        double t0 = now();
        for (int w = 0; w < threads; w++) {
            j[w] = *proto;
            j[w].out = out;
            j[w].first = total * w / threads;
            j[w].count = total * (w + 1) / threads - j[w].first;
            if (pthread_create(&th[w], NULL, worker, &j[w]) != 0)
                die("pthread_create", NULL);
        }
        for (int w = 0; w < threads; w++)
            pthread_join(th[w], NULL);
        t[r] = now() - t0;
    }
    double med = median(t, c->repeat);
    free(t);
    return med;
}

static void sweeps(const cfg *c)
{
    job seat = {c, {"seat.stiffness", NULL}, {8000.0, 0.0}, {30000.0, 0.0}, {1000, 1}, 0, 0, NULL};
    job grid = {c, {"seat.stiffness", "seat.damping"}, {8000.0, 100.0}, {30000.0, 1500.0},
                {c->grid, c->grid}, 0, 0, NULL};
    job asym = seat;
    asym.key[0] = "seat.2.stiffness";
    const struct { const char *name; job *j; } s[] = {
        {"1000-option seat sweep (seat.stiffness)", &seat},
        {"1000-option asymmetric sweep (seat.2.stiffness)", &asym},
        {"two-key grid (seat.stiffness x seat.damping)", &grid},
    };
    printf("\nwhole sweeps, prototype (parameters set, model built, frequencies, a_w at 4 seats "
           "and 4 heads), median of %d:\n", c->repeat);
    for (size_t k = 0; k < sizeof s / sizeof s[0]; k++) {
        int n = s[k].j->n[0] * s[k].j->n[1];
        double *o1 = malloc((size_t)n * NOUT * sizeof *o1), *o2 = malloc((size_t)n * NOUT * sizeof *o2);
        if (!o1 || !o2)
            die("sweep rows", NULL);
        double t1 = sweep_time(c, s[k].j, 1, o1), t2 = sweep_time(c, s[k].j, 2, o2);
        printf("  %-50s %6d options: 1 thread %7.3f s, 2 threads %7.3f s (x%.2f)%s\n", s[k].name,
               n, t1, t2, t1 / t2,
               memcmp(o1, o2, (size_t)n * NOUT * sizeof *o1) == 0 ? ", rows identical"
                                                                  : ", ROWS DIFFER");
        free(o1);
        free(o2);
    }
}

/* ---- main --------------------------------------------------------------------------- */

static void parse_args(int argc, char **argv, cfg *c)
{
    c->params_path = NULL;
    c->options = 300;
    c->grid = 100;
    c->repeat = 3;
    c->today = 1;
    c->only = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--options") && i + 1 < argc)
            c->options = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--grid") && i + 1 < argc)
            c->grid = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--repeat") && i + 1 < argc)
            c->repeat = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--no-today"))
            c->today = 0;
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            c->only = atoi(argv[++i]);
        else if (argv[i][0] != '-')
            c->params_path = argv[i];
        else {
            fprintf(stderr, "usage: bench_option [params.ini] [--options N] [--grid N] "
                            "[--repeat R] [--no-today] [--only LINE]\n");
            exit(2);
        }
    }
    if (c->options < 3 || c->grid < 1 || c->repeat < 1) {
        fprintf(stderr, "bench_option: --options >= 3, --grid >= 1, --repeat >= 1\n");
        exit(2);
    }
}

int main(int argc, char **argv)
{
    openblas_set_num_threads(1);
    cfg c;
    parse_args(argc, argv, &c);
    modal_error err;
    c.base = modal_params_create();
    if (!c.base || (c.params_path && modal_params_load_file(c.base, c.params_path, &err)))
        die("parameters", &err);
    const variant vs[] = {
        {"exact path: modal_sweep_evaluate (model, dsygvd 39, dgeev 78, V^-1, FRF)", "seat.stiffness", 8000, 30000, 0, -1, 4},
        {"  of it: modal_modes_create_undamped (dsygvd 39 + labels)", "seat.stiffness", 8000, 30000, 0, -1, 6},
        {"  of it: modal_modes_create (+ dgeev 78, V^-1, matching)", "seat.stiffness", 8000, 30000, 0, -1, 7},
        {"  of it: modal_comfort_evaluate (modal FRF, 1025 points)", "seat.stiffness", 8000, 30000, 0, -1, 8},
        {"not taken: symmetric half by the modal path (dgeev 40)", "seat.stiffness", 8000, 30000, 0, -1, 5},
        {"model only (modal_model_create)", "seat.stiffness", 8000, 30000, 0, -1, 3},
        {"prototype: frequencies only (split, dsygvd 20 + 19)", "seat.stiffness", 8000, 30000, 0, 0, 2},
        {"prototype: frequencies + seat/head a_w", "seat.stiffness", 8000, 30000, 0, 0, 0},
        {"prototype: + ride figures (floor, roll, pitch, travel, tyre)", "seat.stiffness", 8000, 30000, 0, 0, 1},
        {"prototype: seat/head a_w, independent tracks", "seat.stiffness", 8000, 30000, 1, 0, 0},
        {"prototype: seat/head a_w, frequencies of dsygvd 39", "seat.stiffness", 8000, 30000, 0, MODAL_FASTRIDE_FULLMODES, 0},
        {"prototype: seat/head a_w, whole model (no split)", "seat.stiffness", 8000, 30000, 0, MODAL_FASTRIDE_NOSPLIT, 0},
        {"prototype: seat/head a_w, asymmetric (seat.2.stiffness)", "seat.2.stiffness", 8000, 30000, 0, 0, 0},
        {"prototype: seat/head a_w, occupant varied (tables rebuilt)", "occupant.pelvis_mass", 20, 35, 0, 0, 0},
        {"prototype: seat/head a_w, occupant tables by direct solves", "occupant.pelvis_mass", 20, 35, 0, MODAL_FASTRIDE_LEAF_DIRECT, 0},
    };
    char load[64] = "?";
    FILE *la = fopen("/proc/loadavg", "r");
    if (la) {
        if (!fgets(load, sizeof load, la))
            snprintf(load, sizeof load, "?");
        load[strcspn(load, "\n")] = '\0';
        fclose(la);
    }
    printf("bench_option: %s, %d options per line, median wall time per option "
           "(one thread; /proc/loadavg at start: %s)\n",
           c.params_path ? c.params_path : "the paper's vehicle", c.options, load);
    for (size_t k = 0; k < sizeof vs / sizeof vs[0]; k++) {
        if ((!c.today && vs[k].method < 0 && vs[k].what != 3) || (c.only >= 0 && (size_t)c.only != k))
            continue;
        printf("  %2zu %-65s %8.1f us\n", k, vs[k].name, 1e6 * time_variant(&c, &vs[k]));
        fflush(stdout);
    }
    if (c.only >= 0)
        return 0;
    printf("\nagreement with modal_sweep_evaluate (a_w of modal comfort, frequencies of modal modes):\n");
    int bad = 0;
    if (c.today) {
        bad |= agreement(&c, "seat.stiffness", 500, 100000, 0);
        bad |= agreement(&c, "seat.stiffness", 500, 100000, 1);
        bad |= agreement(&c, "seat.2.stiffness", 500, 100000, 0);
        bad |= agreement(&c, "occupant.cushion_damping", 5, 3000, 1);
    }
    sweeps(&c);
    modal_params_destroy(c.base);
    return bad;
}

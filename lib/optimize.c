/* optimize.c - a constrained optimum within bounds: a coarse grid, then
 * NLopt's COBYLA on the unit box (contract in modal/optimize.h). */
#include "modal/optimize.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

#define NMAX MODAL_OPTIMIZE_MAXVARS
#define MMAX MODAL_OPTIMIZE_MAXCONS
#define MAX_LEVELS 9

void modal_optimize_opts_default(modal_optimize_opts *o)
{
    o->rtol = 1e-4;
    o->max_evals = 200;
    o->levels = 0;
    o->active_tol = 1e-3;
    o->bound_tol = 1e-4;
    o->stop = NULL;
}

const char *modal_optimize_stop_text(int stop)
{
    static const char *const text[] = {
        "converged: the criterion changed by less than the relative tolerance",
        "the evaluation budget is used up (the tolerance was not reached)",
        "interrupted: the best feasible point so far",
        "no further progress possible in floating point",
    };
    return stop >= 0 && stop < (int)(sizeof text / sizeof text[0]) ? text[stop] : NULL;
}

/* The search state shared with NLopt's callbacks. */
typedef struct search {
    const modal_optimize_problem *p;
    const modal_optimize_opts *o;
    modal_optimize_result *res;
    modal_error *err;
    int status;                  /* the first failure, or MODAL_OK */
    double worst;                /* largest g of res's point */
    double fscale;               /* |f| at the start */
    double u_last[NMAX], f_last, g_last[MMAX];
    int have_last;
    nlopt_opt opt;
} search;

static double largest(const double *g, size_t m)
{
    double w = -INFINITY;
    for (size_t i = 0; i < m; i++)
        w = fmax(w, g[i]);
    return m ? w : 0.0;
}

/* Keep x if it is the best so far: feasible and lower, or (while nothing
 * is feasible) less infeasible. */
static void record(search *s, const double *x, double f, const double *g)
{
    modal_optimize_result *r = s->res;
    double worst = largest(g, s->p->m);
    int feasible = worst <= 0.0;
    int better = r->evals == 1 || (feasible && (!r->feasible || f < r->f)) ||
                 (!feasible && !r->feasible && worst < s->worst);
    if (!better)
        return;
    memcpy(r->x, x, s->p->n * sizeof *x);
    memcpy(r->g, g, s->p->m * sizeof *g);
    r->f = f;
    r->feasible = feasible;
    s->worst = worst;
}

/* One evaluation at u (the unit box); the result in s->f_last, s->g_last. */
static int evaluate(search *s, const double *u)
{
    const modal_optimize_problem *p = s->p;
    if (s->status != MODAL_OK)
        return s->status;
    if (s->o->stop && atomic_load(s->o->stop))
        return s->status = modal_error_set(s->err, MODAL_EINTERRUPTED, "optimization "
                                           "interrupted after %zu evaluations", s->res->evals);
    double x[NMAX];
    for (size_t j = 0; j < p->n; j++) {
        double t = fmin(1.0, fmax(0.0, u[j]));
        x[j] = t == 1.0 ? p->hi[j] : p->lo[j] + t * (p->hi[j] - p->lo[j]);
        s->u_last[j] = u[j];
    }
    s->have_last = 0;
    int st = p->eval(p->ctx, x, &s->f_last, s->g_last, s->err);
    if (st != MODAL_OK)
        return s->status = st;
    int bad = isnan(s->f_last);
    for (size_t i = 0; i < p->m; i++)
        bad |= isnan(s->g_last[i]);
    if (bad)
        return s->status = modal_error_set(s->err, MODAL_EINPUT, "the criterion or a "
                                           "constraint has no value (NaN) at evaluation %zu",
                                           s->res->evals + 1);
    s->res->evals++;
    s->have_last = 1;
    record(s, x, s->f_last, s->g_last);
    return MODAL_OK;
}

/* NLopt asks for f, then for the constraints at the same point: one
 * evaluation serves both. */
static int evaluate_cached(search *s, const double *u)
{
    if (s->have_last && memcmp(u, s->u_last, s->p->n * sizeof *u) == 0)
        return MODAL_OK;
    return evaluate(s, u);
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad;
    search *s = data;
    if (evaluate_cached(s, u) != MODAL_OK) {
        nlopt_force_stop(s->opt);
        return HUGE_VAL;
    }
    return s->f_last / s->fscale;
}

static void constraints(unsigned m, double *out, unsigned n, const double *u, double *grad,
                        void *data)
{
    (void)n;
    (void)grad;
    search *s = data;
    int st = evaluate_cached(s, u);
    for (unsigned i = 0; i < m; i++)
        out[i] = st == MODAL_OK ? s->g_last[i] : HUGE_VAL;
    if (st != MODAL_OK)
        nlopt_force_stop(s->opt);
}

static size_t default_levels(size_t n)
{
    return n <= 3 ? 3 : n <= 6 ? 2 : 1;
}

static int check(const modal_optimize_problem *p, const modal_optimize_opts *o, size_t levels,
                 size_t *grid, modal_error *err)
{
    if (!p || !p->eval || !p->lo || !p->hi || p->n < 1 || p->n > NMAX || p->m > MMAX)
        return modal_error_set(err, MODAL_EINPUT, "optimize: %zu variables and %zu "
                               "constraints, expected 1 to %d and at most %d",
                               p ? p->n : 0, p ? p->m : 0, NMAX, MMAX);
    for (size_t j = 0; j < p->n; j++)
        if (!isfinite(p->lo[j]) || !isfinite(p->hi[j]) || !(p->lo[j] < p->hi[j]))
            return modal_error_set(err, MODAL_EINPUT, "optimize: bounds of variable %zu "
                                   "[%g, %g]: expected finite lo < hi", j + 1, p->lo[j],
                                   p->hi[j]);
    if (!(o->rtol > 0.0) || !(o->rtol < 1.0) || !(o->active_tol >= 0.0) ||
        !(o->bound_tol >= 0.0) || levels < 1 || levels > MAX_LEVELS)
        return modal_error_set(err, MODAL_EINPUT, "optimize: tolerance %g: expected 0 < "
                               "tolerance < 1 (and grid levels 1 to %d)", o->rtol, MAX_LEVELS);
    *grid = 1;
    for (size_t j = 0; j < p->n && *grid < o->max_evals; j++)
        *grid *= levels;
    if (*grid >= o->max_evals)
        return modal_error_set(err, MODAL_EINPUT, "optimize: max evaluations %zu: expected "
                               "more than the %zu points of the start grid (%zu per variable)",
                               o->max_evals, *grid, levels);
    return MODAL_OK;
}

/* The grid: point k has level (k / L^j) % L in variable j. */
static int run_grid(search *s, size_t levels, size_t grid)
{
    double u[NMAX];
    for (size_t k = 0; k < grid; k++) {
        size_t rest = k;
        for (size_t j = 0; j < s->p->n; j++) {
            size_t d = rest % levels;
            rest /= levels;
            u[j] = levels == 1 ? 0.5 : (double)d / (double)(levels - 1);
        }
        int st = evaluate(s, u);
        if (st != MODAL_OK)
            return st;
    }
    return MODAL_OK;
}

static int stop_of(nlopt_result r, int *stop)
{
    switch (r) {
    case NLOPT_SUCCESS: case NLOPT_STOPVAL_REACHED: case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
        *stop = MODAL_OPTIMIZE_CONVERGED;
        return 1;
    case NLOPT_MAXEVAL_REACHED: case NLOPT_MAXTIME_REACHED:
        *stop = MODAL_OPTIMIZE_MAX_EVALS;
        return 1;
    case NLOPT_ROUNDOFF_LIMITED:
        *stop = MODAL_OPTIMIZE_ROUNDOFF;
        return 1;
    default:
        return 0;
    }
}

/* COBYLA from the best grid point. */
static int run_cobyla(search *s, size_t levels, size_t grid)
{
    const modal_optimize_problem *p = s->p;
    modal_optimize_result *r = s->res;
    double u[NMAX], fmin_u = 0.0;
    for (size_t j = 0; j < p->n; j++)
        u[j] = (r->x[j] - p->lo[j]) / (p->hi[j] - p->lo[j]);
    s->fscale = fabs(r->f) > 0.0 && isfinite(r->f) ? fabs(r->f) : 1.0;
    s->opt = nlopt_create(NLOPT_LN_COBYLA, (unsigned)p->n);
    if (!s->opt)
        return modal_error_set(s->err, MODAL_ENOMEM, "out of memory for NLopt");
    nlopt_result nr = nlopt_set_lower_bounds1(s->opt, 0.0);
    if (nr > 0)
        nr = nlopt_set_upper_bounds1(s->opt, 1.0);
    if (nr > 0)
        nr = nlopt_set_min_objective(s->opt, objective, s);
    if (nr > 0 && p->m > 0)
        nr = nlopt_add_inequality_mconstraint(s->opt, (unsigned)p->m, constraints, s, NULL);
    if (nr > 0)
        nr = nlopt_set_ftol_rel(s->opt, s->o->rtol);
    if (nr > 0)
        nr = nlopt_set_xtol_abs1(s->opt, 1e-7);
    if (nr > 0)
        nr = nlopt_set_maxeval(s->opt, (int)(s->o->max_evals - grid));
    if (nr > 0)
        nr = nlopt_set_initial_step1(s->opt, levels >= 2 ? 0.5 / (double)(levels - 1) : 0.25);
    if (nr > 0)
        nr = nlopt_optimize(s->opt, u, &fmin_u);
    nlopt_destroy(s->opt);
    s->opt = NULL;
    r->nlopt_result = (int)nr;
    const char *name = nlopt_result_to_string(nr);
    snprintf(r->nlopt_text, sizeof r->nlopt_text, "%s", name ? name : "UNKNOWN");
    if (s->status != MODAL_OK)
        return s->status;
    if (!stop_of(nr, &r->stop))
        return modal_error_set(s->err, MODAL_EINTERNAL, "NLopt COBYLA failed: %s",
                               r->nlopt_text);
    return MODAL_OK;
}

/* Where the point lies: on a bound, and which constraints are active. */
static void describe(const search *s)
{
    const modal_optimize_problem *p = s->p;
    modal_optimize_result *r = s->res;
    for (size_t j = 0; j < p->n; j++) {
        double u = (r->x[j] - p->lo[j]) / (p->hi[j] - p->lo[j]);
        r->on_bound[j] = u <= s->o->bound_tol ? -1 : u >= 1.0 - s->o->bound_tol ? 1 : 0;
    }
    for (size_t i = 0; i < p->m; i++)
        r->active[i] = r->g[i] <= 0.0 && r->g[i] >= -s->o->active_tol;
}

int modal_optimize_run(const modal_optimize_problem *p, const modal_optimize_opts *o,
                       modal_optimize_result *res, modal_error *err)
{
    modal_optimize_opts defaults;
    if (!o) {
        modal_optimize_opts_default(&defaults);
        o = &defaults;
    }
    if (!res)
        return modal_error_set(err, MODAL_EINPUT, "optimize: missing result");
    memset(res, 0, sizeof *res);
    size_t levels = o->levels ? o->levels : default_levels(p ? p->n : 0), grid = 0;
    int st = check(p, o, levels, &grid, err);
    if (st != MODAL_OK)
        return st;
    search s;
    memset(&s, 0, sizeof s);
    s.p = p;
    s.o = o;
    s.res = res;
    s.err = err;
    res->levels = levels;
    st = run_grid(&s, levels, grid);
    res->grid_evals = res->evals;
    if (st == MODAL_OK)
        st = run_cobyla(&s, levels, grid);
    if (st == MODAL_EINTERRUPTED)
        res->stop = MODAL_OPTIMIZE_INTERRUPTED;
    if (res->evals > 0)
        describe(&s);
    return st;
}

/* test_optimize.c - the optimization driver (modal/optimize.h) on problems
 * whose optimum is known in closed form: a quadratic whose optimum lies on
 * a linear constraint (the constraint active), one whose optimum lies on a
 * corner of the bounds, an interior optimum in three variables, a
 * maximized criterion, an infeasible problem (the least infeasible point),
 * the evaluation budget, the stop flag, failing and NaN evaluations, and
 * bad problems. */
#include <string.h>

#include "test_util.h"
#include "modal/optimize.h"

typedef struct quad {
    double c[3];     /* f = sum (x_j - c_j)^2 */
    int constrained; /* g = x0 + x1 - 2 <= 0 */
    int fail_at;     /* evaluation that fails (0: none) */
    int nan_at;
    size_t calls;
    atomic_int *stop_at_call; /* set the flag at call 5 */
    size_t n;
} quad;

static int quad_eval(void *ctx, const double *x, double *f, double *g, modal_error *err)
{
    quad *q = ctx;
    q->calls++;
    if (q->fail_at && (int)q->calls == q->fail_at)
        return modal_error_set(err, MODAL_EINPUT, "evaluation %zu failed", q->calls);
    if (q->stop_at_call && q->calls == 5)
        atomic_store(q->stop_at_call, 1);
    *f = 0.0;
    for (size_t j = 0; j < q->n; j++)
        *f += (x[j] - q->c[j]) * (x[j] - q->c[j]);
    if (q->nan_at && (int)q->calls == q->nan_at)
        *f = NAN;
    if (q->constrained)
        g[0] = x[0] + x[1] - 2.0;
    return MODAL_OK;
}

static int run(quad *q, size_t n, const double *lo, const double *hi, size_t m,
               const modal_optimize_opts *o, modal_optimize_result *r, modal_error *err)
{
    modal_optimize_problem p = {n, lo, hi, m, quad_eval, q};
    q->n = n;
    return modal_optimize_run(&p, o, r, err);
}

/* min (x-2)^2 + (y-1)^2 s.t. x + y <= 2: the optimum (1.5, 0.5) on the
 * constraint, f = 0.5. */
static void test_optimum_on_constraint(void **state)
{
    (void)state;
    quad q = {{2.0, 1.0, 0.0}, 1, 0, 0, 0, NULL, 0};
    static const double lo[] = {-5, -5, 0}, hi[] = {5, 5, 1};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    o.rtol = 1e-8;
    modal_optimize_result r;
    modal_error err;
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_OK);
    assert_true(r.feasible && r.g[0] <= 0.0);
    assert_close(r.x[0], 1.5, 1e-3);
    assert_close(r.x[1], 0.5, 1e-3);
    assert_close(r.f, 0.5, 1e-4 * 0.5 + 1e-6);
    assert_int_equal(r.active[0], 1);
    assert_int_equal(r.on_bound[0], 0);
    assert_int_equal(r.on_bound[1], 0);
    assert_int_equal(r.stop, MODAL_OPTIMIZE_CONVERGED);
    assert_int_equal(r.levels, 3);
    assert_int_equal(r.grid_evals, 9);
    assert_int_equal(r.evals, q.calls);
    assert_true(r.evals > r.grid_evals && r.evals <= o.max_evals);
    assert_non_null(modal_optimize_stop_text(r.stop));
    assert_true(r.nlopt_text[0] != '\0');
}

/* min (x-3)^2 + (y+1)^2 on [0,2] x [0,2]: the corner (2, 0), f = 2. */
static void test_optimum_on_bound(void **state)
{
    (void)state;
    quad q = {{3.0, -1.0, 0.0}, 0, 0, 0, 0, NULL, 0};
    static const double lo[] = {0, 0}, hi[] = {2, 2};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    modal_optimize_result r;
    modal_error err;
    assert_int_equal(run(&q, 2, lo, hi, 0, &o, &r, &err), MODAL_OK);
    assert_true(r.feasible);
    assert_close(r.x[0], 2.0, 1e-9);
    assert_close(r.x[1], 0.0, 1e-9);
    assert_rel(r.f, 2.0, o.rtol);
    assert_int_equal(r.on_bound[0], 1);
    assert_int_equal(r.on_bound[1], -1);
}

/* An interior optimum in three variables, within the tolerance; maximizing
 * -f is the caller's sign. */
static void test_interior_three(void **state)
{
    (void)state;
    quad q = {{0.3, -0.2, 0.7}, 0, 0, 0, 0, NULL, 0};
    static const double lo[] = {-1, -1, -1}, hi[] = {1, 1, 1};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    o.rtol = 1e-10;
    o.max_evals = 400;
    modal_optimize_result r;
    modal_error err;
    assert_int_equal(run(&q, 3, lo, hi, 0, &o, &r, &err), MODAL_OK);
    assert_int_equal(r.grid_evals, 27);
    for (int j = 0; j < 3; j++) {
        assert_close(r.x[j], q.c[j], 1e-3);
        assert_int_equal(r.on_bound[j], 0);
    }
    assert_true(r.f < 1e-6);
}

/* x + y <= 2 cannot be met on [3,4] x [3,4]: the least infeasible point
 * (3, 3), g = 4, feasible 0. */
static void test_infeasible(void **state)
{
    (void)state;
    quad q = {{5.0, 5.0, 0.0}, 1, 0, 0, 0, NULL, 0};
    static const double lo[] = {3, 3}, hi[] = {4, 4};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    modal_optimize_result r;
    modal_error err;
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_OK);
    assert_false(r.feasible);
    assert_close(r.x[0], 3.0, 1e-9);
    assert_close(r.x[1], 3.0, 1e-9);
    assert_close(r.g[0], 4.0, 1e-9);
    assert_int_equal(r.active[0], 0);
}

/* The budget, the stop flag, a failing and a NaN evaluation. */
static void test_budget_stop_failures(void **state)
{
    (void)state;
    static const double lo[] = {-5, -5}, hi[] = {5, 5};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    modal_optimize_result r;
    modal_error err;
    quad q = {{2.0, 1.0, 0.0}, 1, 0, 0, 0, NULL, 0};
    o.rtol = 1e-12;
    o.max_evals = 14;
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_OK);
    assert_int_equal(r.evals, 14);
    assert_int_equal(r.stop, MODAL_OPTIMIZE_MAX_EVALS);
    assert_true(r.feasible);

    o.max_evals = 9; /* no room after the 3 x 3 grid */
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "max evaluations 9"));

    modal_optimize_opts_default(&o);
    static atomic_int flag;
    atomic_store(&flag, 0);
    o.stop = &flag;
    q.calls = 0;
    q.stop_at_call = &flag;
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_EINTERRUPTED);
    assert_int_equal(r.evals, 5); /* the evaluation that saw the flag is kept */
    assert_int_equal(r.stop, MODAL_OPTIMIZE_INTERRUPTED);
    assert_true(r.feasible); /* the best of the first five grid points */
    q.stop_at_call = NULL;
    o.stop = NULL;

    q.calls = 0;
    q.fail_at = 12; /* inside the COBYLA run */
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "evaluation 12 failed"));
    assert_int_equal(r.evals, 11);
    q.fail_at = 0;
    q.calls = 0;
    q.nan_at = 3;
    assert_int_equal(run(&q, 2, lo, hi, 1, &o, &r, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "no value (NaN)"));
}

static void test_bad_problems(void **state)
{
    (void)state;
    quad q = {{0, 0, 0}, 0, 0, 0, 0, NULL, 0};
    static const double lo[] = {1, 0}, hi[] = {0, 1};
    modal_optimize_opts o;
    modal_optimize_opts_default(&o);
    modal_optimize_result r;
    modal_error err;
    assert_int_equal(run(&q, 2, lo, hi, 0, &o, &r, &err), MODAL_EINPUT);
    assert_non_null(strstr(err.msg, "bounds of variable 1 [1, 0]"));
    assert_int_equal(run(&q, 0, lo, hi, 0, &o, &r, &err), MODAL_EINPUT);
    static const double lo2[] = {0, 0}, hi2[] = {1, 1};
    o.rtol = 0.0;
    assert_int_equal(run(&q, 2, lo2, hi2, 0, &o, &r, &err), MODAL_EINPUT);
    assert_int_equal(q.calls, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_optimum_on_constraint),
        cmocka_unit_test(test_optimum_on_bound),
        cmocka_unit_test(test_interior_three),
        cmocka_unit_test(test_infeasible),
        cmocka_unit_test(test_budget_stop_failures),
        cmocka_unit_test(test_bad_problems),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* choice.c - constraints on sweep criteria and Pareto marking (contract in
 * modal/choice.h). */
#include "modal/choice.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal/parse.h"
#include "modal/sweep.h"

#define MAX_DIM 16

/* ---- constraints -------------------------------------------------------- */

/* [a, b) without the blanks around it into buf; -1 if empty or too long. */
static int trimmed(const char *a, const char *b, char *buf, size_t cap)
{
    while (a < b && (*a == ' ' || *a == '\t'))
        a++;
    while (b > a && (b[-1] == ' ' || b[-1] == '\t'))
        b--;
    size_t len = (size_t)(b - a);
    if (len == 0 || len >= cap)
        return -1;
    memcpy(buf, a, len);
    buf[len] = '\0';
    return 0;
}

int modal_constraint_parse(const char *text, modal_constraint *c, modal_error *err)
{
    static const char form[] = "expected CRIT<=VALUE or CRIT>=VALUE, e.g. "
                               "seat_travel_rms_max<=0.01";
    if (!text || !c)
        return modal_error_set(err, MODAL_EINPUT, "constraint: missing");
    const char *le = strstr(text, "<="), *ge = strstr(text, ">=");
    const char *op = le && (!ge || le < ge) ? le : ge;
    char name[64], num[64];
    if (!op || trimmed(text, op, name, sizeof name) != 0 ||
        trimmed(op + 2, op + 2 + strlen(op + 2), num, sizeof num) != 0)
        return modal_error_set(err, MODAL_EINPUT, "constraint '%s': %s", text, form);
    int crit = modal_sweep_criterion_lookup(name);
    if (crit < 0)
    {
        char hint[128];
        return modal_error_set(err, MODAL_EINPUT, "constraint '%s': unknown criterion '%s' "
                               "(%s)", text, name,
                               modal_did_you_mean(hint, sizeof hint,
                                                  modal_sweep_criterion_suggest(name)));
    }
    double v = 0.0;
    int fault = modal_parse_double(num, &v);
    if (fault != MODAL_NUMBER_OK)
        return modal_error_set(err, MODAL_EINPUT, "constraint '%s': bound '%s': expected a "
                               "finite number%s%s%s", text, num,
                               fault == MODAL_NUMBER_SYNTAX ? "" : " (",
                               fault == MODAL_NUMBER_SYNTAX ? "" : modal_number_fault_text(fault),
                               fault == MODAL_NUMBER_SYNTAX ? "" : ")");
    c->crit = crit;
    c->op = op == le ? MODAL_CONSTRAINT_LE : MODAL_CONSTRAINT_GE;
    c->bound = v;
    return MODAL_OK;
}

const char *modal_constraint_format(const modal_constraint *c, char *buf, size_t cap)
{
    const char *name = modal_sweep_criterion_name(c->crit);
    const char *op = c->op == MODAL_CONSTRAINT_GE ? ">=" : "<=";
    /* the fewest digits that read back to the same double */
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, cap, "%s%s%.*g", name ? name : "?", op, digits, c->bound);
        const char *num = strstr(buf, op);
        if (num && strtod(num + 2, NULL) == c->bound)
            break;
    }
    return buf;
}

int modal_constraint_met(const modal_constraint *c, double value)
{
    if (isnan(value))
        return 0;
    return c->op == MODAL_CONSTRAINT_GE ? value >= c->bound : value <= c->bound;
}

double modal_constraint_margin(const modal_constraint *c, double value)
{
    double d = c->op == MODAL_CONSTRAINT_GE ? c->bound - value : value - c->bound;
    return c->bound != 0.0 ? d / fabs(c->bound) : d;
}

double modal_constraint_violation(const modal_constraint *c, double value)
{
    if (isnan(value))
        return INFINITY;
    if (modal_constraint_met(c, value))
        return 0.0;
    return fmax(0.0, modal_constraint_margin(c, value));
}

/* ---- Pareto marking ------------------------------------------------------------ */

typedef struct point {
    const double *v;
    const int *maximize;
    size_t dim, index;
} point;

/* Criterion j of p, oriented so that lower is better. */
static double oriented(const point *p, size_t j)
{
    return p->maximize && p->maximize[j] ? -p->v[j] : p->v[j];
}

/* Lexicographic order of the oriented criteria; equal points by index, so
 * that the order does not depend on qsort. */
static int by_criteria(const void *a, const void *b)
{
    const point *p = a, *q = b;
    for (size_t j = 0; j < p->dim; j++) {
        double x = oriented(p, j), y = oriented(q, j);
        if (x != y)
            return x < y ? -1 : 1;
    }
    return (p->index > q->index) - (p->index < q->index);
}

/* p dominates q: no worse anywhere, better somewhere. */
static int dominates(const point *p, const point *q)
{
    int better = 0;
    for (size_t j = 0; j < p->dim; j++) {
        double x = oriented(p, j), y = oriented(q, j);
        if (x > y)
            return 0;
        better |= x < y;
    }
    return better;
}

static int is_candidate(const double *v, size_t dim)
{
    for (size_t j = 0; j < dim; j++)
        if (isnan(v[j]))
            return 0;
    return 1;
}

int modal_pareto_mark(const double *pts, size_t n, size_t dim, const int *maximize,
                      const unsigned char *candidate, unsigned char *mark, modal_error *err)
{
    if ((n > 0 && (!pts || !mark)) || dim < 1 || dim > MAX_DIM)
        return modal_error_set(err, MODAL_EINPUT, "pareto: %zu criteria, expected 1 to %d "
                               "(and the points and marks)", dim, MAX_DIM);
    if (n == 0)
        return MODAL_OK;
    point *order = malloc(n * sizeof *order);
    size_t *front = malloc(n * sizeof *front);
    if (!order || !front) {
        free(order);
        free(front);
        return modal_error_set(err, MODAL_ENOMEM, "out of memory for the Pareto marks of %zu "
                               "options", n);
    }
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        mark[i] = 0;
        if ((!candidate || candidate[i]) && is_candidate(pts + i * dim, dim))
            order[m++] = (point){pts + i * dim, maximize, dim, i};
    }
    qsort(order, m, sizeof *order, by_criteria);
    size_t nfront = 0;
    for (size_t k = 0; k < m; k++) {
        int dominated = 0;
        for (size_t f = 0; f < nfront && !dominated; f++)
            dominated = dominates(&order[front[f]], &order[k]);
        if (!dominated) {
            front[nfront++] = k;
            mark[order[k].index] = 1;
        }
    }
    free(order);
    free(front);
    return MODAL_OK;
}

/* sim_linear.c - the linear steppers of modal_sim (contract in modal/sim.h):
 * one step of the exact discretization per sample, split at road events.
 * DENSE applies [Phi, G1 - G2/h, G2/h] to [z; u+; u-]; MODAL advances modal
 * coordinates (sim_modal.c) and goes back to the state only to split a
 * step at an event. */
#include <cblas.h>
#include <math.h>
#include <string.h>

#include "sim_impl.h"

/* z <- exact solution after [a, b] with u linear between u(a+) and u(b-). */
static int advance_sub(modal_sim *s, const modal_road *road, double a, double b, double *z)
{
    size_t ns = s->ns;
    double h = b - a, ua[NR], ub[NR];
    int st = modal_expm_vanloan(s->A, ns, s->B, NR, h, s->Phi_h, s->G1_h, s->G2_h, s->ew);
    if (st != MODAL_OK)
        return st;
    modal_sim_input_eval(&s->in, road, a, 0, ua, NULL);
    modal_sim_input_eval(&s->in, road, b, 1, ub, NULL);
    if (s->hold == MODAL_HOLD_ZOH)
        memcpy(ub, ua, sizeof ua);
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, (int)ns, 1.0, s->Phi_h, (int)ns, z, 1,
                0.0, s->zout, 1);
    for (int r = 0; r < NR; r++)
        for (size_t i = 0; i < ns; i++) {
            double g2 = s->G2_h[r * ns + i] / h;
            s->zout[i] += (s->G1_h[r * ns + i] - g2) * ua[r] + g2 * ub[r];
        }
    memcpy(z, s->zout, ns * sizeof(double));
    return MODAL_OK;
}

void modal_sim_dense_step(modal_sim *s, double *z, const double *up, const double *um)
{
    size_t ns = s->ns;
    memcpy(s->zin, z, ns * sizeof(double));
    memcpy(s->zin + ns, up, NR * sizeof(double));
    memcpy(s->zin + ns + NR, um, NR * sizeof(double));
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)ns, (int)(ns + 2 * NR), 1.0, s->F,
                (int)ns, s->zin, 1, 0.0, z, 1);
}

/* A step split at the ne events ev inside (t, t1), in state coordinates. */
static int advance_split(modal_sim *s, const modal_road *road, double t, double t1, double *z,
                         const double *ev, int ne)
{
    if (s->stepper->transform)
        s->stepper->transform(s, z, 1);
    double a = t;
    for (int i = 0; i <= ne; i++) {
        double b = i < ne ? ev[i] : t1;
        int st = advance_sub(s, road, a, b, z);
        if (st != MODAL_OK)
            return st;
        a = b;
    }
    if (s->stepper->transform)
        s->stepper->transform(s, z, 0);
    return MODAL_OK;
}

int modal_sim_linear_advance(modal_sim *s, const modal_road *road, double t, double *z,
                             const double *up)
{
    double t1 = t + s->dt, ev[16];
    int ne = modal_sim_input_events(&s->in, road, t, t1, ev, 16);
    if (ne > 0)
        return advance_split(s, road, t, t1, z, ev, ne);
    double um[NR];
    modal_sim_input_eval(&s->in, road, t1, 1, um, NULL);
    s->stepper->plain(s, z, up, um);
    return MODAL_OK;
}

/* ---- the stepper: modal_sim_linear_advance through the cache ---- */

static void linear_begin(modal_sim *s)
{
    for (int r = 0; r < NR; r++)
        s->lc.te[r] = -INFINITY;
    s->lc.have = 0;
}

static void linear_sample(modal_sim *s, const modal_road *road, double t, double *col)
{
    size_t ns = s->ns;
    if (s->lc.have && s->lc.tn == t) {
        memcpy(col + ns, s->lc.un, NR * sizeof(double));
        memcpy(col + ns + NR, s->lc.dun, NR * sizeof(double));
    } else {
        modal_sim_input_eval(&s->in, road, t, 0, col + ns, col + ns + NR);
    }
}

static int linear_advance(modal_sim *s, const modal_road *road, double t, double *z,
                          const double *up)
{
    struct lin_cache *lc = &s->lc;
    double t1 = t + s->dt, lim = t1 - modal_sim_input_eps(&s->in, t1);
    int quiet = 1;
    for (int r = 0; r < NR; r++)
        quiet &= lc->te[r] >= lim;
    if (!quiet) {
        double ev[16];
        int ne = modal_sim_input_events(&s->in, road, t, t1, ev, 16);
        modal_sim_input_next(&s->in, road, t, lc->te);
        if (ne > 0) {
            lc->have = 0;
            return advance_split(s, road, t, t1, z, ev, ne);
        }
    }
    double um[NR];
    lc->tn = t1;
    lc->have = 1;
    if (modal_sim_input_eval(&s->in, road, t1, 0, lc->un, lc->dun)) /* at an event */
        modal_sim_input_eval(&s->in, road, t1, 1, um, NULL);      /* left limit differs */
    else
        memcpy(um, lc->un, sizeof um);
    s->stepper->plain(s, z, up, um);
    return MODAL_OK;
}

const sim_stepper modal_sim_stepper_dense = {
    linear_begin, linear_sample, linear_advance, modal_sim_dense_step, NULL, 1};
const sim_stepper modal_sim_stepper_modal = {
    linear_begin, linear_sample, linear_advance, modal_sim_modal_step, modal_sim_modal_transform,
    1};

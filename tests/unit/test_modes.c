/* test_modes.c - undamped and damped modes: analytic 1-DOF and quarter car,
 * eigen residuals, M-orthonormality, energy shares, matching, rigid modes. */
#include <complex.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

/* A hand-made model with diagonal M (only what modes.c reads). */
typedef struct small_model {
    modal_model m;
    modal_dof dofs[2];
    double M[4], K[4], C[4];
} small_model;

static void small_init(small_model *s, size_t n)
{
    memset(s, 0, sizeof *s);
    s->m.n = n;
    s->m.dofs = s->dofs;
    s->m.M = s->M;
    s->m.K = s->K;
    s->m.C = s->C;
}

static void test_one_dof_underdamped(void **state)
{
    (void)state;
    small_model s;
    small_init(&s, 1);
    const double mass = 2.0, k = 800.0, c = 8.0;
    s.dofs[0].mass = s.M[0] = mass;
    s.K[0] = k;
    s.C[0] = c;
    modal_modes *md = modes_of(&s.m);
    double wn = sqrt(k / mass), zeta = c / (2 * sqrt(k * mass));
    /* dsygvd/dgeev are backward stable: relative errors of a few ulps */
    assert_rel(md->f_hz[0], wn / (2 * M_PI), 1e-14);
    assert_rel(md->zeta[0], zeta, 1e-13);
    assert_rel(md->f_damped_hz[0], wn * sqrt(1 - zeta * zeta) / (2 * M_PI), 1e-13);
    assert_rel(md->wn_hz[0], wn / (2 * M_PI), 1e-13); /* |lambda| = sqrt(k/m) for one DOF */
    assert_false(md->overdamped[0]);
    assert_rel(md->phi[0] * md->phi[0] * mass, 1.0, 1e-15); /* mass-normalised */
    assert_close(md->energy[MODAL_G_FRONT_WHEEL], 1.0, 1e-15);
    modal_modes_destroy(md);
}

static void test_one_dof_overdamped(void **state)
{
    (void)state;
    small_model s;
    small_init(&s, 1);
    const double mass = 1.0, k = 100.0, c = 50.0; /* zeta = 2.5 */
    s.dofs[0].mass = s.M[0] = mass;
    s.K[0] = k;
    s.C[0] = c;
    modal_modes *md = modes_of(&s.m);
    double wn = 10.0, zeta = 2.5, r = sqrt(zeta * zeta - 1);
    assert_true(md->overdamped[0]);
    assert_true(isnan(md->f_damped_hz[0]));
    double slow = fmin(md->decay[0], md->decay[1]), fast = fmax(md->decay[0], md->decay[1]);
    assert_rel(slow, wn * (zeta - r), 1e-12);
    assert_rel(fast, wn * (zeta + r), 1e-12);
    assert_rel(md->zeta[0], zeta, 1e-12);
    assert_rel(md->wn_hz[0], wn / (2 * M_PI), 1e-12); /* slow * fast = k/m */
    modal_modes_destroy(md);
}

/* Quarter car: body ms on ks over wheel mu on kt.  w^2 solves
 * ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0. */
static void test_quarter_car(void **state)
{
    (void)state;
    small_model s;
    small_init(&s, 2);
    const double ms = 376.5, mu = 72, ks = 30416, kt = 313767;
    s.dofs[0].mass = s.M[0] = mu;
    s.dofs[1].mass = s.M[3] = ms;
    s.dofs[1].group = MODAL_G_BOUNCE;
    s.K[0] = ks + kt;
    s.K[1] = s.K[2] = -ks;
    s.K[3] = ks;
    modal_error err;
    modal_modes *md = modal_modes_create_undamped(&s.m, &err);
    assert_non_null(md);
    double a = ms * mu, b = -(ms * (ks + kt) + mu * ks), c = ks * kt;
    double disc = sqrt(b * b - 4 * a * c);
    double w2lo = 2 * c / (-b + disc), w2hi = (-b + disc) / (2 * a); /* cancellation-free */
    assert_rel(md->omega2[0], w2lo, 1e-13);
    assert_rel(md->omega2[1], w2hi, 1e-13);
    assert_int_equal(md->group[0], MODAL_G_BOUNCE);    /* body mode first */
    assert_int_equal(md->group[1], MODAL_G_FRONT_WHEEL); /* then wheel hop */
    assert_int_equal(modal_modes_first_of_group(md, MODAL_G_BOUNCE), 0);
    modal_modes_destroy(md);
}

static void test_paper_vehicle_residuals(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    size_t n = m->n;
    double knorm = modal_matrix_norm(m->K, n);
    for (size_t k = 0; k < n; k++) {
        const double *phi = md->phi + n * k;
        double res = 0, pn = 0;
        for (size_t i = 0; i < n; i++) {
            double r = 0;
            for (size_t j = 0; j < n; j++)
                r += (m->K[i + n * j] - md->omega2[k] * m->M[i + n * j]) * phi[j];
            res += r * r;
            pn += phi[i] * phi[i];
        }
        assert_true(sqrt(res) <= 1e-9 * knorm * sqrt(pn));
        for (size_t l = 0; l < n; l++) { /* Phi^T M Phi = I to rounding (n eps) */
            double g = 0;
            for (size_t i = 0; i < n; i++)
                g += md->phi[i + n * k] * m->dofs[i].mass * md->phi[i + n * l];
            assert_close(g, k == l ? 1.0 : 0.0, 100 * n * DBL_EPSILON);
        }
        if (k > 0)
            assert_true(md->omega2[k] >= md->omega2[k - 1]);
    }
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

static void test_energy_shares(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    for (size_t k = 0; k < md->n; k++) {
        double s = 0;
        for (int g = 0; g < MODAL_NGROUPS; g++) {
            assert_true(md->energy[k * MODAL_NGROUPS + (size_t)g] >= 0.0);
            s += md->energy[k * MODAL_NGROUPS + (size_t)g];
        }
        assert_close(s, 1.0, 1e-12);
        /* members of a cluster share one description */
        if (k > 0 && md->cluster[k] == md->cluster[k - 1])
            for (int g = 0; g < MODAL_NGROUPS; g++)
                assert_close(md->energy[k * MODAL_NGROUPS + (size_t)g],
                             md->energy[(k - 1) * MODAL_NGROUPS + (size_t)g], 1e-12);
    }
    /* the paper's vehicle has body bounce, pitch, roll, seat and head modes */
    int bounce = modal_modes_first_of_group(md, MODAL_G_BOUNCE);
    int pitch = modal_modes_first_of_group(md, MODAL_G_PITCH);
    int roll = modal_modes_first_of_group(md, MODAL_G_ROLL);
    assert_true(bounce >= 0 && pitch >= 0 && roll >= 0);
    assert_true(modal_modes_first_of_group(md, MODAL_G_SEAT) >= 0);
    assert_true(modal_modes_first_of_group(md, MODAL_G_HEAD) >= 0);
    assert_true(md->f_hz[bounce] > 0.5 && md->f_hz[bounce] < 2.0);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* Energy shares must not depend on the basis LAPACK picks inside a repeated
 * eigenspace: rotate every pair of vectors of each cluster and recompute.
 * (Energy summed per group over the four occupants is itself invariant to
 * rotations among the occupants' copies of a mode; the check below makes
 * sure the rotation really mixes DOFs.) */
static void test_energy_basis_invariance(void **state)
{
    (void)state;
    /* seats mounted at the centre of mass: the four occupants couple to body
     * bounce only, through their sum, so every occupant mode has an exactly
     * three-fold eigenvalue (the patterns orthogonal to the sum) */
    const char *sets[] = {"seat.lateral_offset=0", "seat.longitudinal_offset=0", NULL};
    modal_model *m = test_model(sets);
    modal_modes *md = modes_of(m);
    size_t n = md->n, ng = MODAL_NGROUPS;
    double *rot = malloc(n * n * sizeof *rot), *e = malloc(n * ng * sizeof *e);
    memcpy(rot, md->phi, n * n * sizeof *rot);
    int pairs = 0;
    const double c = cos(0.7), s = sin(0.7);
    for (size_t k = 0; k + 1 < n; k++) {
        if (md->cluster[k] != md->cluster[k + 1])
            continue;
        for (size_t i = 0; i < n; i++) {
            double a = rot[i + n * k], b = rot[i + n * (k + 1)];
            rot[i + n * k] = c * a + s * b;
            rot[i + n * (k + 1)] = -s * a + c * b;
        }
        pairs++;
        k++;
    }
    assert_true(pairs >= 8); /* seat and seven body-part modes, each three-fold */
    modal_modes_energy(m, rot, md->cluster, n, e, NULL);
    for (size_t i = 0; i < n * ng; i++)
        assert_close(e[i], md->energy[i], 1e-12);
    /* the rotation is not trivial: the energy of single DOFs (one occupant's
     * parts) does move between the rotated vectors */
    double change = 0;
    for (size_t k = 0; k < n; k++)
        for (size_t i = 0; i < n; i++) {
            double a = md->phi[i + n * k], b = rot[i + n * k];
            change = fmax(change, m->dofs[i].mass * fabs(a * a - b * b));
        }
    assert_true(change > 1e-3);
    free(rot);
    free(e);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* A V = V diag(lambda), V V^-1 = I, and every eigenvalue matched: each mode
 * gets a complex pair or two real eigenvalues. */
static void test_damped_decomposition(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    size_t n = m->n, ns = md->ns;
    assert_int_equal(ns, 2 * n);
    assert_non_null(md->Vinv);
    /* state matrix applied to V: [v2; -M^-1 (K v1 + C v2)] */
    for (size_t j = 0; j < ns; j++) {
        const double complex *v = md->V + ns * j;
        double res = 0, vn = 0;
        for (size_t i = 0; i < n; i++) {
            double complex top = v[n + i] - md->lambda[j] * v[i];
            double complex bot = -md->lambda[j] * v[n + i];
            for (size_t k = 0; k < n; k++)
                bot -= (m->K[i + n * k] * v[k] + m->C[i + n * k] * v[n + k]) / m->dofs[i].mass;
            res += creal(top * conj(top)) + creal(bot * conj(bot));
        }
        for (size_t i = 0; i < ns; i++)
            vn += creal(v[i] * conj(v[i]));
        double scale = 1.0 + cabs(md->lambda[j]);
        assert_true(sqrt(res) <= 1e-8 * scale * scale * sqrt(vn));
    }
    for (size_t i = 0; i < ns; i += 7)
        for (size_t j = 0; j < ns; j += 5) {
            double complex s = 0;
            for (size_t k = 0; k < ns; k++)
                s += md->V[i + ns * k] * md->Vinv[k + ns * j];
            assert_close(cabs(s - (i == j ? 1.0 : 0.0)), 0.0, 1e-9);
        }
    int *count = calloc(n, sizeof *count);
    for (size_t j = 0; j < ns; j++) {
        assert_true(md->match[j] >= 0 && md->match[j] < (int)n);
        count[md->match[j]]++;
    }
    for (size_t k = 0; k < n; k++) {
        assert_int_equal(count[k], 2);
        assert_true(md->overdamped[k] ? isnan(md->f_damped_hz[k]) : md->f_damped_hz[k] > 0);
        assert_true(md->zeta[k] > 0);
    }
    free(count);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* Without the inverse every reported field is bit for bit the full
 * decomposition's (the same dgeev call) and Vinv is NULL. */
static void test_no_inverse_same_modes(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *full = modes_of(m);
    modal_error err;
    modal_error_clear(&err);
    modal_modes *md = modal_modes_create_no_inverse(m, &err);
    assert_non_null(md);
    size_t n = m->n, ns = full->ns;
    assert_int_equal(md->ns, ns);
    assert_null(md->Vinv);
    assert_non_null(full->Vinv);
    assert_int_equal(md->nrigid, full->nrigid);
    assert_memory_equal(md->lambda, full->lambda, ns * sizeof *md->lambda);
    assert_memory_equal(md->V, full->V, ns * ns * sizeof *md->V);
    assert_memory_equal(md->match, full->match, ns * sizeof *md->match);
    assert_memory_equal(md->f_hz, full->f_hz, n * sizeof *md->f_hz);
    assert_memory_equal(md->group, full->group, n * sizeof *md->group);
    assert_memory_equal(md->overdamped, full->overdamped, n * sizeof *md->overdamped);
    for (size_t k = 0; k < n; k++) { /* NaN where rigid or overdamped: compare the bits */
        assert_memory_equal(&md->f_damped_hz[k], &full->f_damped_hz[k], sizeof(double));
        assert_memory_equal(&md->zeta[k], &full->zeta[k], sizeof(double));
        assert_memory_equal(&md->wn_hz[k], &full->wn_hz[k], sizeof(double));
    }
    modal_modes_destroy(md);
    modal_modes_destroy(full);
    modal_model_destroy(m);
}

/* wn_hz is |lambda|/2pi of the eigenvalues matched to the mode (the
 * geometric mean of the two for an overdamped mode), and the three
 * frequencies agree: f_d = wn sqrt(1 - zeta^2). */
static void test_natural_frequency_of_damped_modes(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    size_t n = m->n;
    double *prod = malloc(n * sizeof *prod);
    int *cnt = calloc(n, sizeof *cnt);
    for (size_t k = 0; k < n; k++)
        prod[k] = 1.0;
    for (size_t j = 0; j < md->ns; j++) {
        prod[md->match[j]] *= cabs(md->lambda[j]);
        cnt[md->match[j]]++;
    }
    for (size_t k = 0; k < n; k++) {
        assert_int_equal(cnt[k], 2);
        /* a pair: |l|^2 = |l| |conj l|; two reals: s1 s2 */
        assert_rel(md->wn_hz[k], sqrt(prod[k]) / (2 * M_PI), 1e-12);
        if (!md->overdamped[k])
            assert_rel(md->f_damped_hz[k], md->wn_hz[k] * sqrt(1 - md->zeta[k] * md->zeta[k]),
                       1e-12);
    }
    free(prod);
    free(cnt);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* No tyres: the car floats; heave, pitch and roll of the whole car are
 * rigid-body modes at 0 Hz, reported instead of dividing by zero. */
static void test_rigid_body_modes(void **state)
{
    (void)state;
    const char *sets[] = {"wheel.tyre_stiffness=0", NULL};
    modal_model *m = test_model(sets);
    modal_modes *md = modes_of(m);
    assert_int_equal(md->nrigid, 3);
    assert_close(md->f_hz[0], 0.0, 0);
    assert_close(md->f_hz[2], 0.0, 0);
    assert_true(md->f_hz[3] > 0.1);
    assert_true(isnan(md->wn_hz[0]) && isnan(md->wn_hz[2]));
    modal_modes_destroy(md);
    modal_model_destroy(m);
    modal_modes_destroy(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_dof_underdamped),
        cmocka_unit_test(test_one_dof_overdamped),
        cmocka_unit_test(test_quarter_car),
        cmocka_unit_test(test_paper_vehicle_residuals),
        cmocka_unit_test(test_energy_shares),
        cmocka_unit_test(test_energy_basis_invariance),
        cmocka_unit_test(test_damped_decomposition),
        cmocka_unit_test(test_no_inverse_same_modes),
        cmocka_unit_test(test_natural_frequency_of_damped_modes),
        cmocka_unit_test(test_rigid_body_modes),
    };
    return cmocka_run_group_tests_name("modes", tests, NULL, NULL);
}

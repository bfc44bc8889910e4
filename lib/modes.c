/* modes.c - undamped modes (LAPACKE_dsygvd), damped state-space modes
 * (LAPACKE_dgeev, V^-1 by zgetrf/zgetri), energy shares and matching
 * (contract in modal/modes.h). */
#include "modal/modes.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modes_impl.h"

#define CLUSTER_RTOL 1e-6  /* relative gap below which eigenvalues are "repeated" */
#define RIGID_RTOL 1e-9    /* w^2 below this * ||K||/||M|| is a rigid-body mode */

static int alloc_undamped(modal_modes *md, size_t n)
{
    md->n = n;
    md->omega2 = calloc(n, sizeof *md->omega2);
    md->f_hz = calloc(n, sizeof *md->f_hz);
    md->phi = calloc(n * n, sizeof *md->phi);
    md->cluster = calloc(n, sizeof *md->cluster);
    md->energy = calloc(n * MODAL_NGROUPS, sizeof *md->energy);
    md->group = calloc(n, sizeof *md->group);
    md->f_damped_hz = calloc(n, sizeof *md->f_damped_hz);
    md->zeta = calloc(n, sizeof *md->zeta);
    md->overdamped = calloc(n, sizeof *md->overdamped);
    md->decay = calloc(2 * n, sizeof *md->decay);
    md->wn_hz = calloc(n, sizeof *md->wn_hz);
    return (md->omega2 && md->f_hz && md->phi && md->cluster && md->energy && md->group &&
            md->f_damped_hz && md->zeta && md->overdamped && md->decay && md->wn_hz)
               ? MODAL_OK : MODAL_ENOMEM;
}

void modal_modes_destroy(modal_modes *md)
{
    if (!md)
        return;
    free(md->omega2);
    free(md->f_hz);
    free(md->phi);
    free(md->cluster);
    free(md->energy);
    free(md->group);
    free(md->f_damped_hz);
    free(md->zeta);
    free(md->overdamped);
    free(md->decay);
    free(md->wn_hz);
    free(md->lambda);
    free(md->V);
    free(md->Vinv);
    free(md->match);
    free(md);
}

/* K phi = w^2 M phi; dsygvd returns M-orthonormal eigenvectors, ascending. */
static int solve_undamped(const modal_model *m, modal_modes *md, modal_error *err)
{
    size_t n = m->n;
    double *B = malloc(n * n * sizeof *B);
    if (!B)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory in the eigen solve");
    memcpy(md->phi, m->K, n * n * sizeof *md->phi);
    memcpy(B, m->M, n * n * sizeof *B);
    lapack_int info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', (lapack_int)n, md->phi,
                                     (lapack_int)n, B, (lapack_int)n, md->omega2);
    free(B);
    if (info > (lapack_int)n)
        return modal_error_set(err, MODAL_EINPUT, "the mass matrix is not positive definite "
                               "(leading minor %d): every mass and inertia must be > 0",
                               (int)(info - (lapack_int)n));
    if (info != 0)
        return modal_error_lapack(err, "LAPACKE_dsygvd", (int)info);
    double scale = modal_matrix_norm(m->K, n) / modal_matrix_norm(m->M, n);
    md->nrigid = 0;
    for (size_t k = 0; k < n; k++) {
        int rigid = md->omega2[k] <= RIGID_RTOL * scale;
        md->f_hz[k] = rigid ? 0.0 : sqrt(md->omega2[k]) / (2.0 * M_PI);
        md->nrigid += rigid;
    }
    return MODAL_OK;
}

static void make_clusters(modal_modes *md)
{
    int id = 0;
    for (size_t k = 0; k < md->n; k++) {
        if (k > 0) {
            double a = md->f_hz[k - 1], b = md->f_hz[k];
            if (fabs(b - a) > CLUSTER_RTOL * fmax(b, 1e-300))
                id++;
        }
        md->cluster[k] = id;
    }
}

void modal_modes_energy(const modal_model *m, const double *phi, const int *cluster,
                        size_t nmodes, double *energy, int *group)
{
    size_t n = m->n, ng = MODAL_NGROUPS;
    memset(energy, 0, nmodes * ng * sizeof *energy);
    for (size_t k = 0; k < nmodes; k++)
        for (size_t i = 0; i < n; i++) {
            double v = phi[i + n * k];
            energy[k * ng + (size_t)m->dofs[i].group] += m->dofs[i].mass * v * v;
        }
    for (size_t k = 0; k < nmodes;) { /* average over each run of equal cluster ids */
        size_t end = k;
        while (end < nmodes && cluster[end] == cluster[k])
            end++;
        for (size_t g = 0; g < ng; g++) {
            double s = 0.0;
            for (size_t j = k; j < end; j++)
                s += energy[j * ng + g];
            for (size_t j = k; j < end; j++)
                energy[j * ng + g] = s / (double)(end - k);
        }
        k = end;
    }
    for (size_t k = 0; k < nmodes; k++) {
        double tot = 0.0;
        int best = 0;
        for (size_t g = 0; g < ng; g++)
            tot += energy[k * ng + g];
        for (size_t g = 0; g < ng; g++) {
            energy[k * ng + g] /= tot;
            if (energy[k * ng + g] > energy[k * ng + (size_t)best])
                best = (int)g;
        }
        if (group)
            group[k] = best;
    }
}

static modal_modes *new_modes(const modal_model *m, modal_error *err)
{
    modal_modes *md = calloc(1, sizeof *md);
    if (!md || alloc_undamped(md, m->n) != MODAL_OK) {
        modal_error_set(err, MODAL_ENOMEM, "out of memory for the modes");
        modal_modes_destroy(md);
        return NULL;
    }
    return md;
}

modal_modes *modal_modes_create_undamped(const modal_model *m, modal_error *err)
{
    modal_modes *md = new_modes(m, err);
    if (!md)
        return NULL;
    if (solve_undamped(m, md, err) != MODAL_OK) {
        modal_modes_destroy(md);
        return NULL;
    }
    make_clusters(md);
    modal_modes_energy(m, md->phi, md->cluster, md->n, md->energy, md->group);
    for (size_t k = 0; k < md->n; k++) {
        md->f_damped_hz[k] = NAN;
        md->zeta[k] = NAN;
        md->wn_hz[k] = NAN;
        md->decay[2 * k] = md->decay[2 * k + 1] = NAN;
    }
    return md;
}

int modal_modes_first_of_group(const modal_modes *md, int group)
{
    for (size_t k = 0; k < md->n; k++)
        if (md->group[k] == group && md->f_hz[k] > 0.0)
            return (int)k;
    return -1;
}

static modal_modes *create_damped(const modal_model *m, int inverse, modal_error *err)
{
    modal_modes *md = modal_modes_create_undamped(m, err);
    if (md && modal_modes_damped(m, md, inverse, err) != MODAL_OK) {
        modal_modes_destroy(md);
        return NULL;
    }
    return md;
}

modal_modes *modal_modes_create(const modal_model *m, modal_error *err)
{
    return create_damped(m, 1, err);
}

modal_modes *modal_modes_create_no_inverse(const modal_model *m, modal_error *err)
{
    return create_damped(m, 0, err);
}

/* modes_damped.c - damped modes of the first-order state matrix
 *     A = [ 0  I ; -M^-1 K  -M^-1 C ]
 * by LAPACKE_dgeev, the inverse eigenvector matrix by zgetrf/zgetri, and the
 * matching of damped eigenvalues to undamped modes by modal participation. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modes_impl.h"

/* A (ns x ns, column-major) from M, C, K; M^-1 via Cholesky (dposv). */
static int state_matrix(const modal_model *m, double *A, modal_error *err)
{
    size_t n = m->n, ns = 2 * n;
    int status = MODAL_OK;
    double *Mc = malloc(n * n * sizeof *Mc), *R = malloc(n * 2 * n * sizeof *R);
    if (!Mc || !R) {
        status = modal_error_set(err, MODAL_ENOMEM, "out of memory for the state matrix");
        goto cleanup;
    }
    memcpy(Mc, m->M, n * n * sizeof *Mc);
    memcpy(R, m->K, n * n * sizeof *R);         /* R = [K C] */
    memcpy(R + n * n, m->C, n * n * sizeof *R);
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', (lapack_int)n, (lapack_int)(2 * n), Mc,
                                    (lapack_int)n, R, (lapack_int)n);
    if (info != 0) {
        status = modal_error_lapack(err, "LAPACKE_dposv (mass matrix)", (int)info);
        goto cleanup;
    }
    memset(A, 0, ns * ns * sizeof *A);
    for (size_t j = 0; j < n; j++) {
        A[j + ns * (n + j)] = 1.0;
        for (size_t i = 0; i < n; i++) {
            A[(n + i) + ns * j] = -R[i + n * j];
            A[(n + i) + ns * (n + j)] = -R[i + n * (n + j)];
        }
    }
cleanup:
    free(Mc);
    free(R);
    return status;
}

void modal_modes_unpack_vectors(size_t ns, const double *wr, const double *wi, const double *vr,
                                double complex *lambda, double complex *V)
{
    for (size_t j = 0; j < ns; j++) {
        lambda[j] = wr[j] + I * wi[j];
        if (wi[j] == 0.0) {
            for (size_t i = 0; i < ns; i++)
                V[i + ns * j] = vr[i + ns * j];
        } else if (wi[j] > 0.0 && j + 1 < ns) {
            for (size_t i = 0; i < ns; i++) {
                double re = vr[i + ns * j], im = vr[i + ns * (j + 1)];
                V[i + ns * j] = re + I * im;
                V[i + ns * (j + 1)] = re - I * im;
            }
            lambda[j + 1] = wr[j + 1] + I * wi[j + 1];
            j++;
        }
    }
}

static int eigen_decompose(const modal_model *m, modal_modes *md, int inverse, modal_error *err)
{
    size_t ns = 2 * m->n;
    int status = MODAL_OK;
    double *A = malloc(ns * ns * sizeof *A), *vr = malloc(ns * ns * sizeof *vr);
    double *wr = malloc(ns * sizeof *wr), *wi = malloc(ns * sizeof *wi);
    lapack_int *ipiv = malloc(ns * sizeof *ipiv);
    if (!A || !vr || !wr || !wi || !ipiv) {
        status = modal_error_set(err, MODAL_ENOMEM, "out of memory for the damped modes");
        goto cleanup;
    }
    if ((status = state_matrix(m, A, err)) != MODAL_OK)
        goto cleanup;
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)ns, A, (lapack_int)ns,
                                    wr, wi, NULL, 1, vr, (lapack_int)ns);
    if (info != 0) {
        status = modal_error_lapack(err, "LAPACKE_dgeev", (int)info);
        goto cleanup;
    }
    modal_modes_unpack_vectors(ns, wr, wi, vr, md->lambda, md->V);
    if (!inverse)
        goto cleanup;
    memcpy(md->Vinv, md->V, ns * ns * sizeof *md->Vinv);
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)ns, (lapack_int)ns, md->Vinv,
                          (lapack_int)ns, ipiv);
    double rcond = 0.0, anorm = LAPACKE_zlange(LAPACK_COL_MAJOR, '1', (lapack_int)ns,
                                               (lapack_int)ns, md->V, (lapack_int)ns);
    if (info == 0)
        info = LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', (lapack_int)ns, md->Vinv, (lapack_int)ns,
                              anorm, &rcond);
    if (info == 0 && rcond < 1e-12)
        info = 1; /* numerically defective: V^-1 would be meaningless */
    if (info == 0)
        info = LAPACKE_zgetri(LAPACK_COL_MAJOR, (lapack_int)ns, md->Vinv, (lapack_int)ns, ipiv);
    if (info != 0) { /* defective (e.g. undamped rigid-body mode): no V^-1 */
        free(md->Vinv);
        md->Vinv = NULL;
    }
cleanup:
    free(A);
    free(vr);
    free(wr);
    free(wi);
    free(ipiv);
    return status;
}

/* Participation of eigenvector j in each cluster: |Phi^T M x|^2 summed. */
static void participation(const modal_model *m, const modal_modes *md, size_t j, double *score,
                          int nclusters)
{
    size_t n = m->n, ns = 2 * n;
    memset(score, 0, (size_t)nclusters * sizeof *score);
    double tot = 0.0;
    for (size_t k = 0; k < n; k++) {
        double complex c = 0.0;
        for (size_t i = 0; i < n; i++)
            c += md->phi[i + n * k] * m->dofs[i].mass * md->V[i + ns * j];
        double p = creal(c * conj(c));
        score[md->cluster[k]] += p;
        tot += p;
    }
    for (int c = 0; c < nclusters && tot > 0.0; c++)
        score[c] /= tot;
}

typedef struct item {
    size_t j;        /* eigenvalue index (upper half-plane or real) */
    int weight;      /* 2 for a complex pair, 1 for a real eigenvalue */
    int cluster;     /* assigned cluster */
    double mag;      /* |lambda|, the sort key inside a cluster */
} item;

static int cmp_items(const void *a, const void *b)
{
    double x = ((const item *)a)->mag, y = ((const item *)b)->mag;
    return (x > y) - (x < y);
}

/* Greedy: the strongest (eigenvalue, cluster) participation first, subject to
 * each cluster taking 2 eigenvalues per member mode. */
static void assign_clusters(const modal_model *m, const modal_modes *md, item *items,
                            size_t nitems, int nclusters, double *scores, int *slots)
{
    for (size_t t = 0; t < nitems; t++) {
        participation(m, md, items[t].j, scores + t * (size_t)nclusters, nclusters);
        items[t].cluster = -1;
    }
    for (size_t round = 0; round < nitems; round++) {
        double best = -1.0;
        size_t bt = 0;
        int bc = 0;
        for (size_t t = 0; t < nitems; t++) {
            if (items[t].cluster >= 0)
                continue;
            for (int c = 0; c < nclusters; c++) {
                double s = scores[t * (size_t)nclusters + (size_t)c];
                if (slots[c] >= items[t].weight && s > best) {
                    best = s;
                    bt = t;
                    bc = c;
                }
            }
        }
        if (best < 0.0)
            break;
        items[bt].cluster = bc;
        slots[bc] -= items[bt].weight;
    }
    for (size_t t = 0; t < nitems; t++) /* leftovers (odd slots): best score */
        if (items[t].cluster < 0) {
            int bc = 0;
            for (int c = 1; c < nclusters; c++)
                if (scores[t * (size_t)nclusters + (size_t)c] > scores[t * (size_t)nclusters + (size_t)bc])
                    bc = c;
            items[t].cluster = bc;
        }
}

/* Within each cluster: complex pairs, by ascending |lambda|, go one to a mode
 * in ascending order; the modes left take the real eigenvalues so that, with
 * 2r reals sorted ascending for r modes, mode i gets the i-th and (r+i)-th
 * (one slow and one fast root of each overdamped copy). */
static void assign_in_cluster(modal_modes *md, const item *items, size_t nitems, int cluster,
                              int *fill)
{
    size_t n = md->n, ns = 2 * n, first = 0, members = 0, rest = 0, r = 0;
    while (first < n && md->cluster[first] != cluster)
        first++;
    while (first + members < n && md->cluster[first + members] == cluster)
        members++;
    if (members == 0)
        return;
    size_t next = first;
    for (size_t t = 0; t < nitems; t++) {
        if (items[t].cluster != cluster || items[t].weight != 2)
            continue;
        size_t k = next < first + members ? next++ : first + members - 1;
        double complex l = md->lambda[items[t].j];
        md->match[items[t].j] = (int)k;
        if (items[t].j + 1 < ns)
            md->match[items[t].j + 1] = (int)k;
        md->f_damped_hz[k] = fabs(cimag(l)) / (2.0 * M_PI);
        md->zeta[k] = cabs(l) > 0.0 ? -creal(l) / cabs(l) : NAN;
        md->wn_hz[k] = cabs(l) / (2.0 * M_PI);
        fill[k] = 2;
    }
    rest = first + members - next;
    for (size_t t = 0; t < nitems; t++) {
        if (items[t].cluster != cluster || items[t].weight != 1)
            continue;
        size_t k = rest ? next + r % rest : first + members - 1;
        md->match[items[t].j] = (int)k;
        if (fill[k] < 2)
            md->decay[2 * k + (size_t)fill[k]++] = -creal(md->lambda[items[t].j]);
        r++;
    }
}

static void summarise(modal_modes *md, item *items, size_t nitems, int *fill)
{
    size_t n = md->n;
    qsort(items, nitems, sizeof *items, cmp_items);
    for (size_t k = 0; k < n; k++) {
        md->f_damped_hz[k] = md->zeta[k] = md->wn_hz[k] = NAN;
        md->decay[2 * k] = md->decay[2 * k + 1] = NAN;
        md->overdamped[k] = 0;
        fill[k] = 0;
    }
    for (int c = 0; c <= md->cluster[n - 1]; c++)
        assign_in_cluster(md, items, nitems, c, fill);
    for (size_t k = 0; k < n; k++) {
        double s1 = md->decay[2 * k], s2 = md->decay[2 * k + 1];
        if (isnan(md->f_damped_hz[k]) && !isnan(s1) && md->f_hz[k] > 0.0) {
            md->overdamped[k] = 1;
            int pair = !isnan(s2) && s1 > 0.0 && s2 > 0.0;
            md->zeta[k] = pair ? (s1 + s2) / (2.0 * sqrt(s1 * s2)) : NAN;
            /* the roots -s1, -s2 of s^2 + 2 zeta wn s + wn^2: wn^2 = s1 s2 */
            md->wn_hz[k] = pair ? sqrt(s1 * s2) / (2.0 * M_PI) : NAN;
        }
    }
}

int modal_modes_damped(const modal_model *m, modal_modes *md, int inverse, modal_error *err)
{
    size_t n = m->n, ns = 2 * n;
    int nclusters = md->cluster[n - 1] + 1, status;
    md->ns = ns;
    md->lambda = malloc(ns * sizeof *md->lambda);
    md->V = malloc(ns * ns * sizeof *md->V);
    md->Vinv = inverse ? malloc(ns * ns * sizeof *md->Vinv) : NULL;
    md->match = calloc(ns, sizeof *md->match);
    item *items = malloc(ns * sizeof *items);
    double *scores = malloc(ns * (size_t)nclusters * sizeof *scores);
    int *slots = calloc((size_t)nclusters, sizeof *slots), *fill = calloc(n, sizeof *fill);
    if (!md->lambda || !md->V || (inverse && !md->Vinv) || !md->match || !items || !scores || !slots || !fill) {
        status = modal_error_set(err, MODAL_ENOMEM, "out of memory for the damped modes");
        goto cleanup;
    }
    if ((status = eigen_decompose(m, md, inverse, err)) != MODAL_OK)
        goto cleanup;
    size_t nitems = 0;
    for (size_t j = 0; j < ns; j++) {
        if (cimag(md->lambda[j]) < 0.0)
            continue; /* the conjugate follows its partner */
        items[nitems].j = j;
        items[nitems].mag = cabs(md->lambda[j]);
        items[nitems++].weight = cimag(md->lambda[j]) > 0.0 ? 2 : 1;
    }
    for (size_t k = 0; k < n; k++)
        slots[md->cluster[k]] += 2;
    assign_clusters(m, md, items, nitems, nclusters, scores, slots);
    summarise(md, items, nitems, fill);
cleanup:
    free(items);
    free(scores);
    free(slots);
    free(fill);
    return status;
}

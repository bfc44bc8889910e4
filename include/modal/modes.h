/* modal/modes.h - undamped and damped modes of a modal_model.
 *
 * Undamped: K phi = w^2 M phi, the generalized symmetric-definite problem,
 * solved with LAPACKE_dsygvd (divide and conquer); phi mass-normalised
 * (Phi^T M Phi = I), sorted by ascending w^2.  Modes with w^2 below
 * 1e-9 * ||K|| / ||M|| are rigid-body modes: frequency 0.
 *
 * Damped: eigenvalues and right eigenvectors of the first-order state matrix
 *     A = [ 0  I ; -M^-1 K  -M^-1 C ],  x = [q; q'],
 * with LAPACKE_dgeev; V^-1 by LAPACKE_zgetrf/zgetri so that A = V diag(l) V^-1
 * (used for modal superposition of responses).  Each damped eigenvalue is
 * matched to an undamped mode by modal participation |Phi^T M v_q|^2 summed
 * over clusters of repeated frequencies; a complex pair gives the damped
 * frequency Im(l)/2pi, natural frequency |l|/2pi and damping ratio -Re(l)/|l|;
 * a mode whose eigenvalues
 * are real is overdamped and carries its two decay rates instead.
 *
 * Energy shares: kinetic energy per DOF, M_ii phi_i^2, summed per group
 * (enum modal_group) and averaged over the cluster of repeated eigenvalues the
 * mode belongs to, so the description does not depend on the arbitrary basis
 * LAPACK picks inside a repeated eigenspace.
 */
#ifndef MODAL_MODES_H
#define MODAL_MODES_H

#include <complex.h>
#include <stddef.h>
#include "modal/model.h"
#include "modal/status.h"

typedef struct modal_modes {
    size_t n;                 /* DOFs */
    double *omega2;           /* n, eigenvalues w^2 (rad^2/s^2), ascending */
    double *f_hz;             /* n, undamped natural frequency (0 for rigid) */
    double *phi;              /* n x n column-major, mass-normalised */
    int *cluster;             /* n, cluster id (equal ids: repeated frequency) */
    double *energy;           /* n x MODAL_NGROUPS, row-major: energy[k*NG+g] */
    int *group;               /* n, group with the largest energy share */
    int nrigid;               /* number of rigid-body modes */
    /* per undamped mode, from the matched damped eigenvalues */
    double *f_damped_hz;      /* n, NaN if overdamped or rigid */
    double *zeta;             /* n, -Re/|l| of the pair; for an overdamped mode the
                                 equivalent (s1+s2)/(2 sqrt(s1 s2)) >= 1 of its decay
                                 rates s1, s2; NaN for rigid-body modes */
    int *overdamped;          /* n, 1 if matched to real eigenvalues */
    double *decay;            /* n x 2, decay rates -l (1/s) of overdamped modes */
    /* the damped eigen-decomposition of the state matrix */
    size_t ns;                /* 2n states */
    double complex *lambda;   /* ns eigenvalues */
    double complex *V;        /* ns x ns right eigenvectors, column-major */
    double complex *Vinv;     /* ns x ns, V^-1; NULL if the state matrix is defective
                                 (e.g. an undamped rigid-body mode): use a direct solve */
    int *match;               /* ns, undamped mode index of each eigenvalue */
    /* added after the fields above (which keep their offsets) */
    double *wn_hz;            /* n, natural frequency of the damped mode, |l|/2pi of its
                                 pair (what MATLAB/Octave `damp` calls Wn): for an
                                 underdamped mode f_damped_hz = wn_hz sqrt(1 - zeta^2);
                                 for an overdamped one sqrt(s1 s2)/2pi, the roots -s1,
                                 -s2 being those of s^2 + 2 zeta wn s + wn^2; NaN for
                                 rigid-body modes and for modal_modes_create_undamped.
                                 f_hz is the undamped sqrt(K phi / M phi)/2pi: the two
                                 differ because C is not proportional to M or K. */
} modal_modes;

/* Compute everything above.  Returns NULL on failure (reason in err). */
modal_modes *modal_modes_create(const modal_model *m, modal_error *err);
void modal_modes_destroy(modal_modes *md); /* NULL is a no-op */

/* Everything above but V^-1 (Vinv is NULL): for reporting the modes, not for
 * responses formed from them (modal_frf_modal needs Vinv).  The complex
 * inverse is about a sixth of the damped modes' cost. */
modal_modes *modal_modes_create_no_inverse(const modal_model *m, modal_error *err);

/* Undamped modes only (no state matrix): cheaper, for sweeps.  Fields of the
 * damped part are NULL / 0. */
modal_modes *modal_modes_create_undamped(const modal_model *m, modal_error *err);

/* Kinetic-energy shares of nmodes mode shapes phi (n x nmodes, column-major,
 * mass-normalised or not): energy[k * MODAL_NGROUPS + g] = share of group g in
 * mode k, sum M_ii phi_ik^2 over the group's DOFs, averaged over each run of
 * equal cluster ids and normalised to sum 1; group[k] (may be NULL) gets the
 * largest.  For a cluster spanning an eigenspace the result is the same for
 * any orthonormal basis of it: the average is the trace of the projector
 * onto the eigenspace weighted by the group's masses. */
void modal_modes_energy(const modal_model *m, const double *phi, const int *cluster,
                        size_t nmodes, double *energy, int *group);

/* Index of the lowest mode whose dominant group is `group`, or -1. */
int modal_modes_first_of_group(const modal_modes *md, int group);

#endif

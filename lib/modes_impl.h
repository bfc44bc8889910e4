/* modes_impl.h - private: the damped half of modal_modes_create. */
#ifndef MODAL_MODES_IMPL_H
#define MODAL_MODES_IMPL_H

#include "modal/modes.h"

/* Fill lambda, V, Vinv (only with inverse), match and the per-mode damped
 * summary of md, whose undamped part is already computed. */
int modal_modes_damped(const modal_model *m, modal_modes *md, int inverse, modal_error *err);

/* Eigenvalues and right eigenvectors of LAPACKE_dgeev (wr, wi, vr; ns x ns)
 * as complex lambda and V: dgeev stores a complex pair's vectors as two real
 * columns re, im (also used by fastride.c). */
void modal_modes_unpack_vectors(size_t ns, const double *wr, const double *wi, const double *vr,
                                double complex *lambda, double complex *V);

#endif

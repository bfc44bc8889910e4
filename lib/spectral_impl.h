/* spectral_impl.h - private: the spectral integrals of comfort.c and
 * ride.c on an ISO 8608 road, int g(f) df by composite Simpson in ln f on
 * a log grid (int g df = int g f d(ln f)). */
#ifndef MODAL_SPECTRAL_IMPL_H
#define MODAL_SPECTRAL_IMPL_H

#include <complex.h>
#include <stddef.h>

/* a_w is an integral reported to 4 digits: the response needs 1e-6, not
 * the 1e-8 default, which saves most direct-solve fallbacks (modal/frf.h);
 * the conditioning check of modal_comfort_check_modes holds it too */
#define MODAL_COMFORT_RTOL 1e-6

/* nf (odd >= 3) log-spaced frequencies fmin..fmax (the ends exact) into f,
 * their Simpson weights times f into quad (sum quad[k] g(f[k]) = int g df)
 * and, if w2 is not NULL, |W(f)|^2 of ISO 2631-1 weighting `weighting`
 * (enum modal_weighting; -1: no weighting, 1). */
void modal_spectral_grid(double fmin, double fmax, size_t nf, int weighting, double *f,
                         double *quad, double *w2);

/* |W(f[k])|^2 of `weighting` (-1: 1) for k < nf. */
void modal_spectral_weight2(int weighting, const double *f, size_t nf, double *w2);

/* Uncorrelated inputs add: sum over t < ninp of |H[(k * nout + o) * ninp + t]|^2. */
double modal_spectral_h2(const double complex *H, size_t k, size_t nout, size_t o, size_t ninp);

#endif

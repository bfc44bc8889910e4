/* sweep_impl.h - private: which path modal_sweep_evaluate takes (see the
 * top of sweep_eval.c), for tests and measurements. */
#ifndef MODAL_SWEEP_IMPL_H
#define MODAL_SWEEP_IMPL_H

#include <stddef.h>

#include "modal/sweep.h"

/* on = 0: every later option of ws by the exact path (modal_modes_create,
 * modal_comfort_evaluate); 1 (the default when ws has the fast path): the
 * fast path where it applies. */
void modal_sweep_ws_set_fast(modal_sweep_ws *ws, int on);

/* Options evaluated on ws so far by the fast and by the exact path. */
void modal_sweep_ws_counts(const modal_sweep_ws *ws, size_t *nfast, size_t *nexact);

#endif

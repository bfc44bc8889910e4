/* ride_impl.h - private: the steps of modal_ride_evaluate around its
 * integrals, for a caller that computes the integrals another way (the
 * sweep's fast path, sweep_eval.c). */
#ifndef MODAL_RIDE_IMPL_H
#define MODAL_RIDE_IMPL_H

#include "modal/ride.h"

/* What a response row of the ride figures is for; NRIDE_ROWS counts them. */
enum ride_row { RIDE_SEAT, RIDE_HEAD, RIDE_FLOOR, RIDE_ROLL, RIDE_PITCH, RIDE_TRAVEL,
                RIDE_SUSPENSION, RIDE_TYRE, NRIDE_ROWS };

/* The integral of one row into the result: the seat's or wheel's field
 * (instance inst, 1..4), or the body's rotation at every occupied seat. */
void modal_ride_result_store(modal_ride_result *r, int row, int inst, double value);

/* Every figure NaN (hgcz -1), the occupied flags, speed and exposure set:
 * what modal_ride_evaluate starts from. */
void modal_ride_result_clear(modal_ride_result *r, const modal_model *m, double speed,
                             double exposure_s);

/* From the integrals in r (aw_seat, aw_floor, aw_rx, aw_ry, travel_rms,
 * suspension_rms, tyre_load_rms of the figures o->figures asks), the
 * figures that follow (a8, hgcz, vdv_est, seat_pct, av_total,
 * tyre_load_ratio) and the statics (sag, tyre_load, suspension_sag), as
 * modal_ride_evaluate ends. */
void modal_ride_result_derive(const modal_model *m, const modal_ride_opts *o,
                              modal_ride_result *r);

#endif

/* modal/ride.h - the ride picture of one road and speed, as a ride or seat
 * engineer reads ISO 2631-1:1997: per occupied seat the comfort, health and
 * motion-sickness figures, the seat's isolation and travel; per wheel the
 * suspension travel and the road holding.
 *
 * Every figure is a spectral integral on an ISO 8608 road (modal/comfort.h:
 * G(f) the temporal road PSD at the speed, H from ONE modal frequency
 * response over all the output rows needed, modal/outputs.h), on the
 * comfort band [fmin, fmax] (default 0.5-80 Hz, Simpson in ln f), and one
 * small second response for motion sickness.  At seat N (the seat frame
 * mass below the cushion: the model has no seat-pad point, so every seat
 * figure is computed there):
 *   aw_seat, aw_head, aw_floor  Wk-weighted r.m.s. acceleration of seatN,
 *                  headN and floorN (ISO 2631-1 6.4, Table 1), m/s^2
 *   aw_rx, aw_ry   We-weighted r.m.s. angular acceleration of the body's
 *                  roll (r_x) and pitch (r_y), rad/s^2 (the same for every
 *                  seat: the body is rigid)
 *   av_total       vibration total value sqrt(sum k^2 a_w^2) (ISO 2631-1 8.2
 *                  with Eq. (10) of 6.5) over the axes the model has: seat
 *                  surface z (k = 1), r_x (k_rx = 0.63 m/rad), r_y
 *                  (k_ry = 0.4 m/rad), feet z = floorN (k_feet = 0.4), m/s^2
 *   seat_pct       SEAT % = 100 aw_seat / aw_floor (ISO 10326-1)
 *   a8             daily exposure A(8) = aw_seat sqrt(T / 8 h) for the
 *                  exposure T (ISO 2631-1 Annex B; z is the only health axis
 *                  of the model, k = 1), m/s^2
 *   hgcz           0 below the health guidance caution zone of Annex B
 *                  (Equation B.1, a_w T^1/2 constant: A(8) against the 8 h
 *                  bounds MODAL_HGCZ_LO, MODAL_HGCZ_HI), 1 inside (bounds
 *                  included), 2 above
 *   vdv_est        estimated VDV 1.4 aw_seat T^(1/4) (6.3.2, T in s),
 *                  m/s^1.75; the Annex B VDV bounds are MODAL_VDV_LO/HI
 *   msdv           motion sickness dose value a_w(Wf) sqrt(T) of Annex D at
 *                  the seat, Wf integrated over 0.1-0.5 Hz (clause 9)
 *                  whatever the comfort band, m/s^1.5
 *   travel_rms     r.m.s. of seat_travelN over the comfort band, m
 *   sag            static compression of the seat mount, m (modal static)
 * and at wheel N:
 *   suspension_rms r.m.s. of suspensionN (working space), m
 *   tyre_load_rms  r.m.s. of tyre_forceN, the dynamic tyre load, N
 *   tyre_load      static tyre load (modal_model_tyre_load), N
 *   tyre_load_ratio tyre_load_rms / tyre_load: the road-holding index (a
 *                  Gaussian load exceeds the static one, so the wheel lifts,
 *                  a fraction of the time that grows with it)
 *   suspension_sag static compression of the suspension, m
 * Unweighted figures are r.m.s. over the comfort band.  The road PSD below
 * n = 0.011 cycles/m (0.22 Hz at 20 m/s) is the class formula extrapolated
 * beyond the range ISO 8608 defines, which MSDV reaches.
 *
 * Cost: the rows a call needs (opts.figures) in one modal_frf_modal call on
 * the comfort grid and, for MSDV, the seats on the Wf grid; no allocation.
 */
#ifndef MODAL_RIDE_H
#define MODAL_RIDE_H

#include <stddef.h>
#include "modal/model.h"
#include "modal/modes.h"
#include "modal/status.h"

/* ISO 2631-1:1997 Annex B, B.3.1: the health guidance caution zone of
 * Equation (B.1) at 8 h (the zone moves with a_w T^1/2, so A(8) is read
 * against the 8 h bounds), and the zone's VDV bounds. */
#define MODAL_HGCZ_LO 0.43        /* m/s^2 */
#define MODAL_HGCZ_HI 0.86        /* m/s^2 */
#define MODAL_VDV_LO 8.5          /* m/s^1.75 */
#define MODAL_VDV_HI 17.0         /* m/s^1.75 */
#define MODAL_RIDE_T8 28800.0     /* 8 h in s */
#define MODAL_MSDV_FMIN 0.1       /* Hz, ISO 2631-1 clause 1 and 9 */
#define MODAL_MSDV_FMAX 0.5

/* The figures to compute (opts.figures); each pulls in the responses it
 * needs, nothing more.  The statics (sag, tyre_load, suspension_sag) come
 * with every call; MODAL_RIDE_STATIC asks for them alone. */
enum {
    MODAL_RIDE_SEAT = 1 << 0,       /* aw_seat, a8, hgcz, vdv_est */
    MODAL_RIDE_HEAD = 1 << 1,       /* aw_head */
    MODAL_RIDE_FLOOR = 1 << 2,      /* aw_floor */
    MODAL_RIDE_ROTATION = 1 << 3,   /* aw_rx, aw_ry */
    MODAL_RIDE_TOTAL = 1 << 4,      /* av_total (seat, floor, rotation) */
    MODAL_RIDE_SEAT_PCT = 1 << 5,   /* seat_pct (seat, floor) */
    MODAL_RIDE_MSDV = 1 << 6,       /* msdv */
    MODAL_RIDE_TRAVEL = 1 << 7,     /* travel_rms */
    MODAL_RIDE_SUSPENSION = 1 << 8, /* suspension_rms */
    MODAL_RIDE_TYRE = 1 << 9,       /* tyre_load_rms, tyre_load_ratio */
    MODAL_RIDE_STATIC = 1 << 10,    /* nothing more: sag, tyre_load and suspension_sag
                                       (always computed) alone cost no response */
    MODAL_RIDE_ALL = (1 << 11) - 1
};

typedef struct modal_ride_opts {
    double fmin, fmax;   /* comfort band, Hz; default 0.5, 80 */
    size_t points;       /* log-grid points of the band, odd >= 3; default 1025 */
    int road_case;       /* enum modal_road_case; default MODAL_ROAD_SAME */
    double exposure_s;   /* daily exposure T, s, finite > 0; default 8 h */
    size_t msdv_points;  /* log-grid points over 0.1-0.5 Hz, odd >= 3; default 65 */
    double k_rx, k_ry, k_feet; /* multiplying factors of av_total; 0.63, 0.4, 0.4 */
    unsigned figures;    /* MODAL_RIDE_* bits; default MODAL_RIDE_ALL */
} modal_ride_opts;

void modal_ride_opts_default(modal_ride_opts *o);

/* MODAL_EINPUT with a message naming the option (fmin, fmax, points,
 * exposure, msdv points, factors, figures) unless valid. */
int modal_ride_opts_check(const modal_ride_opts *o, modal_error *err);

/* NaN where a figure was not asked for; an empty seat has occupied 0 and
 * every figure NaN (hgcz -1). */
typedef struct modal_ride_seat {
    int occupied;
    double aw_seat, aw_head, aw_floor; /* m/s^2 */
    double aw_rx, aw_ry;               /* rad/s^2 */
    double av_total;                   /* m/s^2 */
    double seat_pct;                   /* % */
    double a8;                         /* m/s^2 */
    int hgcz;                          /* 0, 1, 2; -1 not computed */
    double vdv_est;                    /* m/s^1.75 */
    double msdv;                       /* m/s^1.5 */
    double travel_rms;                 /* m */
    double sag;                        /* m */
} modal_ride_seat;

typedef struct modal_ride_wheel {
    double suspension_rms;  /* m */
    double tyre_load_rms;   /* N */
    double tyre_load;       /* N, static */
    double tyre_load_ratio; /* 1 */
    double suspension_sag;  /* m */
} modal_ride_wheel;

typedef struct modal_ride_result {
    double speed;       /* m/s */
    double exposure_s;  /* T */
    modal_ride_seat seat[MODAL_NSEATS];
    modal_ride_wheel wheel[MODAL_NWHEELS];
} modal_ride_result;

typedef struct modal_ride_ws modal_ride_ws; /* opaque; one per thread */

/* Workspace for models of up to n DOFs with the options copied in (grids
 * and weightings tabulated once).  NULL on bad options
 * (modal_ride_opts_check) or out of memory. */
modal_ride_ws *modal_ride_ws_create(size_t n, const modal_ride_opts *o);
void modal_ride_ws_destroy(modal_ride_ws *ws); /* NULL is a no-op */

/* The figures of opts.figures on the road (gd0 in m^3 at n0 = 0.1
 * cycles/m, waviness w) at speed v (m/s, > 0); md from modal_modes_create
 * (damped part).  No allocation.  MODAL_EINPUT (message) for gd0 <= 0,
 * non-finite w, v <= 0, a model larger than the workspace; errors of
 * modal_frf_modal. */
int modal_ride_evaluate(const modal_model *m, const modal_modes *md, double gd0,
                        double waviness, double speed, modal_ride_result *res,
                        modal_ride_ws *ws, modal_error *err);

/* ---- the quantities by name ---------------------------------------------- */

/* The quantity names of the figures (the CSV contract of `modal ride`), in
 * this order: aw_z, aw_rx, aw_ry, av_total, seat_pct, a8, hgcz, vdv_est,
 * msdv, seat_travel_rms, suspension_rms, tyre_load_rms, tyre_load_ratio. */
#define MODAL_RIDE_NQUANTITIES 13
const char *modal_ride_quantity_name(int i); /* NULL if out of range */

/* The figures (MODAL_RIDE_* bits) quantity `name` needs (aw_z: seat, head
 * and floor).  MODAL_EINPUT with "quantity 'x': unknown (did you mean
 * 'y'? ...)" otherwise. */
int modal_ride_quantity_lookup(const char *name, unsigned *figures, modal_error *err);

/* ---- the formulas, on their own ---------------------------------------- */

/* A(8) = aw sqrt(T / 8 h) (T in s). */
double modal_ride_a8(double aw, double exposure_s);

/* Annex B zone of A(8): 0 below MODAL_HGCZ_LO, 1 from LO to HI (both
 * included), 2 above; -1 for a negative or non-finite value. */
int modal_ride_hgcz(double a8);

/* "below the caution zone", "in the caution zone", "above the caution
 * zone"; NULL for another value. */
const char *modal_ride_hgcz_name(int zone);

/* 1.4 aw T^(1/4) (6.3.2); aw_f sqrt(T) (Annex D). */
double modal_ride_vdv_est(double aw, double exposure_s);
double modal_ride_msdv(double aw_wf, double exposure_s);

#endif

/* modal/modal.h - libmodal, the 39-DOF vehicle-seat-occupant ride model.
 *
 * One include for the whole public API; every module also has its own
 * header with its contract:
 *   modal/status.h     the status enum and error report every call uses
 *   modal/parse.h      the one number parser (decimal only, finite)
 *   modal/params.h     the parameter set: INI files, key=value assignments
 *   modal/model.h      DOFs, elements, statics, M/C/K and road-input matrices
 *   modal/modes.h      undamped and damped modes, energy shares
 *   modal/outputs.h    named linear outputs: DOFs, floorN, seat_travelN,
 *                      suspensionN, tyre_forceN
 *   modal/frf.h        frequency response road -> any DOF, frequency grids
 *   modal/iso2631.h    ISO 2631-1 frequency weightings (Annex A)
 *   modal/iso8608.h    ISO 8608 road classes
 *   modal/comfort.h    ISO 2631-1 a_w on ISO 8608 roads (frequency domain)
 *   modal/ride.h       the ride figures of one road: total value, SEAT %, A(8),
 *                      caution zone, VDV, MSDV, seat and suspension travel,
 *                      tyre load
 *   modal/road.h       road profiles: shapes, random, measured
 *   modal/expm.h       matrix exponential, Van Loan integrals
 *   modal/sim.h        exact time-domain runs (and modal/sim_csv.h, CSV writer)
 *   modal/tdcomfort.h  ISO 2631-1 measures in the time domain
 *   modal/sweep.h      parameter sweeps over a thread pool
 *   modal/noise.h      the noise floor: which results are rounding noise
 *   modal/choice.h     constraints, feasibility and Pareto marks of options
 *   modal/optimize.h   a constrained optimum within bounds (NLopt COBYLA)
 * Link with `pkg-config --cflags --libs modal`.
 */
#ifndef MODAL_MODAL_H
#define MODAL_MODAL_H

#include "modal/version.h"
#include "modal/status.h"
#include "modal/parse.h"
#include "modal/params.h"
#include "modal/model.h"
#include "modal/modes.h"
#include "modal/outputs.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/comfort.h"
#include "modal/ride.h"
#include "modal/road.h"
#include "modal/expm.h"
#include "modal/sim.h"
#include "modal/sim_csv.h"
#include "modal/tdcomfort.h"
#include "modal/sweep.h"
#include "modal/noise.h"
#include "modal/choice.h"
#include "modal/optimize.h"

#endif

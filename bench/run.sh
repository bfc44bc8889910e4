#!/bin/sh
# bench/run.sh - `make bench`: modal against the independent SciPy implementation.
#
# Runs bench/scipy_modal.py (Debian's python3-numpy/scipy) and $BENCH_MODAL
# (bench/bench_modal.c, in-process timings) on data/params.ini, checks with
# bench/compare.py that their numbers agree (exit 1 if not), prints each
# part's time and the ratio, then whole processes as a user runs them
# (bench/time_commands.py: the four commands of $MODAL beside the SciPy
# implementation as a process, a static hello world and `modal --version`,
# peak RSS, sweeps), the floor, and every target met or MISSED.  Both sides link
# the same Debian OpenBLAS; OPENBLAS_CORETYPE/OPENBLAS_L2_SIZE are left as the
# environment has them (this OpenBLAS needs them on this CPU), so both run the
# same kernels.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
: "${MODAL:?set MODAL to the modal binary}"
: "${BENCH_MODAL:?set BENCH_MODAL to bench_modal}"
PY=/usr/bin/python3
PARAMS=${BENCH_PARAMS:-$root/data/params.ini}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

if ! $PY -c 'import numpy, scipy' 2>/dev/null; then
    echo "bench: $PY lacks numpy/scipy (apt-get install python3-scipy)" >&2
    exit 1
fi
echo "bench: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')," \
     "OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}, load average $(cut -d' ' -f1-3 /proc/loadavg)"

# OpenBLAS single-threaded on both sides: these matrices are small, and
# bench_modal runs it so too (as the modal command does).
OPENBLAS_NUM_THREADS=1 $PY "$here/scipy_modal.py" "$PARAMS" --repeat 5 --json "$T/py.json" \
    --step-csv "$T/py_step.csv" --frf-csv "$T/py_frf.csv" >/dev/null || {
    echo "bench: FAILED: scipy_modal.py" >&2; exit 1; }
"$BENCH_MODAL" "$PARAMS" --repeat 21 --json "$T/c.json" \
    --step-csv "$T/c_step.csv" --frf-csv "$T/c_frf.csv" >/dev/null || {
    echo "bench: FAILED: bench_modal" >&2; exit 1; }
$PY "$here/time_commands.py" "$MODAL" "$PARAMS" "$T/cmd.json" "$T" || status_cmd=1
$PY "$here/compare.py" "$T"
status=$?
[ "${status_cmd:-0}" -eq 0 ] || status=1
exit $status

#!/bin/sh
# Install the Debian packages modal needs, if any are missing.
# Idempotent and silent when everything is present.  Usage: tools/deps.sh [build|bench|fuzz|cluster|report]
# (report: headless Chromium, which the tests of `modal report` render the HTML with)
set -u
pkgs="build-essential pkg-config python3 liblapacke-dev libopenblas-dev libopenblas-pthread-dev libfftw3-dev libinih-dev libjansson-dev libnlopt-dev cmake dpkg-dev libcmocka-dev gnuplot-nox groff-base"
case "${1:-build}" in
  bench) pkgs="$pkgs python3-scipy python3-numpy time" ;;
  report) pkgs="$pkgs chromium" ;;
  fuzz) pkgs="$pkgs clang libclang-rt-14-dev" ;;
  cluster) pkgs="$pkgs parallel munge slurmctld slurmd slurm-client" ;;
esac
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "deps: installing:$missing" >&2
if [ "$(id -u)" -eq 0 ]; then SUDO=""; elif command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else SUDO="none"; fi
if [ "$SUDO" = none ] || ! command -v apt-get >/dev/null 2>&1; then
  echo "deps: cannot install automatically; run as root:" >&2
  echo "  apt-get update && apt-get install -y$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null 2>&1 || true
if ! $SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null; then
  echo "deps: apt-get failed; run: apt-get update && apt-get install -y$missing" >&2
  exit 1
fi

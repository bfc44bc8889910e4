#!/bin/sh
# Build libnlopt.a for the static modal executable: Debian ships NLopt only as
# a shared library (libnlopt-dev has no archive), so this builds the archive
# from Debian's own source package of the installed version (apt-get source,
# with Debian's patches), its C algorithms only, with cmake.  The shared link
# (MODAL_LINK=shared), libmodal.so and the tests use the system's libnlopt.
# Usage: tools/nlopt-static.sh OUTDIR  (writes OUTDIR/libnlopt.a; does nothing
# when it is there for the installed version).
set -eu
out=${1:?usage: tools/nlopt-static.sh OUTDIR}
version=$(dpkg-query -W -f='${Version}' libnlopt-dev 2>/dev/null) || {
  echo "nlopt-static: libnlopt-dev is not installed (tools/deps.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
if [ -f "$out/libnlopt.a" ] && [ "$(cat "$out/version" 2>/dev/null)" = "$version" ]; then
  exit 0
fi
echo "nlopt-static: building libnlopt.a from Debian's source of nlopt $version" >&2
rm -rf "$out/apt" "$out/src" "$out/build" "$out/libnlopt.a"
mkdir -p "$out/apt/parts" "$out/apt/lists/partial" "$out/apt/cache/archives/partial" "$out/src"
codename=$(. /etc/os-release && echo "${VERSION_CODENAME:?}")
cat >"$out/apt/parts/debian-src.sources" <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename $codename-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
# a private apt state: the machine's own configuration is not touched
apt_private() {
  apt-get -q -o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$out/apt/parts" \
    -o Dir::State::Lists="$out/apt/lists" -o Dir::Cache="$out/apt/cache" \
    -o Debug::NoLocking=1 -o APT::Sandbox::User=root "$@"
}
log=$out/build.log
if ! apt_private update >"$log" 2>&1 ||
   ! (cd "$out/src" && apt_private source "nlopt=$version") >>"$log" 2>&1; then
  echo "nlopt-static: could not fetch Debian's source of nlopt $version (see $log)" >&2
  exit 1
fi
srcdir=$(find "$out/src" -mindepth 1 -maxdepth 1 -type d -name 'nlopt-*' | head -1)
if ! cmake -S "$srcdir" -B "$out/build" -DBUILD_SHARED_LIBS=OFF -DCMAKE_BUILD_TYPE=Release \
       -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DNLOPT_CXX=OFF -DNLOPT_FORTRAN=OFF \
       -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF -DNLOPT_GUILE=OFF \
       -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF >>"$log" 2>&1 ||
   ! cmake --build "$out/build" -j "$(nproc)" >>"$log" 2>&1; then
  echo "nlopt-static: the build of libnlopt.a failed (see $log)" >&2
  exit 1
fi
cp "$out/build/libnlopt.a" "$out/libnlopt.a.tmp"
mv "$out/libnlopt.a.tmp" "$out/libnlopt.a"
echo "$version" >"$out/version"
rm -rf "$out/apt" "$out/src" "$out/build"

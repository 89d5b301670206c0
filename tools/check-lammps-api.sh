#!/usr/bin/env bash
# Check PLANTCELL against the current LAMMPS API: fetch Debian trixie's LAMMPS source (4Feb2025),
# build LAMMPS with PLANTCELL compiled in plus the plugin, and run the C++ and fast Python tests.
#
#   tools/check-lammps-api.sh [SUITE]        (default SUITE: trixie)
#
# Exit 0 when everything passes, or when the source cannot be downloaded (then it says
# "skipped"); exit 1 when a build or a test fails. Reuses build/api-<SUITE> on a second call.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
suite=${1:-trixie}
base=${PLANTCELL_BUILD:-$root/build}
bdir=$base/api-$suite

bash "$root/tools/install-deps.sh"
if ! tree=$(bash "$root/tools/get-lammps-source.sh" "$base/lammps-source-$suite" "$suite"); then
  echo "check-lammps-api: skipped: the LAMMPS source of suite '$suite' could not be downloaded"
  exit 0
fi
echo "check-lammps-api: LAMMPS tree $tree"
t0=$SECONDS
if [ ! -f "$bdir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$bdir" -DLAMMPS_SOURCE_DIR="$tree" > "$base/api-$suite-configure.log"
fi
cmake --build "$bdir" --parallel "$(nproc)" > "$base/api-$suite-build.log" 2>&1 || {
  tail -n 40 "$base/api-$suite-build.log"; echo "check-lammps-api: build against $tree FAILED"; exit 1; }
echo "check-lammps-api: built in $((SECONDS - t0)) s"
ctest --test-dir "$bdir" --output-on-failure -R 'cpp.unit|python.fast|harness' > "$base/api-$suite-ctest.log" 2>&1 || {
  tail -n 60 "$base/api-$suite-ctest.log"; echo "check-lammps-api: tests against $tree FAILED"; exit 1; }
grep -E "tests passed|tests failed" "$base/api-$suite-ctest.log" | sed 's/^/check-lammps-api: /'
echo "check-lammps-api: LAMMPS $(sed -n 's/#define LAMMPS_VERSION "\(.*\)"/\1/p' "$tree/src/version.h") OK"

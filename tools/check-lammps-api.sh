#!/usr/bin/env bash
# Check PLANTCELL against the current LAMMPS API: fetch Debian trixie's LAMMPS source (4Feb2025),
# build LAMMPS with PLANTCELL compiled in plus the plugin, and run the C++ and fast Python tests;
# with a tree that has the RHEO package, also the fluid benchmark's RHEO reference, quick.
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
# Trees with the RHEO package (4Feb2025; not 29Sep2021) also build RHEO and BPM, which it needs:
# the second reference of bench/rheo_reference.py, run quick after the tests (below).
extra=""
if [ -d "$tree/src/RHEO" ]; then extra="RHEO;BPM"; fi
t0=$SECONDS
if [ ! -f "$bdir/CMakeCache.txt" ] ||
   ! grep -qx "PLANTCELL_EXTRA_PACKAGES:STRING=$extra" "$bdir/CMakeCache.txt"; then
  cmake -S "$root" -B "$bdir" -DLAMMPS_SOURCE_DIR="$tree" -DPLANTCELL_EXTRA_PACKAGES="$extra" \
    > "$base/api-$suite-configure.log"
fi
cmake --build "$bdir" --parallel "$(nproc)" > "$base/api-$suite-build.log" 2>&1 || {
  tail -n 40 "$base/api-$suite-build.log"; echo "check-lammps-api: build against $tree FAILED"; exit 1; }
echo "check-lammps-api: built in $((SECONDS - t0)) s"
ctest --test-dir "$bdir" --output-on-failure -R 'cpp.unit|python.fast|harness' > "$base/api-$suite-ctest.log" 2>&1 || {
  tail -n 60 "$base/api-$suite-ctest.log"; echo "check-lammps-api: tests against $tree FAILED"; exit 1; }
grep -E "tests passed|tests failed" "$base/api-$suite-ctest.log" | sed 's/^/check-lammps-api: /'
if [ -n "$extra" ]; then
  # the fluid box benchmark with its RHEO reference, quick (1,600 particles, 200 steps, one
  # repeat, 20 steps under callgrind when valgrind is there; about a minute): its three decks
  # run on this LAMMPS. Numbers to build/, not bench/results (bench/README.md has the real run).
  cg=20; command -v valgrind > /dev/null || cg=0
  /usr/bin/python3 "$root/bench/rheo_reference.py" --build "$bdir" --n 40 --steps 200 --repeats 1 \
    --callgrind-steps "$cg" --out "$base/api-$suite-rheo-reference.csv" \
    > "$base/api-$suite-rheo-reference.log" 2>&1 || {
    tail -n 30 "$base/api-$suite-rheo-reference.log"
    echo "check-lammps-api: bench/rheo_reference.py against $tree FAILED"; exit 1; }
  echo "check-lammps-api: bench/rheo_reference.py (quick) ran: $base/api-$suite-rheo-reference.log"
fi
echo "check-lammps-api: LAMMPS $(sed -n 's/#define LAMMPS_VERSION "\(.*\)"/\1/p' "$tree/src/version.h") OK"

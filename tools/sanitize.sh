#!/usr/bin/env bash
# Sanitizer tier: LAMMPS, PLANTCELL (compiled in and as the plugin) and the tests built with
# AddressSanitizer + UndefinedBehaviorSanitizer in their own build folder, then
#   1. the C++ tests (ctest cpp.unit and the harness.* force-style cases), leak checking on;
#   2. the fast Python tests (pytest -m "not mpi and not slow") in a Python with libasan
#      preloaded, leak checking off (CPython keeps its interned objects until exit by design);
#   3. one short tissue run (examples/tissue7, 48 wall particles, 2 states x 200 steps, dt
#      auto) with the sanitized lmp on 1 and 2 MPI ranks, leak checking on;
#   4. valgrind memcheck on the same run with the default build's lmp (when both are there).
# Any sanitizer or memcheck report fails the script (exit 1) and is printed.
#
#   tools/sanitize.sh [all|build|test]      (default: all = build, then test)
#
# Environment:
#   PLANTCELL_ASAN_BUILD  sanitizer build folder (default: <repo>/build-asan)
#   PLANTCELL_BUILD       default build folder, whose LAMMPS source (lammps-source/) is reused
#                         and whose lmp valgrind runs (default: <repo>/build)
#   LAMMPS_SOURCE_DIR     use this LAMMPS tree instead
#   PLANTCELL_SANITIZE    sanitizers (default: address,undefined)
#   PLANTCELL_VALGRIND=0  skip step 4
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
asan=${PLANTCELL_ASAN_BUILD:-$root/build-asan}
base=${PLANTCELL_BUILD:-$root/build}
sanitize=${PLANTCELL_SANITIZE:-address,undefined}
cmd=${1:-all}
py=/usr/bin/python3
say() { printf 'sanitize: %s\n' "$*"; }

build() {
  local t0=$SECONDS
  bash "$root/tools/install-deps.sh"
  mkdir -p "$asan"
  [ -f "$asan/.gitignore" ] || echo '*' > "$asan/.gitignore"   # an untracked build folder
  if [ ! -f "$asan/CMakeCache.txt" ]; then
    local extra=()
    if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
      extra+=("-DLAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR")
    elif [ ! -e "$asan/lammps-source" ] && ls "$base"/lammps-source/lammps-*/src/version.h >/dev/null 2>&1; then
      # the default build's Debian source package: CMake's fetch step finds it there and stops
      ln -s "$base/lammps-source" "$asan/lammps-source"
    fi
    say "configuring $asan (-fsanitize=$sanitize, RelWithDebInfo)"
    cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLANTCELL_SANITIZE="$sanitize" \
          "${extra[@]}" > "$asan/configure.log" 2>&1 || {
      tail -n 30 "$asan/configure.log"; say "configure FAILED"; exit 1; }
  fi
  say "building LAMMPS, plugin and tests with sanitizers"
  cmake --build "$asan" --parallel "$(nproc)" > "$asan/build.log" 2>&1 || {
    grep -m 20 -E 'error:|undefined reference' "$asan/build.log" || true; tail -n 10 "$asan/build.log"
    say "build FAILED (log: $asan/build.log)"; exit 1; }
  say "built in $((SECONDS - t0)) s"
}

# Every sanitized process writes its ASan/LSan reports to $reports/report.<pid> (log_path), so a
# report from a child process (lmp started by a test, a second MPI rank) is not lost in its
# output. GCC's UBSan, linked next to ASan, ignores log_path and prints to stderr: with
# -fno-sanitize-recover it also ends the process (exit 1), and the step's logs are searched.
reports=$asan/sanitizer-reports
set_options() {  # set_options <detect_leaks 0|1>
  local common="halt_on_error=1:log_path=$reports/report" s
  export ASAN_OPTIONS="$common:detect_leaks=$1:check_initialization_order=1"
  # full stacks for leaks, so that the suppressions can match Open MPI's frames
  [ "$1" = 0 ] || ASAN_OPTIONS+=":fast_unwind_on_malloc=0"
  export UBSAN_OPTIONS="$common:print_stacktrace=1"
  export LSAN_OPTIONS="print_suppressions=0"
  # targeted suppressions for third-party frames, one file per tool (tools/sanitizer-*.supp)
  s=$root/tools/sanitizer-asan.supp;  if [ -f "$s" ]; then ASAN_OPTIONS+=":suppressions=$s"; fi
  s=$root/tools/sanitizer-ubsan.supp; if [ -f "$s" ]; then UBSAN_OPTIONS+=":suppressions=$s"; fi
  s=$root/tools/sanitizer-lsan.supp;  if [ -f "$s" ]; then LSAN_OPTIONS+=":suppressions=$s"; fi
}

# Reports written since the last call, and sanitizer messages in the step's logs: print them,
# count the step into $failures.
failures=0
check_reports() {  # check_reports <step name> <log file...>
  local step=$1 files f hits=""
  shift
  files=("$reports"/report.*)
  [ -e "${files[0]}" ] || files=()
  if [ $# -gt 0 ]; then
    hits=$(grep -s -n -E 'runtime error:|ERROR: (Address|Leak|UndefinedBehavior)Sanitizer|Sanitizer: CHECK failed' "$@" || true)
  fi
  if [ ${#files[@]} -gt 0 ] || [ -n "$hits" ]; then
    say "$step: SANITIZER REPORTS:"
    for f in "${files[@]}"; do echo "--- $f"; cat "$f"; done
    if [ -n "$hits" ]; then echo "--- in the logs:"; echo "$hits" | head -n 40; fi
    if [ ${#files[@]} -gt 0 ]; then mkdir -p "$reports/seen" && mv "${files[@]}" "$reports/seen/"; fi
    failures=$((failures + 1))
  fi
}

step_ok() {  # step_ok <name> <rc> <seconds>
  if [ "$2" -ne 0 ]; then
    say "$1: FAILED (exit $2) after $3 s"
    failures=$((failures + 1))
  else
    say "$1: passed in $3 s"
  fi
}

tissue_run() {  # tissue_run <dir> <launcher...>: the short tissue7 run in <dir>
  local dir=$1; shift
  rm -rf "$dir" && mkdir -p "$dir/tissue7" "$dir/common"
  cp "$root/examples/common/drying.in" "$dir/common/"
  cp "$root/examples/tissue7/tissue7.in" "$dir/tissue7/"
  (cd "$dir/tissue7" && "$@" -in tissue7.in -var nwall 48 -var steps 200 -var nstates 2 -var steady_tol 0 \
     -var images no -log log.lammps -nocite > screen.txt 2>&1)
}

run_tests() {
  local lmpdir=$asan/lammps rc t
  [ -x "$lmpdir/lmp" ] || { say "no sanitized build in $asan: run tools/sanitize.sh build"; exit 1; }
  rm -rf "$reports" && mkdir -p "$reports"
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  # the environment tests/CMakeLists.txt gives the pytest tiers, on the sanitized build
  export PYTHONPATH="$asan/lammps-tree/python:$root/tools" PLANTCELL_PYTHON=$py
  export PLANTCELL_ROOT=$root PLANTCELL_BUILD=$asan LAMMPS_POTENTIALS=$root/potentials
  export PLANTCELL_PLUGIN=$asan/plantcellplugin.so
  export LD_LIBRARY_PATH="$lmpdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" PATH="$lmpdir:$PATH"

  # 1. C++: GoogleTest and LAMMPS' force-style harness, sanitized executables, leaks checked
  set_options 1
  t=$SECONDS; rc=0
  ctest --test-dir "$asan" --output-on-failure -R '^(cpp\.unit|harness\..*)$' > "$asan/ctest-cpp.log" 2>&1 || rc=$?
  grep -E "tests passed|tests failed" "$asan/ctest-cpp.log" | sed 's/^/sanitize: cpp: /' || true
  [ $rc -eq 0 ] || tail -n 60 "$asan/ctest-cpp.log"
  step_ok "C++ tests (cpp.unit, harness.*)" $rc $((SECONDS - t))
  check_reports "C++ tests" "$asan/ctest-cpp.log"

  # 2. fast Python tests: /usr/bin/python3 is not sanitized, so libasan is preloaded ahead of
  # the sanitized liblammps.so and plugin, with libstdc++ (python3 does not link it, and ASan
  # must find the real __cxa_throw at start-up to intercept LAMMPS' C++ exceptions); leak
  # checking off: CPython keeps objects alive until exit by design
  set_options 0
  t=$SECONDS; rc=0
  LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libstdc++.so)" \
    "$py" -m pytest -q -p no:cacheprovider --capture=sys "$root/tests/python" -m "not mpi and not slow" \
    > "$asan/pytest-fast.log" 2>&1 || rc=$?
  tail -n 1 "$asan/pytest-fast.log" | sed 's/^/sanitize: python.fast: /'
  [ $rc -eq 0 ] || tail -n 80 "$asan/pytest-fast.log"
  step_ok "python.fast" $rc $((SECONDS - t)); check_reports "python.fast" "$asan/pytest-fast.log"

  # 3. a short tissue drying with the sanitized lmp, 1 and 2 ranks, leaks checked
  set_options 1
  local n
  for n in 1 2; do
    t=$SECONDS; rc=0
    tissue_run "$asan/tissue-${n}ranks" mpirun -np $n "$lmpdir/lmp" || rc=$?
    [ $rc -eq 0 ] || tail -n 40 "$asan/tissue-${n}ranks/tissue7/screen.txt"
    step_ok "tissue7 (ASan+UBSan lmp, $n rank(s), 400 steps)" $rc $((SECONDS - t))
    check_reports "tissue7 $n rank(s)" "$asan/tissue-${n}ranks/tissue7/screen.txt"
  done
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS

  # 4. valgrind memcheck on the default build's lmp, 1 rank: invalid accesses, uninitialised
  # values, and definite leaks outside Open MPI (its own suppressions + tools/valgrind.supp)
  if [ "${PLANTCELL_VALGRIND:-1}" = 0 ]; then
    say "valgrind: skipped (PLANTCELL_VALGRIND=0)"
  elif ! command -v valgrind > /dev/null; then
    say "valgrind: skipped (not installed)"
  elif [ ! -x "$base/lammps/lmp" ]; then
    say "valgrind: skipped (no default build in $base)"
  else
    local vsupp=() vdir=$asan/tissue-valgrind
    for f in /usr/share/openmpi/openmpi-valgrind.supp "$root/tools/valgrind.supp"; do
      if [ -f "$f" ]; then vsupp+=("--suppressions=$f"); fi
    done
    t=$SECONDS; rc=0
    PATH="$base/lammps:$PATH" LD_LIBRARY_PATH="$base/lammps" \
      tissue_run "$vdir" valgrind --tool=memcheck --error-exitcode=99 --track-origins=yes \
        --leak-check=full --errors-for-leak-kinds=definite --num-callers=50 \
        --log-file="$asan/valgrind.log" "${vsupp[@]}" "$base/lammps/lmp" || rc=$?
    grep -E "ERROR SUMMARY|definitely lost:|suppressed:" "$asan/valgrind.log" | sed 's/^==[0-9]*== */sanitize: valgrind: /'
    if [ $rc -eq 99 ]; then
      say "valgrind: MEMCHECK ERRORS:"; cat "$asan/valgrind.log"
    elif [ $rc -ne 0 ]; then
      tail -n 40 "$vdir/tissue7/screen.txt"
    fi
    step_ok "tissue7 (valgrind memcheck, default build, 1 rank)" $rc $((SECONDS - t))
  fi

  if [ $failures -ne 0 ]; then
    say "FAILED: $failures step(s) failed or reported (logs in $asan)"
    exit 1
  fi
  say "clean: no sanitizer or memcheck report"
}

case "$cmd" in
  all) t0=$SECONDS; build; run_tests; say "tier done in $((SECONDS - t0)) s" ;;
  build) build ;;
  test) run_tests ;;
  *) sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; [ "$cmd" = help ] || exit 2 ;;
esac

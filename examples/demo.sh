#!/usr/bin/env bash
# The README's main job: the 19-cell tissue dried from X/X0 = 1.0 to 0.3.
# Expects build/env.sh to be sourced (tools/run demo does that).
#   examples/demo.sh [quick]  48 wall particles per cell, 2 MPI ranks: within 1 % of the
#                             converged answer (README, "Accuracy, cost and the time step")
#   examples/demo.sh full     96 per cell (0.1 %; finer walls in the pictures), ~10 x the cost
# The deck's defaults (examples/common/drying.in): each state runs to steady state, the time
# step is chosen by fix plantcell/fluid (dt auto 0.7), the first state settles.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mode=${1:-quick}
# everything, pictures included, goes to build/demo/ (never into examples/)
out=${PLANTCELL_DEMO_OUT:-${PLANTCELL_BUILD:-$here/../build}/demo}
py=${PLANTCELL_PYTHON:-python3}
ranks=$(( $(nproc) >= 2 ? 2 : 1 ))
case "$mode" in
  full)  nwall=96; vars=(-var nwall 96) ;;
  quick) nwall=48; vars=(-var nwall 48) ;;
  *) echo "usage: $0 [full|quick]" >&2; exit 2 ;;
esac
run=$out/tissue19-$mode
rm -rf "$run" && mkdir -p "$run/common" "$run/tissue19"
cp "$here/common/drying.in" "$run/common/"
cp "$here/tissue19/tissue19.in" "$run/tissue19/"
cd "$run/tissue19"
echo "plantcell demo: 19-cell tissue, $mode resolution, dried through X/X0 = 1.0 0.8 0.6 0.4 0.3 on $ranks MPI rank(s)"
echo "plantcell demo: working in $run/tissue19"
t0=$SECONDS
# line-buffered, so progress shows as it happens (and errors are not lost in a pipe)
mpirun -np "$ranks" stdbuf -oL lmp -in tissue19.in "${vars[@]}" -log log.lammps -nocite \
  | grep --line-buffered -E "plantcell/drying: (state|end)|ERROR|tissue19.data:" \
  | sed -u 's/^Fix plantcell\/drying: /  /'
echo "plantcell demo: simulation took $((SECONDS - t0)) s"
"$py" -m plantcell.plot tissue19.csv --out fig13.png --n-wall "$nwall" \
  --title "19-cell tissue drying ($mode resolution)"
echo "plantcell demo: wall wrinkling of the internal cells per state (solidity 1 = taut, convex):"
"$py" -m plantcell.wrinkle tissue19.dump --cells tissue19.csv.cells --png walls.png | sed 's/^/  /'
echo "plantcell demo: results in $run/tissue19:"
echo "  tissue19.csv (per state), tissue19.csv.cells (per cell), fig13.png (curves),"
echo "  tissue19.<step>.png (a picture per state), walls.png (internal walls at X/X0 = 0.3),"
echo "  tissue19.dump (OVITO), log.lammps"
echo "  reference: examples/tissue19/results-full-1ranks/ (96 wall particles per cell, the same recipe: logs, CSVs)"
echo "  drained cells with wrinkled walls: examples/wrinkling19 (fix plantcell/drying 'water mass')"

#!/usr/bin/env bash
# Run the tissue examples in a scratch copy and collect their logs, CSVs and pictures back
# into examples/<name>/results-<mode>-<ranks>/. Expects build/env.sh to be sourced.
#   examples/run_examples.sh [quick|full] [ranks] [name ...]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mode=${1:-quick}; ranks=${2:-2}; shift $(( $# >= 2 ? 2 : $# ))
names=("$@"); [ ${#names[@]} -gt 0 ] || names=(tissue7 tissue19 tissue37 voids18 voids36 hardening19 wrinkling19)
case "$mode" in
  full)  vars=(-var nwall 96 -var dt 2e-9 -var steps 40000) ;;
  quick) vars=(-var nwall 48 -var dt 3e-9 -var steps 25000) ;;
  *) echo "usage: $0 [quick|full] [ranks] [name ...]" >&2; exit 2 ;;
esac
scratch=${PLANTCELL_BUILD:-$here/../build}/examples-$mode-$ranks
for n in "${names[@]}"; do
  v=("${vars[@]}")
  # outer cells of the hardening run dry to X/X0 = 0.2: their walls weigh a fifth, and the
  # quick step (3 ns) is then at the edge of stability (it stopped once at 1 rank): use 2 ns
  if [ "$n" = hardening19 ] && [ "$mode" = quick ]; then v=(-var nwall 48 -var dt 2e-9 -var steps 37500); fi
  rm -rf "$scratch/$n" && mkdir -p "$scratch/$n" "$scratch/common"
  cp "$here/common/drying.in" "$scratch/common/"
  cp "$here/$n/$n.in" "$scratch/$n/"
  t0=$SECONDS
  if ! (cd "$scratch/$n" && mpirun -np "$ranks" stdbuf -oL lmp -in "$n.in" "${v[@]}" -log log.lammps -nocite > screen.txt); then
    echo "$n: FAILED after $((SECONDS - t0)) s: $(grep -m1 ERROR "$scratch/$n/screen.txt")"
    continue
  fi
  (cd "$scratch/$n" && /usr/bin/python3 -m plantcell.plot "$n.csv" --out fig13.png \
      --n-wall "$( [ "$mode" = full ] && echo 96 || echo 48 )" --title "$n ($mode, $ranks ranks)" > predict.txt \
   && /usr/bin/python3 -m plantcell.wrinkle "$n.dump" --cells "$n.csv.cells" --png walls.png \
        --moisture-png moisture.png > wrinkle.txt)
  out=$here/$n/results-$mode-${ranks}ranks
  rm -rf "$out" && mkdir -p "$out"
  cp "$scratch/$n/log.lammps" "$scratch/$n/$n.csv" "$scratch/$n/$n.csv.cells" \
     "$scratch/$n/fig13.png" "$scratch/$n/predict.txt" "$scratch/$n/wrinkle.txt" "$scratch/$n/walls.png" "$scratch/$n/moisture.png" "$out/"
  last=$(ls "$scratch/$n"/$n.*.png 2>/dev/null | sort -t. -k2 -n | tail -n 1 || true)
  [ -n "$last" ] && cp "$last" "$out/final-state.png"
  # full runs keep the picture of every state (start and end of each), as the paper's figures
  if [ "$mode" = full ]; then cp "$scratch/$n"/$n.*.png "$out/"; fi
  echo "$n: $((SECONDS - t0)) s, results in $out"
done

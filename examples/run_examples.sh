#!/usr/bin/env bash
# Run the examples in a scratch folder, build/examples-<mode>-<ranks>/<name>/, and collect
# their logs, CSVs and small text outputs (predict.txt, wrinkle.txt) back into
# examples/<name>/results-<mode>-<ranks>ranks/. Pictures (curves, walls, a picture per state)
# stay in the scratch folder: they are not committed (the few the docs show are in doc/img/).
# Expects build/env.sh to be sourced.
#   examples/run_examples.sh [quick|full] [ranks] [name ...]
# A variant of a drying example (its deck with more -var settings) goes to
# results-<variant>-<mode>-<ranks>ranks/, e.g. micrograph27's drained run:
#   VARIANT=drained VARS='-var water mass -var floor none -var nstates 10 -var coarse_inertia fluid
#     -var states "1.0 0.9 0.8 0.7 0.6 0.5 0.4 0.3 0.2 0.1"' examples/run_examples.sh quick 1 micrograph27
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mode=${1:-quick}; ranks=${2:-2}; shift $(( $# >= 2 ? 2 : $# ))
names=("$@"); [ ${#names[@]} -gt 0 ] || names=(single-cell tissue7 tissue19 tissue37 voids18 voids36 hardening19 wrinkling19)
if [ -n "${VARS:-}" ] && [ -z "${VARIANT:-}" ]; then
  echo "$0: VARS needs VARIANT, the name of the variant's results (results-<variant>-...)" >&2; exit 2
fi
case "$mode" in
  full)  vars=(-var nwall 96) ;;
  quick) vars=(-var nwall 48) ;;
  *) echo "usage: $0 [quick|full] [ranks] [name ...]" >&2; exit 2 ;;
esac
py=${PLANTCELL_PYTHON:-python3}
# empty a results folder for a new run, keeping its .gitignore (the large per-cell tables)
fresh_results() { mkdir -p "$1" && find "$1" -mindepth 1 ! -name .gitignore -delete; }
scratch=${PLANTCELL_BUILD:-$here/../build}/examples-${VARIANT:+$VARIANT-}$mode-$ranks
for n in "${names[@]}"; do
  if [ -n "${VARIANT:-}" ] && { [ "$n" = single-cell ] || [ -f "$here/$n/in.$n" ]; }; then
    echo "$n: a variant (VARIANT=$VARIANT) is for the drying examples only; skipped" >&2
    continue
  fi
  if [ "$n" = single-cell ]; then
    # one cell inflating to turgor: the deck's own defaults at full resolution; quick as in
    # tests/python/test_fix_osmosis.py (48 wall particles, 40,000 steps of 4 ns). Only a log.
    if [ "$mode" = full ]; then nw=96; v=(); else nw=48; v=(-var steps 40000 -var dt 4e-9); fi
    rm -rf "$scratch/$n" && mkdir -p "$scratch/$n"
    cp "$here/$n/in.$n" "$scratch/$n/"
    t0=$SECONDS
    if ! (cd "$scratch/$n" && "$py" -m plantcell.tissue --rings 0 --n-wall "$nw" --out cell1.data > screen.txt \
          && mpirun -np "$ranks" stdbuf -oL lmp -in "in.$n" "${v[@]}" -log log.lammps -nocite >> screen.txt); then
      echo "$n: FAILED after $((SECONDS - t0)) s: $(grep -m1 ERROR "$scratch/$n/screen.txt")"
      continue
    fi
    out=$here/$n/results-$mode-${ranks}ranks
    fresh_results "$out"
    cp "$scratch/$n/log.lammps" "$out/"
    echo "$n: $((SECONDS - t0)) s, log in $out"
    continue
  fi
  if [ -f "$here/$n/in.$n" ]; then
    # a deck of its own that builds its scene (pectin-strips): run as it is; only a log
    rm -rf "$scratch/$n" && mkdir -p "$scratch/$n"
    cp "$here/$n/in.$n" "$scratch/$n/"
    t0=$SECONDS
    if ! (cd "$scratch/$n" && mpirun -np "$ranks" stdbuf -oL lmp -in "in.$n" -log log.lammps -nocite > screen.txt); then
      echo "$n: FAILED after $((SECONDS - t0)) s: $(grep -m1 ERROR "$scratch/$n/screen.txt")"
      continue
    fi
    out=$here/$n/results-${ranks}ranks
    fresh_results "$out"
    cp "$scratch/$n/log.lammps" "$out/"
    echo "$n: $((SECONDS - t0)) s, log in $out"
    continue
  fi
  v=("${vars[@]}")
  if [ -n "${VARS:-}" ]; then eval "v+=($VARS)"; fi    # a variant's settings (quoted words kept)
  rm -rf "$scratch/$n" && mkdir -p "$scratch/$n" "$scratch/common"
  cp "$here/common/drying.in" "$scratch/common/"
  cp "$here/$n/$n.in" "$scratch/$n/"
  # an example's own input files (micrograph27's label image)
  for f in "$here/$n"/*.png "$here/$n"/*.tif; do [ -e "$f" ] && cp -L "$f" "$scratch/$n/"; done
  t0=$SECONDS
  if ! (cd "$scratch/$n" && mpirun -np "$ranks" stdbuf -oL lmp -in "$n.in" "${v[@]}" -log log.lammps -nocite > screen.txt); then
    echo "$n: FAILED after $((SECONDS - t0)) s: $(grep -m1 ERROR "$scratch/$n/screen.txt")"
    continue
  fi
  # hardening19 also gets the per-ring curves (rings.png; their numbers go to predict.txt)
  rings=(); [ "$n" = hardening19 ] && rings=(--rings rings.png)
  (cd "$scratch/$n" && "$py" -m plantcell.plot "$n.csv" --out fig13.png "${rings[@]}" \
      --n-wall "$( [ "$mode" = full ] && echo 96 || echo 48 )" --title "$n ($mode, $ranks ranks)" > predict.txt \
   && "$py" -m plantcell.wrinkle "$n.dump" --cells "$n.csv.cells" --png walls.png \
        --moisture-png moisture.png > wrinkle.txt)
  out=$here/$n/results-${VARIANT:+$VARIANT-}$mode-${ranks}ranks
  fresh_results "$out"
  cp "$scratch/$n/log.lammps" "$scratch/$n/$n.csv" "$scratch/$n/$n.csv.cells" \
     "$scratch/$n/predict.txt" "$scratch/$n/wrinkle.txt" "$out/"
  echo "$n: $((SECONDS - t0)) s, results in $out"
  echo "$n: pictures (fig13.png, walls.png, moisture.png, $n.<step>.png) in $scratch/$n"
done

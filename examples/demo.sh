#!/usr/bin/env bash
# The README's main job. Expects build/env.sh to be sourced (tools/run demo does that).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${PLANTCELL_DEMO_OUT:-$PLANTCELL_BUILD/demo}
mkdir -p "$out"

echo "plantcell demo: the 19-cell tissue drying demo comes with the tissue issue (not built yet);"
echo "plantcell demo: running the pectin-layer example examples/pectin-strips instead."
cd "$out"
lmp -in "$here/pectin-strips/in.pectin-strips" -log "$out/log.pectin-strips" -nocite \
  | grep -E '^ +[0-9]+ +[-0-9.e+]+ +[-0-9.e+]+ |pectin-strips:|Loop time'
echo "plantcell demo: log in $out/log.pectin-strips"

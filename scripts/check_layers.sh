#!/usr/bin/env bash
# Layer check (ARCHITECTURE.md, docs/architecture.md): a header or source of a module includes rotorsim headers
# of its own layer or of lower layers only. Exit 1 and list the offending lines otherwise.
#   0 core math model | 1 structure hub control aero inflow wake | 2 assembly | 3 solve time | 4 coupling trim |
#   5 io simulation   (apps/, tests/, bench/, examples/ may include anything)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
declare -A layer=([core]=0 [math]=0 [model]=0 [structure]=1 [hub]=1 [control]=1 [aero]=1 [inflow]=1 [wake]=1
  [assembly]=2 [solve]=3 [time]=3 [coupling]=4 [trim]=4 [io]=5 [simulation]=5)
bad=0
checked=0
while IFS= read -r file; do
  rel=${file#include/rotorsim/}
  rel=${rel#src/}
  mod=${rel%%/*}
  [[ -n ${layer[$mod]+x} ]] || { echo "check_layers: $file: module '$mod' has no layer"; bad=1; continue; }
  checked=$((checked + 1))
  while IFS=: read -r line inc; do
    dep=$(sed -E 's@.*"rotorsim/([a-z_]+)/.*@\1@' <<<"$inc")
    [[ -n ${layer[$dep]+x} ]] || { echo "$file:$line: includes unknown module '$dep'"; bad=1; continue; }
    if ((layer[$dep] > layer[$mod])); then
      echo "$file:$line: $mod (layer ${layer[$mod]}) includes $dep (layer ${layer[$dep]}): $inc"
      bad=1
    fi
  done < <(grep -nE '^#include "rotorsim/' "$file" | sed -E 's/^([0-9]+):/\1:/' || true)
done < <(find include/rotorsim src -name '*.hpp' -o -name '*.cpp' | sort)
if ((bad)); then
  echo "check_layers: FAILED (a module may include only its own or lower layers)"
  exit 1
fi
echo "check_layers: $checked files, no header or source includes a higher layer"

#!/usr/bin/env bash
# tests/cli/generic_code_names_no_plant.sh AFSMC SOURCE_DIR: the generic floors (src/, app/) name
# no plant of the registry (`afsmc schema --list-plants`, each name as a word, with _ or - between
# its parts, any case) and no "REMUS": what is a plant's comes through its hooks (plant_list.hpp).
set -euo pipefail
afsmc="$1"
src="$2"
mapfile -t plants < <("$afsmc" schema --list-plants)
[ "${#plants[@]}" -ge 4 ] || { echo "FAIL: --list-plants named ${#plants[@]} plants" >&2; exit 1; }
pattern="remus"
for p in "${plants[@]}"; do pattern="$pattern|\\b${p//_/[_-]}\\b"; done
if found="$(grep -rniE "$pattern" "$src/src" "$src/app")"; then
  echo "FAIL: generic code names a plant (move it into plants/NAME/ behind a hook):" >&2
  echo "$found" >&2
  exit 1
fi
echo "src/ and app/ name none of: ${plants[*]}"

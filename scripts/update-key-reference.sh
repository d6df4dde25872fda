#!/usr/bin/env bash
# Rewrites the key reference of docs/scenarios.md (between its key-reference markers) from
# `afsmc schema --format md`, and those of docs/plants.md (between key-reference:PLANT markers)
# from `afsmc schema --format md --plant PLANT`: the declarations in the code are the source.
#   bash scripts/update-key-reference.sh [AFSMC]     # default: build/bin/afsmc
set -euo pipefail
cd "$(dirname "$0")/.."
afsmc="${1:-build/bin/afsmc}"
doc=docs/scenarios.md
table=$(mktemp)
trap 'rm -f "$table" "$doc.tmp"' EXIT
"$afsmc" schema --format md > "$table"
awk -v table="$table" '
  /<!-- key-reference:begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- key-reference:end -->/ { skip = 0 }
  !skip { print }
' "$doc" > "$doc.tmp"
mv "$doc.tmp" "$doc"
# Every other plant of the registry (the first, the default, is docs/scenarios.md's) in
# docs/plants.md; a plant without its markers there is an error.
doc=docs/plants.md
mapfile -t plants < <("$afsmc" schema --list-plants | tail -n +2)
for plant in "${plants[@]}"; do
  grep -qx "<!-- key-reference:$plant:begin -->" "$doc" ||
    { echo "$0: $doc has no <!-- key-reference:$plant:begin --> marker for plant $plant" >&2; exit 1; }
  "$afsmc" schema --format md --plant "$plant" > "$table"
  awk -v table="$table" -v begin="<!-- key-reference:$plant:begin -->" \
      -v end="<!-- key-reference:$plant:end -->" '
    $0 == begin { print; while ((getline line < table) > 0) print line; skip = 1; next }
    $0 == end { skip = 0 }
    !skip { print }
  ' "$doc" > "$doc.tmp"
  mv "$doc.tmp" "$doc"
done

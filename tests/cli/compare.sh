#!/usr/bin/env bash
# compare.sh AFSMC SCENARIO WORKDIR: `afsmc compare` flies every controller on the same current
# realization (the logged current columns are identical across the runs) and writes its tables.
set -euo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"
flies "$afsmc" compare "$scenario" --controllers afsmc,smc,fixed --out "$work" --no-figures \
  --set simulation.duration_s=40 > "$work.stdout"
for f in comparison.csv comparison.json comparison.md; do test -s "$work/$f"; done
test "$(wc -l < "$work/comparison.csv")" -eq 4   # header + 3 controllers
grep -q '^| smc | finished' "$work/comparison.md"
# the current columns of every run, by name
columns() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^current_[ned]$/) keep[i] = 1 }
           { line = ""; for (i = 1; i <= NF; ++i) if (i in keep) line = line $i ","; print line }' "$1"
}
columns "$work/afsmc/trajectory.csv" > "$work/current.afsmc"
test "$(head -1 "$work/current.afsmc")" = "current_n,current_e,current_d,"
test "$(sort -u "$work/current.afsmc" | wc -l)" -gt 100   # the current does vary
for c in smc fixed; do
  columns "$work/$c/trajectory.csv" | cmp - "$work/current.afsmc"
done
# the controllers do differ
if cmp -s "$work/afsmc/trajectory.csv" "$work/smc/trajectory.csv"; then echo "identical runs"; exit 1; fi
echo "ok: identical current across controllers, tables written"

#!/usr/bin/env bash
# sweep.sh AFSMC SCENARIO WORKDIR: `afsmc sweep` writes the same grid.csv, envelope.md, paired.csv/md and
# per-controller runs.csv on 1 and 2 threads; every controller flies the same seeds on the same
# points; a malformed --grid is refused before anything is written.
set -euo pipefail
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
args=(sweep "$scenario" --grid vehicle.fin_coefficient_factor=0.5:2:3 --grid current.mean_mps=0:0.6:2
      --set current.initial_mps=0 --set current.max_mps=1.5 --set simulation.duration_s=20
      --controllers afsmc,smc --realizations 2 --no-figures)
"$afsmc" "${args[@]}" --threads 1 --out "$work/t1" > "$work/t1.stdout"
"$afsmc" "${args[@]}" --threads 2 --out "$work/t2" > /dev/null
for f in grid.csv envelope.md paired.csv paired.md afsmc/runs.csv smc/runs.csv; do cmp "$work/t1/$f" "$work/t2/$f"; done
# 2 controllers × 3 × 2 points × 2 realizations
test "$(wc -l < "$work/t1/grid.csv")" -eq $((1 + 2 * 6))
test "$(wc -l < "$work/t1/afsmc/runs.csv")" -eq $((1 + 12))
grep -q "^## afsmc" "$work/t1/envelope.md"
grep -q "^## Side by side" "$work/t1/envelope.md"
# The same seeds (column 2 of runs.csv) for both controllers, realization r = i mod 2 in every point.
cmp <(cut -d, -f2 "$work/t1/afsmc/runs.csv") <(cut -d, -f2 "$work/t1/smc/runs.csv")
test "$(cut -d, -f2 "$work/t1/afsmc/runs.csv" | tail -n +2 | sort -u | wc -l)" -eq 2
# Bad input: exit 2, one clear message naming the argument, nothing written.
set +e
out=$("$afsmc" sweep "$scenario" --grid vehicle.fin_coefficient_factor=2:1:3 --out "$work/bad" 2>&1); status=$?
set -e
test "$status" -eq 2
grep -q -- "--grid 'vehicle.fin_coefficient_factor=2:1:3': needs a < b" <<<"$out"
test ! -e "$work/bad"
set +e
out=$("$afsmc" sweep "$scenario" --grid vehicle.no_such_key=0:1:2 --out "$work/bad" 2>&1); status=$?
set -e
test "$status" -eq 2
grep -q "no_such_key" <<<"$out"
test ! -e "$work/bad"
echo "ok: sweep outputs identical on 1 and 2 threads; bad grids refused"

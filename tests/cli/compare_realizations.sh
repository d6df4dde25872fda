#!/usr/bin/env bash
# compare_realizations.sh AFSMC SCENARIO WORKDIR: `afsmc compare --realizations N` flies every
# controller on the same N realizations (a sweep without a grid) and reports their means with
# 95 % intervals and the paired differences: the same bytes on 1 and 2 threads, the same seeds
# for every controller, a paired difference that is the mean of the per-realization differences
# of the two runs.csv, the same outputs as `afsmc sweep` without --grid; --seed or --threads
# without --realizations, and --realizations 0, are refused (exit 2, nothing written).
set -euo pipefail
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
short=(--set simulation.duration_s=20 --controllers afsmc,smc --no-figures)
"$afsmc" compare "$scenario" "${short[@]}" --realizations 5 --threads 1 --out "$work/t1" > "$work/t1.stdout"
"$afsmc" compare "$scenario" "${short[@]}" --realizations 5 --threads 2 --out "$work/t2" > /dev/null
"$afsmc" sweep "$scenario" "${short[@]}" --realizations 5 --out "$work/sweep" > /dev/null
for f in grid.csv envelope.md paired.csv paired.md afsmc/runs.csv smc/runs.csv; do
  cmp "$work/t1/$f" "$work/t2/$f"
  cmp "$work/t1/$f" "$work/sweep/$f"
done
test "$(wc -l < "$work/t1/afsmc/runs.csv")" -eq 6
cmp <(grep -v -e wall_time_s -e '"threads"' "$work/t1/afsmc/summary.json") <(grep -v -e wall_time_s -e '"threads"' "$work/t2/afsmc/summary.json")
cmp <(cut -d, -f2 "$work/t1/afsmc/runs.csv") <(cut -d, -f2 "$work/t1/smc/runs.csv")
test "$(cut -d, -f2 "$work/t1/afsmc/runs.csv" | tail -n +2 | sort -u | wc -l)" -eq 5
grep -q "^## smc against afsmc (5 pairs" "$work/t1.stdout"
grep -q "mean_ci95" "$work/t1/afsmc/summary.json"
# The paired difference of the heading IAE is the mean of smc − afsmc over the 5 realizations.
/usr/bin/python3 - "$work/t1" <<'PY'
import csv, sys
d = sys.argv[1]
def column(c):
    return [float(r["heading_iae_deg_s"]) for r in csv.DictReader(open(f"{d}/{c}/runs.csv"))]
a, s = column("afsmc"), column("smc")
expected = sum(x - y for x, y in zip(s, a)) / len(a)
row = next(r for r in csv.DictReader(open(f"{d}/paired.csv"))
           if r["controller"] == "smc" and r["metric"] == "heading_iae_deg_s")
assert row["scope"] == "pooled" and int(row["pairs"]) == 5, row
assert abs(float(row["difference"]) - expected) <= 1e-9 * abs(expected), (row, expected)
PY
# Bad input: exit 2, the option named, nothing written.
for bad in "--seed 3" "--threads 2" "--realizations 0"; do
  set +e
  # shellcheck disable=SC2086
  out=$("$afsmc" compare "$scenario" "${short[@]}" $bad --out "$work/bad" 2>&1); status=$?
  set -e
  test "$status" -eq 2 || { echo "exit $status for $bad: $out"; exit 1; }
  grep -q -- "${bad%% *}" <<<"$out" || { echo "message for $bad: $out"; exit 1; }
  test ! -e "$work/bad"
done
echo "ok: compare --realizations: paired statistics, the same on 1 and 2 threads and as a sweep without a grid"

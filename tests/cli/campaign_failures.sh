#!/usr/bin/env bash
# campaign_failures.sh AFSMC SCENARIO WORKDIR: runs that diverge or whose draw the scenario
# rejects are recorded with their seeds and reasons, and the campaign goes on (exit 0).
set -euo pipefail
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"
"$afsmc" campaign "$scenario" --runs 16 --no-figures --out "$work" --threads 2 \
  --set simulation.duration_s=20 --set depth.controller=fixed --set depth.fixed.command=13 \
  --set vehicle.coefficients.Mqq=0 --vary 'vehicle.coefficients.Muq=uniform(-2,40)' \
  --vary 'heading.lambda=uniform(-0.5,2)' > "$work.stdout"
csv="$work/runs.csv"
test "$(wc -l < "$csv")" -eq 17
diverged=$(grep -c ',diverged,diverged at t = [0-9.]* s: ' "$csv" || true)
bad=$(grep -c ',bad_input,"*--vary (drawn) heading.lambda=-[0-9.e-]*: heading.lambda: must be > 0' "$csv" || true)
finished=$(grep -c ',finished,' "$csv" || true)
echo "diverged $diverged, bad input $bad, finished $finished"
test "$diverged" -gt 0; test "$bad" -gt 0; test $((diverged + bad + finished)) -eq 16
# every failure has its run's seed, and is listed in the summary with it
grep -q "\"diverged\": $diverged, \"bad_input\": $bad" "$work/summary.json"
tail -n +2 "$csv" | grep -v ',finished,' | cut -d, -f1,2 | while IFS=, read -r index seed; do
  grep -q "{\"index\": $index, \"seed\": $seed, \"status\": \"\(diverged\|bad_input\)\"" "$work/summary.json"
done
grep -q "16 of 16 runs: $finished finished" "$work.stdout"
echo "ok: failures recorded with their seeds; the campaign went on"

#!/usr/bin/env bash
# campaign_determinism.sh AFSMC SCENARIO WORKDIR: `afsmc campaign` writes a byte-identical
# runs.csv for 1, 2 and 4 threads; each run has its own seed and draws, within their
# distributions; another --seed gives other runs; the summary and figures are written.
set -euo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
args=(campaign "$scenario" --set simulation.duration_s=20
      --vary 'vehicle.fin_coefficient_factor=uniform(1,2.5)'
      --vary 'vehicle.coefficients.Zuuds=normal(-9.64,1)'
      --vary 'vehicle.z0_m=uniform(0,3)'
      --vary 'current.max_mps=choice(0.3,0.6,0.9)'
      --vary 'depth.k1=uniform(0.1,0.3)')
"$afsmc" "${args[@]}" --runs 12 --threads 1 --out "$work/t1" > "$work/t1.stdout"
for t in 2 4; do
  "$afsmc" "${args[@]}" --runs 12 --threads "$t" --no-figures --out "$work/t$t" > "$work/t$t.stdout"
  cmp "$work/t1/runs.csv" "$work/t$t/runs.csv"
done
grep -q "12 of 12 runs" "$work/t1.stdout"
csv="$work/t1/runs.csv"
test "$(wc -l < "$csv")" -eq 13   # header + 12 runs
head -1 "$csv" | grep -q '^index,seed,vehicle_fin_coefficient_factor,vehicle_coefficients_Zuuds,vehicle_z0_m,current_max_mps,depth_k1,status,failure_reason,acceptance_passed,depth_iae_m_s,'
# 12 distinct seeds and draws; every draw inside its distribution; every run finished.
test "$(tail -n +2 "$csv" | cut -d, -f2 | sort -u | wc -l)" -eq 12
test "$(tail -n +2 "$csv" | cut -d, -f3 | sort -u | wc -l)" -eq 12
awk -F, 'NR > 1 && !($3 >= 1 && $3 < 2.5 && $5 >= 0 && $5 < 3 && ($6 == 0.3 || $6 == 0.6 || $6 == 0.9) &&
                     $7 >= 0.1 && $7 < 0.3 && $8 == "finished") { print "bad row: " $0; bad = 1 }
         END { exit bad }' "$csv"
# another campaign seed: other seeds, other draws
"$afsmc" "${args[@]}" --runs 12 --seed 2 --no-figures --out "$work/s2" > /dev/null
if cmp -s "$csv" "$work/s2/runs.csv"; then echo "--seed had no effect"; exit 1; fi
grep -q '"seed": 2,' "$work/s2/summary.json"
# summary and envelope
for f in summary.json summary.md envelope.csv; do test -s "$work/t1/$f"; done
grep -q '"runs": 12,' "$work/t1/summary.json"
grep -q '"interrupted": false' "$work/t1/summary.json"
grep -q '^| depth_iae_m_s | m·s | 12 |' "$work/t1/summary.md"
test "$(head -1 "$work/t1/envelope.csv")" = "t,z_m_min,z_m_p5,z_m_p50,z_m_p95,z_m_max,psi_deg_min,psi_deg_p5,psi_deg_p50,psi_deg_p95,psi_deg_max,runs,quantile_runs"
if command -v gnuplot > /dev/null; then
  for f in histograms_depth histograms_heading envelope_depth envelope_heading; do
    test -s "$work/t1/figures/$f.png"; test -s "$work/t1/figures/$f.svg"
  done
fi
# --keep-runs writes run i's outputs; `afsmc run` with its seed and drawn values (as runs.csv
# prints them) flies the very same run.
"$afsmc" "${args[@]}" --runs 3 --keep-runs --no-figures --out "$work/keep" > /dev/null
IFS=, read -r index seed k1 k2 k3 k4 k5 rest < <(sed -n 3p "$work/keep/runs.csv")
flies "$afsmc" run "$scenario" --no-figures --out "$work/refly" --set simulation.duration_s=20 \
  --set vehicle.fin_coefficient_factor="$k1" --set vehicle.coefficients.Zuuds="$k2" \
  --set vehicle.z0_m="$k3" --set current.max_mps="$k4" --set depth.k1="$k5" \
  --set simulation.seed="$seed" > /dev/null
cmp "$work/keep/runs/000$index/trajectory.csv" "$work/refly/trajectory.csv"
test "$(sed -n 3p "$work/keep/runs.csv")" = "$(sed -n 3p "$csv")"   # run 1 is run 1 in any campaign size
if find "$work" -name '.*.tmp.*' | grep -q .; then echo "temporary files left"; exit 1; fi
echo "ok: runs.csv byte-identical for 1, 2, 4 threads; draws within their distributions"

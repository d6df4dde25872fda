#!/usr/bin/env bash
# scripts/benchmark-reaching.sh [OUT]: do the SMCs tuned alike (scenarios/tuned/PLANT-smc.toml)
# meet their reaching condition on the benchmarks of docs/plants.md? Flies the tuned SMC at every
# point of each plant's sweep grid (scripts/benchmark-sweeps.sh) and reads each run's sliding
# diagnostics (metrics.json `sliding`): whether s reached its boundary layer, the share of the run
# after that it stayed inside (1: the reaching condition held wherever |s| > Φ), and the share of
# control periods the command was cut to its limit. Writes OUT/reaching.csv (a row per point) and
# OUT/reaching.md (per plant: passing runs, those that left the layer after reaching, failures by
# kind; default OUT: out/benchmark-reaching). ≈ 1 s on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/benchmark-reaching}"
plants=("ball and beam|ball-beam|position|ball_beam.r0_m|-0.45 -0.3 -0.15 0 0.15 0.3 0.45|ball_beam.true_mass_factor|0.5 1 1.5 2 2.5"
        "cart–pole|cart-pole|cart|cart_pole.theta0_deg|0 5 10 15 20 25 30|cart_pole.true_mass_factor|0.5 1 1.5 2 2.5"
        "TORA|tora|platform|tora.xi0_nd|0.5 1 1.5 2 2.5|tora.true_coupling_factor|0.5 1 1.5 2")
jobs=()
for p in "${plants[@]}"; do
  IFS='|' read -r _ file table k1 v1 k2 v2 <<<"$p"
  for a in $v1; do
    for b in $v2; do
      jobs+=("$afsmc run $here/scenarios/$file.toml --set-file $here/scenarios/tuned/$file-smc.toml --set $table.controller=smc --set $k1=$a --set $k2=$b --no-figures --out $out/runs/$file/$a,$b")
    done
  done
done
# A run that diverges exits 3, one that fails its acceptance 4: data here.
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1; s=$?; test $s -eq 0 -o $s -eq 3 -o $s -eq 4 || { echo "failed: {}" >&2; exit 255; }'
/usr/bin/python3 - "$out" "${plants[@]}" <<'PY'
import json, sys
out, plants = sys.argv[1], [p.split("|") for p in sys.argv[2:]]
csv = ["plant,point_1,point_2,status,passed,reaching_time_s,fraction_in_band,saturated_fraction"]
md = ["| plant | runs | passed | passed, left the layer after reaching | failed: in the layer | failed: left it or never reached it | largest share cut to the limit, failures |",
      "|---|---|---|---|---|---|---|"]
for name, file, table, _, v1, _, v2 in plants:
    rows = []
    for a in v1.split():
        for b in v2.split():
            m = json.load(open(f"{out}/runs/{file}/{a},{b}/metrics.json"))
            s = m[table]["sliding"]
            stayed = s["fraction_in_band"] == 1
            rows.append((m["acceptance"]["passed"], stayed, s["saturated_fraction"]))
            csv.append(f"{file},{a},{b},{m['status']},{int(m['acceptance']['passed'])},"
                       f"{s['reaching_time_s']},{s['fraction_in_band']},{s['saturated_fraction']}")
    passed = [r for r in rows if r[0]]
    failed = [r for r in rows if not r[0]]
    worst = max((r[2] for r in failed), default=float("nan"))
    md.append(f"| {name} | {len(rows)} | {len(passed)} | {sum(not r[1] for r in passed)} | "
              f"{sum(r[1] for r in failed)} | {sum(not r[1] for r in failed)} | {worst:.2f} |")
open(f"{out}/reaching.csv", "w").write("\n".join(csv) + "\n")
open(f"{out}/reaching.md", "w").write("\n".join(md) + "\n")
print("\n".join(md))
PY
study_publish

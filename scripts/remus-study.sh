#!/usr/bin/env bash
# scripts/remus-study.sh [OUT]: where the REMUS 100's robust presets hold (docs/results.md, "Where
# each controller holds"): `afsmc sweep` of the robust AFSMC and its SMC baseline
# (robust-disturbed.toml) over the fin factor 0.25–4 (16 points) × the mean current 0–1 m/s (5
# points), R realizations per point (AFSMC_STUDY_REALIZATIONS, default 20), with instantaneous
# fins and a first-order fin lag T = 0.1, 0.3, 0.5 and 1 s; the same laws flown through the servo
# model (servo_model.time_constant_s = T, docs/control.md "Through the servo") at T = 0.5 and 1 s;
# and the pure laws (paper-disturbed.toml) with instantaneous fins. Writes OUT/NAME/
# per map (the sweep's grid.csv, envelope.md, figures/) and OUT/study.md: per map and law the points
# passed in every realization, and over the points both laws pass the mean depth and heading IAE
# and fin variation (default OUT: out/study).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/study}"
realizations="${AFSMC_STUDY_REALIZATIONS:-20}"
grid=(--grid vehicle.fin_coefficient_factor=0.25:4:16 --grid current.mean_mps=0:1:5
      --set current.initial_mps=0 --set current.max_mps=1.5 --realizations "$realizations"
      --controllers afsmc,smc)
# fins | form | scenario | the fins' lag T | the servo model's T (0: none)
maps=("instantaneous|robust|robust-disturbed|0|0" "lag T = 0.1 s|robust|robust-disturbed|0.1|0"
      "lag T = 0.3 s|robust|robust-disturbed|0.3|0" "lag T = 0.5 s|robust|robust-disturbed|0.5|0"
      "lag T = 1 s|robust|robust-disturbed|1|0"
      "lag T = 0.5 s|servo-aware|robust-disturbed|0.5|0.5"
      "lag T = 1 s|servo-aware|robust-disturbed|1|1"
      "instantaneous|pure|paper-disturbed|0|0")
for m in "${maps[@]}"; do
  IFS='|' read -r _ form file lag model <<<"$m"
  "$afsmc" sweep "$here/scenarios/$file.toml" "${grid[@]}" --set vehicle.fin_time_constant_s="$lag" \
    --set servo_model.time_constant_s="$model" \
    --out "$out/$form-lag$lag" > /dev/null 2> "$out/$form-lag$lag.log" ||
    { cat "$out/$form-lag$lag.log" >&2; exit 1; }
done
/usr/bin/python3 - "$out" "${maps[@]}" <<'PY'
import csv, sys
out, maps = sys.argv[1], [m.split("|") for m in sys.argv[2:]]
lines = ["| fins | law | passing points | depth IAE [m·s] | heading IAE [°·s] | stern TV [°/s] "
         "| rudder TV [°/s] | passed by this law only |", "|---|---|---|---|---|---|---|---|"]
names = {"afsmc": "AFSMC", "smc": "SMC"}
for fins, form, _, lag, _ in maps:
    by = {}
    with open(f"{out}/{form}-lag{lag}/grid.csv") as f:
        for row in csv.DictReader(f):
            point = (row["vehicle.fin_coefficient_factor"], row["current.mean_mps"])
            by.setdefault(row["controller"], {})[point] = row
    passing = {c: {p for p, r in rows.items() if int(r["runs"]) > 0 and r["passed"] == r["runs"]}
               for c, rows in by.items()}
    both = set.intersection(*passing.values())
    for c, rows in by.items():
        def mean(column):
            return (f"{sum(float(rows[p][column]) for p in both) / len(both):.3g}" if both else "—")
        others = set().union(*(passing[d] for d in by if d != c))
        lines.append(f"| {fins} | {form} {names.get(c, c)} | {len(passing[c])} of {len(rows)} | "
                     f"{mean('mean_depth_iae_m_s')} | {mean('mean_heading_iae_deg_s')} | "
                     f"{mean('mean_depth_actuator_variation_deg_per_s')} | "
                     f"{mean('mean_heading_actuator_variation_deg_per_s')} | "
                     f"{len(passing[c] - others)} |")
text = "\n".join(lines) + "\n\nMeans over the points both laws pass in every realization.\n"
open(f"{out}/study.md", "w").write(text)
print(text, end="")
PY
study_publish

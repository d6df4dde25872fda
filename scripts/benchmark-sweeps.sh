#!/usr/bin/env bash
# scripts/benchmark-sweeps.sh [OUT]: where each under-actuated benchmark of docs/plants.md holds,
# for the robust AFSMC and the conventional SMC on the nominal model (both as shipped): an
# `afsmc sweep` per plant over its initial condition and its model error — ball and beam: the
# ball's release r₀ × the true mass factor; cart–pole: the initial tilt θ₀ × the true mass factor;
# TORA: the platform's release ξ₀ × the true coupling factor. Writes OUT/PLANT/ (the sweep's
# grid.csv, envelope.md, figures/ with the pass-rate heat maps) and OUT/sweeps.md, the passing
# points of each law (default OUT: out/benchmark-sweeps). With --tuned, both laws fly their
# presets tuned alike by scripts/benchmark-tuning.sh (scenarios/tuned/PLANT-LAW.toml).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
tuned=false
if [ "${1:-}" = "--tuned" ]; then tuned=true; shift; fi
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/benchmark-sweeps}"
sweeps=("ball and beam|ball-beam|ball_beam.r0_m=-0.45:0.45:7|ball_beam.true_mass_factor=0.5:2.5:5"
        "cart–pole|cart-pole|cart_pole.theta0_deg=0:30:7|cart_pole.true_mass_factor=0.5:2.5:5"
        "TORA|tora|tora.xi0_nd=0.5:2.5:5|tora.true_coupling_factor=0.5:2:4")
for s in "${sweeps[@]}"; do
  IFS='|' read -r _ file first second <<<"$s"
  presets=()
  if $tuned; then
    presets=(--set-file "$here/scenarios/tuned/$file-afsmc.toml"
             --set-file "$here/scenarios/tuned/$file-smc.toml")
  fi
  "$afsmc" sweep "$here/scenarios/$file.toml" --grid "$first" --grid "$second" "${presets[@]}" \
    --controllers afsmc,smc --out "$out/$file" > /dev/null 2> "$out/$file.log" ||
    { cat "$out/$file.log" >&2; exit 1; }
done
/usr/bin/python3 - "$out" "${sweeps[@]}" <<'PY'
import csv, sys
out, sweeps = sys.argv[1], [s.split("|") for s in sys.argv[2:]]
lines = ["| plant | grid | points | robust AFSMC passes | SMC passes | AFSMC only | SMC only |",
         "|---|---|---|---|---|---|---|"]
for name, file, first, second in sweeps:
    passing = {}  # controller → set of passing points
    points = set()
    with open(f"{out}/{file}/grid.csv") as f:
        for row in csv.DictReader(f):
            point = (row[first.split("=")[0]], row[second.split("=")[0]])
            points.add(point)
            if row["passed"] == row["runs"] and int(row["runs"]) > 0:
                passing.setdefault(row["controller"], set()).add(point)
    a, s = passing.get("afsmc", set()), passing.get("smc", set())
    lines.append(f"| {name} | `{first}` × `{second}` | {len(points)} | {len(a)} | {len(s)} | "
                 f"{len(a - s)} | {len(s - a)} |")
text = "\n".join(lines) + "\n\nPer plant: PLANT/envelope.md (the pass-rate tables), PLANT/figures/.\n"
open(f"{out}/sweeps.md", "w").write(text)
print(text, end="")
PY
study_publish

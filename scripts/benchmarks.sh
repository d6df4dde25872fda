#!/usr/bin/env bash
# scripts/benchmarks.sh [OUT]: the three under-actuated benchmarks of docs/plants.md — ball and
# beam, cart–pole, TORA — each on its nominal plant and with its model error, flown by the robust
# AFSMC (as shipped), the pure AFSMC (the same law with every robust option off: no boundary
# layer, no freeze, no projection, κ̂ and B̂ adapting on s as printed) and the conventional SMC on
# the nominal model (as shipped). Per flight the verdict, the tracking error, the actuator's use
# and the final κ̂. Writes OUT/benchmarks.md and OUT/benchmarks.csv (default OUT: out/benchmarks).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/benchmarks}"
plants=("ball and beam|ball-beam|position" "cart–pole|cart-pole|cart" "TORA|tora|platform")
cases=("nominal|" "model error|-model-error")
laws=("robust AFSMC|afsmc|" "pure AFSMC|afsmc|pure" "SMC|smc|")
jobs=()
for p in "${!plants[@]}"; do
  IFS='|' read -r _ file table <<<"${plants[$p]}"
  for c in "${!cases[@]}"; do
    IFS='|' read -r _ suffix <<<"${cases[$c]}"
    for l in "${!laws[@]}"; do
      IFS='|' read -r _ law pure <<<"${laws[$l]}"
      sets="--set $table.controller=$law"
      if [ -n "$pure" ]; then
        sets+=" --set $table.afsmc.boundary_layer=0 --set $table.afsmc.freeze_on_saturation=false"
        sets+=" --set $table.afsmc.adapt_on_s_delta=none --set $table.afsmc.b_min=-inf"
        sets+=" --set $table.afsmc.b_max=inf"
      fi
      jobs+=("$afsmc run $here/scenarios/$file$suffix.toml --no-figures --out $out/runs/p${p}c${c}l${l} $sets")
    done
  done
done
# A run that diverges exits 3, one that fails its acceptance 4; the table says which.
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1; s=$?; test $s -eq 0 -o $s -eq 3 -o $s -eq 4 || { echo "failed: {}" >&2; exit 255; }'
/usr/bin/python3 - "$out" "${plants[@]}" "${cases[@]}" "${laws[@]}" <<'PY'
import json, sys
out, args = sys.argv[1], sys.argv[2:]
plants, cases, laws = ([a.split("|") for a in args[0:3]], [a.split("|")[0] for a in args[3:5]],
                       [a.split("|")[0] for a in args[5:8]])
def pick(channel, prefix):  # the metric whose name starts with prefix (its unit follows)
    for k, v in channel.items():
        if k.startswith(prefix):
            return v, k[len(prefix):]
    return None, ""
cols = ["plant", "case", "law", "status", "passed", "iae", "settling_time_s",
        "max_abs_actuator", "actuator_variation", "high_frequency_power", "final_error",
        "final_kappa"]
rows = []
for p, (name, _, table) in enumerate(plants):
    for c, case in enumerate(cases):
        for l, law in enumerate(laws):
            m = json.load(open(f"{out}/runs/p{p}c{c}l{l}/metrics.json"))
            ch, acc = m[table], m["acceptance"][table]
            iae, iae_unit = pick(ch, "iae_")
            tv, tv_unit = pick(ch, "actuator_variation_")
            hf, hf_unit = pick(ch, "high_frequency_power_")
            u, u_unit = pick(acc, "max_abs_actuator_")
            rows.append([name, case, law, m["status"], m["acceptance"]["passed"], iae,
                         ch["settling_time_s"], u, tv, hf, acc["final_error"],
                         ch.get("final_kappa"), iae_unit, u_unit, tv_unit, hf_unit])
with open(f"{out}/benchmarks.csv", "w") as f:
    f.write(",".join(cols) + "\n")
    for r in rows:
        f.write(",".join("" if v is None else str(int(v)) if isinstance(v, bool)
                         else repr(v) if isinstance(v, float) else str(v) for v in r[:12]) + "\n")
def g(v):
    if v is None: return "—"
    if v is True: return "yes"
    if v is False: return "**no**"
    return f"{v:.3g}" if isinstance(v, float) else str(v)
with open(f"{out}/benchmarks.md", "w") as f:
    f.write("| plant | case | law | status | passed | IAE | settling [s] | max \\|u\\| | "
            "actuator TV [u/s] | power > 1 Hz [u²] | final error | final κ̂ |\n")
    f.write("|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| " + " | ".join(g(v) for v in r[:12]) + " |\n")
    f.write("\nUnits: IAE in " + ", ".join(sorted({f"{r[12]}" for r in rows})) +
            " (unit·s); the actuator in " + ", ".join(sorted({r[13] for r in rows})) + ".\n")
print(open(f"{out}/benchmarks.md").read(), end="")
PY
study_publish

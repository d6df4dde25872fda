#!/usr/bin/env bash
# scripts/actuation.sh [OUT]: the laws on realistic fin servos (docs/results.md). The pure and
# the robust AFSMC and SMC (paper-disturbed.toml, robust-disturbed.toml: the robust forms of both
# laws) flown on three actuators — instantaneous fins (the paper's), fins rate-limited to
# 333.3 °/s (scenarios/servo-rate.toml) and fins lagging with T = 1 s (scenarios/servo-lag.toml)
# — in the Section 5.2 conditions; per flight the verdict, the errors, the fins' variation and
# the bands of each fin's power spectral density (metrics.json `spectrum`). Writes
# OUT/actuation.md and OUT/actuation.csv (default OUT: out/actuation); ≈ 3 s on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/actuation}"
actuators=("instantaneous|"
           "rate ≤ 333.3 °/s|--set vehicle.fin_rate_limit_deg_s=333.3"
           "lag T = 1 s|--set vehicle.fin_time_constant_s=1.0")
laws=("pure AFSMC|paper-disturbed|afsmc" "pure SMC|paper-disturbed|smc"
      "robust AFSMC|robust-disturbed|afsmc" "robust SMC|robust-disturbed|smc")
jobs=()
for a in "${!actuators[@]}"; do
  IFS='|' read -r _ sets <<<"${actuators[$a]}"
  for l in "${!laws[@]}"; do
    IFS='|' read -r _ file law <<<"${laws[$l]}"
    jobs+=("$afsmc run $here/scenarios/$file.toml --no-figures --out $out/runs/a${a}l${l} --set depth.controller=$law --set heading.controller=$law $sets")
  done
done
printf '%s\n' "${jobs[@]}" | # exit 4: the run finished and failed its acceptance (the table says so)
xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1; s=$?; test $s -eq 0 -o $s -eq 4 || { echo "failed: {}" >&2; exit 255; }'
/usr/bin/python3 - "$out" "${#actuators[@]}" "${#laws[@]}" "${actuators[@]}" "${laws[@]}" <<'PY'
import json, sys
out, na, nl = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
actuators = [a.split("|")[0] for a in sys.argv[4:4 + na]]
laws = [l.split("|")[0] for l in sys.argv[4 + na:4 + na + nl]]
bands = ["power_below_0p1hz_deg2", "power_0p1_to_1hz_deg2", "power_1_to_10hz_deg2",
         "power_above_10hz_deg2"]
cols = (["fins", "law", "passed", "depth_iae_m_s", "heading_iae_deg_s",
         "stern_variation_deg_per_s", "rudder_variation_deg_per_s"]
        + [f"stern_{b}" for b in bands] + [f"rudder_{b}" for b in bands]
        + ["stern_peak_frequency_hz", "rudder_peak_frequency_hz"])
rows = []
for a in range(na):
    for l in range(nl):
        m = json.load(open(f"{out}/runs/a{a}l{l}/metrics.json"))
        d, h = m["depth"], m["heading"]
        rows.append([actuators[a], laws[l], m["acceptance"]["passed"], d["iae_m_s"],
                     h["iae_deg_s"], d["actuator_variation_deg_per_s"],
                     h["actuator_variation_deg_per_s"]]
                    + [d["spectrum"][b] for b in bands] + [h["spectrum"][b] for b in bands]
                    + [d["spectrum"]["peak_frequency_hz"], h["spectrum"]["peak_frequency_hz"]])
with open(f"{out}/actuation.csv", "w") as f:
    f.write(",".join(cols) + "\n")
    for r in rows:
        f.write(",".join(str(int(v)) if isinstance(v, bool) else repr(v) if isinstance(v, float)
                         else v for v in r) + "\n")
def g(v):
    return "yes" if v is True else "no" if v is False else f"{v:.3g}" if isinstance(v, float) else v
with open(f"{out}/actuation.md", "w") as f:
    f.write("| fins | law | passed | depth IAE [m·s] | heading IAE [°·s] | stern TV [°/s] | "
            "rudder TV [°/s] | stern power <0.1 / 0.1–1 / 1–10 / >10 Hz [°²] | "
            "rudder power <0.1 / 0.1–1 / 1–10 / >10 Hz [°²] |\n")
    f.write("|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| " + " | ".join(g(v) for v in r[:7]) + " | "
                + " / ".join(g(v) for v in r[7:11]) + " | "
                + " / ".join(g(v) for v in r[11:15]) + " |\n")
print(open(f"{out}/actuation.md").read(), end="")
PY
study_publish

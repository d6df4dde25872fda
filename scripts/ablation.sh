#!/usr/bin/env bash
# scripts/ablation.sh [OUT]: the ablation of the robust AFSMC (docs/results.md). Eight forms of
# the law, each adding one modification to the last — pure; boundary layer; freeze; both;
# + depth integral and pitch limit; + switching σ; + projection of B̂; + κ̂ on s_Δ (= the robust
# preset) — on paper-nominal, paper-disturbed and paper-disturbed with sensor noise, each flown
# for 200 s (errors, fin variation, κ̂) and for 1 h (κ̂ after an hour). Writes OUT/ablation.md
# and OUT/ablation.csv (default OUT: out/ablation); ≈ 20 s on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/ablation}"
both() { for c in depth heading; do printf -- '--set %s.afsmc.%s ' "$c" "$1"; done; }
bl="$(both boundary_layer=0.05)"
fr="$(both freeze_on_saturation=true)"
in="--set depth.integral_gain=0.02 --set depth.integral_limit_deg=10 --set depth.pitch_limit_deg=20"
sg="$(both leakage=0.05) $(both leakage_bound=0.3)"
pr="$(both b_min=-0.5) $(both b_max=0.5)"
sd="$(both adapt_on_s_delta=kappa)"
variants=(
  "pure|"
  "boundary layer|$bl"
  "freeze|$fr"
  "boundary layer + freeze|$bl $fr"
  "+ depth integral, pitch limit|$bl $fr $in"
  "+ switching σ|$bl $fr $in $sg"
  "+ projection of B̂|$bl $fr $in $sg $pr"
  "+ κ̂ on s_Δ (robust preset)|$bl $fr $in $sg $pr $sd"
)
noise="--set sensors.z_m=0.02 --set sensors.theta_deg=0.1 --set sensors.q_deg_s=0.2 --set sensors.psi_deg=0.1 --set sensors.r_deg_s=0.2"
cases=("paper-nominal|paper-nominal|" "paper-disturbed|paper-disturbed|" "paper-disturbed, noisy sensors|paper-disturbed|$noise")
jobs=()
for c in "${!cases[@]}"; do
  IFS='|' read -r _ file extra <<<"${cases[$c]}"
  for v in "${!variants[@]}"; do
    IFS='|' read -r _ sets <<<"${variants[$v]}"
    # shellcheck disable=SC2086 # the option lists split into words on purpose
    jobs+=("$afsmc run $here/scenarios/$file.toml --no-figures --out $out/runs/c${c}v${v}-200 $sets $extra"
           "$afsmc run $here/scenarios/$file.toml --no-figures --out $out/runs/c${c}v${v}-1h --set simulation.duration_s=3600 --set simulation.log_period_s=10 $sets $extra")
  done
done
printf '%s\n' "${jobs[@]}" | # exit 4: the run finished and failed its acceptance (the table says so)
xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1; s=$?; test $s -eq 0 -o $s -eq 4 || { echo "failed: {}" >&2; exit 255; }'
/usr/bin/python3 - "$out" "${#cases[@]}" "${#variants[@]}" "${cases[@]}" "${variants[@]}" <<'PY'
import json, sys
out, nc, nv = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
cases = [c.split("|")[0] for c in sys.argv[4:4 + nc]]
variants = [v.split("|")[0] for v in sys.argv[4 + nc:4 + nc + nv]]
cols = ["case", "variant", "passed", "depth_ss_error_m", "heading_ss_error_deg",
        "stern_variation_deg_per_s", "rudder_variation_deg_per_s", "kappa_pitch_200s_deg",
        "kappa_yaw_200s_deg", "kappa_pitch_1h_deg", "kappa_yaw_1h_deg",
        "stern_saturated_fraction"]
rows = []
for c in range(nc):
    for v in range(nv):
        m = json.load(open(f"{out}/runs/c{c}v{v}-200/metrics.json"))
        h = json.load(open(f"{out}/runs/c{c}v{v}-1h/metrics.json"))
        rows.append([cases[c], variants[v], m["acceptance"]["passed"],
                     m["depth"]["steady_state_error_m"], m["heading"]["steady_state_error_deg"],
                     m["depth"]["actuator_variation_deg_per_s"],
                     m["heading"]["actuator_variation_deg_per_s"],
                     m["depth"]["lyapunov"]["kappa_final_deg"],
                     m["heading"]["lyapunov"]["kappa_final_deg"],
                     h["depth"]["lyapunov"]["kappa_final_deg"],
                     h["heading"]["lyapunov"]["kappa_final_deg"],
                     m["depth"]["sliding"]["saturated_fraction"]])
def g(x, signed=False):
    if isinstance(x, bool): return "yes" if x else "**no**"
    if isinstance(x, str): return x
    if signed: return f"{x:+.3f}"
    return f"{x:.3g}" if abs(x) < 1000 else f"{x:.0f}"
with open(f"{out}/ablation.csv", "w") as f:
    f.write(",".join(cols) + "\n")
    for r in rows:
        f.write(",".join(str(int(x)) if isinstance(x, bool) else repr(x) if isinstance(x, float) else f'"{x}"' for x in r) + "\n")
md = ["# Ablation of the robust AFSMC", "",
      "Each form adds one modification to the one above it; 200 s runs for the errors (mean over "
      "the last 10 %), the fin variation Σ|Δδ|/T and κ̂ at 200 s; the same for 1 h for κ̂ after an "
      "hour. κ̂ in degrees of fin. Made by `bash scripts/ablation.sh`.", ""]
for c in cases:
    md += [f"## {c}", "",
           "| variant | passed | depth ss error [m] | heading ss error [°] | stern TV [°/s] | rudder TV [°/s] | κ̂ pitch / yaw at 200 s [°] | κ̂ pitch / yaw at 1 h [°] | stern planes cut to the limit |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r[0] != c: continue
        md.append(f"| {r[1]} | {g(r[2])} | {g(r[3], True)} | {g(r[4], True)} | {g(r[5])} | {g(r[6])} | "
                  f"{g(r[7])} / {g(r[8])} | {g(r[9])} / {g(r[10])} | {100 * r[11]:.1f} % |")
    md.append("")
open(f"{out}/ablation.md", "w").write("\n".join(md))
print("\n".join(md))
PY
study_publish

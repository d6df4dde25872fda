#!/usr/bin/env bash
# scripts/tune-study.sh [OUT]: equal-care tuning of the REMUS 100's robust controllers
# (docs/tuning.md): `afsmc tune` of the robust SMC, the robust AFSMC and Fossen's integral SMC on
# robust-disturbed.toml, each with the same budget (300 evaluations), the same cost, the same 10
# training conditions (current realizations × fin factor uniform(1, 3) × mean current
# uniform(0, 0.6) m/s, seed 2026) and the same 20 held-out test conditions; every gain searched
# over 4 decades in log scale, every boundary layer over 0.01–0.5. Writes OUT/CONTROLLER/ (the
# tune folders) and OUT/tuning.md (default OUT: out/tune). With --ship, copies each tuned.toml to
# scenarios/tuned/robust-disturbed-CONTROLLER.toml.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
ship=false
if [ "${1:-}" = "--ship" ]; then ship=true; shift; fi
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/tune}"
conditions=(--vary "vehicle.fin_coefficient_factor=uniform(1,3)" --vary "current.mean_mps=uniform(0,0.6)"
            --train 10 --test 20 --budget 300 --seed 2026)
declare -A keys=(
  [smc]="depth.smc.delta=0.01:100:log heading.smc.delta=0.01:100:log"
  [afsmc]="depth.afsmc.alpha1=0.05:500:log heading.afsmc.alpha1=0.05:500:log depth.afsmc.alpha2=0.05:500:log heading.afsmc.alpha2=0.05:500:log"
  [integral_smc]="depth.integral_smc.k_d=0.01:100:log heading.integral_smc.k_d=0.01:100:log depth.integral_smc.k_sigma=0.0005:5:log heading.integral_smc.k_sigma=0.0005:5:log"
)
: > "$out/tuning.md"
for c in smc afsmc integral_smc; do
  args=()
  for k in ${keys[$c]} "depth.$c.boundary_layer=0.01:0.5:log" "heading.$c.boundary_layer=0.01:0.5:log"; do
    args+=(--tune "$k")
  done
  "$afsmc" tune "$here/scenarios/robust-disturbed.toml" --controller "$c" "${conditions[@]}" \
    "${args[@]}" --out "$out/$c" > "$out/$c.log" 2>&1 || { cat "$out/$c.log" >&2; exit 1; }
  { cat "$out/$c/summary.md"; echo; } >> "$out/tuning.md"
  if $ship; then
    mkdir -p "$here/scenarios/tuned"
    cp "$out/$c/tuned.toml" "$here/scenarios/tuned/robust-disturbed-$c.toml"
  fi
done
cat "$out/tuning.md"
study_publish

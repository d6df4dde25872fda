#!/usr/bin/env bash
# scripts/benchmark-tuning.sh [--ship] [OUT]: equal-care tuning (docs/tuning.md) of the robust
# AFSMC and the conventional SMC on the ball and beam, the cart–pole and the TORA: `afsmc tune` of
# each law on its plant's nominal scenario with the same budget (150 evaluations), the same cost,
# and the same 10 training and 20 test conditions drawn over the domain of that plant's benchmark
# sweep (scripts/benchmark-sweeps.sh: initial condition × model error), seed 2026; every gain
# searched over 4 decades in log scale (0.01–100), every boundary layer over 0.01–1. Writes
# OUT/PLANT-LAW/ (the tune folders) and OUT/tuning.md (default OUT: out/benchmark-tuning). With
# --ship, copies each tuned.toml to scenarios/tuned/PLANT-LAW.toml, which
# `scripts/benchmark-sweeps.sh --tuned` flies.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
ship=false
if [ "${1:-}" = "--ship" ]; then ship=true; shift; fi
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/benchmark-tuning}"
# plant file | channel table | the conditions' --vary arguments
plants=("ball-beam|position|ball_beam.r0_m=uniform(-0.45,0.45)|ball_beam.true_mass_factor=uniform(0.5,2.5)"
        "cart-pole|cart|cart_pole.theta0_deg=uniform(0,30)|cart_pole.true_mass_factor=uniform(0.5,2.5)"
        "tora|platform|tora.xi0_nd=uniform(0.5,2.5)|tora.true_coupling_factor=uniform(0.5,2)")
: > "$out/tuning.md"
for p in "${plants[@]}"; do
  IFS='|' read -r file table first second <<<"$p"
  for law in afsmc smc; do
    if [ "$law" = smc ]; then gains=(delta); else gains=(alpha1 alpha2); fi
    args=()
    for g in "${gains[@]}"; do args+=(--tune "$table.$law.$g=0.01:100:log"); done
    args+=(--tune "$table.$law.boundary_layer=0.01:1:log")
    "$afsmc" tune "$here/scenarios/$file.toml" --controller "$law" --vary "$first" --vary "$second" \
      --train 10 --test 20 --budget 150 --seed 2026 "${args[@]}" --out "$out/$file-$law" \
      > "$out/$file-$law.log" 2>&1 || { cat "$out/$file-$law.log" >&2; exit 1; }
    { cat "$out/$file-$law/summary.md"; echo; } >> "$out/tuning.md"
    if $ship; then
      mkdir -p "$here/scenarios/tuned"
      cp "$out/$file-$law/tuned.toml" "$here/scenarios/tuned/$file-$law.toml"
    fi
  done
done
cat "$out/tuning.md"
study_publish

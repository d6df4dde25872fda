#!/usr/bin/env bash
# scripts/fair-trial.sh [OUT]: the REMUS 100's robust controllers as tuned alike by
# scripts/tune-study.sh (scenarios/tuned/), flown on the same 30 realizations none of them was
# tuned on (docs/results.md, "A fair trial"): an `afsmc sweep` of the robust AFSMC, the robust SMC
# and Fossen's integral SMC over the plant's fin factor 1, 2, 3 × 10 realizations, the mean current
# drawn uniform(0, 0.6) m/s per realization, seed 99. Writes OUT/ (the sweep: grid.csv,
# envelope.md, paired.csv, paired.md; default OUT: out/trial) and prints paired.md. Arguments
# after OUT are passed to the sweep (e.g. --set depth.afsmc.b0=[0,0,0,0,0,0]).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$here/out/trial}"
shift || true
tuned="$here/scenarios/tuned/robust-disturbed"
"$here/build/bin/afsmc" sweep "$here/scenarios/robust-disturbed.toml" \
  --controllers afsmc,smc,integral_smc --grid vehicle.fin_coefficient_factor=1:3:3 \
  --realizations 10 --vary "current.mean_mps=uniform(0,0.6)" --seed 99 \
  --set-file "$tuned-afsmc.toml" --set-file "$tuned-smc.toml" --set-file "$tuned-integral_smc.toml" \
  --no-figures --out "$out" "$@" > /dev/null
cat "$out/paired.md"

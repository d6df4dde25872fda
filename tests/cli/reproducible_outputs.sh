#!/usr/bin/env bash
# reproducible_outputs.sh AFSMC SCENARIO WORKDIR: the same scenario and seed give byte-identical
# outputs, and feeding scenario.resolved.toml back reproduces the run bit for bit.
set -euo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
flies "$afsmc" run "$scenario" --out "$work/a" --no-figures --set simulation.duration_s=30
flies "$afsmc" run "$scenario" --out "$work/b" --no-figures --set simulation.duration_s=30
for f in trajectory.csv metrics.json scenario.resolved.toml; do cmp "$work/a/$f" "$work/b/$f"; done
flies "$afsmc" run "$work/a/scenario.resolved.toml" --out "$work/c" --no-figures
for f in trajectory.csv metrics.json scenario.resolved.toml; do cmp "$work/a/$f" "$work/c/$f"; done
# a different seed changes the current, hence the trajectory
flies "$afsmc" run "$scenario" --out "$work/d" --no-figures --set simulation.duration_s=30 --set simulation.seed=99
if cmp -s "$work/a/trajectory.csv" "$work/d/trajectory.csv"; then echo "seed had no effect"; exit 1; fi
# no temporary files are left behind
if find "$work" -name '.*.tmp.*' | grep -q .; then echo "temporary files left"; exit 1; fi
echo "ok: byte-identical outputs and resolved round trip"

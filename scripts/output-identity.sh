#!/usr/bin/env bash
# scripts/output-identity.sh AFSMC OUT: flies a fixed set of commands with the afsmc executable
# AFSMC into OUT (a new folder, or one a study script wrote) and writes OUT/digests.txt: the SHA-256 of every file
# written (the figures' gnuplot scripts included, their images not: gnuplot is kept off PATH),
# by path. Two builds that give the same digests.txt wrote the same bytes.
#   scripts/output-identity.sh build/bin/afsmc /tmp/before
#   … change the code, rebuild …
#   scripts/output-identity.sh build/bin/afsmc /tmp/after
#   diff /tmp/before/digests.txt /tmp/after/digests.txt && echo identical
# The commands: every shipped scenario run, checked and printed resolved; the schema of every
# plant (Markdown and TOML); compare on the REMUS and on each benchmark plant; a campaign with
# its kept runs; a sweep; `afsmc paper`. Left out of the digests: the manifests' afsmc_version
# line (the version) and the campaigns' wall_time_s and "wall time:" lines (a timing).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 AFSMC OUT" >&2; exit 2; }
afsmc="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
here="$(cd "$(dirname "$0")/.." && pwd)"
source "$here/scripts/lib/study-folder.sh"
study_folder "$2"
mkdir -p "$out/files"
cd "$out/files"

# gnuplot off PATH: the figure scripts are written, no image is drawn (afsmc then exits 1).
nogp="$out/nogp"
mkdir -p "$nogp"
a() { PATH="$nogp" "$afsmc" "$@" > /dev/null 2>&1 || [ $? -le 4 ]; }

mapfile -t plants < <("$afsmc" schema --list-plants 2>/dev/null ||
  printf '%s\n' remus100 ball_beam cart_pole tora)
for p in "${plants[@]}"; do
  "$afsmc" schema --plant "$p" --format md > "schema-$p.md"
  "$afsmc" schema --plant "$p" --format toml > "schema-$p.toml"
done
for s in "$here"/scenarios/*.toml; do
  n="$(basename "$s" .toml)"
  "$afsmc" check "$s" > "check-$n.toml"
  a run "$s" --out "run-$n"
done
a compare "$here/scenarios/paper-disturbed.toml" --controllers afsmc,smc,pid,integral_smc \
  --out compare-remus
for s in ball-beam cart-pole-model-error tora; do
  a compare "$here/scenarios/$s.toml" --controllers afsmc,smc --out "compare-$s"
done
a campaign "$here/scenarios/paper-disturbed.toml" --runs 6 --threads 2 --keep-runs \
  --vary vehicle.fin_coefficient_factor='uniform(1,2.5)' --out campaign-remus
a campaign "$here/scenarios/cart-pole.toml" --runs 6 --threads 2 \
  --vary "cart_pole.theta0_deg=uniform(-20,20)" --out campaign-cart-pole
a sweep "$here/scenarios/robust-disturbed.toml" --controllers afsmc,smc --threads 2 \
  --grid vehicle.fin_coefficient_factor=0.5:2:3 --grid current.mean_mps=0:1:2 \
  --set current.initial_mps=0 --set current.max_mps=1.5 --out sweep-remus
a sweep "$here/scenarios/ball-beam.toml" --controllers afsmc,smc --threads 2 \
  --grid ball_beam.true_mass_factor=0.5:2:3 --out sweep-ball-beam
a paper --scenarios "$here/scenarios" --out paper

find . -type f ! -name '*.png' ! -name '*.svg' -print0 | sort -z |
  while IFS= read -r -d '' f; do
    case "$f" in
    */afsmc-manifest.json) printf '%s  %s\n' "$(grep -v '"afsmc_version"' "$f" | sha256sum | cut -c1-64)" "$f" ;;
    */summary.json) printf '%s  %s\n' "$(grep -v '^  "wall_time_s"' "$f" | sha256sum | cut -c1-64)" "$f" ;;
    */summary.md) printf '%s  %s\n' "$(grep -v 'wall time: ' "$f" | sha256sum | cut -c1-64)" "$f" ;;
    *) sha256sum "$f" ;;
    esac
  done > "$out/digests.txt"
cd "$here"
study_publish
echo "$(wc -l < "$out/digests.txt") files: $out/digests.txt"

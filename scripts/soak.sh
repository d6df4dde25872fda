#!/usr/bin/env bash
# scripts/soak.sh [OUT]: 24 h of simulated flight with sensor noise on paper-disturbed (fins ×2,
# current) for three forms of the law — the pure law, boundary layer + freeze (the robust preset
# before s_Δ and σ), and the robust preset (robust-disturbed.toml) — and the figure of κ̂ and
# ‖B̂ − B̂(0)‖ over time, docs/figures/soak-24h.png (docs/results.md). ≈ 15 s on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
afsmc="$here/build/bin/afsmc"
source "$here/scripts/lib/study-folder.sh"
study_folder "${1:-$here/out/soak}"
noise=(--set simulation.duration_s=86400 --set simulation.log_period_s=10 --set sensors.z_m=0.02
       --set sensors.theta_deg=0.1 --set sensors.q_deg_s=0.2 --set sensors.psi_deg=0.1
       --set sensors.r_deg_s=0.2)
old=()
for c in depth heading; do
  old+=(--set "$c.afsmc.adapt_on_s_delta=none" --set "$c.afsmc.leakage=0"
        --set "$c.afsmc.b_min=-inf" --set "$c.afsmc.b_max=inf")
done
"$afsmc" run "$here/scenarios/paper-disturbed.toml" --no-figures --out "$out/pure" "${noise[@]}" > /dev/null 2> "$out/pure.log" &
pure=$!
"$afsmc" run "$here/scenarios/robust-disturbed.toml" --no-figures --out "$out/boundary" \
  --set vehicle.fin_coefficient_factor=2.0 "${noise[@]}" "${old[@]}" > /dev/null 2> "$out/boundary.log" || [ $? -eq 4 ]   # 4: flown, acceptance failed
wait "$pure" || [ $? -eq 4 ]
"$afsmc" run "$here/scenarios/robust-disturbed.toml" --no-figures --out "$out/robust" "${noise[@]}" > /dev/null 2> "$out/robust.log" || [ $? -eq 4 ]
gnuplot <<GP
set terminal pngcairo size 1000,640 font "DejaVu Sans,11"
set output "$here/docs/figures/soak-24h.png"
set datafile separator ","
# ‖B̂ − B̂(0)‖ with B̂(0) = [-0.5, -0.25, -0.05, 0.05, 0.25, 0.5] (both scenarios, Section 5.1)
b(c, i) = column("b_".c."_".i)
dist(c) = sqrt((b(c,0) + 0.5)**2 + (b(c,1) + 0.25)**2 + (b(c,2) + 0.05)**2 + \\
               (b(c,3) - 0.05)**2 + (b(c,4) - 0.25)**2 + (b(c,5) - 0.5)**2)
set multiplot layout 2,2 title "24 h of noisy sensors on paper-disturbed (fins ×2, current): the adaptive estimates"
set grid lc rgb "#dddddd"
set xrange [0:24]
set xtics 4
set key top right box opaque samplen 2
set logscale y
set format y "10^{%T}"
set yrange [1e-2:1e7]
set ylabel "κ̂ [rad]"
do for [ch in "pitch yaw"] {
  set title sprintf("switching gain κ̂, %s channel", ch)
  plot "$out/pure/trajectory.csv" using (\$1/3600):(column("kappa_".ch)) with lines lw 2 lc rgb "#d62728" title "pure law", \
       "$out/boundary/trajectory.csv" using (\$1/3600):(column("kappa_".ch)) with lines lw 3 dt 2 lc rgb "#ff7f0e" title "boundary layer + freeze", \
       "$out/robust/trajectory.csv" using (\$1/3600):(column("kappa_".ch)) with lines lw 1.2 lc rgb "#1f77b4" title "robust preset"
}
set yrange [1e-3:1e7]
set xlabel "time t [h]"
set ylabel "‖B̂ − B̂(0)‖ [rad]"
do for [ch in "pitch yaw"] {
  set title sprintf("singletons B̂, %s channel", ch)
  plot "$out/pure/trajectory.csv" using (\$1/3600):(dist(ch)) with lines lw 2 lc rgb "#d62728" title "pure law", \
       "$out/boundary/trajectory.csv" using (\$1/3600):(dist(ch)) with lines lw 3 dt 2 lc rgb "#ff7f0e" title "boundary layer + freeze", \
       "$out/robust/trajectory.csv" using (\$1/3600):(dist(ch)) with lines lw 1.2 lc rgb "#1f77b4" title "robust preset"
}
unset multiplot
GP
study_publish
echo "wrote $here/docs/figures/soak-24h.png (runs in $out)"

#!/usr/bin/env bash
# scripts/soak.sh [OUT]: 24 h of simulated flight with sensor noise on paper-disturbed (fins ×2,
# current) for three forms of the law — the pure law, boundary layer + freeze (the robust preset
# before s_Δ and σ), and the robust preset (robust-disturbed.toml) — then flight-ready.toml (20 Hz,
# delay, 1 s servos, the same noise through its Kalman filters), and the figure of κ̂ and
# ‖B̂ − B̂(0)‖ over time, docs/figures/soak-24h.png (docs/results.md). ≈ 20 s on 2 cores.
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
# flight-ready.toml carries its noise and filters; only the duration and the log period change.
"$afsmc" run "$here/scenarios/flight-ready.toml" --no-figures --out "$out/flight-ready" "${noise[@]:0:4}" > /dev/null 2> "$out/flight-ready.log" || [ $? -eq 4 ]
# ‖B̂ − B̂(0)‖ per channel, B̂(0) being each run's own first logged singletons (the pure law flies
# the paper's map, the robust preset B̂(0) = 0): OUT/NAME/estimates.csv, t in hours.
for v in pure boundary robust flight-ready; do
  /usr/bin/python3 - "$out/$v/trajectory.csv" > "$out/$v/estimates.csv" <<'PY'
import csv, math, sys
rows = csv.DictReader(open(sys.argv[1]))
b0 = None
print("t_h,kappa_pitch,kappa_yaw,b_distance_pitch,b_distance_yaw")
for r in rows:
    b = {c: [float(r[f"b_{c}_{i}"]) for i in range(6)] for c in ("pitch", "yaw")}
    b0 = b0 or b
    d = [math.dist(b[c], b0[c]) for c in ("pitch", "yaw")]
    print(f"{float(r['t']) / 3600!r},{r['kappa_pitch']},{r['kappa_yaw']},{d[0]!r},{d[1]!r}")
PY
done
gnuplot <<GP
set terminal pngcairo size 1000,640 font "DejaVu Sans,11"
set output "$here/docs/figures/soak-24h.png"
set datafile separator ","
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
  plot "$out/flight-ready/estimates.csv" using 1:(column("kappa_".ch)) with lines lw 6 lc rgb "#98df8a" title "flight-ready loop (under)", \
       "$out/pure/estimates.csv" using 1:(column("kappa_".ch)) with lines lw 2 lc rgb "#d62728" title "pure law", \
       "$out/boundary/estimates.csv" using 1:(column("kappa_".ch)) with lines lw 3 dt 2 lc rgb "#ff7f0e" title "boundary layer + freeze", \
       "$out/robust/estimates.csv" using 1:(column("kappa_".ch)) with lines lw 1.2 lc rgb "#1f77b4" title "robust preset"
}
set yrange [1e-3:1e7]
# M0: where the switching σ begins to pull B̂ back towards B̂(0) (robust preset)
set arrow 1 from 0,0.3 to 24,0.3 nohead dt 3 lw 1.5 lc rgb "#555555" back
set label 1 "M_0 = 0.3 rad" at 23.5,0.9 right tc rgb "#555555"
set xlabel "time t [h]"
set ylabel "‖B̂ − B̂(0)‖ [rad]"
do for [ch in "pitch yaw"] {
  set title sprintf("singletons B̂, %s channel", ch)
  plot "$out/flight-ready/estimates.csv" using 1:(column("b_distance_".ch)) with lines lw 6 lc rgb "#98df8a" title "flight-ready loop (under)", \
       "$out/pure/estimates.csv" using 1:(column("b_distance_".ch)) with lines lw 2 lc rgb "#d62728" title "pure law", \
       "$out/boundary/estimates.csv" using 1:(column("b_distance_".ch)) with lines lw 3 dt 2 lc rgb "#ff7f0e" title "boundary layer + freeze", \
       "$out/robust/estimates.csv" using 1:(column("b_distance_".ch)) with lines lw 1.2 lc rgb "#1f77b4" title "robust preset"
}
unset multiplot
GP
study_publish
echo "wrote $here/docs/figures/soak-24h.png (runs in $out)"

#!/usr/bin/env bash
# outputs_documented.sh AFSMC SOURCE_DIR WORKDIR: every column and key the commands write is
# listed in docs/outputs.md (as `name`), so that the page cannot fall behind the program. Runs
# every built-in law, a comparison, a small campaign and the margins, collects the names of trajectory.csv,
# actuator_window.csv, metrics.json, comparison.csv/json, runs.csv, envelope.csv and summary.json, and looks each up.
# A law's parameters in metrics.json are its scenario keys: they may be documented in
# docs/scenarios.md (the key reference) instead.
set -uo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
scenario="$src/scenarios/paper-nominal.toml"
fail() { echo "FAIL: $*"; exit 1; }

short=(--set simulation.duration_s=2 --no-figures)
for law in afsmc smc pid integral_smc fixed; do
  flies "$afsmc" run "$scenario" --set depth.controller=$law --set heading.controller=$law "${short[@]}" \
    --out "run-$law" > /dev/null || fail "run with $law"
done
flies "$afsmc" run "$src/scenarios/robust-disturbed.toml" "${short[@]}" --out run-robust > /dev/null ||
  fail "robust run"
for kind in complementary kalman; do
  flies "$afsmc" run "$src/scenarios/noisy-sensors.toml" "${short[@]}" --set estimator.kind=$kind \
    --out "run-$kind" > /dev/null || fail "run with the $kind filter"
done
flies "$afsmc" run "$src/scenarios/servo-aware.toml" "${short[@]}" --out run-servo-aware > /dev/null ||
  fail "run with a servo model"
flies "$afsmc" compare "$scenario" --controllers afsmc,smc "${short[@]}" --out compare > /dev/null ||
  fail "compare"
"$afsmc" campaign "$scenario" --runs 3 --threads 1 "${short[@]}" --out campaign \
  --vary 'vehicle.fin_coefficient_factor=uniform(1,2)' > /dev/null || fail "campaign"
"$afsmc" margins "$src/scenarios/cart-pole-flight-ready.toml" --record-s 20 --out margins > /dev/null ||
  fail "margins"
flies "$afsmc" run "$src/scenarios/cart-pole-flight-ready.toml" --margins --no-figures \
  --set simulation.duration_s=2 --out margins-run > /dev/null || fail "run --margins"

/usr/bin/python3 - "$src/docs/outputs.md" "$src/docs/scenarios.md" <<'EOF' || exit 1
import csv, glob, json, re, sys

outputs = open(sys.argv[1], encoding="utf-8").read()
scenarios = open(sys.argv[2], encoding="utf-8").read()
documented = set(re.findall(r"`([A-Za-z0-9_.]+)`", outputs))
# `sliding.reaching_time_s` documents reaching_time_s inside a channel's sliding object.
documented |= {n.split(".", 1)[1] for n in documented
               if n.startswith(("sliding.", "lyapunov.", "spectrum."))}
scenario_keys = set(re.findall(r"`([A-Za-z0-9_.]+)`", scenarios))

def header(path):
    with open(path, newline="") as f:
        return next(csv.reader(f))

def keys(value, out):
    """Every key of a JSON value, at any depth (not the values)."""
    if isinstance(value, dict):
        for k, v in value.items():
            out.add(k)
            keys(v, out)
    elif isinstance(value, list):
        for v in value:
            keys(v, out)
    return out

def normalised(name):
    # b_pitch_3 -> b_pitch_k; a varied key's column stands for any varied key.
    name = re.sub(r"^(b_(?:pitch|yaw))_[0-9]+$", r"\1_k", name)
    return name

missing = []
def check(names, where, scenario_ok=False):
    for n in sorted(set(names)):
        m = normalised(n)
        if m in documented or (scenario_ok and m in scenario_keys):
            continue
        missing.append(f"{where}: {n}")

for path in glob.glob("run-*/trajectory.csv"):
    check(header(path), path)
spectra = glob.glob("run-*/spectrum.csv")
if not spectra:
    missing.append("no run wrote spectrum.csv")
for path in spectra:
    check(header(path), path)
windows = glob.glob("run-*/actuator_window.csv")
if not windows:
    missing.append("no run wrote actuator_window.csv")
for path in windows:
    check(header(path), path)
for path in glob.glob("run-*/metrics.json"):
    m = json.load(open(path))
    top = set(m)
    check(top, path)
    check(keys(m["acceptance"], set()) - {"depth", "heading"}, path + " acceptance")
    for channel in ("depth", "heading"):
        check(keys(m[channel], set()), f"{path} {channel}", scenario_ok=True)
# comparison.csv: each metric of the table, prefixed by its channel.
check([re.sub(r"^(depth|heading)_", "", n) for n in header("compare/comparison.csv")],
      "comparison.csv")
c = json.load(open("compare/comparison.json"))
check(keys(c, set()) - {"depth", "heading"}, "comparison.json")
runs = header("campaign/runs.csv")
check([n for n in runs if n != "vehicle_fin_coefficient_factor"], "runs.csv")
check(header("campaign/envelope.csv"), "envelope.csv")
s = json.load(open("campaign/summary.json"))
names = keys(s, set())
check(names, "summary.json")
check(header("margins/loop_response.csv"), "loop_response.csv")
check(keys(json.load(open("margins/margins.json")), set()) - {"cart"}, "margins.json")
check(keys(json.load(open("margins-run/metrics.json"))["margins"], set()) - {"cart"},
      "metrics.json margins")

if missing:
    print("not in docs/outputs.md:\n  " + "\n  ".join(missing))
    sys.exit(1)
print("every column and key written is documented")
EOF

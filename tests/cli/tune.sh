#!/usr/bin/env bash
# tune.sh AFSMC SOURCE_DIR WORKDIR: `afsmc tune` writes its folder (tuned.toml, history.csv with a
# row per evaluation, summary.md, the cost figure's script), the overlay applies with --set-file
# on run, and bad input exits 2 with nothing written.
set -uo pipefail
afsmc="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/ball-beam.toml"

"$afsmc" tune "$scenario" --controller smc --tune position.smc.delta=0.5:20:log --budget 6 \
  --train 2 --test 2 --vary 'ball_beam.true_mass_factor=uniform(0.8,1.5)' --out t > t.log 2>&1 ||
  fail "tune: $(cat t.log)"
for f in tuned.toml history.csv summary.md figures/cost_history.gp afsmc-manifest.json; do
  test -s "t/$f" || fail "no t/$f"
done
test "$(wc -l < t/history.csv)" -eq 7 || fail "history.csv: $(cat t/history.csv)"
grep -q '^\[position.smc\]$' t/tuned.toml || fail "tuned.toml: $(cat t/tuned.toml)"
tuned=$(sed -n 's/^delta = //p' t/tuned.toml)
test -n "$tuned" || fail "no tuned delta in $(cat t/tuned.toml)"
grep -q "| tuned | " t/summary.md || fail "summary.md: $(cat t/summary.md)"

# The overlay on run: the resolved scenario has the tuned value; --set after it wins.
"$afsmc" run "$scenario" --set-file t/tuned.toml --no-figures --out r > /dev/null 2>&1
s=$?; [ "$s" -eq 0 ] || [ "$s" -eq 4 ] || fail "run --set-file exited $s"
awk '/^\[position.smc\]/ { inside = 1; next } /^\[/ { inside = 0 } inside && /^delta =/ { print $3 }' \
  r/scenario.resolved.toml | grep -qx -- "$tuned" || fail "the overlay's delta $tuned was not flown"
"$afsmc" check "$scenario" > /dev/null || fail "check"

# Bad input: exit 2, the message names the argument, nothing written.
expect() {
  local status=$1 regex=$2; shift 2
  o=$("$@" 2>&1); s=$?
  test "$s" -eq "$status" || fail "exit $s (not $status) from $*: $o"
  grep -Eq -- "$regex" <<<"$o" || fail "message of $*: $o"
}
expect 2 "--tune position.smc.delta=2:1: LO must be < HI" \
  "$afsmc" tune "$scenario" --controller smc --tune position.smc.delta=2:1 --out bad
expect 2 "--tune position.smc.dleta: not a number key" \
  "$afsmc" tune "$scenario" --controller smc --tune position.smc.dleta=1:2 --out bad
expect 2 "--budget: must be ≥ 1" \
  "$afsmc" tune "$scenario" --controller smc --tune position.smc.delta=1:2 --budget 0 --out bad
expect 2 "give one controller" \
  "$afsmc" tune "$scenario" --controller afsmc,smc --tune position.smc.delta=1:2 --out bad
printf '[position.smc]\ndelta = \n' > broken.toml
expect 2 "broken.toml:2" "$afsmc" run "$scenario" --set-file broken.toml --out bad
expect 2 "no-such.toml" "$afsmc" run "$scenario" --set-file no-such.toml --out bad
test ! -e bad && test ! -e .bad.staging || fail "a refused tune or run wrote: $(ls -A)"
# SIGINT: the evaluation in flight is dropped, the evaluated ones are published, exit 130.
"$afsmc" tune "$scenario" --controller smc --tune position.smc.delta=0.5:20:log --budget 100000 \
  --train 4 --test 2 --no-figures --out int > int.log 2>&1 &
pid=$!
# Once its progress line shows evaluations (after 1 s; later in a slow build), the interrupt.
for _ in $(seq 1 1200); do grep -q "evaluations, lowest cost" int.log && break; sleep 0.1; done
kill -INT "$pid"; wait "$pid"; s=$?
test "$s" -eq 130 || fail "interrupted tune exited $s: $(cat int.log)"
grep -q "(interrupted)" int/summary.md || fail "summary.md does not say interrupted"
awk -F, 'NR > 1 && $4 != 4 { bad = 1 } END { exit bad }' int/history.csv ||
  fail "an evaluation cut short was kept: $(cat int/history.csv)"
test "$(wc -l < int/history.csv)" -ge 2 || fail "no evaluation before the interrupt"
echo "ok: tune wrote its folder, --set-file applied the overlay, bad input refused, an interrupt published the evaluations"

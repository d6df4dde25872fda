#!/usr/bin/env bash
# output_folder.sh AFSMC SCENARIO WORKDIR: an output folder is one unit — complete and from one
# run, or absent; a second process on the same folder fails at once; what a killed process
# leaves is cleaned; default folders stay under out/; bad inputs are refused before anything is
# written.
set -uo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# A reused folder is replaced as a whole: no figures of the previous run remain.
flies "$afsmc" run "$scenario" --out d --set simulation.duration_s=5 > /dev/null 2>&1 || fail "first run"
test -d d/figures || fail "the first run made no figures"
flies "$afsmc" run "$scenario" --out d --set simulation.duration_s=5 --no-figures > /dev/null || fail "second run"
test ! -e d/figures || fail "figures of the previous run were left beside the new data"
grep -q 'duration_s = 5.0' d/scenario.resolved.toml || fail "not the second run's outputs"
test -z "$(ls -A . | grep -v '^d$' | grep -v '^\.d\.lock$')" || fail "left behind: $(ls -A .)"

# A second process on the same folder fails at once, and the first one's outputs are whole. The
# first is a campaign too long to finish in any build, stopped by SIGINT once the second has been
# refused (exit 130, its finished runs published): the window does not depend on the build's speed.
"$afsmc" campaign "$scenario" --runs 1000000 --threads 1 --no-figures --out c --set simulation.duration_s=20 > c.log 2>&1 &
first=$!
for _ in $(seq 1 100); do [ -d .c.staging ] && break; sleep 0.1; done
test -d .c.staging || fail "the campaign did not start writing"
out=$("$afsmc" run "$scenario" --out c --no-figures 2>&1); status=$?
test "$status" -eq 2 || fail "a second process on a busy folder exited $status: $out"
grep -q "another afsmc process is writing this output folder" <<<"$out" || fail "message: $out"
kill -0 "$first" 2>/dev/null || fail "the campaign ended before the second process was refused"
# The SIGINT handler is installed before the first run; .c.staging exists only after that.
kill -INT "$first"
wait "$first"; status=$?
test "$status" -eq 130 || fail "the interrupted campaign exited $status: $(cat c.log)"
test -f c/runs.csv && test -f c/summary.json || fail "the campaign's outputs are incomplete"
completed=$(sed -n 's/^  "completed": \([0-9]*\),$/\1/p' c/summary.json)
test "$(wc -l < c/runs.csv)" -eq $((completed + 1)) || fail "runs.csv is not the campaign's"
test ! -e .c.staging || fail "the interrupted campaign left its staging folder"

# SIGKILL mid-way: nothing complete-looking at the target; the next run cleans the leftovers.
"$afsmc" campaign "$scenario" --runs 5000 --threads 1 --no-figures --keep-runs --out k --set simulation.duration_s=20 > /dev/null 2>&1 &
victim=$!
for _ in $(seq 1 50); do [ -d .k.staging/runs ] && break; sleep 0.1; done
sleep 0.3; kill -9 "$victim"; wait "$victim" 2>/dev/null
test ! -e k || fail "a killed campaign left a complete-looking folder"
flies "$afsmc" run "$scenario" --out k --no-figures --set simulation.duration_s=5 > /dev/null || fail "run after kill"
test ! -e .k.staging || fail "the killed campaign's staging folder was left"
test -f k/trajectory.csv && test ! -e k/runs || fail "k holds a mix"

# Over a file-size limit (SIGXFSZ ignored): the write fails, exit 1 with the reason, nothing left.
o=$( (ulimit -f 500; "$afsmc" run "$scenario" --no-figures --out f) 2>&1); s=$?
test "$s" -eq 1 || fail "under a file-size limit: exit $s: $o"
grep -q "File too large" <<<"$o" || fail "message: $o"
test ! -e f && test ! -e .f.staging || fail "a partial folder was left under the limit"

# A scenario's name never writes outside out/.
printf 'name = "../../escaped"\n[simulation]\nduration_s = 2.0\n' > evil.toml
flies "$afsmc" run evil.toml --no-figures > /dev/null || fail "run of evil.toml"
test ! -e ../escaped && test ! -e ../../escaped && test ! -e escaped || fail "outputs escaped out/"
test "$(ls out | wc -l)" -eq 1 || fail "expected one folder under out/: $(ls out)"
test -f "out/$(ls out)/trajectory.csv" || fail "no outputs under out/"

# Inputs that are not scenario files, and sizes beyond the limits: exit 2, nothing written.
expect2() {
  local regex="$1"; shift
  local o; o=$("$afsmc" "$@" 2>&1); local s=$?
  test "$s" -eq 2 || fail "exit $s from $*: $o"
  grep -Eq -- "$regex" <<<"$o" || fail "message of $*: $o"
}
: > empty.toml
expect2 "is a directory" run "$work" --out x1
expect2 "not a regular file" check /dev/null
expect2 "is empty" run empty.toml --out x2
head -c 1100000 /dev/zero | tr '\0' '#' > big.toml
expect2 "at most 1048576" check big.toml
expect2 "at most 10000000 runs" campaign "$scenario" --runs 1000000000 --out x3
test ! -e x1 && test ! -e x2 && test ! -e x3 || fail "a rejected input wrote outputs"

# An unwritable folder stops a campaign before its first run.
start=$(date +%s%N)
o=$("$afsmc" campaign "$scenario" --runs 2000 --out /proc/afsmc-no-such-folder 2>&1); s=$?
elapsed=$(( ($(date +%s%N) - start) / 1000000 ))
test "$s" -ne 0 || fail "an unwritable folder was accepted"
test "$elapsed" -lt 3000 || fail "it ran first ($elapsed ms)"
echo "ok: output folders are whole, locked, cleaned, under out/; bad inputs refused"

#!/usr/bin/env bash
# nothing_lost.sh AFSMC SCENARIO WORKDIR: afsmc never deletes what it did not write. An --out
# that holds someone else's files, the working folder (any spelling) or one of its parents, a
# symbolic link, a name too long: exit 2, nothing touched, nothing created beside it. Its own
# folder (the afsmc-manifest.json it wrote) is replaced whole; --force replaces a foreign one.
# Bad input found while assembling writes nothing; "outputs in" is printed only once published;
# SIGINT/SIGTERM of a run leaves nothing; an interrupted sweep says so in every file it writes.
set -uo pipefail
source "$(dirname "$0")/flies.sh"
afsmc="$1"; scenario="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
short=(--set simulation.duration_s=2)

# expect STATUS REGEX CMD...: exit STATUS and a message matching REGEX.
expect() {
  local status="$1" regex="$2"; shift 2
  local o; o=$("$@" 2>&1); local s=$?
  test "$s" -eq "$status" || fail "exit $s (not $status) from $*: $o"
  grep -Eq -- "$regex" <<<"$o" || fail "message of $*: $o"
}
# The listing of a folder, hidden entries included, with sizes and times: what "untouched" means.
snapshot() { find "$1" -printf '%p %s %T@\n' | sort; }

# 1. A folder of the user's: refused by every command that writes a folder, nothing touched.
mkdir -p out/precious/notes && echo thesis > out/precious/thesis.txt && echo n > out/precious/notes/a
before=$(snapshot out)
for cmd in "run $scenario" "compare $scenario --controllers afsmc,smc" \
           "campaign $scenario --runs 2" "sweep $scenario --grid current.mean_mps=0:1:2"; do
  # shellcheck disable=SC2086
  expect 2 "out/precious: holds files afsmc did not write \(notes/, thesis.txt\).*--force" \
    "$afsmc" $cmd --no-figures --out out/precious "${short[@]}"
done
expect 2 "holds files afsmc did not write" "$afsmc" paper --no-figures --out out/precious
test "$before" = "$(snapshot out)" || fail "a refused command touched out/: $(snapshot out)"

# 2. The working folder and its parents, however spelled: refused, with --force too.
mkdir -p proj/sub && cp "$scenario" proj/s.toml
before=$(snapshot proj)
( cd proj || exit 1
  for out in "$PWD" "$PWD/" . ./ "../proj" "sub/.." "sub/../../proj" .. "$(dirname "$PWD")" /; do
    for force in "" --force; do
      # shellcheck disable=SC2086
      expect 2 "is the working folder" "$afsmc" run s.toml --no-figures --out "$out" $force "${short[@]}"
    done
  done
  expect 2 "is the working folder" "$afsmc" campaign s.toml --runs 2 --out . --force
  expect 2 "is the working folder" "$afsmc" sweep s.toml --grid current.mean_mps=0:1:2 --out .. --force
) || exit 1
test "$before" = "$(snapshot proj)" || fail "a refused --out touched the working folder"

# 3. afsmc's own folder is replaced whole, by any command; an empty folder is taken.
flies "$afsmc" run "$scenario" --out own "${short[@]}" > /dev/null 2>&1 || fail "first run"
test -f own/afsmc-manifest.json && test -d own/figures || fail "no manifest or figures: $(ls own)"
grep -q '"command": "run"' own/afsmc-manifest.json || fail "manifest: $(cat own/afsmc-manifest.json)"
grep -q '"trajectory.csv"' own/afsmc-manifest.json || fail "the manifest lists no trajectory.csv"
"$afsmc" campaign "$scenario" --runs 2 --no-figures --out own "${short[@]}" > /dev/null || fail "campaign into own"
test -f own/runs.csv && test ! -e own/trajectory.csv && test ! -e own/figures || fail "own holds a mix: $(ls own)"
"$afsmc" sweep "$scenario" --grid current.mean_mps=0:1:2 --no-figures --out own "${short[@]}" > /dev/null || fail "sweep into own"
flies "$afsmc" compare "$scenario" --controllers afsmc,smc --no-figures --out own "${short[@]}" > /dev/null || fail "compare into own"
test -f own/comparison.md && test ! -e own/grid.csv || fail "own holds a mix: $(ls own)"
mkdir empty && flies "$afsmc" run "$scenario" --no-figures --out empty "${short[@]}" > /dev/null || fail "an empty folder was refused"

# 4. A file the user put into an afsmc folder makes it the user's: refused; --force replaces it.
echo mine > own/afsmc/notes.txt
expect 2 "own: holds files afsmc did not write \(afsmc/notes.txt\)" \
  "$afsmc" run "$scenario" --no-figures --out own "${short[@]}"
test -f own/afsmc/notes.txt || fail "the user's file went"
mkdir own/mine && expect 2 "\(afsmc/notes.txt, mine/\)" "$afsmc" run "$scenario" --no-figures --out own "${short[@]}"
rmdir own/mine
printf '{"afsmc_output_folder": 1}\n' > forged && mkdir forged-dir && mv forged forged-dir/afsmc-manifest.json
echo x > forged-dir/data.csv
expect 2 "holds files afsmc did not write" "$afsmc" run "$scenario" --no-figures --out forged-dir "${short[@]}"
flies "$afsmc" run "$scenario" --no-figures --out own --force "${short[@]}" > /dev/null || fail "--force refused"
test ! -e own/afsmc && test -f own/trajectory.csv || fail "--force did not replace the folder"

# 5. Links: a symbolic link as --out is refused (the link and its target untouched); a lock that
#    is a link (dangling) is refused and creates no file at its target.
mkdir real && echo keep > real/k && ln -s real link
expect 2 "link: is a symbolic link" "$afsmc" run "$scenario" --no-figures --out link "${short[@]}"
test -L link && test -f real/k || fail "the link or its target changed"
ln -s "$work/created-by-afsmc" .trap.lock
expect 2 "is a symbolic link; remove it" "$afsmc" run "$scenario" --no-figures --out trap "${short[@]}"
test ! -e created-by-afsmc && test ! -e trap || fail "afsmc followed the lock's link"
rm .trap.lock

# 6. Bad input found while assembling, and argument errors: nothing written, no parent, no lock.
expect 2 "psi0_deg" "$afsmc" run "$scenario" --out deep/a/b --set vehicle.psi0_deg=1e308
expect 2 "vehicle.coefficients.m" "$afsmc" run "$scenario" --out deep/a/b --set vehicle.coefficients.m=0
expect 2 "--controllers smc/: --controllers: no controller for the heading channel" "$afsmc" compare "$scenario" --controllers smc/ --out deep/a/b
expect 2 "--controllers lqr: --controllers: .lqr. for the depth channel: .*not one of" "$afsmc" compare "$scenario" --controllers afsmc,lqr --out deep/a/b
expect 2 "'afsmc' is named twice" "$afsmc" compare "$scenario" --controllers afsmc,afsmc --out deep/a/b
expect 2 "controller 2 of 3 is empty" "$afsmc" compare "$scenario" --controllers afsmc,,smc --out deep/a/b
expect 2 "'smc' is named twice" "$afsmc" sweep "$scenario" --controllers smc,smc --grid current.mean_mps=0:1:2 --out deep/a/b
expect 2 "'a/b' and 'a_b' would write the same folder" "$afsmc" compare "$scenario" --controllers a/b,a_b --out deep/a/b
for seed in -1 18446744073709551616 1e3 0x10 ""; do
  expect 2 "--seed.*whole number from 0 to 18446744073709551615" \
    "$afsmc" campaign "$scenario" --runs 2 --seed "$seed" --out deep/a/b
  expect 2 "--seed.*whole number" "$afsmc" sweep "$scenario" --grid current.mean_mps=0:1:2 --seed "$seed" --out deep/a/b
done
"$afsmc" campaign "$scenario" --runs 1 --no-figures --seed 18446744073709551615 --out seedmax "${short[@]}" > /dev/null ||
  fail "the largest seed was refused"
grep -q '"seed": 18446744073709551615' seedmax/summary.json || fail "the seed was not kept: $(grep seed seedmax/summary.json)"
test ! -e deep || fail "a rejected command created: $(find deep)"

# 7. A folder name too long for the staging folder beside it: exit 2, no lock; a scenario whose
#    name is that long gets a shorter default folder under out/.
long=$(printf 'n%.0s' $(seq 1 250))
expect 2 "the folder's name has 250 bytes; at most 246" "$afsmc" run "$scenario" --no-figures --out "$long" "${short[@]}"
test -z "$(ls -A | grep -- "$long")" || fail "a lock or folder was left for the long name"
mkdir longname && cd longname || exit 1
printf 'name = "%s"\n[simulation]\nduration_s = 2.0\n' "$(printf 'é%.0s' $(seq 1 200))" > long.toml
flies "$afsmc" run long.toml --no-figures > /dev/null 2>&1 || fail "a scenario with a long name did not run"
test "$(ls out | wc -l)" -eq 1 && test -f "out/$(ls out)/trajectory.csv" || fail "no folder under out/"
test "$(ls out | head -1 | wc -c)" -le 201 || fail "the default folder's name is too long"
ls out | iconv -f UTF-8 -t UTF-8 > /dev/null || fail "the default folder's name was cut inside a character"
cd .. || exit 1

# 8. SIGINT and SIGTERM of a run: exit 130, nothing published, no staging folder left.
for sig in INT TERM; do
  "$afsmc" run "$scenario" --no-figures --out "sig$sig" --set simulation.duration_s=200000 > "sig$sig.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 100); do [ -d ".sig$sig.staging" ] && break; sleep 0.05; done
  test -d ".sig$sig.staging" || fail "the run did not start writing"
  sleep 0.3; kill -"$sig" "$pid"; wait "$pid"; s=$?
  test "$s" -eq 130 || fail "SIG$sig: exit $s: $(cat "sig$sig.log")"
  grep -q "interrupted" "sig$sig.log" || fail "SIG$sig: $(cat "sig$sig.log")"
  grep -q "; outputs in " "sig$sig.log" && fail "SIG$sig: an unpublished folder was announced"
  test ! -e "sig$sig" && test ! -e ".sig$sig.staging" || fail "SIG$sig left: $(ls -A)"
done

# 9. A publish that fails (the target is a mount point: it cannot be renamed) exits 1 and never
#    says "outputs in". Needs a private mount namespace (root; skipped where unshare is denied).
if unshare -m true 2>/dev/null; then
  mkdir mnt
  o=$(unshare -m bash -c "mount -t tmpfs none mnt && '$afsmc' run '$scenario' --no-figures --out mnt --set simulation.duration_s=2" 2>&1); s=$?
  test "$s" -eq 1 || fail "a failed publish exited $s: $o"
  grep -q "; outputs in " <<<"$o" && fail "a failed publish said 'outputs in': $o"
  grep -q "cannot put the new outputs in place of mnt" <<<"$o" || fail "message: $o"
  test ! -e .mnt.staging || fail "the failed publish left its staging folder"
else
  echo "note: unshare -m denied here; the failed-publish case is not run"
fi

# 10. An interrupted sweep marks what it publishes: envelope.md says interrupted and which
#     controllers never flew, grid.csv has no rows for them, the figures' titles say so.
"$afsmc" sweep "$scenario" --controllers afsmc,smc --grid current.mean_mps=0:1:40 --grid vehicle.fin_coefficient_factor=1:2:40 \
  --threads 1 --out swept --set simulation.duration_s=50 > sweep.log 2>&1 &
pid=$!
for _ in $(seq 1 100); do [ -d .swept.staging ] && break; sleep 0.05; done
sleep 1; kill -INT "$pid"; wait "$pid"; s=$?
test "$s" -eq 130 || fail "interrupted sweep: exit $s: $(cat sweep.log)"
grep -q '^\*\*Interrupted\*\*' swept/envelope.md || fail "envelope.md does not say interrupted"
grep -q 'Never flown: smc' swept/envelope.md || fail "envelope.md does not say smc never flew: $(head -20 swept/envelope.md)"
grep -q '^smc,' swept/grid.csv && fail "grid.csv lists points of a controller that never flew"
test "$(grep -c '^afsmc,' swept/grid.csv)" -lt 1600 || fail "grid.csv lists every point of an interrupted controller"
grep -q "(interrupted)" swept/figures/heatmap_afsmc.gp && grep -q "not flown (interrupted)" swept/figures/heatmap_afsmc.gp || fail "the figures do not say interrupted"
test ! -e swept/figures/heatmap_smc.gp || fail "a heat map for a controller that never flew"
test ! -e swept/smc || fail "a folder for a controller that never flew"
grep -q '"interrupted": true' swept/afsmc/summary.json || fail "afsmc's summary does not say interrupted"
# 11. Figures asked for and not drawn (here: gnuplot's timeout cut to 1 ms, as a 20 000 s run
#     hits the 60 s one) are an error: exit 1 naming them, the data published.
o=$(AFSMC_GNUPLOT_TIMEOUT_S=0.001 "$afsmc" run "$scenario" --out figs "${short[@]}" 2>&1); s=$?
test "$s" -eq 1 || fail "figures not drawn: exit $s: $o"
grep -q "error: [0-9]* figures not drawn (.*depth" <<<"$o" || fail "message: $o"
test -f figs/trajectory.csv && test -f figs/figures/depth.gp || fail "the data or the scripts were not published"
echo "ok: nothing lost — foreign folders, the working folder, links, long names refused; own folders replaced; interrupts clean"

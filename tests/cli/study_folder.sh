#!/usr/bin/env bash
# study_folder.sh SOURCE WORKDIR: the study scripts' OUT folder (scripts/lib/study-folder.sh) is
# complete and from one run, or absent, and never replaces what a study script did not write:
# a user's folder, a file or a link given as OUT is refused with exit 2 and left untouched; a
# failed or interrupted study leaves nothing; a study's own folder is replaced whole. Every script
# that takes an OUT folder goes through the helper (none removes its OUT itself).
set -uo pipefail
src="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
snapshot() { find "$1" -printf '%p %s %T@\n' | sort; }

# A study in miniature: writes a.txt, then fails when asked to, or waits to be interrupted.
cat > study.sh <<SH
#!/usr/bin/env bash
set -euo pipefail
here="$src"
source "\$here/scripts/lib/study-folder.sh"
study_folder "\$1"
echo one > "\$out/a.txt"
case "\${2:-}" in fail) false ;; wait) touch "\$out/started"; sleep 30 ;; esac
study_publish
echo "published \$out"
SH
chmod +x study.sh

# 1. A user's folder, a file, a link: exit 2, untouched, no staging folder left beside them.
mkdir -p mine && echo thesis > mine/thesis.txt && echo x > afile && ln -s mine link
before=$(snapshot .)
for target in mine afile link; do
  o=$(./study.sh "$target" 2>&1); s=$?
  test "$s" -eq 2 || fail "exit $s (not 2) for OUT=$target: $o"
  grep -q "was not written by a study script" <<<"$o" || fail "message for OUT=$target: $o"
done
test "$before" = "$(snapshot .)" || fail "something changed beside a refused OUT"

# 2. A fresh folder: published whole, marked; its own folder is replaced on the next run.
./study.sh new/study > /dev/null || fail "fresh OUT"
test -f new/study/.afsmc-study && test "$(cat new/study/a.txt)" = one || fail "published folder"
echo stale > new/study/stale.txt
./study.sh new/study > /dev/null || fail "own OUT not replaced"
test ! -e new/study/stale.txt || fail "the study's own folder was not replaced whole"
mkdir empty && ./study.sh empty > /dev/null || fail "an empty folder is refused"

# 3. A failed study leaves nothing (and an earlier published folder intact).
./study.sh failed fail > /dev/null 2>&1 && fail "the failing study succeeded"
test -z "$(ls -A | grep -E '^(failed|\.failed)')" || fail "a failed study left: $(ls -A)"
before=$(snapshot new/study)
./study.sh new/study fail > /dev/null 2>&1
test "$before" = "$(snapshot new/study)" && test -z "$(ls -A new | grep partial)" || fail "a failed study touched the published folder"

# 4. An interrupted study (Ctrl-C: SIGINT to its process group) leaves nothing.
set -m
./study.sh stopped wait & pid=$!
set +m
for _ in $(seq 100); do ls .stopped.partial.*/started > /dev/null 2>&1 && break; sleep 0.1; done
kill -INT -- "-$pid"; wait "$pid"; s=$?
test "$s" -eq 130 || fail "interrupted study exit $s (not 130)"
test -z "$(ls -A | grep -E 'stopped')" || fail "an interrupted study left: $(ls -A)"

# 5. Every script that takes an OUT folder uses the helper; none removes its OUT itself.
for f in "$src"/scripts/*.sh; do
  if grep -Eq 'rm -rf? +"?\$\{?out' "$f"; then fail "$(basename "$f") removes its OUT itself"; fi
  if grep -q 'OUT' <(head -12 "$f") && ! grep -Eq 'study_folder|--out "\$out"' "$f"; then
    fail "$(basename "$f") takes an OUT but does not use scripts/lib/study-folder.sh"
  fi
done
echo "study folders: refused 3 foreign OUTs, published, replaced its own, left nothing on failure or SIGINT"

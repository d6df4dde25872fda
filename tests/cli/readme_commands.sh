#!/usr/bin/env bash
# readme_commands.sh SOURCE_DIR BUILD_DIR WORKDIR: every shell command of the README runs as
# typed and exits 0, or with the status its comment states ("(exit 4)": a run shown failing its
# acceptance). The ```sh blocks are read from README.md (continuation lines joined) and
# each command is run by bash in WORKDIR, where build/ is the build tree, scenarios/ the shipped
# scenarios, scripts/ and examples/ the project's and .venv/ its Python environment (made by
# scripts/setup.sh), so that the README's relative paths hold.
# `bash scripts/setup.sh` and `bash scripts/test.sh` are what CI itself runs (the test would run
# itself): only checked to exist.
set -uo pipefail
src="$1"; build="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
ln -s "$build" build
ln -s "$src/scenarios" scenarios
ln -s "$src/scripts" scripts
ln -s "$src/examples" examples
if [ -x "$src/.venv/bin/python" ]; then ln -s "$src/.venv" .venv; fi
fail() { echo "FAIL: $*"; exit 1; }

mapfile -t commands < <(awk '
  /^```sh[[:space:]]*$/ { inside = 1; line = ""; next }
  /^```/ { inside = 0; next }
  inside {
    if ($0 ~ /\\$/) { line = line substr($0, 1, length($0) - 1); next }
    print line $0; line = ""
  }' "$src/README.md")
[ "${#commands[@]}" -ge 5 ] || fail "found only ${#commands[@]} commands in README.md"

ran=0
for c in "${commands[@]}"; do
  case "$c" in
    "bash scripts/setup.sh"* | "bash scripts/test.sh"*)
      script=${c#bash }; script=${script%% *}
      test -f "$src/$script" || fail "README names $script, which does not exist"
      continue ;;
  esac
  echo "\$ $c"
  want=0
  if [[ "$c" =~ \#.*\(exit\ ([0-9]+)\) ]]; then want=${BASH_REMATCH[1]}; fi
  bash -c "$c" > out.log 2>&1; got=$?
  if [ "$got" -ne "$want" ]; then
    tail -20 out.log
    fail "README command exited $got (not $want): $c"
  fi
  ran=$((ran + 1))
done
echo "all $ran README commands ran"

#!/usr/bin/env bash
# help_examples.sh AFSMC WORKDIR: every command's help (afsmc help COMMAND) ends with examples,
# its docs and the exit statuses, and the quick commands' examples run as written (exit 0) from
# an empty folder: they name shipped scenarios, not files of the source tree.
set -uo pipefail
afsmc="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

listing=$("$afsmc" help nosuch 2>&1); test $? -eq 2 || fail "afsmc help nosuch did not exit 2: $listing"
commands=$(sed -n 's/.*(the commands: \(.*\))$/\1/p' <<<"$listing" | tr -d ',')
test -n "$commands" || fail "no command list in: $listing"
for c in $commands; do
  h=$("$afsmc" help "$c") || fail "afsmc help $c exited $?"
  for part in "Examples:" "Docs: docs/" "Exit status:"; do
    grep -q -- "$part" <<<"$h" || fail "afsmc help $c has no '$part'"
  done
  [[ "$c" =~ ^(run|check|schema|scenarios|trim|margins)$ ]] || continue
  while IFS= read -r line; do
    cmd=${line%%#*}
    read -ra words <<<"${cmd#  afsmc }"
    out=$("$afsmc" "${words[@]}" 2>&1) || fail "example of $c exited $?: afsmc ${words[*]}: $out"
  done < <(sed -n '/^Examples:/,/^Docs:/p' <<<"$h" | grep '^  afsmc ')
done
echo "every command's help has examples, docs and the exit statuses; the quick examples run"

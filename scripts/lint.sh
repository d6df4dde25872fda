#!/usr/bin/env bash
# Style checks, run by CI: clang-format must change nothing (every C++ file tracked by git), and
# clang-tidy (.clang-tidy, warnings are errors) must be quiet on the library, the command line
# and the examples, two files at a time; the headers of include/afsmc, src/io and app are
# checked through them (HeaderFilterRegex). The tests are formatted but not tidied (they would
# double the time).
#   bash scripts/lint.sh             # what CI runs
#   bash scripts/lint.sh FILE...     # these files only
# Needs a configured build/ (compile_commands.json): bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$#" -gt 0 ]; then
  files=("$@")
  sources=()
  for f in "${files[@]}"; do [[ "$f" == *.cpp ]] && sources+=("$f"); done
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
  mapfile -t sources < <(git ls-files 'src/*.cpp' 'app/*.cpp' 'examples/*.cpp')
fi
clang-format --dry-run --Werror "${files[@]}"
echo "lint: clang-format: ${#files[@]} files formatted"
[ "${#sources[@]}" -eq 0 ] && exit 0
printf '%s\n' "${sources[@]}" |
  xargs -P 2 -n 1 clang-tidy -p build --quiet --warnings-as-errors='*' \
    --extra-arg=-Wno-unknown-warning-option 2> >(grep -v "warnings generated" >&2)
echo "lint: clang-tidy: ${#sources[@]} files quiet"

#!/usr/bin/env bash
# Style checks: clang-format must change nothing (every C++ file tracked by git), and clang-tidy
# (.clang-tidy, warnings are errors) must be quiet on the library, the plants, the command line,
# the examples and the Python bindings, two files at a time; the headers of include/afsmc,
# plants, src and app are checked through them (HeaderFilterRegex). The tests are formatted but not tidied.
#   bash scripts/lint.sh             # everything: ≈ 5.5 min on 2 cores (clang-tidy ≈ 20 s a file)
#   bash scripts/lint.sh --changed   # what CI runs: clang-format on every file, clang-tidy on the
#                                    # sources changed since the commit in .ci/tidy-base
#   bash scripts/lint.sh FILE...     # these files only
# .ci/tidy-base names the newest commit at which the whole lint passed; after a full run passes,
# write `git rev-parse HEAD` into it. A header changed since then makes --changed tidy every
# source (a header's diagnostics show through the sources that include it).
# Needs a configured build/ (compile_commands.json): bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t all_sources < <(git ls-files 'src/*.cpp' 'plants/*.cpp' 'app/*.cpp' 'examples/*.cpp' 'python/*.cpp')
if [ "${1:-}" = "--changed" ]; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
  base=$(cat .ci/tidy-base)
  if ! git cat-file -e "$base^{commit}" 2> /dev/null; then
    echo "lint: .ci/tidy-base ($base) is not a commit here: tidying everything"
    sources=("${all_sources[@]}")
  else
    mapfile -t changed < <(git diff --name-only "$base" HEAD -- '*.cpp' '*.hpp')
    if printf '%s\n' "${changed[@]}" | grep -qE '^(include/afsmc|plants|src|app)/.*\.hpp$'; then
      sources=("${all_sources[@]}")
    else
      sources=()
      for f in "${changed[@]}"; do
        [[ " ${all_sources[*]} " == *" $f "* ]] && sources+=("$f")
      done
    fi
    echo "lint: ${#changed[@]} C++ files changed since $base"
  fi
elif [ "$#" -gt 0 ]; then
  files=("$@")
  sources=()
  for f in "${files[@]}"; do [[ "$f" == *.cpp ]] && sources+=("$f"); done
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
  sources=("${all_sources[@]}")
fi
clang-format --dry-run --Werror "${files[@]}"
echo "lint: clang-format: ${#files[@]} files formatted"
if [ "${#sources[@]}" -gt 0 ]; then
  printf '%s\n' "${sources[@]}" |
    xargs -P 2 -n 1 clang-tidy -p build --quiet --warnings-as-errors='*' \
      --extra-arg=-Wno-unknown-warning-option 2> >(grep -v "warnings generated" >&2)
fi
echo "lint: clang-tidy: ${#sources[@]} files quiet"

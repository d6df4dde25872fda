#!/usr/bin/env bash
# The scenario fuzzer (docs/fuzzing.md): configures and builds the preset fuzz (clang-14,
# libFuzzer, ASan/UBSan, build-fuzz/) and fuzzes for SECONDS (default 600), one process, from a
# copy of tests/fuzz/corpus in a scratch folder (the committed corpus never grows by itself).
#   bash scripts/fuzz.sh            # 10 minutes
#   bash scripts/fuzz.sh 60         # what .ci/run does
#   AFSMC_FUZZ_DIR=/tmp/f bash scripts/fuzz.sh 3600   # keep the corpus grown across runs
# A finding (crash, sanitizer report, uncaught exception, failed round trip, timeout, memory
# beyond the limit) ends the run with a non-zero exit and leaves the input in the scratch
# folder's crashes/; make it a regression test by copying it into tests/fuzz/regressions/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"

start=$(date +%s)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
built=$(date +%s)
echo "fuzz: configured and built in $((built - start)) s"

work="${AFSMC_FUZZ_DIR:-}"
[ -n "$work" ] || work=$(mktemp -d "${TMPDIR:-/tmp}/afsmc-fuzz.XXXXXX")
mkdir -p "$work/corpus" "$work/crashes"
cp -n tests/fuzz/corpus/* "$work/corpus/"
echo "fuzz: ${seconds} s from $work/corpus; findings go to $work/crashes/"

status=0
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  build-fuzz/bin/scenario_fuzzer -max_total_time="$seconds" -max_len=16384 -timeout=10 \
  -rss_limit_mb=2048 -dict=tests/fuzz/scenario.dict -artifact_prefix="$work/crashes/" \
  -print_final_stats=1 "$work/corpus" || status=$?

if [ "$status" -ne 0 ]; then
  echo "fuzz: FINDING (exit $status); the input is in $work/crashes/:" >&2
  ls -l "$work/crashes" >&2
  echo "fuzz: replay it with build-fuzz/bin/scenario_fuzzer FILE, keep it as a test with" >&2
  echo "      cp FILE tests/fuzz/regressions/SHORT-NAME (docs/fuzzing.md)" >&2
  exit 1
fi
echo "fuzz: no finding in ${seconds} s; the corpus grew to $(ls "$work/corpus" | wc -l) inputs"
# A scratch folder of its own goes; one given (AFSMC_FUZZ_DIR) keeps its grown corpus.
[ -n "${AFSMC_FUZZ_DIR:-}" ] || rm -rf "$work"

#!/usr/bin/env bash
# run.sh BUILD_DIR WORK_DIR: installs afsmc from BUILD_DIR into WORK_DIR/prefix, then
# configures, builds and runs tests/install_consumer against that prefix: the core alone, and a
# user's law (examples/02_custom_law.cpp) through the installed io and cli libraries.
set -euo pipefail
build="$1"; work="$2"; here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$here" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/consumer"
test -f "$work/prefix/include/afsmc/control/afsmc_channel.hpp"
"$work/consumer/custom_law"
schema=$("$work/consumer/custom_law" schema)
grep -q "\[depth\.super_twisting\]" <<<"$schema"
echo "ok: installed afsmc::core and afsmc::cli consumed by find_package"

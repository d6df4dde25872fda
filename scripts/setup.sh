#!/usr/bin/env bash
# One command that sets everything up on a fresh Debian 12 machine:
# installs the Debian packages of scripts/debian-packages.txt, configures and builds (Release).
#   bash scripts/setup.sh            # packages + Release build in build/
#   AFSMC_SKIP_APT=1 bash scripts/setup.sh   # build only
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${AFSMC_SKIP_APT:-0}" != 1 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  mapfile -t packages < <(grep -v '^\s*#' scripts/debian-packages.txt | grep -v '^\s*$')
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi

preset="${AFSMC_PRESET:-release}"
cmake --preset "$preset"
cmake --build --preset "$preset"

# `import afsmc` for /usr/bin/python3: a .pth in the user's site-packages naming the built package
# (build/python; the Release build only — the sanitizer build has no Python package).
if [ -d build/python/afsmc ] && [ "$preset" = release ]; then
  site=$(/usr/bin/python3 -m site --user-site)
  mkdir -p "$site"
  echo "$PWD/build/python" > "$site/afsmc.pth"
  echo "setup: /usr/bin/python3 imports afsmc from $PWD/build/python ($site/afsmc.pth)"
fi

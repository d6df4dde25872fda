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

# `import afsmc`: the project's virtual environment .venv/ (Debian's /usr/bin/python3, its numpy
# and matplotlib visible) names the built package, build/python, in its own site-packages — this
# clone's build, for the interpreter it was built for, and nothing written outside the clone.
# (The Release build only: the sanitizer build has no Python package.)
if [ -d build/python/afsmc ] && [ "$preset" = release ]; then
  [ -x .venv/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv
  venv_site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
  echo "$PWD/build/python" > "$venv_site/afsmc.pth"
  echo "setup: .venv/bin/python imports afsmc from $PWD/build/python"
  # Earlier versions wrote build/python of a clone into the user's site-packages, where the last
  # clone set up won for every interpreter: that file (and only that one) goes.
  user_pth="$(/usr/bin/python3 -m site --user-site)/afsmc.pth"
  if [ -f "$user_pth" ] && grep -qx '/.*/build/python' "$user_pth" && [ "$(wc -l < "$user_pth")" -eq 1 ]; then
    rm -f "$user_pth"
    echo "setup: removed $user_pth (written by an earlier setup)"
  fi
fi

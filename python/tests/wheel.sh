#!/usr/bin/env bash
# The wheel builds offline from python/ (pyproject.toml, setup.py; Debian's setuptools and
# wheel, no index), installs into a fresh virtual environment, and that environment's python
# imports afsmc and flies a scenario from outside the source tree; the build writes nothing
# into python/.
#   wheel.sh SOURCE_DIR BUILD_DIR SCRATCH
set -euo pipefail
source_dir=$1 build_dir=$2 scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"
before=$(git -C "$source_dir" status --porcelain --untracked-files=all -- python 2>/dev/null || true)
AFSMC_BUILD_DIR="$build_dir" /usr/bin/python3 -m pip wheel --quiet --no-build-isolation --no-deps \
  --no-index -w "$scratch/dist" "$source_dir/python"
wheel=$(ls "$scratch"/dist/afsmc-*.whl)
case "$wheel" in
  *-cp3*-linux_*.whl) ;;
  *) echo "FAIL: $wheel is not a wheel for one CPython and platform" >&2; exit 1 ;;
esac
after=$(git -C "$source_dir" status --porcelain --untracked-files=all -- python 2>/dev/null || true)
if [ "$before" != "$after" ]; then
  echo "FAIL: building the wheel changed python/:" >&2
  diff <(echo "$before") <(echo "$after") >&2 || true
  exit 1
fi
/usr/bin/python3 -m venv --system-site-packages --without-pip "$scratch/venv"
"$scratch/venv/bin/python" -m pip install --quiet --no-deps --no-index "$wheel"
cd "$scratch"
"$scratch/venv/bin/python" - "$source_dir" <<'PY'
import pathlib, sys
import afsmc
root = pathlib.Path(sys.argv[1])
where = pathlib.Path(afsmc.__file__).resolve()
assert where.is_relative_to(pathlib.Path(sys.prefix).resolve()), where  # the installed copy
r = afsmc.run(afsmc.load_scenario(root / "scenarios" / "paper-nominal.toml",
                                  overrides={"simulation.duration_s": 20}))
assert r.status == "finished", r.status
print(f"wheel: afsmc {afsmc.__version__} from {where.parent}, z(20 s) = {r.trajectory['z'][-1]:.4f} m")
PY

"""The wheel's build: the extension afsmc/_afsmc compiled by the project's CMake for the
interpreter that runs this build, then packaged with the Python files (pyproject.toml).

AFSMC_BUILD_DIR names a CMake build folder to reuse (default: the repository's build/ when it
was configured for this interpreter, else build-python-X.Y/, configured here). Only the target
afsmc_python is built. The version is the CMake project's.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = pathlib.Path(__file__).resolve().parent.parent


def project_version() -> str:
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(afsmc VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError(f"{ROOT / 'CMakeLists.txt'}: no 'project(afsmc VERSION ...)'")
    return match.group(1)


def built_for(build: pathlib.Path) -> str | None:
    """The interpreter build/'s extension is compiled for (its _build.py, python/CMakeLists.txt)."""
    record = build / "python" / "afsmc" / "_build.py"
    if not record.exists():
        return None
    match = re.search(r'^PYTHON_EXECUTABLE = "(.*)"$', record.read_text(encoding="utf-8"), re.M)
    return match.group(1) if match else None


def build_folder() -> pathlib.Path:
    given = os.environ.get("AFSMC_BUILD_DIR")
    if given:
        return pathlib.Path(given).resolve()
    default = ROOT / "build"
    python = built_for(default)
    if python and os.path.realpath(python) == os.path.realpath(sys.executable):
        return default
    return ROOT / f"build-python-{sys.version_info.major}.{sys.version_info.minor}"


class BuildWithCMake(build_py):
    """build_py that first builds the extension and then puts it beside the Python files."""

    def run(self) -> None:
        build = build_folder()
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", "-DAFSMC_BUILD_TESTS=OFF",
                            "-DAFSMC_BUILD_TIMINGS=OFF", "-DAFSMC_BUILD_EXAMPLES=OFF",
                            f"-DPython_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "afsmc_python"], check=True)
        super().run()
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        extension = build / "python" / "afsmc" / f"_afsmc{suffix}"
        if not extension.exists():
            raise RuntimeError(f"{extension}: not built (the build folder {build} was configured "
                               "for another Python; set AFSMC_BUILD_DIR or remove it)")
        target = pathlib.Path(self.build_lib) / "afsmc"
        target.mkdir(parents=True, exist_ok=True)
        shutil.copy2(extension, target / extension.name)
        shutil.copy2(build / "python" / "afsmc" / "_build.py", target / "_build.py")


class BinaryDistribution(Distribution):
    """A wheel for one interpreter and platform (it carries a compiled extension)."""

    def has_ext_modules(self) -> bool:
        return True


# setuptools' own scratch (build/lib, afsmc.egg-info) under the CMake build folder, not in python/.
scratch = build_folder() / "python-wheel"
scratch.mkdir(parents=True, exist_ok=True)
setup(version=project_version(), cmdclass={"build_py": BuildWithCMake},
      distclass=BinaryDistribution,
      options={"egg_info": {"egg_base": str(scratch)}, "build": {"build_base": str(scratch)}})

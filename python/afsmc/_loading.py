"""Loading the extension, or one line saying what is missing and how to get it.

The extension is compiled for one interpreter (python/CMakeLists.txt records which, in
_build.py) and needs numpy; another Python, or one without numpy, would otherwise fail deep in
pybind11 ("initialization failed" after a numpy traceback) without a hint.
"""

from __future__ import annotations

import importlib
import sys
from types import ModuleType

_HOW = "use the project's environment, .venv/bin/python (made by scripts/setup.sh)"


def _built_for() -> tuple[str, str]:
    try:
        from . import _build
    except ImportError:  # a source tree without a build
        return "", ""
    return _build.PYTHON_VERSION, _build.PYTHON_EXECUTABLE


def explain(missing: str, this_version: str, this_executable: str,
            built_version: str, built_executable: str) -> str:
    """The message for a failed import: `missing` is "numpy" or "extension"."""
    if missing == "numpy":
        return (f"afsmc needs numpy, which {this_executable} (Python {this_version}) does not "
                f"have: {_HOW}, or install Debian's python3-numpy for /usr/bin/python3")
    if built_version and built_version != this_version:
        return (f"afsmc's extension was built for Python {built_version} ({built_executable}), "
                f"not for this Python {this_version} ({this_executable}): {_HOW}, or build it "
                f"for this one (cmake -DPython_EXECUTABLE={this_executable})")
    return ("afsmc's extension (afsmc/_afsmc) is not built: run scripts/setup.sh, then use "
            ".venv/bin/python")


def load_extension() -> ModuleType:
    """The compiled module afsmc._afsmc; ImportError with one line if it cannot load."""
    version = f"{sys.version_info.major}.{sys.version_info.minor}"
    built_version, built_executable = _built_for()
    try:
        importlib.import_module("numpy")
    except ImportError:
        raise ImportError(explain("numpy", version, sys.executable, built_version,
                                  built_executable)) from None
    try:
        return importlib.import_module("._afsmc", __package__)
    except ImportError as e:
        if e.name not in (f"{__package__}._afsmc", "_afsmc", None):
            raise
        raise ImportError(explain("extension", version, sys.executable, built_version,
                                  built_executable)) from None

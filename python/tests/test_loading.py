"""Importing afsmc where it cannot work says so in one line: a Python without numpy, or one the
extension was not built for (python/afsmc/_loading.py)."""

import subprocess
import sys

from afsmc import _loading


def test_a_python_without_numpy_is_told_in_one_line():
    # -S: no site-packages, so neither numpy nor anything else installed: the stdlib alone.
    done = subprocess.run([sys.executable, "-S", "-c", "import afsmc"], capture_output=True,
                          text=True, check=False)
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: afsmc needs numpy"), done.stderr
    assert ".venv/bin/python" in last and "python3-numpy" in last
    assert "initialization failed" not in done.stderr


def test_another_python_version_is_named_with_the_one_built_for():
    message = _loading.explain("extension", "3.12", "/opt/python3.12", "3.11", "/usr/bin/python3")
    assert "\n" not in message
    assert "built for Python 3.11 (/usr/bin/python3)" in message
    assert "this Python 3.12 (/opt/python3.12)" in message
    assert "-DPython_EXECUTABLE=/opt/python3.12" in message


def test_a_missing_build_says_how_to_make_it():
    message = _loading.explain("extension", "3.11", "/usr/bin/python3", "3.11", "/usr/bin/python3")
    assert message.startswith("afsmc's extension (afsmc/_afsmc) is not built")
    assert "scripts/setup.sh" in message

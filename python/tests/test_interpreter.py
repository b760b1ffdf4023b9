"""The module is built for one interpreter; another gets a message naming both."""
import os
import shutil
import subprocess
import sys

import ppcbed
from ppcbed import _build_info


def test_a_different_python_version_is_named_with_the_build_one():
    problem = ppcbed._interpreter_problem("3.9.2", (3, 12, 1), "/opt/python3.12")
    assert "3.9.2" in problem and "3.12.1" in problem and "/opt/python3.12" in problem
    assert _build_info.PYTHON in problem and "PPCBED_PYTHON" in problem


def test_an_interpreter_without_numpy_is_told_where_numpy_is():
    problem = ppcbed._interpreter_problem("3.11.2", (3, 11, 7), "/root/.pyenv/python3",
                                          numpy_error=ImportError("No module named 'numpy'"))
    assert "NumPy" in problem and "3.11.7" in problem and "3.11.2" in problem and _build_info.PYTHON in problem


def test_this_build_is_for_this_interpreter():
    assert ppcbed._interpreter_problem(_build_info.PYTHON_VERSION, sys.version_info, sys.executable) is None


def test_another_interpreter_on_the_path_fails_to_import_with_both_versions():
    others = [p for p in {shutil.which("python3"), shutil.which("python")} if p and os.path.realpath(p) !=
              os.path.realpath(sys.executable)]
    runnable = [p for p in others if subprocess.run([p, "-c", "import numpy"], capture_output=True).returncode != 0]
    if not runnable:
        import pytest
        pytest.skip("no other interpreter without NumPy on PATH (%s)" % (others or "none"))
    done = subprocess.run([runnable[0], "-c", "import ppcbed"], capture_output=True, text=True)
    assert done.returncode != 0
    assert _build_info.PYTHON_VERSION in done.stderr and "Python 3" in done.stderr

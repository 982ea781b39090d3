"""The package in an interpreter it was not built for: the ImportError names the Python the
extension needs and the two ways out, where the bare extension said "No module named 'numpy'"."""
import os
import subprocess
import sys

import pytest

import cdpr


def test_the_build_interpreter_passes_the_check():
    # ctest runs this suite with the interpreter CMake built the extension for.
    assert os.path.samefile(cdpr.BUILT_FOR, sys.executable)
    assert cdpr.interpreter_mismatch(sys.version_info, sys.executable, True) is None


def test_another_python_version_is_told_which_one_to_use():
    other = (cdpr.BUILT_VERSION[0], cdpr.BUILT_VERSION[1] + 1, 4, "final", 0)
    why = cdpr.interpreter_mismatch(other, "/opt/other/bin/python3", True)
    assert why.startswith("cdpr was built for %s (Python %d.%d with NumPy" % ((cdpr.BUILT_FOR,) + cdpr.BUILT_VERSION))
    assert "this is /opt/other/bin/python3 (Python %d.%d.4)" % other[:2] in why
    assert "run it with %s" % cdpr.BUILT_FOR in why and "-DPython3_EXECUTABLE=/opt/other/bin/python3" in why


def test_a_venv_without_numpy_gets_the_build_interpreter_named(tmp_path):
    venv = tmp_path / "venv"
    made = subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], capture_output=True, text=True)
    if made.returncode != 0:
        pytest.skip("no venv module: " + made.stderr.strip())
    python = str(venv / "bin" / "python")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(cdpr.__file__)))
    if subprocess.run([python, "-c", "import numpy"], env=env, capture_output=True).returncode == 0:
        pytest.skip("NumPy is importable in a bare venv here (on PYTHONPATH)")
    run = subprocess.run([python, "-c", "import cdpr"], env=env, capture_output=True, text=True)
    assert run.returncode != 0
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: cdpr was built for " + cdpr.BUILT_FOR), run.stderr
    assert "this is %s (Python " % python in last and "without NumPy" in last
    assert "No module named" not in run.stderr


def test_the_package_is_one_folder_with_public_names():
    # Installing build/python/cdpr/ as it is gives a working package.
    assert os.path.dirname(cdpr._cdpr.__file__) == os.path.dirname(cdpr.__file__)
    assert cdpr.Robot.__module__ == "cdpr" and cdpr.Robot is cdpr._cdpr.Robot
    assert cdpr.__doc__ == cdpr._cdpr.__doc__

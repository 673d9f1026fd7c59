"""The Python module's tests (docs/python.md), run by ctest (tests/CMakeLists.txt: python_module) with
PYTHONPATH at the build tree's package, CHARCOAL_CLI the command line built beside it, CHARCOAL_TEST_DATA
tests/data and CHARCOAL_VALIDATE=1: the session's Renderer runs under the validation layers, and any
message they report fails the call."""

import os
import subprocess
from pathlib import Path

import pytest

pytest_plugins = ["charcoal.pytest_plugin"]

DATA = Path(os.environ.get("CHARCOAL_TEST_DATA", Path(__file__).resolve().parents[1] / "data"))
BLENDER_FIXTURE = DATA / "blender" / "cycles_multilayer.exr"
SPHERE = DATA / "meshes" / "sphere_binary.ply"


@pytest.fixture(scope="session")
def cli():
    """Runs the `charcoal` command line built beside the module; fails the test on another exit code."""
    path = os.environ.get("CHARCOAL_CLI")
    if not path:
        pytest.skip("CHARCOAL_CLI is not set (ctest sets it)")

    def run(*args, expect=0):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == expect, f"charcoal {' '.join(map(str, args))}: {done.returncode}\n{done.stderr}"
        return done.stdout

    return run

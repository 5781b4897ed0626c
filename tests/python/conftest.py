"""Fixtures of the Python module's tests: the source tree, the `starling` executable built next
to the module (for parity with the CLI), and the shared data (the paper's DEM) when present."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def running_in_ci():
    return os.environ.get("CI") == "true"


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def executable():
    path = os.environ.get("STARLING_EXECUTABLE_UNDER_TEST")
    if not path or not os.path.exists(path):
        pytest.fail("STARLING_EXECUTABLE_UNDER_TEST must name the built `starling` (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def cli(executable):
    """Runs `starling ARGS...` and returns the CompletedProcess (text)."""

    def run(*args, check=True):
        done = subprocess.run([executable, *map(str, args)], capture_output=True, text=True,
                              cwd=ROOT)
        if check and done.returncode not in (0, 3):
            raise AssertionError(f"starling {' '.join(map(str, args))}: exit {done.returncode}\n"
                                 f"{done.stderr}")
        return done

    return run


@pytest.fixture(scope="session")
def christmas_dem():
    shared = pathlib.Path(os.environ.get("STARLING_SHARED_DIR") or ROOT.parent / "shared")
    dem = shared / "data" / "ChrismasTerrain.tif"
    if not dem.exists():
        if running_in_ci():
            pytest.fail(f"shared data missing under CI=true: {dem}")
        pytest.skip(f"shared data not found: {dem} (set STARLING_SHARED_DIR)")
    return dem

"""Shared by the tests of the tptd module: the CLI to compare with."""
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    """Runs the tptd CLI (TPTD_CLI, set by ctest; else build/tptd) and returns the process."""
    path = os.environ.get("TPTD_CLI", str(REPO / "build" / "tptd"))
    assert os.access(path, os.X_OK), f"no tptd CLI at {path} (set TPTD_CLI)"

    def run(*args, check=True):
        p = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check:
            assert p.returncode == 0, p.stderr
        return p

    return run

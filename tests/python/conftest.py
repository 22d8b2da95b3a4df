"""Shared fixtures of the Python tests: the repository, the shared data and the veer tool whose answers the
bindings are compared with (ctest sets VEER_SHARED_DATA and VEER_CLI; see python/CMakeLists.txt)."""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def shared_data():
    # As the C++ tests: VEER_SHARED_DATA, else the build's VEER_SHARED_DATA_DIR, else ../shared/data.
    path = pathlib.Path(os.environ.get("VEER_SHARED_DATA") or os.environ.get("VEER_SHARED_DATA_DIR")
                        or REPO.parent / "shared" / "data")
    if not path.is_dir():
        if os.environ.get("VEER_REQUIRE_DATA"):
            pytest.fail(f"the shared test data is missing: {path}")
        pytest.skip(f"the shared test data is missing: {path}")
    return path


@pytest.fixture(scope="session")
def cli():
    """Runs the veer tool and returns its stdout, parsed as JSON when `as_json`."""
    tool = os.environ.get("VEER_CLI")
    if not tool or not pathlib.Path(tool).is_file():
        pytest.skip("VEER_CLI is not set to the veer tool (ctest sets it)")

    def run(*args, as_json=True):
        done = subprocess.run([tool, *map(str, args)], capture_output=True, text=True, cwd=REPO)
        assert done.returncode == 0, f"veer {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}"
        return json.loads(done.stdout) if as_json else done.stdout

    return run

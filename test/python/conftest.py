"""Shared fixtures: the test data and, where built, the CLI as a reference."""

import json
import os
import pathlib
import subprocess

import pytest

DATA = pathlib.Path(os.environ.get("FUZZYMORPH_TEST_DATA_DIR", pathlib.Path(__file__).parents[1] / "data"))


def wkt(name):
    return (DATA / f"{name}.wkt").read_text()


@pytest.fixture(scope="session")
def cli():
    """Runs the fuzzymorph command and parses its JSON output."""
    path = os.environ.get("FUZZYMORPH_CLI")
    if not path:
        pytest.skip("FUZZYMORPH_CLI not set (the CLI is not built: FUZZYMORPH_BUILD_CLI=OFF)")
    assert os.access(path, os.X_OK), f"FUZZYMORPH_CLI={path} is not an executable"

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=True)
        return json.loads(done.stdout)

    return run


"""Shared fixtures: the built auvtune binary (AUVTUNE_BINARY, set by ctest) and the source tree."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AUVTUNE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def cli():
    binary = os.environ.get("AUVTUNE_BINARY")
    if not binary:
        pytest.skip("AUVTUNE_BINARY is not set (ctest sets it)")

    def run(*args, check=True):
        p = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"auvtune {' '.join(map(str, args))}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
        return p

    def run_json(*args):
        return json.loads(run(*args).stdout)

    run.json = run_json
    return run

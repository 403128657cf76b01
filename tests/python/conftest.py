# Fixtures of the Python package's tests. CTest runs them with PYTHONPATH at the
# built package, MOTIONGEN_CLI at the built executable and MOTIONGEN_DATA_DIR at
# the shared data (tests that need it are skipped without it).
import json
import os
import pathlib
import subprocess

import pytest

import motiongen

SOURCE = pathlib.Path(os.environ.get("MOTIONGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FIXTURES = SOURCE / "tests" / "fixtures"
DATA = pathlib.Path(os.environ.get("MOTIONGEN_DATA_DIR", SOURCE.parent / "shared" / "mocap"))


def cli(*args, check=True):
    """Runs the motiongen executable; returns its stdout."""
    exe = os.environ.get("MOTIONGEN_CLI")
    if not exe:
        pytest.skip("MOTIONGEN_CLI is not set")
    r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"motiongen {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r.stdout


def cli_json(*args):
    return [json.loads(line) for line in cli(*args).splitlines() if line.strip()]


@pytest.fixture
def data():
    if not (DATA / "MANIFEST.tsv").is_file():
        pytest.skip(f"needs the shared mocap data (no MANIFEST.tsv in {DATA})")
    return DATA


@pytest.fixture
def walk(data):
    return motiongen.load(str(data / "cmu" / "35" / "35_01.amc"))

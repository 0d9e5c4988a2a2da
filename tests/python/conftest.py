"""Shared fixtures of the Python tests: the source tree, the evoball executable, configs."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("EVOBALL_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def evoball_bin():
    path = os.environ.get("EVOBALL_BIN")
    if not path:
        pytest.skip("EVOBALL_BIN is not set (ctest sets it)")
    return path


def run_cli(evoball_bin, *args):
    """Runs the evoball executable from the source tree; returns its stdout."""
    done = subprocess.run([evoball_bin, *args], cwd=SOURCE, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def read_csv(path):
    """Rows (dicts) of an evoball CSV file (comment lines starting with '#' skipped)."""
    lines = [l for l in pathlib.Path(path).read_text().splitlines() if not l.startswith("#")]
    header = lines[0].split(",")
    return [dict(zip(header, l.split(","))) for l in lines[1:]]

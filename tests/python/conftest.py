"""Shared paths and scenarios for the Python tests (run by ctest's `python` test, which
puts build/<preset>/python first on PYTHONPATH and names the CLI in SPOTKICK_BIN)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "assets" / "scenarios"


def spotkick_bin():
    return os.environ.get("SPOTKICK_BIN", str(ROOT / "build" / "release" / "app" / "spotkick"))


def run_cli(*args):
    """The CLI's stdout for ARGS (it must succeed)."""
    done = subprocess.run([spotkick_bin(), *map(str, args)], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout


def cli_json(*args):
    return json.loads(run_cli(*args, "--json"))


@pytest.fixture
def scenario_file(tmp_path):
    """Writes a scenario (YAML text) into the test's folder; relative defaults resolve to
    the shipped assets as for any scenario."""

    def write(name, text):
        path = tmp_path / (name + ".yaml")
        path.write_text(text)
        return str(path)

    return write


ORACLE_EMPTY_GOAL = "keeper: {script: none}\nperception: {source: oracle}\n"

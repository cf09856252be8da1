"""What the tests of the Python module share: the shipped example, the command line to compare
with, and a comparison of JSON documents.

The module and the command line call the same analysis functions with the same inputs and the
command line writes every double with 17 significant digits (nlohmann::json's round-trip form),
so to_dict() must equal the parsed command-line JSON exactly: no tolerance is needed, and one
would hide a front end that computed something itself.
"""

import json
import math
import os
import pathlib
import subprocess

import pytest

import hawser

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = SOURCE_DIR / "examples" / "semi-400m"
CASE = EXAMPLE / "case.toml"
CASE_6DOF = EXAMPLE / "case-6dof.toml"
FEM_CASE = SOURCE_DIR / "examples" / "semi-400m-fem" / "case.toml"
MOORING = EXAMPLE / "mooring.mim"
TEST_DATA = SOURCE_DIR / "tests" / "data"


def degrees(value):
    """Radians as the command line converts its degrees (units::from_degrees: deg * (pi / 180))."""
    return value * (math.pi / 180.0)


def run_command_line(*args):
    """Runs the hawser executable (HAWSER_EXECUTABLE, set by ctest) with `args`; its standard
    output, after checking that it answered (exit 0, or 1 for an analysis that failed)."""
    executable = os.environ.get("HAWSER_EXECUTABLE")
    if not executable:
        pytest.fail("HAWSER_EXECUTABLE must name the hawser executable (ctest sets it)")
    done = subprocess.run([executable, *map(str, args)], capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def cli():
    """Runs the hawser executable and parses its JSON."""
    return lambda *args: json.loads(run_command_line(*args))


@pytest.fixture(scope="module")
def cli_text():
    """Runs the hawser executable and returns its standard output as text (CSV, reports)."""
    return run_command_line


@pytest.fixture(scope="module")
def case():
    return hawser.Case.load(CASE)


def assert_same_json(actual, expected, where="$"):
    """Equal JSON documents, naming the first place where they differ."""
    assert type(actual) is type(expected) or {type(actual), type(expected)} <= {int, float}, (
        f"{where}: {type(actual).__name__} != {type(expected).__name__}")
    if isinstance(expected, dict):
        assert actual.keys() == expected.keys(), f"{where}: keys {actual.keys() ^ expected.keys()}"
        for key in expected:
            assert_same_json(actual[key], expected[key], f"{where}.{key}")
    elif isinstance(expected, list):
        assert len(actual) == len(expected), f"{where}: length {len(actual)} != {len(expected)}"
        for i, (a, e) in enumerate(zip(actual, expected)):
            assert_same_json(a, e, f"{where}[{i}]")
    else:
        assert actual == expected, f"{where}: {actual!r} != {expected!r}"

"""hawser's errors as Python exceptions, located as the command line reports them."""

import os
import subprocess

import pytest

import hawser
from conftest import CASE, MOORING, TEST_DATA


def test_a_bad_file_is_an_input_error_with_its_location(tmp_path):
    bad = tmp_path / "case.toml"
    bad.write_text('mooring = "mooring.mim"\ndof = 4\n')
    with pytest.raises(hawser.InputError) as raised:
        hawser.Case.load(bad)
    e = raised.value
    assert e.file == str(bad)
    assert e.line == 2 and e.column is not None
    assert isinstance(e, ValueError)
    # str() is the command line's "file:line:column: error: message".
    assert str(e).startswith(f"{bad}:2:") and e.message in str(e)


def test_the_message_is_the_command_lines():
    broken = TEST_DATA / "cases" / "broken" / "case.toml"
    with pytest.raises(hawser.InputError) as raised:
        hawser.Case.load(broken)
    e = raised.value
    assert e.file.endswith("missing.mos") and e.line is None and e.column is None
    done = subprocess.run([os.environ["HAWSER_EXECUTABLE"], "equilibrium", str(broken)],
                          capture_output=True, text=True)
    assert done.returncode == 2 and done.stderr.strip() == str(e)


def test_a_bad_environment_line_names_its_column(case):
    line = "WA JO 10 14 / 3.3 / / 180 0 WI X 30"
    with pytest.raises(hawser.InputError) as raised:
        case.with_environment(line)
    e = raised.value
    assert e.file == "environment" and e.line == 1
    assert line[e.column - 1:].startswith("X"), (e.column, str(e))


def test_a_line_the_case_lacks_is_an_input_error(case):
    with pytest.raises(hawser.InputError) as raised:
        case.with_broken_lines([999])
    assert raised.value.field == "broken lines"


def test_a_bad_argument_names_its_parameter(case):
    with pytest.raises(hawser.InputError) as raised:
        hawser.stiffness(case, axes="body")
    assert raised.value.field == "axes" and raised.value.file is None
    with pytest.raises(hawser.InputError) as raised:
        hawser.transient(case, broken=[12], time_step=-1.0)
    assert raised.value.field == "TimeIntegrationOptions::time_step"
    with pytest.raises(hawser.InputError) as raised:
        hawser.Segment(-1.0, 700.0, 4e8)
    assert raised.value.field == "Segment.length"


def test_a_motion_without_vessel_is_an_input_error():
    with pytest.raises(hawser.InputError) as raised:
        hawser.motion(hawser.Case.load(MOORING))
    assert raised.value.file == str(MOORING)


def test_the_profile_of_a_table_line_is_not_applicable():
    case = hawser.Case.load(MOORING)
    table_lines = [l["number"] for l in case.lines if l["table"]]
    assert table_lines, "the example has a direct-table line"
    with pytest.raises(hawser.NotApplicable) as raised:
        hawser.line_data(case, line=table_lines[0], profile=True)
    assert "direct characteristic" in str(raised.value)


def test_a_case_whose_lines_do_not_solve_raises_convergence_error():
    case = hawser.Case.load(TEST_DATA / "cases" / "no-equilibrium" / "case.toml")
    try:
        r = hawser.equilibrium(case)
    except hawser.ConvergenceError as e:
        assert e.solver and e.iterations >= 0 and str(e)
    else:
        # The lines solve but the vessel finds no balance: a status, not an exception.
        assert not r.converged and r.message

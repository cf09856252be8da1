"""One line on its own: its dynamics and its characteristic against the command line's JSON."""

import numpy as np
import pytest

import hawser
from conftest import CASE, MOORING, assert_same_json


def test_a_harmonic_motion_is_the_command_lines(case, cli):
    r = hawser.line_dynamics(case, 1, harmonic=("inline", 2.0, 10.0))
    assert_same_json(r.to_dict(), cli("line-dynamics", CASE, "--json", "--line", 1,
                                      "--harmonic", "inline", "--amplitude", 2, "--period", 10))
    assert r.converged and r.method == "fem" and r.line == 1
    n = len(r.arc_length)
    assert n > 2 and r.positions.shape == (n, 3) and r.tension_amplitude.shape == (n,)
    # Anchor first: the nodes run up the line, the fairlead's amplitude at the end.
    assert np.all(np.diff(r.arc_length) > 0)
    assert r.tension_amplitude[-1] == r.fairlead_tension_amplitude
    assert r.omega.shape == (0,)


def test_transfer_functions_and_sam_are_the_command_lines(case, cli):
    r = hawser.line_dynamics(case, 1, transfer_function=(0.2, 1.6, 8))
    assert_same_json(r.to_dict(), cli("line-dynamics", CASE, "--json", "--line", 1,
                                      "--transfer-function", "0.2:1.6:8"))
    assert r.omega.shape == (8,) and r.fairlead.shape == r.anchor.shape == (3, 8)
    assert r.omega[0] == 0.2 and r.omega[-1] == 1.6
    sam = hawser.line_dynamics(case, 1, method="sam", harmonic=("vertical", 1.0, 8.0))
    assert_same_json(sam.to_dict(), cli("line-dynamics", CASE, "--json", "--line", 1, "--method",
                                        "sam", "--harmonic", "vertical", "--amplitude", 1,
                                        "--period", 8))
    assert sam.method == "sam"


def test_line_dynamics_refuses_what_it_cannot_answer(case):
    with pytest.raises(hawser.InputError) as e:
        hawser.line_dynamics(case, 99, harmonic=("inline", 1.0, 10.0))
    assert e.value.field == "line"
    with pytest.raises(hawser.InputError):
        hawser.line_dynamics(case, 1)
    with pytest.raises(hawser.InputError):
        hawser.line_dynamics(case, 1, harmonic=("sideways", 1.0, 10.0))
    with pytest.raises(hawser.InputError):
        hawser.line_dynamics(case, 1, harmonic=("inline", -1.0, 10.0))
    with pytest.raises(hawser.InputError):
        hawser.line_dynamics(case, 1, transfer_function=(0.2, 1.6, 1))


@pytest.mark.parametrize("line", [4, 8, 10])
def test_characteristics_are_the_command_lines(case, cli, line):
    expected = cli("characteristics", MOORING, "--json", "--line", line)
    assert_same_json(hawser.characteristics(MOORING, line=line).to_dict(), expected)
    r = hawser.characteristics(case, line=line)
    assert_same_json(r.to_dict(), expected)
    assert r.line == line and r.given == (line == 8)  # line 8 is a direct table
    rows = r.levels[0]["rows"]
    assert rows.shape[1] == len(r.columns) == 7
    # Computed evenly in fairlead tension, or given so: increasing either way.
    assert np.all(np.diff(rows[:, r.columns.index("tension")]) > 0)


def test_characteristics_of_a_line_the_case_lacks(case):
    with pytest.raises(hawser.InputError):
        hawser.characteristics(case, line=99)

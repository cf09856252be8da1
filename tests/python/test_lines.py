"""Single lines: the lines of a case against `hawser line --json`, and solve_line against them
and against the physics of a catenary."""

import math

import numpy as np
import pytest

import hawser
from conftest import MOORING, assert_same_json

# A chain of the OC3-Hywind definition (NREL/TP-500-47535, tests/validation/oc3_hywind): 902.2 m
# at 698.094 N/m, EA 384.243 MN, fairlead 70 m and anchor 320 m deep, 848.67 m apart.
OC3_LENGTH = 902.2  # [m]
OC3_WEIGHT = 698.094  # [N/m]
OC3_EA = 384.243e6  # [N]
OC3_FAIRLEAD_DEPTH = 70.0  # [m]
OC3_ANCHOR_DEPTH = 320.0  # [m]
OC3_DISTANCE = 853.87 - 5.2  # anchor radius minus fairlead radius [m]


def oc3_line(**options):
    return hawser.solve_line(
        [hawser.Segment(OC3_LENGTH, OC3_WEIGHT, OC3_EA)],
        fairlead_depth=OC3_FAIRLEAD_DEPTH,
        anchor_depth=OC3_ANCHOR_DEPTH,
        horizontal_distance=OC3_DISTANCE,
        **options)


def test_lines_of_a_case_are_the_command_lines(cli):
    case = hawser.Case.load(MOORING)
    lines = hawser.line_data(case)
    expected = cli("line", MOORING, "--json")["lines"]
    assert_same_json([l.to_dict() for l in lines], expected)
    assert [l.number for l in lines] == case.line_numbers


def test_a_line_at_a_given_tension_is_the_command_lines(cli):
    case = hawser.Case.load(MOORING)
    first = case.line_numbers[0]
    (line,) = hawser.line_data(case, line=first, tension=1500e3)
    expected = cli("line", MOORING, "--json", "--line", first, "--tension", 1500)["lines"]
    assert_same_json([line.to_dict()], expected)
    assert line.fairlead_tension == pytest.approx(1500e3, rel=1e-9)


def test_oc3_line_matches_the_published_fairlead_tension():
    line = oc3_line(profile=True)
    assert line.converged, line.message
    # Published: about 911 kN at the fairlead (the validation test's 1 % band).
    assert line.fairlead_tension == pytest.approx(911e3, rel=0.01)
    assert line.regime == "touchdown"
    assert line.stiffness.shape == (2, 2)
    # The tension components close on the fairlead tension to round-off.
    assert math.hypot(line.fairlead_horizontal, line.fairlead_vertical) == pytest.approx(
        line.fairlead_tension, rel=1e-12)
    profile = line.profile
    # The profile is integrated from the fairlead: it reaches the anchor within the solver's
    # closure tolerance, 1e-10 of the line length (0.09 um).
    closure = 1e-10 * OC3_LENGTH
    assert profile["x"][0] == pytest.approx(0.0, abs=closure)
    assert profile["depth"][0] == pytest.approx(OC3_ANCHOR_DEPTH, abs=closure)
    assert profile["x"][-1] == pytest.approx(OC3_DISTANCE, abs=1e-6)
    assert profile["depth"][-1] == pytest.approx(OC3_FAIRLEAD_DEPTH, abs=1e-6)


def test_the_stiffness_is_the_derivative_of_the_tension():
    # dH/dx by a central difference of 1 cm: the catenary's H(x) is smooth there, so the
    # truncation error (h^2 H''' / 6) is far below 1e-4 of dH/dx.
    h = 0.01
    lines = [
        hawser.solve_line([hawser.Segment(OC3_LENGTH, OC3_WEIGHT, OC3_EA)],
                          fairlead_depth=OC3_FAIRLEAD_DEPTH,
                          anchor_depth=OC3_ANCHOR_DEPTH,
                          horizontal_distance=OC3_DISTANCE + s) for s in (-h, h)
    ]
    numerical = (lines[1].fairlead_horizontal - lines[0].fairlead_horizontal) / (2 * h)
    assert oc3_line().stiffness[0, 0] == pytest.approx(numerical, rel=1e-4)


def test_a_line_solved_at_its_own_tension_comes_back_to_its_distance():
    line = oc3_line()
    back = hawser.solve_line([hawser.Segment(OC3_LENGTH, OC3_WEIGHT, OC3_EA)],
                             fairlead_depth=OC3_FAIRLEAD_DEPTH,
                             anchor_depth=OC3_ANCHOR_DEPTH,
                             fairlead_tension=line.fairlead_tension)
    assert back.method == "tension_given"
    # The closure tolerance is 1e-10 of the line length: 0.1 um here; 1 mm leaves the tension
    # solve's own bracketing tolerance room.
    assert back.horizontal_distance == pytest.approx(OC3_DISTANCE, abs=1e-3)


def test_friction_and_a_clump_weight_change_the_line():
    plain = oc3_line()
    rough = oc3_line(friction=1.0)
    # Friction holds part of the horizontal tension on the seabed: less at the anchor.
    assert rough.anchor_horizontal < plain.anchor_horizontal
    half = OC3_LENGTH / 2
    clumped = hawser.solve_line(
        [hawser.Segment(half, OC3_WEIGHT, OC3_EA, point_load=50e3),
         hawser.Segment(half, OC3_WEIGHT, OC3_EA)],
        fairlead_depth=OC3_FAIRLEAD_DEPTH, anchor_depth=OC3_ANCHOR_DEPTH,
        horizontal_distance=OC3_DISTANCE)
    assert clumped.converged, clumped.message
    assert len(clumped.joint_tensions) == 1 and len(clumped.segment_max_tensions) == 2
    assert clumped.fairlead_tension != plain.fairlead_tension


def test_a_line_built_once_solves_as_solve_line():
    line = hawser.Line([hawser.Segment(OC3_LENGTH, OC3_WEIGHT, OC3_EA)],
                       fairlead_depth=OC3_FAIRLEAD_DEPTH, anchor_depth=OC3_ANCHOR_DEPTH)
    # The same solver on the same make-up and ends: the same numbers, bit for bit.
    assert line.solve(OC3_DISTANCE).to_dict() == oc3_line().to_dict()
    with_profile = line.solve_at(horizontal_distance=OC3_DISTANCE, profile=True)
    assert with_profile.profile["tension"][-1] == pytest.approx(with_profile.fairlead_tension,
                                                                rel=1e-12)
    with pytest.raises(hawser.InputError):
        line.solve_at(horizontal_distance=OC3_DISTANCE, fairlead_tension=1e6)

"""Equilibrium, stiffness, restoring and transient against the command line's JSON."""

import numpy as np

import hawser
from conftest import CASE, assert_same_json, degrees


def test_equilibrium_is_the_command_lines(case, cli):
    r = hawser.equilibrium(case)
    assert r.converged and r.status == "converged"
    assert_same_json(r.to_dict(), cli("equilibrium", CASE, "--json"))
    assert r.pose.shape == (6,) and r.offset.shape == (2,)
    assert np.hypot(*r.offset) == r.offset_distance
    assert r.line_tensions.shape == (len(case.line_numbers),)
    assert r.line_numbers == case.line_numbers


def test_equilibrium_with_lines_broken_is_the_command_lines(case, cli):
    r = hawser.equilibrium(case.with_broken_lines([12]))
    assert_same_json(r.to_dict(), cli("equilibrium", CASE, "--json", "--broken", "12"))
    assert r.line_tensions[r.line_numbers.index(12)] == 0.0


def test_stiffness_in_both_axes_is_the_command_lines(case, cli):
    for axes in ("vessel", "global"):
        r = hawser.stiffness(case, axes=axes)
        assert r.axes == axes
        assert_same_json(r.to_dict(), cli("stiffness", CASE, "--json", "--axes", axes))
        assert r.order == ["surge", "sway", "yaw"]
        assert r.matrix.shape == (3, 3) and r.full.shape == (6, 6)
        assert r.matrix.tolist() == r.to_dict()["stiffness"]


def test_restoring_is_the_command_lines(case, cli):
    offsets = np.arange(0.0, 41.0, 5.0)
    r = hawser.restoring(case, degrees(180.0), offsets)
    assert_same_json(
        r.to_dict(), cli("restoring", CASE, "--json", "--direction", 180, "--offsets", "0:40:5"))
    assert r.offsets.tolist() == offsets.tolist()
    assert r.force.shape == (len(offsets), 6)
    assert r.tensions.shape == (len(offsets), len(r.line_numbers))
    assert all(r.ok) and r.failed_points == 0
    # Moved south, the lines pull the vessel back north: the surge force grows with the offset.
    assert np.all(np.diff(r.force[:, 0]) > 0)


def test_yaw_restoring_is_the_command_lines(case, cli):
    rotations = [degrees(d) for d in range(-10, 11, 2)]
    r = hawser.restoring(case, offsets=rotations, yaw=True)
    assert r.yaw
    assert_same_json(r.to_dict(), cli("restoring", CASE, "--json", "--yaw=-10:10:2"))


def test_transient_is_the_command_lines(case, cli):
    r = hawser.transient(case, broken=[12])
    assert r.converged, r.message
    assert_same_json(r.to_dict(), cli("transient", CASE, "--json", "--break", "12"))
    steps = len(r.time)
    assert r.pose.shape == (steps, 6) and r.point.shape == (steps, 3)
    assert r.tensions.shape == (len(r.line_numbers), steps)
    assert not r.tensions[r.line_numbers.index(12)].any()
    tension, time, line = r.max_tension
    assert tension == r.tensions.max() and line in r.line_numbers and 0 <= time <= r.time[-1]

"""The tension optimisation and the moves of the vessel against the command line's JSON."""

import numpy as np
import pytest

import hawser
from conftest import CASE, CASE_6DOF, assert_same_json, degrees


def test_minimax_is_the_command_lines(case, cli):
    r = hawser.optimise(case, offset=(10.0, 0.0))
    assert_same_json(r.to_dict(), cli("optimise", CASE, "--json", "--offset", "10,0"))
    assert r.converged and r.method == "minimax"
    lines = len(case.line_numbers)
    assert r.line_numbers == case.line_numbers
    assert r.initial.shape == r.optimum.shape == r.winch_change.shape == (lines,)
    assert r.offset.tolist() == [10.0, 0.0] and r.pose.shape == (6,)
    # The optimum is the LP's answer: the largest tension with it is no larger than before
    # (1e-6 relative: the LP's tolerance on its scaled problem, as tests/cli/optimise_command.sh).
    assert r.largest_after <= r.largest_before * (1 + 1e-6)
    assert r.equilibrium_pose is not None and r.thrusters == []


def test_least_squares_with_limits_is_the_command_lines(case, cli):
    r = hawser.optimise(case, method="least-squares", fixed=[1, 7], max_tension=3000e3,
                        weight=2.0, at_file_position=True)
    assert_same_json(r.to_dict(), cli("optimise", CASE, "--json", "--method", "least-squares",
                                      "--fixed", "1,7", "--max-tension", 3000, "--weight", 2,
                                      "--at-file-position"))
    free = dict(zip(r.line_numbers, r.free))
    assert not free[1] and not free[7]
    assert all(d["capacity"] > 0 for d in r.thrusters)
    no_thrusters = hawser.optimise(case, method="least-squares", thrusters=False)
    assert no_thrusters.thrusters == []
    assert_same_json(no_thrusters.to_dict(),
                     cli("optimise", CASE, "--json", "--method", "least-squares",
                         "--no-thrusters"))


def test_optimise_refuses_what_it_cannot_answer(case):
    with pytest.raises(hawser.InputError) as e:
        hawser.optimise(case, method="simplex")
    assert e.value.field == "method"
    with pytest.raises(hawser.InputError) as e:
        hawser.optimise(case, min_tension=400e3, max_tension=100e3)
    assert e.value.field == "min_tension"
    with pytest.raises(hawser.InputError):
        hawser.optimise(case, fixed=[99])
    # The optimisation is planar (manual 3.7.8): the command line writes no JSON for 6 DOF.
    with pytest.raises(hawser.NotApplicable):
        hawser.optimise(hawser.Case.load(CASE_6DOF))


def test_a_winch_move_is_the_command_lines(case, cli):
    r = hawser.move(case, by=(10.0, 0.0, 0.0), how="winches", from_equilibrium=True,
                    equilibrium=True)
    assert_same_json(r.to_dict(), cli("move", CASE, "--json", "--from-equilibrium", "--by",
                                      "10,0,0", "--winches", "--equilibrium"))
    assert r.mode == "winches running" and r.converged
    # The move itself is exact: 10 m north of the start, heading kept (round-off only).
    assert r.pose_after[0] - r.pose_before[0] == pytest.approx(10.0, abs=1e-9)
    assert r.tension_after.shape == (len(case.line_numbers),)
    assert r.equilibrium_pose.shape == (6,)
    moved = r.moved_case()
    assert moved.line_numbers == case.line_numbers


def test_locked_and_reset_moves_are_the_command_lines(case, cli):
    locked = hawser.move(case, by=(5.0, 0.0, 0.0))
    assert_same_json(locked.to_dict(), cli("move", CASE, "--json", "--by", "5,0,0", "--locked"))
    assert locked.mode == "winches locked" and np.all(locked.winch_change == 0.0)
    reset = hawser.move(case, to=(30.0, -20.0, degrees(5.0)), how="reset")
    assert_same_json(reset.to_dict(), cli("move", CASE, "--json", "--to", "30,-20,5", "--reset"))
    assert reset.pose_after[5] == degrees(5.0)


def test_move_refuses_what_it_cannot_answer(case):
    with pytest.raises(hawser.InputError):
        hawser.move(case)
    with pytest.raises(hawser.InputError) as e:
        hawser.move(case, by=(1.0, 2.0))
    assert e.value.field == "by"
    with pytest.raises(hawser.InputError) as e:
        hawser.move(case, by=(1.0, 0, 0, 0, 0, 0), how="winches")
    assert e.value.field == "by"

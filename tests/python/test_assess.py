"""The design assessment and the worst environment against the command line's JSON."""

import math

import numpy as np
import pytest

import hawser
from conftest import CASE, assert_same_json, degrees


def test_assess_is_the_command_lines(case, cli):
    headings = [degrees(150.0), degrees(180.0)]
    r = hawser.assess(case, code="api-rp-2sk", headings=headings, threads=2)
    assert_same_json(
        r.to_dict(), cli("assess", CASE, "--json", "--code", "api-rp-2sk", "--headings", "150,180",
                         "--threads", 2))
    lines = len(case.line_numbers)
    # Per heading: intact, each line removed, each line's transient.
    assert len(r.condition_kinds) == 2 * (1 + 2 * lines)
    assert r.condition_kinds[:2] == ["intact", "damaged"]
    assert r.broken_lines[0] is None and r.broken_lines[1] == case.line_numbers[0]
    assert r.headings.shape == r.utilisation.shape == r.offset.shape == (2 * (1 + 2 * lines),)
    governing = r.governing
    assert governing["utilisation"] == r.utilisation.max()
    assert r.utilisation[governing["condition"]] == governing["utilisation"]
    assert r.passed == all(r.condition_passed)
    assert r.to_csv().splitlines()[0].startswith("heading")


def test_assess_of_the_intact_system_only(case, cli):
    r = hawser.assess(case, damaged=False, transient=False)
    assert r.condition_kinds == ["intact"]
    assert_same_json(r.to_dict(), cli("assess", CASE, "--json", "--no-damaged", "--no-transient"))


def test_assess_refuses_what_it_cannot_answer(case):
    with pytest.raises(hawser.InputError) as e:
        hawser.assess(case, code="iso-19901")
    assert e.value.field == "code"
    # The assessment removes and breaks lines itself: a case with one broken is not assessed
    # as if it were intact.
    with pytest.raises(hawser.NotApplicable):
        hawser.assess(case.with_broken_lines([3]))


def test_worst_environment_is_the_command_lines(case, cli):
    r = hawser.worst_environment(case, headings=[degrees(h) for h in (150.0, 180.0, 210.0)],
                                 wind_offsets=[degrees(-45.0), 0.0, degrees(45.0)],
                                 current_offsets=[degrees(-90.0), 0.0], line=9)
    assert_same_json(
        r.to_dict(), cli("worst-environment", CASE, "--json", "--headings", "150:210:30",
                         "--wind-offsets", "-45:45:45", "--current-offsets", "-90,0", "--line", 9))
    assert r.force.shape == (3 * 3 * 2,)
    assert r.force[r.worst_force] == np.nanmax(r.force)
    assert r.line_tension[r.worst_line_tension] == np.nanmax(r.line_tension)
    # Heading by heading, then wind offset, then current offset: the 4th is (150, 0, 0).
    assert r.wind_offsets[3] == 0.0 and r.current_offsets[3] == 0.0


def test_worst_environment_without_offsets_keeps_the_cases(case):
    r = hawser.worst_environment(case, headings=[degrees(180.0)])
    assert math.isnan(r.wind_offsets[0]) and math.isnan(r.current_offsets[0])
    assert r.worst_line_tension is None

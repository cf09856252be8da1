"""hawser.Case: its properties, a case from its files, and the cases made from it."""

import numpy as np
import pytest

import hawser
from conftest import CASE, EXAMPLE, assert_same_json

STORM = "WA JO 10 14 / 3.3 / / 180 0 WI I 30 10 180 CU 1.0 180 0"


def test_the_properties_are_the_case_files(case):
    assert case.path == CASE and case.dof == 3
    assert case.environment == STORM
    assert case.broken_lines == [] and case.ata
    lines = case.lines
    assert [l["number"] for l in lines] == case.line_numbers
    assert all(l["fairlead_tension"] > 0 for l in lines)
    assert lines[0]["fairlead"].shape == (3,) and lines[0]["anchor"].shape == (2,)
    # The make-up, anchor first: the segments add up to the line's length (a sum of the same
    # doubles in another order: round-off of a few ulps of 2000 m).
    made_up = [l for l in lines if not l["table"]]
    assert len(made_up) == len(lines) - 1  # line 8 is a direct table: no make-up, no length
    assert [l for l in lines if l["table"]][0]["segments"] == []
    for l in made_up:
        assert l["segments"] and all(s["axial_stiffness"] > 0 for s in l["segments"])
        assert sum(s["length"] for s in l["segments"]) == pytest.approx(l["length"], rel=1e-12)
        assert l["breaking_strength"] == min(s["breaking_strength"] for s in l["segments"])
    vessel = case.vessel
    assert vessel["raos"] and vessel["mass"].shape == (6, 6)


def test_a_case_from_its_files_is_the_case_files(case):
    same = hawser.Case.from_files(EXAMPLE / "mooring.mim",
                                  vessel=EXAMPLE / "vessel.mos",
                                  dof=3,
                                  environment=STORM,
                                  constants={"gravity": 9.81, "water_density": 1025.0},
                                  loads={"wave_drift_damping": "aranha", "ship_length": 115.0})
    assert_same_json(hawser.motion(same).to_dict(), hawser.motion(case).to_dict())


def test_a_table_of_the_wrong_kind_is_located():
    with pytest.raises(hawser.InputError) as raised:
        hawser.Case.from_files(EXAMPLE / "mooring.mim", loads={"ship_length": "long"})
    assert raised.value.file == "Case.from_files" and raised.value.line


def test_cases_made_from_a_case_leave_it_as_it_was(case):
    before = hawser.equilibrium(case).to_dict()
    calm = case.with_environment("WA NONE")
    broken = case.with_broken_lines([12]).with_ata(False)
    assert broken.broken_lines == [12] and not broken.ata and case.broken_lines == []
    assert calm.environment == "WA NONE"
    # Calm water: the lines alone, in balance at the mooring file's position.
    assert hawser.equilibrium(calm).offset_distance < hawser.equilibrium(case).offset_distance
    assert hawser.equilibrium(broken).line_tensions[case.line_numbers.index(12)] == 0.0
    assert_same_json(hawser.equilibrium(case).to_dict(), before)


def test_another_sea_state_is_the_command_lines_case_file(case, cli, tmp_path):
    sea = "WA JO 6 11 / 3.3 / / 150 0 WI I 20 10 150 CU 0.5 150 0"
    text = CASE.read_text().replace(STORM, sea)
    copy = tmp_path / "case.toml"
    copy.write_text(text.replace('"mooring.mim"', f'"{EXAMPLE / "mooring.mim"}"').replace(
        '"vessel.mos"', f'"{EXAMPLE / "vessel.mos"}"'))
    assert_same_json(hawser.equilibrium(case.with_environment(sea)).to_dict(),
                     cli("equilibrium", copy, "--json"))
    assert np.isfinite(hawser.equilibrium(case.with_environment(sea)).pose).all()

"""The command line's options that are not in its JSON, from Python: the files it writes (the
Appendix C table, the mooring files of --keep-final and --write-mooring, the LTS response and
JSON-lines files, the MOSSI file of convert), its CSV, and the options that change what an
analysis reports (tension --line, motion --matrices, lts --break).

The module writes each file with the same writer from the same analysis, so the files are equal
byte for byte: no tolerance."""

import json
import math

import numpy as np
import pytest

import hawser
from conftest import (CASE, EXAMPLE, FEM_CASE, MOORING, assert_same_json, degrees,
                      run_command_line)


def test_the_transfer_table_is_the_command_lines_file(case, tmp_path):
    r = hawser.line_dynamics(case, 1, transfer_function=(0.2, 1.6, 8))
    assert r.has_table
    r.write_table(tmp_path / "python.dat")
    run_command_line("line-dynamics", CASE, "--line", 1, "--transfer-function", "0.2:1.6:8",
                     "--write-table", tmp_path / "cli.dat")
    expected = (tmp_path / "cli.dat").read_text()
    assert (tmp_path / "python.dat").read_text() == expected == r.table_text()
    # The table of the finite-element example's line as well (a LINPTY 3 line of its own).
    fem = hawser.line_dynamics(hawser.Case.load(FEM_CASE), 2, transfer_function=(0.3, 1.2, 4))
    run_command_line("line-dynamics", FEM_CASE, "--line", 2, "--transfer-function", "0.3:1.2:4",
                     "--write-table", tmp_path / "fem.dat")
    assert fem.table_text() == (tmp_path / "fem.dat").read_text()


def test_no_table_without_fem_transfer_functions_at_most_8(case, tmp_path):
    harmonic = hawser.line_dynamics(case, 1, harmonic=("inline", 2.0, 10.0))
    sam = hawser.line_dynamics(case, 1, method="sam", transfer_function=(0.2, 1.6, 8))
    many = hawser.line_dynamics(case, 1, transfer_function=(0.2, 1.6, 9))
    for r in (harmonic, sam, many):
        assert not r.has_table
        with pytest.raises(hawser.InputError) as e:
            r.write_table(tmp_path / "never.dat")
        assert e.value.field == "write_table"
    assert not (tmp_path / "never.dat").exists()


def test_the_tension_of_one_line_is_the_command_lines(case, cli, cli_text):
    r = hawser.tension(case, line=3)
    assert r.line_numbers == [3]
    assert_same_json(r.to_dict(), cli("tension", CASE, "--json", "--line", 3))
    assert r.to_csv() == cli_text("tension", CASE, "--csv", "--line", 3)
    assert hawser.tension(case).to_csv() == cli_text("tension", CASE, "--csv")
    with pytest.raises(hawser.InputError) as e:
        hawser.tension(case, line=99)
    assert e.value.field == "line"


def test_the_fem_examples_line_tension_is_the_command_lines(cli, cli_text):
    fem = hawser.Case.load(FEM_CASE)
    for method in (None, "fem"):
        extra = () if method is None else ("--method", method)
        r = hawser.tension(fem, line=2, method=method)
        assert r.line_numbers == [2]
        assert_same_json(r.to_dict(), cli("tension", FEM_CASE, "--json", "--line", 2, *extra))
        assert r.to_csv() == cli_text("tension", FEM_CASE, "--csv", "--line", 2, *extra)
    assert_same_json(hawser.motion(fem).to_dict(matrices=True),
                     cli("motion", FEM_CASE, "--json", "--matrices"))


def test_the_motion_matrices_and_derivatives_are_the_command_lines(case, cli):
    r = hawser.motion(case)
    expected = cli("motion", CASE, "--json", "--matrices")
    assert_same_json(r.to_dict(matrices=True), expected)
    assert "matrices" not in r.to_dict()
    assert_same_json(r.matrices(), expected["matrices"])
    m = r.matrices()
    n = len(m["dofs"])
    assert np.asarray(m["M"]).shape == np.asarray(m["K"]).shape == (n, n)
    for k, dof in enumerate(["surge", "sway", "heave", "roll", "pitch", "yaw"]):
        assert r.wf_velocity_std[k] == expected["wf"][dof]["std_velocity"]
        assert r.wf_acceleration_std[k] == expected["wf"][dof]["std_acceleration"]
        assert r.wf_velocity_max[k] == expected["wf_details"][dof]["max_velocity"]
        assert r.wf_acceleration_max[k] == expected["wf_details"][dof]["max_acceleration"]
    assert hawser.motion(case, lf=False).matrices() is None


def test_the_final_position_is_the_command_lines_file(case, tmp_path):
    r = hawser.transient(case, [12])
    r.write_final(tmp_path / "python.mim")
    run_command_line("transient", CASE, "--break", 12, "--keep-final", tmp_path / "cli.mim")
    assert (tmp_path / "python.mim").read_text() == (tmp_path / "cli.mim").read_text()
    # The case in the final position: line 12 broken, the vessel where the run ended
    # (1e-6 m: the equilibrium of the final case starts there and the lines hold it close).
    final = r.final_case()
    assert 12 in final.broken_lines or not final.lines[final.line_numbers.index(12)]["intact"]
    assert hawser.equilibrium(final).converged


def test_the_moved_system_is_the_command_lines_file(case, tmp_path):
    r = hawser.move(case, by=(5.0, 0.0, 0.0), how="locked")
    r.write_mooring(tmp_path / "python.mim")
    run_command_line("move", CASE, "--by", "5,0,0", "--locked", "--write-mooring",
                     tmp_path / "cli.mim")
    assert (tmp_path / "python.mim").read_text() == (tmp_path / "cli.mim").read_text()


def test_the_optimised_system_is_the_command_lines_file(case, tmp_path):
    r = hawser.optimise(case, method="least-squares")
    r.write_mooring(tmp_path / "python.mim")
    run_command_line("optimise", CASE, "--method", "least-squares", "--write-mooring",
                     tmp_path / "cli.mim")
    assert (tmp_path / "python.mim").read_text() == (tmp_path / "cli.mim").read_text()
    # The case with the optimum accepted rests at the winched system's equilibrium (1 cm: the
    # equilibrium solver's tolerance on a system of some 1e5 N/m).
    accepted = hawser.equilibrium(r.optimised_case())
    assert accepted.converged
    assert np.hypot(*(accepted.pose[:2] - r.equilibrium_pose[:2])) < 0.01


def test_the_csv_outputs_are_the_command_lines(case, cli_text):
    assert (hawser.restoring(case, degrees(180), [0, 10, 20]).to_csv()
            == cli_text("restoring", CASE, "--csv", "--direction", 180, "--offsets", "0,10,20"))
    assert (hawser.restoring(case, 0.0, [degrees(-5), 0.0, degrees(5)], yaw=True).to_csv()
            == cli_text("restoring", CASE, "--csv", "--yaw=-5,0,5"))
    assert hawser.transient(case, [12]).to_csv() == cli_text("transient", CASE, "--csv",
                                                             "--break", 12)
    assert hawser.spectrum(case).to_csv() == cli_text("spectrum", CASE, "--csv")
    for line in (4, 8):  # computed, and a direct table
        assert (hawser.characteristics(case, line=line).to_csv()
                == cli_text("characteristics", MOORING, "--csv", "--line", line))


PICKS = ["TIME5 on ENVFIL", "HS on ENVFIL", "X_pos Equilibrium", "Max total tension, kN, line *"]


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Four records of the example's hindcast."""
    lines = open(EXAMPLE / "hindcast.env").read().splitlines()
    chosen = [l for l in lines if l.strip() and not l.startswith("'")][:4]
    path = tmp_path_factory.mktemp("lts-files") / "records.env"
    path.write_text("\n".join(chosen) + "\n")
    return path


def lts_command_line(records, tmp, picks, *extra):
    run_command_line("lts", CASE, records, "-q", "--restart", "-o", tmp / "RES.DAT", "--id",
                     tmp / "ID_RES.DAT", "--json-lines", tmp / "res.jsonl", "--pick",
                     ";".join(picks), *extra)
    return [json.loads(l) for l in open(tmp / "res.jsonl")]


@pytest.mark.parametrize("per_record", [5, 10, 100])
def test_the_lts_files_are_the_command_lines(records, tmp_path, per_record):
    r = hawser.lts(hawser.Case.load(CASE), records, picks=PICKS)
    rows = lts_command_line(records, tmp_path, PICKS, "--values-per-record", per_record)
    assert r.json_lines() == rows
    r.write_response(tmp_path / "py.dat", tmp_path / "py_id.dat", values_per_record=per_record)
    assert (tmp_path / "py.dat").read_text() == (tmp_path / "RES.DAT").read_text()
    assert (tmp_path / "py_id.dat").read_text() == (tmp_path / "ID_RES.DAT").read_text()


def test_lts_transient_picks_break_the_command_lines_lines(records, tmp_path):
    c = hawser.Case.load(CASE)
    transient = [p for p in hawser.pick_items(c) if "ransient" in p][:2]
    assert transient, "the catalogue has transient picks"
    picks = PICKS[:2] + transient
    with pytest.raises(hawser.InputError):
        hawser.lts(c, records, picks=picks)
    r = hawser.lts(c, records, picks=picks, transient_breaks=[12])
    rows = lts_command_line(records, tmp_path, picks, "--break", 12)
    assert r.json_lines() == rows
    assert all(f is None for f in r.failures), r.messages
    assert np.all(np.isfinite(r.values))


def test_a_pick_file_is_the_command_lines(records, tmp_path):
    picks = tmp_path / "picks.txt"
    # A comment, a blank line and a line end of another system: left out or dropped.
    picks.write_text("' the sea state\r\nHS on ENVFIL\r\n\n  ' and the vessel\nX_pos Equilibrium\n")
    r = hawser.lts(hawser.Case.load(CASE), records, picks=["TIME5 on ENVFIL; "],
                   pick_file=picks)
    assert r.names == ["TIME5 on ENVFIL", "HS on ENVFIL", "X_pos Equilibrium"]
    run_command_line("lts", CASE, records, "-q", "--restart", "-o", tmp_path / "RES.DAT", "--id",
                     tmp_path / "ID_RES.DAT", "--json-lines", tmp_path / "res.jsonl", "--pick",
                     "TIME5 on ENVFIL; ", "--pick-file", picks)
    assert r.json_lines() == [json.loads(l) for l in open(tmp_path / "res.jsonl")]
    with pytest.raises(hawser.InputError) as e:
        hawser.lts(hawser.Case.load(CASE), records, pick_file=tmp_path / "missing.txt")
    assert e.value.file == str(tmp_path / "missing.txt")


def test_lts_response_refuses_a_bad_layout(records, tmp_path):
    r = hawser.lts(hawser.Case.load(CASE), records, picks=PICKS[:2])
    with pytest.raises(hawser.InputError) as e:
        r.write_response(tmp_path / "RES.DAT", tmp_path / "ID.DAT", values_per_record=7)
    assert e.value.field == "values_per_record"
    with pytest.raises(hawser.InputError):
        r.write_response(tmp_path / "no-such-folder" / "RES.DAT", tmp_path / "ID.DAT")


def test_convert_writes_the_command_lines_file(tmp_path):
    vessel, extra = EXAMPLE / "vessel.mos", EXAMPLE / "coefficients.mos"
    run_command_line("convert", vessel, tmp_path / "cli.mos", "--merge", extra, "--replace")
    out = tmp_path / "python.mos"
    r = hawser.convert(vessel, out, merge=[extra], replace=True)
    assert out.read_text() == (tmp_path / "cli.mos").read_text()
    expected = run_command_line("convert", vessel, out, "--merge", extra, "--replace")
    assert r.summary() == expected
    assert r.output == out and r.blocks
    assert set(r.blocks.values()) <= {vessel, extra}
    # What was written reads back as a vessel of a case (the case file names its vessel).
    assert hawser.Case.from_files(MOORING, vessel=out).vessel is not None


def test_convert_refuses_what_it_cannot_do(tmp_path):
    vessel = EXAMPLE / "vessel.mos"
    with pytest.raises(hawser.InputError):
        hawser.convert(vessel, tmp_path / "out.txt")
    with pytest.raises(hawser.InputError):
        hawser.convert(vessel, tmp_path / "out.mos", merge=[vessel])  # every block twice
    with pytest.raises(hawser.InputError) as e:
        hawser.convert(vessel, tmp_path / "out.mos", gravity=0.0)
    assert e.value.field == "gravity"
    with pytest.raises(hawser.InputError):
        hawser.convert(tmp_path / "missing.mos", tmp_path / "out.mos")

"""hawser.lts against `hawser lts --json-lines`: the same sea states through the same analysis, so
the same doubles; a failed sea state is NaN with its reason; the long-term results are the
command line's."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import hawser
from conftest import CASE, EXAMPLE

PICKS = ["TIME5 on ENVFIL", "HS on ENVFIL", "X_pos Equilibrium", "Max total tension, kN, line *"]


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Twelve records of the example's hindcast, the last one with a current and a wind from one
    side that no mooring holds."""
    lines = open(EXAMPLE / "hindcast.env").read().splitlines()
    chosen = [l for l in lines if l.strip() and not l.startswith("'")][:11]
    chosen.append("2021 12 31 21 999 WA JO 10 14 / 3.3 / / 150 0 WI I 100 10 150 CU 10.0 150 0")
    path = tmp_path_factory.mktemp("lts") / "records.env"
    path.write_text("\n".join(chosen) + "\n")
    return path


def command_line(records, tmp, *extra):
    executable = os.environ.get("HAWSER_EXECUTABLE")
    if not executable:
        pytest.fail("HAWSER_EXECUTABLE must name the hawser executable (ctest sets it)")
    args = [executable, "lts", str(CASE), str(records), "-q", "--restart",
            "-o", str(tmp / "RES.DAT"), "--id", str(tmp / "ID_RES.DAT"),
            "--json-lines", str(tmp / "res.jsonl"), "--pick", ";".join(PICKS), *extra]
    done = subprocess.run(args, capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr
    rows = [json.loads(l) for l in open(tmp / "res.jsonl")]
    return rows[0], rows[1:]


def test_values_are_the_command_lines(records, tmp_path):
    r = hawser.lts(hawser.Case.load(CASE), records, picks=PICKS, threads=2)
    header, rows = command_line(records, tmp_path)
    assert r.names == [p["name"] for p in header["picks"]]
    assert r.si_units == [p["si_unit"] for p in header["picks"]]
    assert r.values.shape == (12, 3 + 12)
    assert r.records == [row["record"] for row in rows]
    for k, row in enumerate(rows):
        expected = [math.nan if v is None else v for v in row["values"]]
        # The same analysis of the same sea state: the same doubles (JSON keeps 17 digits).
        np.testing.assert_array_equal(r.values[k], expected)
        assert r.failures[k] == row["failure"]
        assert r.identification[k].tolist() == row["identification"]


def test_a_failed_sea_state_is_nan_with_its_reason(records):
    r = hawser.lts(hawser.Case.load(CASE), records, picks=PICKS)
    assert r.failures[-1] is not None and r.messages[-1]
    assert r.values[-1][0] == 999.0, "the record's own values are kept"
    assert np.isnan(r.values[-1][-1]), "no tension without an equilibrium"
    assert r.failures[-1] == "no equilibrium", r.failures[-1]
    # The hindcast's own records all answer (the example's yaw is damped, D-208).
    assert all(f is None for f in r.failures[:-1]), r.failures
    assert all(bool(m) == (f is not None) for f, m in zip(r.failures, r.messages))


def test_long_term_results_are_the_command_lines(records, tmp_path):
    r = hawser.lts(hawser.Case.load(CASE), records, picks=PICKS, long_term=True, fatigue=True)
    command_line(records, tmp_path, "--long-term", str(tmp_path / "lt.json"), "--fatigue")
    assert r.long_term == json.load(open(tmp_path / "lt.json"))
    assert r.long_term["fatigue"]["governing"]["life_years"] > 0


def test_pick_items_and_bad_picks():
    c = hawser.Case.load(CASE)
    assert "YAW      Equilibrium" in hawser.pick_items(c)
    with pytest.raises(hawser.InputError) as e:
        hawser.lts(c, EXAMPLE / "hindcast.env", picks=["Heave of the moon"])
    assert e.value.field == "pick"

"""The spectra, the external forces and the check of a case against the command line."""

import os
import subprocess

import numpy as np
import pytest

import hawser
from conftest import CASE, TEST_DATA, assert_same_json

BROKEN = TEST_DATA / "cases" / "broken" / "case.toml"


def test_the_spectra_are_the_command_lines(case, cli):
    r = hawser.spectrum(case)
    assert_same_json(r.to_dict(), cli("spectrum", CASE, "--json"))
    assert r.omega.shape == r.waves["density"].shape
    assert r.wind["density"].shape == r.frequencies.shape
    # Hm0 = 4 sqrt(m0) (the summary's definition; equal to round-off of one sqrt).
    assert r.waves["Hm0"] == pytest.approx(4.0 * np.sqrt(r.waves["m0"]), rel=1e-15)
    line = "WA JO 6 11 / 3.3 / / 150 0 WI I 20 10 150"
    omega = [0.1, 0.5, 1.0]
    given = hawser.spectrum(environment=line, omega=omega, frequencies=[0.01, 0.1])
    assert_same_json(given.to_dict(), cli("spectrum", "--env", line, "--json", "--omega",
                                          "0.1,0.5,1.0", "--freq", "0.01,0.1"))
    assert given.omega.tolist() == omega and given.swell is None


def test_spectrum_refuses_what_it_cannot_answer(case):
    with pytest.raises(hawser.InputError):
        hawser.spectrum()
    with pytest.raises(hawser.InputError):
        hawser.spectrum(environment="WA XX 6 11")
    with pytest.raises(hawser.InputError) as e:
        hawser.spectrum(case, omega=[-1.0])
    assert e.value.field == "omega"


def test_the_forces_are_the_command_lines(case, cli):
    r = hawser.forces(case)
    assert_same_json(r.to_dict(), cli("forces", CASE, "--json"))
    assert {"wind", "current", "wave_drift"} <= r.sources.keys()
    assert np.array_equal(r.total, sum(r.sources.values()))
    assert r.order == ["surge", "sway", "yaw"] and r.pose.shape == (6,)
    with pytest.raises(hawser.NotApplicable):
        hawser.forces(case.with_ata(False))


def run_check(path):
    done = subprocess.run([os.environ["HAWSER_EXECUTABLE"], "check", str(path)],
                          capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def test_the_check_is_the_command_lines(case):
    status, out, err = run_check(CASE)
    r = hawser.check(case)
    assert status == 0 and r.ok and r.problems == []
    assert r.report() == out and r.diagnostics() == err
    assert r.lines == len(case.line_numbers) == r.lines_initialised
    status, out, err = run_check(BROKEN)
    r = hawser.check(BROKEN)
    assert status == 2 and not r.ok and len(r.problems) > 1
    assert r.report() == out and r.diagnostics() == err

"""Motion and tension against the command line's JSON, and the motion spectra."""

import math

import numpy as np
import pytest

import hawser
from conftest import CASE, CASE_6DOF, assert_same_json


@pytest.mark.parametrize("path", [CASE, CASE_6DOF], ids=["3dof", "6dof"])
def test_motion_is_the_command_lines(path, cli):
    r = hawser.motion(hawser.Case.load(path))
    assert r.converged, r.message
    expected = cli("motion", path, "--json")
    assert_same_json(r.to_dict(), expected)
    assert r.wf_std[0] == expected["wf"]["surge"]["std"]
    assert r.lf_std[0] == expected["lf"]["surge"]["std"]
    assert r.total_max[0] == expected["total"]["surge"]["max"]


def test_lf_heave_is_absent_in_3_dof(case):
    r = hawser.motion(case)
    assert math.isnan(r.lf_std[2]) and not math.isnan(r.wf_std[2])


def test_motion_spectra_hold_the_variances(case):
    r = hawser.motion(case)
    s = r.spectra()
    assert s["wf"].shape == (6, len(s["wf_omega"]))
    # The WF variance is the area under the WF spectrum on the same grid (trapezoid rule, as the
    # statistics are computed): equal to round-off.
    area = np.trapz(s["wf"][0], s["wf_omega"])
    assert area == pytest.approx(r.wf_std[0] ** 2, rel=1e-9)
    assert s["lf_dofs"] == [0, 1, 5]
    assert s["lf_wave"].shape == (3, len(s["lf_omega"])) == s["lf_wind"].shape
    # The LF variance of surge is the sum of its wave-drift and wind parts' areas; the LF grid
    # is the one the covariances are integrated on, so again to round-off.
    lf_area = np.trapz(s["lf_wave"][0] + s["lf_wind"][0], s["lf_omega"])
    assert lf_area == pytest.approx(r.lf_std[0] ** 2, rel=1e-9)


@pytest.mark.parametrize("method", [None, "sam", "fem"])
def test_tension_is_the_command_lines(case, cli, method):
    r = hawser.tension(case, method=method)
    args = ["tension", CASE, "--json"] + (["--method", method] if method else [])
    expected = cli(*args)
    assert_same_json(r.to_dict(), expected)
    assert r.line_numbers == [l["line"] for l in expected["lines"]]
    assert r.max_total.tolist() == [l["max_total"] for l in expected["lines"]]
    assert np.all(r.max_total >= r.static) and np.all(r.static >= r.min_total)

"""hawser.distances against `hawser distances --json`: the same analysis, so the same doubles;
the matrix of the line pairs; the lines written as CURVE DATA read back as the same shapes."""

import math

import numpy as np
import pytest

import hawser
from conftest import CASE, assert_same_json


def test_at_the_file_position_is_the_command_lines(case, cli):
    r = hawser.distances(case)
    assert_same_json(r.to_dict(), cli("distances", CASE, "--json"))
    assert r.converged and not r.at_equilibrium
    n = len(r.line_numbers)
    assert n >= 2 and r.matrix.shape == (n, n)
    # Symmetric, NaN on the diagonal, positive elsewhere (no two lines of the example touch).
    assert np.all(np.isnan(np.diag(r.matrix)))
    off = ~np.eye(n, dtype=bool)
    assert np.array_equal(r.matrix[off], r.matrix.T[off])
    assert np.all(r.matrix[off] > 0.0)
    # Each pair's distance is the length between its two closest points (1e-9 m: the points
    # are computed from the same segment parameters as the distance).
    for p in r.line_pairs:
        a = p["first_point"]["point"]
        b = p["second_point"]["point"]
        assert math.isclose(p["distance"], float(np.linalg.norm(a - b)), rel_tol=0, abs_tol=1e-9)
    assert set(r.missing) | set(r.line_numbers) == set(case.line_numbers)


def test_at_equilibrium_and_by_kind_are_the_command_lines(case, cli):
    r = hawser.distances(case, at_equilibrium=True, kind="horizontal")
    assert_same_json(r.to_dict(), cli("distances", CASE, "--json", "--at-equilibrium",
                                      "--kind", "horizontal"))
    assert r.at_equilibrium
    assert not np.array_equal(r.pose, hawser.distances(case).pose)
    # A horizontal distance never exceeds the 3-D one of the same pair at the same pose.
    full = hawser.distances(case, at_equilibrium=True)
    finite = ~np.isnan(full.matrix)
    assert np.all(r.matrix[finite] <= full.matrix[finite] + 1e-9)


def test_line_geometry_reads_back_as_the_lines(case, tmp_path):
    r = hawser.distances(case)
    chosen = r.line_numbers[:3]
    path = tmp_path / "geometry.dat"
    r.write_geometry(path, chosen)
    again = hawser.distances(case, curves=path)
    assert len(again.line_curves) == 3 * len(again.line_numbers)
    def is_own(p):
        return p["first"]["number"] == chosen[p["second"]["number"] - 1]

    own = [p for p in again.line_curves if is_own(p)]
    assert len(own) == 3
    for p in own:
        # A line against its own stored shape: the file's digits (formats.md: 80-column
        # records) put the nodes within a millimetre of the line's.
        assert p["distance"] < 1e-3, p
    # And against another line's: apart.
    assert all(p["distance"] > 1.0 for p in again.line_curves if not is_own(p))


def test_a_wrong_kind_is_an_input_error(case):
    with pytest.raises(hawser.InputError) as e:
        hawser.distances(case, kind="diagonal")
    assert e.value.field == "kind"

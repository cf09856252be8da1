#!/usr/bin/python3
"""Self-test of scripts/golden.py: the comparator catches a 1 % change and lets round-off pass.

Runs `golden.py compare GOLDEN --output FILE` (its main(), in this process) on outputs written
from the golden files' own expected parts; no hawser run, so it takes well under a second:
- an unchanged copy passes;
- +1 % on one LF standard deviation of the 3-DOF motion (lf.surge.std) fails, naming it;
- +1 % on the tension of the most loaded line at equilibrium (lines[11].tension) fails, naming it;
- a relative change of 1e-12 of every computed number passes (round-off);
- a missing field, an extra field and a shorter array fail, naming them;
- a changed ignored message passes; a changed exact iteration count fails;
- in a CSV golden (the transient), +1 % on one tension cell fails, naming the cell.
Standard library only.
"""

from __future__ import annotations

import contextlib
import copy
import csv
import io
import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import golden  # noqa: E402

MOTION = os.path.join(HERE, "semi-400m", "motion.json")
EQUILIBRIUM = os.path.join(HERE, "semi-400m", "equilibrium.json")
TRANSIENT = os.path.join(HERE, "semi-400m", "transient-break12.json")


def expected(golden_file: str):
    with open(golden_file, encoding="utf-8") as f:
        return json.load(f)["expected"]


def scale_numbers(value, factor: float, keep=()):
    """Every float times `factor`, except under the top-level keys `keep` (integers stay)."""
    if isinstance(value, dict):
        return {k: v if k in keep else scale_numbers(v, factor) for k, v in value.items()}
    if isinstance(value, list):
        return [scale_numbers(v, factor) for v in value]
    if isinstance(value, float):
        return value * factor
    return value


def csv_text(columns: dict) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    names = list(columns)
    writer.writerow(names)
    for row in zip(*(columns[n] for n in names)):
        writer.writerow([repr(v) if isinstance(v, float) else v for v in row])
    return out.getvalue()


class Comparator(unittest.TestCase):
    def compare(self, golden_file: str, output) -> tuple[int, str]:
        """Exit status and printout of compare on `output` (a JSON value or CSV text)."""
        suffix = ".csv" if isinstance(output, str) else ".json"
        with tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False, encoding="utf-8") as f:
            f.write(output if isinstance(output, str) else json.dumps(output))
            name = f.name
        out, err = io.StringIO(), io.StringIO()
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                status = golden.main(["compare", golden_file, "--output", name])
        finally:
            os.unlink(name)
        self.assertEqual(err.getvalue(), "")
        return status, out.getvalue()

    def assert_passes(self, golden_file: str, output) -> None:
        status, text = self.compare(golden_file, output)
        self.assertEqual(status, 0, text)

    def assert_fails_naming(self, golden_file: str, output, *fields: str) -> None:
        status, text = self.compare(golden_file, output)
        self.assertEqual(status, 1, text)
        for field in fields:
            self.assertIn(f"  {field}:", text, f"the printout does not name {field}:\n{text}")

    # The three cases of the golden files' purpose.
    def test_unchanged_copies_pass(self):
        for golden_file in (MOTION, EQUILIBRIUM):
            self.assert_passes(golden_file, expected(golden_file))
        self.assert_passes(TRANSIENT, csv_text(expected(TRANSIENT)))

    def test_one_percent_on_an_lf_standard_deviation_fails(self):
        out = expected(MOTION)
        out["lf"]["surge"]["std"] *= 1.01
        self.assert_fails_naming(MOTION, out, "lf.surge.std")

    def test_one_percent_on_a_line_tension_fails(self):
        out = expected(EQUILIBRIUM)
        self.assertEqual(out["lines"][11]["line"], 12)
        out["lines"][11]["tension"] *= 1.01
        self.assert_fails_naming(EQUILIBRIUM, out, "lines[11].tension")

    # Round-off passes; the structure is exact.
    def test_round_off_passes(self):
        # Echoed inputs (the options, the time grid) are compared exactly, so they stay.
        for golden_file in (MOTION, EQUILIBRIUM):
            self.assert_passes(golden_file,
                               scale_numbers(expected(golden_file), 1 + 1e-12, keep=("options",)))
        columns = scale_numbers(expected(TRANSIENT), 1 + 1e-12, keep=("time_s",))
        self.assert_passes(TRANSIENT, csv_text(columns))

    def test_missing_and_extra_fields_fail_by_name(self):
        out = expected(MOTION)
        del out["lf"]["surge"]["Tz"]
        out["lf"]["sway"]["std_swell"] = 0.1
        self.assert_fails_naming(MOTION, out, "lf.surge.Tz", "lf.sway.std_swell")

    def test_array_length_is_exact(self):
        out = expected(EQUILIBRIUM)
        out["lines"].pop()
        self.assert_fails_naming(EQUILIBRIUM, out, "lines")

    def test_ignored_message_passes_and_exact_count_fails(self):
        out = expected(EQUILIBRIUM)
        out["message"] = "equilibrium after 4 iterations; residual 1.000e-06 N"
        self.assert_passes(EQUILIBRIUM, out)
        out["iterations"] += 1
        self.assert_fails_naming(EQUILIBRIUM, out, "iterations")

    def test_csv_cell_named(self):
        columns = copy.deepcopy(expected(TRANSIENT))
        columns["tension_line1_N"][50] *= 1.01
        self.assert_fails_naming(TRANSIENT, csv_text(columns), "tension_line1_N[50]")
        columns = copy.deepcopy(expected(TRANSIENT))
        del columns["x2_m"]
        self.assert_fails_naming(TRANSIENT, csv_text(columns), "x2_m")


if __name__ == "__main__":
    unittest.main(verbosity=2)

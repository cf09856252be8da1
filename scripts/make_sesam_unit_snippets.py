#!/usr/bin/env python3
"""Writes the small SESAM interface files of tests/data/sesam/units_*.SIF.

Each file describes the same made-up vessel (given below in SI) in another pair of units of the
MIMOSA manual's table (Appendix E1.3), so that reading any of them must give the same SI model.
The script is the calculator that turned the SI numbers into file units; tests/unit/io/
test_sesam.cpp checks chosen values by hand against the SI numbers below.

Layout (formats.md 7.5): record name in columns 1-8, four 16-column E16.8 fields per line from
column 9, continuation lines with blank columns 1-8. Matrices are written column by column.

Run from the repository root: scripts/make_sesam_unit_snippets.py
"""

import math
import os

G = 9.80665  # m/s^2
RHO = 1025.0  # kg/m^3
DEPTH = 200.0  # m
FREQUENCY = 0.15  # rad/s (period 41.9 s: above the 35 s of Appendix E1.1.2)
HEADINGS = [0.0, math.pi]  # WADAM headings (propagation, from x towards port) [rad]

MASS = {(0, 0): 2.0e7, (1, 1): 2.0e7, (2, 2): 2.0e7,  # kg
        (3, 3): 4.0e9, (4, 4): 8.0e9, (5, 5): 9.0e9,  # kg m^2
        (0, 4): -1.0e8, (4, 0): -1.0e8,  # kg m: m * zG with zG = -5 m (z up)
        (1, 3): 1.0e8, (3, 1): 1.0e8}
ADDED = {(0, 0): 1.0e6, (1, 1): 3.0e6, (2, 2): 5.0e6,
         (3, 3): 2.0e9, (4, 4): 4.0e9, (5, 5): 1.0e9,
         (0, 4): 2.0e7, (4, 0): 2.5e7}  # deliberately not symmetric: shows the storage order
# W1MOTION per heading: six complex values; translations m/m, rotations rad/m.
MOTION = [
    [0.1 - 0.8j, 0.02 + 0.03j, 0.9 + 0.05j, 0.0005 - 0.0002j, 0.001 + 0.004j, 0.0003 + 0.0001j],
    [-0.1 + 0.8j, -0.02 - 0.03j, 0.9 + 0.05j, -0.0005 + 0.0002j, -0.001 - 0.004j,
     -0.0003 - 0.0001j],
]
# W2HDRIFT per heading: surge, sway [N/m^2], yaw [N m/m^2].
DRIFT = [[2.0e4, 1.0e3, 5.0e4], [-2.0e4, -1.0e3, -5.0e4]]

UNITS = {  # name: (length unit [m], mass unit [kg])
    "m_kg": (1.0, 1.0),
    "mm_tonne": (0.001, 1000.0),
    "ft_lb": (0.3048, 0.4535924),
    "in_kips": (0.0254, 453.5924),
    "ft_longton": (0.3048, 1016.047),
}


def rot(i):
    return 1 if i >= 3 else 0


def record(name, values):
    fields = [f"{v:16.8E}" for v in values]
    lines = []
    for k in range(0, len(fields), 4):
        head = name.ljust(8) if k == 0 else " " * 8
        lines.append(head + "".join(fields[k:k + 4]))
    return lines


def write(path, length, mass):
    lines = []
    lines += record("WGLOBDEF", [5, G / length, RHO * length**3 / mass, 1, DEPTH / length])
    for k, beta in enumerate(HEADINGS):
        lines += record("WDRESREF", [10, k + 1, 1, 2, 1, k + 1, beta, 2, 1, FREQUENCY])
    for number, (mtyp, iwres, data) in enumerate([(11, 0, MASS), (12, 1, ADDED)]):
        values = [42, number + 1, 1, 1, iwres, mtyp]
        for col in range(6):
            for row in range(6):
                values.append(data.get((row, col), 0.0) / (mass * length**(rot(row) + rot(col))))
        lines += record("W1MATRIX", values)
    for k, rao in enumerate(MOTION):
        values = [16, 1, k + 1, 1]
        for c, x in enumerate(rao):
            x = x * length**rot(c)  # rad/m -> rad per file length
            values += [x.real, x.imag]
        lines += record("W1MOTION", values)
    for k, drift in enumerate(DRIFT):
        values = [6, 1, k + 1]
        values += [drift[0] * length / mass, drift[1] * length / mass, drift[2] / mass]
        lines += record("W2HDRIFT", values)
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


def main():
    here = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "sesam")
    for name, (length, mass) in UNITS.items():
        write(os.path.join(here, f"units_{name}.SIF"), length, mass)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Computes the directly given line characteristic (LINPTY = 1, LINE CHARACTERISTICS DATA 5) of
examples/semi-400m/mooring.mim and prints it in the mooring file's 7-column form
(XLLC TENSLC TXLC TYLC TZLC SUSPLC TENALC; m and kN), ready to paste into the deck.

The line is a single 1700 m segment of 84 mm R4 studless chain (catalogue-type properties from
catenary_reference.studless_chain_r4, weight in water with WATFAC 0.87 as the deck's other
chain) hanging from a fairlead 20 m below still water to an anchor on a flat seabed at 400 m,
with seabed friction 1.0. It is solved as an elastic catenary (catenary_reference.solve_distance)
at horizontal distances chosen so that the fairlead tension runs from about 600 kN to the
allowable MBL/1.67; each distance is rounded to 0.1 m and the row is recomputed at the rounded
distance, so that every printed row is an exact solution. TYLC is 0 (no current). Each row is
checked: TENSLC^2 = TXLC^2 + TZLC^2 to the printed precision.

Usage: scripts/make_direct_characteristic.py            (prints the table)
Needs numpy and scipy (Debian: python3-numpy python3-scipy).
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import catenary_reference as cat  # noqa: E402

KN = cat.KN
CHAIN_DIAMETER_MM = 84.0
LINE_LENGTH = 1700.0  # m
FAIRLEAD_DEPTH = 20.0  # m
ANCHOR_DEPTH = 400.0  # m
FRICTION = 1.0
WATFAC = 0.87  # the deck's value for chain
ROWS = 16  # NPOCHA
LOWEST_TENSION = 600.0  # kN, first row
SAFETY_FACTOR = 1.67  # the last row's tension is MBL / SAFETY_FACTOR


def chain_line() -> cat.Line:
    props = cat.studless_chain_r4(CHAIN_DIAMETER_MM)
    w = props["mass_kg_per_m"] * cat.G * WATFAC
    segment = cat.Segment(length=LINE_LENGTH, w=w, mbl=props["MBL_kN"] * KN, EA=props["EA_kN"] * KN)
    return cat.Line([segment], FAIRLEAD_DEPTH, ANCHOR_DEPTH, slope=0.0, friction=FRICTION)


def table():
    line = chain_line()
    props = cat.studless_chain_r4(CHAIN_DIAMETER_MM)
    highest = props["MBL_kN"] / SAFETY_FACTOR
    tensions = np.geomspace(LOWEST_TENSION, highest, ROWS)
    rows = []
    for t in tensions:
        x = round(cat.solve_tension(line, t * KN).x, 1)
        s = cat.solve_distance(line, x)
        rows.append(
            (
                x,
                s.tension / KN,
                s.H / KN,
                0.0,
                s.V / KN,
                s.suspended if s.touchdown_segment else LINE_LENGTH,
                s.anchor_tension / KN,
            )
        )
    return props, rows


def main():
    props, rows = table()
    w_kn = props["mass_kg_per_m"] * cat.G * WATFAC / KN
    header = [
        f"' Direct characteristic: {LINE_LENGTH:.0f} m of {CHAIN_DIAMETER_MM:.0f} mm R4 studless"
        f" chain, fairlead {FAIRLEAD_DEPTH:.0f} m,",
        f"' anchor {ANCHOR_DEPTH:.0f} m, FRIC {FRICTION:.1f}, w = {w_kn:.5f} kN/m,"
        f" EA = {props['EA_kN']:.6g} kN;",
        "' computed by scripts/make_direct_characteristic.py",
    ]
    for text in header:
        assert len(text) <= 80, text
        print(text)
    print("'  XLLC    TENSLC      TXLC   TYLC      TZLC    SUSPLC    TENALC")
    for x, t, tx, ty, tz, susp, ta in rows:
        assert abs(math.hypot(tx, tz) - t) < 0.05, (x, t, tx, tz)
        line = f"{x:7.1f} {t:9.2f} {tx:9.2f} {ty:6.1f} {tz:9.2f} {susp:9.2f} {ta:9.2f}"
        assert len(line) <= 80
        print(line)
    xs = [r[0] for r in rows]
    assert all(b > a for a, b in zip(xs, xs[1:])), "XLLC must increase"


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""hawser in-process against MoorPy in-process, side by side (docs/performance.md, "Python
module"): the OC3-Hywind system's 6x6 stiffness plus a 13-point surge restoring curve, and one
single-segment catenary with seabed friction.

    MOORPY_PATH=/path/to/MoorPy PYTHONPATH=build/release/python python3 bench/python/bench_moorpy.py

MOORPY_PATH is a checkout of MoorPy's public source (it runs on Debian's numpy, scipy and yaml);
the project does not contain it. Both sides build the system once, outside the timing. MoorPy
solves every line statically at each pose and takes its analytic coupled stiffness
(getCoupledStiffnessA); hawser its stiffness in global axes (the same convention) and its
restoring curve.
"""

import math
import os
import pathlib
import sys
import time
import timeit

import numpy as np

import hawser

OC3 = pathlib.Path(__file__).resolve().parent / "oc3-hywind" / "case.toml"
DEPTH = 320.0  # water depth [m]
FAIRLEAD_RADIUS, FAIRLEAD_DEPTH = 5.2, 70.0  # [m]
ANCHOR_RADIUS = 853.87  # [m]
LENGTH = 902.2  # unstretched [m]
WEIGHT = 698.094  # submerged [N/m]
EA = 384.243e6  # [N]
DIAMETER = 0.09  # [m]
RHO, G = 1025.0, 9.81  # [kg/m^3], [m/s^2]
AZIMUTHS = (180.0, 60.0, 300.0)  # line directions [deg]
OFFSETS = np.linspace(0.0, 24.0, 13)  # surge offsets of the restoring curve [m]
FRICTION = 1.0  # seabed friction of the single-catenary timing [-]


def best_per_call(function, calls, repeats=5):
    """Best CPU time per call [s] (the process's, so that other processes on a shared machine
    do not count)."""
    runs = timeit.repeat(function, number=calls, repeat=repeats, timer=time.process_time)
    return min(runs) / calls


def moorpy_system(mp):
    ms = mp.System(depth=DEPTH, rho=RHO, g=G)
    mass = WEIGHT / G + math.pi / 4 * DIAMETER**2 * RHO  # MoorPy's w = (m - rho A) g
    ms.addLineType("chain", DIAMETER, mass, EA, name="chain")
    body = ms.addBody(-1, np.zeros(6))
    for azimuth in np.radians(AZIMUTHS):
        u = np.array([math.cos(azimuth), math.sin(azimuth)])
        anchor = ms.addPoint(1, [*(ANCHOR_RADIUS * u), -DEPTH])
        fairlead_at = np.array([*(FAIRLEAD_RADIUS * u), -FAIRLEAD_DEPTH])
        fairlead = ms.addPoint(1, fairlead_at)
        body.attachPoint(fairlead.number, fairlead_at)
        ms.addLine(LENGTH, "chain", pointA=anchor.number, pointB=fairlead.number)
    ms.initialize()
    return ms, body


def moorpy_work(ms, body):
    """The 6x6 coupled stiffness at the undisplaced position and the surge restoring curve."""
    body.setPosition(np.zeros(6))
    for line in ms.lineList:
        line.staticSolve()
    stiffness = ms.getCoupledStiffnessA(lines_only=True)
    forces = []
    for x in OFFSETS:
        body.setPosition([x, 0, 0, 0, 0, 0])
        for line in ms.lineList:
            line.staticSolve()
        forces.append(body.getForces(lines_only=True)[0])
    return stiffness, np.array(forces)


def hawser_work(case):
    stiffness = hawser.stiffness(case, axes="global").matrix
    return stiffness, hawser.restoring(case, 0.0, OFFSETS).force[:, 0]


def main():
    sys.path.insert(0, os.environ["MOORPY_PATH"])
    import moorpy as mp
    from moorpy.Catenary import catenary

    case = hawser.Case.load(OC3)
    ms, body = moorpy_system(mp)
    k_mp, f_mp = moorpy_work(ms, body)
    k_hw, f_hw = hawser_work(case)
    # The published axes have y to port and z up; hawser's global axes x2 east, x3 down. The
    # translational diagonal does not depend on the signs of the axes.
    print(f"K11 [N/m]: hawser {k_hw[0, 0]:.1f}, MoorPy {k_mp[0, 0]:.1f}; "
          f"K33: hawser {k_hw[2, 2]:.1f}, MoorPy {k_mp[2, 2]:.1f}")
    print(f"surge force at {OFFSETS[-1]:g} m [kN]: hawser {f_hw[-1] / 1e3:.2f}, "
          f"MoorPy {f_mp[-1] / 1e3:.2f}")

    t_hw = best_per_call(lambda: hawser_work(case), 200)
    t_mp = best_per_call(lambda: moorpy_work(ms, body), 5)
    print(f"6x6 stiffness + {len(OFFSETS)}-point restoring: hawser {t_hw * 1e3:.3f} ms, "
          f"MoorPy {t_mp * 1e3:.2f} ms, ratio {t_mp / t_hw:.0f}")

    distance = ANCHOR_RADIUS - FAIRLEAD_RADIUS
    span = DEPTH - FAIRLEAD_DEPTH
    line = hawser.Line([hawser.Segment(LENGTH, WEIGHT, EA)], fairlead_depth=FAIRLEAD_DEPTH,
                       anchor_depth=DEPTH, friction=FRICTION)
    assert line.solve(distance).converged
    t_line = best_per_call(lambda: line.solve(distance), 20000)
    t_cat = best_per_call(lambda: catenary(distance, span, LENGTH, EA, WEIGHT, CB=FRICTION), 500)
    # (FxA, FzA, FxB, FzB, info): FxB is the horizontal force at the fairlead end.
    h_cat = abs(catenary(distance, span, LENGTH, EA, WEIGHT, CB=FRICTION)[2])
    print(f"one catenary with friction {FRICTION:g}: hawser {t_line * 1e6:.2f} us "
          f"(H {line.solve(distance).fairlead_horizontal / 1e3:.2f} kN), MoorPy "
          f"{t_cat * 1e6:.1f} us (H {h_cat / 1e3:.2f} kN), ratio {t_cat / t_line:.0f}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Per-call cost of the Python module (docs/performance.md, "Python module").

    PYTHONPATH=build/release/python python3 bench/python/bench_module.py \
        [--cpp build/release/bench/hawser_bench]

Times in-process calls with timeit (best of several repeats, CPU time per call):
- Line.solve and hawser.solve_line on the benchmark chain of bench/bench_catenary.cpp (2000 m
  of 84 mm chain, 400 m of water, friction 1), cycling through the same eight distances; with
  --cpp, the C++ benchmark of the same solves (BM_SingleSegmentEnds) is run too and the
  difference is the binding's per-call overhead (argument conversion, GIL release, the result
  object);
- a property read of a case, the stiffness, restoring, external forces and a line's
  characteristic of the shipped example, and a result's to_dict().
"""

import argparse
import json
import pathlib
import subprocess
import time
import timeit

import numpy as np

import hawser

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "semi-400m" / "case.toml"

# The chain of bench/bench_catenary.cpp's single_chain().
CHAIN_LENGTH = 2000.0  # [m]
CHAIN_WEIGHT = 1350.0  # submerged [N/m]
CHAIN_EA = 6.0e8  # [N]
CHAIN_BREAKING = 8.0e6  # [N]
FAIRLEAD_DEPTH, ANCHOR_DEPTH = 20.0, 420.0  # [m]
DISTANCES = (1750.0, 1775.0, 1800.0, 1825.0, 1850.0, 1875.0, 1900.0, 1915.0)  # [m]


def per_call(statement, calls, repeats=7):
    """Best CPU time per call [s] over `repeats` runs of `calls` calls: the process's CPU time,
    not the wall clock, so that other processes on a shared machine do not count."""
    runs = timeit.repeat(statement, number=calls, repeat=repeats, timer=time.process_time)
    return min(runs) / calls


def cpp_single_segment(bench):
    """BM_SingleSegmentEnds of the C++ benchmark: time per solve [s]."""
    done = subprocess.run([bench, "--benchmark_filter=BM_SingleSegmentEnds$",
                           "--benchmark_format=json", "--benchmark_min_time=0.5"],
                          capture_output=True, text=True, check=True)
    (run,) = json.loads(done.stdout)["benchmarks"]
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[run["time_unit"]]
    return run["cpu_time"] * unit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cpp", help="the hawser_bench executable, for the overhead")
    args = parser.parse_args()

    segments = [hawser.Segment(CHAIN_LENGTH, CHAIN_WEIGHT, CHAIN_EA, CHAIN_BREAKING)]
    cycle = iter(np.resize(DISTANCES, 10**7))

    def solve():
        return hawser.solve_line(segments, fairlead_depth=FAIRLEAD_DEPTH,
                                 anchor_depth=ANCHOR_DEPTH, horizontal_distance=next(cycle),
                                 friction=1.0)

    assert all(hawser.solve_line(segments, fairlead_depth=FAIRLEAD_DEPTH,
                                 anchor_depth=ANCHOR_DEPTH, horizontal_distance=x,
                                 friction=1.0).converged for x in DISTANCES)
    line = hawser.Line(segments, fairlead_depth=FAIRLEAD_DEPTH, anchor_depth=ANCHOR_DEPTH,
                       friction=1.0)
    case = hawser.Case.load(EXAMPLE)
    offsets = np.linspace(0.0, 30.0, 13)
    forces = hawser.forces(case)
    rows = [
        ("Line.solve(distance), single chain", per_call(lambda: line.solve(next(cycle)), 20000)),
        ("solve_line(...), single chain", per_call(solve, 20000)),
        ("Case.ata (a property read)", per_call(lambda: case.ata, 200000)),
        ("stiffness(case), 12 lines", per_call(lambda: hawser.stiffness(case), 2000)),
        ("restoring(case, 13 offsets), 12 lines",
         per_call(lambda: hawser.restoring(case, np.pi, offsets), 200)),
        ("forces(case)", per_call(lambda: hawser.forces(case), 2000)),
        ("characteristics(case, line=4)",
         per_call(lambda: hawser.characteristics(case, line=4), 200)),
        ("to_dict() of forces(case)", per_call(lambda: forces.to_dict(), 2000)),
    ]
    if args.cpp:
        cpp = cpp_single_segment(args.cpp)
        rows.append(("C++ solve_line_ends, the same solves", cpp))
        rows.append(("binding overhead per Line.solve call", rows[0][1] - cpp))
        rows.append(("binding overhead per solve_line call", rows[1][1] - cpp))
    width = max(len(name) for name, _ in rows)
    for name, seconds in rows:
        print(f"{name:<{width}}  {seconds * 1e6:10.2f} us")


if __name__ == "__main__":
    main()

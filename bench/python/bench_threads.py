#!/usr/bin/env python3
"""Speed-up of a thread pool over sea states (docs/performance.md, "Python module").

    PYTHONPATH=build/release/python python3 bench/python/bench_threads.py [--workers 2]
        [--sea-states 16] [--repeats 3]

Runs each study of the shipped example (examples/semi-400m) over the same sea states, serially
and in a concurrent.futures.ThreadPoolExecutor, and prints the best wall-clock time of
`--repeats` runs of each, the speed-up, and the machine's load average and core count at the
start and the end (a speed-up is only meaningful on cores the pool has to itself), and the
threaded run's CPU time over its wall time (above 1: the workers computed at once). Every
threaded answer is checked equal to the serial one (tests/python/test_threads.py tests that).
"""

import argparse
import concurrent.futures
import os
import pathlib
import time

import hawser

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "semi-400m" / "case.toml"


def sea_states(count):
    """`count` JONSWAP sea states about the example's storm: Hs 6 to 14 m, Tp 11 to 16 s, the
    storm's wind and current."""
    lines = []
    for k in range(count):
        f = k / max(count - 1, 1)
        hs, tp = 6.0 + 8.0 * f, 11.0 + 5.0 * f
        lines.append(f"WA JO {hs:.3f} {tp:.3f} / 3.3 / / 180 0 WI I 30 10 180 CU 1.0 180 0")
    return lines


STUDIES = {
    "equilibrium + motion + tension": lambda c: (hawser.equilibrium(c).to_dict(),
                                                 hawser.motion(c).to_dict(),
                                                 hawser.tension(c).to_dict()),
    "motion": lambda c: hawser.motion(c).to_dict(),
    "transient, 200 s (lines only)": lambda c: hawser.transient(
        c, [12], duration=200.0, tension_with_motion=False).to_dict(),
    "optimise (minimax)": lambda c: hawser.optimise(c).to_dict(),
    "forces": lambda c: hawser.forces(c).to_dict(),
}


def best_time(run, repeats):
    """The best wall-clock time [s] of `repeats` runs, the process's CPU time over wall time of
    that run (above 1: the threads computed at once, the GIL released), and the answer."""
    best, concurrency, answer = float("inf"), 0.0, None
    for _ in range(repeats):
        start, cpu = time.perf_counter(), time.process_time()
        answer = run()
        wall = time.perf_counter() - start
        if wall < best:
            best, concurrency = wall, (time.process_time() - cpu) / wall
    return best, concurrency, answer


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--sea-states", type=int, default=16)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    case = hawser.Case.load(EXAMPLE)
    cases = [case.with_environment(line) for line in sea_states(args.sea_states)]
    load_before = os.getloadavg()
    print(f"{os.cpu_count()} cores, load average {load_before[0]:.2f} (1 min) at the start; "
          f"{args.sea_states} sea states, {args.workers} workers, best of {args.repeats}")
    print(f"{'study':<32} {'serial':>10} {'threads':>10} {'speed-up':>9} {'CPU/wall':>9}")
    for name, study in STUDIES.items():
        serial, _, expected = best_time(lambda: [study(c) for c in cases], args.repeats)

        def threaded():
            with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
                return list(pool.map(study, cases))

        parallel, concurrency, answers = best_time(threaded, args.repeats)
        assert answers == expected, name
        print(f"{name:<32} {serial * 1e3:8.1f} ms {parallel * 1e3:8.1f} ms "
              f"{serial / parallel:9.2f} {concurrency:9.2f}")
    print(f"load average {os.getloadavg()[0]:.2f} (1 min) at the end")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The menu program's own cost (docs/performance.md, "Menu program"): the start-up to the first
menu (the banner, the five start-up answers, the SYSTEM menu shown, then the end of standard
input, status 2) and a macro of 1000 menu answers without analyses (DEFINE ENVIRONMENT and Return
in turn at the SYSTEM and MODIFY ENVIRONMENT menus, then Terminate). Medians over REPS runs of the
wall time and of the CPU time (user + system, from getrusage of the child).
Usage: bench/mais.py HAWSER [REPS]"""
import os, resource, statistics, subprocess, sys, tempfile, time

hawser = os.path.abspath(sys.argv[1])
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 21
PAIRS = 497  # 2 answers each, with the 6 start-up answers and Terminate: 1001 answers


def measure(stdin_text, cwd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([hawser, "/BATCH=ON"], input=stdin_text, text=True, cwd=cwd,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode, wall * 1e3, cpu * 1e3


with tempfile.TemporaryDirectory() as work:
    with open(os.path.join(work, "answers.mac"), "w") as f:
        f.write("n ' Long term simulation ?\n3\n/\nn\nbench\nmenu answers\n")
        f.write("DEFINE ENVIRONMENT ' SYSTEM\nReturn ' MODIFY ENVIRONMENT\n" * PAIRS)
        f.write("Terminate ' SYSTEM\n")
    for label, text, status in (("start-up to the first menu", "n\n3\n/\nn\nbench\nstart-up\n", 2),
                                (f"macro of {6 + 2 * PAIRS + 1} menu answers", "@DO answers\n", 0)):
        runs = [measure(text, work) for _ in range(reps)]
        assert all(r[0] == status for r in runs), [r[0] for r in runs]
        print(f"{label}: wall {statistics.median(r[1] for r in runs):.1f} ms, "
              f"CPU {statistics.median(r[2] for r in runs):.1f} ms (median of {reps})")

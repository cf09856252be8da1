"""Analyses of one case from several threads: the GIL is released while they compute, and each
answer is bit for bit the serial one (the case is immutable and the analyses keep no state)."""

import concurrent.futures
import time

import hawser

# Five sea states about the example's storm (wave Hs [m], Tp [s]), the same wind and current.
SEA_STATES = [(hs, tp) for hs, tp in ((6, 11), (8, 12), (10, 14), (12, 15), (14, 16))]


def environment(hs, tp):
    return f"WA JO {hs} {tp} / 3.3 / / 180 0 WI I 30 10 180 CU 1.0 180 0"


def study(case):
    """Equilibrium, tensions and motion of one sea state: what a design loop runs."""
    m = hawser.motion(case)
    return (hawser.equilibrium(case).to_dict(), m.to_dict(), hawser.tension(case).to_dict())


def test_a_thread_pool_over_sea_states_gives_the_serial_answers(case):
    cases = [case.with_environment(environment(hs, tp)) for hs, tp in SEA_STATES]
    start = time.perf_counter()
    serial = [study(c) for c in cases]
    serial_time = time.perf_counter() - start
    start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(study, cases))
    parallel_time = time.perf_counter() - start
    assert parallel == serial
    print(f"{len(cases)} sea states: serial {serial_time:.2f} s, 2 threads {parallel_time:.2f} s")
    # The storms differ: different answers per sea state.
    assert len({s[0]["offset"] for s in serial}) == len(SEA_STATES)


def test_python_runs_while_an_analysis_computes(case):
    """While the main thread is inside an analysis, another thread runs Python: the GIL is
    released. Held, the other thread would stand still for the whole call."""
    stamps = []
    done = False

    def count():
        while not done:
            stamps.append(time.perf_counter())

    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        counter = pool.submit(count)
        while not stamps:
            time.sleep(0.001)
        start = time.perf_counter()
        # A long run (4000 steps, some 0.1 s here): far longer than the interpreter's switch
        # interval (5 ms), so a held GIL would show as one pause as long as the call.
        hawser.transient(case, broken=[12], time_step=0.5, duration=2000.0)
        end = time.perf_counter()
        done = True
        counter.result()
    during = [start] + [s for s in stamps if start <= s <= end] + [end]
    longest_pause = max(b - a for a, b in zip(during, during[1:]))
    # Held through the call, the longest pause would be the whole call; released, the other
    # thread only waits for a core (two are shared here), far less than half of it.
    assert longest_pause < 0.5 * (end - start), (longest_pause, end - start)


def test_the_new_analyses_from_threads_give_the_serial_answers(case):
    """optimise, move, line_dynamics, forces and spectrum release the GIL too; their answers
    from a pool are the serial ones bit for bit."""
    cases = [case.with_environment(environment(hs, tp)) for hs, tp in SEA_STATES[:3]]

    def other(c):
        return (hawser.optimise(c).to_dict(), hawser.move(c, by=(5.0, 0.0, 0.0)).to_dict(),
                hawser.forces(c).to_dict(), hawser.spectrum(c).to_dict(),
                hawser.line_dynamics(c, 1, harmonic=("inline", 1.0, 10.0)).to_dict())

    serial = [other(c) for c in cases]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        assert list(pool.map(other, cases)) == serial

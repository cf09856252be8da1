// Timings of the vessel moves and of the transient after a line break (docs/performance.md):
// examples/semi-400m with its vessel in its 100-year storm, 3-DOF. The transient starts at the
// intact equilibrium, breaks the line most loaded there and runs 200 s in steps of 0.1 s
// (modified Euler; lines solved exactly, thrusters under the ATA with allocation at every
// evaluation). The winch move runs the winches of the 12 lines for a move of (5 m, -3 m, 1 deg)
// from the mooring file's position; the locked move puts the vessel there.

#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>

#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/transient.hpp"

namespace {

using namespace hawser;

struct Example {
    io::LoadedCase c;
    mooring::PositioningSystem system;
    mooring::SeaStateLoads loads;
};

Example example() {
    Example e{io::load_case(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" /
                            "case.toml"),
              {},
              {}};
    e.system = mooring::make_positioning_system(e.c.mooring, &*e.c.vessel, e.c.file.force_options);
    e.loads = mooring::SeaStateLoads(e.system, e.c.sea_state);
    return e;
}

void BM_TransientBreakMostLoaded200s(benchmark::State& state) {
    const auto e = example();
    const auto intact = mooring::find_equilibrium(e.system, e.loads);
    if (!intact.ok()) {
        state.SkipWithError("no intact equilibrium");
        return;
    }
    int most_loaded = 0;
    double largest = 0.0;
    for (const auto& l : intact.forces.mooring.lines)
        if (l.solution.fairlead_tension > largest) {
            largest = l.solution.fairlead_tension;
            most_loaded = l.number;
        }
    mooring::TransientOptions o;
    o.broken_lines = {most_loaded};
    o.integration.time_step = 0.1;
    o.integration.duration = 200.0;
    const Mat6 mass = mooring::virtual_mass(*e.c.vessel);
    int steps = 0;
    for (auto _ : state) {
        const auto r =
            mooring::simulate_transient(e.system, e.loads, mass, intact.solution.pose, o);
        if (!r.ok()) {
            state.SkipWithError(r.message.c_str());
            return;
        }
        steps = r.iterations;
        benchmark::DoNotOptimize(r.final_pose);
    }
    state.counters["steps"] = steps;
    state.counters["broken_line"] = most_loaded;
}
BENCHMARK(BM_TransientBreakMostLoaded200s)->Unit(benchmark::kMillisecond);

const Vec3 winch_move{5.0, -3.0, 0.0174533}; // 5 m north, 3 m west, 1 deg

void BM_WinchMove12Lines(benchmark::State& state) {
    const auto e = example();
    for (auto _ : state) {
        auto r = mooring::move_by_winches(
            e.system.lines, e.system.initial_pose, winch_move, e.system.positioning);
        if (!r.ok()) {
            state.SkipWithError(r.message.c_str());
            return;
        }
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_WinchMove12Lines)->Unit(benchmark::kMicrosecond);

void BM_LockedMove12Lines(benchmark::State& state) {
    const auto e = example();
    Vec6 to = e.system.initial_pose;
    to[0] += winch_move[0];
    to[1] += winch_move[1];
    to[5] += winch_move[2];
    for (auto _ : state) {
        auto r = mooring::move_with_winches_locked(
            e.system.lines, e.system.initial_pose, to, e.system.positioning);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_LockedMove12Lines)->Unit(benchmark::kMicrosecond);

} // namespace

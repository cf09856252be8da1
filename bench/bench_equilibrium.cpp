// Timings of the equilibrium of the example case (docs/performance.md): examples/semi-400m with
// its vessel, in its 100-year storm (JONSWAP Hs 10 m Tp 14 s, wind 30 m/s, current 1 m/s), the 12
// lines solved exactly at every Newton evaluation, thrusters under the ATA. From the mooring
// file's position; 3-DOF and 6-DOF.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace {

using namespace hawser;

struct Example {
    mooring::PositioningSystem system;
    mooring::SeaStateLoads loads;
};

Example example(bool six_dof) {
    const auto c = io::load_case(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                 "semi-400m" / "case.toml");
    auto options = c.file.force_options;
    options.dof = DofModel::with_six_dof(six_dof);
    Example e{mooring::make_positioning_system(c.mooring, &*c.vessel, options), {}};
    e.loads = mooring::SeaStateLoads(e.system, c.sea_state);
    return e;
}

void equilibrium(benchmark::State& state, bool six_dof) {
    const auto [system, loads] = example(six_dof);
    int iterations = 0;
    for (auto _ : state) {
        const auto e = mooring::find_equilibrium(system, loads);
        iterations = e.solution.iterations;
        benchmark::DoNotOptimize(e.solution.pose);
    }
    state.counters["newton_iterations"] = iterations;
}

void BM_EquilibriumStorm3Dof(benchmark::State& state) {
    equilibrium(state, false);
}
void BM_EquilibriumStorm6Dof(benchmark::State& state) {
    equilibrium(state, true);
}
BENCHMARK(BM_EquilibriumStorm3Dof)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EquilibriumStorm6Dof)->Unit(benchmark::kMillisecond);

} // namespace

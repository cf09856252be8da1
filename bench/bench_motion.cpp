// Timings of the motion analysis of the example case (docs/performance.md): examples/semi-400m in
// its 100-year storm about its equilibrium: WF statistics on 200 frequencies, the LF model
// linearised over 12 lines to its fixed point (Gauss–Hermite n = 2), LF responses to the drift
// and wind spectra, the extremes of the six components and of the 12 fairleads along their
// lines. 3-DOF and 6-DOF.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/motion.hpp"

namespace {

using namespace hawser;

struct Example {
    vessel::Vessel vessel;
    mooring::PositioningSystem system;
    mooring::SeaStateLoads loads;
    Vec6 mean_pose;
};

Example example(bool six_dof) {
    const auto c = io::load_case(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                 "semi-400m" / "case.toml");
    Example e{*c.vessel, {}, {}, Vec6::Zero()};
    auto options = c.file.force_options;
    options.dof = DofModel::with_six_dof(six_dof);
    e.system = mooring::make_positioning_system(c.mooring, &e.vessel, options);
    e.loads = mooring::SeaStateLoads(e.system, c.sea_state);
    e.mean_pose = mooring::find_equilibrium(e.system, e.loads).solution.pose;
    return e;
}

void motion(benchmark::State& state, bool six_dof, bool with_equilibrium) {
    const Example e = example(six_dof);
    int iterations = 0;
    for (auto _ : state) {
        Vec6 pose = e.mean_pose;
        if (with_equilibrium) pose = mooring::find_equilibrium(e.system, e.loads).solution.pose;
        const auto m = response::motion_analysis(e.system, e.loads, e.vessel, pose);
        iterations = m.lf ? m.lf->iterations : -1;
        benchmark::DoNotOptimize(m.components);
    }
    state.counters["lf_iterations"] = iterations;
}

void BM_MotionStorm3Dof(benchmark::State& state) {
    motion(state, false, state.range(0) != 0);
}
void BM_MotionStorm6Dof(benchmark::State& state) {
    motion(state, true, state.range(0) != 0);
}
BENCHMARK(BM_MotionStorm3Dof)
    ->ArgName("with_equilibrium")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionStorm6Dof)
    ->ArgName("with_equilibrium")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

} // namespace

// Timings of the line tensions of the example case on top of its motion analysis
// (docs/performance.md): examples/semi-400m in its 100-year storm, 3-DOF, every one of the 12
// lines quasi-statically (15 line solves each), and with the simplified dynamic model where it
// applies (7 lines, SAM at both sides' WF base; the others quasi-static), and with the
// finite-element line model (11 lines with a make-up, each re-solved by the FEM statics at both
// sides' WF base and its stochastically linearised dynamics over the 200-point WF grid, the
// modified extreme's second run included; line 8, a direct table, quasi-static). The argument
// is the number of threads the lines are spread over (oneTBB). The *Spectra variants also keep
// the tension spectra (TensionOptions::spectra, docs/theory/fatigue.md).

#include <filesystem>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/motion.hpp"
#include "hawser/tension/line_tension.hpp"

namespace {

using namespace hawser;

struct Example {
    io::LoadedCase parts;
    mooring::PositioningSystem system;
    response::MotionResult motion;
};

const Example& example() {
    static const Example e = [] {
        Example x;
        x.parts = io::load_case(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                "semi-400m" / "case.toml");
        x.system = mooring::make_positioning_system(
            x.parts.mooring, &*x.parts.vessel, x.parts.file.force_options);
        const mooring::SeaStateLoads loads(x.system, x.parts.sea_state);
        const Vec6 pose = mooring::find_equilibrium(x.system, loads).solution.pose;
        x.motion = response::motion_analysis(x.system, loads, *x.parts.vessel, pose);
        return x;
    }();
    return e;
}

void tensions(benchmark::State& state, tension::TensionMethod method, bool spectra = false) {
    const Example& e = example();
    tension::TensionOptions options = e.parts.file.tension_options;
    options.method = method;
    options.spectra = spectra;
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        const auto r =
            tension::line_tensions(e.system, e.parts.mooring.characteristics, e.motion, options);
        benchmark::DoNotOptimize(r.lines.data());
    }
}

void BM_TensionsQuasiStatic12Lines(benchmark::State& state) {
    tensions(state, tension::TensionMethod::quasi_static);
}
void BM_TensionsSam12Lines(benchmark::State& state) {
    tensions(state, tension::TensionMethod::sam);
}
void BM_TensionsFem12Lines(benchmark::State& state) {
    tensions(state, tension::TensionMethod::fem);
}
// The same with the tension spectra fatigue needs (TensionOptions::spectra): the cost of the
// LF and WF motion spectra along each line and of their moments.
void BM_TensionsQuasiStatic12LinesSpectra(benchmark::State& state) {
    tensions(state, tension::TensionMethod::quasi_static, true);
}
void BM_TensionsSam12LinesSpectra(benchmark::State& state) {
    tensions(state, tension::TensionMethod::sam, true);
}
BENCHMARK(BM_TensionsQuasiStatic12Lines)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TensionsSam12Lines)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TensionsFem12Lines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TensionsQuasiStatic12LinesSpectra)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TensionsSam12LinesSpectra)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

} // namespace

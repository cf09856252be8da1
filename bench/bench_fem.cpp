// Timing of the finite-element line statics (docs/performance.md, "Finite-element line
// statics"): the example's chain-wire-chain line (examples/semi-400m/mooring.mim, line
// characteristic 1; fairlead 20 m and anchor 400 m deep, 1250 kN pretension, no seabed friction)
// with 50 bars (the argument 0) or bars of at most 2 m (900 bars, argument 1), in still water and
// in a 1 m/s current across the line; the catenary's shape it starts from included. And the
// frequency-domain dynamics of the same 50-bar line (docs/performance.md, "Finite-element line
// dynamics"): the storm's fairlead motion along the top tangent (std 1.5 m, Pierson-Moskowitz
// shape peaking at 0.55 rad/s) on 200 frequencies, the drag linearised to its fixed point.

#include <cmath>

#include <benchmark/benchmark.h>

#include "hawser/line/fem_statics.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/fem_line.hpp"
#include "support/sam_line.hpp"

namespace {

using namespace hawser;

constexpr double pretension = 1.25e6; // [N]
constexpr double cross_current = 1.0; // [m/s]

line::LineModel meshed_model(bool fine) {
    line::LineCharacteristic c = test::example_sam_characteristic();
    c.friction = 0.0;
    // 50 bars in all: 19, 27 and 4 by length; or at most 2 m each.
    const int coarse[] = {19, 27, 4};
    for (std::size_t k = 0; k < c.segments.size(); ++k)
        c.segments[k].elements =
            fine ? static_cast<int>(std::ceil(c.segments[k].length / 2.0)) : coarse[k];
    return line::make_line_model(c, {});
}

void fem_statics(benchmark::State& state, bool current) {
    const line::LineModel model = meshed_model(state.range(0) == 1);
    line::FemLineInput input;
    input.model = &model;
    input.ends = test::ends_at_tension(model, pretension);
    if (current) {
        for (const auto& s : test::example_sam_characteristic().segments)
            input.drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
        input.current = [](double) { return Vec3(0.0, cross_current, 0.0); };
    }
    const auto check = line::solve_fem_line(input);
    if (!check.ok()) {
        state.SkipWithError(check.message.c_str());
        return;
    }
    for (auto _ : state) {
        const auto s = line::solve_fem_line(input);
        benchmark::DoNotOptimize(s.fairlead_tension);
    }
}

void BM_FemStaticsStillWater(benchmark::State& state) {
    fem_statics(state, false);
}
void BM_FemStaticsCrossCurrent(benchmark::State& state) {
    fem_statics(state, true);
}
BENCHMARK(BM_FemStaticsStillWater)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FemStaticsCrossCurrent)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_FemDynamicsSpectral200(benchmark::State& state) {
    const auto line = test::example_fem_line();
    if (!line.statics.ok()) {
        state.SkipWithError(line.statics.message.c_str());
        return;
    }
    linedyn::FemSpectralExcitation x;
    x.omega = test::frequency_grid(0.2, 2.0, 200);
    x.wave_spectrum = test::pm_motion_spectrum(x.omega, 1.5, 0.55);
    x.fairlead_rao.assign(x.omega.size(), line.dynamics.top_tangent.cast<linedyn::Complex>());
    int iterations = 0;
    for (auto _ : state) {
        const auto r = linedyn::fem_spectral_response(line.dynamics, x);
        iterations = r.iterations;
        benchmark::DoNotOptimize(r.tension_std.data());
    }
    state.counters["iterations"] = iterations;
}
BENCHMARK(BM_FemDynamicsSpectral200)->Unit(benchmark::kMillisecond);

/// As the positioning system solves a line while it iterates: from the solution with the
/// fairlead 1 m away (along and across the line), in the cross current.
void BM_FemStaticsWarmStart(benchmark::State& state) {
    const line::LineModel model = meshed_model(state.range(0) == 1);
    line::FemLineInput input;
    input.model = &model;
    input.ends = test::ends_at_tension(model, pretension);
    for (const auto& s : test::example_sam_characteristic().segments)
        input.drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
    input.current = [](double) { return Vec3(0.0, cross_current, 0.0); };
    const auto previous = line::solve_fem_line(input);
    if (!previous.ok()) {
        state.SkipWithError(previous.message.c_str());
        return;
    }
    input.ends.horizontal_distance += 1.0;
    input.transverse_offset = 1.0;
    input.start = &previous;
    for (auto _ : state) {
        const auto s = line::solve_fem_line(input);
        benchmark::DoNotOptimize(s.fairlead_tension);
    }
}

/// The tension-given problem (BVP 1) at the pretension in the cross current, cold.
void BM_FemStaticsTensionGiven(benchmark::State& state) {
    const line::LineModel model = meshed_model(state.range(0) == 1);
    line::FemLineInput input;
    input.model = &model;
    input.ends = test::ends_at_tension(model, pretension);
    for (const auto& s : test::example_sam_characteristic().segments)
        input.drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
    input.current = [](double) { return Vec3(0.0, cross_current, 0.0); };
    for (auto _ : state) {
        const auto s = line::solve_fem_line_tension(input, pretension);
        benchmark::DoNotOptimize(s.fairlead_tension);
    }
}
BENCHMARK(BM_FemStaticsWarmStart)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FemStaticsTensionGiven)->Arg(0)->Unit(benchmark::kMicrosecond);

} // namespace

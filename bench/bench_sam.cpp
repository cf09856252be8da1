// Timing of the SAM line dynamics (docs/performance.md, "SAM line dynamics"): one
// sam_dynamic_tension of the example's chain-wire-chain line (examples/semi-400m/mooring.mim,
// line characteristic 1: chain 700 m, wire 950 m, chain 150 m; fairlead 20 m and anchor 400 m
// deep, 1250 kN pretension) on a 200-point grid of a storm's fairlead motion (std 1.5 m along
// the top tangent, Pierson-Moskowitz shape peaking at 0.55 rad/s): three line solves and their
// profiles, the mode-shape integrals, the fixed point of the linearised drag and the statistics.
// The line and the spectrum are the tests' (tests/support/sam_line.hpp).

#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>

#include "hawser/linedyn/sam.hpp"

#include "support/sam_line.hpp"

namespace {

using namespace hawser;

constexpr double pretension = 1.25e6;   // [N]
constexpr double motion_std = 1.5;      // [m]
constexpr double peak_frequency = 0.55; // [rad/s]
constexpr std::size_t grid_points = 200;
constexpr double omega_first = 0.2; // [rad/s]
constexpr double omega_last = 2.0;  // [rad/s]

void BM_SamDynamicTension(benchmark::State& state) {
    const line::LineCharacteristic c = test::example_sam_characteristic();
    const auto model = line::make_line_model(c, {});
    const line::LineEnds base = test::ends_at_tension(model, pretension);
    const std::vector<double> omega = test::frequency_grid(omega_first, omega_last, grid_points);
    const std::vector<double> spectrum =
        test::pm_motion_spectrum(omega, motion_std, peak_frequency);
    const auto check = linedyn::sam_dynamic_tension(c, model, base, omega, spectrum);
    if (!check.ok()) {
        state.SkipWithError(check.message.c_str());
        return;
    }
    for (auto _ : state) {
        auto r = linedyn::sam_dynamic_tension(c, model, base, omega, spectrum);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_SamDynamicTension)->Unit(benchmark::kMicrosecond);

} // namespace

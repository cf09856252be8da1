// Timing of the SAM line dynamics (docs/performance.md, "SAM line dynamics"): one
// sam_dynamic_tension of the example's chain-wire-chain line (examples/semi-400m/mooring.mim,
// line characteristic 1: chain 700 m, wire 950 m, chain 150 m; fairlead 20 m and anchor 400 m
// deep, 1250 kN pretension) on a 200-point grid of a storm's fairlead motion (std 1.5 m along
// the top tangent, Pierson-Moskowitz shape peaking at 0.55 rad/s): three line solves and their
// profiles, the mode-shape integrals, the fixed point of the linearised drag and the statistics.

#include <cmath>
#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>

#include "hawser/line/catenary.hpp"
#include "hawser/line/line_type.hpp"
#include "hawser/linedyn/sam.hpp"

namespace {

using namespace hawser;

line::Segment segment(double length,
                      double dia,
                      double emod,
                      double emfact,
                      double w,
                      double watfac,
                      double cdn,
                      double cdl) {
    line::Segment s;
    s.elements = 10;
    s.length = length;
    s.breaking_strength = 8.0e6;
    s.diameter = dia;
    s.modulus = emod;
    s.elasticity_factor = emfact;
    s.w = w;
    s.weight_ratio = watfac;
    s.drag_normal = cdn;
    s.drag_longitudinal = cdl;
    return s;
}

constexpr double fairlead_depth = 20.0; // [m]
constexpr double anchor_depth = 400.0;  // [m]
constexpr double pretension = 1.25e6;   // [N]
constexpr double motion_std = 1.5;      // [m]
constexpr double peak_frequency = 0.55; // [rad/s]
constexpr std::size_t grid_points = 200;
constexpr double omega_first = 0.2; // [rad/s]
constexpr double omega_last = 2.0;  // [rad/s]

void BM_SamDynamicTension(benchmark::State& state) {
    line::LineCharacteristic c;
    c.segments = {segment(700.0, 0.092, 5.437e10, 2.0, 1437.5, 0.87, 2.4, 0.37),
                  segment(950.0, 0.100, 5.144e10, 1.0, 317.0, 0.81, 1.2, 0.01),
                  segment(150.0, 0.092, 5.437e10, 2.0, 1437.5, 0.87, 2.4, 0.37)};
    c.friction = 1.0;
    const auto model = line::make_line_model(c, {});
    const auto at_pretension =
        line::solve_line_tension(model, pretension, fairlead_depth, anchor_depth);
    const line::LineEnds base{at_pretension.horizontal_distance, fairlead_depth, anchor_depth};
    std::vector<double> omega(grid_points);
    std::vector<double> spectrum(grid_points);
    for (std::size_t i = 0; i < grid_points; ++i) {
        omega[i] = omega_first + (omega_last - omega_first) * static_cast<double>(i) /
                                     static_cast<double>(grid_points - 1);
        const double r4 = std::pow(peak_frequency / omega[i], 4);
        spectrum[i] = 5.0 * motion_std * motion_std * r4 / omega[i] * std::exp(-1.25 * r4);
    }
    const auto check = linedyn::sam_dynamic_tension(c, model, base, omega, spectrum);
    if (!at_pretension.ok() || !check.ok()) {
        state.SkipWithError((at_pretension.message + " / " + check.message).c_str());
        return;
    }
    for (auto _ : state) {
        auto r = linedyn::sam_dynamic_tension(c, model, base, omega, spectrum);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_SamDynamicTension)->Unit(benchmark::kMicrosecond);

} // namespace

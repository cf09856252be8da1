// Timings of the positioning-system force (docs/performance.md): the force, moment and stiffness
// of the 12 lines of examples/semi-400m on the vessel, 3-DOF and 6-DOF. The example's lines are
// composite chain-wire-chain (with a buoy or a depth-dependent clump on some), polyester with a
// non-linear stress-strain curve on a sloping seabed, and one direct-table line. Each benchmark
// cycles through 8 poses around the initial one (offsets up to 20 m, yaw up to 3 deg, and in
// 6-DOF heave, roll and pitch), so that successive evaluations solve different lines; the time
// is per evaluation of all 12 lines.

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/positioning.hpp"

namespace {

using namespace hawser;

std::vector<mooring::LineState> example_lines(Vec6& initial) {
    const auto system = io::read_mooring_file(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                              "examples" / "semi-400m" / "mooring.mim");
    initial = mooring::initial_pose(system);
    return mooring::initialise_lines(system);
}

std::array<Vec6, 8> poses(const Vec6& initial) {
    std::array<Vec6, 8> result;
    for (std::size_t k = 0; k < result.size(); ++k) {
        const double a = 0.25 * std::numbers::pi * static_cast<double>(k);
        Vec6 d;
        d << 20.0 * std::cos(a), 20.0 * std::sin(a), 1.5 * std::sin(a), 0.02 * std::cos(a),
            -0.02 * std::sin(a), 0.05 * std::sin(2.0 * a);
        result[k] = initial + d;
    }
    return result;
}

void force_and_stiffness(benchmark::State& state, bool six_dof) {
    Vec6 initial;
    const auto lines = example_lines(initial);
    const auto cases = poses(initial);
    mooring::PositioningOptions options;
    options.dof = DofModel::with_six_dof(six_dof);
    for (const auto& pose : cases) { // every case must solve, or the timing means nothing
        const auto f = mooring::mooring_force(lines, pose, options);
        if (!f.ok()) {
            state.SkipWithError(f.message.c_str());
            return;
        }
    }
    std::size_t i = 0;
    for (auto _ : state) {
        auto f = mooring::mooring_force(lines, cases[i], options);
        benchmark::DoNotOptimize(f);
        i = (i + 1) % cases.size();
    }
}

void BM_MooringForce12Lines3Dof(benchmark::State& state) {
    force_and_stiffness(state, false);
}
BENCHMARK(BM_MooringForce12Lines3Dof)->Unit(benchmark::kMicrosecond);

void BM_MooringForce12Lines6Dof(benchmark::State& state) {
    force_and_stiffness(state, true);
}
BENCHMARK(BM_MooringForce12Lines6Dof)->Unit(benchmark::kMicrosecond);

} // namespace

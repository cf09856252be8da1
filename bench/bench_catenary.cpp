// Timings of the catenary solver (docs/performance.md): the two boundary-value problems on a
// single chain and on a 4-segment composite line, and a 40-point line characteristic.
// Each benchmark cycles through several end positions or tensions, so that successive solves
// start from different states; the time reported is per solve (per table for the
// characteristic).

#include <array>
#include <cstddef>
#include <string>

#include <benchmark/benchmark.h>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"

namespace {

using namespace hawser::line;

CatenarySegment segment(double length, double w, double EA) {
    CatenarySegment s;
    s.length = length;
    s.w = w;
    s.elasticity = Elasticity::linear(EA);
    s.breaking_strength = 8.0e6;
    s.elements = 10;
    return s;
}

constexpr double chain_w = 1350.0; // 84 mm studless chain, submerged [N/m]
constexpr double chain_EA = 6.0e8; // [N]
constexpr double wire_w = 380.0;   // spiral strand wire, submerged [N/m]
constexpr double wire_EA = 7.5e8;  // [N]
constexpr double fairlead_depth = 20.0;
constexpr double anchor_depth = 420.0; // 400 m below the fairlead

// 2000 m of chain on a seabed with friction 1.
LineModel single_chain() {
    LineModel m;
    m.segments.push_back(segment(2000.0, chain_w, chain_EA));
    m.friction = 1.0;
    return m;
}

// Anchor chain 300 m, wire 2 x 600 m, top chain 200 m; optionally a 100 kN buoy at the joint of
// the two wire pieces (the lower end of segment 3).
LineModel composite(bool with_buoy) {
    LineModel m;
    m.segments.push_back(segment(300.0, chain_w, chain_EA));
    m.segments.push_back(segment(600.0, wire_w, wire_EA));
    m.segments.push_back(segment(600.0, wire_w, wire_EA));
    m.segments.push_back(segment(200.0, chain_w, chain_EA));
    if (with_buoy) {
        Buoy buoy;
        buoy.number = 1;
        buoy.force = {{0.0, -1.0e5}}; // constant net uplift [N]
        m.segments[2].load = buoy;
    }
    m.friction = 1.0;
    return m;
}

// Horizontal distances from slack-ish to taut, all with part of the line on the seabed.
constexpr std::array<double, 8> chain_distances = {
    1750.0, 1775.0, 1800.0, 1825.0, 1850.0, 1875.0, 1900.0, 1915.0};
constexpr std::array<double, 8> composite_distances = {
    1500.0, 1520.0, 1540.0, 1560.0, 1580.0, 1600.0, 1610.0, 1620.0};
constexpr std::array<double, 8> chain_tensions = {
    0.8e6, 1.0e6, 1.25e6, 1.5e6, 1.75e6, 2.0e6, 2.5e6, 3.0e6}; // [N]

template <std::size_t n>
void solve_ends(benchmark::State& state, const LineModel& line, const std::array<double, n>& xs) {
    for (const double x : xs) { // every case must solve, or the timing means nothing
        const auto s = solve_line_ends(line, {x, fairlead_depth, anchor_depth});
        if (!s.ok()) {
            state.SkipWithError(("x = " + std::to_string(x) + ": " + s.message).c_str());
            return;
        }
    }
    std::size_t i = 0;
    for (auto _ : state) {
        auto s = solve_line_ends(line, {xs[i], fairlead_depth, anchor_depth});
        benchmark::DoNotOptimize(s);
        i = (i + 1) % n;
    }
}

void BM_SingleSegmentEnds(benchmark::State& state) {
    solve_ends(state, single_chain(), chain_distances);
}
BENCHMARK(BM_SingleSegmentEnds);

void BM_FourSegmentEnds(benchmark::State& state) {
    solve_ends(state, composite(state.range(0) != 0), composite_distances);
}
BENCHMARK(BM_FourSegmentEnds)->ArgName("buoy")->Arg(0)->Arg(1);

void BM_SingleSegmentTension(benchmark::State& state) {
    const auto line = single_chain();
    for (const double t : chain_tensions) {
        const auto s = solve_line_tension(line, t, fairlead_depth, anchor_depth);
        if (!s.ok()) {
            state.SkipWithError(("T = " + std::to_string(t) + ": " + s.message).c_str());
            return;
        }
    }
    std::size_t i = 0;
    for (auto _ : state) {
        auto s = solve_line_tension(line, chain_tensions[i], fairlead_depth, anchor_depth);
        benchmark::DoNotOptimize(s);
        i = (i + 1) % chain_tensions.size();
    }
}
BENCHMARK(BM_SingleSegmentTension);

// A 40-point characteristic, 1 level, up to TMAX = 3 MN; arg 0 = the single chain, 1 = the
// 4-segment line without buoy.
void BM_Characteristic40(benchmark::State& state) {
    const auto line = state.range(0) == 0 ? single_chain() : composite(false);
    constexpr int points = 40;
    constexpr double max_tension = 3.0e6;
    const auto check =
        compute_characteristic(line, fairlead_depth, anchor_depth, points, max_tension, 1);
    if (!check.ok()) {
        state.SkipWithError(check.message.c_str());
        return;
    }
    for (auto _ : state) {
        auto c = compute_characteristic(line, fairlead_depth, anchor_depth, points, max_tension, 1);
        benchmark::DoNotOptimize(c);
    }
}
BENCHMARK(BM_Characteristic40)->ArgName("composite")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

} // namespace

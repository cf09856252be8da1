// Timings of the design assessment of the example case (docs/performance.md): examples/semi-400m
// in its 100-year storm, 3-DOF, quasi-static tensions, every heading's intact, 12 damaged and 12
// transient conditions. The arguments are the number of headings and of threads. Wall time is
// what counts here (the conditions run in parallel): use --benchmark_min_time with real time.

#include <filesystem>
#include <numbers>

#include <benchmark/benchmark.h>

#include "hawser/analysis/assess.hpp"

namespace {

using namespace hawser;

const analysis::Case& assess_example() {
    static const analysis::Case c = analysis::Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                                         "examples" / "semi-400m" / "case.toml");
    return c;
}

void BM_AssessExample(benchmark::State& state) {
    const auto& c = assess_example();
    analysis::AssessRequest request;
    const auto headings = static_cast<int>(state.range(0));
    for (int k = 0; k < headings; ++k)
        request.headings.push_back(2.0 * std::numbers::pi * k / headings);
    request.threads = static_cast<int>(state.range(1));
    for (auto _ : state) {
        const auto r = analysis::assess(c, request);
        benchmark::DoNotOptimize(r.conditions.data());
    }
}

// 1 heading (25 analyses) to 24 headings (600 analyses), on 1 and 2 threads.
BENCHMARK(BM_AssessExample)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({24, 1})
    ->Args({24, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

} // namespace

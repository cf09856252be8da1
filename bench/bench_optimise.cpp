// Timings of the tension optimisation (docs/performance.md, "Tension optimisation"): one LP of
// the minimax (12 lines, Clp's dual simplex), the whole minimax of the example case (equilibrium,
// characteristics, sequential LP, winch changes on the lines, new equilibrium) without and with
// a dynamic offset, and the least squares.

#include <cmath>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "hawser/analysis/optimise.hpp"

namespace {

using namespace hawser;

const analysis::Case& bench_optimise_case() {
    static const analysis::Case c = analysis::Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                                         "examples" / "semi-400m" / "case.toml");
    return c;
}

void BM_MinimaxLp12Lines(benchmark::State& state) {
    mooring::MinimaxLp lp;
    constexpr int n = 12;
    lp.columns.resize(3, n);
    lp.constant = Eigen::VectorXd::Zero(n);
    lp.slope = Eigen::VectorXd::Ones(n);
    lp.lower = Eigen::VectorXd::Constant(n, 300e3);
    lp.upper = Eigen::VectorXd::Constant(n, 5000e3);
    for (int j = 0; j < n; ++j) {
        const double a = 2.0 * M_PI * (j / 3 + 0.125) / 4.0 + 0.08 * (j % 3 - 1);
        const Vec2 e(std::cos(a), std::sin(a));
        const Vec2 r(j % 4 < 2 ? 31.0 : -31.0, j % 2 ? 40.5 : -40.5);
        lp.columns.col(j) = Vec3(e.x(), e.y(), r.x() * e.y() - r.y() * e.x());
    }
    lp.required = Vec3(2900e3, -1500e3, -2200e3);
    lp.force_scale = 5000e3;
    lp.length_scale = 50.0;
    for (auto _ : state) {
        const auto r = mooring::solve_minimax_lp(lp);
        if (!r.ok()) state.SkipWithError(r.message.c_str());
        benchmark::DoNotOptimize(r.largest);
    }
}
BENCHMARK(BM_MinimaxLp12Lines)->Unit(benchmark::kMicrosecond);

void optimise_example(benchmark::State& state, const analysis::OptimiseRequest& request) {
    const analysis::Case& c = bench_optimise_case();
    int lps = 0;
    for (auto _ : state) {
        const auto r = analysis::optimise(c, request);
        if (!r.ok()) state.SkipWithError(r.message.c_str());
        if (r.minimax) lps = r.minimax->iterations;
        benchmark::DoNotOptimize(r.largest_after);
    }
    state.counters["lp_solves"] = lps;
}

void BM_OptimiseMinimaxExample(benchmark::State& state) {
    optimise_example(state, {});
}
void BM_OptimiseMinimaxOffsetExample(benchmark::State& state) {
    analysis::OptimiseRequest q;
    q.offset = Vec2(10.0, 0.0);
    optimise_example(state, q);
}
void BM_OptimiseLeastSquaresExample(benchmark::State& state) {
    analysis::OptimiseRequest q;
    q.method = analysis::OptimiseMethod::least_squares;
    optimise_example(state, q);
}
BENCHMARK(BM_OptimiseMinimaxExample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimiseMinimaxOffsetExample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimiseLeastSquaresExample)->Unit(benchmark::kMillisecond);

} // namespace

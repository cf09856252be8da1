// The drag-based extremes of the SAM dynamic tension (manual 2.6.3.1.2, eqs. 2.87-2.91;
// docs/theory/line-dynamics.md, "SAM extreme"): hand values of (2.90) on both branches, the
// branch point, the Rayleigh limit k = 0, the pure-drag limit, and the expected value and
// quantile of the largest against an independent integration of F^N.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/response/extremes.hpp"
#include "hawser/tension/sam_extreme.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::tension {
namespace {

using response::ExtremeStatistic;
using test::is_close;

constexpr double sigma_td = 1.0e5; // [N]

/// The drag c_Q that gives the drag parameter k with sigma_u' = 1 m/s: from (2.87), (2.89),
/// sigma_v = sigma_TD / sqrt(1 + 3k^2) and c_Q sigma_u'^2 = k sigma_v.
double drag_for(double k) {
    return k * sigma_td / std::sqrt(1.0 + 3.0 * k * k);
}

/// (2.88) written out again, independently of the library.
double peak_cdf(double k, double q) {
    if (k == 0.0) return 1.0 - std::exp(-q * q / 2.0);
    const double q0 = 1.0 / (2.0 * k * std::sqrt(3.0 * k * k + 1.0));
    if (q <= q0) return 1.0 - std::exp(-(3.0 * k * k + 1.0) * q * q / 2.0);
    return 1.0 - std::exp(-std::sqrt(3.0 * k * k + 1.0) / (2.0 * k) * (q - q0 / 2.0));
}

/// int_0^inf (1 - F^N) dq by the trapezoidal rule on a fine grid up to where F^N = 1.
double brute_force_expected(double k, double n) {
    constexpr double step = 1e-4;
    constexpr double end = 40.0; // 1 - F^N < 1e-15 well before, for the N and k used here
    double sum = 0.0;
    double previous = 1.0;
    for (double q = step; q <= end; q += step) {
        const double current = 1.0 - std::pow(peak_cdf(k, q), n);
        sum += 0.5 * (previous + current) * step;
        previous = current;
    }
    return sum;
}

TEST(SamExtreme, MostProbableMatchesHandValuesOnBothBranches) {
    // k = 0.1, N = 1000 < exp(1/(8k^2)) - 1 = 268336: sqrt(2 ln(1001) / 1.03).
    const auto small = drag_peak_distribution(sigma_td, drag_for(0.1), 1.0);
    EXPECT_TRUE(is_close(small.k, 0.1, 1e-14, 0.0));
    EXPECT_TRUE(is_close(small.q0, 4.926646390821466, 1e-14, 0.0));
    EXPECT_TRUE(is_close(most_probable_largest(small, 1000.0), 3.6626572080817295, 1e-14, 0.0));
    // k = 0.5, N = 1000 > exp(1/2) - 1: (1 + 8k^2 ln 1001) / (4k sqrt(3k^2 + 1)).
    const auto large = drag_peak_distribution(sigma_td, drag_for(0.5), 1.0);
    EXPECT_TRUE(is_close(most_probable_largest(large, 1000.0), 5.600492191636941, 1e-14, 0.0));
    // Through the result: sigma_TD times q, with N = T sigma_TD' / (2 pi sigma_TD).
    response::StatisticalParameters p;
    p.statistic = ExtremeStatistic::most_probable;
    const double sigma_dot = 1000.0 * 2.0 * std::numbers::pi * sigma_td / p.duration;
    const auto e = sam_extreme_tension(
        sigma_td, sigma_dot, drag_for(0.5), 1.0, WfTensionExtremes::non_rayleigh, p);
    ASSERT_TRUE(e.ok()) << e.message;
    EXPECT_TRUE(is_close(e.cycles, 1000.0, 1e-13, 0.0));
    EXPECT_TRUE(is_close(e.value, sigma_td * 5.600492191636941, 1e-13, 0.0));
    EXPECT_EQ(e.method, WfTensionExtremes::non_rayleigh);
}

TEST(SamExtreme, TheTwoBranchesMeetAtTheBranchPoint) {
    const auto d = drag_peak_distribution(sigma_td, drag_for(0.3), 1.0);
    const double n_branch = std::exp(1.0 / (8.0 * 0.3 * 0.3)) - 1.0;
    const double first = std::sqrt(2.0 * std::log1p(n_branch) / (3.0 * 0.09 + 1.0));
    const double second =
        (1.0 + 8.0 * 0.09 * std::log1p(n_branch)) / (4.0 * 0.3 * std::sqrt(3.0 * 0.09 + 1.0));
    EXPECT_TRUE(is_close(first, d.q0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(second, d.q0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(most_probable_largest(d, n_branch), d.q0, 1e-14, 0.0));
    // F is continuous there, and so is its inverse.
    EXPECT_TRUE(is_close(d.cdf(d.q0 * (1 - 1e-12)), d.cdf(d.q0 * (1 + 1e-12)), 1e-11, 0.0));
    EXPECT_TRUE(is_close(d.cdf(d.q0), peak_cdf(0.3, d.q0), 1e-14, 0.0));
}

TEST(SamExtreme, WithoutDragThePeaksAreRayleigh) {
    const auto d = drag_peak_distribution(sigma_td, 0.0, 1.0);
    EXPECT_EQ(d.k, 0.0);
    EXPECT_TRUE(std::isinf(d.q0));
    for (const double n : {10.0, 1000.0, 1.0e5}) {
        // (2.90) with k = 0 is Rayleigh's most probable with N + 1 peaks ...
        EXPECT_TRUE(is_close(most_probable_largest(d, n),
                             response::most_probable_largest(1.0, n + 1.0),
                             1e-14,
                             0.0));
        // ... and the quantile of F^N is the exact Rayleigh quantile of (2.54).
        EXPECT_TRUE(is_close(
            quantile_largest(d, n, 0.9), response::quantile_largest(1.0, n, 0.9), 1e-14, 0.0));
    }
}

TEST(SamExtreme, ExpectedAndQuantileAgreeWithAnIntegrationOfTheLargestsDistribution) {
    for (const double k : {0.0, 0.1, 0.5, 2.0}) {
        const auto d = drag_peak_distribution(sigma_td, drag_for(k), 1.0);
        for (const double n : {5.0, 1000.0}) {
            // The trapezoid with step 1e-4 on a smooth integrand (a kink at q0) errs by ~1e-8.
            EXPECT_TRUE(is_close(expected_largest(d, n), brute_force_expected(k, n), 1e-7, 0.0))
                << "k " << k << ", N " << n;
            for (const double q : {0.1, 0.5, 0.9, 0.99}) {
                const double x = quantile_largest(d, n, q);
                // P(max <= x) = F(x)^N = q, with the test's own F.
                EXPECT_TRUE(is_close(std::pow(peak_cdf(k, x), n), q, 1e-12, 0.0))
                    << "k " << k << ", N " << n << ", q " << q;
            }
        }
    }
}

TEST(SamExtreme, StrongDragUsesThePureDragLimit) {
    // 3 (c_Q sigma_u'^2)^2 >= sigma_TD^2: (2.87) leaves no variance for v.
    const double drag = sigma_td / std::sqrt(3.0);
    const auto d = drag_peak_distribution(sigma_td, drag, 1.0);
    EXPECT_TRUE(d.pure_drag);
    EXPECT_EQ(d.q0, 0.0);
    EXPECT_TRUE(is_close(
        most_probable_largest(d, 1000.0), 2.0 * std::log(1001.0) / std::sqrt(3.0), 1e-14, 0.0));
    // Just above the threshold (sigma_v^2 = 2e-6 sigma_TD^2): the closed form, k ~ 400.
    const double near = std::sqrt((1.0 - 2.0e-6) / 3.0) * sigma_td;
    const auto d_near = drag_peak_distribution(sigma_td, near, 1.0);
    EXPECT_FALSE(d_near.pure_drag);
    EXPECT_TRUE(is_close(
        most_probable_largest(d_near, 1000.0), most_probable_largest(d, 1000.0), 1e-3, 0.0));
}

TEST(SamExtreme, TheRayleighOptionIsTheWaveFrequencyMotionsFormula) {
    response::StatisticalParameters p; // 3 h, expected
    const double sigma_dot = 0.6 * sigma_td;
    const auto e = sam_extreme_tension(
        sigma_td, sigma_dot, drag_for(0.5), 1.0, WfTensionExtremes::rayleigh, p);
    const auto r = response::rayleigh_extreme_from_deviations(sigma_td, sigma_dot, p);
    EXPECT_EQ(e.value, r.value);
    EXPECT_EQ(e.cycles, r.cycles);
    EXPECT_EQ(e.method, WfTensionExtremes::rayleigh);
    EXPECT_TRUE(is_close(e.k, 0.5, 1e-14, 0.0)); // given for information
    // Drag makes the largest peak larger than Rayleigh's for the same sigma_TD.
    const auto n = sam_extreme_tension(
        sigma_td, sigma_dot, drag_for(0.5), 1.0, WfTensionExtremes::non_rayleigh, p);
    EXPECT_GT(n.value, e.value);
    EXPECT_EQ(to_string(WfTensionExtremes::non_rayleigh), "non-Rayleigh");
}

TEST(SamExtreme, StatusesForNoResponseAndFewPeaks) {
    response::StatisticalParameters p;
    const auto none = sam_extreme_tension(0.0, 0.0, 1.0, 1.0, WfTensionExtremes::non_rayleigh, p);
    EXPECT_EQ(none.status, response::ExtremeStatus::no_response);
    EXPECT_EQ(none.value, 0.0);
    p.duration = 10.0; // 0.5 peaks at a 20 s period
    const double sigma_dot = 2.0 * std::numbers::pi * sigma_td / 20.0;
    const auto few = sam_extreme_tension(
        sigma_td, sigma_dot, drag_for(0.5), 1.0, WfTensionExtremes::non_rayleigh, p);
    EXPECT_EQ(few.status, response::ExtremeStatus::few_cycles);
    EXPECT_TRUE(is_close(few.cycles, 0.5, 1e-14, 0.0));
    EXPECT_GT(few.value, 0.0);
    EXPECT_NE(few.message.find("0.5"), std::string::npos) << few.message;
}

TEST(SamExtreme, RejectsBadInput) {
    EXPECT_TRUE(test::throws_input_error([] { (void)drag_peak_distribution(-1.0, 0.0, 0.0); },
                                         "drag_peak_distribution(sigma_td)"));
    EXPECT_TRUE(test::throws_input_error([] { (void)drag_peak_distribution(1.0, -1.0, 0.0); },
                                         "drag_peak_distribution(drag)"));
    const auto d = drag_peak_distribution(1.0, 0.1, 1.0);
    EXPECT_TRUE(test::throws_input_error([&] { (void)quantile_largest(d, 10.0, 1.0); },
                                         "quantile_largest(q)"));
    EXPECT_TRUE(test::throws_input_error([&] { (void)expected_largest(d, 0.0); },
                                         "expected_largest(cycles)"));
    response::StatisticalParameters p;
    p.duration = -1.0;
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)sam_extreme_tension(1.0, 1.0, 0.0, 0.0, WfTensionExtremes::non_rayleigh, p); },
        "StatisticalParameters::duration"));
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)sam_extreme_tension(1.0, -1.0, 0.0, 0.0, WfTensionExtremes::rayleigh); },
        "sam_extreme_tension(sigma_td_dot)"));
}

} // namespace
} // namespace hawser::tension

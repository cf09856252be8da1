// Rayleigh extremes (theory.md 2.5.3.1, eqs. 2.53-2.54): hand-computed values (mpmath, 30
// digits), the short-duration guard and a Monte-Carlo check of the largest of N Rayleigh peaks.

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/response/extremes.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::response {
namespace {

using test::is_close;
using test::throws_input_error;

TEST(Extremes, DefaultsAreMimosas) {
    const StatisticalParameters p;
    EXPECT_EQ(p.duration, 10800.0); // 3 hours
    EXPECT_EQ(p.statistic, ExtremeStatistic::expected);
    EXPECT_EQ(p.quantile, 0.9);
    // 0.2886 of (2.53) is half the Euler–Mascheroni constant 0.5772156649.
    EXPECT_TRUE(is_close(extreme_defaults::half_euler_gamma, 0.28860783245, 0.0, 1e-11));
}

TEST(Extremes, FormulasMatchHandComputedValues) {
    // sigma = 1 m, Tz = 10 s, T = 3 h: N = 1080, ln N = 6.98471632011827.
    StatisticalParameters p;
    // Closed forms evaluated to 30 digits; double rounding only.
    EXPECT_TRUE(is_close(most_probable_largest(1.0, 1080.0), 3.73757041943513497, 1e-14, 0.0));
    EXPECT_TRUE(is_close(expected_largest(1.0, 1080.0), 3.89200648354246178, 1e-14, 0.0));
    EXPECT_TRUE(is_close(quantile_largest(1.0, 1080.0, 0.9), 4.29770460247110743, 1e-14, 0.0));

    const ExtremeValue e = rayleigh_extreme(1.0, 10.0, p);
    EXPECT_TRUE(e.ok());
    EXPECT_TRUE(e.message.empty());
    EXPECT_TRUE(is_close(e.cycles, 1080.0, 1e-15, 0.0));
    EXPECT_TRUE(is_close(e.value, 3.89200648354246178, 1e-14, 0.0));

    // sigma = 2.5, Tz = 8 s: N = 1350.
    p.statistic = ExtremeStatistic::most_probable;
    EXPECT_TRUE(is_close(rayleigh_extreme(2.5, 8.0, p).value, 9.49200971306424334, 1e-14, 0.0));
    p.statistic = ExtremeStatistic::quantile;
    p.quantile = 0.5;
    EXPECT_TRUE(is_close(rayleigh_extreme(2.5, 8.0, p).value, 9.73051225669018335, 1e-14, 0.0));
}

TEST(Extremes, ZeroCrossingPeriodFromTheDeviations) {
    // Tz = 2 pi sigma_x / sigma_v: sigma_v = 2 pi / 10 gives Tz = 10 s for sigma_x = 1.
    const ExtremeValue e = rayleigh_extreme_from_deviations(1.0, 2.0 * std::numbers::pi / 10.0);
    EXPECT_TRUE(is_close(e.cycles, 1080.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(e.value, 3.89200648354246178, 1e-14, 0.0));
}

TEST(Extremes, QuantileKeepsItsDigitsForManyCycles) {
    // N = 1e9 and q = 0.9: q^(1/N) = 1 - 1.05e-10, and 1 - q^(1/N) computed naively keeps only
    // 6 digits (6.7784413151 instead of 6.7784412905). mpmath: x = 6.77844129049024614.
    const double x = quantile_largest(1.0, 1e9, 0.9);
    EXPECT_TRUE(is_close(x, 6.77844129049024614, 1e-14, 0.0));
    EXPECT_TRUE(std::isfinite(x));
}

TEST(Extremes, FewCyclesAreFlaggedAndNeverNaN) {
    StatisticalParameters p;
    p.duration = 20.0; // 20 s with Tz = 10 s: N = 2 < e
    const ExtremeValue e = rayleigh_extreme(1.0, 10.0, p);
    EXPECT_EQ(e.status, ExtremeStatus::few_cycles);
    EXPECT_FALSE(e.message.empty());
    EXPECT_TRUE(is_close(e.cycles, 2.0, 1e-15, 0.0));
    // Taken at N = e: sqrt(2) (1 + 0.2886) = 1.822366673232 (mpmath).
    EXPECT_TRUE(is_close(e.value, 1.82236667323207079, 1e-14, 0.0));

    p.statistic = ExtremeStatistic::most_probable;
    EXPECT_TRUE(is_close(rayleigh_extreme(1.0, 10.0, p).value, std::numbers::sqrt2, 1e-15, 0.0));

    // The quantile is exact for any N > 0: at N = 2, x = sqrt(-2 ln(1 - sqrt(0.9))).
    p.statistic = ExtremeStatistic::quantile;
    const ExtremeValue q = rayleigh_extreme(1.0, 10.0, p);
    EXPECT_EQ(q.status, ExtremeStatus::few_cycles);
    EXPECT_TRUE(is_close(q.value, std::sqrt(-2.0 * std::log(1.0 - std::sqrt(0.9))), 1e-14, 0.0));

    // No velocity (sigma_v = 0): N = 0, still a finite value at N = e.
    p.statistic = ExtremeStatistic::expected;
    const ExtremeValue still = rayleigh_extreme_from_deviations(1.0, 0.0, p);
    EXPECT_EQ(still.status, ExtremeStatus::few_cycles);
    EXPECT_EQ(still.cycles, 0.0);
    EXPECT_TRUE(std::isfinite(still.value));

    // No response at all.
    const ExtremeValue none = rayleigh_extreme_from_deviations(0.0, 0.0, p);
    EXPECT_EQ(none.status, ExtremeStatus::no_response);
    EXPECT_EQ(none.value, 0.0);
}

TEST(Extremes, RefusesInvalidInputNamingTheParameter) {
    StatisticalParameters p;
    EXPECT_TRUE(throws_input_error(
        [&] { (void)rayleigh_extreme(-1.0, 10.0, p); }, "rayleigh_extreme(sigma)", "found -1"));
    EXPECT_TRUE(throws_input_error([&] { (void)rayleigh_extreme(1.0, 0.0, p); },
                                   "rayleigh_extreme(zero_crossing_period)",
                                   "found 0"));
    p.quantile = 1.0;
    EXPECT_TRUE(throws_input_error([&] { (void)rayleigh_extreme(1.0, 10.0, p); },
                                   "StatisticalParameters::quantile",
                                   "found 1"));
    p = {};
    p.duration = 0.0;
    EXPECT_TRUE(throws_input_error([&] { (void)rayleigh_extreme(1.0, 10.0, p); },
                                   "StatisticalParameters::duration",
                                   "found 0"));
    EXPECT_TRUE(throws_input_error(
        [] { (void)expected_largest(1.0, 1.0); }, "expected_largest(cycles)", "N > 1"));
    EXPECT_TRUE(throws_input_error([] { (void)most_probable_largest(1.0, 0.5); },
                                   "most_probable_largest(cycles)",
                                   "found 0.5"));
    EXPECT_TRUE(throws_input_error(
        [] { (void)quantile_largest(1.0, 0.0, 0.9); }, "quantile_largest(cycles)", "found 0"));
    EXPECT_TRUE(throws_input_error(
        [] { (void)quantile_largest(1.0, 10.0, 0.0); }, "quantile_largest(q)", "found 0"));
    EXPECT_TRUE(throws_input_error([] { (void)expected_largest(std::nan(""), 10.0); },
                                   "expected_largest(sigma)",
                                   "found nan"));
    p = {};
    EXPECT_TRUE(throws_input_error([&] { (void)rayleigh_extreme_for_cycles(1.0, -1.0, p); },
                                   "rayleigh_extreme_for_cycles(cycles)",
                                   "found -1"));
    EXPECT_TRUE(throws_input_error(
        [&] { (void)rayleigh_extreme_for_cycles(1.0, std::numeric_limits<double>::infinity(), p); },
        "rayleigh_extreme_for_cycles(cycles)",
        "found inf"));
    EXPECT_TRUE(throws_input_error([&] { (void)rayleigh_extreme_from_deviations(1.0, -1.0, p); },
                                   "rayleigh_extreme_from_deviations(sigma_dot)",
                                   "found -1"));
}

/// E[max of N Rayleigh(1) peaks] = int_0^inf (1 - (1 - exp(-x^2/2))^N) dx.
double exact_expected_largest(double N) {
    return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        [N](double x) { return -std::expm1(N * std::log1p(-std::exp(-0.5 * x * x))); },
        0.0,
        12.0,
        15,
        1e-12);
}

TEST(Extremes, MatchTheLargestOfNSimulatedRayleighPeaks) {
    constexpr int N = 1000;              // peaks per duration
    constexpr int trials = 5000;         // durations simulated
    std::mt19937_64 generator(20260101); // fixed seed
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double x_q = quantile_largest(1.0, N, 0.9);
    double sum = 0.0;
    double sum2 = 0.0;
    int below_quantile = 0;
    for (int t = 0; t < trials; ++t) {
        double largest = 0.0;
        for (int i = 0; i < N; ++i) {
            // Rayleigh(1) by inversion: x = sqrt(-2 ln U), U in (0, 1].
            const double x = std::sqrt(-2.0 * std::log(1.0 - uniform(generator)));
            largest = std::max(largest, x);
        }
        sum += largest;
        sum2 += largest * largest;
        if (largest <= x_q) ++below_quantile;
    }
    const double mean = sum / trials;
    const double sd = std::sqrt(sum2 / trials - mean * mean);
    const double standard_error = sd / std::sqrt(static_cast<double>(trials)); // ~0.0045
    const double exact = exact_expected_largest(N);                            // 3.8559031368
    // The sample mean of 5000 maxima is within 4 standard errors of the exact expectation
    // (fails by chance with probability 6e-5; the seed is fixed).
    EXPECT_TRUE(is_close(mean, exact, 0.0, 4.0 * standard_error)) << "sd " << sd;
    // (2.53) is asymptotic: at N = 1000 it lies 0.42 % above the exact value (mpmath:
    // 3.87222 vs 3.85590); allow 0.5 %.
    EXPECT_TRUE(is_close(expected_largest(1.0, N), exact, 5e-3, 0.0));
    EXPECT_GT(expected_largest(1.0, N), exact);
    // The quantile is exact: the share of maxima below x_0.9 is 0.9 within 4 binomial standard
    // errors sqrt(0.9 * 0.1 / 5000) = 0.0042.
    const double share = static_cast<double>(below_quantile) / trials;
    EXPECT_TRUE(is_close(share, 0.9, 0.0, 4.0 * std::sqrt(0.09 / trials)));
    // The most probable largest is the mode of the exact distribution to the same asymptotic
    // order: mode 3.73684 (mpmath) vs sigma sqrt(2 ln N) = 3.71692, 0.54 % below.
    EXPECT_TRUE(is_close(most_probable_largest(1.0, N), 3.73684093244223107, 6e-3, 0.0));
}

} // namespace
} // namespace hawser::response

// LF extremes (theory.md 2.5.4.4, T.4; 2.63, 2.64): the Stansberg-type reconstruction against
// theory.md's worked example, its Rayleigh fallback, and the combinations.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/response/lf_extremes.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::response {
namespace {

using test::is_close;
using test::throws_input_error;

struct Example {
    double M;
    double most_probable, expected, quantile90;
};

TEST(LfExtremes, StansbergTypeMatchesTheTheoryExample) {
    // theory.md T.4: sigma = 1, T = 10800 s, B_x = 0.01 rad/s (N = 34.4):
    // M = 1: 3.898 / 4.674 / 6.925; M = 10: 3.162 / 3.568 / 4.744; M = 80: 2.863 / 3.166 / 4.045.
    const Example examples[] = {
        {1.0, 3.898, 4.674, 6.925}, {10.0, 3.162, 3.568, 4.744}, {80.0, 2.863, 3.166, 4.045}};
    const double Bx = 0.01;
    for (const Example& e : examples) {
        StatisticalParameters p;
        p.statistic = ExtremeStatistic::most_probable;
        const LfExtreme mp = stansberg_extreme(1.0, e.M * Bx, Bx, 100.0, p);
        ASSERT_TRUE(mp.extreme.ok()) << mp.extreme.message;
        EXPECT_EQ(mp.method, LfExtremeMethod::stansberg);
        EXPECT_TRUE(is_close(mp.excursions, 10800.0 * Bx / std::numbers::pi, 1e-15, 0.0));
        EXPECT_GE(mp.iterations, 2);
        EXPECT_LE(mp.iterations, 8);
        // The example is printed with 3 decimals.
        EXPECT_TRUE(is_close(mp.extreme.value, e.most_probable, 0.0, 5e-4)) << e.M;
        p.statistic = ExtremeStatistic::expected;
        EXPECT_TRUE(is_close(
            stansberg_extreme(1.0, e.M * Bx, Bx, 100.0, p).extreme.value, e.expected, 0.0, 5e-4))
            << e.M;
        p.statistic = ExtremeStatistic::quantile;
        EXPECT_TRUE(is_close(
            stansberg_extreme(1.0, e.M * Bx, Bx, 100.0, p).extreme.value, e.quantile90, 0.0, 5e-4))
            << e.M;
    }
    // M is limited to [1, 80]; sigma scales the result.
    StatisticalParameters p;
    const LfExtreme wide = stansberg_extreme(2.0, 500.0 * Bx, Bx, 100.0, p);
    EXPECT_EQ(wide.bandwidth_ratio, 80.0);
    EXPECT_TRUE(is_close(wide.extreme.value, 2.0 * 3.166, 0.0, 1e-3));
    EXPECT_EQ(stansberg_extreme(1.0, 0.2 * Bx, Bx, 100.0, p).bandwidth_ratio, 1.0);
    EXPECT_EQ(to_string(LfExtremeMethod::stansberg), "Stansberg-type (reconstructed)");
}

TEST(LfExtremes, FallsBackToRayleighForFewExcursions) {
    // B_x = 0.002 rad/s in 3 h: N = 6.9 < 15.
    const LfExtreme e = stansberg_extreme(1.0, 0.02, 0.002, 100.0);
    EXPECT_EQ(e.method, LfExtremeMethod::rayleigh);
    EXPECT_NE(e.extreme.message.find("Rayleigh extreme used"), std::string::npos);
    // Rayleigh with Tz = 100 s: N = 108.
    EXPECT_TRUE(is_close(e.extreme.value, expected_largest(1.0, 108.0), 1e-15, 0.0));
    EXPECT_EQ(stansberg_extreme(0.0, 0.02, 0.01, 100.0).extreme.status, ExtremeStatus::no_response);
    EXPECT_TRUE(throws_input_error([] { (void)stansberg_extreme(1.0, 0.0, 0.01, 100.0); },
                                   "stansberg_extreme(force_bandwidth)",
                                   "found 0"));
    EXPECT_TRUE(throws_input_error([] { (void)stansberg_extreme(1.0, 0.02, -1.0, 100.0); },
                                   "stansberg_extreme(response_bandwidth)",
                                   "found -1"));
    EXPECT_TRUE(throws_input_error([] { (void)stansberg_extreme(-1.0, 0.02, 0.01, 100.0); },
                                   "stansberg_extreme(sigma)",
                                   "found -1"));
    EXPECT_TRUE(throws_input_error([] { (void)stansberg_extreme(1.0, 0.02, 0.01, 0.0); },
                                   "stansberg_extreme(zero_crossing_period)",
                                   "found 0"));
}

TEST(LfExtremes, CombinationsOfWaveWindAndWfLf) {
    EXPECT_EQ(combined_lf_extreme(3.0, 4.0), 5.0);
    // max(2 * 1.5 + 4, 2 * 1 + 6) = max(7, 8).
    EXPECT_EQ(combined_wf_lf_extreme(1.0, 4.0, 1.5, 6.0), 8.0);
}

} // namespace
} // namespace hawser::response

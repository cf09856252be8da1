// Wave number from the finite-depth dispersion relation omega^2 = g k tanh(k h): the deep-water
// and shallow-water limits, hand values, the residual, and the argument checks.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"
#include "hawser/vessel/wave_number.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::vessel {
namespace {

using test::is_close;

constexpr double g = constants::standard_gravity;

TEST(WaveNumber, InfiniteDepthIsOmegaSquaredOverG) {
    for (const double omega : {0.05, 0.3, 0.7, 1.5, 4.0}) {
        EXPECT_EQ(wave_number(omega, 0.0), omega * omega / g);
        EXPECT_EQ(wave_number(omega, -10.0), omega * omega / g);
        EXPECT_EQ(wave_number(omega, INFINITY), omega * omega / g);
    }
}

TEST(WaveNumber, DeepFiniteWaterTendsToTheDeepWaterValue) {
    // k h = 0.6^2 / 9.81 * 5000 = 183: tanh is 1 to machine precision.
    EXPECT_TRUE(is_close(wave_number(0.6, 5000.0), 0.36 / g, 1e-15, 0.0));
    // k h = 0.8^2 / 9.81 * 100 = 6.5: tanh(6.5) = 1 - 4.5e-6, k larger by that fraction.
    const double k = wave_number(0.8, 100.0);
    EXPECT_GT(k, 0.64 / g);
    EXPECT_TRUE(is_close(k, 0.64 / g, 1e-5, 0.0));
}

TEST(WaveNumber, HandValuesAtFiniteDepth) {
    // Reference roots solved to 30 digits (mpmath findroot), g = 9.81 m/s^2. T = 10 s in 20 m
    // of water gives L = 121.24 m (wave tables: d/L0 = 0.128, d/L = 0.165).
    const double omega = 2.0 * std::numbers::pi / 10.0;
    EXPECT_TRUE(is_close(wave_number(omega, 20.0), 0.0518256814722000443783718867131, 1e-13, 0));
    EXPECT_TRUE(is_close(2.0 * std::numbers::pi / wave_number(omega, 20.0), 121.2369, 0, 1e-4));
    EXPECT_TRUE(is_close(wave_number(0.5, 20.0), 0.0390260217047552404984573468828, 1e-13, 0));
    EXPECT_TRUE(is_close(wave_number(0.2, 300.0), 0.00462109522489256294950279566098, 1e-13, 0));
    EXPECT_TRUE(is_close(wave_number(0.1, 10.0), 0.0101135608430035078179750182568, 1e-13, 0));
}

TEST(WaveNumber, SatisfiesTheDispersionRelation) {
    for (const double depth : {1.0, 10.0, 50.0, 300.0, 3000.0}) {
        for (const double omega : {0.01, 0.1, 0.4, 1.0, 3.0}) {
            const double k = wave_number(omega, depth);
            EXPECT_TRUE(is_close(g * k * std::tanh(k * depth), omega * omega, 1e-13, 0.0))
                << "omega " << omega << " depth " << depth;
        }
    }
}

TEST(WaveNumber, ShallowWaterLimit) {
    // k h = 0.001: k = omega / sqrt(g h) (1 + (k h)^2 / 6 + ...).
    const double depth = 1.0;
    const double omega = 0.001 * std::sqrt(g * depth);
    EXPECT_TRUE(is_close(wave_number(omega, depth), omega / std::sqrt(g * depth), 1e-6, 0.0));
    // A depth so small that tanh(k h) = k h to machine precision.
    EXPECT_TRUE(is_close(wave_number(1.0, 1e-300), 1.0 / std::sqrt(g * 1e-300), 1e-14, 0.0));
    // omega^2 h / g below the normal range (a subnormal depth) still gives a finite k.
    EXPECT_GT(wave_number(1.0, 1e-320), 1e159);
}

TEST(WaveNumber, ZeroNegativeFrequencyAndOtherGravity) {
    EXPECT_EQ(wave_number(0.0, 50.0), 0.0);
    EXPECT_EQ(wave_number(-0.5, 20.0), wave_number(0.5, 20.0));
    EXPECT_EQ(wave_number(1.0, 0.0, 10.0), 0.1);
    EXPECT_GT(wave_number(0.5, 20.0, 9.0), wave_number(0.5, 20.0, 10.0));
}

TEST(WaveNumber, RejectsBadArguments) {
    using test::throws_input_error;
    EXPECT_TRUE(throws_input_error(
        [] { (void)wave_number(NAN, 10.0); }, "wave_number(omega)", "omega nan is not finite"));
    EXPECT_TRUE(
        throws_input_error([] { (void)wave_number(INFINITY, 10.0); }, "wave_number(omega)"));
    EXPECT_TRUE(throws_input_error([] { (void)wave_number(1.0, NAN); }, "wave_number(depth)"));
    EXPECT_TRUE(throws_input_error([] { (void)wave_number(1.0, 10.0, 0.0); }, "wave_number(g)"));
    EXPECT_TRUE(
        throws_input_error([] { (void)wave_number(1.0, 10.0, -9.81); }, "wave_number(g)", "-9.81"));
}

TEST(WaveNumber, IterationCapGivesConvergenceError) {
    WaveNumberOptions options;
    options.max_iterations = 0;
    EXPECT_THROW((void)wave_number(0.5, 20.0, g, options), ConvergenceError);
    options.max_iterations = 1;
    options.relative_tolerance = 0.1; // Eckart's start is within a few per cent
    EXPECT_TRUE(is_close(wave_number(0.5, 20.0, g, options), 0.0390260217047552, 1e-2, 0.0));
}

} // namespace
} // namespace hawser::vessel

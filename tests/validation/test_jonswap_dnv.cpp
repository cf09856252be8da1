// JONSWAP against the fits published in DNV-RP-C205 (tests/validation/jonswap_dnv/README.md):
// the normalising factor A_gamma = 1 - 0.287 ln(gamma) and the mean periods Tz/Tp, Tm01/Tp as
// cubic polynomials in gamma. hawser computes the exact values from its spectral moments.

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/env/spectrum.hpp"

#include "support/close.hpp"

namespace hawser::env {
namespace {

using test::is_close;

/// Log relative error: the number of matching significant digits (Ceres' LRE).
double matching_digits(double actual, double expected) {
    const double relative = std::abs(actual - expected) / std::abs(expected);
    return relative == 0.0 ? 16.0 : -std::log10(relative);
}

/// Hs^2/16 divided by m0 of S_PM gamma^r: the factor that makes the JONSWAP shape carry Hs.
double exact_normalising_factor(double gamma) {
    const double Hs = 4.0, Tp = 10.0;
    const WaveSpectrum s = Jonswap{.Hs = Hs, .Tp = Tp, .gamma = gamma};
    const double m0_unnormalised = spectral_moment(s, 0) / jonswap_scale(gamma);
    return Hs * Hs / 16.0 / m0_unnormalised;
}

TEST(JonswapDnv, NormalisingFactorOneMinus0287LnGamma) {
    // DNV gives the fit without an accuracy; against the exact factor it is within 0.33 % for
    // 1 <= gamma <= 5 (the largest gap, at gamma = 1.5), hence 0.4 %. Above 5 it drifts (1.8 %
    // low at gamma = 7), which is why the README lists the range.
    constexpr double fit_rtol = 4e-3;
    for (const double gamma : {1.0, 1.5, 2.0, 2.5, 3.0, 3.3, 4.0, 5.0}) {
        const double exact = exact_normalising_factor(gamma);
        const double dnv = 1.0 - 0.287 * std::log(gamma);
        EXPECT_TRUE(is_close(exact, dnv, fit_rtol, 0.0)) << "gamma " << gamma;
        RecordProperty(fmt::format("lre_A_gamma_{}", gamma),
                       fmt::format("{:.2f}", matching_digits(exact, dnv)));
    }
    // gamma = 1 is PM: exactly 1.
    EXPECT_TRUE(is_close(exact_normalising_factor(1.0), 1.0, 1e-13, 0.0));
}

TEST(JonswapDnv, MeanPeriodRatiosOfTheCubicFits) {
    // The cubic fits reproduce the exact ratios within 0.22 % for 1 <= gamma <= 7 (largest gap
    // at gamma = 1, i.e. for PM, where the fit gives Tp/Tz = 1.4049 against the exact 1.4077).
    constexpr double fit_rtol = 2.5e-3;
    for (const double gamma : {1.0, 1.5, 2.0, 3.3, 4.0, 5.0, 6.0, 7.0}) {
        const double Tp = 12.0;
        const WaveSpectrum s = Jonswap{.Hs = 6.0, .Tp = Tp, .gamma = gamma};
        const double tz_fit =
            0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma * gamma * gamma;
        const double tm01_fit =
            0.7303 + 0.04936 * gamma - 0.006556 * gamma * gamma + 0.0003610 * gamma * gamma * gamma;
        const double tz = mean_zero_crossing_period(s) / Tp;
        const double tm01 = mean_period(s) / Tp;
        EXPECT_TRUE(is_close(tz, tz_fit, fit_rtol, 0.0)) << "gamma " << gamma;
        EXPECT_TRUE(is_close(tm01, tm01_fit, fit_rtol, 0.0)) << "gamma " << gamma;
        RecordProperty(fmt::format("lre_Tz_gamma_{}", gamma),
                       fmt::format("{:.2f}", matching_digits(tz, tz_fit)));
        RecordProperty(fmt::format("lre_Tm01_gamma_{}", gamma),
                       fmt::format("{:.2f}", matching_digits(tm01, tm01_fit)));
    }
}

} // namespace
} // namespace hawser::env

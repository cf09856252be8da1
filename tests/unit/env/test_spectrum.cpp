// Wave spectra (theory.md 2.2.1): energy, peaks, the special cases that must coincide (JONSWAP
// gamma = 1 and Ochi–Hubble lambda = 1 are PM), Torsethaugen parts and energy, swell moments,
// numerical tables, spreading weights and the directional components.

#include <cmath>
#include <numbers>
#include <optional>
#include <variant>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/env/sea_state.hpp"
#include "hawser/env/spectrum.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::env {
namespace {

using test::is_close;
using test::throws_input_error;
constexpr double pi = std::numbers::pi;
constexpr double degree = pi / 180.0;

// Analytic results evaluated in double: a few ulps of rounding through exp/lgamma.
constexpr double analytic_rtol = 1e-13;
// Results that go through the adaptive Gauss–Kronrod rule (relative tolerance 1e-13 of the
// peak-enhancement integral, which is a fraction of the whole): well below 1e-11.
constexpr double quadrature_rtol = 1e-11;
// Brent's peak search stops at sqrt(machine epsilon) in omega (1.5e-8) where the density is
// flat; where the exact peak is one of the candidates it is found exactly.
constexpr double peak_rtol = 1e-7;

double m0_of_height(double Hs) {
    return Hs * Hs / 16.0;
}

TEST(PiersonMoskowitz, MomentsAreTheExactOnes) {
    // m_n = (Hs^2/16) (5/4)^(n/4) wp^n Gamma(1 - n/4) for n < 4 (theory.md 2.2.1.1).
    const PiersonMoskowitz pm{.Hs = 7.0, .Tz = 8.0, .direction = 0.0};
    const double Tp = peak_period(pm);
    EXPECT_DOUBLE_EQ(Tp, 1.408 * 8.0);
    const double wp = 2.0 * pi / Tp;
    for (const int n : {-2, -1, 0, 1, 2, 3}) {
        const double expected = m0_of_height(7.0) * std::pow(1.25, n / 4.0) * std::pow(wp, n) *
                                std::tgamma(1.0 - n / 4.0);
        EXPECT_TRUE(is_close(spectral_moment(WaveSpectrum{pm}, n), expected, analytic_rtol, 0.0))
            << "n = " << n;
    }
    EXPECT_EQ(spectral_moment(WaveSpectrum{pm}, 4), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(is_close(significant_height(WaveSpectrum{pm}), 7.0, analytic_rtol, 0.0));
}

TEST(PiersonMoskowitz, OneParameterFormUsesTz3551SqrtHs) {
    const PiersonMoskowitz pm{.Hs = 4.0, .Tz = std::nullopt, .direction = 0.0};
    EXPECT_DOUBLE_EQ(zero_crossing_period(pm), 3.551 * 2.0);
    EXPECT_DOUBLE_EQ(peak_period(pm), 1.408 * 3.551 * 2.0);
    EXPECT_TRUE(
        is_close(spectral_moment(WaveSpectrum{pm}, 0), m0_of_height(4.0), analytic_rtol, 0.0));
}

TEST(PiersonMoskowitz, PeakIsAtTpAndTzFromMomentsIsTheExactRatio) {
    const WaveSpectrum pm = PiersonMoskowitz{.Hs = 5.0, .Tz = 7.0, .direction = 0.0};
    const double Tp = 1.408 * 7.0;
    EXPECT_TRUE(is_close(spectral_peak(pm).period(), Tp, peak_rtol, 0.0));
    // The exact PM ratio Tp/Tz is (5/4)^(1/4) pi^(1/4) = 1.40772, the manual rounds it to 1.408.
    const double exact_ratio = std::pow(1.25 * pi, 0.25);
    EXPECT_TRUE(is_close(mean_zero_crossing_period(pm), Tp / exact_ratio, analytic_rtol, 0.0));
}

TEST(Jonswap, GammaOneIsPiersonMoskowitz) {
    const WaveSpectrum jonswap = Jonswap{.Hs = 6.0, .Tp = 10.0, .gamma = 1.0};
    const WaveSpectrum pm = PiersonMoskowitz{.Hs = 6.0, .Tz = 10.0 / 1.408, .direction = 0.0};
    for (double omega = 0.05; omega < 4.0; omega *= 1.07) {
        // Tz = 10/1.408 and back: Tp differs from 10 by an ulp or so.
        EXPECT_TRUE(is_close(density(jonswap, omega), density(pm, omega), 1e-13, 1e-300))
            << "omega = " << omega;
    }
    EXPECT_TRUE(is_close(spectral_moment(jonswap, 0), m0_of_height(6.0), analytic_rtol, 0.0));
}

TEST(Jonswap, EnergyIsWithinTheFewPerMilleOfTheManualsNormalisation) {
    // theory.md 2.2.1.2: with the manual's alpha, m0 / (Hs^2/16) = 1.00289 (gamma = 2),
    // 1.00147 (3.3), 0.99998 (5); the figures are printed to 5 decimals, hence atol 5e-6.
    struct Row {
        double gamma, ratio;
    };
    for (const Row row : {Row{2.0, 1.00289}, Row{3.3, 1.00147}, Row{5.0, 0.99998}}) {
        const WaveSpectrum s = Jonswap{.Hs = 8.0, .Tp = 12.0, .gamma = row.gamma};
        EXPECT_TRUE(is_close(spectral_moment(s, 0) / m0_of_height(8.0), row.ratio, 0.0, 5e-6))
            << "gamma = " << row.gamma;
    }
    // And never more than 0.3 % away over the usual range 1..7 (largest 0.29 % at gamma = 2).
    for (double gamma = 1.0; gamma <= 7.0; gamma += 0.25) {
        const WaveSpectrum s = Jonswap{.Hs = 3.0, .Tp = 9.0, .gamma = gamma};
        EXPECT_TRUE(is_close(spectral_moment(s, 0), m0_of_height(3.0), 3e-3, 0.0)) << gamma;
    }
}

TEST(Jonswap, MomentsAgreeWithBruteForceQuadrature) {
    const Jonswap j{.Hs = 5.0, .Tp = 8.0, .gamma = 3.3, .sigma_a = 0.05, .sigma_b = 0.12};
    const WaveSpectrum s = j;
    using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
    for (const int n : {0, 1, 2}) {
        auto f = [&](double omega) { return std::pow(omega, n) * density(s, omega); };
        const double wp = 2.0 * pi / 8.0;
        // [0, inf) in pieces; beyond 60 wp the w^(n-5) tail is integrated analytically.
        double brute = Rule::integrate(f, 0.0, wp, 20, 1e-14) +
                       Rule::integrate(f, wp, 3.0 * wp, 20, 1e-14) +
                       Rule::integrate(f, 3.0 * wp, 60.0 * wp, 20, 1e-14);
        const double W = 60.0 * wp;
        brute += density(s, W) * std::pow(W, 5) * std::pow(W, n - 4) / (4.0 - n);
        // The far tail's gamma^r is 1 and its exp factor 1 - 1e-7: rtol 1e-9.
        EXPECT_TRUE(is_close(spectral_moment(s, n), brute, 1e-9, 0.0)) << "n = " << n;
    }
}

TEST(Jonswap, PeakIsAtTp) {
    for (const double gamma : {1.0, 2.0, 3.3, 7.0}) {
        const WaveSpectrum s = Jonswap{.Hs = 4.0, .Tp = 11.0, .gamma = gamma};
        EXPECT_TRUE(is_close(spectral_peak(s).period(), 11.0, peak_rtol, 0.0)) << gamma;
    }
}

TEST(Jonswap, FarFromThePeakTheEnhancementIsSkippedWithoutChangingABit) {
    // density() leaves out gamma^r where it rounds to 1; the full formula must give the same
    // double there, and near the peak the enhancement must still be applied.
    for (const double gamma : {1.5, 3.3, 20.0, 1.0e3}) {
        const auto parts = spectral_parts(Jonswap{.Hs = 10.0, .Tp = 14.0, .gamma = gamma});
        const auto& p = std::get<PeakedPart>(parts.front());
        PeakedPart plain = p;
        plain.gamma = 1.0;
        // u^2/2 from below the threshold (38.5 + gamma - 2) to far above it, on both flanks.
        for (const double half_u2 : {20.0, 38.0, 38.6, 40.0, 39.0 + gamma, 100.0, 800.0}) {
            for (const double side : {-1.0, 1.0}) {
                const double sigma = side < 0.0 ? p.sigma_a : p.sigma_b;
                const double omega = p.omega_p * (1.0 + side * sigma * std::sqrt(2.0 * half_u2));
                if (omega <= 0.0) continue;
                const double u = (omega - p.omega_p) / (sigma * p.omega_p);
                const double full = density(SpectralPart{plain}, omega) *
                                    std::exp(std::exp(-0.5 * u * u) * std::log(gamma));
                EXPECT_EQ(density(SpectralPart{p}, omega), full) << gamma << " " << half_u2;
            }
        }
        const double near_peak = p.omega_p * (1.0 + p.sigma_b);
        EXPECT_GT(density(SpectralPart{p}, near_peak), density(SpectralPart{plain}, near_peak));
    }
}

TEST(Jonswap, RejectsGammaBelowOne) {
    EXPECT_TRUE(throws_input_error(
        [] { (void)density(WaveSpectrum{Jonswap{.Hs = 4.0, .Tp = 11.0, .gamma = 0.5}}, 1.0); },
        "Jonswap::gamma",
        "gamma must be >= 1, found 0.5"));
    EXPECT_TRUE(throws_input_error(
        [] { (void)density(WaveSpectrum{Jonswap{.Hs = 4.0, .Tp = 0.0}}, 1.0); }, "Jonswap::Tp"));
}

TEST(Spectra, ErrorsNameTheMember) {
    EXPECT_TRUE(throws_input_error([] { validate(WaveSpectrum{Jonswap{.Hs = -1.0}}); },
                                   "Jonswap::Hs",
                                   "Hs must not be negative, found -1 m"));
    EXPECT_TRUE(throws_input_error(
        [] { validate(WaveSpectrum{Jonswap{.Hs = 2.0, .Tp = 9.0, .sigma_a = 0.0}}); },
        "Jonswap::sigma_a"));
    EXPECT_TRUE(throws_input_error(
        [] {
            validate(WaveSpectrum{
                OchiHubble{.first = {.Hs = 2.0, .Tp = 9.0}, .second = {.Hs = 1.0, .Tp = -1.0}}});
        },
        "OchiHubble::second.Tp",
        "Ochi-Hubble part 2"));
    EXPECT_TRUE(throws_input_error(
        [] { validate(WaveSpectrum{PiersonMoskowitz{.Hs = NAN, .Tz = std::nullopt}}); },
        "PiersonMoskowitz::Hs"));
    EXPECT_TRUE(throws_input_error(
        [] {
            validate(WaveSpectrum{NumericalSpectrum{{0.5, 0.4}, {0.0}, {}, {}}});
        },
        "NumericalSpectrum::density"));
    EXPECT_TRUE(throws_input_error(
        [] {
            validate(WaveSpectrum{NumericalSpectrum{{0.5, 0.4}, {0.0}, {{1.0, 1.0}}, {}}});
        },
        "NumericalSpectrum::omega",
        "frequency 2 is 0.4 rad/s"));
}

TEST(OchiHubble, LambdaOneIsPiersonMoskowitz) {
    const WaveSpectrum oh =
        OchiHubble{.first = {.Hs = 6.0, .Tp = 10.0, .lambda = 1.0}, .second = {.Hs = 0.0}};
    const WaveSpectrum pm = Jonswap{.Hs = 6.0, .Tp = 10.0, .gamma = 1.0};
    for (double omega = 0.05; omega < 4.0; omega *= 1.07) {
        EXPECT_TRUE(is_close(density(oh, omega), density(pm, omega), analytic_rtol, 1e-300))
            << "omega = " << omega;
    }
}

TEST(OchiHubble, EachPartCarriesItsEnergyAndPeaksAtItsTp) {
    const OchiHubble oh{
        .first = {.Hs = 7.0, .Tp = 8.0, .lambda = 2.5, .direction = 200 * degree},
        .second = {.Hs = 3.0, .Tp = 16.0, .lambda = 6.0, .direction = 120 * degree}};
    EXPECT_TRUE(is_close(spectral_moment(WaveSpectrum{oh}, 0),
                         m0_of_height(7.0) + m0_of_height(3.0),
                         analytic_rtol,
                         0.0));
    const WaveSpectrum first = OchiHubble{.first = oh.first, .second = {}};
    EXPECT_TRUE(is_close(spectral_peak(first).period(), 8.0, peak_rtol, 0.0));
    const WaveSpectrum second = OchiHubble{.first = {}, .second = oh.second};
    EXPECT_TRUE(is_close(spectral_peak(second).period(), 16.0, peak_rtol, 0.0));
}

TEST(OchiHubble, SpreadingAppliesToTheFirstPartOnly) {
    const OchiHubble oh{
        .first = {.Hs = 7.0, .Tp = 8.0, .lambda = 1.0, .direction = 200 * degree},
        .second = {.Hs = 3.0, .Tp = 16.0, .lambda = 1.0, .direction = 120 * degree}};
    const auto components = directional_components(WaveSpectrum{oh}, {.exponent = 3.0});
    ASSERT_EQ(components.size(), 12U);
    EXPECT_DOUBLE_EQ(components.back().direction, 120 * degree);
    EXPECT_DOUBLE_EQ(components.back().weight, 1.0);
    EXPECT_DOUBLE_EQ(components[5].direction, 200 * degree); // the centre sector of 11
    double m0 = 0.0;
    for (const auto& c : components)
        m0 += spectral_moment(c, 0);
    EXPECT_TRUE(is_close(m0, m0_of_height(7.0) + m0_of_height(3.0), analytic_rtol, 0.0));
}

TEST(Torsethaugen, ExactNormalisationGivesTheTotalEnergyInBothRegimesAndVariants) {
    for (const auto variant : {TorsethaugenVariant::y1996, TorsethaugenVariant::y2004}) {
        for (const double Hs : {1.0, 4.0, 8.0, 11.0}) {
            for (const double Tp : {4.0, 7.0, 10.0, 13.0, 17.0, 20.0}) {
                const Torsethaugen t{.Hs = Hs, .Tp = Tp, .variant = variant};
                const auto parts = torsethaugen_parts(t);
                EXPECT_TRUE(is_close(parts.primary.Hs * parts.primary.Hs +
                                         parts.secondary.Hs * parts.secondary.Hs,
                                     Hs * Hs,
                                     analytic_rtol,
                                     0.0));
                EXPECT_DOUBLE_EQ(parts.primary.Tp, Tp);
                EXPECT_EQ(parts.wind_dominated, Tp <= 6.6 * std::cbrt(Hs));
                EXPECT_TRUE(is_close(
                    spectral_moment(WaveSpectrum{t}, 0), m0_of_height(Hs), quadrature_rtol, 0.0))
                    << "Hs " << Hs << " Tp " << Tp;
            }
        }
    }
}

TEST(Torsethaugen, ParametricNormalisationIsWithinItsPublishedFewPercent) {
    // theory.md 2.2.1.3: the fitted A is 2-4 % too large (m0 up to 1.04 Hs^2/16).
    for (const double Tp : {5.0, 8.0, 12.0, 16.0}) {
        const Torsethaugen t{
            .Hs = 6.0, .Tp = Tp, .normalisation = TorsethaugenNormalisation::parametric};
        const double ratio = spectral_moment(WaveSpectrum{t}, 0) / m0_of_height(6.0);
        EXPECT_GT(ratio, 0.995) << Tp;
        EXPECT_LT(ratio, 1.045) << Tp;
    }
}

TEST(Torsethaugen, ParametricFormMatchesTheNorskHydroRoutine) {
    // Reference values from an independent transcription of the public Norsk Hydro routine
    // (MSS torsetSpectrum.m, 1996 model, parametric normalisation, g = 9.81); both evaluate the
    // same closed formulas, so they agree to rounding.
    struct Row {
        double Hs, Tp, omega, S;
    };
    const Row rows[] = {
        {6.0, 8.0, 0.4, 2.1866702612266504}, // wind dominated (Tf = 11.99 s)
        {6.0, 8.0, 0.6, 2.179702780654754},
        {6.0, 8.0, 0.785398163397448, 5.15396134715668},
        {6.0, 8.0, 1.2, 0.7696268685799817},
        {4.0, 14.0, 0.4, 1.603558848524712}, // swell dominated (Tf = 10.48 s)
        {4.0, 14.0, 0.6, 1.2262913610025399},
        {4.0, 14.0, 0.785398163397448, 0.8212727018212579},
        {4.0, 14.0, 1.2, 0.22372339181260437},
    };
    for (const Row& r : rows) {
        const WaveSpectrum t = Torsethaugen{
            .Hs = r.Hs, .Tp = r.Tp, .normalisation = TorsethaugenNormalisation::parametric};
        EXPECT_TRUE(is_close(density(t, r.omega), r.S, 1e-12, 0.0))
            << "Hs " << r.Hs << " Tp " << r.Tp << " omega " << r.omega;
    }
}

TEST(Torsethaugen, RegimesMeetAtTheFullyDevelopedPeakPeriod) {
    const double Hs = 5.0;
    const double Tf = 6.6 * std::cbrt(Hs);
    const WaveSpectrum below = Torsethaugen{.Hs = Hs, .Tp = Tf * (1.0 - 1e-9)};
    const WaveSpectrum above = Torsethaugen{.Hs = Hs, .Tp = Tf * (1.0 + 1e-9)};
    for (double omega = 0.2; omega < 2.0; omega *= 1.1) {
        // A step of 2e-9 in Tp moves S by ~1e-8 relative near the peak.
        EXPECT_TRUE(is_close(density(below, omega), density(above, omega), 1e-6, 1e-12)) << omega;
    }
}

TEST(Swell, MomentsAreTheTruncatedGaussianOnes) {
    // With a = wp/dw and Phi, phi the standard normal cdf and pdf:
    // m0 = (Hs^2/16) Phi(a), m1 = (Hs^2/16) (wp Phi(a) + dw phi(a)),
    // m2 = (Hs^2/16) ((wp^2 + dw^2) Phi(a) + wp dw phi(a)).
    for (const double spread : {0.5, 1.0, 4.0, 9.0}) {
        const Swell swell{.Hs = 2.0, .Tp = 14.0, .period_spread = spread, .direction = 0.0};
        const double wp = 2.0 * pi / 14.0;
        const double dw = pi * (1.0 / (14.0 - spread) - 1.0 / (14.0 + spread));
        EXPECT_DOUBLE_EQ(swell_frequency_spread(swell), dw);
        const double a = wp / dw;
        const double Phi = 0.5 * std::erfc(-a / std::sqrt(2.0));
        const double phi = std::exp(-0.5 * a * a) / std::sqrt(2.0 * pi);
        const double m0 = m0_of_height(2.0);
        const WaveSpectrum s = swell;
        EXPECT_TRUE(is_close(spectral_moment(s, 0), m0 * Phi, quadrature_rtol, 0.0)) << spread;
        EXPECT_TRUE(
            is_close(spectral_moment(s, 1), m0 * (wp * Phi + dw * phi), quadrature_rtol, 0.0));
        EXPECT_TRUE(is_close(spectral_moment(s, 2),
                             m0 * ((wp * wp + dw * dw) * Phi + wp * dw * phi),
                             quadrature_rtol,
                             0.0));
        EXPECT_TRUE(is_close(spectral_peak(s).period(), 14.0, peak_rtol, 0.0));
    }
}

TEST(Swell, NarrowSwellHasItsHsAndTheSmallSpreadRelation) {
    const Swell swell{.Hs = 2.0, .Tp = 14.0, .period_spread = 0.2, .direction = 0.0};
    EXPECT_TRUE(is_close(significant_height(WaveSpectrum{swell}), 2.0, quadrature_rtol, 0.0));
    // (2.12): dw/wp ~ dT/Tp, exact to O((dT/Tp)^2) = 2e-4.
    EXPECT_TRUE(is_close(swell_frequency_spread(swell) / (2.0 * pi / 14.0), 0.2 / 14.0, 3e-4, 0.0));
}

TEST(Swell, RejectsASpreadNotBelowTp) {
    EXPECT_TRUE(throws_input_error(
        [] { (void)swell_frequency_spread({.Hs = 2.0, .Tp = 10.0, .period_spread = 10.0}); },
        "Swell::period_spread"));
}

TEST(NumericalSpectrum, InterpolatesLinearlyAndIsZeroOutsideTheTable) {
    const NumericalSpectrum table{.omega = {0.5, 1.0, 1.5},
                                  .directions = {120 * degree, 140 * degree},
                                  .density = {{0.0, 2.0, 0.0}, {1.0, 1.0, 1.0}},
                                  .file = "x.dat"};
    const WaveSpectrum s = table;
    EXPECT_DOUBLE_EQ(density(s, 0.75), 1.0 + 1.0);
    EXPECT_DOUBLE_EQ(density(s, 1.0), 2.0 + 1.0);
    EXPECT_DOUBLE_EQ(density(s, 0.49), 0.0);
    EXPECT_DOUBLE_EQ(density(s, 1.51), 0.0);
    // Triangle of area 1 plus rectangle of area 1; m1 of the triangle is 1 (symmetric about 1)
    // and of the rectangle (1.5^2 - 0.5^2)/2 = 1.
    EXPECT_TRUE(is_close(spectral_moment(s, 0), 2.0, analytic_rtol, 0.0));
    EXPECT_TRUE(is_close(spectral_moment(s, 1), 2.0, analytic_rtol, 0.0));
    EXPECT_DOUBLE_EQ(spectral_peak(s).omega, 1.0);
    const auto components = directional_components(s, {.exponent = 4.0});
    ASSERT_EQ(components.size(), 2U); // columns are directional already: no spreading
    EXPECT_DOUBLE_EQ(components[1].direction, 140 * degree);
    EXPECT_DOUBLE_EQ(components[1].weight, 1.0);
}

TEST(Spreading, ConstantNormalisesPsi) {
    EXPECT_TRUE(is_close(spreading_constant(2.0), 2.0 / pi, analytic_rtol, 0.0));
    using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
    for (const double n : {1.0, 2.0, 3.5, 10.0, 30.0}) {
        auto psi = [&](double b) { return spreading_function(n, b); };
        // Gauss–Kronrod of cos^n, including the non-smooth end points of n = 1 and 3.5.
        EXPECT_TRUE(is_close(Rule::integrate(psi, -pi / 2, pi / 2, 15, 1e-14), 1.0, 1e-12, 0.0));
    }
}

TEST(Spreading, WeightsSumToOneAreSymmetricAndAreTheSectorIntegrals) {
    for (const int count : {1, 2, 5, 11, 12, 31}) {
        for (const double n : {1.0, 2.0, 3.5, 6.0, 30.0}) {
            const auto sectors = spreading_sectors({.exponent = n, .directions = count});
            ASSERT_EQ(sectors.size(), static_cast<std::size_t>(count));
            double sum = 0.0;
            for (std::size_t k = 0; k < sectors.size(); ++k) {
                sum += sectors[k].weight;
                const auto& mirror = sectors[sectors.size() - 1 - k];
                EXPECT_EQ(sectors[k].weight, mirror.weight); // exactly symmetric
                EXPECT_EQ(sectors[k].offset, -mirror.offset);
            }
            EXPECT_TRUE(is_close(sum, 1.0, 1e-15, 0.0)); // normalised: rounding of the sum
        }
    }
    // n = 2: int C cos^2 = (2/pi) (b/2 + sin(2b)/4) between the sector edges (k - 11/2) pi/11;
    // rtol 1e-13: incomplete beta against sin, and the differences of nearby values.
    const auto sectors = spreading_sectors({.exponent = 2.0, .directions = 11});
    auto F = [](double b) { return 2.0 / pi * (b / 2.0 + std::sin(2.0 * b) / 4.0); };
    for (int k = 0; k < 11; ++k) {
        const double lower = (k - 5.5) * pi / 11.0, upper = (k - 4.5) * pi / 11.0;
        EXPECT_TRUE(
            is_close(sectors[static_cast<std::size_t>(k)].weight, F(upper) - F(lower), 1e-13, 0.0));
        EXPECT_TRUE(is_close(
            sectors[static_cast<std::size_t>(k)].offset, (k - 5) * pi / 11.0, 1e-15, 1e-15));
    }
    EXPECT_TRUE(is_close(sectors[10].offset / degree, 81.818181818181818, 1e-14, 0.0));
}

TEST(Spreading, ExponentZeroIsLongCrested) {
    const auto sectors = spreading_sectors({.exponent = 0.0});
    ASSERT_EQ(sectors.size(), 1U);
    EXPECT_EQ(sectors[0].offset, 0.0);
    EXPECT_EQ(sectors[0].weight, 1.0);
    EXPECT_TRUE(throws_input_error([] { (void)spreading_sectors({.exponent = -1.0}); },
                                   "Spreading::exponent"));
    EXPECT_TRUE(
        throws_input_error([] { (void)spreading_sectors({.exponent = 2.0, .directions = 0}); },
                           "Spreading::directions"));
}

TEST(DirectionalComponents, KeepTheEnergyAndCarryAllPartsOfEachDirection) {
    const WaveSpectrum t = Torsethaugen{.Hs = 6.0, .Tp = 7.0, .direction = 30 * degree};
    const auto components = directional_components(t, {.exponent = 4.0, .directions = 7});
    ASSERT_EQ(components.size(), 7U);
    double m0 = 0.0;
    for (const auto& c : components) {
        EXPECT_EQ(c.parts.size(), 2U); // wind sea and swell of one direction travel together
        m0 += spectral_moment(c, 0);
    }
    // The same moments summed with weights that add to 1: rounding only.
    EXPECT_TRUE(is_close(m0, spectral_moment(t, 0), 1e-14, 0.0));
    EXPECT_TRUE(
        is_close(density(components[3], 0.8), components[3].weight * density(t, 0.8), 1e-14, 0.0));
    EXPECT_DOUBLE_EQ(components[3].direction, 30 * degree);
}

TEST(DirectionalComponents, SeaStateAddsTheLongCrestedSwell) {
    SeaState sea;
    sea.waves = Waves{Jonswap{.Hs = 5.0, .Tp = 9.0, .direction = 0.3}, {.exponent = 2.0}};
    sea.swell = Swell{.Hs = 1.5, .Tp = 15.0, .period_spread = 1.0, .direction = 1.2};
    const auto components = directional_components(sea);
    ASSERT_EQ(components.size(), 12U);
    EXPECT_DOUBLE_EQ(components.back().direction, 1.2);
    EXPECT_DOUBLE_EQ(components.back().weight, 1.0);
    EXPECT_TRUE(std::holds_alternative<GaussianPart>(components.back().parts.front()));
}

TEST(Spectra, WithoutEnergyHaveNoComponentsAndNoPeak) {
    const WaveSpectrum calm = Jonswap{.Hs = 0.0, .Tp = 0.0};
    EXPECT_EQ(density(calm, 1.0), 0.0);
    EXPECT_EQ(spectral_moment(calm, 0), 0.0);
    EXPECT_TRUE(directional_components(calm, {.exponent = 2.0}).empty());
    EXPECT_TRUE(throws_input_error([&] { (void)spectral_peak(calm); }, "spectral_peak(spectrum)"));
}

} // namespace
} // namespace hawser::env

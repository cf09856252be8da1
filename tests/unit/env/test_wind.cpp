// Wind (theory.md 2.2.2): gust spectra against values computed by hand from their formulas,
// MIMOSA's ISO limits, the profiles, the Hz -> rad/s conversion and the variances.

#include <cmath>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <gtest/gtest.h>

#include "hawser/env/wind.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::env {
namespace {

using test::is_close;
constexpr double two_pi = 2.0 * std::numbers::pi;
// The hand computations below are carried to 7 significant digits.
constexpr double hand_rtol = 1e-6;
// Closed forms in double against each other: rounding only.
constexpr double analytic_rtol = 1e-13;
// Adaptive Gauss–Kronrod of a smooth integrand, split where the spectrum has a kink.
constexpr double quadrature_rtol = 1e-9;

double integrate(auto f, double a, double b) {
    using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
    return Rule::integrate(f, a, b, 20, 1e-13);
}

/// int_0^inf S(f) df as int_0^1 S(x/(1-x)) / (1-x)^2 dx; tanh-sinh copes with the (1-x)^(-1/3)
/// end point singularity that the f^(-5/3) tails of these spectra leave.
double integrate_to_infinity(auto S) {
    boost::math::quadrature::tanh_sinh<double> rule;
    return rule.integrate(
        [&](double x) { return S(x / (1.0 - x)) / ((1.0 - x) * (1.0 - x)); }, 0.0, 1.0);
}

TEST(Davenport, MatchesTheFormulaByHand) {
    // U10 = 20 m/s, kappa = 0.0025, L = 1200 m, f = 0.01 Hz:
    // chi = 1200 * 0.01 / 20 = 0.6; 1 + chi^2 = 1.36; 1.36^(4/3) = 1.506787;
    // S = 4 * 0.0025 * 1200 * 20 * 0.6 / 1.506787 = 144 / 1.506787 = 95.56759 (m/s)^2/Hz.
    EXPECT_TRUE(is_close(davenport_density_hz({}, 20.0, 0.01), 95.56759, hand_rtol, 0.0));
    EXPECT_EQ(davenport_density_hz({}, 20.0, 0.0), 0.0);
}

TEST(Davenport, UsesThePowerLawSpeedAt10m) {
    // U50 = 25 m/s: U10 = 25 (10/50)^0.125 = 25 * 0.8177654 = 20.44414 m/s.
    const Wind wind{.spectrum = Davenport{}, .speed = 25.0, .reference_height = 50.0};
    EXPECT_TRUE(is_close(speed_at_10m(wind), 20.44414, hand_rtol, 0.0));
    EXPECT_TRUE(is_close(gust_density_hz(wind, 0.02),
                         davenport_density_hz({}, speed_at_10m(wind), 0.02),
                         analytic_rtol,
                         0.0));
    // Variance 6 kappa U10^2 = 6 * 0.0025 * 20.44414^2 = 0.015 * 417.9627 = 6.269440 (m/s)^2.
    EXPECT_TRUE(is_close(gust_variance(wind), 6.269440, hand_rtol, 0.0));
}

TEST(Harris, MatchesTheFormulaByHand) {
    // U10 = 20 m/s, kappa = 0.0025, L = 1800 m, f = 0.01 Hz:
    // chi = 1800 * 0.01 / 20 = 0.9; 2 + chi^2 = 2.81; 2.81^(5/6) = 2.365494;
    // S = 4 * 0.0025 * 1800 * 20 / 2.365494 = 360 / 2.365494 = 152.1881 (m/s)^2/Hz.
    EXPECT_TRUE(is_close(harris_density_hz({}, 20.0, 0.01), 152.1881, hand_rtol, 0.0));
    // f = 0: 360 / 2^(5/6) = 360 / 1.781797 = 202.0433.
    EXPECT_TRUE(is_close(harris_density_hz({}, 20.0, 0.0), 202.0433, hand_rtol, 0.0));
}

TEST(Api, MatchesTheFormulaByHandAndTheManualsFigure) {
    // Uz = 20 m/s at z = 10 m, C = 0.025: fp = 0.025 * 20 / 10 = 0.05 Hz;
    // sigma = 0.15 * 20 * (10/20)^-0.125 = 3 * 1.090508 = 3.271523 m/s, sigma^2 = 10.70286;
    // S(0) = 10.70286 / 0.05 = 214.0573 (the manual's figure shows 214);
    // S(0.05) = 214.0573 / (1 + 1.5)^(5/3) = 214.0573 / 4.605039 = 46.48327.
    EXPECT_TRUE(is_close(api_density_hz({}, 20.0, 10.0, 0.0), 214.0573, hand_rtol, 0.0));
    EXPECT_TRUE(is_close(api_density_hz({}, 20.0, 10.0, 0.05), 46.48327, hand_rtol, 0.0));
    // Above the surface layer: z = 40 m: sigma = 3 * 2^-0.275 = 2.479351, sigma^2 = 6.147181;
    // fp = 0.025 * 20 / 40 = 0.0125 Hz; f = 0.01: (1 + 1.2)^(5/3) = 3.721384;
    // S = 6.147181 / 0.0125 / 3.721384 = 491.7745 / 3.721384 = 132.1483.
    EXPECT_TRUE(is_close(api_density_hz({}, 20.0, 40.0, 0.01), 132.1483, hand_rtol, 0.0));
}

TEST(Iso, MatchesTheFormulaByHand) {
    // Uw0 = 20 m/s, z = 10 m: C1 (Uw0/Uref)^2 (z/zr)^0.45 = 320 * 4 * 1 = 1280;
    // ft = 172 * 0.01 * 1 * 2^-0.75 = 1.022718; ft^0.468 = 1.010569;
    // (1 + 1.010569)^(-5/(3*0.468)) = 2.010569^-3.561254 = 0.08313895;
    // S = 1280 * 0.08313895 = 106.4179 (m/s)^2/Hz.
    EXPECT_TRUE(is_close(iso_density_hz(20.0, 10.0, 0.01), 106.4179, hand_rtol, 0.0));
    // The public form 3.2 U10^2 (z/10)^0.45 (1 + ft^n)^(-5/(3n)) is the same thing.
    EXPECT_TRUE(
        is_close(iso_density_hz(20.0, 10.0, 0.01), 3.2 * 400.0 * 0.08313895, hand_rtol, 0.0));
}

TEST(Iso, IsZeroAbove05HzAndHeldBelow1Over600Hz) {
    EXPECT_GT(iso_density_hz(20.0, 10.0, 0.5), 0.0);
    EXPECT_EQ(iso_density_hz(20.0, 10.0, 0.5000001), 0.0);
    EXPECT_EQ(iso_density_hz(20.0, 10.0, 2.0), 0.0);
    const double floor = iso_density_hz(20.0, 50.0, 1.0 / 600.0);
    // z = 50 m: 1280 * 5^0.45 = 2640.867; ft = 172 * 5^(2/3) * 2^-0.75 / 600 = 0.4984077;
    // S = 2640.867 * (1 + 0.4984077^0.468)^-3.561254 = 381.3058.
    EXPECT_TRUE(is_close(floor, 381.3058, hand_rtol, 0.0));
    EXPECT_EQ(iso_density_hz(20.0, 50.0, 1e-4), floor);
    EXPECT_EQ(iso_density_hz(20.0, 50.0, 0.0), floor);
    EXPECT_LT(iso_density_hz(20.0, 50.0, 1.0 / 500.0), floor);
}

TEST(Iso, ProfileAndItsInverse) {
    // Uw0 = 20: Cp = 0.0573 sqrt(1 + 3) = 0.1146; U50 = 20 (1 + 0.1146 ln 5) = 23.68883 m/s.
    EXPECT_TRUE(is_close(iso_speed(20.0, 50.0), 23.68883, hand_rtol, 0.0));
    for (const double z : {1.0, 5.0, 10.0, 50.0, 200.0}) {
        for (const double U : {0.5, 10.0, 45.0, z < 10.0 ? 52.0 : 100.0}) {
            // The root finder stops at x_tolerance 1e-12 (1 + |x|).
            EXPECT_TRUE(is_close(iso_speed(iso_speed_at_10m(U, z), z), U, 1e-11, 0.0))
                << "U " << U << " z " << z;
        }
    }
    // Below 10 m the profile has a top: at 1 m, Uz = 54.54 m/s for Uw0 = 167.96 m/s; 100 m/s at 1 m
    // has no Uw0.
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)iso_speed_at_10m(100.0, 1.0); }, "iso_speed_at_10m(speed)", "100 m/s at 1 m"));
    EXPECT_TRUE(test::throws_input_error(
        [] {
            (void)speed_at_10m({.spectrum = Iso19901{}, .speed = 100.0, .reference_height = 1.0});
        },
        "Wind::speed"));
    EXPECT_TRUE(test::throws_input_error([] { (void)iso_speed(10.0, -1.0); }, "iso_speed(height)"));
    const double top = iso_largest_speed_at_10m(1.0);
    EXPECT_LT(iso_speed(top * 0.999, 1.0), iso_speed(top, 1.0));
    EXPECT_LT(iso_speed(top * 1.001, 1.0), iso_speed(top, 1.0));
    const Wind wind{.spectrum = Iso19901{}, .speed = 23.68883169529896, .reference_height = 50.0};
    EXPECT_TRUE(is_close(speed_at_10m(wind), 20.0, 1e-12, 0.0));
    EXPECT_TRUE(is_close(mean_speed(wind, 10.0), 20.0, 1e-12, 0.0));
    EXPECT_TRUE(
        is_close(gust_density_hz(wind, 0.01), iso_density_hz(20.0, 50.0, 0.01), 1e-11, 0.0));
}

TEST(GustSpectra, VariancesAreTheIntegralsOfTheSpectra) {
    const Wind winds[] = {
        {.spectrum = Davenport{}, .speed = 20.0},
        {.spectrum = Harris{}, .speed = 20.0},
        {.spectrum = Harris{.surface_drag = 0.003, .scale_length = 1200.0}, .speed = 30.0},
        {.spectrum = ApiRp2a{}, .speed = 20.0, .reference_height = 10.0},
        {.spectrum = ApiRp2a{.c = 0.05}, .speed = 20.0, .reference_height = 40.0},
        {.spectrum = Iso19901{}, .speed = 20.0},
        {.spectrum = Iso19901{}, .speed = 35.0, .reference_height = 60.0},
    };
    for (const Wind& wind : winds) {
        auto S = [&](double f) { return gust_density_hz(wind, f); };
        double numeric = 0.0;
        if (std::holds_alternative<Iso19901>(wind.spectrum)) {
            numeric = S(0.0) / 600.0 + integrate(S, 1.0 / 600.0, 0.5);
        } else {
            numeric = integrate_to_infinity(S);
        }
        EXPECT_TRUE(is_close(gust_variance(wind), numeric, quadrature_rtol, 0.0)) << wind.speed;
    }
    // Davenport 6 kappa U10^2; Harris 6.677476 kappa U10^2; API sigma^2 = 10.70286.
    EXPECT_TRUE(is_close(gust_variance(winds[0]), 6.0 * 0.0025 * 400.0, analytic_rtol, 0.0));
    EXPECT_TRUE(is_close(gust_variance(winds[1]), 6.677476 * 0.0025 * 400.0, hand_rtol, 0.0));
    EXPECT_TRUE(is_close(gust_variance(winds[3]), 10.70286, hand_rtol, 0.0));
}

TEST(GustSpectra, AngularFrequencyFormHasTheSameVariance) {
    const Wind wind{.spectrum = Harris{}, .speed = 18.0};
    const double f = 0.013;
    EXPECT_TRUE(is_close(
        gust_density(wind, two_pi * f), gust_density_hz(wind, f) / two_pi, analytic_rtol, 0.0));
    EXPECT_TRUE(is_close(integrate_to_infinity([&](double w) { return gust_density(wind, w); }),
                         gust_variance(wind),
                         quadrature_rtol,
                         0.0));
}

TEST(GustSpectra, NoWindNoGust) {
    for (const GustSpectrum s : {GustSpectrum{Davenport{}},
                                 GustSpectrum{Harris{}},
                                 GustSpectrum{ApiRp2a{}},
                                 GustSpectrum{Iso19901{}}}) {
        const Wind calm{.spectrum = s, .speed = 0.0};
        EXPECT_EQ(gust_density_hz(calm, 0.01), 0.0);
        EXPECT_EQ(gust_variance(calm), 0.0);
    }
}

TEST(GustSpectra, RejectBadParameters) {
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)gust_variance({.spectrum = Davenport{}, .speed = -1.0}); }, "Wind::speed"));
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)gust_variance({.spectrum = ApiRp2a{.c = 0.0}, .speed = 10.0}); },
        "ApiRp2a::c",
        "API parameter C must be positive, found 0"));
    EXPECT_TRUE(test::throws_input_error(
        [] {
            (void)gust_variance({.spectrum = Iso19901{}, .speed = 10.0, .reference_height = 0.0});
        },
        "Wind::reference_height"));
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)gust_variance({.spectrum = Harris{.scale_length = -1.0}, .speed = 10.0}); },
        "Harris::scale_length"));
}

} // namespace
} // namespace hawser::env

// Wind force (theory.md 2.3.3): the mean force C V^2 at the relative direction, its heading
// derivative, and the gust force spectrum factor of (T.1): the variance of the force of a
// synthesised gust equals the integral of S_ij = 4 C_i C_j V^2 S_u, which the manual's
// 2 C_i C_j V S_u misses by a factor 2 V.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/loads/wind_load.hpp"

#include "support/close.hpp"
#include "unit/loads/loads_fixtures.hpp"

namespace hawser::loads {
namespace {

using namespace test_fixtures;
using test::is_close;

/// Wind coefficients on 30-degree nodes: C(beta) = (-a cos, b sin, 0, 0, 0, c sin 2 beta).
vessel::DirectionalCoefficients wind_coefficients() {
    vessel::DirectionalCoefficients c;
    c.directions = circle(30.0);
    for (const double b : c.directions)
        c.values.push_back(
            vec6(1.2e3 * std::cos(b), 2.5e3 * std::sin(b), 0, 0, 0, 4.0e4 * std::sin(2 * b)));
    c.six_dof = true;
    return c;
}

env::Wind davenport_wind(double speed, double direction) {
    return env::Wind{.spectrum = env::Davenport{}, .speed = speed, .direction = direction};
}

TEST(WindForce, IsCoefficientTimesSpeedSquaredAtTheRelativeDirection) {
    const vessel::DirectionalInterpolator coefficients(wind_coefficients());
    // Wind going to 120 deg, heading 30 deg: beta_w = 90 deg, a table node.
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(30.0);
    const WindForce F = wind_force(coefficients, davenport_wind(20.0, deg(120.0)), pose);
    EXPECT_TRUE(is_close(F.relative_direction, deg(90.0), 1e-15, 0.0));
    EXPECT_EQ(F.speed, 20.0); // coefficients at 10 m, the wind given at 10 m
    EXPECT_TRUE(is_close(F.force(0), 0.0, 0.0, 1e-9)); // cos 90 deg, rounding of the table
    EXPECT_TRUE(is_close(F.force(1), 2.5e3 * 400.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(F.force(5), 0.0, 0.0, 1e-6));
}

TEST(WindForce, CoefficientHeightMovesTheSpeedAlongTheProfile) {
    const vessel::DirectionalInterpolator coefficients(wind_coefficients());
    const env::Wind wind = davenport_wind(20.0, 0.0);
    const WindForce at10 = wind_force(coefficients, wind, Vec6::Zero());
    const WindForce at40 =
        wind_force(coefficients, wind, Vec6::Zero(), {.coefficient_height = 40.0});
    // Power law (2.14): V(40) = V(10) 4^0.125.
    EXPECT_TRUE(is_close(at40.speed, 20.0 * std::pow(4.0, 0.125), 1e-14, 0.0));
    EXPECT_TRUE(is_close(at40.force(0) / at10.force(0), std::pow(4.0, 0.25), 1e-14, 0.0));
}

TEST(WindForce, HeadingDerivativeMatchesFiniteDifferences) {
    const vessel::DirectionalInterpolator coefficients(wind_coefficients());
    const env::Wind wind = davenport_wind(25.0, deg(200.0));
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(17.0); // beta_w = 183 deg, inside a table interval
    const WindForce F = wind_force(coefficients, wind, pose);
    const Vec6 fd = central_difference(
        [&](double x6) {
            Vec6 p = pose;
            p(5) = x6;
            return wind_force(coefficients, wind, p).force;
        },
        pose(5),
        1e-6);
    // Linear in the direction inside the interval: exact to rounding (~1e-16 F / 1e-6).
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(is_close(F.d_pose(i, 5), fd(i), 1e-7, 1e-6)) << i;
    EXPECT_TRUE(F.d_pose.leftCols<5>().isZero(0.0));
}

TEST(WindGust, VarianceOfTheSynthesisedForceIsTheIntegralOfTheSpectrum) {
    // Gust u(t) = sum_n a_n cos(w_n t + phi_n), a_n = sqrt(2 S_u(w_n) dw), random phases (seed
    // 20240611), sampled at M = 2048 points over one period 2 pi / dw: the time variance of any
    // such sum is sum a_n^2 / 2 exactly (discrete orthogonality, M > 2 N).
    const vessel::DirectionalInterpolator coefficients(wind_coefficients());
    const env::Wind wind = davenport_wind(20.0, deg(40.0)); // beta_w = 40 deg: all C non-zero
    const WindForce mean = wind_force(coefficients, wind, Vec6::Zero());
    const double C = mean.coefficients(1);
    const double V = mean.speed;
    constexpr int N = 500;
    constexpr int M = 2048;
    constexpr double dw = 0.01; // rad/s; w up to 5 rad/s
    std::mt19937 random(20240611u);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
    std::vector<double> amplitude(N), phi(N), omega(N);
    double spectrum_sum = 0.0; // sum_n S_22(w_n) dw of (T.1), the sway auto spectrum
    for (int n = 0; n < N; ++n) {
        omega[n] = (n + 1) * dw;
        amplitude[n] = std::sqrt(2.0 * env::gust_density(wind, omega[n]) * dw);
        phi[n] = phase(random);
    }
    const WindGustSpectra S = wind_gust_spectra(mean, wind, omega);
    for (int n = 0; n < N; ++n)
        spectrum_sum += S.density[n](1, 1) * dw;
    // The force of the instantaneous speed, F = C (V + u)^2 (2.26 applied to V + u), and its
    // linearisation 2 C V u, both minus their means.
    std::vector<double> force(M), linear(M);
    double force_mean = 0.0, linear_mean = 0.0;
    for (int m = 0; m < M; ++m) {
        const double t = m * (2.0 * pi / dw) / M;
        double u = 0.0;
        for (int n = 0; n < N; ++n)
            u += amplitude[n] * std::cos(omega[n] * t + phi[n]);
        force[m] = C * (V + u) * (V + u);
        linear[m] = 2.0 * C * V * u;
        force_mean += force[m] / M;
        linear_mean += linear[m] / M;
    }
    double variance = 0.0;
    double linear_variance = 0.0;
    for (int m = 0; m < M; ++m) {
        variance += (force[m] - force_mean) * (force[m] - force_mean) / M;
        linear_variance += (linear[m] - linear_mean) * (linear[m] - linear_mean) / M;
    }
    // The linearised force 2 C V u: exact to rounding.
    EXPECT_TRUE(is_close(linear_variance, spectrum_sum, 1e-9, 0.0));
    // The full quadratic force adds C^2 var(u^2) ~ 2 C^2 sigma^4 (relative sigma^2 / (2 V^2) =
    // 6 kappa / 2 = 0.75 % for Davenport) and 4 C^2 V E[u^3] (relative skewness * sigma / V, of
    // either sign). Observed ratio 0.989 for this seed, i.e. about -1.9 % from the third
    // moment; 3 % covers it.
    EXPECT_TRUE(is_close(variance, spectrum_sum, 0.03, 0.0)) << variance / spectrum_sum;
    // The manual's 2 C C V S_u is off by 2 V = 40.
    const double manual = spectrum_sum / (2.0 * V);
    EXPECT_FALSE(is_close(variance, manual, 0.5, 0.0));
}

TEST(WindGust, SpectrumIntegratesToFourCCVSquaredSigmaSquared) {
    const vessel::DirectionalInterpolator coefficients(wind_coefficients());
    for (const env::Wind& wind :
         {davenport_wind(20.0, deg(40.0)),
          env::Wind{.spectrum = env::Harris{}, .speed = 15.0, .direction = deg(75.0)},
          env::Wind{.spectrum = env::Iso19901{}, .speed = 30.0, .direction = deg(-130.0)}}) {
        const WindForce mean = wind_force(coefficients, wind, Vec6::Zero());
        const Mat6 covariance = wind_gust_covariance(mean, wind);
        using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
        const double integral = Rule::integrate(
            [&](double w) {
                return wind_gust_density(mean.coefficients, mean.speed, wind, w)(0, 5);
            },
            0.0,
            std::numeric_limits<double>::infinity(),
            15,
            1e-10);
        const double sigma2 = env::gust_variance(wind);
        const double expected =
            4.0 * mean.coefficients(0) * mean.coefficients(5) * mean.speed * mean.speed * sigma2;
        EXPECT_TRUE(is_close(covariance(0, 5), expected, 1e-14, 0.0));
        // Quadrature of the heavy f^-5/3 tail (and the ISO limits' kinks) at 1e-10 requested.
        EXPECT_TRUE(is_close(integral, expected, 1e-6, 0.0));
    }
}

} // namespace
} // namespace hawser::loads

// Wave-drift forces (theory.md 2.3.1, 2.3.2, 2.3.6): mean drift against 2 C m0 and the first
// moment, the slow-drift spectrum of a constant coefficient against an independent quadrature of
// 8 C^2 int S(w) S(w + mu) dw, independence of the number of directions, the a_k factors, the
// heading and velocity derivatives, drift damping, the constant interaction coefficients' sign
// rule (T.2) in all four quadrants and Aranha's estimate of B on a hand-checked table; the
// slow-drift spectra against the previous implementation's values and against an independent
// quadrature of (2.22) with coefficients that depend on frequency and direction.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <variant>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/env/sea_state.hpp"
#include "hawser/loads/frames.hpp"
#include "hawser/loads/wave_drift.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "unit/loads/loads_fixtures.hpp"
#include "unit/loads/slow_drift_reference.hpp"

namespace hawser::loads {
namespace {

using namespace test_fixtures;
using test::is_close;

const Vec6 zero6 = Vec6::Zero();
const Vec2 no_current = Vec2::Zero();

Vec6 constant_coefficients() {
    Vec6 c;
    c << 2.0e4, -1.5e4, 3.0e3, 4.0e5, -2.0e5, 6.0e5; // N/m^2, N m/m^2
    return c;
}

vessel::DriftCoefficients constant_table() {
    return drift_table(frequency_range(0.2, 2.0, 10), circle(30.0), [](double, double) {
        return constant_coefficients();
    });
}

double total_m0(const std::vector<env::DirectionalComponent>& components) {
    double m0 = 0.0;
    for (const auto& c : components)
        m0 += env::spectral_moment(c, 0);
    return m0;
}

TEST(MeanWaveDrift, ConstantCoefficientGivesTwiceCTimesM0) {
    env::SeaState sea = spread_sea(deg(40.0), 4.0, 11);
    sea.swell = env::Swell{.Hs = 2.0, .Tp = 16.0, .direction = deg(-100.0)};
    const auto components = env::directional_components(sea);
    ASSERT_EQ(components.size(), 12u);
    // m0 independently: the spectra's own moments (the spreading weights sum to 1).
    const double m0 = env::spectral_moment(sea.waves->spectrum, 0) +
                      env::spectral_moment(env::WaveSpectrum{*sea.swell}, 0);
    EXPECT_TRUE(is_close(total_m0(components), m0, 1e-12, 0.0)); // weights sum to 1 to rounding
    const vessel::DriftInterpolator drift(constant_table());
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(25.0);
    const MeanWaveDrift F = mean_wave_drift(components, drift, no_current, pose, zero6);
    for (int i = 0; i < 6; ++i) {
        // The weights sum to m0k by construction; left is the rounding of the sums.
        EXPECT_TRUE(is_close(F.force(i), 2.0 * constant_coefficients()(i) * m0, 1e-10, 0.0)) << i;
    }
    EXPECT_TRUE(F.d_pose.isZero(0.0));      // no direction dependence
    EXPECT_GT(F.energy_outside_table, 0.0); // the JONSWAP tail above 2 rad/s
    EXPECT_TRUE(F.warnings.empty());        // ... is below the 1 % warning threshold
}

TEST(MeanWaveDrift, LinearInFrequencyGivesTheFirstMoment) {
    // A numerical spectrum vanishes outside its table, which lies inside the drift table: the
    // hat-function weights must then integrate C = a + b w exactly, F = 2 (a m0 + b m1).
    env::NumericalSpectrum table = two_column_spectrum();
    table.density[0].front() = table.density[0].back() = 0.0;
    table.density[1].front() = table.density[1].back() = 0.0;
    env::SeaState sea;
    sea.waves = env::Waves{table, {}};
    const auto components = env::directional_components(sea);
    ASSERT_EQ(components.size(), 2u);
    constexpr double a = 1.0e4, b = 3.0e4;
    const vessel::DriftInterpolator drift(
        drift_table({0.1, 0.45, 0.7, 0.75, 1.2, 1.9}, circle(90.0), [](double w, double) {
            Vec6 c = Vec6::Zero();
            c(0) = a + b * w;
            return c;
        }));
    const MeanWaveDrift F = mean_wave_drift(components, drift, no_current, zero6, zero6);
    double expected = 0.0;
    for (const auto& c : components)
        expected += 2.0 * (a * env::spectral_moment(c, 0) + b * env::spectral_moment(c, 1));
    // Adaptive Gauss-Kronrod at relative tolerance 1e-10 per interval; the table's kinks are
    // the hardest part.
    EXPECT_TRUE(is_close(F.force(0), expected, 1e-8, 0.0));
    EXPECT_TRUE(is_close(F.energy_outside_table, 0.0, 0.0, 1e-9)); // all energy inside
}

/// Direction- and frequency-dependent coefficients.
Vec6 directional_value(double w, double b) {
    return vec6(1.0e4 * std::cos(b) * (1.0 + w),
                8.0e3 * std::sin(b) * w,
                0.0,
                0.0,
                0.0,
                2.0e5 * std::sin(2.0 * b) * w * w);
}

/// directional_value on 15-degree nodes.
vessel::DriftCoefficients directional_table() {
    return drift_table(frequency_range(0.2, 2.0, 19), circle(15.0), directional_value);
}

TEST(MeanWaveDrift, HeadingDerivativeMatchesFiniteDifferences) {
    env::SeaState sea = spread_sea(deg(33.3), 2.0, 11);
    const auto components = env::directional_components(sea);
    const vessel::DriftInterpolator drift(directional_table());
    const DriftSpectralWeights weights =
        drift_spectral_weights(components, drift.table().frequencies);
    Vec6 pose = Vec6::Zero();
    pose(5) = 0.1234;
    const auto force_at = [&](double heading) {
        Vec6 p = pose;
        p(5) = heading;
        return mean_wave_drift(weights, drift, no_current, p, zero6).force;
    };
    const MeanWaveDrift F = mean_wave_drift(weights, drift, no_current, pose, zero6);
    // The force is piecewise linear in the heading between node crossings (every
    // 15 deg / ~0.6 deg steps apart); a step of 1e-6 rad stays on one piece, so the
    // difference is exact to rounding of ~1e-16 * F / 1e-6.
    const Vec6 fd = central_difference(force_at, pose(5), 1e-6);
    const double scale = F.force.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(is_close(F.d_pose(i, 5), fd(i), 1e-6, 1e-8 * scale)) << i;
}

TEST(MeanWaveDrift, HeadingTurnsTheRelativeDirection) {
    // Long-crested waves going to 90 deg (east); vessel heading 90 deg: the waves go along x1,
    // so the force is the table's value at beta = 0.
    env::SeaState sea = spread_sea(deg(90.0), 0.0, 1);
    const auto components = env::directional_components(sea);
    const vessel::DriftInterpolator drift(directional_table());
    Vec6 pose = Vec6::Zero();
    pose(5) = deg(90.0);
    const MeanWaveDrift F = mean_wave_drift(components, drift, no_current, pose, zero6);
    EXPECT_GT(F.force(0), 0.0);
    // sin(0) = 0: no sway force, no yaw moment (rounding of cos/sin at the nodes only).
    EXPECT_TRUE(is_close(F.force(1), 0.0, 0.0, 1e-9 * F.force(0)));
    EXPECT_TRUE(is_close(F.force(5), 0.0, 0.0, 1e-9 * F.force(0)));
}

TEST(SlowDriftSpectra, ConstantCoefficientMatchesIndependentQuadrature) {
    // Long-crested JONSWAP: one component, a_1 = 1; S_ij = 8 C_i C_j int S(w) S(w + mu) dw.
    const env::SeaState sea = spread_sea(deg(0.0), 0.0, 1);
    const auto components = env::directional_components(sea);
    ASSERT_EQ(components.size(), 1u);
    const vessel::DriftInterpolator drift(constant_table());
    SlowDriftOptions options;
    options.mu = {0.0, 0.02, 0.05, 0.1, 0.2, 0.4};
    const SlowDriftSpectra S = slow_drift_spectra(components, drift, no_current, zero6, options);
    ASSERT_EQ(S.density.size(), options.mu.size());
    EXPECT_EQ(S.direction_factors, std::vector<double>{1.0});
    EXPECT_GE(S.omega_min, 0.0);
    const env::WaveSpectrum& spectrum = sea.waves->spectrum;
    const Vec6 C = constant_coefficients();
    using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
    for (std::size_t l = 0; l < options.mu.size(); ++l) {
        const double mu = options.mu[l];
        const double integral = Rule::integrate(
            [&](double w) { return env::density(spectrum, w) * env::density(spectrum, w + mu); },
            0.0,
            std::numeric_limits<double>::infinity(),
            15,
            1e-12);
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j) {
                // Trapezoid on 400 points over the JONSWAP peak (its sigma jumps at wp), S at
                // w + mu/2 -/+ mu/2 cubic between nodes 4 times finer (explicit mu off the grid)
                // and the cutoffs (1e-3 of the peak above it, 1e-8 below): observed <= 1.3e-5,
                // mostly the cutoffs (over the wave range alone <= 1.5e-6; the previous
                // implementation 1.1e-5 and 5e-6).
                EXPECT_TRUE(is_close(S.density[l](i, j), 8.0 * C(i) * C(j) * integral, 3e-5, 0.0))
                    << "mu " << mu << " (" << i << ", " << j << ")";
            }
        }
    }
}

TEST(SlowDriftSpectra, DefaultGridReachesTheProjectChoice) {
    const env::SeaState sea = spread_sea(deg(0.0), 0.0, 1);
    const auto components = env::directional_components(sea);
    const vessel::DriftInterpolator drift(constant_table());
    const SlowDriftSpectra S = slow_drift_spectra(components, drift, no_current, zero6);
    ASSERT_GE(S.mu.size(), 2u);
    EXPECT_EQ(S.mu.front(), 0.0);
    EXPECT_GE(S.mu.back(), slow_drift_defaults::mu_max - 1e-12);
    EXPECT_TRUE(is_close(S.mu[1], slow_drift_defaults::mu_step, 1e-12, 0.0));
    EXPECT_GT(S.half_power_width, 0.0);
    // Auto spectra are positive and fall off with mu for this smooth spectrum.
    EXPECT_GT(S.density.front()(0, 0), S.density.back()(0, 0));
    EXPECT_GT(S.density.back()(0, 0), 0.0);
    // The wave grid is aligned: mu_step is a whole number of grid steps, at least 400 points.
    const double steps = slow_drift_defaults::mu_step / S.d_omega;
    EXPECT_TRUE(is_close(steps, std::round(steps), 0.0, 1e-9));
    EXPECT_GE((S.omega_max - S.omega_min) / S.d_omega + 1.0, 400.0 - 1e-9);
    // On the aligned grid no interpolation is left: only the trapezoid rule's error.
    const env::WaveSpectrum& spectrum = sea.waves->spectrum;
    const double C = constant_coefficients()(0);
    using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
    for (const std::size_t l : {std::size_t{0}, std::size_t{4}, std::size_t{20}, std::size_t{60}}) {
        const double mu = S.mu[l];
        const double integral = Rule::integrate(
            [&](double w) { return env::density(spectrum, w) * env::density(spectrum, w + mu); },
            0.0,
            std::numeric_limits<double>::infinity(),
            15,
            1e-12);
        // Trapezoid at ~0.008 rad/s over a peak of width sigma wp = 0.044 rad/s and the upper
        // cutoff: observed <= 1e-5.
        EXPECT_TRUE(is_close(S.density[l](0, 0), 8.0 * C * C * integral, 3e-5, 0.0)) << mu;
    }
}

TEST(SlowDriftSpectra, DirectionIndependentCoefficientsGiveTheSameSpectraForAnyNumberOfDirections) {
    // With S_k = w_k S and a_k = 1 / w_k, S_LF = sum_k w_k S_LF,uni = S_LF,uni (theory.md 2.3.2).
    const vessel::DriftInterpolator drift(
        drift_table(frequency_range(0.2, 2.0, 10), circle(30.0), [](double w, double) {
            Vec6 c = constant_coefficients();
            return Vec6(c * (1.0 + 0.5 * w));
        }));
    SlowDriftOptions options;
    options.mu = {0.0, 0.03, 0.1, 0.3};
    const auto reference_components = env::directional_components(spread_sea(deg(20.0), 0.0, 1));
    const SlowDriftSpectra reference =
        slow_drift_spectra(reference_components, drift, no_current, zero6, options);
    const MeanWaveDrift reference_mean =
        mean_wave_drift(reference_components, drift, no_current, zero6, zero6);
    for (const int n : {3, 7, 11, 25}) {
        const auto components = env::directional_components(spread_sea(deg(20.0), 2.0, n));
        ASSERT_EQ(components.size(), static_cast<std::size_t>(n));
        const SlowDriftSpectra S =
            slow_drift_spectra(components, drift, no_current, zero6, options);
        for (std::size_t l = 0; l < options.mu.size(); ++l) {
            for (int i = 0; i < 6; ++i) {
                // Every component has the same shape, hence the same wave grid: equal to rounding.
                EXPECT_TRUE(is_close(S.density[l](i, i), reference.density[l](i, i), 1e-10, 0.0))
                    << n << " directions, mu " << options.mu[l];
            }
        }
        const MeanWaveDrift mean = mean_wave_drift(components, drift, no_current, zero6, zero6);
        for (int i = 0; i < 6; ++i) // quadrature tolerance 1e-10 per interval
            EXPECT_TRUE(is_close(mean.force(i), reference_mean.force(i), 1e-9, 0.0)) << n;
    }
}

/// sqrt(S_ii S_jj): the size of the cross spectrum S_ij (|S_ij| <= it for a spectral matrix),
/// so that a cross spectrum near zero is compared at the size of its autospectra.
double cross_scale(const Mat6& S, int i, int j) {
    return std::sqrt(std::abs(S(i, i) * S(j, j)));
}

/// True when mu / 2 is a whole number of wave-grid steps [-].
bool on_the_wave_grid(double mu, double d_omega) {
    constexpr double whole = 1e-9; // rounding of the quotient
    const double steps = mu / (2.0 * d_omega);
    return std::abs(steps - std::round(steps)) < whole;
}

TEST(SlowDriftSpectra, AgreeWithThePreviousImplementation) {
    // Tolerances relative to sqrt(S_ii S_jj) of the previous spectra:
    // - mu / 2 a whole number of wave steps (the default grid; mu = 0): the previous trapezoid
    //   sums term by term in another order, so rounding only (observed <= 2e-15).
    // - mu off the wave grid: both are O(d_omega^2) rules for the same integral over the same
    //   wave range, the previous one on the wave grid (S(w + mu) and C(w + mu/2) linear on a
    //   table 8 times finer), this one on the grid shifted by mu/2 (C at its points, S cubic on
    //   a table 4 times finer at both ends). They differ by at most the sum of their errors
    //   against the independent quadrature of the next test: over the 200-point LF grid of
    //   cases 0 and 2 <= 2.3e-5 before and <= 1.2e-5 now, their difference <= 2.4e-5 there
    //   (observed <= 1.4e-5 at the stored frequencies).
    constexpr double aligned_rtol = 1e-13;
    constexpr double shifted_rtol = 3e-5;
    std::map<std::pair<int, std::size_t>, Mat6> previous;
    for (const auto& r : previous_slow_drift_spectra()) {
        auto [at, fresh] = previous.try_emplace({r.which, r.l}, Mat6::Zero());
        at->second(r.i, r.j) = at->second(r.j, r.i) = r.value;
    }
    int compared = 0;
    for (int which = 0; which < 4; ++which) {
        const SlowDriftCase c = slow_drift_case(which);
        const vessel::DriftInterpolator drift(c.table);
        const SlowDriftSpectra S =
            slow_drift_spectra(c.components, drift, c.current, c.pose, c.options);
        for (const auto& [key, P] : previous) {
            if (key.first != which) continue;
            ASSERT_LT(key.second, S.mu.size());
            const double mu = S.mu[key.second];
            const double rtol = on_the_wave_grid(mu, S.d_omega) ? aligned_rtol : shifted_rtol;
            for (int i = 0; i < 6; ++i) {
                for (int j = 0; j < 6; ++j) {
                    EXPECT_TRUE(is_close(
                        S.density[key.second](i, j), P(i, j), 0.0, rtol * cross_scale(P, i, j)))
                        << "case " << which << ", mu " << mu << " (" << i << ", " << j << ")";
                }
            }
            ++compared;
        }
    }
    EXPECT_EQ(compared, 15); // every (case, mu) stored: 5 + 4 + 3 + 3
}

/// sum_k a_k 8 int_lo^hi C C^T(w + mu/2, b_k) S_k(w) S_k(w + mu) dw (2.22) with C + B u_rel
/// from the interpolator, by composite 10-point Gauss-Legendre split at every kink of the
/// integrand (the drift table's frequencies - mu/2; each peak frequency at w and w + mu, where
/// JONSWAP's sigma jumps) and into pieces of at most 0.005 rad/s: independent of the wave grid
/// and of the spectrum table.
Mat6 newman_quadrature(const SlowDriftCase& c,
                       const vessel::DriftInterpolator& drift,
                       double mu,
                       double lo,
                       double hi) {
    constexpr double piece = 0.005; // [rad/s], against a peak width sigma wp >= 0.03 rad/s
    using Rule = boost::math::quadrature::gauss<double, 10>;
    std::vector<double> breaks = {lo, hi};
    for (const double f : drift.table().frequencies)
        breaks.push_back(f - 0.5 * mu);
    for (const auto& component : c.components) {
        for (const auto& part : component.parts) {
            const double wp = std::get<env::PeakedPart>(part).omega_p;
            breaks.push_back(wp);
            breaks.push_back(wp - mu);
        }
    }
    std::erase_if(breaks, [&](double b) { return b < lo || b > hi; });
    std::sort(breaks.begin(), breaks.end());
    double m0 = 0.0;
    for (const auto& component : c.components)
        m0 += env::spectral_moment(component, 0);
    const Vec2 u_c = to_vessel_axes(c.current, c.pose(5));
    const Vec3 u_rel(u_c.x(), u_c.y(), 0.0);
    Mat6 sum = Mat6::Zero();
    for (const auto& component : c.components) {
        const double a_k = m0 / env::spectral_moment(component, 0);
        const double beta = relative_direction(component.direction, c.pose(5));
        const auto integrand = [&](double w) -> Mat6 {
            Vec6 C = drift.coefficients(w + 0.5 * mu, beta);
            if (c.options.interaction.drift_damping) {
                const Vec3 dC = drift.damping(w + 0.5 * mu, beta) * u_rel;
                C(0) += dC(0);
                C(1) += dC(1);
                C(5) += dC(2);
            }
            return env::density(component, w) * env::density(component, w + mu) *
                   (C * C.transpose());
        };
        for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
            const double length = breaks[b + 1] - breaks[b];
            const int pieces = static_cast<int>(std::ceil(length / piece));
            for (int p = 0; p < pieces; ++p) {
                const double x0 = breaks[b] + length * p / pieces;
                const double half = 0.5 * length / pieces;
                const double mid = x0 + half;
                for (std::size_t g = 0; g < Rule::abscissa().size(); ++g) {
                    const double x = half * Rule::abscissa()[g];
                    sum += (a_k * half * Rule::weights()[g]) *
                           (integrand(mid - x) + integrand(mid + x));
                }
            }
        }
    }
    return 8.0 * sum;
}

TEST(SlowDriftSpectra, MatchIndependentQuadratureOverTheWaveRange) {
    // The storm with frequency- and direction-dependent 6-DOF coefficients, drift damping and
    // current, explicit mu off the wave grid (case 0) and the default grid (case 1).
    // Trapezoid at d_omega = 0.004 / 0.0025 rad/s across the kinks of C (every 0.1 rad/s) and
    // the jump of S'' at wp, S cubic between nodes 4 times finer: observed <= 9.8e-6 (case 0;
    // the previous implementation <= 8.3e-6 at these five mu, 1.3e-5 over the whole 200-point
    // LF grid against 1.01e-5 now) and <= 2.3e-6 (case 1, both), of sqrt(S_ii S_jj). The wave
    // range leaves out the tail above the 1e-3 cutoff: against the integral to infinity both
    // implementations are off by up to 1.3e-3 for these coefficients, which grow with w.
    constexpr double rtol = 2e-5;
    for (const int which : {0, 1}) {
        const SlowDriftCase c = slow_drift_case(which);
        const vessel::DriftInterpolator drift(c.table);
        const SlowDriftSpectra S =
            slow_drift_spectra(c.components, drift, c.current, c.pose, c.options);
        const std::vector<std::size_t> picks = which == 0
                                                   ? std::vector<std::size_t>{0, 1, 2, 3, 4}
                                                   : std::vector<std::size_t>{0, 10, 40, 120};
        for (const std::size_t l : picks) {
            const Mat6 R = newman_quadrature(c, drift, S.mu[l], S.omega_min, S.omega_max);
            for (int i = 0; i < 6; ++i) {
                for (int j = 0; j < 6; ++j) {
                    EXPECT_TRUE(
                        is_close(S.density[l](i, j), R(i, j), 0.0, rtol * cross_scale(R, i, j)))
                        << "case " << which << ", mu " << S.mu[l] << " (" << i << ", " << j << ")";
                }
            }
        }
    }
}

TEST(SlowDriftSpectra, VersionSixThreeFactorIsTotalOverComponentEnergy) {
    env::SeaState sea = spread_sea(deg(0.0), 2.0, 5);
    sea.swell = env::Swell{.Hs = 2.0, .Tp = 16.0, .direction = deg(90.0)};
    const auto components = env::directional_components(sea);
    const vessel::DriftInterpolator drift(constant_table());
    SlowDriftOptions options;
    options.mu = {0.05};
    const SlowDriftSpectra S = slow_drift_spectra(components, drift, no_current, zero6, options);
    ASSERT_EQ(S.direction_factors.size(), components.size());
    const double m0 = total_m0(components);
    for (std::size_t k = 0; k < components.size(); ++k) {
        EXPECT_TRUE(is_close(
            S.direction_factors[k], m0 / env::spectral_moment(components[k], 0), 1e-14, 0.0));
    }
}

TEST(ConstantInteraction, SignRuleHoldsInAllFourQuadrants) {
    // (T.2): a positive C increases |F| exactly when F(0) and the current have equal signs.
    constexpr double C = 0.3; // s/m
    struct Quadrant {
        double F0, u;
        bool increases;
    };
    for (const Quadrant q : {Quadrant{1.0e5, 1.5, true},
                             Quadrant{-1.0e5, -1.5, true},
                             Quadrant{1.0e5, -1.5, false},
                             Quadrant{-1.0e5, 1.5, false}}) {
        const double F = q.F0 * constant_interaction_factor(q.F0, C, q.u);
        EXPECT_EQ(std::abs(F) > std::abs(q.F0), q.increases) << q.F0 << " " << q.u;
        EXPECT_TRUE(is_close(
            std::abs(F), std::abs(q.F0) * (1.0 + (q.increases ? 1 : -1) * C * 1.5), 1e-15, 0.0));
        EXPECT_GT(constant_interaction_damping(q.F0, C), 0.0); // |F(0)| C > 0 in every quadrant
    }
    EXPECT_EQ(constant_interaction_factor(0.0, C, 2.0), 1.0); // no drift, nothing to scale
}

TEST(ConstantInteraction, MeanForceSpectraAndDampingFollowTheSignRule) {
    // Constant C with surge positive, sway negative; currents in all four quadrants of (u1, u2).
    const env::SeaState sea = spread_sea(deg(0.0), 0.0, 1);
    const auto components = env::directional_components(sea);
    const vessel::DriftInterpolator drift(constant_table());
    const ConstantInteraction cc{.C_x = 0.25, .C_y = 0.35};
    MeanDriftOptions options;
    options.interaction.constant = cc;
    SlowDriftOptions lf;
    lf.interaction.constant = cc;
    lf.mu = {0.05};
    const SlowDriftSpectra S0 = slow_drift_spectra(components, drift, no_current, zero6, lf);
    for (const Vec2& u : {Vec2(1.0, 0.5), Vec2(-1.0, 0.5), Vec2(-1.0, -0.5), Vec2(1.0, -0.5)}) {
        // Heading 0: vessel axes are (north, east).
        const MeanWaveDrift F = mean_wave_drift(components, drift, u, zero6, zero6, options);
        const Vec6 F0 = F.zero_current_force;
        ASSERT_GT(F0(0), 0.0);
        ASSERT_LT(F0(1), 0.0);
        const double fx = 1.0 + cc.C_x * u.x() * 1.0;  // sgn F0x = +1
        const double fy = 1.0 + cc.C_y * u.y() * -1.0; // sgn F0y = -1
        EXPECT_TRUE(is_close(F.force(0), F0(0) * fx, 1e-14, 0.0));
        EXPECT_TRUE(is_close(F.force(1), F0(1) * fy, 1e-14, 0.0));
        EXPECT_EQ(std::abs(F.force(0)) > std::abs(F0(0)), u.x() > 0.0); // signs equal
        EXPECT_EQ(std::abs(F.force(1)) > std::abs(F0(1)), u.y() < 0.0);
        EXPECT_EQ(F.force(5), F0(5)); // yaw is not modified
        EXPECT_TRUE(is_close(F.damping(0, 0), std::abs(F0(0)) * cc.C_x, 1e-14, 0.0));
        EXPECT_TRUE(is_close(F.damping(1, 1), std::abs(F0(1)) * cc.C_y, 1e-14, 0.0));
        const SlowDriftSpectra S = slow_drift_spectra(components, drift, u, zero6, lf);
        EXPECT_TRUE(is_close(S.density[0](0, 0), S0.density[0](0, 0) * fx * fx, 1e-12, 0.0));
        EXPECT_TRUE(is_close(S.density[0](1, 1), S0.density[0](1, 1) * fy * fy, 1e-12, 0.0));
        EXPECT_TRUE(is_close(S.density[0](0, 1), S0.density[0](0, 1) * fx * fy, 1e-12, 0.0));
        EXPECT_TRUE(is_close(S.density[0](5, 5), S0.density[0](5, 5), 1e-12, 0.0));
    }
}

TEST(DriftDamping, ConstantBGivesTwiceBTimesM0AndShiftsTheForce) {
    // (2.34): b = sum_k 2 int S_k B dw = 2 B m0 for a constant B.
    Mat3 B;
    B << 4.0e3, 100.0, 0.0, -200.0, 3.0e3, 50.0, 0.0, 20.0, 2.0e6;
    const vessel::DriftInterpolator drift(drift_table(
        frequency_range(0.2, 2.0, 10),
        circle(30.0),
        [](double, double) { return constant_coefficients(); },
        [&](double, double) { return B; }));
    const auto components = env::directional_components(spread_sea(deg(45.0), 2.0, 11));
    const double m0 = total_m0(components);
    MeanDriftOptions options;
    options.interaction.drift_damping = true;
    const Vec2 current(0.8, -0.3); // north, east; heading 0
    Vec6 v = Vec6::Zero();
    v << 0.2, -0.1, 0.0, 0.0, 0.0, 0.01;
    const MeanWaveDrift F = mean_wave_drift(components, drift, current, zero6, v, options);
    const std::array<int, 3> c = {0, 1, 5};
    for (int r = 0; r < 3; ++r) {
        for (int s = 0; s < 3; ++s) // weights sum to m0k by construction
            EXPECT_TRUE(is_close(F.damping(c[r], c[s]), 2.0 * B(r, s) * m0, 1e-10, 1e-9)) << r << s;
    }
    const Vec3 u_rel(current.x() - v(0), current.y() - v(1), -v(5));
    const Vec3 dF = 2.0 * m0 * B * u_rel;
    for (int r = 0; r < 3; ++r) {
        EXPECT_TRUE(is_close(F.force(c[r]) - F.zero_current_force(c[r]),
                             dF(r),
                             1e-9,
                             1e-9 * F.force.cwiseAbs().maxCoeff()));
    }
    EXPECT_TRUE(F.d_velocity.isApprox(-F.damping));
}

TEST(DriftDamping, DerivativesMatchFiniteDifferences) {
    const vessel::DriftInterpolator drift(
        drift_table(frequency_range(0.2, 2.0, 19), circle(15.0), directional_value, damping_value));
    const auto components = env::directional_components(spread_sea(deg(33.3), 2.0, 11));
    const DriftSpectralWeights weights =
        drift_spectral_weights(components, drift.table().frequencies);
    MeanDriftOptions options;
    options.interaction.drift_damping = true;
    options.interaction.constant = ConstantInteraction{.C_x = 0.3, .C_y = 0.2};
    const Vec2 current(0.9, 0.4);
    Vec6 pose = Vec6::Zero();
    pose(5) = 0.1234;
    Vec6 v = Vec6::Zero();
    v << 0.3, -0.2, 0.0, 0.0, 0.0, 0.02;
    const MeanWaveDrift F = mean_wave_drift(weights, drift, current, pose, v, options);
    const double scale = F.force.cwiseAbs().maxCoeff();
    const auto heading_force = [&](double x6) {
        Vec6 p = pose;
        p(5) = x6;
        return mean_wave_drift(weights, drift, current, p, v, options).force;
    };
    // Piecewise linear in the heading, smooth in the current's rotation: a 1e-6 step leaves a
    // truncation error of ~1e-12 relative.
    const Vec6 fd_heading = central_difference(heading_force, pose(5), 1e-6);
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(is_close(F.d_pose(i, 5), fd_heading(i), 1e-6, 1e-8 * scale)) << i;
    for (const int j : {0, 1, 5}) {
        const auto velocity_force = [&](double x) {
            Vec6 vv = v;
            vv(j) = x;
            return mean_wave_drift(weights, drift, current, pose, vv, options).force;
        };
        // Linear in the velocity: exact to rounding.
        const Vec6 fd = central_difference(velocity_force, v(j), 1e-4);
        for (int i = 0; i < 6; ++i)
            EXPECT_TRUE(is_close(F.d_velocity(i, j), fd(i), 1e-7, 1e-8 * scale)) << i << j;
    }
}

TEST(Aranha, HandCheckedTable) {
    // C1 = a w at every direction; C2 = c * (0, 1, 0, -1) at beta = 0, 90, 180, 270 deg (any w);
    // C6 = 0. L = 120 m, g = 9.81 m/s^2, a = 1e4 N s/m^3, c = 2e4 N/m^2.
    constexpr double a = 1.0e4, c = 2.0e4, L = 120.0, g = 9.81;
    const vessel::DriftCoefficients data =
        drift_table({0.4, 0.6, 0.8}, circle(90.0), [](double w, double b) {
            Vec6 v = Vec6::Zero();
            v(0) = a * w;
            v(1) = c * std::round(std::sin(b)); // exactly 0, 1, 0, -1 at the nodes
            return v;
        });
    const vessel::DriftCoefficients with_b = aranha_drift_damping(data, L, g);
    ASSERT_EQ(with_b.damping.size(), 4u);
    // Central differences: dC1/dw = a (exact, linear); dC1/dbeta = 0; dC2/dw = 0;
    // dC2/dbeta at 0 deg = (C2(90) - C2(270)) / pi = 2c/pi, at 90 deg = (C2(180) - C2(0))/pi = 0.
    //
    // beta = 0, w = 0.6 (cos 1, sin 0), w/g = 0.6/9.81 = 0.0611621:
    //   B11 = (w/g)(w a + 4 C1) = 0.0611621 * (6000 + 24000) = 1834.86
    //   B21 = (w/g)(w dC2/dw + 4 C2) = 0;  B12 = (w/g)(2 dC1/dbeta) = 0
    //   B22 = (w/g)(2 dC2/dbeta) = 0.0611621 * 2 * 12732.40 = 1557.48
    //   B66 = L^2/12 B22 = 1200 * 1557.48 = 1868975;  B16 = B26 = 0
    const Mat3& B0 = with_b.damping[0][1];
    EXPECT_TRUE(is_close(B0(0, 0), 1834.862385, 1e-9, 0.0));
    EXPECT_TRUE(is_close(B0(1, 0), 0.0, 0.0, 1e-9));
    EXPECT_TRUE(is_close(B0(0, 1), 0.0, 0.0, 1e-9));
    EXPECT_TRUE(is_close(B0(1, 1), 1557.480, 1e-6, 0.0)); // hand value to 7 digits
    EXPECT_TRUE(is_close(B0(2, 2), 1200.0 * B0(1, 1), 1e-15, 0.0));
    EXPECT_EQ(B0(0, 2), 0.0);
    EXPECT_EQ(B0(1, 2), 0.0);
    // beta = 90 deg, w = 0.6 (cos 0, sin 1):
    //   B11 = (w/g)(-2 dC1/dbeta) = 0;   B21 = (w/g)(-2 dC2/dbeta) = 0
    //   B12 = (w/g)(w a + 4 C1) = 1834.86;  B22 = (w/g)(w dC2/dw + 4 C2) = 0.0611621 * 8e4 =
    //   4892.97
    const Mat3& B90 = with_b.damping[1][1];
    EXPECT_TRUE(is_close(B90(0, 0), 0.0, 0.0, 1e-9));
    EXPECT_TRUE(is_close(B90(1, 0), 0.0, 0.0, 1e-9));
    EXPECT_TRUE(is_close(B90(0, 1), 1834.862385, 1e-9, 0.0));
    EXPECT_TRUE(is_close(B90(1, 1), 4892.966361, 1e-9, 0.0));
    // beta = 0 at the lowest frequency w = 0.4, one-sided dC1/dw = a:
    //   B11 = (0.4/9.81)(0.4 a + 4 * 0.4 a) = 0.0407747 * 20000 = 815.494
    EXPECT_TRUE(is_close(with_b.damping[0][0](0, 0), 815.4943935, 1e-9, 0.0));
    // No yaw drift: the yaw row of the first two columns is zero.
    EXPECT_EQ(B0(2, 0), 0.0);
    EXPECT_EQ(B0(2, 1), 0.0);
}

TEST(Aranha, HeadSeasGivePositiveSurgeDamping) {
    // C1 > 0 growing with w for waves along x1: a vessel moving with the waves feels less drift,
    // i.e. a force against its motion (theory.md 2.3.6.4 check).
    const Mat3 B = aranha_damping(
        vec6(1.0e4, 0, 0, 0, 0, 0), vec6(2.0e4, 0, 0, 0, 0, 0), Vec6::Zero(), 0.7, 0.0, 150.0);
    EXPECT_GT(B(0, 0), 0.0);
}

TEST(Aranha, RejectsANonPositiveShipLength) {
    EXPECT_TRUE(test::throws_input_error([] { (void)aranha_drift_damping(constant_table(), 0.0); },
                                         "aranha_drift_damping(ship_length)",
                                         "ship length must be > 0, found 0 m"));
}

TEST(SlowDriftSpectra, RejectsInvalidOptions) {
    const vessel::DriftInterpolator drift(constant_table());
    SlowDriftOptions options;
    options.frequency_points = 1;
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)slow_drift_spectra({}, drift, no_current, zero6, options); },
        "SlowDriftOptions::frequency_points"));
    options = {};
    options.mu_step = 0.0;
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)slow_drift_spectra({}, drift, no_current, zero6, options); },
        "SlowDriftOptions::mu_step"));
}

TEST(MeanWaveDrift, WeightsOnOtherFrequenciesAreRejected) {
    const vessel::DriftInterpolator drift(constant_table());
    const auto components = env::directional_components(spread_sea(0.0, 0.0, 1));
    const DriftSpectralWeights weights = drift_spectral_weights(components, std::vector{0.5, 1.0});
    // Weights are made for one table's frequencies: pairing them with another is a bug.
    EXPECT_THROW((void)mean_wave_drift(weights, drift, no_current, zero6, zero6), InternalError);
    EXPECT_TRUE(test::throws_input_error(
        [&] {
            (void)drift_spectral_weights(components, std::vector{1.0, 0.5});
        },
        "drift_spectral_weights(frequencies)",
        "found 0.5 after 1 rad/s"));
}

} // namespace
} // namespace hawser::loads

// The linear LF model (theory.md 2.5.4.1, 2.5.4.3): SDOF closed forms, the refined grid,
// coupled 2-DOF eigensystems solved by hand, and the failure paths.

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/response/lf_model.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::response {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using test::is_close;
using test::throws_input_error;
using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

MatrixXd scalar(double s) {
    return MatrixXd::Constant(1, 1, s);
}

/// SDOF: m = 1e7 kg, natural frequency wn, damping ratio zeta.
LfModel sdof(double wn, double zeta, double m = 1e7) {
    return {scalar(m), scalar(2.0 * zeta * m * wn), scalar(m * wn * wn)};
}

ForceSpectrum white(double S0) {
    return [S0](double) { return MatrixXcd::Constant(1, 1, S0); };
}

/// int_0^w1 w^p S0 |H|^2 dw of an SDOF by adaptive Gauss–Kronrod, split at wn.
double sdof_reference(const LfModel& model, double S0, int p, double w1) {
    const double m = model.M(0, 0), c = model.C(0, 0), k = model.K(0, 0);
    auto f = [&](double w) {
        const double re = k - m * w * w;
        return std::pow(w, p) * S0 / (re * re + c * c * w * w);
    };
    const double wn = std::sqrt(k / m);
    using GK = boost::math::quadrature::gauss_kronrod<double, 61>;
    return GK::integrate(f, 0.0, wn, 15, 1e-12) + GK::integrate(f, wn, w1, 15, 1e-12);
}

TEST(LfModel, WhiteNoiseOnAnSdofGivesPiS0Over2kc) {
    // One-sided spectrum in omega: int_0^inf S0 / ((k - m w^2)^2 + c^2 w^2) dw = pi S0 / (2 k c).
    const double S0 = 1e10; // [N^2 s/rad]
    for (const double zeta : {0.05, 0.005, 0.3}) {
        const LfModel model = sdof(0.05, zeta);
        const LfResponse r = lf_response(model, white(S0));
        ASSERT_TRUE(r.ok()) << r.message;
        const double k = model.K(0, 0), c = model.C(0, 0), m = model.M(0, 0);
        const double closed = pi * S0 / (2.0 * k * c);
        // The grid stops at 0.6 rad/s; the tail S0 / (3 m^2 w1^3) is 1e-5 of the variance at
        // zeta = 0.05 and 0.3, 1e-6 at 0.005. Allow the 0.1 % the issue asks.
        EXPECT_TRUE(is_close(r.responses[0].covariance_x(0, 0), closed, 1e-3, 0.0)) << zeta;
        // Against the same finite range integrated adaptively: the grid's own error, about
        // kappa^2 / 4 = 2.3e-4 for kappa = 0.03 (observed 2.0e-4, 2.3e-4, 2e-5); allow 5e-4.
        const double finite = sdof_reference(model, S0, 0, 0.6);
        EXPECT_TRUE(is_close(r.responses[0].covariance_x(0, 0), finite, 5e-4, 0.0)) << zeta;
        // Velocity: pi S0 / (2 m c) to infinity; the tail S0 / (m^2 w1) is 0.5 % at
        // zeta = 0.05, so compare with the finite range.
        const double finite_v = sdof_reference(model, S0, 2, 0.6);
        EXPECT_TRUE(is_close(r.responses[0].covariance_v(0, 0), finite_v, 5e-4, 0.0)) << zeta;
        EXPECT_LT(finite_v, pi * S0 / (2.0 * m * c));
        EXPECT_TRUE(is_close(r.responses[0].sigma_x(0), std::sqrt(closed), 1e-3, 0.0));
    }
}

TEST(LfModel, RefiningTheGridFurtherChangesSigmaByLessThanAPerMille) {
    // A coupled 3-DOF (surge, sway, yaw) model with lightly damped modes, forced by a coloured
    // and correlated spectrum.
    LfModel model;
    model.M = MatrixXd::Zero(3, 3);
    model.M.diagonal() << 1.2e8, 1.6e8, 2.0e11;
    model.M(1, 2) = model.M(2, 1) = 4e8;
    model.K = MatrixXd::Zero(3, 3);
    model.K.diagonal() << 3.0e5, 4.0e5, 6.0e8;
    model.K(1, 2) = model.K(2, 1) = 5e6;
    model.C = MatrixXd::Zero(3, 3);
    model.C.diagonal() << 4.0e5, 6.0e5, 2.0e9;
    const ForceSpectrum S = [](double w) {
        MatrixXcd s(3, 3);
        const double a = 1e11 / (1.0 + std::pow(w / 0.1, 2));
        s << a, 0.3 * a, Complex(0.0, 0.1) * 50.0 * a, 0.3 * a, 2.0 * a, 20.0 * a,
            Complex(0.0, -0.1) * 50.0 * a, 20.0 * a, 1e4 * a;
        return s;
    };
    const LfResponse base = lf_response(model, S);
    ASSERT_TRUE(base.ok()) << base.message;
    LfGridOptions fine;
    fine.base_points = 1600;
    fine.relative_spacing = 0.0075;
    const LfResponse refined = lf_response(model, S, fine);
    ASSERT_TRUE(refined.ok()) << refined.message;
    EXPECT_GT(refined.omega.size(), 3 * base.omega.size());
    for (Eigen::Index i = 0; i < 3; ++i) {
        EXPECT_TRUE(
            is_close(base.responses[0].sigma_x(i), refined.responses[0].sigma_x(i), 1e-3, 0.0))
            << i;
        EXPECT_TRUE(
            is_close(base.responses[0].sigma_v(i), refined.responses[0].sigma_v(i), 1e-3, 0.0))
            << i;
    }
    // Without the refinement the base grid alone misses the sharp peaks by more.
    LfGridOptions coarse;
    coarse.refine = false;
    const LfResponse unrefined = lf_response(model, S, coarse);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < 3; ++i) {
        worst = std::max(
            worst,
            std::abs(unrefined.responses[0].sigma_x(i) / refined.responses[0].sigma_x(i) - 1));
    }
    double refined_worst = 0.0;
    for (Eigen::Index i = 0; i < 3; ++i) {
        refined_worst =
            std::max(refined_worst,
                     std::abs(base.responses[0].sigma_x(i) / refined.responses[0].sigma_x(i) - 1));
    }
    EXPECT_LT(refined_worst, worst);
    // The covariance is symmetric and positive semi-definite.
    const MatrixXd& P = base.responses[0].covariance_x;
    EXPECT_TRUE(P.isApprox(P.transpose(), 1e-14));
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
}

TEST(LfModel, ResponsesToSeveralSpectraAddUp) {
    const LfModel model = sdof(0.05, 0.05);
    const std::vector<ForceSpectrum> spectra = {
        white(1e10),
        [](double w) { return MatrixXcd::Constant(1, 1, 1e10 * std::exp(-w / 0.05)); }};
    const LfResponse both = lf_response(model, spectra);
    const LfResponse sum = lf_response(model, [](double w) {
        return MatrixXcd::Constant(1, 1, 1e10 + 1e10 * std::exp(-w / 0.05));
    });
    ASSERT_EQ(both.responses.size(), 2u);
    // Same grid, linear in S_F: rounding.
    EXPECT_TRUE(
        is_close(both.responses[0].covariance_x(0, 0) + both.responses[1].covariance_x(0, 0),
                 sum.responses[0].covariance_x(0, 0),
                 1e-13,
                 0.0));
    EXPECT_EQ(both.responses[0].spectra.size(), both.omega.size());
}

TEST(LfModel, TransferMatrixAtZeroFrequencyIsTheCompliance) {
    const LfModel model = sdof(0.05, 0.05);
    const MatrixXcd H0 = lf_transfer_matrix(model, 0.0);
    EXPECT_TRUE(is_close(H0(0, 0).real(), 1.0 / model.K(0, 0), 1e-15, 0.0));
    // At resonance H = 1 / (j wn c).
    const MatrixXcd Hn = lf_transfer_matrix(model, 0.05);
    EXPECT_TRUE(is_close(Hn(0, 0).imag(), -1.0 / (0.05 * model.C(0, 0)), 1e-12, 0.0));
    EXPECT_TRUE(is_close(Hn(0, 0).real(), 0.0, 0.0, 1e-12 / (0.05 * model.C(0, 0))));
}

TEST(LfModel, UndampedSdofEigenvaluesArePlusMinusJOmegaN) {
    const double m = 2e7, k = 8e4; // wn = sqrt(k/m) = 0.0632456 rad/s
    const LfEigensystem e = lf_eigensystem({scalar(m), scalar(0.0), scalar(k)});
    ASSERT_TRUE(e.ok()) << e.message;
    ASSERT_EQ(e.modes.size(), 2u);
    const double wn = std::sqrt(k / m);
    // Eigenvalues of a 2x2 companion matrix: rounding.
    EXPECT_TRUE(is_close(e.modes[0].eigenvalue.imag(), wn, 1e-14, 0.0));
    EXPECT_TRUE(is_close(e.modes[1].eigenvalue.imag(), -wn, 1e-14, 0.0));
    EXPECT_TRUE(is_close(e.modes[0].eigenvalue.real(), 0.0, 0.0, 1e-15));
    EXPECT_TRUE(is_close(*e.modes[0].natural_period, 2.0 * pi / wn, 1e-14, 0.0));
    EXPECT_TRUE(is_close(e.modes[0].damping_ratio, 0.0, 0.0, 1e-13));
    EXPECT_FALSE(e.stable); // alpha = 0 is not < 0
    // Unit eigenvectors (1, lambda)/sqrt(1 + |lambda|^2) up to a complex phase.
    for (const LfMode& mode : e.modes) {
        EXPECT_TRUE(is_close(mode.eigenvector.norm(), 1.0, 1e-15, 0.0));
        const Complex ratio = mode.eigenvector(1) / mode.eigenvector(0);
        EXPECT_TRUE(is_close(std::abs(ratio - mode.eigenvalue), 0.0, 0.0, 1e-14));
    }
}

TEST(LfModel, DampedSdofGivesItsDampingRatioAndDampedPeriod) {
    const double wn = 0.04, zeta = 0.08;
    const LfEigensystem e = lf_eigensystem(sdof(wn, zeta));
    ASSERT_TRUE(e.ok()) << e.message;
    // lambda = -zeta wn +- j wn sqrt(1 - zeta^2); zeta = -alpha/|lambda| (2.59).
    EXPECT_TRUE(is_close(e.modes[0].eigenvalue.real(), -zeta * wn, 1e-13, 0.0));
    EXPECT_TRUE(
        is_close(e.modes[0].eigenvalue.imag(), wn * std::sqrt(1 - zeta * zeta), 1e-13, 0.0));
    EXPECT_TRUE(is_close(e.modes[0].damping_ratio, zeta, 1e-12, 0.0));
    EXPECT_TRUE(is_close(e.modes[0].undamped_frequency(), wn, 1e-13, 0.0));
    EXPECT_TRUE(is_close(
        *e.modes[0].natural_period, 2.0 * pi / (wn * std::sqrt(1 - zeta * zeta)), 1e-13, 0.0));
    EXPECT_TRUE(e.stable);
    EXPECT_LT(e.residual, 1e-14);
}

TEST(LfModel, OverdampedModeHasRealEigenvalues) {
    const LfEigensystem e = lf_eigensystem(sdof(0.05, 2.0));
    ASSERT_TRUE(e.ok()) << e.message;
    // lambda = -wn (zeta -+ sqrt(zeta^2 - 1)), real, ordered by |lambda|.
    const double s = std::sqrt(3.0);
    EXPECT_TRUE(is_close(e.modes[0].eigenvalue.real(), -0.05 * (2.0 - s), 1e-12, 0.0));
    EXPECT_TRUE(is_close(e.modes[1].eigenvalue.real(), -0.05 * (2.0 + s), 1e-12, 0.0));
    for (const LfMode& mode : e.modes) {
        EXPECT_EQ(mode.eigenvalue.imag(), 0.0);
        EXPECT_FALSE(mode.natural_period.has_value());
        EXPECT_EQ(mode.damping_ratio, 1.0);
    }
    EXPECT_TRUE(e.stable);
}

TEST(LfModel, CoupledTwoDofMatchesTheHandEigensolution) {
    // Two unit masses, springs k = 1 to the ground and between them:
    // K = [[2, -1], [-1, 1]], M = I. (K - w^2 M) phi = 0 gives w^2 = (3 -+ sqrt 5)/2 and
    // phi2/phi1 = 2 - w^2 = (1 +- sqrt 5)/2 (the golden ratio 1.618 and -0.618).
    // Proportional damping C = a M: lambda = -a/2 +- j sqrt(w^2 - a^2/4), same real mode shapes.
    const double a = 0.1;
    LfModel model;
    model.M = MatrixXd::Identity(2, 2);
    model.K.resize(2, 2);
    model.K << 2.0, -1.0, -1.0, 1.0;
    model.C = a * model.M;
    const LfEigensystem e = lf_eigensystem(model);
    ASSERT_TRUE(e.ok()) << e.message;
    ASSERT_EQ(e.modes.size(), 4u);
    const double s5 = std::sqrt(5.0);
    const std::array<double, 2> w2 = {(3.0 - s5) / 2.0, (3.0 + s5) / 2.0};
    const std::array<double, 2> shape = {(1.0 + s5) / 2.0, (1.0 - s5) / 2.0};
    for (std::size_t mode = 0; mode < 2; ++mode) {
        const LfMode& upper = e.modes[2 * mode];
        const LfMode& lower = e.modes[2 * mode + 1];
        const double beta = std::sqrt(w2[mode] - a * a / 4.0);
        // A 4x4 eigenproblem: rounding.
        EXPECT_TRUE(is_close(upper.eigenvalue.real(), -a / 2.0, 1e-12, 0.0)) << mode;
        EXPECT_TRUE(is_close(upper.eigenvalue.imag(), beta, 1e-12, 0.0)) << mode;
        EXPECT_EQ(lower.eigenvalue, std::conj(upper.eigenvalue));
        EXPECT_TRUE(is_close(upper.undamped_frequency(), std::sqrt(w2[mode]), 1e-12, 0.0));
        EXPECT_TRUE(is_close(upper.damping_ratio, a / (2.0 * std::sqrt(w2[mode])), 1e-12, 0.0));
        // Displacement part: phi2/phi1 real and equal to the hand mode shape; velocity part =
        // lambda times the displacement part.
        const Complex ratio = upper.eigenvector(1) / upper.eigenvector(0);
        EXPECT_TRUE(is_close(ratio.real(), shape[mode], 1e-12, 0.0)) << mode;
        EXPECT_TRUE(is_close(ratio.imag(), 0.0, 0.0, 1e-12)) << mode;
        EXPECT_TRUE(
            is_close(std::abs(upper.eigenvector(2) - upper.eigenvalue * upper.eigenvector(0)),
                     0.0,
                     0.0,
                     1e-12));
        EXPECT_TRUE(is_close(upper.eigenvector.norm(), 1.0, 1e-14, 0.0));
    }
    EXPECT_TRUE(e.stable);
}

TEST(LfModel, DegreeOfFreedomWithoutStiffnessHasNoFiniteVariance) {
    LfModel model;
    model.M = MatrixXd::Identity(2, 2) * 1e7;
    model.C = MatrixXd::Identity(2, 2) * 1e5;
    model.K = MatrixXd::Zero(2, 2);
    model.K(0, 0) = 1e5; // no stiffness in the second DOF
    const LfResponse r = lf_response(model, [](double) { return MatrixXcd::Identity(2, 2); });
    EXPECT_EQ(r.status, SolveStatus::numerical_failure);
    EXPECT_NE(r.message.find("singular at w = 0"), std::string::npos) << r.message;
    EXPECT_THROW((void)require_converged(r, "LF response"), ConvergenceError);
    // Its eigensystem exists: a zero eigenvalue (free drift) with damping ratio 0.
    const LfEigensystem e = lf_eigensystem(model);
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(std::abs(e.modes[0].eigenvalue), 0.0);
    EXPECT_EQ(e.modes[0].damping_ratio, 0.0);
    EXPECT_FALSE(e.stable);
}

TEST(LfModel, ReportsInvalidInput) {
    LfModel model = sdof(0.05, 0.05);
    model.K = MatrixXd::Identity(2, 2);
    EXPECT_EQ(lf_response(model, white(1.0)).status, SolveStatus::invalid_input);
    EXPECT_EQ(lf_eigensystem(model).status, SolveStatus::invalid_input);
    LfModel massless = sdof(0.05, 0.05);
    massless.M(0, 0) = 0.0;
    const LfEigensystem e = lf_eigensystem(massless);
    EXPECT_EQ(e.status, SolveStatus::invalid_input);
    EXPECT_NE(e.message.find("mass matrix is singular"), std::string::npos);
    LfGridOptions bad;
    bad.omega_max = 0.0;
    EXPECT_EQ(lf_response(sdof(0.05, 0.05), white(1.0), bad).status, SolveStatus::invalid_input);
    // A spectrum of the wrong size.
    const LfResponse wrong =
        lf_response(sdof(0.05, 0.05), [](double) { return MatrixXcd::Identity(2, 2); });
    EXPECT_EQ(wrong.status, SolveStatus::numerical_failure);
}

TEST(LfModel, StatisticsOfACombinationOfDegreesOfFreedom) {
    // Two uncoupled SDOFs under white noise; the combination x1 + 2 x2 has variance
    // var1 + 4 var2 (no cross-spectrum) and Tz from the velocity variances likewise.
    LfModel model;
    model.M = MatrixXd::Identity(2, 2) * 1e7;
    model.C = MatrixXd::Zero(2, 2);
    model.C.diagonal() << 5e4, 8e4;
    model.K = MatrixXd::Zero(2, 2);
    model.K.diagonal() << 2.5e4, 9e4;
    const LfResponse r =
        lf_response(model, [](double) { return MatrixXcd::Identity(2, 2) * 1e10; });
    ASSERT_TRUE(r.ok()) << r.message;
    const Eigen::Vector2d c(1.0, 2.0);
    const SignalStatistics s = lf_statistics(r, 0, c);
    const auto& P = r.responses[0].covariance_x;
    const auto& V = r.responses[0].covariance_v;
    // Sums of the same grid values: rounding.
    EXPECT_TRUE(is_close(s.sigma * s.sigma, P(0, 0) + 4.0 * P(1, 1), 1e-12, 0.0));
    EXPECT_TRUE(
        is_close(*s.zero_crossing_period,
                 2.0 * pi * std::sqrt((P(0, 0) + 4.0 * P(1, 1)) / (V(0, 0) + 4.0 * V(1, 1))),
                 1e-12,
                 0.0));
    EXPECT_GT(s.spectral_width, 0.0); // two peaks: a wide-band combination
    EXPECT_TRUE(s.extreme.ok());
    const std::vector<double> S = lf_combination_spectrum(r, 0, c);
    EXPECT_TRUE(is_close(trapezoid_moments(r.omega, S).order(0), s.sigma * s.sigma, 1e-12, 0.0));
    // MIMOSA's bandwidth (2.61) of the first DOF alone: ~ 2 pi zeta wn for a light damping
    // (zeta = 0.05, wn = 0.05 rad/s: 0.0157 rad/s), within the 10 % the approximation holds to.
    const std::vector<double> S1 = lf_combination_spectrum(r, 0, Eigen::Vector2d(1.0, 0.0));
    EXPECT_TRUE(is_close(spectrum_bandwidth(r.omega, S1), 2.0 * pi * 0.05 * 0.05, 0.1, 0.0));
    EXPECT_TRUE(throws_input_error([&] { (void)lf_statistics(r, 1, c); },
                                   "lf_statistics(spectrum)",
                                   "no force spectrum 1: the response has 1"));
    EXPECT_TRUE(throws_input_error([&] { (void)lf_statistics(r, 0, Eigen::Vector3d::Ones()); },
                                   "lf_statistics(c)",
                                   "3 weights for a model of 2 DOF"));
    EXPECT_TRUE(throws_input_error([&] { (void)lf_combination_spectrum(r, 1, c); },
                                   "lf_combination_spectrum(spectrum)"));
    LfGridOptions no_spectra;
    no_spectra.keep_spectra = false;
    const LfResponse bare = lf_response(
        model, [](double) { return MatrixXcd::Identity(2, 2) * 1e10; }, no_spectra);
    ASSERT_TRUE(bare.ok()) << bare.message;
    EXPECT_TRUE(throws_input_error([&] { (void)lf_combination_spectrum(bare, 0, c); },
                                   "lf_combination_spectrum(response)",
                                   "keep_spectra"));
    // The statistics need no spectra: only the width is lost.
    EXPECT_EQ(lf_statistics(bare, 0, c).spectral_width, 0.0);
}

} // namespace
} // namespace hawser::response

// The LF analysis about the equilibrium (theory.md 2.5.4): the model's assembly (mass, ATA
// gains, linear damping, wind gust spectrum) against a brute-force integration of an uncoupled
// system, the secant line stiffness tending to the tangent one for a small sea, the fixed point
// of the iteration in the example's storm, and the motion statistics built from it.

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/env/current.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/loads/frames.hpp"
#include "hawser/loads/wave_drift.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/lf_analysis.hpp"
#include "hawser/response/motion.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::response {
namespace {

using test::is_close;
using test::throws_input_error;
constexpr double pi = std::numbers::pi;

// ---- an uncoupled linear system: ATA springs and dampers, constant wind coefficients ----

constexpr std::array<double, 3> mass = {5.0e7, 6.0e7, 4.0e10};  // surge, sway, yaw
constexpr std::array<double, 3> added = {1.0e7, 3.0e7, 1.0e10}; //
constexpr std::array<double, 3> gain_p = {2.0e5, 3.0e5, 1.5e8}; // G_P
constexpr std::array<double, 3> gain_v = {1.0e6, 2.0e6, 5.0e9}; // G_V
constexpr std::array<double, 3> linear_damping = {4.0e5, 0.0, 1.0e9};
constexpr std::array<double, 3> wind_coefficient = {1.2e3, 2.0e3, 4.0e4}; // C_1, C_2, C_6

struct LinearCase {
    mooring::PositioningSystem system;
    env::SeaState sea_state;
    vessel::Vessel vessel;
    [[nodiscard]] mooring::SeaStateLoads loads() const { return {system, sea_state}; }
};

LinearCase linear_case() {
    LinearCase c;
    constexpr std::array<int, 3> dof = {0, 1, 5};
    Mat6 M = Mat6::Zero();
    Mat6 A = Mat6::Zero();
    Mat6 B = Mat6::Zero();
    for (std::size_t i = 0; i < 3; ++i) {
        M(dof[i], dof[i]) = mass[i];
        A(dof[i], dof[i]) = added[i];
        B(dof[i], dof[i]) = linear_damping[i];
    }
    c.vessel.name = "uncoupled";
    c.vessel.mass = M;
    c.vessel.added_mass = A;

    mooring::ThrusterAssistance ata;
    ata.position_gain = Eigen::Vector3d(gain_p[0], gain_p[1], gain_p[2]).asDiagonal();
    ata.velocity_gain = Eigen::Vector3d(gain_v[0], gain_v[1], gain_v[2]).asDiagonal();
    c.system.assistance = ata; // no thrusters: delivered without allocation

    // Coefficients equal in every direction: no heading stiffness from the wind.
    vessel::DirectionalCoefficients wind;
    for (int k = 0; k < 12; ++k) {
        wind.directions.push_back(k * pi / 6.0);
        Vec6 v = Vec6::Zero();
        v << wind_coefficient[0], wind_coefficient[1], 0, 0, 0, wind_coefficient[2];
        wind.values.push_back(v);
    }
    wind.six_dof = true;
    c.system.loads.wind.emplace(wind);
    vessel::Damping damping;
    damping.linear = B;
    damping.linear_given = true;
    c.system.loads.damping = damping;
    c.sea_state.wind =
        env::Wind{.spectrum = env::Davenport{}, .speed = 25.0, .direction = pi / 6.0};
    return c;
}

TEST(LfAnalysis, UncoupledLinearSystemMatchesBruteForceIntegration) {
    const LinearCase c = linear_case();
    const LfAnalysis a = lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero());
    ASSERT_TRUE(a.ok()) << a.message;
    // Linear forces: the linearisation returns the model it started from.
    EXPECT_EQ(a.iterations, 1);
    ASSERT_EQ(a.model.K.rows(), 3);

    const env::Wind wind = *c.sea_state.wind;
    const loads::WindForce mean = loads::wind_force(*c.system.loads.wind, wind, Vec6::Zero());
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double m = mass[k] + added[k];
        const double damping = gain_v[k] + linear_damping[k];
        EXPECT_TRUE(is_close(a.model.M(i, i), m, 1e-15, 0.0));
        EXPECT_TRUE(is_close(a.model.K(i, i), gain_p[k], 1e-12, 0.0));
        EXPECT_TRUE(is_close(a.model.C(i, i), damping, 1e-12, 0.0));
        // sigma^2 = int_0^0.6 S_ii / |k - w^2 m + j w c|^2 dw by the trapezoid rule on 200 000
        // points (the model's own grid is about 500 points refined at the resonance).
        const int dof = i == 2 ? 5 : i;
        constexpr int points = 200000;
        const double h = lf_defaults::omega_max / points;
        double variance = 0.0;
        for (int p = 0; p <= points; ++p) {
            const double w = p * h;
            const double S =
                loads::wind_gust_density(mean.coefficients, mean.speed, wind, w)(dof, dof);
            const std::complex<double> z(gain_p[k] - w * w * m, w * damping);
            variance += (p == 0 || p == points ? 0.5 : 1.0) * h * S / std::norm(z);
        }
        // 0.5 %: the bound for the refined grid against brute force.
        EXPECT_TRUE(is_close(a.covariance_x(i, i), variance, 5e-3, 0.0))
            << "dof " << i << ": " << a.covariance_x(i, i) << " vs " << variance;
        // No waves: all of it is wind-induced.
        EXPECT_EQ(a.response.responses[0].covariance_x(i, i), 0.0);
    }
}

TEST(LfAnalysis, RefusesAVesselWithoutMassAndOptionsOutOfRange) {
    LinearCase c = linear_case();
    LfAnalysisOptions options;
    options.tolerance = 0.0;
    EXPECT_TRUE(throws_input_error(
        [&] { (void)lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero(), options); },
        "LfAnalysisOptions::tolerance",
        "in (0, 1), found 0"));
    options = {};
    options.max_iterations = 0;
    EXPECT_TRUE(throws_input_error(
        [&] { (void)lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero(), options); },
        "LfAnalysisOptions::max_iterations",
        "at least 1, found 0"));
    c.vessel.mass.reset();
    EXPECT_TRUE(
        throws_input_error([&] { (void)lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero()); },
                           "Vessel::mass",
                           "'uncoupled'"));
    MotionOptions wf_only;
    wf_only.lf = false;
    EXPECT_TRUE(throws_input_error(
        [&] { (void)motion_analysis(c.system, c.loads(), c.vessel, Vec6::Zero(), wf_only); },
        "Vessel::motion",
        "'uncoupled'"));
}

TEST(LfAnalysis, LinesFailingAtTheMeanPoseAreAStatusNotAThrow) {
    mooring::PositioningSystem system =
        mooring::make_positioning_system(test::spread(4), nullptr, {});
    system.lines[2].model.segments[0].length = -1.0; // the line solver refuses it
    const LinearCase c = linear_case();
    LfAnalysis a;
    ASSERT_NO_THROW(
        a = lf_analysis(system, mooring::SeaStateLoads{}, c.vessel, system.initial_pose));
    EXPECT_EQ(a.status, SolveStatus::numerical_failure);
    EXPECT_NE(a.message.find("the lines fail at the mean pose: "), std::string::npos) << a.message;
    EXPECT_NE(a.message.find("line 3"), std::string::npos) << a.message;
}

// ---- the example ----

struct ExampleCase {
    io::LoadedCase loaded;
    mooring::PositioningSystem system;
    mooring::SeaStateLoads loads;
    mooring::Equilibrium equilibrium;
};

ExampleCase example(bool six_dof, std::optional<env::SeaState> sea = std::nullopt) {
    ExampleCase e{io::load_case(std::string(HAWSER_SOURCE_DIR) + "/examples/semi-400m/case.toml"),
                  {},
                  {},
                  {}};
    loads::EnvironmentForceOptions options = e.loaded.file.force_options;
    options.dof = DofModel::with_six_dof(six_dof);
    e.system = mooring::make_positioning_system(e.loaded.mooring, &*e.loaded.vessel, options);
    e.loads = mooring::SeaStateLoads(e.system, sea.value_or(e.loaded.sea_state));
    e.equilibrium = mooring::find_equilibrium(e.system, e.loads);
    return e;
}

TEST(LfAnalysis, RefusesAnIterationCapBeyondItsLimit) {
    const LinearCase c = linear_case();
    LfAnalysisOptions options;
    options.max_iterations = lf_analysis_defaults::max_iterations_limit + 1;
    try {
        (void)lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero(), options);
        ADD_FAILURE() << "max_iterations beyond the limit must be refused";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "LfAnalysisOptions::max_iterations");
        EXPECT_NE(std::string(e.what()).find("max_iterations_limit"), std::string::npos)
            << e.what();
    }
    options.max_iterations = lf_analysis_defaults::max_iterations_limit;
    EXPECT_TRUE(lf_analysis(c.system, c.loads(), c.vessel, Vec6::Zero(), options).ok());
}

TEST(LfAnalysis, SecantLineStiffnessTendsToTheTangentInASmallSea) {
    // Hs 0.5 m, wind 3 m/s, no current: the LF motion is centimetres, where the regression (T.3)
    // of the lines equals their tangent stiffness; a wrong map from the body displacement to
    // the pose (the heading is 20 degrees) would show here as a rotated matrix.
    env::SeaState small;
    small.waves = env::Waves{env::Jonswap{.Hs = 0.5, .Tp = 8.0, .direction = pi}, {}};
    small.wind = env::Wind{.spectrum = env::Iso19901{}, .speed = 3.0, .direction = pi};
    ExampleCase e = example(false, small);
    // In so small a sea the wave-drift damping is nearly nil: 5 % of critical in yaw from the
    // example's M66 + A66 (1.24e11 kg m^2) and line stiffness (6.6e8 N m/rad) keeps the yaw
    // mode finite.
    vessel::Vessel damped = *e.loaded.vessel;
    damped.damping.linear(5, 5) = 2.0 * 0.05 * std::sqrt(1.24e11 * 6.6e8);
    damped.damping.linear_given = true;
    e.system =
        mooring::make_positioning_system(e.loaded.mooring, &damped, e.loaded.file.force_options);
    e.loads = mooring::SeaStateLoads(e.system, small);
    e.equilibrium = mooring::find_equilibrium(e.system, e.loads);
    ASSERT_TRUE(e.equilibrium.ok());
    const LfAnalysis a = lf_analysis(e.system, e.loads, damped, e.equilibrium.solution.pose);
    ASSERT_TRUE(a.ok()) << a.message;
    const Mat3 tangent = e.equilibrium.forces.mooring.planar_stiffness();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // 1e-3 of sqrt(K_ii K_jj) (the scale of the entry in its own units): the secant
            // over +-sigma (centimetres) differs from the tangent by about sigma^2 K'' / 6.
            const double scale = std::sqrt(tangent(i, i) * tangent(j, j));
            EXPECT_NEAR(a.parts.lines(i, j), tangent(i, j), 1e-3 * scale)
                << "K(" << i << ", " << j << ")";
        }
}

TEST(LfAnalysis, ExampleStormReachesAFixedPoint) {
    const ExampleCase e = example(false);
    ASSERT_TRUE(e.equilibrium.ok());
    const LfAnalysisOptions options;
    const LfAnalysis a =
        lf_analysis(e.system, e.loads, *e.loaded.vessel, e.equilibrium.solution.pose, options);
    ASSERT_TRUE(a.ok()) << a.message;
    EXPECT_GE(a.iterations, 2);
    EXPECT_LT(a.residual, options.tolerance);
    EXPECT_TRUE(a.response.eigensystem.stable);
    // The stopping rule: the last two steps on the iteration grid agree to the tolerance, and
    // the answer on the final grid is the same model solved there.
    ASSERT_GE(a.history.size(), 3U);
    const auto& last = a.history.back();
    const auto& coarse = a.history[a.history.size() - 2];
    const auto& before = a.history[a.history.size() - 3];
    EXPECT_TRUE(last.final_grid);
    EXPECT_FALSE(coarse.final_grid);
    for (Eigen::Index i = 0; i < 3; ++i) {
        EXPECT_LT(std::abs(coarse.sigma_x(i) - before.sigma_x(i)),
                  options.tolerance * coarse.sigma_x(i));
        EXPECT_LT(std::abs(last.sigma_x(i) - coarse.sigma_x(i)),
                  options.grid_change_limit * last.sigma_x(i));
    }
    // Iterating on the final grid throughout gives the same answer to the coarse grid's error
    // (2.5e-3 of a resonant variance, 1.3e-3 of sigma) plus the fixed point's tolerance.
    LfAnalysisOptions fine = options;
    fine.coarse_iterations = false;
    const LfAnalysis b =
        lf_analysis(e.system, e.loads, *e.loaded.vessel, e.equilibrium.solution.pose, fine);
    ASSERT_TRUE(b.ok()) << b.message;
    for (Eigen::Index i = 0; i < 3; ++i)
        EXPECT_TRUE(
            is_close(std::sqrt(a.covariance_x(i, i)), std::sqrt(b.covariance_x(i, i)), 3e-3, 0.0))
            << "dof " << i;
    // Surge and sway LF motions of a 400 m-depth semi in a 100-year storm: metres, not mm or km.
    EXPECT_GT(last.sigma_x(0), 0.5);
    EXPECT_LT(last.sigma_x(0), 50.0);
    // Quadratic current damping: the linearised C grows with sigma_v beyond the tangent.
    EXPECT_GT(a.parts.damping(0, 0), 0.0);
}

TEST(LfAnalysis, DriftResponseMatchesBruteForceIntegration) {
    // The example's final model under its own LF drift spectrum (2.23, Aranha interaction),
    // integrated on 200 000 uniform points: the refined grid of about 860 points must agree to
    // the 0.5 %.
    const ExampleCase e = example(false);
    const Vec6 pose = e.equilibrium.solution.pose;
    const LfAnalysis a = lf_analysis(e.system, e.loads, *e.loaded.vessel, pose);
    ASSERT_TRUE(a.ok()) << a.message;
    loads::SlowDriftOptions drift;
    drift.interaction = e.system.load_options.interaction;
    const auto components = env::directional_components(e.loads.sea_state());
    const loads::SlowDriftSpectra S =
        loads::slow_drift_spectra(components,
                                  *e.system.loads.drift,
                                  env::vessel_current(e.loads.sea_state().current),
                                  pose,
                                  drift);
    constexpr std::array<int, 3> dof = {0, 1, 5};
    const auto force = [&](double w) {
        Eigen::Matrix3cd F = Eigen::Matrix3cd::Zero();
        const auto upper = std::upper_bound(S.mu.begin(), S.mu.end(), w);
        if (upper == S.mu.begin() || upper == S.mu.end()) return F;
        const auto j = static_cast<std::size_t>(upper - S.mu.begin());
        const double t = (w - S.mu[j - 1]) / (S.mu[j] - S.mu[j - 1]);
        const Mat6 D = (1.0 - t) * S.density[j - 1] + t * S.density[j];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                F(r, c) = D(dof[static_cast<std::size_t>(r)], dof[static_cast<std::size_t>(c)]);
        return F;
    };
    const Eigen::Matrix3cd M = a.model.M.cast<std::complex<double>>();
    const Eigen::Matrix3cd C = a.model.C.cast<std::complex<double>>();
    const Eigen::Matrix3cd K = a.model.K.cast<std::complex<double>>();
    constexpr int points = 200000;
    const double h = lf_defaults::omega_max / points;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int p = 0; p <= points; ++p) {
        const double w = p * h;
        const Eigen::Matrix3cd H = (K - w * w * M + std::complex<double>(0.0, w) * C).inverse();
        covariance += (p == 0 || p == points ? 0.5 : 1.0) * h * (H * force(w) * H.adjoint()).real();
    }
    for (Eigen::Index i = 0; i < 3; ++i)
        EXPECT_TRUE(
            is_close(a.response.responses[0].covariance_x(i, i), covariance(i, i), 5e-3, 0.0))
            << "dof " << i << ": " << a.response.responses[0].covariance_x(i, i) << " vs "
            << covariance(i, i);
}

TEST(LfAnalysis, SixDofWithoutVerticalDampingSaysWhichDofNeedsIt) {
    ExampleCase e = example(true);
    vessel::Vessel undamped = *e.loaded.vessel;
    undamped.damping.linear = Mat6::Zero(); // the example's heave, roll and pitch damping
    loads::EnvironmentForceOptions options = e.loaded.file.force_options;
    options.dof = DofModel::full();
    e.system = mooring::make_positioning_system(e.loaded.mooring, &undamped, options);
    e.loads = mooring::SeaStateLoads(e.system, e.loaded.sea_state);
    e.equilibrium = mooring::find_equilibrium(e.system, e.loads);
    ASSERT_TRUE(e.equilibrium.ok()) << e.equilibrium.solution.message;
    const LfAnalysis a = lf_analysis(e.system, e.loads, undamped, e.equilibrium.solution.pose);
    EXPECT_EQ(a.status, SolveStatus::numerical_failure);
    EXPECT_NE(a.message.find("has no damping"), std::string::npos) << a.message;
}

TEST(LfAnalysis, SixDofExampleIncludesTheHydrostaticsAndTheVerticalDamping) {
    const ExampleCase e = example(true);
    ASSERT_TRUE(e.equilibrium.ok()) << e.equilibrium.solution.message;
    const vessel::Vessel& v = *e.loaded.vessel;
    const LfAnalysis a = lf_analysis(e.system, e.loads, v, e.equilibrium.solution.pose);
    ASSERT_TRUE(a.ok()) << a.message;
    ASSERT_EQ(a.model.K.rows(), 6);
    // Heave: the hydrostatic stiffness (2.32) is part of K. A body heave at the mean roll and
    // pitch (a few mrad here) lifts the vessel by cos(roll) cos(pitch) of it: 1e-4 relative.
    EXPECT_TRUE(is_close(a.parts.hydrostatic(2, 2), (*v.hydrostatic)(0, 0), 1e-4, 0.0));
    // The linear damping of the vessel data (236xx) enters C as it is (a linear force is its
    // own regression, to rounding).
    for (Eigen::Index i = 2; i < 5; ++i) {
        ASSERT_GT(v.damping.linear(i, i), 0.0);
        EXPECT_TRUE(is_close(a.parts.damping(i, i), v.damping.linear(i, i), 1e-9, 0.0));
    }
    for (Eigen::Index i = 0; i < 6; ++i)
        EXPECT_TRUE(std::isfinite(std::sqrt(a.covariance_x(i, i))));
}

TEST(MotionAnalysis, CombinesWfAndLfByTheManualsRules) {
    const ExampleCase e = example(false);
    MotionOptions options;
    options.point = Vec3(40.0, -30.0, -20.0);
    options.direction = pi / 4.0;
    const MotionResult m =
        motion_analysis(e.system, e.loads, *e.loaded.vessel, e.equilibrium.solution.pose, options);
    ASSERT_TRUE(m.lf && m.lf->ok()) << m.lf->message;
    for (int j : {0, 1, 5}) {
        const ResponseStatistics& r = m.components[static_cast<std::size_t>(j)];
        ASSERT_TRUE(r.wf && r.lf && r.total_max);
        const LfResponseStatistics& lf = *r.lf;
        // (2.63) and sigma^2 = sigma_wave^2 + sigma_wind^2, to rounding.
        EXPECT_TRUE(is_close(lf.sigma * lf.sigma,
                             lf.wave.sigma * lf.wave.sigma + lf.wind.sigma * lf.wind.sigma,
                             1e-12,
                             0.0));
        EXPECT_TRUE(is_close(lf.max_non_gaussian,
                             std::hypot(lf.non_gaussian.extreme.value, lf.wind.extreme.value),
                             1e-14,
                             0.0));
        EXPECT_EQ(lf.max, lf.max_non_gaussian); // the default: non-Gaussian
        // (2.64)
        const double total = std::max(2.0 * lf.sigma + r.wf->position.extreme.value,
                                      2.0 * r.wf->position.sigma + lf.max);
        EXPECT_TRUE(is_close(*r.total_max, total, 1e-14, 0.0));
    }
    // B_F of a single DOF is the bandwidth (2.61) of its own force spectrum S_ii (SISO, D-58:
    // the stiffness scaling of the projection leaves it unchanged), to rounding.
    for (const int i : {0, 1, 2}) {
        std::vector<double> S;
        for (const auto& F : m.lf->wave_force)
            S.push_back(F(i, i));
        const int component = i == 2 ? 5 : i;
        const auto& lf = *m.components[static_cast<std::size_t>(component)].lf;
        if (lf.non_gaussian.method != LfExtremeMethod::stansberg) continue;
        EXPECT_TRUE(
            is_close(lf.force_bandwidth, spectrum_bandwidth(m.lf->response.omega, S), 1e-12, 0.0))
            << "dof " << i;
    }
    // 3 DOF: no LF heave, roll, pitch.
    EXPECT_FALSE(m.components[2].lf);
    // Point sway = sway + r1 yaw in the LF model.
    const int yaw = m.lf->index_of(5);
    const Eigen::Vector3d c(0.0, 1.0, 40.0);
    EXPECT_TRUE(
        is_close(m.point[1].lf->sigma, std::sqrt(c.dot(m.lf->covariance_x * c)), 1e-12, 0.0));
    EXPECT_EQ(yaw, 2);
    // One fairlead result per intact line, each along its line.
    EXPECT_EQ(m.fairleads.size(), e.system.lines.size());
    ASSERT_TRUE(m.specific_force);
    EXPECT_GT((*m.specific_force)[2].sigma, 0.0);
}

} // namespace
} // namespace hawser::response

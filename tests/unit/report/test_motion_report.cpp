// The motion report and its JSON on hand-built results: values in the right units and columns,
// the statistic named, absent parts left out or null, the manual's eigenvalue format.

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/report/motion_report.hpp"
#include "hawser/report/tables.hpp"

#include "support/close.hpp"

namespace hawser::report {
namespace {

using response::MotionResult;

response::SignalStatistics signal(double sigma, std::optional<double> tz, double max) {
    response::SignalStatistics s;
    s.sigma = sigma;
    s.significant = 2.0 * sigma;
    s.zero_crossing_period = tz;
    s.spectral_width = 0.5;
    s.extreme.value = max;
    s.extreme.status = response::ExtremeStatus::ok;
    s.extreme.cycles = tz ? 10800.0 / *tz : 0.0;
    return s;
}

response::WfResponseStatistics wf(double sigma, double tz) {
    response::WfResponseStatistics s;
    s.position = signal(sigma, tz, 3.7 * sigma);
    const double omega = 2.0 * std::numbers::pi / tz;
    s.velocity = signal(sigma * omega, tz * 0.9, 3.6 * sigma * omega);
    s.acceleration = signal(sigma * omega * omega, tz * 0.8, 3.5 * sigma * omega * omega);
    return s;
}

response::LfResponseStatistics lf(double wave, double wind, std::optional<double> tz) {
    response::LfResponseStatistics s;
    s.wave = signal(wave, tz, 3.0 * wave);
    s.wind = signal(wind, tz, 3.1 * wind);
    s.sigma = std::hypot(wave, wind);
    s.significant = 2.0 * s.sigma;
    s.zero_crossing_period = tz;
    s.non_gaussian.extreme.value = 4.0 * wave;
    s.non_gaussian.method = response::LfExtremeMethod::stansberg;
    s.max_rayleigh = std::hypot(3.0 * wave, 3.1 * wind);
    s.max_non_gaussian = std::hypot(4.0 * wave, 3.1 * wind);
    s.max = s.max_non_gaussian;
    return s;
}

/// A 3-DOF result: WF for all six components, LF for surge, sway and yaw, the total where both.
MotionResult sample() {
    MotionResult r;
    r.dof = DofModel::planar();
    r.mean_pose << 1.5, -10.0, 0.0, 0.0, 0.0, units::from_degrees(20.0);
    r.gravity = 9.81;
    const std::array<double, 6> sigma = {1.2, 0.8, 2.1, 0.01, 0.02, 0.005};
    for (std::size_t i = 0; i < 6; ++i)
        r.components[i].wf = wf(sigma[i], 10.0 + static_cast<double>(i));
    r.components[0].lf = lf(3.0, 4.0, 120.0);
    r.components[1].lf = lf(1.0, 2.0, std::nullopt); // no velocity: no Tz
    r.components[5].lf = lf(0.02, 0.01, 90.0);
    for (const std::size_t i : {0u, 1u, 5u})
        r.components[i].total_max = 10.0 + static_cast<double>(i);
    response::WfGridSummary g;
    g.omega_min = 0.2;
    g.omega_max = 2.0;
    g.d_omega = 1.8 / 199.0;
    g.frequencies = 200;
    g.components = 1;
    r.wf_grid = g;

    response::LfAnalysis a;
    a.dofs = {0, 1, 5};
    a.model.M = Eigen::MatrixXd::Identity(3, 3) * 5e7;
    a.model.C = Eigen::MatrixXd::Identity(3, 3) * 1e5;
    a.model.K = Eigen::MatrixXd::Identity(3, 3) * 2e5;
    a.parts.mass = a.model.M * 0.8;
    a.parts.added_mass = a.model.M * 0.2;
    a.parts.lines = a.model.K;
    a.parts.environment = Eigen::MatrixXd::Zero(3, 3);
    a.response.eigensystem.status = SolveStatus::converged;
    a.response.eigensystem.stable = true;
    response::LfMode m;
    m.eigenvalue = {-0.0024118, 0.028435};
    m.eigenvector = Eigen::VectorXcd::Zero(6);
    m.eigenvector[0] = {0.5, -0.25};
    m.natural_period = 2.0 * std::numbers::pi / 0.028435;
    m.damping_ratio = 0.0845;
    a.response.eigensystem.modes.push_back(m);
    m.eigenvalue = std::conj(m.eigenvalue);
    a.response.eigensystem.modes.push_back(m);
    response::LfMode overdamped;
    overdamped.eigenvalue = {-0.5, 0.0};
    overdamped.eigenvector = Eigen::VectorXcd::Zero(6);
    overdamped.damping_ratio = 1.0;
    a.response.eigensystem.modes.push_back(overdamped);
    a.response.omega = std::vector<double>(451, 0.0);
    response::LfIteration first;
    first.sigma_x = Eigen::Vector3d(4.0, 2.0, 0.02);
    first.sigma_v = Eigen::Vector3d(0.2, 0.1, 0.001);
    response::LfIteration second = first;
    second.sigma_x[0] = 5.0;
    second.change = 0.25;
    second.relaxed = true;
    a.history = {first, second};
    a.gauss_hermite_points = 2;
    a.status = SolveStatus::converged;
    a.iterations = 2;
    a.residual = 0.25;
    r.lf = a;
    r.options.lf_analysis.linearisation.quadrature.points = 2;
    return r;
}

bool contains(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

TEST(FortranE, PrintsTheManualsEigenvalueFormat) {
    EXPECT_EQ(fortran_e(-0.0024118, 13), "  -.24118E-02");
    EXPECT_EQ(fortran_e(0.028435, 12), "  .28435E-01");
    EXPECT_EQ(fortran_e(-0.028435, 12), " -.28435E-01");
    EXPECT_EQ(fortran_e(0.0, 12), "  .00000E+00");
    EXPECT_EQ(fortran_e(12345.6, 0), ".12346E+05");
    EXPECT_EQ(fortran_e(0.1, 0), ".10000E+00");              // an exact power of ten
    EXPECT_EQ(fortran_e(0.999996, 0), ".10000E+01");         // rounds up into the next decade
    EXPECT_EQ(fortran_e(-1e-300 * 1e-5, 0), "-.10000E-304"); // three-digit exponent
}

TEST(MotionReport, EigenvaluesArePrintedAsTheManualsComplexPairs) {
    const auto r = sample();
    const auto text = eigensystem_block(r.lf->response.eigensystem, false);
    EXPECT_TRUE(contains(text, " *** Eigenvalues ***"));
    EXPECT_TRUE(contains(text, " (  -.24118E-02,  .28435E-01)\n")) << text;
    EXPECT_TRUE(contains(text, " (  -.24118E-02, -.28435E-01)\n")) << text;
    EXPECT_FALSE(contains(text, "Eigenvectors"));
    // 2 pi / 0.028435 = 220.97 s; the real eigenvalue has no period.
    EXPECT_TRUE(contains(text, "220.97")) << text;
    EXPECT_TRUE(contains(text, "    3                   -         1.0000")) << text;
    const auto with_vectors = eigensystem_block(r.lf->response.eigensystem, true);
    EXPECT_TRUE(contains(with_vectors, " *** Eigenvectors ***"));
    EXPECT_TRUE(contains(with_vectors, " Eigenvector   1\n (   .50000E+00, -.25000E+00)"))
        << with_vectors;
}

TEST(MotionReport, WithoutMatricesOnlyTheModesArePrinted) {
    const auto text = motion_report(sample());
    EXPECT_TRUE(contains(text, " * LF MODES *"));
    EXPECT_TRUE(contains(text, "220.97"));
    EXPECT_FALSE(contains(text, "Eigenvalues"));
    EXPECT_FALSE(contains(text, "LF MODEL MATRICES"));
    EXPECT_TRUE(contains(text, " * LF ITERATIONS *"));
}

TEST(MotionReport, WfTableInMetresAndDegreesWithTheStatisticNamed) {
    auto r = sample();
    const auto text = wf_motion_table(r);
    EXPECT_TRUE(contains(text, " * WF MOTION *"));
    EXPECT_TRUE(contains(text, "(expected)"));
    EXPECT_TRUE(contains(text, " Maxima: Expected\n"));
    // Surge: sigma 1.2 m, 2 sigma, 3.7 sigma, Tz 10 s, width 0.5.
    EXPECT_TRUE(contains(text, " Surge (m)           1.200       2.400       4.440        10.00"))
        << text;
    // Roll: 0.01 rad = 0.573 deg.
    EXPECT_TRUE(contains(text, " Roll (deg)          0.573       1.146       2.120        13.00"))
        << text;
    r.options.statistics.statistic = response::ExtremeStatistic::quantile;
    r.options.statistics.quantile = 0.95;
    const auto quantile = wf_motion_table(r);
    EXPECT_TRUE(contains(quantile, "(q = 0.95)"));
    EXPECT_TRUE(contains(quantile, " Maxima: Quantile, q = 0.95\n"));
}

TEST(MotionReport, FewCyclesExtremesAreMarked) {
    auto r = sample();
    r.components[2].wf->position.extreme.status = response::ExtremeStatus::few_cycles;
    const auto text = wf_motion_table(r);
    EXPECT_TRUE(contains(text, "7.770*")) << text; // heave 3.7 x 2.1
    EXPECT_TRUE(contains(text, "fewer than e zero up-crossings"));
}

TEST(MotionReport, VelocityAndAccelerationTablesUseTheirUnits) {
    const auto r = sample();
    const auto v = wf_derivative_table(r, 1);
    EXPECT_TRUE(contains(v, "WF MOTION. VELOCITY"));
    // Surge velocity sigma: 1.2 x 2 pi / 10 = 0.754 m/s.
    EXPECT_TRUE(
        contains(v, fmt::format(" Surge (m/s)         {:.3f}", 1.2 * 0.2 * std::numbers::pi)))
        << v;
    EXPECT_TRUE(contains(v, "Yaw (deg/s)"));
    const auto a = wf_derivative_table(r, 2);
    EXPECT_TRUE(contains(a, "WF MOTION. ACCELERATION"));
    EXPECT_TRUE(contains(a, "Heave (m/s2)"));
}

TEST(MotionReport, LfTableHasTheThreeDofsAndBothExtremes) {
    const auto r = sample();
    const auto text = lf_motion_table(r);
    EXPECT_TRUE(contains(text, " * LF MOTION *"));
    // Surge: sigma 5 = hypot(3, 4), wave 3, wind 4, significant 10, Tz 120 s,
    // Rayleigh hypot(9, 12.4) = 15.322, non-Gaussian hypot(12, 12.4) = 17.256, used the latter.
    EXPECT_TRUE(contains(text,
                         " Surge (m)           5.000       3.000       4.000      10.000      "
                         "120.00      15.322       17.256       17.256"))
        << text;
    // Sway has no Tz.
    EXPECT_TRUE(contains(text,
                         " Sway (m)            2.236       1.000       2.000       4.472      "
                         "     -"))
        << text;
    EXPECT_FALSE(contains(text, "Heave"));
    EXPECT_FALSE(contains(text, "Roll"));
    EXPECT_TRUE(contains(text, "Yaw (deg)"));
    EXPECT_TRUE(contains(text, "Max LF: Non-Rayleigh based"));
}

TEST(MotionReport, AFailedLfAnalysisSaysSo) {
    auto r = sample();
    for (auto& c : r.components) {
        c.lf.reset();
        c.total_max.reset();
    }
    r.lf->status = SolveStatus::max_iterations;
    r.lf->message = "LF iteration: change 0.2 after 50 iterations";
    const auto text = lf_motion_table(r);
    EXPECT_TRUE(contains(text, "*** LF analysis failed (max_iterations) ***")) << text;
    EXPECT_TRUE(contains(text, "change 0.2 after 50 iterations"));
    EXPECT_TRUE(total_motion_table(r).empty());
    const auto j = motion_json(r);
    EXPECT_TRUE(j["lf"].is_null());
    EXPECT_FALSE(j["lf_status"]["converged"].get<bool>());
    EXPECT_EQ(j["lf_status"]["status"], "max_iterations");
    EXPECT_TRUE(j["total"].empty());
    EXPECT_EQ(lf_not_converged(r),
              "LF analysis did not converge (max_iterations): LF iteration: change 0.2 after 50 "
              "iterations\n");
    EXPECT_TRUE(lf_not_converged(sample()).empty());
}

TEST(MotionJson, TheEquilibriumItIsAbout) {
    EXPECT_TRUE(motion_json(sample()).at("equilibrium").is_null());
    mooring::Equilibrium e;
    e.solution.status = SolveStatus::converged;
    e.solution.iterations = 7;
    e.solution.residual_norm = 0.25;
    EXPECT_EQ(motion_json(sample(), {}, &e).at("equilibrium").dump(),
              R"({"converged":true,"iterations":7,"residual":0.25})");
}

TEST(MotionReport, TotalTableHasTheComponentsWithBothParts) {
    const auto text = total_motion_table(sample());
    EXPECT_TRUE(contains(text, " * WF + LF MOTION *"));
    EXPECT_TRUE(contains(text,
                         " Surge (m)           1.200       4.440       5.000      17.256      "
                         "10.000"))
        << text;
    EXPECT_FALSE(contains(text, "Heave"));
    EXPECT_TRUE(contains(text, "(2.64)"));
}

TEST(MotionReport, HeaderPrintsEveryOptionThatChangesTheAnswer) {
    auto r = sample();
    r.options.statistics.duration = 1800.0;
    r.options.statistics.statistic = response::ExtremeStatistic::most_probable;
    r.options.lf_extremes = response::LfExtremeChoice::rayleigh;
    r.lf->gauss_hermite_points = 5;
    MotionReportOptions o;
    o.wave_drift_damping = "Aranha (L = 115.0 m)";
    const auto text = motion_options_block(r, o);
    EXPECT_TRUE(contains(text, labelled_line("Duration of short term statistics", "    0.50 h")))
        << text;
    EXPECT_TRUE(contains(text, ": Most probable"));
    EXPECT_TRUE(contains(text, labelled_line("LF motion extremes", "Rayleigh")));
    EXPECT_TRUE(contains(text, ": 5 per dimension, separate pose and velocity"));
    EXPECT_TRUE(contains(text, labelled_line("Wave-drift damping", "Aranha (L = 115.0 m)")));
    EXPECT_TRUE(contains(text, "0.200 - 2.000 rad/s, 200 points, wave components: 1"));
    EXPECT_TRUE(contains(text, "0 - 0.600 rad/s, 451 points (400 base intervals"));
    EXPECT_TRUE(contains(text, "tolerance 1.0e-03, at most 50 iterations"));
    EXPECT_TRUE(contains(text, labelled_line("Heading", "   20.00 deg")));
}

TEST(MotionReport, PointFairleadAndSpecificForceTables) {
    auto r = sample();
    r.options.point = Vec3(10.0, -5.0, -20.0);
    r.options.direction = units::from_degrees(90.0);
    r.point[0].wf = wf(1.5, 10.0);
    r.point[0].lf = lf(3.0, 4.0, 120.0);
    r.point[0].total_max = 20.5;
    r.point[2].wf = wf(2.5, 11.0);
    response::ResponseStatistics along;
    along.wf = wf(0.9, 10.0);
    r.point_along_direction = along;
    response::FairleadMotion f;
    f.line = 7;
    f.direction = units::from_degrees(-45.0);
    f.motion.wf = wf(0.4, 10.0);
    f.motion.lf = lf(1.0, 1.0, 100.0);
    f.motion.total_max = 6.25;
    r.fairleads.push_back(f);
    std::array<response::SpecificForceStatistics, 3> s{};
    s[0].sigma = 0.5;
    s[0].sigma_wf = 0.3;
    s[0].sigma_lf = 0.4;
    s[0].zero_crossing_period = 9.5;
    s[0].extreme.value = 1.9;
    r.specific_force = s;
    const auto point = point_motion_table(r);
    EXPECT_TRUE(contains(point, "MOTION OF POINT (10.00, -5.00, -20.00) m"));
    EXPECT_TRUE(contains(point,
                         " Surge (m)           1.500       5.550       5.000      17.256      "
                         "20.500"))
        << point;
    EXPECT_TRUE(contains(point,
                         " Heave (m)           2.500       9.250           -           -      "
                         "     -"))
        << point;
    EXPECT_TRUE(contains(point, " 90.0 deg (m)        0.900")) << point;
    const auto fair = fairlead_motion_table(r);
    EXPECT_TRUE(contains(fair, "    7      -45.0       0.400       1.480       1.414")) << fair;
    const auto sf = specific_force_table(r);
    EXPECT_TRUE(contains(sf,
                         " Surge               0.500       0.300       0.400        9.50       "
                         "1.900"))
        << sf;
    const auto j = motion_json(r);
    EXPECT_EQ(j["point"]["position"], nlohmann::json::array({10.0, -5.0, -20.0}));
    EXPECT_DOUBLE_EQ(j["point"]["surge"]["max"].get<double>(), 20.5);
    EXPECT_TRUE(j["point"]["heave"]["lf"].is_null());
    EXPECT_DOUBLE_EQ(j["direction"]["direction"].get<double>(), units::from_degrees(90.0));
    EXPECT_EQ(j["fairleads"][0]["line"], 7);
    EXPECT_DOUBLE_EQ(j["fairleads"][0]["direction"].get<double>(), units::from_degrees(-45.0));
    EXPECT_DOUBLE_EQ(j["specific_force"]["surge"]["std_lf"].get<double>(), 0.4);
    EXPECT_TRUE(j["specific_force"]["sway"]["Tz"].is_null());
}

TEST(MotionJson, HasTheSchemaInSi) {
    const auto r = sample();
    const auto j = motion_json(r);
    for (const char* key : {"wf", "lf", "lf_eigen", "total", "options"})
        EXPECT_TRUE(j.contains(key)) << key;
    for (const char* c : {"surge", "sway", "heave", "roll", "pitch", "yaw"})
        for (const char* k :
             {"std", "std_velocity", "std_acceleration", "significant", "Tz", "max"})
            EXPECT_TRUE(j["wf"][c].contains(k)) << c << " " << k;
    EXPECT_EQ(j["wf"].size(), 6u);
    EXPECT_DOUBLE_EQ(j["wf"]["roll"]["std"].get<double>(), 0.01); // radians, not degrees
    EXPECT_DOUBLE_EQ(j["wf"]["surge"]["Tz"].get<double>(), 10.0);
    EXPECT_DOUBLE_EQ(j["wf"]["surge"]["std_velocity"].get<double>(), 1.2 * 0.2 * std::numbers::pi);
    // 3-DOF: the LF components are surge, sway, yaw.
    EXPECT_EQ(j["lf"].size(), 3u);
    EXPECT_FALSE(j["lf"].contains("heave"));
    for (const char* k : {"std",
                          "std_wave",
                          "std_wind",
                          "significant",
                          "Tz",
                          "max_rayleigh",
                          "max_non_gaussian",
                          "max"})
        EXPECT_TRUE(j["lf"]["yaw"].contains(k)) << k;
    EXPECT_TRUE(j["lf"]["sway"]["Tz"].is_null());
    EXPECT_DOUBLE_EQ(j["lf"]["surge"]["std"].get<double>(), 5.0);
    // hypot(0.02, 0.01) rad, in radians.
    EXPECT_TRUE(
        test::is_close(j["lf"]["yaw"]["std"].get<double>(), std::hypot(0.02, 0.01), 1e-15, 0.0));
    ASSERT_EQ(j["lf_eigen"].size(), 3u);
    EXPECT_DOUBLE_EQ(j["lf_eigen"][0]["real"].get<double>(), -0.0024118);
    EXPECT_DOUBLE_EQ(j["lf_eigen"][1]["imag"].get<double>(), -0.028435);
    EXPECT_TRUE(j["lf_eigen"][2]["period"].is_null());
    EXPECT_DOUBLE_EQ(j["lf_eigen"][2]["damping_ratio"].get<double>(), 1.0);
    EXPECT_EQ(j["total"].size(), 3u);
    EXPECT_DOUBLE_EQ(j["total"]["yaw"]["max"].get<double>(), 15.0);
    EXPECT_DOUBLE_EQ(j["options"]["duration"].get<double>(), 10800.0);
    EXPECT_EQ(j["options"]["extreme"], "expected");
    EXPECT_EQ(j["options"]["lf_extremes"], "non_gaussian");
    EXPECT_EQ(j["options"]["gauss_hermite_points"], 2);
    EXPECT_TRUE(j["options"]["point"].is_null());
    EXPECT_DOUBLE_EQ(j["mean_pose"]["heading"].get<double>(), units::from_degrees(20.0));
    EXPECT_EQ(j["lf_iterations"].size(), 2u);
    EXPECT_TRUE(j["lf_iterations"][1]["relaxed"].get<bool>());
    EXPECT_EQ(j["lf_status"]["dofs"], nlohmann::json::array({"surge", "sway", "yaw"}));
    EXPECT_FALSE(j.contains("matrices"));
    EXPECT_TRUE(j["point"].is_null());
    EXPECT_TRUE(j["specific_force"].is_null());
}

TEST(MotionJson, MatricesOnlyWhenAsked) {
    MotionReportOptions o;
    o.matrices = true;
    const auto j = motion_json(sample(), o);
    ASSERT_TRUE(j.contains("matrices"));
    EXPECT_DOUBLE_EQ(j["matrices"]["M"][0][0].get<double>(), 5e7);
    EXPECT_DOUBLE_EQ(j["matrices"]["K"][2][2].get<double>(), 2e5);
    EXPECT_DOUBLE_EQ(j["matrices"]["parts"]["added_mass"][1][1].get<double>(), 1e7);
    EXPECT_EQ(j["matrices"]["eigenvectors"].size(), 3u);
    EXPECT_DOUBLE_EQ(j["matrices"]["eigenvectors"][0][0]["imag"].get<double>(), -0.25);
    const auto text = motion_report(sample(), o);
    EXPECT_TRUE(contains(text, " * LF MODEL MATRICES *"));
    EXPECT_TRUE(contains(text, "Mass matrix M"));
    EXPECT_TRUE(contains(text, "    5.0000e+07"));
    EXPECT_TRUE(contains(text, "  environment (tangent of the mean forces)\n   (zero)"));
    EXPECT_TRUE(contains(text, "  hydrostatics\n   (not available)")); // an empty part
    EXPECT_TRUE(contains(text, "Eigenvectors"));
}

TEST(MotionJson, AWfOnlyResultHasNoLfParts) {
    MotionResult r = sample();
    r.options.lf = false;
    r.lf.reset();
    for (auto& c : r.components) {
        c.lf.reset();
        c.total_max.reset();
    }
    const auto j = motion_json(r);
    EXPECT_TRUE(j["lf"].is_null());
    EXPECT_TRUE(j["lf_eigen"].empty());
    EXPECT_TRUE(j["total"].empty());
    EXPECT_TRUE(j["lf_status"].is_null());
    const auto text = motion_report(r);
    EXPECT_FALSE(contains(text, "LF MOTION"));
    EXPECT_FALSE(contains(text, "Eigenvalues"));
    EXPECT_TRUE(contains(text, " * WF MOTION *"));
}

TEST(MotionReport, IterationTableShowsEveryStep) {
    const auto text = lf_iteration_table(*sample().lf);
    EXPECT_TRUE(contains(text, " * LF ITERATIONS *"));
    // DOF names over both groups, the units under them.
    EXPECT_TRUE(contains(text, "  It.       Surge        Sway         Yaw       Surge        Sway"))
        << text;
    EXPECT_TRUE(contains(text, "(m)         (m)       (deg)       (m/s)       (m/s)     (deg/s)"));
    // Second step: surge 5 m, yaw 0.02 rad = 1.1459 deg, change 0.25, relaxed.
    EXPECT_TRUE(contains(text, "    2      5.0000      2.0000      1.1459")) << text;
    EXPECT_TRUE(contains(text, "2.50e-01 relaxed")) << text;
    EXPECT_TRUE(contains(text, ": converged"));
}

TEST(WaveDriftDampingLabel, NamesTheModel) {
    loads::EnvironmentForceOptions o;
    EXPECT_EQ(wave_drift_damping_label(o), "none");
    o.interaction.drift_damping = true;
    EXPECT_EQ(wave_drift_damping_label(o), "vessel data");
    o.drift_damping_source = loads::DriftDampingSource::aranha;
    o.ship_length = 115.0;
    EXPECT_EQ(wave_drift_damping_label(o), "Aranha (L = 115.0 m)");
}

} // namespace
} // namespace hawser::report

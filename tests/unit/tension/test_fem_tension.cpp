// The finite-element line model's WF tension in the line-tension analysis (method fem, manual
// 2.6.3.2): its fairlead standard deviation is the integral of its own transfer functions over
// the fairlead's three-component motion spectrum, its low-frequency limit the quasi-static
// tension, and on the shipped example it agrees with SAM within the two models' difference.

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/response/motion.hpp"
#include "hawser/tension/line_tension.hpp"

namespace hawser::tension {
namespace {

const analysis::Case& semi_case() {
    static const analysis::Case c = analysis::Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                                         "examples" / "semi-400m" / "case.toml");
    return c;
}

/// The example's storm: its equilibrium and motion (the quasi-static tensions beside).
const analysis::TensionAnalysis& semi_storm() {
    static const analysis::TensionAnalysis r =
        analysis::tension(semi_case(), analysis::TensionRequest{});
    return r;
}

const LineTension& fem_test_line(const TensionResult& r, int number) {
    const auto it = std::ranges::find(r.lines, number, &LineTension::line);
    EXPECT_NE(it, r.lines.end()) << "line " << number;
    return *it;
}

const mooring::LineState& fem_test_state(const mooring::PositioningSystem& s, int number) {
    const auto it = std::ranges::find(s.lines, number, &mooring::LineState::number);
    EXPECT_NE(it, s.lines.end()) << "line " << number;
    return *it;
}

/// Line 10 of the example: wire of a non-linear stress-strain curve, no buoy: SAM applies too.
constexpr int wire_line = 10;

/// The characteristics with no drag: the FEM is then linear, its transfer functions those of
/// the undamped line whatever the motion's amplitude.
std::vector<line::LineCharacteristic> without_drag() {
    auto characteristics = semi_case().mooring().characteristics;
    for (auto& c : characteristics)
        for (auto& s : c.segments) {
            s.drag_normal = 0.0;
            s.drag_longitudinal = 0.0;
        }
    return characteristics;
}

TEST(FemTension, TheFairleadStdIsItsTransferFunctionIntegratedOverTheMotionSpectrum) {
    const auto& storm = semi_storm();
    ASSERT_TRUE(storm.ok()) << storm.message;
    const analysis::SystemRef system(semi_case(), {});
    const auto characteristics = without_drag();
    TensionOptions options = semi_case().file().tension_options;
    options.method = TensionMethod::fem;
    options.wf_extremes = WfTensionExtremes::rayleigh;
    const TensionResult r = line_tensions(*system, characteristics, storm.motion, options);
    const LineTension& t = fem_test_line(r, wire_line);
    ASSERT_TRUE(t.ok()) << t.message;
    ASSERT_TRUE(t.fem_max.has_value());

    // Independently: the line by the FEM statics at the maximum side's WF base, its transfer
    // functions per unit fairlead motion in the line's axes, the fairlead's motion in those axes
    // from the vessel's RAOs at the mean pose.
    const mooring::LineState& state = fem_test_state(*system, wire_line);
    const auto lines = mooring::line_solve_options(system->positioning);
    const Vec2 r0 = t.quasi_static.mean.position;
    const auto at_mean = mooring::solve_fem_at(state, Vec3(r0.x(), 0.0, r0.y()), lines);
    ASSERT_TRUE(at_mean.ok()) << at_mean.message;
    const Vec2 rb = t.quasi_static.max.wf_base.position;
    const Vec3 fairlead(rb.x(), 0.0, rb.y());
    const auto input = mooring::fem_line_input(state, fairlead, lines, &at_mean);
    const auto statics = mooring::solve_fem_at(state, fairlead, lines, &at_mean);
    ASSERT_TRUE(statics.ok()) << statics.message;
    const auto* characteristic = &*std::ranges::find(
        characteristics, state.characteristic, &line::LineCharacteristic::number);
    const auto model = linedyn::build_fem_dynamic_model(
        input, statics, linedyn::fem_segment_properties(*characteristic, options.fem), options.fem);
    const response::WfSpectralData& wf = *storm.motion.wf_data;
    // The unit amplitude of the linearisation does not matter without drag.
    const auto tf = linedyn::fem_transfer_functions(model, wf.omega, 1.0, options.fem);
    ASSERT_TRUE(tf.ok()) << tf.message;
    const Mat3 to_global = state.line_to_global();
    const Mat3 to_vessel = storm.motion.dof.rotation(storm.motion.mean_pose).transpose();
    double variance = 0.0;
    for (std::size_t k = 0; k < wf.density.size(); ++k) {
        std::vector<double> density(wf.omega.size(), 0.0);
        for (std::size_t i = 0; i < wf.omega.size(); ++i) {
            std::complex<double> h = 0.0;
            for (int c = 0; c < 3; ++c) {
                const Vec6 weights = response::directed_point_response(state.fairlead_local,
                                                                       to_vessel * to_global.col(c))
                                         .displacement;
                std::complex<double> motion = 0.0;
                for (int j = 0; j < 6; ++j)
                    motion += weights(j) * wf.rao[k][i][static_cast<std::size_t>(j)];
                h += tf.fairlead[static_cast<std::size_t>(c)][i] * motion;
            }
            density[i] = std::norm(h) * wf.density[k][i];
        }
        for (std::size_t i = 0; i + 1 < wf.omega.size(); ++i)
            variance += 0.5 * (density[i] + density[i + 1]) * (wf.omega[i + 1] - wf.omega[i]);
    }
    const double expected = std::sqrt(variance);
    ASSERT_GT(expected, 0.0);
    // The same statics (Newton closed to FemOptions' tolerance, far below 1e-6 of the tension)
    // and the same linear solves: equal to round-off and the statics' closure.
    EXPECT_NEAR(t.max.wf_sdev, expected, 1e-6 * expected)
        << "FEM " << t.max.wf_sdev << " N, integral " << expected << " N";
}

TEST(FemTension, ASlowMotionGivesTheQuasiStaticTension) {
    const auto& storm = semi_storm();
    ASSERT_TRUE(storm.ok()) << storm.message;
    const analysis::SystemRef system(semi_case(), {});
    // A narrow spectrum of slow surge, 0.2 m standard deviation, far below the line's first
    // natural frequency; no added mass; the drag of such slow motion is negligible.
    response::MotionResult slow = storm.motion;
    response::WfSpectralData& wf = *slow.wf_data;
    constexpr double omega_low = 0.02;  // [rad/s]
    constexpr double omega_high = 0.03; // [rad/s]
    constexpr double sigma_surge = 0.2; // [m]
    constexpr std::size_t points = 21;
    wf.omega.clear();
    for (std::size_t i = 0; i < points; ++i)
        wf.omega.push_back(omega_low + (omega_high - omega_low) * static_cast<double>(i) /
                                           static_cast<double>(points - 1));
    wf.d_omega = wf.omega[1] - wf.omega[0];
    wf.relative_directions = {0.0};
    const double level = sigma_surge * sigma_surge / (omega_high - omega_low);
    wf.density = {std::vector<double>(points, level)};
    std::array<std::complex<double>, 6> surge{};
    surge[0] = 1.0;
    wf.rao = {std::vector<std::array<std::complex<double>, 6>>(points, surge)};
    TensionOptions options = semi_case().file().tension_options;
    options.fem.added_mass_coefficient = 0.0;
    options.wf_extremes = WfTensionExtremes::rayleigh;
    options.method = TensionMethod::quasi_static;
    const TensionResult q =
        line_tensions(*system, semi_case().mooring().characteristics, slow, options);
    options.method = TensionMethod::fem;
    const TensionResult f =
        line_tensions(*system, semi_case().mooring().characteristics, slow, options);
    const LineTension& tq = fem_test_line(q, wire_line);
    const LineTension& tf = fem_test_line(f, wire_line);
    ASSERT_TRUE(tq.ok() && tf.ok()) << tq.message << "; " << tf.message;
    ASSERT_TRUE(tf.fem_max.has_value());
    // The inertia's share of the dynamic stiffness is (omega / omega_1)^2 at most; the
    // finite-element and the catenary statics of the line differ by the bars' discretisation
    // (some 1e-3 of the stiffness here); the quasi-static secant over one standard deviation
    // differs from the tangent by the curvature's (sigma T'' / T') / 2, below 1e-3 for 0.2 m.
    const mooring::LineState& state = fem_test_state(*system, wire_line);
    const auto lines = mooring::line_solve_options(system->positioning);
    const Vec2 rb = tq.quasi_static.max.wf_base.position;
    const auto statics = mooring::solve_fem_at(state, Vec3(rb.x(), 0.0, rb.y()), lines);
    ASSERT_TRUE(statics.ok()) << statics.message;
    const auto* characteristic = &*std::ranges::find(semi_case().mooring().characteristics,
                                                     state.characteristic,
                                                     &line::LineCharacteristic::number);
    const auto model = linedyn::build_fem_dynamic_model(
        mooring::fem_line_input(state, Vec3(rb.x(), 0.0, rb.y()), lines),
        statics,
        linedyn::fem_segment_properties(*characteristic, options.fem),
        options.fem);
    const double first = linedyn::fem_natural_frequencies(model).front();
    const double ratio = omega_high / first;
    // Found: FEM 5691 N, quasi-static 5636 N (+0.96 %), omega / omega_1 0.083 (0.70 %).
    constexpr double discretisation = 5e-3; // bars against the catenary, and the secant [-]
    const double tolerance = ratio * ratio + discretisation;
    ASSERT_GT(tq.max.wf_sdev, 0.0);
    RecordProperty("fem_std_N", std::to_string(tf.max.wf_sdev));
    RecordProperty("quasi_static_std_N", std::to_string(tq.max.wf_sdev));
    RecordProperty("omega_over_omega_1", std::to_string(ratio));
    EXPECT_NEAR(tf.max.wf_sdev / tq.max.wf_sdev, 1.0, tolerance)
        << "FEM " << tf.max.wf_sdev << " N, quasi-static " << tq.max.wf_sdev
        << " N, omega / omega_1 " << ratio;
}

TEST(FemTension, AgreesWithSamOnALineBothApplyTo) {
    TensionOptions options = semi_case().file().tension_options;
    options.method = TensionMethod::sam;
    analysis::TensionRequest request;
    request.tension = options;
    const auto sam = analysis::tension(semi_case(), request);
    request.tension->method = TensionMethod::fem;
    const auto fem = analysis::tension(semi_case(), request);
    ASSERT_TRUE(sam.ok() && fem.ok()) << sam.message << "; " << fem.message;
    const LineTension& s = fem_test_line(sam.tension, wire_line);
    const LineTension& f = fem_test_line(fem.tension, wire_line);
    ASSERT_FALSE(s.not_applicable || f.not_applicable);
    ASSERT_TRUE(f.fem_max && f.fem_min);
    // Two models of the same line (SAM: one degree of freedom along the top tangent, its drag
    // and mass lumped by the catenary's shape; FEM: the bars' 3-D dynamics in three motion
    // components): the standard deviations within 30 % (found: FEM 52.6 kN, SAM 44.4 kN at the
    // fairlead, some 18 %).
    constexpr double models = 0.3; // [-]
    EXPECT_NEAR(f.max.wf_sdev / s.max.wf_sdev, 1.0, models)
        << "FEM " << f.max.wf_sdev << " N, SAM " << s.max.wf_sdev << " N";
    // FEM's dynamic tension differs along the line, each place its own node's: with the line's
    // axial inertia the strain of a bar driven at one end and held at the other is largest at
    // the held end (found: 60 kN at the anchor, 53 kN at the fairlead; well over 1 % apart).
    EXPECT_GT(std::abs(f.anchor.max.wf_sdev - f.max.wf_sdev), 0.01 * f.max.wf_sdev);
    const auto& node_std = f.fem_max->extremes.first.tension_std;
    for (std::size_t k = 0; k < f.segments.size(); ++k)
        EXPECT_DOUBLE_EQ(f.segments[k].max.wf_sdev, node_std[f.fem_max->segment_top[k]])
            << "segment " << k + 1;
    EXPECT_DOUBLE_EQ(f.anchor.max.wf_sdev, node_std.front());
    // The same quasi-static LF part and base.
    EXPECT_DOUBLE_EQ(f.max.lf_extreme, s.max.lf_extreme);
    EXPECT_DOUBLE_EQ(f.max.wf_base, s.max.wf_base);
    // The rows' totals: base plus the dynamic extreme, at every place.
    EXPECT_NEAR(f.max.total, f.max.wf_base + f.dynamic_max->value, 1e-6);
    EXPECT_NEAR(f.min.total, std::max(0.0, f.min.wf_base - f.dynamic_min->value), 1e-6);
}

TEST(FemTension, ADirectTableLineKeepsItsQuasiStaticValuesAndSaysWhy) {
    analysis::TensionRequest request;
    request.tension = semi_case().file().tension_options;
    request.tension->method = TensionMethod::fem;
    const auto fem = analysis::tension(semi_case(), request);
    ASSERT_TRUE(fem.ok()) << fem.message;
    const LineTension& t = fem_test_line(fem.tension, 8); // LINPTY 1
    ASSERT_TRUE(t.not_applicable.has_value());
    EXPECT_NE(t.not_applicable->find("direct characteristic"), std::string::npos);
    const LineTension& q = fem_test_line(semi_storm().tension, 8);
    EXPECT_DOUBLE_EQ(t.max.total, q.max.total);
}

TEST(FemTension, TheCaseFileGivesOneLineTheFiniteElementModel) {
    const auto path =
        std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / "case.toml";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf() << "\n[tension]\nlines = { \"10\" = \"fem\" }\n";
    const analysis::Case c = analysis::Case::from_text(text.str(), path);
    EXPECT_EQ(c.file().tension_options.method_of(wire_line), TensionMethod::fem);
    EXPECT_EQ(c.file().tension_options.method_of(1), TensionMethod::quasi_static);
    const auto r = analysis::tension(c, analysis::TensionRequest{});
    ASSERT_TRUE(r.ok()) << r.message;
    for (const auto& t : r.tension.lines)
        EXPECT_EQ(t.fem_max.has_value(), t.line == wire_line) << t.line;
    // The other lines are those of the quasi-static analysis, to the digit.
    EXPECT_DOUBLE_EQ(fem_test_line(r.tension, 1).max.total,
                     fem_test_line(semi_storm().tension, 1).max.total);
}

TEST(FemTension, TheSpectraFollowEachPlacesNode) {
    analysis::TensionRequest request;
    request.tension = semi_case().file().tension_options;
    request.tension->method = TensionMethod::fem;
    request.tension->spectra = true;
    const auto r = analysis::tension(semi_case(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    const LineTension& t = fem_test_line(r.tension, wire_line);
    ASSERT_TRUE(t.spectra.has_value());
    // m0 of a place's WF spectrum is its standard deviation squared: the same trapezoid of the
    // same values, to round-off.
    EXPECT_NEAR(std::sqrt(t.spectra->fairlead.wf.m0), t.max.wf_sdev, 1e-6 * t.max.wf_sdev);
    ASSERT_EQ(t.spectra->segments.size(), t.segments.size());
    for (std::size_t k = 0; k < t.segments.size(); ++k)
        EXPECT_NEAR(std::sqrt(t.spectra->segments[k].tension.wf.m0),
                    t.segments[k].max.wf_sdev,
                    1e-6 * t.segments[k].max.wf_sdev)
            << "segment " << k + 1;
}

} // namespace
} // namespace hawser::tension

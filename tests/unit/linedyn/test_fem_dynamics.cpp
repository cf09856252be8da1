// The finite-element line dynamics (linedyn/fem_dynamics.hpp): natural frequencies of a taut
// string-like line against the closed form, the static limit of the tension transfer function
// against the FEM statics' condensed fairlead stiffness, the drag linearisation factors against
// quadrature, the fixed point, the Appendix C table through the reader, and bad input.

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/io/line_transfer_file.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/fem_statics.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/close.hpp"
#include "support/fem_line.hpp"
#include "support/input_error.hpp"
#include "support/sam_line.hpp"

namespace hawser::linedyn {
namespace {

using test::is_close;

/// A horizontal single-segment line stretched by `strain` between ends 100 m deep, nearly
/// weightless so that it is a string: 100 m unstretched, EA 1e8 N, 100 kg/m with 50 kg/m of
/// normal added mass, N bars, no seabed.
struct TautString {
    static constexpr double length = 100.0; // [m]
    static constexpr double ea = 1.0e8;     // [N]
    static constexpr double mass = 100.0;   // [kg/m]
    static constexpr double added = 50.0;   // [kg/m]
    static constexpr double strain = 0.01;  // [-]
    static constexpr double weight = 0.1;   // [N/m]: sag w l^2 / (8 T) = 1e-4 m
    line::LineModel model;
    line::FemLineInput input;
    line::FemStaticSolution statics;
    FemDynamicModel dynamics;

    explicit TautString(int elements) {
        line::CatenarySegment s;
        s.length = length;
        s.w = weight;
        s.elasticity = line::Elasticity::linear(ea);
        s.elements = elements;
        model.segments = {s};
        model.seabed_contact = false;
        input.model = &model;
        input.ends = {length * (1.0 + strain), 100.0, 100.0};
        statics = line::solve_fem_line(input);
        const FemSegmentProperties p{mass, added, 0.0, 0.0, 0.0};
        if (statics.ok()) dynamics = build_fem_dynamic_model(input, statics, {&p, 1});
    }
};

TEST(FemDynamics, TautStringNaturalFrequenciesAreTheClosedForm) {
    constexpr int n = 40;
    const TautString string(n);
    ASSERT_TRUE(string.statics.ok()) << string.statics.message;
    const auto w = fem_natural_frequencies(string.dynamics);
    ASSERT_EQ(w.size(), 3u * (n - 1));
    const double T = TautString::ea * TautString::strain;
    const double l = TautString::length * (1.0 + TautString::strain);
    // Transverse (two planes): mass per stretched metre (m + m_a) L / l.
    const double c =
        std::sqrt(T * l / ((TautString::mass + TautString::added) * TautString::length));
    for (int k = 1; k <= 3; ++k) {
        const double continuum = k * std::numbers::pi / l * c;
        // The lumped string of n masses: (2 n / l) c sin(k pi / (2 n)), exact for the model;
        // 1e-6 covers the sag's coupling ((w l / T)^2 ~ 1e-12) and the eigensolver's rounding.
        const double lumped = 2.0 * n / l * c * std::sin(k * std::numbers::pi / (2.0 * n));
        EXPECT_TRUE(is_close(w[2 * k - 2], lumped, 1e-6, 0.0)) << k << " " << w[2 * k - 2];
        EXPECT_TRUE(is_close(w[2 * k - 1], lumped, 1e-6, 0.0)) << k << " " << w[2 * k - 1];
        // Against the continuous string the lumping errs by (k pi / n)^2 / 24: 2.3e-3 at k = 3.
        EXPECT_TRUE(is_close(w[2 * k - 1], continuum, 2.5e-3 * k * k / 9.0, 0.0)) << k;
    }
    // Axial: (k pi / L) sqrt(EA / m) in material length, no added mass along the bar.
    const double axial =
        std::numbers::pi / TautString::length * std::sqrt(TautString::ea / TautString::mass);
    const double axial_lumped = 2.0 * n / TautString::length *
                                std::sqrt(TautString::ea / TautString::mass) *
                                std::sin(std::numbers::pi / (2.0 * n));
    double nearest = w.front();
    for (const double x : w)
        if (std::abs(x - axial_lumped) < std::abs(nearest - axial_lumped)) nearest = x;
    EXPECT_TRUE(is_close(nearest, axial_lumped, 1e-6, 0.0)) << nearest;
    // The lumping's (pi / n)^2 / 24 = 2.6e-4 at k = 1.
    EXPECT_TRUE(is_close(nearest, axial, 3e-4, 0.0)) << nearest;
}

TEST(FemDynamics, StaticLimitOfTheTensionTransferFunctionIsTheQuasiStaticStiffness) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const FemDynamicModel& m = line.dynamics;
    // 1e-3 rad/s (a period of 1.7 h): omega^2 m ~ 1e-6 of the stiffness per node and the drag
    // linearised at a velocity of 1e-3 m/s damps nothing.
    const double omega[] = {1.0e-3};
    const auto tf = fem_transfer_functions(m, omega, 1.0, {});
    ASSERT_TRUE(tf.ok()) << tf.message;
    const Vec3 unit = m.fairlead_force / m.fairlead_tension;
    const Mat3& K = line.statics.fairlead_stiffness;
    const double inline_stiffness = -unit.dot(K * m.motion_axes.col(0));
    EXPECT_GT(inline_stiffness, 1.0e4); // the example's line: some 45 kN/m
    for (int c = 0; c < 3; ++c) {
        const double expected = -unit.dot(K * m.motion_axes.col(c));
        // The same tangent condensed two ways (block Thomas of the statics, the complex solve
        // here); 1e-5 of the inline stiffness bounds the inertia and damping left at 1e-3 rad/s.
        EXPECT_TRUE(is_close(tf.fairlead[c][0].real(), expected, 0.0, 1e-5 * inline_stiffness))
            << to_string(static_cast<MotionComponent>(c)) << " " << tf.fairlead[c][0] << " "
            << expected;
        EXPECT_NEAR(tf.fairlead[c][0].imag(), 0.0, 1e-4 * inline_stiffness);
    }
    // The top tangent's transfer function is t . (the components'), the system being linear at
    // this small velocity: within the same 1e-5.
    const Complex along = m.top_tangent.dot(m.motion_axes.col(0)) * tf.fairlead[0][0] +
                          m.top_tangent.dot(m.motion_axes.col(2)) * tf.fairlead[2][0];
    EXPECT_NEAR(std::abs(tf.top_tangent[0] - along), 0.0, 1e-5 * inline_stiffness);
}

TEST(FemDynamics, TheSeabedHoldsTheNodesAsTheStaticsHeldThem) {
    // The example's line on a seabed 50 times softer than the default (5 cm of penetration
    // under the lightest segment's weight): the model's seabed is the statics' (its nodes, its
    // stiffness), so its static limit is still the statics' condensed fairlead stiffness.
    const auto line = test::example_fem_line();
    line::FemOptions soft;
    soft.seabed_penetration = 50.0 * line::fem_defaults::seabed_penetration;
    const auto statics = line::solve_fem_line(line.input, soft);
    ASSERT_TRUE(statics.ok()) << statics.message;
    ASSERT_GT(statics.nodes_on_seabed, 0);
    const double w_min =
        std::min({line.model->segments[0].w, line.model->segments[1].w, line.model->segments[2].w});
    EXPECT_TRUE(is_close(statics.seabed_stiffness, w_min / soft.seabed_penetration, 1e-15, 0.0));
    const auto m =
        build_fem_dynamic_model(line.input, statics, fem_segment_properties(line.characteristic));
    const auto bars = [&](std::size_t i) { return (m.arc[i + 1] - m.arc[i - 1]) / 2.0; };
    for (std::size_t i = 1; i + 1 < m.nodes(); ++i) {
        // The example has no buoys: the support is the seabed's alone, the statics' tangent at
        // the node exactly.
        EXPECT_EQ(m.support[i](2, 2), statics.nodes[i].seabed_support) << i;
        // The smoothed contact's slope is k (1 + b / sqrt(b^2 + d^2)) / 2: a node its own weight
        // presses in (b >= 3/4 d under the lightest segment) has at least 0.8 k; one above the
        // seabed less than k / 2 (the arc lengths' rounding in k: 1e-12).
        const double k = statics.seabed_stiffness * bars(i);
        if (statics.nodes[i].on_seabed)
            EXPECT_GE(statics.nodes[i].seabed_support, (0.8 - 1e-12) * k) << i;
        else
            EXPECT_LT(statics.nodes[i].seabed_support, 0.5 * k) << i;
    }
    const double omega[] = {1.0e-3};
    const auto tf = fem_transfer_functions(m, omega, 1.0, {});
    ASSERT_TRUE(tf.ok()) << tf.message;
    const Vec3 unit = m.fairlead_force / m.fairlead_tension;
    const Mat3& K = statics.fairlead_stiffness;
    const double inline_stiffness = -unit.dot(K * m.motion_axes.col(0));
    for (int c = 0; c < 3; ++c) {
        // As the static-limit test: 1e-5 of the inline stiffness.
        EXPECT_TRUE(is_close(tf.fairlead[c][0].real(),
                             -unit.dot(K * m.motion_axes.col(c)),
                             0.0,
                             1e-5 * inline_stiffness))
            << c;
    }
}

TEST(FemDynamics, DynamicTensionExceedsTheQuasiStaticAtWaveFrequencies) {
    // The example's line at 0.6 rad/s: drag and inertia of the chain raise the inline tension
    // transfer function above the quasi-static stiffness (as SAM, which gives some 3e5 N/m,
    // near kE, for this line in its storm). Below the first axial resonance the anchor's
    // dynamic tension exceeds the fairlead's (a bar driven at one end and held at the other:
    // T(anchor) / T(top) = 1 / cos(kL) > 1).
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const double omega[] = {0.6};
    const auto tf = fem_transfer_functions(line.dynamics, omega, 2.0, {});
    ASSERT_TRUE(tf.ok()) << tf.message;
    const Vec3 unit = line.dynamics.fairlead_force / line.dynamics.fairlead_tension;
    const double qs = -unit.dot(line.statics.fairlead_stiffness * Vec3::UnitX());
    EXPECT_GT(std::abs(tf.fairlead[0][0]), 2.0 * qs);
    EXPECT_GT(std::abs(tf.anchor[0][0]), std::abs(tf.fairlead[0][0]));
    EXPECT_GT(tf.iterations, 1);
}

TEST(FemDynamics, HarmonicDragFactorIsTheFirstFourierCoefficient) {
    for (const double mean : {0.0, 0.3, -0.7, 1.0, 2.5}) {
        for (const double a : {0.01, 0.5, 1.0, 3.0}) {
            // Midpoint rule over 20000 points of a function with two kinks: error ~ 1e-8.
            constexpr int points = 20000;
            double sum = 0.0;
            for (int i = 0; i < points; ++i) {
                const double th = 2.0 * std::numbers::pi * (i + 0.5) / points;
                const double v = mean + a * std::cos(th);
                sum += std::abs(v) * v * std::cos(th);
            }
            const double expected =
                sum * (2.0 * std::numbers::pi / points) / (std::numbers::pi * a);
            EXPECT_TRUE(is_close(harmonic_drag_factor(mean, a), expected, 1e-6, 1e-9))
                << mean << " " << a;
        }
    }
    EXPECT_DOUBLE_EQ(harmonic_drag_factor(0.0, 1.0), 8.0 / (3.0 * std::numbers::pi));
}

TEST(FemDynamics, StochasticDragFactorIsTheExpectedSlope) {
    for (const double mean : {0.0, 0.4, -1.2}) {
        for (const double sigma : {0.1, 1.0}) {
            // 2 E|U + v| by the trapezoid rule over +-10 sigma (the Gaussian tail beyond is
            // e^-50): error far below 1e-9.
            constexpr int points = 40000;
            const double h = 20.0 * sigma / points;
            double sum = 0.0;
            for (int i = 0; i <= points; ++i) {
                const double v = -10.0 * sigma + i * h;
                const double p = std::exp(-0.5 * v * v / (sigma * sigma)) /
                                 (sigma * std::sqrt(2.0 * std::numbers::pi));
                sum += (i == 0 || i == points ? 0.5 : 1.0) * 2.0 * std::abs(mean + v) * p * h;
            }
            EXPECT_TRUE(is_close(stochastic_drag_factor(mean, sigma), sum, 1e-7, 1e-12))
                << mean << " " << sigma;
        }
    }
    EXPECT_DOUBLE_EQ(stochastic_drag_factor(0.0, 1.0), std::sqrt(8.0 / std::numbers::pi));
    EXPECT_DOUBLE_EQ(stochastic_drag_factor(-0.5, 0.0), 1.0);
}

TEST(FemDynamics, SpectralTensionOfAFairleadMotionSpectrum) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const auto& m = line.dynamics;
    FemSpectralExcitation x;
    x.omega = test::frequency_grid(0.2, 2.0, 200);
    // The fairlead moves along the top tangent with the SAM tests' storm: sigma 1.5 m.
    x.wave_spectrum = test::pm_motion_spectrum(x.omega, 1.5, 0.55);
    x.fairlead_rao.assign(x.omega.size(), m.top_tangent.cast<Complex>());
    const auto r = fem_spectral_response(m, x);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE(r.residual, fem_dynamics_defaults::linearisation_tolerance);
    // sigma_T^2 = int |H|^2 S domega by the same trapezoid rule (the fairlead's RAO per unit
    // "wave" is the transfer function here): rounding only.
    double var = 0.0;
    for (std::size_t k = 0; k + 1 < x.omega.size(); ++k)
        var += 0.5 * (x.omega[k + 1] - x.omega[k]) *
               (std::pow(r.fairlead_rao[k], 2) * x.wave_spectrum[k] +
                std::pow(r.fairlead_rao[k + 1], 2) * x.wave_spectrum[k + 1]);
    EXPECT_TRUE(is_close(r.fairlead_std(), std::sqrt(var), 1e-12, 0.0));
    // SAM gives 474 kN for this line and motion (line-dynamics.md); the FEM with its full mode
    // shapes lies within a factor of two of it.
    EXPECT_GT(r.fairlead_std(), 0.5 * 474e3);
    EXPECT_LT(r.fairlead_std(), 2.0 * 474e3);
    EXPECT_GT(r.fairlead_rate_std(), 0.2 * r.fairlead_std());
    // A doubled spectrum re-linearised: more drag holds the line back, so that the fairlead
    // stretches it more (SAM's T_D = kE (x_t - u) with a smaller u): more than sqrt(2) times
    // the std, and less than twice (the elastic limit kE bounds the transfer function).
    const auto twice = fem_spectral_response(m, x, {}, 2.0);
    ASSERT_TRUE(twice.ok()) << twice.message;
    EXPECT_GT(twice.fairlead_std(), std::sqrt(2.0) * r.fairlead_std());
    EXPECT_LT(twice.fairlead_std(), 2.0 * r.fairlead_std());
}

TEST(FemDynamics, TransferTableRoundTripsThroughTheAppendixCReader) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const auto omega = test::frequency_grid(0.2, 1.6, 8);
    const auto tf = fem_transfer_functions(line.dynamics, omega, 1.0, {});
    ASSERT_TRUE(tf.ok()) << tf.message;
    const auto table = fem_transfer_table(line.dynamics, tf, "FEM line 1");
    const std::string text = io::write_line_transfer_table(table);
    const auto back = io::read_line_transfer_table(text, "fem.rao");
    ASSERT_EQ(back.moduli.size(), omega.size());
    for (std::size_t k = 0; k < omega.size(); ++k) {
        // The writer's numbers read back as the same doubles, or (a modulus in N that no double
        // in kN converts to, io/line_transfer_file.hpp) as a neighbouring one: 1e-15.
        EXPECT_TRUE(is_close(back.moduli[k], table.moduli[k], 1e-15, 0.0)) << k;
        EXPECT_EQ(table.moduli[k], std::abs(tf.top_tangent[k]));
        // At the table's own tension, deviation and depth the interpolation is the value.
        EXPECT_TRUE(is_close(back.modulus(omega[k],
                                          line.dynamics.fairlead_tension,
                                          1.0 / std::numbers::sqrt2,
                                          line.dynamics.anchor_depth),
                             back.moduli[k],
                             1e-15,
                             0.0));
    }
    EXPECT_TRUE(is_close(back.tension.front(), line.dynamics.fairlead_tension, 1e-15, 0.0));
}

TEST(FemDynamics, UndampedLineAtANaturalFrequencyFailsWithALocatedMessage) {
    const TautString string(10);
    ASSERT_TRUE(string.statics.ok());
    const auto w = fem_natural_frequencies(string.dynamics);
    const auto r = fem_harmonic_response(string.dynamics, w.front(), Vec3c(0.0, 0.1, 0.0));
    // Exactly singular only to rounding: either the pivot test trips, or the answer is huge.
    if (r.ok()) {
        EXPECT_GT(std::abs(r.fairlead()), 1e6 * TautString::ea * TautString::strain / 100.0);
    } else {
        EXPECT_EQ(r.status, SolveStatus::numerical_failure);
        EXPECT_NE(r.message.find("singular pivot"), std::string::npos) << r.message;
        EXPECT_NE(r.message.find("omega"), std::string::npos) << r.message;
    }
}

TEST(FemDynamics, BadInputIsLocated) {
    const TautString string(4);
    ASSERT_TRUE(string.statics.ok());
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)fem_harmonic_response(string.dynamics, 0.0, Vec3c::Zero()); },
        "fem_harmonic_response(omega)"));
    const double omega[] = {0.5};
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)fem_transfer_functions(string.dynamics, omega, -1.0); },
        "fem_transfer_functions(amplitude)"));
    FemSpectralExcitation x;
    x.omega = {0.5, 0.4};
    x.wave_spectrum = {1.0, 1.0};
    x.fairlead_rao.assign(2, Vec3c::Zero());
    EXPECT_TRUE(test::throws_input_error([&] { (void)fem_spectral_response(string.dynamics, x); },
                                         "fem_spectral_response(excitation)"));
    FemDynamicsOptions o;
    o.max_iterations = 0;
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)fem_harmonic_response(string.dynamics, 1.0, Vec3c::Zero(), o); },
        "FemDynamicsOptions::max_iterations"));
    line::FemStaticSolution failed;
    const FemSegmentProperties p{};
    EXPECT_TRUE(test::throws_input_error(
        [&] {
            (void)build_fem_dynamic_model(string.input, failed, {&p, 1});
        },
        "build_fem_dynamic_model(statics)"));
}

} // namespace
} // namespace hawser::linedyn

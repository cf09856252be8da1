// OC3-Hywind mooring line against the published definition (tests/validation/oc3_hywind).

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/mooring/positioning.hpp"

#include "support/close.hpp"

namespace hawser::line {
namespace {

using test::is_close;

LineModel oc3_line() {
    CatenarySegment s;
    s.length = 902.2;
    s.w = 698.094;
    s.elasticity = Elasticity::linear(384.243e6);
    LineModel m;
    m.segments = {s};
    m.friction = 0.0;
    return m;
}

constexpr double fairlead_radius = 5.2, anchor_radius = 853.87;
constexpr double fairlead_depth = 70.0, water_depth = 320.0;
// The report quotes 3-4 significant digits; the issue asks for 1 %.
constexpr double published_rtol = 0.01;

TEST(Oc3Hywind, FairleadTension) {
    const auto s =
        solve_line_ends(oc3_line(), {anchor_radius - fairlead_radius, fairlead_depth, water_depth});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_tension, 911.0e3, published_rtol, 0.0));
    EXPECT_EQ(s.regime, LineRegime::touchdown);
}

TEST(Oc3Hywind, SystemStiffnessFromLineStiffness) {
    const double X = anchor_radius - fairlead_radius;
    const auto s = solve_line_ends(oc3_line(), {X, fairlead_depth, water_depth});
    ASSERT_TRUE(s.ok()) << s.message;
    double K11 = 0.0, K33 = 0.0;
    for (const double deg : {0.0, 120.0, 240.0}) {
        const double theta = deg * std::numbers::pi / 180.0;
        // In-line stiffness along the line, geometric H/X across it (the line pivots about its
        // anchor, manual 2.6.1.1.1).
        K11 += s.stiffness(0, 0) * std::pow(std::cos(theta), 2) +
               s.fairlead_horizontal / X * std::pow(std::sin(theta), 2);
        K33 += s.stiffness(1, 1);
    }
    EXPECT_TRUE(is_close(K11, 41180.0, published_rtol, 0.0));
    EXPECT_TRUE(is_close(K33, 11940.0, published_rtol, 0.0));
}

// The three-line system as a mooring system: lines at 180, 60 and 300 deg, each anchored radially
// at 853.87 m (with three-fold symmetry the 6x6 matrix does not depend on where the pattern
// starts). Segment: DIA 0.09 m (the published diameter) with EMOD chosen so
// that EA = 384 243 000 N.
mooring::MooringSystem oc3_system() {
    mooring::MooringSystem system;
    system.vessel = mooring::VesselPosition{"OC3-Hywind", 0.0, 0.0, 0.0, 0.0, {}};
    LineCharacteristic c;
    c.number = 1;
    c.fairlead_z = fairlead_depth;
    c.anchor_z = water_depth;
    c.friction = 0.0;
    Segment s;
    s.length = 902.2;
    s.diameter = 0.09;
    s.elasticity_factor = 1.0;
    s.modulus = 384.243e6 / (std::numbers::pi * 0.09 * 0.09 / 4.0);
    s.w = 698.094;
    c.segments = {s};
    system.characteristics = {c};
    int number = 1;
    for (const double deg : {180.0, 60.0, 300.0}) {
        const double theta = units::from_degrees(deg);
        const Vec2 u(std::cos(theta), std::sin(theta));
        mooring::LineData line;
        line.number = number++;
        line.characteristic = 1;
        line.initialisation = mooring::LineInitialisation::anchor_position;
        line.fairlead = fairlead_radius * u;
        line.anchor = anchor_radius * u;
        system.lines.push_back(line);
    }
    return system;
}

// Jonkman (2010), "linearized restoring properties of the mooring system" at the undisplaced
// platform, in the published axes (x downwind, y to port, z up; rotations about them).
Mat6 published_stiffness() {
    Mat6 K = Mat6::Zero();
    K(0, 0) = K(1, 1) = 41180.0;           // N/m
    K(2, 2) = 11940.0;                     // N/m
    K(3, 3) = K(4, 4) = 311.7e6;           // N m/rad
    K(5, 5) = 11.56e6;                     // N m/rad
    K(0, 4) = -2.816e6, K(1, 3) = 2.816e6; // N/rad
    K(4, 0) = -2.821e6, K(3, 1) = 2.821e6; // N
    return K;
}

TEST(Oc3Hywind, SixBySixMooringStiffness) {
    const auto system = oc3_system();
    const auto lines = mooring::initialise_lines(system);
    mooring::PositioningOptions options;
    options.dof = DofModel::full();
    const auto f = mooring::mooring_force(lines, mooring::initial_pose(system), options);
    ASSERT_TRUE(f.ok()) << f.message;
    // Ours (x forward, y starboard, z down) is the published frame turned 180 deg about x:
    // K_ours = S K S with S = diag(1, -1, -1, 1, -1, -1). The published matrix is a
    // linearisation of the loads in inertial axes, so it is our global-axes stiffness.
    Vec6 flip;
    flip << 1.0, -1.0, -1.0, 1.0, -1.0, -1.0;
    const Mat6 expected = flip.asDiagonal() * published_stiffness() * flip.asDiagonal();
    const Mat6& K = f.stiffness_global;
    for (Eigen::Index i = 0; i < 6; ++i)
        for (Eigen::Index j = 0; j < 6; ++j) {
            const double scale = std::sqrt(std::abs(expected(i, i) * expected(j, j)));
            // Published entries to 0.5 %: 4 digits are quoted, and the published matrix is not
            // symmetric by 0.18 % (K15 against K51), a measure of its own accuracy; hawser is
            // within 0.3 % (K44). Entries published as zero (three-fold symmetry) to 1e-9 of
            // the scale.
            constexpr double matrix_rtol = 0.005;
            const double atol = expected(i, j) == 0.0 ? 1e-9 * scale : 0.0;
            const double rtol = expected(i, j) == 0.0 ? 0.0 : matrix_rtol;
            EXPECT_TRUE(is_close(K(i, j), expected(i, j), rtol, atol)) << "K" << i + 1 << j + 1;
        }
    // Our vessel-axes stiffness is the same matrix but for the rotation of the lines' downward
    // pull W with the vessel: K15 + W and K24 - W (docs/theory/positioning.md, eq. P.8).
    const double W = f.force(2);
    EXPECT_GT(W, 0.0);
    Mat6 shift = Mat6::Zero();
    shift(0, 4) = W;
    shift(1, 3) = -W;
    // T = I here and the moment vanishes to rounding, so the identity P.8 holds to rounding.
    EXPECT_TRUE(f.stiffness.isApprox(K + shift, 1e-12));
}

} // namespace
} // namespace hawser::line

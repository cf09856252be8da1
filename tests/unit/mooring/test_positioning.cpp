// The positioning-system force on the vessel at any pose, its stiffness and the restoring curves
// (docs/theory/positioning.md): balance and symmetry of a symmetric spread, the stiffness against
// central differences of the force, a single line by hand, broken and failed lines, the
// reference point, and the restoring curves.

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/loads/fixed_force.hpp"
#include "hawser/mooring/positioning.hpp"

#include "support/close.hpp"
#include "support/pose_differences.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;

const test::SpreadLayout layout;
const double fairlead_radius = layout.fairlead_radius;
const double fairlead_z = layout.fairlead_z;
const double anchor_z = layout.anchor_z;
const double distance = layout.distance;
const double chain_strength = layout.chain_strength;
const double heading_deg = layout.heading_deg;

// The line solver closes the anchor to 1e-10 of the 2000 m line (2e-7 m); with a line stiffness
// below 1e6 N/m that is below 0.2 N of force. Sums of identically solved lines agree far better;
// this is the bound the solver guarantees.
constexpr double closure_force = 0.2; // [N]

using test::central_differences;
using test::chain_characteristic;
using test::expect_matrix_close;
using test::Perturbation;
using test::spread;

PositioningOptions dof(bool six_dof) {
    PositioningOptions options;
    options.dof = DofModel::with_six_dof(six_dof);
    return options;
}

MooringSystem semi_example() {
    return io::read_mooring_file(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                 "semi-400m" / "mooring.mim");
}

// A pose away from the initial one in every component.
Vec6 displaced(const Vec6& initial) {
    Vec6 d;
    d << 15.0, -10.0, 2.0, units::from_degrees(2.0), units::from_degrees(-3.0),
        units::from_degrees(4.0);
    return initial + d;
}

TEST(Positioning, InitialPoseOfTheMooringFile) {
    const auto system = spread(4);
    const Vec6 pose = initial_pose(system);
    EXPECT_EQ(pose(0), 100.0);
    EXPECT_EQ(pose(1), -50.0);
    EXPECT_EQ(pose(3), 0.0);
    EXPECT_EQ(pose(4), 0.0);
    EXPECT_EQ(pose(5), units::from_degrees(heading_deg));
    EXPECT_EQ(initial_pose(MooringSystem{}), Vec6::Zero());
}

TEST(Positioning, SymmetricSpreadIsBalancedAtTheInitialPose) {
    const auto system = spread(8);
    const auto lines = initialise_lines(system);
    const Vec6 pose = initial_pose(system);
    for (const bool six_dof : {false, true}) {
        const auto f = mooring_force(lines, pose, dof(six_dof));
        ASSERT_TRUE(f.ok()) << f.message;
        ASSERT_EQ(f.lines.size(), 8U);
        const double H = f.lines[0].solution.fairlead_horizontal;
        const double V = f.lines[0].solution.fairlead_vertical;
        EXPECT_GT(H, 1e5);
        // Horizontal resultant and every moment vanish; the lines pull the vessel down by 8 V.
        EXPECT_TRUE(is_close(f.force(0), 0.0, 0.0, closure_force)) << f.force(0);
        EXPECT_TRUE(is_close(f.force(1), 0.0, 0.0, closure_force)) << f.force(1);
        EXPECT_TRUE(is_close(f.force(5), 0.0, 0.0, closure_force * fairlead_radius));
        if (six_dof) {
            EXPECT_TRUE(is_close(f.force(2), 8.0 * V, 1e-12, 0.0)); // identical lines
            EXPECT_TRUE(is_close(f.force(3), 0.0, 0.0, closure_force * fairlead_radius));
            EXPECT_TRUE(is_close(f.force(4), 0.0, 0.0, closure_force * fairlead_radius));
        } else {
            EXPECT_EQ(f.force(2), 0.0);
            EXPECT_EQ(f.force(3), 0.0);
        }
    }
}

TEST(Positioning, SymmetricSpreadStiffnessIsSymmetricAndDiagonal) {
    const auto system = spread(8);
    const auto lines = initialise_lines(system);
    const Vec6 pose = initial_pose(system);
    const auto f = mooring_force(lines, pose);
    ASSERT_TRUE(f.ok()) << f.message;
    const Mat3 K = f.planar_stiffness();
    // Eight lines at 45 deg: the horizontal stiffness is isotropic in vessel axes (heading 30 deg
    // notwithstanding) and uncoupled from yaw. Rounding of sums of ~1e5 N/m terms: 1e-9.
    EXPECT_TRUE(is_close(K(0, 0), K(1, 1), 1e-9, 0.0));
    for (Eigen::Index i = 0; i < 3; ++i) {
        EXPECT_GT(K(i, i), 0.0);
        double off = 0.0;
        for (Eigen::Index j = 0; j < 3; ++j) {
            const double scale = std::sqrt(K(i, i) * K(j, j));
            EXPECT_TRUE(is_close(K(i, j), K(j, i), 0.0, 1e-9 * scale));
            if (j != i) {
                off += std::abs(K(i, j));
                EXPECT_TRUE(is_close(K(i, j), 0.0, 0.0, 1e-9 * scale));
            }
        }
        EXPECT_GT(K(i, i), off);
    }

    // 6-DOF: the global-axes stiffness is symmetric (frictionless lines, no moment); in vessel
    // axes the force turns with the vessel, which adds the lines' downward pull W = 8 V to
    // K(1, 5) and subtracts it from K(2, 4) (positioning.md, eq. P.8).
    const auto f6 = mooring_force(lines, pose, dof(true));
    ASSERT_TRUE(f6.ok()) << f6.message;
    const Mat6& Kg = f6.stiffness_global;
    for (Eigen::Index i = 0; i < 6; ++i) {
        EXPECT_GT(Kg(i, i), 0.0);
        for (Eigen::Index j = 0; j < 6; ++j)
            EXPECT_TRUE(
                is_close(Kg(i, j), Kg(j, i), 0.0, 1e-8 * std::sqrt(std::abs(Kg(i, i) * Kg(j, j)))))
                << "(" << i + 1 << ", " << j + 1 << ")";
    }
    const double W = f6.force(2);
    const Mat6& Kl = f6.stiffness;
    EXPECT_TRUE(is_close(Kl(0, 4) - Kl(4, 0), W, 1e-7, 0.0));
    EXPECT_TRUE(is_close(Kl(1, 3) - Kl(3, 1), -W, 1e-7, 0.0));
}

TEST(Positioning, StiffnessMatchesCentralDifferences) {
    // The example: composite lines, a buoy, a depth-dependent clump, a polyester rope with a
    // non-linear stress-strain curve on a sloping seabed, a direct table line; friction 1.
    const auto system = semi_example();
    const auto lines = initialise_lines(system);
    const Vec6 pose = displaced(initial_pose(system));
    // Tolerance: central differences err by (h^2/6) F''' (h = 1 cm, 1e-4 rad); measured on this
    // case the difference falls as h^2, from 1.5e-6 of the scale at h = 10 cm to 1.6e-8 at 1 cm,
    // down to the solver noise (~1e-9) below. 1e-6 leaves a margin of 60 and still sees any missing
    // term (those are 1e-3 of the scale or more).
    constexpr double fd_rtol = 1e-6;
    for (const bool six_dof : {false, true}) {
        const PositioningOptions options = dof(six_dof);
        const auto f = mooring_force(lines, pose, options);
        ASSERT_TRUE(f.ok()) << f.message;
        const auto local = [&](const Vec6& x) {
            const auto g = mooring_force(lines, x, options);
            EXPECT_TRUE(g.ok()) << g.message;
            return Vec6(g.force);
        };
        const auto global = [&](const Vec6& x) {
            return Vec6(mooring_force(lines, x, options).force_global);
        };
        const Mat6 stiffness_fd = -central_differences(local, pose, Perturbation::body, six_dof);
        const Mat6 d_pose_fd = central_differences(local, pose, Perturbation::pose, six_dof);
        const Mat6 global_fd = -central_differences(global, pose, Perturbation::spatial, six_dof);
        SCOPED_TRACE(six_dof ? "6-DOF" : "3-DOF");
        expect_matrix_close(f.stiffness, stiffness_fd, fd_rtol, "stiffness");
        expect_matrix_close(f.d_pose, d_pose_fd, fd_rtol, "d_pose");
        expect_matrix_close(f.stiffness_global, global_fd, fd_rtol, "stiffness_global");
    }
}

TEST(Positioning, SixDofStiffnessMatchesCentralDifferencesOnASymmetricSpread) {
    const auto system = spread(8);
    const auto lines = initialise_lines(system);
    const Vec6 pose = displaced(initial_pose(system));
    const PositioningOptions options = dof(true);
    const auto f = mooring_force(lines, pose, options);
    ASSERT_TRUE(f.ok()) << f.message;
    const auto local = [&](const Vec6& x) { return Vec6(mooring_force(lines, x, options).force); };
    // As above: the truncation error of 1 cm steps is ~1e-8 of the scale.
    expect_matrix_close(f.stiffness,
                        -central_differences(local, pose, Perturbation::body, true),
                        1e-6,
                        "stiffness");
}

TEST(Positioning, ThreeDofIgnoresHeaveRollAndPitch) {
    const auto system = spread(4);
    const auto lines = initialise_lines(system);
    Vec6 planar = initial_pose(system);
    planar(0) += 12.0;
    planar(5) += 0.05;
    Vec6 tilted = planar;
    tilted(2) += 3.0;
    tilted(3) += 0.04;
    tilted(4) -= 0.03;
    const auto a = mooring_force(lines, planar);
    const auto b = mooring_force(lines, tilted);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.stiffness, b.stiffness);
    for (const Eigen::Index i : {2, 3, 4}) {
        EXPECT_EQ(a.force(i), 0.0);
        EXPECT_TRUE(a.stiffness.row(i).isZero(0.0));
        EXPECT_TRUE(a.stiffness.col(i).isZero(0.0));
    }
    EXPECT_EQ(a.lines[0].fairlead.z(), fairlead_z); // the fairlead keeps its depth

    // At zero heave, roll and pitch the 6-DOF model gives the same planar numbers (the same
    // terms, summed in the same order).
    const auto c = mooring_force(lines, planar, dof(true));
    for (const Eigen::Index i : {0, 1, 5}) {
        EXPECT_TRUE(is_close(c.force(i), a.force(i), 1e-12, 1e-9));
        for (const Eigen::Index j : {0, 1, 5})
            EXPECT_TRUE(is_close(c.stiffness(i, j), a.stiffness(i, j), 1e-12, 1e-9));
    }
}

TEST(Positioning, SingleLineForceAndMomentByHand) {
    MooringSystem system;
    system.vessel = VesselPosition{"one", 100.0, -50.0, 0.0, units::from_degrees(heading_deg), {}};
    system.characteristics = {chain_characteristic(1.0)};
    LineData data;
    data.number = 7;
    data.characteristic = 1;
    data.initialisation = LineInitialisation::horizontal_distance;
    data.fairlead = {40.0, 30.0};
    data.angle = units::from_degrees(60.0);
    data.horizontal_distance = distance;
    system.lines = {data};
    const auto lines = initialise_lines(system);
    const Vec3 r(40.0, 30.0, fairlead_z);
    EXPECT_EQ(lines[0].fairlead_local, r);

    Vec6 pose = initial_pose(system);
    pose << 112.0, -57.0, 1.5, 0.03, -0.02, units::from_degrees(heading_deg + 3.0);
    for (const bool six_dof : {false, true}) {
        SCOPED_TRACE(six_dof ? "6-DOF" : "3-DOF");
        const auto f = mooring_force(lines, pose, dof(six_dof));
        ASSERT_TRUE(f.ok()) << f.message;
        // By hand: the fairlead at p + T r (3-DOF: at its initial depth), the line solved there,
        // the force (H e, V) and its moment r x F.
        const Mat3 T = DofModel::with_six_dof(six_dof).rotation(pose);
        Vec3 fairlead = pose.head<3>() + T * r;
        if (!six_dof) fairlead.z() = lines[0].fairlead.z();
        const Vec2 d = lines[0].anchor - fairlead.head<2>();
        const Vec2 e = d.normalized();
        const auto s = line::solve_line_ends(lines[0].model, {d.norm(), fairlead.z(), anchor_z});
        ASSERT_TRUE(s.ok());
        const Vec3 F_g(
            s.fairlead_horizontal * e.x(), s.fairlead_horizontal * e.y(), s.fairlead_vertical);
        const Vec3 F_l = T.transpose() * F_g;
        const Vec3 M_l = r.cross(F_l);
        const Vec3 M_g = (T * r).cross(F_g);
        // The same arithmetic in another order: rounding only.
        constexpr double rtol = 1e-12;
        const double atol_F = 1e-12 * F_g.norm(), atol_M = atol_F * r.norm();
        const auto& lf = f.lines[0];
        EXPECT_EQ(lf.number, 7);
        EXPECT_TRUE(is_close(lf.solution.fairlead_tension, s.fairlead_tension, rtol, 0.0));
        EXPECT_TRUE(is_close(lf.solution.horizontal_distance, d.norm(), rtol, 0.0));
        EXPECT_TRUE(is_close(lf.azimuth, std::atan2(e.y(), e.x()), 0.0, 1e-12));
        EXPECT_TRUE(is_close(*lf.safety_factor, chain_strength / s.fairlead_tension, rtol, 0.0));
        ASSERT_EQ(lf.segment_safety_factors.size(), 1U);
        EXPECT_TRUE(
            is_close(*lf.segment_safety_factors[0], chain_strength / s.fairlead_tension, 1e-9, 0));
        for (Eigen::Index i = 0; i < 3; ++i) {
            EXPECT_TRUE(is_close(lf.force_global(i), F_g(i), rtol, atol_F));
            EXPECT_TRUE(is_close(lf.fairlead(i), fairlead(i), rtol, 1e-12));
        }
        if (six_dof) {
            for (Eigen::Index i = 0; i < 3; ++i) {
                EXPECT_TRUE(is_close(f.force(i), F_l(i), rtol, atol_F));
                EXPECT_TRUE(is_close(f.force(3 + i), M_l(i), rtol, atol_M));
                EXPECT_TRUE(is_close(f.force_global(i), F_g(i), rtol, atol_F));
                EXPECT_TRUE(is_close(f.force_global(3 + i), M_g(i), rtol, atol_M));
            }
        } else {
            EXPECT_TRUE(is_close(f.force(0), F_l(0), rtol, atol_F));
            EXPECT_TRUE(is_close(f.force(1), F_l(1), rtol, atol_F));
            EXPECT_TRUE(is_close(f.force(5), r.x() * F_l(1) - r.y() * F_l(0), rtol, atol_M));
            EXPECT_TRUE(is_close(f.force_global(5), M_g(2), rtol, atol_M));
        }
    }
}

TEST(Positioning, TheInitialPoseReproducesTheInitialLineSolutions) {
    const auto system = semi_example();
    const auto lines = initialise_lines(system);
    const auto f = mooring_force(lines, initial_pose(system));
    ASSERT_TRUE(f.ok()) << f.message;
    ASSERT_EQ(f.lines.size(), lines.size());
    for (std::size_t k = 0; k < lines.size(); ++k) {
        // BVP 2 at the distance BVP 1 found (or was given): both closed to 1e-10 of the length.
        EXPECT_TRUE(is_close(
            f.lines[k].solution.fairlead_tension, lines[k].solution.fairlead_tension, 1e-7, 0.0))
            << "line " << lines[k].number;
    }
    EXPECT_TRUE(f.warnings.empty());
}

TEST(Positioning, TableLineInSixDofIsUsedAtItsHorizontalDistanceWithAWarning) {
    const auto system = semi_example();
    const auto lines = initialise_lines(system);
    const auto f = mooring_force(lines, displaced(initial_pose(system)), dof(true));
    ASSERT_TRUE(f.ok()) << f.message;
    ASSERT_EQ(f.warnings.size(), 1U);
    EXPECT_NE(f.warnings[0].find("lines 8:"), std::string::npos) << f.warnings[0];
    const auto& line8 = f.lines[7];
    EXPECT_EQ(line8.solution.method, line::LineMethod::table);
    EXPECT_EQ(line8.solution.stiffness(0, 1), 0.0); // no vertical dependence
    EXPECT_TRUE(line8.segment_safety_factors.empty());
    EXPECT_TRUE(is_close(
        *line8.safety_factor, 7207.5 * units::kN / line8.solution.fairlead_tension, 1e-12, 0.0));
}

TEST(Positioning, BrokenLineCarriesNoForce) {
    const auto system = spread(4);
    auto lines = initialise_lines(system);
    const Vec6 pose = displaced(initial_pose(system));
    lines[0].intact = false;
    const auto f = mooring_force(lines, pose, dof(true));
    ASSERT_TRUE(f.ok()) << f.message;
    EXPECT_FALSE(f.lines[0].intact);
    EXPECT_TRUE(f.lines[0].ok());
    EXPECT_EQ(f.lines[0].force_global, Vec3::Zero());
    EXPECT_FALSE(f.lines[0].safety_factor.has_value());
    const std::vector<LineState> others(lines.begin() + 1, lines.end());
    const auto g = mooring_force(others, pose, dof(true));
    EXPECT_EQ(f.force, g.force);
    EXPECT_EQ(f.stiffness, g.stiffness);
    EXPECT_NE(f.message.find("1 broken"), std::string::npos) << f.message;
}

TEST(Positioning, FailedLineIsReportedNotThrown) {
    const auto system = spread(4);
    auto lines = initialise_lines(system);
    lines[2].model.segments[0].length = -1.0; // the solver refuses it
    const Vec6 pose = initial_pose(system);
    MooringForce f;
    ASSERT_NO_THROW(f = mooring_force(lines, pose));
    EXPECT_FALSE(f.ok());
    EXPECT_EQ(f.failed_lines, 1);
    EXPECT_EQ(f.status, SolveStatus::invalid_input);
    EXPECT_FALSE(f.lines[2].ok());
    EXPECT_EQ(f.lines[2].force_global, Vec3::Zero());
    EXPECT_NE(f.message.find("line 3:"), std::string::npos) << f.message;
    // The other three are still summed (line 1 pulls unopposed now).
    std::vector<LineState> others = {lines[0], lines[1], lines[3]};
    EXPECT_EQ(f.force, mooring_force(others, pose).force);
    try {
        (void)require_converged(f);
        FAIL() << "expected ConvergenceError";
    } catch (const ConvergenceError& e) {
        EXPECT_EQ(e.solver(), "mooring force");
        EXPECT_NE(std::string(e.what()).find("line 3:"), std::string::npos) << e.what();
    }
}

TEST(Positioning, ReferencePoint) {
    const auto system = spread(4);
    const auto lines = initialise_lines(system);
    const Vec6 initial = initial_pose(system);
    const Vec6 pose = displaced(initial);
    const Vec3 point(10.0, -5.0, -15.0);
    for (const bool six_dof : {false, true}) {
        SCOPED_TRACE(six_dof ? "6-DOF" : "3-DOF");
        const auto f = mooring_force(lines, pose, dof(six_dof));
        const auto ref = reference_point_force(f, point, initial);
        Vec6 moved = pose;
        if (!six_dof) moved.segment<3>(2) = initial.segment<3>(2); // ignored in 3-DOF
        const Mat3 T = DofModel::with_six_dof(six_dof).rotation(moved);
        const Mat3 T0 = DofModel::with_six_dof(six_dof).rotation(initial);
        const Vec3 position = moved.head<3>() + T * point;
        const Vec3 offset = position - (initial.head<3>() + T0 * point);
        for (Eigen::Index i = 0; i < 3; ++i) {
            EXPECT_TRUE(is_close(ref.position(i), position(i), 1e-12, 1e-12));
            EXPECT_TRUE(is_close(ref.offset(i), offset(i), 1e-12, 1e-12));
        }
        // Sum of (r_i - r_P) x F_i over the lines, directly.
        Vec3 M = Vec3::Zero(), M_g = Vec3::Zero();
        for (std::size_t k = 0; k < lines.size(); ++k) {
            M += (lines[k].fairlead_local - point).cross(f.lines[k].force_local);
            M_g += (T * (lines[k].fairlead_local - point)).cross(f.lines[k].force_global);
        }
        const double atol = 1e-12 * 4 * f.lines[0].solution.fairlead_tension * 100.0;
        if (six_dof) {
            for (Eigen::Index i = 0; i < 3; ++i) {
                EXPECT_TRUE(is_close(ref.force(3 + i), M(i), 1e-12, atol));
                EXPECT_TRUE(is_close(ref.force_global(3 + i), M_g(i), 1e-12, atol));
            }
        } else {
            EXPECT_TRUE(is_close(ref.force(5), M(2), 1e-12, atol));
            EXPECT_TRUE(is_close(ref.force_global(5), M_g(2), 1e-12, atol));
            EXPECT_EQ(ref.force(3), 0.0);
        }
        EXPECT_EQ(ref.force.head<3>(), f.force.head<3>());
    }
}

std::vector<double> symmetric_range(double max, int steps) {
    std::vector<double> values;
    for (int k = -steps; k <= steps; ++k)
        values.push_back(max * k / steps);
    return values;
}

TEST(Positioning, RestoringCurveIsMonotonicAndAntisymmetric) {
    const auto system = spread(8);
    const auto lines = initialise_lines(system);
    const Vec6 initial = initial_pose(system);
    // Along line 2's azimuth (heading + 45 deg), a symmetry axis of the spread.
    const double direction = units::from_degrees(heading_deg + 45.0);
    const auto offsets = symmetric_range(40.0, 8);
    const auto curve = restoring_curve(lines, initial, direction, offsets);
    ASSERT_TRUE(curve.ok());
    ASSERT_EQ(curve.points.size(), offsets.size());
    EXPECT_EQ(curve.line_numbers, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
    const std::size_t n = curve.points.size();
    for (std::size_t k = 0; k < n; ++k) {
        const auto& p = curve.points[k];
        const auto& mirror = curve.points[n - 1 - k];
        EXPECT_TRUE(is_close(p.pose(0) - initial(0), p.offset * std::cos(direction), 0, 1e-12));
        // Antisymmetric in the offset and nothing across it or in yaw (mirror symmetry).
        EXPECT_TRUE(is_close(p.force_along, -mirror.force_along, 0.0, 8 * closure_force));
        EXPECT_TRUE(is_close(p.force_across, 0.0, 0.0, 8 * closure_force));
        EXPECT_TRUE(is_close(p.yaw_moment, 0.0, 0.0, 8 * closure_force * fairlead_radius));
        if (k > 0) {
            EXPECT_LT(p.force_along, curve.points[k - 1].force_along); // restoring, stiffening
            // Line 2 (towards which the vessel moves) slackens, its opposite (line 6) tightens.
            EXPECT_LT(p.tensions[1], curve.points[k - 1].tensions[1]);
            EXPECT_GT(p.tensions[5], curve.points[k - 1].tensions[5]);
        }
    }
    EXPECT_TRUE(is_close(curve.points[n / 2].force_along, 0.0, 0.0, 8 * closure_force));
    // Stiffening: the pull at 40 m exceeds twice the pull at 20 m.
    EXPECT_GT(-curve.points[n - 1].force_along, -2.0 * curve.points[3 * n / 4].force_along);
}

TEST(Positioning, YawRestoringCurveIsMonotonicAndAntisymmetric) {
    const auto system = spread(8);
    const auto lines = initialise_lines(system);
    const auto rotations = symmetric_range(units::from_degrees(10.0), 5);
    const auto curve = yaw_restoring_curve(lines, initial_pose(system), rotations);
    ASSERT_TRUE(curve.ok());
    const std::size_t n = curve.points.size();
    for (std::size_t k = 0; k < n; ++k) {
        const auto& p = curve.points[k];
        EXPECT_TRUE(is_close(p.yaw_moment,
                             -curve.points[n - 1 - k].yaw_moment,
                             0.0,
                             8 * closure_force * fairlead_radius));
        EXPECT_TRUE(is_close(p.force.norm(), 0.0, 0.0, 8 * closure_force));
        if (k > 0) {
            EXPECT_LT(p.yaw_moment, curve.points[k - 1].yaw_moment);
        }
    }
    // Small rotations: the slope is the yaw stiffness (central difference over +-2 deg, the
    // moment being odd in the rotation: error ~ (2 deg)^2 relative = 1e-3).
    const auto f = mooring_force(lines, initial_pose(system));
    const double slope = (curve.points[n / 2 + 1].yaw_moment - curve.points[n / 2 - 1].yaw_moment) /
                         (rotations[n / 2 + 1] - rotations[n / 2 - 1]);
    EXPECT_TRUE(is_close(-slope, f.stiffness(5, 5), 2e-3, 0.0));
}

TEST(Positioning, ForceWithoutStiffnessIsTheSameForce) {
    // The transient asks for the force only: the same sums, no matrices.
    const auto system = semi_example();
    const auto lines = initialise_lines(system);
    for (const bool six : {false, true}) {
        auto options = dof(six);
        const auto full = mooring_force(lines, displaced(initial_pose(system)), options);
        options.stiffness = false;
        const auto bare = mooring_force(lines, displaced(initial_pose(system)), options);
        ASSERT_TRUE(full.ok() && bare.ok()) << full.message << bare.message;
        EXPECT_EQ(bare.force, full.force); // the same line solves, the same additions
        EXPECT_EQ(bare.force_global, full.force_global);
        EXPECT_TRUE(bare.stiffness.isZero(0.0));
        EXPECT_TRUE(bare.d_pose.isZero(0.0));
        EXPECT_FALSE(full.stiffness.isZero(0.0));
    }
}

} // namespace
} // namespace hawser::mooring

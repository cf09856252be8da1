// The positioning system's stiffness in global axes (static_equilibrium.hpp, positioning.md
// P.12): against central differences of the inertial-axes force of lines and thrusters, and for
// a symmetric spread against the hand formulas and the vessel-axes stiffness.

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/loads/fixed_force.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

#include "support/close.hpp"
#include "support/pose_differences.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;

/// The symmetric spread held by the ATA on two azimuth thrusters, with a manual tunnel
/// thruster pushing 80 kN to starboard: the thrust in vessel axes is not zero, so its turning
/// with the heading shows in the global stiffness.
MooringSystem spread_with_ata() {
    MooringSystem system = test::spread(8);
    ThrusterSystem thrusters;
    const auto add = [&](int number, Vec2 position, ThrusterKind kind, ThrusterControl control) {
        Thruster t;
        t.number = number;
        t.position = position;
        t.kind = kind;
        t.control = control;
        t.direction = units::from_degrees(90.0);
        t.capacity = 5.0e5;
        t.force = 8.0e4;
        thrusters.thrusters.push_back(t);
    };
    add(1, {45.0, 0.0}, ThrusterKind::azimuth, ThrusterControl::automatic);
    add(2, {-45.0, 0.0}, ThrusterKind::azimuth, ThrusterControl::automatic);
    add(3, {30.0, 10.0}, ThrusterKind::fixed, ThrusterControl::manual);
    system.thrusters = thrusters;
    ThrusterAssistance ata;
    ata.position_gain.diagonal() << 1.5e5, 1.0e5, 5.0e7;
    ata.target = test::SpreadLayout{}.position;
    ata.target_heading = units::from_degrees(test::SpreadLayout{}.heading_deg);
    system.assistance = ata;
    return system;
}

/// The force of lines and thrusters in global axes at `pose`: what the global stiffness
/// linearises.
Vec6 global_force(const PositioningSystem& s, const Vec6& pose) {
    const StaticForces f = static_forces(s, SeaStateLoads{}, pose);
    EXPECT_TRUE(f.ok) << f.message;
    const Mat3 T = s.dof.rotation(pose);
    Vec6 thrust = Vec6::Zero();
    thrust << T * f.thrust.force.head<3>(), T * f.thrust.force.tail<3>();
    return f.mooring.force_global + thrust;
}

TEST(PositioningStiffness, GlobalAxesMatchCentralDifferencesOfTheGlobalForce) {
    for (const bool six_dof : {false, true}) {
        SCOPED_TRACE(six_dof ? "6-DOF" : "3-DOF");
        loads::EnvironmentForceOptions o;
        o.dof = DofModel::with_six_dof(six_dof);
        const PositioningSystem s = make_positioning_system(spread_with_ata(), nullptr, o);
        // 2 m off and turned 4 deg: the ATA's 300 kN and 3.5 MN m stay within the 1 MN the two
        // azimuths give, so the allocation is linear in the demand. Roll and pitch zero: the
        // ATA is a horizontal-plane model.
        Vec6 pose = s.initial_pose;
        pose.head<2>() += Vec2(1.2, -1.6);
        pose[5] += units::from_degrees(4.0);
        const StaticForces at = static_forces(s, SeaStateLoads{}, pose);
        ASSERT_TRUE(at.thrust.ata_active);
        ASSERT_FALSE(at.thrust.ata.allocation.saturated) << at.thrust.ata.allocation.message;

        const Mat6 k = positioning_stiffness(s, pose, StiffnessAxes::global);
        const Mat6 fd =
            -test::central_differences([&](const Vec6& x) { return global_force(s, x); },
                                       pose,
                                       test::Perturbation::spatial,
                                       six_dof);
        // As the lines' own test (test_positioning.cpp): 1 cm and 1e-4 rad steps leave a
        // truncation error of ~1e-8 of sqrt(K_ii K_jj); the thrust is linear in the offset and
        // smooth in the heading. 1e-6 keeps a margin of 100.
        constexpr double fd_rtol = 1e-6;
        test::expect_matrix_close(k, fd, fd_rtol, "global stiffness");

        // The turning of the thrust with the vessel, -dF_g/dpsi = (F_g2, -F_g1), is far above
        // that tolerance: leaving it out would fail the comparison.
        const Mat3 T = DofModel::with_six_dof(six_dof).rotation(pose);
        const Vec3 thrust_global = T * at.thrust.force.head<3>();
        const double scale = std::sqrt(fd(0, 0) * fd(5, 5));
        EXPECT_GT(thrust_global.head<2>().norm(), 1e3 * fd_rtol * scale);
    }
}

TEST(PositioningStiffness, SymmetricSpreadByHandAndAsInVesselAxes) {
    // Eight radial chains, fairleads on a circle of radius r, the anchors L further out (no
    // friction, no thrusters). Each line pulls H towards its anchor with in-line stiffness
    // k = dH/dx; a sideways move turns it by 1/L. Hence, in any horizontal axes,
    //   K11 = K22 = n/2 (k + H/L),  K66 = n H r (r + L) / L,  the rest zero,
    // the yaw term being the fairleads' tangential stiffness H r^2 / L plus the lever of H.
    const test::SpreadLayout layout;
    for (const double heading_deg : {0.0, layout.heading_deg}) {
        SCOPED_TRACE(heading_deg);
        test::SpreadLayout turned = layout;
        turned.heading_deg = heading_deg;
        const PositioningSystem s = make_positioning_system(test::spread(8, turned), nullptr, {});
        const Mat6 global = positioning_stiffness(s, s.initial_pose, StiffnessAxes::global);
        const Mat6 vessel = positioning_stiffness(s, s.initial_pose, StiffnessAxes::vessel);
        const MooringForce f = mooring_force(s.lines, s.initial_pose, s.positioning);
        ASSERT_TRUE(f.ok()) << f.message;
        const auto& line = f.lines.front().solution;
        const double n = 8.0;
        const double H = line.fairlead_horizontal;
        const double k = line.stiffness(0, 0);
        const double L = line.horizontal_distance;
        const double r = layout.fairlead_radius;
        const double k11 = n / 2.0 * (k + H / L);
        const double k66 = n * H * r * (r + L) / L;
        // Sums of eight identical terms over the circle: rounding only, 1e-9 of the scale.
        constexpr double rounding = 1e-9;
        EXPECT_TRUE(is_close(global(0, 0), k11, rounding, 0.0));
        EXPECT_TRUE(is_close(global(1, 1), k11, rounding, 0.0));
        EXPECT_TRUE(is_close(global(5, 5), k66, rounding, 0.0));
        for (const Eigen::Index i : {0, 1, 5})
            for (const Eigen::Index j : {0, 1, 5}) {
                const double scale = std::sqrt(global(i, i) * global(j, j));
                if (i != j) {
                    EXPECT_TRUE(is_close(global(i, j), 0.0, 0.0, rounding * scale));
                }
                // Balanced and isotropic: the vessel axes see the same matrix.
                EXPECT_TRUE(is_close(vessel(i, j), global(i, j), 0.0, rounding * scale))
                    << i << ", " << j;
            }
    }
}

} // namespace
} // namespace hawser::mooring

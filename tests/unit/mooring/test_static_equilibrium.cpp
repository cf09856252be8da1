// The static force balance of a moored vessel: balance of a symmetric spread, the response to a
// pure load, the linearised prediction of small offsets, the ATA, the 6-DOF ballast and the
// report when no equilibrium exists.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

#include "support/close.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;

/// Calm water: no waves, wind or current.
const SeaStateLoads calm;

/// A fixed force along global direction `direction` [rad] of `magnitude` [N].
loads::EnvironmentForceOptions fixed_load(double magnitude, double direction, bool six_dof) {
    loads::EnvironmentForceOptions o;
    o.dof = DofModel::with_six_dof(six_dof);
    o.fixed = loads::FixedForce{};
    o.fixed->force = Vec3(magnitude * std::cos(direction), magnitude * std::sin(direction), 0.0);
    return o;
}

/// A heave/roll/pitch stiffness of a 50 000 t semi (water plane 1000 m2, GM 5 m).
Mat3 semi_hydrostatics() {
    Mat3 h = Mat3::Zero();
    h.diagonal() << 1.0e7, 2.5e9, 2.5e9;
    return h;
}

TEST(StaticEquilibrium, SymmetricSpreadWithoutLoadsStaysWhereItIs) {
    for (const bool six_dof : {false, true}) {
        const auto system = test::spread(8);
        vessel::Vessel v;
        v.hydrostatic = semi_hydrostatics();
        loads::EnvironmentForceOptions o;
        o.dof = DofModel::with_six_dof(six_dof);
        const auto s = make_positioning_system(system, &v, o);
        const auto e = find_equilibrium(s, calm);
        ASSERT_TRUE(e.ok()) << e.solution.message;
        // Balanced to the line solver's closure (0.2 N per line): the Newton correction is far
        // below the 1e-4 m tolerance, so the pose is the initial one to 1e-6 m.
        EXPECT_LT(e.offset_distance, 1e-6) << six_dof;
        EXPECT_NEAR(e.solution.pose[5], s.initial_pose[5], 1e-9);
        if (six_dof) {
            // The ballast holds the lines' vertical pull: no heave, roll or pitch.
            EXPECT_NEAR(e.solution.pose[2], s.initial_pose[2], 1e-6);
            EXPECT_NEAR(e.solution.pose[3], 0.0, 1e-9);
            EXPECT_NEAR(e.solution.pose[4], 0.0, 1e-9);
        }
    }
}

TEST(StaticEquilibrium, PureSurgeLoadMovesAlongSurgeOnly) {
    const auto system = test::spread(8);
    const double heading = units::from_degrees(test::SpreadLayout{}.heading_deg);
    const auto s = make_positioning_system(system, nullptr, fixed_load(1.0e6, heading, false));
    const auto e = find_equilibrium(s, calm);
    ASSERT_TRUE(e.ok()) << e.solution.message;
    // The load is along the bow of a spread symmetric about the bow: no sway, no yaw (to the
    // 1e-4 m / 1e-6 rad convergence tolerances).
    const Vec2 bow(std::cos(heading), std::sin(heading));
    const Vec2 starboard(-std::sin(heading), std::cos(heading));
    EXPECT_GT(e.offset.dot(bow), 1.0);
    EXPECT_NEAR(e.offset.dot(starboard), 0.0, 1e-4);
    EXPECT_NEAR(e.solution.pose[5], heading, 1e-6);
    // The residual is that of converged Newton: far below a newton per 1 MN.
    EXPECT_LT(e.solution.residual_norm, 1.0);
    EXPECT_NEAR(units::to_degrees(e.offset_direction), test::SpreadLayout{}.heading_deg, 1e-3);
}

TEST(StaticEquilibrium, LinearisedStiffnessPredictsSmallOffsets) {
    const auto system = test::spread(8);
    const double heading = units::from_degrees(test::SpreadLayout{}.heading_deg);
    const auto at_rest = make_positioning_system(system, nullptr, {});
    const double k11 = mooring_force(at_rest.lines, at_rest.initial_pose).stiffness(0, 0);
    const double load = 2.0e4; // small: the offset is a few centimetres
    const auto s = make_positioning_system(system, nullptr, fixed_load(load, heading, false));
    const auto e = find_equilibrium(s, calm);
    ASSERT_TRUE(e.ok()) << e.solution.message;
    // The catenary hardens with offset; at a 0.1 % strain of the spread the linear prediction is
    // good to 1 %.
    EXPECT_TRUE(is_close(e.offset_distance, load / k11, 1e-2, 0.0))
        << e.offset_distance << " vs " << load / k11;
}

TEST(StaticEquilibrium, AtaReducesTheOffset) {
    auto system = test::spread(8);
    const double heading = units::from_degrees(test::SpreadLayout{}.heading_deg);
    const auto options = fixed_load(1.0e6, heading, false);
    const auto free = find_equilibrium(make_positioning_system(system, nullptr, options), calm);
    ThrusterAssistance ata;
    ata.position_gain.diagonal() << 2.0e5, 2.0e5, 1.0e8;
    ata.target = test::SpreadLayout{}.position;
    ata.target_heading = heading;
    system.assistance = ata; // no thruster system: the demand is delivered unlimited
    const auto held = find_equilibrium(make_positioning_system(system, nullptr, options), calm);
    ASSERT_TRUE(free.ok() && held.ok()) << held.solution.message;
    EXPECT_LT(held.offset_distance, free.offset_distance);
    // The ATA's pull is its gain times the offset: the lines and the ATA share the load.
    const double ata_force = 2.0e5 * held.offset_distance;
    const double line_force = held.forces.mooring.force.head<2>().norm();
    EXPECT_TRUE(is_close(ata_force + line_force, 1.0e6, 1e-4, 0.0))
        << ata_force << " " << line_force;
}

TEST(StaticEquilibrium, ElasticLinesHoldAnyLoadAndTheSafetyFactorSaysWhatItCosts) {
    // Elastic lines always find a balance; a load far beyond their strength shows as a safety
    // factor below one, never as a missing answer.
    const auto system = test::spread(4);
    const auto s = make_positioning_system(system, nullptr, fixed_load(3.0e7, 0.0, false));
    const auto e = find_equilibrium(s, calm);
    ASSERT_TRUE(e.ok()) << e.solution.message;
    double least = 1e9;
    for (const auto& line : e.forces.mooring.lines)
        if (line.safety_factor) least = std::min(least, *line.safety_factor);
    EXPECT_LT(least, 1.0);
}

TEST(StaticEquilibrium, ThrustersAloneThatCannotHoldTheLoadAreReported) {
    // A dynamically positioned vessel: no lines, four 100 kN azimuth thrusters under the ATA,
    // and a 1 MN load. The thrusters saturate at 400 kN: there is no equilibrium.
    MooringSystem system;
    system.vessel = VesselPosition{"dp", 0.0, 0.0, 0.0, 0.0, {}};
    ThrusterSystem thrusters;
    for (int k = 0; k < 4; ++k) {
        Thruster t;
        t.number = k + 1;
        t.position = Vec2(k < 2 ? 40.0 : -40.0, k % 2 == 0 ? 20.0 : -20.0);
        t.kind = ThrusterKind::azimuth;
        t.control = ThrusterControl::automatic;
        t.capacity = 1.0e5;
        thrusters.thrusters.push_back(t);
    }
    system.thrusters = thrusters;
    ThrusterAssistance ata;
    ata.position_gain.diagonal() << 1.0e5, 1.0e5, 1.0e8;
    system.assistance = ata;
    const auto s = make_positioning_system(system, nullptr, fixed_load(1.0e6, 0.0, false));
    const auto e = find_equilibrium(s, calm);
    EXPECT_FALSE(e.ok());
    EXPECT_NE(e.solution.message.find("no equilibrium"), std::string::npos) << e.solution.message;
}

TEST(StaticEquilibrium, CachedAllocationPlanGivesTheSameThrustAsAFreshOne) {
    // The spread with four 100 kN ATA azimuths and a manual tunnel: make_positioning_system plans
    // the allocation once; without the cached plan every evaluation plans its own.
    MooringSystem system = test::spread(8);
    ThrusterSystem thrusters;
    for (int k = 0; k < 5; ++k) {
        Thruster t;
        t.number = k + 1;
        t.position = Vec2(k < 2 ? 40.0 : -40.0, k % 2 == 0 ? 20.0 : -20.0);
        t.kind = k < 4 ? ThrusterKind::azimuth : ThrusterKind::fixed;
        t.control = k < 4 ? ThrusterControl::automatic : ThrusterControl::manual;
        t.direction = units::from_degrees(90.0);
        t.capacity = 1.0e5;
        t.force = 5.0e4;
        thrusters.thrusters.push_back(t);
    }
    system.thrusters = thrusters;
    ThrusterAssistance ata;
    ata.position_gain.diagonal() << 1.0e5, 1.0e5, 1.0e8;
    ata.velocity_gain.diagonal() << 1.0e6, 1.0e6, 1.0e9;
    ata.target = test::SpreadLayout{}.position;
    ata.target_heading = units::from_degrees(test::SpreadLayout{}.heading_deg);
    system.assistance = ata;
    const PositioningSystem cached = make_positioning_system(system, nullptr, {});
    ASSERT_TRUE(cached.allocation.has_value());
    EXPECT_EQ(cached.allocation->status, AllocationStatus::minimum_norm);
    PositioningSystem fresh = cached;
    fresh.allocation.reset();

    // The same arithmetic on the same numbers, so in practice bit for bit; 1e-14 relative (with
    // 1e-14 of the largest entry as the floor near zero) admits only a compiler's different
    // fusing or ordering of the same sums.
    constexpr double same = 1e-14;
    const auto expect_same = [&](const auto& a, const auto& b, const char* what) {
        const double scale = b.cwiseAbs().maxCoeff();
        for (Eigen::Index i = 0; i < b.size(); ++i)
            EXPECT_TRUE(is_close(a(i), b(i), same, same * scale)) << what << " entry " << i;
    };
    Vec6 velocity = Vec6::Zero();
    velocity << 0.2, -0.1, 0.0, 0.0, 0.0, 0.002;
    int saturated = 0;
    // 0.3 m off: within the 400 kN; 10 m off and turned 5 deg: 1 MN and 8.7 MN m, saturated.
    for (const auto& [offset, turn] : {std::pair{0.3, 0.0}, std::pair{10.0, 5.0}}) {
        Vec6 pose = cached.initial_pose;
        pose.head<2>() += offset * Vec2(0.6, 0.8);
        pose[5] += units::from_degrees(turn);
        const StaticForces a = static_forces(cached, calm, pose, velocity);
        const StaticForces b = static_forces(fresh, calm, pose, velocity);
        ASSERT_TRUE(a.thrust.ata_active);
        SCOPED_TRACE(b.thrust.ata.allocation.message);
        EXPECT_EQ(a.thrust.ata.allocation.message, b.thrust.ata.allocation.message);
        EXPECT_EQ(a.thrust.ata.allocation.saturation, b.thrust.ata.allocation.saturation);
        expect_same(a.thrust.force, b.thrust.force, "force");
        expect_same(a.thrust.d_pose, b.thrust.d_pose, "d_pose");
        expect_same(a.thrust.d_velocity, b.thrust.d_velocity, "d_velocity");
        expect_same(positioning_stiffness(cached, pose), positioning_stiffness(fresh, pose), "K");
        saturated += a.thrust.ata.allocation.saturated ? 1 : 0;
    }
    EXPECT_EQ(saturated, 1);

    // ATA switched off after the plan was made: only the manual tunnel, either way.
    PositioningSystem off = cached;
    off.thrust.ata_on = false;
    const StaticForces manual = static_forces(off, calm, cached.initial_pose);
    EXPECT_FALSE(manual.thrust.ata_active);
    EXPECT_TRUE(is_close(manual.thrust.force(1), 5.0e4, 1e-12, 0.0));

    // ATA data without thrusters: a plan that delivers the demand unlimited; no ATA: no plan.
    MooringSystem unlimited = system;
    unlimited.thrusters.reset();
    const PositioningSystem u = make_positioning_system(unlimited, nullptr, {});
    ASSERT_TRUE(u.allocation.has_value());
    EXPECT_EQ(u.allocation->status, AllocationStatus::unlimited);
    PositioningSystem u_fresh = u;
    u_fresh.allocation.reset();
    Vec6 pose = u.initial_pose;
    pose[0] += 10.0;
    const StaticForces a = static_forces(u, calm, pose, velocity);
    const StaticForces b = static_forces(u_fresh, calm, pose, velocity);
    EXPECT_EQ(a.thrust.ata.allocation.message, b.thrust.ata.allocation.message);
    EXPECT_EQ(a.thrust.force, b.thrust.force);
    EXPECT_EQ(a.thrust.d_pose, b.thrust.d_pose);
    MooringSystem without_ata = system;
    without_ata.assistance.reset();
    EXPECT_FALSE(make_positioning_system(without_ata, nullptr, {}).allocation);
}

TEST(StaticEquilibrium, ExampleSemiInItsStormConverges) {
    const auto system = io::read_mooring_file(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                              "examples" / "semi-400m" / "mooring.mim");
    for (const bool six_dof : {false, true}) {
        vessel::Vessel v;
        v.hydrostatic = semi_hydrostatics();
        const auto s = make_positioning_system(system, &v, fixed_load(3.0e6, M_PI, six_dof));
        const auto e = find_equilibrium(s, calm);
        ASSERT_TRUE(e.ok()) << e.solution.message;
        EXPECT_LT(e.solution.iterations, 15);
        // Moved south, against the 3 MN towards south.
        EXPECT_LT(e.offset[0], -1.0);
    }
}

} // namespace
} // namespace hawser::mooring

namespace hawser::mooring {
namespace {

TEST(PositioningYawRestoring, IsTheLinesYawCurveWithoutThrustersAndRestores) {
    const PositioningSystem s = make_positioning_system(test::spread(8), nullptr, {});
    const std::vector<double> rotations{units::from_degrees(-3.0), 0.0, units::from_degrees(3.0)};
    const auto points = positioning_yaw_restoring(s, rotations);
    const auto lines = yaw_restoring_curve(s.lines, s.initial_pose, rotations, s.positioning);
    ASSERT_EQ(points.size(), 3u);
    for (std::size_t k = 0; k < points.size(); ++k) {
        ASSERT_TRUE(points[k].ok) << points[k].message;
        EXPECT_EQ(points[k].offset, rotations[k]);
        EXPECT_DOUBLE_EQ(points[k].pose[5], s.initial_pose[5] + rotations[k]);
        // No thrusters: the lines' moment, the same solves (a yaw moment is the same in vessel
        // and global axes).
        EXPECT_DOUBLE_EQ(points[k].force[5], lines.points[k].yaw_moment);
    }
    // A symmetric spread: no moment unturned (to the lines' closure), a restoring one either
    // way, antisymmetric to 1e-6.
    EXPECT_LT(std::abs(points[1].force[5]), 1.0);
    EXPECT_LT(points[2].force[5], 0.0);
    EXPECT_TRUE(is_close(points[0].force[5], -points[2].force[5], 1e-6, 0.0));
}

} // namespace
} // namespace hawser::mooring

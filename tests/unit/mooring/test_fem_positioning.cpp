// Finite-element lines (LINPTY 3) in the positioning system: without current the same force,
// stiffness and equilibrium as the catenary; in a current, the line's out-of-plane force at the
// fairlead, its stiffness against differences of the force, the warm start, and the current
// of the sea state.

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/loads/fixed_force.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

#include "support/close.hpp"
#include "support/pose_differences.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;

/// The frictionless 2000 m chains of the spread, as finite-element lines of `element` [m] bars.
MooringSystem fem_spread(int lines, double element, bool current_on_line) {
    MooringSystem system = test::spread(lines);
    for (auto& c : system.characteristics) {
        c.source = line::CharacteristicSource::finite_element;
        c.current_on_line = current_on_line;
        for (auto& s : c.segments) {
            s.elements = static_cast<int>(std::ceil(s.length / element));
            s.drag_normal = 2.4;
            s.drag_longitudinal = 0.4;
        }
    }
    return system;
}

loads::EnvironmentForceOptions fixed_load(double magnitude, double direction) {
    loads::EnvironmentForceOptions o;
    o.fixed = loads::FixedForce{};
    o.fixed->force = Vec3(magnitude * std::cos(direction), magnitude * std::sin(direction), 0.0);
    return o;
}

/// A current profile: `speed` [m/s] going `direction` [rad] from the surface to 500 m.
env::Current profile(double speed, double direction) {
    env::Current c;
    c.profile = {{0.0, speed, direction}, {500.0, speed, direction}};
    return c;
}

TEST(FemPositioning, WithoutCurrentTheEquilibriumIsTheCatenarys) {
    // 1 MN at 30 degrees on four chains, by the catenary and by 2 m bars.
    const auto load = fixed_load(1.0e6, std::numbers::pi / 6);
    const PositioningSystem cat = make_positioning_system(test::spread(4), nullptr, load);
    const PositioningSystem fem = make_positioning_system(fem_spread(4, 2.0, true), nullptr, load);
    ASSERT_TRUE(fem.lines.front().finite_element);
    const SeaStateLoads calm;
    const Equilibrium a = find_equilibrium(cat, calm);
    const Equilibrium b = find_equilibrium(fem, calm);
    ASSERT_TRUE(a.ok()) << a.solution.message;
    ASSERT_TRUE(b.ok()) << b.solution.message << b.forces.message;
    // The bars lump the chain's weight at their nodes: the touchdown moves by at most half a
    // bar (1 m of chain, 1.4 kN of the ~1 MN tension, 0.1 %), and the vessel, with a system
    // stiffness of some 1e5 N/m, by 0.1 m at most.
    EXPECT_LT((a.solution.pose.head<2>() - b.solution.pose.head<2>()).norm(), 0.1);
    EXPECT_NEAR(a.solution.pose[5], b.solution.pose[5], 1e-4); // 4 mm at the 40 m fairleads
    for (std::size_t k = 0; k < a.forces.mooring.lines.size(); ++k) {
        const auto& l = a.forces.mooring.lines[k];
        const auto& m = b.forces.mooring.lines[k];
        EXPECT_EQ(m.solution.method, line::LineMethod::finite_element);
        EXPECT_TRUE(is_close(m.solution.fairlead_tension, l.solution.fairlead_tension, 1e-3, 0.0))
            << k;
        EXPECT_LT((m.force_global - l.force_global).norm(), 1e-3 * l.solution.fairlead_tension)
            << k;
        ASSERT_TRUE(m.fem != nullptr);
    }
    // The placement (INILIN 2) and the stiffness there agree as well: 1 % of the diagonal
    // scale (the chain lifts off the seabed in steps of a bar: 0.6 % with 2 m bars).
    const Mat6 Ka = positioning_stiffness(cat, cat.initial_pose);
    const Mat6 Kb = positioning_stiffness(fem, fem.initial_pose);
    test::expect_matrix_close(Kb, Ka, 1e-2, "FEM against CAT");
}

TEST(FemPositioning, ACrossCurrentPushesTheLinesAndTheirStiffnessIsTheirForcesDifference) {
    const PositioningSystem s = make_positioning_system(
        fem_spread(4, 10.0, true), nullptr, loads::EnvironmentForceOptions{});
    PositioningOptions options = s.positioning;
    options.line_current = make_line_current(profile(1.0, std::numbers::pi / 2)); // going east
    Vec6 pose = s.initial_pose;
    pose[0] += 8.0;
    pose[1] -= 5.0;
    const MooringForce still = mooring_force(s.lines, pose, s.positioning);
    const MooringForce f = mooring_force(s.lines, pose, options);
    ASSERT_TRUE(still.ok() && f.ok()) << f.message;
    // The current pushes the lines east: their pull on the vessel gains an eastward part, and
    // each line a force across its plane.
    EXPECT_GT(f.force_global[1] - still.force_global[1], 1.0e4);
    for (const auto& l : f.lines)
        EXPECT_GT(std::abs(l.solution.fairlead_transverse), 1.0e3) << l.number;
    // The stiffness from the converged tangents against central differences of the force
    // (1 cm, 1e-4 rad): 1 % of the diagonal scale, for the nodes entering or leaving the
    // seabed within a step (their contact springs, which the tangent does not see).
    const auto force = [&](const Vec6& p) {
        return Vec6(mooring_force(s.lines, p, options).force);
    };
    const Mat6 differences =
        -test::central_differences(force, pose, test::Perturbation::body, false);
    test::expect_matrix_close(f.stiffness, differences, 1e-2, "tangent against differences");
}

TEST(FemPositioning, AWarmStartGivesTheSameForce) {
    const PositioningSystem s = make_positioning_system(
        fem_spread(4, 10.0, true), nullptr, loads::EnvironmentForceOptions{});
    PositioningOptions options = s.positioning;
    options.line_current = make_line_current(profile(0.7, 1.0));
    FemStarts starts;
    Vec6 pose = s.initial_pose;
    (void)mooring_force(s.lines, pose, options, &starts);
    ASSERT_EQ(starts.lines.size(), s.lines.size());
    pose[0] += 3.0;
    const MooringForce warm = mooring_force(s.lines, pose, options, &starts);
    const MooringForce cold = mooring_force(s.lines, pose, options);
    ASSERT_TRUE(warm.ok() && cold.ok());
    // Both balance every node to 1e-9 of the tension.
    EXPECT_LT((warm.force - cold.force).norm(),
              1e-6 * cold.lines.front().solution.fairlead_tension);
    EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(FemPositioning, TheSeaStatesCurrentActsInTheEquilibriumAndICurliZeroIgnoresIt) {
    const auto load = fixed_load(0.0, 0.0);
    env::SeaState sea;
    // Going east in the upper 200 m only: a current across the chain lying on the frictionless
    // seabed would have nothing but the chain's curvature to hold it.
    sea.current.profile = {{0.0, 1.0, std::numbers::pi / 2}, {200.0, 1.0, std::numbers::pi / 2}};
    for (const bool on : {true, false}) {
        const PositioningSystem s = make_positioning_system(fem_spread(4, 10.0, on), nullptr, load);
        const Equilibrium still = find_equilibrium(s, SeaStateLoads(s, env::SeaState{}));
        const Equilibrium e = find_equilibrium(s, SeaStateLoads(s, sea));
        ASSERT_TRUE(still.ok() && e.ok()) << e.solution.message;
        const double east = e.solution.pose[1] - still.solution.pose[1];
        if (on) {
            EXPECT_GT(east, 0.5) << "the current drives the vessel east through its lines";
        } else {
            EXPECT_NEAR(east, 0.0, 1e-6);
        }
    }
}

TEST(FemPositioning, ACatenaryLineWithICurliOneCarriesTheTopForceOfTheCurrent) {
    MooringSystem system = test::spread(4);
    constexpr double cdn = 2.4;
    for (auto& c : system.characteristics) {
        c.current_on_line = true;
        for (auto& seg : c.segments) {
            seg.drag_normal = cdn;
            seg.drag_longitudinal = 0.0;
        }
    }
    const PositioningSystem s =
        make_positioning_system(system, nullptr, loads::EnvironmentForceOptions{});
    // 1 m/s over the whole depth, going across the vertical planes of lines 1 and 3 (the
    // heading + 90 deg) and along those of lines 2 and 4.
    const double going = s.initial_pose[5] + std::numbers::pi / 2;
    const Vec3 along(std::cos(going), std::sin(going), 0.0);
    PositioningOptions options = s.positioning;
    options.line_current = make_line_current(profile(1.0, going));
    const MooringForce plain = mooring_force(s.lines, s.initial_pose, s.positioning);
    const MooringForce f = mooring_force(s.lines, s.initial_pose, options);
    ASSERT_TRUE(f.ok());
    const double q = 0.5 * options.fem.water_density * 0.084 * cdn; // U = 1 m/s [N/m]
    for (std::size_t k = 0; k < f.lines.size(); ++k) {
        const auto& l = f.lines[k];
        // The catenary's own force is unchanged; the current's top force is added to it.
        EXPECT_TRUE(is_close(
            l.solution.fairlead_tension, plain.lines[k].solution.fairlead_tension, 1e-12, 0.0));
        EXPECT_LT((l.force_global - plain.lines[k].force_global - l.current_force).norm(), 1e-6);
        // The drag goes with the current, on every line (on 2 and 4 through the normal part of
        // the current on their inclined elements): some hundreds of newtons at least.
        EXPECT_GT(l.current_force.dot(along), 1.0e2) << k;
        if (k % 2 != 0) continue;
        // Lines 1 and 3 by hand: the current is normal to every element, q l on each; the
        // suspended elements' share (x_mid - x_td) / (X - x_td) at the fairlead, the grounded
        // ones none (manual's approximation, D-165).
        const LineState& state = s.lines[k];
        const line::LineEnds ends{
            l.solution.horizontal_distance, state.fairlead.z(), *state.anchor_depth};
        const auto points = line::line_profile(state.model, ends, l.solution);
        ASSERT_GE(points.size(), 2u);
        const double X = points.back().x;
        const double x_td = X - l.solution.suspended_horizontal;
        ASSERT_GT(x_td, 0.0) << "the chain rests on the seabed";
        double hand = 0.0;
        double suspended = 0.0;
        for (std::size_t p = 0; p + 1 < points.size(); ++p) {
            const double x_mid = 0.5 * (points[p].x + points[p + 1].x);
            if (x_mid <= x_td) continue;
            const double ds =
                std::hypot(points[p + 1].x - points[p].x, points[p + 1].depth - points[p].depth);
            hand += (x_mid - x_td) / (X - x_td) * q * ds;
            suspended += ds;
        }
        // Of the suspended chain's whole drag q S, the fairlead carries about half (the shares
        // average a half along it) and less than all.
        EXPECT_GT(hand, 0.4 * q * suspended);
        EXPECT_LT(hand, q * suspended);
        // The force is the hand sum along the current (the sum's rounding: 1e-12).
        EXPECT_TRUE(is_close(l.current_force.dot(along), hand, 1e-12, 0.0))
            << k << " " << l.current_force.transpose() << " " << hand;
        EXPECT_NEAR((l.current_force - hand * along).norm(), 0.0, 1e-9 * hand);
    }
    EXPECT_GT((f.force_global - plain.force_global).head<2>().dot(along.head<2>()), 1.0e3);
}

} // namespace
} // namespace hawser::mooring

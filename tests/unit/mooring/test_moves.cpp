// Moving the moored vessel: a locked move gives the tensions of the new geometry, a winch move
// keeps the tensions the fairleads' projections can keep and records the winch runs, a reset
// re-places the lines by INILIN, a broken line carries no force in the equilibrium, and the
// mooring system written for a moved state reproduces it.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/transient.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;
using test::throws_input_error;

constexpr int spread_lines = 8;
constexpr double sector = 2.0 * std::numbers::pi / spread_lines; // between lines [rad]

/// The 8-line spread with every winch operable; `stiff` makes the chain practically
/// inextensible, the case where hauling in a metre is exactly moving the anchor a metre away
/// (manual 2.6.1.5: homogeneous line, frictionless flat seabed, grounded at the anchor).
MooringSystem winch_spread(bool stiff) {
    MooringSystem system = test::spread(spread_lines);
    if (stiff) system.characteristics[0].segments[0].modulus *= 1e6;
    for (auto& l : system.lines)
        l.winch_operable = true;
    return system;
}

/// dT/dx of a line: the fairlead tension's change per metre of horizontal distance.
double tension_slope(const line::LineSolution& s) {
    return (s.fairlead_horizontal * s.stiffness(0, 0) + s.fairlead_vertical * s.stiffness(1, 0)) /
           s.fairlead_tension;
}

TEST(WinchMove, AlongALineKeepsItsTensionAndRunsTheProjections) {
    const MooringSystem system = winch_spread(true);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    const double heading = from[5];
    const double d = 5.0; // [m], towards the anchor of line 1 (along the bow)
    const Vec3 by(d * std::cos(heading), d * std::sin(heading), 0.0);
    const auto r = move_by_winches(lines, from, by);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.moves.size(), 8u);
    for (int k = 0; k < spread_lines; ++k) {
        const auto& m = r.moves[static_cast<std::size_t>(k)];
        // Hand: every fairlead moves by d along the bow; line k points at k * 45 deg from the
        // bow, so it hauls in d cos(k 45 deg) (line 1 hauls in 5 m, line 5 pays out 5 m, lines
        // 3 and 7 stay). Pure geometry: to rounding.
        const double projection = d * std::cos(sector * k);
        EXPECT_NEAR(m.projection, projection, 1e-9) << "line " << m.number;
        EXPECT_NEAR(m.winch_change, projection, 1e-9) << "line " << m.number;
        EXPECT_NEAR(m.winch_run, projection, 1e-9) << "line " << m.number;
        EXPECT_NEAR(r.lines[static_cast<std::size_t>(k)].winch_run, projection, 1e-9);
        // The anchors stay.
        EXPECT_EQ(m.anchor_after, m.anchor_before);
    }
    // Lines 1 and 5 move along themselves: the suspended part is exactly as before. The lines
    // close to 1e-10 of their length (0.2 um), which at dT/dx ~ 1e5 N/m is far below 1e-7 T.
    for (const std::size_t i : {std::size_t{0}, std::size_t{4}})
        EXPECT_TRUE(is_close(r.moves[i].tension_after, r.moves[i].tension_before, 1e-7, 0.0))
            << "line " << r.moves[i].number;
    // The others also move across: their distance grows by sqrt((L - s)^2 + t^2) - (L - s) ~
    // t^2 / 2L (t = d sin(k 45 deg)), which bounds their tension change (10 % margin for the
    // curvature of the characteristic over a few millimetres).
    for (int k = 0; k < spread_lines; ++k) {
        const auto& m = r.moves[static_cast<std::size_t>(k)];
        const double t = d * std::sin(sector * k);
        const double bound =
            1.1 * tension_slope(r.force_before.lines[static_cast<std::size_t>(k)].solution) * t *
                t / (2.0 * m.distance_before) +
            1e-7 * m.tension_before;
        EXPECT_LE(std::abs(m.tension_after - m.tension_before), bound) << "line " << m.number;
    }
    // With the winches locked line 1 slackens by ~ dT/dx * 5 m: orders of magnitude more.
    Vec6 to = from;
    to.head<2>() += by.head<2>();
    const auto locked = move_with_winches_locked(lines, from, to);
    ASSERT_TRUE(locked.ok()) << locked.message;
    EXPECT_GT(std::abs(locked.moves[0].tension_after - locked.moves[0].tension_before),
              1e3 * std::abs(r.moves[0].tension_after - r.moves[0].tension_before) + 1.0);
    EXPECT_EQ(locked.moves[0].winch_change, 0.0);
}

TEST(WinchMove, ElasticChainKeepsItsTensionToTheStretchOfThePaidOutLength) {
    // An elastic chain: hauling in s metres of unstretched line shortens the grounded part by
    // s (1 + H/EA), so the line tightens by s H/EA beyond the equivalence (2.6.1.5).
    const MooringSystem system = winch_spread(false);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    const double d = 5.0;
    const Vec3 by(d * std::cos(from[5]), d * std::sin(from[5]), 0.0);
    const auto r = move_by_winches(lines, from, by);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto& before = r.force_before.lines[0].solution;
    const double EA = system.characteristics[0].segments[0].modulus * 2.0 * std::numbers::pi *
                      0.084 * 0.084 / 4.0; // chain: two bars of the nominal diameter
    const double tightening = d * before.fairlead_horizontal / EA;
    // The tension rise of that tightening, within 20 % (dT/dx is taken at the start).
    EXPECT_TRUE(is_close(r.moves[0].tension_after - r.moves[0].tension_before,
                         tension_slope(before) * tightening,
                         0.2,
                         0.0));
}

TEST(WinchMove, TurningRunsTheChordOfEveryFairlead) {
    const MooringSystem system = winch_spread(true);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    const double dpsi = units::from_degrees(2.0);
    const auto r = move_by_winches(lines, from, Vec3(0.0, 0.0, dpsi));
    ASSERT_TRUE(r.ok()) << r.message;
    // Hand: a fairlead on the 40 m circle turns on a chord whose component along its radial
    // line is 40 (cos 2 deg - 1), away from the anchor: each winch pays out 40 (1 - cos 2 deg)
    // = 24.4 mm.
    const double hauled = -test::SpreadLayout{}.fairlead_radius * (1.0 - std::cos(dpsi));
    for (const auto& m : r.moves)
        EXPECT_NEAR(m.winch_change, hauled, 1e-9) << "line " << m.number;
    EXPECT_DOUBLE_EQ(r.pose_after[5], from[5] + dpsi);
}

TEST(WinchMove, ALineWithoutWinchKeepsItsLength) {
    MooringSystem system = winch_spread(true);
    system.lines[0].winch_operable = false;
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    const auto r =
        move_by_winches(lines, from, Vec3(5.0 * std::cos(from[5]), 5.0 * std::sin(from[5]), 0.0));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.moves[0].winch_change, 0.0);
    EXPECT_EQ(r.lines[0].winch_run, 0.0);
    EXPECT_NEAR(r.moves[0].projection, 5.0, 1e-9);
    // It slackens as with the winch locked.
    EXPECT_LT(r.moves[0].tension_after, r.moves[0].tension_before);
}

TEST(WinchMove, HaulingInMoreThanTheTopSegmentIsRefusedNamingTheLine) {
    const MooringSystem system = winch_spread(false);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    // 2500 m towards line 1's anchor: line 1 would haul in 2500 m of its 2000 m chain.
    const auto r = move_by_winches(
        lines, from, Vec3(2500.0 * std::cos(from[5]), 2500.0 * std::sin(from[5]), 0.0));
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("line 1:"), std::string::npos) << r.message;
}

TEST(WinchMove, IsRefusedInSixDegreesOfFreedom) {
    const MooringSystem system = winch_spread(false);
    const auto lines = initialise_lines(system);
    PositioningOptions six;
    six.dof = DofModel::full();
    const auto r = move_by_winches(lines, initial_pose(system), Vec3(1.0, 0.0, 0.0), six);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
}

TEST(LockedMove, TensionsAreThoseOfTheMooringForceAtTheNewPose) {
    const MooringSystem system = winch_spread(false);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    for (const bool six_dof : {false, true}) {
        PositioningOptions o;
        o.dof = DofModel::with_six_dof(six_dof);
        Vec6 to = from;
        to << from[0] + 12.0, from[1] - 7.0, 1.5, 0.01, -0.02, from[5] + units::from_degrees(3.0);
        const auto r = move_with_winches_locked(lines, from, to, o);
        ASSERT_TRUE(r.ok()) << r.message;
        const auto expected = mooring_force(lines, to, o);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            // The same computation: equal to the last bit.
            EXPECT_EQ(r.moves[i].tension_after, expected.lines[i].solution.fairlead_tension);
            EXPECT_EQ(r.moves[i].tension_before,
                      mooring_force(lines, from, o).lines[i].solution.fairlead_tension);
            EXPECT_EQ(r.lines[i].anchor, lines[i].anchor);
            EXPECT_EQ(r.lines[i].winch_run, 0.0);
        }
        // The moved lines describe the same system: their force at the new pose is the same,
        // to the lines' closure (2e-7 m at ~1e5 N/m: 0.02 N; moments 40 m lever arms).
        const auto again = mooring_force(r.lines, to, o);
        for (Eigen::Index c = 0; c < 6; ++c)
            EXPECT_TRUE(is_close(again.force[c], expected.force[c], 1e-9, c < 3 ? 0.1 : 10.0)) << c;
    }
}

TEST(LockedMove, ALineThatCannotBeSolvedIsReportedNotThrown) {
    const MooringSystem system = winch_spread(false);
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    // 6-DOF, the vessel pushed 450 m down: the fairleads (20 m below the origin) end up 50 m
    // below the seabed at 420 m, where no line can be solved.
    PositioningOptions six;
    six.dof = DofModel::full();
    Vec6 to = from;
    to(2) += 450.0;
    MoveResult r;
    ASSERT_NO_THROW(r = move_with_winches_locked(lines, from, to, six));
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.message.find("line 1 has no solution after the move"), std::string::npos)
        << r.message;
    for (const auto& m : r.moves)
        if (!m.ok()) {
            EXPECT_FALSE(m.message.empty()) << m.number;
        }
}

/// The spread with INILIN 1, 2, 3 in turn; INILIN 1 lines get the tension and INILIN 3 lines
/// the anchor of the INILIN 2 placement, so all three describe the same lines.
MooringSystem mixed_spread() {
    MooringSystem system = winch_spread(false);
    const auto placed = initialise_lines(system);
    for (std::size_t i = 0; i < system.lines.size(); ++i) {
        auto& l = system.lines[i];
        switch (i % 3) {
        case 0:
            l.initialisation = LineInitialisation::fairlead_tension;
            l.tension = placed[i].solution.fairlead_tension;
            break;
        case 1:
            l.initialisation = LineInitialisation::horizontal_distance;
            break;
        default:
            l.initialisation = LineInitialisation::anchor_position;
            l.anchor = placed[i].anchor;
        }
    }
    return system;
}

TEST(ResetPosition, ReplacesTheLinesAsInitialisationAtTheNewPositionDoes) {
    const MooringSystem system = mixed_spread();
    const auto lines = initialise_lines(system);
    const Vec6 from = initial_pose(system);
    Vec6 to = from;
    to << from[0] + 30.0, from[1] - 20.0, 0.0, 0.0, 0.0, from[5] + units::from_degrees(5.0);
    const auto r = reset_vessel_position(lines, from, to);
    ASSERT_TRUE(r.ok()) << r.message;

    MooringSystem moved = system;
    moved.vessel->x1 = to[0];
    moved.vessel->x2 = to[1];
    moved.vessel->heading = to[5];
    const auto expected = initialise_lines(moved);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto& m = r.moves[i];
        // Both place the line by the same solves; the INILIN 1 distance comes from a tension
        // solve closed to 1e-10 of the length: anchors to 1e-6 m, tensions to 1e-8.
        EXPECT_NEAR((r.lines[i].anchor - expected[i].anchor).norm(), 0.0, 1e-6) << m.number;
        EXPECT_TRUE(is_close(m.tension_after, expected[i].solution.fairlead_tension, 1e-8, 0.0))
            << m.number;
        switch (lines[i].initialisation) {
        case LineInitialisation::fairlead_tension:
            EXPECT_TRUE(is_close(m.tension_after, m.tension_before, 1e-8, 0.0)) << m.number;
            EXPECT_GT((m.anchor_after - m.anchor_before).norm(), 10.0) << m.number;
            break;
        case LineInitialisation::horizontal_distance:
            EXPECT_NEAR(m.distance_after, m.distance_before, 1e-6) << m.number;
            EXPECT_GT((m.anchor_after - m.anchor_before).norm(), 10.0) << m.number;
            break;
        case LineInitialisation::anchor_position:
            EXPECT_EQ(m.anchor_after, m.anchor_before) << m.number;
            EXPECT_GT(std::abs(m.tension_after - m.tension_before), 1e3) << m.number;
            break;
        }
    }
}

TEST(BrokenLine, CarriesNoForceInTheEquilibriumAndCanBeRestored) {
    const MooringSystem system = winch_spread(false);
    PositioningSystem s = make_positioning_system(system, nullptr, {});
    const std::vector<int> first{1};
    set_lines_intact(s.lines, first, false);
    const auto f = mooring_force(s.lines, s.initial_pose);
    EXPECT_FALSE(f.lines[0].intact);
    EXPECT_EQ(f.lines[0].force_global, Vec3::Zero());
    const auto e = find_equilibrium(s, SeaStateLoads{});
    ASSERT_TRUE(e.ok()) << e.solution.message;
    EXPECT_FALSE(e.forces.mooring.lines[0].intact);
    EXPECT_EQ(e.forces.mooring.lines[0].force_global, Vec3::Zero());
    // The vessel drifts away from the broken line's anchor (towards the stern) ...
    const Vec2 bow(std::cos(s.initial_pose[5]), std::sin(s.initial_pose[5]));
    EXPECT_LT(e.offset.dot(bow), -1.0);
    // ... and the seven lines balance there (the solver stops below a newton).
    EXPECT_LT(e.forces.mooring.force.head<2>().norm(), 1.0);
    set_lines_intact(s.lines, first, true);
    const auto back = find_equilibrium(s, SeaStateLoads{});
    ASSERT_TRUE(back.ok());
    EXPECT_LT(back.offset_distance, 1e-6); // symmetric again: stays where it is
    const std::vector<int> none{99};
    EXPECT_TRUE(throws_input_error(
        [&] { set_lines_intact(s.lines, none, false); }, "broken lines", "line 99"));
}

TEST(MooringSystemAt, ReproducesAMovedStateOnInitialisation) {
    const MooringSystem system = mixed_spread();
    auto lines = initialise_lines(system);
    const std::vector<int> third{3};
    set_lines_intact(lines, third, false);
    const Vec6 from = initial_pose(system);
    const auto r = move_by_winches(lines, from, Vec3(4.0, -3.0, units::from_degrees(1.0)));
    ASSERT_TRUE(r.ok()) << r.message;
    const MooringSystem written = mooring_system_at(system, r.lines, r.pose_after);
    const auto again = initialise_lines(written);
    ASSERT_EQ(again.size(), r.lines.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
        // Same lengths, same anchors to the tension solve's closure (1e-6 m), same tensions.
        EXPECT_EQ(again[i].intact, r.lines[i].intact);
        EXPECT_EQ(again[i].winch_run, r.lines[i].winch_run);
        EXPECT_NEAR((again[i].anchor - r.lines[i].anchor).norm(), 0.0, 1e-6) << again[i].number;
        EXPECT_TRUE(is_close(
            again[i].solution.fairlead_tension, r.lines[i].solution.fairlead_tension, 1e-8, 0.0))
            << again[i].number;
    }
}

TEST(PointMotion, ExtremesOfAHandMadeTrack) {
    const std::vector<double> t{0.0, 1.0, 2.0, 3.0};
    const std::vector<Vec3> track{
        {0.0, 0.0, 0.0}, {3.0, 4.0, 0.0}, {-6.0, 0.0, 0.0}, {0.0, 0.0, 5.0}};
    const Vec3 fixed(10.0, 0.0, 0.0);
    const auto north = summarise_point_motion(t, track, 0.0, fixed);
    // Offsets along north 0, 3, -6, 0; distances from (10, 0, 0): 10, sqrt(65), 16, sqrt(125);
    // horizontal offsets 0, 5, 6, 0. Exact arithmetic up to one rounding.
    EXPECT_DOUBLE_EQ(north.max_offset_along.value, 3.0);
    EXPECT_EQ(north.max_offset_along.time, 1.0);
    EXPECT_DOUBLE_EQ(north.max_distance.value, 16.0);
    EXPECT_EQ(north.max_distance.time, 2.0);
    EXPECT_DOUBLE_EQ(north.min_distance.value, std::sqrt(65.0));
    EXPECT_EQ(north.min_distance.time, 1.0);
    EXPECT_DOUBLE_EQ(north.max_offset.value, 6.0);
    EXPECT_EQ(north.max_offset.time, 2.0);
    const auto east = summarise_point_motion(t, track, units::from_degrees(90.0), fixed);
    EXPECT_NEAR(east.max_offset_along.value, 4.0, 1e-12); // cos 90 deg rounds to 6e-17
    EXPECT_EQ(east.max_offset_along.time, 1.0);
    // Without a fixed point: distances from the start.
    const auto start = summarise_point_motion(t, track, 0.0, std::nullopt);
    EXPECT_DOUBLE_EQ(start.min_distance.value, 0.0);
    EXPECT_DOUBLE_EQ(start.max_distance.value, 6.0);
    const std::vector<double> short_time{0.0};
    EXPECT_TRUE(
        throws_input_error([&] { (void)summarise_point_motion(short_time, track, 0.0, fixed); },
                           "summarise_point_motion(time)",
                           "1 times, 4 positions"));
    EXPECT_TRUE(throws_input_error([&] { (void)summarise_point_motion({}, {}, 0.0, fixed); },
                                   "summarise_point_motion(track)"));
}

} // namespace
} // namespace hawser::mooring

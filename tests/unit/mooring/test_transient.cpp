// Transient motion: a displaced spread oscillates with its natural period, an undisturbed one
// stays, a broken line sends the vessel away from it, and both integrators agree.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/mooring/transient.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;
using test::throws_input_error;

Mat6 semi_mass() {
    Mat6 m = Mat6::Zero();
    m.diagonal() << 6.5e7, 6.5e7, 8.0e7, 8.0e10, 8.0e10, 1.2e11;
    return m;
}

PositioningSystem spread_system(int lines) {
    return make_positioning_system(test::spread(lines), nullptr, {});
}

TEST(Transient, UndisturbedSpreadStaysAtRest) {
    const auto s = spread_system(8);
    const auto r = simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, {});
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.time.size(), 101u); // 200 s in 2 s steps and the start
    // The balance is exact to the lines' closure (0.2 N per line): over 200 s that moves a
    // 6.5e7 kg vessel by less than 0.5 * 1.6 N / 6.5e7 kg * 200^2 s^2 = 0.5 mm.
    EXPECT_LT(r.max_offset.value, 1e-3);
}

TEST(Transient, DisplacedSpreadOscillatesWithItsNaturalPeriod) {
    const auto s = spread_system(8);
    const double k11 = mooring_force(s.lines, s.initial_pose).stiffness(0, 0);
    const double m11 = semi_mass()(0, 0);
    const double period = 2.0 * M_PI * std::sqrt(m11 / k11);
    Vec6 start = s.initial_pose;
    const double heading = start[5];
    start.head<2>() += 0.5 * Vec2(std::cos(heading), std::sin(heading)); // 0.5 m along surge
    TransientOptions o;
    o.integration.time_step = period / 100.0;
    o.integration.duration = 1.25 * period;
    o.integration.integrator = Integrator::runge_kutta_4;
    const auto r = simulate_transient(s, SeaStateLoads{}, semi_mass(), start, o);
    ASSERT_TRUE(r.ok()) << r.message;
    // The first return through the start: the surge displacement crosses zero at T/4 and 3T/4.
    const Vec2 bow(std::cos(heading), std::sin(heading));
    std::vector<double> crossings;
    for (std::size_t k = 1; k < r.time.size(); ++k) {
        const double a = (r.pose[k - 1].head<2>() - s.initial_pose.head<2>()).dot(bow);
        const double b = (r.pose[k].head<2>() - s.initial_pose.head<2>()).dot(bow);
        if ((a > 0.0) != (b > 0.0))
            crossings.push_back(r.time[k - 1] + (r.time[k] - r.time[k - 1]) * a / (a - b));
    }
    ASSERT_GE(crossings.size(), 2u);
    // Linear interpolation between steps of T/100 and the catenary's slight non-linearity over
    // +-0.5 m: the half period to 0.5 %.
    EXPECT_TRUE(is_close(crossings[1] - crossings[0], period / 2.0, 5e-3, 0.0))
        << crossings[1] - crossings[0] << " vs " << period / 2.0;
}

TEST(Transient, BrokenLineSendsTheVesselAwayFromIt) {
    const auto s = spread_system(8);
    TransientOptions o;
    o.broken_lines = {1}; // the line towards the bow
    const auto r = simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o);
    ASSERT_TRUE(r.ok()) << r.message;
    const double heading = s.initial_pose[5];
    const Vec2 bow(std::cos(heading), std::sin(heading));
    const Vec2 moved = r.pose.back().head<2>() - s.initial_pose.head<2>();
    EXPECT_LT(moved.dot(bow), -0.5); // astern, away from the broken line
    // Moving astern stretches the broken line's neighbours (45 deg either side): they take the
    // load, one or the other by the rounding of the symmetric motion.
    EXPECT_TRUE(r.max_tension.line == 2 || r.max_tension.line == 8) << r.max_tension.line;
    for (const double t : r.tensions[0])
        EXPECT_EQ(t, 0.0); // the broken line carries nothing
    EXPECT_GT(r.max_offset.value, 0.5);
}

TEST(Transient, BothIntegratorsFollowTheSameTrajectory) {
    const auto s = spread_system(8);
    TransientOptions o;
    o.broken_lines = {2};
    o.integration.time_step = 0.5;
    o.integration.duration = 100.0;
    const auto euler = simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o);
    o.integration.integrator = Integrator::runge_kutta_4;
    const auto rk4 = simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o);
    ASSERT_TRUE(euler.ok() && rk4.ok());
    // Second-order error at 0.5 s steps on a ~100 s period: well under a centimetre after 100 s
    // on a drift of metres.
    const double drift = (rk4.pose.back() - s.initial_pose).head<2>().norm();
    EXPECT_GT(drift, 0.5);
    EXPECT_LT((euler.pose.back() - rk4.pose.back()).head<2>().norm(), 1e-2 * drift);
}

TEST(Transient, UnknownLineIsRefused) {
    const auto s = spread_system(4);
    TransientOptions o;
    o.broken_lines = {9};
    EXPECT_TRUE(throws_input_error(
        [&] { (void)simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o); },
        "broken lines",
        "line 9"));
}

TEST(Transient, RefusesAMassItCannotInvertAndAVesselWithoutOne) {
    const auto s = spread_system(4);
    EXPECT_TRUE(throws_input_error(
        [&] { (void)simulate_transient(s, SeaStateLoads{}, Mat6::Zero(), s.initial_pose); },
        "simulate_transient(mass)",
        "singular"));
    vessel::Vessel massless;
    massless.name = "barge";
    EXPECT_TRUE(
        throws_input_error([&] { (void)virtual_mass(massless); }, "Vessel::mass", "'barge'"));
    TransientOptions o;
    o.integration.time_step = -2.0;
    EXPECT_TRUE(throws_input_error(
        [&] { (void)simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o); },
        "TimeIntegrationOptions::time_step"));
}

} // namespace
} // namespace hawser::mooring

namespace hawser::mooring {
namespace {

TEST(Transient, ReportsThePointsExtremesTheLastPoseAndTheLines) {
    const auto s = spread_system(8);
    TransientOptions o;
    o.broken_lines = {1};
    o.point = Vec3(30.0, 10.0, 0.0);
    o.offset_direction = s.initial_pose[5] + std::numbers::pi; // astern, away from line 1
    o.fixed_point = Vec3(0.0, 0.0, 0.0);
    const auto r = simulate_transient(s, SeaStateLoads{}, semi_mass(), s.initial_pose, o);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto expected =
        summarise_point_motion(r.time, r.point, o.offset_direction, o.fixed_point);
    EXPECT_EQ(r.point_motion.max_offset_along.value, expected.max_offset_along.value);
    EXPECT_EQ(r.point_motion.max_distance.time, expected.max_distance.time);
    EXPECT_GT(r.point_motion.max_offset_along.value, 0.5); // it drifts astern
    EXPECT_EQ(r.final_pose, r.pose.back());
    ASSERT_EQ(r.lines.size(), 8u);
    EXPECT_FALSE(r.lines[0].intact);
    EXPECT_TRUE(r.lines[1].intact);
}

} // namespace
} // namespace hawser::mooring

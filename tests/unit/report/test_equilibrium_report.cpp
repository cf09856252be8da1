// The equilibrium and move reports on a solved spread mooring: the blocks in their order, the
// equilibrium of a moved system after the move's own tables, and the JSON in SI (directions as
// bearings in rad, no degree fields).

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/move_report.hpp"

#include "support/si_json.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::report {
namespace {

constexpr double full_circle = 2.0 * std::numbers::pi;

/// The symmetric spread pushed by 1 MN towards south-west (225 deg).
mooring::PositioningSystem pushed() {
    loads::EnvironmentForceOptions o;
    o.fixed = loads::FixedForce{};
    const double towards = units::from_degrees(225.0);
    o.fixed->force = Vec3(1.0e6 * std::cos(towards), 1.0e6 * std::sin(towards), 0.0);
    return mooring::make_positioning_system(test::spread(8), nullptr, o);
}

std::size_t position(const std::string& text, const std::string& part) {
    const auto at = text.find(part);
    EXPECT_NE(at, std::string::npos) << part;
    return at;
}

TEST(EquilibriumReport, BlocksInOrderAndJsonInSi) {
    const auto s = pushed();
    const auto e = mooring::find_equilibrium(s, mooring::SeaStateLoads{});
    ASSERT_TRUE(e.ok()) << e.solution.message;
    const auto point =
        mooring::reference_point_force(e.forces.mooring, Vec3(10.0, 0.0, 0.0), s.initial_pose);

    const std::string text = equilibrium_report(e, DofModel::planar(), point);
    EXPECT_LT(position(text, "* EQUILIBRIUM POSITION *"), position(text, "* REFERENCE POINT *"));
    EXPECT_LT(position(text, "* REFERENCE POINT *"),
              position(text, "* ENVIRONMENTAL FORCES AT EQUILIBRIUM *"));
    EXPECT_LT(position(text, "* ENVIRONMENTAL FORCES AT EQUILIBRIUM *"),
              position(text, "* LINE TENSIONS AT EQUILIBRIUM *"));
    EXPECT_LT(position(text, "* LINE TENSIONS AT EQUILIBRIUM *"),
              position(text, "* FORCE BALANCE *"));
    EXPECT_EQ(text.find("THRUSTER FORCES"), std::string::npos); // none in this system
    EXPECT_EQ(equilibrium_report(e, DofModel::planar(), std::nullopt).find("REFERENCE POINT"),
              std::string::npos);
    EXPECT_NE(text.find(fmt::format("{:8.2f} deg", units::to_degrees(e.offset_direction))),
              std::string::npos);

    const auto j = equilibrium_json(e, DofModel::planar(), point);
    EXPECT_TRUE(test::non_si_keys(j).empty()) << j.dump();
    // Pushed towards 225 deg: the offset goes that way, in rad.
    EXPECT_NEAR(j.at("offset_direction").get<double>(), units::from_degrees(225.0), 1e-3);
    EXPECT_EQ(j.at("offset_direction").get<double>(), e.offset_direction);
    for (const auto& line : j.at("lines")) {
        const double azimuth = line.at("azimuth").get<double>();
        EXPECT_GE(azimuth, 0.0);
        EXPECT_LT(azimuth, full_circle);
    }
    const auto& rp = j.at("reference_point");
    EXPECT_NEAR(rp.at("offset_direction").get<double>(),
                std::atan2(rp.at("offset")[1].get<double>(), rp.at("offset")[0].get<double>()) +
                    full_circle,
                1e-12); // south-west: atan2 is negative, the bearing is 2 pi more
    EXPECT_TRUE(
        equilibrium_json(e, DofModel::planar(), std::nullopt).at("reference_point").is_null());
    EXPECT_EQ(equilibrium_state_json(e, DofModel::planar()).count("reference_point"), 0u);
}

TEST(EquilibriumReport, NotFoundQuotesTheSolver) {
    mooring::Equilibrium e;
    e.solution.status = SolveStatus::max_iterations;
    e.solution.message = "no equilibrium after 50 iterations";
    EXPECT_EQ(equilibrium_not_found(e),
              "*** Equilibrium position not found ***\nno equilibrium after 50 iterations\n");
}

TEST(MoveReport, TheMovedSystemsEquilibriumFollowsTheMove) {
    const auto s = pushed();
    Vec6 to = s.initial_pose;
    to[0] += 5.0;
    const auto move = mooring::move_with_winches_locked(s.lines, s.initial_pose, to, s.positioning);
    ASSERT_TRUE(move.ok()) << move.message;
    mooring::PositioningSystem moved = s;
    moved.lines = move.lines;
    const auto e = mooring::find_equilibrium(moved, mooring::SeaStateLoads{}, move.pose_after);
    ASSERT_TRUE(e.ok()) << e.solution.message;

    const std::string alone = move_report(move, DofModel::planar(), std::nullopt);
    const std::string text = move_report(move, DofModel::planar(), e);
    EXPECT_EQ(text.substr(0, alone.size()), alone);
    EXPECT_LT(position(text, "* LINE TENSIONS AFTER MOVE *"),
              position(text, "* EQUILIBRIUM POSITION *"));
    EXPECT_NE(text.find("* FORCE BALANCE *"), std::string::npos);
    EXPECT_EQ(text.find("ENVIRONMENTAL FORCES"), std::string::npos);

    const auto j = move_json(move, DofModel::planar(), e);
    EXPECT_TRUE(test::non_si_keys(j).empty()) << j.dump();
    EXPECT_EQ(j.at("equilibrium"), equilibrium_state_json(e, DofModel::planar()));
    EXPECT_FALSE(move_json(move, DofModel::planar(), std::nullopt).contains("equilibrium"));
    for (const auto& line : j.at("lines")) {
        EXPECT_GE(line.at("azimuth_after").get<double>(), 0.0);
        EXPECT_LT(line.at("azimuth_after").get<double>(), full_circle);
    }
}

} // namespace
} // namespace hawser::report

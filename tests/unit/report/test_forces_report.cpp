// The static external forces table: rows, totals, the global direction of the resultant.

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/report/environment_report.hpp"
#include "hawser/report/forces_report.hpp"

#include "support/si_json.hpp"

namespace hawser::report {
namespace {

loads::EnvironmentForces sample() {
    loads::EnvironmentForces f;
    f.wind.present = true;
    f.wind.force << 100e3, 0.0, 0.0, 0.0, 0.0, 2000e3;
    f.current.present = true;
    f.current.force << 50e3, 20e3, 0.0, 0.0, 0.0, -500e3;
    f.wave_drift.present = false;
    f.fixed.present = true;
    f.fixed.force << 0.0, 30e3, 0.0, 0.0, 0.0, 0.0;
    f.warnings = {"no drift coefficients"};
    return f;
}

TEST(ExternalForces, TotalIsTheSumOfThePresentSources) {
    auto forces = sample();
    forces.wave_drift.force << 1e9, 1e9, 0, 0, 0, 1e9; // absent: must not count
    Vec6 thrusters;
    thrusters << -10e3, 0.0, 0.0, 0.0, 0.0, 100e3;
    const auto e = external_forces(forces, Vec6::Zero(), DofModel::planar(), thrusters);
    Vec6 expected;
    expected << 140e3, 50e3, 0.0, 0.0, 0.0, 1600e3;
    EXPECT_TRUE(e.total().isApprox(expected, 1e-15));
    ASSERT_EQ(e.rows.size(), 5u);
    EXPECT_EQ(e.rows.back().name, "Thrusters");
}

TEST(ExternalForces, DirectionIsGlobalFromNorthClockwise) {
    loads::EnvironmentForces f;
    f.wind.present = true;
    f.wind.force << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0; // along the bow
    Vec6 pose = Vec6::Zero();
    pose[5] = units::from_degrees(90.0); // bow to the east
    // atan2 of (1, 6e-17): the direction to within a few ulps of pi/2.
    EXPECT_NEAR(external_forces(f, pose, DofModel::planar()).direction(), M_PI / 2.0, 1e-14);
    f.wind.force << 0.0, -1.0, 0.0, 0.0, 0.0, 0.0; // to port = north at this heading
    const double d = external_forces(f, pose, DofModel::planar()).direction();
    EXPECT_TRUE(d < 1e-14 || d > 2.0 * M_PI - 1e-14) << d;
    f.wind.force << -1.0, 0.0, 0.0, 0.0, 0.0, 0.0; // astern = west
    EXPECT_NEAR(external_forces(f, pose, DofModel::planar()).direction(), 1.5 * M_PI, 1e-14);
}

TEST(ExternalForcesTable, PrintsKilonewtonsAndNamesAbsentSources) {
    const auto text =
        external_forces_table(external_forces(sample(), Vec6::Zero(), DofModel::planar()));
    EXPECT_NE(text.find("* STATIC EXTERNAL FORCES *"), std::string::npos);
    EXPECT_NE(text.find("Surge (kN)"), std::string::npos);
    EXPECT_EQ(text.find("Heave (kN)"), std::string::npos); // 3-DOF: surge, sway, yaw only
    EXPECT_NE(text.find(" Wind                        100.0          0.0       2000.0"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(" Waves (mean drift)           none"), std::string::npos) << text;
    // |(150, 50)| kN
    EXPECT_NE(text.find(fmt::format("{:8.2f} kN", std::hypot(150.0, 50.0))), std::string::npos)
        << text;
}

TEST(ExternalForcesJson, SiComponentsInTheOrderItNames) {
    const auto j = external_forces_json(external_forces(sample(), Vec6::Zero(), DofModel::full()));
    ASSERT_EQ(j.at("order").size(), 6u);
    EXPECT_EQ(j.at("order")[5], "yaw");
    EXPECT_DOUBLE_EQ(j.at("sources").at("wind")[5].get<double>(), 2000e3);
    EXPECT_TRUE(j.at("sources").at("wave_drift").is_null());
    EXPECT_DOUBLE_EQ(j.at("total")[0].get<double>(), 150e3);
    EXPECT_EQ(j.at("warnings").size(), 1u);
    EXPECT_TRUE(test::non_si_keys(j).empty()) << j.dump();
}

TEST(ExternalForcesJson, DirectionIsTheBearingInRad) {
    Vec6 pose = Vec6::Zero();
    pose[5] = units::from_degrees(30.0);
    const auto forces = external_forces(sample(), pose, DofModel::planar());
    const auto j = external_forces_json(forces);
    EXPECT_EQ(j.at("direction").get<double>(), forces.direction());
    EXPECT_FALSE(j.contains("direction_deg"));
}

TEST(ForcesReport, TheEnvironmentThenTheTable) {
    env::SeaState sea;
    sea.current.speed = 0.8;
    const auto forces = external_forces(sample(), Vec6::Zero(), DofModel::planar());
    EXPECT_EQ(forces_report(sea, forces),
              environment_block(sea) + '\n' + external_forces_table(forces));
}

} // namespace
} // namespace hawser::report

// The positioning-system tables: the stiffness matrix in the axes it is given in, the restoring
// force and yaw restoring curves in kN and degrees, their CSV in SI with one tension column per
// line, and their JSON in SI (offsets in m, directions and rotations in rad).

#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/report/positioning_report.hpp"

#include "support/si_json.hpp"

namespace hawser::report {
namespace {

/// Two points of a curve with lines 3 and 7: forces 100 kN, -20 kN, 3000 kNm, tensions in N.
std::vector<mooring::PositioningPoint> points(double first, double second) {
    mooring::PositioningPoint a;
    a.offset = first;
    a.force << 1.0e5, -2.0e4, 0.0, 0.0, 0.0, 3.0e6;
    a.tensions = {1.5e6, 2.25e6};
    mooring::PositioningPoint b = a;
    b.offset = second;
    b.force *= -1.0;
    b.tensions = {1.0e6, 0.0};
    b.ok = false;
    b.message = "line 7: no solution";
    return {a, b};
}

std::vector<mooring::LineState> lines() {
    std::vector<mooring::LineState> l(2);
    l[0].number = 3;
    l[1].number = 7;
    return l;
}

TEST(StiffnessReport, TitleNamesTheAxesAndTheMatrixIsSi) {
    Mat6 k = Mat6::Zero();
    k(0, 0) = 322790.0;
    k(0, 5) = -1.0183e6;
    k(5, 5) = 2.5e9;
    k(2, 2) = 7.0; // not shown in 3-DOF
    const std::string vessel =
        stiffness_report(k, DofModel::planar(), mooring::StiffnessAxes::vessel);
    EXPECT_EQ(vessel,
              " * POSITIONING SYSTEM STIFFNESS (vessel axes, about the vessel origin) *\n"
              " Units: N/m, N/rad, N m/m, N m/rad\n"
              "                surge          sway           yaw\n"
              "  surge    3.2279e+05             0   -1.0183e+06\n"
              "   sway             0             0             0\n"
              "    yaw             0             0       2.5e+09\n");
    EXPECT_NE(stiffness_report(k, DofModel::planar(), mooring::StiffnessAxes::global)
                  .find("STIFFNESS (global axes, about the vessel origin)"),
              std::string::npos);
    EXPECT_NE(stiffness_report(k, DofModel::full(), mooring::StiffnessAxes::vessel).find("  heave"),
              std::string::npos);

    const auto j = stiffness_json(k, DofModel::planar());
    EXPECT_EQ(j.at("order").dump(), R"(["surge","sway","yaw"])");
    EXPECT_EQ(j.at("stiffness")[0][2].get<double>(), -1.0183e6);
    EXPECT_EQ(j.at("stiffness")[2][2].get<double>(), 2.5e9);
    EXPECT_EQ(stiffness_json(k, DofModel::full()).at("stiffness")[2][2].get<double>(), 7.0);
}

TEST(RestoringReport, KilonewtonsInTheTableSiInCsvAndJson) {
    const auto p = points(-5.0, 12.5);
    const double direction = units::from_degrees(37.5);
    EXPECT_EQ(restoring_report(direction, p),
              " * RESTORING FORCE, OFFSET TOWARDS 37.5 DEG *\n"
              "  Offset (m)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n"
              "       -5.00        100.0        -20.0       3000.0            2250.0\n"
              "       12.50       -100.0         20.0      -3000.0            1000.0\n");
    EXPECT_EQ(restoring_csv(p, lines()),
              "offset_m,surge_N,sway_N,yaw_Nm,tension_line3_N,tension_line7_N\n"
              "-5,100000,-20000,3000000,1500000,2250000\n"
              "12.5,-100000,20000,-3000000,1000000,0\n");
    const auto j = restoring_json(direction, p, lines());
    EXPECT_EQ(j.at("direction").get<double>(), direction);
    EXPECT_EQ(j.at("offsets").dump(), "[-5.0,12.5]");
    EXPECT_EQ(j.at("force")[1].dump(), "[-100000.0,20000.0,-3000000.0]");
    EXPECT_EQ(j.at("lines")[1].dump(), R"({"line":7,"tension":[2250000.0,0.0]})");
    EXPECT_TRUE(test::non_si_keys(j).empty());
    EXPECT_EQ(restoring_failures(p), "offset 12.5 m: line 7: no solution\n");
}

TEST(YawRestoringReport, RotationsInDegreesInTheTableAndCsvRadInJson) {
    const auto p = points(units::from_degrees(-2.5), units::from_degrees(4.0));
    EXPECT_EQ(yaw_restoring_report(p),
              " * RESTORING MOMENT, HEADING ROTATION *\n"
              " Rotation (deg)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n"
              "          -2.50        100.0        -20.0       3000.0            2250.0\n"
              "           4.00       -100.0         20.0      -3000.0            1000.0\n");
    EXPECT_EQ(yaw_restoring_csv(p, lines()),
              "rotation_deg,surge_N,sway_N,yaw_Nm,tension_line3_N,tension_line7_N\n"
              "-2.5,100000,-20000,3000000,1500000,2250000\n"
              "4,-100000,20000,-3000000,1000000,0\n");
    const auto j = yaw_restoring_json(p, lines());
    EXPECT_EQ(j.at("rotation")[1].get<double>(), units::from_degrees(4.0));
    EXPECT_FALSE(j.contains("rotation_deg"));
    EXPECT_EQ(j.at("lines").size(), 2u);
    EXPECT_TRUE(test::non_si_keys(j).empty());
    EXPECT_EQ(yaw_restoring_failures(p), "rotation 4 deg: line 7: no solution\n");
}

} // namespace
} // namespace hawser::report

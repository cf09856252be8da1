// The transient-motion tables: the extremes, the point block of dialogue.md 8.6 and the time
// series in kN and degrees; the CSV (heading in degrees, as its header says) and the JSON in SI.

#include <string>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/report/transient_report.hpp"

#include "support/si_json.hpp"

namespace hawser::report {
namespace {

/// Two steps of a run with lines 11 and 12, line 12 broken.
mooring::TransientResult sample() {
    mooring::TransientResult r;
    r.time = {0.0, 2.0};
    Vec6 p = Vec6::Zero();
    p << 10.0, -5.0, 0.0, 0.0, 0.0, units::from_degrees(20.0);
    r.pose = {p, p};
    r.pose[1][0] = 12.5;
    r.pose[1][5] = units::from_degrees(21.5);
    r.point = {Vec3(60.0, 12.0, 0.0), Vec3(62.5, 12.25, 0.0)};
    r.line_numbers = {11, 12};
    r.tensions = {{1.5e6, 1.75e6}, {0.0, 0.0}};
    r.max_tension = {1.75e6, 2.0, 11};
    r.min_safety_factor = {4.25, 2.0, 11};
    r.max_offset = {2.5, 2.0, 0};
    r.point_motion.direction = units::from_degrees(180.0);
    r.point_motion.fixed_point = Vec3(1.0, 2.0, 3.0);
    r.point_motion.max_offset_along = {0.0, 0.0, 0};
    r.point_motion.max_distance = {64.0, 2.0, 0};
    r.point_motion.min_distance = {61.0, 0.0, 0};
    r.point_motion.max_offset = {2.5, 2.0, 0};
    r.final_pose = r.pose[1];
    r.iterations = 1;
    return r;
}

mooring::TransientOptions options() {
    mooring::TransientOptions o;
    o.broken_lines = {12};
    o.point = Vec3(50.0, 0.0, 0.0);
    return o;
}

TEST(TransientReport, ExtremesPointBlockAndTimeSeries) {
    EXPECT_EQ(transient_report(sample(), options()),
              " * TRANSIENT MOTION *\n"
              " Broken lines: 12\n"
              " Maximum tension ........................... :   1750.0 kN, line 11 at 2.0 s\n"
              " Minimum safety factor ..................... :     4.25, line 11 at 2.0 s\n"
              " Maximum offset from the start ............. :     2.50 m at 2.0 s\n"
              "\n"
              " TRANSIENT MOTION OF POINT (  50.00,   0.00,   0.00) (m) IN THE VESSEL\n"
              " ----------------------------------------------------------------------\n"
              " Maximum offset in direction  180.0 deg :      0.00 m, after     0.0 s\n"
              " Maximum distance from point (   1.00 m,   2.00 m,   3.00 m) :     64.00 m, after   "
              "  2.0 s\n"
              " Minimum distance from point (   1.00 m,   2.00 m,   3.00 m) :     61.00 m, after   "
              "  0.0 s\n"
              "\n"
              "   Time (s)  X1 (m)    X2 (m)  Heading (deg)  Max tension (kN)  Point X1 (m)  Point "
              "X2 (m)\n"
              "        0.0    10.00     -5.00          20.00            1500.0         60.00       "
              "  12.00\n"
              "        2.0    12.50     -5.00          21.50            1750.0         62.50       "
              "  12.25\n");
    // Without a safety factor (no breaking strengths) its line is left out.
    auto r = sample();
    r.min_safety_factor = {};
    EXPECT_EQ(transient_report(r, options()).find("safety factor"), std::string::npos);
}

TEST(TransientReport, LineMaximumIsTheLargestTensionAndItsTime) {
    mooring::TransientResult t;
    t.time = {0.0, 2.0, 4.0};
    t.line_numbers = {3};
    t.tensions = {{1.0 * units::kN, 5.25 * units::kN, 2.0 * units::kN}};
    EXPECT_EQ(transient_line_maximum(t, 0), "Maximum tension in line 5.25 kN at time 2.0 s");
    EXPECT_EQ(transient_line_maximum(t, 1), "") << "no row 1";
}

TEST(TransientCsv, OneRowPerStepHeadingInDegrees) {
    EXPECT_EQ(transient_csv(sample()),
              "time_s,x1_m,x2_m,heading_deg,tension_line11_N,tension_line12_N,point_x1_m,"
              "point_x2_m,point_x3_m\n"
              "0,10,-5,20,1500000,0,60,12,0\n"
              "2,12.5,-5,21.5,1750000,0,62.5,12.25,0\n");
}

TEST(TransientJson, SeriesAndExtremesInSi) {
    const auto j = transient_json(sample(), options());
    EXPECT_TRUE(test::non_si_keys(j).empty());
    EXPECT_EQ(j.at("broken_lines").dump(), "[12]");
    EXPECT_EQ(j.at("time").dump(), "[0.0,2.0]");
    EXPECT_EQ(j.at("pose")[1].at("heading").get<double>(), units::from_degrees(21.5));
    EXPECT_EQ(j.at("lines")[0].dump(), R"({"line":11,"tension":[1500000.0,1750000.0]})");
    EXPECT_EQ(j.at("point_track")[1].dump(), "[62.5,12.25,0.0]");
    EXPECT_EQ(j.at("max_tension").dump(), R"({"line":11,"time":2.0,"value":1750000.0})");
    EXPECT_EQ(j.at("point_motion").at("direction").get<double>(), units::from_degrees(180.0));
    EXPECT_EQ(j.at("point_motion").at("min_distance").dump(), R"({"time":0.0,"value":61.0})");
    EXPECT_TRUE(j.at("converged").get<bool>());
    auto r = sample();
    r.min_safety_factor = {};
    EXPECT_TRUE(transient_json(r, options()).at("min_safety_factor").is_null());
}

TEST(TransientReport, FinalPositionNote) {
    Vec6 p = Vec6::Zero();
    p << -4.6, -4.73, 0.0, 0.0, 0.0, units::from_degrees(19.69);
    EXPECT_EQ(final_position_note(p, "kept.mim"),
              "vessel kept at its last position (-4.60 m N, -4.73 m E, 19.69 deg): kept.mim\n");
}

} // namespace
} // namespace hawser::report

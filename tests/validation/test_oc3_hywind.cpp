// OC3-Hywind mooring line against the published definition (tests/validation/oc3_hywind).

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"

#include "support/close.hpp"

namespace hawser::line {
namespace {

using test::is_close;

LineModel oc3_line() {
    CatenarySegment s;
    s.length = 902.2;
    s.w = 698.094;
    s.elasticity = Elasticity::linear(384.243e6);
    LineModel m;
    m.segments = {s};
    m.friction = 0.0;
    return m;
}

constexpr double fairlead_radius = 5.2, anchor_radius = 853.87;
constexpr double fairlead_depth = 70.0, water_depth = 320.0;
// The report quotes 3-4 significant digits; the issue asks for 1 %.
constexpr double published_rtol = 0.01;

TEST(Oc3Hywind, FairleadTension) {
    const auto s =
        solve_line_ends(oc3_line(), {anchor_radius - fairlead_radius, fairlead_depth, water_depth});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_tension, 911.0e3, published_rtol, 0.0));
    EXPECT_EQ(s.regime, LineRegime::touchdown);
}

TEST(Oc3Hywind, SystemStiffnessFromLineStiffness) {
    const double X = anchor_radius - fairlead_radius;
    const auto s = solve_line_ends(oc3_line(), {X, fairlead_depth, water_depth});
    ASSERT_TRUE(s.ok()) << s.message;
    double K11 = 0.0, K33 = 0.0;
    for (const double deg : {0.0, 120.0, 240.0}) {
        const double theta = deg * std::numbers::pi / 180.0;
        // In-line stiffness along the line, geometric H/X across it (the line pivots about its
        // anchor, manual 2.6.1.1.1).
        K11 += s.stiffness(0, 0) * std::pow(std::cos(theta), 2) +
               s.fairlead_horizontal / X * std::pow(std::sin(theta), 2);
        K33 += s.stiffness(1, 1);
    }
    EXPECT_TRUE(is_close(K11, 41180.0, published_rtol, 0.0));
    EXPECT_TRUE(is_close(K33, 11940.0, published_rtol, 0.0));
}

} // namespace
} // namespace hawser::line

// The approximate top force of a current on a catenary line (ICURLI = 1 with LINPTY 2,
// line/catenary_current.hpp) against hand computations.

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/core/constants.hpp"
#include "hawser/line/catenary_current.hpp"

#include "support/close.hpp"

namespace hawser::line {
namespace {

using test::is_close;

/// A light taut line of 200 m stretched level between (0, 0, 0) and (200, 0, 0) at 1 MN: its
/// 1 N/m weight sags it by w L^2 / (8 T) = 5 mm, so its elements lie along x to 5e-5 rad.
struct TautLine {
    LineModel model;
    LineEnds ends{200.0, 100.0, 100.0};
    LineSolution solution;
    TautLine() {
        CatenarySegment s;
        s.length = 200.0 / (1.0 + 1.0e6 / 1.0e9);
        s.w = 1.0;
        s.elasticity = Elasticity::linear(1.0e9);
        s.elements = 8;
        model.segments = {s};
        model.seabed_contact = false;
        solution = solve_line_ends(model, ends);
    }
};

constexpr double diameter = 0.1; // [m]
constexpr double cdn = 1.2;      // [-]
constexpr double cdl = 0.3;      // [-]
constexpr double rho = constants::sea_water_density;

TEST(CatenaryCurrent, ACrossCurrentPutsHalfOfTheDragOnTheFairlead) {
    const TautLine line;
    ASSERT_TRUE(line.solution.ok()) << line.solution.message;
    const FemSegmentDrag drag[] = {{diameter, cdn, cdl}};
    // 1 m/s across (+y): q = 1/2 rho D CDN U^2 = 61.5 N/m on 200 m; eight equal elements at
    // x_mid = 12.5, 37.5, ... 187.5 m give the fairlead sum(x_mid)/X of each = 1/2 of the total.
    const Vec3 top = catenary_current_force(
        line.model, line.ends, line.solution, drag, [](double) { return Vec3(0, 1, 0); }, rho);
    const double hand = 0.5 * (0.5 * rho * diameter * cdn * 1.0) * 200.0;
    // The stretched element lengths are 200 m to 1e-9 (the chord) and normal to y exactly.
    EXPECT_TRUE(is_close(top.y(), hand, 1e-6, 0.0)) << top.y() << " " << hand;
    EXPECT_NEAR(top.x(), 0.0, 1e-9 * hand);
    EXPECT_NEAR(top.z(), 0.0, 1e-9 * hand);
}

TEST(CatenaryCurrent, ACurrentAlongTheLineUsesTheLongitudinalCoefficient) {
    const TautLine line;
    const FemSegmentDrag drag[] = {{diameter, cdn, cdl}};
    // 2 m/s along x (from the anchor towards the fairlead): 1/2 rho D CDL U^2 per metre along
    // +x, half of it at the top; the 5e-5 rad sag puts 2.5e-9 of it normal (CDN term).
    const Vec3 top = catenary_current_force(
        line.model, line.ends, line.solution, drag, [](double) { return Vec3(2, 0, 0); }, rho);
    const double hand = 0.5 * (0.5 * rho * diameter * cdl * 4.0) * 200.0;
    EXPECT_TRUE(is_close(top.x(), hand, 1e-6, 0.0)) << top.x() << " " << hand;
    EXPECT_NEAR(top.y(), 0.0, 1e-9 * hand);
}

TEST(CatenaryCurrent, TheSeabedCarriesTheGroundedPartAndAProfileActsAtEachElementsDepth) {
    // A chain of 1000 m, 1000 N/m, 20 elements of 50 m, from 300 m depth to 100 m at 850 m:
    // the current only deeper than 250 m (zero above). Hand: each element's drag at its
    // mid-depth, times (x_mid - x_td) / (X - x_td), from the solution's own profile.
    LineModel model;
    CatenarySegment s;
    s.length = 1000.0;
    s.w = 1000.0;
    s.elasticity = Elasticity::linear(1.0e9);
    s.elements = 20;
    model.segments = {s};
    const LineEnds ends{850.0, 100.0, 300.0};
    const LineSolution cat = solve_line_ends(model, ends);
    ASSERT_TRUE(cat.ok()) << cat.message;
    ASSERT_EQ(cat.regime, LineRegime::touchdown);
    const auto current = [](double depth) { return Vec3(0.0, depth > 250.0 ? 1.0 : 0.0, 0.0); };
    const FemSegmentDrag drag[] = {{diameter, cdn, 0.0}};
    const Vec3 top = catenary_current_force(model, ends, cat, drag, current, rho);
    const auto profile = line_profile(model, ends, cat);
    const double X = profile.back().x;
    const double x_td = X - cat.suspended_horizontal;
    double hand = 0.0;
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
        const double x_mid = 0.5 * (profile[k].x + profile[k + 1].x);
        const double depth = 0.5 * (profile[k].depth + profile[k + 1].depth);
        if (x_mid <= x_td || depth <= 250.0) continue;
        const double dx = profile[k + 1].x - profile[k].x;
        const double dz = profile[k + 1].depth - profile[k].depth;
        // Across the vertical plane: all of U is normal to the element.
        hand += (x_mid - x_td) / (X - x_td) * 0.5 * rho * diameter * cdn * std::hypot(dx, dz);
    }
    EXPECT_GT(hand, 0.0);
    EXPECT_TRUE(is_close(top.y(), hand, 1e-12, 0.0)) << top.y() << " " << hand;
    // Without drag data, or a solution, nothing.
    EXPECT_EQ(catenary_current_force(model, ends, cat, {}, current, rho), Vec3::Zero());
    EXPECT_EQ(catenary_current_force(model, ends, LineSolution{}, drag, current, rho),
              Vec3::Zero());
}

} // namespace
} // namespace hawser::line

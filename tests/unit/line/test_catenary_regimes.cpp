// Sloping seabed, non-linear elasticity and depth-dependent buoys: each checked against an
// independent computation (closed form, brute-force integration, finite differences).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"

#include "support/close.hpp"

namespace hawser::line {
namespace {

using test::is_close;

constexpr double chain_w = 1.35e3; // [N/m]
constexpr double chain_EA = 6.0e8; // [N]

CatenarySegment segment(double length, double w, Elasticity elasticity) {
    CatenarySegment s;
    s.length = length;
    s.w = w;
    s.elasticity = std::move(elasticity);
    s.elements = 20;
    return s;
}

TEST(CatenarySlope, SlopingSeabedMatchesClosedForm) {
    // Frictionless inextensible line touching down on a seabed that slopes down towards the
    // anchor: the suspended part leaves the seabed tangentially, V_td = H tan(slope).
    for (const double slope_deg : {-3.0, 2.0, 5.0}) {
        const double slope = slope_deg * M_PI / 180.0;
        const double L = 2000, H = 5.0e5, V = 8.0e5;
        LineModel line;
        line.segments = {segment(L, chain_w, Elasticity::linear(1e15))};
        line.seabed_slope = slope;
        line.friction = 0.0;
        const double Vtd = H * std::tan(slope);
        const double Ls = (V - Vtd) / chain_w;
        const double xs = H / chain_w * (std::asinh(V / H) - std::asinh(Vtd / H));
        const double zs = H / chain_w * (std::hypot(1.0, V / H) - std::hypot(1.0, Vtd / H));
        const double Lg = L - Ls;
        const double X = xs + Lg * std::cos(slope);
        const double Z = zs + Lg * std::sin(slope);
        const auto s = solve_line_ends(line, {X, 10.0, 10.0 + Z});
        ASSERT_TRUE(s.ok()) << s.message;
        // Closure 1e-10 of the length; the conditioning of (H, V) in (X, Z) costs ~2 digits.
        EXPECT_TRUE(is_close(s.fairlead_horizontal, H, 1e-7, 0.0)) << slope_deg;
        EXPECT_TRUE(is_close(s.fairlead_vertical, V, 1e-7, 0.0)) << slope_deg;
        // Without friction the tension along the slope falls by w sin(slope) per metre.
        const double Ta = H / std::cos(slope) - chain_w * std::sin(slope) * Lg;
        EXPECT_TRUE(is_close(s.anchor_tension, Ta, 1e-7, 0.0)) << slope_deg;
        EXPECT_TRUE(is_close(s.length_on_seabed, Lg, 1e-7, 0.0)) << slope_deg;
    }
}

TEST(CatenarySlope, JustSlackOnASeabedRisingMoreSteeplyThanFrictionHolds) {
    // One elastic chain, the seabed rising 5 deg towards the anchor, friction 0.02 < tan 5 deg:
    // hanging straight down over the seabed below the fairlead (H -> 0), the grounded part is
    // held by the anchor against sliding down, its tension rising from zero at the bottom at
    // r = w (sin 5 deg - mu cos 5 deg) per metre, and it stretches by r Lg^2 / (2 EA). Ends
    // that this stretch alone covers are slack, the surplus half of it.
    const double L = 1000, w = 1350, EA = 1e8, mu = 0.02, slope = -5.0 * M_PI / 180.0;
    const double hanging = 350; // unstretched length hanging straight down [m]
    const double height = hanging + w * hanging * hanging / (2 * EA); // fairlead above seabed
    const double grounded = L - hanging;
    const double rate = w * (-std::sin(slope) - mu * std::cos(slope));
    const double stretch = rate * grounded * grounded / (2 * EA);
    const double X = std::cos(slope) * (grounded + 0.5 * stretch);
    const double Z = height + X * std::tan(slope);
    LineModel line;
    line.segments = {segment(L, w, Elasticity::linear(EA))};
    line.seabed_slope = slope;
    line.friction = mu;
    const auto s = solve_line_ends(line, {X, 10.0, 10.0 + Z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::slack);
    // The hanging line keeps H at 1e-9 of the weight: V exceeds w times the hanging length
    // by about that H, the lengths move by about H/w.
    const double H = 1e-9 * w * L;
    EXPECT_TRUE(is_close(s.fairlead_tension, w * hanging, 0.0, 2.0 * H));
    EXPECT_TRUE(is_close(s.length_on_seabed, grounded + stretch, 0.0, 2.0 * H / w));
    ASSERT_GT(stretch, 0.1); // the band is real: 18 cm here
}

// Brute-force integration of the suspended elastic line from the fairlead down:
// dx/ds = H/T (1 + e(T)), dz/ds = V/T (1 + e(T)), V(s) = V_top - w s.
struct Span {
    double x, z;
};
Span integrate(const Elasticity& e, double L, double w, double H, double V_top) {
    constexpr int steps = 200000; // midpoint rule: error ~ (L/steps)^2, about 1e-8 relative here
    Span span{0.0, 0.0};
    const double ds = L / steps;
    for (int i = 0; i < steps; ++i) {
        const double V = V_top - w * ds * (i + 0.5);
        const double T = std::hypot(H, V);
        const double stretch = 1.0 + e.strain(T);
        span.x += H / T * stretch * ds;
        span.z += V / T * stretch * ds;
    }
    return span;
}

// Stretched length of the same piece by the midpoint rule.
double stretched_arc(const Elasticity& e, double L, double w, double H, double V_top) {
    constexpr int steps = 400000; // error ~ (L/steps)^2 at each kink of the strain law: ~1e-11
    double arc = 0.0;
    const double ds = L / steps;
    for (int i = 0; i < steps; ++i) {
        const double V = V_top - w * ds * (i + 0.5);
        arc += (1.0 + e.strain(std::hypot(H, V))) * ds;
    }
    return arc;
}

TEST(CatenaryNonlinear, LinearCurveEqualsLinearStiffness) {
    const double area = 0.01, E = 6.0e10; // EA = 6e8 N
    const auto curve = Elasticity::from_stress_strain({{0.0, 0.0}, {E * 0.01, 0.01}}, area);
    LineModel a, b;
    a.segments = {segment(2000, chain_w, Elasticity::linear(E * area))};
    b.segments = {segment(2000, chain_w, curve)};
    a.friction = b.friction = 0.6;
    const LineEnds ends{1800, 20, 420};
    const auto sa = solve_line_ends(a, ends);
    const auto sb = solve_line_ends(b, ends);
    ASSERT_TRUE(sa.ok() && sb.ok()) << sa.message << sb.message;
    // A one-piece curve extrapolates linearly: the same material, so round-off only.
    EXPECT_TRUE(is_close(sb.fairlead_horizontal, sa.fairlead_horizontal, 1e-9, 0.0));
    EXPECT_TRUE(is_close(sb.fairlead_vertical, sa.fairlead_vertical, 1e-9, 0.0));
    EXPECT_TRUE(is_close(sb.anchor_tension, sa.anchor_tension, 1e-8, 1e-3));
}

TEST(CatenaryNonlinear, PolyesterCurveMatchesBruteForceIntegration) {
    // A soft, stiffening polyester-like curve: three pieces crossed along the line.
    const double area = 0.0177; // 150 mm rope
    const auto e = Elasticity::from_stress_strain(
        {{0.0, 0.0}, {5.0e7, 0.03}, {1.5e8, 0.06}, {3.0e8, 0.08}}, area);
    const double L = 1200, w = 60.0, H = 1.2e6, V = 1.4e6;
    const auto span = integrate(e, L, w, H, V);
    LineModel line;
    line.segments = {segment(L, w, e)};
    line.seabed_contact = false;
    const auto s = solve_line_ends(line, {span.x, 0.0, span.z});
    ASSERT_TRUE(s.ok()) << s.message;
    // The brute force carries ~1e-8 relative error in the span; (H, V) amplify it ~100 times.
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, 1e-5, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_vertical, V, 1e-5, 0.0));
}

TEST(CatenaryNonlinear, StretchedLengthMatchesBruteForce) {
    // Three pieces of the strain law crossed along the line, fully suspended; then the same rope
    // touching down, where only the suspended part counts.
    const double area = 0.0177;
    const auto e = Elasticity::from_stress_strain(
        {{0.0, 0.0}, {5.0e7, 0.03}, {1.5e8, 0.06}, {3.0e8, 0.08}}, area);
    const double L = 1200, w = 60.0;
    LineModel line;
    line.segments = {segment(L, w, e)};
    line.seabed_contact = false;
    const auto span = integrate(e, L, w, 1.2e6, 1.4e6);
    const auto s = solve_line_ends(line, {span.x, 0.0, span.z});
    ASSERT_TRUE(s.ok()) << s.message;
    // At the solution's own (H, V) the brute force differs by its quadrature error only.
    EXPECT_TRUE(is_close(s.suspended_length,
                         stretched_arc(e, L, w, s.fairlead_horizontal, s.fairlead_vertical),
                         1e-9,
                         0.0));
    EXPECT_GT(s.suspended_length, 1.03 * L); // stretched well into the second piece

    line.seabed_contact = true;
    const auto grounded = solve_line_ends(line, {1100.0, 0.0, 300.0});
    ASSERT_TRUE(grounded.ok()) << grounded.message;
    ASSERT_EQ(grounded.regime, LineRegime::touchdown);
    const double V = grounded.fairlead_vertical;
    EXPECT_TRUE(is_close(grounded.suspended_length,
                         stretched_arc(e, V / w, w, grounded.fairlead_horizontal, V),
                         1e-9,
                         0.0));
}

TEST(CatenaryNonlinear, StiffnessMatchesFiniteDifferences) {
    const double area = 0.0177;
    const auto e = Elasticity::from_stress_strain(
        {{0.0, 0.0}, {5.0e7, 0.03}, {1.5e8, 0.06}, {3.0e8, 0.08}}, area);
    LineModel line;
    line.segments = {segment(300, chain_w, Elasticity::linear(chain_EA)),
                     segment(1400, 60.0, e),
                     segment(150, chain_w, Elasticity::linear(chain_EA))};
    line.friction = 1.0;
    const LineEnds ends{1650, 20, 420};
    const auto s = solve_line_ends(line, ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const double d = 1e-3;
    const auto p = solve_line_ends(line, {ends.horizontal_distance + d, 20, 420});
    const auto m = solve_line_ends(line, {ends.horizontal_distance - d, 20, 420});
    // Central differences on a C1 piecewise-smooth map: 1e-4 relative.
    EXPECT_TRUE(is_close(
        s.stiffness(0, 0), (p.fairlead_horizontal - m.fairlead_horizontal) / (2 * d), 1e-4, 0.0));
    EXPECT_TRUE(is_close(
        s.stiffness(1, 0), (p.fairlead_vertical - m.fairlead_vertical) / (2 * d), 1e-4, 0.0));
}

// A measured curve of many points: a stiffening rope sampled every 0.25 % strain up to 10 %,
// stress = a e + b e^2 (40 pieces).
std::vector<StressStrainPoint> many_point_curve() {
    constexpr double a = 1.2e9;  // [Pa]
    constexpr double b = 2.0e10; // [Pa]
    std::vector<StressStrainPoint> points;
    for (int i = 0; i <= 40; ++i) {
        const double strain = 0.0025 * i;
        points.push_back({a * strain + b * strain * strain, strain});
    }
    return points;
}

// The strain at tension T read straight from the table (linear between its points, the last
// piece extended), written apart from Elasticity so that the brute force below shares nothing
// with the solver.
double table_strain(const std::vector<StressStrainPoint>& points, double area, double T) {
    const double stress = T / area;
    std::size_t j = 1;
    while (j + 1 < points.size() && stress > points[j].stress)
        ++j;
    const auto& p0 = points[j - 1];
    const auto& p1 = points[j];
    return p0.strain + (p1.strain - p0.strain) * (stress - p0.stress) / (p1.stress - p0.stress);
}

// Landing point and stretched length of a suspended line hanging from (H, V_top), by the
// midpoint rule on dx/ds = H/T (1 + e), dz/ds = V/T (1 + e), d(arc)/ds = 1 + e.
struct BruteForce {
    double x = 0.0, z = 0.0, arc = 0.0;
};
BruteForce brute_force(const std::vector<StressStrainPoint>& points,
                       double area,
                       double L,
                       double w,
                       double H,
                       double V_top) {
    // Midpoint rule with ds = 3 mm, second order: its error is about ds^2/24 times the jumps
    // of the integrands' slopes (at the ends and at the 40 kinks of the law), below 1e-9 m on
    // these 3 km lines (four times the steps move the ends by less than that).
    constexpr int steps = 1000000;
    BruteForce r;
    const double ds = L / steps;
    for (int i = 0; i < steps; ++i) {
        const double V = V_top - w * ds * (i + 0.5);
        const double T = std::sqrt(H * H + V * V);
        const double stretch = 1.0 + table_strain(points, area, T);
        r.x += H / T * stretch * ds;
        r.z += V / T * stretch * ds;
        r.arc += stretch * ds;
    }
    return r;
}

TEST(CatenaryNonlinear, ManyBreakpointsMatchBruteForceIntegration) {
    // 40 pieces, the tension crossing more than 10 breakpoints on each side of V = 0 (the
    // anchor pulled down) and more than 20 on one side (the anchor lifted): every breakpoint
    // counts, however many.
    const auto points = many_point_curve();
    const double area = 0.0177; // 150 mm rope
    const auto e = Elasticity::from_stress_strain(points, area);
    ASSERT_EQ(e.pieces().size(), 40u);
    const double L = 3000;
    struct Trial {
        double w, H, V;
    };
    for (const auto& [w, H, V] : {Trial{1200.0, 0.4e6, 2.0e6}, Trial{1250.0, 0.5e6, 3.9e6}}) {
        const auto breakpoints_below = [&](double T) {
            return std::count_if(points.begin(), points.end(), [&](const StressStrainPoint& p) {
                return p.stress * area > H && p.stress * area < T;
            });
        };
        const double V_low = V - w * L;
        if (V_low < 0.0) {
            ASSERT_GT(breakpoints_below(std::hypot(H, V_low)), 10); // crossed twice
        } else {
            ASSERT_GT(breakpoints_below(std::hypot(H, V)) - breakpoints_below(std::hypot(H, V_low)),
                      20);
        }
        const auto span = brute_force(points, area, L, w, H, V);
        LineModel line;
        line.segments = {segment(L, w, e)};
        line.seabed_contact = false;
        const LineEnds ends{span.x, 0.0, span.z};
        const auto s = solve_line_ends(line, ends);
        ASSERT_TRUE(s.ok()) << s.message;
        // At the solution's own (H, V) the brute force lands on the anchor within the closure
        // tolerance (1e-10 of the length, 3e-7 m) plus its quadrature error (< 1e-9 m).
        const auto at = brute_force(points, area, L, w, s.fairlead_horizontal, s.fairlead_vertical);
        EXPECT_LT(std::hypot(at.x - span.x, at.z - span.z), 4e-7) << "V = " << V;
        EXPECT_TRUE(is_close(s.suspended_length, at.arc, 1e-12, 1e-9)) << "V = " << V;
        // The tensions themselves: the closure error divided by the line's compliance.
        EXPECT_TRUE(is_close(s.fairlead_horizontal, H, 1e-6, 0.0)) << "V = " << V;
        EXPECT_TRUE(is_close(s.fairlead_vertical, V, 1e-6, 0.0)) << "V = " << V;
    }
}

TEST(CatenaryBuoy, TheHangingLineIsItsLeastTensionShape) {
    // Chain L1 (w1) at the anchor, rope L2 (w2) above, a buoy of net uplift B at their joint,
    // inextensible, flat seabed, hanging straight down (H -> 0) through a height Z with
    // L2 - 2B/w2 < Z < L2 - B/w2. Two shapes span Z:
    //  - the buoy held on the seabed by the rope lying beyond it: V = w2 Z;
    //  - the buoy lifting the chain, the rope folded down and up again below the fairlead:
    //    Z = 2V/w2 - L2 + (V - w2 L2 + B)/w1 (its fold would reach below the seabed).
    // The hanging line is the first, the least tension; ends closer than it reaches are slack.
    const double L1 = 500, w1 = 1000, L2 = 800, w2 = 100, B = 2.0e4, Z = 550;
    ASSERT_GT(Z, L2 - 2 * B / w2);
    ASSERT_LT(Z, L2 - B / w2);
    LineModel line;
    line.segments = {segment(L1, w1, Elasticity::linear(1e15)),
                     segment(L2, w2, Elasticity::linear(1e15))};
    Buoy buoy;
    buoy.number = 1;
    buoy.force = {{0.0, -B}};
    line.segments[1].load = buoy;
    line.friction = 0.5;
    const double V_held = w2 * Z;
    const double V_lifting = (Z + L2 + (w2 * L2 - B) / w1) / (2.0 / w2 + 1.0 / w1);
    ASSERT_GT(V_lifting, V_held); // both shapes exist, the held one is the lesser tension
    // The hanging line keeps H at 1e-9 of the line's weight (min_horizontal_fraction): V then
    // exceeds w2 Z by about H, and the grounded length falls short by about H/w2.
    const double H = 1e-9 * (w1 * L1 + w2 * L2);
    const auto hanging = solve_hanging_line(line, 20.0, 20.0 + Z);
    ASSERT_TRUE(hanging.ok()) << hanging.message;
    EXPECT_TRUE(is_close(hanging.fairlead_tension, V_held, 0.0, 2.0 * H));
    EXPECT_TRUE(is_close(hanging.length_on_seabed, L1 + L2 - Z, 0.0, 2.0 * H / w2));
    // The lifting shape spans only L1 - (V - w2 L2 + B)/w1 along the seabed: ends between the
    // two reaches are slack on the held shape, with the surplus its longer reach leaves.
    const double X = 700;
    ASSERT_LT(L1 - (V_lifting - w2 * L2 + B) / w1, X);
    ASSERT_GT(L1 + L2 - Z, X);
    const auto s = solve_line_ends(line, {X, 20.0, 20.0 + Z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::slack);
    EXPECT_TRUE(is_close(s.fairlead_tension, V_held, 0.0, 2.0 * H));
    EXPECT_TRUE(is_close(s.length_on_seabed, L1 + L2 - Z, 0.0, 2.0 * H / w2));
    EXPECT_NE(s.message.find("50 m of surplus"), std::string::npos) << s.message;
}

TEST(CatenaryBuoy, DepthDependentBuoyStiffnessMatchesFiniteDifferences) {
    LineModel line;
    line.segments = {segment(900, chain_w, Elasticity::linear(chain_EA)),
                     segment(500, 400.0, Elasticity::linear(3.0e8)),
                     segment(300, chain_w, Elasticity::linear(chain_EA))};
    Buoy buoy;
    buoy.number = 1;
    // Buoyancy shrinking with depth (a compressible buoy): -300 kN at 100 m, -200 kN at 400 m.
    buoy.force = {{100.0, -3.0e5}, {400.0, -2.0e5}};
    line.segments[1].load = buoy;
    line.friction = 1.0;
    const LineEnds ends{1400, 20, 420};
    const auto s = solve_line_ends(line, ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const double d = 1e-3;
    const auto xp = solve_line_ends(line, {ends.horizontal_distance + d, 20, 420});
    const auto xm = solve_line_ends(line, {ends.horizontal_distance - d, 20, 420});
    const auto zp = solve_line_ends(line, {ends.horizontal_distance, 20 - d, 420});
    const auto zm = solve_line_ends(line, {ends.horizontal_distance, 20 + d, 420});
    EXPECT_TRUE(is_close(
        s.stiffness(0, 0), (xp.fairlead_horizontal - xm.fairlead_horizontal) / (2 * d), 1e-4, 0.0));
    EXPECT_TRUE(is_close(
        s.stiffness(1, 1), (zp.fairlead_vertical - zm.fairlead_vertical) / (2 * d), 1e-4, 0.0));
    // The joint tensions step by the buoy force at the buoy's depth.
    ASSERT_EQ(s.joint_tensions.size(), 2u);
    const double H = s.fairlead_horizontal;
    const double V_above = s.fairlead_vertical - chain_w * 300 - 400.0 * 500;
    EXPECT_TRUE(is_close(s.joint_tensions[0], std::hypot(H, V_above), 1e-12, 0.0));
    // Below the buoy V_above + B with B between 200 and 300 kN.
    EXPECT_GT(s.joint_tensions_below[0], std::hypot(H, V_above + 2.0e5) - 1e-6);
    EXPECT_LT(s.joint_tensions_below[0], std::hypot(H, V_above + 3.0e5) + 1e-6);
}

} // namespace
} // namespace hawser::line

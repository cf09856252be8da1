// Closed forms and invariants of the multi-segment elastic catenary (docs/theory/catenary.md).

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::line {
namespace {

using test::is_close;

// Solutions converge to a closure error of 1e-10 of the line length, so quantities derived from
// them agree with closed forms to about 1e-8 relative; 1e-7 leaves room for conditioning.
constexpr double solve_rtol = 1e-7;

CatenarySegment chain_segment(double length, double w, double EA) {
    CatenarySegment s;
    s.length = length;
    s.w = w;
    s.elasticity = Elasticity::linear(EA);
    s.breaking_strength = 8.0e6;
    s.elements = 10;
    return s;
}

LineModel single(double length, double w, double EA, bool seabed = true, double friction = 0.0) {
    LineModel m;
    m.segments.push_back(chain_segment(length, w, EA));
    m.seabed_contact = seabed;
    m.friction = friction;
    return m;
}

// Closed form of one elastic segment hanging from (H, V) at its top with nothing on the seabed
// (theory.md eq. 2.68, written for the upper end).
struct Span {
    double x, z;
};
Span suspended_closed_form(double L, double w, double EA, double H, double V) {
    const double Vb = V - w * L;
    return {H / w * (std::asinh(V / H) - std::asinh(Vb / H)) + H * L / EA,
            H / w * (std::sqrt(1 + V * V / (H * H)) - std::sqrt(1 + Vb * Vb / (H * H))) +
                (V * V - Vb * Vb) / (2 * EA * w)};
}

// Closed form of one elastic segment with its lower part on a flat frictionless seabed.
Span grounded_closed_form(double L, double w, double EA, double H, double V) {
    const double Ls = V / w;
    return {L - Ls + H / w * std::asinh(V / H) + H * L / EA,
            H / w * (std::sqrt(1 + V * V / (H * H)) - 1) + V * V / (2 * EA * w)};
}

constexpr double chain_w = 1.35e3;    // 84 mm studless chain in water [N/m]
constexpr double chain_EA = 6.0e8;    // [N]
constexpr double inextensible = 1e15; // EA making stretch negligible [N]

TEST(Elasticity, ABadStressStrainCurveIsAnInputErrorAtItsParameter) {
    constexpr double area = 0.01; // [m^2]
    EXPECT_TRUE(test::throws_input_error(
        [] {
            (void)Elasticity::from_stress_strain({{1e8, 0.001}}, area);
        },
        "Elasticity::from_stress_strain(points)",
        "two points"));
    EXPECT_TRUE(test::throws_input_error(
        [] {
            (void)Elasticity::from_stress_strain({{1e8, 0.002}, {2e8, 0.001}}, area);
        },
        "Elasticity::from_stress_strain(points)",
        "must increase"));
}

TEST(Catenary, FullySuspendedElasticMatchesClosedForm) {
    const double L = 1200, H = 8.0e5, V = 2.0e6;
    const auto span = suspended_closed_form(L, chain_w, chain_EA, H, V);
    ASSERT_GT(V - chain_w * L, 0.0); // the anchor is lifted: no seabed contact
    const auto line = single(L, chain_w, chain_EA);
    const auto s = solve_line_ends(line, {span.x, 20.0, 20.0 + span.z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::fully_suspended);
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_vertical, V, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.anchor_vertical, V - chain_w * L, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.anchor_tension, std::hypot(H, V - chain_w * L), solve_rtol, 0.0));
    EXPECT_DOUBLE_EQ(s.length_on_seabed, 0.0);
}

// Stretched length of one elastic segment hanging from (H, V) at its top, the part of length
// `suspended` (unstretched) below the top: L + (1/EA) * integral of T over the unstretched length,
// T = H sqrt(1 + a^2), a = V/H, integrated in closed form with G(a) = (a sqrt(1+a^2) + asinh a)/2.
double stretched_arc_closed_form(double suspended, double w, double EA, double H, double V) {
    const auto G = [](double a) { return 0.5 * (a * std::sqrt(1.0 + a * a) + std::asinh(a)); };
    const double a_top = V / H;
    const double a_low = (V - w * suspended) / H;
    return suspended + H * H / w * (G(a_top) - G(a_low)) / EA;
}

TEST(Catenary, StretchedSuspendedLengthMatchesClosedForm) {
    // A soft line so that the stretch (about 1 %) dominates any error, with the lower end lifted
    // (V > 0 all along) and pulled down (V changing sign along the line, seabed ignored).
    const double L = 1200, EA = 1.5e8, H = 8.0e5;
    for (const double V : {2.0e6, 0.9e6}) {
        const auto span = suspended_closed_form(L, chain_w, EA, H, V);
        const auto s =
            solve_line_ends(single(L, chain_w, EA, false), {span.x, 20.0, 20.0 + span.z});
        ASSERT_TRUE(s.ok()) << s.message;
        // The closed form at the solution's own (H, V): only the solve's closure error (1e-10
        // of the length) and round-off separate them.
        EXPECT_TRUE(is_close(
            s.suspended_length,
            stretched_arc_closed_form(L, chain_w, EA, s.fairlead_horizontal, s.fairlead_vertical),
            1e-11,
            0.0))
            << "V = " << V;
        EXPECT_GT(s.suspended_length, L * 1.005); // the stretch is really there
    }
}

// 2000 m of chain on a flat frictionless seabed, its ends placed by the closed form for
// (H, V) = (600, 900) kN at the fairlead, solved once for each test below.
class GroundedChain : public ::testing::Test {
protected:
    static constexpr double L = 2000, H = 6.0e5, V = 9.0e5;
    const Span span = grounded_closed_form(L, chain_w, chain_EA, H, V);
    const LineSolution s =
        solve_line_ends(single(L, chain_w, chain_EA), {span.x, 15.0, 15.0 + span.z});
};

TEST_F(GroundedChain, MatchesClosedForm) {
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::touchdown);
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_vertical, V, solve_rtol, 0.0));
    // Without friction the whole grounded part carries H to the anchor.
    EXPECT_TRUE(is_close(s.anchor_tension, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.anchor_vertical, 0.0, 0.0, 1e-9));
    // Length on seabed = unstretched grounded length stretched under H.
    const double grounded = L - V / chain_w;
    EXPECT_TRUE(is_close(s.length_on_seabed, grounded * (1 + H / chain_EA), solve_rtol, 0.0));
    // Manual 3.6.2 consistency: distance = seabed length + suspended horizontal projection.
    EXPECT_TRUE(
        is_close(s.horizontal_distance, s.length_on_seabed + s.suspended_horizontal, 1e-12, 1e-9));
    EXPECT_TRUE(is_close(s.fairlead_tension, std::hypot(H, V), solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.top_angle_from_vertical, std::atan2(H, V), solve_rtol, 0.0));
}

TEST_F(GroundedChain, StretchedSuspendedLengthMatchesClosedForm) {
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(s.regime, LineRegime::touchdown);
    const double H_s = s.fairlead_horizontal, V_s = s.fairlead_vertical;
    // The suspended part ends where V = 0 (flat seabed): V/w of unstretched line.
    EXPECT_TRUE(is_close(s.suspended_length,
                         stretched_arc_closed_form(V_s / chain_w, chain_w, chain_EA, H_s, V_s),
                         1e-11,
                         0.0));
}

TEST_F(GroundedChain, NewtonStartsAtItsSolution) {
    // Newton starts from the touchdown catenary of the equivalent homogeneous line: for a line
    // that is one, the start is the answer to a few digits and two steps close it.
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_LE(s.iterations, 2);
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
}

TEST(Catenary, SuspendedPieceOfEitherVerticalSign) {
    // V positive along the whole line (anchor lifted), changing sign (the anchor pulled down) and
    // negative along it (the fairlead below the anchor): the three forms of the asinh difference.
    const double L = 1200, H = 8.0e5;
    for (const double V : {2.0e6, 0.9e6, -0.5e6}) {
        const auto span = suspended_closed_form(L, chain_w, chain_EA, H, V);
        const auto s =
            solve_line_ends(single(L, chain_w, chain_EA, false), {span.x, 500.0, 500.0 + span.z});
        ASSERT_TRUE(s.ok()) << s.message << " V = " << V;
        EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0)) << "V = " << V;
        EXPECT_TRUE(is_close(s.fairlead_vertical, V, solve_rtol, 0.0)) << "V = " << V;
    }
}

TEST(Catenary, InextensibleSuspendedMatchesClosedForm) {
    const double L = 900, H = 3.0e5, V = 1.5e6;
    const auto span = suspended_closed_form(L, chain_w, inextensible, H, V);
    const auto s = solve_line_ends(single(L, chain_w, inextensible), {span.x, 0.0, span.z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_vertical, V, solve_rtol, 0.0));
}

TEST(Catenary, FrictionReducesAnchorTensionUntilZero) {
    const double L = 2000, V = 9.0e5, EA = inextensible;
    const double grounded = L - V / chain_w;
    for (const double mu : {0.1, 0.3, 1.0}) {
        const double H = 6.0e5;
        // With friction the suspended part is unchanged; only the anchor tension and the grounded
        // stretch (nil here) change.
        const auto span = grounded_closed_form(L, chain_w, EA, H, V);
        const auto s = solve_line_ends(single(L, chain_w, EA, true, mu), {span.x, 0.0, span.z});
        ASSERT_TRUE(s.ok()) << s.message;
        EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0)) << "mu " << mu;
        const double expected = std::max(0.0, H - mu * chain_w * grounded);
        EXPECT_TRUE(is_close(s.anchor_tension, expected, 0.0, 1e-6 * H)) << "mu " << mu;
    }
}

TEST(Catenary, FrictionStretchOfGroundedPart) {
    // Elastic line with friction: the grounded part stretches by the integral of T/EA along it,
    // T falling linearly from H to H - mu w Lg (MAP++/MoorPy closed form).
    const double L = 2000, V = 9.0e5, H = 6.0e5, mu = 0.2;
    const double Lg = L - V / chain_w;
    const double Ta = H - mu * chain_w * Lg;
    ASSERT_GT(Ta, 0.0);
    const auto base = grounded_closed_form(L, chain_w, chain_EA, H, V);
    const double x = base.x - H * Lg / chain_EA + Lg * 0.5 * (H + Ta) / chain_EA;
    const auto s = solve_line_ends(single(L, chain_w, chain_EA, true, mu), {x, 0.0, base.z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.anchor_tension, Ta, solve_rtol, 0.0));
}

TEST(Catenary, TensionGivenAndEndsGivenAgree) {
    const auto line = single(2000, chain_w, chain_EA, true, 1.0);
    for (const double T : {1.0e6, 1.5e6, 3.0e6, 6.0e6}) {
        const auto a = solve_line_tension(line, T, 20.0, 420.0);
        ASSERT_TRUE(a.ok()) << a.message;
        EXPECT_TRUE(is_close(a.fairlead_tension, T, 1e-9, 0.0));
        EXPECT_TRUE(is_close(a.vertical_span, 400.0, 0.0, 1e-6));
        const auto b = solve_line_ends(line, {a.horizontal_distance, 20.0, 420.0});
        ASSERT_TRUE(b.ok()) << b.message;
        EXPECT_TRUE(is_close(b.fairlead_tension, T, 1e-7, 0.0)) << "T " << T;
        EXPECT_TRUE(is_close(b.anchor_tension, a.anchor_tension, 1e-6, 1.0)) << "T " << T;
    }
}

TEST(Catenary, StiffnessMatchesFiniteDifferences) {
    const auto line = single(2000, chain_w, chain_EA, true, 1.0);
    const LineEnds ends{1800.0, 20.0, 420.0};
    const auto s = solve_line_ends(line, ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const double dx = 1e-3; // [m]: small against the line's curvature, large against round-off
    const auto xp = solve_line_ends(line, {ends.horizontal_distance + dx, 20.0, 420.0});
    const auto xm = solve_line_ends(line, {ends.horizontal_distance - dx, 20.0, 420.0});
    const auto zp = solve_line_ends(line, {ends.horizontal_distance, 20.0 - dx, 420.0});
    const auto zm = solve_line_ends(line, {ends.horizontal_distance, 20.0 + dx, 420.0});
    const double dH_dx = (xp.fairlead_horizontal - xm.fairlead_horizontal) / (2 * dx);
    const double dV_dx = (xp.fairlead_vertical - xm.fairlead_vertical) / (2 * dx);
    const double dH_dz = (zp.fairlead_horizontal - zm.fairlead_horizontal) / (2 * dx);
    const double dV_dz = (zp.fairlead_vertical - zm.fairlead_vertical) / (2 * dx);
    // Central differences: truncation ~ dx^2 * third derivative, far below 1e-5 relative here.
    EXPECT_TRUE(is_close(s.stiffness(0, 0), dH_dx, 1e-5, 0.0));
    EXPECT_TRUE(is_close(s.stiffness(1, 0), dV_dx, 1e-5, 0.0));
    EXPECT_TRUE(is_close(s.stiffness(0, 1), dH_dz, 1e-5, 0.0));
    EXPECT_TRUE(is_close(s.stiffness(1, 1), dV_dz, 1e-5, 0.0));
}

TEST(Catenary, IdenticalSegmentsEqualOneSegment) {
    const auto one = single(2000, chain_w, chain_EA, true, 0.8);
    LineModel three = one;
    three.segments = {chain_segment(500, chain_w, chain_EA),
                      chain_segment(700, chain_w, chain_EA),
                      chain_segment(800, chain_w, chain_EA)};
    const LineEnds ends{1750.0, 20.0, 420.0};
    const auto a = solve_line_ends(one, ends);
    const auto b = solve_line_ends(three, ends);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
    EXPECT_TRUE(is_close(b.fairlead_horizontal, a.fairlead_horizontal, 1e-8, 0.0));
    EXPECT_TRUE(is_close(b.fairlead_vertical, a.fairlead_vertical, 1e-8, 0.0));
    EXPECT_TRUE(is_close(b.anchor_tension, a.anchor_tension, 1e-7, 1e-3));
    EXPECT_TRUE(is_close(b.length_on_seabed, a.length_on_seabed, 1e-8, 1e-9));
}

TEST(Catenary, VerticalHangingLine) {
    // A line hanging straight down, fully suspended: fairlead tension = weight + the stretch
    // makes the length reach the depth: V = w L, and depth reached = L + w L^2 / (2 EA).
    const double L = 300, EA = 2.0e8;
    const auto line = single(L, chain_w, EA, false);
    const double reach = L + chain_w * L * L / (2 * EA);
    const auto s = solve_line_ends(line, {0.0, 10.0, 10.0 + reach});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_vertical, chain_w * L, 1e-6, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_horizontal, 0.0, 0.0, 1e-3 * chain_w * L));
}

TEST(Catenary, LeastTensionIsTheHangingLine) {
    // Flat seabed, inextensible: hanging straight down, T_min = w h and the rest lies on the
    // seabed, so the anchor is L - h away.
    const double L = 1000, h = 400;
    const auto line = single(L, chain_w, inextensible, true, 1.0);
    const auto s = solve_hanging_line(line, 0.0, h);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_tension, chain_w * h, 1e-6, 0.0));
    EXPECT_TRUE(is_close(s.horizontal_distance, L - h, 1e-6, 1e-6));
    const auto below = solve_line_tension(line, 0.9 * chain_w * h, 0.0, h);
    EXPECT_EQ(below.status, SolveStatus::no_bracket);
    EXPECT_NE(below.message.find("least possible tension"), std::string::npos) << below.message;
}

TEST(Catenary, TautLineStretchesAlongTheChord) {
    // Weightless taut line: straight, tension EA (chord/L - 1).
    const double L = 500, EA = 1.0e8;
    auto line = single(L, 0.0, EA, false);
    const double X = 300, Z = 420; // chord 516.14 m > L
    const double chord = std::hypot(X, Z);
    const auto s = solve_line_ends(line, {X, 0.0, Z});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(is_close(s.fairlead_tension, EA * (chord / L - 1), 1e-8, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_horizontal / s.fairlead_vertical, X / Z, 1e-8, 0.0));
}

TEST(Catenary, JointTensionStepsByBuoyForce) {
    LineModel line;
    line.segments = {chain_segment(800, chain_w, chain_EA),
                     chain_segment(400, 400.0, 3.0e8),
                     chain_segment(300, chain_w, chain_EA)};
    Buoy buoy;
    buoy.number = 1;
    const double B = 2.0e5; // 200 kN net buoyancy at the joint of segments 1 and 2
    buoy.force = {{0.0, -B}};
    line.segments[1].load = buoy;
    line.friction = 1.0;
    const auto s = solve_line_ends(line, {1250.0, 20.0, 420.0});
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(s.regime, LineRegime::touchdown);
    ASSERT_EQ(s.touchdown_segment, 1); // the buoy joint is suspended
    ASSERT_EQ(s.joint_tensions.size(), 2u);
    const double H = s.fairlead_horizontal;
    const double V_above = s.fairlead_vertical - chain_w * 300 - 400.0 * 400;
    // Above the buoy the line carries V; below it V + B (the buoy lifts the lower line).
    EXPECT_TRUE(is_close(s.joint_tensions[0], std::hypot(H, V_above), 1e-12, 0.0));
    EXPECT_TRUE(is_close(s.joint_tensions_below[0], std::hypot(H, V_above + B), 1e-12, 0.0));
    EXPECT_TRUE(is_close(
        s.joint_tensions[1], std::hypot(H, s.fairlead_vertical - chain_w * 300), 1e-12, 0.0));
}

TEST(Catenary, ClumpOnTheSeabed) {
    LineModel line;
    line.segments = {chain_segment(1000, chain_w, chain_EA),
                     chain_segment(1000, chain_w, chain_EA)};
    Buoy clump;
    clump.number = 1;
    const double F = 1.0e6; // 1000 kN clump weight at the joint
    clump.force = {{0.0, F}};
    line.segments[1].load = clump;
    line.friction = 0.5;
    // The clump rests on the seabed while the upper segment alone spans up to the fairlead.
    const auto s = solve_line_ends(line, {1700.0, 20.0, 420.0});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::touchdown);
    EXPECT_GE(s.length_on_seabed, 1000.0);
    // On the seabed the clump adds friction mu F to the tension drop towards the anchor.
    const double H = s.fairlead_horizontal;
    const double grounded_top = 2000.0 - s.fairlead_vertical / chain_w - 1000.0;
    const double at_joint = H - 0.5 * chain_w * std::max(grounded_top, 0.0);
    EXPECT_TRUE(is_close(s.joint_tensions_below[0], std::max(0.0, at_joint - 0.5 * F), 1e-9, 1e-6));
}

TEST(Catenary, ClumpAtTheTouchdownRestsWithWhatTheLineDoesNotLift) {
    // The touchdown at a clump whose upper segment lifts part of it: V_b = V - w L2 at the
    // segment's lower end, 0 < V_b < F. The seabed carries F - V_b, friction acts on that, and
    // the grounded segment's tension falls linearly from H - mu (F - V_b).
    const double L1 = 1000, L2 = 600, F = 4.0e5, mu = 0.2, H = 5.0e5, V_b = 1.5e5;
    const double V = V_b + chain_w * L2;
    const auto upper = suspended_closed_form(L2, chain_w, chain_EA, H, V);
    const double below_clump = H - mu * (F - V_b);
    const double at_anchor = below_clump - mu * chain_w * L1;
    ASSERT_GT(at_anchor, 0.0);
    const double grounded = L1 * (1.0 + 0.5 * (below_clump + at_anchor) / chain_EA);
    LineModel line;
    line.segments = {chain_segment(L1, chain_w, chain_EA), chain_segment(L2, chain_w, chain_EA)};
    Buoy clump;
    clump.number = 1;
    clump.force = {{0.0, F}};
    line.segments[1].load = clump;
    line.friction = mu;
    const LineEnds ends{upper.x + grounded, 20.0, 20.0 + upper.z};
    const auto s = solve_line_ends(line, ends);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::touchdown);
    EXPECT_EQ(s.touchdown_segment, 1);
    EXPECT_TRUE(is_close(s.fairlead_horizontal, H, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.fairlead_vertical, V, solve_rtol, 0.0));
    ASSERT_EQ(s.joint_tensions_below.size(), 1u);
    EXPECT_TRUE(is_close(s.joint_tensions[0], std::hypot(H, V_b), solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.joint_tensions_below[0], below_clump, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.anchor_tension, at_anchor, solve_rtol, 0.0));
    EXPECT_TRUE(is_close(s.length_on_seabed, grounded, solve_rtol, 0.0));
    const auto profile = line_profile(line, ends, s);
    ASSERT_FALSE(profile.empty());
    EXPECT_TRUE(is_close(profile.front().tension, at_anchor, solve_rtol, 0.0));
}

TEST(Catenary, SlackLineHangsStraightDown) {
    // Anchor closer than L - h: the line hangs vertically, the surplus folds on the seabed.
    const auto line = single(2000, chain_w, inextensible, true, 1.0);
    const auto s = solve_line_ends(line, {1000.0, 20.0, 420.0});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.regime, LineRegime::slack);
    EXPECT_TRUE(is_close(s.fairlead_tension, chain_w * 400, 1e-6, 0.0));
    EXPECT_DOUBLE_EQ(s.horizontal_distance, 1000.0);
}

TEST(Catenary, JustBeyondHangingDistanceConverges) {
    const auto line = single(2000, chain_w, chain_EA, true, 1.0);
    const auto hanging = solve_hanging_line(line, 20.0, 420.0);
    ASSERT_TRUE(hanging.ok());
    for (const double extra : {1e-6, 1e-3, 0.1, 1.0}) {
        const auto s = solve_line_ends(line, {hanging.horizontal_distance + extra, 20.0, 420.0});
        ASSERT_TRUE(s.ok()) << s.message;
        EXPECT_GT(s.fairlead_tension, hanging.fairlead_tension * (1 - 1e-9)) << extra;
    }
}

TEST(Catenary, NonConvergenceIsReportedWithNumbers) {
    const auto line = single(2000, chain_w, chain_EA);
    const auto s = solve_line_ends(
        line, {1900.0, 20.0, 420.0}, {.max_newton_iterations = 1, .max_bracket_iterations = 1});
    if (!s.ok()) {
        EXPECT_NE(s.message.find("closure error"), std::string::npos) << s.message;
        EXPECT_THROW((void)require_converged(s, 7), ConvergenceError);
    }
    const auto bad = solve_line_ends(line, {-5.0, 20.0, 420.0});
    EXPECT_EQ(bad.status, SolveStatus::invalid_input);
}

TEST(Catenary, ConvergedMeansWithinTheClosureTolerance) {
    // Newton off, so the bracketing fallback alone solves, stopped after 1, 2, ... iterations:
    // some stops land close to the anchor but not within the tolerance (here 1e-8 of the
    // length, 20 um). Converged must mean within it, whatever the method; otherwise the
    // solve fails with its numbers.
    const auto line = single(2000, chain_w, chain_EA, true, 1.0);
    const double tolerance = 1e-8;
    for (int cap = 1; cap <= 30; ++cap) {
        const CatenaryOptions options{.closure_tolerance = tolerance,
                                      .max_newton_iterations = 0,
                                      .max_bracket_iterations = cap};
        const auto s = solve_line_ends(line, {1800.0, 20.0, 420.0}, options);
        if (s.ok()) {
            EXPECT_LE(s.residual, tolerance * 2000.0) << "cap " << cap;
        } else {
            EXPECT_GT(s.residual, tolerance * 2000.0) << "cap " << cap;
            EXPECT_NE(s.message.find("closure error"), std::string::npos) << s.message;
        }
    }
    const auto enough = solve_line_ends(
        line, {1800.0, 20.0, 420.0}, {.closure_tolerance = tolerance, .max_newton_iterations = 0});
    ASSERT_TRUE(enough.ok()) << enough.message;
    EXPECT_EQ(enough.method, LineMethod::bracketing);
    EXPECT_LE(enough.residual, tolerance * 2000.0);
    for (const double bad : {0.0, -1e-10, std::nan("")}) {
        const auto refused =
            solve_line_ends(line, {1800.0, 20.0, 420.0}, {.closure_tolerance = bad});
        EXPECT_EQ(refused.status, SolveStatus::invalid_input) << bad;
        EXPECT_NE(refused.message.find("closure_tolerance"), std::string::npos) << refused.message;
    }
}

TEST(Catenary, ProfileEndsAtBothEnds) {
    const auto line = single(2000, chain_w, chain_EA, true, 1.0);
    const LineEnds ends{1800.0, 20.0, 420.0};
    const auto s = solve_line_ends(line, ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const auto profile = line_profile(line, ends, s);
    ASSERT_GE(profile.size(), 10u);
    EXPECT_TRUE(is_close(profile.front().x, 0.0, 0.0, 1e-6));
    EXPECT_TRUE(is_close(profile.front().depth, 420.0, 0.0, 1e-6));
    EXPECT_TRUE(is_close(profile.back().x, 1800.0, 0.0, 1e-6));
    EXPECT_TRUE(is_close(profile.back().depth, 20.0, 0.0, 1e-6));
    EXPECT_TRUE(is_close(profile.front().tension, s.anchor_tension, 1e-6, 1.0));
}

} // namespace
} // namespace hawser::line

namespace hawser::line {
namespace {

TEST(Catenary, NewtonStartChangesTheIterationsNotTheAnswer) {
    const LineModel m = single(2000.0, 1350.0, 6.0e8);
    const LineEnds ends{1760.0, 20.0, 420.0};
    const LineSolution plain = solve_line_ends(m, ends);
    ASSERT_TRUE(plain.ok()) << plain.message;
    // From the solution at ends 5 cm further out (a time step away).
    const LineSolution near = solve_line_ends(m, {1760.05, 20.0, 420.0});
    const LineSolution warm =
        solve_line_ends(m, ends, {}, Vec2(near.fairlead_horizontal, near.fairlead_vertical));
    ASSERT_TRUE(warm.ok()) << warm.message;
    EXPECT_LE(warm.iterations, plain.iterations);
    EXPECT_TRUE(is_close(warm.fairlead_tension, plain.fairlead_tension, solve_rtol, 0.0));
    // A start far off (100 times the tension) or unusable (H <= 0, V below the seabed tangent)
    // still finds the same line.
    for (const Vec2& start : {Vec2(100.0 * plain.fairlead_horizontal, plain.fairlead_vertical),
                              Vec2(-1.0, 1.0e5),
                              Vec2(1.0e5, -1.0e5)}) {
        const LineSolution s = solve_line_ends(m, ends, {}, start);
        ASSERT_TRUE(s.ok()) << s.message;
        EXPECT_TRUE(is_close(s.fairlead_tension, plain.fairlead_tension, solve_rtol, 0.0));
    }
}

} // namespace
} // namespace hawser::line

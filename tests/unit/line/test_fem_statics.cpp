// The finite-element statics of a line (line/fem_statics.hpp) against the catenary where both
// hold (no current: the same physics, the FEM's bars and lumped loads against the exact
// integration), and against closed forms where only the FEM applies.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"
#include "hawser/line/fem_statics.hpp"

#include "support/close.hpp"
#include "support/sam_line.hpp"

namespace hawser::line {
namespace {

using test::is_close;

/// The example's chain-wire-chain line without seabed friction (the FEM has none, as the manual
/// says of LINPTY 3), meshed with bars of at most `element` metres.
LineModel example_model(double element) {
    LineCharacteristic c = test::example_sam_characteristic();
    c.friction = 0.0;
    for (auto& s : c.segments)
        s.elements = static_cast<int>(std::ceil(s.length / element));
    return make_line_model(c, {});
}

/// The line in still water with both ends given.
FemStaticSolution still_water(const LineModel& model, const LineEnds& ends) {
    FemLineInput input;
    input.model = &model;
    input.ends = ends;
    return solve_fem_line(input);
}

/// FEM and CAT agree: fairlead tension, H and V to 0.1 % of the tension (the bars' lumped
/// weight moves the touchdown by at most half an element, 1 m of chain: 1.4 kN of ~1 MN), and
/// every node within 0.1 m of the catenary's point at the same unstretched arc length.
void expect_agreement(const LineModel& model, const LineEnds& ends) {
    const LineSolution cat = solve_line_ends(model, ends);
    ASSERT_TRUE(cat.ok()) << cat.message;
    const FemStaticSolution fem = still_water(model, ends);
    ASSERT_TRUE(fem.ok()) << fem.message;
    // Where the seabed carries the line, Newton moved the catenary's shape it starts from: the
    // seabed's support needs the nodes 1 mm into it. (A suspended catenary sampled at the nodes
    // already balances the bars' lumped weight to the tolerance.)
    if (fem.nodes_on_seabed > 0) {
        EXPECT_GE(fem.iterations, 1);
    }
    const double T = cat.fairlead_tension;
    EXPECT_TRUE(is_close(fem.fairlead_tension, T, 1e-3, 0.0)) << fem.fairlead_tension << " " << T;
    // The force on the vessel points towards the anchor (-x) and down (-z).
    EXPECT_TRUE(is_close(-fem.fairlead_force.x(), cat.fairlead_horizontal, 0.0, 1e-3 * T));
    EXPECT_TRUE(is_close(-fem.fairlead_force.z(), cat.fairlead_vertical, 0.0, 1e-3 * T));
    EXPECT_NEAR(fem.fairlead_force.y(), 0.0, 1e-9 * T);
    EXPECT_TRUE(is_close(fem.anchor_tension, cat.anchor_tension, 0.0, 1e-3 * T));
    const auto profile = line_profile(model, ends, cat);
    std::size_t j = 0;
    double worst = 0.0;
    for (const FemNode& node : fem.nodes) {
        while (j + 1 < profile.size() && profile[j].arc_length < node.arc_length - 1e-9)
            ++j;
        const ProfilePoint& p = profile[j];
        if (std::abs(p.arc_length - node.arc_length) > 1e-6) continue; // the touchdown point
        const double dz = node.position.z() - (ends.anchor_depth - p.depth);
        worst = std::max(worst, std::hypot(node.position.x() - p.x, dz));
    }
    EXPECT_LT(worst, 0.1);
}

TEST(FemStatics, EqualsTheCatenaryOverTheExampleLinesRegimes) {
    const LineModel model = example_model(2.0);
    // From most of the line on the seabed to the whole line lifted off it.
    for (const double tension : {0.4e6, 0.8e6, 1.25e6, 2.5e6, 4.0e6}) {
        SCOPED_TRACE(tension);
        expect_agreement(model, test::ends_at_tension(model, tension));
    }
}

TEST(FemStatics, EqualsTheCatenaryForATautSingleSegment) {
    LineModel model;
    CatenarySegment s;
    s.length = 500.0;
    s.w = 800.0;
    s.elasticity = Elasticity::linear(6.0e8);
    s.elements = 250;
    model.segments = {s};
    model.seabed_contact = false;
    expect_agreement(model, {420.0, 20.0, 300.0});
}

TEST(FemStatics, EqualsTheCatenaryWithAClumpWeightAtAJoint) {
    LineModel model = example_model(2.0);
    Buoy clump;
    clump.number = 1;
    clump.force = {{0.0, 1.0e5}}; // 100 kN down
    model.segments[1].load = clump;
    const LineEnds ends = test::ends_at_tension(model, 1.5e6);
    expect_agreement(model, ends);
}

TEST(FemStatics, AFairleadOffsetSidewaysKeepsTheLineInItsVerticalPlane) {
    const LineModel model = example_model(4.0);
    const LineEnds plane = test::ends_at_tension(model, 1.25e6);
    // The same reach turned by 30 degrees about the anchor.
    FemLineInput input;
    input.model = &model;
    input.ends = plane;
    input.ends.horizontal_distance = plane.horizontal_distance * std::cos(std::numbers::pi / 6);
    input.transverse_offset = plane.horizontal_distance * std::sin(std::numbers::pi / 6);
    const FemStaticSolution turned = solve_fem_line(input);
    ASSERT_TRUE(turned.ok()) << turned.message;
    input.ends = plane;
    input.transverse_offset = 0.0;
    const FemStaticSolution straight = solve_fem_line(input);
    ASSERT_TRUE(straight.ok()) << straight.message;
    // Rotation about the vertical through the anchor: the same tension to rounding.
    EXPECT_TRUE(is_close(turned.fairlead_tension, straight.fairlead_tension, 1e-9, 0.0));
    const double tan_a = std::tan(std::numbers::pi / 6);
    for (const FemNode& n : turned.nodes)
        EXPECT_NEAR(n.position.y(), n.position.x() * tan_a, 1e-6);
}

TEST(FemStatics, ACrossCurrentOnATautLineLoadsEachEndWithHalfItsDrag) {
    // A light taut line, 200 m from (0, 0, 0) to (200, 0, 0) at 1 MN, in a uniform current of
    // 1 m/s across it (+y): the uniform normal drag q = 1/2 rho D CDN U^2 = 61.5 N/m bows the
    // line by q L^2 / (8 T) = 0.31 m, so the load stays normal to within 6e-3 rad and each end
    // takes q L / 2 sideways (a string under uniform load). Its weight (1 N/m) is negligible.
    LineModel model;
    CatenarySegment s;
    s.length = 200.0 / (1.0 + 1.0e6 / 1.0e9); // stretched to 200 m at 1 MN
    s.w = 1.0;
    s.elasticity = Elasticity::linear(1.0e9);
    s.elements = 100;
    model.segments = {s};
    model.seabed_contact = false;
    FemLineInput input;
    input.model = &model;
    input.ends = {200.0, 100.0, 100.0};
    input.drag = {{0.1, 1.2, 0.0}};
    input.current = [](double) { return Vec3(0.0, 1.0, 0.0); };
    const FemStaticSolution fem = solve_fem_line(input);
    ASSERT_TRUE(fem.ok()) << fem.message;
    const double q = 0.5 * constants::sea_water_density * 0.1 * 1.2;
    const double half = 0.5 * q * 200.0;
    // Small-deflection theory errs by the bow's slope squared, 4e-5; the bars' lumping by
    // nothing for a uniform load. 1e-3 covers both.
    EXPECT_TRUE(is_close(fem.fairlead_force.y(), half, 1e-3, 0.0)) << fem.fairlead_force.y();
    EXPECT_TRUE(is_close(fem.anchor_force.y(), half, 1e-3, 0.0)) << fem.anchor_force.y();
    const double bow = fem.nodes[fem.nodes.size() / 2].position.y();
    EXPECT_TRUE(is_close(bow, q * 200.0 * 200.0 / (8.0 * 1.0e6), 2e-2, 0.0)) << bow;
}

TEST(FemStatics, TheFairleadStiffnessIsTheCatenarysInItsPlaneAndThePendulumsAcross) {
    const LineModel model = example_model(2.0);
    for (const double tension : {0.8e6, 2.5e6}) {
        SCOPED_TRACE(tension);
        const LineEnds ends = test::ends_at_tension(model, tension);
        const LineSolution cat = solve_line_ends(model, ends);
        ASSERT_TRUE(cat.ok()) << cat.message;
        const FemStaticSolution fem = still_water(model, ends);
        ASSERT_TRUE(fem.ok()) << fem.message;
        const Mat3& K = fem.fairlead_stiffness;
        // In the plane, [[dH/dx, dH/dz], [dV/dx, dV/dz]] of the exact line: the chain lifted
        // off the seabed makes the stiffness, and the bars lift it in steps of an element (2 m
        // of 1800): 0.2 % at 0.8 MN; 0.5 % of the largest term allowed.
        const double scale = cat.stiffness.cwiseAbs().maxCoeff();
        EXPECT_NEAR(K(0, 0), cat.stiffness(0, 0), 5e-3 * scale);
        EXPECT_NEAR(K(0, 2), cat.stiffness(0, 1), 5e-3 * scale);
        EXPECT_NEAR(K(2, 0), cat.stiffness(1, 0), 5e-3 * scale);
        EXPECT_NEAR(K(2, 2), cat.stiffness(1, 1), 5e-3 * scale);
        // Across, the line swings about the vertical through the anchor: H / x, exactly for
        // the plane shape (the bars' H to 0.1 %).
        EXPECT_TRUE(
            is_close(K(1, 1), cat.fairlead_horizontal / ends.horizontal_distance, 2e-3, 0.0))
            << K(1, 1);
        EXPECT_NEAR(K(0, 1), 0.0, 1e-6 * scale);
        EXPECT_NEAR(K(1, 0), 0.0, 1e-6 * scale);
    }
}

TEST(FemStatics, TheTensionAtAStrainInvertsTheStrainLaw) {
    // A three-piece curve (stress on a 0.01 m^2 area): its breaks at 200 and 500 kN.
    const Elasticity curve =
        Elasticity::from_stress_strain({{2.0e7, 0.004}, {5.0e7, 0.008}, {9.0e7, 0.011}}, 0.01);
    for (const double T : {0.0, 1.0e5, 2.0e5, 3.5e5, 5.0e5, 8.0e5, 1.2e6}) {
        // Two round-offs of the piece's linear law.
        EXPECT_TRUE(is_close(curve.tension(curve.strain(T)), T, 1e-12, 1e-6)) << T;
    }
    // Below zero strain the first piece goes on: 200 kN per 0.4 % of strain.
    EXPECT_TRUE(is_close(curve.tension(-0.002), -1.0e5, 1e-12, 0.0));
    EXPECT_TRUE(is_close(Elasticity::linear(6.0e8).tension(1.0e-3), 6.0e5, 1e-14, 0.0));
}

/// The line of tests/validation/fem_cross_current/reference.py: one suspended segment (no
/// seabed) of 500 m, w = 800 N/m, EA = 6e8 N, between the anchor and (400, 0, 250) m, in a
/// uniform 1.5 m/s current across its plane (+y), DIA 0.1 m, CDN 1.2, CDL 0.3.
LineModel validation_model(int elements) {
    LineModel model;
    CatenarySegment s;
    s.length = 500.0;
    s.w = 800.0;
    s.elasticity = Elasticity::linear(6.0e8);
    s.elements = elements;
    model.segments = {s};
    model.seabed_contact = false;
    return model;
}

FemLineInput validation_input(const LineModel& model) {
    FemLineInput input;
    input.model = &model;
    input.ends = {400.0, 250.0, 500.0};
    input.drag = {{0.1, 1.2, 0.3}};
    input.current = [](double) { return Vec3(0.0, 1.5, 0.0); };
    return input;
}

TEST(FemStatics, TheOutOfPlaneTopForceConvergesToTheContinuousLine) {
    // The continuous line's force on the vessel, by shooting with scipy at rtol 1e-12
    // (tests/validation/fem_cross_current/reference.txt): closed to 1.4e-9 m, so exact here.
    const Vec3 reference(-232764.826845, 38246.852821, -366861.361296);
    std::vector<double> errors;
    for (const int n : {25, 50, 100, 200}) {
        const LineModel model = validation_model(n);
        const FemStaticSolution fem = solve_fem_line(validation_input(model));
        ASSERT_TRUE(fem.ok()) << fem.message;
        errors.push_back((fem.fairlead_force - reference).norm());
    }
    // Bars with their loads lumped at the nodes err by O(h^2): each halving of the bars divides
    // the error by 4 (3..5 allows for the next order, h^4, still a few per cent at 20 m bars).
    for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
        const double ratio = errors[k] / errors[k + 1];
        EXPECT_GT(ratio, 3.0) << k << ": " << errors[k] << " " << errors[k + 1];
        EXPECT_LT(ratio, 5.0) << k << ": " << errors[k] << " " << errors[k + 1];
    }
    // With 2.5 m bars the out-of-plane force is the continuous line's to 1e-4 of the tension
    // (the convergence above puts the error at some 1e-5).
    EXPECT_LT(errors.back(), 1e-4 * reference.norm()) << errors.back();
}

TEST(FemStatics, TheTensionGivenProblemReturnsTheEndsOfTheEndsGivenOne) {
    const LineModel model = example_model(4.0);
    const LineEnds plane = test::ends_at_tension(model, 1.25e6);
    std::vector<FemSegmentDrag> drag;
    for (const auto& s : test::example_sam_characteristic().segments)
        drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
    for (const bool current : {false, true}) {
        SCOPED_TRACE(current);
        FemLineInput input;
        input.model = &model;
        input.ends = plane;
        input.ends.horizontal_distance += 15.0; // not the catenary's distance
        if (current) {
            input.drag = drag;
            // 0.8 m/s going 30 degrees off the plane, fading below 200 m.
            input.current = [](double depth) {
                const double f = std::max(0.0, 1.0 - depth / 200.0);
                return Vec3(0.8 * f * std::cos(0.5), 0.8 * f * std::sin(0.5), 0.0);
            };
        }
        const FemStaticSolution ends_given = solve_fem_line(input);
        ASSERT_TRUE(ends_given.ok()) << ends_given.message;
        FemLineInput asked = input;
        asked.ends.horizontal_distance = 0.0; // the answer
        const FemStaticSolution tension_given =
            solve_fem_line_tension(asked, ends_given.fairlead_tension);
        ASSERT_TRUE(tension_given.ok()) << tension_given.message;
        // The tension is met to 1e-9 of itself; through dT/dx (~1e4 N/m at 1.3 MN) that leaves
        // 1e-7 m of distance, and the force differs by the node balance's 1e-9.
        EXPECT_NEAR(tension_given.nodes.back().position.x(), input.ends.horizontal_distance, 1e-5);
        EXPECT_TRUE(
            is_close(tension_given.fairlead_tension, ends_given.fairlead_tension, 1e-8, 0.0));
        EXPECT_LT((tension_given.fairlead_force - ends_given.fairlead_force).norm(),
                  1e-7 * ends_given.fairlead_tension);
    }
}

TEST(FemStatics, ATensionBelowTheHangingLinesFailsWithALocatedMessage) {
    const LineModel model = example_model(20.0);
    FemLineInput input;
    input.model = &model;
    input.ends = test::ends_at_tension(model, 1.25e6);
    // The line hanging straight down from 20 m weighs far more than 1 kN at its top.
    const FemStaticSolution s = solve_fem_line_tension(input, 1.0e3);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message.find("tension given"), std::string::npos) << s.message;
    EXPECT_THROW((void)solve_fem_line_tension(input, -1.0), InputError);
}

/// 2000 m of chain (1350 N/m, EA 6e8 N) on a frictionless seabed, fairlead 20 m and anchor
/// 420 m deep, in bars of `bar` metres.
LineModel long_chain(double bar) {
    LineModel model;
    CatenarySegment s;
    s.length = 2000.0;
    s.w = 1350.0;
    s.elasticity = Elasticity::linear(6.0e8);
    s.elements = static_cast<int>(std::ceil(s.length / bar));
    model.segments = {s};
    model.seabed_contact = true;
    return model;
}

TEST(FemStatics, CoarseBarsBalanceOverTheWholeTouchdownRegime) {
    // From 1610 m (all but the hanging 400 m on the seabed) to nearly taut, with bars of 20 and
    // 40 m: the nodes near the touchdown come on and off the seabed as Newton goes, which the
    // smoothed contact lets it do.
    for (const double bar : {20.0, 40.0}) {
        const LineModel model = long_chain(bar);
        for (const double x : {1610.0, 1650.0, 1700.0, 1750.0, 1800.0, 1850.0, 1915.0, 1960.0}) {
            SCOPED_TRACE(testing::Message() << bar << " m bars at " << x << " m");
            const LineEnds ends{x, 20.0, 420.0};
            const LineSolution cat = solve_line_ends(model, ends);
            ASSERT_TRUE(cat.ok()) << cat.message;
            const FemStaticSolution fem = still_water(model, ends);
            ASSERT_TRUE(fem.ok()) << fem.message;
            // The lumped weight moves the touchdown by up to half a bar: that much chain's
            // weight is the FEM's departure from the catenary's top tension.
            EXPECT_TRUE(
                is_close(fem.fairlead_tension, cat.fairlead_tension, 0.0, 0.5 * 1350.0 * bar))
                << fem.fairlead_tension << " " << cat.fairlead_tension;
        }
    }
}

TEST(FemStatics, ASlackLineSaysSoInsteadOfIterating) {
    // 1500 m apart: the line hangs 400 m straight down and 1600 m would lie on 1500 m of
    // seabed; the surplus is folded, which bars on a frictionless seabed cannot hold.
    const LineModel model = long_chain(20.0);
    const LineSolution cat = solve_line_ends(model, {1500.0, 20.0, 420.0});
    ASSERT_TRUE(cat.ok());
    ASSERT_EQ(cat.regime, LineRegime::slack);
    const FemStaticSolution fem = still_water(model, {1500.0, 20.0, 420.0});
    EXPECT_EQ(fem.status, SolveStatus::invalid_input);
    EXPECT_EQ(fem.iterations, 0);
    EXPECT_NE(fem.message.find("slack"), std::string::npos) << fem.message;
}

TEST(FemStatics, AStartFromANearbySolutionGivesTheSameAnswerInFewerIterations) {
    const LineModel model = validation_model(100);
    FemLineInput input = validation_input(model);
    const FemStaticSolution first = solve_fem_line(input);
    ASSERT_TRUE(first.ok()) << first.message;
    input.ends.horizontal_distance += 3.0;
    input.transverse_offset = -2.0;
    const FemStaticSolution cold = solve_fem_line(input);
    input.start = &first;
    const FemStaticSolution warm = solve_fem_line(input);
    ASSERT_TRUE(cold.ok()) << cold.message;
    ASSERT_TRUE(warm.ok()) << warm.message;
    // Both balance the nodes to 1e-9 of the tension: forces alike to a few times that.
    EXPECT_LT((warm.fairlead_force - cold.fairlead_force).norm(), 1e-7 * cold.fairlead_tension);
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_EQ(warm.load_levels, 1);
}

TEST(FemStatics, TheFairleadStiffnessIsTheDifferenceOfTheForceInACurrent) {
    // The suspended line in the cross current, and the example's line (partly on the seabed) in
    // a current going 30 degrees off its plane.
    const LineModel suspended = validation_model(100);
    const LineModel grounded = example_model(4.0);
    std::vector<FemSegmentDrag> drag;
    for (const auto& s : test::example_sam_characteristic().segments)
        drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
    FemLineInput a = validation_input(suspended);
    FemLineInput b;
    b.model = &grounded;
    b.ends = test::ends_at_tension(grounded, 2.0e6);
    b.drag = drag;
    b.current = [](double) { return Vec3(0.5 * std::cos(0.5), 0.5 * std::sin(0.5), 0.0); };
    for (FemLineInput* input : {&a, &b}) {
        const FemStaticSolution at = solve_fem_line(*input);
        ASSERT_TRUE(at.ok()) << at.message;
        // Central differences with 1 cm steps: the truncation (h^2 of the third derivative) is
        // far below the node balance's noise, 1e-9 of the tension over 2 cm (some 0.1 N/m).
        constexpr double h = 0.01;
        Mat3 K = Mat3::Zero();
        for (int c = 0; c < 3; ++c) {
            FemLineInput plus = *input, minus = *input;
            const Vec3 step = h * Vec3::Unit(c);
            plus.ends.horizontal_distance += step.x();
            minus.ends.horizontal_distance -= step.x();
            plus.transverse_offset += step.y();
            minus.transverse_offset -= step.y();
            plus.ends.fairlead_depth -= step.z(); // z up: the fairlead rises
            minus.ends.fairlead_depth += step.z();
            plus.start = minus.start = &at;
            const FemStaticSolution p = solve_fem_line(plus);
            const FemStaticSolution m = solve_fem_line(minus);
            ASSERT_TRUE(p.ok() && m.ok()) << p.message << m.message;
            K.col(c) = -(p.fairlead_force - m.fairlead_force) / (2.0 * h);
        }
        // 0.5 % of the largest term: on the seabed a node entering or leaving contact within
        // the step changes the force by its contact spring's share (the seabed's 1 mm
        // penetration), which the tangent at the solution does not see.
        const double scale = K.cwiseAbs().maxCoeff();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(at.fairlead_stiffness(i, j), K(i, j), 5e-3 * scale)
                    << i << " " << j << (input == &a ? " suspended" : " grounded");
    }
}

TEST(FemStatics, TheCatenaryQuantitiesOfAFiniteElementSolution) {
    const LineModel model = example_model(2.0);
    const LineEnds ends = test::ends_at_tension(model, 1.25e6);
    const LineSolution cat = solve_line_ends(model, ends);
    const FemStaticSolution fem = still_water(model, ends);
    ASSERT_TRUE(cat.ok() && fem.ok());
    const LineSolution s = fem_line_solution(model, ends, 0.0, fem);
    EXPECT_EQ(s.method, LineMethod::finite_element);
    EXPECT_EQ(s.regime, LineRegime::touchdown);
    EXPECT_EQ(s.touchdown_segment, cat.touchdown_segment);
    // Tensions within 0.1 % of the fairlead tension (as above); lengths within two bars (4 m)
    // of 1800 m, the touchdown moved by the lumping.
    const double T = cat.fairlead_tension;
    EXPECT_NEAR(s.fairlead_horizontal, cat.fairlead_horizontal, 1e-3 * T);
    EXPECT_NEAR(s.fairlead_vertical, cat.fairlead_vertical, 1e-3 * T);
    EXPECT_NEAR(s.fairlead_transverse, 0.0, 1e-9 * T);
    EXPECT_NEAR(s.suspended_length, cat.suspended_length, 4.0);
    EXPECT_NEAR(s.length_on_seabed, cat.length_on_seabed, 4.0);
    ASSERT_EQ(s.segment_max_tensions.size(), cat.segment_max_tensions.size());
    for (std::size_t k = 0; k < s.segment_max_tensions.size(); ++k)
        EXPECT_NEAR(s.segment_max_tensions[k], cat.segment_max_tensions[k], 1e-3 * T) << k;
    ASSERT_EQ(s.joint_tensions.size(), cat.joint_tensions.size());
    for (std::size_t k = 0; k < s.joint_tensions.size(); ++k)
        EXPECT_NEAR(s.joint_tensions[k], cat.joint_tensions[k], 1e-3 * T) << k;
    EXPECT_NEAR(s.stiffness(0, 0), cat.stiffness(0, 0), 5e-3 * cat.stiffness.cwiseAbs().maxCoeff());
}

TEST(FemStatics, BadInputIsAnInputError) {
    FemLineInput input;
    EXPECT_THROW((void)solve_fem_line(input), InputError);
    const LineModel model = example_model(50.0);
    input.model = &model;
    input.drag = {{0.1, 1.0, 0.1}};
    EXPECT_THROW((void)solve_fem_line(input), InputError);
}

} // namespace
} // namespace hawser::line

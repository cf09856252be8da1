// The finite-element statics of a line (line/fem_statics.hpp) against the catenary where both
// hold (no current: the same physics, the FEM's bars and lumped loads against the exact
// integration), and against closed forms where only the FEM applies.

#include <cmath>
#include <numbers>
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

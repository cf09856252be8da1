// The characteristic of a finite-element line (LINPTY 3, line/characteristic.hpp
// compute_fem_characteristic): in still water it is the catenary's table to the agreement the
// two models have at the same ends (tests/unit/line/test_fem_statics.cpp), and a row that does
// not solve is a located failure that keeps the rows solved.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/line/fem_statics.hpp"

#include "support/close.hpp"
#include "support/sam_line.hpp"

namespace hawser::line {
namespace {

using test::is_close;

/// The example's chain-wire-chain line without seabed friction (the FEM has none, as the manual
/// says of LINPTY 3), in bars of at most 2 m: the mesh of test_fem_statics.cpp's agreement.
LineModel fem_example_line() {
    LineCharacteristic c = test::example_sam_characteristic();
    c.friction = 0.0;
    constexpr double element = 2.0; // [m]
    for (auto& s : c.segments)
        s.elements = static_cast<int>(std::ceil(s.length / element));
    return make_line_model(c, {});
}

constexpr double fairlead_depth = 20.0; // the example's [m]
constexpr double anchor_depth = 400.0;  // [m]
constexpr double max_tension = 4.0e6;   // from most of the line on the seabed to lifted [N]

/// FEM and CAT agree at the same ends to 0.1 % of the tension in the tension and in H and V:
/// the tolerance test_fem_statics.cpp's expect_agreement holds the two models to on this mesh
/// (the bars' lumped weight moves the touchdown by at most half an element, 1 m of chain:
/// 1.4 kN of ~1 MN). A characteristic row is such a pair of ends, so the same bound applies.
constexpr double model_agreement = 1e-3; // [-] of the fairlead tension
/// The tension-given problem stops within 1e-9 of the tension asked for
/// (fem_tension_defaults::tension_tolerance); ten times that covers the round-off of the grid.
constexpr double tension_given_tolerance = 1e-8; // [-]

TEST(FemCharacteristic, EqualsTheCatenaryTableInStillWater) {
    const LineModel model = fem_example_line();
    constexpr int points = 6;
    constexpr int levels = 2;
    const auto cat =
        compute_characteristic(model, fairlead_depth, anchor_depth, points, max_tension, levels);
    ASSERT_TRUE(cat.ok()) << cat.message;
    EXPECT_EQ(cat.model, CharacteristicModel::catenary);
    const auto fem = compute_fem_characteristic(
        model, fairlead_depth, anchor_depth, points, max_tension, levels);
    ASSERT_TRUE(fem.ok()) << fem.message;
    EXPECT_EQ(fem.model, CharacteristicModel::finite_element);
    EXPECT_STREQ(characteristic_model_name(fem.model), "finite_element");
    EXPECT_DOUBLE_EQ(fem.least_tension, cat.least_tension);
    ASSERT_EQ(fem.levels.size(), cat.levels.size());
    for (std::size_t l = 0; l < fem.levels.size(); ++l) {
        SCOPED_TRACE("level " + std::to_string(l + 1));
        const auto& f = fem.levels[l];
        const auto& c = cat.levels[l];
        EXPECT_EQ(f.fairlead_depth, c.fairlead_depth);
        ASSERT_EQ(f.rows.size(), c.rows.size());
        // The hanging line is the same in both models (the first row).
        EXPECT_EQ(f.rows.front().horizontal_distance, c.rows.front().horizontal_distance);
        EXPECT_EQ(f.rows.front().tension, c.rows.front().tension);
        for (std::size_t k = 1; k < f.rows.size(); ++k) {
            SCOPED_TRACE("row " + std::to_string(k + 1));
            const auto& r = f.rows[k];
            // The same tensions as the catenary's table.
            EXPECT_TRUE(is_close(r.tension, c.rows[k].tension, tension_given_tolerance, 0.0));
            // The catenary between the FEM row's ends gives its forces to the models' agreement.
            const auto at =
                solve_line_ends(model, {r.horizontal_distance, f.fairlead_depth, f.anchor_depth});
            ASSERT_TRUE(at.ok()) << at.message;
            const double T = at.fairlead_tension;
            EXPECT_TRUE(is_close(r.tension, T, model_agreement, 0.0));
            EXPECT_TRUE(is_close(r.horizontal, at.fairlead_horizontal, 0.0, model_agreement * T));
            EXPECT_TRUE(is_close(r.vertical, at.fairlead_vertical, 0.0, model_agreement * T));
            // Still water: no force across the line's plane.
            EXPECT_EQ(r.transverse, 0.0);
            // The distance grows with the tension.
            EXPECT_GT(r.horizontal_distance, f.rows[k - 1].horizontal_distance);
        }
    }
}

TEST(FemCharacteristic, ARowThatDoesNotSolveIsALocatedFailure) {
    const LineModel model = fem_example_line();
    FemOptions fem;
    // No Newton step can bring the node forces this close to balance (far below round-off of
    // the ~1 MN tensions): every row fails.
    fem.force_tolerance = 1e-30;
    fem.max_iterations = 2;
    const auto c =
        compute_fem_characteristic(model, fairlead_depth, anchor_depth, 4, max_tension, 1, {}, fem);
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.status, SolveStatus::numerical_failure);
    EXPECT_TRUE(c.levels.empty()); // the first row solved (TMAX) failed: nothing to keep
    // Where: the level, the row and its tension, the distance and the solver's residual.
    EXPECT_NE(c.message.find("vertical level 1: row 4 (tension 4e+06 N)"), std::string::npos)
        << c.message;
    EXPECT_NE(c.message.find("last horizontal distance"), std::string::npos) << c.message;
    EXPECT_NE(c.message.find("residual"), std::string::npos) << c.message;
}

TEST(FemCharacteristic, AFailedLevelKeepsTheLevelsSolved) {
    const LineModel model = fem_example_line();
    CharacteristicOptions options;
    // The second level's fairlead below the anchor: no hanging line reaches it.
    options.second_level_offset = anchor_depth; // [m]
    const auto c =
        compute_fem_characteristic(model, fairlead_depth, anchor_depth, 4, max_tension, 2, options);
    EXPECT_FALSE(c.ok());
    ASSERT_EQ(c.levels.size(), 1U);
    EXPECT_EQ(c.levels[0].rows.size(), 4U);
    EXPECT_NE(c.message.find("vertical level 2"), std::string::npos) << c.message;
}

TEST(FemCharacteristic, RefusesATableOfTooFewPoints) {
    const LineModel model = fem_example_line();
    const auto c = compute_fem_characteristic(
        model, fairlead_depth, anchor_depth, characteristic_limits::min_points - 1, max_tension, 1);
    EXPECT_EQ(c.status, SolveStatus::invalid_input);
    EXPECT_TRUE(c.levels.empty());
}

} // namespace
} // namespace hawser::line

// Line characteristics: the table reproduces direct solves, starts at the hanging line, and its
// interpolation (used for LINPTY = 1) stays close to the exact line between the rows.

#include <cmath>
#include <string_view>

#include <gtest/gtest.h>

#include "hawser/line/characteristic.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::line {
namespace {

using test::is_close;

LineModel chain_wire_chain() {
    auto seg = [](double L, double w, double EA) {
        CatenarySegment s;
        s.length = L;
        s.w = w;
        s.elasticity = Elasticity::linear(EA);
        return s;
    };
    LineModel m;
    m.segments = {seg(700, 1350, 6.0e8), seg(1200, 380, 7.5e8), seg(150, 1350, 6.0e8)};
    m.friction = 1.0;
    return m;
}

TEST(LineCharacteristic, RowsReproduceDirectSolves) {
    const auto line = chain_wire_chain();
    const auto c = compute_characteristic(line, 20.0, 420.0, 40, 6.0e6, 1);
    ASSERT_TRUE(c.ok()) << c.message;
    ASSERT_EQ(c.levels.size(), 1u);
    const auto& rows = c.levels[0].rows;
    ASSERT_EQ(rows.size(), 40u);
    const auto hanging = solve_hanging_line(line, 20.0, 420.0);
    EXPECT_TRUE(is_close(rows.front().tension, hanging.fairlead_tension, 1e-12, 0.0));
    EXPECT_TRUE(is_close(rows.back().tension, 6.0e6, 1e-9, 0.0));
    for (std::size_t k = 1; k < rows.size(); ++k) {
        EXPECT_GT(rows[k].horizontal_distance, rows[k - 1].horizontal_distance) << k;
        EXPECT_GT(rows[k].tension, rows[k - 1].tension) << k;
    }
    for (std::size_t k = 1; k < rows.size(); k += 7) {
        const auto s = solve_line_ends(line, {rows[k].horizontal_distance, 20.0, 420.0});
        ASSERT_TRUE(s.ok()) << s.message;
        // Both are converged solves of the same line: 1e-7 relative.
        EXPECT_TRUE(is_close(s.fairlead_tension, rows[k].tension, 1e-7, 0.0)) << k;
        EXPECT_TRUE(is_close(s.anchor_tension, rows[k].anchor_tension, 1e-6, 1.0)) << k;
        EXPECT_TRUE(is_close(s.suspended_length, rows[k].suspended_length, 1e-6, 1e-6)) << k;
    }
}

TEST(LineCharacteristic, InterpolationBetweenRowsIsCloseToExact) {
    const auto line = chain_wire_chain();
    const auto c = compute_characteristic(line, 20.0, 420.0, 40, 6.0e6, 1);
    ASSERT_TRUE(c.ok()) << c.message;
    const TableCharacteristic table(c.levels[0].rows);
    const auto& rows = c.levels[0].rows;
    for (std::size_t k = 0; k < rows.size(); ++k)
        EXPECT_DOUBLE_EQ(table.at(rows[k].horizontal_distance).tension, rows[k].tension);
    // Midway between rows 10..38 (away from the hanging end, where T(x) has a vertical-tangent
    // singularity) the monotone cubic is within 0.5 % of the exact line.
    for (std::size_t k = 10; k + 1 < rows.size(); k += 4) {
        const double x = 0.5 * (rows[k].horizontal_distance + rows[k + 1].horizontal_distance);
        const auto s = solve_line_ends(line, {x, 20.0, 420.0});
        ASSERT_TRUE(s.ok());
        EXPECT_TRUE(is_close(table.at(x).tension, s.fairlead_tension, 5e-3, 0.0)) << k;
    }
    const double x = table.distance_for_tension(3.0e6);
    EXPECT_TRUE(is_close(table.at(x).tension, 3.0e6, 1e-9, 0.0));
}

TEST(LineCharacteristic, TwoVerticalLevels) {
    const auto line = chain_wire_chain();
    CharacteristicOptions options;
    options.second_level_offset = 10.0;
    const auto c = compute_characteristic(line, 20.0, 420.0, 10, 5.0e6, 2, options);
    ASSERT_TRUE(c.ok()) << c.message;
    ASSERT_EQ(c.levels.size(), 2u);
    EXPECT_DOUBLE_EQ(c.levels[1].fairlead_depth, 30.0);
    // Less vertical span: at the same top tension the anchor lies farther away.
    EXPECT_GT(c.levels[1].rows.back().horizontal_distance,
              c.levels[0].rows.back().horizontal_distance);
}

TEST(LineCharacteristic, RejectsBadRequests) {
    const auto line = chain_wire_chain();
    EXPECT_FALSE(compute_characteristic(line, 20.0, 420.0, 2, 6.0e6, 1).ok());
    EXPECT_FALSE(compute_characteristic(line, 20.0, 420.0, 41, 6.0e6, 1).ok());
    EXPECT_FALSE(compute_characteristic(line, 20.0, 420.0, 40, 6.0e6, 3).ok());
    const auto low = compute_characteristic(line, 20.0, 420.0, 40, 1.0e3, 1);
    EXPECT_FALSE(low.ok());
    EXPECT_NE(low.message.find("TMAX"), std::string::npos) << low.message;
}

/// A table row with the given distance and tension, the other columns plausible.
CharacteristicPoint row(double distance, double tension) {
    return {distance, tension, 0.8 * tension, 0.0, 0.6 * tension, 500.0, 0.5 * tension};
}

TEST(TableCharacteristic, RejectsTablesItCannotInterpolate) {
    using test::throws_input_error;
    constexpr std::string_view field = "TableCharacteristic(rows)";
    EXPECT_TRUE(throws_input_error(
        [] {
            TableCharacteristic({row(1.0, 1e5), row(2.0, 2e5)});
        },
        field,
        "at least 3 rows, found 2"));
    EXPECT_TRUE(throws_input_error(
        [] {
            TableCharacteristic({row(1.0, 1e5), row(2.0, 2e5), row(2.0, 3e5)});
        },
        field,
        "distance must increase from row to row (row 3: 2 m after 2 m)"));
    EXPECT_TRUE(throws_input_error(
        [] {
            TableCharacteristic({row(1.0, 1e5), row(2.0, 2e5), row(3.0, 2e5)});
        },
        field,
        "tension must increase from row to row (row 3: 200000 N after 200000 N)"));
    auto nan_row = row(3.0, 3e5);
    nan_row.suspended_length = NAN;
    EXPECT_TRUE(throws_input_error(
        [&] {
            TableCharacteristic({row(1.0, 1e5), row(2.0, 2e5), nan_row});
        },
        field,
        "row 3 holds a value that is not finite"));
}

TEST(TableCharacteristic, NoDistanceForATensionBeyondAFlatEnd) {
    // Increasing tension whose end slope the shape-preserving end formula sets to zero.
    const TableCharacteristic table({row(0.0, 0.0), row(1.0, 1e5), row(1.1, 1.0001e5)});
    EXPECT_TRUE(test::throws_input_error([&] { (void)table.distance_for_tension(2e5); },
                                         "TableCharacteristic::distance_for_tension(tension)",
                                         "fairlead tension 200000 N"));
}

} // namespace
} // namespace hawser::line

// Robustness sweep: random but physical lines (span, length, EA, weight, friction, slope, buoys)
// all solve, or fail with a status and a message; the failure count is printed. A fixed seed
// keeps the sweep reproducible. The long label runs many more cases (tests/long/), and the cases
// of it that once failed are kept below, each regenerated from its seed and index.

#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"

#include "support/catenary_sweep.hpp"
#include "support/close.hpp"

namespace hawser::line {
namespace {

using test::is_close;

TEST(CatenarySweep, RepresentativeSliceAllSolve) {
    const auto summary = test::run_catenary_sweep(/*seed=*/20261213, /*cases=*/1500);
    RecordProperty("cases", summary.cases);
    RecordProperty("failures", summary.failures);
    std::cout << summary.report() << '\n';
    EXPECT_EQ(summary.unexplained, 0) << summary.report();
    // Every physical case of the slice solves; a failure here is a solver defect.
    EXPECT_EQ(summary.failures, 0) << summary.report();
}

// How a case is expected to be solved.
enum class Route {
    newton,      // Newton from the built-in start
    slack,       // slack: the least-tension hanging line reaches beyond the anchor
    bracketing,  // the bracketing fallback on H
    continuation // the continuation fallback from the line hanging straight down
};

struct SweepCaseRow {
    std::string name;
    unsigned long seed;
    int index;
    Route route;
    std::string why; // what made it hard
};

void PrintTo(const SweepCaseRow& row, std::ostream* out) {
    *out << row.name;
}

class CatenarySweepCase : public ::testing::TestWithParam<SweepCaseRow> {};

TEST_P(CatenarySweepCase, Solves) {
    const auto& row = GetParam();
    const auto c = test::sweep_case(row.seed, row.index);
    ASSERT_FALSE(c.unphysical);
    const double length = c.line.total_length();
    const CatenaryOptions options;
    const auto s = solve_line_ends(c.line, c.ends, options);
    ASSERT_TRUE(s.ok()) << row.why << ": " << s.message;
    const double tolerance = options.closure_tolerance * length;
    EXPECT_LE(s.residual, tolerance);
    EXPECT_TRUE(is_close(s.horizontal_distance, c.ends.horizontal_distance, 0.0, tolerance));
    switch (row.route) {
    case Route::newton:
        EXPECT_EQ(s.method, LineMethod::newton) << s.message;
        break;
    case Route::slack:
        EXPECT_EQ(s.regime, LineRegime::slack) << s.message;
        EXPECT_NE(s.message.find("surplus"), std::string::npos) << s.message;
        break;
    case Route::bracketing:
        EXPECT_NE(s.message.find("bracketing"), std::string::npos) << s.message;
        break;
    case Route::continuation:
        EXPECT_NE(s.message.find("continuation"), std::string::npos) << s.message;
        break;
    }
    if (s.regime == LineRegime::slack) return;
    // A catenary solution: its profile, integrated element by element, ends on both ends
    // within the closure tolerance (1e-10 of the length) plus the round-off of the summed
    // elements.
    const auto profile = line_profile(c.line, c.ends, s);
    ASSERT_FALSE(profile.empty());
    const double allowed = 1e-9 * length;
    EXPECT_TRUE(is_close(profile.front().x, 0.0, 0.0, allowed));
    EXPECT_TRUE(is_close(profile.front().depth, c.ends.anchor_depth, 0.0, allowed));
    EXPECT_TRUE(is_close(profile.back().x, c.ends.horizontal_distance, 0.0, allowed));
    EXPECT_TRUE(is_close(profile.back().depth, c.ends.fairlead_depth, 0.0, allowed));
}

INSTANTIATE_TEST_SUITE_P(
    LongSweep,
    CatenarySweepCase,
    ::testing::Values(
        SweepCaseRow{"seed3_case3525",
                     3,
                     3525,
                     Route::newton,
                     "a clump at the touchdown joint: the landing point jumped by 39 m when the "
                     "touchdown passed through the joint"},
        SweepCaseRow{"seed1_case10782",
                     1,
                     10782,
                     Route::slack,
                     "a buoy and a clump: two hanging shapes, the least-tension one slack"},
        SweepCaseRow{"seed2_case7589",
                     2,
                     7589,
                     Route::slack,
                     "a buoy that can lift the heavy chain below it: two hanging shapes"},
        SweepCaseRow{"seed3_case3535", 3, 3535, Route::slack, "two buoys, two hanging shapes"},
        SweepCaseRow{"seed4_case5498", 4, 5498, Route::slack, "a buoy and a clump"},
        SweepCaseRow{"seed1_case12815",
                     1,
                     12815,
                     Route::continuation,
                     "the least-tension hanging shape ends before X; the other reaches it"},
        SweepCaseRow{"seed4_case22017", 4, 22017, Route::continuation, "two buoys"},
        SweepCaseRow{"seed2_case22365",
                     2,
                     22365,
                     Route::continuation,
                     "a buoy and a clump: X(H) on the least-tension shape jumps below X"},
        SweepCaseRow{"seed4_case21743",
                     4,
                     21743,
                     Route::bracketing,
                     "a short taut chain: the bracket on H must grow by small factors, since "
                     "past some H no V spans the height"},
        SweepCaseRow{"seed19_case21735",
                     19,
                     21735,
                     Route::slack,
                     "just slack on a seabed rising to the anchor more steeply than friction "
                     "holds: the grounded line stretches under its own weight"},
        SweepCaseRow{"seed23_case2452",
                     23,
                     2452,
                     Route::slack,
                     "one chain, just slack on a seabed rising to the anchor more steeply than "
                     "friction holds"},
        SweepCaseRow{"seed39_case24822",
                     39,
                     24822,
                     Route::slack,
                     "just slack on a seabed rising to the anchor more steeply than friction "
                     "holds"}),
    [](const auto& p) { return p.param.name; });

TEST(CatenarySweepCase, WithoutTheContinuationAShapeOfTheLineIsMissed) {
    // The line's least-tension hanging shape spans more than X, and on it X(H) never comes
    // down to X; its other hanging shape falls short of X and is pulled out to it. Without
    // the continuation the solve fails, and says so with its numbers.
    const auto c = test::sweep_case(1, 12815);
    const auto without = solve_line_ends(c.line, c.ends, {.max_continuation_steps = 0});
    EXPECT_FALSE(without.ok());
    EXPECT_NE(without.message.find("closure error"), std::string::npos) << without.message;
    const auto with = solve_line_ends(c.line, c.ends);
    EXPECT_TRUE(with.ok()) << with.message;
    // Fallback options that cannot work are refused, naming the option.
    struct Bad {
        CatenaryOptions options;
        std::string name;
    };
    for (const auto& [options, name] :
         {Bad{{.max_tension_over_weight = 0.5}, "max_tension_over_weight"},
          Bad{{.max_continuation_steps = -1}, "max_continuation_steps"},
          Bad{{.min_continuation_step = 0.0}, "min_continuation_step"}}) {
        const auto refused = solve_line_ends(c.line, c.ends, options);
        EXPECT_EQ(refused.status, SolveStatus::invalid_input) << name;
        EXPECT_NE(refused.message.find(name), std::string::npos) << refused.message;
    }
}

} // namespace
} // namespace hawser::line

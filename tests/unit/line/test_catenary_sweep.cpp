// Robustness sweep: random but physical lines (span, length, EA, weight, friction, slope, buoys)
// all solve, or fail with a status and a message; the failure count is printed. A fixed seed
// keeps the sweep reproducible. The long label runs many more cases (tests/long/).

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"

#include "support/catenary_sweep.hpp"

namespace hawser::line {
namespace {

TEST(CatenarySweep, RepresentativeSliceAllSolve) {
    const auto summary = test::run_catenary_sweep(/*seed=*/20261213, /*cases=*/1500);
    RecordProperty("cases", summary.cases);
    RecordProperty("failures", summary.failures);
    std::cout << summary.report() << '\n';
    EXPECT_EQ(summary.unexplained, 0) << summary.report();
    // Every physical case of the slice solves; a failure here is a solver defect.
    EXPECT_EQ(summary.failures, 0) << summary.report();
}

} // namespace
} // namespace hawser::line

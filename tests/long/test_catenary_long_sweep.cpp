// The long robustness sweep (ctest label `long`, not in `make test`):
// ctest --test-dir build/release -L long --output-on-failure
// Every case of it that once failed is kept as a unit test (tests/unit/line/
// test_catenary_sweep.cpp), regenerated from its seed and index.

#include <iostream>

#include <gtest/gtest.h>

#include "support/catenary_sweep.hpp"

TEST(CatenaryLongSweep, HundredThousandCases) {
    for (const unsigned long seed : {1UL, 2UL, 3UL, 4UL}) {
        const auto summary = hawser::test::run_catenary_sweep(seed, 25000);
        std::cout << "seed " << seed << ": " << summary.report() << '\n';
        EXPECT_EQ(summary.unexplained, 0) << summary.report();
        // Every physical line solves, near-hanging lines with buoys and clumps included.
        EXPECT_EQ(summary.failures, 0) << summary.report();
    }
}

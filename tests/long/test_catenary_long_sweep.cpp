// The long robustness sweep (ctest label `long`, not in `make test`):
// ctest --test-dir build/release -L long --output-on-failure

#include <iostream>

#include <gtest/gtest.h>

#include "support/catenary_sweep.hpp"

TEST(CatenaryLongSweep, HundredThousandCases) {
    for (const unsigned long seed : {1UL, 2UL, 3UL, 4UL}) {
        const auto summary = hawser::test::run_catenary_sweep(seed, 25000);
        std::cout << "seed " << seed << ": " << summary.report() << '\n';
        EXPECT_EQ(summary.unexplained, 0) << summary.report();
        // Known gap (docs/validation.md): about 1 case in 20 000 - lines with buoys or clumps
        // near the hanging limit - still fails, with its message; more is a regression.
        EXPECT_LE(summary.failures, summary.cases / 10000) << summary.report();
    }
}

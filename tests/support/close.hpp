#pragma once
// Float comparison for tests: |actual - expected| <= atol + rtol*|expected| (numpy allclose).
// Both tolerances are explicit so that a comparison with zero is meaningful.

#include <cmath>

#include <gtest/gtest.h>

namespace hawser::test {

inline ::testing::AssertionResult
is_close(double actual, double expected, double rtol, double atol) {
    const double error = std::abs(actual - expected);
    const double allowed = atol + rtol * std::abs(expected);
    if (std::isfinite(actual) && error <= allowed) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "actual " << actual << " vs expected " << expected << ": error " << error
           << " > allowed " << allowed << " (rtol " << rtol << ", atol " << atol << ")";
}

} // namespace hawser::test

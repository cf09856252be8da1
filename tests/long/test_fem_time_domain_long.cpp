// The frequency-domain FEM line dynamics against the time-domain integration of the same bar
// model with quadratic drag (tests/support/fem_line.hpp), over wave frequencies, in a current
// and for the three motion components (label `long`: about a minute).

#include <complex>

#include <gtest/gtest.h>

#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/close.hpp"
#include "support/fem_line.hpp"

namespace hawser::linedyn {
namespace {

void expect_first_harmonic(const test::FemLine& line, double omega, const Vec3& a) {
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const auto fd = fem_harmonic_response(line.dynamics, omega, a.cast<Complex>());
    ASSERT_TRUE(fd.ok()) << fd.message;
    // 2000 steps a period at least keeps RK4 within its stability limit (15 ms) at 1.2 rad/s;
    // 60 periods, a 10-period ramp, the last 40 measured.
    const auto td = test::integrate_time_domain(line.dynamics, omega, a, 60, 40, 10, 2000);
    // 5 %: the harmonic linearisation's neglect of the drag's higher harmonics (see the short
    // test); the anchor's tension, smaller, is held to 5 % of the fairlead's.
    EXPECT_TRUE(test::is_close(std::abs(td.fairlead), std::abs(fd.fairlead()), 0.05, 0.0))
        << omega << ": " << std::abs(td.fairlead) << " " << std::abs(fd.fairlead());
    EXPECT_TRUE(test::is_close(
        std::abs(td.anchor), std::abs(fd.anchor()), 0.05, 0.05 * std::abs(fd.fairlead())))
        << omega << ": " << std::abs(td.anchor) << " " << std::abs(fd.anchor());
}

TEST(FemTimeDomainLong, InlineMotionOverWaveFrequencies) {
    const auto line = test::example_fem_line();
    for (const double omega : {0.3, 0.6, 1.2})
        expect_first_harmonic(line, omega, 0.5 * line.dynamics.motion_axes.col(0));
}

TEST(FemTimeDomainLong, VerticalAndTransverseMotion) {
    const auto line = test::example_fem_line();
    expect_first_harmonic(line, 0.6, 0.5 * line.dynamics.motion_axes.col(2));
    expect_first_harmonic(line, 0.6, 0.5 * line.dynamics.motion_axes.col(1));
}

TEST(FemTimeDomainLong, InACrossCurrent) {
    // 0.5 m/s across the line: the drag's mean velocity enters the linearisation.
    const auto line = test::example_fem_line({}, Vec3(0.0, 0.5, 0.0));
    expect_first_harmonic(line, 0.6, 0.5 * line.dynamics.motion_axes.col(0));
}

} // namespace
} // namespace hawser::linedyn

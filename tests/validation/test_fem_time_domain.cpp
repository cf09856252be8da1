// The frequency-domain FEM line dynamics (linedyn/fem_dynamics.hpp) against a time-domain
// integration of the same bar model with its drag kept quadratic (tests/support/fem_line.hpp):
// under a harmonic fairlead motion of small amplitude the first harmonic of the tension must be
// the harmonically linearised answer. The longer runs (more frequencies, a current, vertical
// motion) are in tests/long/test_fem_time_domain_long.cpp.

#include <complex>

#include <gtest/gtest.h>

#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/close.hpp"
#include "support/fem_line.hpp"

namespace hawser::linedyn {
namespace {

TEST(FemTimeDomain, FirstHarmonicOfTheTensionIsTheHarmonicLinearisation) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    const auto& m = line.dynamics;
    constexpr double omega = 0.6;     // [rad/s], a 10.5 s wave period
    constexpr double amplitude = 0.5; // inline [m]
    const Vec3 a = amplitude * m.motion_axes.col(0);
    const auto fd = fem_harmonic_response(m, omega, a.cast<Complex>());
    ASSERT_TRUE(fd.ok()) << fd.message;
    // RK4 with 1200 steps a period (8.7 ms, inside the stability limit of the stiffest bar,
    // 2.8 / 182 rad/s = 15 ms), a 5-period ramp, 30 periods, the last 20 measured.
    const auto td = test::integrate_time_domain(m, omega, a, 30, 20, 5, 1200);
    // Harmonic linearisation keeps only the first harmonic of q v|v| (its third harmonic is a
    // fifth of it, 1/5 of the drag's share of the tension): 5 %, as the model's accuracy.
    EXPECT_TRUE(test::is_close(std::abs(td.fairlead), std::abs(fd.fairlead()), 0.05, 0.0))
        << std::abs(td.fairlead) << " " << std::abs(fd.fairlead());
    EXPECT_TRUE(test::is_close(std::abs(td.anchor), std::abs(fd.anchor()), 0.05, 0.0))
        << std::abs(td.anchor) << " " << std::abs(fd.anchor());
}

} // namespace
} // namespace hawser::linedyn

// The frequency-domain FEM line dynamics against the time-domain integration of the same bar
// model with quadratic drag (tests/support/fem_line.hpp), over wave frequencies, in a current
// and for the three motion components, and the tension std under irregular motion (label
// `long`: about a minute).

#include <complex>

#include <gtest/gtest.h>

#include "hawser/env/spectrum.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/close.hpp"
#include "support/fem_irregular.hpp"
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

// The tension std in an irregular sea against the stochastic linearisation (the short test is
// tests/validation/test_fem_irregular.cpp, which explains the record and the 10 %).
void expect_irregular_std(const test::FemLine& line, double hs, double tp, const Vec3& direction) {
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    env::Jonswap sea;
    sea.Hs = hs;
    sea.Tp = tp;
    const auto run = test::irregular_fem_run(line.dynamics, env::WaveSpectrum(sea), direction, {});
    ASSERT_TRUE(run.frequency_domain.ok()) << run.frequency_domain.message;
    EXPECT_TRUE(test::is_close(run.fairlead_std, run.frequency_domain.fairlead_std(), 0.10, 0.0))
        << hs << " " << tp << ": " << run.fairlead_std << " "
        << run.frequency_domain.fairlead_std();
}

TEST(FemTimeDomainLong, IrregularInlineMotionOfAStormSea) {
    // Hs 3 m, Tp 12 s: a fairlead motion std of 0.75 m, the drag further from linear.
    const auto line = test::example_fem_line();
    expect_irregular_std(line, 3.0, 12.0, line.dynamics.motion_axes.col(0));
}

TEST(FemTimeDomainLong, IrregularVerticalMotionInACrossCurrent) {
    const auto line = test::example_fem_line({}, Vec3(0.0, 0.5, 0.0));
    expect_irregular_std(line, 1.4, 10.0, line.dynamics.motion_axes.col(2));
}

} // namespace
} // namespace hawser::linedyn

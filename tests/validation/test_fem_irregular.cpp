// The frequency-domain FEM line dynamics in a sea state (linedyn/fem_dynamics.hpp,
// fem_spectral_response: drag stochastically linearised) against a time-domain integration of
// the same bar model with the drag kept quadratic (tests/support/fem_line.hpp) under an
// irregular fairlead motion: the standard deviation of the dynamic tension must agree.
//
// The motion is a sum of harmonics on an equally spaced grid with random phases, so it repeats
// after 2 pi / d_omega; measured over exactly one repetition the sample variance of any linear
// response is its spectral sum, free of the sampling error of a finite record. What is left is
// the linearisation's error. A stronger sea and a current are in
// tests/long/test_fem_time_domain_long.cpp.

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/env/spectrum.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/close.hpp"
#include "support/fem_irregular.hpp"
#include "support/fem_line.hpp"

namespace hawser::linedyn {
namespace {

TEST(FemIrregular, TensionStdOfTheTimeDomainIsTheStochasticLinearisation) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok()) << line.statics.message;
    // The fairlead moves inline with the wave elevation (RAO 1) of a JONSWAP sea of Hs 1.4 m
    // (motion std 0.35 m, the harmonic test's 0.5 m amplitude as an rms) and Tp 10 s.
    env::Jonswap sea;
    sea.Hs = 1.4;
    sea.Tp = 10.0;
    const test::IrregularRun run = test::irregular_fem_run(
        line.dynamics, env::WaveSpectrum(sea), line.dynamics.motion_axes.col(0), {});
    ASSERT_TRUE(run.frequency_domain.ok()) << run.frequency_domain.message;
    // Over one repetition the harmonics are orthogonal on the samples: the record's variance is
    // the spectral sum to rounding (1e-6 leaves room for the sums of 75 000 samples).
    EXPECT_TRUE(test::is_close(run.motion_std, run.spectral_motion_std, 1e-6, 0.0))
        << run.motion_std << " " << run.spectral_motion_std;
    // 10 %: stochastic linearisation replaces v|v| by its Gaussian mean slope; on a line whose
    // dynamic tension is partly drag-controlled this is the method's known accuracy for the
    // standard deviation (the quadratic drag's response is not Gaussian). Observed: 57.7 kN in
    // the time domain, 56.6 kN in the frequency domain; at the anchor 65.9 and 64.8 kN.
    EXPECT_TRUE(test::is_close(run.fairlead_std, run.frequency_domain.fairlead_std(), 0.10, 0.0))
        << run.fairlead_std << " " << run.frequency_domain.fairlead_std();
    EXPECT_TRUE(test::is_close(run.anchor_std,
                               run.frequency_domain.tension_std.front(),
                               0.10,
                               0.05 * run.frequency_domain.fairlead_std()))
        << run.anchor_std << " " << run.frequency_domain.tension_std.front();
    // The check can tell a wrong drag: without it the line answers otherwise by far more than
    // the tolerance (at the time of writing 1.9 MN against 58 kN, a resonance the drag holds).
    FemDynamicModel dragless = line.dynamics;
    for (Vec3& q : dragless.drag)
        q.setZero();
    for (Vec3& q : dragless.point_drag)
        q.setZero();
    const auto undamped = fem_spectral_response(dragless, run.excitation);
    ASSERT_TRUE(undamped.ok()) << undamped.message;
    EXPECT_GT(undamped.fairlead_std(), 3.0 * run.fairlead_std) << undamped.fairlead_std();
}

} // namespace
} // namespace hawser::linedyn

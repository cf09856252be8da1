// The extremes of the finite-element line dynamics (tension/fem_extreme.hpp): Rayleigh on the
// linear model's statistics, and the modified procedure of theory.md 2.6.3.2.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/tension/fem_extreme.hpp"

#include "support/close.hpp"
#include "support/fem_line.hpp"

namespace hawser::tension {
namespace {

linedyn::FemSpectralExcitation storm(const linedyn::FemDynamicModel& m, double sigma) {
    linedyn::FemSpectralExcitation x;
    x.omega = test::frequency_grid(0.2, 2.0, 100);
    x.wave_spectrum = test::pm_motion_spectrum(x.omega, sigma, 0.55);
    x.fairlead_rao.assign(x.omega.size(), m.top_tangent.cast<linedyn::Complex>());
    return x;
}

TEST(FemExtreme, RayleighIsTheLargestOfTheLinearModelsGaussianTension) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok());
    const auto x = storm(line.dynamics, 1.5);
    response::StatisticalParameters p;
    p.statistic = response::ExtremeStatistic::most_probable;
    const auto r = fem_extreme_tension(line.dynamics, x, p, WfTensionExtremes::rayleigh);
    ASSERT_TRUE(r.ok()) << r.message;
    const double s = r.first.fairlead_std();
    const double tz = 2.0 * std::numbers::pi * s / r.first.fairlead_rate_std();
    // (2.53): sigma sqrt(2 ln N), N = T / Tz; the same formula, rounding only.
    EXPECT_TRUE(
        test::is_close(r.fairlead(), s * std::sqrt(2.0 * std::log(p.duration / tz)), 1e-12, 0.0));
    EXPECT_EQ(r.extreme.size(), line.dynamics.nodes());
}

TEST(FemExtreme, ModifiedProcedureRelinearisesAtTheExtremeAmplitude) {
    const auto line = test::example_fem_line();
    ASSERT_TRUE(line.statics.ok());
    const auto x = storm(line.dynamics, 1.5);
    const response::StatisticalParameters p;
    const auto rayleigh = fem_extreme_tension(line.dynamics, x, p, WfTensionExtremes::rayleigh);
    const auto modified = fem_extreme_tension(line.dynamics, x, p, WfTensionExtremes::non_rayleigh);
    ASSERT_TRUE(modified.ok()) << modified.message;
    // Steps 3-6: R from the first run, sqrt(2) sigma of the second, the spectrum scaled 0.5 R^2.
    EXPECT_TRUE(test::is_close(
        modified.ratio, rayleigh.fairlead() / rayleigh.first.fairlead_std(), 1e-12, 0.0));
    const auto again =
        linedyn::fem_spectral_response(line.dynamics, x, {}, 0.5 * modified.ratio * modified.ratio);
    EXPECT_TRUE(
        test::is_close(modified.fairlead(), std::sqrt(2.0) * again.fairlead_std(), 1e-12, 0.0));
    // The drag of the larger motion holds the line back, so that the fairlead stretches it
    // more (fem-dynamics.md): the modified extreme is above the Rayleigh one for this line.
    EXPECT_GT(modified.fairlead(), rayleigh.fairlead());
    // Without drag the second run scales linearly: the modified extreme is Rayleigh's (to the
    // fixed point's 1e-4, none here: no coefficient to iterate).
    auto c = line.characteristic;
    for (auto& s : c.segments)
        s.drag_normal = s.drag_longitudinal = 0.0;
    const auto props = linedyn::fem_segment_properties(c);
    const auto undamped_model = linedyn::build_fem_dynamic_model(line.input, line.statics, props);
    const auto a = fem_extreme_tension(undamped_model, x, p, WfTensionExtremes::rayleigh);
    const auto b = fem_extreme_tension(undamped_model, x, p, WfTensionExtremes::non_rayleigh);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    EXPECT_TRUE(test::is_close(b.fairlead(), a.fairlead(), 1e-9, 0.0));
}

} // namespace
} // namespace hawser::tension

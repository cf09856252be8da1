// The SAM time-domain validation over 8 seeds of 3 hours and two sea states (ctest label
// `long`): ctest --test-dir build/release -L long --output-on-failure. The numbers it prints
// are those of docs/theory/line-dynamics.md, "Validation in the time domain".

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/linedyn/sam.hpp"
#include "hawser/tension/sam_extreme.hpp"

#include "support/sam_line.hpp"
#include "support/sam_time_domain.hpp"

namespace hawser::linedyn {
namespace {

TEST(SamTimeDomainLong, EightSeedsOfThreeHoursInTwoSeaStates) {
    const auto c = test::example_sam_characteristic();
    const auto model = line::make_line_model(c, {});
    const auto base = test::ends_at_tension(model, 1.25e6);
    const auto omega = test::frequency_grid(0.2, 2.0, 200);
    for (const double sigma_xt : {0.5, 1.5}) {
        const auto s = test::pm_motion_spectrum(omega, sigma_xt, 0.55);
        const auto sam = sam_dynamic_tension(c, model, base, omega, s);
        ASSERT_TRUE(sam.ok()) << sam.message;
        const auto d =
            tension::drag_peak_distribution(sam.sigma_td, sam.coefficients.drag, sam.sigma_u_dot);
        double ratio_sum = 0.0;
        constexpr int seeds = 8;
        for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
            test::SamSimulation sim;
            sim.seed = seed;
            const auto tension = test::simulate_sam_tension(
                sam.coefficients,
                [&](double w) { return test::pm_motion_density(sigma_xt, 0.55, w); },
                sim);
            const auto peaks = test::cycle_peaks(tension);
            const double n = static_cast<double>(peaks.size());
            const double ratio = test::standard_deviation(tension) / sam.sigma_td;
            const double largest = *std::max_element(peaks.begin(), peaks.end()) / sam.sigma_td;
            ratio_sum += ratio;
            std::cout << fmt::format("sigma_xt {} m, seed {}: std ratio {:.4f}, {} peaks, "
                                     "above 3 sigma {:.4f} (2.88: {:.4f}), largest {:.3f} "
                                     "sigma (2.88: 1 % quantile {:.3f}, most probable {:.3f})\n",
                                     sigma_xt,
                                     seed,
                                     ratio,
                                     peaks.size(),
                                     test::exceedance(peaks, 3.0, sam.sigma_td),
                                     1.0 - d.cdf(3.0),
                                     largest,
                                     tension::quantile_largest(d, n, 0.01),
                                     tension::most_probable_largest(d, n));
            // Each seed within 7 % (bias up to 4 % at 0.5 m plus 1.5 sampling std).
            EXPECT_NEAR(ratio, 1.0, 0.07) << "seed " << seed;
            EXPECT_LT(largest, tension::quantile_largest(d, n, 0.01)) << "seed " << seed;
        }
        // The mean over 8 seeds (sampling std 0.7 %) within 5 %: the linearisation's bias.
        EXPECT_NEAR(ratio_sum / seeds, 1.0, 0.05) << "sigma_xt " << sigma_xt;
    }
}

} // namespace
} // namespace hawser::linedyn

// The frequency-domain SAM (linearised drag) and its drag-based extremes against a time-domain
// simulation of the SAM equation with its quadratic drag (2.84), for the example's chain-wire-
// chain line at its 1250 kN pretension in 400 m of water, driven by a Pierson-Moskowitz-shaped
// fairlead motion (std 1.5 m along the top tangent, peak 0.55 rad/s), 3 hours, one seed. The
// long tier (tests/long/test_sam_time_domain_long.cpp) repeats it over 8 seeds and two sea
// states; docs/theory/line-dynamics.md, "Validation in the time domain", gives the numbers.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/linedyn/sam.hpp"
#include "hawser/tension/sam_extreme.hpp"

#include "support/close.hpp"
#include "support/sam_line.hpp"
#include "support/sam_time_domain.hpp"

namespace hawser::linedyn {
namespace {

using test::is_close;

constexpr double storm_sigma = 1.5; // [m]
constexpr double storm_peak = 0.55; // [rad/s]

struct StormCase {
    line::LineCharacteristic characteristic = test::example_sam_characteristic();
    line::LineModel model = line::make_line_model(characteristic, {});
    line::LineEnds base = test::ends_at_tension(model, 1.25e6);
    std::vector<double> omega = test::frequency_grid(0.2, 2.0, 200);
    std::vector<double> spectrum = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    SamResult sam = sam_dynamic_tension(characteristic, model, base, omega, spectrum);

    std::vector<double> simulate(bool linearised) const {
        test::SamSimulation sim;
        sim.seed = 1;
        sim.linearised = linearised;
        return test::simulate_sam_tension(
            sam.coefficients,
            [](double w) { return test::pm_motion_density(storm_sigma, storm_peak, w); },
            sim);
    }
};

TEST(SamTimeDomain, TheLinearisedEquationReproducesTheFrequencyDomain) {
    const StormCase storm;
    ASSERT_TRUE(storm.sam.ok()) << storm.sam.message;
    const auto tension = storm.simulate(true);
    // Same linear equation both ways: only the sampling error of a 3 h std is left; over 8
    // seeds of 3 h the ratio scatters from 0.993 to 1.010 (std 0.5 %), so 3 % is 6 std.
    EXPECT_TRUE(is_close(test::standard_deviation(tension), storm.sam.sigma_td, 0.03, 0.0));
    // Its peaks are Rayleigh: the share above 2 sigma is e^-2 = 0.135, binomial std over ~1500
    // peaks 0.009; 4 of it (peaks of one record are not quite independent).
    const auto peaks = test::cycle_peaks(tension);
    EXPECT_TRUE(
        is_close(test::exceedance(peaks, 2.0, storm.sam.sigma_td), std::exp(-2.0), 0.0, 0.035));
}

TEST(SamTimeDomain, LinearisedDragGivesTheStandardDeviationOfTheQuadraticDrag) {
    const StormCase storm;
    ASSERT_TRUE(storm.sam.ok()) << storm.sam.message;
    const auto tension = storm.simulate(false);
    // The stochastic linearisation underestimates sigma_TD of this line by 1.6 % on average (8
    // seeds of 3 h: 0.9 % to 2.4 %); 5 % is that bias plus 7 std of the 0.5 % sampling
    // scatter, and the underestimate itself is checked by the lower bound.
    const double sigma = test::standard_deviation(tension);
    EXPECT_TRUE(is_close(sigma, storm.sam.sigma_td, 0.05, 0.0));
    EXPECT_GE(sigma, storm.sam.sigma_td * 0.99);
}

TEST(SamTimeDomain, TheDragBasedPeakDistributionIsConservativeForTheSamEquation) {
    const StormCase storm;
    ASSERT_TRUE(storm.sam.ok()) << storm.sam.message;
    const auto peaks = test::cycle_peaks(storm.simulate(false));
    const auto d = tension::drag_peak_distribution(
        storm.sam.sigma_td, storm.sam.coefficients.drag, storm.sam.sigma_u_dot);
    // Drag dominates this line in its storm so far that (2.87) leaves no variance for v: the
    // pure-drag limit, exponential peaks.
    EXPECT_TRUE(d.pure_drag);
    const double n = static_cast<double>(peaks.size());
    // The record's peaks have a tail far lighter than (2.88): above 3 sigma_TD 1.3 % to 1.7 % of
    // them (8 seeds) against 7.4 %; the binomial std of that share under (2.88) over ~1500 peaks is
    // 0.7 %, so the gap is 8 of them. (2.88) assumes a Gaussian u' of the linearised std, while the
    // quadratic drag clips the large velocities and the series spring kE passes on a Gaussian x_t.
    for (const double q : {2.5, 3.0, 3.5}) {
        const double predicted = 1.0 - d.cdf(q);
        const double binomial = std::sqrt(predicted * (1.0 - predicted) / n);
        EXPECT_LT(test::exceedance(peaks, q, storm.sam.sigma_td), predicted - 4.0 * binomial)
            << "q " << q;
    }
    // So is the largest peak: 3.7 to 5.0 sigma_TD over 8 seeds, below the 1 % quantile of the
    // largest of N peaks of (2.88), 6.7 sigma_TD (its most probable value is 8.5).
    const double largest = *std::max_element(peaks.begin(), peaks.end());
    EXPECT_LT(largest, storm.sam.sigma_td * tension::quantile_largest(d, n, 0.01));
}

} // namespace
} // namespace hawser::linedyn

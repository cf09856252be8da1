// The frequency-domain SAM (linearised drag) and its drag-based extremes against a time-domain
// simulation of the SAM equation with its quadratic drag (2.84), for the example's chain-wire-
// chain line at its 1250 kN pretension in 400 m of water, driven by a Pierson-Moskowitz-shaped
// fairlead motion (std 1.5 m along the top tangent, peak 0.55 rad/s), 3 hours, one seed. The
// long tier (tests/long/test_sam_time_domain_long.cpp) repeats it over 8 seeds and two sea
// states; docs/theory/line-dynamics.md, "Validation in the time domain", gives the numbers.
// The drag-based peak distribution (2.88) is checked where its premise holds, on the SAM
// equation's limit of a line that follows its fairlead (kE -> infinity).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <numbers>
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

// The line that follows its fairlead (u = x_t, the SAM equation as kE -> infinity) with the
// example line's m*, kG and c_Q times drag_scale: its linearised std and the inputs of (2.88)
// from the motion spectrum alone (sigma_u' = sigma_xt', c* = sqrt(8/pi) c_Q sigma_xt').
struct FollowingLine {
    SamCoefficients coefficients;
    double sigma_td = 0.0;
    double sigma_u_dot = 0.0;

    explicit FollowingLine(double drag_scale) {
        const StormCase storm;
        coefficients = storm.sam.coefficients;
        coefficients.drag *= drag_scale;
        // The simulation's band, fine enough that the trapezoidal rule errs by < 1e-4.
        const auto omega = test::frequency_grid(0.2, 2.0, 4000);
        const auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
        const auto integral = [&](auto&& f) {
            double sum = 0.0;
            for (std::size_t i = 1; i < omega.size(); ++i)
                sum += 0.5 * (f(omega[i]) * s[i] + f(omega[i - 1]) * s[i - 1]) *
                       (omega[i] - omega[i - 1]);
            return sum;
        };
        sigma_u_dot = std::sqrt(integral([](double w) { return w * w; }));
        const double damping = std::sqrt(8.0 / std::numbers::pi) * coefficients.drag * sigma_u_dot;
        sigma_td = std::sqrt(integral([&](double w) {
            const double real = coefficients.geometric_stiffness - w * w * coefficients.mass;
            return real * real + w * w * damping * damping;
        }));
    }

    std::vector<double> peaks() const {
        test::SamSimulation sim;
        sim.seed = 1;
        return test::cycle_peaks(test::simulate_following_line_tension(
            coefficients,
            [](double w) { return test::pm_motion_density(storm_sigma, storm_peak, w); },
            sim));
    }
};

// The tail of (2.88) against the simulated peaks: the share above q sigma_TD within 4 binomial
// std of the prediction (~2000 peaks of one 3 h record; peaks of one record are nearly
// independent), and the largest peak between the 1 % and 99 % quantiles of the largest of N.
void expect_the_tail_of_2_88(const FollowingLine& line,
                             const tension::DragPeakDistribution& d,
                             std::initializer_list<double> levels) {
    const auto peaks = line.peaks();
    const double n = static_cast<double>(peaks.size());
    for (const double q : levels) {
        const double predicted = 1.0 - d.cdf(q);
        const double binomial = std::sqrt(predicted * (1.0 - predicted) / n);
        EXPECT_TRUE(
            is_close(test::exceedance(peaks, q, line.sigma_td), predicted, 0.0, 4.0 * binomial))
            << "q " << q;
    }
    const double largest = *std::max_element(peaks.begin(), peaks.end()) / line.sigma_td;
    EXPECT_GT(largest, tension::quantile_largest(d, n, 0.01));
    EXPECT_LT(largest, tension::quantile_largest(d, n, 0.99));
}

TEST(SamTimeDomain, TheDragBasedPeakDistributionHoldsForALineThatFollowsItsFairlead) {
    // The example's drag: pure-drag limit, exponential peaks. Simulated above 3 sigma_TD: 7.7 %
    // of the peaks, (2.88) 7.4 %, Rayleigh 1.1 %.
    const FollowingLine line(1.0);
    const auto d =
        tension::drag_peak_distribution(line.sigma_td, line.coefficients.drag, line.sigma_u_dot);
    EXPECT_TRUE(d.pure_drag);
    expect_the_tail_of_2_88(line, d, {2.0, 2.5, 3.0, 3.5});
    // The premise matters: Rayleigh peaks would put 1.1 % above 3 sigma_TD, 11 binomial std away.
    const auto peaks = line.peaks();
    EXPECT_GT(test::exceedance(peaks, 3.0, line.sigma_td), 0.05);
}

TEST(SamTimeDomain, TheDragBasedPeakDistributionHoldsWithModerateDrag) {
    // A tenth of the drag: k = 0.34, far from the pure-drag limit; the tail lies on the
    // exponential branch above q0 = 1.27. Nearer q0 the narrow-band premise of (2.88) counts
    // the peaks of a broad-band record less well (above 1 sigma_TD simulated 56 %, (2.88) 51 %;
    // above 2 sigma_TD 11.9 % against 9.7 %): the extremes come from the tail, checked from 2.5.
    const FollowingLine line(0.1);
    const auto d =
        tension::drag_peak_distribution(line.sigma_td, line.coefficients.drag, line.sigma_u_dot);
    ASSERT_FALSE(d.pure_drag);
    EXPECT_GT(d.q0, 1.0);
    EXPECT_LT(d.q0, 2.0);
    expect_the_tail_of_2_88(line, d, {2.5, 3.0, 3.5});
}

} // namespace
} // namespace hawser::linedyn

// The line transfer function table (formats.md 4): multilinear interpolation with the ends held,
// validation at the member, and the WF dynamic-tension statistics of eq. (2.83) with |H| from
// the table (docs/theory/line-dynamics.md, "External transfer functions").

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/linedyn/transfer_table.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::linedyn {
namespace {

using test::is_close;
using test::throws_input_error;

/// A function that multilinear interpolation reproduces exactly: linear in each argument with
/// the others fixed (products of the four arguments included).
double multilinear(double omega, double T, double S, double D) {
    return 1.0e4 + 2.0e3 * omega + 0.01 * T + 500.0 * S + 3.0 * D + 1.0e-3 * T * omega +
           2.0 * S * D + 1.0e-6 * T * S * D * omega;
}

/// Two levels on each of T, S and D and three frequencies, moduli from `multilinear`.
LineTransferTable grid_table() {
    LineTransferTable table;
    table.title = "test grid";
    table.tension = {1.0e6, 3.0e6};
    table.deviation = {1.0, 4.0};
    table.depth = {100.0, 400.0};
    table.omega = {0.2, 0.6, 1.4};
    for (const double T : table.tension)
        for (const double S : table.deviation)
            for (const double D : table.depth)
                for (const double w : table.omega)
                    table.moduli.push_back(multilinear(w, T, S, D));
    return table;
}

/// One level of T, S and D: the curve alone.
LineTransferTable curve_table(std::vector<double> omega, std::vector<double> moduli) {
    LineTransferTable table;
    table.title = "one curve";
    table.tension = {2.0e6};
    table.deviation = {3.0};
    table.depth = {200.0};
    table.omega = std::move(omega);
    table.moduli = std::move(moduli);
    return table;
}

// Interpolation of values of order 1e4..1e5 N/m: a few round-offs of the weights and the sums
// (about 1e-16 relative each), so 1e-13 relative is a safe bound for "exact to round-off".
constexpr double round_off = 1e-13;

TEST(LineTransferTable, CurvesAreStoredFrequencyFastestThenDepthDeviationTension) {
    const LineTransferTable table = grid_table();
    EXPECT_NO_THROW(validate(table));
    EXPECT_EQ(table.index(0, 0, 0, 2), 2U);
    EXPECT_EQ(table.index(0, 0, 1, 0), 3U);
    EXPECT_EQ(table.index(0, 1, 0, 0), 6U);
    EXPECT_EQ(table.index(1, 0, 0, 0), 12U);
    const auto curve = table.curve(1, 0, 1);
    ASSERT_EQ(curve.size(), 3U);
    EXPECT_EQ(curve[1], multilinear(0.6, 3.0e6, 1.0, 400.0));
}

TEST(LineTransferTable, ReproducesEveryNodeExactly) {
    const LineTransferTable table = grid_table();
    for (std::size_t it = 0; it < 2; ++it)
        for (std::size_t is = 0; is < 2; ++is)
            for (std::size_t id = 0; id < 2; ++id)
                for (std::size_t k = 0; k < 3; ++k)
                    EXPECT_EQ(table.modulus(table.omega[k],
                                            table.tension[it],
                                            table.deviation[is],
                                            table.depth[id]),
                              table.moduli[table.index(it, is, id, k)]);
}

TEST(LineTransferTable, IsLinearBetweenLevelsOnEachAxis) {
    const LineTransferTable table = grid_table();
    // Midpoints of one axis: the mean of the two nodes around it.
    EXPECT_TRUE(
        is_close(table.modulus(1.0, 1.0e6, 1.0, 100.0),
                 0.5 * (multilinear(0.6, 1.0e6, 1.0, 100.0) + multilinear(1.4, 1.0e6, 1.0, 100.0)),
                 round_off,
                 0.0));
    EXPECT_TRUE(
        is_close(table.modulus(0.2, 2.0e6, 4.0, 400.0),
                 0.5 * (multilinear(0.2, 1.0e6, 4.0, 400.0) + multilinear(0.2, 3.0e6, 4.0, 400.0)),
                 round_off,
                 0.0));
    EXPECT_TRUE(
        is_close(table.modulus(0.6, 3.0e6, 2.5, 100.0),
                 0.5 * (multilinear(0.6, 3.0e6, 1.0, 100.0) + multilinear(0.6, 3.0e6, 4.0, 100.0)),
                 round_off,
                 0.0));
    EXPECT_TRUE(
        is_close(table.modulus(1.4, 1.0e6, 1.0, 250.0),
                 0.5 * (multilinear(1.4, 1.0e6, 1.0, 100.0) + multilinear(1.4, 1.0e6, 1.0, 400.0)),
                 round_off,
                 0.0));
    // Anywhere inside: a multilinear function is reproduced, all four axes at once.
    for (const double w : {0.25, 0.6, 0.99, 1.3})
        for (const double T : {1.2e6, 2.9e6})
            for (const double S : {1.5, 3.7})
                for (const double D : {150.0, 399.0})
                    EXPECT_TRUE(is_close(
                        table.modulus(w, T, S, D), multilinear(w, T, S, D), round_off, 0.0))
                        << w << ' ' << T << ' ' << S << ' ' << D;
}

TEST(LineTransferTable, HoldsTheEndLevelsOutsideTheGrid) {
    const LineTransferTable table = grid_table();
    // Each axis on its own beyond either end, then all at once: the value at the nearest end.
    EXPECT_EQ(table.modulus(0.0, 1.0e6, 1.0, 100.0), multilinear(0.2, 1.0e6, 1.0, 100.0));
    EXPECT_EQ(table.modulus(5.0, 1.0e6, 1.0, 100.0), multilinear(1.4, 1.0e6, 1.0, 100.0));
    EXPECT_EQ(table.modulus(0.6, 9.0e6, 1.0, 100.0), multilinear(0.6, 3.0e6, 1.0, 100.0));
    EXPECT_EQ(table.modulus(0.6, 0.0, 4.0, 100.0), multilinear(0.6, 1.0e6, 4.0, 100.0));
    EXPECT_EQ(table.modulus(0.6, 1.0e6, 0.1, 400.0), multilinear(0.6, 1.0e6, 1.0, 400.0));
    EXPECT_EQ(table.modulus(0.6, 1.0e6, 9.0, 400.0), multilinear(0.6, 1.0e6, 4.0, 400.0));
    EXPECT_EQ(table.modulus(0.6, 1.0e6, 1.0, 50.0), multilinear(0.6, 1.0e6, 1.0, 100.0));
    EXPECT_EQ(table.modulus(0.6, 1.0e6, 1.0, 1000.0), multilinear(0.6, 1.0e6, 1.0, 400.0));
    EXPECT_EQ(table.modulus(3.0, 1.0e7, 0.0, 2000.0), multilinear(1.4, 3.0e6, 1.0, 400.0));
    // Clamped on one axis, interpolated on another.
    EXPECT_TRUE(
        is_close(table.modulus(1.0, 9.0e6, 1.0, 100.0),
                 0.5 * (multilinear(0.6, 3.0e6, 1.0, 100.0) + multilinear(1.4, 3.0e6, 1.0, 100.0)),
                 round_off,
                 0.0));
}

TEST(LineTransferTable, ASingleLevelMakesItsAxisIrrelevant) {
    LineTransferTable table = grid_table();
    // Keep only the first deviation level: 2 x 1 x 2 curves.
    std::vector<double> kept;
    for (std::size_t it = 0; it < 2; ++it)
        for (std::size_t id = 0; id < 2; ++id)
            for (const double m : table.curve(it, 0, id))
                kept.push_back(m);
    table.deviation = {1.0};
    table.moduli = kept;
    ASSERT_NO_THROW(validate(table));
    const double at_level = table.modulus(0.9, 2.0e6, 1.0, 300.0);
    for (const double S : {0.0, 0.5, 1.0, 2.0, 100.0})
        EXPECT_EQ(table.modulus(0.9, 2.0e6, S, 300.0), at_level) << S;
    EXPECT_TRUE(is_close(at_level, multilinear(0.9, 2.0e6, 1.0, 300.0), round_off, 0.0));
    // A single frequency: the curve is a constant.
    const LineTransferTable flat = curve_table({0.5}, {7.0e4});
    for (const double w : {0.0, 0.5, 3.0})
        EXPECT_EQ(flat.modulus(w, 1.0, 1.0, 1.0), 7.0e4);
}

TEST(LineTransferTable, ValidateNamesTheMember) {
    const auto broken = [](auto change) {
        LineTransferTable table = grid_table();
        change(table);
        return [table] { validate(table); };
    };
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) { t.tension.clear(); }),
                                   "LineTransferTable::tension"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) {
                                       t.tension = {1, 2, 3, 4, 5};
                                   }),
                                   "LineTransferTable::tension",
                                   "5 tension levels, 1 to 4 are allowed"));
    EXPECT_TRUE(throws_input_error(
        broken([](LineTransferTable& t) {
            t.deviation = {4.0, 1.0};
        }),
        "LineTransferTable::deviation",
        "standard deviation 2 (1 m) must be larger than standard deviation 1 (4 m)"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) { t.depth[0] = 0.0; }),
                                   "LineTransferTable::depth",
                                   "must be finite and > 0"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) {
                                       t.omega = {0, 1, 2, 3, 4, 5, 6, 7, 8};
                                   }),
                                   "LineTransferTable::omega",
                                   "9 frequencies, 1 to 8 are allowed"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) { t.omega[0] = NAN; }),
                                   "LineTransferTable::omega"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) { t.moduli.pop_back(); }),
                                   "LineTransferTable::moduli",
                                   "23 moduli, the axes need 24"));
    EXPECT_TRUE(throws_input_error(broken([](LineTransferTable& t) { t.moduli[5] = -1.0; }),
                                   "LineTransferTable::moduli",
                                   "modulus 6 must be finite and >= 0"));
    EXPECT_TRUE(throws_input_error([] { (void)grid_table().modulus(NAN, 1.0, 1.0, 1.0); },
                                   "LineTransferTable::modulus(omega)"));
    EXPECT_TRUE(throws_input_error([] { (void)grid_table().modulus(1.0, 1.0, 1.0, INFINITY); },
                                   "LineTransferTable::modulus(depth)"));
}

/// Uniform grid of n points on [a, b].
std::vector<double> uniform(double a, double b, std::size_t n) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
    return x;
}

/// A Gaussian bump of top motion at 0.7 rad/s, 0.1 rad/s wide, of the given variance
/// [m^2 s/rad]; beyond 6 widths from its centre it holds less than 1e-16 of that variance.
std::vector<double> bump(const std::vector<double>& omega, double variance) {
    constexpr double centre = 0.7, width = 0.1;
    std::vector<double> s;
    for (const double w : omega) {
        const double x = (w - centre) / width;
        s.push_back(variance / (width * std::sqrt(std::numbers::pi)) * std::exp(-x * x));
    }
    return s;
}

TEST(WfTensionStatistics, AConstantModulusScalesTheMotion) {
    constexpr double k = 1.23e5; // N/m
    const LineTransferTable table = curve_table({0.0, 2.0}, {k, k});
    const auto omega = uniform(0.0, 1.6, 301);
    const auto s = bump(omega, 2.0);
    const WfTensionStatistics r = wf_tension_statistics(table, omega, s, 2.0e6, 250.0);
    // sum k^2 S_i against k^2 sum S_i: the same sums but for the order of rounding.
    EXPECT_TRUE(is_close(r.sigma_tension, k * r.sigma_motion, 1e-14, 0.0));
    double m2 = 0.0;
    for (std::size_t i = 0; i + 1 < omega.size(); ++i)
        m2 += 0.5 * (omega[i + 1] - omega[i]) *
              (omega[i] * omega[i] * s[i] + omega[i + 1] * omega[i + 1] * s[i + 1]);
    EXPECT_TRUE(is_close(r.sigma_tension_rate, k * std::sqrt(m2), 1e-14, 0.0));
    // The bump's variance: its tails beyond the grid hold less than 1e-16 of it, and the
    // trapezoid rule on a Gaussian with 19 points per width errs far less than that; what is
    // left is the round-off of 300 terms.
    EXPECT_TRUE(is_close(r.sigma_motion * r.sigma_motion, 2.0, 1e-13, 0.0));
    EXPECT_TRUE(r.warnings.empty());
}

TEST(WfTensionStatistics, AModulusLinearInFrequencyMatchesTheHandIntegral) {
    // H = a + b w from the two table points w = 0 and w = 2; S = S0 on [w1, w2] on a grid of
    // unequal steps h_i.
    constexpr double a = 2.0e4, b = 3.0e4, S0 = 0.8, w1 = 0.4, w2 = 1.6;
    const LineTransferTable table = curve_table({0.0, 2.0}, {a, a + 2.0 * b});
    std::vector<double> omega = {w1};
    for (double h = 0.001; omega.back() + h < w2; h *= 1.01)
        omega.push_back(omega.back() + h);
    omega.push_back(w2);
    const std::vector<double> s(omega.size(), S0);
    const WfTensionStatistics r = wf_tension_statistics(table, omega, s, 1.0e6, 300.0);

    const auto H = [&](double w) { return a + b * w; };
    // int S0 (a + b w)^2 dw = S0 [(a + b w)^3 / (3 b)], by hand.
    const double exact = S0 * (std::pow(H(w2), 3) - std::pow(H(w1), 3)) / (3.0 * b);
    // The trapezoid rule on a quadratic errs by exactly sum h_i^3 f'' / 12, f'' = 2 b^2 S0.
    double correction = 0.0;
    for (std::size_t i = 0; i + 1 < omega.size(); ++i)
        correction += std::pow(omega[i + 1] - omega[i], 3) * 2.0 * b * b * S0 / 12.0;
    // Both sides sum some 260 terms of about 1e-16 relative round-off each: 1e-12 covers them.
    EXPECT_TRUE(is_close(r.sigma_tension * r.sigma_tension, exact + correction, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.sigma_motion, std::sqrt(S0 * (w2 - w1)), 1e-12, 0.0));

    // int S0 w^2 (a + b w)^2 dw = S0 [a^2 w^3/3 + a b w^4/2 + b^2 w^5/5]; the trapezoid error is
    // at most (w2 - w1) h_max^2 max|f''| / 12 with f'' = S0 (2 a^2 + 12 a b w + 12 b^2 w^2).
    const auto F = [&](double w) {
        return S0 * (a * a * std::pow(w, 3) / 3.0 + a * b * std::pow(w, 4) / 2.0 +
                     b * b * std::pow(w, 5) / 5.0);
    };
    double h_max = 0.0;
    for (std::size_t i = 0; i + 1 < omega.size(); ++i)
        h_max = std::max(h_max, omega[i + 1] - omega[i]);
    const double f2_max = S0 * (2.0 * a * a + 12.0 * a * b * w2 + 12.0 * b * b * w2 * w2);
    const double bound = (w2 - w1) * h_max * h_max * f2_max / 12.0;
    EXPECT_TRUE(is_close(r.sigma_tension_rate * r.sigma_tension_rate, F(w2) - F(w1), 0.0, bound));
    EXPECT_TRUE(r.warnings.empty());
}

TEST(WfTensionStatistics, EntersTheTableAtTheMotionsOwnStandardDeviation) {
    const LineTransferTable table = grid_table();
    const auto omega = uniform(0.2, 1.4, 121);
    const auto s = bump(omega, 4.0);
    const WfTensionStatistics r = wf_tension_statistics(table, omega, s, 2.5e6, 180.0);
    ASSERT_GT(r.sigma_motion, 1.0); // inside the deviation levels 1..4 m: interpolated
    ASSERT_LT(r.sigma_motion, 4.0);
    double variance = 0.0;
    const auto f = [&](std::size_t i) {
        const double H = table.modulus(omega[i], 2.5e6, r.sigma_motion, 180.0);
        return H * H * s[i];
    };
    for (std::size_t i = 0; i + 1 < omega.size(); ++i)
        variance += 0.5 * (omega[i + 1] - omega[i]) * (f(i) + f(i + 1));
    // The same sums in the same order.
    EXPECT_TRUE(is_close(r.sigma_tension, std::sqrt(variance), 1e-14, 0.0));
    EXPECT_TRUE(r.warnings.empty());
}

TEST(WfTensionStatistics, ReportsTheAxesHeldAtTheirEnds) {
    const LineTransferTable table = grid_table();
    // Grid points halfway between hundredths, so that none falls on a table frequency.
    const auto omega = uniform(0.105, 2.005, 191);
    std::vector<double> s = bump(omega, 4.0); // sigma 2 m: inside the deviation levels
    s.back() = 1e-3;                          // some motion at 2 rad/s, above the table's 1.4 rad/s
    const WfTensionStatistics r = wf_tension_statistics(table, omega, s, 5.2e6, 90.0);
    ASSERT_EQ(r.warnings.size(), 4U);
    EXPECT_EQ(r.warnings[0],
              "tension 5.2e+06 N above the table's largest level 3e+06 N: held at it");
    EXPECT_EQ(r.warnings[1], "water depth 90 m below the table's smallest level 100 m: held at it");
    EXPECT_EQ(r.warnings[2],
              "top motion at frequencies 0.105 to 0.195 rad/s below the table's smallest "
              "frequency 0.2 rad/s: the modulus is held at its value there");
    EXPECT_EQ(r.warnings[3],
              "top motion at frequencies 1.405 to 2.005 rad/s above the table's largest frequency "
              "1.4 rad/s: the modulus is held at its value there");
    // Held means: the same as at the end levels themselves.
    const WfTensionStatistics held = wf_tension_statistics(table, omega, s, 3.0e6, 100.0);
    EXPECT_EQ(r.sigma_tension, held.sigma_tension);
    EXPECT_EQ(held.warnings.size(), 2U); // the frequencies only

    // Motion below the deviation levels; none outside the frequencies (zero density there).
    std::vector<double> small(omega.size(), 0.0);
    for (std::size_t i = 0; i < omega.size(); ++i)
        if (omega[i] >= 0.5 && omega[i] <= 0.7) small[i] = 1e-2;
    const WfTensionStatistics low = wf_tension_statistics(table, omega, small, 1.0e6, 100.0);
    ASSERT_EQ(low.warnings.size(), 1U);
    // sigma = sqrt(1e-2 x 0.2) m: 20 points 0.01 apart at 1e-2 m^2 s/rad.
    EXPECT_EQ(low.warnings[0],
              "standard deviation of the top motion 0.0447214 m below the table's smallest level "
              "1 m: held at it");
}

TEST(WfTensionStatistics, RefusesBadInputAtTheParameter) {
    const LineTransferTable table = grid_table();
    const std::vector<double> omega = {0.2, 0.5, 0.9};
    const std::vector<double> s = {0.1, 0.3, 0.1};
    const auto call = [&](std::vector<double> w, std::vector<double> d, double T, double D) {
        return [=] { (void)wf_tension_statistics(table, w, d, T, D); };
    };
    EXPECT_TRUE(throws_input_error(call({0.2}, {0.1}, 1e6, 100), "wf_tension_statistics(omega)"));
    EXPECT_TRUE(throws_input_error(call({0.2, 0.2, 0.3}, s, 1e6, 100),
                                   "wf_tension_statistics(omega)",
                                   "frequency 2 is 0.2 rad/s"));
    EXPECT_TRUE(
        throws_input_error(call({-0.1, 0.2, 0.3}, s, 1e6, 100), "wf_tension_statistics(omega)"));
    EXPECT_TRUE(throws_input_error(call(omega, {0.1, 0.3}, 1e6, 100),
                                   "wf_tension_statistics(motion_spectrum)",
                                   "2 densities for 3 frequencies"));
    EXPECT_TRUE(throws_input_error(call(omega, {0.1, -0.3, 0.1}, 1e6, 100),
                                   "wf_tension_statistics(motion_spectrum)"));
    EXPECT_TRUE(throws_input_error(call(omega, {0.1, NAN, 0.1}, 1e6, 100),
                                   "wf_tension_statistics(motion_spectrum)"));
    EXPECT_TRUE(
        throws_input_error(call(omega, s, NAN, 100), "wf_tension_statistics(mean_tension)"));
    EXPECT_TRUE(
        throws_input_error(call(omega, s, -1.0, 100), "wf_tension_statistics(mean_tension)"));
    EXPECT_TRUE(throws_input_error(call(omega, s, 1e6, 0.0), "wf_tension_statistics(water_depth)"));
    LineTransferTable broken = table;
    broken.omega[2] = 0.1;
    EXPECT_TRUE(throws_input_error([&] { (void)wf_tension_statistics(broken, omega, s, 1e6, 100); },
                                   "LineTransferTable::omega"));
}

} // namespace
} // namespace hawser::linedyn

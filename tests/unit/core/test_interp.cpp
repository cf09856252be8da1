// Unit tests of hawser/core/interp: linear and monotone cubic (PCHIP) interpolation.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/interp.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace {

using hawser::Extrapolation;
using hawser::LinearInterpolator;
using hawser::MonotoneCubic;
using hawser::test::is_close;
using hawser::test::throws_input_error;

// Round-off of a few operations on O(1) numbers.
constexpr double exact_rtol = 1e-14;
constexpr double exact_atol = 1e-14;

// A straight line y = 3 - 0.5 x sampled on an uneven grid.
const std::vector<double> line_x{-2.0, -0.5, 0.0, 1.25, 4.0, 4.5};
double line(double x) {
    return 3.0 - 0.5 * x;
}
std::vector<double> line_y() {
    std::vector<double> y;
    for (double x : line_x)
        y.push_back(line(x));
    return y;
}

// Data with a steep step between flat parts: a natural cubic spline through them overshoots
// (see NaturalSplineOvershootsTheStepData); PCHIP must not.
const std::vector<double> step_x{0.0, 1.0, 2.5, 3.0, 4.5, 6.0};
const std::vector<double> step_y{0.0, 0.2, 0.3, 2.0, 2.1, 2.15};

// Natural cubic spline value at `at` (second derivatives by the tridiagonal system), used only to
// show that the step data are a real test of monotonicity.
double natural_spline(const std::vector<double>& x, const std::vector<double>& y, double at) {
    const std::size_t n = x.size();
    std::vector<double> m(n, 0.0), c(n, 0.0), r(n, 0.0); // second derivatives, Thomas sweep
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = x[i] - x[i - 1];
        const double h1 = x[i + 1] - x[i];
        const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        r[i] = (6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0) - h0 * r[i - 1]) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i)
        m[i] = r[i] - c[i] * m[i + 1];
    std::size_t k = 0;
    while (k + 2 < n && at > x[k + 1])
        ++k;
    const double h = x[k + 1] - x[k];
    const double a = (x[k + 1] - at) / h;
    const double b = (at - x[k]) / h;
    return a * y[k] + b * y[k + 1] +
           ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6.0;
}

// ------------------------------------------------------------------------------------------------
// LinearInterpolator

TEST(LinearInterpolator, IsExactOnLinearData) {
    const LinearInterpolator table(line_x, line_y());
    for (double x : {-2.0, -1.3, -0.5, 0.2, 1.25, 3.999, 4.5}) {
        EXPECT_TRUE(is_close(table.value(x), line(x), exact_rtol, exact_atol)) << "x = " << x;
        EXPECT_TRUE(is_close(table.derivative(x), -0.5, exact_rtol, exact_atol)) << "x = " << x;
    }
}

TEST(LinearInterpolator, InterpolatesBetweenNodes) {
    const LinearInterpolator table({0.0, 2.0, 3.0}, {1.0, 5.0, 2.0});
    EXPECT_TRUE(is_close(table.value(0.5), 2.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(table.value(2.5), 3.5, exact_rtol, exact_atol));
    // At an interior node the derivative is that of the interval to its right.
    EXPECT_TRUE(is_close(table.derivative(2.0), -3.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(table.derivative(3.0), -3.0, exact_rtol, exact_atol));
}

TEST(LinearInterpolator, FollowsEachExtrapolationPolicy) {
    const std::vector<double> x{0.0, 1.0, 2.0};
    const std::vector<double> y{0.0, 1.0, 4.0};
    const LinearInterpolator hold(x, y, Extrapolation::hold);
    EXPECT_EQ(hold.value(-1.0), 0.0);
    EXPECT_EQ(hold.value(5.0), 4.0);
    EXPECT_EQ(hold.derivative(5.0), 0.0);

    const LinearInterpolator linear(x, y, Extrapolation::linear);
    EXPECT_TRUE(is_close(linear.value(-1.0), -1.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(linear.value(3.0), 7.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(linear.derivative(3.0), 3.0, exact_rtol, exact_atol));

    const LinearInterpolator strict(x, y); // the default refuses to guess
    EXPECT_EQ(strict.extrapolation(), Extrapolation::throw_error);
    EXPECT_TRUE(throws_input_error([&] { (void)strict.value(2.0 + 1e-9); },
                                   "LinearInterpolator::value(x)",
                                   "lies outside the table range [0, 2]"));
    EXPECT_TRUE(throws_input_error([&] { (void)strict.derivative(-1e-9); },
                                   "LinearInterpolator::derivative(x)"));
    EXPECT_NO_THROW((void)strict.value(2.0)); // the ends themselves are inside
}

TEST(LinearInterpolator, InverseOfIncreasingAndDecreasingTables) {
    const LinearInterpolator up({0.0, 1.0, 3.0}, {10.0, 20.0, 21.0});
    EXPECT_TRUE(is_close(up.inverse(15.0), 0.5, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(up.inverse(20.5), 2.0, exact_rtol, exact_atol));
    const LinearInterpolator down({0.0, 1.0, 3.0}, {21.0, 20.0, 10.0}, Extrapolation::hold);
    EXPECT_TRUE(is_close(down.inverse(15.0), 2.0, exact_rtol, exact_atol));
    EXPECT_EQ(down.inverse(30.0), 0.0); // hold: the end where y is exceeded
    EXPECT_EQ(down.inverse(0.0), 3.0);
    EXPECT_TRUE(
        throws_input_error([&] { (void)up.inverse(9.0); }, "LinearInterpolator::inverse(y)"));
    const LinearInterpolator bump({0.0, 1.0, 2.0}, {0.0, 1.0, 0.5});
    EXPECT_TRUE(throws_input_error([&] { (void)bump.inverse(0.7); }, "LinearInterpolator(y)"));
}

// ------------------------------------------------------------------------------------------------
// Bad tables (both classes validate the same way)

TEST(Interpolators, RejectBadTables) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Bad {
        std::vector<double> x, y;
        std::string parameter; // the constructor's parameter the error names
    };
    const std::vector<Bad> bad{
        {{1.0}, {1.0}, "x"},                     // fewer than 2 points
        {{}, {}, "x"},                           // empty
        {{0.0, 1.0}, {1.0}, "y"},                // sizes differ
        {{0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}, "x"}, // x repeated
        {{0.0, 2.0, 1.0}, {0.0, 1.0, 2.0}, "x"}, // x decreasing
        {{0.0, nan, 2.0}, {0.0, 1.0, 2.0}, "x"}, // NaN in x
        {{0.0, 1.0, 2.0}, {0.0, nan, 2.0}, "y"}, // NaN in y
        {{0.0, 1.0, inf}, {0.0, 1.0, 2.0}, "x"}, // infinite x
    };
    for (const auto& [x, y, parameter] : bad) {
        EXPECT_TRUE(throws_input_error([&] { LinearInterpolator(x, y); },
                                       "LinearInterpolator(" + parameter + ")"))
            << x.size() << " points";
        EXPECT_TRUE(
            throws_input_error([&] { MonotoneCubic(x, y); }, "MonotoneCubic(" + parameter + ")"))
            << x.size() << " points";
    }
}

TEST(Interpolators, ErrorMessagesCarryTheOffendingNumbers) {
    EXPECT_TRUE(throws_input_error(
        [] {
            MonotoneCubic({0.0, 2.0, 1.5}, {0.0, 1.0, 2.0});
        },
        "MonotoneCubic(x)",
        "x[2] = 1.5 <= x[1] = 2"));
}

// ------------------------------------------------------------------------------------------------
// MonotoneCubic

TEST(MonotoneCubic, IsExactOnLinearData) {
    const MonotoneCubic table(line_x, line_y());
    for (double x : {-2.0, -1.3, -0.5, 0.2, 1.25, 2.7, 3.999, 4.5}) {
        // PCHIP slopes of linear data equal the secant, so the cubic terms cancel exactly up to
        // round-off.
        EXPECT_TRUE(is_close(table.value(x), line(x), exact_rtol, exact_atol)) << "x = " << x;
        EXPECT_TRUE(is_close(table.derivative(x), -0.5, exact_rtol, exact_atol)) << "x = " << x;
    }
}

TEST(MonotoneCubic, PassesThroughTheNodes) {
    const MonotoneCubic table(step_x, step_y);
    for (std::size_t i = 0; i < step_x.size(); ++i)
        EXPECT_TRUE(is_close(table.value(step_x[i]), step_y[i], exact_rtol, exact_atol)) << i;
}

TEST(MonotoneCubic, MatchesSciPyPchipInterpolator) {
    // Reference: scipy.interpolate.PchipInterpolator(step_x, step_y) (SciPy 1.10.1), value and
    // first derivative, printed with repr() (17 digits).
    struct Row {
        double x, value, derivative;
    };
    const Row rows[] = {
        {0.5, 0.11873563218390806, 0.21080459770114945},
        {1.7, 0.23847431975276145, 0.03388353660319966},
        {2.75, 1.15, 5.022137404580152},
        {3.9, 2.077624427480916, 0.04083460559796444},
        {5.5, 2.1382716049382715, 0.029629629629629502},
    };
    const MonotoneCubic table(step_x, step_y);
    for (const Row& row : rows) {
        // Same formulas as SciPy, evaluated in a different order: agreement to a few ulps.
        EXPECT_TRUE(is_close(table.value(row.x), row.value, 1e-13, 1e-15)) << "x = " << row.x;
        EXPECT_TRUE(is_close(table.derivative(row.x), row.derivative, 1e-12, 1e-14))
            << "x = " << row.x;
    }
    const double scipy_slopes[] = {0.25333333333333335,
                                   0.10344827586206895,
                                   0.15572519083969463,
                                   0.15572519083969474,
                                   0.044444444444444356,
                                   0.016666666666666455};
    for (std::size_t i = 0; i < step_x.size(); ++i)
        // The last slopes are differences of nearly equal numbers in SciPy: a looser atol.
        EXPECT_TRUE(is_close(table.slopes()[i], scipy_slopes[i], 1e-12, 1e-14)) << "node " << i;
}

TEST(MonotoneCubic, NaturalSplineOvershootsTheStepData) {
    // Guards the next test: the data must be ones that a natural spline gets wrong.
    double highest = -1.0;
    double lowest = 1.0;
    for (int k = 0; k <= 600; ++k) {
        const double x = step_x.front() + (step_x.back() - step_x.front()) * k / 600.0;
        highest = std::max(highest, natural_spline(step_x, step_y, x));
        lowest = std::min(lowest, natural_spline(step_x, step_y, x));
    }
    EXPECT_GT(highest, step_y.back() + 0.5); // SciPy's CubicSpline(natural) reaches 2.77
    EXPECT_LT(lowest, step_y.front() - 0.3); // and -0.42
}

TEST(MonotoneCubic, PreservesMonotonicityWithoutOvershoot) {
    const MonotoneCubic table(step_x, step_y);
    constexpr int samples = 6000;
    double previous = table.value(step_x.front());
    for (int k = 1; k <= samples; ++k) {
        const double x = step_x.front() + (step_x.back() - step_x.front()) * k / samples;
        const double v = table.value(x);
        EXPECT_GE(v, previous) << "not monotone at x = " << x;
        EXPECT_GE(table.derivative(x), 0.0) << "negative slope at x = " << x;
        previous = v;
    }
}

TEST(MonotoneCubic, EachPieceStaysBetweenItsNodeValues) {
    // Non-monotone data: PCHIP puts zero slopes at the extrema and never leaves the data range
    // of an interval.
    const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
    const std::vector<double> y{1.0, 3.0, 3.0, -1.0, 0.0, -4.0};
    const MonotoneCubic table(x, y);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double low = std::min(y[i], y[i + 1]);
        const double high = std::max(y[i], y[i + 1]);
        for (int k = 0; k <= 100; ++k) {
            const double at = x[i] + (x[i + 1] - x[i]) * k / 100.0;
            const double v = table.value(at);
            // Round-off of the Hermite sum on O(1) values.
            EXPECT_GE(v, low - 1e-14) << "x = " << at;
            EXPECT_LE(v, high + 1e-14) << "x = " << at;
        }
    }
    EXPECT_EQ(table.slopes()[1], 0.0); // the flat top 3, 3
    EXPECT_EQ(table.slopes()[3], 0.0); // the local minimum -1
}

TEST(MonotoneCubic, DerivativeMatchesFiniteDifferences) {
    const MonotoneCubic table(step_x, step_y);
    // Central differences with h = 1e-6 on O(1) values: truncation h^2 f'''/6 ~ 1e-11 (f''' is
    // at most ~50 here), round-off eps/h ~ 2e-10. 1e-8 covers both with margin.
    constexpr double h = 1e-6;
    constexpr double fd_atol = 1e-8;
    for (double x : {0.3, 0.99, 1.4, 2.6, 2.75, 2.95, 3.2, 4.4, 5.9}) {
        const double fd = (table.value(x + h) - table.value(x - h)) / (2.0 * h);
        EXPECT_TRUE(is_close(table.derivative(x), fd, 0.0, fd_atol)) << "x = " << x;
    }
}

TEST(MonotoneCubic, DerivativeIsContinuousAtTheNodes) {
    const MonotoneCubic table(step_x, step_y);
    for (std::size_t i = 1; i + 1 < step_x.size(); ++i) {
        // 1e-9 either side: the slope changes by at most |f''|·1e-9 ~ 1e-7.
        const double left = table.derivative(step_x[i] - 1e-9);
        const double right = table.derivative(step_x[i] + 1e-9);
        EXPECT_TRUE(is_close(left, right, 0.0, 1e-7)) << "node " << i;
        EXPECT_TRUE(is_close(table.derivative(step_x[i]), table.slopes()[i], 0.0, 1e-15));
    }
}

TEST(MonotoneCubic, TwoPointsGiveAStraightLine) {
    const MonotoneCubic table({1.0, 3.0}, {2.0, 6.0}, Extrapolation::linear);
    EXPECT_TRUE(is_close(table.value(2.5), 5.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(table.derivative(1.2), 2.0, exact_rtol, exact_atol));
    EXPECT_TRUE(is_close(table.value(4.0), 8.0, exact_rtol, exact_atol));
}

TEST(MonotoneCubic, FollowsEachExtrapolationPolicy) {
    const MonotoneCubic hold(step_x, step_y, Extrapolation::hold);
    EXPECT_EQ(hold.value(-1.0), step_y.front());
    EXPECT_EQ(hold.value(7.0), step_y.back());
    EXPECT_EQ(hold.derivative(7.0), 0.0);

    const MonotoneCubic linear(step_x, step_y, Extrapolation::linear);
    const double end_slope = linear.slopes().back();
    EXPECT_TRUE(is_close(linear.value(7.0), step_y.back() + end_slope, exact_rtol, exact_atol));
    EXPECT_EQ(linear.derivative(7.0), end_slope);
    // Value and slope are continuous across the table end.
    EXPECT_TRUE(is_close(linear.value(6.0 + 1e-12), linear.value(6.0), 0.0, 1e-12));

    const MonotoneCubic strict(step_x, step_y);
    EXPECT_TRUE(throws_input_error([&] { (void)strict.value(-0.1); }, "MonotoneCubic::value(x)"));
    EXPECT_TRUE(
        throws_input_error([&] { (void)strict.derivative(6.1); }, "MonotoneCubic::derivative(x)"));
}

TEST(MonotoneCubic, InverseRoundTrips) {
    const MonotoneCubic table(step_x, step_y);
    for (double x : {0.0, 0.4, 1.0, 2.2, 2.5, 2.8, 3.7, 5.1, 6.0}) {
        // The inverse solves to the default x_tolerance 1e-12·(1 + |x|).
        EXPECT_TRUE(is_close(table.inverse(table.value(x)), x, 1e-12, 1e-12)) << "x = " << x;
    }
    for (double y : {0.05, 0.25, 1.0, 1.9, 2.12}) {
        // Back through value(): the slope is at most ~5, so y is met to ~5e-12.
        EXPECT_TRUE(is_close(table.value(table.inverse(y)), y, 0.0, 1e-11)) << "y = " << y;
    }
}

TEST(MonotoneCubic, InverseOfDecreasingData) {
    // Distance -> anchor tension style table, decreasing.
    const std::vector<double> x{100.0, 200.0, 300.0, 400.0};
    const std::vector<double> y{900.0, 400.0, 150.0, 100.0};
    const MonotoneCubic table(x, y, Extrapolation::hold);
    for (double target : {850.0, 400.0, 222.0, 101.0}) {
        // Tension scale 1e3: the round-trip error is slope (~5) times the x tolerance (~4e-10).
        EXPECT_TRUE(is_close(table.value(table.inverse(target)), target, 0.0, 1e-8));
    }
    EXPECT_EQ(table.inverse(1000.0), 100.0); // hold: the end whose y is exceeded
    EXPECT_EQ(table.inverse(50.0), 400.0);
}

TEST(MonotoneCubic, InverseErrors) {
    const MonotoneCubic strict(step_x, step_y);
    EXPECT_TRUE(
        throws_input_error([&] { (void)strict.inverse(2.2); }, "MonotoneCubic::inverse(y)"));
    EXPECT_TRUE(
        throws_input_error([&] { (void)strict.inverse(-0.1); }, "MonotoneCubic::inverse(y)"));

    const MonotoneCubic bump({0.0, 1.0, 2.0}, {0.0, 1.0, 0.5}, Extrapolation::hold);
    EXPECT_TRUE(throws_input_error([&] { (void)bump.inverse(0.7); }, "MonotoneCubic(y)"));

    // Linear extrapolation of the inverse with the end slope, and no answer for a zero slope.
    const MonotoneCubic linear({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, Extrapolation::linear);
    EXPECT_TRUE(is_close(linear.inverse(3.0), 3.0, exact_rtol, exact_atol));
    // A flat last piece (y repeats at the end, so the table is not strictly monotone for the
    // inverse, but value() extrapolates it flat).
    const MonotoneCubic flat_end({0.0, 1.0, 2.0}, {0.0, 2.0, 2.0}, Extrapolation::linear);
    EXPECT_EQ(flat_end.slopes().back(), 0.0);
    EXPECT_EQ(flat_end.value(5.0), 2.0);
    // Increasing data whose end slope the shape-preserving end formula sets to zero.
    const MonotoneCubic zero_end({0.0, 1.0, 1.1}, {0.0, 1.0, 1.0001}, Extrapolation::linear);
    ASSERT_EQ(zero_end.slopes().back(), 0.0);
    EXPECT_TRUE(throws_input_error(
        [&] { (void)zero_end.inverse(2.0); }, "MonotoneCubic::inverse(y)", "end slope is zero"));
}

} // namespace

#include "hawser/core/interp.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser {

namespace {

/// Fritsch–Carlson: a cubic Hermite piece is monotone when each end slope is at most this
/// multiple of the interval's secant slope (and has its sign).
constexpr double fritsch_carlson_limit = 3.0;

/// Validates a table and returns the direction of y (+1, -1 or 0, see direction_). A bad table
/// is an InputError at the constructor's parameter x or y.
int check_table(std::string_view who, const std::vector<double>& x, const std::vector<double>& y) {
    const std::string x_field = fmt::format("{}(x)", who);
    const std::string y_field = fmt::format("{}(y)", who);
    if (x.size() != y.size())
        throw invalid_value(
            y_field, fmt::format("{}: x has {} points but y has {}", who, x.size(), y.size()));
    if (x.size() < 2)
        throw invalid_value(
            x_field, fmt::format("{}: a table needs at least 2 points, got {}", who, x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw invalid_value(
                std::isfinite(x[i]) ? y_field : x_field,
                fmt::format("{}: point {} is not finite: x = {}, y = {}", who, i, x[i], y[i]));
        if (i > 0 && !(x[i] > x[i - 1]))
            throw invalid_value(
                x_field,
                fmt::format("{}: x must be strictly increasing, but x[{}] = {} <= x[{}] = {}",
                            who,
                            i,
                            x[i],
                            i - 1,
                            x[i - 1]));
    }
    bool increasing = true;
    bool decreasing = true;
    for (std::size_t i = 1; i < y.size(); ++i) {
        increasing = increasing && y[i] > y[i - 1];
        decreasing = decreasing && y[i] < y[i - 1];
    }
    return increasing ? 1 : (decreasing ? -1 : 0);
}

/// Index i of the interval [x[i], x[i+1]] that holds `at`, clamped to the end intervals.
std::size_t interval_of(std::span<const double> x, double at) {
    const auto upper = std::upper_bound(x.begin() + 1, x.end() - 1, at);
    return static_cast<std::size_t>(upper - x.begin()) - 1;
}

/// Index i of the interval [y[i], y[i+1]] that holds `target` for monotone y.
std::size_t interval_of_value(std::span<const double> y, int direction, double target) {
    if (direction > 0) return interval_of(y, target);
    const auto upper = std::upper_bound(
        y.begin() + 1, y.end() - 1, target, [](double t, double v) { return t > v; });
    return static_cast<std::size_t>(upper - y.begin()) - 1;
}

/// A lookup outside the table under Extrapolation::throw_error: an InputError at the parameter
/// (`function` and `what`, e.g. "MonotoneCubic::value(x)").
[[noreturn]] void throw_outside(std::string_view who,
                                std::string_view function,
                                std::string_view what,
                                double at,
                                double low,
                                double high) {
    throw invalid_value(
        fmt::format("{}::{}({})", who, function, what),
        fmt::format("{}: {} = {} lies outside the table range [{}, {}]", who, what, at, low, high));
}

/// An inverse lookup in a table whose y is not strictly monotone: the table (the constructor's y)
/// does not allow it.
void require_monotone(std::string_view who, int direction) {
    if (direction == 0)
        throw invalid_value(fmt::format("{}(y)", who),
                            fmt::format("{}: inverse needs strictly monotone y values", who));
}

/// Where an inverse lookup of `target` falls: below the first y (-1), inside (0), beyond (+1),
/// counted along x.
int side_of(std::span<const double> y, int direction, double target) {
    const double first = y.front();
    const double last = y.back();
    if (direction > 0) return target < first ? -1 : (target > last ? 1 : 0);
    return target > first ? -1 : (target < last ? 1 : 0);
}

/// Node slopes of the PCHIP interpolant.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    std::vector<double> h(n - 1);
    std::vector<double> secant(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        h[k] = x[k + 1] - x[k];
        secant[k] = (y[k + 1] - y[k]) / h[k];
    }
    std::vector<double> d(n, 0.0);
    if (n == 2) {
        d[0] = d[1] = secant[0];
        return d;
    }
    // Interior: zero at a local extremum or flat spot, else the weighted harmonic mean of the
    // two secants (Fritsch–Butland weights), which keeps both adjacent pieces monotone.
    for (std::size_t k = 1; k + 1 < n; ++k) {
        if (secant[k - 1] * secant[k] <= 0.0) continue;
        const double w1 = 2.0 * h[k] + h[k - 1];
        const double w2 = h[k] + 2.0 * h[k - 1];
        d[k] = (w1 + w2) / (w1 / secant[k - 1] + w2 / secant[k]);
    }
    // Ends: the non-centred three-point formula, made shape-preserving.
    const auto end_slope = [](double h0, double h1, double s0, double s1) {
        const double slope = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
        const auto sign = [](double v) { return (v > 0.0) - (v < 0.0); };
        if (sign(slope) != sign(s0)) return 0.0;
        if (sign(s0) != sign(s1) && std::abs(slope) > fritsch_carlson_limit * std::abs(s0))
            return fritsch_carlson_limit * s0;
        return slope;
    };
    d[0] = end_slope(h[0], h[1], secant[0], secant[1]);
    d[n - 1] = end_slope(h[n - 2], h[n - 3], secant[n - 2], secant[n - 3]);
    return d;
}

constexpr std::string_view linear_name = "LinearInterpolator";
constexpr std::string_view cubic_name = "MonotoneCubic";

} // namespace

// ------------------------------------------------------------------------------------------------
// LinearInterpolator

LinearInterpolator::LinearInterpolator(std::vector<double> x,
                                       std::vector<double> y,
                                       Extrapolation extrapolation)
    : x_(std::move(x)), y_(std::move(y)), extrapolation_(extrapolation),
      direction_(check_table(linear_name, x_, y_)) {}

double LinearInterpolator::value(double x) const {
    const bool outside = x < x_.front() || x > x_.back();
    if (outside) {
        if (extrapolation_ == Extrapolation::throw_error)
            throw_outside(linear_name, "value", "x", x, x_.front(), x_.back());
        if (extrapolation_ == Extrapolation::hold) return x < x_.front() ? y_.front() : y_.back();
    }
    const std::size_t i = interval_of(x_, x);
    const double slope = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    return y_[i] + slope * (x - x_[i]);
}

double LinearInterpolator::derivative(double x) const {
    const bool outside = x < x_.front() || x > x_.back();
    if (outside) {
        if (extrapolation_ == Extrapolation::throw_error)
            throw_outside(linear_name, "derivative", "x", x, x_.front(), x_.back());
        if (extrapolation_ == Extrapolation::hold) return 0.0;
    }
    const std::size_t i = interval_of(x_, x);
    return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
}

double LinearInterpolator::inverse(double y) const {
    require_monotone(linear_name, direction_);
    const int side = side_of(y_, direction_, y);
    if (side != 0) {
        if (extrapolation_ == Extrapolation::throw_error)
            throw_outside(linear_name,
                          "inverse",
                          "y",
                          y,
                          std::min(y_.front(), y_.back()),
                          std::max(y_.front(), y_.back()));
        if (extrapolation_ == Extrapolation::hold) return side < 0 ? x_.front() : x_.back();
    }
    const std::size_t i = interval_of_value(y_, direction_, y);
    const double slope = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    return x_[i] + (y - y_[i]) / slope;
}

// ------------------------------------------------------------------------------------------------
// MonotoneCubic

MonotoneCubic::MonotoneCubic(std::vector<double> x,
                             std::vector<double> y,
                             Extrapolation extrapolation)
    : x_(std::move(x)), y_(std::move(y)), extrapolation_(extrapolation),
      direction_(check_table(cubic_name, x_, y_)) {
    slopes_ = pchip_slopes(x_, y_);
}

double MonotoneCubic::value_in(std::size_t i, double x) const {
    // Cubic Hermite basis on [x_i, x_i+1] in t = (x - x_i)/h.
    const double h = x_[i + 1] - x_[i];
    const double t = (x - x_[i]) / h;
    const double s = 1.0 - t;
    const double h00 = (1.0 + 2.0 * t) * s * s;
    const double h10 = t * s * s;
    const double h01 = t * t * (3.0 - 2.0 * t);
    const double h11 = -t * t * s;
    return h00 * y_[i] + h10 * h * slopes_[i] + h01 * y_[i + 1] + h11 * h * slopes_[i + 1];
}

double MonotoneCubic::derivative_in(std::size_t i, double x) const {
    const double h = x_[i + 1] - x_[i];
    const double t = (x - x_[i]) / h;
    const double dh00 = 6.0 * t * (t - 1.0);
    const double dh10 = (3.0 * t - 1.0) * (t - 1.0);
    const double dh01 = -dh00;
    const double dh11 = t * (3.0 * t - 2.0);
    return (dh00 * y_[i] + dh01 * y_[i + 1]) / h + dh10 * slopes_[i] + dh11 * slopes_[i + 1];
}

double MonotoneCubic::value(double x) const {
    if (x < x_.front() || x > x_.back()) {
        const bool below = x < x_.front();
        switch (extrapolation_) {
        case Extrapolation::throw_error:
            throw_outside(cubic_name, "value", "x", x, x_.front(), x_.back());
        case Extrapolation::hold:
            return below ? y_.front() : y_.back();
        case Extrapolation::linear:
            return below ? y_.front() + slopes_.front() * (x - x_.front())
                         : y_.back() + slopes_.back() * (x - x_.back());
        }
    }
    return value_in(interval_of(x_, x), x);
}

double MonotoneCubic::derivative(double x) const {
    if (x < x_.front() || x > x_.back()) {
        const bool below = x < x_.front();
        switch (extrapolation_) {
        case Extrapolation::throw_error:
            throw_outside(cubic_name, "derivative", "x", x, x_.front(), x_.back());
        case Extrapolation::hold:
            return 0.0;
        case Extrapolation::linear:
            return below ? slopes_.front() : slopes_.back();
        }
    }
    return derivative_in(interval_of(x_, x), x);
}

double MonotoneCubic::inverse(double y, const RootOptions& options) const {
    require_monotone(cubic_name, direction_);
    const int side = side_of(y_, direction_, y);
    if (side != 0) {
        const double low = std::min(y_.front(), y_.back());
        const double high = std::max(y_.front(), y_.back());
        switch (extrapolation_) {
        case Extrapolation::throw_error:
            throw_outside(cubic_name, "inverse", "y", y, low, high);
        case Extrapolation::hold:
            return side < 0 ? x_.front() : x_.back();
        case Extrapolation::linear: {
            const double slope = side < 0 ? slopes_.front() : slopes_.back();
            const double x_end = side < 0 ? x_.front() : x_.back();
            const double y_end = side < 0 ? y_.front() : y_.back();
            if (slope == 0.0)
                throw invalid_value(
                    fmt::format("{}::inverse(y)", cubic_name),
                    fmt::format("{}: y = {} lies outside [{}, {}] and the end slope is zero, so "
                                "no x gives it",
                                cubic_name,
                                y,
                                low,
                                high));
            return x_end + (y - y_end) / slope;
        }
        }
    }
    const std::size_t i = interval_of_value(y_, direction_, y);
    if (y == y_[i]) return x_[i];
    if (y == y_[i + 1]) return x_[i + 1];
    // The piece is strictly monotone on its interval, so the root is unique; start from the
    // linear estimate.
    const double linear_guess = x_[i] + (y - y_[i]) * (x_[i + 1] - x_[i]) / (y_[i + 1] - y_[i]);
    const RootResult root = newton_bisection(
        [&](double x) {
            return ValueAndDerivative{value_in(i, x) - y, derivative_in(i, x)};
        },
        {x_[i], x_[i + 1]},
        std::clamp(linear_guess, x_[i], x_[i + 1]),
        options);
    return require_converged(root, "MonotoneCubic::inverse").x;
}

} // namespace hawser

#pragma once
// Interpolation in tables y(x) on strictly increasing x: piecewise linear, and the monotone
// piecewise-cubic Hermite interpolant (PCHIP: Fritsch and Carlson 1980, with the node slopes of
// Fritsch and Butland 1984 as in Moler's pchip and SciPy's PchipInterpolator). PCHIP is C1, passes
// through the data and never overshoots it: on each interval it stays between the two node
// values, so monotone data give a monotone interpolant. The line characteristic tables
// (distance -> tension, ...) are interpolated with it (theory.md 2.6.1.1: "cubic, monotone").
//
// Both interpolants take an explicit policy for points outside the table.

#include <cstddef>
#include <span>
#include <vector>

#include "hawser/core/roots.hpp"

namespace hawser {

/// What an interpolant does at x outside [x.front(), x.back()].
enum class Extrapolation {
    hold,        ///< the end value; derivative 0
    linear,      ///< a straight line with the end slope (value and derivative continuous)
    throw_error, ///< throws InputError at the parameter (e.g. "MonotoneCubic::value(x)"), naming
                 ///< x and the table range
};

/// Piecewise-linear interpolation.
class LinearInterpolator {
public:
    /// Throws InputError at the parameter ("LinearInterpolator(x)" or "(y)") when x and y differ in
    /// size, hold fewer than 2 points, hold a value that is not finite, or x is not strictly
    /// increasing.
    LinearInterpolator(std::vector<double> x,
                       std::vector<double> y,
                       Extrapolation extrapolation = Extrapolation::throw_error);

    [[nodiscard]] double value(double x) const;
    /// Slope at x; at an interior node the slope of the interval to its right.
    [[nodiscard]] double derivative(double x) const;
    /// The x with value(x) == y. Throws InputError ("LinearInterpolator(y)") when the table's y is
    /// not strictly monotone; outside the range of y it follows the extrapolation policy (hold:
    /// the end x).
    [[nodiscard]] double inverse(double y) const;

    [[nodiscard]] std::span<const double> x() const { return x_; }
    [[nodiscard]] std::span<const double> y() const { return y_; }
    [[nodiscard]] Extrapolation extrapolation() const { return extrapolation_; }

private:
    std::vector<double> x_;
    std::vector<double> y_;
    Extrapolation extrapolation_;
    int direction_; ///< +1 y strictly increasing, -1 strictly decreasing, 0 neither
};

/// Monotone piecewise-cubic Hermite interpolation (PCHIP).
class MonotoneCubic {
public:
    /// Throws InputError as LinearInterpolator does ("MonotoneCubic(x)", "MonotoneCubic(y)").
    MonotoneCubic(std::vector<double> x,
                  std::vector<double> y,
                  Extrapolation extrapolation = Extrapolation::throw_error);

    [[nodiscard]] double value(double x) const;
    /// dy/dx at x (continuous: the interpolant is C1).
    [[nodiscard]] double derivative(double x) const;
    /// The x with value(x) == y, solved on its interval by newton_bisection with `options`.
    /// Throws InputError ("MonotoneCubic(y)") when the table's y is not strictly monotone; outside
    /// the range of y it follows the extrapolation policy (hold: the end x; linear: throws
    /// InputError at "MonotoneCubic::inverse(y)" when the end slope is zero, as no x gives such a
    /// y).
    [[nodiscard]] double inverse(double y, const RootOptions& options = {}) const;

    [[nodiscard]] std::span<const double> x() const { return x_; }
    [[nodiscard]] std::span<const double> y() const { return y_; }
    /// dy/dx at the nodes.
    [[nodiscard]] std::span<const double> slopes() const { return slopes_; }
    [[nodiscard]] Extrapolation extrapolation() const { return extrapolation_; }

private:
    [[nodiscard]] double value_in(std::size_t interval, double x) const;
    [[nodiscard]] double derivative_in(std::size_t interval, double x) const;

    std::vector<double> x_;
    std::vector<double> y_;
    std::vector<double> slopes_;
    Extrapolation extrapolation_;
    int direction_; ///< +1 y strictly increasing, -1 strictly decreasing, 0 neither
};

} // namespace hawser

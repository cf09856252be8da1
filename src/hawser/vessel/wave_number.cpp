#include "hawser/vessel/wave_number.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::vessel {

namespace {

/// f(x) = x tanh(x) - y and its derivative, x = k h, y = omega^2 h / g.
struct Dispersion {
    double value;
    double derivative;
};

Dispersion dispersion(double x, double y) {
    const double t = std::tanh(x);
    const double sech = 1.0 / std::cosh(x);
    return {x * t - y, t + x * sech * sech};
}

} // namespace

double wave_number(double omega, double depth, double g, const WaveNumberOptions& options) {
    if (!std::isfinite(omega)) {
        throw invalid_value("wave_number(omega)",
                            fmt::format("wave_number: omega {} is not finite", omega));
    }
    if (std::isnan(depth)) throw invalid_value("wave_number(depth)", "wave_number: depth is NaN");
    if (!(g > 0.0) || !std::isfinite(g)) {
        throw invalid_value("wave_number(g)",
                            fmt::format("wave_number: gravity {} must be > 0", g));
    }
    const double deep = omega * omega / g;
    if (omega == 0.0 || !(depth > 0.0) || std::isinf(depth)) return deep;

    // Dimensionless form x tanh x = y. Bracket: x tanh x <= min(x, x^2) gives x >= max(y, sqrt y);
    // for x >= lower, x tanh x >= x tanh(lower) gives x <= y / tanh(lower).
    const double y = deep * depth;
    if (y < std::numeric_limits<double>::min()) {
        return std::abs(omega) / (std::sqrt(g) * std::sqrt(depth)); // shallow-water limit
    }
    double lower = std::max(y, std::sqrt(y));
    double upper = y / std::tanh(lower);
    if (!(upper > lower)) return lower / depth; // deep water to machine precision

    // Eckart (1952): k h ~ y / sqrt(tanh y), within a few per cent for every depth.
    double x = std::clamp(y / std::sqrt(std::tanh(y)), lower, upper);
    for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
        const Dispersion f = dispersion(x, y);
        if (f.value == 0.0) return x / depth;
        if (f.value < 0.0) {
            lower = x;
        } else {
            upper = x;
        }
        double next = x - f.value / f.derivative;
        if (!(next > lower && next < upper)) next = 0.5 * (lower + upper); // bisection
        const double step = next - x;
        x = next;
        if (std::abs(step) <= options.relative_tolerance * x ||
            upper - lower <= options.relative_tolerance * x) {
            return x / depth;
        }
    }
    const double residual = dispersion(x, y).value;
    throw ConvergenceError("wave number",
                           options.max_iterations,
                           residual,
                           fmt::format("omega^2 = g k tanh(k h) not solved in {} iterations for "
                                       "omega = {} rad/s, h = {} m: k = {} rad/m, residual {:.3g}",
                                       options.max_iterations,
                                       omega,
                                       depth,
                                       x / depth,
                                       residual));
}

} // namespace hawser::vessel

#pragma once
// Shared inputs of the loads tests: drift tables built from a function of (omega, beta), sea
// states and a small central-difference helper.

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::loads::test_fixtures {

inline constexpr double pi = std::numbers::pi;

inline double deg(double degrees) {
    return degrees * pi / 180.0;
}

inline Vec6 vec6(double a, double b, double c, double d, double e, double f) {
    Vec6 v;
    v << a, b, c, d, e, f;
    return v;
}

/// A full-circle drift table (symmetry none) with values f(omega, beta) at the nodes.
inline vessel::DriftCoefficients drift_table(std::vector<double> frequencies,
                                             std::vector<double> directions,
                                             const std::function<Vec6(double, double)>& f,
                                             const std::function<Mat3(double, double)>& B = {}) {
    vessel::DriftCoefficients d;
    d.frequencies = std::move(frequencies);
    d.directions = std::move(directions);
    d.symmetry = vessel::Symmetry::none;
    d.six_dof = true;
    for (const double b : d.directions) {
        std::vector<Vec6> row;
        std::vector<Mat3> damping;
        for (const double w : d.frequencies) {
            row.push_back(f(w, b));
            if (B) damping.push_back(B(w, b));
        }
        d.values.push_back(std::move(row));
        if (B) d.damping.push_back(std::move(damping));
    }
    return d;
}

/// Directions 0, step, 2 step, ... below 360 degrees [rad].
inline std::vector<double> circle(double step_degrees) {
    std::vector<double> result;
    for (double a = 0.0; a < 360.0 - 1e-9; a += step_degrees)
        result.push_back(deg(a));
    return result;
}

/// Frequencies from `first` to `last` in `count` even steps [rad/s].
inline std::vector<double> frequency_range(double first, double last, int count) {
    std::vector<double> result;
    for (int i = 0; i < count; ++i)
        result.push_back(first + (last - first) * i / (count - 1));
    return result;
}

/// Wind sea (JONSWAP, spread) plus swell.
inline env::SeaState spread_sea(double mean_direction, double exponent, int directions) {
    env::SeaState s;
    s.waves = env::Waves{env::Jonswap{.Hs = 6.0, .Tp = 10.0, .direction = mean_direction},
                         env::Spreading{.exponent = exponent, .directions = directions}};
    return s;
}

/// A numerical spectrum of two columns, each its own Gaussian shape (10 and 200 degrees, peaks
/// at 0.8 and 0.6 rad/s), on 0.3..1.5 rad/s.
inline env::NumericalSpectrum two_column_spectrum() {
    env::NumericalSpectrum table;
    table.directions = {deg(10.0), deg(200.0)};
    for (int i = 0; i <= 30; ++i)
        table.omega.push_back(0.3 + 0.04 * i);
    table.density.resize(2);
    for (const double w : table.omega) {
        table.density[0].push_back(std::exp(-std::pow((w - 0.8) / 0.2, 2)));
        table.density[1].push_back(0.4 * std::exp(-std::pow((w - 0.6) / 0.15, 2)));
    }
    return table;
}

/// Central difference of a vector function of one variable.
template <typename F> Vec6 central_difference(const F& f, double x, double h) {
    return (f(x + h) - f(x - h)) / (2.0 * h);
}

} // namespace hawser::loads::test_fixtures

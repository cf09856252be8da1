#include "hawser/response/spectral_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::response {

namespace {

/// `function` names the caller's function, for the parameter in the error.
void check_grid(std::span<const double> omega,
                std::span<const double> density,
                std::string_view function) {
    if (omega.size() < 2) {
        throw invalid_value(
            fmt::format("{}(omega)", function),
            fmt::format("at least 2 frequencies are needed, found {}", omega.size()));
    }
    if (density.size() != omega.size()) {
        throw invalid_value(fmt::format("{}(density)", function),
                            fmt::format("one density per frequency is needed: {} frequencies, "
                                        "{} densities",
                                        omega.size(),
                                        density.size()));
    }
}

/// A moment given to signal_statistics: finite (a negative one from rounding counts as 0).
void check_moment(double m, std::string_view field) {
    if (!std::isfinite(m))
        throw invalid_value(field, fmt::format("a spectral moment must be finite, found {}", m));
}

/// Trapezoid weight of node i of an increasing grid.
double trapezoid_weight(std::span<const double> omega, std::size_t i) {
    const std::size_t n = omega.size();
    if (i == 0) return 0.5 * (omega[1] - omega[0]);
    if (i + 1 == n) return 0.5 * (omega[n - 1] - omega[n - 2]);
    return 0.5 * (omega[i + 1] - omega[i - 1]);
}

} // namespace

SpectralMoments trapezoid_moments(std::span<const double> omega, std::span<const double> density) {
    check_grid(omega, density, "trapezoid_moments");
    SpectralMoments result;
    for (std::size_t i = 0; i < omega.size(); ++i) {
        const double w2 = omega[i] * omega[i];
        double term = trapezoid_weight(omega, i) * density[i];
        for (double& m : result.m) {
            m += term;
            term *= w2;
        }
    }
    return result;
}

SignalStatistics signal_statistics(double m_a,
                                   double m_a2,
                                   std::optional<double> m_a4,
                                   const StatisticalParameters& parameters) {
    validate(parameters);
    check_moment(m_a, "signal_statistics(m_a)");
    check_moment(m_a2, "signal_statistics(m_a2)");
    m_a = std::max(m_a, 0.0);
    m_a2 = std::max(m_a2, 0.0);
    SignalStatistics s;
    s.sigma = std::sqrt(m_a);
    s.significant = 2.0 * s.sigma;
    if (m_a > 0.0 && m_a2 > 0.0) {
        s.zero_crossing_period = 2.0 * std::numbers::pi * std::sqrt(m_a / m_a2);
    }
    if (m_a4 && m_a > 0.0 && *m_a4 > 0.0) {
        const double ratio = m_a2 * m_a2 / (m_a * *m_a4);
        s.spectral_width = std::sqrt(std::clamp(1.0 - ratio, 0.0, 1.0));
    }
    s.extreme = rayleigh_extreme_from_deviations(s.sigma, std::sqrt(m_a2), parameters);
    return s;
}

double spectrum_bandwidth(std::span<const double> omega, std::span<const double> density) {
    check_grid(omega, density, "spectrum_bandwidth");
    double integral = 0.0;
    double square = 0.0;
    for (std::size_t i = 0; i < omega.size(); ++i) {
        const double w = trapezoid_weight(omega, i);
        integral += w * density[i];
        square += w * density[i] * density[i];
    }
    return square > 0.0 ? integral * integral / square : 0.0;
}

} // namespace hawser::response

#pragma once
// Statistics of a zero-mean Gaussian signal from the even moments of its one-sided spectrum
// (theory.md 2.5.3, 2.5.4.4; docs/theory/response.md "Statistics"): standard deviation,
// significant value 2 sigma (2.50), mean zero up-crossing period (2.54), spectral width and the
// Rayleigh extreme (2.53); and MIMOSA's bandwidth of a spectrum (2.61).

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "hawser/response/extremes.hpp"

namespace hawser::response {

/// Even moments m_n = int w^n S dw, n = 0, 2, 4, 6, 8 [unit^2 (rad/s)^n].
struct SpectralMoments {
    std::array<double, 5> m{}; ///< m[i] = m_{2i}
    /// m_n for n = 0, 2, 4, 6, 8.
    [[nodiscard]] double order(int n) const { return m[static_cast<std::size_t>(n / 2)]; }
};

/// The moments of S(omega_i) by the trapezoid rule on the increasing grid omega (uniform or
/// not). Throws InputError at "trapezoid_moments(omega)" for fewer than 2 points, or at
/// "trapezoid_moments(density)" when the sizes differ.
[[nodiscard]] SpectralMoments trapezoid_moments(std::span<const double> omega,
                                                std::span<const double> density);

/// Statistics of one zero-mean Gaussian signal (a position, or its velocity or acceleration)
/// from the moments m_a, m_(a+2), m_(a+4) of the spectrum of the position.
struct SignalStatistics {
    double sigma = 0.0;       ///< standard deviation sqrt(m_a) [unit]
    double significant = 0.0; ///< 2 sigma (2.50) [unit]
    /// Mean zero up-crossing period 2 pi sqrt(m_a / m_(a+2)) (2.54) [s]; absent when either
    /// moment is zero
    std::optional<double> zero_crossing_period;
    /// Spectral width eps = sqrt(1 - m_(a+2)^2 / (m_a m_(a+4))) in [0, 1] (Cartwright and
    /// Longuet-Higgins 1956); 0 when a moment is zero or absent [-]
    double spectral_width = 0.0;
    ExtremeValue extreme; ///< Rayleigh (2.53), (2.54) with these sigma and Tz
};

/// The statistics from m_a, m_(a+2) and, when known, m_(a+4) (>= 0 each; a negative value from
/// rounding counts as 0). Throws InputError at "signal_statistics(m_a)" or
/// "signal_statistics(m_a2)" for a moment that is not finite, and as validate for `parameters`.
[[nodiscard]] SignalStatistics signal_statistics(double m_a,
                                                 double m_a2,
                                                 std::optional<double> m_a4,
                                                 const StatisticalParameters& parameters = {});

/// MIMOSA's bandwidth of a spectrum (2.61): B = (int S dw)^2 / int S^2 dw over the grid given
/// (the LF grid up to w1), trapezoid rule; 0 for a spectrum without energy [rad/s]. For a lightly
/// damped SDOF response B ~= 2 pi zeta w_n. Throws InputError as trapezoid_moments, at
/// "spectrum_bandwidth(omega)" or "spectrum_bandwidth(density)".
[[nodiscard]] double spectrum_bandwidth(std::span<const double> omega,
                                        std::span<const double> density);

} // namespace hawser::response

#pragma once
// Wind (theory.md 2.2.2, manual 2.2.2): a constant 1-hour mean speed plus a zero-mean gust with
// one of four spectra. The manual defines the gust spectra in Hz, S(f) [(m/s)^2/Hz]; the
// *_hz functions are those formulas, and gust_density() is the one conversion to angular
// frequency, S(omega) = S(f) / (2 pi) at f = omega / (2 pi) [(m/s)^2 s/rad].
// Equations as implemented: docs/theory/environment.md.

#include <variant>

#include "hawser/core/roots.hpp"

namespace hawser::env {

/// Defaults of the wind input (manual 2.2.2, dialogue.md 5.3).
namespace wind_defaults {
inline constexpr double reference_height = 10.0;   ///< height of the given mean speed [m]
inline constexpr double surface_drag = 0.0025;     ///< kappa of Davenport and Harris [-]
inline constexpr double davenport_length = 1200.0; ///< L of Davenport [m]
inline constexpr double harris_length = 1800.0;    ///< L of Harris [m]
inline constexpr double api_c = 0.025;             ///< C of the API spectrum [-]
} // namespace wind_defaults

/// Limits of the ISO 19901-1 spectrum in MIMOSA (manual 2.2.2.5): zero above the upper
/// frequency, held at its value at the lower frequency below it.
namespace iso_limits {
inline constexpr double max_frequency_hz = 0.5;         ///< [Hz]
inline constexpr double min_frequency_hz = 1.0 / 600.0; ///< [Hz]
} // namespace iso_limits

/// Davenport, eq. (2.13): S(f) = 4 kappa L U10 chi / (1 + chi^2)^(4/3), chi = L f / U10.
struct Davenport {
    double surface_drag = wind_defaults::surface_drag;     ///< kappa [-]
    double scale_length = wind_defaults::davenport_length; ///< L [m]
};

/// Harris, eq. (2.15): S(f) = 4 kappa L U10 / (2 + chi^2)^(5/6), chi = L f / U10.
struct Harris {
    double surface_drag = wind_defaults::surface_drag;  ///< kappa [-]
    double scale_length = wind_defaults::harris_length; ///< L [m]
};

/// API RP 2A, eq. (2.16): S(f) = (sigma^2 / fp) / (1 + 1.5 f / fp)^(5/3), fp = C Uz / z.
struct ApiRp2a {
    double c = wind_defaults::api_c; ///< C, 0.01 <= C <= 0.1 [-]
};

/// ISO 19901-1 (formerly NPD / Frøya), eqs. (2.17), (2.18).
struct Iso19901 {};

using GustSpectrum = std::variant<Davenport, Harris, ApiRp2a, Iso19901>;

/// Wind: mean speed Uz at the reference height z, direction, gust spectrum.
struct Wind {
    GustSpectrum spectrum = Iso19901{}; ///< MIMOSA's initial choice is N (ISO)
    double speed = 0.0;                 ///< 1-hour mean speed Uz at reference_height [m/s]
    double reference_height = wind_defaults::reference_height; ///< z [m]
    double direction = 0.0; ///< propagation direction, global [rad]
};

// Profiles.

/// Power-law profile (2.14): U(to) = U(from) (to / from)^0.125 [m/s]. Used by Davenport,
/// Harris and (hawser's choice, the API RP 2A profile) the API spectrum.
[[nodiscard]] double power_law_speed(double speed, double from_height, double to_height);
/// ISO profile (2.18): Uz = Uw0 (1 + Cp ln(z / 10 m)), Cp = 0.0573 sqrt(1 + 0.15 Uw0) [m/s].
[[nodiscard]] double iso_speed(double speed_at_10m, double height);
/// Uw0 from Uz at height z: the root of (2.18) by safeguarded Newton, on the rising branch of
/// the profile. Below 10 m the profile has a largest Uz (54.5 m/s at z = 1 m): a larger Uz throws
/// InputError at "iso_speed_at_10m(speed)". Throws ConvergenceError if the root finder fails.
[[nodiscard]] double iso_speed_at_10m(double speed, double height, const RootOptions& options = {});
/// The Uw0 at which the ISO profile at `height` < 10 m is largest (+infinity at 10 m and above)
/// [m/s].
[[nodiscard]] double iso_largest_speed_at_10m(double height);

/// The mean speed at 10 m by the profile of the wind's spectrum [m/s].
[[nodiscard]] double speed_at_10m(const Wind& wind);
/// The mean speed at `height` by the profile of the wind's spectrum [m/s].
[[nodiscard]] double mean_speed(const Wind& wind, double height);

// Gust spectra in Hz, as the manual writes them [(m/s)^2/Hz]; 0 for f < 0.

[[nodiscard]] double davenport_density_hz(const Davenport& spectrum, double U10, double f);
[[nodiscard]] double harris_density_hz(const Harris& spectrum, double U10, double f);
/// sigma = 0.15 Uz (z/zs)^-0.125 for z <= zs = 20 m, 0.15 Uz (z/zs)^-0.275 above.
[[nodiscard]] double api_density_hz(const ApiRp2a& spectrum, double Uz, double z, double f);
/// With MIMOSA's limits: 0 above 0.5 Hz, S(1/600 Hz) below 1/600 Hz.
[[nodiscard]] double iso_density_hz(double speed_at_10m, double z, double f);

/// S(f) of the wind's gust spectrum at f [(m/s)^2/Hz]: Davenport and Harris with U10 from the
/// power law; API and ISO at the reference height.
[[nodiscard]] double gust_density_hz(const Wind& wind, double f);
/// S(omega) = S(f = omega / 2 pi) / (2 pi) [(m/s)^2 s/rad].
[[nodiscard]] double gust_density(const Wind& wind, double omega);
/// Variance of the gust, int_0^inf S df = int_0^inf S d omega [(m/s)^2]: Davenport 6 kappa U10^2,
/// Harris 4 kappa U10^2 * 2^(-1/3) sqrt(pi) Gamma(1/3) / (2 Gamma(5/6)), API sigma^2, ISO in
/// closed form (incomplete beta) with its limits.
[[nodiscard]] double gust_variance(const Wind& wind);

/// Throws InputError at the member ("Wind::speed", "Davenport::scale_length", ...) when a
/// parameter is outside its domain (negative speed, height <= 0, kappa, L or C <= 0). The
/// functions above throw the same for their own parameters ("iso_speed(height)", ...).
void validate(const Wind& wind);

} // namespace hawser::env

#include "hawser/env/wind.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

#include <boost/math/special_functions/beta.hpp>
#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"

namespace hawser::env {

namespace {

using constants::two_pi;

constexpr double power_law_exponent = 0.125; ///< (2.14)
constexpr double reference_height = 10.0;    ///< z of U10 and zr of ISO [m]

/// Davenport (2.13) and Harris (2.15).
namespace davenport {
constexpr double factor = 4.0;          ///< 4 kappa L U10
constexpr double exponent = 4.0 / 3.0;  ///< (1 + chi^2)^(4/3)
constexpr double variance_factor = 6.0; ///< int S df = 6 kappa U10^2
} // namespace davenport
namespace harris {
constexpr double factor = 4.0;         ///< 4 kappa L U10
constexpr double offset = 2.0;         ///< (2 + chi^2)
constexpr double exponent = 5.0 / 6.0; ///< ^(5/6)
} // namespace harris

/// API RP 2A (2.16).
namespace api {
constexpr double turbulence = 0.15;      ///< sigma = 0.15 Uz (z/zs)^-k
constexpr double surface_layer = 20.0;   ///< zs [m]
constexpr double exponent_below = 0.125; ///< k for z <= zs
constexpr double exponent_above = 0.275; ///< k for z > zs
constexpr double frequency_factor = 1.5; ///< (1 + 1.5 f / fp)
constexpr double spectrum_exponent = 5.0 / 3.0;
} // namespace api

/// ISO 19901-1 (2.17), (2.18).
namespace iso {
constexpr double C1 = 320.0;             ///< [m^2/s]
constexpr double C2 = 172.0;             ///< [s]
constexpr double n = 0.468;              ///< [-]
constexpr double reference_speed = 10.0; ///< Uref [m/s]
constexpr double height_exponent = 0.45; ///< (z/zr)^0.45
constexpr double frequency_height_exponent = 2.0 / 3.0;
constexpr double frequency_speed_exponent = -0.75;
constexpr double spectrum_numerator = 5.0 / 3.0; ///< (1 + ft^n)^(-5/(3n))
constexpr double profile_coefficient = 0.0573;   ///< Cp = 0.0573 sqrt(1 + 0.15 Uw0)
constexpr double profile_speed_factor = 0.15;    ///< [s/m]
} // namespace iso

/// `field` names the parameter or member: "Wind::speed", "iso_speed(height)".
void require_speed(double speed, std::string_view field) {
    if (!std::isfinite(speed) || speed < 0.0) {
        throw invalid_value(
            field, fmt::format("wind: mean speed must be finite and >= 0, found {} m/s", speed));
    }
}

void require_height(double height, std::string_view field) {
    if (!std::isfinite(height) || height <= 0.0) {
        throw invalid_value(field,
                            fmt::format("wind: height must be positive, found {} m", height));
    }
}

void require_positive(double value, std::string_view name, std::string_view field) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw invalid_value(field, fmt::format("wind: {} must be positive, found {}", name, value));
    }
}

double iso_profile_coefficient(double Uw0) {
    return iso::profile_coefficient * std::sqrt(1.0 + iso::profile_speed_factor * Uw0);
}

double api_sigma(double Uz, double z) {
    const double k = z <= api::surface_layer ? api::exponent_below : api::exponent_above;
    return api::turbulence * Uz * std::pow(z / api::surface_layer, -k);
}

double api_peak_frequency(const ApiRp2a& spectrum, double Uz, double z) {
    return spectrum.c * Uz / z;
}

/// The ISO spectrum without MIMOSA's limits: A / (1 + (a f)^n)^(5/(3n)).
struct IsoShape {
    double A = 0.0; ///< C1 (U/Uref)^2 (z/zr)^0.45 [(m/s)^2/Hz]
    double a = 0.0; ///< ft / f = C2 (z/zr)^(2/3) (U/Uref)^-0.75 [s]
    [[nodiscard]] double operator()(double f) const {
        return A * std::pow(1.0 + std::pow(a * f, iso::n), -iso::spectrum_numerator / iso::n);
    }
    /// int_0^f of the shape: (A/a) (1/n) B_t(1/n, 2/(3n)), t = x^n/(1+x^n), x = a f.
    [[nodiscard]] double integral(double f) const {
        const double xn = std::pow(a * f, iso::n);
        const double t = xn / (1.0 + xn);
        const double p = 1.0 / iso::n;
        const double q = (iso::spectrum_numerator - 1.0) / iso::n;
        return A / a * p * boost::math::beta(p, q, t);
    }
};

IsoShape iso_shape(double Uw0, double z) {
    const double speed_ratio = Uw0 / iso::reference_speed;
    const double height_ratio = z / reference_height;
    return {iso::C1 * speed_ratio * speed_ratio * std::pow(height_ratio, iso::height_exponent),
            iso::C2 * std::pow(height_ratio, iso::frequency_height_exponent) *
                std::pow(speed_ratio, iso::frequency_speed_exponent)};
}

} // namespace

double power_law_speed(double speed, double from_height, double to_height) {
    require_speed(speed, "power_law_speed(speed)");
    require_height(from_height, "power_law_speed(from_height)");
    require_height(to_height, "power_law_speed(to_height)");
    return speed * std::pow(to_height / from_height, power_law_exponent);
}

double iso_speed(double speed_at_10m, double height) {
    require_speed(speed_at_10m, "iso_speed(speed_at_10m)");
    require_height(height, "iso_speed(height)");
    return speed_at_10m *
           (1.0 + iso_profile_coefficient(speed_at_10m) * std::log(height / reference_height));
}

double iso_largest_speed_at_10m(double height) {
    require_height(height, "iso_largest_speed_at_10m(height)");
    if (height >= reference_height) return std::numeric_limits<double>::infinity();
    // Below 10 m, dUz/dUw0 = 1 + ln(z/zr) a (s + b Uw0 / (2 s)), s = sqrt(1 + b Uw0), falls to
    // zero where 3 s^2 - 2 q s - 1 = 0, q = -1 / (a ln(z/zr)): the profile's maximum.
    const double q = -1.0 / (iso::profile_coefficient * std::log(height / reference_height));
    const double s = (q + std::sqrt(q * q + 3.0)) / 3.0;
    return (s * s - 1.0) / iso::profile_speed_factor;
}

double iso_speed_at_10m(double speed, double height, const RootOptions& options) {
    require_speed(speed, "iso_speed_at_10m(speed)");
    require_height(height, "iso_speed_at_10m(height)");
    if (speed == 0.0 || height == reference_height) return speed;
    const double log_ratio = std::log(height / reference_height);
    // Above 10 m Uw0 < Uz; below, Uw0 lies on the rising branch of the profile, up to its top.
    double upper = speed;
    if (height < reference_height) {
        upper = iso_largest_speed_at_10m(height);
        if (iso_speed(upper, height) < speed) {
            throw invalid_value(
                "iso_speed_at_10m(speed)",
                fmt::format("wind: {} m/s at {} m is more than the ISO 19901-1 profile gives "
                            "at that height ({} m/s, for {} m/s at 10 m)",
                            speed,
                            height,
                            iso_speed(upper, height),
                            upper));
        }
    }
    auto with_slope = [&](double U) -> ValueAndDerivative {
        const double root = std::sqrt(1.0 + iso::profile_speed_factor * U);
        const double dCp = iso::profile_coefficient * iso::profile_speed_factor / (2.0 * root);
        return {iso_speed(U, height) - speed,
                1.0 + log_ratio * (iso_profile_coefficient(U) + U * dCp)};
    };
    const RootResult root = newton_bisection(with_slope, {0.0, upper}, options);
    return require_converged(root, "ISO wind profile").x;
}

double speed_at_10m(const Wind& wind) {
    validate(wind);
    if (std::holds_alternative<Iso19901>(wind.spectrum)) {
        try {
            return iso_speed_at_10m(wind.speed, wind.reference_height);
        } catch (const InputError& e) {
            throw invalid_value("Wind::speed", e.what()); // a speed above the profile's top
        }
    }
    return power_law_speed(wind.speed, wind.reference_height, reference_height);
}

double mean_speed(const Wind& wind, double height) {
    require_height(height, "mean_speed(height)");
    if (std::holds_alternative<Iso19901>(wind.spectrum)) {
        return iso_speed(speed_at_10m(wind), height);
    }
    validate(wind);
    return power_law_speed(wind.speed, wind.reference_height, height);
}

double davenport_density_hz(const Davenport& spectrum, double U10, double f) {
    require_speed(U10, "davenport_density_hz(U10)");
    if (f < 0.0 || U10 == 0.0) return 0.0;
    const double chi = spectrum.scale_length * f / U10;
    return davenport::factor * spectrum.surface_drag * spectrum.scale_length * U10 * chi /
           std::pow(1.0 + chi * chi, davenport::exponent);
}

double harris_density_hz(const Harris& spectrum, double U10, double f) {
    require_speed(U10, "harris_density_hz(U10)");
    if (f < 0.0 || U10 == 0.0) return 0.0;
    const double chi = spectrum.scale_length * f / U10;
    return harris::factor * spectrum.surface_drag * spectrum.scale_length * U10 /
           std::pow(harris::offset + chi * chi, harris::exponent);
}

double api_density_hz(const ApiRp2a& spectrum, double Uz, double z, double f) {
    require_speed(Uz, "api_density_hz(Uz)");
    require_height(z, "api_density_hz(z)");
    if (f < 0.0 || Uz == 0.0) return 0.0;
    const double sigma = api_sigma(Uz, z);
    const double fp = api_peak_frequency(spectrum, Uz, z);
    return sigma * sigma / fp /
           std::pow(1.0 + api::frequency_factor * f / fp, api::spectrum_exponent);
}

double iso_density_hz(double speed_at_10m, double z, double f) {
    require_speed(speed_at_10m, "iso_density_hz(speed_at_10m)");
    require_height(z, "iso_density_hz(z)");
    if (f < 0.0 || f > iso_limits::max_frequency_hz || speed_at_10m == 0.0) return 0.0;
    return iso_shape(speed_at_10m, z)(std::max(f, iso_limits::min_frequency_hz));
}

double gust_density_hz(const Wind& wind, double f) {
    validate(wind);
    return std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Davenport>) {
                return davenport_density_hz(s, speed_at_10m(wind), f);
            } else if constexpr (std::is_same_v<T, Harris>) {
                return harris_density_hz(s, speed_at_10m(wind), f);
            } else if constexpr (std::is_same_v<T, ApiRp2a>) {
                return api_density_hz(s, wind.speed, wind.reference_height, f);
            } else {
                return iso_density_hz(speed_at_10m(wind), wind.reference_height, f);
            }
        },
        wind.spectrum);
}

double gust_density(const Wind& wind, double omega) {
    return gust_density_hz(wind, omega / two_pi) / two_pi;
}

double gust_variance(const Wind& wind) {
    validate(wind);
    if (wind.speed == 0.0) return 0.0;
    return std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Davenport>) {
                // 4 kappa U10^2 int_0^inf chi (1 + chi^2)^(-4/3) d chi = 4 kappa U10^2 * 3/2.
                const double U10 = speed_at_10m(wind);
                return davenport::variance_factor * s.surface_drag * U10 * U10;
            } else if constexpr (std::is_same_v<T, Harris>) {
                // int_0^inf (b^2 + x^2)^-p dx = b^(1-2p) sqrt(pi) Gamma(p - 1/2) / (2 Gamma(p)).
                const double U10 = speed_at_10m(wind);
                const double p = harris::exponent;
                const double integral = std::pow(harris::offset, 0.5 - p) *
                                        std::sqrt(std::numbers::pi) * std::tgamma(p - 0.5) /
                                        (2.0 * std::tgamma(p));
                return harris::factor * s.surface_drag * U10 * U10 * integral;
            } else if constexpr (std::is_same_v<T, ApiRp2a>) {
                // int_0^inf (1 + 1.5 x)^(-5/3) dx = 1: the variance is sigma^2.
                const double sigma = api_sigma(wind.speed, wind.reference_height);
                return sigma * sigma;
            } else {
                const IsoShape shape = iso_shape(speed_at_10m(wind), wind.reference_height);
                const double low = iso_limits::min_frequency_hz;
                return low * shape(low) + shape.integral(iso_limits::max_frequency_hz) -
                       shape.integral(low);
            }
        },
        wind.spectrum);
}

void validate(const Wind& wind) {
    require_speed(wind.speed, "Wind::speed");
    require_height(wind.reference_height, "Wind::reference_height");
    if (!std::isfinite(wind.direction))
        throw invalid_value("Wind::direction", "wind: direction is not finite");
    std::visit(
        [](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Davenport>) {
                require_positive(
                    s.surface_drag, "surface drag coefficient kappa", "Davenport::surface_drag");
                require_positive(s.scale_length, "scale length L", "Davenport::scale_length");
            } else if constexpr (std::is_same_v<T, Harris>) {
                require_positive(
                    s.surface_drag, "surface drag coefficient kappa", "Harris::surface_drag");
                require_positive(s.scale_length, "scale length L", "Harris::scale_length");
            } else if constexpr (std::is_same_v<T, ApiRp2a>) {
                require_positive(s.c, "API parameter C", "ApiRp2a::c");
            }
        },
        wind.spectrum);
}

} // namespace hawser::env

#include "hawser/io/detail/mossi_conventions.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/units.hpp"

namespace hawser::io::mossi_detail {

namespace {

/// Significant digits that identify any double.
constexpr int max_digits = 17;
/// Neighbouring doubles tried on each side of an estimate when inverting a conversion.
constexpr int neighbour_steps = 4;
/// Degrees in a full circle and half a circle.
using constants::full_circle_deg;
constexpr double half_circle_deg = 180.0;
constexpr double quarter_circle_deg = 90.0;
using constants::two_pi;

/// `x` rounded to `digits` significant decimal digits.
double round_to_digits(double x, int digits) {
    constexpr std::size_t buffer_size = 40;
    char buffer[buffer_size];
    const auto end =
        std::to_chars(buffer, buffer + buffer_size, x, std::chars_format::scientific, digits - 1)
            .ptr;
    double value = x;
    std::from_chars(buffer, end, value);
    return value;
}

/// The shortest decimal near `x` that `still_exact` accepts (x itself when none is shorter).
template <typename Check> double shortest(double x, Check still_exact) {
    for (int digits = 1; digits < max_digits; ++digits) {
        const double candidate = round_to_digits(x, digits);
        if (still_exact(candidate)) return candidate;
    }
    return x;
}

/// `x` moved by `steps` doubles (negative: downwards).
double step(double x, int steps) {
    const double towards = steps > 0 ? INFINITY : -INFINITY;
    for (int i = 0; i < std::abs(steps); ++i)
        x = std::nextafter(x, towards);
    return x;
}

/// Angle in radians normalised to [0, 2 pi).
double normalised_radians(double radians) {
    double r = std::fmod(radians, two_pi);
    if (r < 0.0) r += two_pi;
    if (r >= two_pi) r = 0.0;
    return r + 0.0; // -0 -> +0
}

bool near(double value, double target) {
    return std::abs(value - target) <= symmetry_tolerance_deg;
}

} // namespace

std::string_view component_numbers(bool six_dof) {
    return six_dof ? "1 2 3 4 5 6" : "1 2 6";
}

double direction_from_file(double degrees, Convention convention) {
    // The only rounding steps of the conversion: the 180 degree turn, the wrap of a negative
    // angle and the scaling to radians (fmod is exact).
    double b = convention == Convention::coming_from ? degrees + half_circle_deg : degrees;
    b = std::fmod(b, full_circle_deg);
    if (b < 0.0) b += full_circle_deg;
    if (b >= full_circle_deg) b = 0.0;
    return (b + 0.0) * units::degree;
}

FileDirection direction_to_file(double radians, Convention convention, double lowest) {
    const double target = normalised_radians(radians);
    const auto maps = [&](double degrees) {
        return direction_from_file(degrees, convention) == target;
    };
    const double highest = lowest + full_circle_deg;
    const auto in_window = [&](double alpha) { return alpha >= lowest && alpha < highest; };
    const double offset = convention == Convention::coming_from ? half_circle_deg : 0.0;
    const auto file_value = [&](double b) {
        double alpha = b - offset; // in [-180, 360)
        if (alpha < lowest) alpha += full_circle_deg;
        if (alpha < lowest) alpha += full_circle_deg;
        if (alpha >= highest) alpha -= full_circle_deg;
        if (alpha >= highest) alpha -= full_circle_deg;
        return alpha;
    };
    // Search the internal angle in degrees b first (the conversion loses the low bits of the
    // file value below the resolution of b + 180), then the file value next to it.
    const double b0 = target / units::degree;
    for (int k = 0; k <= neighbour_steps; ++k) {
        for (const int sign : {1, -1}) {
            const double alpha0 = file_value(step(b0, sign * k));
            for (int j = 0; j <= neighbour_steps; ++j) {
                for (const int side : {1, -1}) {
                    const double alpha = step(alpha0, side * j);
                    if (in_window(alpha) && maps(alpha)) {
                        return {shortest(alpha, [&](double x) { return in_window(x) && maps(x); }),
                                true};
                    }
                    if (j == 0) break;
                }
            }
            if (k == 0) break;
        }
    }
    return {file_value(b0), false};
}

std::complex<double> rao_from_file(double amplitude, double phase_degrees, double scale) {
    // The phase is reduced modulo 360 degrees first (exactly, by fmod): the value then depends on
    // the angle only, and the writer finds a file phase within one turn of arg(H).
    const double r = amplitude * scale;
    const double theta = std::fmod(phase_degrees, full_circle_deg) * units::degree;
    return {r * std::cos(theta), r * std::sin(theta)};
}

FilePair rao_to_file(std::complex<double> value, double scale) {
    if (value == std::complex<double>(0.0, 0.0)) return {0.0, 0.0, true};
    // A MOSSI amplitude is a modulus and its phase lies in (-180, 180]: the pair is |H| / scale
    // and arg H (std::arg gives [-180, 180]; -180, from a negative zero imaginary part, is the
    // same angle as 180).
    const double amplitude = std::abs(value) / scale;
    double phase = std::arg(value) / units::degree;
    if (phase <= -half_circle_deg) phase = half_circle_deg;
    if (!std::isfinite(amplitude) || !std::isfinite(phase)) return {amplitude, phase, false};
    const auto in_range = [](double a, double p) {
        return a >= 0.0 && p > -half_circle_deg && p <= half_circle_deg;
    };
    // The estimates are within a few ulps of the file pair: candidates nearest to them first (0,
    // +1, -1, +2, -2, ... steps), kept in range.
    const auto offset = [](int n) { return n % 2 == 1 ? (n + 1) / 2 : -(n / 2); };
    constexpr int candidates = 2 * neighbour_steps + 1;
    for (int jn = 0; jn < candidates; ++jn) {
        const double p = step(phase, offset(jn));
        const double theta = std::fmod(p, full_circle_deg) * units::degree;
        const double c = std::cos(theta);
        const double s = std::sin(theta);
        for (int in = 0; in < candidates; ++in) {
            const double a = step(amplitude, offset(in));
            if (!in_range(a, p)) continue;
            const double r = a * scale;
            if (r * c != value.real() || r * s != value.imag()) continue;
            const double a_short = shortest(
                a, [&](double x) { return in_range(x, p) && rao_from_file(x, p, scale) == value; });
            const double p_short = shortest(p, [&](double x) {
                return in_range(a_short, x) && rao_from_file(a_short, x, scale) == value;
            });
            return {a_short, p_short, true};
        }
    }
    return {amplitude, phase, false};
}

SymmetryRule conjecture_symmetry(double first_deg, double last_deg) {
    if (near(last_deg, half_circle_deg)) {
        return {near(first_deg, quarter_circle_deg) ? vessel::Symmetry::quadrant
                                                    : vessel::Symmetry::port_starboard,
                {}};
    }
    if (near(last_deg, quarter_circle_deg)) {
        if (near(first_deg, 0.0)) return {vessel::Symmetry::quadrant, {}};
        return {vessel::Symmetry::quadrant,
                fmt::format("the last direction 90 deg implies quadrant symmetry, which needs "
                            "the first direction to be 0 deg, found {} deg",
                            first_deg)};
    }
    return {vessel::Symmetry::none, {}};
}

std::string symmetry_coverage_error(vessel::Symmetry symmetry, double first_deg, double last_deg) {
    switch (symmetry) {
    case vessel::Symmetry::none:
        return {};
    case vessel::Symmetry::port_starboard:
        if (near(first_deg, 0.0) && near(last_deg, half_circle_deg)) return {};
        return fmt::format("ISYM = 1 (port/starboard symmetry) needs the directions to run from "
                           "0 to 180 deg, found {} to {} deg",
                           first_deg,
                           last_deg);
    case vessel::Symmetry::quadrant:
        if ((near(first_deg, 0.0) && near(last_deg, quarter_circle_deg)) ||
            (near(first_deg, quarter_circle_deg) && near(last_deg, half_circle_deg))) {
            return {};
        }
        return fmt::format("ISYM = 2 (quadrant symmetry) needs the directions to run from 0 to "
                           "90 deg or from 90 to 180 deg, found {} to {} deg",
                           first_deg,
                           last_deg);
    }
    return {};
}

int isym(vessel::Symmetry symmetry) {
    switch (symmetry) {
    case vessel::Symmetry::none:
        return 0;
    case vessel::Symmetry::port_starboard:
        return 1;
    case vessel::Symmetry::quadrant:
        return 2;
    }
    return 0;
}

} // namespace hawser::io::mossi_detail

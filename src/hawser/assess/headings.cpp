#include "hawser/assess/headings.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace hawser::assess {

namespace {

constexpr double heading_full_turn = 2.0 * std::numbers::pi;

double wrapped_direction(double direction) {
    const double d = std::fmod(direction, heading_full_turn);
    return d < 0.0 ? d + heading_full_turn : d;
}

std::optional<double> spectrum_direction(const env::WaveSpectrum& spectrum) {
    return std::visit(
        [](const auto& s) -> std::optional<double> {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, env::OchiHubble>) {
                return s.first.direction;
            } else if constexpr (std::is_same_v<S, env::NumericalSpectrum>) {
                if (s.directions.empty()) return std::nullopt;
                return s.directions.front();
            } else {
                return s.direction;
            }
        },
        spectrum);
}

void rotate_spectrum(env::WaveSpectrum& spectrum, double rotation) {
    std::visit(
        [rotation](auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, env::OchiHubble>) {
                s.first.direction = wrapped_direction(s.first.direction + rotation);
                s.second.direction = wrapped_direction(s.second.direction + rotation);
            } else if constexpr (std::is_same_v<S, env::NumericalSpectrum>) {
                for (auto& d : s.directions)
                    d = wrapped_direction(d + rotation);
            } else {
                s.direction = wrapped_direction(s.direction + rotation);
            }
        },
        spectrum);
}

} // namespace

std::optional<double> reference_direction(const env::SeaState& sea_state) {
    if (sea_state.waves)
        if (const auto d = spectrum_direction(sea_state.waves->spectrum)) return d;
    if (sea_state.swell) return sea_state.swell->direction;
    if (sea_state.wind) return sea_state.wind->direction;
    if (sea_state.current.speed > 0.0) return sea_state.current.direction;
    return std::nullopt;
}

env::SeaState rotated(env::SeaState sea_state, double rotation) {
    if (sea_state.waves) rotate_spectrum(sea_state.waves->spectrum, rotation);
    if (sea_state.swell)
        sea_state.swell->direction = wrapped_direction(sea_state.swell->direction + rotation);
    if (sea_state.wind)
        sea_state.wind->direction = wrapped_direction(sea_state.wind->direction + rotation);
    sea_state.current.direction = wrapped_direction(sea_state.current.direction + rotation);
    for (auto& level : sea_state.current.profile)
        level.direction = wrapped_direction(level.direction + rotation);
    return sea_state;
}

env::SeaState at_heading(const env::SeaState& sea_state, double heading) {
    const auto reference = reference_direction(sea_state);
    // The case's own heading is the case as given, bit for bit.
    if (!reference || heading == *reference) return sea_state;
    return rotated(sea_state, heading - *reference);
}

env::SeaState misaligned(env::SeaState sea_state,
                         std::optional<double> wind_offset,
                         std::optional<double> current_offset) {
    const auto reference = reference_direction(sea_state);
    if (!reference) return sea_state;
    if (wind_offset && sea_state.wind)
        sea_state.wind->direction = wrapped_direction(*reference + *wind_offset);
    if (current_offset) {
        auto& current = sea_state.current;
        const double rotation = *reference + *current_offset - current.direction;
        current.direction = wrapped_direction(current.direction + rotation);
        for (auto& level : current.profile)
            level.direction = wrapped_direction(level.direction + rotation);
    }
    return sea_state;
}

} // namespace hawser::assess

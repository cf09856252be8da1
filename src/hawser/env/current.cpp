#include "hawser/env/current.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::env {

namespace {

/// `field` names the struct member ("Current::speed", "Current::profile[2].speed").
[[noreturn]] void invalid_current(const std::string& field, const std::string& message) {
    throw invalid_value(field, message);
}

void require_speed(double speed,
                   double direction,
                   std::string_view what,
                   const std::string& speed_field,
                   const std::string& direction_field) {
    if (!std::isfinite(speed) || speed < 0.0 || !std::isfinite(direction)) {
        invalid_current(
            std::isfinite(speed) && speed >= 0.0 ? direction_field : speed_field,
            fmt::format("current: {} needs a finite speed >= 0 and a finite direction, found "
                        "{} m/s towards {} rad",
                        what,
                        speed,
                        direction));
    }
}

void require_vessel_current(const Current& current) {
    require_speed(current.speed,
                  current.direction,
                  "the vessel current",
                  "Current::speed",
                  "Current::direction");
}

} // namespace

Vec2 velocity(double speed, double direction) {
    return {speed * std::cos(direction), speed * std::sin(direction)};
}

Vec2 vessel_current(const Current& current) {
    require_vessel_current(current);
    return velocity(current.speed, current.direction);
}

Vec2 profile_current(const Current& current, double depth) {
    validate(current);
    const auto& levels = current.profile;
    return interpolate_profile(
        levels.size(),
        [&](std::size_t i) { return levels[i].depth; },
        [&](std::size_t i) { return velocity(levels[i].speed, levels[i].direction); },
        depth);
}

void validate(const Current& current) {
    require_vessel_current(current);
    for (std::size_t i = 0; i < current.profile.size(); ++i) {
        const CurrentLevel& level = current.profile[i];
        const std::string what = fmt::format("profile level {}", i + 1);
        const std::string member = fmt::format("Current::profile[{}]", i);
        require_speed(level.speed, level.direction, what, member + ".speed", member + ".direction");
        if (!std::isfinite(level.depth))
            invalid_current(member + ".depth",
                            fmt::format("current: {} depth is not finite", what));
        if (i > 0 && !(level.depth > current.profile[i - 1].depth)) {
            invalid_current(
                member + ".depth",
                fmt::format("current: profile depths must be strictly increasing; level {} "
                            "at {} m follows {} m",
                            i + 1,
                            level.depth,
                            current.profile[i - 1].depth));
        }
    }
}

} // namespace hawser::env

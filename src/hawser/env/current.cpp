#include "hawser/env/current.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace hawser::env {

namespace {

[[noreturn]] void invalid(const std::string& message) {
    throw std::invalid_argument(message);
}

void require_speed(double speed, double direction, std::string_view what) {
    if (!std::isfinite(speed) || speed < 0.0 || !std::isfinite(direction)) {
        invalid(fmt::format("current: {} needs a finite speed >= 0 and a finite direction, found "
                            "{} m/s towards {} rad",
                            what,
                            speed,
                            direction));
    }
}

} // namespace

Vec2 velocity(double speed, double direction) {
    return {speed * std::cos(direction), speed * std::sin(direction)};
}

Vec2 vessel_current(const Current& current) {
    require_speed(current.speed, current.direction, "the vessel current");
    return velocity(current.speed, current.direction);
}

Vec2 profile_current(const Current& current, double depth) {
    validate(current);
    const auto& levels = current.profile;
    if (levels.empty() || depth < levels.front().depth || depth > levels.back().depth) {
        return Vec2::Zero();
    }
    for (std::size_t i = 1; i < levels.size(); ++i) {
        const CurrentLevel& upper = levels[i - 1];
        const CurrentLevel& lower = levels[i];
        if (depth > lower.depth) continue;
        const double t = (depth - upper.depth) / (lower.depth - upper.depth);
        return (1.0 - t) * velocity(upper.speed, upper.direction) +
               t * velocity(lower.speed, lower.direction);
    }
    return velocity(levels.front().speed, levels.front().direction); // one level, at its depth
}

void validate(const Current& current) {
    require_speed(current.speed, current.direction, "the vessel current");
    for (std::size_t i = 0; i < current.profile.size(); ++i) {
        const CurrentLevel& level = current.profile[i];
        const std::string what = fmt::format("profile level {}", i + 1);
        require_speed(level.speed, level.direction, what);
        if (!std::isfinite(level.depth))
            invalid(fmt::format("current: {} depth is not finite", what));
        if (i > 0 && !(level.depth > current.profile[i - 1].depth)) {
            invalid(fmt::format("current: profile depths must be strictly increasing; level {} "
                                "at {} m follows {} m",
                                i + 1,
                                level.depth,
                                current.profile[i - 1].depth));
        }
    }
}

} // namespace hawser::env
